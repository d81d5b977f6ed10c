"""Recovery devices: the closed-form descent rate, dual deployment against OpenRocket's stored
flights, and the bad inputs."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from motionsim.core.errors import InputError
from motionsim.models.rocket import RocketParams, run
from motionsim.models.rocket.recovery import terminal_speed

DUAL = Path(__file__).parent / "data" / "ork" / "Dual parachute deployment.ork"


def test_descent_settles_to_the_closed_form_terminal_speed():
    # constant air; the body's own drag area adds to the parachute's (both act on the way down)
    prm = RocketParams(motor="Estes_C6", dry_mass_kg=0.05, diameter_m=0.025, cd=0.6, atmosphere="constant",
                       density_kgm3=1.2, parachute_diameter_m=0.4, parachute_event="apogee", gravity_mps2=9.80665)
    res = run(prm)
    cda = 0.8 * math.pi * 0.4 ** 2 / 4 + 0.6 * math.pi * 0.025 ** 2 / 4
    from motionsim.models.rocket import motor_of

    mass = 0.05 + motor_of(prm).total_kg - motor_of(prm).propellant_kg
    v_closed = terminal_speed(mass, cda, 1.2)
    land = res.event("landing")
    assert -land.state["vz"] == pytest.approx(v_closed, rel=0.01)
    assert res.summary["descent_1_mps"] == pytest.approx(v_closed, rel=0.01)
    assert res.summary["landing_speed_mps"] == pytest.approx(v_closed, rel=0.01)


def test_flags_dual_deployment_and_lag():
    base = dict(motor="Estes_C6", dry_mass_kg=0.1, drogue_diameter_m=0.2, parachute_diameter_m=0.5)
    res = run(RocketParams(**base, parachute_event="altitude", parachute_altitude_m=100.0))
    s = res.summary
    assert s["deploy_1_time_s"] == pytest.approx(s["apogee_time_s"], abs=0.01)
    assert s["deploy_2_altitude_m"] == pytest.approx(100.0, abs=0.2)
    assert s["descent_1_mps"] > 2 * s["descent_2_mps"]
    # the main after the drogue, with a lag: opens the lag after apogee
    res = run(RocketParams(**base, parachute_event="after_drogue", deploy_lag_s=1.5))
    s = res.summary
    assert s["deploy_1_time_s"] == pytest.approx(s["apogee_time_s"] + 1.5, abs=0.02)
    assert s["deploy_2_time_s"] == pytest.approx(s["apogee_time_s"] + 3.0, abs=0.03)


def _stored_deployment(sim, source_end):
    """OpenRocket's time and altitude where it deployed the device whose path ends with ``source_end``,
    and its altitude at the stored point before (OpenRocket tests the altitude once a step: a
    0.5 s step under a drogue, so that it opens the main up to one step's fall, 12 m, below its
    setting)."""
    b = sim.branches[0]
    t = next(e.time_s for e in b.events if e.kind == "recoverydevicedeployment" and e.source.endswith(source_end))
    tt, z = np.asarray(b.data["Time"]), np.asarray(b.data["Altitude"])
    before = z[np.searchsorted(tt, t - 0.1) - 1]  # (a point is stored just before the event, too)
    return t, float(np.interp(t, tt, z)), float(before)


@pytest.mark.parametrize("number", [1, 2, 3, 4, 5, 6])
def test_dual_deployment_against_openrocket(number):
    prm = RocketParams(design=str(DUAL), simulation=str(number))
    res = run(prm)
    from motionsim.models.rocket.design.flight import design_for

    sim = design_for(prm).simulation(number)
    s = res.summary
    drogue, main = res.meta["recovery"]
    assert drogue["event"] == "apogee" and main["event"] == "altitude"
    t_or, z_or, z_before = _stored_deployment(sim, 'Gore 42" Parachute')
    assert main["altitude_m"] == pytest.approx(152.4, abs=0.1)  # the setting (6 in.: 500 ft)
    # OpenRocket's opening lies within its last step below the setting, ours at it: within 9 %
    assert z_or <= main["altitude_m"] <= z_before + 0.1
    assert main["altitude_m"] == pytest.approx(z_or, rel=0.09)
    assert main["time_s"] == pytest.approx(t_or, rel=0.05)
    assert s["flight_time_s"] == pytest.approx(sim.summary["flighttime"], rel=0.05)
    assert s["apogee_m"] == pytest.approx(sim.summary["maxaltitude"], rel=0.03)
    assert s["landing_speed_mps"] == pytest.approx(sim.summary["groundhitvelocity"], rel=0.05)
    assert s["max_speed_mps"] == pytest.approx(sim.summary["maxvelocity"], rel=0.03)


def test_main_above_apogee_is_refused():
    prm = RocketParams(motor="Estes_C6", drogue_diameter_m=0.2, parachute_diameter_m=0.5,
                       parachute_event="altitude", parachute_altitude_m=900.0)
    with pytest.raises(InputError) as e:
        run(prm)
    assert e.value.field == "parachute_altitude_m" and "apogee" in str(e.value)


def test_never_opened_and_fast_opening_are_warned():
    # a time after the landing: never opens
    res = run(RocketParams(motor="Estes_C6", parachute_diameter_m=0.3, parachute_event="time", parachute_time_s=500.0))
    assert any("never opened" in w for w in res.meta["warnings"])
    # opened 1 s after burnout, climbing fast
    res = run(RocketParams(motor="Estes_C6", parachute_diameter_m=0.3, parachute_event="time", parachute_time_s=2.0))
    assert any("above the safe 30 m/s" in w for w in res.meta["warnings"])
    # a small parachute: lands too fast
    res = run(RocketParams(motor="Estes_C6", dry_mass_kg=0.2, parachute_diameter_m=0.15, parachute_event="apogee"))
    assert any("faster than 6 m/s" in w for w in res.meta["warnings"])


def test_bad_inputs():
    with pytest.raises(InputError) as e:
        RocketParams(deploy_lag_s=-1.0)
    assert e.value.field == "deploy_lag_s"
    with pytest.raises(InputError) as e:
        run(RocketParams(parachute_diameter_m=0.3, parachute_event="after_drogue"))
    assert e.value.field == "parachute_event"
    with pytest.raises(InputError) as e:
        run(RocketParams(parachute_diameter_m=0.3, parachute_event="time"))
    assert e.value.field == "parachute_time_s"


def test_negative_component_delay_is_refused():
    from motionsim.models.rocket.design.components import Parachute, Rocket

    del Rocket
    from motionsim.models.rocket.recovery import design_devices

    class D:  # a design of one parachute
        class rocket:
            @staticmethod
            def walk():
                return [Parachute(name="main", deploy_delay_s=-1.0)]

    with pytest.raises(InputError) as e:
        design_devices(D())
    assert e.value.field == "main.deploy_delay_s"


def test_cli_bad_lag_and_main_above_apogee_exit_2(tmp_path):
    import subprocess
    import sys

    for args in (["--deploy-lag", "-1", "--parachute-diameter", "0.3"],
                 ["--motor", "Estes_C6", "--parachute-diameter", "0.5", "--parachute-event", "altitude",
                  "--parachute-altitude", "900"]):
        r = subprocess.run([sys.executable, "-m", "motionsim", "rocket", *args], capture_output=True, text=True)
        assert r.returncode == 2, r.stderr
        lines = [ln for ln in r.stderr.splitlines() if ln.startswith("motionsim: error")]
        assert len(lines) == 1 and "Traceback" not in r.stderr
