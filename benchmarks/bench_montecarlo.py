"""Memory and speed of a 1,000,000-run rocket Monte Carlo through `motionsim sweep` (summaries only).

Runs the CLI in a child process (as a user would) and prints its wall time, runs per second and
peak resident memory (getrusage of the child): the sweep is chunked, so memory stays flat however
many runs there are (target: under 2 GB).

    PYTHONPATH=src python3 benchmarks/bench_montecarlo.py [--runs 1000000] [--workers 0]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _harness import ROOT, contention_note, first_model, fixed_options, load, sample_options

#: the Monte Carlo drawn for each program (others: +-5 % on a few numeric parameters)
SAMPLES = {"rocket": ["wind=uniform(0,10)", "angle=triangular(85,90,95)", "thrust-scale=normal(1,0.05)",
                      "drag-coeff=uniform(0.9e-4,1.1e-4)"]}  # parameters that leave the motor table alone


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--program", default=None)
    ap.add_argument("--runs", type=int, default=1_000_000)
    ap.add_argument("--workers", type=int, default=0)
    ap.add_argument("--out", default=None)
    ap.add_argument("--resume", action="store_true", help="continue an interrupted run (with the same --out)")
    a = ap.parse_args(argv)
    prog = a.program or first_model(["rocket"])
    mod = load(prog)
    samples = SAMPLES.get(prog) or sample_options(mod)
    out = Path(a.out) if a.out else Path(tempfile.mkdtemp(prefix="msmc-")) / "mc.parquet"
    cmd = [sys.executable, "-m", "motionsim", "sweep", prog, *sum((["--sample", s] for s in samples), []),
           *sum((["--set", s] for s in fixed_options(prog)), []), "--samples", str(a.runs), "--seed", "1",
           "--out", str(out), "--no-progress", "--json"]
    if a.workers:
        cmd += ["--workers", str(a.workers)]
    if a.resume:
        cmd += ["--resume"]
    env = dict(os.environ, PYTHONPATH=str(ROOT / "src"))
    print(f"# Monte Carlo, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    print("$ motionsim " + " ".join(cmd[3:]))
    t0 = time.perf_counter()
    # the child gets the default SIGINT handling even when this runs in the background (where it is
    # ignored), so that Ctrl-C / kill -INT interrupts it the way a user's Ctrl-C would
    res = subprocess.run(cmd, env=env, capture_output=True, text=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    wall = time.perf_counter() - t0
    peak_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    if res.returncode != 0:
        parts = out.with_name(out.name + ".parts")
        done = len(list(parts.glob("chunk-*"))) if parts.is_dir() else 0
        print(f"stopped ({res.returncode}): {res.stderr.strip()[-400:]}")
        if done:
            runs = done * min(10_000, max(16, -(-a.runs // 50)))
            print(f"{done} chunks (~{runs:,} runs) saved in {wall:.0f} s: {runs / wall:,.0f} runs/s; peak RSS "
                  f"{peak_kb / 1024:,.0f} MB; resume with: motionsim {' '.join(cmd[3:])} --resume")
        return None
    info = json.loads(res.stdout)
    size = out.stat().st_size / 1e6
    print(f"{info['rows']:,} runs of {prog} in {wall:.1f} s wall ({info['rows'] / wall:,.0f} runs/s including start-up; "
          f"{info['runs_per_s']:,.0f} runs/s in the chunk loop), method {info['method']} dt {info['dt_s']:g} s")
    print(f"peak RSS {peak_kb / 1024:,.0f} MB (target < 2048 MB: {'met' if peak_kb / 1024 < 2048 else 'NOT met'}); "
          f"output {out} {size:,.1f} MB, {info['n_chunks']} chunks")
    if a.workers:
        print("(with --workers the peak is the largest single process; the workers are separate processes)")
    if not a.out:
        out.unlink(missing_ok=True)
    return {"wall": wall, "peak_mb": peak_kb / 1024, **info}


if __name__ == "__main__":
    main()
