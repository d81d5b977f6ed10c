"""Recovery devices: what opens each one, the slots the compiled flight opens them by, and what a
rocketeer is told about them.

A device (a parachute or a streamer) opens on an event: the motor's ejection charge (burnout plus
the delay), apogee, an altitude on the way down, a time after launch, or after another device (a
main after its drogue); then after its lag (the time to pull out and open: OpenRocket's deployment
delay).  Devices come from the flags (``parachute_*``, ``drogue_*``) or from a design's Parachute and
Streamer components, whose settings a stored .ork simulation replaces as OpenRocket does.

Devices that share an event and a lag fly as one: their drag areas add.  The flight has
:data:`N_DEV` slots; :func:`plan` orders the devices into them (times first, then apogee,
then altitudes from the highest, then those that follow another) and :func:`fill` writes them into
the flight's parameters.

Two thresholds are warned about (RocketParams fields, documented in docs/rocket-validation.md):

* a landing faster than ``safe_landing_speed_mps`` (6 m/s, about 20 ft/s: the upper end of the
  15-20 ft/s descent rate rocketry guides size a main parachute for): the parachute is too small;
* a parachute opening faster than ``safe_deploy_speed_mps`` (30 m/s, about 100 ft/s: the limit
  dual-deployment practice sets for opening a nylon main; faster, the opening shock tears the
  canopy or strips the shroud lines).  OpenRocket's own stored flights flag a main opening at 23 m/s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...core.errors import InputError

# ---- the flight's device slots: N_DEV slots of DEV_FIELDS entries each (physics.DEV0 on): a slot's
# drag area once open, what opens it (DEV_KIND: one of the K_ kinds; DEV_VALUE: the time, the
# altitude, or the slot it follows) and the lag from that event to the open device
N_DEV = 3
DEV_KIND, DEV_VALUE, DEV_LAG, DEV_CDA, DEV_FIELDS = range(5)
K_NONE, K_TIME, K_APOGEE, K_ALTITUDE, K_AFTER = range(5)
NEVER = 1.0e30

#: what can open a device (the flags' and a design's names; ``launch`` is a time of 0 s)
EVENTS = ("ejection", "apogee", "altitude", "time", "after")


@dataclass(frozen=True)
class Device:
    """One recovery device: its name, kind (parachute or streamer), drag area (m^2) and what opens it.

    ``field`` names the input that set it (a flag, or ``<component>.deploy_...``), for messages."""

    name: str
    kind: str
    cda: float
    event: str
    altitude_m: float = 0.0
    time_s: float = 0.0
    after: str = ""
    lag_s: float = 0.0
    field: str = "recovery"
    diameter_m: float | None = None
    cd: float | None = None


@dataclass(frozen=True)
class Slot:
    """Devices that open together: on one event after one lag (``value``: the time, the altitude, or
    the slot followed)."""

    devices: tuple
    event: str
    value: float
    lag_s: float

    @property
    def cda(self) -> float:
        return sum(d.cda for d in self.devices)

    @property
    def name(self) -> str:
        return " + ".join(d.name for d in self.devices)

    @property
    def parachute(self) -> bool:
        return any(d.kind == "parachute" for d in self.devices)


def flag_devices(prm, delay, designation="") -> list[Device]:
    """The devices the flags give: a parachute, and a drogue (none without a diameter)."""
    out = []
    if prm.drogue_diameter_m is not None:
        ev = prm.drogue_event
        out.append(Device("drogue", "parachute", prm.drogue_cd * math.pi * prm.drogue_diameter_m ** 2 / 4.0, ev,
                          time_s=prm.drogue_time_s or 0.0, lag_s=prm.deploy_lag_s, field="drogue_event",
                          diameter_m=prm.drogue_diameter_m, cd=prm.drogue_cd))
        if ev == "time" and prm.drogue_time_s is None:
            raise InputError("drogue_time_s", None, "a time after launch for a drogue opening at a time")
    if prm.parachute_diameter_m is not None:
        ev = prm.parachute_event
        if ev == "after_drogue" and prm.drogue_diameter_m is None:
            raise InputError("parachute_event", ev, "a drogue to follow (give drogue_diameter_m) or another event")
        if ev == "time" and prm.parachute_time_s is None:
            raise InputError("parachute_time_s", None, "a time after launch for a parachute opening at a time")
        out.append(Device("parachute", "parachute",
                          prm.parachute_cd * math.pi * prm.parachute_diameter_m ** 2 / 4.0,
                          "after" if ev == "after_drogue" else ev, altitude_m=prm.parachute_altitude_m,
                          time_s=prm.parachute_time_s or 0.0, after="drogue", lag_s=prm.deploy_lag_s,
                          field="parachute_diameter_m" if ev == "ejection" else "parachute_event",
                          diameter_m=prm.parachute_diameter_m, cd=prm.parachute_cd))
    for d in out:
        if d.event == "ejection" and delay is None:
            raise InputError(d.field, getattr(prm, d.field), f"no {d.name}: {designation or prm.motor} is plugged "
                             "(no ejection charge), or a parachute opening at apogee, an altitude or a time")
    return out


def design_devices(design, sim=None, extra_lag_s=0.0) -> tuple[list[Device], list[str]]:
    """A design's Parachute and Streamer components as devices, with a stored simulation's own
    event, altitude and delay for each (``sim``: an OrkSimulation), and a note for each not flown."""
    from .design import aero
    from .design.components import Parachute, Streamer

    comps = [c for c in design.rocket.walk() if isinstance(c, (Parachute, Streamer))]
    stored = list(sim.recovery) if sim is not None else []
    if stored and [r.name for r in stored] != [c.name for c in comps]:
        by_name = {r.name: r for r in stored}
        stored = [by_name.get(c.name) for c in comps]
    out, notes = [], []
    for i, c in enumerate(comps):
        r = stored[i] if i < len(stored) else None
        ev, alt, delay = (r.event, r.altitude_m, r.delay_s) if r is not None else \
            (c.deploy_event, c.deploy_altitude_m, c.deploy_delay_s)
        if not (delay >= 0.0 and math.isfinite(delay)):
            raise InputError(f"{c.name}.deploy_delay_s", delay, "a deployment delay of 0 s or more")
        if ev == "never":
            notes.append(f"{c.name} is set never to open: not flown")
            continue
        if ev not in ("ejection", "apogee", "altitude", "launch"):
            notes.append(f"{c.name} opens at {ev.replace('_', ' ')}: this flight has one stage, so it is not flown")
            continue
        if ev == "altitude" and not alt > 0.0:
            raise InputError(f"{c.name}.deploy_altitude_m", alt, "an altitude above the ground (m > 0)")
        cda = aero.parachute_cda(c) if isinstance(c, Parachute) else aero.streamer_cda(c)
        out.append(Device(c.name, c.kind, cda, "time" if ev == "launch" else ev, altitude_m=alt,
                          lag_s=delay + extra_lag_s, field=f"{c.name}.deploy_event",
                          diameter_m=getattr(c, "diameter_m", None),
                          cd=c.cd_value if isinstance(c, Parachute) else None))
    return out, notes


def plan(devices, t_eject, n_slots) -> list[Slot]:
    """The devices grouped by event and lag, in the slots' order (a followed slot before its follower)."""
    groups: dict = {}
    for d in devices:
        if d.event == "ejection":
            key = ("time", t_eject, d.lag_s)
        elif d.event == "time":
            key = ("time", d.time_s, d.lag_s)
        elif d.event == "apogee":
            key = ("apogee", 0.0, d.lag_s)
        elif d.event == "altitude":
            key = ("altitude", d.altitude_m, d.lag_s)
        else:
            key = ("after", d.after, d.lag_s)
        groups.setdefault(key, []).append(d)
    rank = {"time": 0, "apogee": 1, "altitude": 2, "after": 3}
    keys = sorted(groups, key=lambda k: (rank[k[0]], -k[1] if k[0] == "altitude" else
                                         (0.0 if k[0] == "after" else k[1])))
    if len(keys) > n_slots:
        raise InputError("recovery", f"{len(keys)} events", f"at most {n_slots} recovery events (devices that share "
                         "an event and a lag open as one)")
    slots = []
    for k in keys:
        value = k[1]
        if k[0] == "after":
            value = next((i for i, s in enumerate(slots) if any(d.name == k[1] for d in s.devices)), None)
            if value is None:
                raise InputError("parachute_event", "after_drogue", "a device to follow that is flown")
        slots.append(Slot(tuple(groups[k]), k[0], float(value), float(k[2])))
    return slots


def fill(p, slots, dev0: int, n_devices: int) -> None:
    """Write the slots into the flight's parameters: the slots from index ``dev0`` (the DEV_ entries
    above), their number at ``n_devices``."""
    kinds = {"time": K_TIME, "apogee": K_APOGEE, "altitude": K_ALTITUDE, "after": K_AFTER}
    for k in range(N_DEV):
        b = dev0 + k * DEV_FIELDS
        p[b:b + DEV_FIELDS] = 0.0
    for k, s in enumerate(slots):
        b = dev0 + k * DEV_FIELDS
        p[b + DEV_KIND] = kinds[s.event]
        p[b + DEV_VALUE] = s.value
        p[b + DEV_LAG] = s.lag_s
        p[b + DEV_CDA] = s.cda
    p[n_devices] = float(len(slots))


def slots_for(prm, motor, delay):
    """The recovery slots a RocketParams flies with its motor and ejection delay (None: none), as its
    pack fills them, and the notes on the devices."""
    t_eject = motor.burnout_time + delay if delay is not None else NEVER
    notes: list[str] = []
    if prm.parachute_diameter_m is not None or prm.drogue_diameter_m is not None or prm.design is None or prm.classic:
        devices = flag_devices(prm, delay, motor.designation)
    else:
        from .design.flight import design_for

        d = design_for(prm)
        sim = d.simulation(prm.simulation) if prm.simulation is not None else None
        devices, notes = design_devices(d, sim, prm.deploy_lag_s)
        if delay is None:
            for dev in [x for x in devices if x.event == "ejection"]:
                notes.append(f"{dev.name} is not flown: {motor.designation} is plugged (no ejection charge)")
            devices = [x for x in devices if x.event != "ejection"]
    return plan(devices, t_eject, N_DEV), notes


# ---- after the flight ----------------------------------------------------------------------------

def device_figures(res, slots) -> list[dict]:
    """Each slot's opening (time, altitude, speed), its descent rate (the vertical speed when the
    next device opens or at landing) and its drift (the range it travelled under it), or None."""
    opened = []
    for k, s in enumerate(slots):
        e = res.event(f"deploy_{k + 1}")
        opened.append(e)
    land = res.event("landing")
    out = []
    for k, s in enumerate(slots):
        e = opened[k]
        row = {"name": s.name, "event": s.event, "opened": e is not None}
        if e is None:
            out.append(row)
            continue
        later = [o for o in opened if o is not None and o.t > e.t]
        nxt = min(later, key=lambda o: o.t) if later else land
        row.update(time_s=e.t, altitude_m=e.state["z"], speed_mps=math.hypot(e.state["vx"], e.state["vz"]))
        if nxt is not None:
            row.update(descent_mps=-nxt.state["vz"], drift_m=nxt.state["x"] - e.state["x"])
        out.append(row)
    return out


def recovery_warnings(res, prm, slots) -> list[str]:
    """A device that never opened, one opened too fast, a landing too fast."""
    out = []
    if not slots:
        return out
    figs = device_figures(res, slots)
    ap = res.event("apogee")
    land = res.event("landing")
    for s, f in zip(slots, figs, strict=True):
        if not f["opened"]:
            why = " (the flight ended first)" if land is not None else ""
            out.append(f"{s.name} never opened{why}: check its event ({_when(s, slots)})")
            continue
        if s.parachute and f["speed_mps"] > prm.safe_deploy_speed_mps:
            out.append(f"{s.name} opens at {f['speed_mps']:.1f} m/s, above the safe {prm.safe_deploy_speed_mps:g} m/s "
                       "for a nylon parachute: the opening shock may tear it; open it nearer apogee or behind a drogue")
    if land is not None:
        v = math.hypot(land.state["vx"], land.state["vz"])
        last = [s for s, f in zip(slots, figs, strict=True) if f["opened"]]
        if last and v > prm.safe_landing_speed_mps:
            cda = sum(s.cda for s in last)
            need = cda * (v / (0.8 * prm.safe_landing_speed_mps)) ** 2  # terminal speed ~ 1 / sqrt(CdA)
            out.append(f"it lands at {v:.1f} m/s under {' + '.join(s.name for s in last)}, faster than "
                       f"{prm.safe_landing_speed_mps:g} m/s: the recovery is too small (a drag area of about "
                       f"{need:.3g} m^2, a {math.sqrt(4 * need / (0.8 * math.pi)):.2f} m parachute at Cd 0.8, "
                       f"would land at {0.8 * prm.safe_landing_speed_mps:.1f} m/s)")
    del ap
    return out


def altitude_check(res, slots) -> None:
    """Refuse a device set to open at an altitude the flight never reaches (it would open at apogee
    instead, as OpenRocket opens it): only the flight knows its apogee."""
    ap = res.event("apogee")
    if ap is None:
        return
    for s in slots:
        if s.event == "altitude" and s.value >= ap.state["z"]:
            d = s.devices[0]
            field = "parachute_altitude_m" if d.field == "parachute_event" else f"{d.name}.deploy_altitude_m"
            raise InputError(field, s.value, f"an altitude below the flight's apogee of {ap.state['z']:.1f} m (above "
                             "it the device opens at apogee)")


def _when(s: Slot, slots) -> str:
    if s.event == "time":
        return f"at {s.value:.2f} s" + (f" + {s.lag_s:g} s" if s.lag_s else "")
    if s.event == "apogee":
        return "at apogee"
    if s.event == "altitude":
        return f"at {s.value:g} m on the way down"
    return f"after {slots[int(s.value)].name}"


def terminal_speed(mass_kg, cda_m2, rho, g=9.80665) -> float:
    """The closed-form descent rate under a drag area: sqrt(2 m g / (rho CdA))."""
    return float(np.sqrt(2.0 * mass_kg * g / (rho * cda_m2)))
