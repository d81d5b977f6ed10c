"""The Car suspension program: Part 2: a car body on its spring and shock absorber over a road."""

from __future__ import annotations

from ..core.program import Program
from ..models import suspension as M

PROGRAM = Program(
    name="suspension",
    title="Car suspension",
    blurb="Part 2: a car body on its spring and shock absorber over a road.",
    model=M.MODEL,
    params=M.SuspensionParams,
    run=M.run,
    default_method="rk4",
    default_dt=0.005,
    flags={"body_mass": "--mass", "road_seed": "--seed"},
)
