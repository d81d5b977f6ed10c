"""A rocket flown from its parts against the same flight with a given Cd, side by side.

Both fly the same motor, rod and step; the design flight reads its drag, normal-force slope and CP
from tables by Mach number and its CG and inertia by time (target: no more than 2x the cost of
the ``--cd`` flight).  Timed: one compiled run (``rocket.run``, median of the rounds, the
design's tables already built) and a compiled batch of N flights (``run_many``) per flight.

    PYTHONPATH=src python3 benchmarks/bench_design.py [--design simple] [--runs 2000] [--rounds 7]
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

from _harness import contention_note


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--design", default="simple")
    ap.add_argument("--motor", default="Estes_C6")
    ap.add_argument("--runs", type=int, default=2000)
    ap.add_argument("--rounds", type=int, default=7)
    a = ap.parse_args(argv)

    from motionsim.models.rocket import RocketParams, run, run_many

    from motionsim.models.rocket.design import Parachute, aero
    from motionsim.models.rocket.design.flight import load_design

    design = RocketParams(design=a.design, motor=a.motor, delay_s=None)
    s = run(design).summary
    # the same parachute on both (the design's, opened at ejection)
    chute = sum(aero.parachute_cda(c) for c in load_design(a.design).rocket.walk() if isinstance(c, Parachute))
    cd = RocketParams(motor=a.motor, dry_mass_kg=s["dry_mass_kg"], diameter_m=s["reference_diameter_m"],
                      cd=s["cd_mach03"], inertia_kgm2=1e-3, delay_s=design.delay_s,
                      parachute_diameter_m=(4 * chute / (math.pi * 0.8)) ** 0.5 if chute else None, parachute_cd=0.8)
    cases = {"--cd": cd, "design": design}
    for prm in cases.values():  # compile and build the tables once
        run(prm)
        run_many([prm] * 4)
    single = {k: [] for k in cases}
    batch = {k: [] for k in cases}
    for _ in range(a.rounds):
        for k, prm in cases.items():  # interleaved: both see the same machine
            t0 = time.perf_counter()
            run(prm)
            single[k].append(time.perf_counter() - t0)
            rows = [prm] * a.runs
            t0 = time.perf_counter()
            run_many(rows)
            batch[k].append((time.perf_counter() - t0) / a.runs)
    print(contention_note())
    print("| flight | one run ms (median) | batch us per flight (median) |")
    print("|---|---|---|")
    for k in cases:
        print(f"| {k} | {statistics.median(single[k]) * 1e3:.2f} | {statistics.median(batch[k]) * 1e6:.1f} |")
    r1 = statistics.median(single["design"]) / statistics.median(single["--cd"])
    r2 = statistics.median(batch["design"]) / statistics.median(batch["--cd"])
    print(f"design / --cd: one run {r1:.2f}x, batch {r2:.2f}x (target at most 2x)")


if __name__ == "__main__":
    main()
