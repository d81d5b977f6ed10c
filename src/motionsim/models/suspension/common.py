"""What the three suspension models share: the road and end time of a run, the sag check, the model base.

The three models import this module and :mod:`.ride`; neither imports a model (:mod:`.ride` finds the
model of a Params through the models' own registration), so there is no import cycle.
"""

from __future__ import annotations

import math

import numpy as np

from ...core.errors import InputError
from ...core.model import Model
from . import ride
from .roads import make_road

#: the largest static sag (m) a spring or tyre may have under its share of the weight
MAX_SAG_M = 100.0


def check_sag(field: str, stiffness: float, load_n: float, what: str):
    """Refuse a spring too soft to hold its load: the static sag load/stiffness past MAX_SAG_M.

    (A sag of kilometres, or an infinite one from a denormal stiffness, is no car; the message
    gives the softest stiffness accepted for this load.)"""
    if load_n > 0 and not (load_n / stiffness <= MAX_SAG_M):
        raise InputError(field, stiffness, f"a stiffness of at least {load_n / MAX_SAG_M:.4g} N/m: {what} "
                         f"({load_n:.4g} N) would sag it more than {MAX_SAG_M:g} m")


def road_of(prm):
    """The road a run drives over (``road``, ``road_length_m``, ``road_seed``)."""
    return make_road(prm.road, prm.road_length_m, prm.road_seed)


def end_time(prm, road, rear_offset=0.0):
    """``t_end_s``, or the time at which the car reaches the road's end."""
    if prm.t_end_s is not None:
        return prm.t_end_s
    dist = road.table.x[-1] - prm.start_m
    if dist <= 0:
        raise InputError("start_m", prm.start_m, f"a position before the road's end ({road.table.x[-1]:g} m)")
    return dist / prm.speed_mps


class CarModel(Model):
    """Base of the three suspension models: what :mod:`.ride` asks of each.

    ``speed_index`` and ``start_index`` are the positions of the forward speed and of the start
    position in the model's ``p`` (the statics and modes are taken with the car standing still)."""

    kind: str = ""
    speed_index: int = -1
    start_index: int = -1
    mode_names: tuple[str, ...] = ()
    #: (wheel, lift event, land event) of each wheel that can leave the road
    wheel_contacts: tuple[tuple[str, str, str], ...] = ()
    travel_columns: tuple[str, ...] = ()
    tyre_columns: tuple[str, ...] = ()

    def mode_scale(self, pk) -> np.ndarray:
        """Weights of the positions when a mode is named by its largest entry (all 1: all lengths)."""
        return np.ones(self.n_pos)

    def rear_lag_m(self, pk) -> float:
        """How far behind the front wheel the last wheel meets the road (m)."""
        return 0.0

    def wheels_follow_road(self, pk) -> bool:
        """True when no wheel can leave the road in this run (no time off the road to report)."""
        return False

    def summary(self, result):
        return ride.summary_of(self, result)

    #: a car's body travels centimetres, a few tenths of a metre at most
    figure_ranges = {"max_travel_m": (0.0, 10.0), "max_body_accel_mps2": (0.0, 1e4)}

    def advice(self, params, method, dt):
        return ride.advice_text(self, params, method, dt)

    def time_scales(self, params) -> list:
        """The period of the stiffest mode (the fastest eigenvalue of the linearised car)."""
        from ...core.checks import period

        try:
            rate = ride.max_rate(self, self.pack(params))
        except (np.linalg.LinAlgError, ValueError):  # a matrix past floats (a mass of 1e-320 kg): no mode to judge
            return []
        return [period("the stiffest mode", 2.0 * math.pi / rate)] if math.isfinite(rate) and rate > 0 else []
