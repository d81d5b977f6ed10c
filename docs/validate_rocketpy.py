"""The same small rocket in motionsim and in RocketPy, side by side (docs/rocket-validation.md).

Rocket: Estes C6 from the shipped RASP file (src/motionsim/data/motors/Estes_C6.eng), 48 g dry
(without the motor), 25 mm body, Cd 0.62 on the body's frontal area, 1 m rod, vertical, no wind,
ISA standard atmosphere at sea level, g = 9.80665 m/s^2, no parachute (ballistic to apogee).

Redo it:

    python3 -m venv /tmp/rpy && /tmp/rpy/bin/pip install rocketpy      # once (PyPI; runs offline after)
    PYTHONPATH=src MOTIONSIM_CACHE=/tmp/mscache python3 docs/validate_rocketpy.py

motionsim runs in this interpreter; RocketPy runs in the venv's interpreter (``--rocketpy-python``),
which executes this same file with ``--rocketpy-only`` and prints its figures as JSON.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ENG = ROOT / "src" / "motionsim" / "data" / "motors" / "Estes_C6.eng"
DRY_MASS = 0.048
DIAMETER = 0.025
CD = 0.62
ROD = 1.0
G = 9.80665


def rocketpy_figures() -> dict:
    import rocketpy
    from rocketpy import Environment, Flight, GenericMotor, Rocket

    env = Environment(gravity=G, latitude=0.0, longitude=0.0, elevation=0.0)  # standard atmosphere by default
    motor = GenericMotor.load_from_eng_file(str(ENG), nozzle_radius=0.005, chamber_radius=0.009, chamber_height=0.05,
                                            chamber_position=0.035, center_of_dry_mass_position=0.035)
    rocket = Rocket(radius=DIAMETER / 2, mass=DRY_MASS, inertia=(1.2e-3, 1.2e-3, 4e-6),
                    power_off_drag=CD, power_on_drag=CD, center_of_mass_without_motor=0.30,
                    coordinate_system_orientation="tail_to_nose")
    rocket.add_motor(motor, position=0.0)
    rocket.add_nose(length=0.10, kind="ogive", position=0.60)
    rocket.add_trapezoidal_fins(n=4, root_chord=0.06, tip_chord=0.03, span=0.04, position=0.07)
    fl = Flight(rocket=rocket, environment=env, rail_length=ROD, inclination=90.0, heading=0.0,
                terminate_on_apogee=True, rtol=1e-9, atol=None, max_time_step=0.01)
    version = getattr(rocketpy, "__version__", None)
    if version is None:
        from importlib.metadata import version as _v

        version = _v("rocketpy")
    return {
        "program": f"RocketPy {version}",
        "apogee_m": float(fl.apogee - env.elevation),
        "apogee_time_s": float(fl.apogee_time),
        "max_speed_mps": float(fl.max_speed),
        "rod_clear_speed_mps": float(fl.out_of_rail_velocity),
        "burnout_time_s": float(motor.burn_out_time),
        "total_impulse_ns": float(motor.total_impulse),
        "liftoff_mass_kg": float(rocket.total_mass(0)),
    }


def motionsim_figures(method="seed-pc2", dt=0.01) -> dict:
    sys.path.insert(0, str(ROOT / "src"))
    from motionsim import __version__
    from motionsim.models import rocket as R
    from motionsim.models.rocket.motors import read_eng

    prm = R.RocketParams(motor=str(ENG), dry_mass_kg=DRY_MASS, diameter_m=DIAMETER, cd=CD, rod_length_m=ROD,
                         angle_deg=90.0, wind_mps=0.0, atmosphere="isa", gravity_mps2=G)
    res = R.run(prm, method=method, dt=dt)
    s = res.summary
    (m,) = read_eng(ENG)
    return {
        "program": f"motionsim {__version__} ({method}, dt {dt:g} s)" if method != "dopri5" else
                   f"motionsim {__version__} (dopri5, rtol 1e-9)",
        "apogee_m": s["apogee_m"], "apogee_time_s": s["apogee_time_s"], "max_speed_mps": s["max_speed_mps"],
        "rod_clear_speed_mps": s["rod_clear_speed_mps"], "burnout_time_s": s["burnout_time_s"],
        "total_impulse_ns": m.total_impulse, "liftoff_mass_kg": DRY_MASS + m.total_kg,
    }


def table(rows) -> str:
    keys = [("apogee_m", "apogee (m)", 2), ("apogee_time_s", "time to apogee (s)", 3),
            ("max_speed_mps", "max speed (m/s)", 2), ("rod_clear_speed_mps", "speed off the rod (m/s)", 2),
            ("burnout_time_s", "burnout (s)", 3), ("total_impulse_ns", "total impulse (N s)", 3),
            ("liftoff_mass_kg", "lift-off mass (kg)", 4)]
    ref = rows[-1]
    head = "| quantity | " + " | ".join(r["program"] for r in rows) + " | difference (first vs last) |"
    lines = [head, "|" + " --- |" * (len(rows) + 2)]
    for k, name, nd in keys:
        vals = [r.get(k) for r in rows]
        diff = ""
        if vals[0] is not None and ref.get(k):
            diff = f"{100 * (vals[0] / ref[k] - 1):+.2f} %"
        lines.append(f"| {name} | " + " | ".join("-" if v is None else f"{v:.{nd}f}" for v in vals) + f" | {diff} |")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rocketpy-only", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--rocketpy-python", default="/tmp/rpy/bin/python",
                    help="interpreter with rocketpy installed (default /tmp/rpy/bin/python)")
    args = ap.parse_args()
    if args.rocketpy_only:
        print(json.dumps(rocketpy_figures()))
        return 0
    rows = [motionsim_figures(), motionsim_figures("dopri5", 1e-3)]
    proc = subprocess.run([args.rocketpy_python, __file__, "--rocketpy-only"], capture_output=True, text=True)
    if proc.returncode != 0:
        print(table(rows))
        print(f"\nRocketPy could not be run with {args.rocketpy_python}: exit {proc.returncode}\n{proc.stderr[-2000:]}")
        return 1
    rows.append(json.loads(proc.stdout.strip().splitlines()[-1]))
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
