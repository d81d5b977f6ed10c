"""``motionsim classic boat``: listing 4 (ship motion simulation) as published.

The same model as ``motionsim boat`` (``motionsim.models.boat``) in the
listing's configuration: the seed hull (figure 3, DATA x = 0.85 -> 0.27),
buoyancy factor B = 0.01*1.03*9.8 (bottle area 0.01, density 1.03), mass
from the bottles (M1 = B/9.8*Y(J), M = sum 2*M1), the moment of inertia
summed as line 218 prints it (I = sum 2*M1*X(J), not X(J)^2), 2 pi as
6.28318, wave H 0.2 m, L 5 m, P 2 s with phase 6.28318*(T/P + X/L) (the
scan's line 668 misplaces a parenthesis), the listing's 2nd-order
predictor-corrector (seed-pc2: position corrected with the corrected speed)
at D = 0.1 s, output R*57.296 degrees.

The listing never resets its print counter K, so it prints every step once
K reaches K1 = 0.1/D: with D = 0.1 every 0.1 s.  It stops at T = 10 (100
rows; run in IEEE doubles the listing's own T < 10 test would print one
more row at 10.0999..., because T accumulates 0.1).

Arithmetic: the published table was computed by a Tektronix 4051, not in
IEEE doubles.  By default (--arithmetic tek4051) the same model and
integrator run in the Python interpreter with every operation rounded to a
47-bit significand, which prints all 40 published values (0.1 ... 2.0 s)
digit for digit; --arithmetic ieee runs the compiled model in doubles, where
three of them differ by one unit in the 12th digit (1.7 s angle, 1.9 s and
2.0 s vertical).  The interpreted arithmetic takes about 10 ms a step: at
most 5000 steps (use ieee for longer runs).
"""

from __future__ import annotations

import sys

from .classic import add_format_option, print_rows
from .common import positive_float

HEADER = "TIME(SEC)   VERTICAL POSITION(M)   ANGULAR POSITION(DEG)"
CSV_HEADERS = ["time_s", "vertical_position_m", "angular_position_deg"]
NOTE = ("note: the moment of inertia is summed as the listing prints it, I = sum 2*m*x (line 218); "
        "the physical value is sum(2*m*x^2), which `motionsim boat` uses")


def nonnegative_float(name, unit):
    import argparse

    from .common import finite_float

    base = finite_float(name, unit)

    def conv(text):
        v = base(text)
        if v < 0:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: expected a number >= 0 {unit}")
        return v
    return conv


def register(sub, help_text):
    p = sub.add_parser("boat", help=help_text, description=__doc__.split("\n\n")[0],
                       epilog=__doc__.split("\n\n", 1)[1])
    p.add_argument("--height", type=nonnegative_float("--height", "m"), default=0.2,
                   help="wave height H in m (listing: 0.2; 0: calm water)")
    p.add_argument("--length", type=positive_float("--length", "m"), default=5.0, help="wave length L in m (listing: 5)")
    p.add_argument("--period", type=positive_float("--period", "s"), default=2.0, help="wave period P in s (listing: 2)")
    p.add_argument("--dt", type=positive_float("--dt", "s"), default=0.1, help="step D in s (listing: 0.1)")
    p.add_argument("--t-end", type=positive_float("--t-end", "s"), default=10.0, help="end time in s (listing: 10)")
    p.add_argument("--arithmetic", choices=ARITHMETICS, default="tek4051",
                   help="tek4051 (default): every operation rounded to the 4051's 47-bit significand, as the "
                        "published table; ieee: the compiled model in IEEE doubles")
    add_format_option(p)
    p.set_defaults(func=cmd)


ARITHMETICS = ("tek4051", "ieee")
#: most steps the interpreted 4051 arithmetic may take (about 10 ms each)
MAX_INTERPRETED_STEPS = 5000
#: most rows a run prints (listing 4 prints one each 0.1 s)
MAX_PRINTED_ROWS = 100_000


def rows(height=0.2, length=5.0, period=2.0, dt=0.1, t_end=10.0, arithmetic="tek4051"):
    """(T, Z, R*57.296) as listing 4 prints them."""
    from ..core.arithmetic import TEK4051
    from ..core.errors import InputError
    from ..models import boat

    if arithmetic not in ARITHMETICS:
        raise InputError("--arithmetic", arithmetic, "one of " + ", ".join(ARITHMETICS))
    if dt > t_end:
        raise InputError("--dt", dt, f"a step no longer than the run ({t_end:g} s)")
    ar = TEK4051 if arithmetic == "tek4051" else None
    if ar is not None and t_end / dt > MAX_INTERPRETED_STEPS:
        raise InputError("--dt", dt, f"with --arithmetic tek4051 (interpreted) at most {MAX_INTERPRETED_STEPS} steps: "
                         f"a step of at least {t_end / MAX_INTERPRETED_STEPS:.3g} s, or --arithmetic ieee")
    if t_end / max(dt, 0.1) > MAX_PRINTED_ROWS:
        raise InputError("--t-end", t_end, f"at most {MAX_PRINTED_ROWS:,} printed rows (one each 0.1 s): an end time "
                         f"of at most {MAX_PRINTED_ROWS * max(dt, 0.1):g} s")
    prm = boat.classic_params(height_m=height, length_m=length, period_s=period, t_end_s=t_end)
    res = boat.run(prm, method="seed-pc2", dt=dt, arithmetic=ar)
    deg = 57.296 if ar is None else ar.number(57.296)  # line 560: PRINT T, Z, R*57.296
    k1 = 0.1 / dt
    out = []
    for k in range(1, len(res.t)):
        if k < k1:          # line 550: IF K<K1 THEN 340 (K is never reset)
            continue
        r = res["roll"][k] if ar is None else ar.number(res["roll"][k])
        out.append((float(res.t[k]), float(res["z"][k]), float(r * deg)))
    return out


def cmd(args) -> int:
    data = rows(args.height, args.length, args.period, args.dt, args.t_end, args.arithmetic)
    print_rows(data, CSV_HEADERS, args.format, text_header=HEADER)
    if args.format == "csv":
        print(NOTE, file=sys.stderr)
    else:
        print()
        print(NOTE)
    return 0
