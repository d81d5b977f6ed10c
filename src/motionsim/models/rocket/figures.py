"""The rocket's key figures (``motionsim rocket --json``, the sweep's columns, ``run_many``): each defined once.

A figure is read from :class:`Flights`, a record of one or more flights (one row each): the first
time of each event and the state there, the final state and the maxima of the outputs, NaN where
a flight has no such event.  A single run's record is made from its Result, a batch's from
``run_batch``'s output; the definitions below are the same for both.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


class Flights:
    """The figures' view of flights: arrays with one row a flight."""

    def __init__(self, model, ev_t, ev_y, y_end, out_max):
        self._ev = {e.name: k for k, e in enumerate(model.events)}
        self._var = {v.name: j for j, v in enumerate(model.state_vars)}
        self._out = {o.name: j for j, o in enumerate(model.outputs)}
        self.ev_t, self.ev_y, self.y_end, self.out_maxima = ev_t, ev_y, y_end, out_max

    @classmethod
    def of_batch(cls, model, out) -> Flights:
        """From ``run_batch``'s output (a terminal event ends the run: its state is the final one)."""
        ev_y = out["ev_y"]
        terminal = [k for k, e in enumerate(model.events) if e.terminal]
        if terminal:
            ev_y = ev_y.copy()
            for k in terminal:
                ev_y[:, k, :] = out["y_end"]
        return cls(model, out["ev_t"], ev_y, out["y_end"], out["out_max"])

    @classmethod
    def of_result(cls, model, res) -> Flights:
        """From one run's Result: its first event of each name, its last state, its outputs' maxima."""
        names = [v.name for v in model.state_vars]
        ev_t = np.full((1, len(model.events)), np.nan)
        ev_y = np.full((1, len(model.events), len(names)), np.nan)
        for k, spec in enumerate(model.events):
            e = res.event(spec.name)
            if e is not None:
                ev_t[0, k] = e.t
                ev_y[0, k, :] = [e.state[n] for n in names]
        y_end = np.array([[res[n][-1] for n in names]], float)
        out_max = np.array([[np.max(res[o.name]) for o in model.outputs]], float)
        return cls(model, ev_t, ev_y, y_end, out_max)

    def time(self, event):
        """Time of the event's first occurrence (NaN: none)."""
        return self.ev_t[:, self._ev[event]]

    def at(self, event, var):
        """A state variable at the event's first occurrence (NaN: none)."""
        k = self._ev[event]
        return np.where(np.isnan(self.ev_t[:, k]), np.nan, self.ev_y[:, k, self._var[var]])

    def final(self, var):
        return self.y_end[:, self._var[var]]

    def out_max(self, name):
        return self.out_maxima[:, self._out[name]]


@dataclass(frozen=True)
class Figure:
    """One key figure: its name (the ``--json`` key), unit, meaning and value over :class:`Flights`."""

    name: str
    unit: str
    help: str
    value: Callable[[Flights], np.ndarray]


def _apogee(f: Flights):
    # no apogee before the end time: still climbing, so the highest point is the last one
    return np.where(np.isnan(f.time("apogee")), f.final("z"), f.at("apogee", "z"))


FIGURES = (
    Figure("apogee_m", "m", "highest altitude (the last one if the flight ends climbing)", _apogee),
    Figure("apogee_time_s", "s", "time of apogee", lambda f: f.time("apogee")),
    Figure("max_speed_mps", "m/s", "highest ground-relative speed", lambda f: f.out_max("speed")),
    Figure("max_accel_mps2", "m/s^2", "highest acceleration", lambda f: f.out_max("accel")),
    Figure("rod_clear_speed_mps", "m/s", "speed on leaving the launch rod",
           lambda f: np.hypot(f.at("rod_clear", "vx"), f.at("rod_clear", "vz"))),
    Figure("burnout_time_s", "s", "time the thrust ends", lambda f: f.time("burnout")),
    Figure("range_at_apogee_m", "m", "range at apogee", lambda f: f.at("apogee", "x")),
    Figure("landing_range_m", "m", "range where the rocket lands", lambda f: f.at("landing", "x")),
    Figure("flight_time_s", "s", "time of landing", lambda f: f.time("landing")),
    Figure("max_mach", "", "highest Mach number (airspeed over the speed of sound)", lambda f: f.out_max("mach")),
    Figure("optimum_delay_s", "s", "the ejection delay that would fire at apogee (apogee time less burnout time)",
           lambda f: f.time("apogee") - f.time("burnout")),
    Figure("ejection_altitude_m", "m", "altitude at the ejection charge", lambda f: f.at("ejection", "z")),
    Figure("ejection_speed_mps", "m/s", "speed at the ejection charge",
           lambda f: np.hypot(f.at("ejection", "vx"), f.at("ejection", "vz"))),
)



def _next_after(f: Flights, k: int, n_slots: int):
    """The event that ends slot k's part of the descent: the next slot to open after it, else landing
    (NaN times where slot k never opened)."""
    t_k = f.time(f"deploy_{k}")
    best_t = f.time("landing").copy()
    best = np.full(t_k.shape, -1)
    for j in range(1, n_slots + 1):
        if j == k:
            continue
        t_j = f.time(f"deploy_{j}")
        sooner = (t_j > t_k) & (t_j < best_t)
        best_t = np.where(sooner, t_j, best_t)
        best = np.where(sooner, j, best)
    return best


def _under(f: Flights, k: int, var: str, n_slots: int = 3):
    """A state variable at the end of slot k's part of the descent (its next opening, or landing)."""
    nxt = _next_after(f, k, n_slots)
    out = f.at("landing", var).copy()
    for j in range(1, n_slots + 1):
        out = np.where(nxt == j, f.at(f"deploy_{j}", var), out)
    return np.where(np.isnan(f.time(f"deploy_{k}")), np.nan, out)


def _slot_figures(k: int) -> tuple:
    ev = f"deploy_{k}"
    return (
        Figure(f"deploy_{k}_time_s", "s", f"time recovery slot {k} opens", lambda f: f.time(ev)),
        Figure(f"deploy_{k}_altitude_m", "m", f"altitude at which recovery slot {k} opens", lambda f: f.at(ev, "z")),
        Figure(f"deploy_{k}_speed_mps", "m/s", f"speed at which recovery slot {k} opens",
               lambda f: np.hypot(f.at(ev, "vx"), f.at(ev, "vz"))),
        Figure(f"descent_{k}_mps", "m/s", f"descent rate under recovery slot {k} (the sink speed when the next "
               "device opens, or at landing)", lambda f: -_under(f, k, "vz")),
        Figure(f"drift_{k}_m", "m", f"range travelled under recovery slot {k} (to the next opening or landing)",
               lambda f: _under(f, k, "x") - f.at(ev, "x")),
    )


FIGURES = FIGURES + (
    Figure("landing_speed_mps", "m/s", "speed at landing",
           lambda f: np.hypot(f.at("landing", "vx"), f.at("landing", "vz"))),
) + _slot_figures(1) + _slot_figures(2) + _slot_figures(3)

#: the recovery figures: the landing speed, then each slot's five (a single run without recovery
#: leaves them out of its summary)
RECOVERY_FIGURES = tuple(fig.name for fig in FIGURES[FIGURES.index(next(f for f in FIGURES
                                                                        if f.name == "landing_speed_mps")):])

#: each figure's unit, by name
UNITS = {fig.name: fig.unit for fig in FIGURES}


def figures_of(flights: Flights) -> dict:
    """Every figure of the flights, as arrays (NaN where a flight has none)."""
    return {fig.name: fig.value(flights) for fig in FIGURES}


def summary(res, model) -> dict:
    """The figures of one run as numbers (None where the flight has none): ``result.summary``."""
    values = figures_of(Flights.of_result(model, res))
    return {name: (None if np.isnan(v[0]) else float(v[0])) for name, v in values.items()}


def batch_figures(out, model) -> dict:
    """The figures of each run of a compiled batch (``run_batch``'s output), as arrays."""
    return figures_of(Flights.of_batch(model, out))
