"""Many runs of one model in one compiled, parallel loop (summaries, not trajectories)."""

from __future__ import annotations

import math
import threading

import numba
import numpy as np

from .methods import get_method
from .simulate import check_step

#: one parallel batch at a time in this process: numba's default threading layer (workqueue) aborts
#: the process when two threads launch parallel kernels at once (the web app's run and study pools)
PARALLEL = threading.Lock()


def run_batch(model, P, Y0, tab, t1, method="rk4", dt=0.01, t0=0.0, rtol=1e-9, atol=1e-12, dt_max=math.inf,
              tab_idx=None):
    """Run rows of ``P`` (parameters) from rows of ``Y0`` (initial states).

    tab: the table all runs share (2-D), or a stack of tables of one shape (3-D) with ``tab_idx``
    giving each run's (default: run r reads ``tab[r]``).

    Returns a dict of arrays: status, t_end, y_end (runs x n), ev_t (runs x events,
    first occurrence, NaN if none), ev_y (runs x events x n), out_max, out_min,
    out_rms (runs x outputs), steps.
    """
    method = get_method(method)
    check_step(dt, t0, t1)
    kern = model.kernels()
    P = np.ascontiguousarray(P, float)
    Y0 = np.ascontiguousarray(Y0, float)
    runs = P.shape[0]
    tabs = np.ascontiguousarray(tab, float)
    if tabs.ndim == 2:
        tabs = tabs[None]
        tab_idx = np.zeros(runs, np.int64)
    elif tabs.ndim == 3:
        tab_idx = np.arange(runs, dtype=np.int64) if tab_idx is None else np.ascontiguousarray(tab_idx, np.int64)
        if tab_idx.shape != (runs,) or (runs and not (0 <= tab_idx.min() and tab_idx.max() < tabs.shape[0])):
            raise ValueError(f"tab_idx: one index a run into the {tabs.shape[0]} tables")
    else:
        raise ValueError(f"tab: a table (2-D) or a stack of tables (3-D), not {tabs.ndim}-D")
    n = model.n_pos + model.n_vel
    n_ev = max(len(model.events), 1)
    n_out = max(len(model.outputs), 1)
    A, b, c, berr = method.tableau_arrays()
    ev_dir, ev_term = model.event_spec  # (the same argument types as simulate's: one compiled driver)
    status = np.empty(runs, np.int64)
    t_end = np.empty(runs)
    y_end = np.empty((runs, n))
    ev_t = np.empty((runs, n_ev))  # (every column written by the kernel: NaN for an event a run never met)
    ev_y = np.empty((runs, n_ev, n))
    ostats = np.empty((runs, 3, n_out))
    steps = np.empty(runs, np.int64)
    # one worker a thread, each taking the next few runs not yet taken (the kernel's own dynamic
    # schedule: numba's prange splits its iterations into one fixed block a thread): a thread slowed
    # by other work, or given longer runs, no longer leaves the others idle at the end.  A few runs
    # a claim: the claim (an atomic add) costs next to nothing even for the shortest runs, and the
    # last claims end close together.
    workers = numba.get_num_threads()
    chunk = max(1, min(8, runs // (8 * workers)))
    old = numba.set_parallel_chunksize(0)  # (a chunk size set by the caller would put all workers on one thread)
    try:
        args = (Y0, float(t0), float(t1), float(dt), P, tabs, tab_idx, int(method.kind_code),
                int(method.start_code), A, b, c, berr, float(rtol) if method.adaptive else 0.0, float(atol),
                float(dt_max), ev_dir, ev_term, status, t_end, y_end, ev_t, ev_y, ostats, steps, workers, chunk)
        # (not for RK4 in a model's own four-stage loop, kernel_step.py's FAST_RK4 path: it is one
        # method's code already, and a constant kind made it slower)
        from .firstrun import note_batch_compile

        note_batch_compile(model, kern)
        with PARALLEL:
            batch_for(kern, args, literal_kind=not (model.fast_rk4 and method.name == "rk4"))(*args)
    finally:
        numba.set_parallel_chunksize(old)
    dur = np.maximum(t_end - t0, 1e-300)
    return {
        "status": status, "t_end": t_end, "y_end": y_end, "ev_t": ev_t, "ev_y": ev_y,
        "out_max": ostats[:, 0, :], "out_min": ostats[:, 1, :],
        "out_rms": np.sqrt(ostats[:, 2, :] / dur[:, None]), "steps": steps,
    }


#: the position of the method's kind among the arguments of the driver's ``batch`` (kernel_drive.py)
_KIND_ARG = 7
_COMPILED: dict = {}


def batch_for(kern, args, literal_kind=True):
    """The driver's ``batch`` compiled (or loaded from the cache) for these arguments with the
    method's kind a compile-time constant (numba's literal type), as a callable skipping numba's
    dispatch.

    With the kind a constant, LLVM drops the other methods' branches of the step and lays it out
    as one method's (faster; numba's ``literally`` does the same but re-dispatches every call).
    A kind is compiled the first time a batch uses it, then loaded from numba's cache.  The types
    are the arguments' own (``numba.typeof``).  The single run (core.simulate) keeps one driver for
    every method, the kind a run-time value; so does a batch with ``literal_kind`` false.
    """
    from numba import typeof, types

    from .jit import compiled_for

    dispatcher = kern.batch
    if not hasattr(dispatcher, "compile"):  # not a numba function (a stand-in): called as it is
        return dispatcher
    sig = tuple(types.literal(a) if i == _KIND_ARG and literal_kind else typeof(a) for i, a in enumerate(args))
    fn = _COMPILED.get((dispatcher, sig))
    if fn is None:
        fn = _COMPILED[(dispatcher, sig)] = compiled_for(dispatcher, sig)
    return fn
