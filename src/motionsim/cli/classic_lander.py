"""``motionsim classic lander``: listing 1, the real-time lunar landing teletype game.

The listing as a configuration of the lander model (``motionsim.models.lander``):
semi-implicit Euler (speed first, then position) with D = 0.01 s, the
listing's order inside a step (fuel taken off first, line 310; no thrust in a
step that would go below the dry mass, lines 320-350), V positive down
(V = -vspeed), X reduced by U each step (U = -hspeed), B = USR(2) = -horizontal
thrust.  It prints LEM MASS and MAX THRUST, then ALTITUDE, SPEED, FUEL, RANGE
every simulated second (line 420: T>K with T reset to 0 at line 270 after each
print, so the interval is 100 steps: in double precision 100 additions of 0.01
give 1.0000000000000007 > 1), FUEL EXHAUSTED at every step that reads the
joystick after the fuel is gone (line 430 jumps back to 290), and at Y<4:
MODULE HAS LANDED, SPEED =, RANGE = and one of its three verdicts.

Readings and fixes (shared/SEED-NOTES.md): line 150 is V=F/M*64.*RND(1.) (the
scan's ".64." would start below the 4 m landing height); two fixes are on by
default and can be turned off: |B| burns fuel (as printed, (A+B)*I*D lets a
negative horizontal thrust refill the tank: --as-printed-fuel) and the range
test is |X|<128 (as printed X<128: --as-printed-range).
"""

from __future__ import annotations

import argparse
import csv
import math
import sys

from .classic import add_format_option, basic_number
from .common import positive_float, seed_int

VERDICTS = ("CONGRATULATIONS, GOOD LANDING", "ITS A LONG WALK TO BASE", "BETTER LUCK NEXT TIME")


def register(sub, help_text):
    p = sub.add_parser("lander", help=help_text,
                       description=__doc__.split("\n\n")[0],
                       epilog="\n\n".join(__doc__.split("\n\n")[1:]),
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seed", type=seed_int(), default=None, help="seed of RANDOMIZE (line 090): the same start every time")
    p.add_argument("--safety", type=positive_float("--safety"), default=1.3, help="fuel safety factor S (line 030: 1.3)")
    src = p.add_mutually_exclusive_group()
    src.add_argument("--inputs", metavar="FILE", help="thrust from a CSV file: time s, vertical %%, horizontal %% "
                     "(USR(1), USR(2); each row holds until the next)")
    src.add_argument("--autopilot", action="store_true", help="the modern guidance law flies the listing's LEM")
    p.add_argument("--fast", action="store_true", help="do not pace to real time")
    p.add_argument("--rounds", type=int, default=1, help="rounds to play (the listing loops forever: GOTO 110)")
    p.add_argument("--as-printed-fuel", action="store_true", help="fuel use (A+B)*I*D as printed (fix: |B|)")
    p.add_argument("--as-printed-range", action="store_true", help="range test X<128 as printed (fix: |X|<128)")
    add_format_option(p)
    p.set_defaults(func=cmd)


def read_inputs(path):
    from ..core.errors import InputError
    from ..io import input_text

    text = input_text(path, "--inputs", "CSV file (time, vertical %, horizontal %)")
    try:
        records = list(csv.reader(text.splitlines()))
    except csv.Error as exc:  # a field over the csv module's limit, a NUL byte
        raise InputError("--inputs", path, f"a CSV file: time, vertical %, horizontal % ({exc})") from None
    rows = []
    for i, rec in enumerate(records, start=1):
        if not rec or not "".join(rec).strip() or rec[0].strip().startswith("#"):
            continue
        try:
            t, v, h = (float(x) for x in rec[:3])
        except ValueError:
            if i == 1:
                continue  # a header
            raise InputError("row", ",".join(rec), "time, vertical %, horizontal % (numbers)", where=f"{path}:{i}") from None
        if not math.isfinite(t):
            raise InputError("time", t, "a finite number of seconds", where=f"{path}:{i}")
        if not (0 <= v <= 100):
            raise InputError("vertical %", v, "a number in [0, 100]", where=f"{path}:{i}")
        if not (-100 <= h <= 100):
            raise InputError("horizontal %", h, "a number in [-100, 100]", where=f"{path}:{i}")
        rows.append((t, v, h))
    rows.sort(key=lambda r: r[0])
    return rows


class _Keys:
    """Sticky keyboard throttle (w/s vertical, a/d horizontal B) in cbreak mode."""

    def __init__(self):
        import termios
        import tty

        self.fd = sys.stdin.fileno()
        self.old = termios.tcgetattr(self.fd)
        tty.setcbreak(self.fd)
        self.a = 0.0
        self.b = 0.0

    def poll(self):
        import os
        import select

        while select.select([self.fd], [], [], 0)[0]:
            for ch in os.read(self.fd, 64).decode("utf-8", "replace"):
                if ch == "w":
                    self.a = min(self.a + 10, 100)
                elif ch == "s":
                    self.a = max(self.a - 10, 0)
                elif ch == "d":
                    self.b = min(self.b + 10, 100)
                elif ch == "a":
                    self.b = max(self.b - 10, -100)
                elif ch == " ":
                    self.a = self.b = 0.0
                elif ch == "q":
                    raise KeyboardInterrupt
        return self.a, self.b

    def close(self):
        import termios

        termios.tcsetattr(self.fd, termios.TCSADRAIN, self.old)


def _print_header(prm, csvmode, out):
    """The round's first lines: the LEM's mass and thrust, then the column names (listing 1's first lines)."""
    if csvmode:
        out.write(f"# LEM MASS = {prm.mass_kg!r}\n# MAX THRUST = {prm.max_thrust_n!r}\n")
        out.write("t,altitude,speed,fuel,range,event\n")
    else:
        out.write(f"LEM MASS =\t{basic_number(prm.mass_kg)}\nMAX THRUST =\t{basic_number(prm.max_thrust_n)}\n")
        out.write("ALTITUDE, SPEED, FUEL, RANGE\n")


def _verdict(speed, range_read):
    """Listing 1's verdict: speed under 3 and range under 128 is a landing on the pad."""
    return VERDICTS[0] if (speed < 3.0 and range_read < 128.0) else (VERDICTS[1] if speed < 3.0 else VERDICTS[2])


def play_round(seed, args, inputs, keys, out):
    """One round of listing 1; returns the landing (V, X, verdict)."""
    import numpy as np

    from ..core.realtime import Pacer, Stepper
    from ..models import lander as L

    D, K = 0.01, 1.0
    prm = L.classic_start(seed, args.safety).replace(
        mass_first=True, abs_h_burn=not args.as_printed_fuel, autopilot=bool(args.autopilot), scenario="classic")
    pk = L.MODEL.pack(prm, D)
    st = Stepper(L.MODEL, pk, method="semi-implicit-euler", dt=D)
    y = st.y
    P = prm.dry_kg
    csvmode = args.format == "csv"

    def row(t, event=""):
        Y, V, FU, X = y[L.ALT], -y[L.VS], y[L.MASS] - P, y[L.RNG]
        if csvmode:
            out.write(f"{t!r},{float(Y)!r},{float(V)!r},{float(FU)!r},{float(X)!r},{event}\n")
        elif not event:
            out.write("\t".join(basic_number(float(v)) for v in (Y, V, FU, X)) + "\n")
        out.flush()

    _print_header(prm, csvmode, out)
    row(0.0)                                   # 260
    pacer = None if args.fast else Pacer(D)
    T = 0.0                                    # 270
    just_printed = True
    n = 0
    ii = 0
    a_pct = b_pct = 0.0
    while True:
        t = n * D
        reads = not (just_printed and y[L.MASS] == P)   # 280 IF M=P THEN 360
        if reads:                                       # 290-305 USR(1), USR(2)
            if inputs is not None:
                while ii < len(inputs) and inputs[ii][0] <= t + 1e-9:
                    a_pct, b_pct = inputs[ii][1], inputs[ii][2]
                    ii += 1
            elif keys is not None:
                a_pct, b_pct = keys.poll()
            st.p[L.THR_V] = a_pct / 100.0
            st.p[L.THR_H] = -b_pct / 100.0
        else:                                           # A=0, B=0 since line 340
            st.p[L.THR_V] = 0.0
            st.p[L.THR_H] = 0.0
        if pacer is not None:
            while pacer.due() < 1:
                pacer.sleep_until_next()
            pacer.advance(1)
        st.step()                                       # 310-390
        y = st.y
        n += 1
        if y[L.MASS] <= P + 1e-9 * P:
            y[L.MASS] = P                               # 350 M=P
            if reads:
                if csvmode:
                    row(n * D, "FUEL EXHAUSTED")
                else:
                    out.write("FUEL EXHAUSTED\n")       # 330
        if y[L.ALT] < 4.0:                              # 400
            break
        T = T + D                                       # 410
        if T > K:                                       # 420
            row(n * D)                                  # 260
            T = 0.0                                     # 270
            just_printed = True
        else:
            just_printed = False
        if n * D > prm.t_end_s:
            break
    V, X = float(-y[L.VS]), float(y[L.RNG])
    verdict = _verdict(V, X if args.as_printed_range else abs(X))
    if csvmode:
        row(n * D, "MODULE HAS LANDED: " + verdict)
    else:
        out.write(f"MODULE HAS LANDED\nSPEED =\t{basic_number(V)}\nRANGE =\t{basic_number(X)}\n{verdict}\n")
    out.flush()
    return V, X, verdict, np.random.default_rng(seed).integers(2**31) if seed is not None else None


def cmd(args) -> int:
    from ..core.errors import InputError

    if args.rounds < 1:
        raise InputError("--rounds", args.rounds, "a whole number >= 1")
    inputs = read_inputs(args.inputs) if args.inputs else None
    keys = None
    if inputs is None and not args.autopilot and sys.stdin.isatty() and not args.fast:
        keys = _Keys()
        print("keys: w/s vertical thrust +-10 %, d/a horizontal B +-10 % (B > 0 reduces X), space off, q quit",
              file=sys.stderr)
    try:
        seed = args.seed
        for r in range(args.rounds):
            _, _, _, nxt = play_round(seed, args, inputs, keys, sys.stdout)
            seed = int(nxt) if nxt is not None else None   # 490/520/540 GOTO 110: a new start
            if r + 1 < args.rounds and args.format != "csv":
                print()
    finally:
        if keys is not None:
            keys.close()
    return 0
