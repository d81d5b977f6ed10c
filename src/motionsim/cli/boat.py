"""``motionsim boat``: a hull of "bottles" in waves (part 4), heave and roll (or pitch).

Actions:
  run (default)  one run in a regular wave, a sea state of part 4's table 1
                 (--sea inlet --wind 5) or an irregular sea (--spectrum pm|jonswap)
  rao            sweep the wave period and plot heave and roll amplitude per unit
                 wave height (response amplitude operator) for one or several --hull

The flags are BoatParams' fields (:func:`~motionsim.cli.params_cli.add_params`: name, help and
default from the field's metadata), but the hull: ``--hull`` is the command's own, as rao repeats it;
the action, ``--periods``, ``--rao-height`` and the method and output options are the command's own too.
"""

from __future__ import annotations

import json
import math
import sys

from .common import add_method_options, add_output_options, check_output_names, positive_float, wrote

EPILOG = """examples:
  motionsim boat --sea inlet --wind 5
  motionsim boat --hull deep-vee --period 1.2 --roll-damping linear --roll-zeta 0.05 --json
  motionsim boat --spectrum jonswap --hs 0.5 --tp 3 --t-end 300 --json
  motionsim boat rao --hull seed --hull deep-vee --plot rao.png

hulls: seed (part 4 figure 3), flat-bottom, deep-vee, catamaran, trihull, or a CSV file with
columns x,draft[,area] (m, m, m^2; a half-section, mirrored).  The moment of inertia is
sum(m x^2) (listing 4 summed 2 m x: see `motionsim classic boat`).  The water's added mass,
radiation damping (with its memory) and wave force come from the hull's sections by a strip
method (--hydrodynamics strip, the default; bem: Capytaine, the [bem] extra; none: the bottles alone,
as the seed); natural periods with added mass beside the hydrostatic ones (heave
2 pi sqrt(m / (rho g sum A)), roll 2 pi sqrt(I / (W GM)), GM = KB + BM - KG with --kg the CG above
the keel), with a warning when the wave period is within 15 %."""


#: the sections of ``--help``: BoatParams' fields by what they set (a field in none lands in "other")
GROUPS = (
    ("hull", ("bottle_area_m2", "section_length_m", "grid_length_m", "grid_stations", "grid_taper", "cg_offset_m", "axis",
              "mass_kg", "kg_m", "radius_of_gyration_m", "inertia_rule", "rho_kgm3", "gravity_mps2", "two_pi")),
    ("waves", ("sea", "wind_mps", "height_m", "length_m", "period_s", "depth_m", "heading_deg", "spectrum", "hs_m", "tp_s",
               "gamma", "components", "seed")),
    ("damping", ("heave_zeta", "roll_damping", "roll_zeta", "roll_quad", "pitch_zeta")),
    ("start and end", ("z0_m", "roll0_deg", "pitch0_deg", "t_end_s")),
)
#: BoatParams' fields that are the command's own options (``--hull`` repeats for ``rao``)
OWN_FIELDS = ("hull",)


def register(sub, help_text):
    import argparse

    from .. import programs
    from .params_cli import add_params, help_of, terms_epilog

    prog = programs.get("boat")
    fields = {f.name: f for f in prog.param_fields()}
    p = sub.add_parser("boat", help=help_text, description=__doc__.split("\n\n")[0],
                       epilog=EPILOG + "\n\n" + terms_epilog(prog), formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("action", nargs="?", choices=["run", "rao"], default="run",
                   help="run (default): one run; rao: response curves over wave period")
    p.add_argument(prog.flag_of("hull"), action="append", dest="hulls", metavar="NAME|CSV",
                   help=help_of(fields["hull"]) + " (rao: repeat to compare)")
    grouped = set(OWN_FIELDS)
    for title, names in GROUPS:
        add_params(p, prog, skip=set(fields) - set(names), title=title)
        grouped.update(names)
    if set(fields) - grouped:
        add_params(p, prog, skip=grouped, title="other")
    from ..models.boat.response import RAO_HEIGHT_M, RAO_PERIODS

    r = p.add_argument_group("rao (the web study page's defaults too)")
    r.add_argument("--periods", metavar="A:B:N", default="{:g}:{:g}:{:d}".format(*RAO_PERIODS),
                   help="rao: wave periods from A to B s in N steps (default %(default)s)")
    r.add_argument("--rao-height", type=positive_float("--rao-height", "m"), default=RAO_HEIGHT_M,
                   help="rao: wave height in m (small: a linear response; default %(default)s, as Python's rao())")
    add_method_options(p, prog.default_method, prog.default_dt)
    add_output_options(p)
    p.set_defaults(func=cmd)


def boat_params(args, hull=None):
    """BoatParams from the parsed flags: the generated ones, and ``hull`` (else the last ``--hull``)."""
    from .. import programs
    from .params_cli import params_from

    prm = params_from(args, programs.get("boat"))
    hull = hull or (args.hulls[-1] if args.hulls else None)
    return prm.replace(hull=hull) if hull else prm


def cli_error(exc, flags=None):
    """A model's error with its Params field spelt as this command's flag (``wind_mps`` -> ``--wind``);
    a field left out (value None) is said as argparse says a missing argument."""
    from ..programs import get
    from .params_cli import as_cli_error

    if flags and exc.field in flags:
        err = type(exc)(flags[exc.field], exc.value, exc.accepted, exc.where)
    else:
        err = as_cli_error(exc, get("boat"))
    if err.value is None and err.field.startswith("--"):
        err.args = (f"the following arguments are required: {err.field} (expected {err.accepted})",)
    return err


def cmd(args) -> int:
    check_output_names(args)
    if args.action == "rao":
        return cmd_rao(args)
    from ..core.errors import InputError

    if args.hulls and len(args.hulls) > 1:
        raise InputError("--hull", args.hulls, "one hull for a run (several only with `motionsim boat rao`)")
    from ..models import boat

    prm = boat_params(args)
    try:
        res = boat.run(prm, method=args.method, dt=args.dt)
    except InputError as exc:
        raise cli_error(exc) from None
    s = res.summary
    info = res.boat_info
    ang = prm.axis
    cols = ["z", "roll_deg", "wave_m", "bottles_out"] + (["pitch_deg"] if info.pitch_period else [])

    def text():
        print(f"boat: hull {info.hull.name} ({info.hull.note})")
        print(f"  mass {info.mass:.4g} kg, {ang} inertia {info.inertia_r:.4g} kg m^2 (sum m x^2"
              + (", from the radius of gyration" if prm.radius_of_gyration_m else "") + ")")
        nat = f"  natural periods: heave {info.heave_period:.3f} s, {ang} {info.roll_period:.3f} s"
        if info.pitch_period:
            nat += f", pitch {info.pitch_period:.3f} s"
        print(nat + (" (hydrostatic)" if info.hydro else ""))
        if info.hydro:
            h = info.hydro
            tr = f"{h['natural_roll_period_s']:.3f} s" if h["natural_roll_period_s"] else "none (unstable)"
            print(f"  with the water's added mass: heave {h['natural_heave_period_s']:.3f} s, {ang} {tr}; radiation "
                  f"damping ratio heave {h['damping_ratio_heave']:.3g}, {ang} {h['damping_ratio_roll'] or 0:.3g} (strip method)")
        wv = info.wave
        if prm.spectrum == "none":
            print(f"  wave: height {wv['height_m']:g} m, period {wv['period_s']:g} s, length {wv['length_m']:.4g} m ({wv['source']})")
        else:
            print(f"  sea: {prm.spectrum} spectrum, Hs {wv['hs_m']:g} m, Tp {wv['tp_s']:g} s, "
                  f"{prm.components} components, seed {prm.seed}")
        dmp = info.damping
        droll = "none (as the seed)" if dmp["roll"] == "none" else (
            f"linear, zeta {dmp['roll_zeta']:g}" + (f" + quadratic {dmp['roll_quad_per_rad']:g}/rad" if dmp["roll"] == "quadratic" else ""))
        dheave = "none (as the seed)" if prm.heave_zeta == 0 else f"linear, zeta {prm.heave_zeta:g}"
        print(f"  damping: {ang} {droll}; heave {dheave}")
        print(f"  {res.meta['method']}, dt {res.meta['dt']:g} s, {res.t[-1]:g} s")
        for n in s["notes"]:
            print(n)
        print(f"max heave {s['max_heave_m']:.4g} m (rms {s['rms_heave_m']:.4g}), max {ang} {s[f'max_{ang}_deg']:.4g} deg "
              f"(rms {s[f'rms_{ang}_deg']:.4g})")
        if info.pitch_period:
            print(f"max pitch {s['max_pitch_deg']:.4g} deg (rms {s['rms_pitch_deg']:.4g})")
        if info.r_eq:
            print(f"static heel {s['static_heel_deg']:.3g} deg")
        hp, rp = s["heave_period_s"], s[f"{ang}_period_s"]
        print("observed periods: heave " + (f"{hp:.3f} s" if hp else "-") + f", {ang} " + (f"{rp:.3f} s" if rp else "-"))
        if s["left_water"]:
            print(f"bottles left the water (first at {s['first_bottle_out_s']:.3f} s, at most {s['max_bottles_out']} at once)")
        else:
            print("no bottle left the water")
        if s["hull_left_water"]:
            print(f"the whole hull left the water at {s['hull_left_water_s']:.3f} s: the boat leaps")
        if "msdv_m_s1_5" in s:
            print(f"motion sickness dose value (ISO 2631-1 W_f, vertical at the CG): {s['msdv_m_s1_5']:.3g} m/s^1.5")

    if args.json:
        for n in s["notes"]:
            print(n, file=sys.stderr)
    from .common import emit

    emit(res, args, text=text, summary=s, plot_columns=cols)
    return 0


def parse_periods(text):
    from ..core.errors import InputError

    try:
        a, b, n = text.split(":")
        a, b, n = float(a), float(b), int(n)
    except ValueError:
        raise InputError("--periods", text, "A:B:N, e.g. 0.6:4:35 (periods A to B s in N steps)") from None
    if not (0 < a < b and math.isfinite(b) and 2 <= n <= 400):
        raise InputError("--periods", text, "0 < A < B and 2 <= N <= 400")
    from ..models.boat.response import rao_periods

    return rao_periods(a, b, n)


def cmd_rao(args) -> int:
    import numpy as np

    from ..core.errors import InputError
    from ..models import boat

    periods = parse_periods(args.periods)
    hulls = args.hulls or [boat.BoatParams().hull]
    curves = []
    for h in hulls:
        prm = boat_params(args, hull=h).replace(sea=None, wind_mps=None, spectrum="none")
        try:
            curves.append(boat.rao(prm, periods, method=args.method, dt=args.dt, height_m=args.rao_height))
        except InputError as exc:
            raise cli_error(exc, {"height_m": "--rao-height"}) from None
    if args.plot:
        plot_rao(curves, args.plot, args.rao_height)
        wrote(args.plot)
    if args.out:
        write_rao_csv(curves, args.out)
        wrote(args.out)
    ran = boat.describe_rao([c["hull"] for c in curves], periods, args.rao_height, args.depth_m, args.method, args.dt)
    if args.json:
        data = {"ran": ran, "wave_height_m": args.rao_height, "periods_s": periods.tolist(), "depth_m": args.depth_m,
                "method": args.method, "dt_s": args.dt, "hulls": [
                    {k: _json_cells(v) for k, v in c.items()} for c in curves]}
        print(json.dumps(data, indent=2))
        return 0
    from .common import print_table

    print(ran)
    for c in curves:
        for note in c.get("notes", []):
            print(note, file=sys.stderr)
    for c in curves:
        tr = _period(c["natural_roll_period_s"])
        print(f"{c['hull']}: natural periods heave {c['natural_heave_period_s']:.3f} s, "
              f"{args.axis} {tr}; peak heave RAO {np.nanmax(c['heave_rao']):.3g} at "
              f"{c['period_s'][np.nanargmax(c['heave_rao'])]:.3g} s, peak {args.axis} {np.nanmax(c['roll_deg_per_m']):.3g} deg/m at "
              f"{c['period_s'][np.nanargmax(c['roll_deg_per_m'])]:.3g} s")
        if "linear_heave_rao" in c:
            lh, lr = c["linear_heave_rao"], c["linear_roll_deg_per_m"]
            print(f"  linear (coefficients, sway free): peak heave RAO {lh.max():.3g} at {c['period_s'][lh.argmax()]:.3g} s, "
                  f"peak {args.axis} {lr.max():.3g} deg/m at {c['period_s'][lr.argmax()]:.3g} s; hydrostatic periods "
                  f"heave {c['hydrostatic_heave_period_s']:.3f} s, {args.axis} {_period(c['hydrostatic_roll_period_s'])}")
    headers = ["period s"] + [f"{c['hull']} heave" for c in curves] + [f"{c['hull']} {args.axis} deg/m" for c in curves]
    rows = []
    for i, T in enumerate(periods):
        rows.append([float(T)] + [float(c["heave_rao"][i]) for c in curves] + [float(c["roll_deg_per_m"][i]) for c in curves])
    print_table(rows, headers, title=f"response per unit wave height (wave height {args.rao_height:g} m, "
                + ("deep water)" if args.depth_m is None else f"depth {args.depth_m:g} m)"))
    return 0


def _json_cells(v):
    """A curve for JSON: NaN (a period with no steady response) as null."""
    if hasattr(v, "tolist"):
        v = v.tolist()
    if isinstance(v, list):
        return [None if isinstance(x, float) and not math.isfinite(x) else x for x in v]
    return v


def _period(v) -> str:
    """A natural period for the text, or 'none (unstable)' (no restoring force)."""
    return f"{v:.3f} s" if v is not None and math.isfinite(v) else "none (unstable)"


def write_rao_csv(curves, path):
    import io

    from ..core.errors import InputError
    from ..io import atomic_write

    if not str(path).endswith(".csv"):
        raise InputError("--out", path, "a .csv file for `boat rao`")
    buf = io.StringIO()
    buf.write("hull,period_s,length_m,heave_rao,roll_deg_per_m,roll_rao_slope\n")
    for c in curves:
        for i in range(len(c["period_s"])):
            cells = [float(c[k][i]) for k in ("period_s", "length_m", "heave_rao", "roll_deg_per_m", "roll_rao_slope")]
            buf.write(c["hull"] + "," + ",".join(repr(v) if math.isfinite(v) else "" for v in cells) + "\n")
    atomic_write(path, buf.getvalue())


def plot_rao(curves, path, height):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import save_figure

    pitch = any("pitch_deg_per_m" in c for c in curves)
    fig, axes = plt.subplots(3 if pitch else 2, 1, sharex=True, figsize=(7, 8.5 if pitch else 6))
    a1, a2 = axes[0], axes[1]
    for c in curves:
        line, = a1.plot(c["period_s"], c["heave_rao"], marker=".", label=c["hull"])
        a1.axvline(c["natural_heave_period_s"], color=line.get_color(), ls=":", lw=0.8)
        line2, = a2.plot(c["period_s"], c["roll_deg_per_m"], marker=".", label=c["hull"])
        if c["natural_roll_period_s"] is not None and math.isfinite(c["natural_roll_period_s"]):
            a2.axvline(c["natural_roll_period_s"], color=line2.get_color(), ls=":", lw=0.8)
        if "linear_heave_rao" in c:
            a1.plot(c["period_s"], c["linear_heave_rao"], color=line.get_color(), ls="--", lw=1.0,
                    label=f"{c['hull']} linear")
            a2.plot(c["period_s"], c["linear_roll_deg_per_m"], color=line2.get_color(), ls="--", lw=1.0,
                    label=f"{c['hull']} linear")
        if "pitch_deg_per_m" in c:
            line3, = axes[2].plot(c["period_s"], c["pitch_deg_per_m"], marker=".", label=c["hull"])
            axes[2].axvline(c["natural_pitch_period_s"], color=line3.get_color(), ls=":", lw=0.8)
    a1.set_ylabel("heave / wave height [-]")
    a2.set_ylabel("roll per m of wave height [deg/m]")
    if pitch:
        axes[2].set_ylabel("pitch per m of wave height [deg/m]")
    axes[-1].set_xlabel("wave period [s]")
    for a in axes:
        a.grid(alpha=0.3)
        a.legend()
        a.set_yscale("log")
    fig.suptitle(f"response amplitude operator (wave height {height:g} m; dotted: natural periods;\n"
                 "dashed: linear, from the hydrodynamic coefficients, sway free)")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
