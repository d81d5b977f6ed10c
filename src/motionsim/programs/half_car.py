"""The Half car program: the variant of the suspension program."""

from __future__ import annotations

from ..core.program import Program
from ..models.suspension import half as M
from .suspension import FLAGS, TERMS

PROGRAM = Program(
    name="half_car",
    title="Half car",
    blurb=("Parts 3-4's suggestion: bounce and pitch, front and rear axles, the rear wheel on the road a "
           "wheelbase later; a box in the back seat moves mass and centre of gravity."),
    model=M.MODEL,
    params=M.HalfCarParams,
    run=M.run,
    default_method="rk4",
    default_dt=0.005,
    variant_of="suspension",
    flags=FLAGS,
    terms={**TERMS,
           "pitch": "the body's nose-up or nose-down rotation about its centre of gravity",
           "radius of gyration": "the distance at which the whole body mass would give the same pitch inertia (I = m r^2)",
           "unsprung mass": "what moves with each wheel under its spring: wheel, tyre, brake and part of the links",
           "time off the road": "how long each tyre left the road: no grip while it is in the air"},
)
