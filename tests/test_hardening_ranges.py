"""Issue 28, items 2, 3 and 6: sweeps refuse what single runs refuse, no silent nonsense at exit 0.

Each case is one the issue found giving a number at exit 0 (or a traceback): refused with one line
naming the field (exit 2), or an error with advice; and the checks of core/checks.py on their own.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from motionsim.core.checks import ABSURD, bad_rows, check_figures, longest_step, period, span, step_refusal
from motionsim.core.errors import InputError, SimulationError

REFUSED = [
    (("lander", "--altitude", "-100", "--fast", "--json"), "--altitude"),
    (("lander", "--vspeed", "1e308", "--fast", "--json"), "--vspeed"),
    (("lander", "--hspeed", "1e308", "--fast", "--json"), "--hspeed"),
    (("lander", "--mass", "1e308", "--fast", "--json"), "--mass"),
    (("lander", "--gravity", "1e308", "--fast", "--json"), "--gravity"),
    (("lander", "--dt", "1e-9", "--fast", "--json"), "--dt"),
    (("rocket", "--dry-mass", "1e-300", "--json"), "--dry-mass"),
    (("boat", "--period", "1e-300", "--json"), "--period"),
    (("boat", "--height", "100", "--json"), "--height"),
    (("boat", "--hs", "1e308", "--json"), "--hs"),
    (("suspension", "--speed", "1e308", "--json"), "--speed"),
    (("suspension", "--initial-offset", "1e308", "--json"), "--initial-offset"),
    (("suspension", "--method", "euler", "--dt", "0.05", "--json"), "dt"),
    (("jump", "--dt", "10", "--json"), "dt"),
    (("rocket", "dispersion", "--cd-sd", "-1", "--json"), "--cd-sd"),
    (("rocket", "dispersion", "--thrust-sd", "100", "--json"), "--thrust-sd"),
    (("classic", "boat", "--dt", "10"), "dt"),
    (("classic", "lander", "--rounds", "1000000000"), "--rounds"),
    (("classic", "boat", "--arithmetic", "ieee", "--t-end", "1e6"), "--t-end"),
    (("suspension", "tune", "--springs", "1e4:1e5:10000", "--dampers", "1e3:1e4:10000", "--json"), "--springs"),
    (("logbook", "--limit", "9223372036854775808"), "--limit"),
]


@pytest.mark.parametrize("argv,field", REFUSED, ids=[" ".join(a) for a, _ in REFUSED])
def test_nonsense_inputs_are_refused_in_one_line(run_cli, argv, field, tmp_path, monkeypatch):
    monkeypatch.setenv("MOTIONSIM_HOME", str(tmp_path))
    rc, out, err = run_cli(*argv)
    assert rc == 2 and out.strip() == "" and "Traceback" not in err, (rc, out[-300:], err[-500:])
    lines = [ln for ln in err.splitlines() if ln.startswith("motionsim: error:")]
    assert len(lines) == 1 and lines[0].startswith(f"motionsim: error: {field}"), err


def test_a_divergence_is_an_error_with_advice_not_a_number(run_cli):
    """A 25 m wave on the seed's boat: the heave grows past any wave's (was exit 0 with hundreds of metres)."""
    rc, out, err = run_cli("boat", "--height", "25", "--json")
    assert rc == 2 and out.strip() == ""
    assert "not a physical result" in err and "try" in err


def test_the_presets_and_defaults_still_run(run_cli):
    for argv in (("jump", "--json"), ("boat", "--json", "--t-end", "5"), ("rocket", "--json"),
                 ("lander", "--start", "classic", "--seed", "1", "--autopilot", "--fast", "--json")):
        rc, out, err = run_cli(*argv)
        assert rc == 0, (argv, err)
        s = json.loads(out)
        assert all(np.isfinite(v) and abs(v) < ABSURD for v in s.values()
                   if isinstance(v, (int, float)) and not isinstance(v, bool))


# ---- sweeps: the same checks as a single run, before the batch -----------------------------------

SWEEPS = [
    (["rocket", "--param", "angle=85:90:5", "--dt", "1"], "at most 0.425 s"),
    (["boat", "--param", "height=0.1:0.2:0.1", "--dt", "5"], "natural heave period"),
    (["lander", "--param", "altitude=-100:0:100"], "altitude"),
    (["rocket", "--param", "dry-mass=1e-300,0.03"], "dry"),
]


@pytest.mark.parametrize("argv,words", SWEEPS, ids=[" ".join(a) for a, _ in SWEEPS])
def test_a_sweep_refuses_what_its_single_run_refuses(run_cli, tmp_path, argv, words):
    out_file = tmp_path / "x.csv"
    rc, out, err = run_cli("sweep", *argv, "--out", str(out_file))
    assert rc == 2 and not out_file.exists() and "Traceback" not in err, (rc, err)
    assert words in err.splitlines()[-1], err


def test_a_sweep_names_the_row_it_refuses():
    from motionsim.sweep import plan

    with pytest.raises(InputError) as e:
        plan("rocket", params=["angle=80:90:5", "dry-mass=0.03,1e-300"])
    assert "rows 1, 3, 5 of the sweep" in str(e.value) and "dry-mass" in str(e.value)
    with pytest.raises(InputError) as e:
        plan("jump", params=["speed=10:50:20"], dt=2.0)
    assert "row 0" in str(e.value) and "speed=10.0" in str(e.value)


def test_diverged_rows_are_marked_and_counted(tmp_path, monkeypatch):
    from motionsim.sweep import plan, read_results, run_sweep
    import motionsim.sweep.engine as engine

    real = engine.mark_diverged

    def spoil(model, cols, names):  # a figure gone to inf in row 1, as a diverged batch row would have
        cols["x_end"] = np.array(cols["x_end"], float)
        cols["x_end"][1] = np.inf
        return real(model, cols, names)

    monkeypatch.setattr(engine, "mark_diverged", spoil)
    pl = plan("reference", params=["k=1:3:1"], fixed=["x0=1", "t_end=1"])
    st = run_sweep(pl, tmp_path / "r.csv", progress=False)
    df = read_results(tmp_path / "r.csv")
    assert list(df["status"]) == ["done", "diverged", "done"] and st["n_diverged"] == 1


# ---- the checks themselves ----------------------------------------------------------------------

def test_step_limits_from_time_scales():
    lim, s = longest_step([period("a mode", 1.0), span("a burn", 1.7, 4)], "rk4")
    assert s.what == "a burn" and lim == pytest.approx(0.425)
    lim, s = longest_step([period("a mode", 1.0)], "rk4")
    assert lim == pytest.approx(2.83 / (2 * np.pi))
    assert step_refusal([period("a mode", 1.0)], "rk4", 0.4) is None
    assert "at most 0.45 s" in step_refusal([period("a mode", 1.0)], "rk4", 0.5)


def test_figure_checks():
    assert check_figures("x", {"a": 1.0, "b": None, "c": "text"}) == {"a": 1.0, "b": None, "c": "text"}
    for bad in ({"a": float("nan")}, {"a": float("inf")}, {"a": 2 * ABSURD}):
        with pytest.raises(SimulationError):
            check_figures("x", bad)
    with pytest.raises(SimulationError, match="max_roll_deg"):
        check_figures("boat", {"max_roll_deg": 773756.0}, {"max_roll_deg": (-180, 180)})
    rows = bad_rows({"a": np.array([1.0, np.inf, 3.0, np.nan]), "b": np.array([0.0, 0.0, 500.0, 0.0])},
                    {"b": (None, 100.0)}, names=("a",))
    assert rows.tolist() == [False, True, True, True]


def test_a_mass_past_floats_is_an_error_not_a_traceback(run_cli):
    """The fuzzer's case: classic suspension --mass 1e-320 raised LinAlgError from the mode analysis."""
    rc, out, err = run_cli("classic", "suspension", "--mass", "1e-320")
    assert rc == 2 and "Traceback" not in err and err.strip().splitlines()[-1].startswith("motionsim: error:")
