"""The Car suspension program: Part 2: a car body on its spring and shock absorber over a road."""

from __future__ import annotations

from ..core.program import Program
from ..models import suspension as M

#: the CLI's short flags of the three cars' fields (the others are the field's name, dashed)
FLAGS = {"body_mass": "--mass", "road_seed": "--seed"}

PROGRAM = Program(
    name="suspension",
    title="Car suspension",
    blurb="Part 2: a car body on its spring and shock absorber over a road.",
    model=M.MODEL,
    params=M.SuspensionParams,
    run=M.run,
    default_method="rk4",
    default_dt=0.005,
    flags=FLAGS,
)
