"""``motionsim jump``: EVEL, the motorcycle ramp jump of part 3.

The flags are the JumpParams' fields (:func:`~motionsim.cli.params_cli.add_params`), but ``obstacle``
and ``count``, which ``--over`` sets; ``--solve``, ``--play`` and ``--no-picture`` are the command's own.
"""

from __future__ import annotations

import argparse

from ..core.errors import InputError
from .common import add_method_options, add_output_options, check_output_names, emit, shown, wrote
from .params_cli import add_params, params_from, terms_epilog

#: the fields --over sets
OVER_FIELDS = ("obstacle", "count")


def _epilog(d) -> str:
    """The examples, and the article's figures as the Params' defaults ``d`` hold them."""
    return f"""\
examples:
  motionsim jump --over 12 buses --angle 30 --speed 45
  motionsim jump --over 20 cars --angle 25 --speed 38 --plot jump.png
  motionsim jump --over canyon --angle 45 --solve      smallest take-off speed that reaches the ramp
  motionsim jump --play                                the game: pick angle and speed, try again
obstacles, as the article sizes them along the jump: a car 6 m, a bus 15 m, the Snake River
Canyon 1451 m. Drag DRAG = C_d V^2 with the article's C_d {d.cd_kgpm:g} (motorcycle and rider), {d.mass_kg:g} kg.
"""


def _over_text(d) -> str:
    return "canyon" if d.obstacle == "canyon" else f"{d.count} {d.obstacle}"


def register(sub, help_text):
    from .. import programs

    prog = programs.get("jump")
    d = prog.params()
    p = sub.add_parser("jump", help=help_text, description=(
        "EVEL (BYTE part 3): pick the ramp angle and speed, leap the motorcycle over cars, buses or the "
        "Snake River Canyon, and land on the downward ramp."),
        epilog=_epilog(d) + "\n" + terms_epilog(prog), formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--over", nargs="+", default=None, metavar="WHAT",
                   help=f"N cars, N buses, or canyon (default: {_over_text(d)})")
    p.add_argument("--solve", action="store_true", help="find the smallest take-off speed that lands on the ramp")
    p.add_argument("--play", action="store_true",
                   help="play the game: type the angle and the speed, see the jump, try again (q quits)")
    p.add_argument("--no-picture", action="store_true", help="no ASCII picture")
    add_params(p, prog, skip=OVER_FIELDS, title="the jump")
    add_output_options(p)
    add_method_options(p, prog.default_method, prog.default_dt)
    p.set_defaults(func=main)


def parse_over(words) -> dict:
    """``--over`` words -> the fields they set (a count left out is the Params' default)."""
    words = [w.lower() for w in words]
    if len(words) == 1 and words[0] in ("canyon", "snake", "snake-river"):
        return {"obstacle": "canyon"}
    if len(words) == 1 and words[0] in ("cars", "buses", "car", "bus"):
        return {"obstacle": "cars" if words[0].startswith("car") else "buses"}
    if len(words) == 2:
        n, kind = words
        kind = {"car": "cars", "cars": "cars", "bus": "buses", "buses": "buses", "busses": "buses"}.get(kind)
        try:
            count = int(n)
        except ValueError:
            count = None
        if kind and count is not None and count >= 1:
            return {"obstacle": kind, "count": count}
    raise InputError("--over", " ".join(words), "N cars, N buses, or canyon (e.g. --over 12 buses)")


def main(args) -> int:
    from .. import programs
    from ..models import jump as J

    prog = programs.get("jump")
    check_output_names(args)
    over = parse_over(args.over) if args.over is not None else {}
    prm = params_from(args, prog, extra=over, own={f: "--over" for f in OVER_FIELDS})
    if args.play:
        if args.solve:
            raise InputError("--play", "with --solve", "one of --play or --solve")
        from .jump_play import play

        return play(prm, prog, args.method, args.dt, None if args.no_picture else ascii_picture)
    solved = None
    if args.solve:
        v, res = J.solve_speed(prm, method=args.method, dt=args.dt)
        if v is None:
            raise InputError("--solve", f"{prm.angle_deg:g} deg", "an angle from which some speed up to 5000 m/s reaches the ramp")
        prm = prm.replace(speed_mps=v)
        solved = v
    else:
        res = prog.run(prm, method=args.method, dt=args.dt)
    s = dict(res.summary)
    if solved is not None:
        s = {"solved_speed_mps": round(solved, 2), **s}

    def text():
        what = "the Snake River Canyon (1451 m)" if prm.obstacle == "canyon" else f"{prm.count} {prm.obstacle}"
        if solved is not None:
            print(f"Smallest take-off speed that reaches the landing ramp over {what} from a {prm.angle_deg:g} deg ramp: "
                  f"{solved:.2f} m/s ({solved * 3.6:.0f} km/h, Mach {solved / 340.3:.2f})")
        print(f"EVEL jumps {what}: ramp {prm.angle_deg:g} deg, {prm.speed_mps:.2f} m/s, {prm.mass_kg:g} kg, "
              f"C_d {prm.cd_kgpm:g}")
        if not args.no_picture:
            print(ascii_picture(res, res.course))
        for k in ("max_height_m", "flight_time_s", "touchdown_x_m", "touchdown_speed_mps", "landing_ramp_start_m",
                  "landing_ramp_end_m"):
            v = s.get(k)
            print(f"  {k:22s} {'-' if v is None else f'{shown(v, 2):.2f}'}")
        print()
        print(s["verdict"])
        if s["outcome"] != "landed":
            print(s["hint"])

    if args.plot:
        plot_jump(res, res.course, args.plot, s["verdict"])
        wrote(args.plot)
    plot, args.plot = args.plot, None
    emit(res, args, text=text, summary=s)
    args.plot = plot
    return 0


def ascii_picture(res, c, width=78, height=18) -> str:
    import numpy as np

    x, z = res["x"], res["z"]
    x0 = min(-4.0, float(x.min()))
    x1 = max(c.ramp_end + 3.0, float(x.max()) + 2.0)
    prof = c.profile
    zmin = min(0.0, float(z.min()), float(np.min(prof[(prof[:, 0] >= x0) & (prof[:, 0] <= x1), 1])))
    zmax = max(float(z.max()), c.lip) * 1.05 + 0.5
    grid = [[" "] * width for _ in range(height)]

    def row(zz):
        return int(round((zmax - zz) / (zmax - zmin) * (height - 1)))

    xs = np.linspace(x0, x1, width + 1)
    for j in range(width):
        seg = (prof[:, 0] >= xs[j]) & (prof[:, 0] <= xs[j + 1])
        hs = [float(np.interp(xs[j], prof[:, 0], prof[:, 1])), float(np.interp(xs[j + 1], prof[:, 0], prof[:, 1]))]
        hs += list(prof[seg, 1])
        h = max(hs)
        mid = 0.5 * (xs[j] + xs[j + 1])
        over_obstacle = c.obstacle != "canyon" and c.first <= mid <= c.last
        mark = {"cars": "C", "buses": "B"}.get(c.obstacle, "#") if over_obstacle else "#"
        for i in range(max(0, row(h)), height):
            grid[i][j] = mark if (over_obstacle and i < row(0.0)) else "#"
    for xi, zi in zip(x, z):
        j = int((xi - x0) / (x1 - x0) * width)
        i = row(zi)
        if 0 <= j < width and 0 <= i < height and grid[i][j] == " ":
            grid[i][j] = "."
    td = res.event("touchdown")
    if td is not None:
        j = min(width - 1, int((td.state["x"] - x0) / (x1 - x0) * width))
        i = min(height - 1, max(0, row(td.state["z"])))
        grid[i][j] = "X"
    lines = ["".join(r).rstrip() for r in grid]
    lines.append(f"{x0:.0f} m".ljust(width - 8) + f"{x1:.0f} m")
    return "\n".join(lines)


def plot_jump(res, c, path, verdict):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import save_figure

    fig, ax = plt.subplots(figsize=(11, 4.5))
    prof = c.profile
    x0 = min(-5.0, float(res["x"].min()))
    x1 = max(c.ramp_end + 5.0, float(res["x"].max()) + 5.0)
    keep = (prof[:, 0] >= x0 - 60) & (prof[:, 0] <= x1 + 1)
    px, pz = prof[keep, 0], prof[keep, 1]
    base = min(pz.min(), 0) - 1
    ax.fill_between(px, pz, base, color="0.6", step=None, label="ground, ramps, obstacles")
    ax.plot(res["x"], res["z"], "r-", label="EVEL")
    td = res.event("touchdown")
    if td:
        ax.plot(td.state["x"], td.state["z"], "kx", ms=10)
    ax.set_xlim(x0, x1)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("height [m]")
    ax.set_title(verdict if len(verdict) < 110 else verdict[:107] + "...", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
