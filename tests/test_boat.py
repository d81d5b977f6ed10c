"""The boat model: the seed's worked examples, equilibrium, hydrostatic periods, RAO, damping."""

import math

import numpy as np
import pytest

from motionsim import simulate
from motionsim.core.errors import InputError
from motionsim.models import boat
from motionsim.models.boat import BoatParams as _BoatParams


def BoatParams(**kw):  # noqa: N802
    """The bottle model (hydrodynamics none) unless asked: these are its closed forms; the water's added
    mass, damping and wave force are tested in test_boat_hydro.py."""
    return _BoatParams(**{"hydrodynamics": "none", **kw})


CALM = dict(height_m=0.0)
#: the bottle model's own assumption, G at the centre of buoyancy (GM = BM): the closed forms below use it
KB_SEED = boat.load_hull("seed").kb()


# ---- the seed's worked example (part 4) ------------------------------------------

def test_worked_example_bottle_heights():
    """CG at 0.01 m, roll 2 deg (0.035 rad): a bottle 1.2 m left at -0.032 m, 1.2 m right at 0.052 m
    (the scan prints -0.32 where the arithmetic gives -0.032)."""
    assert round(boat.bottle_height(0.01, 0.035, -1.2), 3) == -0.032
    assert round(boat.bottle_height(0.01, 0.035, 1.2), 3) == 0.052
    assert boat.bottle_height(0.01, math.radians(2), 1.2) == pytest.approx(0.01 + math.sin(math.radians(2)) * 1.2)


def _two_bottle_catamaran(t_wave=1.8):
    """The article's 'catamaran': bottles at +-1.2 m, 0.08 m under water, in the inlet wave (H 0.2, L 5, P 2)."""
    p = np.zeros(boat.N_P)
    p[boat.NB] = 2
    p[boat.NW] = 1
    p[boat.TWO_PI] = 6.28318
    p[boat.COS_HEAD] = 1.0
    tab = np.array([[1.2, 0.0, 0.08, 9800 * 0.04 ** 2 * math.pi / 4, 0.0],
                    [-1.2, 0.0, 0.08, 9800 * 0.04 ** 2 * math.pi / 4, 0.0],
                    [0.1, 2.0, 5.0, 0.0, 0.0]])
    return p, tab


def test_worked_example_water_surface_and_immersion():
    """At T = 1.8 s the surface is -0.084 m at the left bottle and 0.077 m at the right; immersions
    (-0.084) - (-0.032) + 0.08 = 0.028 (scan: 0.28) and 0.077 - 0.052 + 0.08 = 0.105 m."""
    p, tab = _two_bottle_catamaran()
    assert round(boat.surface(1.8, -1.2, 0.0, p, tab), 3) == -0.084
    assert round(boat.surface(1.8, 1.2, 0.0, p, tab), 3) == 0.077
    left = boat.immersion(1.8, 0.01, 0.035, 0.0, -1.2, 0.0, 0.08, p, tab)
    right = boat.immersion(1.8, 0.01, 0.035, 0.0, 1.2, 0.0, 0.08, p, tab)
    assert round(left, 3) == 0.028
    assert round(right, 3) == 0.105
    # forces: 9800 * area * immersion; the article's 4 cm bottles give 0.345 N... with its 0.28 m typo:
    # with 0.028 m the left bottle gives 0.0345 N; the right one 0.948 N... the sum and moment follow
    f, gr, gp, dmin, dmax, nout = boat.forces(1.8, np.array([0.01, 0.035, 0.0, 0, 0, 0]), p, tab)
    k = 9800 * 0.04 ** 2 * math.pi / 4
    assert f == pytest.approx(k * (left + right), rel=1e-12)
    assert gr == pytest.approx(k * 1.2 * (right - left), rel=1e-12)
    assert nout == 0 and dmin == pytest.approx(left) and dmax == pytest.approx(right)


def test_bottle_out_of_the_water_gives_no_force():
    """Buoyancy per bottle is never negative: a bottle above the water pushes nothing."""
    p, tab = _two_bottle_catamaran()
    tab[2, boat.AMP] = 0.0                      # calm
    y = np.array([0.0, math.radians(10), 0.0, 0, 0, 0])   # right bottle 0.208 m up: out
    f, gr, _, dmin, dmax, nout = boat.forces(0.0, y, p, tab)
    k = tab[0, boat.KB]
    left = 0.08 + math.sin(math.radians(10)) * 1.2
    assert dmin < 0 and nout == 1
    assert f == pytest.approx(k * left, rel=1e-12)
    assert gr == pytest.approx(-1.2 * k * left, rel=1e-12)
    y[0] = 1.0                                   # whole device lifted 1 m: no force at all
    f, gr, _, _, _, nout = boat.forces(0.0, y, p, tab)
    assert f == 0.0 and gr == 0.0 and nout == 2


# ---- calm water ------------------------------------------------------------------

def _max_dev(res, info):
    return max(np.max(np.abs(res["z"] - info.z_eq)), np.max(np.abs(res["roll"])))


@pytest.mark.parametrize("mass", [None, 700.0])
def test_calm_water_equilibrium_seed_pc2_holds_heun_drifts(mass):
    """In calm water the boat stays at equilibrium to 1e-9 over 60 s with the seed's integrator;
    textbook Heun, in the same test, amplifies any departure (its energy grows): started 1e-9 m off,
    it drifts more than 100-fold at the listing's 0.1 s step, while seed-pc2 stays within 2e-9."""
    prm = BoatParams(**CALM, kg_m=KB_SEED, mass_kg=mass, t_end_s=60.0)
    for dt in (0.1, 0.01):
        res = boat.run(prm, method="seed-pc2", dt=dt)
        info = res.boat_info
        assert res.t[-1] == pytest.approx(60.0)
        assert _max_dev(res, info) < 1e-9
        assert not res.summary["left_water"]
    nudged = prm.replace(z0_m=1e-9, roll0_deg=math.degrees(1e-9))
    seed = boat.run(nudged, method="seed-pc2", dt=0.1)
    heun = boat.run(nudged, method="heun", dt=0.1)
    info = seed.boat_info
    d_seed = _max_dev(seed, info)
    d_heun_end = max(abs(heun["z"][-1] - info.z_eq), abs(heun["roll"][-1]))
    print(f"mass {mass}: seed-pc2 max deviation {d_seed:.3g}, heun at 60 s {d_heun_end:.3g}")
    assert d_seed < 2e-9
    assert d_heun_end > 1e-7


def test_cg_off_the_centre_line_floats_heeled_and_stays_there():
    prm = BoatParams(**CALM, kg_m=KB_SEED, cg_offset_m=0.05, t_end_s=60.0)
    res = boat.run(prm, method="seed-pc2", dt=0.1)
    info = res.boat_info
    assert info.r_eq < 0                      # CG to the right: the right side sinks
    assert res.summary["static_heel_deg"] == pytest.approx(math.degrees(info.r_eq))
    assert max(np.max(np.abs(res["z"] - info.z_eq)), np.max(np.abs(res["roll"] - info.r_eq))) < 1e-9
    # at rest: buoyancy balances the weight and the moment about the CG vanishes
    pk = boat.MODEL.pack(prm)
    f, g, *_ = boat.forces(0.0, np.array([info.z_eq, info.r_eq, 0.0, 0.0, 0.0, 0.0]), pk.p, pk.tab)
    assert f == pytest.approx(info.mass * 9.8, rel=1e-12) and abs(g) < 1e-9
    # free decay: periods of the coupled linearised system within 1 %
    r = boat.run(prm.replace(roll0_deg=0.2, t_end_s=30.0))
    assert boat.observed_period(r.t, r["roll"]) == pytest.approx(info.roll_period, rel=0.01)
    h = boat.run(prm.replace(z0_m=0.001, t_end_s=30.0))
    assert boat.observed_period(h.t, h["z"]) == pytest.approx(info.heave_period, rel=0.01)


# ---- hydrostatic natural periods and free decay -----------------------------------

def test_seed_hull_natural_periods():
    """Heave 2 pi sqrt(m / (rho g sum A)) and roll 2 pi sqrt(I / (rho g sum A x^2)): about 1.25 s and 1.11 s."""
    _, info = boat.pack_info(BoatParams(kg_m=KB_SEED))
    drafts = np.array([0.50, 0.49, 0.47, 0.45, 0.42, 0.39, 0.36, 0.31, 0.27, 0.22])
    xs = np.arange(10) * 0.1 + 0.05
    assert info.heave_period == pytest.approx(2 * math.pi * math.sqrt(drafts.mean() / 9.8), rel=1e-12)
    assert info.roll_period == pytest.approx(2 * math.pi * math.sqrt((drafts * xs ** 2).sum() / (9.8 * (xs ** 2).sum())),
                                             rel=1e-12)
    assert round(info.heave_period, 2) == 1.25
    assert round(info.roll_period, 2) == 1.11


@pytest.mark.parametrize("hull", ["seed", "deep-vee", "catamaran", "trihull"])
def test_free_decay_periods_within_one_percent_of_hydrostatics(hull):
    h = BoatParams(hull=hull, **CALM, z0_m=0.002, t_end_s=30.0)
    rh = boat.run(h)
    r = boat.run(h.replace(z0_m=0.0, roll0_deg=0.2))
    info = rh.boat_info
    th = boat.observed_period(rh.t, rh["z"] - info.z_eq)
    tr = boat.observed_period(r.t, r["roll"])
    print(f"{hull}: heave {th:.4f} s (hydrostatic {info.heave_period:.4f}), roll {tr:.4f} s ({info.roll_period:.4f})")
    assert th == pytest.approx(info.heave_period, rel=0.01)
    assert tr == pytest.approx(info.roll_period, rel=0.01)


def test_radius_of_gyration_and_given_mass():
    prm = BoatParams(**CALM, mass_kg=600.0, radius_of_gyration_m=0.7, roll0_deg=0.2, t_end_s=30.0)
    res = boat.run(prm)
    info = res.boat_info
    assert info.inertia_r == pytest.approx(600.0 * 0.49)
    # lighter than the displaced water: rises by (795.4 - 600) / (rho sum A)
    assert info.z_eq == pytest.approx((795.4 - 600.0) / (1025 * 2.0), rel=1e-9)
    assert info.roll_period == pytest.approx(2 * math.pi * math.sqrt(600 * 0.49 / info.k_roll), rel=1e-12)
    assert boat.observed_period(res.t, res["roll"]) == pytest.approx(info.roll_period, rel=0.01)


# ---- damping ---------------------------------------------------------------------

def test_damping_ratio_recovered_from_decay_within_5_percent():
    base = BoatParams(**CALM, t_end_s=20.0)
    rh = boat.run(base.replace(z0_m=0.005, heave_zeta=0.1))
    zh = boat.damping_ratio_from_decay(rh.t, rh["z"])
    rr = boat.run(base.replace(roll0_deg=1.0, roll_damping="linear", roll_zeta=0.05))
    zr = boat.damping_ratio_from_decay(rr.t, rr["roll"])
    print(f"heave zeta {zh:.4f} (given 0.1), roll zeta {zr:.4f} (given 0.05)")
    assert zh == pytest.approx(0.1, rel=0.05)
    assert zr == pytest.approx(0.05, rel=0.05)
    # undamped (the seed): no decay at all
    r0 = boat.run(base.replace(roll0_deg=1.0))
    assert abs(boat.damping_ratio_from_decay(r0.t, r0["roll"])) < 1e-3


def test_quadratic_roll_damping_decays_large_rolls_faster():
    base = BoatParams(**CALM, roll0_deg=10.0, roll_damping="linear", roll_zeta=0.02, t_end_s=10.0)
    lin = boat.run(base)
    quad = boat.run(base.replace(roll_damping="quadratic", roll_quad=0.5))
    assert np.max(np.abs(quad["roll"][-200:])) < 0.8 * np.max(np.abs(lin["roll"][-200:]))
    assert quad.summary["damping"]["roll"] == "quadratic"


# ---- response amplitude operator --------------------------------------------------

def linear_rao(info, T, zeta_h=0.0):
    """Closed form of the linearised bottle model (symmetric hull): heave and roll per wave amplitude."""
    k = 2 * math.pi / boat.wave_length(T)
    om = 2 * math.pi / T
    half = info.hull
    kb = info.k_heave / (2 * half.x.size)
    fz = 2 * kb * np.sum(np.cos(k * half.x)) / info.k_heave
    mr = 2 * kb * np.sum(half.x * np.sin(k * half.x)) / info.k_roll
    rz = om / (2 * math.pi / info.heave_period)
    rr = om / (2 * math.pi / info.roll_period)
    heave = abs(fz) / math.hypot(1 - rz ** 2, 2 * zeta_h * rz)
    roll = abs(mr) / abs(1 - rr ** 2)
    return heave, roll


def test_rao_matches_the_linear_closed_form_and_tends_to_one():
    prm = BoatParams(kg_m=KB_SEED)
    periods = [0.9, 1.6, 2.0, 3.0, 10.0, 30.0]
    c = boat.rao(prm, periods, height_m=0.01)
    _, info = boat.pack_info(prm)
    for i, T in enumerate(periods):
        h, r = linear_rao(info, T)
        assert c["heave_rao"][i] == pytest.approx(h, rel=0.02), T
        roll_per_amp = math.radians(c["roll_deg_per_m"][i]) * 2   # per m of height -> per m of amplitude
        assert roll_per_amp == pytest.approx(r, rel=0.03), T
    # long waves: the boat rides the wave
    assert c["heave_rao"][-1] == pytest.approx(1.0, abs=0.01)
    assert c["roll_rao_slope"][-1] == pytest.approx(1.0, abs=0.02)


def test_rao_peaks_near_the_natural_period_and_damping_makes_it_finite():
    periods = np.linspace(1.0, 1.6, 25)
    und = boat.rao(BoatParams(kg_m=KB_SEED), periods, height_m=0.005)
    damped = boat.rao(BoatParams(kg_m=KB_SEED, heave_zeta=0.1), periods, height_m=0.005)
    _, info = boat.pack_info(BoatParams(kg_m=KB_SEED))
    tn = und["natural_heave_period_s"]
    t_peak = periods[np.argmax(und["heave_rao"])]
    # the wave's lift is averaged over the beam (sum k cos(k x) / K): short waves lift less, so the damped
    # RAO peaks a little past Tn; the dynamic amplification RAO / (that factor) peaks at Tn / sqrt(1 - 2 zeta^2)
    lift = np.array([linear_rao(info, T)[0] * abs(1 - (tn / T) ** 2) for T in periods])
    amp = damped["heave_rao"] / lift
    t_amp = periods[np.argmax(amp)]
    print(f"heave natural {tn:.3f} s, undamped peak at {t_peak:.3f} s ({und['heave_rao'].max():.3g}), "
          f"damped peak {damped['heave_rao'].max():.3g}, amplification peak {amp.max():.3g} at {t_amp:.3f} s")
    assert abs(t_peak / tn - 1) < 0.03
    assert abs(t_amp / (tn / math.sqrt(1 - 2 * 0.1 ** 2)) - 1) < 0.02
    assert amp.max() == pytest.approx(1 / (2 * 0.1 * math.sqrt(1 - 0.1 ** 2)), rel=0.05)
    assert und["heave_rao"].max() > 8
    assert np.all(np.isfinite(damped["heave_rao"]))
    for i, T in enumerate(periods):
        assert damped["heave_rao"][i] == pytest.approx(linear_rao(info, T, 0.1)[0], rel=0.05), T
    assert damped["heave_rao"].max() < 0.5 * und["heave_rao"].max()


# ---- waves ---------------------------------------------------------------------------

def test_dispersion_relation_and_implied_depth():
    assert boat.wave_length(2.0) == pytest.approx(9.8 * 4 / (2 * math.pi), rel=1e-12)
    L = boat.wave_length(2.0, depth_m=1.0)
    k = 2 * math.pi / L
    assert (2 * math.pi / 2.0) ** 2 == pytest.approx(9.8 * k * math.tanh(k * 1.0), rel=1e-12)
    # the inlet at 5 m/s: 2 s, 5 m -> about 0.88 m of water (deep water would give 6.24 m)
    h = boat.implied_depth(2.0, 5.0)
    assert boat.wave_length(2.0, depth_m=h) == pytest.approx(5.0, rel=1e-9)
    assert 0.85 < h < 0.9
    assert boat.implied_depth(2.0, 7.0) is None
    _, info = boat.pack_info(BoatParams(sea="inlet", wind_mps=5))
    assert info.wave == {"height_m": 0.2, "period_s": 2.0, "length_m": 5.0, "source": "part 4 table 1: inlet, wind 5 m/s"}
    assert any("implies a water depth of 0.877 m" in n for n in info.notes)
    _, info = boat.pack_info(BoatParams(sea="inlet", wind_mps=5, depth_m=10.0))
    assert info.wave["length_m"] == pytest.approx(boat.wave_length(2.0, 10.0))


def test_sea_table_errors_name_the_field():
    with pytest.raises(InputError) as e:
        boat.pack_info(BoatParams(sea="inlet", wind_mps=7))
    assert e.value.field == "wind_mps" and "2, 5, 10, 20" in e.value.accepted
    with pytest.raises(InputError) as e:
        boat.pack_info(BoatParams(sea="inlet"))
    assert e.value.field == "wind_mps"


def test_resonance_warning():
    _, info = boat.pack_info(BoatParams(kg_m=KB_SEED, period_s=1.2, hydrodynamics="none"))
    warn = [n for n in info.notes if n.startswith("warning")]
    assert any("heave natural period 1.25" in n and "leap" in n for n in warn)
    assert any("roll natural period 1.11" in n for n in warn)
    _, info = boat.pack_info(BoatParams(kg_m=KB_SEED, period_s=3.0, hydrodynamics="none"))
    assert not [n for n in info.notes if n.startswith("warning")]
    # with the water's added mass the resonance moves: heave 1.97 s, roll 1.50 s (G at B)
    _, info = boat.pack_info(BoatParams(kg_m=KB_SEED, period_s=1.2, hydrodynamics="strip"))
    assert not [n for n in info.notes if n.startswith("warning")]
    _, info = boat.pack_info(BoatParams(kg_m=KB_SEED, period_s=2.0, hydrodynamics="strip"))
    warn = [n for n in info.notes if n.startswith("warning")]
    assert any("heave natural period 1.97" in n and "leap" not in n for n in warn)
    _, info = boat.pack_info(BoatParams(kg_m=KB_SEED, period_s=1.6, hydrodynamics="strip"))
    assert any("roll natural period 1.5" in n for n in info.notes)


def test_resonant_wave_without_damping_makes_the_boat_leap():
    """The seed: 'if you specify a resonant frequency of the hull as the wave period, the boat will
    appear to leap out of the water'; with damping it does not."""
    leap = boat.run(BoatParams(period_s=1.25, height_m=0.2, t_end_s=30.0))
    calm = boat.run(BoatParams(period_s=1.25, height_m=0.2, heave_zeta=0.3, roll_damping="linear", roll_zeta=0.2,
                               t_end_s=30.0))
    assert leap.summary["hull_left_water"] and leap.summary["hull_left_water_s"] > 0
    assert not calm.summary["hull_left_water"]


@pytest.mark.parametrize("kind", ["pm", "jonswap"])
def test_irregular_sea_has_the_significant_height_and_is_seeded(kind):
    c = boat.irregular_components(0.5, 3.0, kind, n=128, seed=7)
    hs = 4 * math.sqrt(np.sum(c[:, 0] ** 2) / 2)
    assert hs == pytest.approx(0.5, rel=0.03)
    np.testing.assert_array_equal(c, boat.irregular_components(0.5, 3.0, kind, n=128, seed=7))
    assert not np.array_equal(c, boat.irregular_components(0.5, 3.0, kind, n=128, seed=8))
    # spectrum: peak at Tp; JONSWAP peak higher than PM by about gamma * (1 - 0.287 ln gamma)
    om = np.linspace(0.5, 6, 2000)
    s = boat.spectrum(om, 0.5, 3.0, kind)
    assert om[np.argmax(s)] == pytest.approx(2 * math.pi / 3.0, rel=0.01)
    if kind == "jonswap":
        ratio = s.max() / boat.spectrum(om, 0.5, 3.0, "pm").max()
        assert ratio == pytest.approx(3.3 * (1 - 0.287 * math.log(3.3)), rel=0.02)


def test_irregular_run_summary_has_motion_sickness_dose():
    prm = BoatParams(spectrum="jonswap", hs_m=0.2, tp_s=3.0, components=32, roll_damping="linear", heave_zeta=0.1,
                     t_end_s=60.0)
    a = boat.run(prm)
    b = boat.run(prm)
    assert a.summary["msdv_m_s1_5"] == b.summary["msdv_m_s1_5"] > 0
    assert a.summary["spectrum"] == "jonswap" and a.summary["hs_m"] == 0.2
    assert a.summary["rms_heave_m"] == pytest.approx(0.2 / 4, rel=0.5)


def test_wf_weighting_matches_iso_2631():
    from scipy import signal

    f, h = signal.sosfreqz(boat.wf_sos(100.0), worN=[0.1, 0.16, 0.25, 0.4, 0.63], fs=100.0)
    # ISO 2631-1 table values of W_f: 0.695, 1.006, 0.854, 0.384, 0.116
    np.testing.assert_allclose(np.abs(h), [0.695, 1.006, 0.854, 0.384, 0.116], rtol=0.03)


# ---- hulls, pitch, 3-D grid -----------------------------------------------------------

def test_presets_and_csv_hull(tmp_path):
    for name in boat.HULL_PRESETS:
        _, info = boat.pack_info(BoatParams(hull=name))
        assert info.mass == pytest.approx(795.4, rel=1e-9)   # same displacement, different shapes
    f = tmp_path / "hull.csv"
    f.write_text("x,draft,area\n0.2,0.3,0.05\n0.6,0.2,0.05\n")
    _, info = boat.pack_info(BoatParams(hull=str(f)))
    assert info.mass == pytest.approx(1025 * 0.05 * 2 * 0.5)
    assert info.heave_period == pytest.approx(2 * math.pi * math.sqrt(0.25 / 9.8))
    f.write_text("x,draft\n0.2,0.3\n0.6,oops\n")
    with pytest.raises(InputError) as e:
        boat.pack_info(BoatParams(hull=str(f)))
    assert "line 3" in str(e.value) and e.value.field == "draft"
    with pytest.raises(InputError) as e:
        boat.pack_info(BoatParams(hull="canoe"))
    assert e.value.field == "hull" and "deep-vee" in e.value.accepted


def test_pitch_from_a_longitudinal_section_is_the_same_model(tmp_path):
    f = tmp_path / "profile.csv"
    f.write_text("x,draft\n" + "".join(f"{x:.2f},{0.4 - 0.1 * x:.3f}\n" for x in np.arange(0.25, 3.0, 0.5)))
    prm = BoatParams(hull=str(f), axis="pitch", **CALM, roll0_deg=0.3, t_end_s=30.0)
    res = boat.run(prm)
    s = res.summary
    assert "max_pitch_deg" in s and "natural_pitch_period_s" in s
    assert s["pitch_period_s"] == pytest.approx(s["natural_pitch_period_s"], rel=0.01)


def test_grid_hull_heave_roll_and_pitch_together():
    prm = BoatParams(grid_length_m=4.0, **CALM, pitch0_deg=0.3, roll0_deg=0.2, z0_m=0.002, t_end_s=30.0)
    res = boat.run(prm)
    info = res.boat_info
    assert info.pitch_period is not None
    assert boat.observed_period(res.t, res["pitch"]) == pytest.approx(info.pitch_period, rel=0.01)
    assert boat.observed_period(res.t, res["roll"]) == pytest.approx(info.roll_period, rel=0.01)
    assert boat.observed_period(res.t, res["z"] - info.z_eq) == pytest.approx(info.heave_period, rel=0.01)
    # head seas excite pitch, beam seas roll
    head = boat.run(BoatParams(grid_length_m=4.0, period_s=2.5, heading_deg=90, t_end_s=20.0))
    beam = boat.run(BoatParams(grid_length_m=4.0, period_s=2.5, heading_deg=0, t_end_s=20.0))
    assert head.summary["max_pitch_deg"] > 5 * head.summary["max_roll_deg"]
    assert beam.summary["max_roll_deg"] > 5 * beam.summary["max_pitch_deg"]


def test_events_are_located_inside_the_step():
    res = boat.run(BoatParams(period_s=1.25, t_end_s=30.0))
    ev = res.event("bottle_out")
    assert ev is not None
    # at the event (between samples), the lowest bottle is at the surface
    pk = boat.MODEL.pack(BoatParams(period_s=1.25))
    p, tab = pk.p, pk.tab
    y = np.array([ev.state[k] for k in ("z", "roll", "pitch", "w", "q", "q_pitch")])
    _, _, _, dmin, _, _ = boat.forces(ev.t, y, p, tab)
    assert abs(dmin) < 1e-6


def test_run_front_end_contract():
    res = boat.run(BoatParams(t_end_s=5.0), method="rk4", dt=0.02)
    s = res.summary
    for key in ("max_heave_m", "max_roll_deg", "rms_roll_deg", "heave_period_s", "roll_period_s", "left_water",
                "natural_heave_period_s", "natural_roll_period_s", "method", "dt_s"):
        assert key in s
    assert s["method"] == "rk4" and s["dt_s"] == 0.02
    direct = simulate(boat.MODEL, BoatParams(t_end_s=5.0), method="rk4", dt=0.02)
    assert direct.summary == s


def test_grid_hull_rao_pitch_follows_the_wave_slope_in_long_head_seas():
    c = boat.rao(BoatParams(kg_m=KB_SEED, grid_length_m=4.0, heading_deg=90), [10.0], height_m=0.02, cycles=6)
    L = boat.wave_length(10.0)
    assert c["pitch_deg_per_m"][0] == pytest.approx(math.degrees(math.pi / L), rel=0.03)
    assert c["heave_rao"][0] == pytest.approx(1.0, abs=0.02)
    assert c["roll_deg_per_m"][0] < 1e-6


def _recurring_events_case():
    """A short wave of 0.14 m at 1.2 s: bottles leave the water every wave, and the whole hull
    first leaves it at about 28 s, after 32 other events."""
    return BoatParams(kg_m=KB_SEED, height_m=0.14, period_s=1.2, t_end_s=40.0)


def test_batch_keeps_the_first_occurrence_of_an_event_after_many_others():
    """The sweep's batch path logs first occurrences only: 32 bottle_out events before the first
    hull_out used to fill its log, and hull_out came back as NaN (never happened)."""
    from motionsim.core.batch import run_batch

    prm = _recurring_events_case()
    res = simulate(boat.MODEL, prm, method="seed-pc2", dt=0.01)
    names = [e.name for e in res.events]
    assert names.index("hull_out") > 20  # the case really has many events first
    first = {}
    for e in res.events:
        first.setdefault(e.name, e.t)
    pk = boat.MODEL.pack(prm)
    out = run_batch(boat.MODEL, np.asarray(pk.p)[None, :], np.asarray(pk.y0)[None, :], pk.tab, pk.t1,
                    method="seed-pc2", dt=0.01, t0=pk.t0)
    for k, spec in enumerate(boat.MODEL.events):
        assert out["ev_t"][0, k] == pytest.approx(first[spec.name], abs=1e-12), spec.name


def test_a_full_event_log_grows_and_no_event_is_lost():
    prm = _recurring_events_case()
    full = simulate(boat.MODEL, prm, method="seed-pc2", dt=0.01)
    small = simulate(boat.MODEL, prm, method="seed-pc2", dt=0.01, max_events=4)
    assert len(full.events) > 30
    assert [(e.name, e.t) for e in small.events] == [(e.name, e.t) for e in full.events]
    assert not small.meta["warnings"]


def test_bottles_taken_four_at_a_time_give_the_bottle_by_bottle_sums():
    """forces() takes the water surface of four bottles in one call (surface4, one vector sine a wave
    component); for any bottle count, including a last block of 1-3, the sums equal those of the
    bottle-by-bottle formula run by Python with the scalar math.sin (to a few ulp of the sines)."""
    from motionsim.core.arithmetic import python_function

    immersion = python_function(boat.immersion)  # bottle by bottle, math.sin, plain Python
    rng = np.random.default_rng(3)
    comps = boat.irregular_components(0.5, 3.0, "pm", n=16, seed=1)
    for nb in (1, 2, 3, 4, 5, 7, 8, 9):
        p = np.zeros(boat.N_P)
        p[boat.NB], p[boat.NW], p[boat.TWO_PI] = nb, len(comps), 2 * math.pi
        p[boat.COS_HEAD], p[boat.SIN_HEAD] = math.cos(0.3), math.sin(0.3)
        bottles = np.column_stack([rng.uniform(-1.5, 1.5, nb), rng.uniform(-2, 2, nb), rng.uniform(0.05, 0.3, nb),
                                   rng.uniform(500, 900, nb), np.zeros(nb)])
        tab = np.vstack([bottles, np.column_stack([comps, np.zeros(len(comps))])[:, :boat.N_TAB_COLS]])
        for t in (0.0, 1.7, 13.2):
            y = np.array([0.02, 0.05, -0.03, 0.0, 0.0, 0.0])
            d = [immersion(t, y[0], y[1], y[2], tab[i, boat.X], tab[i, boat.YL], tab[i, boat.DRAFT], p, tab)
                 for i in range(nb)]
            fi = [tab[i, boat.KB] * max(di, 0.0) for i, di in enumerate(d)]
            f, gr, gp, dmin, dmax, nout = boat.forces(t, y, p, tab)
            scale = sum(abs(x) for x in fi) + 1.0
            assert abs(f - sum(fi)) < 1e-13 * scale
            assert abs(gr - sum(tab[i, boat.X] * fi[i] for i in range(nb))) < 1e-13 * scale
            assert abs(gp - sum(tab[i, boat.YL] * fi[i] for i in range(nb))) < 1e-13 * scale
            assert dmin == pytest.approx(min(d), abs=1e-14) and dmax == pytest.approx(max(d), abs=1e-14)
            assert nout == sum(di <= 0.0 for di in d)


def test_package_binds_its_physics_module():
    """The compiled driver binds the module named by MODEL.module: the package's physics, one module."""
    import importlib

    phys = importlib.import_module(boat.MODEL.module)
    assert phys is boat.physics
    for name in ("deriv", "events", "outputs", "deriv_outputs", "forces", "surface4"):
        assert getattr(phys, name) is getattr(boat, name) and hasattr(getattr(phys, name), "py_func")


# ---- the centre of gravity's height: GM = KB + BM - KG ----------------------------

def test_gm_from_kg_sets_the_roll_stiffness_and_a_negative_gm_is_unstable():
    """Barge-like flat hull, 2 m wide, draft 0.388 m: KB = T/2, BM = sum x^2 / sum d over the bottles;
    roll stiffness W GM; G at the waterline lowers the roll stiffness by W (T - KB)."""
    hull = boat.load_hull("flat-bottom")
    xs, t = hull.x, 0.388
    at_b = boat.pack_info(BoatParams(hull="flat-bottom", kg_m=t / 2))[1]
    at_wl = boat.pack_info(BoatParams(hull="flat-bottom"))[1]            # the preset's default: G at the waterline
    assert at_b.kb == pytest.approx(t / 2, rel=1e-12)
    assert at_b.bm == pytest.approx((xs ** 2).sum() / (t * xs.size), rel=1e-12)
    assert at_wl.kg == pytest.approx(t) and at_wl.gm == pytest.approx(at_b.gm - t / 2, rel=1e-12)
    w = at_wl.mass * 9.8
    assert at_wl.k_roll == pytest.approx(w * at_wl.gm, rel=1e-12)
    assert at_wl.k_roll == pytest.approx(at_b.k_roll - w * t / 2, rel=1e-12)
    r = boat.run(BoatParams(hull="flat-bottom", **CALM, roll0_deg=0.5, t_end_s=20.0))
    assert boat.observed_period(r.t, r["roll"]) == pytest.approx(at_wl.roll_period, rel=0.01)
    bad = boat.run(BoatParams(hull="flat-bottom", **CALM, kg_m=1.5, roll0_deg=0.5, t_end_s=10.0))
    assert bad.summary["gm_m"] < 0 and bad.summary["natural_roll_period_s"] is None
    assert any("unstable" in n for n in bad.summary["notes"])
    assert bad.summary["max_roll_deg"] > 10                             # it falls over


def test_classic_keeps_g_at_b_and_an_untapered_grid_is_a_prism():
    assert boat.pack_info(boat.classic_params())[0].p[boat.BG] == 0.0
    prism = boat.grid_hull(boat.load_hull("seed"), 4.0, 8, taper=1.0)
    assert np.array_equal(prism.draft, np.tile(boat.load_hull("seed").draft, 8))


def test_rao_has_one_default_wave_height():
    import inspect

    from motionsim.cli import boat as cli_boat

    assert inspect.signature(boat.rao).parameters["height_m"].default == boat.RAO_HEIGHT_M == 0.02
    assert "RAO_HEIGHT_M" in inspect.getsource(cli_boat)
