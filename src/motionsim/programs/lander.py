"""The Lunar lander program: Part 1: land the LEM in real time, with keyboard or gamepad."""

from __future__ import annotations

from ..core.program import Program
from ..models import lander as M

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
    page="lander.html",
    flags={"burn_rate_kg_per_ns": "--burn-rate"},
    terms={
        "fair start": "listing 1's random start, drawn again until the best-burn bound says it can be landed",
        "best-burn bound": "the touchdown speed of the best single full-thrust burn: below the pass line, a start is landable",
        "assist": "descent-rate hold: the vertical input commands a vertical speed instead of a throttle",
        "burn rate": "fuel used per newton of thrust per second (the listing's I), 1 / exhaust velocity",
    },
)
