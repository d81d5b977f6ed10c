"""The Half car program: the variant of the suspension program."""

from __future__ import annotations

from ..core.program import Program
from ..models.suspension import half as M
from .suspension import FLAGS, TERMS, road_names


def presets() -> dict:
    """Part 2's question: is the heavy power supply in the back seat ruining the ride?"""
    return {"a 50 kg power supply in the back seat": {"load_kg": 50.0, "load_position_m": -0.8},
            "a 150 kg load in the boot": {"load_kg": 150.0, "load_position_m": -2.0},
            "rear seat comfort (1 m behind the CG)": {"seat_position_m": -1.0}}


PROGRAM = Program(
    name="half_car",
    title="Half car",
    blurb=("Parts 3-4's suggestion: bounce and pitch, front and rear axles, the rear wheel on the road a "
           "wheelbase later; a box in the back seat moves mass and centre of gravity."),
    model=M.MODEL,
    params=M.HalfCarParams,
    run=M.run,
    default_method="rk4",
    default_dt=None,  # run() picks the step, as the suspension's
    variant_of="suspension",
    presets=presets,
    choices={"road": road_names},
    flags=FLAGS,
    terms={**TERMS,
           "pitch": "the body's nose-up or nose-down rotation about its centre of gravity",
           "radius of gyration": "the distance at which the whole body mass would give the same pitch inertia (I = m r^2)",
           "unsprung mass": "what moves with each wheel under its spring: wheel, tyre, brake and part of the links",
           "time off the road": "how long each tyre left the road: no grip while it is in the air"},
)
