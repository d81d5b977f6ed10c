"""Benchmark: one tree's compiled batch against another's, side by side (old and new source alternating).

Each tree runs in a worker process of its own (``PYTHONPATH=<tree>/src``, the same numba cache folder
unless given), which loads the model's batch once and then times one batch each time it is asked; the
parent asks the two in turn, round after round, so that the machine's drift falls on both alike.
Printed: each model's best and median time a batch per tree and the median of the per-round ratios
old / new (above 1.0: the new tree is faster).

    python benchmarks/bench_trees.py OLD_TREE NEW_TREE [rocket suspension boat] --runs 20000 --rounds 8
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

#: model -> (the module holding MODEL, method, step, seconds simulated or None for the program's own)
MODELS = {
    "rocket": ("motionsim.models.rocket", "seed-pc2", 0.01, None),
    "suspension": ("motionsim.models.suspension", "rk4", 0.005, None),
    "boat": ("motionsim.models.boat", "seed-pc2", 0.01, 10.0),
}

WORKER = r"""
import importlib, json, sys, time
import numpy as np
sys.path.insert(0, sys.argv[1])
from _harness import perturbed_batch
from motionsim.core.batch import run_batch
module, method, dt, t1, runs = json.loads(sys.argv[2])
mod = importlib.import_module(module)
P, Y0, pk = perturbed_batch(mod, runs, base=mod.MODEL.Params())
t_end = pk.t0 + t1 if t1 else pk.t1
run_batch(mod.MODEL, P[:64], Y0[:64], pk.tab, t_end, method=method, dt=dt, t0=pk.t0)
print("ready", flush=True)
for line in sys.stdin:
    t = time.perf_counter()
    out = run_batch(mod.MODEL, P, Y0, pk.tab, t_end, method=method, dt=dt, t0=pk.t0)
    t = time.perf_counter() - t
    print(json.dumps({"t": t, "steps": int(out["steps"].sum()), "y": float(np.abs(out["y_end"]).sum())}), flush=True)
"""


def start(tree: Path, spec, runs: int, cache: str | None):
    env = dict(os.environ, PYTHONPATH=str(tree / "src"))
    if cache:
        env["MOTIONSIM_CACHE"] = cache
    here = Path(__file__).resolve().parent
    proc = subprocess.Popen([sys.executable, "-c", WORKER, str(here), json.dumps([*spec, runs])], env=env,
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    if line.strip() != "ready":
        raise SystemExit(f"worker for {tree} did not start")
    return proc


def ask(proc) -> dict:
    proc.stdin.write("go\n")
    proc.stdin.flush()
    return json.loads(proc.stdout.readline())


def compare(name, old: Path, new: Path, runs: int, rounds: int, cache: str | None) -> dict:
    spec = MODELS[name]
    a, b = start(old, spec, runs, cache), start(new, spec, runs, cache)
    try:
        ta, tb, ratios = [], [], []
        for k in range(rounds):
            first, second = (a, b) if k % 2 == 0 else (b, a)
            r1, r2 = ask(first), ask(second)
            ra, rb = (r1, r2) if first is a else (r2, r1)
            if ra["steps"] != rb["steps"] or ra["y"] != rb["y"]:
                print(f"{name}: the trees' batches differ (steps {ra['steps']} / {rb['steps']}, "
                      f"sum |y| {ra['y']!r} / {rb['y']!r})")
            ta.append(ra["t"])
            tb.append(rb["t"])
            ratios.append(ra["t"] / rb["t"])
    finally:
        for p in (a, b):
            p.stdin.close()
            p.wait()
    return {"model": name, "runs": runs, "rounds": rounds, "old_best_s": min(ta), "new_best_s": min(tb),
            "old_median_s": statistics.median(ta), "new_median_s": statistics.median(tb),
            "ratio_median": statistics.median(ratios), "ratio_best": min(ta) / min(tb)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old", type=Path)
    ap.add_argument("new", type=Path)
    ap.add_argument("models", nargs="*", default=list(MODELS))
    ap.add_argument("--runs", type=int, default=20000)
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--cache", help="MOTIONSIM_CACHE for both workers (default: the environment's)")
    args = ap.parse_args(argv)
    print(f"# old tree {args.old}, new tree {args.new}, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
          f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    print(f"{'model':>10} {'runs':>7} {'rounds':>6} {'old best s':>10} {'new best s':>10} {'old/new median':>14} "
          f"{'old/new best':>12}")
    for name in args.models:
        r = compare(name, args.old, args.new, args.runs, args.rounds, args.cache)
        print(f"{name:>10} {r['runs']:>7} {r['rounds']:>6} {r['old_best_s']:>10.3f} {r['new_best_s']:>10.3f} "
              f"{r['ratio_median']:>14.3f} {r['ratio_best']:>12.3f}", flush=True)


if __name__ == "__main__":
    main()
