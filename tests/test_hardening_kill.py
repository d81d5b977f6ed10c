"""A process killed while it writes loses nothing: 50 kills at random moments each.

* result files in .json and .parquet (``Result.save``: temporary file, then rename; the
  .csv case is in test_hardening_core.py): after each kill the file is complete, the old
  version or the new one, never torn; and the next write removes the killed writers'
  temporary files (``.result.json.PID-TOKEN.tmp``): none remains;
* the lander's logbook (SQLite in WAL mode): a writer adding flights as fast as it can is
  killed; the database then opens, passes ``PRAGMA integrity_check``, and every flight row
  is complete (all its columns, and a record JSON that matches them).
"""

import json
import os
import random
import signal
import sqlite3
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

KILLS = 50


def _env():
    env = dict(os.environ)
    src = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "src")
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    return env


# A zygote imports the writer's libraries once, then forks one writer per kill (a fresh
# process each time, without paying for numpy/pandas/sqlite imports 50 times).  The writer is
# killed with SIGKILL at a random moment after its first complete write.
ZYGOTE = textwrap.dedent("""
    import os, sys
    exec(sys.argv[1].split("# ---- loop", 1)[0])   # the writer's imports and setup
    loop = sys.argv[1].split("# ---- loop", 1)[1]
    for cmd in sys.stdin:
        if cmd.strip() != "go":
            break
        pid = os.fork()
        if pid == 0:
            sys.stdin.close()
            try:
                exec(loop)
            finally:
                os._exit(0)
        print("pid", pid, flush=True)
        os.waitpid(pid, 0)
        print("reaped", flush=True)
""")


def _kill_loop(script, args, check, seed):
    rng = random.Random(seed)
    zyg = subprocess.Popen([sys.executable, "-c", ZYGOTE, script, *args], stdin=subprocess.PIPE,
                           stdout=subprocess.PIPE, env=_env(), text=True, bufsize=1)
    try:
        for k in range(KILLS):
            zyg.stdin.write("go\n")
            zyg.stdin.flush()
            head = zyg.stdout.readline().split()
            assert head and head[0] == "pid", head
            pid = int(head[1])
            line = zyg.stdout.readline()  # at least one complete write has happened
            assert line.startswith("wrote"), line
            time.sleep(rng.uniform(0.0, 0.08))
            os.kill(pid, signal.SIGKILL)
            while True:
                # a writer killed in the middle of a print leaves a partial line, so the
                # zygote's "reaped" may arrive glued to it: look for it anywhere in the line
                out = zyg.stdout.readline()
                assert out, "the zygote stopped answering"
                if "reaped" in out:
                    break
            check(k)
    finally:
        zyg.kill()
        zyg.wait()
    return KILLS


RESULT_WRITER = textwrap.dedent("""
    import sys, numpy as np
    from motionsim.core.results import Result
    import pandas, io
    try:
        import pyarrow
    except ImportError:
        pass
    path = sys.argv[2]
    # ---- loop
    i = 0
    while True:
        n = 20000 if i % 2 else 30000
        t = np.arange(n) * 0.01
        r = Result(t=t, columns={"x": t * 2.0}, units={"x": "m"}, meta={"model": "kill-test"})
        r.save(path)
        i += 1
        print("wrote", flush=True)
""")


@pytest.mark.parametrize("ext", ["json", "parquet"])
def test_result_file_survives_kill_at_random_moments(tmp_path, ext):
    if ext == "parquet":
        pytest.importorskip("pyarrow")
    path = tmp_path / f"result.{ext}"

    def check(k):
        if ext == "json":
            data = json.loads(path.read_text())
            traj = data["trajectory"]
            t, x = traj["t"], traj["x"]
        else:
            import pandas as pd

            df = pd.read_parquet(path)
            t, x = df["t"].tolist(), df["x"].tolist()
        assert len(t) in (20000, 30000) and len(x) == len(t), (k, len(t))
        assert x[-1] == t[-1] * 2.0

    kills = _kill_loop(RESULT_WRITER, [str(path)], check, seed=2 if ext == "json" else 3)
    leftovers = [p.name for p in tmp_path.iterdir() if p.name != path.name]
    assert all(n.endswith(".tmp") for n in leftovers), leftovers
    # the next write of the file removes what the killed writers left (each writer's first write
    # removed its predecessors'; this one the last's): no temporary file remains
    from motionsim.core.results import Result

    Result(t=np.arange(3.0), columns={"x": np.zeros(3)}, units={"x": "m"}, meta={}).save(str(path))
    leftovers = [p.name for p in tmp_path.iterdir() if p.name != path.name]
    assert leftovers == [], leftovers
    print(f"\nkilled the .{ext} result writer {kills} times: the file was complete every time, no temporary file left")
    assert kills == KILLS


LOGBOOK_WRITER = textwrap.dedent("""
    import sys
    from motionsim import logbook
    path = sys.argv[2]
    # ---- loop
    i = 0
    while True:
        i += 1
        summary = {"scenario": "fair", "seed": i, "outcome": "landed" if i % 3 else "crashed",
                   "touchdown_speed_mps": 0.5 + i % 7, "range_m": 10.0 * (i % 5), "fuel_left_kg": 100.0 + i,
                   "flight_time_s": 60.0 + i % 11, "score": 1000 - i % 97, "landable": True}
        # a long record (a few hundred kB) so that kills land inside writes
        record = {"summary": summary, "inputs": [[j * 0.1, (i * j) % 100, 0] for j in range(3000 + 500 * (i % 4))]}
        logbook.add_flight(summary, record, mode="autopilot", pilot="kill-test", path=path)
        print("wrote flight", i, flush=True)
""")


def test_logbook_survives_kill_at_random_moments(tmp_path):
    logbook = pytest.importorskip("motionsim.logbook")
    path = tmp_path / "logbook.sqlite"
    counts = []

    def check(k):
        con = sqlite3.connect(str(path), timeout=10)
        try:
            assert con.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
            assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
            rows = con.execute("SELECT id, flown_at, pilot, scenario, seed, mode, outcome, touchdown_speed_mps, "
                               "range_m, fuel_left_kg, flight_time_s, score, landable, record FROM flights").fetchall()
        finally:
            con.close()
        assert rows, "no flight survived"
        for r in rows:
            assert all(v is not None for v in r), r[:13]
            rec = json.loads(r[13])
            s = rec["summary"]
            assert (s["seed"], s["outcome"], s["score"], s["fuel_left_kg"]) == (r[4], r[6], r[11], r[9])
            assert len(rec["inputs"]) == 3000 + 500 * (s["seed"] % 4)
        counts.append(len(rows))
        # the library's own reader agrees
        assert len(logbook.flights(limit=10**6, path=path)) == len(rows)

    kills = _kill_loop(LOGBOOK_WRITER, [str(path)], check, seed=4)
    assert counts == sorted(counts) and counts[-1] >= KILLS  # no flight ever lost, one at least per writer
    print(f"\nkilled the logbook writer {kills} times: integrity ok, {counts[-1]} complete flights, none lost")
    assert kills == KILLS
