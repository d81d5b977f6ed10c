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
)
