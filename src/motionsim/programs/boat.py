"""The Boat in waves program: Part 4: a hull of bottles heaving and rolling in the waves."""

from __future__ import annotations

import numpy as np

from ..core.program import Program, StudyMode
from ..data import read_csv
from ..models import boat as M


def hulls() -> tuple:
    """The hulls a request may name: the presets (never a CSV file)."""
    return tuple(M.HULL_PRESETS)


def seas() -> tuple:
    """The waters of the seed's wave table."""
    return tuple(dict.fromkeys(r["water"] for r in read_csv("waves.csv")))


def presets() -> dict:
    """The listing's own numbers and every row of the seed's wave table."""
    out = {"listing 4 (as published)": M.classic_params().as_dict()}
    for r in read_csv("waves.csv"):
        out[f"{r['water']}, wind {float(r['wind_mps']):g} m/s (table 1)"] = {"sea": r["water"], "wind_mps": float(r["wind_mps"])}
    return out


def rao_point(params, method=None, dt=None) -> dict:
    """The response amplitudes at the params' own wave period (one point of a response curve)."""
    r = M.rao(params, [params.period_s], method=method, dt=dt)
    return {k: (v[0] if isinstance(v, np.ndarray) else v) for k, v in r.items()}


def rao_describe(prms, method=None, dt=None) -> str:
    """The response curves a study runs, in the words of ``motionsim boat rao``."""
    heights = sorted({p.height_m for p in prms})
    depths = {p.depth_m for p in prms}
    text = M.describe_rao([p.hull for p in prms], [p.period_s for p in prms], heights[0],
                          depths.pop() if len(depths) == 1 else None, method, dt)
    if len(heights) > 1:
        text = text.replace(f"wave height {heights[0]:g} m", "wave heights " + ", ".join(f"{h:g}" for h in heights) + " m")
    return text


PROGRAM = Program(
    name="boat",
    title="Boat in waves",
    blurb="Part 4: a hull of bottles heaving and rolling in the waves.",
    model=M.MODEL,
    params=M.BoatParams,
    run=M.run,
    default_method="seed-pc2",
    default_dt=0.01,
    presets=presets,
    choices={"hull": hulls, "sea": seas},
    # the response curve of `motionsim boat rao`: its periods and its small wave (models/boat/response.py)
    study={"mode": "rao", "p1": "period_s", "v1": M.rao_grid_text(), "p2": "hull", "v2": list(M.HULL_PRESETS[:3]),
           "metric": "heave_rao", "goal": "max", "metrics": ["heave_rao", "roll_deg_per_m", "roll_rao_slope"],
           "params": {"height_m": M.RAO_HEIGHT_M}},
    study_modes={"rao": StudyMode("the model's response amplitude per wave period, at the params' wave height "
                                  "(the grid needs period_s)", needs=("period_s",), figures=rao_point,
                                  describe=rao_describe)},
)
