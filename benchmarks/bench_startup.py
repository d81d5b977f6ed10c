"""Benchmark 5: wall time of `motionsim rocket --json` with a warm cache, start-up included.

The command runs once to warm numba's on-disk cache, then N more times; min and median wall times
are printed (a fresh interpreter each time, as a user would run it).  Python's own bytecode cache is
warm too, as in an installed package (pip writes the .pyc files): PYTHONDONTWRITEBYTECODE, if set
in the calling shell, is not passed on (with it, every motionsim module is compiled from source
each time, about 0.1 s).

    PYTHONPATH=src python3 benchmarks/bench_startup.py [--program rocket] [--n 5]
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time

from _harness import ROOT, contention_note, first_model


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--program", default=None)
    ap.add_argument("--n", type=int, default=5)
    a = ap.parse_args(argv)
    prog = a.program or first_model(["rocket"])
    if prog == "reference":
        print("start-up: skipped (no rocket program in this tree yet); timing `motionsim --help` instead")
        cmd = [sys.executable, "-m", "motionsim", "--help"]
    else:
        cmd = [sys.executable, "-m", "motionsim", prog, "--json"]
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    first = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if first.returncode != 0:
        print(f"start-up: `{' '.join(cmd[2:])}` failed: {first.stderr.strip()[-300:]}")
        return None
    times = []
    for _ in range(a.n):
        t0 = time.perf_counter()
        subprocess.run(cmd, env=env, capture_output=True, text=True, check=True)
        times.append(time.perf_counter() - t0)
    print(f"# start-up, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    print(f"`motionsim {' '.join(cmd[3:])}` warm cache, {a.n} runs: min {min(times):.3f} s, median "
          f"{statistics.median(times):.3f} s, max {max(times):.3f} s (target < 1.5 s: "
          f"{'met' if statistics.median(times) < 1.5 else 'NOT met'})")
    return times


if __name__ == "__main__":
    main()
