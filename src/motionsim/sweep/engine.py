"""One chunk of a sweep: build the runs' parameters, pack them, run the compiled batch.

Nothing here is special to a model: a program is what :func:`motionsim.programs.get` returns,
its ``model`` (``Params``, ``pack``, ``state_vars``, ``events``, ``outputs``) and its numerics.  For
each run the Params are ``base.replace(**values)``, packed, and the ``p`` and ``y0`` rows are
stacked; runs whose table shape, start or end time differ are run as separate groups (one
``run_batch`` each; the group's distinct tables are stacked and each run reads its own).

The batch output becomes columns, in this order: the varied parameters,
``status``, ``t_end``, ``steps``, the final state (``<var>_end``), the first time
of each event (``<event>_t_s``) and the state at it for non-terminal events
(``<event>_<var>``; for a terminal event the final state is that state), then
``max_``/``min_``/``rms_<output>``.  A program's ``batch_figures(out, params_rows) -> dict[str, array]``
adds columns named as its single run's summary (they come right after ``status``; a value of None
drops a column of that name).

:func:`compute_chunk` is a plain top-level function of plain data, so Dask can
ship it to workers.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
import os

import numpy as np

from ..core.errors import InputError, MotionsimError

STATUS = {0: "done", 1: "event", 2: "nonfinite", 3: "full", 4: "underflow", -1: "invalid"}


def load_program(program: str):
    """The program called ``program`` (an unknown name is an InputError listing the known ones)."""
    from .. import programs

    return programs.get(program)


def base_params(program, fixed: dict):
    """The program's Params defaults with the sweep's fixed values."""
    return program.params().replace(**fixed) if fixed else program.params()


def coercer(params_cls, name: str):
    """A converter to the type of field ``name``'s default: numpy scalars become Python's, and
    whole floats become ints for int fields (a grid of counts ``1:3:1`` is parsed as floats)."""
    d = {f.name: f for f in dataclasses.fields(params_cls)}[name].default
    whole = isinstance(d, int) and not isinstance(d, bool)

    def conv(v):
        if isinstance(v, np.generic):
            v = v.item()
        if whole and isinstance(v, float) and v.is_integer():
            return int(v)
        return v
    return conv


def coerce(params_cls, name: str, value):
    """``value`` converted for field ``name`` (see :func:`coercer`)."""
    return coercer(params_cls, name)(value)


def _tab_key(tab, known: list) -> str:
    """A key equal for equal tables (most runs share one table: checked first, no hashing)."""
    for other, key in known:
        if tab is other or (tab.shape == other.shape and np.array_equal(tab, other)):
            return key
    a = np.ascontiguousarray(tab, float)
    key = hashlib.sha1(repr(a.shape).encode() + a.tobytes()).hexdigest()
    known.insert(0, (tab, key))
    del known[8:]
    return key


def set_threads_for_worker():
    """Inside a Dask worker, numba uses as many threads as the worker has (default 1).

    Several worker processes on one machine each running numba on all cores would
    oversubscribe it; ``MOTIONSIM_THREADS`` overrides.
    """
    import numba

    want = os.environ.get("MOTIONSIM_THREADS")
    n = None
    if want:
        n = int(want)
    else:
        try:
            from distributed import get_worker

            n = get_worker().state.nthreads
        except Exception:
            n = None
    if n:
        numba.set_num_threads(max(1, min(int(n), numba.config.NUMBA_NUM_THREADS)))


def compute_chunk(task: dict) -> dict:
    """Run one chunk.  ``task``: program, fixed, rows (name -> list), method, dt, rtol, atol, index.

    Returns ``{"index": i, "columns": {name: array}, "invalid": first error text or ""}``.
    """
    from ..core.batch import run_batch

    if task.get("in_worker"):
        set_threads_for_worker()
    program = load_program(task["program"])
    model = program.model
    base = base_params(program, task.get("fixed") or {})
    rows = {k: np.asarray(v) for k, v in task["rows"].items()}
    names = list(rows)
    n = len(next(iter(rows.values()))) if rows else int(task.get("n", 1))
    nstate = model.n_pos + model.n_vel
    params_rows = [None] * n
    packs = [None] * n
    first_error = ""
    groups: dict[tuple, list[int]] = {}  # runs with tables of one shape, one start and end: one batch
    tab_keys = [None] * n
    conv = [coercer(program.params, k) for k in names]
    cols_py = [rows[k].tolist() for k in names]
    known_tabs: list[tuple[np.ndarray, str]] = []
    for i in range(n):
        vals = {k: c(col[i]) for k, c, col in zip(names, conv, cols_py)}
        try:
            # names were resolved by the plan: dataclasses.replace (validation runs in __post_init__)
            prm = dataclasses.replace(base, **vals) if vals else base
            pk = model.pack(prm)
        except MotionsimError as exc:
            first_error = first_error or str(exc)
            continue
        params_rows[i] = prm
        packs[i] = pk
        tab_keys[i] = _tab_key(pk.tab, known_tabs)
        key = (np.shape(pk.tab), float(pk.t0), float(pk.t1), np.asarray(pk.p).size)
        groups.setdefault(key, []).append(i)

    ev_names = [e.name for e in model.events]
    out_names = [o.name for o in model.outputs]
    state = [v.name for v in model.state_vars]
    cols: dict[str, np.ndarray] = {}
    for k in names:
        cols[k] = rows[k]
    status = np.full(n, -1, np.int64)
    t_end = np.full(n, np.nan)
    steps = np.zeros(n, np.int64)
    y_end = np.full((n, nstate), np.nan)
    ev_t = np.full((n, max(len(ev_names), 1)), np.nan)
    ev_y = np.full((n, max(len(ev_names), 1), nstate), np.nan)
    omax = np.full((n, max(len(out_names), 1)), np.nan)
    omin = np.full_like(omax, np.nan)
    orms = np.full_like(omax, np.nan)
    extra: dict[str, np.ndarray] = {}
    extra_order: list[str] = []
    hook = program.batch_figures
    method = task["method"]
    dt = float(task["dt"])
    for key, idx in groups.items():
        idx_a = np.asarray(idx, np.int64)
        pk0 = packs[idx[0]]
        P = np.stack([np.asarray(packs[i].p, float) for i in idx])
        Y0 = np.stack([np.asarray(packs[i].y0, float) for i in idx])
        # the group's distinct tables, stacked (a parameter such as a rocket's dry mass gives every
        # run its own; most sweeps share one), and each run's index into them
        which: dict[str, int] = {}
        tables = []
        tab_idx = np.empty(len(idx), np.int64)
        for j, i in enumerate(idx):
            k = which.get(tab_keys[i])
            if k is None:
                k = which[tab_keys[i]] = len(tables)
                tables.append(np.asarray(packs[i].tab, float))
            tab_idx[j] = k
        out = run_batch(model, P, Y0, np.stack(tables), pk0.t1, method=method, dt=dt, t0=pk0.t0,
                        rtol=float(task.get("rtol", 1e-9)), atol=float(task.get("atol", 1e-12)), tab_idx=tab_idx)
        status[idx_a] = out["status"]
        t_end[idx_a] = out["t_end"]
        steps[idx_a] = out["steps"]
        y_end[idx_a] = out["y_end"]
        ev_t[idx_a] = out["ev_t"]
        ev_y[idx_a] = out["ev_y"]
        omax[idx_a] = out["out_max"]
        omin[idx_a] = out["out_min"]
        orms[idx_a] = out["out_rms"]
        if hook is not None:
            more = hook(out, [params_rows[i] for i in idx]) or {}
            for name, arr in more.items():
                if name not in extra:
                    extra_order.append(name)
                    extra[name] = None if arr is None else _blank_like(arr, n)
                if arr is None or extra[name] is None:
                    extra[name] = None
                    continue
                extra[name][idx_a] = np.asarray(arr)
    cols["status"] = np.array([STATUS.get(int(s), str(s)) for s in status], object)
    cols["t_end"] = t_end
    cols["steps"] = steps
    for j, v in enumerate(state):
        cols[f"{v}_end"] = y_end[:, j]
    for k, (e, spec) in enumerate(zip(ev_names, model.events)):
        cols[f"{e}_t_s"] = ev_t[:, k]
        if not spec.terminal:
            for j, v in enumerate(state):
                cols[f"{e}_{v}"] = ev_y[:, k, j]
    for j, o in enumerate(out_names):
        cols[f"max_{o}"] = omax[:, j]
        cols[f"min_{o}"] = omin[:, j]
        cols[f"rms_{o}"] = orms[:, j]
    named = {name: extra[name] for name in extra_order if extra[name] is not None}
    dropped = {name for name in extra_order if extra[name] is None}
    ordered = {}
    for k, v in cols.items():
        if k in dropped or k in named:
            continue
        ordered[k] = v
        if k == "status":
            ordered.update(named)  # the --json figures first, the raw batch columns after
    cols = ordered
    return {"index": task.get("index", 0), "columns": cols, "invalid": first_error,
            "n_invalid": int((status == -1).sum())}


def _blank_like(arr, n):
    arr = np.asarray(arr)
    if arr.dtype.kind in "fc":
        return np.full(n, np.nan, arr.dtype)
    if arr.dtype.kind in "iub":
        return np.full(n, np.nan)  # invalid rows become NaN
    return np.full(n, None, object)


def default_numerics(program) -> dict:
    """The program's own kind of run: its default method and step."""
    return {"method": program.default_method, "dt": float(program.default_dt)}


def model_digest(program) -> str:
    """Source of the program's model modules and of the driver: a resumed sweep must use the same physics."""
    import inspect
    import sys

    from ..core import kernels

    names = sorted({type(program.model).__module__, program.model.module, program.params.__module__,
                    program.run.__module__})
    text = "".join(inspect.getsource(sys.modules[n]) for n in names) + kernels.TEMPLATE.read_text()
    return hashlib.sha1(text.encode()).hexdigest()[:12]


def check_finite_step(dt):
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
        raise InputError("--dt", dt, "a step > 0 s")
