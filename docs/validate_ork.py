"""motionsim from the geometry alone against OpenRocket's stored flights (docs/rocket-validation.md).

Flies every stored simulation of the shared OpenRocket examples from the design, its motor and its
launch conditions, and prints the tables of docs/rocket-validation.md section 3: for one stage
(clusters included) apogee, maximum speed over the flight, flight time, the last recovery device's
opening altitude, stability margin at rod exit, Cd at Mach 0.3; for several stages each stage's
apogee and flight time; each beside OpenRocket's stored figure.

    PYTHONPATH=src python3 docs/validate_ork.py [--examples ../shared/data/ork]
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "src"))


def rows(examples: Path):
    from motionsim.models.rocket.design import read_ork
    from motionsim.models.rocket.design.stored import compare, representable, staged

    out, stages, skipped = [], [], []
    for f in sorted(examples.glob("*.ork")):
        for sim in read_ork(f).simulations:
            why = representable(sim)
            if why:
                skipped.append((f.stem, sim.name, why))
                continue
            (stages if staged(sim) else out).append(compare(f, sim.number))
    return out, stages, skipped


def stage_table(comparisons) -> str:
    """Each stage's apogee and flight time (stages from the top: 1 is the sustainer)."""
    n = max((len([k for k in c.figures if k.endswith("_apogee_m") and k.startswith("stage_")]) for c in comparisons),
            default=0)
    head = "| design | simulation | motors (from the top) | " + " | ".join(
        f"stage {k} apogee m (OR) | error | stage {k} flight time s (OR) | error" for k in range(1, n + 1)) + " |"
    lines = [head, "|---|---|---|" + "---|" * (4 * n)]
    for c in comparisons:
        cells = []
        for k in range(1, n + 1):
            for name, fmt in ((f"stage_{k}_apogee_m", ".2f"), (f"stage_{k}_flight_time_s", ".2f")):
                a, b = c.figures.get(name, (None, None))
                cells += ["-" if a is None or b is None else f"{a:{fmt}} ({b:{fmt}})", pct(c, name)]
        lines.append(f"| {c.design} | {c.simulation} | {c.motor} | " + " | ".join(cells) + " |")
    top = [abs(c.error("stage_1_apogee_m")) for c in comparisons]
    if top:
        lines.append("")
        lines.append(f"{len(comparisons)} staged flights. The top stage's apogee: largest error {100 * max(top):.2f} %.")
    return "\n".join(lines)


def pct(c, name) -> str:
    e = c.error(name)
    return "-" if math.isnan(e) else f"{100 * e:+.2f} %"


def table(comparisons, skipped) -> str:
    lines = ["| design | simulation | motor | apogee m (OR) | error | max speed m/s (OR) | error | "
             "flight time s (OR) | error | last opening m (OR) | error | "
             "margin at rod exit cal (OR) | difference | same air: margin (OR) | difference | Cd (OR) at Mach | error |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in comparisons:
        f = c.figures

        def pair(name, fmt):
            a, b = f[name]
            return "-" if a is None or b is None else f"{a:{fmt}} ({b:{fmt}})"

        lines.append(f"| {c.design} | {c.simulation} | {c.motor} | {pair('apogee_m', '.2f')} | "
                     f"{100 * c.error('apogee_m'):+.2f} % | {pair('max_speed_mps', '.2f')} | "
                     f"{100 * c.error('max_speed_mps'):+.2f} % | {pair('flight_time_s', '.2f')} | "
                     f"{pct(c, 'flight_time_s')} | {pair('last_deploy_altitude_m', '.1f')} | "
                     f"{pct(c, 'last_deploy_altitude_m')} | {pair('margin_rod_cal', '.2f')} | "
                     f"{c.error('margin_rod_cal'):+.3f} | {pair('margin_rod_same_air_cal', '.2f')} | "
                     f"{c.error('margin_rod_same_air_cal'):+.3f} | {pair('cd', '.3f')} at {f['cd_mach'][0]:.2f} | "
                     f"{100 * c.error('cd'):+.2f} % |")
    ap = [abs(c.error("apogee_m")) for c in comparisons]
    sp = [abs(c.error("max_speed_mps")) for c in comparisons]
    ft = [abs(c.error("flight_time_s")) for c in comparisons if not math.isnan(c.error("flight_time_s"))]
    dual = [c for c in comparisons if "Dual" in c.design]
    da = [abs(c.error("last_deploy_altitude_m")) for c in dual if not math.isnan(c.error("last_deploy_altitude_m"))]
    mg = [abs(c.error("margin_rod_cal")) for c in comparisons if not math.isnan(c.error("margin_rod_cal"))]
    ma = [abs(c.error("margin_rod_same_air_cal")) for c in comparisons
          if not math.isnan(c.error("margin_rod_same_air_cal"))]
    cd = [abs(c.error("cd")) for c in comparisons if not math.isnan(c.error("cd"))]
    lines.append("")
    lines.append(f"{len(comparisons)} flights. Apogee: mean absolute error {100 * statistics.mean(ap):.2f} %, largest "
                 f"{100 * max(ap):.2f} %. Max speed: largest {100 * max(sp):.2f} %. Flight time: largest "
                 f"{100 * max(ft):.2f} %"
                 + (f" (dual deployment: {100 * max(abs(c.error('flight_time_s')) for c in dual):.2f} %; the main's "
                    f"opening altitude: largest {100 * max(da):.2f} %)" if dual and da else "")
                 + ". Margin at rod exit: largest "
                 f"difference {max(mg):.3f} cal "
                 f"(in OpenRocket's air of that instant: {max(ma):.3f} cal). Cd: largest {100 * max(cd):.2f} %.")
    for design, sim, why in skipped:
        lines.append(f"Not flown: {design}, {sim}: {why}.")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--examples", default=str(ROOT.parent / "shared" / "data" / "ork"))
    a = ap.parse_args(argv)
    comparisons, stages, skipped = rows(Path(a.examples))
    print(table(comparisons, skipped))
    if stages:
        print()
        print(stage_table(stages))


if __name__ == "__main__":
    main()
