"""Benchmark: time to the first result of each program on a fresh install (an empty cache), and warm.

For each program, in fresh processes with an empty ``MOTIONSIM_CACHE``: ``motionsim <program> --json``
(the CLI) and ``simulate()`` of the program's default run (the Python API), each timed from the
process start to its answer; then, once the background build has put the compiled driver in the
cache, the same CLI command again (warm).  Printed as one table.

    PYTHONPATH=src python3 benchmarks/bench_coldstart.py [programs...]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

from _harness import ROOT, contention_note, table

PROGRAMS = ["lander", "jump", "suspension", "rocket", "boat"]
#: a program's extra CLI flags (the lander's game, flown by its autopilot without real-time pacing)
CLI_FLAGS = {"lander": ["--autopilot", "--fast"]}

API = r"""
import sys
from motionsim import programs
from motionsim.core.simulate import simulate
prog = programs.get(sys.argv[1])
dt = prog.default_dt if prog.default_dt is not None or prog.default_method.startswith("dopri") else 0.005
r = simulate(prog.model, prog.params(), method=prog.default_method, dt=dt)
print(len(r.t))
"""


def _env(cache):
    env = dict(os.environ, MOTIONSIM_CACHE=cache, PYTHONPATH=str(ROOT / "src"))
    for k in ("MOTIONSIM_FIRST_RUN", "NUMBA_CACHE_DIR", "PYTHONDONTWRITEBYTECODE"):
        env.pop(k, None)
    return env


def timed(cmd, env):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    dt = time.perf_counter() - t0
    if p.returncode:
        raise SystemExit(f"{' '.join(cmd[2:])}: exit {p.returncode}\n{p.stderr[-1500:]}")
    return dt, p.stderr.strip()


def wait_built(cache, limit=600):
    """Wait for every background build of this cache to end; returns the seconds waited."""
    t0 = time.perf_counter()
    folder = os.path.join(cache, "kernels")
    while time.perf_counter() - t0 < limit:
        if not any(n.endswith(".building") for n in (os.listdir(folder) if os.path.isdir(folder) else [])):
            break
        time.sleep(0.5)
    return time.perf_counter() - t0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("programs", nargs="*")
    a = ap.parse_args(argv)
    print(f"# cold start, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    rows = []
    for name in a.programs or PROGRAMS:
        cli = [sys.executable, "-m", "motionsim", name, *CLI_FLAGS.get(name, []), "--json"]
        with tempfile.TemporaryDirectory(prefix="mscache-coldstart-") as cache:
            t_cli, status = timed(cli, _env(cache))
            built = wait_built(cache)
            t_warm, _ = timed(cli, _env(cache))
        with tempfile.TemporaryDirectory(prefix="mscache-coldstart-") as cache:
            t_api, _ = timed([sys.executable, "-c", API, name], _env(cache))
            wait_built(cache)
        rows.append([name, f"{t_cli:.2f}", f"{t_api:.2f}", f"{built:.0f}", f"{t_warm:.2f}",
                     "yes" if t_cli < 3 and t_api < 3 else "NO", status.splitlines()[0][:60] if status else ""])
    table(rows, ["program", "CLI first s", "API first s", "build after s", "CLI warm s", "< 3 s", "status line"])
    print("first: a fresh process with an empty cache, start to answer; build after: the background compile's"
          " remaining time; warm: the same CLI command once the cache holds the compiled driver.")


if __name__ == "__main__":
    main()
