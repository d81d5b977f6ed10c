"""Benchmark 3: one rocket flight, motionsim vs RocketPy's 3-DOF (point-mass) mode, same rocket.

The same rocket for both: the Estes C6 motor from motionsim's shipped RASP file (RocketPy reads the
same .eng file), the rocket's dry mass, a body drag coefficient on a frontal area (motionsim:
--cd/--diameter, RocketPy: PointMassRocket radius and power-on/off drag), the ISA atmosphere,
a 1 m launch rail, vertical launch, no wind, no parachute, flight to the ground.  RocketPy's 3-DOF
mode has no pitch dynamics; motionsim's rocket does (its body stays aligned along a vertical
flight without wind), so apogee and flight time must agree closely; both are printed.
Skipped, with a message, when RocketPy is not installed (pip install rocketpy).

    PYTHONPATH=src python3 benchmarks/bench_rocketpy.py
"""

from __future__ import annotations

import time
import warnings

from _harness import ROOT, best_of, contention_note, load

MOTOR = "Estes_C6"
DRY_MASS = 0.060      # kg, rocket without motor
DIAMETER = 0.025      # m
CD = 0.45


def _version():
    try:
        from importlib.metadata import version

        return version("rocketpy")
    except Exception:
        return ""


def main(argv=None):
    try:
        from rocketpy import Environment, Flight, PointMassMotor, PointMassRocket
    except ImportError:
        print("RocketPy comparison: skipped (RocketPy is not installed: pip install rocketpy)")
        return None
    try:
        mod = load("rocket")
    except Exception as exc:
        print(f"RocketPy comparison: skipped (no rocket model in this tree: {exc})")
        return None
    from motionsim.models.rocket.motors import load_motor

    motor = load_motor(MOTOR)
    eng = ROOT / "src" / "motionsim" / "data" / "motors" / f"{MOTOR}.eng"
    prm = mod.MODEL.Params(motor=MOTOR, dry_mass_kg=DRY_MASS, cd=CD, diameter_m=DIAMETER, angle_deg=90.0,
                           rod_length_m=1.0, wind_mps=0.0, atmosphere="isa", gravity_mps2=9.80665)
    mod.run(prm)  # warm
    t_ms, res = best_of(lambda: mod.run(prm), reps=10)
    s = res.summary

    def fly():
        env = Environment(gravity=9.80665, latitude=0, longitude=0, elevation=0)
        env.set_atmospheric_model(type="standard_atmosphere")
        m = PointMassMotor(thrust_source=str(eng), dry_mass=motor.total_kg - motor.propellant_kg,
                           propellant_initial_mass=motor.propellant_kg)
        r = PointMassRocket(radius=DIAMETER / 2, mass=DRY_MASS, center_of_mass_without_motor=0.0,
                            power_off_drag=CD, power_on_drag=CD)
        r.add_motor(m, position=0)
        return Flight(rocket=r, environment=env, rail_length=1.0, inclination=90, heading=0,
                      simulation_mode="3 DOF", terminate_on_apogee=False, max_time=600)

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fly()
        t_rp, fl = best_of(fly, reps=3)
    apo_ms = max(res.columns["z"])
    print(f"# one rocket flight vs RocketPy {_version()} 3-DOF, "
          f"{time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    print(f"motionsim rocket ({res.meta['method']}, dt {res.meta['dt']:g} s, {res.meta['steps']} steps): "
          f"{t_ms * 1e3:.2f} ms; apogee {apo_ms:.2f} m, flight {res.meta['t_end']:.2f} s")
    print(f"RocketPy Flight(simulation_mode='3 DOF', LSODA defaults): {t_rp * 1e3:.1f} ms; apogee "
          f"{fl.apogee - fl.env.elevation:.2f} m, flight {fl.t_final:.2f} s")
    print(f"RocketPy / motionsim wall time: {t_rp / t_ms:.0f}x (target >= 10x); apogee difference "
          f"{100 * abs(apo_ms - (fl.apogee - fl.env.elevation)) / apo_ms:.2f} %")
    return {"t_ms": t_ms, "t_rp": t_rp, "ratio": t_rp / t_ms, "summary": s}


if __name__ == "__main__":
    main()
