"""The lander over a WebSocket: the model steps on the server, the browser draws.

Physics at 100 Hz paced to the wall clock (:class:`motionsim.core.realtime.Pacer`),
state frames at 50 Hz, the latest input wins, the flight pauses while the tab
is hidden or the socket is gone (a dropped session is parked and can be
resumed with its token for ``PARK_SECONDS``).

Protocol (JSON text messages)
    client -> server: ``{"type": "start", "scenario", "body", "difficulty", "seed", "autopilot", "hold"}``
    (``hold``: the flight waits, paused, for a ``resume``: the page's ready screen and countdown; a fair
    or classic start without a seed gets a random one, sent back in ``started.start``),
    ``{"type": "input", "vertical": 0..1, "horizontal": -1..1}``, ``{"type": "pause"}``,
    ``{"type": "resume"}``, ``{"type": "autopilot", "on": bool}``, ``{"type": "assist", "on": bool, "vs_cmd"}``,
    ``{"type": "reattach", "token"}``,
    ``{"type": "abort"}`` (ends the flight: an "aborted" verdict).
    server -> client: ``{"type": "hello", "options"}``, ``{"type": "started", "token", "info"}``,
    ``{"type": "state", ...}`` 50 times a second, ``{"type": "paused"}``, ``{"type": "verdict",
    "verdict", "history"}``, ``{"type": "error", "field", "msg"}``.
"""

from __future__ import annotations

import asyncio
import json
import math
import secrets
import time
import uuid

from ..core.errors import InputError, MotionsimError
from ..core.realtime import Pacer
from ..models.lander.terrain import profile, terrain_height
from .limits import WS_MAX_MESSAGE_BYTES, RateLimiter

PHYSICS_DT = 0.01
FRAME_DT = 0.02
PARK_SECONDS = 120.0
MAX_PARKED = 200
MAX_SESSIONS = 64
MAX_FLIGHT_S = 1800.0
HISTORY_EVERY = 5         # one history sample every 5 physics steps (20 Hz)

#: the session's figures the graphs after a flight show (with its clock ``t_s`` as the history's ``t``)
HISTORY_KEYS = ("altitude_m", "range_m", "vspeed_mps", "hspeed_mps", "fuel_kg", "throttle_v", "throttle_h")
INFO_KEYS = ("scenario", "seed", "body", "gravity_mps2", "mass_kg", "fuel_kg", "max_thrust_n", "altitude_m")


class LanderAdapter:
    """One web flight of the program's live session (``Program.session``), started from a socket's choices.

    The session class gives ``choices()`` (scenarios, bodies, difficulties: difficulty -> the start's
    fuel safety factor); the frames sent to the browser are the session's own ``state()``.
    """

    def __init__(self, session_cls, scenario=None, body=None, difficulty=None, seed=None):
        opts = {}
        if body is not None:
            opts["body"] = body
        if difficulty is not None:
            opts["safety"] = session_cls.choices()["difficulties"][difficulty]
        self.session = session_cls(scenario or "fair", seed, terrain=True, **opts)   # the web's world has hills

    @staticmethod
    def options(session_cls) -> dict:
        c = session_cls.choices()
        return {**c, "difficulties": list(c["difficulties"])}

    def set_input(self, vertical: float, horizontal: float):
        self.session.set_input(vertical, horizontal)

    def step(self):
        self.session.step()

    @property
    def done(self) -> bool:
        return bool(self.session.done)

    def state(self) -> dict:
        s = self.session.state()
        s["ground_m"] = float(terrain_height(s["range_m"]))   # the ground under the LEM (height above it on the HUD)
        return s

    def verdict(self) -> dict:
        return dict(self.session.result())

    def info(self) -> dict:
        """The start's figures and the ground the page draws (sampled from the physics' own terrain)."""
        prm = self.session.params
        out = {k: getattr(prm, k) for k in INFO_KEYS}
        out.update(range_m=prm.range_m, vspeed_mps=prm.vspeed_mps, hspeed_mps=prm.hspeed_mps, land_alt_m=prm.land_alt_m,
                   terrain=ground_profile())
        return out

    def record(self):
        """The session's own flight record (replays exactly)."""
        return self.session.record

    def abort(self):
        self.session.abort()

    def set_assist(self, on: bool, vs_cmd: float | None = None):
        """The descent-rate hold on (holding ``vs_cmd`` m/s, up positive) or off."""
        self.session.set_mode("assist" if on else "manual", vs_cmd=vs_cmd)

    def set_autopilot(self, on: bool):
        """Hand the controls to the model's autopilot (its guidance law, inside its physics), or take them back."""
        self.session.set_mode("autopilot" if on else "manual")


def ground_profile() -> dict:
    """The ground sampled for drawing: every 4 m within 3 km of the base, every 40 m out to 24 km."""
    near, far_l, far_r = profile(-3000.0, 3000.0, 4.0), profile(-24000.0, -3040.0, 40.0), profile(3040.0, 24000.0, 40.0)
    return {**near, "x": far_l["x"] + near["x"] + far_r["x"], "h": far_l["h"] + near["h"] + far_r["h"]}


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
        self.autopilot = bool(autopilot)
        self.history = {k: [] for k in ("t", *HISTORY_KEYS)}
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
        self.adapter.set_autopilot(self._autopilot)

    def _inputs(self):
        if not self._autopilot:
            self.adapter.set_input(self.vertical, self.horizontal)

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
        self.history["t"].append(s["t_s"])
        for k in HISTORY_KEYS:
            self.history[k].append(s[k])

    def frame(self) -> dict:
        s = self.adapter.state()
        s["type"] = "state"
        s["sim_t"] = self.pacer.sim_time
        s["lag_s"] = self.pacer.lag() if self.pacer.paused_at is None else 0.0
        s["wall"] = time.time()
        s["autopilot"] = self.autopilot
        s["steps"] = self.steps
        return s


class LanderHub:
    """Live and parked flights of one app."""

    def __init__(self, program, logbook=None, time_scale=1.0):
        self.session_cls = program.session
        self.keys = program.keys() if program.keys else []   # the key map the page shows and obeys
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
        opts = LanderAdapter.options(self.session_cls)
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
        if seed is None and (scenario or "fair") in ("fair", "classic"):
            seed = secrets.randbelow(2**31)   # a random start, named so that it can be flown again
        adapter = LanderAdapter(self.session_cls, scenario=scenario, body=body, difficulty=difficulty, seed=seed)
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
    except RecursionError:   # (nested deeper than Python's JSON reader goes)
        exc = Unreadable("message", text[:40], "a JSON object nested a few levels at most")
        exc.code = 1007
        raise exc from None
    if not isinstance(msg, dict) or not isinstance(msg.get("type"), str):
        raise InputError("type", msg if not isinstance(msg, dict) else msg.get("type"), "a JSON object with a 'type'")
    return msg


class Unreadable(InputError):
    """A message the socket cannot take at all (binary, nested past reading): an error, then the close."""

    code = 1003


def _num(msg, key, lo, hi):
    v = msg.get(key, 0.0)
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or not lo <= v <= hi:
        raise InputError(key, v, f"a number in [{lo}, {hi}]")
    return float(v)


class _Connection:
    """One WebSocket connection: its flight, the messages it receives and the frames it sends."""

    def __init__(self, ws, hub: LanderHub):
        self.ws = ws
        self.hub = hub
        self.limiter = RateLimiter()
        self.flight: Flight | None = None
        self.wake = asyncio.Event()
        self.closed = False
        self.hidden = False

    async def send(self, obj):
        await self.ws.send_text(json.dumps(obj, allow_nan=False, default=float))

    async def error(self, exc: InputError):
        await self.send({"type": "error", "field": exc.field, "msg": str(exc)})

    async def handle(self, msg: dict):
        """Act on one parsed client message."""
        kind = msg["type"]
        flight = self.flight
        if kind == "input":
            if flight is not None:
                flight.set_input(_num(msg, "vertical", 0, 1), _num(msg, "horizontal", -1, 1))
        elif kind == "start":
            await self.start(msg)
        elif kind == "reattach":
            await self.reattach(msg)
        elif kind == "pause":
            self.hidden = True
            if flight is not None:
                flight.pacer.pause()
                await self.send({"type": "paused"})
        elif kind == "resume":
            self.hidden = False
            if flight is not None:
                flight.pacer.resume()
                await self.send({"type": "resumed"})
        elif kind == "autopilot":
            if flight is not None:
                flight.autopilot = bool(msg.get("on"))
        elif kind == "assist":   # the descent-rate hold: the engine holds vs_cmd (m/s, up positive)
            if flight is not None:
                flight.adapter.set_assist(bool(msg.get("on")), _num(msg, "vs_cmd", -200, 20) if "vs_cmd" in msg else None)
        elif kind == "abort":   # the flight ends where it is, with an "aborted" verdict
            if flight is not None and not flight.finished:
                flight.adapter.abort()
                await self.finish(flight)
        elif kind == "ping":
            await self.send({"type": "pong", "t": msg.get("t") if isinstance(msg.get("t"), (int, float)) else None})
        else:
            raise InputError("type", kind, "one of start, input, pause, resume, autopilot, assist, reattach, abort, ping")

    async def start(self, msg: dict):
        self.hub.expire()
        if self.flight is not None and not self.flight.finished:
            self.flight.finished = True
        flight = self.flight = await asyncio.to_thread(self.hub.new_flight, msg)
        if not self.hidden and not msg.get("hold"):   # hold: the clock waits for a "resume" (the page's countdown)
            flight.pacer.resume()
        await self.send({"type": "started", "token": flight.token, "info": flight.adapter.info(),
                         "start": flight.start, "state": flight.frame()})

    async def reattach(self, msg: dict):
        self.hub.expire()
        f = self.hub.parked.pop(str(msg.get("token")), None)
        if f is None:
            raise InputError("token", msg.get("token"), "the token of a flight parked in the last "
                                                          f"{PARK_SECONDS:g} s")
        self.flight = flight = f
        flight.parked_at = None
        await self.send({"type": "started", "token": flight.token, "info": flight.adapter.info(),
                         "start": flight.start, "state": flight.frame(), "reattached": True})
        await self.send({"type": "paused"})

    async def receiver(self):
        from starlette.websockets import WebSocketDisconnect

        try:
            while True:
                got = await self.ws.receive()
                if got.get("type") == "websocket.disconnect":
                    break
                text = got.get("text")
                if not self.limiter.allow():
                    await self.send({"type": "error", "field": "rate", "msg": "too many messages: slow down"})
                    await self.ws.close(code=1008)
                    break
                try:
                    if text is None:
                        raise Unreadable("message", "a binary frame", "JSON text messages only")
                    await self.handle(parse(text))
                except Unreadable as exc:   # an error message and a proper close; the flight is parked
                    await self.error(exc)
                    await self.ws.close(code=exc.code, reason=str(exc)[:120])
                    break
                except InputError as exc:
                    await self.error(exc)
                self.wake.set()
        except (WebSocketDisconnect, RuntimeError):
            pass
        finally:
            self.closed = True
            self.wake.set()

    async def tick(self):
        """One frame of this connection, run by the hub's shared 50 Hz ticker."""
        f = self.flight
        if self.closed or f is None or f.pacer.paused_at is not None or f.finished:
            return
        try:
            f.advance_due()
        except (MotionsimError, ValueError) as exc:
            f.finished = True
            await self.send({"type": "error", "field": getattr(exc, "field", "flight"), "msg": str(exc)})
            return
        await self.send(f.frame())
        if f.adapter.done:
            await self.finish(f)

    async def finish(self, f: Flight):
        """The flight is over: log it and send the verdict."""
        f.finished = True
        verdict = f.adapter.verdict()
        entry = self.hub.log(f, verdict)
        await self.send({"type": "verdict", "verdict": _safe(verdict), "logbook": _safe(entry),
                         "history": _safe(f.history_for_graphs()), "start": f.start,
                         "labels": figure_labels(verdict)})

    async def stepper(self):
        self.hub.register(self.tick)
        try:
            while not self.closed:
                self.wake.clear()
                try:
                    await asyncio.wait_for(self.wake.wait(), 1.0)
                except asyncio.TimeoutError:
                    pass
        finally:
            self.hub.unregister(self.tick)

    def park(self):
        """The socket dropped mid-flight: park the flight, paused, for a reattach."""
        flight = self.flight
        if flight is not None and not flight.finished:
            flight.pacer.pause()
            flight.parked_at = time.monotonic()
            self.hub.parked[flight.token] = flight
            self.hub.expire()


async def serve_socket(ws, hub: LanderHub):
    """Run one WebSocket connection (FastAPI WebSocket)."""
    await ws.accept()
    if hub.live >= MAX_SESSIONS:
        await ws.send_json({"type": "error", "field": "session", "msg": f"at most {MAX_SESSIONS} flights at once"})
        await ws.close(code=1013)
        return
    hub.live += 1
    conn = _Connection(ws, hub)
    try:
        await asyncio.gather(conn.receiver(), conn.stepper())
    except asyncio.CancelledError:  # the server or the test client tore the connection down
        pass
    finally:
        hub.live -= 1
        conn.park()


def figure_labels(*rows) -> dict:
    """The words for the keys of some figure rows (a verdict, logbook rows): core/labels.py's."""
    from ..core.labels import figure_label

    return {k: figure_label(k) for r in rows for k in r}


def _safe(obj):
    from .runner import jsonable

    return jsonable(obj)
