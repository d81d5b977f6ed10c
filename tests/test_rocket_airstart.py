"""Air-starts and placed clusters: a stage lit at a time of the flight, from the flags and from a TOML
design; a cluster on a ring of a given radius or at given positions (its inertia by hand, the same
flight either way); and the bad inputs (one line naming the field, exit 2 / HTTP 422)."""

import copy
import math
from pathlib import Path

import numpy as np
import pytest

from motionsim.models.rocket import RocketParams, run
from motionsim.models.rocket.design import read_ork, read_toml, write_toml
from motionsim.models.rocket.design.components import InnerTube
from motionsim.models.rocket.design.mass import cluster_motors, component_mass
from motionsim.models.rocket.motordb import resolve_motor

ORK = Path(__file__).resolve().parent / "data" / "ork"
THREE = ORK / "Three stage low power rocket.ork"
CLUSTER = ORK / "Clustered motors.ork"
BOOSTERS = "Estes C6-0; Estes C6-0"
R = 0.015  # a ring radius that fits three 19 mm tubes in the 53 mm body without overlap


def _toml(tmp_path, rocket, name="d.toml"):
    p = tmp_path / name
    p.write_text(write_toml(rocket))
    return str(p)


def _momentum_check(res, t_ign, motor):
    """Over the burn of a vertical flight: the measured gain of vertical speed, plus the gravity loss
    g t_b and the drag loss (the integral of D/m), against the rocket equation (I / m_p) ln(m0 / m1)."""
    t = res.t
    a, b = np.searchsorted(t, t_ign), np.searchsorted(t, t_ign + motor.burnout_time)
    m1 = float(res["mass"][b])            # burnt out: the loaded mass less the propellant
    m0 = m1 + motor.propellant_kg
    ts = np.r_[t[a], t[a + 1:b + 1]]      # (the sample at t_ign is the stack's, before the separation)
    dm = np.r_[res["drag"][a] / m0, res["drag"][a + 1:b + 1] / res["mass"][a + 1:b + 1]]
    gain = res["vz"][b] - res["vz"][a] + 9.80665 * (t[b] - t[a]) + np.trapezoid(dm, ts)
    return gain, motor.total_impulse / motor.propellant_kg * math.log(m0 / m1)


def test_an_air_start_at_a_time_lights_then_and_gains_the_rocket_equation_s_speed(tmp_path):
    """The sustainer lit 8 s after launch (the boosters burnt out at 3.7 s): no thrust before 8 s,
    thrust from then on, its burnout and figures at 8 s + the burn; the same flight from a TOML design
    whose sustainer says ignition_event = "launch", ignition_delay_s = 8."""
    c6 = resolve_motor("Estes C6-7")
    flags = dict(motor="Estes C6-7", stage_motors=BOOSTERS, wind_mps=0.0, angle_deg=90.0)
    res = run(RocketParams(design=str(THREE), stage_ignitions="launch + 8; automatic", **flags))
    t, th = res.t, res["thrust"]
    assert th[(t > 2 * resolve_motor("Estes C6-0").burnout_time + 0.01) & (t < 8.0)].max() == 0.0
    assert th[(t > 8.0) & (t < 8.05)].min() > 0.0
    s = res.summary
    assert s["stage_1_ignition_time_s"] == 8.0 and s["stage_1_burnout_time_s"] == pytest.approx(8.0 + c6.burnout_time)
    assert s["stage_2_separation_time_s"] == 8.0
    gain, ideal = _momentum_check(res, 8.0, c6)
    assert gain == pytest.approx(ideal, rel=0.01)
    r = copy.deepcopy(read_ork(THREE).rocket)
    r.stages[0].ignition_event, r.stages[0].ignition_delay_s = "launch", 8.0
    path = _toml(tmp_path, r)
    assert read_toml(Path(path)).stages[0].ignition_event == "launch"
    toml = run(RocketParams(design=path, **flags)).summary
    assert toml["stage_1_apogee_m"] == pytest.approx(s["stage_1_apogee_m"], rel=1e-6)
    assert toml["stage_1_ignition_time_s"] == 8.0


def test_a_stage_lit_at_the_burnout_below_plus_a_delay_from_the_flags():
    """--stage-ignitions "burnout + 1.5; automatic": the sustainer lit 1.5 s after the middle stage burns out."""
    tb = resolve_motor("Estes C6-0").burnout_time
    s = run(RocketParams(design=str(THREE), motor="Estes C6-7", stage_motors=BOOSTERS,
                         stage_ignitions="burnout + 1.5; automatic")).summary
    assert s["stage_1_ignition_time_s"] == pytest.approx(2 * tb + 1.5)
    assert s["stage_2_ignition_time_s"] == pytest.approx(tb)


def test_an_air_start_at_an_altitude_on_the_way_up(tmp_path):
    """--stage-ignitions "altitude 300 + 0.5; automatic": the sustainer is lit 0.5 s after the stack
    climbs through 300 m (no thrust until then), the boosters having separated at its ignition; the same
    from a TOML design's ignition_event = "altitude 300"."""
    flags = dict(motor="Estes C6-7", stage_motors=BOOSTERS, wind_mps=0.0, angle_deg=90.0)
    res = run(RocketParams(design=str(THREE), stage_ignitions="altitude 300 + 0.5; automatic", **flags))
    s = res.summary
    t_ign = s["stage_1_ignition_time_s"]
    assert float(np.interp(t_ign - 0.5, res.t, res["z"])) == pytest.approx(300.0, abs=0.2)
    assert res["thrust"][(res.t > 3.8) & (res.t < t_ign)].max() == 0.0 < res["thrust"][res.t > t_ign][0]
    assert s["stage_2_separation_time_s"] == t_ign
    r = copy.deepcopy(read_ork(THREE).rocket)
    r.stages[0].ignition_event, r.stages[0].ignition_delay_s = "altitude 300", 0.5
    toml = run(RocketParams(design=_toml(tmp_path, r), **flags)).summary
    assert toml["stage_1_ignition_time_s"] == pytest.approx(t_ign, rel=1e-9)


def test_two_stages_burning_at_once(tmp_path):
    """A two-stage rocket whose sustainer is lit at launch with its booster (separating at the booster's
    burnout): the thrust is the two motors' summed while both burn, the sustainer's alone after, and the
    stack's mass at the separation is the sustainer's plus the booster's."""
    from motionsim.models.rocket.design.layout import layout

    r = copy.deepcopy(read_ork(THREE).rocket)
    r.stages = [r.stages[0], r.stages[2]]
    r.stages[1].separation_event = "burnout"
    res = run(RocketParams(design=_toml(tmp_path, layout(r)), motor="Estes C6-7", stage_motors="Estes B6-0",
                           stage_ignitions="launch", wind_mps=0.0, angle_deg=90.0))
    top, low = resolve_motor("Estes C6-7"), resolve_motor("Estes B6-0")
    s = res.summary
    assert s["stage_1_ignition_time_s"] == s["stage_2_ignition_time_s"] == 0.0
    assert s["stage_2_separation_time_s"] == pytest.approx(low.burnout_time)
    for t_k, th in zip(res.t, res["thrust"]):
        want = top.thrust_at(t_k) + (low.thrust_at(t_k) if t_k < low.burnout_time else 0.0)
        assert th == pytest.approx(want, rel=1e-9, abs=1e-9)
    sep = res.event("separation").t
    before, after = res["mass"][res.t <= sep][-1], res["mass"][res.t > sep][0]
    assert before == pytest.approx(after + res.stage_flights[2]["mass"][0], rel=0.01)


def _three_ring(positions=False):
    r = copy.deepcopy(read_ork(CLUSTER).rocket)
    mount = next(c for c in r.walk() if isinstance(c, InnerTube) and c.tube_count == 4)
    mount.cluster = "3-ring"
    if positions:  # the same ring, given tube by tube, turned by 30 degrees (the inertia does not change)
        mount.cluster_positions_m = [(R * math.cos(math.radians(30 + 120 * k)), R * math.sin(math.radians(30 + 120 * k)))
                                     for k in range(3)]
    else:
        mount.cluster_radius_m = R
    return r, mount


def test_a_ring_of_three_motors_at_a_radius_has_the_inertia_by_hand():
    """Three motors at 120 degrees on a ring of radius R: about the pitch axis each adds m z_k^2, summed
    3 m R^2 / 2, to three motors' own inertia m (r^2/4 + l^2/12); the tubes likewise."""
    _, mount = _three_ring()
    m = resolve_motor("Estes C6-5")
    got = cluster_motors(mount, m, 0.024, 0.3, 3)
    r, ln = m.diameter_m / 2, m.length_m
    offset = sum(0.024 * (R * math.sin(2 * math.pi * k / 3)) ** 2 for k in range(3))
    assert offset == pytest.approx(1.5 * 0.024 * R * R)
    assert got.mass == pytest.approx(0.072) and got.cg == pytest.approx(0.3 + ln / 2)
    assert got.inertia == pytest.approx(3 * 0.024 * (r * r / 4 + ln * ln / 12) + offset, rel=1e-12)
    single = copy.deepcopy(mount)
    single.cluster, single.cluster_radius_m = "single", None
    one, three = component_mass(single, 0.0265), component_mass(mount, 0.0265)
    assert three.mass == pytest.approx(3 * one.mass)
    assert three.inertia == pytest.approx(3 * one.inertia + 1.5 * one.mass * R * R, rel=1e-12)


def test_positions_on_the_ring_fly_the_same_flight_as_the_ring(tmp_path):
    ring = run(RocketParams(design=_toml(tmp_path, _three_ring()[0], "ring.toml"), motor="Estes C6-5")).summary
    pos_path = _toml(tmp_path, _three_ring(positions=True)[0], "pos.toml")
    assert "cluster_positions_m" in Path(pos_path).read_text()
    pos = run(RocketParams(design=pos_path, motor="Estes C6-5")).summary
    assert pos["apogee_m"] == pytest.approx(ring["apogee_m"], rel=1e-9)
    assert pos["flight_time_s"] == pytest.approx(ring["flight_time_s"], rel=1e-9)
    four = run(RocketParams(design=str(CLUSTER), motor="Estes C6-5")).summary
    assert four["apogee_m"] > ring["apogee_m"]  # four motors lift the same rocket higher than three


def _cluster_edit(**kw):
    def make(tp):
        r, mount = _three_ring()
        mount.cluster_radius_m = None
        for k, v in kw.items():
            setattr(mount, k, v)
        return _toml(tp, r)
    return make


def _stage_edit(**kw):
    def make(tp):
        text = write_toml(read_ork(THREE).rocket)
        head, sep, rest = text.partition('name = "Sustainer"\n')
        extra = "".join(f"{k} = {v!r}\n".replace("'", '"') for k, v in kw.items())
        p = tp / "s.toml"
        p.write_text(head + sep + extra + rest)
        return str(p)
    return make


@pytest.mark.parametrize("make, flags, field", [
    (_cluster_edit(cluster_radius_m=0.02), [], "cluster_radius_m"),                       # beyond the body tube
    (_cluster_edit(cluster_radius_m=0.008), [], "cluster_radius_m"),                      # tubes overlapping
    (_cluster_edit(cluster_positions_m=[(0.02, 0.0), (-0.02, 0.0)]), [], "cluster_positions_m"),  # outside
    (_cluster_edit(cluster_positions_m=[(0.014, 0.0), (0.0, 0.014)]), [], "cluster_positions_m"),  # off the axis
    (lambda tp: str(THREE), ["--stage-motors", BOOSTERS, "--stage-ignitions", "launch + 1; automatic"],
     "separation_event"),                                          # the middle stage would part before the lowest
    (lambda tp: str(THREE), ["--stage-motors", BOOSTERS, "--stage-ignitions", "soon; automatic"], "stage_ignitions"),
    (lambda tp: str(THREE), ["--stage-motors", BOOSTERS, "--stage-ignitions", "launch + 9"], "stage_ignitions"),
    (lambda tp: str(THREE), ["--stage-ignitions", "launch + 9; automatic"], "stage_ignitions"),  # not staged
    (lambda tp: str(THREE), ["--stage-motors", BOOSTERS, "--stage-ignitions", "altitude 150; automatic"],
     "ignition"),                                                                          # passed while boosting
    (lambda tp: str(THREE), ["--stage-motors", BOOSTERS, "--stage-ignitions", "altitude 5000; automatic"],
     "ignition"),                                                                          # never reached
    (lambda tp: str(THREE), ["--stage-motors", BOOSTERS, "--stage-ignitions", "altitude -5; automatic"],
     "stage_ignitions"),
    (_stage_edit(ignition_event="apogee"), ["--stage-motors", BOOSTERS], "ignition_event"),
    (_stage_edit(ignition_delay_s=-2.0), ["--stage-motors", BOOSTERS], "ignition_delay_s"),
])
def test_bad_air_starts_and_clusters_one_line_exit_2(run_cli, tmp_path, make, flags, field):
    rc, out, err = run_cli("rocket", "--design", make(tmp_path), "--motor", "Estes C6-5", *flags)
    assert rc == 2, (out, err)
    lines = [x for x in err.strip().splitlines() if x]
    assert len(lines) == 1 and (field in lines[0] or field.replace("_", "-") in lines[0]), err
    assert "Traceback" not in err


def test_the_web_refuses_a_bad_air_start_with_422():
    pytest.importorskip("fastapi")
    from fastapi.testclient import TestClient

    from motionsim.web import create_app

    with TestClient(create_app(logbook=None)) as c:
        r = c.post("/api/rocket/design", params={"filename": THREE.name}, content=THREE.read_bytes(),
                   headers={"content-type": "application/octet-stream"})
        assert r.status_code == 200, r.text
        key = r.json()["design"]
        r = c.post("/api/rocket/run", json={"params": {"design": key, "stage_motors": BOOSTERS,
                                                       "stage_ignitions": "launch + 0.5; automatic"}})
        # (lit at 0.5 s, the sustainer would leave the middle stage before the lowest has left it)
        assert r.status_code == 422 and "separation_event" in r.text
        r = c.post("/api/rocket/run", json={"params": {"design": key, "stage_motors": BOOSTERS, "motor": "Estes C6-7",
                                                       "stage_ignitions": "launch + 8; automatic"}})
        assert r.status_code == 200, r.text
        assert r.json()["summary"]["stage_1_ignition_time_s"] == 8.0
        r, mount = _three_ring()
        mount.cluster_radius_m = 0.02  # past the body tube's inside
        r = c.post("/api/rocket/design", params={"filename": "wide.toml"}, content=write_toml(r).encode(),
                   headers={"content-type": "application/octet-stream"})
        if r.status_code == 200:
            r = c.post("/api/rocket/run", json={"params": {"design": r.json()["design"], "motor": "Estes C6-5"}})
        assert r.status_code == 422 and "cluster_radius_m" in r.text, r.text
