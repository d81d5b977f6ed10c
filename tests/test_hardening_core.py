"""Hardening of the core: malformed tables get clear errors; result files are never torn."""

import os
import random
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motionsim.core.errors import InputError
from motionsim.core.tables import Table

COUNT = {"tables": 0}

cell = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-10**6, 10**6).map(str),
    st.text(alphabet="0123456789.-+eE ,;#\"'abcx\t", max_size=8),
    st.just(""),
)
row = st.lists(cell, min_size=0, max_size=4).map(lambda cs: ",".join(cs))
csv_text = st.one_of(
    st.lists(row, max_size=8).map("\n".join),
    st.lists(row, max_size=8).map(lambda rs: "x_m,height_m\n" + "\n".join(rs)),
    st.binary(max_size=64).map(lambda b: b.decode("latin-1")),
)


@settings(max_examples=1200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=csv_text)
def test_malformed_table_csv_gets_a_clear_message(tmp_path, text):
    f = tmp_path / "road.csv"
    f.write_text(text, encoding="latin-1")
    COUNT["tables"] += 1
    try:
        t = Table.from_csv(f, "x_m", ["height_m"])
    except InputError as exc:
        msg = str(exc)
        assert "road.csv" in msg and "expected" in msg
        return
    # accepted: then it really is a valid table
    assert t.data.shape[0] >= 2 and np.all(np.diff(t.x) > 0) and np.all(np.isfinite(t.data))


def test_malformed_count_printed():
    print(f"malformed table inputs fed: {COUNT['tables']}")
    assert COUNT["tables"] >= 1000


WRITER = textwrap.dedent("""
    import sys, numpy as np
    from motionsim.core.results import Result
    path = sys.argv[1]
    i = 0
    while True:
        n = 2000 if i % 2 else 3000
        t = np.arange(n) * 0.01
        r = Result(t=t, columns={"x": t * 2.0}, units={"x": "m"})
        r.save(path)
        i += 1
        print("wrote", flush=True)
""")


def test_result_file_survives_kill_at_random_moments(tmp_path):
    """Kill the writer 50 times at random moments: the file is always complete (old or new)."""
    path = tmp_path / "result.csv"
    rng = random.Random(1)
    kills = 0
    env = dict(os.environ)
    for _ in range(50):
        proc = subprocess.Popen([sys.executable, "-c", WRITER, str(path)], stdout=subprocess.PIPE, env=env)
        proc.stdout.readline()  # at least one complete write has happened
        time.sleep(rng.uniform(0.0, 0.05))
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        kills += 1
        lines = path.read_text().splitlines()
        assert lines[0] == "t_s,x_m"
        assert len(lines) - 1 in (2000, 3000), len(lines)
        last = lines[-1].split(",")
        assert float(last[1]) == float(last[0]) * 2.0
    leftovers = [p for p in tmp_path.iterdir() if p.name != "result.csv"]
    assert kills == 50
    # a killed write may leave its temporary file, never a torn result; the next write removes them
    assert all(p.name.endswith(".tmp") for p in leftovers)
    from motionsim.core.results import Result

    Result(t=np.arange(3.0), columns={"x": np.zeros(3)}, units={"x": "m"}).save(str(path))
    assert [p.name for p in tmp_path.iterdir()] == ["result.csv"]
