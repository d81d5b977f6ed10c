"""``motionsim jump``: EVEL, the motorcycle ramp jump of part 3."""

from __future__ import annotations

import argparse

from ..core.errors import InputError
from .common import add_method_options, add_output_options, check_output_names, emit, finite_float, positive_float

EPILOG = """\
examples:
  motionsim jump --over 12 buses --angle 30 --speed 45
  motionsim jump --over 20 cars --angle 25 --speed 38 --plot jump.png
  motionsim jump --over canyon --angle 45 --solve      smallest take-off speed that reaches the ramp
obstacles, as the article sizes them along the jump: a car 6 m, a bus 15 m, the Snake River
Canyon 1451 m. Drag DRAG = C_d V^2 with the article's C_d 0.25 (motorcycle and rider), 150 kg.
"""


def register(sub, help_text):
    p = sub.add_parser("jump", help=help_text, description=(
        "EVEL (BYTE part 3): pick the ramp angle and speed, leap the motorcycle over cars, buses or the "
        "Snake River Canyon, and land on the downward ramp."),
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--over", nargs="+", default=["12", "buses"], metavar="WHAT",
                   help="N cars, N buses, or canyon (default: 12 buses)")
    p.add_argument("--angle", type=finite_float("--angle", "deg"), default=30.0, help="ramp angle, deg (30)")
    p.add_argument("--speed", type=positive_float("--speed", "m/s"), default=45.0, help="take-off speed, m/s (45)")
    p.add_argument("--solve", action="store_true", help="find the smallest take-off speed that lands on the ramp")
    p.add_argument("--mass", type=positive_float("--mass", "kg"), default=150.0, help="kg (150)")
    p.add_argument("--cd", type=finite_float("--cd", "kg/m"), default=0.25, help="folded drag coefficient (0.25)")
    p.add_argument("--wind", type=finite_float("--wind", "m/s"), default=0.0, help="head wind + / tail wind - (0)")
    p.add_argument("--lip-height", type=finite_float("--lip-height", "m"), default=4.0, help="ramp height, m (4)")
    p.add_argument("--landing-slope", type=finite_float("--landing-slope", "deg"), default=15.0,
                   help="landing ramp slope, deg (15)")
    p.add_argument("--no-picture", action="store_true", help="no ASCII picture")
    add_output_options(p)
    add_method_options(p, "seed-pc2", 0.01)
    p.set_defaults(func=main)


def parse_over(words):
    words = [w.lower() for w in words]
    if len(words) == 1 and words[0] in ("canyon", "snake", "snake-river"):
        return "canyon", 1
    if len(words) == 1 and words[0] in ("cars", "buses", "car", "bus"):
        return ("cars" if words[0].startswith("car") else "buses"), 12
    if len(words) == 2:
        n, kind = words
        kind = {"car": "cars", "cars": "cars", "bus": "buses", "buses": "buses", "busses": "buses"}.get(kind)
        try:
            count = int(n)
        except ValueError:
            count = None
        if kind and count is not None and count >= 1:
            return kind, count
    raise InputError("--over", " ".join(words), "N cars, N buses, or canyon (e.g. --over 12 buses)")


def main(args) -> int:
    from ..models import jump as J

    check_output_names(args)
    kind, count = parse_over(args.over)
    prm = J.JumpParams(angle_deg=args.angle, speed_mps=args.speed, obstacle=kind, count=count, mass_kg=args.mass,
                       cd_kgpm=args.cd, wind_mps=args.wind, lip_height_m=args.lip_height,
                       landing_slope_deg=args.landing_slope)
    solved = None
    if args.solve:
        v, res = J.solve_speed(prm, method=args.method, dt=args.dt)
        if v is None:
            raise InputError("--solve", f"{args.angle:g} deg", "an angle from which some speed up to 5000 m/s reaches the ramp")
        prm = prm.replace(speed_mps=v)
        solved = v
    else:
        res = J.run(prm, method=args.method, dt=args.dt)
    s = dict(res.summary)
    if solved is not None:
        s = {"solved_speed_mps": round(solved, 2), **s}

    def text():
        what = "the Snake River Canyon (1451 m)" if kind == "canyon" else f"{count} {kind}"
        if solved is not None:
            print(f"Smallest take-off speed that reaches the landing ramp over {what} from a {args.angle:g} deg ramp: "
                  f"{solved:.2f} m/s ({solved * 3.6:.0f} km/h, Mach {solved / 340.3:.2f})")
        print(f"EVEL jumps {what}: ramp {args.angle:g} deg, {prm.speed_mps:.2f} m/s, {args.mass:g} kg, C_d {args.cd:g}")
        if not args.no_picture:
            print(ascii_picture(res, res.course))
        for k in ("max_height_m", "flight_time_s", "touchdown_x_m", "touchdown_speed_mps", "landing_ramp_start_m",
                  "landing_ramp_end_m"):
            v = s.get(k)
            print(f"  {k:22s} {'-' if v is None else f'{v:.2f}'}")
        print()
        print(s["verdict"])

    if args.plot:
        plot_jump(res, res.course, args.plot, s["verdict"])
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
