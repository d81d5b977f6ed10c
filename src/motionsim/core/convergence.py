"""The seed's step-size advice as a feature.

Part 4: "Use a small step size in your early runs, 0.01 seconds or less.
Increase it to save run time only as long as your results do not change
significantly."  :func:`step_study` runs at h, h/2, h/4, ... until a named
result stops changing within a tolerance, and reports the observed order of
convergence and the step to use.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field


@dataclass
class StepStudy:
    quantity: str
    rows: list = field(default_factory=list)  # (dt, value, change from previous, observed order)
    recommended_dt: float | None = None
    converged: bool = False
    observed_order: float | None = None
    tol: float = 0.0

    def as_dict(self):
        return {
            "quantity": self.quantity, "tolerance": self.tol, "converged": self.converged,
            "recommended_dt_s": self.recommended_dt, "observed_order": self.observed_order,
            "rows": [dict(zip(("dt_s", "value", "change", "order"), r)) for r in self.rows],
        }


def observed_order(v_h, v_h2, v_h4):
    """Order p from three results at h, h/2, h/4: p = log2(|v_h - v_h2| / |v_h2 - v_h4|)."""
    d1, d2 = abs(v_h - v_h2), abs(v_h2 - v_h4)
    if d1 == 0 or d2 == 0:
        return None
    return math.log2(d1 / d2)


def step_study(run, quantity: str, dt0: float, tol: float = 1e-3, relative: bool = True,
               max_halvings: int = 8) -> StepStudy:
    """``run(dt) -> float`` gives the named result at step dt.

    Halve the step until the change between successive steps is within ``tol``
    (relative to the value when ``relative``). The recommended step is the
    longest one whose result is already within tolerance of the next.
    """
    study = StepStudy(quantity=quantity, tol=tol)
    values = []
    dt = dt0
    for i in range(max_halvings + 1):
        v = float(run(dt))
        values.append(v)
        change = None if i == 0 else v - values[-2]
        order = observed_order(*values[-3:]) if i >= 2 else None
        study.rows.append((dt, v, change, order))
        if change is not None:
            scale = max(abs(v), 1e-300) if relative else 1.0
            if abs(change) <= tol * scale:
                study.converged = True
                study.recommended_dt = dt * 2
                break
        dt /= 2
    orders = [r[3] for r in study.rows if r[3] is not None]
    study.observed_order = orders[-1] if orders else None
    return study
