"""The Quarter car program: the variant of the suspension program."""

from __future__ import annotations

from ..core.program import Program
from ..models.suspension import quarter as M
from .suspension import FLAGS, TERMS, road_names, vehicle_presets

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
    variant_of="suspension",
    presets=vehicle_presets,
    choices={"road": road_names},
    flags=FLAGS,
    terms={**TERMS,
           "unsprung mass": "what moves with the wheel under the spring: wheel, tyre, brake and part of the links",
           "wheel hop": "the wheel's own mode, bouncing between the tyre and the spring (10-15 Hz on a car)",
           "time off the road": "how long the tyre left the road: no grip while it is in the air"},
)
