"""``motionsim rocket [fly|best-angle|dispersion]``: model rocket flight planner (part 3)."""

from __future__ import annotations

import argparse
import math
import re
from contextlib import contextmanager

from ..core.errors import InputError
from .common import add_method_options, add_output_options, check_output_names, emit, finite_float, positive_float, warn, seed_int

ACTIONS = ("fly", "best-angle", "dispersion")

# flag dest -> RocketParams field (the TOML file uses the same keys, with - or _)
FIELDS = {
    "motor": "motor", "dry_mass": "dry_mass_kg", "diameter": "diameter_m", "cd": "cd", "cm": "cm",
    "inertia": "inertia_kgm2", "rod_length": "rod_length_m", "angle": "angle_deg", "wind": "wind_mps",
    "atmosphere": "atmosphere", "parachute_diameter": "parachute_diameter_m", "parachute_cd": "parachute_cd",
    "delay": "delay_s", "drag_coeff": "drag_coeff_kgpm", "density": "density_kgm3",
    "site_altitude": "site_altitude_m", "deploy_lag": "deploy_lag_s", "t_end": "t_end_s",
    "gravity": "gravity_mps2", "gust": "gust_mps", "gust_period": "gust_period_s",
}
STRINGS = {"motor", "atmosphere"}
# the studies' argument names (in the model's errors) -> their flags
STUDY_FLAGS = {"winds": "--wind", "angles": "--angles", "samples": "--samples"}
# a negative number, also in exponent form ("-3e-5"), or a range or list starting with one ("-1e0:2:1"):
# argparse's own pattern takes "-3e-5" for a flag
_NUMBER = r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
NEGATIVE_NUMBER = re.compile(rf"^-{_NUMBER}(?:[:,]-?{_NUMBER})*$")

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
  motionsim rocket dispersion --samples 500 --seed 7 --wind 4 --plot landing.png
  motionsim rocket --list-motors
"""


def register(sub, help_text):
    p = sub.add_parser("rocket", help=help_text, description=(
        "Model rocket flight in the pitch plane (BYTE part 3, listing 3): thrust from a RASP .eng "
        "curve or the listing's table, drag, weathercocking moment, launch rod, wind, parachute."),
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p._negative_number_matcher = NEGATIVE_NUMBER  # (argparse has no public setting for it)
    p.add_argument("action", nargs="?", default="fly", help="fly (default), best-angle or dispersion; "
                   "or the name of a TOML file with the rocket's keys")
    p.add_argument("config", nargs="?", help="a TOML file with the rocket's keys (after an action)")
    g = p.add_argument_group("rocket")
    g.add_argument("--motor", help="seed-c6 (default), a shipped motor (Estes_C6, Estes_A8, ...) or an .eng file")
    g.add_argument("--list-motors", action="store_true", help="list the shipped motors and exit")
    g.add_argument("--dry-mass", type=positive_float("--dry-mass", "kg"), help="kg, rocket without motor (default 0.0333)")
    g.add_argument("--diameter", type=positive_float("--diameter", "m"), help="m, body diameter (with --cd)")
    g.add_argument("--cd", type=positive_float("--cd"), help="drag coefficient (with --diameter)")
    g.add_argument("--drag-coeff", type=positive_float("--drag-coeff", "kg/m"),
                   help="the seed's folded C_d in DRAG = C_d V^2 (default 1e-4)")
    g.add_argument("--cm", type=finite_float("--cm"), help="folded moment coefficient, < 0 (default -3e-5)")
    g.add_argument("--inertia", type=positive_float("--inertia", "kg m^2"), help="kg m^2, pitch moment of inertia")
    g.add_argument("--rod-length", type=finite_float("--rod-length", "m"), help="m (default 1)")
    g.add_argument("--angle", type=finite_float("--angle", "deg"), help="launcher elevation, deg from horizontal (default 90)")
    g.add_argument("--wind", help="m/s toward -x (default 0); best-angle: a range such as 0:10:2")
    g.add_argument("--gust", type=finite_float("--gust", "m/s"), help="gust amplitude, m/s (0): wind N + G sin(2 pi t/T)")
    g.add_argument("--gust-period", type=positive_float("--gust-period", "s"), help="gust period T, s (4)")
    g.add_argument("--atmosphere", choices=["constant", "isa"], help="constant density or ISA (default isa)")
    g.add_argument("--density", type=positive_float("--density", "kg/m^3"), help="constant atmosphere density (1.192)")
    g.add_argument("--site-altitude", type=finite_float("--site-altitude", "m"), help="launch site altitude for ISA")
    g.add_argument("--gravity", type=positive_float("--gravity", "m/s^2"), help="default 9.80665")
    g.add_argument("--parachute-diameter", type=positive_float("--parachute-diameter", "m"),
                   help="m; without it the flight is ballistic")
    g.add_argument("--parachute-cd", type=positive_float("--parachute-cd"), help="parachute Cd (default 0.8)")
    g.add_argument("--delay", type=finite_float("--delay", "s"), help="ejection delay: one of the motor's (default its longest)")
    g.add_argument("--deploy-lag", type=finite_float("--deploy-lag", "s"), help="s from ejection to open canopy (0)")
    g.add_argument("--t-end", type=positive_float("--t-end", "s"), help="longest flight simulated (600 s)")
    g.add_argument("--classic", action="store_true", help="listing 3's behaviour (rod, pi, rotation after burnout)")
    s = p.add_argument_group("studies")
    s.add_argument("--angles", default="60:120:1", help="best-angle: elevations searched, lo:hi:step (deg)")
    s.add_argument("--samples", type=int, default=200, help="dispersion: number of flights (200)")
    s.add_argument("--seed", type=seed_int(), default=1, help="dispersion: random seed (1)")
    s.add_argument("--wind-sd", type=finite_float("--wind-sd", "m/s"), default=1.0, help="dispersion: wind speed sd (1 m/s)")
    s.add_argument("--wind-dir-sd", type=finite_float("--wind-dir-sd", "deg"), default=15.0,
                   help="dispersion: wind direction sd (15 deg)")
    s.add_argument("--thrust-sd", type=finite_float("--thrust-sd"), default=0.05, help="dispersion: thrust sd, fraction (0.05)")
    s.add_argument("--cd-sd", type=finite_float("--cd-sd"), default=0.10, help="dispersion: drag sd, fraction (0.10)")
    add_output_options(p)
    add_method_options(p, "seed-pc2", 0.01)
    p.set_defaults(func=main)


def load_toml(path) -> dict:
    import tomllib

    try:
        with open(path, "rb") as fh:
            data = tomllib.load(fh)
    except OSError as exc:
        raise InputError("config", str(path), f"a readable TOML file ({exc.strerror})") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError("config", str(path), f"valid TOML ({exc})") from None
    except UnicodeDecodeError as exc:
        raise InputError("config", str(path), f"a UTF-8 TOML text file (byte {exc.start}: {exc.reason})") from None
    if "rocket" in data and isinstance(data["rocket"], dict):
        data = data["rocket"]
    out = {}
    for k, v in data.items():
        key = k.replace("-", "_")
        if key not in FIELDS:
            raise InputError(k, v, "one of the keys " + ", ".join(sorted(FIELDS)), str(path))
        out[key] = v
    return out


def params_from(args, config: dict | None = None):
    from ..models.rocket import RocketParams, classic_params

    values = dict(config or {})
    for dest in FIELDS:
        v = getattr(args, dest, None)
        if v is not None:
            values[dest] = v
    kw = {}
    for dest, v in values.items():
        if dest in STRINGS:
            if not isinstance(v, str):
                raise InputError(dest, v, "a text value")
            kw[FIELDS[dest]] = v
            continue
        if dest == "wind" and isinstance(v, str):
            try:
                v = float(v)
            except ValueError:
                raise InputError("--wind", v, "a number in m/s (a range a:b:c only with best-angle)") from None
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise InputError(dest, v, "a number")
        kw[FIELDS[dest]] = float(v)
    with model_errors():
        if getattr(args, "classic", False):
            base = classic_params(kw.pop("angle_deg", 90.0), kw.pop("wind_mps", 0.0))
            return base.replace(**kw)
        return RocketParams(**kw)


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
            raise InputError("action", action, "fly, best-angle, dispersion or a .toml file")
    if args.config:
        config = args.config
    cfg = load_toml(config) if config else None
    if action == "best-angle":
        return best_angle_cmd(args, cfg)
    if action == "dispersion":
        return dispersion_cmd(args, cfg)
    return fly(args, cfg)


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
        print(f"motor {motor.designation} ({motor.maker}): {motor.total_impulse:.2f} N s, burnout {motor.burnout_time:.3g} s; "
              f"lift-off mass {(prm.dry_mass_kg + motor.total_kg) * 1000:.1f} g"
              + (" (classic listing 3)" if prm.classic else ""))
        print(f"launcher {prm.angle_deg:g} deg, rod {prm.rod_length_m:g} m, wind {prm.wind_mps:g} m/s toward -x, "
              f"atmosphere {prm.atmosphere}, " + (f"parachute {prm.parachute_diameter_m:g} m" if prm.parachute_diameter_m
                                                   else "no parachute (ballistic)"))
        rows = [(k, _fmt(v)) for k, v in s.items()]
        for k, v in rows:
            print(f"  {k:22s} {v}")
        print("events:")
        for e in res.events:
            spd = math.hypot(e.state["vx"], e.state["vz"])
            print(f"  {e.name:10s} t = {e.t:8.3f} s  x = {e.state['x']:9.2f} m  z = {e.state['z']:8.2f} m  "
                  f"speed = {spd:7.2f} m/s")

    if args.plot:
        plot_flight(res, args.plot)
    args_plot, args.plot = args.plot, None
    emit(res, args, text=text, summary=s)
    args.plot = args_plot
    return 0


def _fmt(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def plot_flight(res, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import save_figure

    fig, ax = plt.subplots(2, 2, figsize=(10, 7))
    ax[0, 0].plot(res["x"], res["z"])
    for e in res.events:
        ax[0, 0].plot(e.state["x"], e.state["z"], "o", ms=4)
        ax[0, 0].annotate(e.name, (e.state["x"], e.state["z"]), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax[0, 0].set_xlabel("range x [m] (+ upwind)")
    ax[0, 0].set_ylabel("altitude z [m]")
    ax[0, 0].set_aspect("equal", adjustable="datalim")
    ax[0, 1].plot(res.t, res["z"])
    ax[0, 1].set_ylabel("altitude [m]")
    ax[1, 0].plot(res.t, res["speed"], label="ground speed")
    ax[1, 0].plot(res.t, res["airspeed"], label="airspeed", lw=0.8)
    ax[1, 0].legend()
    ax[1, 0].set_ylabel("speed [m/s]")
    ax[1, 1].plot(res.t, res["alpha"])
    ax[1, 1].set_ylabel("angle of attack [deg]")
    for a in (ax[0, 1], ax[1, 0], ax[1, 1]):
        a.set_xlabel("t [s]")
        a.grid(alpha=0.3)
    ax[0, 0].grid(alpha=0.3)
    fig.suptitle(f"rocket flight: apogee {res.summary['apogee_m']:.1f} m")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def best_angle_cmd(args, cfg) -> int:
    from ..models.rocket.studies import best_angle, parse_range

    with model_errors():
        winds = parse_range(args.wind if args.wind is not None else "0:10:2")
    lo, hi, step = _angles(args.angles)
    wind_saved, args.wind = args.wind, None
    base = params_from(args, cfg)
    args.wind = wind_saved
    with model_errors():
        rows, grids = best_angle(base, winds, lo=lo, hi=hi, step=step, method=args.method, dt=args.dt)
    for r in rows:
        if min(r.best_angle_deg - lo, hi - r.best_angle_deg) < step:
            warn(f"wind {r.wind_mps:g} m/s: the best elevation {r.best_angle_deg:g} deg is at the edge of "
                 f"--angles {lo:g}:{hi:g}: widen the range")
    summary = {"rows": [r.as_dict() for r in rows], "method": args.method, "dt_s": args.dt,
               "angle_convention": "deg from the +x axis; the wind blows toward -x; above 90 leans downwind"}
    if args.plot:
        plot_best_angle(base, rows, args.plot, args.method, args.dt)
    if args.out:
        _write_rows(args.out, [r.as_dict() for r in rows])
    if args.json:
        import json

        from ..core.results import _clean

        print(json.dumps(_clean(summary), indent=2))
    else:
        from .common import print_table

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


def plot_best_angle(base, rows, path, method, dt):
    """Figure 3 of the article: (a) trajectories without wind, (b) 90 deg launches in wind,
    (c) trajectories in the strongest wind, the best elevation drawn bold."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import save_figure
    from ..models import rocket as R

    def traj(**kw):
        r = R.run(base.replace(parachute_diameter_m=None, **kw), method=method, dt=dt)
        return r["x"], r["z"]

    wmax = max(r.wind_mps for r in rows)
    best_max = max(rows, key=lambda r: r.wind_mps)
    fig, ax = plt.subplots(1, 3, figsize=(15, 5.2), sharey=True)
    for a in (90, 85, 80, 75, 70):
        x, z = traj(angle_deg=float(a), wind_mps=0.0)
        ax[0].plot(x, z, label=f"{a} deg")
    ax[0].set_title("(a) trajectories with no wind")
    for r in rows:
        x, z = traj(angle_deg=90.0, wind_mps=r.wind_mps)
        ax[1].plot(x, z, label=f"wind {r.wind_mps:g} m/s")
    ax[1].set_title("(b) 90 deg launch with wind")
    angles = sorted({90.0, 95.0, 100.0, 105.0, 85.0, best_max.best_angle_deg})
    for a in angles:
        x, z = traj(angle_deg=float(a), wind_mps=wmax)
        bold = abs(a - best_max.best_angle_deg) < 1e-9
        ax[2].plot(x, z, lw=2.6 if bold else 1.0, label=f"{a:g} deg" + (" (best)" if bold else ""))
    ax[2].set_title(f"(c) trajectories with {wmax:g} m/s wind")
    for a in ax:
        a.axhline(0, color="0.5", lw=0.6)
        a.set_xlabel("range x [m] (wind blows toward -x)")
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    ax[0].set_ylabel("altitude z [m]")
    txt = "; ".join(f"{r.wind_mps:g} m/s: {r.best_angle_deg:.1f} deg" for r in rows)
    fig.suptitle("best launcher elevation (deg from horizontal, > 90 leans downwind): " + txt, fontsize=9)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def dispersion_cmd(args, cfg) -> int:
    from ..models.rocket.studies import dispersion

    base = params_from(args, cfg)
    with model_errors():
        d = dispersion(base, samples=args.samples, seed=args.seed, wind_sd=args.wind_sd, wind_dir_sd_deg=args.wind_dir_sd,
                       thrust_sd=args.thrust_sd, cd_sd=args.cd_sd, method=args.method, dt=args.dt)
    summary = {**d.summary(), "method": args.method, "dt_s": args.dt}
    if args.plot:
        plot_dispersion(d, args.plot)
    if args.out:
        rows = [{"x_m": float(p[0]), "y_m": float(p[1]), "apogee_m": float(a), "wind_mps": float(w),
                 "wind_dir_deg": float(wd), "thrust_scale": float(t), "cd_scale": float(c)}
                for p, a, w, wd, t, c in zip(d.points, d.apogee_m, d.wind_mps, d.wind_dir_deg, d.thrust_scale, d.cd_scale)]
        _write_rows(args.out, rows)
    if args.json:
        import json

        from ..core.results import _clean

        print(json.dumps(_clean(summary), indent=2))
    else:
        for k, v in summary.items():
            print(f"  {k:26s} {_fmt(v)}")
        print("x along the mean wind axis (the wind blows toward -x), y across it; "
              f"ellipse: {d.level:.0%} of landings")
    return 0


def plot_dispersion(d, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from ..io import save_figure

    major, minor, ang = d.ellipse
    th = np.linspace(0, 2 * np.pi, 200)
    c, s = math.cos(math.radians(ang)), math.sin(math.radians(ang))
    ex = d.mean[0] + major * np.cos(th) * c - minor * np.sin(th) * s
    ey = d.mean[1] + major * np.cos(th) * s + minor * np.sin(th) * c
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.scatter(d.points[:, 0], d.points[:, 1], s=8, alpha=0.6, label="landing points")
    ax.plot(ex, ey, "r-", label=f"{d.level:.0%} ellipse")
    ax.plot(0, 0, "k^", ms=9, label="launch pad")
    ax.set_xlabel("x [m] (wind blows toward -x)")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title(f"dispersion: {d.samples} flights, seed {d.seed}")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
