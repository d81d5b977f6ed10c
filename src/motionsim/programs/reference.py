"""The Reference problem program: Free fall, spring and damper with closed forms."""

from __future__ import annotations

from ..core.program import Program
from ..core.simulate import simulate
from ..models import reference as M


def run(params=None, method=None, dt=None):
    """One run of the reference problem; ``result.summary`` names the method and step."""
    method, dt = method or "rk4", dt or 0.01
    res = simulate(M.MODEL, params if params is not None else M.ReferenceParams(), method=method, dt=dt)
    res.summary = {**M.MODEL.summary(res), "method": method, "dt_s": dt}
    return res


PROGRAM = Program(
    name="reference",
    title="Reference problem",
    blurb="Free fall, spring and damper with closed forms.",
    model=M.MODEL,
    params=M.ReferenceParams,
    run=run,
    default_method="rk4",
    default_dt=0.01,
)
