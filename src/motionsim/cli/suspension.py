"""``motionsim suspension [run|compare|tune]``: ride of a car over a road (part 2 and beyond).

run (default): one model (single mass with the wheel on the road, quarter car
with a tyre that can leave the road, half car with bounce and pitch) over a
road, with the ride figures: natural frequencies and damping ratios, peak and
r.m.s. body acceleration, ISO 2631-1 Wk-weighted r.m.s. acceleration and its
comfort band, suspension travel, dynamic tyre load, time off the road,
settling time after the last bump. With no flags: listing 2's car (500 kg,
100 kN/m, 2000 N s/m, 10 m/s) on the seed's road.

compare: variants (vehicle classes of part 2's table 1, heavy duty or not, a
load in the back) over the same road: a ranked table and one overlaid plot.

tune: a spring/damper grid search for the setting with the least weighted
acceleration whose suspension travel stays within a limit.

The flags of the three cars' Params fields (their union, one flag a field) are made by
:func:`.params_cli.add_params` from the fields' metadata; ``--model`` picks the Params class.
"""

from __future__ import annotations

import argparse
import json
import sys
import textwrap

from ..io import PLOT_FORMATS
from .common import check_output_names, fmt, positive_float, print_table, warn, wrote

#: --model -> the program whose Params it runs
MODEL_PROGRAMS = {"single": "suspension", "quarter": "quarter_car", "half": "half_car"}
MODELS = tuple(MODEL_PROGRAMS)
#: the road's fields, flags of their own group
ROAD_FIELDS = ("road", "road_length_m", "road_seed")


def model_programs() -> dict:
    """{--model name: its Program}."""
    from .. import programs

    return {m: programs.get(name) for m, name in MODEL_PROGRAMS.items()}


def field_models() -> dict[str, tuple[str, ...]]:
    """{Params field: the models whose Params have it}, in flag order (the single car's fields first)."""
    out: dict[str, list[str]] = {}
    for m, prog in model_programs().items():
        for f in prog.param_fields():
            out.setdefault(f.name, []).append(m)
    return {k: tuple(v) for k, v in out.items()}


class _Store(argparse.Action):
    """argparse's store that also notes the destination in ``namespace.typed``: a flag left out keeps
    the chosen model's own default (the half car's body is heavier than the flag's default, the single
    car's), and a flag of a field the model lacks is refused only when it is typed."""

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, values)
        namespace.typed = getattr(namespace, "typed", frozenset()) | {self.dest}


def register(sub, help_text):
    from ..core.methods import METHODS
    from .params_cli import add_params, terms_epilog

    progs = model_programs()
    fields = {m: {f.name for f in prog.param_fields()} for m, prog in progs.items()}
    half_mass = {f.name: f.default for f in progs["half"].param_fields()}["body_mass_kg"]
    p = sub.add_parser("suspension", help=help_text, description=textwrap.fill(__doc__.split("\n\n")[1], 92, break_on_hyphens=False),
                       epilog="actions: run (default), compare, tune. See also: motionsim classic suspension.\n\n"
                              + terms_epilog(*progs.values()), formatter_class=argparse.RawDescriptionHelpFormatter)
    p.register("action", None, _Store)  # every plain flag notes that it was typed (see _Store)
    p.set_defaults(typed=frozenset())
    p.add_argument("action", nargs="?", choices=("run", "compare", "tune"), default="run",
                   help="run (default): one run; compare: variants over one road; tune: spring/damper grid search")
    p.add_argument("--model", choices=MODELS, default=MODELS[0],
                   help="single: part 2's body on a wheel that follows the road (default); quarter: body and wheel "
                        "masses, tyre that can leave the road; half: bounce and pitch, front and rear axles. "
                        "A flag left out keeps the model's own default (the defaults shown are the single car's; "
                        f"the half car's body is {half_mass:g} kg)")
    g = p.add_argument_group("vehicle (part 2, table 1: very soft values; their natural frequency is shown)")
    g.add_argument("--vehicle", metavar="NAME",
                   help="full-size, intermediate, compact, subcompact (compare: a comma list, 'base' for the car given by "
                        "the direct values, or 'all')")
    g.add_argument("--heavy-duty", action="store_true", help="+20 %% spring and damping (compare: adds heavy-duty variants)")
    g.add_argument("--front", action="store_true", help="-20 %% spring and damping (front wheel; single and quarter)")
    g.add_argument("--list-vehicles", action="store_true", help="print table 1 with each class's natural frequency and damping ratio")
    # one flag a field: the single car's fields, then those the quarter car adds, then the half car's
    add_params(p, progs["single"], skip=ROAD_FIELDS, title="direct values (SI; override the vehicle)")
    add_params(p, progs["quarter"], skip=fields["single"], title="quarter and half car")
    add_params(p, progs["half"], skip=fields["single"] | fields["quarter"], title="half car")
    add_params(p, progs["single"], skip=fields["single"] - set(ROAD_FIELDS), title="road")
    n = p.add_argument_group("numerics")
    n.add_argument("--method", default=progs["single"].default_method, choices=list(METHODS),
                   help="integration method (default %(default)s)")
    n.add_argument("--dt", type=positive_float("--dt", "s"), default=None,
                   help="step, s (default: chosen from the stiffest mode, the road table and the Wk band; "
                        "a longer step than the model can take gets a warning naming the step to use)")
    t = p.add_argument_group("tune")
    t.add_argument("--travel-limit", type=positive_float("--travel-limit", "m"), default=0.08,
                   help="largest suspension travel allowed, m (default %(default)s)")
    t.add_argument("--springs", metavar="LO:HI:N", help="spring grid, N/m (geometric; default 0.25-2 x the spring, 7 values)")
    t.add_argument("--dampers", metavar="LO:HI:N", help="damper grid, N s/m (geometric; default 0.25-4 x the damper, 7 values)")
    o = p.add_argument_group("output")
    o.add_argument("--json", action="store_true", help="print the figures as JSON (snake_case keys, units in the names)")
    o.add_argument("--out", metavar="FILE", help="run: write the trajectory (.csv, .json, .parquet); compare/tune: the table (.csv, .json)")
    o.add_argument("--plot", metavar="FILE", help=f"write a plot ({PLOT_FORMATS})")
    o.add_argument("--no-plot", action="store_true", help="write no plot, even with --plot (no plot is written unless --plot asks)")
    p.set_defaults(func=cmd)


def build_params(args):
    """The chosen model's Params from the flags typed (a flag left out keeps the model's default)."""
    from ..core.errors import InputError
    from ..models.suspension.studies import apply_vehicle

    progs = model_programs()
    kw = {}
    for field, models in field_models().items():
        if field not in args.typed or (field == "load_kg" and args.action == "compare"):
            continue  # compare: --load makes loaded variants of each car
        v = getattr(args, field)
        if args.model not in models:
            raise InputError(progs[models[0]].flag_of(field), v, f"--model {' or '.join(models)}")
        kw[field] = v
    direct = {k: kw.pop(k) for k in ("spring_npm", "damper_nspm") if k in kw}
    prm = progs[args.model].params(**kw)
    if args.vehicle and args.action != "compare":
        if args.vehicle == "base":
            raise InputError("--vehicle", "base", "a vehicle class (base is for compare)")
        prm = apply_vehicle(prm, args.vehicle, args.heavy_duty, args.front)
    elif (args.heavy_duty or args.front) and args.action != "compare":
        raise InputError("--heavy-duty/--front", True, "a --vehicle NAME to apply them to")
    if direct:
        prm = prm.replace(**direct)
        if args.model == "half" and args.vehicle:  # the direct values on both axles: spring_npm -> spring_front_npm ...
            prm = prm.replace(**{k.replace("_", f"_{e}_", 1): None for k in direct for e in ("front", "rear")})
    return prm


#: options of the model's functions that are flags of this command: a model error names the option
#: (``front``), the user sees the flag (``--front``)
OPTION_FLAGS = {"front": "--front", "vehicle": "--vehicle"}


def cli_error(exc, model: str):
    """A model's error spelt as this command's flag: an option as its flag, a Params field as its flag
    followed by the field's name where they differ (``--mass (body_mass_kg)``), the name the web and the
    sweep use."""
    from .params_cli import as_cli_error

    if exc.field in OPTION_FLAGS:
        return type(exc)(OPTION_FLAGS[exc.field], exc.value, exc.accepted, exc.where)
    err = as_cli_error(exc, model_programs()[model])
    if err is exc or err.field == "--" + exc.field:
        return err
    return type(exc)(f"{err.field} ({exc.field})", exc.value, exc.accepted, exc.where)


def cmd(args):
    from ..core.errors import InputError

    try:
        return _cmd(args)
    except InputError as exc:
        raise cli_error(exc, args.model) from None


def _cmd(args):
    if args.no_plot:   # run, compare and tune alike: --no-plot wins over --plot
        args.plot = None
    check_output_names(args)
    if args.list_vehicles:
        return list_vehicles(args)
    prm = build_params(args)
    if args.action == "compare":
        return cmd_compare(args, prm)
    if args.action == "tune":
        return cmd_tune(args, prm)
    return cmd_run(args, prm)


def list_vehicles(args):
    from ..models.suspension.ride import model_for, modes
    from ..models.suspension.studies import apply_vehicle, vehicles

    base = build_params(argparse.Namespace(**{**vars(args), "vehicle": None, "heavy_duty": False, "front": False}))
    rows = []
    for name, (k, c, ex) in vehicles().items():
        for hd in (False, True):
            prm = apply_vehicle(base, name, hd, False)
            model = model_for(prm)
            m = modes(model, model.pack(prm))[0]
            rows.append((name + (" heavy-duty" if hd else ""), ex, prm.spring_npm, prm.damper_nspm,
                         m.natural_frequency_hz, m.damping_ratio))
    m0 = modes(model_for(base), model_for(base).pack(base))[0]
    rows.append(("listing 2 car" if args.model != "half" else "default half car", "", base.spring_npm, base.damper_nspm,
                 m0.natural_frequency_hz, m0.damping_ratio))
    if args.json:
        print(json.dumps([dict(zip(("vehicle", "example", "spring_npm", "damper_nspm", "natural_frequency_hz", "damping_ratio"), r))
                          for r in rows], indent=2))
        return 0
    print_table(rows, ["vehicle", "example", "spring N/m", "damper N s/m", "f_n Hz", "zeta"],
                title=f"part 2, table 1 on a {base.mass:g} kg body ({args.model} model)")
    return 0


def _preset_line(args, s):
    if not args.vehicle:
        return None
    from ..models.suspension.studies import vehicles

    ex = vehicles().get(args.vehicle, (0, 0, ""))[2]
    return (f"vehicle {args.vehicle}{' heavy-duty' if args.heavy_duty else ''}{' front' if args.front else ''} "
            f"({ex}): natural frequency {s['natural_frequency_hz']:.3g} Hz, damping ratio {s['damping_ratio']:.3g}"
            + ("  (table 1's springs are very soft for this mass: real cars ride at 1-1.5 Hz)" if s["natural_frequency_hz"] < 0.8 else ""))


def cmd_run(args, prm):
    from ..models.suspension.ride import check_step, run_ride

    for w in check_step(prm, args.method, args.dt):
        warn(w)  # before the run: a step that long may make it diverge
    res = run_ride(prm, method=args.method, dt=args.dt)
    s = res.summary
    if args.out:
        res.save(args.out)
        wrote(args.out)
    if args.plot:
        cols = _plot_columns(args.model)
        res.plot(columns=cols, path=args.plot, title=f"suspension ({args.model}) on {s['road']}")
        wrote(args.plot)
    if args.json:
        from ..core.results import _clean

        print(json.dumps(_clean(s), indent=2))
        return 0
    line = _preset_line(args, s)
    if line:
        print(line)
    print(f"{args.model} model, road {s['road']} ({res.meta['road']}), {prm.speed_mps:g} m/s, "
          f"{s['method']} dt = {s['dt_s']:g} s, {s['duration_s']:g} s")
    print_table([(m["name"], m["natural_frequency_hz"], m["damping_ratio"]) for m in s["modes"]],
                ["mode", "natural frequency Hz", "damping ratio"])
    rows = [
        ("peak body acceleration", s["max_body_accel_mps2"], "m/s^2"),
        ("r.m.s. body acceleration", s["rms_body_accel_mps2"], "m/s^2"),
        ("Wk-weighted r.m.s. (ISO 2631-1)", s["weighted_rms_accel_mps2"], "m/s^2"),
        ("comfort (ISO 2631-1 Annex C)", s["comfort"], ""),
        ("peak suspension travel", s["max_travel_m"], "m"),
        ("r.m.s. suspension travel", s["rms_travel_m"], "m"),
        ("peak dynamic tyre load", s["max_dynamic_tyre_load_n"], "N"),
        ("r.m.s. dynamic tyre load", s["rms_dynamic_tyre_load_n"], "N"),
        ("time off the road", "n/a (wheel follows the road)" if s["time_off_road_s"] is None else s["time_off_road_s"], "s"),
        ("settling time after the last bump", "n/a" if s["settling_time_s"] is None else s["settling_time_s"], "s"),
    ]
    print_table(rows, ["figure", "value", "unit"])
    return 0


def _plot_columns(model):
    if model == "half":
        return ["z", "theta", "body_accel", "travel_front", "travel_rear"]
    if model == "quarter":
        return ["zb", "zw", "road", "body_accel", "travel"]
    return ["z", "road", "body_accel", "travel"]


def _check_table_out(args):
    from ..core.errors import InputError

    if args.out and not args.out.endswith((".csv", ".json")):
        raise InputError("--out", args.out, "a .csv or .json file for a table")


def cmd_compare(args, base):
    from ..models.suspension.studies import compare, describe_variants, variants

    _check_table_out(args)
    names = None
    if args.vehicle and args.vehicle != "all":
        names = [v.strip() for v in args.vehicle.split(",") if v.strip()]
    vs = variants(base, names, args.heavy_duty, args.load_kg if args.load_kg else None, args.front)
    from ..models.suspension.ride import check_step

    for w in sorted({w for v in vs for w in check_step(v.params, args.method, args.dt)}):
        warn(w)
    ranked = compare(vs, method=args.method, dt=args.dt)
    ran = describe_variants([v.params for v in vs], ranked[0].summary["method"], ranked[0].summary["dt_s"])
    rows = []
    for i, v in enumerate(ranked, 1):
        s = v.summary
        rows.append({
            "rank": i, "variant": v.label, "spring_npm": v.params.spring_npm, "damper_nspm": v.params.damper_nspm,
            "mass_kg": v.params.mass, "natural_frequency_hz": s["natural_frequency_hz"], "damping_ratio": s["damping_ratio"],
            "weighted_rms_accel_mps2": s["weighted_rms_accel_mps2"], "comfort": s["comfort"],
            "max_body_accel_mps2": s["max_body_accel_mps2"], "max_travel_m": s["max_travel_m"],
            "max_dynamic_tyre_load_n": s["max_dynamic_tyre_load_n"], "time_off_road_s": s["time_off_road_s"],
            "settling_time_s": s["settling_time_s"],
        })
    plot = None if args.no_plot else args.plot
    if plot:
        _compare_plot(ranked, plot, args)
        wrote(plot)
    if args.out:
        _save_rows(rows, args.out)
        wrote(args.out)
    if args.json:
        from ..core.results import _clean

        print(json.dumps(_clean({"ran": ran, "variants": rows, "plot": plot, "road": ranked[0].summary["road"],
                                 "method": ranked[0].summary["method"], "dt_s": ranked[0].summary["dt_s"]}), indent=2))
        return 0
    print(ran)
    keys = ["rank", "variant", "spring_npm", "damper_nspm", "mass_kg", "natural_frequency_hz", "damping_ratio",
            "weighted_rms_accel_mps2", "comfort", "max_travel_m", "max_body_accel_mps2", "settling_time_s"]
    heads = ["#", "variant", "spring N/m", "damper N s/m", "mass kg", "f_n Hz", "zeta", "a_w m/s^2", "comfort",
             "travel m", "peak acc m/s^2", "settle s"]
    if args.model != "single":
        keys.insert(-1, "time_off_road_s")
        heads.insert(-1, "off road s")
    print_table([[("n/a" if r[k] is None else r[k]) for k in keys] for r in rows], heads,
                title=f"{args.model} model on road {ranked[0].summary['road']} at {base.speed_mps:g} m/s, ranked by "
                      f"ISO 2631-1 weighted acceleration (lower rides better)")
    return 0


def _compare_plot(ranked, path, args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import save_figure

    fig, axes = plt.subplots(2, 1, sharex=True, figsize=(8, 6))
    pos = ranked[0].result.columns
    zname = "zb" if "zb" in pos else "z"
    for v in ranked:
        r = v.result
        z = r[zname] - r[zname][0]
        axes[0].plot(r.t, z, lw=1.2, label=v.label)
        axes[1].plot(r.t, r["body_accel"], lw=1.0, label=v.label)
    r0 = ranked[0].result
    road = r0["road"] if "road" in r0.columns else r0["road_front"]
    axes[0].plot(r0.t, road - road[0], color="0.5", lw=0.8, ls="--", label="road (under the front wheel)")
    axes[0].set_ylabel("body displacement [m]")
    axes[1].set_ylabel("body acceleration [m/s^2]")
    axes[1].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, loc="upper left")
    fig.suptitle(f"suspension variants ({args.model} model) on road {ranked[0].summary['road']}")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def _save_rows(rows, path):
    from ..core.errors import InputError
    from ..core.results import _clean
    from ..io import atomic_write

    if path.endswith(".json"):
        atomic_write(path, json.dumps(_clean(rows), indent=2))
    elif path.endswith(".csv"):
        import csv
        import io

        buf = io.StringIO()
        w = csv.DictWriter(buf, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else v) for k, v in r.items()})
        atomic_write(path, buf.getvalue())
    else:
        raise InputError("--out", path, "a .csv or .json file for a table")


def cmd_tune(args, base):
    from ..models.suspension.studies import grid_values, tune

    _check_table_out(args)
    springs = grid_values(args.springs, base.spring_npm, 0.25, 2.0, 7, "--springs")
    dampers = grid_values(args.dampers, base.damper_nspm, 0.25, 4.0, 7, "--dampers")
    best, rows, dt = tune(base, springs, dampers, args.travel_limit, method=args.method, dt=args.dt)
    if args.out:
        _save_rows(rows, args.out)
        wrote(args.out)
    if args.plot:
        _tune_plot(rows, springs, dampers, best, args)
        wrote(args.plot)
    if args.json:
        from ..core.results import _clean

        print(json.dumps(_clean({"best": best, "travel_limit_m": args.travel_limit, "grid": rows,
                                 "method": args.method, "dt_s": dt}), indent=2))
        return 0
    top = sorted(rows, key=lambda r: (not r["feasible"], r["weighted_rms_accel_mps2"]))[:10]
    print_table([(r["spring_npm"], r["damper_nspm"], r["natural_frequency_hz"], r["damping_ratio"],
                  r["weighted_rms_accel_mps2"], r["max_travel_m"], "yes" if r["feasible"] else "no") for r in top],
                ["spring N/m", "damper N s/m", "f_n Hz", "zeta", "a_w m/s^2", "travel m", f"travel <= {args.travel_limit:g}"],
                title=f"{len(rows)} settings ({args.model} model, road {base.road}); best 10")
    if best is None:
        print(f"no setting keeps the travel within {args.travel_limit:g} m: raise --travel-limit or stiffen the grid")
        return 1
    edge = []
    if best["spring_npm"] in (springs[0], springs[-1]) and len(springs) > 1:
        edge.append("spring")
    if best["damper_nspm"] in (dampers[0], dampers[-1]) and len(dampers) > 1:
        edge.append("damper")
    print(f"recommended: spring {fmt(best['spring_npm'])} N/m, damper {fmt(best['damper_nspm'])} N s/m "
          f"({best['natural_frequency_hz']:.3g} Hz, damping ratio {best['damping_ratio']:.3g}): weighted r.m.s. "
          f"{best['weighted_rms_accel_mps2']:.4g} m/s^2, travel {best['max_travel_m']:.4g} m")
    if edge:
        print(f"note: the best {' and '.join(edge)} lie on the edge of the grid: widen --springs/--dampers to look further")
    return 0


def _tune_plot(rows, springs, dampers, best, args):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from ..io import save_figure

    aw = np.array([r["weighted_rms_accel_mps2"] for r in rows]).reshape(len(springs), len(dampers))
    tr = np.array([r["max_travel_m"] for r in rows]).reshape(len(springs), len(dampers))
    fig, ax = plt.subplots(figsize=(7, 5))
    cs = ax.contourf(dampers, springs, aw, levels=15) if min(aw.shape) > 1 else None
    if cs is not None:
        fig.colorbar(cs, label="weighted r.m.s. acceleration [m/s^2]")
        c2 = ax.contour(dampers, springs, tr, levels=[args.travel_limit], colors="w")
        ax.clabel(c2, fmt=f"travel {args.travel_limit:g} m")
    if best:
        ax.plot(best["damper_nspm"], best["spring_npm"], "r*", ms=14)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("damper [N s/m]")
    ax.set_ylabel("spring [N/m]")
    fig.tight_layout()
    save_figure(fig, args.plot)
    plt.close(fig)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(0)
