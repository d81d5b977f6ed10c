"""``motionsim lander``: the real-time lunar lander game of part 1, and its tools.

In a terminal it is a game: physics at 100 Hz paced to the wall clock, a HUD
at 20 Hz, keys that step the throttle (terminals send no key-up events, so the
throttle is sticky).  With --fast, --json, --throttle or --steps, or when not
on a terminal, it flies without the game (fixed throttles or --autopilot).
Every finished flight goes to the logbook (``motionsim logbook``) with its
record (seed, scenario, inputs per step), which --replay flies again exactly.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from .common import finite_float, positive_float, seed_int

KEYS_HELP = (
    "keys: w/up s/down vertical throttle +-10 %, a/left d/right horizontal +-10 % (a pushes left), "
    "f full, space engines off, x horizontal off, m descent-rate assist (w/s then change the commanded "
    "rate by 0.5 m/s), t autopilot, p pause, q quit"
)

FLAG_FIELDS = {
    "mass": "mass_kg", "max_thrust": "max_thrust_n", "max_hthrust": "max_hthrust_n", "fuel": "fuel_kg",
    "burn_rate": "burn_rate_kg_per_ns", "exhaust_velocity": "exhaust_velocity_mps", "altitude": "altitude_m",
    "vspeed": "vspeed_mps", "range": "range_m", "hspeed": "hspeed_mps", "gravity": "gravity_mps2",
}
TOML_EXTRA = ("start", "scenario", "seed", "safety", "body", "modern_gravity", "dt")


def register(sub, help_text):
    p = sub.add_parser("lander", help=help_text, description=__doc__.split("\n\n")[0] + " " + KEYS_HELP,
                       formatter_class=argparse.RawDescriptionHelpFormatter, epilog=_epilog())
    s = p.add_argument_group("start")
    s.add_argument("--start", choices=["fair", "classic", "apollo", "custom"], default=None,
                   help="fair: listing 1's random start made landable (default); classic: listing 1 lines 110-230 "
                        "(not always landable); apollo: the LM from the low gate; custom: the flags below only")
    s.add_argument("--seed", type=seed_int(), default=None, help="seed of the random start (default: drawn, and recorded)")
    s.add_argument("--safety", type=positive_float("--safety"), default=1.3, help="fuel safety factor S (listing: 1.3)")
    s.add_argument("--body", default=None, help="gravity of a body from the seed's table 2 (moon, mars, ...)")
    s.add_argument("--modern-gravity", action="store_true", help="with --body: today's value instead of the 1977 one")
    s.add_argument("--scenario-file", "--toml", dest="toml", metavar="FILE", help="a TOML scenario (keys as the flags)")
    for flag, unit, h in (("--mass", "kg", "start mass, fuel included"), ("--max-thrust", "N", "vertical engine"),
                          ("--max-hthrust", "N", "horizontal thruster (default: as the vertical)"),
                          ("--fuel", "kg", "fuel"), ("--burn-rate", "kg/(N s)", "fuel per N of thrust per s"),
                          ("--exhaust-velocity", "m/s", "exhaust velocity (instead of a burn rate)"),
                          ("--altitude", "m", "start altitude"), ("--vspeed", "m/s", "start vertical speed, up +"),
                          ("--range", "m", "start range to base, left +"), ("--hspeed", "m/s", "start horizontal speed, left +"),
                          ("--gravity", "m/s^2", "surface gravity")):
        s.add_argument(flag, type=finite_float(flag, unit), default=None, help=f"{h} ({unit})")
    f = p.add_argument_group("flying")
    f.add_argument("--autopilot", action="store_true", help="the guidance law flies")
    f.add_argument("--assist", action="store_true", help="start in descent-rate assist mode")
    f.add_argument("--throttle", metavar="V,H", default=None, help="fixed throttles in %%: vertical 0..100, horizontal -100..100")
    f.add_argument("--steps", type=int, default=None, help="stop after N steps (the summary then has the final state)")
    f.add_argument("--dt", type=positive_float("--dt", "s"), default=0.01, help="physics step in s (default 0.01: 100 Hz)")
    f.add_argument("--fast", action="store_true", help="no pacing to the wall clock, no game: fly and report")
    f.add_argument("--time-scale", type=positive_float("--time-scale"), default=1.0, help="simulated seconds per wall second")
    f.add_argument("--replay", metavar="FILE", help="fly a recorded flight again (a record file, or @ID from the logbook)")
    o = p.add_argument_group("output")
    o.add_argument("--json", action="store_true", help="print the JSON summary")
    o.add_argument("--out", metavar="FILE", help="write the trajectory (.csv, .json)")
    o.add_argument("--record", metavar="FILE", help="write the flight's record (JSON) to FILE")
    o.add_argument("--no-logbook", action="store_true", help="do not write the flight to the logbook")
    p.set_defaults(func=cmd)


def _epilog():
    return ("verdict: the seed's pass line is speed < 3 m/s and |range| < 128 m; perfect (< 1 m/s, < 10 m), good, "
            "long walk, hard (< 6 m/s), crash (with the crater's depth).  score = 500 for a landing + up to 300 for "
            "speed, 200 for range, 500 for fuel left.  --body shows the 1977 and the modern gravity; the logbook is "
            "$MOTIONSIM_HOME/logbook.sqlite (default ~/.local/share/motionsim).")


def _parse_throttle(text):
    from ..core.errors import InputError

    try:
        parts = [float(x) for x in text.split(",")]
    except ValueError:
        raise InputError("--throttle", text, "V,H in percent, e.g. 100,50") from None
    if len(parts) == 1:
        parts.append(0.0)
    if len(parts) != 2 or not all(math.isfinite(x) for x in parts):
        raise InputError("--throttle", text, "V,H in percent, e.g. 100,50")
    v, h = parts
    if not 0 <= v <= 100:
        raise InputError("--throttle", text, "a vertical throttle in [0, 100] %")
    if not -100 <= h <= 100:
        raise InputError("--throttle", text, "a horizontal throttle in [-100, 100] %")
    return v / 100.0, h / 100.0


def load_toml(path) -> dict:
    import tomllib

    from ..core.errors import InputError
    from ..models.lander import LanderParams

    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except FileNotFoundError:
        raise InputError("--scenario-file", str(path), "an existing TOML file") from None
    except OSError as exc:  # a directory, no permission, ...
        raise InputError("--scenario-file", str(path), f"a readable TOML file ({exc.strerror})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise InputError("--scenario-file", str(path), f"valid UTF-8 TOML ({exc})") from None
    fields = set(LanderParams.__dataclass_fields__)
    out = {}
    for k, v in data.items():
        key = k.replace("-", "_")
        if key in FLAG_FIELDS:
            out[FLAG_FIELDS[key]] = v
        elif key in fields or key in TOML_EXTRA:
            out[key] = v
        else:
            raise InputError(k, v, "a lander scenario key: " + ", ".join(sorted(set(FLAG_FIELDS) | set(TOML_EXTRA))),
                             where=str(path))
    return out


def build_params(args):
    """The start from --start/--seed/--body, a TOML file and the flags (flags win)."""
    import random

    from ..models.lander import make_scenario

    opts = load_toml(args.toml) if args.toml else {}
    start = opts.pop("start", None) or opts.pop("scenario", None)
    overrides = {FLAG_FIELDS[k]: getattr(args, k) for k in FLAG_FIELDS if getattr(args, k) is not None}
    file_over = {k: v for k, v in opts.items() if k not in TOML_EXTRA}
    name = args.start or start or ("custom" if (overrides or file_over) and not args.start else "fair")
    seed = args.seed if args.seed is not None else opts.get("seed")
    if seed is None and name in ("fair", "classic"):
        seed = random.SystemRandom().randrange(2**31)
    safety = args.safety if args.safety != 1.3 else opts.get("safety", 1.3)
    body = args.body or opts.get("body")
    modern = args.modern_gravity or bool(opts.get("modern_gravity", False))
    over = {**file_over, **overrides}
    if args.throttle is not None:
        over["throttle_v"], over["throttle_h"] = _parse_throttle(args.throttle)
    if args.autopilot:
        over["autopilot"] = True
    if args.assist:
        over["assist"] = True
    dt = opts.get("dt", None)
    prm = make_scenario(name, seed, safety=safety, body=body, modern_gravity=modern, **over)
    return prm, (dt if dt is not None and args.dt == 0.01 else args.dt)


def _load_record(text):
    from ..core.errors import InputError
    from .. import logbook

    if text.startswith("@"):
        try:
            fid = int(text[1:])
        except ValueError:
            raise InputError("--replay", text, "a record file or @ID of a logbook flight") from None
        rec = logbook.record_of(fid)
        if rec is None:
            raise InputError("--replay", text, "the id of a flight in the logbook (motionsim logbook)")
        return rec
    try:
        with open(text) as fh:
            return json.load(fh)
    except FileNotFoundError:
        raise InputError("--replay", text, "an existing record file") from None
    except OSError as exc:  # a directory, no permission, ...
        raise InputError("--replay", text, f"a readable record file ({exc.strerror})") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InputError("--replay", text, f"a JSON record ({exc})") from None


def print_summary(s, prm, out=None):
    from ..models.lander.hud import body_line

    out = out or sys.stdout
    line = body_line(prm)
    print(f"scenario {s['scenario']}" + (f", seed {s['seed']}" if s.get("seed") is not None else "")
          + (f"; {line}" if line else ""), file=out)
    print(s["message"], file=out)
    if s.get("touchdown_speed_mps") is not None:
        print(f"touchdown speed {s['touchdown_speed_mps']:.2f} m/s (vertical {s['touchdown_vspeed_mps']:.2f}, "
              f"horizontal {s['touchdown_hspeed_mps']:.2f}), range {s['range_m']:.1f} m, "
              f"fuel left {s['fuel_left_kg']:.1f} kg, flight {s['flight_time_s']:.2f} s", file=out)
    else:
        print(f"t {s['flight_time_s']:.3f} s: altitude {s['altitude_m']} m, vspeed {s['vspeed_mps']} m/s, "
              f"range {s['range_m']} m, hspeed {s['hspeed_mps']} m/s, mass {s['mass_kg']} kg", file=out)
    print(f"score {s['score']}; landable by the best-burn bound: {'yes' if s['landable'] else 'no'}", file=out)


def cmd(args) -> int:
    from ..core.errors import InputError
    from ..models.lander import LanderSession
    from .lander_tui import finish, play, play_replay

    if args.steps is not None and args.steps < 1:
        raise InputError("--steps", args.steps, "a whole number >= 1")
    if args.out and not args.out.endswith((".csv", ".json", ".parquet")):
        raise InputError("--out", args.out, "a file name ending in .csv, .json or .parquet")
    interactive = (sys.stdin.isatty() and sys.stdout.isatty() and not args.fast and not args.json
                   and args.throttle is None and args.steps is None)
    if args.replay:
        rec = _load_record(args.replay)
        if interactive:
            return play_replay(rec, args)
        sess = LanderSession.replay(rec)
        summary = finish(sess, args, log=False)
        prm = sess.params
    else:
        prm, dt = build_params(args)
        if interactive:
            return play(prm, dt, args)
        if args.out:
            from ..models.lander import run

            res = run(prm, dt=dt, steps=args.steps)
            res.save(args.out)
        sess = LanderSession(prm, dt=dt, mode="autopilot" if prm.autopilot else ("assist" if prm.assist else "manual"))
        if args.fast:
            sess.run(args.steps)
        else:
            _paced_teletype(sess, args)
        summary = finish(sess, args, log=args.steps is None)
    if args.json:
        from ..core.results import _clean

        print(json.dumps(_clean(summary), indent=2))
    else:
        print_summary(summary, prm)
    return 0


def _paced_teletype(sess, args):
    """Not on a terminal and not --fast: fly in real time, one status line per simulated second."""
    import time

    from ..core.realtime import Pacer

    clock = (lambda: time.monotonic() * args.time_scale)
    pacer = Pacer(sess.dt, clock=clock)
    next_print = 0.0
    while not sess.done and (args.steps is None or sess.n_steps < args.steps):
        n = pacer.due()
        if args.steps is not None:
            n = min(n, args.steps - sess.n_steps)
        if n:
            sess.step(n)
            pacer.advance(n)
        st = sess.state()
        if st["t_s"] >= next_print and not args.json:
            print(f"t {st['t_s']:7.2f} s  altitude {st['altitude_m']:9.1f} m  vspeed {st['vspeed_mps']:7.2f} m/s  "
                  f"range {st['range_m']:7.1f} m  fuel {st['fuel_kg']:7.1f} kg", flush=True)
            next_print += 1.0
        if not n:
            pacer.sleep_until_next()
