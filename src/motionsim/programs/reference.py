"""The Reference problem program: Free fall, spring and damper with closed forms."""

from __future__ import annotations

from ..core.program import Program, term
from ..models import reference as M

#: the words of the reference problem, for a newcomer (see ``Program.terms``)
TERMS = {
    "closed form": term(
        "An exact formula for the motion, such as x0 + v0 t + a t^2 / 2 for a free fall, or a cosine for the "
        "spring: each integration method's error is measured against it."),
    "integration method": term(
        "The rule that steps speed and position ahead by one step dt: euler takes one slope, heun and seed-pc2 "
        "predict then correct, rk4 takes four slopes, dopri5 picks its own step. A method of higher order shrinks "
        "its error faster as dt shrinks.",
        "method", "dt_s"),
    "constant acceleration": term(
        "The part of the acceleration that never changes, thrust per unit mass minus gravity: -9.81 m/s^2 is a "
        "free fall on Earth.",
        "accel_mps2"),
    "spring constant per unit mass": term(
        "k = stiffness / mass (1/s^2): the acceleration -k x pulls back toward 0, and the motion swings at "
        "sqrt(k) radians per second.",
        "k_ps2"),
    "damping per unit mass": term(
        "c = damping constant / mass (1/s): the acceleration -c v opposes the speed; with k = 0 the speed "
        "decays as exp(-c t).",
        "c_ps"),
    "energy": term(
        "The plotted energy per unit mass, v^2 / 2 + k x^2 / 2 (J/kg): with no damping and no constant "
        "acceleration it never changes, so its drift shows a method's error."),
    "ground event": term(
        "The moment x falls through the ground height: the run stops there, at the time the driver locates "
        "inside its step.",
        "ground_m"),
}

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
    terms=TERMS,
)
