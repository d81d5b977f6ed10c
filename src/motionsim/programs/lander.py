"""The Lunar lander program: Part 1: land the LEM in real time, with keyboard or gamepad."""

from __future__ import annotations

from ..core.program import Program, term
from ..models import lander as M
from ..models.lander.keys import keymap

#: the words of the lander's flags, page and verdict, for a newcomer (see ``Program.terms``)
TERMS = {
    "LEM": term(
        "The Lunar Excursion Module, Apollo's lander: the game flies it down to a base on the Moon (or on another "
        "body of the seed's gravity table)."),
    "fair start": term(
        "Listing 1's random start, drawn again until the best-burn bound says it can be landed; classic is the "
        "listing's own draw, not always landable.",
        "scenario"),
    "best-burn bound": term(
        "The touchdown speed of the best single full-thrust burn, lit at the last moment: below the pass line of "
        "3 m/s, the start can be landed.",
        "bound_speed_mps", "landable"),
    "difficulty (safety factor S)": term(
        "How many times longer than that best burn the fuel lasts at full thrust in a random start: easy 2.0, "
        "normal 1.3 (the listing's), hard 1.0."),
    "throttle": term(
        "The engine's setting as a fraction of full thrust: the vertical engine brakes the fall, the side "
        "thruster pushes the LEM toward the base.",
        "throttle_v", "throttle_h", "throttle_min", "throttle_gap", "max_thrust_n", "max_hthrust_n"),
    "assist": term(
        "Descent-rate hold: the vertical input commands a vertical speed instead of a throttle setting.",
        "assist", "vs_cmd_mps"),
    "burn rate": term(
        "Fuel used per newton of thrust per second (the listing's I): 1 / exhaust velocity, the speed at which "
        "the engine throws its exhaust out.",
        "burn_rate_kg_per_ns", "exhaust_velocity_mps"),
    "range to base": term(
        "The horizontal distance from the LEM to the base, positive while the LEM is to the left of it.",
        "range_m", "hspeed_mps"),
    "touchdown": term(
        "The LEM is down when it reaches 4 m (the listing's touchdown height). Slower than 3 m/s and within 128 m "
        "of the base is the seed's pass line; under 1 m/s and 10 m is perfect, 6 m/s or more a crash.",
        "land_alt_m", "touchdown_speed_mps", "touchdown_vspeed_mps", "touchdown_hspeed_mps", "outcome"),
    "gravity": term(
        "The surface gravity of the body you land on, from the seed's 1977 table 2 (Moon 1.62 m/s^2) or, on "
        "request, today's value.",
        "body", "gravity_mps2"),
    "autopilot": term(
        "A guidance law that flies the LEM for you: it brakes to touch down at its set speed and steers toward "
        "the base.",
        "autopilot", "ap_touchdown_mps", "ap_k_lo", "ap_range_tol_m"),
    "score": term(
        "1000 for a perfect landing, 500 for a good one, plus up to 150 for a soft touchdown, 50 for landing near "
        "the base and 250 for the fuel left: a perfect landing always beats a good one.",
        "score"),
}

PROGRAM = Program(
    name="lander",
    title="Lunar lander",
    blurb="Part 1: land the LEM in real time, with keyboard or gamepad.",
    model=M.MODEL,
    params=M.LanderParams,
    run=M.run,
    default_method="semi-implicit-euler",
    default_dt=0.01,
    session=M.LanderSession,
    keys=keymap,
    page="lander.html",
    flags={"burn_rate_kg_per_ns": "--burn-rate"},
    terms=TERMS,
)
