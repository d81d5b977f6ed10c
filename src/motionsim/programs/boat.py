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
    study={"mode": "rao", "p1": "period_s", "v1": "0.6:3:0.2", "p2": "hull", "v2": list(M.HULL_PRESETS[:3]),
           "metric": "heave_rao", "goal": "max", "metrics": ["heave_rao", "roll_deg_per_m", "roll_rao_slope"]},
    study_modes={"rao": StudyMode("the model's response amplitude per wave period (the grid needs period_s)",
                                  needs=("period_s",), figures=rao_point)},
)
