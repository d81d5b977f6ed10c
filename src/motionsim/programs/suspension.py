"""The Car suspension program: Part 2: a car body on its spring and shock absorber over a road."""

from __future__ import annotations

from ..core.program import Program
from ..models import suspension as M

#: the CLI's short flags of the three cars' fields (the others are the field's name, dashed)
FLAGS = {"body_mass": "--mass", "road_seed": "--seed"}
#: the words of the ride figures, shared by the three cars
TERMS = {
    "damping ratio": "a mode's damping over the damping that would just stop it without overshoot (1); real cars ride at 0.2-0.4",
    "Wk-weighted r.m.s.": "the body acceleration filtered by ISO 2631-1's Wk curve (how much a seated person feels each "
                          "frequency), then r.m.s.: the figure the comfort band and the ranking use",
    "comfort": "ISO 2631-1 Annex C's likely reaction to a weighted r.m.s. acceleration, from not uncomfortable "
               "(below 0.315 m/s^2) to extremely uncomfortable (above 2 m/s^2)",
    "suspension travel": "the spring's stretch from its static length (+ extended, - compressed)",
    "dynamic tyre load": "the road's push on the tyre minus its static share of the weight; the grip follows it",
    "settling time": "the time after the last road feature until the body stays within 2 % of its largest excursion",
    "ISO 8608 road": "a random road of class A (smooth) to H (very rough), drawn from the standard's spectrum",
    "heavy duty": "part 2's table 1: springs and shock absorbers 20 % stiffer",
}

PROGRAM = Program(
    name="suspension",
    title="Car suspension",
    blurb="Part 2: a car body on its spring and shock absorber over a road.",
    model=M.MODEL,
    params=M.SuspensionParams,
    run=M.run,
    default_method="rk4",
    default_dt=0.005,
    flags=FLAGS,
    terms=TERMS,
)
