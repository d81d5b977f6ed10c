"""A sweep's points checked as single runs are, before the batch starts; its diverged rows marked after.

Before: every grid value against its field's range (vectorised over the grid's values), then each
point's Params (the checks that join fields, e.g. fuel below mass) and its step against the model's
time scales (:func:`motionsim.core.checks.check_step`): every point of a grid up to
:data:`EVERY_POINT`, the grid's corners beyond (time scales grow and shrink with the parameters, so the
extremes are at the corners).  An offending point refuses the whole sweep (InputError, exit 2) naming
its row and values.  Drawn samples are checked row by row in the batch instead: a draw out of range is
marked ``invalid`` (a normal distribution has tails), not fatal.

After: a finished row whose figures are non-finite, absurd or outside the model's documented range
(``Model.figure_ranges``) is marked ``diverged`` (:func:`motionsim.core.checks.bad_rows`).
"""

from __future__ import annotations

import itertools
from dataclasses import fields

import numpy as np

from ..core.checks import bad_rows, check_step
from ..core.errors import InputError
from ..core.methods import get_method
from ..core.params import accepted_text

#: grids of at most this many points have each point's Params and step checked (beyond: the corners)
EVERY_POINT = 200


def out_of_range(values: np.ndarray, meta) -> np.ndarray:
    """True where a value is non-finite or outside the field's [lo, hi] (open ends as the field says)."""
    a = np.asarray(values, float)
    bad = ~np.isfinite(a)
    lo, hi = meta.get("lo"), meta.get("hi")
    with np.errstate(invalid="ignore"):
        if lo is not None:
            bad |= (a <= lo) if meta.get("lo_open") else (a < lo)
        if hi is not None:
            bad |= (a >= hi) if meta.get("hi_open") else (a > hi)
    return bad


def _strides(grids: dict, n_samples: int) -> dict[str, int]:
    """Rows between two values of each grid (the first grid slowest; samples fastest)."""
    out, stride = {}, max(int(n_samples), 1)
    for name in reversed(list(grids)):
        out[name] = stride
        stride *= len(grids[name])
    return out


def _rows_of(k: int, stride: int, size: int, n_total: int, n_bad: int, most: int = 5) -> str:
    """The first rows of a sweep holding value k of a grid (its stride and size): "rows 1, 3, 5"."""
    rows = []
    for block in range(0, n_total, stride * size):
        rows += range(block + k * stride, block + (k + 1) * stride)
        if len(rows) > most:
            break
    more = len(rows) > most or n_bad > 1
    return ("row " if len(rows) == 1 and not more else "rows ") + ", ".join(map(str, rows[:most])) + (", ..." if more else "")


def check_ranges(program, grids: dict, n_samples: int = 0):
    """Refuse a grid value its field's range refuses, naming the rows of the sweep that hold it."""
    flag_of = program.flag_of
    metas = {f.name: f.metadata for f in fields(program.params) if f.metadata}
    strides = _strides(grids, n_samples)
    n_total = max(int(n_samples), 1) * int(np.prod([len(v) for v in grids.values()]))
    for name, vals in grids.items():
        meta = metas.get(name) or {}
        if meta.get("choices") or not vals or not isinstance(vals[0], (int, float)):
            continue
        bad = np.nonzero(out_of_range(np.asarray(vals, float), meta))[0]
        if bad.size:
            k = int(bad[0])
            rows = _rows_of(k, strides[name], len(vals), n_total, bad.size)
            raise InputError(f"--param {flag_of(name).lstrip('-')}", vals[k],
                             f"{accepted_text(meta)} (as the single run; refused at {rows} of the sweep)")


def check_grid(program, base, spec, coerce):
    """Refuse a sweep whose grid holds a point its single run would refuse (see the module docstring).

    coerce(params_cls, name, value): a grid value as the field's type (the sweep engine's)."""
    check_ranges(program, spec.grids, spec.n_samples if spec.samples else 1)
    strides = _strides(spec.grids, spec.n_samples if spec.samples else 1)
    _check_points(program, base, spec, strides, program.flag_of, coerce)


def _check_points(program, base, spec, strides, flag_of, coerce):
    names = list(spec.grids)
    if not names:
        return
    if spec.n_grid <= EVERY_POINT:
        combos = itertools.product(*(range(len(spec.grids[n])) for n in names))
    else:
        combos = itertools.product(*((0, len(spec.grids[n]) - 1) for n in names))
    method = get_method(spec.method)
    model = program.model
    for ks in combos:
        vals = {n: coerce(program.params, n, spec.grids[n][k]) for n, k in zip(names, ks)}
        row = sum(k * strides[n] for n, k in zip(names, ks))
        where = ", ".join(f"{flag_of(n).lstrip('-')}={v!r}" for n, v in vals.items())
        try:
            prm = base.replace(**vals)
            check_step(model, prm, method, spec.dt, field="--dt")
        except InputError as exc:
            raise InputError(exc.field, exc.value, f"{exc.accepted} (as the single run; refused at row {row} of "
                             f"the sweep: {where})") from None


def mark_diverged(model, cols: dict, figure_names) -> int:
    """Mark finished rows whose figures or final state are non-finite, absurd or out of range
    ``diverged`` in ``cols["status"]``; the number marked."""
    status = cols["status"]
    finished = np.isin(status, ("done", "event"))
    if not finished.any():
        return 0
    state_end = [f"{v.name}_end" for v in model.state_vars]
    checked = {k: cols[k] for k in list(figure_names) + state_end if k in cols}
    bad = bad_rows(checked, getattr(model, "figure_ranges", None), names=state_end) & finished
    status[bad] = "diverged"
    return int(bad.sum())
