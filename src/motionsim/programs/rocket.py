"""The Model rocket program: Part 3: a model rocket in the pitch plane, with its launch rod and the wind."""

from __future__ import annotations

from ..core.program import Program
from ..models import rocket as M

PROGRAM = Program(
    name="rocket",
    title="Model rocket",
    blurb="Part 3: a model rocket in the pitch plane, with its launch rod and the wind.",
    model=M.MODEL,
    params=M.RocketParams,
    run=M.run,
    default_method="seed-pc2",
    default_dt=0.01,
    batch_figures=M.batch_summary,
)
