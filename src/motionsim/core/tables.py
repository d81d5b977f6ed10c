"""Tables with the seed's 2-point linear interpolation.

A :class:`Table` holds an increasing ``x`` column and one or more value
columns; it is validated when built (errors name the row), knows its policy
past either end, and packs into a plain 2-D float array whose column 0 is x,
which is what compiled physics reads with :func:`lookup`.

The seed's rule (part 2): a table's interval must be longer than the distance
moved in one step; :meth:`Table.spacing_warning` checks it and names the step
that would satisfy it.
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .errors import InputError
from .jit import njit

#: policies past the ends of a table
POLICIES = ("error", "hold", "extrapolate")

#: a row index as an unsigned integer, for the compiled lookups below: numba gives every signed
#: index it cannot prove non-negative Python's wraparound (i < 0: i += rows), a test and a select
#: at each use, and an unsigned index none (faster in the step loop).  The rows indexed below are
#: never negative.
_row = np.uint64


@njit(cache=True)
def segment(tab, x):
    """Index of the last row whose x is <= x (np.searchsorted(tab[:, 0], x, "right") - 1), by bisection."""
    lo = 0
    hi = tab.shape[0]
    while lo < hi:
        mid = (lo + hi) >> 1
        if tab[_row(mid), 0] <= x:
            lo = mid + 1
        else:
            hi = mid
    return lo - 1


@njit(cache=True)
def lookup(tab, col, x, extrapolate):
    """Linear interpolation of column ``col`` of ``tab`` at ``x`` (column 0 is x).

    Past either end the value is held (``extrapolate`` false) or the end
    segment is extended.  The "error" policy is enforced by the model's end
    condition (an event at the table's end), not here.
    """
    last = _row(tab.shape[0] - 1)
    if x <= tab[0, 0]:
        if not extrapolate:
            return tab[0, col]
        i = 0
    elif x >= tab[last, 0]:
        if not extrapolate:
            return tab[last, col]
        i = tab.shape[0] - 2
    else:
        i = max(segment(tab, x), 0)  # (-1 only for x NaN, whose value is NaN all the same)
    i0 = _row(i)
    i1 = _row(i + 1)
    x0 = tab[i0, 0]
    x1 = tab[i1, 0]
    return tab[i0, col] + (tab[i1, col] - tab[i0, col]) * (x - x0) / (x1 - x0)


@njit(cache=True)
def slope(tab, col, x):
    """d(column)/dx of the piecewise-linear table at x (0 past the ends)."""
    if x < tab[0, 0] or x >= tab[_row(tab.shape[0] - 1), 0]:
        return 0.0
    i = max(segment(tab, x), 0)  # (-1 only for x NaN, which fails both tests above)
    i0 = _row(i)
    i1 = _row(i + 1)
    return (tab[i1, col] - tab[i0, col]) / (tab[i1, 0] - tab[i0, 0])


@njit(cache=True)
def integral(tab, col, cum_col, x):
    """The integral of the piecewise-linear column ``col`` from the first row to x, exact, given
    column ``cum_col`` holding it at each row (0 before the first row, the total past the last)."""
    if x <= tab[0, 0]:
        return 0.0
    last = _row(tab.shape[0] - 1)
    if x >= tab[last, 0]:
        return tab[last, cum_col]
    i = max(segment(tab, x), 0)  # (-1 only for x NaN, whose value is NaN all the same)
    i0 = _row(i)
    i1 = _row(i + 1)
    tau = x - tab[i0, 0]
    f0 = tab[i0, col]
    s = (tab[i1, col] - f0) / (tab[i1, 0] - tab[i0, 0])
    return tab[i0, cum_col] + f0 * tau + 0.5 * s * tau * tau


@njit(cache=True)
def segment_upto(tab, x, last):
    """:func:`segment` over the first ``last + 1`` rows of ``tab``, for x inside them (at least 0)."""
    lo = 0
    hi = last + 1
    while lo < hi:
        mid = (lo + hi) >> 1
        if tab[_row(mid), 0] <= x:
            lo = mid + 1
        else:
            hi = mid
    return max(lo - 1, 0)


@njit(cache=True)
def lookup_upto(tab, col, x, last):
    """:func:`lookup` (values held past the ends) of a table in the first ``last + 1`` rows of ``tab``
    (the rows below may hold another table of the same array)."""
    lr = _row(last)
    if x <= tab[0, 0]:
        return tab[0, col]
    if x >= tab[lr, 0]:
        return tab[lr, col]
    i = segment_upto(tab, x, last)
    i0 = _row(i)
    i1 = _row(i + 1)
    x0 = tab[i0, 0]
    return tab[i0, col] + (tab[i1, col] - tab[i0, col]) * (x - x0) / (tab[i1, 0] - x0)


@njit(cache=True)
def integral_upto(tab, col, cum_col, x, last):
    """:func:`integral` of a table in the first ``last + 1`` rows of ``tab``."""
    lr = _row(last)
    if x <= tab[0, 0]:
        return 0.0
    if x >= tab[lr, 0]:
        return tab[lr, cum_col]
    i = segment_upto(tab, x, last)
    i0 = _row(i)
    i1 = _row(i + 1)
    tau = x - tab[i0, 0]
    f0 = tab[i0, col]
    s = (tab[i1, col] - f0) / (tab[i1, 0] - tab[i0, 0])
    return tab[i0, cum_col] + f0 * tau + 0.5 * s * tau * tau


@dataclass(frozen=True)
class Table:
    """An interpolation table: ``x`` strictly increasing, named value columns."""

    x_name: str
    columns: tuple[str, ...]
    data: np.ndarray  # shape (rows, 1 + len(columns)), column 0 = x
    policy: str = "error"
    source: str = "table"

    def __post_init__(self):
        data = np.asarray(self.data, dtype=float)
        object.__setattr__(self, "data", data)
        if self.policy not in POLICIES:
            raise InputError("policy", self.policy, "one of " + ", ".join(POLICIES), self.source)
        if data.ndim != 2 or data.shape[1] != 1 + len(self.columns):
            raise InputError("columns", data.shape, f"{1 + len(self.columns)} columns: "
                             + ", ".join((self.x_name, *self.columns)), self.source)
        if data.shape[0] < 2:
            raise InputError("rows", data.shape[0], "at least 2 rows", self.source)
        for r in range(data.shape[0]):
            for cidx in range(data.shape[1]):
                if not math.isfinite(data[r, cidx]):
                    name = (self.x_name, *self.columns)[cidx]
                    raise InputError(name, data[r, cidx], "a finite number", f"{self.source} row {r + 1}")
            if r and not data[r, 0] > data[r - 1, 0]:
                raise InputError(
                    self.x_name, data[r, 0],
                    f"a value greater than the previous row's {data[r - 1, 0]!r} ({self.x_name} must be strictly increasing)",
                    f"{self.source} row {r + 1}",
                )

    @classmethod
    def from_pairs(cls, x_name, columns, flat, **kw):
        """From the seed's DATA layout: x1, y1, x2, y2, ... (or more columns per row)."""
        width = 1 + len(columns)
        flat = list(flat)
        if len(flat) % width:
            raise InputError("values", len(flat), f"a multiple of {width}", kw.get("source", "table"))
        return cls(x_name, tuple(columns), np.array(flat, float).reshape(-1, width), **kw)

    @classmethod
    def from_csv(cls, path, x_name, columns, policy="error"):
        """Read a CSV with a header row naming x and the value columns (extra columns refused)."""
        path = Path(path)
        src = str(path)
        from ..io import input_text

        text = input_text(path, "file", "CSV file")
        try:
            rows = [r for r in csv.reader(text.splitlines()) if r and not r[0].lstrip().startswith("#")]
        except csv.Error as exc:  # a field over the csv module's limit, a NUL byte
            raise InputError("file", src, f"a CSV file ({exc})") from None
        if not rows:
            raise InputError("file", src, f"a CSV with a header {','.join((x_name, *columns))} and rows")
        header = [h.strip() for h in rows[0]]
        want = [x_name, *columns]
        try:
            float(header[0])
            has_header = False
        except ValueError:
            has_header = True
        if has_header:
            if header != want:
                raise InputError("header", ",".join(header), ",".join(want), f"{src} line 1")
            rows = rows[1:]
        data = []
        for i, row in enumerate(rows, start=2 if has_header else 1):
            if len(row) != len(want):
                raise InputError("row", ",".join(row), f"{len(want)} values ({','.join(want)})", f"{src} line {i}")
            vals = []
            for name, cell in zip(want, row):
                try:
                    vals.append(float(cell))
                except ValueError:
                    raise InputError(name, cell.strip(), "a number", f"{src} line {i}") from None
            data.append(vals)
        if len(data) < 2:
            raise InputError("rows", len(data), "at least 2 rows", src)
        return cls(x_name, tuple(columns), np.array(data), policy=policy, source=src)

    @property
    def x(self):
        return self.data[:, 0]

    def column(self, name):
        return self.data[:, 1 + self.columns.index(name)]

    def __call__(self, x, column=None):
        """Interpolate (numpy, vectorised) honouring the policy past the ends."""
        col = 1 if column is None else 1 + self.columns.index(column)
        x = np.asarray(x, float)
        if self.policy == "error" and (np.any(x < self.x[0]) or np.any(x > self.x[-1])):
            bad = x[(x < self.x[0]) | (x > self.x[-1])].flat[0]
            raise InputError(self.x_name, float(bad), f"within the table [{self.x[0]}, {self.x[-1]}]", self.source)
        return np.array([lookup(self.data, col, float(v), self.policy == "extrapolate") for v in x.ravel()]).reshape(x.shape) \
            if x.ndim else lookup(self.data, col, float(x), self.policy == "extrapolate")

    @property
    def min_interval(self) -> float:
        return float(np.min(np.diff(self.x)))

    def spacing_warning(self, rate: float, dt: float, what: str = "distance") -> str | None:
        """The seed's rule: interval > distance moved per step (``rate * dt``)."""
        moved = abs(rate) * dt
        if rate == 0 or moved < self.min_interval:
            return None
        need = self.min_interval / abs(rate)
        return (
            f"step {dt:g} s moves {moved:g} ({what} per step) but the table's shortest interval "
            f"is {self.min_interval:g}: use a step below {need:.4g} s (the seed's rule: interval > distance per step)"
        )
