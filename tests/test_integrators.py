"""Order of convergence of every integrator on problems with closed-form solutions."""

import math
from pathlib import Path

import numpy as np
import pytest

from motionsim import simulate
from motionsim.core.methods import METHODS
from motionsim.models.reference import MODEL, ReferenceParams

# (method, expected order)
ORDERS = {
    "euler": 1, "semi-implicit-euler": 1, "heun": 2, "seed-pc2": 2, "rk4": 4,
    "seed-abm4-rk4start": 4,
}

T = 2.0


def oscillator():
    # x'' = -x, x(0)=1, v(0)=0 -> x = cos t
    return ReferenceParams(k_ps2=1.0, x0_m=1.0, v0_mps=0.0, t_end_s=T), lambda t: math.cos(t)


def decay():
    # v' = -0.7 v, v(0)=2 -> v = 2 exp(-0.7 t); x = x0 + 2/0.7 (1 - exp(-0.7 t))
    return ReferenceParams(c_ps=0.7, x0_m=0.0, v0_mps=2.0, t_end_s=T), lambda t: 2 / 0.7 * (1 - math.exp(-0.7 * t))


def free_fall_thrust():
    # x'' = F/m - g = 3.2, x = 100 - 5 t + 1.6 t^2
    return ReferenceParams(accel_mps2=3.2, x0_m=100.0, v0_mps=-5.0, t_end_s=T), lambda t: 100 - 5 * t + 1.6 * t * t


PROBLEMS = {"oscillator": oscillator, "decay": decay, "free-fall-thrust": free_fall_thrust}


def error_at(method, problem, dt):
    prm, exact = PROBLEMS[problem]()
    r = simulate(MODEL, prm, method=method, dt=dt)
    assert abs(r.t[-1] - T) < 1e-12
    return abs(r.final["x"] - exact(T))


def measured_order(method, problem, dts):
    errs = [error_at(method, problem, h) for h in dts]
    return math.log2(errs[-2] / errs[-1]), errs


@pytest.mark.parametrize("method", ORDERS)
@pytest.mark.parametrize("problem", PROBLEMS)
def test_order_of_convergence(method, problem):
    expected = ORDERS[method]
    dts = [0.05, 0.025, 0.0125] if expected == 4 else [0.02, 0.01, 0.005]
    errs = [error_at(method, problem, h) for h in dts]
    if problem == "free-fall-thrust" and expected >= 2:
        # a constant acceleration is integrated exactly by every method of order >= 2
        assert max(errs) < 1e-10
        return
    p = math.log2(errs[-2] / errs[-1])
    print(f"{method} on {problem}: errors {errs}, observed order {p:.3f}")
    assert abs(p - expected) <= 0.2, (method, problem, p, errs)


def test_abm4_copied_history_start_costs_order():
    """Listing 2 starts ABM4 from copied history; that start converges at a lower order."""
    p_copy, _ = measured_order("seed-abm4", "oscillator", [0.1, 0.05, 0.025])
    p_rk4, _ = measured_order("seed-abm4-rk4start", "oscillator", [0.1, 0.05, 0.025])
    assert p_rk4 > 3.8
    assert p_copy < 3.0


def test_dopri5_is_accurate():
    prm, exact = oscillator()
    r = simulate(MODEL, prm.replace(t_end_s=20.0), method="dopri5", dt=0.1, rtol=1e-10, atol=1e-12)
    assert abs(r.final["x"] - math.cos(20.0)) < 1e-8
    assert r.meta["steps"] < 2000


def energy(r):
    return 0.5 * r["v"] ** 2 + 0.5 * 4.0 * r["x"] ** 2


def test_seed_pc2_keeps_oscillator_energy_bounded_where_heun_grows():
    """SEED-NOTES: correcting position with the corrected speed is neutrally stable."""
    dt = 0.1  # omega = 2 rad/s, omega * dt = 0.2
    prm = ReferenceParams(k_ps2=4.0, x0_m=0.5, t_end_s=10_000 * dt)
    seed = simulate(MODEL, prm, method="seed-pc2", dt=dt)
    heun = simulate(MODEL, prm, method="heun", dt=dt)
    assert len(seed) == 10_001
    e_seed = energy(seed)
    e_heun = energy(heun)
    print(f"energy after 10000 steps: seed-pc2 {e_seed[-1]:.4f}, heun {e_heun[-1]:.4f} (start 0.5)")
    e0 = e_seed[0]
    assert e_seed.max() < e0 * 1.05 and e_seed.min() > e0 * 0.95
    assert abs(e_seed[-1000:].mean() / e_seed[:1000].mean() - 1) < 0.01
    assert e_heun[-1] > e0 * 10


def test_every_method_is_listed_with_an_order():
    for m in METHODS.values():
        assert m.order >= 1 and m.description


def test_lander_worked_example_semi_implicit_euler():
    """Part 1: 1000 kg, 10 000 N, g 1.62, dt 0.1: speed -100 -> -99.162, altitude 10 000 -> 9990.0838."""
    prm = ReferenceParams(accel_mps2=10_000 / 1000 - 1.62, x0_m=10_000.0, v0_mps=-100.0, t_end_s=0.1)
    r = simulate(MODEL, prm, method="semi-implicit-euler", dt=0.1)
    assert r.final["v"] == pytest.approx(-99.162, abs=1e-9)
    assert r.final["x"] == pytest.approx(9990.0838, abs=1e-9)
    # horizontal: -10 m/s with +5000 N on 1000 kg -> -9.5 m/s, 100 -> 99.05 m
    h = simulate(MODEL, ReferenceParams(accel_mps2=5.0, x0_m=100.0, v0_mps=-10.0, t_end_s=0.1), method="semi-implicit-euler", dt=0.1)
    assert h.final["v"] == pytest.approx(-9.5, abs=1e-12)
    assert h.final["x"] == pytest.approx(99.05, abs=1e-12)


def test_free_fall_event_located_inside_the_step():
    """Free fall from 100 m, RK4 (exact here), dt 0.01: contact time and speed within 1e-6."""
    g = 9.8
    r = simulate(MODEL, ReferenceParams(accel_mps2=-g, x0_m=100.0, ground_m=0.0, t_end_s=10.0), method="rk4", dt=0.01)
    ev = r.event("ground")
    t_exact = math.sqrt(2 * 100 / g)
    assert ev is not None
    assert abs(ev.t - t_exact) < 1e-6
    assert abs(ev.state["v"] + g * t_exact) < 1e-6
    # the crossing is not at a sample: t_exact is not a multiple of 0.01
    assert abs(round(t_exact / 0.01) * 0.01 - t_exact) > 1e-4
    assert r.t[-1] == pytest.approx(ev.t)
    assert r.meta["status"] == "stopped by an end condition"


def test_results_carry_units_method_and_step(tmp_path):
    r = simulate(MODEL, ReferenceParams(k_ps2=1.0, x0_m=1.0, t_end_s=1.0), method="seed-pc2", dt=0.05)
    assert r.units["x"] == "m" and r.units["v"] == "m/s"
    assert r.meta["method"] == "seed-pc2" and r.meta["dt"] == 0.05
    df = r.to_dataframe()
    assert list(df.columns[:3]) == ["t", "x", "v"] and len(df) == 21
    r.save(tmp_path / "r.csv")
    lines = (tmp_path / "r.csv").read_text().splitlines()
    assert lines[0] == "t_s,x_m,v_m/s,energy_J/kg" and len(lines) == 22
    r.save(tmp_path / "r.json")
    r.plot(path=tmp_path / "r.png")
    assert (tmp_path / "r.png").stat().st_size > 1000


def test_nonfinite_run_stops_with_time_and_advice():
    from motionsim.core.errors import SimulationError

    from motionsim.core.errors import InputError

    # a stiff spring (omega = 100 rad/s) with explicit Euler at omega dt = 0.5, the longest step allowed:
    # the energy grows 25 % a step and the run blows up
    with pytest.raises(SimulationError) as exc:
        simulate(MODEL, ReferenceParams(k_ps2=1e4, x0_m=1.0, t_end_s=1e4), method="euler", dt=0.005)
    msg = str(exc.value)
    assert "non-finite" in msg and "t = " in msg and "step" in msg
    # at dt = 0.1 s (omega dt = 10) it is refused before it runs
    with pytest.raises(InputError, match="at most 0.005 s"):
        simulate(MODEL, ReferenceParams(k_ps2=1e4, x0_m=1.0, t_end_s=1e6), method="euler", dt=0.1)


def test_batch_matches_single_runs():
    from motionsim.core.batch import run_batch

    ks = np.array([0.5, 1.0, 2.0, 4.0])
    prms = [ReferenceParams(k_ps2=k, x0_m=1.0, t_end_s=3.0) for k in ks]
    packs = [MODEL.pack(p) for p in prms]
    out = run_batch(MODEL, np.array([pk.p for pk in packs]), np.array([pk.y0 for pk in packs]), packs[0].tab,
                    t1=3.0, method="rk4", dt=0.01)
    for i, prm in enumerate(prms):
        single = simulate(MODEL, prm, method="rk4", dt=0.01)
        assert out["y_end"][i, 0] == pytest.approx(single.final["x"], abs=1e-12)
    assert (out["status"] == 0).all()


@pytest.mark.parametrize("method", list(METHODS))
def test_a_batch_compiled_for_its_method_gives_the_single_runs_numbers_bit_for_bit(method):
    """run_batch compiles the driver with the method's kind a constant (core.batch.batch_for), the
    single run with it a run-time value: the same steps, so the same numbers to the last bit, for
    every method (each kind's code compiled separately; an event ends the runs)."""
    from motionsim.core import batch

    prms = [ReferenceParams(k_ps2=k, c_ps=0.3, x0_m=1.0, v0_mps=0.5, ground_m=-0.2, t_end_s=4.0) for k in (0.7, 2.0, 5.0)]
    packs = [MODEL.pack(p) for p in prms]
    dt = 0.05 if METHODS[method].adaptive else 0.01
    P, Y0 = np.array([pk.p for pk in packs]), np.array([pk.y0 for pk in packs])
    out = batch.run_batch(MODEL, P, Y0, packs[0].tab, t1=4.0, method=method, dt=dt)
    kept = len(batch._COMPILED)
    again = batch.run_batch(MODEL, P[:2], Y0[:2], packs[0].tab, t1=4.0, method=method, dt=dt)
    assert len(batch._COMPILED) == kept and np.array_equal(again["y_end"], out["y_end"][:2])  # (its code kept)
    assert (out["status"] == 1).all()  # (the ground event ended each run)
    for i, prm in enumerate(prms):
        single = simulate(MODEL, prm, method=method, dt=dt)
        assert out["t_end"][i] == single.t[-1] and out["steps"][i] == single.t.size - 1
        assert [out["y_end"][i, j] for j in range(2)] == [single.final["x"], single.final["v"]]


def test_a_batch_computes_every_run_once_into_its_own_row_whatever_the_threads():
    """The batch's workers (one a thread) take runs from a shared counter, a few at a time: each
    run must be computed once, into its row, whatever the number of runs (not a multiple of the
    runs a claim takes), one thread or all, and a parallel chunk size the caller set (it would put
    every worker on one thread: run_batch sets numba's back to its default for the call)."""
    import numba

    from motionsim.core.batch import run_batch

    prms = [ReferenceParams(k_ps2=k, x0_m=1.0, v0_mps=0.1 * i, t_end_s=3.0) for i, k in enumerate(np.linspace(0.5, 4.0, 67))]
    packs = [MODEL.pack(p) for p in prms]
    P, Y0 = np.array([pk.p for pk in packs]), np.array([pk.y0 for pk in packs])

    def batch(rows):
        return run_batch(MODEL, P[rows], Y0[rows], packs[0].tab, t1=3.0, method="rk4", dt=0.01)

    one_by_one = [batch(slice(i, i + 1)) for i in range(len(prms))]
    expect = {k: np.concatenate([o[k] for o in one_by_one]) for k in ("status", "t_end", "y_end", "steps")}
    assert np.array_equal(expect["steps"], np.full(len(prms), 300)) and (expect["status"] == 0).all()
    single = simulate(MODEL, prms[40], method="rk4", dt=0.01)
    assert expect["y_end"][40, 0] == pytest.approx(single.final["x"], abs=1e-12)
    threads, chunk = numba.get_num_threads(), numba.get_parallel_chunksize()
    try:
        for n_threads in sorted({1, numba.config.NUMBA_NUM_THREADS}):
            for users_chunk in (0, 16):
                numba.set_num_threads(n_threads)
                numba.set_parallel_chunksize(users_chunk)
                for n in (1, 7, 67):
                    out = batch(slice(0, n))
                    assert numba.get_parallel_chunksize() == users_chunk  # the caller's, restored
                    for k, v in expect.items():
                        assert np.array_equal(out[k], v[:n]), (n_threads, users_chunk, n, k)
    finally:
        numba.set_num_threads(threads)
        numba.set_parallel_chunksize(chunk)
    # the kernel itself takes no workers as one, and no runs a claim as one (0 would claim nothing,
    # for ever: without that guard this test does not end)
    import types

    real = MODEL.kernels()
    for workers, per_claim in ((0, 1), (1, 0)):

        class Given(type(MODEL)):
            def kernels(self, w=workers, c=per_claim):
                return types.SimpleNamespace(batch=lambda *a: real.batch(*a[:-2], w, c))

        out = run_batch(Given(), P[:7], Y0[:7], packs[0].tab, t1=3.0, method="rk4", dt=0.01)
        for k, v in expect.items():
            assert np.array_equal(out[k], v[:7]), (workers, per_claim, k)


def test_a_batch_of_a_model_without_events_reports_no_event_times_rather_than_leftover_memory(monkeypatch):
    """The kernel writes each of the model's events into its column; a model without any (the single
    car) gets one column all the same, which the kernel did not write: it held whatever the memory
    held (4.7e-310 ...), returned as the runs' event times.  The reference model without its event
    (a small driver to compile), its outputs poisoned first so that unwritten memory cannot pass as NaN."""
    import motionsim.core.batch as batch_mod

    class NoEvents(type(MODEL)):
        events = ()

    class Poisoned:  # numpy, with np.empty giving memory that holds 7.0
        def __getattr__(self, name):
            return getattr(np, name)

        @staticmethod
        def empty(shape, dtype=float):
            return np.full(shape, 7, dtype)

    model = NoEvents()
    ev_dir, ev_term = model.event_spec
    assert ev_dir.size == 1  # (the one placeholder column)
    pk = model.pack(ReferenceParams())
    monkeypatch.setattr(batch_mod, "np", Poisoned())
    out = batch_mod.run_batch(model, np.array([pk.p] * 5), np.array([pk.y0] * 5), pk.tab, t1=1.0, method="rk4", dt=0.1)
    assert out["ev_t"].shape == (5, 1) and np.isnan(out["ev_t"]).all() and np.isnan(out["ev_y"]).all()


def test_step_too_long_for_fastest_mode_warns_with_safe_step():
    from motionsim.core.stability import step_warning

    class Stiff(type(MODEL)):
        def fastest_mode(self, prm):
            return prm.k_ps2 ** 0.5

    model = Stiff()
    # Heun at omega dt = 0.75: past its accuracy limit (0.5), inside the step refused (1.0, core/checks.py)
    r = simulate(model, ReferenceParams(k_ps2=2500.0, x0_m=0.01, t_end_s=0.2), method="heun", dt=0.015)
    assert r.meta["warnings"] and "use dt <=" in r.meta["warnings"][0]
    assert "warnings" in r.summary
    ok = simulate(model, ReferenceParams(k_ps2=2500.0, x0_m=0.01, t_end_s=0.2), method="heun", dt=0.005)
    assert not ok.meta["warnings"]
    # the safe step the warning names is indeed stable
    assert step_warning("rk4", 50.0, 0.02) is None
    assert step_warning("rk4", 50.0, 0.1) is not None


def test_json_output_survives_objects_in_metadata(tmp_path):
    """Found by the CLI fuzz: a model that keeps a dataclass or array in its notes still writes JSON."""
    import dataclasses
    import json

    @dataclasses.dataclass
    class Course:
        length: float

    r = simulate(MODEL, ReferenceParams(k_ps2=1.0, x0_m=1.0, t_end_s=0.1), method="rk4", dt=0.05)
    r.meta["course"] = Course(3.0)
    r.meta["array"] = np.arange(3.0)
    r.meta["other"] = object()
    r.save(tmp_path / "r.json")
    d = json.loads((tmp_path / "r.json").read_text())
    assert d["meta"]["course"] == {"length": 3.0} and d["meta"]["array"] == [0.0, 1.0, 2.0]
    assert isinstance(d["meta"]["other"], str)


def test_dopri5_reuses_its_last_stage_and_gives_the_same_answer():
    """Dormand-Prince's last stage is f(t + h, y1): the driver reuses it as the next step's first
    (6 evaluations a step, not 7).  The same tableau with a dummy 8th stage of weight 0 (which
    turns the reuse off) gives the same run to the last bit, so the reuse changes no result."""
    from dataclasses import replace

    from motionsim.core.arithmetic import Arithmetic
    from motionsim.core.methods import DOPRI5

    padded = replace(DOPRI5, name="dopri5-padded", a=DOPRI5.a + ((0.0,) * 7,), b=DOPRI5.b + (0.0,),
                     c=DOPRI5.c + (0.5,), b_err=DOPRI5.b_err + (0.0,))
    prm, _ = oscillator()
    r1 = simulate(MODEL, prm, method="dopri5", dt=0.01, t1=5.0, rtol=1e-8, atol=1e-11)
    r2 = simulate(MODEL, prm, method=padded, dt=0.01, t1=5.0, rtol=1e-8, atol=1e-11)
    assert r1.meta["steps"] == r2.meta["steps"] > 10
    for col in r1.columns:
        assert np.array_equal(r1[col], r2[col]), col

    # count the model's evaluations in the (interpreted, same source) driver
    ar = Arithmetic(53)
    kern = ar.kernels(MODEL)
    g = kern.drive.__globals__
    calls = []
    deriv = g["DERIV"]

    def counting(*args):
        calls.append(1)
        return deriv(*args)

    g["DERIV"] = counting
    try:
        for method, per_step in ((DOPRI5, 6), (padded, 8)):
            calls.clear()
            r = simulate(MODEL, prm, method=method, dt=0.01, t1=2.0, rtol=1e-9, atol=1e-12, arithmetic=ar)
            assert r.meta["steps"] > 10
            tried, rest = divmod(len(calls) - 1, per_step)  # 1: f(t0, y0); a rejected step costs as much
            assert rest == 0 and r.meta["steps"] <= tried <= r.meta["steps"] + 3, (method.name, len(calls), r.meta["steps"])
    finally:
        g["DERIV"] = deriv


def test_a_run_without_outputs_has_the_same_states_and_events():
    """outputs=False stores the states only, and the driver then skips the model's outputs."""
    from motionsim.models import boat

    prm = boat.BoatParams(height_m=0.14, period_s=1.2, t_end_s=10.0, hydrodynamics="none")  # bottles leave the water
    full = simulate(boat.MODEL, prm, method="seed-pc2", dt=0.01)
    bare = simulate(boat.MODEL, prm, method="seed-pc2", dt=0.01, outputs=False)
    states = [v.name for v in boat.MODEL.state_vars]
    assert set(bare.columns) == set(states) and set(full.columns) > set(states)
    for name in states:
        assert np.array_equal(full[name], bare[name])
    assert [(e.name, e.t) for e in bare.events] == [(e.name, e.t) for e in full.events]
    assert len(full.events) > 2
    assert full.summary and bare.summary.get("method") == "seed-pc2"


def test_an_adaptive_method_chooses_its_first_step_when_dt_is_none():
    """dt=None: the first step comes from the derivatives (Hairer, Norsett and Wanner's rule), so a
    smooth problem takes few steps whatever its time scale; the answer is as accurate."""
    from motionsim.core.errors import InputError

    prm, exact = oscillator()
    chosen = simulate(MODEL, prm, method="dopri5", dt=None, rtol=1e-9, atol=1e-12)
    tiny = simulate(MODEL, prm, method="dopri5", dt=1e-7, rtol=1e-9, atol=1e-12)
    assert abs(chosen.final["x"] - exact(T)) < 1e-8
    # the rule gives 0.001 here: 100 x the step over which an Euler step changes the tolerance-scaled
    # state by 1 % (the speed starts at 0, so atol scales it), below (0.01 / |f'|)^(1/5)
    assert chosen.t[1] - chosen.t[0] == pytest.approx(1e-3, rel=0.01)
    assert chosen.meta["dt"] == chosen.t[1] - chosen.t[0]  # the run's dt: the first step taken
    assert chosen.meta["steps"] < tiny.meta["steps"]
    # constant acceleration: a quadratic, exact for dopri5 at any step
    prm, exact = free_fall_thrust()
    r = simulate(MODEL, prm.replace(t_end_s=50.0), method="dopri5", dt=None, rtol=1e-6, atol=1e-9)
    assert abs(r.final["x"] - exact(50.0)) < 1e-9 * exact(50.0)
    assert r.meta["steps"] <= 8
    with pytest.raises(InputError) as e:
        simulate(MODEL, prm, method="rk4", dt=None)
    assert e.value.field == "dt"


def test_a_runner_repeats_runs_and_equals_simulate():
    """core.simulate.Runner: the driver's buffers and arguments prepared once; each call is a run."""
    from motionsim.core.simulate import Runner
    from motionsim.core.status import Status

    prm, _ = free_fall_thrust()
    prm = prm.replace(accel_mps2=-3.0, t_end_s=30.0, ground_m=0.0)  # falls to the ground: a terminal event
    ref = simulate(MODEL, prm, method="rk4", dt=0.01, outputs=False)
    run = Runner(MODEL, "rk4", outputs=False, cap=4000)
    pk = MODEL.pack(prm)
    for _ in range(2):
        status, n, n_ev, t_end, steps = run(pk, 30.0, 0.01)
        assert status == Status.EVENT and t_end == ref.t[-1] and steps == ref.meta["steps"]
        assert np.array_equal(run.ts[:n], ref.t) and np.array_equal(run.ys[:n, 0], ref["x"])
        assert [(MODEL.events[run.ev_k[e]].name, run.ev_t[e]) for e in range(n_ev)] == \
            [(e.name, e.t) for e in ref.events]
    status, n, *_ = run(MODEL.pack(prm.replace(x0_m=50.0)), 30.0, 0.01)  # the next run overwrites the views
    assert run.ys[0, 0] == 50.0 and n < len(ref.t)
    small = Runner(MODEL, "rk4", outputs=False, cap=10)
    assert small(pk, 30.0, 0.01)[0] == Status.FULL  # simulate grows the storage and runs again
    # an adaptive method: its tableau, error weights and events come from the runner's packed arrays
    ref5 = simulate(MODEL, prm, method="dopri5", dt=None, rtol=1e-6, atol=1e-9, outputs=False)
    run5 = Runner(MODEL, "dopri5", outputs=False, cap=4000)
    status, n, n_ev, t_end, steps = run5(pk, 30.0, 0.0, 1e-6, 1e-9)
    assert status == Status.EVENT and steps == ref5.meta["steps"] < 40
    # a quadratic (x = 100 - 5 t - 1.5 t^2): dopri5 is exact to rounding, the ground is hit at 20/3 s
    assert abs(t_end - 20 / 3) < 1e-9
    assert np.allclose(run5.ys[:n, 0], 100 - 5 * run5.ts[:n] - 1.5 * run5.ts[:n] ** 2, rtol=0, atol=1e-9)
    assert np.array_equal(run5.ts[:n], ref5.t) and np.array_equal(run5.ys[:n], np.column_stack([ref5["x"], ref5["v"]]))


def test_a_runner_s_run_of_no_length_returns_the_start_whatever_the_method():
    """Was a ZeroDivisionError from the first-step rule (the step over a span of 0 s) when an
    adaptive run was asked to end where it starts with its first step to be chosen."""
    from motionsim.core.simulate import Runner
    from motionsim.core.status import Status

    prm, _ = free_fall_thrust()
    pk = MODEL.pack(prm)
    for method, dt in (("dopri5", 0.0), ("dopri5", 0.01), ("rk4", 0.01)):
        run = Runner(MODEL, method, outputs=False, cap=10)
        status, n, n_ev, t_end, steps = run(pk, pk.t0, dt, 1e-6, 1e-9)
        assert (status, n, n_ev, t_end, steps) == (Status.DONE, 1, 0, pk.t0, 0), method
        assert np.array_equal(run.ys[0], pk.y0)


def test_packed_arrays_are_contiguous_floats_whatever_they_were_given_as():
    """Packed holds what the compiled driver takes (one signature: nothing compiles again for an int
    or strided array, and a Runner passes them on unchecked)."""
    from motionsim.core.model import Packed

    pk = Packed(p=[1, 2, 3], tab=np.arange(12).reshape(3, 4)[:, ::2], y0=(0, 5))
    for a in (pk.p, pk.tab, pk.y0):
        assert a.dtype == np.float64 and a.flags.c_contiguous
    assert pk.tab.tolist() == [[0.0, 2.0], [4.0, 6.0], [8.0, 10.0]] and pk.y0.tolist() == [0.0, 5.0]


def test_packed_converts_what_is_assigned_later_and_refuses_another_rank():
    """A Runner's compiled driver reads a Packed's arrays unchecked (by address, through the Packed's
    header), so Packed keeps them of the one signature after construction too: models assign y0
    (and the classic suspension tab) after packing."""
    from motionsim.core.model import Packed

    pk = Packed(p=[1.0], tab=np.zeros((2, 2)), y0=[0.0, 0.0])
    pk.y0 = (3, 4)  # ints in a tuple
    pk.tab = np.arange(12).reshape(3, 4)[:, ::2]  # ints, strided
    assert pk.y0.dtype == np.float64 and pk.y0.flags.c_contiguous and pk.y0.tolist() == [3.0, 4.0]
    assert pk.tab.dtype == np.float64 and pk.tab.flags.c_contiguous and pk.tab[2, 1] == 10.0
    given = np.array([5.0, 6.0])
    pk.y0 = given
    assert pk.y0 is given  # already so: not copied (a model may fill it in place afterwards)
    for name, bad in (("y0", np.zeros((2, 1))), ("p", np.zeros((1, 1))), ("tab", np.zeros(4))):
        with pytest.raises(ValueError, match=f"Packed.{name} must be an array of rank"):
            setattr(pk, name, bad)
    with pytest.raises(ValueError, match="Packed.tab must be an array of rank 2"):
        Packed(p=[1.0], tab=[1.0, 2.0], y0=[0.0])


def test_a_runner_takes_ints_and_numpy_numbers_and_gives_the_float_run():
    """The Runner calls run_at()'s compiled code for its one signature directly (no dispatch):
    numbers of other types are converted by the call, and compile nothing more."""
    from motionsim.core.simulate import Runner

    prm, _ = free_fall_thrust()
    prm = prm.replace(accel_mps2=-3.0, t_end_s=30.0, ground_m=0.0)
    pk = MODEL.pack(prm)
    run = Runner(MODEL, "dopri5", outputs=False, cap=4000)
    ref = run(pk, 30.0, 0.0, 1e-6, 1e-9)
    ys = run.ys[: ref[1]].copy()
    pk.t0 = 0  # an int start
    for args in ((30, 0, 1e-6, 1e-9), (np.float64(30.0), np.int64(0), np.float64(1e-6), 1e-9)):
        assert run(pk, *args)[:4] == ref[:4] and np.array_equal(run.ys[: ref[1]], ys)
    assert len(run.kern.run_at.signatures) == 1
    # run() given the arrays themselves (what run_at reads through the headers) runs the same
    assert MODEL.kernels().run(pk.y0, pk.p, pk.tab, run._ws, run._wsi, 0.0, 30.0, 0.0, 1e-6, 1e-9, math.inf) == ref


def test_a_runner_reads_a_packed_s_arrays_as_they_are_now_and_in_its_copies():
    """run_at() reads the arrays through the Packed's header of addresses: the header follows an
    assigned array and the contents changed in place; a pickled or copied Packed has a header of
    its own arrays (an address pickled would point into another process's memory)."""
    import copy
    import pickle

    from motionsim.core.simulate import Runner

    prm, _ = free_fall_thrust()
    prm = prm.replace(accel_mps2=-3.0, t_end_s=30.0, ground_m=-1e9)  # no ground: the end state is x(30)
    run = Runner(MODEL, "rk4", outputs=False, cap=4000)

    def end(pk):
        status, n, *_ = run(pk, 5.0, 0.01)
        return run.ys[n - 1, :2].copy()

    pk = MODEL.pack(prm)
    x5 = end(pk)
    assert np.allclose(x5, [prm.x0_m + prm.v0_mps * 5 - 1.5 * 25, prm.v0_mps - 3.0 * 5], atol=1e-9)  # x = x0 + v0 t - 1.5 t^2
    pk.y0 = pk.y0 + [10.0, 0.0]  # a new array: the header is rebuilt
    assert np.allclose(end(pk), x5 + [10.0, 0.0], atol=1e-9)
    pk.y0[1] += 2.0  # in place: the same memory
    assert np.allclose(end(pk), x5 + [20.0, 2.0], atol=1e-9)
    for twin in (pickle.loads(pickle.dumps(pk)), copy.copy(pk), copy.deepcopy(pk)):
        assert twin.at != pk.at and np.array_equal(end(twin), end(pk))
    deep = copy.deepcopy(pk)
    deep.y0[0] = 0.0  # its own arrays: the original is untouched
    assert not np.array_equal(end(deep), end(pk))
    gone = pickle.loads(pickle.dumps(pk))
    del pk  # the twin's header points at the twin's arrays, not the original's
    assert np.allclose(end(gone), x5 + [20.0, 2.0], atol=1e-9)


def test_a_stage_that_uses_only_the_stage_before_it_gives_the_full_sum_to_the_last_bit():
    """Euler, Heun and the classic RK4 have bidiagonal tableaux (each stage uses only the stage
    before it): the driver then forms a stage's state from that stage alone, and RK4 on a model
    that asks for it (Model.fast_rk4: the suspension) gets a four-stage loop of its own.  The full
    sum over the tableau's row, zeros included (the interpreted driver, with the shortcuts turned
    off), gives the same run to the last bit: on the car over the seed's bump, whose road input
    depends on the time of each stage."""
    from motionsim.core.arithmetic import Arithmetic
    from motionsim.core.methods import get_method
    from motionsim.models import suspension

    ar = Arithmetic(53)
    g = ar.kernels(suspension.MODEL).drive.__globals__
    bidiagonal = g["bidiagonal"]
    assert suspension.MODEL.fast_rk4 and g["FAST_RK4"]
    assert [bidiagonal(get_method(m).tableau_arrays()[0]) for m in ("euler", "heun", "rk4", "dopri5")] == [
        True, True, True, False]
    prm = suspension.SuspensionParams()
    for method in ("heun", "rk4"):
        fast = simulate(suspension.MODEL, prm, method=method, dt=0.005, t1=1.5)  # compiled: the shortcut
        g["bidiagonal"] = lambda A: False
        try:
            full = simulate(suspension.MODEL, prm, method=method, dt=0.005, t1=1.5, arithmetic=ar)
        finally:
            g["bidiagonal"] = bidiagonal
        assert fast.meta["steps"] == full.meta["steps"] == 300
        assert np.ptp(fast["z"]) > 0.1  # the bump is felt
        for col in fast.columns:
            assert np.array_equal(fast[col], full[col]), (method, col)


def test_a_dopri5_step_equals_the_textbook_sums_to_the_last_bit():
    """The driver sums an explicit Runge-Kutta stage over the stages outside and the state inside.
    Each state's terms must still be added in the tableau's order, starting from zero, as the
    textbook sum per state is: the compiled dopri5 run of the car over the seed's bump (its road
    input depends on each stage's time), at a fixed step (rtol 0), against that sum written out
    here in Python, step by step, with the model's own derivative (its Python function)."""
    from motionsim.core.methods import get_method
    from motionsim.core.simulate import Runner
    from motionsim.models import suspension

    model = suspension.MODEL
    A, b, c, berr = get_method("dopri5").tableau_arrays()
    pk = model.pack(suspension.SuspensionParams())
    n_pos, n = model.n_pos, model.n_pos + model.n_vel

    def f(t, y):
        a = np.zeros(model.n_vel)
        suspension.deriv.py_func(t, y, pk.p, pk.tab, a)
        return [float(v) for v in y[n_pos:]] + [float(v) for v in a]

    h = 0.0137
    run = Runner(model, "dopri5", outputs=False, cap=200)
    t1 = pk.t0 + 110 * h  # 1.5 s: over the bump
    status, n_stored, _, _, steps = run(pk, t1, h, rtol=0.0)
    assert status == 0 and steps == 110 and n_stored == 111
    ts, ys = run.ts[:n_stored], run.ys[:n_stored]
    for k in range(steps):
        t, y = float(ts[k]), ys[k]
        h = h if t1 - t > h * (1.0 + 1e-9) else t1 - t  # the driver's last step lands on t1
        K = [f(t, y)]
        for i in range(1, b.size):
            yp = np.empty(n)
            for j in range(n):
                acc = 0.0
                for m in range(i):
                    acc += float(A[i, m]) * K[m][j]
                yp[j] = y[j] + h * acc
            K.append(f(t + float(c[i]) * h, yp))
        want = np.empty(n)
        for j in range(n):
            acc = 0.0
            for m in range(b.size):
                acc += float(b[m]) * K[m][j]
            want[j] = y[j] + h * acc
        assert np.array_equal(ys[k + 1], want), (t, ys[k + 1] - want)
    assert abs(ys[-1, 0] - ys[0, 0]) > 0.01 and np.ptp(ys[:, 1]) > 0.1  # the car moved


def test_the_step_growth_cap_holds_wherever_the_driver_skips_the_power():
    """The adaptive driver grows an accepted step by min(5, 0.9 * en ** -0.2) and, for en < 1e-4
    (en >= 1e-10 after its clamp), takes 5 without computing the power: that is the same number
    only if the power's factor is above the cap there.  Checked at the interval's ends and at
    points spread over it; and at 1e-3 the factor is below the cap (the threshold is not loose
    by a decade)."""
    src = (Path(__file__).parents[1] / "src/motionsim/core/kernel_drive.py").read_text()
    assert "hh * (5.0 if en < 1e-4 else min(5.0, 0.9 * en ** (-0.2)))" in src
    for en in np.concatenate([np.geomspace(1e-10, 1e-4, 2001)[:-1], [np.nextafter(1e-4, 0.0)]]):
        assert 0.9 * float(en) ** (-0.2) > 5.0, en
    assert 0.9 * 1e-3 ** (-0.2) < 5.0  # at 1e-3 the power decides


@pytest.mark.parametrize("method", ["seed-pc2", "rk4", "dopri5", "seed-abm4-rk4start", "euler"])
def test_the_outputs_stored_with_each_state_are_the_model_s_outputs_there(method):
    """The driver takes each step's outputs with the step's last evaluation of the model, f1 (the
    rocket's deriv_outputs computes its forces once for both; the reference model has none, and
    gets outputs() after deriv()); dopri5's with its 6th stage, whose state is y1.  What it stores
    with each state is the model's outputs() at that state, the rocket's landing too, where the
    terminal event has moved the state after the step (they are computed again there)."""
    from motionsim.models import rocket

    for model, kw in ((rocket.MODEL, {}), (MODEL, {"t1": 3.0})):
        if method == "dopri5":
            kw = {**kw, "dt": None, "rtol": 1e-7, "atol": 1e-9}
        else:
            kw = {**kw, "dt": 0.01}
        r = simulate(model, method=method, **kw)
        pk = model.pack(model.Params())
        kern = model.kernels()
        names = [v.name for v in model.state_vars]
        outs = [v.name for v in model.outputs]
        o = np.empty(len(outs))
        rows = range(len(r.t))
        if model is rocket.MODEL:
            assert r.events_named("landing") and r.t[-1] == r.events_named("landing")[0].t
        for i in rows:
            y = np.array([r[n][i] for n in names])
            kern.outputs_at(r.t[i], y, pk.p, pk.tab, o)
            assert np.array_equal(o, [r[n][i] for n in outs], equal_nan=True), (model.name, method, i, r.t[i])


def test_a_model_with_deriv_outputs_has_its_forces_computed_once_for_f1_and_the_outputs():
    """The rocket's pc2 step evaluates the model twice (the predictor's f and f1), and the outputs
    come with f1 (its deriv_outputs): no third evaluation for outputs(), except after the terminal
    event.  Counted in the interpreted driver (the compiled one's source)."""
    from motionsim.core.arithmetic import Arithmetic
    from motionsim.models import rocket

    ar = Arithmetic(53)
    kern = ar.kernels(rocket.MODEL)
    g = kern.drive.__globals__
    calls = {"DERIV": 0, "DERIV_OUTPUTS": 0, "OUTPUTS": 0}
    real = {k: g[k] for k in calls}

    def counting(name):
        def f(*args):
            calls[name] += 1
            return real[name](*args)
        return f

    g.update({k: counting(k) for k in calls})
    try:
        r = simulate(rocket.MODEL, method="seed-pc2", dt=0.05, arithmetic=ar)
    finally:
        g.update(real)
    n = r.meta["steps"]
    assert r.events_named("landing") and n > 50
    # per step one DERIV (the predictor) and one DERIV_OUTPUTS (f1 and the outputs); DERIV once more at
    # the start and after the landing, and in event location none (it interpolates); OUTPUTS at the
    # start and after the landing
    assert calls["DERIV_OUTPUTS"] == n
    assert calls["DERIV"] == n + 2
    assert calls["OUTPUTS"] == 2
