"""``motionsim classic rocket``: listing 3 (pitch plane trajectory) as published, read as in SEED-NOTES.md."""

from __future__ import annotations

import argparse
import math

from .classic import add_format_option, basic_number, print_rows
from .common import finite_float

READING = """\
How the damaged scan of listing 3 is read (SEED-NOTES.md), and what runs:
  * H is the step, 0.01 s; where the scan prints H for the vertical speed (lines 130,
    430, 500, 620, 640, 730) the speed W/W1 is meant.
  * "*2" after a bracket is "**2": the speed squared is U2 = (U+N)**2 + W**2, and the
    SPEED printed is SQR(U2), the speed relative to the air.
  * GAMA = ATN(W/(U+N)), plus 3.14159 when U+N <= 0.
  * The DATA of lines 960-970 is (time s, thrust N, mass kg, inertia kg m^2):
    (0, 5.6, .0458, 1.1E-4) (.1, 13.3, .0446, 1.1E-4) (.2, 5.6, .0434, 1.1E-4)
    (1.6, 5.6, .0337, 1.0E-4) (1.7, 0, .0333, 1.0E-4) (100, 0, .0333, 1.0E-4):
    the scan's 5.6 N at 1.7 s is read as 0 N (10.0 N s in all, an Estes C6).
  * The wind bookkeeping is inconsistent as scanned (U1 starts at N, the predictor moves
    X by U1-N, the corrector by U); the physics is taken instead: ground-relative speeds
    U, W starting at 0, a wind of speed N blowing toward -x, air-relative velocity
    (U+N, W), drag D*U2 along GAMA, moment P*(THETA-GAMA)*U2 with D = -1.0E-4 and
    P = -3.0E-5 carrying their sign, thrust along THETA.  So with N > 0 the wind comes
    from +x: the rocket turns into it and its RANGE grows positive while it burns.
  * Initial altitude Z1 = 1 m, launcher top R = Z1 + 1 = 2 m: below it no rotation and
    GAMA = THETA = the launch elevation (the rocket is not held on the rod: gravity acts
    on it freely, the listing's simpler behaviour); THETA is not integrated once the
    thrust is zero (its rate is frozen: only thrust depends on it); degrees become radians
    with 0.01745; g = 9.8.  The listing's test Z<R is read as "on the launcher": on the way
    down, below 2 m, GAMA keeps following the velocity (the listing would hold its last value).
  * The integrator is the listing's 2nd-order predictor-corrector (method seed-pc2 of the
    core: Euler predictor; speeds corrected by the trapezoid rule, then positions with the
    corrected speeds).
  * A row is printed every 10 steps (0.1 s); the run stops after the first printed row
    whose altitude is zero or below, as the listing (line 920) does.
This is `motionsim rocket --classic`: the same model and integrator as the modern command.
"""


def register(sub, help_text):
    p = sub.add_parser("rocket", help=help_text, description=(
        "Listing 3 (BYTE, January 1978): LAUNCH ELEVATION and WIND SPEED, then TIME, ALTITUDE, RANGE, "
        "SPEED every 0.1 s until the rocket returns to the ground."),
        epilog=READING, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--angle", type=finite_float("--angle", "deg"), default=90.0,
                   help="launch elevation L in degrees from horizontal (listing: 90)")
    p.add_argument("--wind", type=finite_float("--wind", "m/s"), default=5.0,
                   help="wind speed N in m/s, blowing toward -x (listing: 5)")
    add_format_option(p)
    p.set_defaults(func=main)


def rows(angle_deg: float = 90.0, wind_mps: float = 5.0):
    """The listing's printed rows (t, altitude, range, airspeed) as floats."""
    from ..core.simulate import simulate
    from ..models import rocket as R

    prm = R.classic_params(angle_deg, wind_mps)
    first = R.run(prm, method="seed-pc2", dt=0.01)
    land = first.event("landing")
    t_land = land.t if land else prm.t_end_s
    pk = R.MODEL.pack(prm)
    pk.p[R.Z_GROUND] = -1.0e12  # run on past the ground: the listing tests altitude only at printed rows
    res = simulate(R.MODEL, prm, method="seed-pc2", dt=0.01, t1=min(t_land + 0.35, prm.t_end_s), packed=pk)
    out = []
    for i in range(10, len(res.t), 10):
        z = float(res["z"][i])
        out.append((float(res.t[i]), z, float(res["x"][i]), float(res["airspeed"][i])))
        if z <= 0:
            break
    return out


def main(args) -> int:
    from ..models.rocket import RocketParams

    RocketParams(angle_deg=args.angle, wind_mps=args.wind)  # validates the ranges (InputError)
    data = rows(args.angle, args.wind)
    if args.format == "csv":
        print_rows(data, ["time_s", "altitude_m", "range_m", "speed_mps"], "csv")
        return 0
    header = "\n".join([
        f"LAUNCH ELEVATION = {basic_number(args.angle)}  DEGREES",
        f"WIND SPEED = {basic_number(args.wind)}  METERS/SECOND",
        "TIME          ALTITUDE    RANGE      SPEED",
        "(SEC)          (METERS)  (METERS)  (M/SEC)",
    ])
    print_rows(data, ["time_s", "altitude_m", "range_m", "speed_mps"], "text", text_header=header)
    if data and data[-1][1] > 0 and not math.isnan(data[-1][1]):
        print(f"(stopped at {data[-1][0]:g} s before the ground was reached)")
    return 0
