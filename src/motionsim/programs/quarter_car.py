"""The Quarter car program: the variant of the suspension program."""

from __future__ import annotations

from ..core.program import Program
from ..models.suspension import quarter as M
from .suspension import road_names, vehicle_presets

PROGRAM = Program(
    name="quarter_car",
    title="Quarter car",
    blurb=("Part 2 grown up: body and wheel masses, suspension spring and damper, a tyre that never pulls (the "
           "wheel can leave the road)."),
    model=M.MODEL,
    params=M.QuarterCarParams,
    run=M.run,
    default_method="rk4",
    default_dt=None,  # run() picks the step, as the suspension's
    flags={"body_mass": "--mass", "road_seed": "--seed"},
    variant_of="suspension",
    presets=vehicle_presets,
    choices={"road": road_names},
)
