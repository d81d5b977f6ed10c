"""Benchmark 7: cold compile time per model (an empty numba cache), and the warm load after it.

Each model runs in a fresh interpreter with its own empty MOTIONSIM_CACHE: the first simulate()
compiles the driver (``drive``), the first run_batch() the parallel batch loop (``batch``); a second
interpreter then loads both from the cache.  The model's program method is used (rk4 for an adaptive
one: the batch is fixed-step).

    PYTHONPATH=src python3 benchmarks/bench_compile.py [models...]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

from _harness import ROOT, contention_note, fmt, table

DEFAULT_MODELS = ["suspension", "rocket", "boat", "lander", "jump"]

CHILD = r"""
import json, sys, time
t0 = time.perf_counter()
from motionsim.core.batch import run_batch
from motionsim.core.simulate import simulate
from motionsim import programs
name = sys.argv[1]
prog = programs.get(name)
method = prog.default_method
dt = 0.005 if prog.default_dt is None else float(prog.default_dt)  # (the step is data: any compiles the same code)
method = "rk4" if method == "dopri5" else method
prm = prog.params()
pk = prog.model.pack(prm)
t1 = time.perf_counter()
simulate(prog.model, prm, method=method, dt=dt)
t2 = time.perf_counter()
run_batch(prog.model, pk.p[None, :], pk.y0[None, :], pk.tab, pk.t1, method=method, dt=dt, t0=pk.t0)
t3 = time.perf_counter()
print(json.dumps({"method": method, "import": t1 - t0, "drive": t2 - t1, "batch": t3 - t2}))
"""


def measure(name, cache):
    env = dict(os.environ, MOTIONSIM_CACHE=cache, PYTHONPATH=os.environ.get("MOTIONSIM_SRC", str(ROOT / "src")))
    res = subprocess.run([sys.executable, "-c", CHILD, name], capture_output=True, text=True, env=env, check=True)
    return json.loads(res.stdout.strip().splitlines()[-1])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="*")
    a = ap.parse_args(argv)
    print(f"# cold compile, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    rows = []
    for name in a.models or DEFAULT_MODELS:
        with tempfile.TemporaryDirectory(prefix="mscache-cold-") as cache:
            cold = measure(name, cache)
            warm = measure(name, cache)
        rows.append([name, cold["method"], fmt(cold["drive"]), fmt(cold["batch"]), fmt(cold["drive"] + cold["batch"]),
                     fmt(warm["drive"] + warm["batch"], 2)])
    table(rows, ["model", "method", "drive s (cold)", "batch s (cold)", "cold total s", "warm load + run s"])
    print("cold: first simulate() (compiles the driver) and first run_batch() (the parallel loop) with an empty"
          " cache; warm: the same in a new interpreter, loading both from the cache.")


if __name__ == "__main__":
    main()
