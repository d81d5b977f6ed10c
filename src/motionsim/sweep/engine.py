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
from ..core.status import Status
from .checks import mark_diverged

#: a row's status column: the driver's status (core.status.Status) by its short name; -1 a row refused before running
STATUS = {int(st): st.name.lower() for st in Status} | {-1: "invalid"}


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
    n = len(next(iter(rows.values()))) if rows else int(task.get("n", 1))
    params_rows, packs, tab_keys, groups, first_error = _pack_runs(program, base, rows, n)
    acc = _blank_batch(model, n)
    figures = _Figures(n)
    for idx in groups.values():
        idx_a = np.asarray(idx, np.int64)
        pk0 = packs[idx[0]]
        P = np.stack([np.asarray(packs[i].p, float) for i in idx])
        Y0 = np.stack([np.asarray(packs[i].y0, float) for i in idx])
        tables, tab_idx = _group_tables(idx, packs, tab_keys)
        out = run_batch(model, P, Y0, tables, pk0.t1, method=task["method"], dt=float(task["dt"]), t0=pk0.t0,
                        rtol=float(task.get("rtol", 1e-9)), atol=float(task.get("atol", 1e-12)), tab_idx=tab_idx)
        for k, arr in acc.items():
            arr[idx_a] = out[k]
        if program.batch_figures is not None:
            figures.add(idx_a, program.batch_figures(out, [params_rows[i] for i in idx]) or {})
    cols = figures.placed(_columns(model, rows, acc))
    n_diverged = mark_diverged(model, cols, figures.cols)
    return {"index": task.get("index", 0), "columns": cols, "invalid": first_error,
            "n_invalid": int((acc["status"] == -1).sum()), "n_diverged": n_diverged}


def _pack_runs(program, base, rows: dict, n: int):
    """Each run's Params and Packed (None where its values are refused), the key of its table, the
    groups of runs with tables of one shape, one start and end (one batch each), the first error."""
    model = program.model
    names = list(rows)
    params_rows = [None] * n
    packs = [None] * n
    tab_keys = [None] * n
    first_error = ""
    groups: dict[tuple, list[int]] = {}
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
    return params_rows, packs, tab_keys, groups, first_error


def _group_tables(idx, packs, tab_keys):
    """A group's distinct tables, stacked (a parameter such as a rocket's dry mass gives every run
    its own; most sweeps share one), and each run's index into them."""
    which: dict[str, int] = {}
    tables = []
    tab_idx = np.empty(len(idx), np.int64)
    for j, i in enumerate(idx):
        k = which.get(tab_keys[i])
        if k is None:
            k = which[tab_keys[i]] = len(tables)
            tables.append(np.asarray(packs[i].tab, float))
        tab_idx[j] = k
    return np.stack(tables), tab_idx


def _blank_batch(model, n: int) -> dict[str, np.ndarray]:
    """The batch outputs of n runs, as ``run_batch`` names them, before any run (status -1: invalid)."""
    nstate = model.n_pos + model.n_vel
    n_ev = max(len(model.events), 1)
    n_out = max(len(model.outputs), 1)
    return {"status": np.full(n, -1, np.int64), "t_end": np.full(n, np.nan), "steps": np.zeros(n, np.int64),
            "y_end": np.full((n, nstate), np.nan), "ev_t": np.full((n, n_ev), np.nan),
            "ev_y": np.full((n, n_ev, nstate), np.nan), "out_max": np.full((n, n_out), np.nan),
            "out_min": np.full((n, n_out), np.nan), "out_rms": np.full((n, n_out), np.nan)}


def _columns(model, rows: dict, acc: dict) -> dict[str, np.ndarray]:
    """The raw columns: the varied parameters, status, t_end, steps, final state, events, output statistics."""
    state = [v.name for v in model.state_vars]
    cols: dict[str, np.ndarray] = dict(rows)
    cols["status"] = np.array([STATUS.get(int(s), str(s)) for s in acc["status"]], object)
    cols["t_end"] = acc["t_end"]
    cols["steps"] = acc["steps"]
    for j, v in enumerate(state):
        cols[f"{v}_end"] = acc["y_end"][:, j]
    for k, spec in enumerate(model.events):
        cols[f"{spec.name}_t_s"] = acc["ev_t"][:, k]
        if not spec.terminal:
            for j, v in enumerate(state):
                cols[f"{spec.name}_{v}"] = acc["ev_y"][:, k, j]
    for j, o in enumerate(model.outputs):
        cols[f"max_{o.name}"] = acc["out_max"][:, j]
        cols[f"min_{o.name}"] = acc["out_min"][:, j]
        cols[f"rms_{o.name}"] = acc["out_rms"][:, j]
    return cols


class _Figures:
    """The program's batch figures of a chunk, group by group; a name given None drops that column."""

    def __init__(self, n: int):
        self.n = n
        self.cols: dict[str, np.ndarray | None] = {}  # in the order first given

    def add(self, idx_a, more: dict):
        for name, arr in more.items():
            if name not in self.cols:
                self.cols[name] = None if arr is None else _blank_like(arr, self.n)
            if arr is None or self.cols[name] is None:
                self.cols[name] = None
                continue
            self.cols[name][idx_a] = np.asarray(arr)

    def placed(self, cols: dict) -> dict:
        """``cols`` with the figures right after status (the single run's summary first, the raw batch
        columns after) and the dropped names left out."""
        named = {k: v for k, v in self.cols.items() if v is not None}
        ordered = {}
        for k, v in cols.items():
            if k in self.cols:
                continue
            ordered[k] = v
            if k == "status":
                ordered.update(named)
        return ordered


def _blank_like(arr, n):
    arr = np.asarray(arr)
    if arr.dtype.kind in "fc":
        return np.full(n, np.nan, arr.dtype)
    if arr.dtype.kind in "iub":
        return np.full(n, np.nan)  # invalid rows become NaN
    return np.full(n, None, object)


def default_numerics(program, base=None) -> dict:
    """The program's own kind of run: its default method and step; for a program that picks its step
    from the parameters (``default_dt`` None: the suspension's), the step its run of ``base`` takes."""
    if program.default_dt is not None:
        return {"method": program.default_method, "dt": float(program.default_dt)}
    res = program.run(base if base is not None else program.params())
    return {"method": res.meta.get("method", program.default_method), "dt": float(res.meta["dt"])}


def model_digest(program) -> str:
    """Source of the program's model modules and of the driver: a resumed sweep must use the same physics."""
    import inspect
    import sys

    from ..core import kernels

    names = sorted({type(program.model).__module__, program.model.module, program.params.__module__,
                    program.run.__module__})
    text = "".join(inspect.getsource(sys.modules[n]) for n in names) + kernels.template_source()
    return hashlib.sha1(text.encode()).hexdigest()[:12]


def check_finite_step(dt):
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
        raise InputError("--dt", dt, "a step > 0 s")
