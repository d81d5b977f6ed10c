"""The Half car program: the variant of the suspension program."""

from __future__ import annotations

from ..core.program import Program, term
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
           "spring and damper": term(TERMS["spring and damper"].text, *TERMS["spring and damper"].keys, "spring_front_npm",
                                     "spring_rear_npm", "damper_front_nspm", "damper_rear_nspm"),
           "pitch": term(
               "The body's nose-up or nose-down rotation about its centre of gravity.",
               "pitch_natural_frequency_hz", "max_pitch_accel_radps2"),
           "wheelbase": term(
               "The front axle is ahead of the centre of gravity (CG) and the rear axle behind it; their distance "
               "apart is the wheelbase, and the rear wheel meets each bump a wheelbase after the front one.",
               "cg_to_front_m", "cg_to_rear_m"),
           "radius of gyration": term(
               "The distance at which the whole body mass would give the same pitch moment of inertia (I = m r^2).",
               "radius_of_gyration_m"),
           "unsprung mass": term(
               "What moves with each wheel under its spring: wheel, tyre, brake and part of the links.",
               "wheel_mass_kg"),
           "tyre stiffness": term(
               "Each tyre is a stiff spring between its wheel and the road: it can push but not pull, so a wheel "
               "can leave the road.",
               "tyre_stiffness_npm", "tyre_damping_nspm"),
           "wheel hop": term(
               "Each wheel's own mode, bouncing between its tyre and its spring (10-15 Hz on a car).",
               "wheel_hop_frequency_hz"),
           "time off the road": term(
               "How long each tyre left the road: no grip while it is in the air.",
               "time_off_road_s", "time_off_road_by_wheel_s")},
)
