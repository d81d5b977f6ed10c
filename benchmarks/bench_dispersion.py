"""Flights a second of `motionsim rocket dispersion` (issue 26: at least 500 on this 2-core machine).

Times the study of 1000 flights (default spreads) in process, split into its two parts: drawing
and packing the flights (one RocketParams each, packed by the model) and flying them (compiled
batches, ``core.batch.run_batch``), for listing 3's rocket, a rocket with a parachute, and a
design; then the whole CLI command in a child process (start-up, plot and all).

    PYTHONPATH=src python3 benchmarks/bench_dispersion.py [--samples 1000] [--reps 3]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

from _harness import ROOT, contention_note, fmt, table

CASES = {
    "listing 3 (ballistic), wind 4": dict(wind_mps=4.0),
    "Estes C6, 0.3 m parachute, wind 4": dict(wind_mps=4.0, motor="Estes_C6", dry_mass_kg=0.048, diameter_m=0.025,
                                              cd=0.62, parachute_diameter_m=0.3, delay_s=5),
    "design simple.toml, wind 4": dict(wind_mps=4.0, design=str(ROOT / "src/motionsim/data/designs/simple.toml")),
}


def time_case(kw, samples, reps):
    import numpy as np

    import importlib

    from motionsim.models.rocket import RocketParams

    D = importlib.import_module("motionsim.models.rocket.dispersion")  # (the package's name is the function)

    base = RocketParams(**kw)
    D.dispersion(base, samples=8)  # compiled before the clock starts
    best = None
    for _ in range(reps):
        t0 = time.perf_counter()
        sp = D.check_spreads(base, {})
        dr = D.draw(base, samples, 1, sp)
        P, Y0, tabs = D.pack_draws(base, dr)
        t1 = time.perf_counter()
        res = [D.run_chunk(t) for t in D.tasks(P, Y0, tabs, base.t_end_s, "seed-pc2", 0.01)]
        t2 = time.perf_counter()
        if best is None or t2 - t0 < best[0]:
            flight = float(np.nanmean(np.concatenate([r["flight_time_s"] for r in res])))
            best = (t2 - t0, t1 - t0, t2 - t1, flight)
    return best


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--reps", type=int, default=3)
    a = ap.parse_args(argv)
    print(f"# dispersion, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    rows = []
    for name, kw in CASES.items():
        whole, pack, fly, flight = time_case(kw, a.samples, a.reps)
        rows.append((name, a.samples, fmt(flight), fmt(pack), fmt(fly), fmt(whole), fmt(a.samples / whole),
                     fmt(a.samples / fly)))
    table(rows, ["rocket", "flights", "mean flight s", "draw+pack s", "fly s", "study s", "flights/s (study)",
                 "flights/s (flying)"])
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [sys.executable, "-m", "motionsim", "rocket", "dispersion", "--samples", str(a.samples), "--wind", "4",
               "--plot", os.path.join(tmp, "land.png"), "--json"]
        t0 = time.perf_counter()
        subprocess.run(cmd, env=dict(os.environ, PYTHONPATH=str(ROOT / "src")), check=True, capture_output=True)
        wall = time.perf_counter() - t0
    print(f"\n$ motionsim rocket dispersion --samples {a.samples} --wind 4 --plot land.png --json: {wall:.2f} s "
          f"wall ({a.samples / wall:.0f} flights/s with start-up and the plot)")
    print(f"# {contention_note()}")


if __name__ == "__main__":
    main()
