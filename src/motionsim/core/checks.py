"""Checks every model shares: the step against the model's own time scales, and a run's figures.

A model that knows its time scales (``Model.time_scales(params)``: its natural periods, the burn of a
motor, the time to the top of a jump) gets its fixed step refused before the run when the step cannot
follow them: an oscillation stepped past the method's stability bound, an interval crossed in fewer
than a few steps.  The single run, the sweep (every row, before the batch starts) and the web call the
same :func:`check_step`.

After a run, :func:`check_figures` refuses a summary with a non-finite or absurd figure (NaN, inf,
a magnitude past :data:`ABSURD`, or outside the model's documented physical range) with advice,
and :func:`bad_rows` finds the same in a batch's columns, row by row, for the sweep's ``status``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import InputError, SimulationError

#: no figure of a motion on a human scale reaches this magnitude (m, s, m/s, degrees, ...)
ABSURD = 1e12

#: omega * dt past which a fixed-step method no longer follows an undamped oscillation: the bound of
#: its stability region on the imaginary axis (explicit Euler and Heun have none: there the growth per
#: step is past 12 % and 6 %; the warnings of core/stability.py start well below these)
HARD_OMEGA_DT = {
    "euler": 0.5,
    "semi-implicit-euler": 2.0,
    "heun": 1.0,
    "seed-pc2": 2.0,
    "rk4": 2.83,
    "seed-abm4": 1.2,
    "seed-abm4-rk4start": 1.2,
}


@dataclass(frozen=True)
class TimeScale:
    """A time the step must resolve: ``kind`` "period" (an oscillation of that period, judged by the
    method's stability bound) or "span" (an interval to cross in at least ``steps`` steps)."""

    what: str
    seconds: float
    kind: str = "period"
    steps: float = 4.0


def period(what: str, seconds: float) -> TimeScale:
    return TimeScale(what, float(seconds), "period")


def span(what: str, seconds: float, steps: float = 4.0) -> TimeScale:
    return TimeScale(what, float(seconds), "span", float(steps))


def longest_step(scales, method_name: str) -> tuple[float, TimeScale | None]:
    """The longest fixed step the scales allow with the method, and the scale that sets it."""
    best, which = math.inf, None
    for s in scales:
        if not (math.isfinite(s.seconds) and s.seconds > 0):
            continue
        if s.kind == "period":
            bound = HARD_OMEGA_DT.get(method_name)
            if bound is None:
                continue
            lim = bound * s.seconds / (2.0 * math.pi)
        else:
            lim = s.seconds / s.steps
        if lim < best:
            best, which = lim, s
    return best, which


def step_refusal(scales, method_name: str, dt: float) -> str | None:
    """What a step too long for the scales is refused with (the accepted text), or None."""
    lim, s = longest_step(scales, method_name)
    if s is None or dt <= lim * (1 + 1e-9):
        return None
    if s.kind == "period":
        why = (f"{method_name} follows {s.what} ({s.seconds:.3g} s) only while omega*dt <= "
               f"{HARD_OMEGA_DT[method_name]:g}")
    else:
        why = f"{s.what} lasts {s.seconds:.3g} s: at least {s.steps:g} steps across it"
    return f"a step of at most {lim:.3g} s ({why})"


def check_step(model, params, method, dt, field: str = "dt"):
    """Refuse (InputError) a fixed step too long for the model's time scales; adaptive methods pass."""
    if dt is None or getattr(method, "adaptive", False) or not hasattr(model, "time_scales"):
        return
    text = step_refusal(model.time_scales(params), method.name, float(dt))
    if text:
        raise InputError(field, dt, text)


def _bad(v, lo, hi) -> bool:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        return False
    if not math.isfinite(v) or abs(v) > ABSURD:
        return True
    return (lo is not None and v < lo) or (hi is not None and v > hi)


def check_figures(name: str, figures: dict, ranges=None, advice: str = "") -> dict:
    """``figures``, or a SimulationError naming the first non-finite, absurd or out-of-range figure.

    ranges: ``{figure: (lo, hi)}`` the model's documented physical range (None: open at that end).
    """
    ranges = ranges or {}
    for k, v in figures.items():
        lo, hi = ranges.get(k, (None, None))
        if isinstance(v, (list, tuple)) or not _bad(v, lo, hi):
            continue
        where = f" (accepted: [{lo}, {hi}])" if (lo is not None or hi is not None) and math.isfinite(v) else ""
        raise SimulationError(f"{name}: the run gave {k} = {v:.6g}{where}, which is not a physical result",
                              advice=advice or "the step is probably too long, or the inputs past what the model "
                              "covers: try a step 4x smaller, or inputs nearer the presets")
    return figures


def check_summary(model, params, method, dt, summary: dict) -> dict:
    """:func:`check_figures` of a model's run: its ``figure_ranges``, its ``advice`` for the step."""
    advice = model.advice(params, method, dt) if hasattr(model, "advice") else ""
    return check_figures(model.name, summary, getattr(model, "figure_ranges", None), advice)


def bad_rows(columns: dict, ranges=None, names=None) -> np.ndarray:
    """Rows of a batch whose figures are non-finite where finite numbers belong, absurd or outside the
    ranges (a bool array).  NaN counts only in the ``names`` given (figures every finished run has)."""
    ranges = ranges or {}
    n = len(next(iter(columns.values()))) if columns else 0
    bad = np.zeros(n, bool)
    for k, col in columns.items():
        a = np.asarray(col)
        if a.dtype.kind not in "fiu" or a.ndim != 1:
            continue
        a = a.astype(float)
        with np.errstate(invalid="ignore"):
            wrong = np.isinf(a) | (np.abs(a) > ABSURD)
            if names is not None and k in names:
                wrong |= np.isnan(a)
            lo, hi = ranges.get(k, (None, None))
            if lo is not None:
                wrong |= a < lo
            if hi is not None:
                wrong |= a > hi
        bad |= wrong
    return bad
