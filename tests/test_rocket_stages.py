"""Staged flights and clusters: the stack's mass at separation, the times of ignition and separation, the
cluster's inertia and thrust, and the bad inputs (one line, exit 2)."""

import copy
import math
from pathlib import Path

import numpy as np
import pytest

from motionsim.core.errors import InputError
from motionsim.models.rocket import RocketParams, run
from motionsim.models.rocket.design import read_ork, write_toml
from motionsim.models.rocket.design.layout import layout
from motionsim.models.rocket.design.mass import cluster_motors, cluster_ring
from motionsim.models.rocket.motordb import resolve_motor

ORK = Path(__file__).resolve().parent / "data" / "ork"
THREE = ORK / "Three stage low power rocket.ork"
CLUSTER = ORK / "Clustered motors.ork"


def test_three_stages_from_flags_alone():
    """No stored simulation: the motors from the flags, the stages from the design."""
    res = run(RocketParams(design=str(THREE), motor="Estes C6-7", stage_motors="Estes C6-0; Estes C6-0"))
    s = res.summary
    assert s["stage_1_ignition_time_s"] == pytest.approx(2 * resolve_motor("Estes C6-0").burnout_time, abs=1e-9)
    assert s["stage_1_apogee_m"] > s["stage_2_apogee_m"] > s["stage_3_apogee_m"] > 0
    assert s["stage_2_landing_range_m"] is not None and s["stage_3_flight_time_s"] < s["stage_2_flight_time_s"]


def test_mass_is_kept_at_each_separation():
    """The stack's mass just before a separation is the upper stack's plus the separated stage's."""
    res = run(RocketParams(design=str(THREE), simulation="3"))
    seps = res.events_named("separation")
    assert len(seps) == 2
    for k, e in zip((3, 2), seps):
        before = res["mass"][res.t <= e.t][-1]   # the stack's last sample, at the separation
        after = res["mass"][res.t > e.t][0]      # the upper stack's first, one step on (its motor lit)
        booster = res.stage_flights[k]["mass"][0]
        assert before == pytest.approx(after + booster, rel=2e-4)
        assert booster < 0.5 * after


def test_a_cluster_ring_inertia_and_summed_thrust():
    """4 motors on a ring of radius R: pitch inertia 4 (m (r^2/4 + l^2/12) + m R^2 / 2); thrust 4 times
    one motor's."""
    rocket = read_ork(CLUSTER).rocket
    mount = next(c for c in rocket.walk() if getattr(c, "tube_count", 1) == 4)
    R = cluster_ring(mount)
    assert R == pytest.approx(1.1 * mount.outer_radius_m * math.sqrt(2))
    m = resolve_motor("Estes C6-5")
    got = cluster_motors(mount, m, 0.024, 0.3, 4)
    r, ln = m.diameter_m / 2, m.length_m
    assert got.mass == pytest.approx(0.096)
    assert got.inertia == pytest.approx(4 * 0.024 * (r * r / 4 + ln * ln / 12 + R * R / 2))
    res = run(RocketParams(design=str(CLUSTER), simulation="4"))
    k = int(np.argmax(res["thrust"]))
    assert res["thrust"][k] == pytest.approx(4 * m.thrust_at(res.t[k]), rel=1e-9)


def _toml(tmp_path, rocket, name="d.toml"):
    p = tmp_path / name
    p.write_text(write_toml(rocket))
    return str(p)


def _no_mount(tmp_path):
    r = copy.deepcopy(read_ork(THREE).rocket)
    for c in list(r.stages[2].components[0].children):
        if c.kind == "innertube":
            r.stages[2].components[0].children.remove(c)
    return _toml(tmp_path, layout(r))


def _never(tmp_path):
    r = copy.deepcopy(read_ork(THREE).rocket)
    r.stages[1].separation_event = "never"
    return _toml(tmp_path, r)


def _wide_cluster(tmp_path):
    r = copy.deepcopy(read_ork(CLUSTER).rocket)
    next(c for c in r.walk() if getattr(c, "tube_count", 1) == 4).cluster_scale = 1.6
    return _toml(tmp_path, r)


@pytest.mark.parametrize("make, flags, field", [
    (lambda tp: str(THREE), ["--stage-motors", "Estes C6-0"], "stage_motors"),            # one motor for two stages
    (lambda tp: str(THREE), ["--stage-motors", "Estes C6-P; Estes C6-0"], "stage_motors"),  # no charge to light it
    (lambda tp: str(ORK / "A simple model rocket.ork"), ["--stage-motors", "Estes C6-0"], "stage_motors"),
    (lambda tp: None, ["--stage-motors", "Estes C6-0"], "stage_motors"),                  # no design
    (_no_mount, ["--stage-motors", "Estes C6-0; Estes C6-0"], "stage_motors"),            # a stage with no motor
    (_never, ["--stage-motors", "Estes C6-0; Estes C6-0"], "separation_event"),
    (_wide_cluster, ["--motor", "Estes C6-5"], "cluster_scale"),                          # outside the body tube
])
def test_bad_stages_and_clusters_one_line_exit_2(run_cli, tmp_path, make, flags, field):
    design = make(tmp_path)
    argv = ["rocket", *(["--design", design] if design else []), "--motor", "Estes C6-7", *flags]
    rc, out, err = run_cli(*argv)
    assert rc == 2, (out, err)
    lines = [x for x in err.strip().splitlines() if x]
    assert len(lines) == 1 and (field in lines[0] or field.replace("_", "-") in lines[0]), err
    assert "Traceback" not in err


def test_a_staged_flight_is_not_batched():
    from motionsim.models.rocket.runs import run_many

    with pytest.raises(InputError, match="stage_motors"):
        run_many([RocketParams(design=str(THREE), simulation="1")])


def test_the_web_run_carries_each_stage_and_refuses_a_bad_one():
    pytest.importorskip("fastapi")
    from fastapi.testclient import TestClient

    from motionsim.web import create_app

    with TestClient(create_app(logbook=None)) as c:
        r = c.post("/api/rocket/design", params={"filename": THREE.name}, content=THREE.read_bytes(),
                   headers={"content-type": "application/octet-stream"})
        assert r.status_code == 200, r.text
        key = r.json()["design"]
        r = c.post("/api/rocket/run", json={"params": {"design": key, "simulation": "2"}})
        assert r.status_code == 200, r.text
        d = r.json()
        assert [st["stage"] for st in d["meta"]["stages"]] == [1, 2, 3]
        assert d["summary"]["stage_1_apogee_m"] == pytest.approx(479.48, rel=0.05)
        assert d["summary"]["stage_3_apogee_m"] < d["summary"]["stage_2_apogee_m"]
        r = c.post("/api/rocket/run", json={"params": {"design": key, "stage_motors": "Estes C6-0"}})
        assert r.status_code == 422 and "stage_motors" in r.text
        # the form's own values: the stored simulation's motors as names (digests: 66 characters)
        two = "; ".join([read_ork(THREE).simulation(1).motors[1].digest] * 2)
        r = c.post("/api/rocket/run", json={"params": {"design": key, "motor": "Estes A8-5", "stage_motors": two}})
        assert r.status_code == 200, r.text
        assert r.json()["summary"]["stage_1_apogee_m"] == pytest.approx(268.35, rel=0.05)
        r = c.post("/api/rocket/run", json={"params": {"design": key, "stage_motors": "Estes C6-0; ../motor.eng"}})
        assert r.status_code == 422 and "stage_motors" in r.text


def test_a_cluster_from_the_flags_scales_like_one_rocket_twice_as_big():
    """Two motors, twice the dry mass and twice the frontal area: every force and the mass double, so
    the vertical flight is the same as one motor's (a scaling check of thrust, mass and propellant)."""
    one = run(RocketParams(motor="Estes C6-5", dry_mass_kg=0.05, cd=0.6, diameter_m=0.03, wind_mps=0.0)).summary
    two = run(RocketParams(motor="Estes C6-5", motor_count=2, dry_mass_kg=0.1, cd=0.6, diameter_m=0.03 * math.sqrt(2),
                           wind_mps=0.0)).summary
    assert two["apogee_m"] == pytest.approx(one["apogee_m"], rel=1e-9)
    assert two["max_speed_mps"] == pytest.approx(one["max_speed_mps"], rel=1e-9)
    single = run(RocketParams(motor="Estes C6-5", motor_count=2, dry_mass_kg=0.05, cd=0.6, diameter_m=0.03,
                              wind_mps=0.0)).summary
    assert single["apogee_m"] > one["apogee_m"]


def test_a_flag_cluster_is_refused_with_a_design(run_cli):
    rc, out, err = run_cli("rocket", "--design", str(CLUSTER), "--motor", "Estes C6-5", "--motor-count", "4")
    assert rc == 2 and len(err.strip().splitlines()) == 1 and "motor-count" in err, err


def test_a_toml_design_of_three_stages_flies_as_the_ork(tmp_path):
    """The same stages written as TOML fly the same staged flight as the .ork they came from."""
    flags = dict(motor="Estes C6-7", stage_motors="Estes C6-0; Estes C6-0", wind_mps=0.0)
    ork = run(RocketParams(design=str(THREE), **flags)).summary
    toml = run(RocketParams(design=_toml(tmp_path, read_ork(THREE).rocket), **flags)).summary
    for k in (1, 2, 3):
        assert toml[f"stage_{k}_apogee_m"] == pytest.approx(ork[f"stage_{k}_apogee_m"], rel=1e-6)


def test_the_tumbling_drag_of_a_tube_with_fins():
    """OpenRocket's tumbling body (its technical documentation, 3.5): Cd A_ref = 1.42 x one fin's area
    x the efficiency of 4 fins (1.81) + 0.56 x the tube's side area."""
    from motionsim.models.rocket.design import BodyTube, FinSet, Rocket, Stage
    from motionsim.models.rocket.design.staging import tumble_cd

    fins = FinSet(count=4, root_chord_m=0.06, tip_chord_m=0.02, span_m=0.05, sweep_m=0.03)
    tube = BodyTube(length_m=0.2, outer_radius_m=0.02, children=[fins])
    r = layout(Rocket(stages=[Stage(components=[tube])]))
    fin_area = (0.06 + 0.02) / 2 * 0.05
    expected = (1.42 * fin_area * 1.81 + 0.56 * 0.2 * 0.04) / (math.pi * 0.02 ** 2)
    assert tumble_cd(r) == pytest.approx(expected, rel=1e-9)


def test_a_separated_booster_without_recovery_tumbles():
    """Unstable once alone (no nose: its CP ahead of its CG), it tumbles when its angle of attack passes
    20 degrees, as OpenRocket's boosters do (its stored 'tumble' event), and settles to the closed-form
    terminal speed sqrt(2 m g / (rho Cd A)) with its tumbling Cd."""
    from motionsim.models.rocket.design.flight import aero_of, load_design
    from motionsim.models.rocket.design.staging import sub_design, tumble_cd

    res = run(RocketParams(design=str(THREE), simulation="1"))
    d = load_design(str(THREE))
    for k in (2, 3):
        f = res.stage_flights[k]
        tumble = f.event("tumble")
        assert tumble is not None and tumble.t > f.t[0]
        assert abs(f["alpha"][f.t <= tumble.t][-2]) <= 20.0 + 1e-9 < abs(f["alpha"][f.t <= tumble.t][-1])
        assert res.meta["stages"][k - 1]["tumbling"] is True
        alone = sub_design(d, k - 1, k - 1)
        cda = tumble_cd(alone.rocket) * aero_of(alone).area
        v_t = math.sqrt(2 * f["mass"][-1] * 9.80665 / (f["density"][-1] * cda))
        assert f["airspeed"][-1] == pytest.approx(v_t, rel=0.01)
        assert res.summary[f"stage_{k}_landing_speed_mps"] > res.summary["stage_1_landing_speed_mps"]


def test_an_upper_stage_lit_after_a_delay_or_at_burnout():
    """The plan's times: a stage lit 0.5 s after the charge below separates then (upper ignition);
    lit at the burnout of a plugged booster, at its burnout; a delay below zero is refused."""
    from motionsim.models.rocket.design.staging import plan

    rocket = read_ork(THREE).rocket
    c6, p = resolve_motor("Estes C6-0"), resolve_motor("Estes C6-P")
    motors = [("Estes C6-7", resolve_motor("Estes C6-7"), 7.0), ("Estes C6-0", c6, 0.0), ("Estes C6-0", c6, 0.0)]
    bs = {b.stage: b for b in plan(rocket, motors, [("automatic", 0.0), ("ejection_charge", 0.5), ("automatic", 0.0)])}
    tb = c6.burnout_time
    assert bs[2].ignition_s == 0.0 and bs[1].ignition_s == pytest.approx(tb + 0.5)
    assert bs[2].separation_s == pytest.approx(tb + 0.5) and bs[0].ignition_s == pytest.approx(2 * tb + 0.5)
    motors[1] = ("Estes C6-P", p, None)
    bs = {b.stage: b for b in plan(rocket, motors, [("burnout", 0.0), ("automatic", 0.0), ("automatic", 0.0)])}
    assert bs[0].ignition_s == pytest.approx(bs[1].burnout_s)
    with pytest.raises(InputError, match="ignition"):
        plan(rocket, motors, [("automatic", -1.0), ("automatic", 0.0), ("automatic", 0.0)])
    with pytest.raises(InputError, match="plugged"):  # a plugged booster cannot light the stage above by its charge
        plan(rocket, motors, [("automatic", 0.0)] * 3)


def test_a_staged_flight_keeps_the_stored_lighting_times():
    """A flight of the stored simulation reads its ignition settings: all automatic in the example, so
    the sustainer is lit at the two boosters' burnouts."""
    from motionsim.models.rocket.stages import burns

    _, bs = burns(RocketParams(design=str(THREE), simulation="3"))
    tb = resolve_motor("Estes C6-0").burnout_time
    assert [b.stage for b in bs] == [2, 1, 0] and bs[2].ignition_s == pytest.approx(2 * tb)


def test_a_staged_flight_refuses_a_step_longer_than_a_quarter_burn():
    """The step is checked against every stage's burn before any part flies (the parts' own steps
    are cut to fit between separations, so only the user's step can say it is too long)."""
    with pytest.raises(InputError, match=r"at most 0\.18\d s .*motor's burn lasts 0\.73 s") as exc:
        run(RocketParams(design=str(THREE), simulation=1), dt=1.0)
    assert exc.value.field == "dt"
