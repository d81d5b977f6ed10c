"""The Quarter car program: the variant of the suspension program."""

from __future__ import annotations

from ..core.program import Program, term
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
           "unsprung mass": term(
               "What moves with the wheel under the spring: wheel, tyre, brake and part of the links.",
               "wheel_mass_kg"),
           "tyre stiffness": term(
               "The tyre is a stiff spring between the wheel and the road: it can push but not pull, so the wheel "
               "can leave the road.",
               "tyre_stiffness_npm", "tyre_damping_nspm"),
           "wheel hop": term(
               "The wheel's own mode, bouncing between the tyre and the spring (10-15 Hz on a car).",
               "wheel_hop_frequency_hz"),
           "time off the road": term(
               "How long the tyre left the road: no grip while it is in the air.",
               "time_off_road_s")},
)
