"""The Model rocket program: Part 3: a model rocket in the pitch plane, with its launch rod and the wind."""

from __future__ import annotations

from ..core.program import Program
from ..models import rocket as M


def motors() -> tuple:
    """The motors a request may name: the shipped ones (a front end never opens a file a request names)."""
    from ..models.rocket.motors import shipped_names

    return tuple(shipped_names())


def presets() -> dict:
    """The listing's own numbers."""
    return {"listing 3 (as published)": M.classic_params().as_dict()}


PROGRAM = Program(
    name="rocket",
    title="Model rocket",
    blurb="Part 3: a model rocket in the pitch plane, with its launch rod and the wind.",
    model=M.MODEL,
    params=M.RocketParams,
    run=M.run,
    default_method="seed-pc2",
    default_dt=0.01,
    presets=presets,
    choices={"motor": motors},
    # the article's figure 3: for each wind speed, the launcher elevation of the highest apogee
    study={"mode": "grid", "p1": "angle_deg", "v1": "60:120:5", "p2": "wind_mps", "v2": "0:10:2",
           "metric": "apogee_m", "goal": "max"},
    batch_figures=M.batch_summary,
)
