"""The Reference problem program: Free fall, spring and damper with closed forms."""

from __future__ import annotations

from ..core.program import Program
from ..models import reference as M

PROGRAM = Program(
    name="reference",
    title="Reference problem",
    blurb="Free fall, spring and damper with closed forms.",
    model=M.MODEL,
    params=M.ReferenceParams,
    run=M.run,
    default_method="rk4",
    default_dt=0.01,
    flags={"k_ps2": "--k", "c_ps": "--c"},
)
