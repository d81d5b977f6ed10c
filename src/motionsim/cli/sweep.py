"""``motionsim sweep <program> ...``: grids and Monte Carlo draws over any model parameter."""

from __future__ import annotations

import argparse
import json
import sys

from .common import positive_float, seed_int, wrote

EPILOG = """\
NAME is a parameter of the program: its CLI flag without the dashes (dry-mass) or its
field's name (dry_mass_kg), in the Params' SI units (angles in *_deg fields in degrees).

examples:
  motionsim sweep reference --param k=1:4:0.5 --param c=0:1:0.25 --set x0=1 --out grid.csv
  motionsim sweep rocket --sample wind=uniform(0,10) --samples 100000 --seed 1 --out mc.parquet
  motionsim sweep rocket ... --workers 2                  # a local Dask cluster
  motionsim sweep rocket ... --scheduler tcp://host:8786  # an existing Dask cluster
  motionsim sweep rocket ... --resume                     # after Ctrl-C or a crash
  motionsim sweep rocket ... --trajectories 0,10-12       # runs 0, 10, 11, 12 whole, too

Columns: the varied parameters, status, t_end, steps, final state (<var>_end),
first time of each event (<event>_t_s), max_/min_/rms_<output>, and the
program's own summary columns where it defines them.
"""


def register(sub, help_text):
    from ..programs import REGISTRY

    p = sub.add_parser("sweep", help=help_text, description=help_text + ".", epilog=EPILOG,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("program", help="the program to sweep: " + ", ".join(REGISTRY))
    g = p.add_argument_group("what to run")
    g.add_argument("--param", action="append", default=[], metavar="NAME=START:STOP:STEP",
                   help="a grid (STOP included when on the grid; also NAME=a,b,c); several are crossed")
    g.add_argument("--sample", action="append", default=[], metavar="NAME=DIST(...)",
                   help="draws: normal(mu,sigma) uniform(a,b) lognormal(mu,sigma) triangular(a,m,b) choice(a,b,..)")
    g.add_argument("--samples", type=int, default=0, metavar="N", help="number of draws (with --sample)")
    g.add_argument("--seed", type=seed_int(), default=None, metavar="S", help="random seed (default: a new one, printed)")
    g.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="a fixed parameter value")
    n = p.add_argument_group("numerics (default: the program's own)")
    n.add_argument("--method", default=None, help="integration method")
    n.add_argument("--dt", type=positive_float("--dt", "s"), default=None, help="step in s")
    n.add_argument("--rtol", type=positive_float("--rtol"), default=1e-9, help="dopri5 relative tolerance")
    n.add_argument("--atol", type=positive_float("--atol"), default=1e-12, help="dopri5 absolute tolerance")
    o = p.add_argument_group("execution and output")
    o.add_argument("--out", required=True, metavar="FILE", help="results: .parquet or .csv (one row per run)")
    o.add_argument("--chunk-size", type=int, default=None, metavar="RUNS", help="runs per chunk (default: from the run count)")
    o.add_argument("--workers", type=int, default=0, metavar="N", help="a local Dask cluster of N worker processes")
    o.add_argument("--scheduler", default=None, metavar="ADDRESS", help="an existing Dask scheduler, tcp://HOST:PORT")
    o.add_argument("--resume", action="store_true", help="finish an interrupted sweep (only the missing chunks)")
    o.add_argument("--keep-parts", action="store_true", help="keep the chunk files after writing --out")
    o.add_argument("--trajectories", default=None, metavar="RUNS",
                   help="also store these runs whole (row numbers from 0: 0,5,17 or 10-19; at most 1000): "
                        "FILE's name + .trajectories, one row per step, the run number first")
    o.add_argument("--no-progress", action="store_true", help="no progress bar")
    o.add_argument("--json", action="store_true", help="print the sweep's figures as JSON")
    p.set_defaults(func=cmd_sweep)


def cmd_sweep(args) -> int:
    from ..core.errors import InputError
    from ..sweep import SweepInterrupted, plan, run_sweep, write_trajectories
    from ..sweep.runner import parse_runs

    if args.workers < 0:
        raise InputError("--workers", args.workers, "a number of worker processes >= 0")
    if args.workers and args.scheduler:
        raise InputError("--workers", args.workers, "no --workers with --scheduler (the cluster has its own)")
    if args.chunk_size is not None and args.chunk_size < 1:
        raise InputError("--chunk-size", args.chunk_size, "a number of runs >= 1")
    _check_outputs(args)
    pl = plan(args.program, params=args.param, samples=args.sample, n_samples=args.samples, seed=args.seed,
              fixed=args.set, method=args.method, dt=args.dt, rtol=args.rtol, atol=args.atol,
              chunk_size=args.chunk_size)
    runs = parse_runs(args.trajectories, pl.spec.n_runs) if args.trajectories is not None else None
    show = not args.no_progress and sys.stderr.isatty()
    try:
        st = run_sweep(pl, args.out, resume=args.resume, workers=args.workers, scheduler=args.scheduler,
                       progress=show, keep_parts=args.keep_parts)
    except SweepInterrupted as exc:
        print(f"motionsim: interrupted: {exc}", file=sys.stderr)
        return 130
    wrote(st["out"])
    if "parts" in st:   # --keep-parts: the chunk files stay, and are said like every file written
        wrote(f"{st['parts']}/ ({st['n_chunks']} chunk files and their manifest)")
    if st["n_invalid"]:
        print(f"warning: {st['n_invalid']} runs had parameters out of range (status 'invalid'); first: "
              f"{st['first_invalid']}", file=sys.stderr)
    if runs is not None:
        path, n_rows = write_trajectories(pl, runs, args.out)
        st["trajectories"], st["trajectory_rows"] = str(path), n_rows
        wrote(path)
    if args.json:
        keys = ("out", "rows", "n_chunks", "skipped", "wall_s", "runs_per_s", "n_invalid", "seed", "hash", "method", "dt_s")
        more = {k: st[k] for k in ("trajectories", "trajectory_rows") if k in st}
        print(json.dumps({k: st[k] for k in keys} | {"computed": len(st["computed"])} | more, indent=2))
    else:
        seed = f", seed {st['seed']}" if st["seed"] is not None else ""
        n_c = len(st["computed"])
        print(f"{_count(st['rows'], 'run')} ({_count(n_c, 'chunk')} computed, {st['skipped']} resumed) in "
              f"{st['wall_s']:.2f} s, {_rate(st['runs_per_s'])} runs/s ({st['method']}, dt {st['dt_s']:g} s{seed}) "
              f"-> {st['out']}")
        if runs is not None:
            print(f"{_count(len(runs), 'run')} stored whole ({st['trajectory_rows']} rows) -> {st['trajectories']}")
    return 0


def _check_outputs(args):
    """The results file (and the trajectories beside it) can be written: known before the sweep runs."""
    from ..io import check_output
    from ..sweep.runner import trajectories_path

    check_output(args.out, "--out")
    if args.trajectories is not None:
        check_output(trajectories_path(args.out), "--out")


def _count(n: int, noun: str) -> str:
    return f"{n:,} {noun}" + ("" if n == 1 else "s")


def _rate(r: float) -> str:
    return f"{r:,.0f}" if r >= 100 else f"{r:.3g}"
