"""All benchmarks in one run, side by side (they are measurements, not tests).

    PYTHONPATH=src python3 benchmarks/run_all.py [--quick]

--quick: small sizes (a smoke run; the figures are not the issue's).  The machine should be idle:
each section prints the load average it saw.  RocketPy's section needs RocketPy importable from
this Python (pip install rocketpy); it is skipped with a message otherwise.
"""

from __future__ import annotations

import sys

import bench_batch
import bench_compile
import bench_montecarlo
import bench_rocketpy
import bench_scaling
import bench_solve_ivp
import bench_startup


def main():
    quick = "--quick" in sys.argv
    print("=" * 100)
    print("1. batch throughput vs hand-written C (benchmark-only C loops in benchmarks/c/)")
    bench_batch.main(["--runs", "2000"] if quick else [])
    print("=" * 100)
    print("2. one run vs scipy.integrate.solve_ivp at matched accuracy")
    bench_solve_ivp.main([])
    print("=" * 100)
    print("3. one rocket flight vs RocketPy 3-DOF")
    bench_rocketpy.main([])
    print("=" * 100)
    print("4. scaling with batch size and Dask workers")
    bench_scaling.main(["--sizes", "1,1000,10000", "--ref-sizes", "1,1000,100000" if quick else "1,1000,100000,1000000",
                        "--dask-runs", "2000" if quick else "10000"])
    print("=" * 100)
    print("5. start-up of `motionsim rocket --json` (warm cache)")
    bench_startup.main([])
    print("=" * 100)
    print("6. rocket Monte Carlo through `motionsim sweep`: runs/s and peak memory (1,000,000 runs: bench_montecarlo.py)")
    bench_montecarlo.main(["--runs", "20000" if quick else "100000"])
    print("=" * 100)
    print("7. cold compile per model (empty numba cache) and warm load")
    bench_compile.main(["suspension"] if quick else [])


if __name__ == "__main__":
    main()
