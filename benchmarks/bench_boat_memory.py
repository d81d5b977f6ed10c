"""The boat with its radiation memory (Cummins, fitted state-space) against the bottle model, side by side.

One process, both compiled and warm, timed in turns (best of --reps): the default 60 s run
(seed-pc2, dt 0.01 s) with ``hydrodynamics="none"`` (the bottles alone) and ``"strip"`` (A_inf, 12
memory states, the wave force from the coefficients), first the solve alone (``core.simulate`` with
the packed arrays), then ``boat.run`` end to end (packing included; the strip coefficients from the
disk cache); then a batch of --batch runs of each on the batch path (``core.batch.run_batch``).
Target: the memory costs at most 3x.

    PYTHONPATH=src python3 benchmarks/bench_boat_memory.py [--reps 5] [--batch 64]
"""

from __future__ import annotations

import argparse
import time

import numpy as np


def best(fn, reps):
    out = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t0)
    return min(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--batch", type=int, default=64)
    args = ap.parse_args()
    from motionsim.core.batch import run_batch
    from motionsim.core.simulate import simulate
    from motionsim.models import boat

    rows = []
    for hyd in ("none", "strip"):
        prm = boat.BoatParams(hydrodynamics=hyd)
        packed, _ = boat.pack_info(prm)
        solve = lambda: simulate(boat.MODEL, prm, method="seed-pc2", dt=0.01, packed=packed)
        whole = lambda: boat.run(prm)
        solve(), whole()
        P = np.tile(packed.p, (args.batch, 1))
        Y0 = np.tile(packed.y0, (args.batch, 1))
        Y0[:, 0] += np.linspace(0, 0.05, args.batch)
        batch = lambda: run_batch(boat.MODEL, P, Y0, packed.tab, packed.t1, method="seed-pc2", dt=0.01)
        res = batch()
        ok = int(np.sum(res["status"] == 0))
        rows.append((hyd, best(solve, args.reps), best(whole, args.reps), best(batch, args.reps) / args.batch, ok))
    print("| boat, default 60 s run | solve ms | boat.run ms | batch ms per run | batch runs ok |")
    print("|---|---|---|---|---|")
    for hyd, s, w, b, ok in rows:
        print(f"| hydrodynamics {hyd} | {s * 1e3:.1f} | {w * 1e3:.1f} | {b * 1e3:.2f} | {ok}/{args.batch} |")
    (_, s0, w0, b0, _), (_, s1, w1, b1, _) = rows
    print(f"| strip / none | {s1 / s0:.2f}x | {w1 / w0:.2f}x | {b1 / b0:.2f}x | |")


if __name__ == "__main__":
    main()
