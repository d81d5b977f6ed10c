"""One flight stepped by the caller (the terminal game, the web app, Gymnasium), and ``run``."""

from __future__ import annotations

import math

import numpy as np

from ...core.errors import InputError
from ...core.status import Status
from .model import MODEL
from .physics import ALT, ASSIST, AUTO, HS, MASS, PASS_SPEED, RNG, THR_H, THR_V, VS, VS_CMD, LanderParams, bound
from .scenarios import DIFFICULTIES, SCENARIOS, bodies, make_scenario
from .scoring import flight_summary, landable
from .terrain import contact, terrain_height

MODES = ("manual", "assist", "autopilot")
LOW_FUEL_PCT = 15.0   # %: less fuel than this share of the start's is low
LOW_FUEL_HOVER_S = 5.0  # s: less hover than this is low, whatever the share


def low_fuel(fuel_kg: float, start_fuel_kg: float, hover_s: float | None) -> bool:
    """The "LOW FUEL" warning: under 15 % of the start's fuel, or under 5 s of hover left (a fair
    start's fuel is never low at the start: it has at least 10 s of hover beyond its burn)."""
    if start_fuel_kg <= 0.0 or (hover_s is None and fuel_kg >= start_fuel_kg):
        return False
    return bool(fuel_kg < LOW_FUEL_PCT / 100.0 * start_fuel_kg or (hover_s is not None and hover_s < LOW_FUEL_HOVER_S))


class LanderSession:
    """One flight, stepped by the caller: the terminal game, the web app and Gymnasium use it.

    ``LanderSession(scenario="fair", seed=None, *, dt=0.01, method="semi-implicit-euler",
    mode="manual", keep_track=False, **scenario_options)``

    * ``scenario``: a :class:`LanderParams` (used as given) or a name for
      :func:`make_scenario` ("fair", "classic", "apollo", "custom"); ``seed`` and
      ``scenario_options`` (``safety``, ``body``, ``modern_gravity`` and any
      LanderParams field) go to it.
    * ``set_input(vertical, horizontal=0.0)``: throttles, vertical 0..1,
      horizontal -1..1 (positive pushes left); sticky until changed, clipped.
    * ``set_mode(mode, vs_cmd=None)``: "manual", "assist" (descent-rate hold:
      the engine holds the commanded vertical speed ``vs_cmd`` m/s, up positive)
      or "autopilot" (the model's :func:`guidance`); ``set_vs_command(mps)``.  Switching the
      autopilot on returns ``reach()``: {landable, best_speed_mps, flight_time_s}, the best-burn
      bound from the state and fuel now.
    * ``step(n=1) -> list[str]``: n physics steps of ``dt`` through
      ``core.realtime.Stepper`` (stops early when done); returns the event names.
    * ``run(max_steps=None)``: step to the end (or max_steps).
    * ``state() -> dict``: t_s, altitude_m, range_m, vspeed_mps, hspeed_mps,
      mass_kg, fuel_kg, fuel_pct, hover_s (seconds of hover left; None when the
      engine burns no fuel), throttle_v,
      throttle_h (what the engines give now, after the autopilot or assist and
      the engine's limits), input_v, input_h (the inputs set), mode, vs_cmd_mps,
      low_fuel, done, steps, notice (None, or what the autopilot says when it is switched on
      and no landing is possible any more).  All values are JSON-ready (finite or None).
    * ``done`` (bool), ``touchdown`` (None or (t, state dict) interpolated at the
      crossing of the landing height), ``result()`` / ``verdict()`` -> the
      ``--json`` summary dict (outcome, touchdown_speed_mps, range_m,
      fuel_left_kg, flight_time_s, score, landable, final state, ...).
    * ``record`` (dict, JSON-ready): format, version, scenario, seed, params,
      dt, method, inputs = [[step, vertical, horizontal, mode, vs_cmd], ...]
      (one row per step at which an input changed; inputs hold until the next
      row), steps; ``LanderSession.replay(record)`` flies it again exactly and
      returns the finished session.
    * ``abort()`` ends the flight (outcome "aborted").
    * ``modes_used``: every mode that flew any part of the flight (the logbook's manual/assisted flag).
    * ``LanderSession.choices()``: what a front end may offer at the start: the scenarios, the
      bodies, the difficulties (name -> the start's fuel safety factor) and the default difficulty.
    """

    @staticmethod
    def choices() -> dict:
        return {"scenarios": list(SCENARIOS), "bodies": list(bodies()), "difficulties": dict(DIFFICULTIES),
                "default_difficulty": "normal"}

    def __init__(self, scenario="fair", seed=None, *, dt=0.01, method="semi-implicit-euler", mode="manual",
                 keep_track=False, **scenario_options):
        from ...core.realtime import Stepper

        if isinstance(scenario, LanderParams):
            self.params = scenario
        else:
            self.params = make_scenario(scenario, seed, **scenario_options)
        if not (isinstance(dt, (int, float)) and math.isfinite(dt) and 0 < dt <= 1.0):
            raise InputError("dt", dt, "a step in (0, 1] s")
        self.dt = float(dt)
        self.method = method
        pk = MODEL.pack(self.params, self.dt)
        self.stepper = Stepper(MODEL, pk, method=method, dt=self.dt)
        self.n_steps = 0
        self.done = False
        self.aborted = False
        self.touchdown = None
        self.fuel_out_t = None
        self.fuel_out_state = None
        self.keep_track = keep_track
        self.track = []
        self._inputs = []
        self._cur = None
        self._o = np.empty(len(MODEL.outputs))
        self.landable = landable(self.params)
        p = self.params
        self._cur = (p.throttle_v, p.throttle_h, "autopilot" if p.autopilot else ("assist" if p.assist else "manual"),
                     p.vs_cmd_mps)
        if mode != "manual":
            self._cur = (self._cur[0], self._cur[1], mode, self._cur[3])
        self._apply(*self._cur)
        self.modes_used = {self._cur[2]}
        self.notice = None
        self._log()
        if keep_track:
            self.track.append((0.0, *self.stepper.y))
        if self.stepper.y[ALT] < p.land_alt_m + self._ground(self.stepper.y[RNG]):  # started below the landing height
            self.touchdown = (0.0, self._state_dict(self.stepper.y))
            self.done = True

    def _ground(self, x) -> float:
        """The ground's height at range x: the hills of ``terrain_height`` with the terrain flag, else 0."""
        return float(terrain_height(x)) if self.params.terrain else 0.0

    # -- inputs --------------------------------------------------------------
    def _apply(self, v, h, mode, cmd):
        if mode not in MODES:
            raise InputError("mode", mode, "one of " + ", ".join(MODES))
        sp = self.stepper.p
        sp[THR_V] = v
        sp[THR_H] = h
        sp[AUTO] = 1.0 if mode == "autopilot" else 0.0
        sp[ASSIST] = 1.0 if mode == "assist" else 0.0
        sp[VS_CMD] = cmd

    def _log(self):
        row = [self.n_steps, *self._cur]
        if self._inputs and self._inputs[-1][0] == self.n_steps:
            self._inputs[-1] = row
        elif not self._inputs or self._inputs[-1][1:] != row[1:]:
            self._inputs.append(row)

    def _set(self, v=None, h=None, mode=None, cmd=None):
        cv, ch, cm, cc = self._cur
        self._cur = (cv if v is None else v, ch if h is None else h, cm if mode is None else mode, cc if cmd is None else cmd)
        self._apply(*self._cur)
        if not self.done:
            self.modes_used.add(self._cur[2])
        self._log()

    def set_input(self, vertical: float, horizontal: float = 0.0):
        v = min(max(float(vertical), 0.0), 1.0)
        h = min(max(float(horizontal), -1.0), 1.0)
        if not (math.isfinite(v) and math.isfinite(h)):
            raise InputError("throttle", (vertical, horizontal), "finite numbers")
        self._set(v=v, h=h)

    def set_mode(self, mode: str, vs_cmd: float | None = None) -> dict | None:
        """Switch the mode; switching the autopilot on returns :meth:`reach` (and sets ``notice``
        when no landing is possible any more)."""
        self._set(mode=mode, cmd=None if vs_cmd is None else float(vs_cmd))
        self.notice = None
        if mode == "autopilot" and not self.done:
            r = self.reach()
            if not r["landable"]:
                self.notice = (f"AUTOPILOT: no landing is possible from here (the best burn touches down at "
                               f"{min(r['best_speed_mps'], 999.0):.1f} m/s)")
            return r
        return None

    def reach(self) -> dict:
        """Can a landing inside the pass line still be made from the state and fuel now?  The best-burn
        bound (coast, then full thrust at the last moment, the range's fuel held back)."""
        y, p = self.stepper.y, self.params
        fuel = max(y[MASS] - p.dry_kg, 0.0)
        sp, T, fh = bound(y[ALT], y[RNG], y[VS], y[HS], y[MASS], fuel, p.max_thrust_n, p.burn_rate, p.gravity_mps2,
                          p.land_alt_m)
        return {"landable": bool(sp < PASS_SPEED), "best_speed_mps": float(min(sp, 1e9)), "flight_time_s": float(T)}

    def set_vs_command(self, vs_cmd: float):
        self._set(cmd=float(vs_cmd))

    @property
    def inputs(self):
        return self._cur

    # -- stepping ------------------------------------------------------------
    def step(self, n: int = 1) -> list:
        names = []
        st = self.stepper
        land = self.params.land_alt_m
        for _ in range(n):
            if self.done:
                break
            y0 = st.y.copy()
            t0 = st.t
            crossed = st.step()
            self.n_steps += 1
            # the integer step count is the clock (no drift from adding dt)
            st.t = self.n_steps * self.dt
            y1 = st.y
            if self.params.mass_first and y1[MASS] <= self.params.dry_kg + 1e-9 * (1 + self.params.dry_kg):
                y1[MASS] = self.params.dry_kg  # listing line 350: M=P
            names.extend(crossed)
            if "fuel_out" in crossed and self.fuel_out_t is None:
                self.fuel_out_t = st.t
                self.fuel_out_state = self._state_dict(y1)
            if self.keep_track:
                self.track.append((st.t, *y1))
            if "touchdown" in crossed or y1[ALT] < land + self._ground(y1[RNG]):
                g0, g1 = y0[ALT] - land - self._ground(y0[RNG]), y1[ALT] - land - self._ground(y1[RNG])
                s = g0 / (g0 - g1) if g0 != g1 else 1.0
                s = min(max(s, 0.0), 1.0)
                yt = y0 + s * (y1 - y0)
                yt[ALT] = land + self._ground(yt[RNG])
                self.touchdown = (t0 + s * self.dt, self._state_dict(yt))
                if "touchdown" not in names:
                    names.append("touchdown")
                self.done = True
            elif st.t >= self.params.t_end_s - 1e-9:
                self.done = True
        return names

    def run(self, max_steps: int | None = None):
        if max_steps is None:
            while not self.done:
                self.step(1000)
        else:
            left = max_steps - self.n_steps
            while left > 0 and not self.done:
                k = min(left, 1000)
                self.step(k)
                left -= k
        return self

    def abort(self):
        self.aborted = True
        self.done = True

    # -- reading -------------------------------------------------------------
    @staticmethod
    def _state_dict(y):
        return {v.name: float(y[i]) for i, v in enumerate(MODEL.state_vars)}

    def state(self) -> dict:
        y = self.stepper.y
        p = self.params
        if self.touchdown is not None:
            y = np.array([self.touchdown[1][v.name] for v in MODEL.state_vars])
        self.stepper.kern.outputs_at(self.stepper.t, y, self.stepper.p, self.stepper.tab, self._o)
        fuel = max(y[MASS] - p.dry_kg, 0.0)
        hover_flow = y[MASS] * p.gravity_mps2 * p.burn_rate
        hover_s = fuel / hover_flow if hover_flow > 0 else None  # None: the engine burns no fuel
        t = self.touchdown[0] if self.touchdown else self.stepper.t
        return {
            "t_s": t, "altitude_m": float(y[ALT]), "range_m": float(y[RNG]), "vspeed_mps": float(y[VS]),
            "hspeed_mps": float(y[HS]), "mass_kg": float(max(y[MASS], p.dry_kg)), "fuel_kg": fuel,
            "fuel_pct": 100.0 * fuel / p.fuel_kg if p.fuel_kg > 0 else 0.0, "hover_s": hover_s,
            "throttle_v": float(self._o[2]), "throttle_h": float(self._o[3]),
            "input_v": self._cur[0], "input_h": self._cur[1], "mode": self._cur[2], "vs_cmd_mps": self._cur[3],
            "low_fuel": low_fuel(fuel, p.fuel_kg, hover_s), "done": self.done,
            "steps": self.n_steps, "notice": self.notice,
        }

    def result(self) -> dict:
        if self.touchdown is not None:
            t, st = self.touchdown
            out = flight_summary(self.params, st, t, touched=True, modes=self.modes_used)
            return contact(out, st["range"]) if self.params.terrain else out
        return flight_summary(self.params, self._state_dict(self.stepper.y), self.stepper.t, touched=False,
                              aborted=self.aborted, modes=self.modes_used)

    verdict = result

    @property
    def record(self) -> dict:
        return {"format": "motionsim-lander-record", "version": 1, "scenario": self.params.scenario,
                "seed": self.params.seed, "params": self.params.as_dict(), "dt": self.dt, "method": self.method,
                "inputs": [list(r) for r in self._inputs], "steps": self.n_steps, "aborted": self.aborted}

    @classmethod
    def replay(cls, record: dict) -> "LanderSession":
        if not isinstance(record, dict) or record.get("format") != "motionsim-lander-record":
            raise InputError("record", type(record).__name__, "a motionsim lander record (JSON)")
        try:
            prm = LanderParams(**record["params"])
            rows = sorted(record["inputs"], key=lambda r: r[0])
            steps = int(record["steps"])
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError("record", str(exc), "a motionsim lander record (JSON)") from None
        s = cls(prm, dt=record["dt"], method=record.get("method", "semi-implicit-euler"))
        for step, v, h, mode, cmd in rows:
            if step > s.n_steps:
                s.step(int(step) - s.n_steps)
            if s.done:
                break
            s._set(v=float(v), h=float(h), mode=mode, cmd=float(cmd))
        if not s.done:
            s.run(steps)
        if record.get("aborted") and not s.done:
            s.abort()
        return s


def run(params: LanderParams | None = None, method=None, dt=None, steps=None, **options):
    """One non-interactive flight (fixed throttles or the autopilot), stepped by
    :class:`LanderSession` (the game's own loop), returned as a :class:`Result`.

    ``steps``: stop after that many steps (the final state is in the summary).
    ``result.summary`` is the CLI's ``--json`` dict.
    A fresh install's first run is interpreted while the compiled code builds (its step, a few
    seconds); later runs are compiled (:func:`~motionsim.core.simulate.simulate`).
    """
    from ...core.results import EventRecord, Result

    prm = params or LanderParams()
    sess = LanderSession(prm, dt=dt or 0.01, method=method or "semi-implicit-euler", keep_track=True)
    sess.run(steps)
    tr = np.array(sess.track)
    names = [v.name for v in MODEL.state_vars]
    cols = {nm: tr[:, 1 + j].copy() for j, nm in enumerate(names)}
    units = {v.name: v.unit for v in MODEL.state_vars}
    t = tr[:, 0].copy()
    events = []
    if sess.fuel_out_t is not None:
        events.append(EventRecord("fuel_out", sess.fuel_out_t, dict(sess.fuel_out_state)))
    if sess.touchdown is not None:
        tt, st = sess.touchdown
        events.append(EventRecord("touchdown", tt, dict(st)))
        t[-1] = tt
        for nm in names:
            cols[nm][-1] = st[nm]
    meta = {"model": MODEL.name, "method": sess.method, "method_order": 1, "dt": sess.dt, "t_end": float(t[-1]),
            "steps": sess.n_steps, "status": (Status.EVENT if sess.done else Status.DONE).text,
            "params": prm.as_dict(), "units": {"t": "s", **units}, "notes": []}
    res = Result(t=t, columns=cols, units=units, events=events, meta=meta)
    res.summary = sess.result()
    res.summary["method"] = sess.method
    res.summary["dt_s"] = sess.dt
    return res

