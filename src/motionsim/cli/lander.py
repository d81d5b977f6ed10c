"""``motionsim lander``: the real-time lunar lander game of part 1, and its tools.

In a terminal it is a game: physics at 100 Hz paced to the wall clock, a HUD
at 20 Hz, keys that step the throttle (terminals send no key-up events, so the
throttle is sticky).  With --fast, --json, --throttle or --steps, or when not
on a terminal, it flies without the game (fixed throttles or --autopilot).
Every finished flight goes to the logbook (``motionsim logbook``) with its
record (seed, scenario, inputs per step), which --replay flies again exactly.

The flags of LanderParams' fields are made from the fields' metadata (name, help, default):
:func:`~motionsim.cli.params_cli.add_params` makes those no start sets (default: the Params
default; a flag at it leaves the scenario file's value); the start values (altitude, mass, ...)
default to None, the start's value, and are set only when given.  A flag wins over the scenario
file, which wins over the start.  The start (--start, --seed, --body, --safety), --autopilot,
--assist, --throttle V,H, the pacing, the replay and the output options are the command's own.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from ..io import PLOT_FORMATS
from .common import check_output_names, finite_float, positive_float, seed_int, wrote

KEYS_HELP = (
    "keys (models/lander/keys.py, the web page's too): w/up s/down vertical throttle +-10 %, a/left d/right "
    "horizontal +-10 % (a pushes left), f full, space vertical off, x horizontal off, m descent-rate assist "
    "(w/s then change the commanded rate by 0.5 m/s), t autopilot, p pause, b abort, q quit; after a flight "
    "r flies the same start again, n a new one.  A ready screen and a 3 s countdown come before the clock runs."
)

#: LanderParams' fields that the command's own options set: the start (--start, --seed, --body), the
#: switches --autopilot and --assist, and --throttle V,H (in percent)
OWN_FIELDS = ("scenario", "seed", "body", "autopilot", "assist", "throttle_v", "throttle_h")
#: the fields a start sets (drawn from the seed, or Apollo's): a flag overrides the start's value when given
START_FIELDS = ("gravity_mps2", "mass_kg", "fuel_kg", "max_thrust_n", "max_hthrust_n", "burn_rate_kg_per_ns",
                "exhaust_velocity_mps", "altitude_m", "vspeed_mps", "range_m", "hspeed_mps", "throttle_min", "throttle_gap")
#: the command's own options that set a field, for the model's errors (the others' flags are the fields' own)
OWN_FLAGS = {"scenario": "--start", "throttle_v": "--throttle", "throttle_h": "--throttle"}
#: scenario file keys that are no LanderParams field of their own
TOML_EXTRA = ("start", "scenario", "seed", "safety", "body", "modern_gravity", "dt")


def _program():
    from .. import programs

    return programs.get("lander")


def flag_fields(prog=None) -> dict[str, str]:
    """{generated flag without its dashes, underscored: field}: the scenario file's keys as the flags."""
    prog = prog or _program()
    return {prog.flag_of(f.name)[2:].replace("-", "_"): f.name for f in prog.param_fields() if f.name not in OWN_FIELDS}


def register(sub, help_text):
    from ..models.lander import DIFFICULTIES, SCENARIOS
    from .params_cli import add_params, terms_epilog

    prog = _program()
    fields = {f.name: f for f in prog.param_fields()}
    p = sub.add_parser("lander", help=help_text, description=__doc__.split("\n\n")[0] + " " + KEYS_HELP,
                       formatter_class=argparse.RawDescriptionHelpFormatter,
                       epilog=_epilog() + "\n\n" + terms_epilog(prog))
    s = p.add_argument_group("start")
    s.add_argument(OWN_FLAGS["scenario"], choices=list(SCENARIOS), default=None,
                   help="fair: listing 1's random start made landable (the default, but custom when a start value is "
                        "given); classic: listing 1 lines 110-230 (not always landable); apollo: the LM from the low gate; "
                        "custom: the start values below only (no fuel burnt without --burn-rate or --exhaust-velocity)")
    s.add_argument(prog.flag_of("seed"), type=seed_int(), default=None, help="seed of the random start (default: drawn, and recorded)")
    s.add_argument("--safety", type=positive_float("--safety"), default=DIFFICULTIES["normal"],
                   help="fuel safety factor S of the random starts (default %(default)s, the listing's)")
    s.add_argument("--difficulty", choices=list(DIFFICULTIES), default=None,
                   help="the random starts' fuel safety factor by name, as on the web: "
                        + ", ".join(f"{k} {v:g}" for k, v in DIFFICULTIES.items()) + " (--safety wins when given)")
    s.add_argument(prog.flag_of("body"), default=None, help="gravity of a body from the seed's table 2 (moon, mars, ...)")
    s.add_argument("--modern-gravity", action="store_true", help="with --body: today's value instead of the 1977 one")
    s.add_argument("--scenario-file", "--toml", dest="toml", metavar="FILE", help="a TOML scenario (keys as the flags)")
    _add_start_values(p, prog, fields)
    add_params(p, prog, skip=set(START_FIELDS) | set(OWN_FIELDS), title="engines, touchdown and autopilot")
    f = p.add_argument_group("flying")
    f.add_argument(prog.flag_of("autopilot"), action="store_true", help=fields["autopilot"].metadata["help"])
    f.add_argument(prog.flag_of("assist"), action="store_true", help="start in " + fields["assist"].metadata["help"])
    f.add_argument("--throttle", metavar="V,H", default=None, help="fixed throttles in %%: vertical 0..100, horizontal -100..100")
    f.add_argument("--steps", type=int, default=None, help="stop after N steps (the summary then has the final state)")
    f.add_argument("--dt", type=positive_float("--dt", "s"), default=prog.default_dt, help="physics step in s (default %(default)s)")
    f.add_argument("--fast", action="store_true", help="no pacing to the wall clock, no game: fly and report")
    f.add_argument("--time-scale", type=positive_float("--time-scale"), default=1.0, help="simulated seconds per wall second")
    f.add_argument("--replay", metavar="FILE", help="fly a recorded flight again (a record file, or @ID from the logbook)")
    f.add_argument("--again", metavar="FILE", help="fly the start of a recorded flight again, your own way (a record "
                   "file, or @ID from the logbook)")
    o = p.add_argument_group("output")
    o.add_argument("--json", action="store_true", help="print the JSON summary")
    o.add_argument("--out", metavar="FILE", help="write the trajectory (.csv, .json)")
    o.add_argument("--plot", metavar="FILE", help=f"write a plot of altitude, speeds and fuel over the flight ({PLOT_FORMATS})")
    o.add_argument("--record", metavar="FILE", help="write the flight's record (JSON) to FILE")
    o.add_argument("--no-logbook", action="store_true", help="do not write the flight to the logbook")
    p.set_defaults(func=cmd)


def _add_start_values(p, prog, fields):
    """The flags of the fields a start sets, made from their metadata as ``add_params`` makes the others',
    but defaulting to None: the start's value (or the scenario file's) stands unless the flag is given."""
    from .params_cli import help_of

    g = p.add_argument_group("start values (each overrides the start's when given)")
    for name in START_FIELDS:
        f, flag = fields[name], prog.flag_of(name)
        custom = "" if f.default is None else f" (custom {f.default:g})"
        g.add_argument(flag, dest=name, type=finite_float(flag, f.metadata["unit"]), default=None, metavar="N",
                       help=help_of(f, None) + f"; default: the start's{custom}")


def _epilog():
    return ("verdict: the seed's pass line is speed < 3 m/s and |range| < 128 m; perfect (< 1 m/s, < 10 m), good, "
            "long walk, hard (< 6 m/s), crash (with the crater's depth).  score = 1000 perfect, 500 good, + up to 150 for "
            "speed, 50 for range, 250 for fuel left (a perfect landing beats any good one).  --body shows the 1977 "
            "and the modern gravity; the logbook is "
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
    """A scenario file's keys, as LanderParams fields (keys as the flags or the fields) and TOML_EXTRA."""
    import tomllib

    from ..core.errors import InputError
    from ..models.lander import LanderParams

    from ..io import read_input

    raw = read_input(path, "--scenario-file", "TOML file")
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as exc:
        raise InputError("--scenario-file", str(path), f"valid UTF-8 TOML ({exc})") from None
    keys = flag_fields()
    fields = set(LanderParams.__dataclass_fields__)
    out = {}
    for k, v in data.items():
        key = k.replace("-", "_")
        if key in keys:
            out[keys[key]] = v
        elif key in fields or key in TOML_EXTRA:
            out[key] = v
        else:
            raise InputError(k, v, "a lander scenario key: " + ", ".join(sorted(set(keys) | set(TOML_EXTRA))),
                             where=str(path))
    return out


def build_params(args):
    """The start from --start/--seed/--body, a TOML file and the flags (flags win), and the step."""
    import random

    from ..core.errors import InputError
    from ..models.lander import DIFFICULTIES, make_scenario
    from .params_cli import as_cli_error

    prog = _program()
    opts = load_toml(args.toml) if args.toml else {}
    start = opts.pop("start", None) or opts.pop("scenario", None)
    # a start value given, and a generated flag off its default (at it, the file's value stands, as for --safety)
    overrides = {f.name: getattr(args, f.name) for f in prog.param_fields() if f.name not in OWN_FIELDS
                 and getattr(args, f.name) is not None and (f.name in START_FIELDS or getattr(args, f.name) != f.default)}
    file_over = {k: v for k, v in opts.items() if k not in TOML_EXTRA}
    custom = file_over or any(k in START_FIELDS for k in overrides)
    name = args.start or start or ("custom" if custom and not args.start else "fair")
    seed = args.seed if args.seed is not None else opts.get("seed")
    if seed is None and name in ("fair", "classic"):
        seed = random.SystemRandom().randrange(2**31)
    normal = DIFFICULTIES["normal"]
    safety = args.safety if args.safety != normal else opts.get("safety", normal)
    if args.difficulty is not None and args.safety == normal:
        safety = DIFFICULTIES[args.difficulty]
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
    try:
        prm = make_scenario(name, seed, safety=safety, body=body, modern_gravity=modern, **over)
    except InputError as exc:
        err = as_cli_error(exc, prog, OWN_FLAGS)
        from_file = exc.field in file_over and exc.field not in overrides and err.where is None
        raise (InputError(err.field, err.value, err.accepted, str(args.toml)) if from_file else err) from None
    return prm, (dt if dt is not None and args.dt == prog.default_dt else args.dt)


def _load_record(text, flag="--replay"):
    from ..core.errors import InputError
    from .. import logbook

    if text.startswith("@"):
        try:
            fid = int(text[1:])
        except ValueError:
            raise InputError(flag, text, "a record file or @ID of a logbook flight") from None
        rec = logbook.record_of(fid)
        if rec is None:
            raise InputError(flag, text, "the id of a flight in the logbook (motionsim logbook)")
        return rec
    from ..io import read_input

    raw = read_input(text, flag, "record file")
    try:
        return json.loads(raw)
    except (json.JSONDecodeError, UnicodeDecodeError, RecursionError) as exc:
        raise InputError(flag, text, f"a JSON record ({exc})") from None


def again_params(args):
    """The start of a recorded flight (``--again``), flown with this command's --autopilot, --assist, --throttle."""
    from ..core.errors import InputError
    from ..models.lander import LanderParams

    rec = _load_record(args.again, "--again")
    try:
        prm = LanderParams(**rec["params"])
    except (KeyError, TypeError) as exc:
        raise InputError("--again", args.again, f"a motionsim lander record ({exc})") from None
    v, h = _parse_throttle(args.throttle) if args.throttle is not None else (0.0, 0.0)
    prm = prm.replace(autopilot=bool(args.autopilot), assist=bool(args.assist), throttle_v=v, throttle_h=h)
    return prm, float(rec.get("dt", args.dt))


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
    check_output_names(args)
    interactive = (sys.stdin.isatty() and sys.stdout.isatty() and not args.fast and not args.json
                   and args.throttle is None and args.steps is None)
    if args.replay:
        rec = _load_record(args.replay)
        if interactive:
            return play_replay(rec, args)
        sess = (_tracked_session() if args.plot else LanderSession).replay(rec)
        summary = finish(sess, args, log=False)
        prm = sess.params
    else:
        prm, dt = again_params(args) if args.again else build_params(args)
        if interactive:
            return play(prm, dt, args, new_start=lambda seed: build_params(argparse.Namespace(**{**vars(args), "seed": seed}))[0])
        if args.out:
            from ..models.lander import run

            res = run(prm, dt=dt, steps=args.steps)
            res.save(args.out)
            wrote(args.out)
        sess = LanderSession(prm, dt=dt, mode="autopilot" if prm.autopilot else ("assist" if prm.assist else "manual"),
                             keep_track=bool(args.plot))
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


def _tracked_session():
    """LanderSession keeping its track (for --plot of a replay: ``replay`` builds its session with ``cls``)."""
    from ..models.lander import LanderSession

    class TrackedSession(LanderSession):
        def __init__(self, *a, **k):
            super().__init__(*a, **{**k, "keep_track": True})

    return TrackedSession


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
