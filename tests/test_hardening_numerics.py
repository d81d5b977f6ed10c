"""Numerics: a step too long for a real model stops the run with the time and the advice.

The run must end with exit code 2 and one message giving the time (``t = ... s``) and a
step to use, never a summary of NaN or of a huge number.  And every ``--json`` summary
states the method and the step it used.
"""

import json
import math
import re

import pytest

STEP_ADVICE = re.compile(r"(use (a step below|a step dt of|--dt|dt <=) [\d.e-]+|step[^;]*too long)")


def _diverged(run_cli, *argv):
    rc, out, err = run_cli(*argv)
    assert rc == 2, (argv, rc, out[-500:], err[-500:])
    assert out.strip() == "", out  # no summary printed
    assert "Traceback" not in err
    msg = err.strip().splitlines()[-1]
    assert msg.startswith("motionsim: error:")
    m = re.search(r"at t = ([-+\d.e]+) s", msg)
    assert m, msg
    assert STEP_ADVICE.search(msg), msg
    assert "nan" not in msg.split("(state:")[0].lower()
    return float(m.group(1)), msg


@pytest.mark.parametrize("dt", ["100", "2", "0.5"])
def test_rocket_step_longer_than_a_quarter_of_the_burn_is_refused(run_cli, dt):
    """dt 100 s once overflowed at the first step; dt 2 s left the rocket under the pad (apogee 0, exit 0)
    and dt 1 s printed an apogee of 352 m for 567: fewer than 4 steps of thrust are refused up front."""
    rc, out, err = run_cli("rocket", "--dt", dt, "--json")
    assert rc == 2 and out.strip() == "" and "Traceback" not in err
    msg = err.strip().splitlines()[-1]
    assert msg.startswith("motionsim: error: dt =") and "at most 0.425 s" in msg and "burn lasts 1.7 s" in msg
    rc, out, err = run_cli("rocket", "--dt", "0.4", "--json")  # allowed, with the seed's warning
    assert rc == 0 and "use dt <= 0.1 s" in err and json.loads(out)["dt_s"] == 0.4


def _refused_step(run_cli, *argv):
    """The longest step a refused run names (exit 2, one line, before any run)."""
    rc, out, err = run_cli(*argv)
    assert rc == 2 and out.strip() == "" and "Traceback" not in err, (rc, err)
    msg = err.strip().splitlines()[-1]
    assert msg.startswith("motionsim: error: dt ="), msg
    return float(re.search(r"a step of at most ([\d.e-]+) s", msg).group(1)), msg


def test_boat_long_step_is_refused_with_the_step_to_use(run_cli):
    """seed-pc2 at 5 s against the 1.25 s natural heave period: was exit 0 with max heave 87 km."""
    step, msg = _refused_step(run_cli, "boat", "--dt", "5", "--t-end", "100", "--json")
    assert "natural heave period" in msg and 0.3 < step < 0.4  # omega dt = 2 at T = 1.25 s
    step = 0.01
    rc, out, err = run_cli("boat", "--dt", str(step), "--t-end", "20", "--json")  # a step well inside works
    assert rc == 0
    s = json.loads(out)
    assert s["max_heave_m"] < 1.0 and s["dt_s"] == step


def test_quarter_car_at_0_2_s_is_refused_with_the_step_to_use(run_cli):
    step, msg = _refused_step(run_cli, "suspension", "--model", "quarter", "--dt", "0.2", "--json")
    assert "stiffest mode" in msg and 0.01 < step < 0.1  # rk4: omega dt <= 2.83 at the 11 Hz wheel hop


def test_boat_step_limit_is_not_triggered_by_a_good_step(run_cli):
    rc, out, err = run_cli("boat", "--dt", "0.01", "--t-end", "5", "--json")
    assert rc == 0 and json.loads(out)["max_heave_m"] < 0.5


JSON_RUNS = [
    ("rocket", "--json", "--t-end", "2"),
    ("rocket", "best-angle", "--angles", "85:90:5", "--wind", "0:2:2", "--t-end", "5", "--json"),
    ("rocket", "dispersion", "--samples", "3", "--json"),
    ("boat", "--json", "--t-end", "1"),
    ("boat", "rao", "--periods", "1:2:2", "--json"),
    ("jump", "--json"),
    ("suspension", "--json", "--t-end", "0.5"),
    ("suspension", "--model", "quarter", "--json", "--t-end", "0.5"),
    ("suspension", "--model", "half", "--json", "--t-end", "0.5"),
    ("suspension", "compare", "--no-plot", "--json", "--t-end", "0.5"),
    ("suspension", "tune", "--springs", "1e5:2e5:2", "--dampers", "1e3:2e3:2", "--json", "--t-end", "0.5"),
    ("lander", "--fast", "--no-logbook", "--steps", "200", "--json"),
    ("sweep", "reference", "--param", "k=1:2:1", "--out", "{tmp}/sweep.csv", "--no-progress", "--json"),
    ("sweep", "rocket", "--param", "angle=85:90:5", "--out", "{tmp}/sweep.csv", "--no-progress", "--json"),
]


def _find(d, key):
    """Values of ``key`` anywhere in a nested summary (studies keep them at the top or per row)."""
    if isinstance(d, dict):
        if key in d:
            yield d[key]
        for v in d.values():
            yield from _find(v, key)
    elif isinstance(d, list):
        for v in d:
            yield from _find(v, key)


@pytest.mark.parametrize("argv", JSON_RUNS, ids=lambda a: " ".join(a[:2]))
def test_every_json_summary_states_method_and_step(run_cli, argv, tmp_path):
    rc, out, err = run_cli(*(a.replace("{tmp}", str(tmp_path)) for a in argv))
    assert rc == 0, err
    s = json.loads(out)
    methods = list(_find(s, "method"))
    steps = list(_find(s, "dt_s"))
    assert methods and all(isinstance(m, str) and m for m in methods), s
    assert steps and all(isinstance(d, (int, float)) and math.isfinite(d) and d > 0 for d in steps), s
