"""The EVEL program: Part 3: leap a motorcycle over cars, buses or the Snake River Canyon."""

from __future__ import annotations

from ..core.program import Program
from ..models import jump as M

PROGRAM = Program(
    name="jump",
    title="EVEL",
    blurb="Part 3: leap a motorcycle over cars, buses or the Snake River Canyon.",
    model=M.MODEL,
    params=M.JumpParams,
    run=M.run,
    default_method="seed-pc2",
    default_dt=0.01,
    page="evel.html",
    url="/evel",
)
