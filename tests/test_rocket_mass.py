"""Mass properties of a rocket's parts against hand sums and closed forms."""

import math

import pytest

from motionsim.models.rocket.design import (
    BodyTube, FinSet, InnerTube, MassComponent, NoseCone, Parachute, Ring, Rocket, Stage,
)
from motionsim.models.rocket.design.layout import layout
from motionsim.models.rocket.design.mass import Mass, component_mass, motor_fore_x, own_mass, structure


def test_body_tube_is_a_hollow_cylinder():
    t = BodyTube(length_m=0.3, outer_radius_m=0.0125, thickness_m=0.001, material="cardboard")
    layout(Rocket(stages=[Stage(components=[t])]))
    m = own_mass(t)
    expect = 680 * math.pi * (0.0125 ** 2 - 0.0115 ** 2) * 0.3
    assert m.mass == pytest.approx(expect, rel=1e-12)
    assert m.cg == pytest.approx(0.15)
    assert m.inertia == pytest.approx(expect * ((0.0125 ** 2 + 0.0115 ** 2) / 4 + 0.3 ** 2 / 12), rel=1e-12)


def test_solid_cone_volume_cg_and_inertia():
    """A filled conical nose: V = pi r^2 L / 3, CG 3L/4 from the tip, I = 3/20 m r^2 + 3/80 m L^2."""
    r, ln, rho = 0.02, 0.12, 1000.0
    n = NoseCone(shape="conical", length_m=ln, aft_radius_m=r, filled=True, material=rho)
    layout(Rocket(stages=[Stage(components=[n])]))
    m = own_mass(n, n=20001)
    mass = rho * math.pi * r * r * ln / 3
    assert m.mass == pytest.approx(mass, rel=1e-6)
    assert m.cg == pytest.approx(0.75 * ln, rel=1e-6)
    assert m.inertia == pytest.approx(mass * (3 / 20 * r * r + 3 / 80 * ln * ln), rel=1e-5)


def test_thin_conical_shell_cg_at_two_thirds():
    """A thin conical shell's area sits at 2/3 of its length from the tip."""
    n = NoseCone(shape="conical", length_m=0.2, aft_radius_m=0.02, thickness_m=0.0002, material=1000.0)
    layout(Rocket(stages=[Stage(components=[n])]))
    m = own_mass(n, n=20001)
    slant = math.hypot(0.2, 0.02)
    assert m.mass == pytest.approx(1000.0 * math.pi * 0.02 * slant * 0.0002, rel=0.015)  # thin-shell area x t
    assert m.cg == pytest.approx(0.2 * 2 / 3, rel=0.005)


def test_trapezoidal_fins_area_and_centroid():
    cr, ct, s, sw = 0.06, 0.03, 0.05, 0.02
    f = FinSet(count=4, root_chord_m=cr, tip_chord_m=ct, span_m=s, sweep_m=sw, thickness_m=0.003, material="balsa")
    body = BodyTube(length_m=0.3, outer_radius_m=0.02, children=[f])
    layout(Rocket(stages=[Stage(components=[body])]))
    m = own_mass(f, body_radius=0.02)
    area = (cr + ct) / 2 * s
    assert m.mass == pytest.approx(4 * 170 * area * 0.003, rel=1e-12)
    # centroid of a trapezoid along the root: (cr^2 + cr ct + ct^2 + sw (cr + 2 ct)) / (3 (cr + ct))
    xc = (cr * cr + cr * ct + ct * ct + sw * (cr + 2 * ct)) / (3 * (cr + ct))
    assert m.cg == pytest.approx(0.3 - cr + xc, rel=1e-12)


def test_parts_add_by_the_parallel_axis_rule_and_overrides_replace():
    a, b = Mass(1.0, 0.0, 0.1), Mass(3.0, 1.0, 0.2)
    s = a + b
    assert s.mass == 4.0 and s.cg == pytest.approx(0.75)
    assert s.inertia == pytest.approx(0.1 + 0.2 + 1.0 * 0.75 ** 2 + 3.0 * 0.25 ** 2)
    payload = MassComponent(mass_kg=0.05, length_m=0.02, radius_m=0.01, position=0.1, position_from="top")
    tube = BodyTube(length_m=0.4, outer_radius_m=0.02, thickness_m=0.001, children=[payload])
    layout(Rocket(stages=[Stage(components=[tube])]))
    with_payload = component_mass(tube)
    assert with_payload.mass == pytest.approx(own_mass(tube).mass + 0.05)
    tube.override_mass_kg, tube.override_subcomponents = 0.2, True
    assert component_mass(tube).mass == pytest.approx(0.2)
    tube.override_subcomponents = False
    assert component_mass(tube).mass == pytest.approx(0.25)
    tube.override_cg_m = 0.3
    assert component_mass(tube).cg == pytest.approx((0.2 * 0.3 + 0.05 * 0.11) / 0.25)


def test_recovery_mass_and_motor_position():
    chute = Parachute(diameter_m=0.3, line_count=6, line_length_m=0.3, material="ripstop nylon",
                      line_material="elastic cord")
    mount = InnerTube(length_m=0.075, outer_radius_m=0.0095, motor_mount=True, overhang_m=0.003, position=0.005,
                      position_from="bottom", children=[])
    tube = BodyTube(length_m=0.3, outer_radius_m=0.0125, children=[chute, mount, Ring(length_m=0.002)])
    r = layout(Rocket(stages=[Stage(components=[NoseCone(length_m=0.1), tube])]))
    assert own_mass(chute).mass == pytest.approx(0.067 * math.pi * 0.15 ** 2 + 6 * 0.3 * 0.0018)
    # the mount ends 5 mm aft of the tube's aft end (OpenRocket: + is aft), the motor overhangs it by 3 mm
    assert motor_fore_x(r, 0.07) == pytest.approx(0.4 + 0.005 + 0.003 - 0.07)
    assert r.stages[0].components[1].children[2].outer_radius_m == pytest.approx(0.0125 - 0.0005)
    assert structure(r).mass > 0
