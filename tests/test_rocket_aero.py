"""Aerodynamics from the geometry: Barrowman's closed forms, the skin-friction formulas, and
OpenRocket's own stored flights of three of its example rockets (hand-built here from their .ork)."""

import math
import xml.etree.ElementTree as ET
import zipfile
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

from motionsim.core.errors import InputError
from motionsim.models.rocket.design import aero
from motionsim.models.rocket.design.components import (
    BodyTube, FinSet, LaunchLug, NoseCone, Parachute, PodSet, RailButton, Rocket, Stage, Streamer, TubeFinSet,
)

ORK_DIRS = [Path(__file__).resolve().parent / "data" / "ork"]  # the shared examples (its README)


def simple_rocket():
    """OpenRocket's "A simple model rocket": ogive nose, one tube, three rounded fins, a lug."""
    nose = NoseCone(name="Nose cone", shape="ogive", shape_param=1.0, length_m=0.1, aft_radius_m=0.0125,
                    thickness_m=0.002, shoulder_radius_m=0.0115, shoulder_length_m=0.02, shoulder_thickness_m=0.002,
                    shoulder_capped=True)
    fins = FinSet(name="Fins", count=3, root_chord_m=0.0508, tip_chord_m=0.0508, sweep_m=0.0254, span_m=0.03,
                  thickness_m=0.002, cross_section="rounded", position_from="bottom", material="cardboard")
    lug = LaunchLug(name="Launch lug", outer_radius_m=0.0035, length_m=0.035, thickness_m=0.001)
    body = BodyTube(name="Body tube", length_m=0.3, outer_radius_m=0.0125, thickness_m=0.001, children=[lug, fins])
    return Rocket(name="A simple model rocket", stages=[Stage("Sustainer", [nose, body])])


def dual_rocket():
    """OpenRocket's "Dual parachute deployment": a long ogive, four tubes, square fins, rail buttons."""
    r = 0.028321
    nose = NoseCone(name="Nose cone", shape="ogive", length_m=0.28321, aft_radius_m=r, thickness_m=9.906e-4,
                    material="fibreglass")
    tubes = [BodyTube(name=f"Body tube {i + 1}", length_m=ln, outer_radius_m=r, thickness_m=9.906e-4)
             for i, ln in enumerate((0.4064, 0.0254, 0.3048, 0.4572))]
    tubes[-1].children = [
        FinSet(name="Fins", count=3, root_chord_m=0.1524, tip_chord_m=0.0889, sweep_m=0.04399409051224947,
               span_m=0.0762, thickness_m=0.0023622, cross_section="square", position=-0.0020066,
               position_from="bottom"),
        RailButton(name="Rail buttons", outer_diameter_m=0.0097, inner_diameter_m=0.008, height_m=0.0097, count=2,
                   separation_m=0.381, position=0.0635, position_from="top"),
    ]
    return Rocket(name="Dual parachute deployment", stages=[Stage("Sustainer", [nose, *tubes])])


def tube_fin_rocket():
    """OpenRocket's "Tube fin rocket": six tube fins (auto radius: touching the body and each other)."""
    r = 0.0123952
    nose = NoseCone(name="Nose cone", shape="ogive", length_m=0.119888, aft_radius_m=r, thickness_m=0.00116078)
    tf = TubeFinSet(name="Tube fins", count=6, length_m=0.0762, thickness_m=3.302e-4, position_from="bottom")
    lug = LaunchLug(name="Launch lug", outer_radius_m=0.0021971, length_m=0.060325, thickness_m=2.159e-4,
                    position=0.1016, position_from="middle")
    body = BodyTube(name="Body tube", length_m=0.4572, outer_radius_m=r, thickness_m=3.302e-4, children=[tf, lug])
    return Rocket(name="Tube fin rocket", stages=[Stage("Sustainer", [nose, body])])


DESIGNS = {"A simple model rocket": simple_rocket, "Dual parachute deployment": dual_rocket,
           "Tube fin rocket": tube_fin_rocket}


@lru_cache(maxsize=None)
def stored_flights(design):
    """Every stored simulation of an example .ork: {name: {column: array}} (columns from ``types``)."""
    path = ORK_DIRS[0] / f"{design}.ork"
    with zipfile.ZipFile(path) as z:
        root = ET.fromstring(z.read("rocket.ork"))
    out = {}
    for sim in root.iter("simulation"):
        db = sim.find("flightdata/databranch")
        types = db.get("types").split(",")
        rows = np.array([[float(v) for v in dp.text.split(",")] for dp in db.iter("datapoint")])
        out[sim.findtext("name")] = {t: rows[:, i] for i, t in enumerate(types)}
    return out


def ascent_points(d, machs):
    """Indices of the stored ascent (before apogee, off the pad) nearest each Mach number."""
    t, m = d["Time"], d["Mach number"]
    up = np.where((t > 0.2) & (t < t[np.nanargmax(d["Altitude"])]))[0]
    for target in machs:
        i = up[np.argmin(abs(m[up] - target))]
        if abs(m[i] - target) < 0.02:
            yield i


def stored_nu(d, i, rocket):
    """The kinematic viscosity OpenRocket flew with at point ``i``, from its stored Reynolds number."""
    v = d["Mach number"][i] * d["Speed of sound"][i]
    return v * aero.aerodynamic_length(aero._model(rocket)) / d["Reynolds number"][i]


# ---- closed forms ---------------------------------------------------------------------------

def nosed(shape, length, param=1.0, radius=0.0125, children=()):
    return Rocket(stages=[Stage(components=[NoseCone(shape=shape, shape_param=param, length_m=length, aft_radius_m=radius),
                                            BodyTube(length_m=0.4, outer_radius_m=radius, children=list(children))])])


@pytest.mark.parametrize("shape,param,cp_over_l", [
    ("conical", 1.0, 2 / 3), ("ogive", 1.0, 0.466), ("ellipsoid", 1.0, 1 / 3), ("power", 0.5, 0.5),
    ("haack", 0.0, 0.5), ("parabolic", 1.0, 7 / 15),
])
def test_nose_cna_is_two_and_cp_is_barrowmans(shape, param, cp_over_l):
    """Barrowman: any nose on a tube of its base diameter has CNa = 2; its CP is 2/3 L for a cone,
    0.466 L for a tangent ogive (fineness ~5), 1/3 L for an ellipsoid, 1/2 L for a paraboloid and a
    Von Karman, 7/15 L for the parabolic series."""
    ln = 0.125
    nrm = aero.normal_force(nosed(shape, ln, param), 0.3)
    name, cna, cp = nrm.parts[0]
    assert cna == pytest.approx(2.0, rel=1e-9)
    assert cp / ln == pytest.approx(cp_over_l, abs=0.002)
    assert len(nrm.parts) == 1 and nrm.cp_m == pytest.approx(cp)   # a tube adds no linear normal force


def test_transition_cna_from_the_areas():
    """A conical shoulder from radius r0 to r1: CNa = 2 (r1^2 - r0^2) / r_ref^2, at the centroid of its
    missing volume; a boattail's is negative."""
    from motionsim.models.rocket.design.components import Transition
    r0, r1, ln = 0.01, 0.02, 0.05
    tr = Transition(shape="conical", length_m=ln, fore_radius_m=r0, aft_radius_m=r1)
    rk = Rocket(stages=[Stage(components=[NoseCone(shape="conical", length_m=0.1, aft_radius_m=r0),
                                          BodyTube(length_m=0.2, outer_radius_m=r0), tr,
                                          BodyTube(length_m=0.2, outer_radius_m=r1)])])
    part = next(p for p in aero.normal_force(rk, 0.2).parts if p[0] == tr.name)
    assert part[1] == pytest.approx(2 * (r1 ** 2 - r0 ** 2) / r1 ** 2)
    vol = math.pi * ln / 3 * (r0 ** 2 + r0 * r1 + r1 ** 2)
    a0, a1 = math.pi * r0 ** 2, math.pi * r1 ** 2
    assert part[2] == pytest.approx(tr.x + (ln * a1 - vol) / (a1 - a0), abs=1e-6)


def test_fin_cna_and_cp_are_barrowmans_closed_forms():
    """Four trapezoidal fins (root a, tip b, sweep m, span s) on a tube of radius R, subsonic:
    CNa = (1 + R/(s+R)) 4N (s/d)^2 / (1 + sqrt(1 + (2 l_m/(a+b))^2)) with l_m the mid-chord line,
    at X = X_B + m(a+2b)/(3(a+b)) + (a+b - ab/(a+b))/6."""
    a, b, m, s, big_r, n = 0.06, 0.03, 0.025, 0.05, 0.0125, 4
    fins = FinSet(name="fins", count=n, root_chord_m=a, tip_chord_m=b, sweep_m=m, span_m=s, position_from="bottom")
    nrm = aero.normal_force(nosed("ogive", 0.1, children=[fins]), 0.0)
    d = 2 * big_r
    lm = math.hypot(m + b / 2 - a / 2, s)
    k = 1 + big_r / (s + big_r)
    assert k == aero.interference_factor(big_r, s) == pytest.approx(1.2)
    cna = k * 4 * n * (s / d) ** 2 / (1 + math.sqrt(1 + (2 * lm / (a + b)) ** 2))
    xb = 0.5 - a
    x = xb + m * (a + 2 * b) / (3 * (a + b)) + (a + b - a * b / (a + b)) / 6
    _, f_cna, f_cp = nrm.parts[1]
    assert f_cna == pytest.approx(cna, rel=1e-9)
    assert f_cp == pytest.approx(x, abs=1e-4)
    # the whole rocket: the CNa-weighted mean of nose and fins
    x_nose = nrm.parts[0][2]
    assert nrm.cp_m == pytest.approx((2 * x_nose + cna * f_cp) / (2 + cna))


def test_fin_compressibility_and_count():
    """Prandtl-Glauert in Diederich's formula (beta^2 = 1 - M^2) and 2A/(beta A_ref) supersonic, with
    the joining polynomial continuous; five to eight fins lose some lift to each other."""
    s, area, cg, aref = 0.05, 0.00225, 0.98, 4.9e-4
    b = s * s / (area * cg)
    for mach in (0.0, 0.5, 0.8):
        beta2 = 1 - mach ** 2
        assert aero.fin_cna1(mach, s, area, cg, aref) == pytest.approx(
            2 * math.pi * s * s / aref / (1 + math.sqrt(1 + beta2 * b * b)))
    for mach in (1.5, 2.0, 3.0):
        assert aero.fin_cna1(mach, s, area, cg, aref) == pytest.approx(2 * area / (math.sqrt(mach ** 2 - 1) * aref))
    for edge in (0.9, 1.5):
        lo, hi = aero.fin_cna1(edge - 1e-7, s, area, cg, aref), aero.fin_cna1(edge + 1e-7, s, area, cg, aref)
        assert lo == pytest.approx(hi, rel=1e-5)
    assert [aero.fin_count_factor(n) for n in (3, 4, 6, 8)] == pytest.approx([1.5, 2.0, 3 * 0.913, 4 * 0.81])
    assert aero.fin_cp_fraction(0.3, 2.0) == 0.25
    assert aero.fin_cp_fraction(2.5, 2.0) == pytest.approx((2 * math.sqrt(5.25) - 0.67) / (4 * math.sqrt(5.25) - 1))
    assert aero.fin_cp_fraction(2.0 - 1e-9, 2.0) == pytest.approx(aero.fin_cp_fraction(2.0, 2.0), abs=1e-6)


def test_skin_friction_formulas():
    """Turbulent 1/(1.50 ln Re - 5.6)^2, laminar 1.328/sqrt(Re) (perfect finish), the roughness limit
    0.032 (k/L)^0.2, and 1 - 0.1 M^2 subsonic."""
    for re in (1e5, 1e6, 1e7):
        assert aero.friction_coefficient(re) == pytest.approx(1 / (1.50 * math.log(re) - 5.6) ** 2)
    assert aero.friction_coefficient(1e6) == pytest.approx(0.004372, rel=1e-3)
    assert aero.friction_coefficient(1e5, perfect_finish=True) == pytest.approx(1.328 / math.sqrt(1e5))
    assert aero.friction_coefficient(2e6, perfect_finish=True) == pytest.approx(
        1 / (1.5 * math.log(2e6) - 5.6) ** 2 - 1700 / 2e6)
    assert aero.friction_coefficient(1e6, 0.5) == pytest.approx(0.975 / (1.50 * math.log(1e6) - 5.6) ** 2)
    assert aero.roughness_cf(60e-6, 0.4) == pytest.approx(0.032 * (60e-6 / 0.4) ** 0.2)
    assert aero.roughness_cf(60e-6, 0.4) == pytest.approx(0.005500, rel=1e-3)
    assert aero.FINISH_ROUGHNESS_M["normal"] == 60e-6 and aero.FINISH_ROUGHNESS_M["rough"] == 500e-6


def test_stagnation_and_base_drag():
    assert aero.stagnation_cd(0.0) == pytest.approx(0.85)
    assert aero.base_cd(0.0) == pytest.approx(0.12) and aero.base_cd(1.0) == pytest.approx(0.25)
    assert aero.base_cd(2.0) == pytest.approx(0.125)


def test_recovery_drag_areas():
    """Parachute: Cd 0.8 (auto) on the canopy disc; streamer: OpenRocket's Cd from the strip length
    and the material's surface density."""
    assert aero.parachute_cda(Parachute(diameter_m=0.3)) == pytest.approx(0.8 * math.pi * 0.15 ** 2)
    assert aero.parachute_cda(Parachute(diameter_m=1.0668, cd=1.5)) == pytest.approx(1.5 * math.pi * 0.5334 ** 2)
    st = Streamer(strip_length_m=0.5, strip_width_m=0.05)   # ripstop nylon, 0.067 kg/m^2
    cd = 0.034 * (0.067 + 0.025) / 0.105 * 1.5 / 0.5
    assert aero.streamer_cda(st) == pytest.approx(cd * 0.025)


def test_pods_count_on_their_own_axes():
    """Two pods, each a nose and a tube, add two noses' CNa on the pods' radius and their drag."""
    body = simple_rocket()
    base = aero.normal_force(body, 0.3)
    pod = PodSet(name="pods", count=2, radial_offset_m=0.03, position=0.15, children=[
        NoseCone(name="pod nose", shape="conical", length_m=0.03, aft_radius_m=0.006),
        BodyTube(name="pod tube", length_m=0.08, outer_radius_m=0.006)])
    with_pods = simple_rocket()
    with_pods.stages[0].components[1].children.append(pod)
    nrm = aero.normal_force(with_pods, 0.3)
    pn = next(p for p in nrm.parts if p[0] == "pod nose")
    assert pn[1] == pytest.approx(2 * 2 * (0.006 / 0.0125) ** 2)
    assert nrm.cn_alpha == pytest.approx(base.cn_alpha + pn[1])
    assert aero.drag(with_pods, 0.3).cd > aero.drag(body, 0.3).cd + 0.05


def test_tables_and_bad_input():
    t = aero.tables(simple_rocket(), np.linspace(0.0, 3.0, 31))
    for col in ("cn_alpha", "cp_m", "cd_off", "cd_on", "cd_friction", "cd_pressure", "cd_base"):
        assert np.all(np.isfinite(t[col])), col
    assert np.array_equal(t["cd_on"], t["cd_off"])
    np.testing.assert_allclose(t["cd_off"], t["cd_friction"] + t["cd_pressure"] + t["cd_base"])
    assert t["cd_off"][11] > 1.2 * t["cd_off"][3]          # the transonic rise (Mach 1.1 vs 0.3)
    assert aero.reference(simple_rocket()) == pytest.approx((math.pi * 0.0125 ** 2, 0.025))
    with pytest.raises(InputError):
        aero.tables(simple_rocket(), [-0.1])
    with pytest.raises(InputError):
        aero.drag(simple_rocket(), 0.3, kinematic_viscosity=0.0)


# ---- OpenRocket's stored flights ------------------------------------------------------------

CASES = [("A simple model rocket", "Simulation 5"), ("Dual parachute deployment", "Simulation 3"),
         ("Tube fin rocket", "Simulation 1")]


@pytest.mark.parametrize("design,sim", CASES)
def test_cp_and_cd_match_openrocket(design, sim):
    """At stored Mach numbers 0.1, 0.3, 0.8 and (the J570 flight) 1.0 and 1.1: our CP at the stored
    angle of attack within 2 mm of OpenRocket's, Cd within 1.5 % and each of its parts within
    0.006 (their stored resolution is 0.001)."""
    rk = DESIGNS[design]()
    d = stored_flights(design)[sim]
    seen = 0
    for i in ascent_points(d, (0.1, 0.3, 0.8, 1.0, 1.1)):
        mach = d["Mach number"][i]
        nrm = aero.normal_force(rk, mach)
        assert nrm.cp_at(d["Angle of attack"][i]) == pytest.approx(d["CP location"][i], abs=0.002)
        dr = aero.drag(rk, mach, speed_of_sound=d["Speed of sound"][i], kinematic_viscosity=stored_nu(d, i, rk))
        assert dr.cd == pytest.approx(d["Drag coefficient"][i], rel=0.015)
        for part, col in (("friction", "Friction"), ("pressure", "Pressure"), ("base", "Base")):
            assert getattr(dr, part) == pytest.approx(d[f"{col} drag coefficient"][i], abs=0.006), part
        seen += 1
    assert seen >= 2


def test_base_drag_unchanged_while_the_motor_burns():
    """OpenRocket keeps the full base drag 0.12 + 0.13 M^2 while thrusting: the stored base drag of
    the simple rocket during the C6's burn is that of the coast at the same Mach."""
    d = stored_flights("A simple model rocket")["Simulation 5"]
    burn = (d["Thrust"] > 1.0) & (d["Time"] > 0.1)
    m = d["Mach number"][burn]
    np.testing.assert_allclose(d["Base drag coefficient"][burn], 0.12 + 0.13 * m ** 2, atol=0.0011)
    rk = simple_rocket()
    assert aero.drag(rk, 0.2, thrusting=True).cd == aero.drag(rk, 0.2, thrusting=False).cd


@pytest.mark.parametrize("design", list(DESIGNS))
def test_pitch_damping_matches_openrocket(design):
    """OpenRocket's stored pitch-damping coefficient is K (q/v)^2 with our K (about the nose tip, as
    OpenRocket 24.12 takes it): the median of stored/(q/v)^2 within 1 %."""
    rk = DESIGNS[design]()
    ks = []
    for d in stored_flights(design).values():
        v = d["Mach number"] * d["Speed of sound"]
        q, coef, cm = d["Pitch rate"], d["Pitch damping coefficient"], d["Pitch moment coefficient"]
        # four significant digits are stored below 0.001; a capped value equals the pitch moment
        ok = np.isfinite(coef) & (abs(q) > 0.01) & (v > 15) & (abs(coef) > 2e-5) & (abs(coef) < 9.99e-4) \
            & (abs(abs(coef) - abs(cm)) > 1e-4)
        ks.extend(abs(coef[ok]) / (q[ok] / v[ok]) ** 2)
    assert len(ks) > 20
    assert np.median(ks) == pytest.approx(aero.damping(rk), rel=0.01)
