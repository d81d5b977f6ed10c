"""The Model rocket program: Part 3: a model rocket in the pitch plane, with its launch rod and the wind."""

from __future__ import annotations

from ..core.program import Program, StudyMode
from ..models import rocket as M
from ..models.rocket import studies


def motors() -> tuple:
    """The motors a request may name: the shipped ones (a front end never opens a file a request names)."""
    from ..models.rocket.motors import shipped_names

    return tuple(shipped_names())


def presets() -> dict:
    """The listing's own numbers."""
    return {"listing 3 (as published)": M.classic_params().as_dict()}


def best_angle_point(params, method=None, dt=None) -> dict:
    """The article's figure 3 answer for the params' own wind: the elevation of the highest apogee,
    searched as ``motionsim rocket best-angle`` searches it (:func:`studies.best_angle`)."""
    rows, _ = studies.best_angle(params, [params.wind_mps], method=method or studies.METHOD, dt=dt or studies.DT)
    return {**rows[0].as_dict(), "motor": params.motor}


def best_angle_describe(prms, method=None, dt=None) -> str:
    """The study's flights, in the words of ``motionsim rocket best-angle``."""
    text = studies.describe_best_angle(prms[0], sorted({p.wind_mps for p in prms}), method=method, dt=dt)
    varied = sorted(k for k, v in prms[0].as_dict().items() if k != "wind_mps" and any(p.as_dict()[k] != v for p in prms))
    return text + (f" (also varied: {', '.join(varied)})" if varied else "")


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
    # the article's figure 3: for each wind speed, the launcher elevation of the highest apogee, searched
    # as `motionsim rocket best-angle` searches it (its winds, elevations and step: models/rocket/studies.py)
    study={"mode": "best-angle", "p1": "wind_mps", "v1": studies.WINDS, "p2": "", "metric": "best_angle_deg",
           "goal": "max", "best": "each",
           "metrics": ["best_angle_deg", "apogee_m", "vertical_apogee_m", "gain_m", "tilt_downwind_deg"]},
    study_modes={"best-angle": StudyMode(
        "for each wind, the launcher elevation of the highest apogee, as `motionsim rocket best-angle` finds it "
        "(the grid needs wind_mps)", needs=("wind_mps",), figures=best_angle_point, describe=best_angle_describe)},
    batch_figures=M.batch_summary,
)
