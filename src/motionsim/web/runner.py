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
from ..core.methods import get_method
from ..core.program import Program
from ..core.results import _clean
from ..core.simulate import Budget, StepCap, budget
from .limits import MAX_STEPS_ADAPTIVE, MAX_WORK
from .programs import MAX_CSV_ROWS, MAX_POINTS, MAX_STEPS, MAX_STUDY_RUNS

#: the steps an adaptive run takes first, to tell from how far they got how many its whole run needs
PROBE_STEPS = 2000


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


def work_per_step(prog: Program, params) -> int:
    """What one step of this run costs, in units of a plain model's step (the model's
    ``work_per_step``: the boat's wave components, say)."""
    f = getattr(prog.model, "work_per_step", None)
    return max(1, int(f(params))) if f is not None else 1


def check_size(prog: Program, params, dt, method=None):
    """Refuse runs beyond MAX_STEPS fixed steps or MAX_WORK (steps times each step's work), with the
    field to change (a program that picks its own step when given none is not checked then: its
    step suits its run; an adaptive run is measured as it starts: :func:`run`)."""
    try:
        pk = prog.model.pack(params)
    except InputError:
        raise
    except Exception:  # a model may pack lazily; the run itself will tell
        return
    span = float(pk.t1) - float(pk.t0)
    if not math.isfinite(span):
        raise InputError(_span_field(prog), span, "a finite run length")
    m = get_method(method or prog.default_method)
    step = dt if dt is not None else prog.default_dt
    if m.adaptive or not step:
        return
    if span / step > MAX_STEPS:
        raise InputError("dt", step, f"a step of at least {span / MAX_STEPS:.3g} s for this run of {span:g} s "
                                      f"(the web app runs at most {MAX_STEPS} steps; use the CLI for longer runs)")
    work = work_per_step(prog, params)
    if span / step * work > MAX_WORK:
        raise InputError("dt", step, f"a step of at least {span * work / MAX_WORK:.3g} s for this run of {span:g} s "
                                     f"with {work} wave components (the web app computes at most {MAX_WORK:,} "
                                     "component-steps a run; fewer components, a shorter run, or the CLI)")


def run(prog: Program, params, method=None, dt=None):
    """The program's own run (``Program.run``), after the size check.  An adaptive run first takes
    PROBE_STEPS steps: a run that would need more than MAX_STEPS_ADAPTIVE steps (or MAX_WORK) at
    the pace of its start is refused then.  Arithmetic that overflows on a parameter's extreme
    value is refused as that parameter's, and so is a run given such a value whose figures come out
    not finite."""
    check_size(prog, params, dt, method)
    try:
        if get_method(method or prog.default_method).adaptive:
            res = _run_adaptive(prog, params, method, dt)
        else:
            res = prog.run(params, method=method, dt=dt)
    except (ArithmeticError, np.linalg.LinAlgError) as exc:
        raise _overflow_error(prog, params, f"the model's arithmetic overflows ({type(exc).__name__}: {exc})") from None
    bad = [k for k, v in dict(res.summary).items() if isinstance(v, float) and not math.isfinite(v)]
    if bad and _extreme(prog, params)[0] > EXTREME:
        raise _overflow_error(prog, params, "its figures come out not finite (" + ", ".join(bad[:4]) + ")")
    return res


def _run_adaptive(prog: Program, params, method, dt):
    try:
        with budget(Budget(stop=_outer_stop(), max_steps=PROBE_STEPS)):
            return prog.run(params, method=method, dt=dt)   # (a short run: done within its probe)
    except StepCap as cap:
        pk = prog.model.pack(params)
        span, got = float(pk.t1) - float(pk.t0), max(cap.t_reached - cap.t0, 1e-300)
        need = span / got * cap.steps
        work = work_per_step(prog, params)
        if need > MAX_STEPS_ADAPTIVE or need * work > MAX_WORK:
            raise InputError(_span_field(prog), span, f"a run the web app can compute: its {cap.steps} first "
                                            f"{get_method(method or prog.default_method).name} steps reached "
                                            f"t = {cap.t_reached:.3g} s, so about {need:.3g} steps for "
                                            f"{span:g} s (at most {MAX_STEPS_ADAPTIVE:,} here): a shorter "
                                            "run, a looser tolerance, or the CLI") from None
    return prog.run(params, method=method, dt=dt)


def _span_field(prog: Program) -> str:
    """The field that sets a run's length (``t_end_s`` in most programs)."""
    names = [f.name for f in dataclasses.fields(prog.params) if f.name.startswith("t_end")]
    return names[0] if names else "t_end"


def _outer_stop():
    """The stop flag of the budget this thread runs under (the request's), else a new one."""
    from ..core.simulate import _BUDGET

    b = _BUDGET.get()
    return b.stop if b is not None else np.zeros(1, np.int64)


#: a parameter this many decades from 1 (1e30, 1e-30) is of no physical size in SI units
EXTREME = 30


def _extreme(prog: Program, params):
    """(decades from 1, name, value) of the parameter given furthest from 1 in magnitude."""
    worst, name, val = 0.0, "params", None
    for f in dataclasses.fields(prog.params):
        v = getattr(params, f.name, None)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or v == 0 or not math.isfinite(v):
            continue
        size = abs(math.log10(abs(v)))
        if size > worst:
            worst, name, val = size, f.name, v
    return worst, name, val


def _overflow_error(prog: Program, params, why: str) -> InputError:
    """The InputError of a run a parameter of extreme size broke: it names that parameter."""
    _, name, val = _extreme(prog, params)
    return InputError(name, val, f"a value of physical size: with it {why}")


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
