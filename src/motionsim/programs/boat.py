"""The Boat in waves program: Part 4: a hull of bottles heaving and rolling in the waves."""

from __future__ import annotations

from ..core.program import Program
from ..models import boat as M

PROGRAM = Program(
    name="boat",
    title="Boat in waves",
    blurb="Part 4: a hull of bottles heaving and rolling in the waves.",
    model=M.MODEL,
    params=M.BoatParams,
    run=M.run,
    default_method="seed-pc2",
    default_dt=0.01,
    flags={"g": "--gravity"},
)
