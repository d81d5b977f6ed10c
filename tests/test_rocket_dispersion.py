"""Where it lands: the dispersion study's ellipses (closed form for a normal spread), its spreads, its
refusals, a design's spreads and the batches run through a mapper (as a Dask cluster runs them)."""

import json
import math

import numpy as np
import pytest

from motionsim.models import rocket as R
from motionsim.models.rocket.dispersion import SPREADS, Dispersion, dispersion, inside_fraction

DESIGN = "src/motionsim/data/designs/simple.toml"


def _gauss(n=40000, seed=3):
    rng = np.random.default_rng(seed)
    cov = np.array([[900.0, 300.0], [300.0, 400.0]])
    return rng.multivariate_normal([50.0, -20.0], cov, n), cov


def test_ellipses_hold_the_closed_form_share_of_a_normal_spread():
    pts, cov = _gauss()
    d = Dispersion(samples=len(pts), seed=3, points=pts, apogee_m=np.ones(len(pts)))
    # 1 - exp(-k^2 / 2): 39.35 % inside 1 sigma, 86.47 % inside 2 (chi-square, 2 degrees of freedom)
    assert inside_fraction(1) == pytest.approx(0.3935, abs=1e-4)
    assert inside_fraction(2) == pytest.approx(0.8647, abs=1e-4)
    assert d.inside(1) == pytest.approx(inside_fraction(1), abs=0.01)
    assert d.inside(2) == pytest.approx(inside_fraction(2), abs=0.01)
    # the axes and orientation are the covariance's eigen-decomposition, independently computed
    lam = np.linalg.eigvalsh(cov)
    tilt = 0.5 * math.degrees(math.atan2(2 * 300.0, 900.0 - 400.0))
    major, minor, ang = d.ellipse(2)
    assert major == pytest.approx(2 * math.sqrt(lam[1]), rel=0.02)
    assert minor == pytest.approx(2 * math.sqrt(lam[0]), rel=0.02)
    assert ang == pytest.approx(tilt, abs=1.0)
    s = d.summary()
    assert s["mean_landing_x_m"] == pytest.approx(50.0, abs=0.5)
    assert s["max_distance_from_pad_m"] == pytest.approx(float(np.max(np.hypot(*pts.T))))


def test_flights_land_in_their_ellipses_and_a_seed_repeats():
    base = R.RocketParams(wind_mps=4.0)
    d = dispersion(base, samples=300, seed=11)
    again = dispersion(base, samples=300, seed=11)
    other = dispersion(base, samples=300, seed=12)
    assert np.array_equal(d.points, again.points) and d.summary() == again.summary()
    assert not np.allclose(d.points, other.points)
    assert d.landed == 300
    assert d.inside(1) == pytest.approx(inside_fraction(1), abs=0.08)
    assert d.inside(2) == pytest.approx(inside_fraction(2), abs=0.06)
    # every spread is drawn: the defaults of SPREADS, and each flight's draws within 4 sd
    assert set(d.spreads) == set(SPREADS)
    for name, key, mid in (("thrust_sd", "thrust_scale", 1.0), ("mass_sd", "mass_scale", 1.0),
                           ("cd_sd", "cd_scale", 1.0), ("angle_sd_deg", "angle_deg", 90.0)):
        dev = d.draws[key] - mid
        assert np.max(np.abs(dev)) <= 4 * d.spreads[name] + 1e-12
        assert np.std(dev) == pytest.approx(d.spreads[name], rel=0.15)


def test_no_spread_lands_every_flight_on_the_single_flight_point():
    base = R.RocketParams(wind_mps=3.0)
    zero = {n: 0.0 for n in SPREADS}
    d = dispersion(base, samples=4, seed=1, **zero)
    one = R.run(base)
    assert np.allclose(d.points[:, 0], one.summary["landing_range_m"], atol=0.05)
    assert np.allclose(d.points[:, 1], 0.0)


def test_each_spread_moves_the_landings_it_should():
    base = R.RocketParams(wind_mps=3.0)
    zero = {n: 0.0 for n in SPREADS}
    # more impulse: higher apogee; the drag spread alone spreads the apogee; the direction alone turns the points
    imp = dispersion(base, samples=40, seed=2, **{**zero, "thrust_sd": 0.05})
    assert np.corrcoef(imp.draws["thrust_scale"], imp.apogee_m)[0, 1] > 0.95
    cd = dispersion(base, samples=40, seed=2, **{**zero, "cd_sd": 0.1})
    assert np.corrcoef(cd.draws["cd_scale"], cd.apogee_m)[0, 1] < -0.95
    turn = dispersion(base, samples=40, seed=2, **{**zero, "wind_dir_sd_deg": 20.0})
    r = np.hypot(*turn.points.T)
    assert np.ptp(r) < 0.05 and np.ptp(turn.points[:, 1]) > 10.0
    # the mass spread flies the dry mass a single flight would fly
    heavy = dispersion(base, samples=3, seed=2, **{**zero, "mass_sd": 0.1})
    for k, a in zip(heavy.draws["mass_scale"], heavy.apogee_m):
        assert a == pytest.approx(R.run(base.replace(dry_mass_kg=base.dry_mass_kg * k)).summary["apogee_m"], rel=1e-9)


def test_a_designs_mass_and_cd_spreads_scale_its_tables():
    base = R.RocketParams(design=DESIGN)
    zero = {n: 0.0 for n in SPREADS}
    ref = R.run(base).summary["apogee_m"]
    cd = dispersion(base, samples=30, seed=5, **{**zero, "cd_sd": 0.1})
    assert np.corrcoef(cd.draws["cd_scale"], cd.apogee_m)[0, 1] < -0.95
    heavy = dispersion(base, samples=30, seed=5, **{**zero, "mass_sd": 0.1})
    assert np.corrcoef(heavy.draws["mass_scale"], heavy.apogee_m)[0, 1] < -0.9
    still = dispersion(base, samples=3, seed=5, **zero)
    assert np.allclose(still.apogee_m, ref, rtol=1e-6)


def test_batches_through_a_mapper_give_the_same_landings():
    base = R.RocketParams(wind_mps=2.0)
    calls = []

    def mapper(fn, todo):
        calls.append(len(todo))
        return [fn(t) for t in reversed(todo)][::-1]

    d = dispersion(base, samples=30, seed=3, chunk=7, mapper=mapper)
    assert calls == [5]
    assert np.array_equal(d.points, dispersion(base, samples=30, seed=3).points)


@pytest.mark.parametrize("flag,value", [("--cd-sd", "-1"), ("--thrust-sd", "100"), ("--mass-sd", "0.5"),
                                        ("--wind-sd", "-0.1"), ("--wind-dir-sd", "200"), ("--angle-sd", "30"),
                                        ("--samples", "1")])
def test_out_of_range_spreads_refused_in_one_line(run_cli, flag, value):
    rc, out, err = run_cli("rocket", "dispersion", "--samples", "3", flag, value)
    assert rc == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and flag in lines[0] and "Traceback" not in err


def test_cli_prints_the_range_safety_figures_and_plots(run_cli, tmp_path):
    png = tmp_path / "land.png"
    rc, out, err = run_cli("rocket", "dispersion", "--samples", "60", "--wind", "4", "--plot", str(png))
    assert rc == 0, err
    for words in ("mean landing point", "largest distance", "1-sigma ellipse", "2-sigma ellipse", "major axis"):
        assert words in out
    assert png.read_bytes()[:4] == b"\x89PNG" and png.stat().st_size > 20_000
    rc, js, err = run_cli("rocket", "dispersion", "--samples", "60", "--wind", "4", "--json")
    s = json.loads(js)
    assert f"{s['ellipse_1sigma_semi_major_m']:.1f} m x {s['ellipse_1sigma_semi_minor_m']:.1f} m" in out
    assert f"{s['max_distance_from_pad_m']:.1f} m from the pad" in out
