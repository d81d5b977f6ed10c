"""Sweeps: grid and sample specs, columns against closed forms, chunked writing, interrupt and resume."""

import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from motionsim.core.errors import InputError
from motionsim.sweep import SweepInterrupted, plan, read_results, run_sweep
from motionsim.sweep import engine
from motionsim.sweep.spec import grid_values, parse_sample

ROOT = Path(__file__).resolve().parents[1]


# ---------------------------------------------------------------- grids


def test_grid_includes_stop_on_the_grid():
    assert grid_values("0:1:0.25") == [0.0, 0.25, 0.5, 0.75, 1.0]
    assert grid_values("10:0:-5") == [10.0, 5.0, 0.0]
    assert grid_values("2:2:1") == [2.0]


def test_grid_excludes_stop_off_the_grid():
    assert grid_values("0:1:0.3") == [0.0, 0.3, 0.6, 0.9]
    assert grid_values("1:2:0.4") == [1.0, 1.4, 1.8]


def test_grid_is_decimal_exact():
    v = grid_values("0:1:0.1")
    assert len(v) == 11 and v[3] == 0.3 and v[-1] == 1.0  # not 0.30000000000000004


def test_grid_lists_and_errors():
    assert grid_values("1,2.5,4") == [1.0, 2.5, 4.0]
    for bad in ("0:1:0", "0:1:-0.1", "0:1", "a:1:0.1", "0:inf:1"):
        with pytest.raises(InputError):
            grid_values(bad)


def test_grids_are_crossed_first_slowest():
    pl = plan("reference", params=["k=1:3:1", "c=0,0.5"], chunk_size=100)
    rows = pl.spec.rows(0, pl.spec.n_runs)
    assert list(rows["k_ps2"]) == [1, 1, 2, 2, 3, 3]
    assert list(rows["c_ps"]) == [0, 0.5, 0, 0.5, 0, 0.5]


def test_names_are_cli_style_and_unknown_names_list_the_accepted():
    pl = plan("reference", params=["t-end=1:2:1"], chunk_size=10)
    assert list(pl.spec.grids) == ["t_end_s"]
    with pytest.raises(InputError) as exc:
        plan("reference", params=["mass=1:2:1"])
    assert "t-end" in str(exc.value) and "x0" in str(exc.value)


def test_names_without_unit_suffix_and_cli_flags():
    import dataclasses

    from motionsim.core.params import Params, param
    from motionsim.core.program import Program
    from motionsim.sweep.spec import resolve_name

    @dataclasses.dataclass(frozen=True)
    class DemoParams(Params):
        angle_deg: float = param(90.0, "deg")
        dry_mass_kg: float = param(1.0, "kg")
        wind_mps: float = param(0.0, "m/s")
        wind_gust_mps: float = param(0.0, "m/s")
        gust_period_s: float = param(1.0, "s")
        roll_zeta: float = param(0.1, "")
        roll_quad: float = param(0.0, "")

    demo = Program(name="demo", title="Demo", blurb="", model=None, params=DemoParams, run=None,
                   default_method="rk4", default_dt=0.01, flags={"angle_deg": "--launch"})
    assert resolve_name("angle", demo) == "angle_deg"            # the start of one field's name
    assert resolve_name("angle_deg", demo) == "angle_deg"        # the field
    assert resolve_name("dry-mass", demo) == "dry_mass_kg"       # the derived flag
    assert resolve_name("dry-mass-kg", demo) == "dry_mass_kg"    # the field, dashed
    assert resolve_name("wind-mps", demo) == "wind_mps"
    assert resolve_name("wind", demo) == "wind_mps"              # the flag --wind, not ambiguous
    assert resolve_name("launch", demo) == "angle_deg"           # a flag the program names
    assert resolve_name("gust-period", demo) == "gust_period_s"
    assert resolve_name("gust", demo) == "gust_period_s"         # the start of one field's name only
    with pytest.raises(InputError) as exc:
        resolve_name("roll", demo)  # ambiguous: roll_zeta, roll_quad (and no flag --roll)
    assert "launch" in str(exc.value) and "dry-mass-kg" in str(exc.value)


def test_out_of_range_grid_refused_before_running():
    with pytest.raises(InputError, match=r"--param k = -1.0 .* refused at row 0 of the sweep"):
        plan("reference", params=["k=-1:1:1"])


# ---------------------------------------------------------------- samples


def test_sample_reproducible_with_seed():
    a = plan("reference", samples=["k=normal(4,0.5)", "c=uniform(0,1)"], n_samples=1000, seed=7)
    b = plan("reference", samples=["c=uniform(0,1)", "k=normal(4,0.5)"], n_samples=1000, seed=7)
    c = plan("reference", samples=["k=normal(4,0.5)"], n_samples=1000, seed=8)
    ra, rb, rc = (p.spec.rows(0, 1000) for p in (a, b, c))
    np.testing.assert_array_equal(ra["k_ps2"], rb["k_ps2"])  # order of options does not matter
    np.testing.assert_array_equal(ra["c_ps"], rb["c_ps"])
    assert not np.array_equal(ra["k_ps2"], rc["k_ps2"])
    # a slice is the same draws as the whole
    np.testing.assert_array_equal(a.spec.rows(100, 200)["k_ps2"], ra["k_ps2"][100:200])
    # the distributions are what they say (5 sigma bounds on the mean with n = 1000)
    assert abs(ra["k_ps2"].mean() - 4) < 5 * 0.5 / math.sqrt(1000)
    assert 0 <= ra["c_ps"].min() and ra["c_ps"].max() <= 1


def test_sample_distributions_parse():
    _, s = parse_sample("x0=triangular(1,2,4)")
    d = s.draw(5000, 1)
    assert d.min() >= 1 and d.max() <= 4 and abs(d.mean() - 7 / 3) < 0.05
    _, s = parse_sample("x0=choice(1,2,5)")
    assert set(s.draw(200, 1)) == {1.0, 2.0, 5.0}
    _, s = parse_sample("x0=lognormal(0,0.25)")
    assert abs(np.median(s.draw(20001, 3)) - 1.0) < 0.02
    for bad in ("x0=normal(1)", "x0=gauss(0,1)", "x0=uniform(2,1)", "x0=normal(0,-1)", "x0=triangular(3,1,2)", "x0"):
        with pytest.raises(InputError):
            parse_sample(bad)


def test_grid_times_samples_common_draws():
    pl = plan("reference", params=["k=1,2"], samples=["c=uniform(0,1)"], n_samples=4, seed=1)
    r = pl.spec.rows(0, 8)
    assert list(r["k_ps2"]) == [1, 1, 1, 1, 2, 2, 2, 2]
    np.testing.assert_array_equal(r["c_ps"][:4], r["c_ps"][4:])


# ---------------------------------------------------------------- columns vs closed forms


def test_reference_sweep_matches_closed_forms(tmp_path):
    pytest.importorskip("pyarrow")  # .parquet files
    # undamped oscillator: x = x0 cos(w t), energy constant = k x0^2 / 2
    T = 3.0
    pl = plan("reference", params=["k=0.5:4:0.5"], fixed=["x0=1", f"t-end={T}"], chunk_size=3)
    st = run_sweep(pl, tmp_path / "osc.parquet", progress=False)
    df = read_results(tmp_path / "osc.parquet")
    assert st["rows"] == len(df) == 8 and st["n_chunks"] == 3
    assert list(df.columns[:4]) == ["k_ps2", "status", "t_end", "steps"]
    w = np.sqrt(df["k_ps2"])
    np.testing.assert_allclose(df["x_end"], np.cos(w * T), atol=1e-7)
    np.testing.assert_allclose(df["v_end"], -w * np.sin(w * T), atol=1e-7)
    np.testing.assert_allclose(df["max_energy"], 0.5 * df["k_ps2"], rtol=1e-9)
    np.testing.assert_allclose(df["rms_energy"], 0.5 * df["k_ps2"], rtol=1e-6)
    assert (df["status"] == "done").all() and (df["t_end"] == T).all() and (df["steps"] == 300).all()
    assert df["ground_t_s"].isna().all()


def test_reference_free_fall_event_columns(tmp_path):
    # fall from h with accel = -g to the ground at 0: t = sqrt(2h/g), v = -sqrt(2 g h)
    g = 9.81
    pl = plan("reference", params=["x0=10:100:30"], fixed=[f"accel={-g}", "ground=0", "t_end=20"])
    run_sweep(pl, tmp_path / "fall.csv", progress=False)
    df = read_results(tmp_path / "fall.csv")
    h = df["x0_m"].to_numpy()
    np.testing.assert_allclose(df["ground_t_s"], np.sqrt(2 * h / g), rtol=1e-9)
    np.testing.assert_allclose(df["t_end"], np.sqrt(2 * h / g), rtol=1e-9)
    np.testing.assert_allclose(df["v_end"], -np.sqrt(2 * g * h), rtol=1e-9)
    np.testing.assert_allclose(df["x_end"], 0.0, atol=1e-9)
    assert (df["status"] == "event").all()


def test_reference_damping_and_method_option(tmp_path):
    pytest.importorskip("pyarrow")  # .parquet files
    pl = plan("reference", params=["c=0:2:0.5"], fixed=["v0=1", "t_end=2"], method="dopri5", dt=0.1, rtol=1e-10)
    run_sweep(pl, tmp_path / "damp.parquet", progress=False)
    df = read_results(tmp_path / "damp.parquet")
    np.testing.assert_allclose(df["v_end"], np.exp(-2 * df["c_ps"]), rtol=1e-8)
    assert pl.spec.method == "dopri5"


def test_invalid_draws_are_marked_not_fatal(tmp_path):
    pl = plan("reference", samples=["k=normal(0.5,1)"], n_samples=50, seed=2, fixed=["x0=1", "t_end=1"])
    st = run_sweep(pl, tmp_path / "mc.csv", progress=False)
    df = read_results(tmp_path / "mc.csv")
    bad = df["k_ps2"] < 0
    assert bad.any() and st["n_invalid"] == bad.sum()
    assert (df.loc[bad, "status"] == "invalid").all() and df.loc[bad, "x_end"].isna().all()
    np.testing.assert_allclose(df.loc[~bad, "x_end"], np.cos(np.sqrt(df.loc[~bad, "k_ps2"])), atol=1e-7)


def test_batch_figures_add_and_drop_columns(tmp_path, monkeypatch):
    import dataclasses

    from motionsim import programs

    def batch_figures(out, params_rows):
        return {"apex_m": np.array([p.x0_m for p in params_rows]) * 2, "min_energy": None}

    ref = dataclasses.replace(programs.get("reference"), batch_figures=batch_figures)
    monkeypatch.setitem(programs._CACHE, "reference", ref)
    pl = plan("reference", params=["x0=1:3:1"], fixed=["t_end=1"])
    run_sweep(pl, tmp_path / "h.csv", progress=False)
    df = read_results(tmp_path / "h.csv")
    assert list(df["apex_m"]) == [2, 4, 6] and "min_energy" not in df


def test_runs_with_different_end_times_are_grouped(tmp_path):
    pl = plan("reference", params=["t_end=1:3:1"], fixed=["v0=2"])
    run_sweep(pl, tmp_path / "g.csv", progress=False)
    df = read_results(tmp_path / "g.csv")
    np.testing.assert_allclose(df["x_end"], 2 * df["t_end"], rtol=1e-12)


def test_runs_with_their_own_tables_run_in_one_batch_and_match_single_runs(tmp_path, monkeypatch):
    """A rocket's dry mass is in its table (mass at each motor row): every run of a dry-mass sweep
    has its own table.  They run in one batch, each reading its own, and give the single runs'
    answers (they used to run as one batch each, at half the sweep's speed)."""
    from motionsim.core import batch
    from motionsim.core.simulate import simulate

    calls = []
    real = batch.run_batch

    def counting(*a, **k):
        calls.append(len(a[1]))
        return real(*a, **k)

    monkeypatch.setattr(batch, "run_batch", counting)
    pl = plan("rocket", params=["dry-mass-kg=0.028:0.038:0.002"], fixed=["wind=3"])
    run_sweep(pl, tmp_path / "m.csv", progress=False)
    df = read_results(tmp_path / "m.csv")
    assert calls == [6] and len(df) == 6
    state = [v.name for v in pl.model.state_vars]
    for _, row in df.iterrows():
        one = simulate(pl.model, pl.base.replace(dry_mass_kg=row["dry_mass_kg"]), method=pl.spec.method, dt=pl.spec.dt)
        for v in state:
            assert row[f"{v}_end"] == pytest.approx(one.final[v], rel=1e-12, abs=1e-12), v
    assert df["apogee_m"].nunique() == 6  # (not monotonic: a model rocket has a best weight for height)


# ---------------------------------------------------------------- chunks, interrupt, resume


def _count_chunks(monkeypatch):
    calls = []
    real = engine.compute_chunk

    def counting(task):
        calls.append(task["index"])
        return real(task)

    monkeypatch.setattr(engine, "compute_chunk", counting)
    return calls


def test_interrupt_then_resume_computes_only_missing_chunks(tmp_path, monkeypatch):
    pytest.importorskip("pyarrow")  # .parquet files
    args = dict(params=["k=1:10:1", "c=0:0.4:0.1"], fixed=["x0=1", "t_end=2"], chunk_size=4)  # 50 runs, 13 chunks
    out = tmp_path / "r.parquet"
    calls = _count_chunks(monkeypatch)

    def stop_after_5(i, n_done):
        if n_done == 5:
            raise KeyboardInterrupt

    with pytest.raises(SweepInterrupted) as exc:
        run_sweep(plan(**args, program="reference"), out, progress=False, on_chunk=stop_after_5)
    assert exc.value.done == 5 and exc.value.total == 13
    parts = out.with_name(out.name + ".parts")
    files = sorted(p.name for p in parts.iterdir())
    assert files == ["chunk-%06d.parquet" % i for i in range(5)] + ["manifest.json"]  # whole chunks only
    assert not out.exists()
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
    assert len(calls) == 5

    # without --resume the unfinished sweep is not overwritten
    with pytest.raises(InputError, match="--resume"):
        run_sweep(plan(**args, program="reference"), out, progress=False)
    # another sweep cannot resume these parts
    with pytest.raises(InputError, match="hash"):
        run_sweep(plan("reference", params=["k=1:2:1"]), out, progress=False, resume=True)

    calls.clear()
    st = run_sweep(plan(**args, program="reference"), out, progress=False, resume=True)
    assert sorted(calls) == list(range(5, 13)) and st["skipped"] == 5 and len(st["computed"]) == 8
    assert not parts.exists()

    whole = tmp_path / "whole.parquet"
    run_sweep(plan(**args, program="reference"), whole, progress=False)
    pd.testing.assert_frame_equal(read_results(out), read_results(whole))


def test_resumed_monte_carlo_keeps_its_seed(tmp_path):
    pytest.importorskip("pyarrow")  # .parquet files
    args = dict(program="reference", samples=["k=uniform(1,2)"], n_samples=20, chunk_size=5, fixed=["x0=1", "t_end=1"])
    out = tmp_path / "mc.parquet"

    def stop(i, n_done):
        if n_done == 2:
            raise KeyboardInterrupt

    with pytest.raises(SweepInterrupted):
        run_sweep(plan(**args), out, progress=False, on_chunk=stop)  # no --seed: one is chosen and stored
    st = run_sweep(plan(**args), out, progress=False, resume=True)
    df = read_results(out)
    again = plan(**args, seed=st["seed"]).spec.rows(0, 20)
    np.testing.assert_array_equal(df["k_ps2"], again["k_ps2"])


def test_sigint_subprocess_then_resume(tmp_path):
    """A real Ctrl-C (SIGINT) to `motionsim sweep`: exit 130, whole chunks only, --resume finishes.

    Each chunk is one run of 10 million steps (~0.3 s), so that the sweep is still running when the
    signal comes (with 1 million a chunk, CI's sweep once finished first)."""
    out = tmp_path / "s.csv"
    parts = tmp_path / "s.csv.parts"
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    cmd = [sys.executable, "-m", "motionsim", "sweep", "reference", "--param", "k=1:12:1", "--set", "x0=1",
           "--set", "t_end=2000", "--dt", "0.0002", "--chunk-size", "1", "--out", str(out), "--no-progress"]
    # a terminal's Ctrl-C reaches a process whose SIGINT is at its default; a test run started in the
    # background (nohup, `&` in a script: SIGINT ignored, and inherited) must not change that
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.time() + 120
    while time.time() < deadline and proc.poll() is None:
        if parts.is_dir() and len([p for p in parts.iterdir() if p.name.startswith("chunk-")]) >= 2:
            break
        time.sleep(0.02)
    assert proc.poll() is None, proc.communicate()
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "--resume" in err and not out.exists()
    done = [p for p in parts.iterdir() if p.name.startswith("chunk-")]
    assert 2 <= len(done) < 12 and not [p for p in parts.iterdir() if p.name.endswith(".tmp")]
    res = subprocess.run(cmd + ["--resume", "--json"], env=env, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    import json

    info = json.loads(res.stdout)
    assert info["skipped"] == len(done) and info["computed"] == 12 - len(done) and info["rows"] == 12
    df = read_results(out)
    np.testing.assert_allclose(df["x_end"], np.cos(np.sqrt(df["k_ps2"]) * 2000), atol=1e-5)  # 10 million steps


# ---------------------------------------------------------------- CLI


def test_cli_sweep_and_errors(run_cli, tmp_path):
    out = tmp_path / "c.csv"
    rc, text, err = run_cli("sweep", "reference", "--param", "k=1:2:0.5", "--set", "x0=1", "--out", str(out))
    assert rc == 0, err
    assert "3 runs" in text and out.exists()
    rc, _, err = run_cli("sweep", "reference", "--param", "spring=1:2:1", "--out", str(tmp_path / "d.csv"))
    assert rc == 2 and "spring" in err and "Traceback" not in err
    rc, _, err = run_cli("sweep", "nosuch", "--param", "k=1:2:1", "--out", str(tmp_path / "d.csv"))
    assert rc == 2 and "reference" in err
    rc, _, err = run_cli("sweep", "reference", "--param", "k=1:2:1", "--out", str(tmp_path / "d.txt"))
    assert rc == 2 and ".parquet" in err
    rc, _, err = run_cli("sweep", "reference", "--sample", "k=uniform(1,2)", "--out", str(tmp_path / "d.csv"))
    assert rc == 2 and "--samples" in err


def test_real_program_names_resolve_like_its_cli():
    pl = plan("rocket", params=["angle=85:90:5"], samples=["wind=uniform(0,5)", "dry-mass=uniform(0.03,0.04)"],
              n_samples=3, seed=1)
    assert list(pl.spec.grids) == ["angle_deg"] and list(pl.spec.samples) == ["wind_mps", "dry_mass_kg"]
    assert pl.spec.method == "seed-pc2" and pl.spec.dt == 0.01  # the rocket program's own defaults
    with pytest.raises(InputError, match="angle"):
        plan("rocket", params=["angle=0:200:100"])  # out of the field's range, before running


@pytest.mark.parametrize("name", ["lander", "jump", "suspension", "quarter_car", "half_car", "rocket", "boat",
                                  "reference"])
def test_every_program_sweeps_with_its_own_numerics(name):
    """The registry's programs, each with its default method and step (the contract's, not a CLI's)."""
    from motionsim import programs

    prog = programs.get(name)
    pl = plan(name)
    assert pl.program is prog and pl.spec.method == prog.default_method
    if prog.default_dt is not None:
        assert pl.spec.dt == prog.default_dt
    else:  # the program picks its step from the parameters: the sweep takes what its run of the base picks
        assert pl.spec.dt == prog.run(prog.params()).meta["dt"]
    assert set(programs.REGISTRY) == {"lander", "jump", "suspension", "quarter_car", "half_car", "rocket", "boat",
                                      "reference"}


def test_rocket_sweep_columns_are_the_cli_json_figures(tmp_path):
    """`motionsim sweep rocket` names its figures as `motionsim rocket --json` does, right after status,
    with the same values as single runs of the same parameters (same model, method and step)."""
    from motionsim.models import rocket as R

    pl = plan("rocket", params=["angle=85:90:5", "wind=0:3:3"])
    run_sweep(pl, tmp_path / "r.csv", progress=False)
    df = read_results(tmp_path / "r.csv")
    keys = ["apogee_m", "apogee_time_s", "max_speed_mps", "max_accel_mps2", "rod_clear_speed_mps",
            "burnout_time_s", "range_at_apogee_m", "landing_range_m", "flight_time_s"]
    assert list(df.columns[:3 + len(keys)]) == ["angle_deg", "wind_mps", "status"] + keys
    assert len(df) == 4
    for _, row in df.iterrows():
        s = R.run(R.RocketParams(angle_deg=row["angle_deg"], wind_mps=row["wind_mps"])).summary
        for k in keys:
            assert row[k] == pytest.approx(s[k], rel=1e-9, abs=1e-9), k
    assert (df["landing_range_m"][df["wind_mps"] == 3] > 30).all()  # the wind carries it: a real difference


def test_trajectories_of_chosen_runs_end_on_the_sweeps_final_states(run_cli, tmp_path):
    """--trajectories stores some runs whole: their last rows are the sweep's final states, and the
    steps follow the closed form of the oscillator."""
    pytest.importorskip("pyarrow")  # .parquet files
    out = tmp_path / "osc.parquet"
    rc, text, err = run_cli("sweep", "reference", "--param", "k=0.5:4:0.5", "--set", "x0=1", "--set", "t-end=3",
                            "--chunk-size", "3", "--trajectories", "0,5-6", "--out", str(out))
    assert rc == 0, err
    traj_path = tmp_path / "osc.trajectories.parquet"
    assert "3 runs stored whole" in text and traj_path.exists()
    df = read_results(out)
    tr = pd.read_parquet(traj_path)
    assert list(tr.columns[:2]) == ["run", "t"] and sorted(tr["run"].unique()) == [0, 5, 6]
    for i in (0, 5, 6):
        one = tr[tr["run"] == i]
        assert len(one) == df.loc[i, "steps"] + 1
        assert one["x"].iloc[-1] == df.loc[i, "x_end"] and one["v"].iloc[-1] == df.loc[i, "v_end"]
        w = math.sqrt(df.loc[i, "k_ps2"])
        np.testing.assert_allclose(one["x"], np.cos(w * one["t"]), atol=1e-7)
    rc, _, err = run_cli("sweep", "reference", "--param", "k=1:2:0.5", "--trajectories", "3",
                         "--out", str(tmp_path / "e.csv"))
    assert rc == 2 and "--trajectories" in err and "0 to 2" in err and "Traceback" not in err
    assert not (tmp_path / "e.csv").exists()
    rc, _, err = run_cli("sweep", "reference", "--param", "k=1:2:0.5", "--trajectories", "a,b",
                         "--out", str(tmp_path / "e.csv"))
    assert rc == 2 and "run numbers" in err


def test_trajectories_of_a_monte_carlo_use_its_draws(tmp_path):
    from motionsim.sweep import run_trajectories

    pl = plan("reference", samples=["k=uniform(1,4)"], n_samples=20, seed=3, fixed=["x0=1", "t-end=2"], chunk_size=7)
    run_sweep(pl, tmp_path / "mc.csv", progress=False)
    df = read_results(tmp_path / "mc.csv")
    tr = run_trajectories(pl, [2, 15])
    for i in (2, 15):
        one = tr[tr["run"] == i]
        assert one["x"].iloc[-1] == pytest.approx(df.loc[i, "x_end"], abs=1e-12)
        assert one["x"].iloc[-1] == pytest.approx(math.cos(math.sqrt(df.loc[i, "k_ps2"]) * 2.0), abs=1e-6)
