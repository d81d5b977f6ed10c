"""Sweeps: grids and Monte Carlo draws over any model parameter, chunked, resumable, local or on Dask.

    from motionsim.sweep import plan, run_sweep
    pl = plan("rocket", params=["angle-deg=0:10:1"], samples=["wind=uniform(0,10)"], n_samples=1000, seed=1)
    stats = run_sweep(pl, "out.parquet")
    whole = run_trajectories(pl, [0, 10])   # full trajectories of runs 0 and 10 (a DataFrame)
"""

from .runner import Plan, SweepInterrupted, plan, read_results, run_sweep, run_trajectories, write_trajectories

__all__ = ["Plan", "SweepInterrupted", "plan", "read_results", "run_sweep", "run_trajectories", "write_trajectories"]
