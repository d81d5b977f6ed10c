"""``motionsim rocket [fly|best-angle|dispersion|motors]``: model rocket flight planner (part 3).

The rocket's flags are RocketParams' fields (:func:`~motionsim.cli.params_cli.add_params`: name, help
and default from the field's metadata, ``Program.flag_of`` the name), but two: ``--wind`` is made here,
as best-angle takes a range of winds, and ``--classic`` sets listing 3's numbers (``classic_params``),
not the one field.  The action, the TOML file, ``--list-motors``, the studies' options and the method and
output options are the command's own.  A TOML file sets the same keys (``dry_mass = 0.048``); a flag on
the command line wins over it.
"""

from __future__ import annotations

import argparse
import math
import re
from contextlib import contextmanager

from ..core.errors import InputError
from .rocket_plots import _fmt, plot_best_angle, plot_design_flight, plot_flight
from .common import add_method_options, add_output_options, check_output_names, emit, shown, warn, wrote

ACTIONS = ("fly", "best-angle", "dispersion", "motors")
#: RocketParams' fields that are not generated flags (see the module docstring)
OWN_FIELDS = ("wind_mps", "classic")
#: the namespace attribute that holds the dests of the options given on the command line
GIVEN = "given_on_command_line"
# the studies' argument names (in the model's errors) -> their flags
STUDY_FLAGS = {"winds": "--wind", "angles": "--angles", "samples": "--samples", "wind_sd": "--wind-sd",
               "wind_dir_sd_deg": "--wind-dir-sd", "angle_sd_deg": "--angle-sd", "thrust_sd": "--thrust-sd",
               "mass_sd": "--mass-sd", "cd_sd": "--cd-sd"}

EPILOG = """\
conventions: x is the range, z the altitude; the wind of speed N blows toward -x, so the
rocket, which turns into the wind, drifts toward +x while it burns; --angle is measured
from the +x axis (90 vertical; below 90 the launcher leans into the wind, above 90 away).

examples:
  motionsim rocket --json                                   the listing's rocket, modern physics
  motionsim rocket --motor Estes_C6 --dry-mass 0.048 --diameter 0.025 --cd 0.62 \\
                   --parachute-diameter 0.3 --delay 5 --wind 3
  motionsim rocket my_rocket.toml                           keys as the flags (dry_mass = 0.048 ...)
  motionsim rocket best-angle --wind 0:10:2 --plot fig3.png
  motionsim rocket dispersion --samples 1000 --seed 7 --wind 4 --plot landing.png
  motionsim rocket --list-motors
  motionsim rocket --motor C6-5 --dry-mass 0.03                a motor of the database by name
  motionsim rocket motors --class D --diameter 24            the database's motors, filtered
"""


class _NoteGiven(argparse.Action):
    """argparse's plain store, which also adds its dest to ``args.given_on_command_line``."""

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, values)
        setattr(namespace, GIVEN, getattr(namespace, GIVEN, frozenset()) | {self.dest})


def register(sub, help_text):
    from .. import programs
    from ..models.rocket.studies import ANGLES, WINDS
    from .params_cli import add_params, help_of, terms_epilog
    from .rocket_dispersion import add_options as add_dispersion_options

    prog = programs.get("rocket")
    wind = next(f for f in prog.param_fields() if f.name == "wind_mps")
    p = sub.add_parser("rocket", help=help_text, description=(
        "Model rocket flight in the pitch plane (BYTE part 3, listing 3): thrust from a RASP .eng "
        "curve or the listing's table, drag, weathercocking moment, launch rod, wind, parachute."),
        epilog=EPILOG + "\n" + terms_epilog(prog), formatter_class=argparse.RawDescriptionHelpFormatter)
    # every default is the Params default, so a TOML value yields only to an option on the command
    # line: each plain option of this parser notes that it was given (see `given`)
    p.register("action", None, _NoteGiven)
    p.add_argument("action", nargs="?", default="fly", help="fly (default), best-angle, dispersion or motors (the "
                   "motor database, filtered); or the name of a TOML file with the rocket's keys")
    p.add_argument("config", nargs="?", help="a TOML file with the rocket's keys (after an action)")
    add_params(p, prog, skip=OWN_FIELDS, title="rocket")
    g = p.add_argument_group("wind, listing 3, motors")
    act = g.add_argument(prog.flag_of(wind.name), dest=wind.name, default=wind.default, metavar="N",
                         help=help_of(wind) + f"; best-angle: winds start:stop:step or a,b,c (default {WINDS})")
    act.param_field = wind.name
    g.add_argument("--classic", action="store_true", help="listing 3's behaviour (rod, pi, rotation after burnout)")
    g.add_argument("--list-motors", action="store_true", help="list the shipped motors and exit (the motor "
                   "database's: motionsim rocket motors)")
    d = p.add_argument_group("motors (the motor database: motionsim rocket motors; --diameter is then the "
                             "motor's, in mm; --motor NAME the motors a name matches)")
    d.add_argument("--class", dest="motor_class", metavar="C", help="impulse class: A, 1/2A, D; several: C,D")
    d.add_argument("--manufacturer", metavar="NAME", help="manufacturer: Estes, AeroTech (AT), Cesaroni (CTI), ...")
    d.add_argument("--search", metavar="TEXT", help="text in the manufacturer, designation, type or case")
    s = p.add_argument_group("studies")
    s.add_argument("--angles", default="{:g}:{:g}:{:g}".format(*ANGLES),
                   help="best-angle: elevations searched, lo:hi:step in deg, then a tenth of a degree around the best "
                        "(default %(default)s)")
    add_dispersion_options(s)
    add_output_options(p)
    add_method_options(p, prog.default_method, prog.default_dt)
    p.set_defaults(func=main)


def flag_fields(prog) -> list:
    """The RocketParams fields a flag (or a TOML key) sets: all but ``classic`` (--classic is listing 3's numbers)."""
    return [f for f in prog.param_fields() if f.name != "classic"]


def toml_keys(prog) -> dict[str, str]:
    """TOML key -> field: the keys are the flags' names without the dashes, - or _ (``dry_mass``)."""
    return {prog.flag_of(f.name)[2:].replace("-", "_"): f.name for f in flag_fields(prog)}


def load_toml(path) -> dict:
    """The rocket's keys of a TOML file (in a ``[rocket]`` table or at the top), ``-`` spelt ``_``."""
    import tomllib

    from .. import programs

    from ..io import read_input

    raw = read_input(path, "config", "TOML file")
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise InputError("config", str(path), f"valid TOML ({exc})") from None
    except UnicodeDecodeError as exc:
        raise InputError("config", str(path), f"a UTF-8 TOML text file (byte {exc.start}: {exc.reason})") from None
    if "rocket" in data and isinstance(data["rocket"], dict):
        data = data["rocket"]
    keys = toml_keys(programs.get("rocket"))
    out = {}
    for k, v in data.items():
        key = k.replace("-", "_")
        if key not in keys:
            raise InputError(k, v, "one of the keys " + ", ".join(sorted(keys)), str(path))
        out[key] = v
    return out


def given(args, prog, skip=()) -> dict:
    """{field: value} of the flags the user gave: on the command line (noted by the parser), or, in a
    namespace made some other way, set to a value other than the Params default."""
    noted = getattr(args, GIVEN, frozenset())
    out = {}
    for f in flag_fields(prog):
        if f.name in skip or not hasattr(args, f.name):
            continue
        v = getattr(args, f.name)
        if f.name in noted or v != f.default:
            out[f.name] = v
    return out


def params_from(args, config: dict | None = None, skip=()):
    """RocketParams from the TOML keys ``config`` and the flags given (which win); the rest are the Params'
    defaults, or listing 3's numbers with --classic.  ``skip``: fields whose flag is not a value here."""
    from .. import programs
    from ..models.rocket import classic_params
    from .params_cli import params_from as build

    prog = programs.get("rocket")
    keys = toml_keys(prog)
    values = {keys[k]: (k, v) for k, v in (config or {}).items()}
    values.update({name: (prog.flag_of(name), v) for name, v in given(args, prog, skip).items()})
    kw = {name: _value(prog, name, key, v) for name, (key, v) in values.items()}
    with model_errors():
        if getattr(args, "classic", False):
            base = classic_params(kw.pop("angle_deg", 90.0), kw.pop("wind_mps", 0.0))
            return base.replace(**kw)
        return build(argparse.Namespace(**kw), prog)


def _value(prog, name, key, v):
    """A flag's or a TOML key's value as the field ``name`` takes it; an error names the ``key``."""
    from .params_cli import field_kind

    if field_kind(prog.params.__dataclass_fields__[name]) in (str, "choice"):
        if not isinstance(v, str):
            raise InputError(key, v, "a text value")
        return v
    if name == "wind_mps" and isinstance(v, str):
        try:
            v = float(v)
        except ValueError:
            raise InputError("--wind", v, "a number in m/s (a range a:b:c only with best-angle)") from None
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise InputError(key, v, "a number")
    return float(v)


@contextmanager
def model_errors():
    """Calls into the model: its errors (which name Params fields) re-raised with the CLI's flags."""
    try:
        yield
    except InputError as exc:
        raise cli_error(exc) from None


def cli_error(exc: InputError) -> InputError:
    """A model's error spelt as the CLI's: the Params fields (and study arguments) it names become flags.

    In the message's text only the names that cannot be ordinary words are renamed (those with an
    underscore, and the two-letter coefficients cd and cm): ``motor`` there is the word."""
    from ..programs import get
    from .params_cli import as_cli_error

    prog = get("rocket")
    err = as_cli_error(exc, prog)
    names = {f.name for f in prog.param_fields() if "_" in f.name or len(f.name) <= 2}
    accepted = re.sub(r"\b[a-z][a-z0-9_]*\b", lambda m: prog.flag_of(m[0]) if m[0] in names else m[0], str(err.accepted))
    field = STUDY_FLAGS.get(err.field, err.field)
    if err is exc and field == exc.field and accepted == exc.accepted:
        return exc
    return InputError(field, err.value, accepted, err.where)


def main(args) -> int:
    check_output_names(args)
    if args.list_motors:
        return list_motors()
    action = args.action
    config = None
    if action not in ACTIONS:
        if action.endswith(".toml") or (args.config is None and "." in action):
            config, action = action, "fly"
        else:
            raise InputError("action", action, "fly, best-angle, dispersion, motors or a .toml file")
    if args.config:
        config = args.config
    cfg = load_toml(config) if config else None
    if action == "best-angle":
        return best_angle_cmd(args, cfg)
    if action == "dispersion":
        return dispersion_cmd(args, cfg)
    if action == "motors":
        return motors_cmd(args, cfg)
    return fly(args, cfg)


#: the rocket's flags that mean something to ``motionsim rocket motors``
MOTORS_FIELDS = ("diameter_m", "motor")


def motors_cmd(args, cfg) -> int:
    """The motor database's motors that pass the filters, by total impulse: a table, or ``--json``."""
    from .. import programs
    from ..models.rocket.motordb import find_motors, select

    prog = programs.get("rocket")
    flags = given(args, prog)
    other = sorted(prog.flag_of(k) for k in flags if k not in MOTORS_FIELDS)
    if cfg or other or args.out or args.plot:
        extra = ", ".join(other + (["a TOML file"] if cfg else []) + [f for f, v in (("--out", args.out),
                                                                                      ("--plot", args.plot)) if v])
        raise InputError("motors", extra, "only --class, --diameter (mm), --manufacturer, --search, --motor "
                         "and --json with motors")
    with model_errors():
        rows = select(impulse_class=args.motor_class, diameter_mm=flags.get("diameter_m"),
                      manufacturer=args.manufacturer, search=args.search)
    if "motor" in flags:
        named = {(e.manufacturer, e.designation) for e in find_motors(flags["motor"])}
        rows = [e for e in rows if (e.manufacturer, e.designation) in named]
    if args.json:
        import json

        from ..core.results import _clean

        print(json.dumps(_clean({"count": len(rows), "motors": [e.describe() for e in rows]}), indent=2))
        return 0
    if not rows:
        warn("no motor of the database passes these filters")
        return 0
    from .common import print_table

    print_table([(e.manufacturer, e.designation, e.impulse_class, e.total_impulse_ns, e.average_thrust_n,
                  e.burn_time_s, e.diameter_mm, e.length_mm, e.delays, e.launch_mass_kg * 1000) for e in rows],
                ["manufacturer", "designation", "class", "impulse N s", "avg thrust N", "burn s", "diameter mm",
                 "length mm", "delays s", "mass g"],
                title=f"{len(rows)} motor{'s' if len(rows) != 1 else ''} of the motor database, by total impulse")
    return 0


def list_motors() -> int:
    from ..models.rocket.motors import load_motor, shipped_names

    print(f"{'name':28s} {'designation':11s} class {'impulse N s':>11s} {'peak N':>7s} {'burn s':>7s} "
          f"{'mass g':>7s}  delays s  maker")
    for name in shipped_names():
        m = load_motor(name)
        delays = "P" if m.plugged else "-".join(f"{d:g}" for d in m.delays)
        print(f"{name:28s} {m.designation:11s} {m.impulse_class:5s} {m.total_impulse:11.3f} {m.peak_thrust:7.2f} "
              f"{m.burnout_time:7.3f} {m.total_kg * 1000:7.2f}  {delays:8s}  {m.maker}")
    return 0


def stage_line(st) -> str:
    """One stage's figures in words (the summary's stage_<k>_... keys)."""
    sep = st["separation_time_s"]
    land = (f"lands {st['landing_range_m']:.1f} m downrange at {st['flight_time_s']:.1f} s, "
            f"{st['landing_speed_mps']:.1f} m/s" if st["flight_time_s"] is not None else "does not land")
    return (f"lit {st['ignition_time_s']:.2f} s, burnout {st['burnout_time_s']:.2f} s"
            + (f", separates {sep:.2f} s" if sep is not None else "")
            + f"; apogee {st['apogee_m']:.1f} m at {st['apogee_time_s']:.2f} s; {land}")


def fly(args, cfg) -> int:
    from ..models import rocket as R

    prm = params_from(args, cfg)
    with model_errors():
        res = R.run(prm, method=args.method, dt=args.dt)
    for w in res.meta["warnings"]:
        warn(w)
    s = res.summary

    def text():
        motor = R.motor_of(prm)
        dry = s.get("dry_mass_kg", prm.dry_mass_kg)
        if prm.design is not None:
            print(f"design {prm.design}: CG {s['cg_m']:.3f} m, CP {s['cp_m']:.3f} m from the nose tip, stability "
                  f"{s['margin_launch_cal']:.2f} cal at launch, {_fmt(s['margin_rod_cal'])} at rod exit; "
                  f"Cd {s['cd_mach03']:.3f} at Mach 0.3")
        if res.meta.get("stages"):
            print(f"{len(res.meta['stages'])} stages, motors from the top: "
                  + ", ".join(st["motor"] for st in res.meta["stages"]) + f"; lift-off mass {res['mass'][0] * 1000:.1f} g")
        else:
            print(f"motor {motor.designation} ({motor.maker}): {motor.total_impulse:.2f} N s, burnout "
                  f"{motor.burnout_time:.3g} s; lift-off mass {(dry + motor.total_kg) * 1000:.1f} g"
                  + (" (classic listing 3)" if prm.classic else ""))
        devices = res.meta.get("recovery", [])
        if prm.parachute_diameter_m and len(devices) == 1:
            recovery = f"parachute {prm.parachute_diameter_m:g} m"
        elif devices:
            recovery = f"{len(devices)} recovery event{'s' if len(devices) > 1 else ''}"
        else:
            recovery = "no parachute (ballistic)"
        print(f"launcher {prm.angle_deg:g} deg, rod {prm.rod_length_m:g} m, wind {prm.wind_mps:g} m/s toward -x, "
              f"atmosphere {prm.atmosphere}, {recovery}")
        stages = res.meta.get("stages", [])
        rows = [(k, _fmt(v)) for k, v in s.items() if (v is not None or not k.startswith(("deploy_", "descent_", "drift_")))
                and not (stages and k.startswith("stage_"))]
        for k, v in rows:
            print(f"  {k:22s} {v}")
        for st in stages:
            print(f"  stage {st['stage']} {st['name']} ({st['motor']}): {stage_line(st)}")
        for k, d in enumerate(devices, start=1):
            if d["opened"]:
                under = (f", then {d['descent_mps']:.2f} m/s down, drifting {d['drift_m']:.1f} m"
                         if d.get("descent_mps") is not None else "")
                print(f"  recovery {k}: {d['name']} opens ({d['event']}) at t = {d['time_s']:.2f} s, "
                      f"z = {d['altitude_m']:.1f} m, {d['speed_mps']:.1f} m/s{under}")
            else:
                print(f"  recovery {k}: {d['name']} ({d['event']}) never opens")
        print("events:")
        for e in res.events:
            spd = math.hypot(e.state["vx"], e.state["vz"])
            print(f"  {e.name:10s} t = {e.t:8.3f} s  x = {shown(e.state['x'], 2):9.2f} m  z = {shown(e.state['z'], 2):8.2f} m  "
                  f"speed = {spd:7.2f} m/s")

    if args.plot:
        if prm.design is not None and not prm.classic:
            plot_design_flight(res, prm, args.plot)
        else:
            plot_flight(res, args.plot)
        wrote(args.plot)
    args_plot, args.plot = args.plot, None
    emit(res, args, text=text, summary=s)
    args.plot = args_plot
    return 0


def best_angle_cmd(args, cfg) -> int:
    from .. import programs
    from ..models.rocket.studies import REFINE, WINDS, best_angle, describe_best_angle, parse_range

    wind = given(args, programs.get("rocket")).get("wind_mps", WINDS)
    with model_errors():
        winds = parse_range(wind)
    lo, hi, step = _angles(args.angles)
    base = params_from(args, cfg, skip=("wind_mps",))
    with model_errors():
        rows, grids = best_angle(base, winds, lo=lo, hi=hi, step=step, method=args.method, dt=args.dt, refine=REFINE)
        ran = describe_best_angle(base, winds, lo, hi, step, REFINE, args.method, args.dt)
    for r in rows:
        if min(r.best_angle_deg - lo, hi - r.best_angle_deg) < step:
            warn(f"wind {r.wind_mps:g} m/s: the best elevation {r.best_angle_deg:g} deg is at the edge of "
                 f"--angles {lo:g}:{hi:g}: widen the range")
    summary = {"ran": ran, "rows": [r.as_dict() for r in rows], "motor": base.motor,
               "angles_deg": {"low": lo, "high": hi, "step": step, "refine": REFINE},
               "method": args.method, "dt_s": args.dt,
               "angle_convention": "deg from the +x axis; the wind blows toward -x; above 90 leans downwind"}
    if args.plot:
        plot_best_angle(base, rows, args.plot, args.method, args.dt)
        wrote(args.plot)
    if args.out:
        _write_rows(args.out, [r.as_dict() for r in rows])
        wrote(args.out)
    if args.json:
        import json

        from ..core.results import _clean

        print(json.dumps(_clean(summary), indent=2))
    else:
        from .common import print_table

        print(ran)
        print_table([(r.wind_mps, r.best_angle_deg, r.tilt_downwind_deg, r.apogee_m, r.vertical_apogee_m,
                      r.apogee_m - r.vertical_apogee_m) for r in rows],
                    ["wind m/s", "best elevation deg", "tilt downwind deg", "apogee m", "apogee at 90 deg m", "gain m"],
                    title="best launcher elevation for each wind (figure 3 study)")
        print("the wind blows toward -x; an elevation above 90 deg leans the launcher downwind, "
              "against the rocket's turn into the wind")
    return 0


def _angles(text):
    try:
        parts = [float(v) for v in str(text).split(":")]
        lo, hi = parts[0], parts[1]
        step = parts[2] if len(parts) > 2 else 1.0
        if not (1 <= lo < hi <= 179 and step > 0) or len(parts) > 3:
            raise ValueError
    except (ValueError, IndexError):
        raise InputError("--angles", text, "lo:hi:step in degrees with 1 <= lo < hi <= 179, step > 0") from None
    return lo, hi, step


def _write_rows(path, rows):
    import csv
    import io
    import json

    from ..io import atomic_write

    if path.endswith(".json"):
        atomic_write(path, json.dumps(rows, indent=2))
        return
    if not path.endswith(".csv"):
        raise InputError("--out", path, "a .csv or .json file for a study")
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]))
    w.writeheader()
    for r in rows:
        w.writerow({k: repr(v) if isinstance(v, float) else v for k, v in r.items()})
    atomic_write(path, buf.getvalue())


def dispersion_cmd(args, cfg) -> int:
    from .rocket_dispersion import dispersion_cmd as run

    base = params_from(args, cfg)
    with model_errors():
        return run(args, base, _write_rows)
