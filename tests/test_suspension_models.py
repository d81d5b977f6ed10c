"""Suspension models against closed forms and the seed's worked examples (issue 5, "Must show")."""

import math

import numpy as np
import pytest

from motionsim import simulate
from motionsim.models import suspension
from motionsim.models.suspension import half as half_car, quarter as quarter_car
from motionsim.models.suspension.ride import modes, run_ride


@pytest.fixture
def flat_road(tmp_path):
    f = tmp_path / "flat.csv"
    f.write_text("x_m,height_m\n0,0\n1000,0\n")
    return str(f)


def _crossings(t, x):
    """Times where x crosses zero (linear interpolation between samples)."""
    i = np.nonzero(np.sign(x[:-1]) * np.sign(x[1:]) < 0)[0]
    return t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])


def _peaks(t, x):
    """Local maxima (parabola through three samples): times and values."""
    i = np.nonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]))[0] + 1
    y0, y1, y2 = x[i - 1], x[i], x[i + 1]
    d = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
    return t[i] + d * (t[1] - t[0]), y1 - 0.25 * (y0 - y2) * d


def test_free_decay_natural_frequency_and_damping_ratio(flat_road):
    """A free-decay run gives f_n = sqrt(k/m)/2pi and zeta = c/(2 sqrt(k m)) within 0.5 %."""
    m, k, c = 500.0, 100000.0, 2000.0
    prm = suspension.SuspensionParams(body_mass_kg=m, spring_npm=k, damper_nspm=c, road=flat_road, initial_offset_m=0.02, t_end_s=3.0)
    r = simulate(suspension.MODEL, prm, method="rk4", dt=0.001)
    dev = r["z"] - (-(prm.gravity_mps2 * m) / k)
    zc = _crossings(r.t, dev)
    td = 2 * np.mean(np.diff(zc[:6]))  # damped period from successive zero crossings
    tp, xp = _peaks(r.t, dev)
    delta = np.mean(np.log(xp[:3] / xp[1:4]))  # logarithmic decrement
    zeta = delta / math.sqrt(4 * math.pi ** 2 + delta ** 2)
    fn = 1 / td / math.sqrt(1 - zeta ** 2)
    fn_exact = math.sqrt(k / m) / (2 * math.pi)
    zeta_exact = c / (2 * math.sqrt(k * m))
    assert fn == pytest.approx(fn_exact, rel=0.005)
    assert zeta == pytest.approx(zeta_exact, rel=0.005)
    # and the figures the program reports (from the model's linearisation) agree as well
    res = run_ride(prm)
    assert res.summary["natural_frequency_hz"] == pytest.approx(fn_exact, rel=1e-4)
    assert res.summary["damping_ratio"] == pytest.approx(zeta_exact, rel=1e-4)


def _amplitude(t, x, f):
    """Amplitude of the component at frequency f (least squares on sin, cos and a constant)."""
    w = 2 * math.pi * f
    A = np.column_stack([np.sin(w * t), np.cos(w * t), np.ones_like(t)])
    coef, *_ = np.linalg.lstsq(A, x, rcond=None)
    return math.hypot(coef[0], coef[1])


@pytest.mark.parametrize("f", [1.0, 2.25, 5.0])
def test_sinusoidal_road_transmissibility(f):
    """Steady-state body amplitude / road amplitude = sqrt((k^2 + (c w)^2) / ((k - m w^2)^2 + (c w)^2)) within 1 %."""
    m, k, c, u = 500.0, 100000.0, 2000.0, 10.0
    wl = u / f
    cycles = math.ceil(10.0 * f)
    prm = suspension.SuspensionParams(body_mass_kg=m, spring_npm=k, damper_nspm=c, speed_mps=u,
                                      road=f"washboard:amplitude=0.01,wavelength={wl},at=0,cycles={cycles}")
    t_ss0 = 7.0
    r = simulate(suspension.MODEL, prm, method="rk4", dt=0.001, t1=cycles / f)
    keep = r.t >= t_ss0
    n_per = int(round((r.t[keep][-1] - t_ss0) * f))  # whole periods only
    keep &= r.t <= t_ss0 + n_per / f
    t, z, road = r.t[keep], r["z"][keep], r["road"][keep]
    measured = _amplitude(t, z, f) / _amplitude(t, road, f)
    w = 2 * math.pi * f
    exact = math.sqrt((k ** 2 + (c * w) ** 2) / ((k - m * w ** 2) ** 2 + (c * w) ** 2))
    assert measured == pytest.approx(exact, rel=0.01)


def test_two_dof_bounce_pitch_frequencies():
    """m 1000 kg, radius of gyration 0.9 m, a 1.0 m, b 1.5 m, kf 18 kN/m, kr 22 kN/m: 5.859 and 9.434 rad/s."""
    prm = half_car.HalfCarParams(body_mass_kg=1000.0, radius_of_gyration_m=0.9, cg_to_front_m=1.0, cg_to_rear_m=1.5,
                                 spring_front_npm=18000.0, spring_rear_npm=22000.0, damper_nspm=0.0, wheels="road")
    ms = modes(half_car.MODEL, half_car.MODEL.pack(prm))
    w = sorted(2 * math.pi * m.natural_frequency_hz for m in ms)
    assert len(w) == 2
    assert w[0] == pytest.approx(5.859, abs=5e-4)
    assert w[1] == pytest.approx(9.434, abs=5e-4)
    # the same frequencies from a free vibration run (FFT peaks of the bounce and pitch)
    pr = prm.replace(road="step:height=0,ramp=1,at=1", initial_offset_m=0.01, t_end_s=200.0)
    r = simulate(half_car.MODEL, pr, method="rk4", dt=0.01)
    sig = r["theta"] - r["theta"].mean()
    spec = np.abs(np.fft.rfft(sig * np.hanning(sig.size)))
    freqs = np.fft.rfftfreq(sig.size, 0.01) * 2 * math.pi
    top = sorted(freqs[i] for i in np.argsort(spec)[-40:])
    assert min(abs(x - 5.859) for x in top) < 0.02 and min(abs(x - 9.434) for x in top) < 0.02


def test_spring_compressed_by_weight():
    """Part 2: 5000 N on a 100 000 N/m spring compresses it 0.05 m (single mass and quarter car statics)."""
    prm = suspension.SuspensionParams(body_mass_kg=500.0, spring_npm=100000.0, gravity_mps2=10.0)
    pk = suspension.MODEL.pack(prm)
    assert pk.y0[0] == pytest.approx(-0.05, abs=1e-15)
    r = simulate(suspension.MODEL, prm.replace(road="step:height=0,ramp=1,at=5"), method="rk4", dt=0.01, t1=2.0)
    assert np.max(np.abs(r["z"] + 0.05)) < 1e-12  # at rest there: the forces balance
    q = quarter_car.QuarterCarParams(body_mass_kg=500.0, spring_npm=100000.0, gravity_mps2=10.0)
    y = quarter_car.MODEL.pack(q).y0
    assert y[1] - y[0] == pytest.approx(0.05, abs=1e-12)  # the suspension spring carries the body's 5000 N


def test_wheel_speed_by_backward_difference(tmp_path):
    """Part 2: the wheel from 0.08 m to 0.04 m in 0.01 s moves at -4.0 m/s (listing 2's I2 = (Y - I1) / D)."""
    f = tmp_path / "r.csv"
    f.write_text("x_m,height_m\n0,0.08\n0.01,0.04\n1,0.04\n")
    prm = suspension.SuspensionParams(road=str(f), speed_mps=1.0, wheel_speed="difference", difference_step_s=0.01, t_end_s=0.03)
    r = simulate(suspension.MODEL, prm, method="seed-abm4", dt=0.01)
    assert r["road"][1] == pytest.approx(0.04)
    assert r["wheel_speed"][1] == pytest.approx(-4.0)
    # the modern wheel speed: slope x speed, the same here
    r2 = simulate(suspension.MODEL, prm.replace(wheel_speed="slope"), method="rk4", dt=0.01)
    assert r2["wheel_speed"][0] == pytest.approx(-4.0)


def test_seed_road_at_x_11():
    """Part 2: the road table at x = 11 interpolates to 0.04 (the model's road input at t = 1.1 s, 10 m/s)."""
    r = simulate(suspension.MODEL, suspension.SuspensionParams(t_end_s=1.2), method="rk4", dt=0.1)
    i = int(np.argmin(np.abs(r.t - 1.1)))
    assert r["x"][i] == pytest.approx(11.0)
    assert r["road"][i] == pytest.approx(0.04)


def test_listing_car_figures():
    """listing 2's car: 2.25 Hz and damping ratio 0.14 (SEED-NOTES), shown by the default run."""
    s = suspension.run().summary
    assert s["natural_frequency_hz"] == pytest.approx(math.sqrt(100000 / 500) / (2 * math.pi), rel=1e-6)
    assert s["damping_ratio"] == pytest.approx(2000 / (2 * math.sqrt(100000 * 500)), rel=1e-6)
    assert s["road"] == "seed" and s["duration_s"] == pytest.approx(10.0)
    assert s["time_off_road_s"] is None and s["warnings"] == []
    assert 0 < s["settling_time_s"] < 4.9


def test_quarter_car_wheel_leaves_road_on_pothole():
    """The tyre never pulls: over a sharp dip the wheel flies; the time off the road is reported."""
    prm = quarter_car.QuarterCarParams(road="pothole:depth=0.05,length=0.3,at=5", speed_mps=15.0)
    r = quarter_car.run(prm)
    assert r.summary["time_off_road_s"] > 0
    assert np.min(r["tyre_load"]) == 0.0  # never negative
    lift = r.event("lift_off")
    assert lift is not None and 5 / 15 < lift.t < 5.3 / 15 + 0.05


def test_half_car_load_in_back_moves_cg():
    """A 100 kg box 0.8 m behind the CG loads the rear axle by 100 g (a + 0.8) / (a + b) (moment balance)."""
    base = half_car.HalfCarParams(t_end_s=0.5, road="step:height=0,ramp=1,at=30")
    r0 = simulate(half_car.MODEL, base, method="rk4", dt=0.005)
    r1 = simulate(half_car.MODEL, base.replace(load_kg=100.0, load_position_m=-0.8), method="rk4", dt=0.005)
    g, a, b = base.gravity_mps2, base.cg_to_front_m, base.cg_to_rear_m
    d_rear = r1["tyre_load_rear"][0] - r0["tyre_load_rear"][0]
    d_front = r1["tyre_load_front"][0] - r0["tyre_load_front"][0]
    assert d_rear == pytest.approx(100 * g * (a + 0.8) / (a + b), rel=1e-9)
    assert d_front == pytest.approx(100 * g * (b - 0.8) / (a + b), rel=1e-9)
    assert np.max(np.abs(r1["body_accel"])) < 1e-9  # started at rest in its new equilibrium


def test_quarter_car_recommended_step_is_stable_and_accurate():
    """At the step the check names (0.01 s) the seed's ABM4 agrees with a fine RK4 run; 0.05 s, past its
    stability bound on the wheel hop, is refused before the run."""
    from motionsim.core.errors import InputError
    from motionsim.models.suspension.ride import check_step

    prm = quarter_car.QuarterCarParams()
    warns = check_step(prm, "seed-abm4", 0.05)
    assert warns and "use a step dt of 0.01 s" in warns[0]
    assert check_step(prm, "seed-abm4", 0.01) == []
    fine = quarter_car.run(prm, method="rk4", dt=0.001).summary
    ok = quarter_car.run(prm, method="seed-abm4", dt=0.01).summary
    assert ok["max_travel_m"] == pytest.approx(fine["max_travel_m"], rel=0.02)
    with pytest.raises(InputError) as exc:
        quarter_car.run(prm, method="seed-abm4", dt=0.05)
    assert exc.value.field == "dt" and "stiffest mode" in str(exc.value)


def test_half_car_rear_wheel_sees_the_road_a_wheelbase_later():
    prm = half_car.HalfCarParams(road="bump:height=0.05,length=1,at=5", speed_mps=8.0)
    r = simulate(half_car.MODEL, prm, method="rk4", dt=0.005)
    lag = (prm.cg_to_front_m + prm.cg_to_rear_m) / prm.speed_mps
    t = r.t
    later = t >= lag
    front_then = np.interp(t[later] - lag, t, r["road_front"])
    assert np.max(np.abs(r["road_rear"][later] - front_then)) < 1e-9
    assert np.max(r["road_rear"]) == pytest.approx(0.05, abs=1e-3)


def test_batch_runs_the_same_physics():
    """run_batch (the sweep's path) gives the single run's final state for each parameter row.

    One model only (the quarter car: events and the one-sided tyre): each batch kernel costs a compile.
    """
    from motionsim.core.batch import run_batch

    mod = quarter_car
    prms = [mod.MODEL.Params(speed_mps=v, road="bump", t_end_s=3.0) for v in (5.0, 12.0)]
    packs = [mod.MODEL.pack(p) for p in prms]
    out = run_batch(mod.MODEL, np.array([pk.p for pk in packs]), np.array([pk.y0 for pk in packs]),
                    packs[0].tab, 3.0, method="rk4", dt=0.002)
    for i, prm in enumerate(prms):
        r = simulate(mod.MODEL, prm, method="rk4", dt=0.002)
        assert np.allclose(out["y_end"][i], [r.final[v.name] for v in mod.MODEL.state_vars], rtol=0, atol=1e-12)


@pytest.mark.parametrize("mod", [suspension, quarter_car, half_car], ids=["single", "quarter", "half"])
def test_ride_figures_of_an_adaptive_run_with_a_chosen_first_step_match_a_fixed_step_run(mod):
    """dopri5 with dt=None chooses its first step (a microsecond for the single car, a quarter second
    for the others, which start at rest on a flat road): the ride figures resample its uneven record
    at its typical step (at most 1 ms), not at that first step, and agree with rk4's."""
    prm = mod.MODEL.Params()
    fixed = simulate(mod.MODEL, prm, method="rk4", dt=0.001).summary
    chosen = simulate(mod.MODEL, prm, method="dopri5", dt=None, rtol=1e-7, atol=1e-10)
    for key in ("weighted_rms_accel_mps2", "max_body_accel_mps2", "max_travel_m"):
        assert chosen.summary[key] == pytest.approx(fixed[key], rel=0.02), key
