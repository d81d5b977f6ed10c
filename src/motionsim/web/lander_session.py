"""The lander over a WebSocket: the model steps on the server, the browser draws.

Physics at 100 Hz paced to the wall clock (:class:`motionsim.core.realtime.Pacer`),
state frames at 50 Hz, the latest input wins, the flight pauses while the tab
is hidden or the socket is gone (a dropped session is parked and can be
resumed with its token for ``PARK_SECONDS``).

Protocol (JSON text messages)
    client -> server: ``{"type": "start", "scenario", "body", "difficulty", "seed", "autopilot"}``,
    ``{"type": "input", "vertical": 0..1, "horizontal": -1..1}``, ``{"type": "pause"}``,
    ``{"type": "resume"}``, ``{"type": "autopilot", "on": bool}``, ``{"type": "reattach", "token"}``,
    ``{"type": "abort"}``.
    server -> client: ``{"type": "hello", "options"}``, ``{"type": "started", "token", "info"}``,
    ``{"type": "state", ...}`` 50 times a second, ``{"type": "paused"}``, ``{"type": "verdict",
    "verdict", "history"}``, ``{"type": "error", "field", "msg"}``.
"""

from __future__ import annotations

import asyncio
import inspect
import json
import math
import time
import uuid

from ..core.errors import InputError, MotionsimError
from ..core.realtime import Pacer
from .limits import WS_MAX_MESSAGE_BYTES, RateLimiter

PHYSICS_DT = 0.01
FRAME_DT = 0.02
PARK_SECONDS = 120.0
MAX_PARKED = 200
MAX_SESSIONS = 64
MAX_FLIGHT_S = 1800.0
HISTORY_EVERY = 5         # one history sample every 5 physics steps (20 Hz)

# names the lander model may use for the figures the HUD shows -> the names the browser reads
STATE_KEYS = {
    "altitude_m": ("altitude_m", "altitude", "y", "alt"),
    "vspeed_mps": ("vspeed_mps", "vspeed", "v", "vertical_speed"),
    "range_m": ("range_m", "range", "x"),
    "hspeed_mps": ("hspeed_mps", "hspeed", "u", "horizontal_speed"),
    "fuel_kg": ("fuel_kg", "fuel", "fuel_left_kg"),
    "fuel_frac": ("fuel_frac", "fuel_fraction"),
    "hover_s": ("hover_s", "hover_left_s", "hover_time_s"),
    "mass_kg": ("mass_kg", "mass", "m"),
    "t": ("t_s", "t", "time", "flight_time_s"),
    "throttle_v": ("throttle_v", "vertical", "throttle"),
    "throttle_h": ("throttle_h", "horizontal"),
    "thrust_n": ("thrust_n", "vertical_thrust_n"),
    "max_thrust_n": ("max_thrust_n",),
    "gravity_mps2": ("gravity_mps2", "g"),
    "low_fuel": ("low_fuel",),
}


def _pick(d: dict, names):
    for n in names:
        if n in d and d[n] is not None:
            return d[n]
    return None


def normalise_state(raw: dict) -> dict:
    out = {}
    for key, names in STATE_KEYS.items():
        v = _pick(raw, names)
        if isinstance(v, bool):
            out[key] = v
        elif isinstance(v, (int, float)):
            out[key] = float(v) if math.isfinite(float(v)) else None
    if "fuel_frac" not in out and isinstance(raw.get("fuel_pct"), (int, float)):
        out["fuel_frac"] = float(raw["fuel_pct"]) / 100.0
    for k, v in raw.items():  # anything else the model reports, for the HUD's extras
        if k not in out and isinstance(v, (int, float, str, bool)) and not (isinstance(v, float) and not math.isfinite(v)):
            out.setdefault(k, v)
    return out


def state_map(raw: dict) -> list:
    """(browser name, model name) pairs for a model's state dict: the HUD's figures, then any other scalar."""
    pairs, used = [], set()
    for key, names in STATE_KEYS.items():
        for n in names:
            if n in raw:
                pairs.append((key, n))
                used.add(n)
                break
    taken = {k for k, _ in pairs}
    for k, v in raw.items():
        if k not in used and k not in taken and (v is None or isinstance(v, (int, float, str, bool))):
            pairs.append((k, k))
    return pairs


def _call_with(fn, **kw):
    """Call ``fn`` with those keyword arguments it accepts."""
    try:
        sig = inspect.signature(fn)
    except (TypeError, ValueError):
        return fn(**kw)
    if any(p.kind == p.VAR_KEYWORD for p in sig.parameters.values()):
        return fn(**kw)
    return fn(**{k: v for k, v in kw.items() if k in sig.parameters and v is not None})


class LanderAdapter:
    """A thin wrapper over ``motionsim.models.lander.LanderSession`` (names adapted here only)."""

    def __init__(self, module, scenario=None, body=None, difficulty=None, seed=None):
        self.module = module
        if hasattr(module, "LanderSession"):
            opts = {}
            if body is not None:
                opts["body"] = body
            if difficulty is not None:
                opts["safety"] = DIFFICULTY_SAFETY[difficulty]
            self.session = module.LanderSession(scenario or "fair", seed, **opts)
        else:
            self.session = StepperLander(module, scenario=scenario, body=body, difficulty=difficulty, seed=seed)
        self._autopilot = None
        self.inputs = (0.0, 0.0)
        self._map = None
        self._map_n = 0

    @staticmethod
    def options(module) -> dict:
        opts = {}
        fn = getattr(module, "web_options", None)
        if callable(fn):
            opts.update(fn())
        scen = getattr(module, "SCENARIOS", None)
        if scen and "scenarios" not in opts:
            opts["scenarios"] = list(scen)
        diff = getattr(module, "DIFFICULTIES", None)
        if diff and "difficulties" not in opts:
            opts["difficulties"] = list(diff)
        if "difficulties" not in opts:
            opts["difficulties"] = list(DIFFICULTY_SAFETY)
            opts.setdefault("default_difficulty", "normal")
        if "bodies" not in opts and callable(getattr(module, "bodies", None)):
            opts["bodies"] = list(module.bodies())
        if "bodies" not in opts:
            try:
                from ..data import read_csv

                opts["bodies"] = [r["body"] for r in read_csv("gravity.csv")]
            except Exception:
                opts["bodies"] = ["moon"]
        return opts

    def set_input(self, vertical: float, horizontal: float):
        self.inputs = (vertical, horizontal)
        self.session.set_input(vertical, horizontal)

    def step(self):
        self.session.step()

    @property
    def done(self) -> bool:
        d = getattr(self.session, "done")
        return bool(d() if callable(d) else d)

    def state(self) -> dict:
        if isinstance(self.session, StepperLander):  # already in the browser's names
            return self.session.state()
        raw = self.session.state()
        if self._map is None or len(raw) != self._map_n:
            self._map = state_map(raw)
            self._map_n = len(raw)
        s = {}
        for out_key, raw_key in self._map:
            v = raw.get(raw_key)
            if isinstance(v, float) and not math.isfinite(v):
                v = None
            elif isinstance(v, float):
                v = float(v)
            s[out_key] = v
        if "fuel_frac" not in s and isinstance(raw.get("fuel_pct"), (int, float)):
            s["fuel_frac"] = float(raw["fuel_pct"]) / 100.0
        s.setdefault("throttle_v", self.inputs[0])
        s.setdefault("throttle_h", self.inputs[1])
        return s

    def verdict(self) -> dict:
        for name in ("result", "verdict"):
            fn = getattr(self.session, name, None)
            if fn is not None:
                v = fn() if callable(fn) else fn
                if v is not None:
                    return dict(v) if not hasattr(v, "as_dict") else v.as_dict()
        return {}

    def info(self) -> dict:
        fn = getattr(self.session, "info", None)
        if callable(fn):
            return dict(fn())
        prm = getattr(self.session, "params", None)
        if prm is not None and hasattr(prm, "as_dict"):
            d = prm.as_dict()
            return {k: d.get(k) for k in ("scenario", "seed", "body", "gravity_mps2", "mass_kg", "fuel_kg", "max_thrust_n",
                                          "altitude_m") if k in d}
        return {}

    def record(self):
        """The session's own flight record (replays exactly), if it keeps one."""
        r = getattr(self.session, "record", None)
        return r() if callable(r) else r

    def set_autopilot(self, on: bool) -> bool:
        """Hand the controls to the model's own autopilot if it has one inside its physics; True if so."""
        fn = getattr(self.session, "set_autopilot", None)
        if callable(fn):
            fn(bool(on))
            return True
        fn = getattr(self.session, "set_mode", None)
        if callable(fn):
            fn("autopilot" if on else "manual")
            return True
        return False

    def autopilot_input(self):
        """The model's guidance law for the current state, as (vertical, horizontal)."""
        s = self.session
        for name in ("autopilot_input", "autopilot"):
            fn = getattr(s, name, None)
            if callable(fn):
                return tuple(fn())
        if self._autopilot is None:
            ap = getattr(self.module, "Autopilot", None)
            if ap is not None:
                self._autopilot = _call_with(ap, session=s)
            else:
                fn = getattr(self.module, "autopilot", None)
                if fn is None:
                    raise InputError("autopilot", True, "a lander model with an autopilot")
                self._autopilot = fn
        ap = self._autopilot
        if hasattr(ap, "command"):
            return tuple(ap.command(s.state()))
        if hasattr(ap, "__call__"):
            try:
                return tuple(ap(s))
            except TypeError:
                return tuple(ap(s.state()))
        raise InputError("autopilot", True, "a lander model with an autopilot")


DIFFICULTY_SAFETY = {"easy": 2.0, "normal": 1.3, "hard": 1.0}   # fuel margin of the random start (--safety)


class StepperLander:
    """A session over the lander model's own compiled step (core.realtime.Stepper), for a lander
    module that gives ``make_scenario``, ``MODEL`` and ``flight_summary`` but no ``LanderSession``."""

    def __init__(self, module, scenario=None, body=None, difficulty=None, seed=None):
        from ..core.realtime import Stepper

        self.m = module
        safety = DIFFICULTY_SAFETY.get(difficulty or "normal", 1.3)
        if seed is None:
            import random

            seed = random.randrange(2**31)
        self.prm = module.make_scenario(scenario or "fair", seed=seed, safety=safety, body=body)
        self.stepper = Stepper(module.MODEL, module.MODEL.pack(self.prm, PHYSICS_DT), method="semi-implicit-euler", dt=PHYSICS_DT)
        self.prev = self.stepper.y.copy()
        self._names = [v.name for v in module.MODEL.state_vars]
        self._dry, self._q, self._g, self._fuel0 = self.prm.dry_kg, self.prm.burn_rate, self.prm.gravity_mps2, self.prm.fuel_kg
        self.touch = None
        self.done = False
        self.inputs = (0.0, 0.0)

    def set_input(self, vertical, horizontal):
        p = self.stepper.p
        p[self.m.THR_V] = vertical
        p[self.m.THR_H] = horizontal
        self.inputs = (vertical, horizontal)

    def set_autopilot(self, on: bool):
        self.stepper.p[self.m.AUTO] = 1.0 if on else 0.0

    def step(self):
        if self.done:
            return
        st = self.stepper
        self.prev[:] = st.y
        t0 = st.t
        crossed = st.step()
        if "touchdown" in crossed:
            land = self.prm.land_alt_m
            a0, a1 = self.prev[0], st.y[0]
            f = (a0 - land) / (a0 - a1) if a0 != a1 else 1.0
            y = self.prev + f * (st.y - self.prev)          # the state where the altitude crossed the line
            self.touch = (t0 + f * st.dt, y)
            self.done = True
        elif st.t >= self.prm.t_end_s:
            self.done = True

    def _dict(self, y):
        return {n: float(y[i]) for i, n in enumerate(self._names)}

    def state(self) -> dict:
        st = self.stepper
        y = self.touch[1] if self.touch else st.y
        alt, rng, vs, hs, mass = (float(v) for v in y[:5])
        fuel = max(0.0, mass - self._dry)
        if st.p[self.m.AUTO] > 0:
            uv, uh = self.m.throttles(y, st.p)
        else:
            uv, uh = self.inputs
        hover = fuel / (self._q * mass * self._g) if self._q > 0 else None
        return {"t": self.touch[0] if self.touch else st.t, "altitude_m": alt, "range_m": rng,
                "vspeed_mps": vs, "hspeed_mps": hs, "mass_kg": mass, "fuel_kg": fuel,
                "fuel_frac": fuel / self._fuel0 if self._fuel0 > 0 else 0.0, "hover_s": hover,
                "throttle_v": float(uv), "throttle_h": float(uh), "low_fuel": bool(hover is not None and hover < 10.0)}

    def result(self) -> dict:
        if self.touch:
            return self.m.flight_summary(self.prm, self._dict(self.touch[1]), self.touch[0], touched=True)
        return self.m.flight_summary(self.prm, self._dict(self.stepper.y), self.stepper.t, touched=False)

    def info(self) -> dict:
        return {"scenario": self.prm.scenario, "seed": self.prm.seed, "body": self.prm.body,
                "gravity_mps2": self.prm.gravity_mps2, "mass_kg": self.prm.mass_kg, "fuel_kg": self.prm.fuel_kg,
                "max_thrust_n": self.prm.max_thrust_n, "altitude_m": self.prm.altitude_m}


def clamp(x, lo, hi):
    return lo if x < lo else hi if x > hi else x


class Flight:
    """One flight: a session, its pacer, the latest input and the recorded history."""

    def __init__(self, adapter, autopilot=False, start=None, time_scale=1.0):
        self.adapter = adapter
        self.token = uuid.uuid4().hex
        clock = time.monotonic if time_scale == 1.0 else (lambda: time.monotonic() * time_scale)
        self.pacer = Pacer(PHYSICS_DT, clock=clock, max_catch_up=max(50, int(3 * time_scale * FRAME_DT / PHYSICS_DT)))
        self.pacer.pause()
        self.vertical = 0.0
        self.horizontal = 0.0
        self.steps = 0
        self._native_ap = False
        self.autopilot = bool(autopilot)
        self.history = {k: [] for k in ("t", "altitude_m", "range_m", "vspeed_mps", "hspeed_mps", "fuel_kg",
                                          "throttle_v", "throttle_h")}
        self.frames = []          # replay: (t, altitude, range, throttle_v, throttle_h) at 20 Hz
        self.start = start or {}
        self.parked_at = None
        self.finished = False

    @property
    def autopilot(self):
        return self._autopilot

    @autopilot.setter
    def autopilot(self, on):
        self._autopilot = bool(on)
        self._native_ap = self.adapter.set_autopilot(self._autopilot) and self._autopilot

    def _inputs(self):
        a = self.adapter
        if self._native_ap:
            return
        if self._autopilot:
            v, h = a.autopilot_input()
            a.set_input(clamp(float(v), 0.0, 1.0), clamp(float(h), -1.0, 1.0))
        else:
            a.set_input(self.vertical, self.horizontal)

    def set_input(self, vertical, horizontal):
        self.vertical = clamp(float(vertical), 0.0, 1.0)
        self.horizontal = clamp(float(horizontal), -1.0, 1.0)

    def advance_due(self):
        n = self.pacer.due()
        if n and self.pacer.lag() - n * PHYSICS_DT > PHYSICS_DT / 2:
            n += 1   # to the nearest step of the wall clock, not the last one before it: |sim - wall| <= dt/2
        a = self.adapter
        for _ in range(n):
            if a.done:
                break
            self._inputs()
            a.step()
            self.pacer.advance()
            self.steps += 1
            if self.steps % HISTORY_EVERY == 0 or a.done:
                self.record()
        if self.pacer.sim_time > MAX_FLIGHT_S and not a.done:
            raise InputError("flight_time", self.pacer.sim_time, f"a flight of at most {MAX_FLIGHT_S:g} s")
        return n

    def run_unpaced(self, max_steps: int = int(MAX_FLIGHT_S / PHYSICS_DT)):
        """Fly to the end as fast as the computer allows (previews and tests; no pacing)."""
        a = self.adapter
        while not a.done and self.steps < max_steps:
            self._inputs()
            a.step()
            self.steps += 1
            if self.steps % HISTORY_EVERY == 0 or a.done:
                self.record()
        return a.done

    def history_for_graphs(self, limit: int = 3000) -> dict:
        n = len(self.history["t"])
        if n <= limit:
            return self.history
        idx = [round(i * (n - 1) / (limit - 1)) for i in range(limit)]
        return {k: [col[i] for i in idx] for k, col in self.history.items()}

    def record(self):
        s = self.adapter.state()
        s.setdefault("t", self.pacer.sim_time)
        for k, col in self.history.items():
            v = s.get(k)
            col.append(v if isinstance(v, (int, float)) else None)

    def frame(self) -> dict:
        s = self.adapter.state()
        s.setdefault("t", self.pacer.sim_time)
        s["type"] = "state"
        s["sim_t"] = self.pacer.sim_time
        s["lag_s"] = self.pacer.lag() if self.pacer.paused_at is None else 0.0
        s["wall"] = time.time()
        s["autopilot"] = self.autopilot
        s["steps"] = self.steps
        return s


class LanderHub:
    """Live and parked flights of one app."""

    def __init__(self, module, logbook=None, time_scale=1.0):
        self.module = module
        self.time_scale = float(time_scale)
        self.parked: dict[str, Flight] = {}
        self.live = 0
        self.logbook = logbook
        self.ticks = set()
        self.task = None

    # one ticker for every connection: a wake-up every 20 ms sends all the frames due
    def register(self, tick):
        self.ticks.add(tick)
        if self.task is None or self.task.done():
            self.task = asyncio.get_running_loop().create_task(self._run())

    def unregister(self, tick):
        self.ticks.discard(tick)

    async def _run(self):
        next_frame = time.monotonic()
        while self.ticks:
            ticks = list(self.ticks)
            results = await asyncio.gather(*(t() for t in ticks), return_exceptions=True)
            for t, r in zip(ticks, results):
                if isinstance(r, BaseException):  # a socket gone mid-send: that connection stops ticking
                    self.ticks.discard(t)
            next_frame += FRAME_DT
            delay = next_frame - time.monotonic()
            if delay < -0.1:  # far behind (a stall): resynchronise the frame clock
                next_frame = time.monotonic()
                delay = 0.0
            await asyncio.sleep(delay if delay > 0 else 0)

    def expire(self):
        now = time.monotonic()
        for k in [k for k, f in self.parked.items() if now - f.parked_at > PARK_SECONDS]:
            del self.parked[k]
        while len(self.parked) > MAX_PARKED:
            del self.parked[min(self.parked, key=lambda k: self.parked[k].parked_at)]

    def new_flight(self, msg: dict) -> Flight:
        opts = LanderAdapter.options(self.module)
        scenario = msg.get("scenario")
        body = msg.get("body")
        difficulty = msg.get("difficulty")
        seed = msg.get("seed")
        for name, val, allowed in (("scenario", scenario, opts.get("scenarios")), ("body", body, opts.get("bodies")),
                                   ("difficulty", difficulty, opts.get("difficulties"))):
            if val is not None and (not isinstance(val, str) or (allowed and val not in allowed)):
                raise InputError(name, val, "one of " + ", ".join(map(str, allowed or [])))
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed < 2**63):
            raise InputError("seed", seed, "an integer in [0, 2**63)")
        adapter = LanderAdapter(self.module, scenario=scenario, body=body, difficulty=difficulty, seed=seed)
        return Flight(adapter, autopilot=bool(msg.get("autopilot")), time_scale=self.time_scale,
                      start={"scenario": scenario, "body": body, "difficulty": difficulty, "seed": seed})

    def log(self, flight: Flight, verdict: dict):
        if self.logbook is None:
            return None
        try:
            return self.logbook(flight, verdict)
        except Exception:
            return None


def parse(text) -> dict:
    if not isinstance(text, str) or len(text) > WS_MAX_MESSAGE_BYTES:
        raise InputError("message", f"{len(text) if isinstance(text, str) else '?'} bytes",
                         f"a JSON text message of at most {WS_MAX_MESSAGE_BYTES} bytes")
    try:
        msg = json.loads(text)
    except ValueError:
        raise InputError("message", text[:40], "a JSON object") from None
    if not isinstance(msg, dict) or not isinstance(msg.get("type"), str):
        raise InputError("type", msg if not isinstance(msg, dict) else msg.get("type"), "a JSON object with a 'type'")
    return msg


def _num(msg, key, lo, hi):
    v = msg.get(key, 0.0)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or not lo <= v <= hi:
        raise InputError(key, v, f"a number in [{lo}, {hi}]")
    return float(v)


async def serve_socket(ws, hub: LanderHub):
    """Run one WebSocket connection (FastAPI WebSocket)."""
    from starlette.websockets import WebSocketDisconnect

    await ws.accept()
    if hub.live >= MAX_SESSIONS:
        await ws.send_json({"type": "error", "field": "session", "msg": f"at most {MAX_SESSIONS} flights at once"})
        await ws.close(code=1013)
        return
    hub.live += 1
    limiter = RateLimiter()
    flight: Flight | None = None
    wake = asyncio.Event()
    closed = False
    hidden = False

    async def send(obj):
        await ws.send_text(json.dumps(obj, allow_nan=False, default=float))

    async def error(exc: InputError):
        await send({"type": "error", "field": exc.field, "msg": str(exc)})

    async def receiver():
        nonlocal flight, closed, hidden
        try:
            while True:
                text = await ws.receive_text()
                if not limiter.allow():
                    await send({"type": "error", "field": "rate", "msg": "too many messages: slow down"})
                    await ws.close(code=1008)
                    break
                try:
                    msg = parse(text)
                    kind = msg["type"]
                    if kind == "input":
                        if flight is not None:
                            flight.set_input(_num(msg, "vertical", 0, 1), _num(msg, "horizontal", -1, 1))
                    elif kind == "start":
                        hub.expire()
                        if flight is not None and not flight.finished:
                            flight.finished = True
                        flight = await asyncio.to_thread(hub.new_flight, msg)
                        if not hidden:
                            flight.pacer.resume()
                        await send({"type": "started", "token": flight.token, "info": flight.adapter.info(),
                                    "start": flight.start, "state": flight.frame()})
                    elif kind == "reattach":
                        hub.expire()
                        f = hub.parked.pop(str(msg.get("token")), None)
                        if f is None:
                            raise InputError("token", msg.get("token"), "the token of a flight parked in the last "
                                                                          f"{PARK_SECONDS:g} s")
                        flight = f
                        flight.parked_at = None
                        await send({"type": "started", "token": flight.token, "info": flight.adapter.info(),
                                    "start": flight.start, "state": flight.frame(), "reattached": True})
                        await send({"type": "paused"})
                    elif kind == "pause":
                        hidden = True
                        if flight is not None:
                            flight.pacer.pause()
                            await send({"type": "paused"})
                    elif kind == "resume":
                        hidden = False
                        if flight is not None:
                            flight.pacer.resume()
                            await send({"type": "resumed"})
                    elif kind == "autopilot":
                        if flight is not None:
                            flight.autopilot = bool(msg.get("on"))
                    elif kind == "abort":
                        flight = None
                    elif kind == "ping":
                        await send({"type": "pong", "t": msg.get("t") if isinstance(msg.get("t"), (int, float)) else None})
                    else:
                        raise InputError("type", kind, "one of start, input, pause, resume, autopilot, reattach, abort, ping")
                except InputError as exc:
                    await error(exc)
                wake.set()
        except (WebSocketDisconnect, RuntimeError):
            pass
        finally:
            closed = True
            wake.set()

    async def tick():
        """One frame of this connection, run by the hub's shared 50 Hz ticker."""
        f = flight
        if closed or f is None or f.pacer.paused_at is not None or f.finished:
            return
        try:
            f.advance_due()
        except (MotionsimError, ValueError) as exc:
            f.finished = True
            await send({"type": "error", "field": getattr(exc, "field", "flight"), "msg": str(exc)})
            return
        await send(f.frame())
        if f.adapter.done:
            f.finished = True
            verdict = f.adapter.verdict()
            entry = hub.log(f, verdict)
            await send({"type": "verdict", "verdict": _safe(verdict), "logbook": _safe(entry),
                        "history": _safe(f.history_for_graphs()), "start": f.start})

    async def stepper():
        hub.register(tick)
        try:
            while not closed:
                wake.clear()
                try:
                    await asyncio.wait_for(wake.wait(), 1.0)
                except asyncio.TimeoutError:
                    pass
        finally:
            hub.unregister(tick)

    try:
        await asyncio.gather(receiver(), stepper())
    except asyncio.CancelledError:  # the server or the test client tore the connection down
        pass
    finally:
        hub.live -= 1
        if flight is not None and not flight.finished:  # the socket dropped mid-flight: park it, paused
            flight.pacer.pause()
            flight.parked_at = time.monotonic()
            hub.parked[flight.token] = flight
            hub.expire()


def _safe(obj):
    from .runner import jsonable

    return jsonable(obj)
