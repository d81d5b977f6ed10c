"""Run a program for the web: the same ``run()`` the CLI calls, bounded in size."""

from __future__ import annotations

import csv
import dataclasses
import io
import itertools
import math

import numpy as np

from ..core import labels
from ..core.errors import InputError
from ..core.program import Program
from ..core.results import _clean
from .programs import MAX_CSV_ROWS, MAX_POINTS, MAX_STEPS, MAX_STUDY_RUNS


def make_params(prog: Program, values: dict):
    """Params from a validated request dict (unset optional fields keep their defaults)."""
    kw = {}
    for f in dataclasses.fields(prog.params):
        if f.name in values:
            v = values[f.name]
            if isinstance(f.default, tuple) and isinstance(v, list):
                v = tuple(v)
            kw[f.name] = v
    params = prog.params(**kw)
    _check_derived(prog, params, kw)
    return params


def _check_derived(prog: Program, params, given: dict):
    """A text value the Params set themselves (a design's stored simulation names its motor) is held
    to what a request may name: no name from an uploaded file reaches the filesystem either."""
    import re

    from .programs import NAME_PATTERN, _safe_name

    for name, offered in prog.choices.items():
        v = getattr(params, name, None)
        if not isinstance(v, str) or v == given.get(name):
            continue
        names = offered()
        try:
            ok = re.match(NAME_PATTERN, v) is not None and _safe_name(v) == v and (
                v in names or (hasattr(names, "accepts") and names.accepts(v)))
        except ValueError:
            ok = False
        if not ok:
            raise InputError(name, v, "one of the names the web app offers (" + ", ".join(map(str, offered()))
                             + "): the design's stored simulation names one it does not; give the field")


def check_size(prog: Program, params, dt):
    """Refuse runs beyond MAX_STEPS fixed steps, with the field to change (a program that picks its
    own step when given none is not checked then: its step suits its run)."""
    try:
        pk = prog.model.pack(params)
    except InputError:
        raise
    except Exception:  # a model may pack lazily; the run itself will tell
        return
    span = float(pk.t1) - float(pk.t0)
    if not math.isfinite(span):
        raise InputError("t_end", span, "a finite run length")
    step = dt if dt is not None else prog.default_dt
    if step and span / step > MAX_STEPS:
        raise InputError("dt", step, f"a step of at least {span / MAX_STEPS:.3g} s for this run of {span:g} s "
                                      f"(the web app runs at most {MAX_STEPS} steps; use the CLI for longer runs)")


def run(prog: Program, params, method=None, dt=None):
    """The program's own run (``Program.run``), after the size check."""
    check_size(prog, params, dt)
    return prog.run(params, method=method, dt=dt)


def summary_of(res) -> dict:
    return jsonable(dict(res.summary))


def downsample_index(n: int, limit: int = MAX_POINTS) -> np.ndarray:
    if n <= limit:
        return np.arange(n)
    return np.unique(np.linspace(0, n - 1, limit).round().astype(int))


def trajectory(res, limit: int = MAX_POINTS) -> dict:
    idx = downsample_index(len(res.t), limit)
    cols = {k: np.asarray(v)[idx] for k, v in res.columns.items()}
    return _clean({"t": np.asarray(res.t)[idx], "columns": cols, "units": dict(res.units),
                   "n_points": int(len(res.t))})


def events_of(res) -> list:
    return _clean([e.as_dict() for e in res.events])


def jsonable(obj):
    """JSON-safe: numbers cleaned, containers walked, anything else as its text."""
    obj = _clean(obj)
    if isinstance(obj, dict):
        return {str(k): jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [jsonable(v) for v in obj]
    if isinstance(obj, (int, float, str, bool)) or obj is None:
        return obj
    if hasattr(obj, "tolist"):
        return jsonable(obj.tolist())
    return str(obj)


def _small_dataclass(v, limit=20_000):
    if not dataclasses.is_dataclass(v) or isinstance(v, type):
        return None
    d = {f.name: getattr(v, f.name) for f in dataclasses.fields(v)}
    if sum(np.size(x) for x in d.values() if isinstance(x, np.ndarray)) > limit:
        return None
    return jsonable(d)


def run_payload(prog: Program, res, limit: int = MAX_POINTS) -> dict:
    meta = {}
    for k, v in dict(res.meta).items():
        if isinstance(v, (int, float, str, bool, list, tuple, dict)) or v is None:
            meta[k] = v
        else:
            dc = _small_dataclass(v)   # e.g. the EVEL course: the ground profile the model flew over
            if dc is not None:
                meta[k] = dc
    events = events_of(res)
    return {"program": prog.name, "summary": summary_of(res), "events": events,
            "trajectory": trajectory(res, limit), "meta": jsonable(meta), "labels": labels_of(res, events)}


def labels_of(res, events=()) -> dict:
    """The words the page shows for each key figure, trajectory column and event-table column
    (:mod:`motionsim.core.labels`), so that the browser never makes a label from a name."""
    units = {"t": "s", **dict(res.units)}
    event_cols = {k for e in events for k in e if k != "name"}
    return {"summary": {k: labels.figure_label(k) for k in res.summary},
            "columns": {k: labels.column_label(k, units.get(k, "")) for k in ["t", *res.columns]},
            "events": {"name": "Event", **{k: labels.column_label(k, units.get(k, "")) for k in sorted(event_cols)}}}


def to_csv(res) -> str:
    if len(res.t) > MAX_CSV_ROWS:
        raise InputError("dt", res.meta.get("dt"), f"a run of at most {MAX_CSV_ROWS} rows for CSV download")
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(res.header())
    cols = [np.asarray(res.t), *[np.asarray(c) for c in res.columns.values()]]
    for row in zip(*cols):
        w.writerow([repr(float(x)) for x in row])
    return buf.getvalue()


def study_points(grid: dict, names: set) -> list[dict]:
    for k, vals in grid.items():
        if k not in names:
            raise InputError(f"grid.{k}", k, "a parameter of the model: " + ", ".join(sorted(names)))
        if not vals:
            raise InputError(f"grid.{k}", vals, "a non-empty list of values")
    n = 1
    for vals in grid.values():
        n *= len(vals)
    if n > MAX_STUDY_RUNS:
        raise InputError("grid", n, f"at most {MAX_STUDY_RUNS} runs in one study")
    if n == 0 or not grid:
        raise InputError("grid", grid, "at least one parameter with values")
    keys = list(grid)
    return [dict(zip(keys, combo)) for combo in itertools.product(*(grid[k] for k in keys))]
