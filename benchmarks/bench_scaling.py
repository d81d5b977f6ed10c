"""Benchmark 4: scaling with batch size (1, 1e3, 1e5, 1e6 runs) and with 1 and 2 local Dask workers.

Batch size: ``core.batch.run_batch`` on N runs of the rocket model (the reference model until the
rocket is in the tree); runs/s should be flat from a few thousand runs up (the loop is parallel over
runs; one run pays the call overhead alone).  Dask: the same Monte Carlo through ``motionsim sweep``
in-process (numba on all cores) and on a local Dask cluster of 1 and 2 single-threaded workers,
wall time including the cluster's start.

    PYTHONPATH=src python3 benchmarks/bench_scaling.py [--model rocket] [--sizes 1,1000,100000,1000000] [--dask-runs 20000]
"""

from __future__ import annotations

import argparse
import shutil
import tempfile
import time
from pathlib import Path

from _harness import (best_of, contention_note, first_model, fixed_options, fmt, load, numerics, perturbed_batch,
                      sample_options, table)


def batch_sizes(name, sizes):
    from motionsim.core.batch import run_batch

    mod = load(name)
    num = numerics(name, mod)
    method = num["method"] if num["method"] != "dopri5" else "rk4"
    rows = []
    P, Y0, pk = perturbed_batch(mod, max(sizes))
    run_batch(mod.MODEL, P[:8], Y0[:8], pk.tab, pk.t1, method=method, dt=num["dt"], t0=pk.t0)
    for n in sizes:
        reps = 5 if n <= 1000 else 1
        t, out = best_of(lambda: run_batch(mod.MODEL, P[:n], Y0[:n], pk.tab, pk.t1, method=method, dt=num["dt"],
                                           t0=pk.t0), reps)
        steps = int(out["steps"].sum())
        rows.append([name, fmt(n), fmt(t * 1e3), fmt(n / t), fmt(steps / t)])
    table(rows, ["model", "runs", "wall ms", "runs/s", "steps/s"])


def dask_workers(name, runs, prefer=()):
    from motionsim.sweep import plan, run_sweep

    mod = load(name)
    samples = sample_options(mod, prefer=prefer)
    tmp = Path(tempfile.mkdtemp(prefix="msbench-"))
    rows = []
    try:
        for label, kw in (("in-process (numba, all threads)", {}), ("Dask, 1 worker", {"workers": 1}),
                          ("Dask, 2 workers", {"workers": 2})):
            pl = plan(name, samples=samples, n_samples=runs, seed=1, fixed=fixed_options(name), chunk_size=max(1, runs // 20))
            out = tmp / f"{len(rows)}.parquet"
            t0 = time.perf_counter()
            st = run_sweep(pl, out, progress=False, **kw)
            wall = time.perf_counter() - t0
            rows.append([label, fmt(runs), fmt(wall), fmt(runs / wall), fmt(st["runs_per_s"])])
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    table(rows, ["execution", "runs", "wall s (incl. start)", "runs/s (wall)", "runs/s (chunks)"])
    print(f"sampled: {' '.join(samples)}")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=None)
    ap.add_argument("--sizes", default="1,1000,100000,1000000")
    ap.add_argument("--dask-runs", type=int, default=20000)
    ap.add_argument("--ref-sizes", default="1,1000,100000,1000000",
                    help="batch sizes for the reference model too (cheap runs: shows the 1e6 batch itself)")
    a = ap.parse_args(argv)
    name = a.model or first_model(["rocket"])
    print(f"# scaling, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    batch_sizes(name, [int(s) for s in a.sizes.split(",")])
    if a.ref_sizes and name != "reference":
        batch_sizes("reference", [int(s) for s in a.ref_sizes.split(",")])
    dask_workers(name, a.dask_runs)


if __name__ == "__main__":
    main()
