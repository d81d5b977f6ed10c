"""The boat's hydrodynamics: the strip method against closed forms and against Capytaine."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from motionsim.models import boat
from motionsim.models.boat.hydro import HydroCoefficients, linear_rao, natural_period, section_coefficients
from motionsim.models.boat.hydro.build import OMEGAS, hull_sections, strip_for

DATA = Path(__file__).parent / "data" / "capytaine"
RHO, G = 1025.0, 9.8


def test_semicircle_infinite_frequency_heave_added_mass_is_half_the_displaced_mass_of_a_circle():
    th = np.linspace(math.pi, 2 * math.pi, 61)
    c = section_coefficients([np.column_stack([np.cos(th), np.sin(th)])], [1.0, 3.0], h=0.05)
    assert c["added_mass_inf"][1, 1] == pytest.approx(RHO * math.pi / 2, rel=0.01)
    # the exciting force by the Haskind relation equals the one from the diffraction potential
    np.testing.assert_allclose(np.abs(c["excitation_haskind"][:, 1]), np.abs(c["excitation"][:, 1]), rtol=0.01)
    assert np.all(c["damping"][:, 1, 1] > 0)


def _capytaine(name):
    d = json.loads((DATA / f"{name}.json").read_text())
    rows = d["rows"][::-1]                                    # ascending omega
    exc = np.array([np.array(r["excitation_re"]) + 1j * np.array(r["excitation_im"]) for r in rows])
    a = np.array([r["added_mass"] for r in rows])
    coef = HydroCoefficients(np.array([r["omega"] for r in rows]), a, np.array([r["damping"] for r in rows]), exc,
                             a[-1], source=f"capytaine {d['capytaine_version']}", hull=name)
    return d, coef


def _hull_6m(d):
    """The Capytaine body as bottles: the half-section's drafts at x = 0.05 ... 0.95 m, each 0.1 m x 6 m."""
    if d["body"] == "barge":
        xs, dr = np.round(np.arange(0.05, 1.0, 0.1), 2), np.full(10, 0.5)
    else:
        h = boat.load_hull("seed")
        xs, dr = h.x, h.draft
    return xs, dr


@pytest.mark.parametrize("name", ["barge", "seed"])
def test_strip_method_against_capytaine(name):
    """Natural periods with added mass within 10 % (heave, roll); linear RAO peak period within 10 % and
    height within 25 %; G at the centre of buoyancy (GM = BM) as the issue's comparison."""
    d, capy = _capytaine(name)
    xs, dr = _hull_6m(d)
    area = np.full(xs.size, 0.6)
    strip = strip_for(name, hull_sections(xs, np.zeros(xs.size), dr, area), RHO, G)
    mass = RHO * 2 * np.sum(area * dr)
    inertia = RHO * 2 * np.sum(area * dr * xs ** 2)
    kb_n = RHO * G * area
    k_heave = 2 * kb_n.sum()
    k_roll = 2 * np.sum(kb_n * xs ** 2)                        # G at B
    zg = -(np.max(dr) - boat.Hull(name, xs, dr).kb(area))     # G at B, below the waterline
    cs, cc = strip.about(zg), capy.about(zg)
    for dof, inert, k in ((1, mass, k_heave), (2, inertia, k_roll)):
        ts, _, zs = natural_period(cs, inert, k, dof)
        tc, _, zc = natural_period(cc, inert, k, dof)
        print(f"{name} dof {dof}: natural period strip {ts:.3f} s, Capytaine {tc:.3f} s; damping ratio {zs:.3f}, {zc:.3f}")
        assert ts == pytest.approx(tc, rel=0.10)
    om = np.linspace(capy.omega[0], capy.omega[-1], 400)
    rs = linear_rao(cs, mass, inertia, k_heave, k_roll, om)
    rc = linear_rao(cc, mass, inertia, k_heave, k_roll, om)
    for key in ("heave", "roll"):
        s, c = np.abs(rs[key]), np.abs(rc[key])
        sel = 2 * np.pi / om < 4.0
        i, j = np.argmax(np.where(sel, s, 0)), np.argmax(np.where(sel, c, 0))
        print(f"{name} {key} RAO peak: strip {s[i]:.3g} at {2 * np.pi / om[i]:.3f} s, Capytaine {c[j]:.3g} at {2 * np.pi / om[j]:.3f} s")
        assert 2 * np.pi / om[i] == pytest.approx(2 * np.pi / om[j], rel=0.10)
        assert s[i] == pytest.approx(c[j], rel=0.25)


def test_long_waves_give_a_heave_rao_of_one():
    _, info = boat.pack_info(boat.BoatParams())
    coef = info.hydro["coefficients"]
    r = linear_rao(coef, info.mass, info.inertia_r, info.k_heave, info.k_roll, [2 * math.pi / 30.0])
    assert abs(r["heave"][0]) == pytest.approx(1.0, abs=0.02)


def test_default_boat_reports_both_kinds_of_period():
    s = boat.run(boat.BoatParams(t_end_s=5.0)).summary
    assert s["hydrostatic_heave_period_s"] == pytest.approx(1.2502, abs=1e-4)
    assert s["natural_heave_period_s"] > 1.5 * s["hydrostatic_heave_period_s"]
    assert 0 < s["damping_ratio_heave"] < 1 and 0 < s["added_mass_ratio_roll"] < 2
    assert boat.run(boat.BoatParams(t_end_s=5.0, hydrodynamics="none")).summary["natural_heave_period_s"] == \
        pytest.approx(1.2502, abs=1e-4)
    assert OMEGAS[0] < 2 * math.pi / 20 and OMEGAS[-1] > 2 * math.pi / 0.5


def test_memory_fit_reproduces_the_damping_within_5_percent():
    from motionsim.models.boat.hydro.timedomain import FIT_OMEGA_MAX, radiation_fits

    for hull in ("seed", "flat-bottom", "deep-vee"):
        _, info = boat.pack_info(boat.BoatParams(hull=hull))
        coef = info.hydro["coefficients"]
        om = coef.omega[coef.omega <= FIT_OMEGA_MAX]
        for fit, d in zip(radiation_fits(coef), (1, 2)):
            b = coef.damping[coef.omega <= FIT_OMEGA_MAX, d, d]
            err = np.max(np.abs(fit.damping(om) - b)) / np.max(b)
            print(f"{hull} dof {d}: memory fit error {err:.3f} of the peak damping")
            assert err < 0.05
            assert np.all(np.roots(np.concatenate([[1.0], fit.q[::-1]])).real < 0)      # stable


def _decay_zeta(t, x):
    """Damping ratio from the log decrement of cycles 2 to 4 (the first carries the start's transient)."""
    _, v = boat.peaks(t, x)
    v = v[v > 0]
    d = [math.log(v[i] / v[i + 1]) for i in range(1, 4)]
    return float(np.mean([x / math.sqrt(4 * math.pi ** 2 + x * x) for x in d]))


def test_free_decay_settles_with_the_damping_ratio_of_the_coefficients():
    prm = boat.BoatParams(hull="flat-bottom", height_m=0.0, t_end_s=14.0)
    heave = boat.run(prm.replace(z0_m=0.01))
    roll = boat.run(prm.replace(roll0_deg=1.0))
    s = heave.summary
    zh = _decay_zeta(heave.t, heave["z"] - heave.boat_info.z_eq)
    zr = _decay_zeta(roll.t, roll["roll"])
    print(f"heave zeta {zh:.4f} (coefficients {s['damping_ratio_heave']:.4f}), roll {zr:.4f} ({s['damping_ratio_roll']:.4f})")
    assert zh == pytest.approx(s["damping_ratio_heave"], rel=0.10)
    assert zr == pytest.approx(s["damping_ratio_roll"], rel=0.10)
    assert boat.observed_period(roll.t, roll["roll"]) == pytest.approx(s["natural_roll_period_s"], rel=0.02)


def test_time_domain_with_memory_matches_the_linear_rao_for_small_waves():
    """Bottles + A_inf + the fitted memory + the wave force against [-w^2 (M + A) - i w B + C] X = F (sway held,
    as the time domain has no sway)."""
    prm = boat.BoatParams()
    periods = [1.5, 2.2, 3.0]
    c = boat.rao(prm, periods, height_m=0.002, cycles=20)
    _, info = boat.pack_info(prm)
    lr = linear_rao(info.hydro["coefficients"], info.mass, info.inertia_r, info.k_heave, info.k_roll,
                    2 * np.pi / np.array(periods), sway=False)
    np.testing.assert_allclose(c["heave_rao"], np.abs(lr["heave"]), rtol=0.03)
    np.testing.assert_allclose(np.radians(c["roll_deg_per_m"]) * 2, np.abs(lr["roll"]), rtol=0.03)


def test_a_section_the_close_fit_method_cannot_do_falls_back_to_the_bottles_and_says_so():
    """The trihull's shallow bridge between deep hulls and the catamaran's gap give negative damping
    (the catamaran's at its heave natural period, near its gap resonance): the boat runs as
    the bottle model with a note."""
    for hull in ("trihull", "catamaran"):
        s = boat.run(boat.BoatParams(hull=hull, t_end_s=5.0)).summary
        assert s["hydrodynamics"] == "none" and "damping_ratio_heave" not in s
        assert any("strip method gives negative radiation damping" in n for n in s["notes"])
    assert boat.run(boat.BoatParams(hull="seed", t_end_s=5.0)).summary["hydrodynamics"] == "strip"


@pytest.mark.parametrize("name", ["barge", "seed"])
def test_capytaine_extra_against_the_stored_reference(name):
    """The [bem] extra (Capytaine on the mesh made from the bottles, on its own frequency grid) against the
    stored reference: natural periods within 3 % (heave, roll), RAO peak period within 3 % and height within
    10 %; G at B.  Runs only where Capytaine is installed (about a minute a hull at 0.2 m panels, then cached)."""
    pytest.importorskip("capytaine")
    from motionsim.models.boat.hydro.bem import bem_for

    d, capy = _capytaine(name)
    xs, dr = _hull_6m(d)
    area = np.full(xs.size, 0.6)
    bem = bem_for(name, hull_sections(xs, np.zeros(xs.size), dr, area), RHO, G)
    print(f"{name}: {bem.info['faces']} faces (the reference {d['faces']}), {bem.omega.size} frequencies")
    mass = RHO * 2 * np.sum(area * dr)
    inertia = RHO * 2 * np.sum(area * dr * xs ** 2)
    k_heave = 2 * RHO * G * area.sum()
    k_roll = 2 * np.sum(RHO * G * area * xs ** 2)
    zg = -(np.max(dr) - boat.Hull(name, xs, dr).kb(area))
    cb, cc = bem.about(zg), capy.about(zg)
    for dof, inert, k in ((1, mass, k_heave), (2, inertia, k_roll)):
        tb, _, zb = natural_period(cb, inert, k, dof)
        tc, _, zc = natural_period(cc, inert, k, dof)
        print(f"{name} dof {dof}: natural period bem {tb:.3f} s, reference {tc:.3f} s; damping ratio {zb:.3f}, {zc:.3f}")
        assert tb == pytest.approx(tc, rel=0.03)
    om = np.linspace(capy.omega[0], capy.omega[-1], 400)
    rb = linear_rao(cb, mass, inertia, k_heave, k_roll, om)
    rc = linear_rao(cc, mass, inertia, k_heave, k_roll, om)
    for key in ("heave", "roll"):
        b, c = np.abs(rb[key]), np.abs(rc[key])
        sel = 2 * np.pi / om < 4.0
        i, j = np.argmax(np.where(sel, b, 0)), np.argmax(np.where(sel, c, 0))
        print(f"{name} {key} RAO peak: bem {b[i]:.3g} at {2 * np.pi / om[i]:.3f} s, reference {c[j]:.3g} at {2 * np.pi / om[j]:.3f} s")
        assert 2 * np.pi / om[i] == pytest.approx(2 * np.pi / om[j], rel=0.03)
        assert b[i] == pytest.approx(c[j], rel=0.10)


def test_bem_without_the_extra_is_one_clear_input_error(monkeypatch):
    """Asking for bem where Capytaine is not installed: an InputError naming the extra (the CLI's exit 2)."""
    import sys

    from motionsim.core.errors import InputError

    monkeypatch.setitem(sys.modules, "capytaine", None)          # import capytaine then raises ImportError
    with pytest.raises(InputError, match=r"motionsim\[bem\]"):
        boat.pack_info(boat.BoatParams(hydrodynamics="bem"))
