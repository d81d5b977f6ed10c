"""OpenRocket's .ork files read into motionsim's rocket design, with their stored simulations.

An .ork is the XML OpenRocket writes (``<openrocket>``: the component tree under ``<rocket>``, the
stored flights under ``<simulations>``), in a zip archive holding ``rocket.ork`` (and decal images),
or plain, or gzipped.  :func:`read_ork` accepts all three and gives an :class:`OrkFile`: the laid-out
:class:`~.components.Rocket`, each stored :class:`OrkSimulation` (its launch conditions, the motors
of its configuration, recovery and staging settings, and OpenRocket's results: the summary figures
and the time series), and the warnings.

Nothing is dropped silently.  Each element is either mapped onto the design, or named in a warning
where the flight is still what OpenRocket flies (appearance, decals, comments, a part placed off the
axis), or refused with one :class:`~motionsim.core.errors.InputError` naming the element by its path in
the file (``rocket/Sustainer/Body tube/overridecd``) where motionsim would fly something else.  A few
settings are read and deliberately not kept because an axisymmetric flight does not depend on them:
the ids, the angular positions of parts around the axis (``angleoffset``, ``radialdirection``,
``rotation``), the kind of a mass component (altimeter, payload...), a parachute's drogue flag and
OpenRocket's document material list (``docprefs``).

The file is untrusted: at most :data:`MAX_BYTES` of XML (archive sizes checked before reading), no
DTD or entity declaration accepted (no entity expansion can happen), no path taken from the file
(decals are never opened).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from xml.etree import ElementTree as ET

import numpy as np

from ....core.errors import InputError
from .components import Rocket
from .layout import layout
from .ork_tree import check_autos, cluster_count, read_rocket, resolve_pods
from .ork_xml import DEPLOY, IGNITION, MAX_BYTES, SEPARATION, Fields, Reader, events, parse_xml, read_source, unpack

__all__ = ["MAX_BYTES", "OrkBranch", "OrkConditions", "OrkEvent", "OrkFile", "OrkMotor", "OrkRecovery",
           "OrkSeparation", "OrkSimulation", "parse_xml", "read_ork"]

# ---- what a read gives ----------------------------------------------------------------------

@dataclass
class OrkMotor:
    """The motor a configuration puts in one motor mount, as the file names it."""

    mount: str                 # the mount's path in the file
    stage: int                 # the stage holding the mount (0: the sustainer)
    manufacturer: str
    designation: str           # without the delay: "C6"
    digest: str                # OpenRocket's digest of the thrust curve
    delay_s: float | None      # ejection delay; None: plugged ("none")
    diameter_m: float
    length_m: float
    motor_type: str            # single-use, reload, hybrid (as the file says)
    ignition_event: str        # automatic, launch, ejection_charge, burnout, never
    ignition_delay_s: float
    cluster: str = "single"    # the mount's cluster configuration
    count: int = 1             # motors in the cluster

    @property
    def name(self) -> str:
        """Manufacturer, designation and delay: ``Estes C6-7`` (``-P`` plugged)."""
        d = "P" if self.delay_s is None else f"{self.delay_s:g}"
        return f"{self.manufacturer} {self.designation}-{d}"


@dataclass
class OrkRecovery:
    """When a recovery device opens in a configuration."""

    path: str
    name: str
    kind: str                  # parachute or streamer
    event: str                 # ejection, apogee, altitude, launch, never, lower_stage_separation, ...
    altitude_m: float
    delay_s: float


@dataclass
class OrkSeparation:
    """When a stage (below the sustainer) separates in a configuration."""

    path: str
    name: str
    stage: int
    event: str                 # upper_ignition, ignition, burnout, ejection, launch, never
    altitude_m: float
    delay_s: float


@dataclass
class OrkConditions:
    """A stored simulation's launch conditions (angles in degrees, as OpenRocket shows them; the file
    keeps the wind's direction in radians, converted here)."""

    rod_length_m: float = 1.0
    rod_angle_deg: float = 0.0           # from vertical
    rod_direction_deg: float = 90.0      # azimuth the rod leans toward
    launch_into_wind: bool = False
    wind_model: str = "average"          # average or multilevel
    wind_speed_mps: float = 0.0          # average wind
    wind_direction_deg: float = 90.0     # direction the wind blows from
    wind_turbulence: float = 0.1         # turbulence intensity (standard deviation / average)
    wind_sd_mps: float | None = None
    wind_levels: list = field(default_factory=list)   # multilevel: (altitude m, speed m/s, direction deg, sd m/s)
    wind_levels_ref: str = "msl"         # the levels' altitudes: above sea level (msl) or the site (agl)
    site_altitude_m: float = 0.0
    latitude_deg: float = 28.61
    longitude_deg: float = -80.6
    geodetic: str = "flat"
    isa: bool = True
    temperature_k: float | None = None   # with isa False: the site's temperature and pressure
    pressure_pa: float | None = None
    humidity: float | None = None
    time_step_s: float = 0.05
    max_time_s: float | None = None
    stepper: str | None = None


@dataclass
class OrkEvent:
    time_s: float
    kind: str
    source: str = ""           # the component's path (or its id when unknown)


@dataclass
class OrkBranch:
    """One branch of stored flight data (a stage's flight): columns by OpenRocket's names."""

    name: str
    data: dict
    events: list
    attrs: dict = field(default_factory=dict)


@dataclass
class OrkSimulation:
    """A stored simulation: its settings, and OpenRocket's results (``summary``: the flightdata
    attributes, ``maxaltitude`` and so on; ``data``: the first branch's time series)."""

    name: str
    number: int                # 1-based, in the file's order
    conditions: OrkConditions
    motors: list
    recovery: list
    separations: list
    config_id: str = ""
    config_name: str = ""
    active_stages: list = field(default_factory=list)
    status: str = ""
    simulator: str = ""
    calculator: str = ""
    summary: dict = field(default_factory=dict)
    branches: list = field(default_factory=list)
    notes: list = field(default_factory=list)   # OpenRocket's own warnings stored with the flight

    @property
    def data(self) -> dict:
        return self.branches[0].data if self.branches else {}


@dataclass
class OrkFile:
    rocket: Rocket
    simulations: list
    warnings: list
    version: str = ""
    creator: str = ""

    def simulation(self, key) -> OrkSimulation:
        """A simulation by its 1-based number or its name (case and spaces do not matter)."""
        names = ", ".join(f"{s.number}: {s.name}" for s in self.simulations) or "none stored"
        if isinstance(key, int) or (isinstance(key, str) and key.strip().isdigit()):
            n = int(key)
            if 1 <= n <= len(self.simulations):
                return self.simulations[n - 1]
        else:
            k = " ".join(str(key).lower().split())
            for s in self.simulations:
                if " ".join(s.name.lower().split()) == k:
                    return s
        raise InputError("simulation", key, f"a stored simulation's number or name ({names})")



# ---- simulations ------------------------------------------------------------------------------

def _conditions(cel: ET.Element, path: str, r: Reader) -> tuple[OrkConditions, str]:
    c = OrkConditions()
    f = Fields(cel, path, r)
    cid = f.text("configid", "")
    c.rod_length_m = f.num("launchrodlength", c.rod_length_m)
    c.launch_into_wind = f.flag("launchintowind", False)
    c.rod_angle_deg = f.num("launchrodangle", c.rod_angle_deg)
    c.rod_direction_deg = f.num("launchroddirection", c.rod_direction_deg)
    c.wind_speed_mps = f.num("windaverage", c.wind_speed_mps)
    c.wind_turbulence = f.num("windturbulence", c.wind_turbulence)
    wd = f.num("winddirection", None)
    if wd is not None:
        c.wind_direction_deg = math.degrees(wd)
    c.wind_model = f.text("windmodeltype", "average").lower()
    for w in cel.findall("wind"):
        model = (w.get("model") or "").lower()
        if model == "average":
            sp = w.findtext("speed")
            if sp is not None:
                c.wind_speed_mps = r.number(sp.strip(), f"{path}/wind/speed")
            d = w.findtext("direction")
            if d is not None:
                c.wind_direction_deg = math.degrees(r.number(d.strip(), f"{path}/wind/direction"))
            sd = w.findtext("standarddeviation")
            if sd is not None:
                c.wind_sd_mps = r.number(sd.strip(), f"{path}/wind/standarddeviation")
            ti = w.findtext("turbulenceintensity")
            if ti is not None:
                c.wind_turbulence = r.number(ti.strip(), f"{path}/wind/turbulenceintensity")
        elif model == "multilevel":
            c.wind_levels_ref = (w.get("altituderef") or "msl").lower()
            for lv in w.findall("windlevel"):
                wp = f"{path}/wind/windlevel"
                c.wind_levels.append((r.number(lv.get("altitude"), wp + "/@altitude"),
                                      r.number(lv.get("speed"), wp + "/@speed"),
                                      math.degrees(r.number(lv.get("direction", "0"), wp + "/@direction")),
                                      r.number(lv.get("standarddeviation", "0"), wp + "/@standarddeviation")))
        else:
            r.warn(f"{path}/wind: wind model {model!r} not read (the average wind is used)")
    f.used.add("wind")
    if c.wind_sd_mps is None:
        c.wind_sd_mps = c.wind_turbulence * c.wind_speed_mps
    elif c.wind_speed_mps > 0 and not f.has("windturbulence"):
        c.wind_turbulence = c.wind_sd_mps / c.wind_speed_mps
    c.site_altitude_m = f.num("launchaltitude", c.site_altitude_m)
    c.latitude_deg = f.num("launchlatitude", c.latitude_deg)
    c.longitude_deg = f.num("launchlongitude", c.longitude_deg)
    c.geodetic = f.text("geodeticmethod", "flat").lower()
    at = f.node("atmosphere")
    if at is not None:
        model = (at.get("model") or "isa").lower()
        c.isa = model != "extendedisa"
        if not c.isa:
            t = at.findtext("basetemperature")
            p = at.findtext("basepressure")
            c.temperature_k = r.number(t.strip(), f"{path}/atmosphere/basetemperature") if t else None
            c.pressure_pa = r.number(p.strip(), f"{path}/atmosphere/basepressure") if p else None
            if c.temperature_k is None or c.pressure_pa is None:
                raise InputError(f"{path}/atmosphere", model, "a temperature and a pressure with a non-ISA atmosphere")
        h = at.findtext("baserelativehumidity")
        if h:
            c.humidity = r.number(h.strip(), f"{path}/atmosphere/baserelativehumidity")
    c.time_step_s = f.num("timestep", c.time_step_s)
    c.max_time_s = f.num("maxtime", None)
    c.stepper = f.text("simulationsteppermethod", None)
    f.done()
    return c, cid


def _flightdata(fd: ET.Element, path: str, r: Reader, sim: OrkSimulation):
    for k, v in fd.attrib.items():
        try:
            sim.summary[k] = float(v)
        except ValueError:
            r.warn(f"{path}/@{k}: stored figure {v!r} is not a number (left out)")
    for ch in fd:
        if ch.tag == "warning":
            sim.notes.append(" ".join((ch.text or "").split()))
        elif ch.tag == "databranch":
            b = _branch(ch, f"{path}/databranch", r)
            if b is not None:
                sim.branches.append(b)
        else:
            r.warn(f"{path}/{ch.tag}: stored element not read")


def _branch(el: ET.Element, path: str, r: Reader) -> OrkBranch | None:
    cols = [c.strip() for c in (el.get("types") or "").split(",")]
    name = el.get("name", "")
    attrs = {}
    for k, v in el.attrib.items():
        if k in ("name", "types"):
            continue
        try:
            attrs[k] = float(v)
        except ValueError:
            attrs[k] = v
    events, rows = [], []
    for ch in el:
        if ch.tag == "datapoint":
            rows.append((ch.text or "").strip())
        elif ch.tag == "event":
            src = ch.get("source", "")
            try:
                t = float(ch.get("time", "nan"))
            except ValueError:
                t = math.nan
            events.append(OrkEvent(t, ch.get("type", ""), r.ids.get(src, src)))
    if not cols or cols == [""]:
        r.warn(f"{path}[{name}]: stored data without column names (left out)")
        return None
    try:
        flat = np.array(",".join(rows).split(","), dtype=float) if rows else np.zeros(0)
        arr = flat.reshape(len(rows), len(cols)) if rows else np.zeros((0, len(cols)))
    except ValueError:
        r.warn(f"{path}[{name}]: stored data points do not match the {len(cols)} columns (left out)")
        return None
    data = {c: arr[:, i].copy() for i, c in enumerate(cols)}
    return OrkBranch(name, data, events, attrs)


def _sim_settings(sim: OrkSimulation, r: Reader, configs: dict):
    cid = sim.config_id
    if cid and configs and cid not in configs:
        r.warn(f"simulations/{sim.name}/conditions/configid: configuration {cid!r} is not among the rocket's")
    info = configs.get(cid, {})
    sim.config_name = info.get("name", "")
    sim.active_stages = list(info.get("stages", []))
    for path, stage_no, comp, mm in r.mounts:
        motor = None
        for m in mm.findall("motor"):
            if m.get("configid") == cid:
                motor = m
        if motor is None:
            continue
        ev, dl = mm.findtext("ignitionevent"), mm.findtext("ignitiondelay")
        for ic in mm.findall("ignitionconfiguration"):
            if ic.get("configid") == cid:
                ev, dl = ic.findtext("ignitionevent") or ev, ic.findtext("ignitiondelay") or dl
        mp = f"{path}/motormount/motor"
        delay = (motor.findtext("delay") or "none").strip()
        cl = getattr(comp, "cluster", "single")
        sim.motors.append(OrkMotor(
            mount=path, stage=stage_no, manufacturer=(motor.findtext("manufacturer") or "").strip(),
            designation=(motor.findtext("designation") or "").strip(), digest=(motor.findtext("digest") or "").strip(),
            delay_s=None if delay.lower() == "none" else r.number(delay, mp + "/delay"),
            diameter_m=r.number((motor.findtext("diameter") or "nan").strip(), mp + "/diameter"),
            length_m=r.number((motor.findtext("length") or "nan").strip(), mp + "/length"),
            motor_type=(motor.findtext("type") or "").strip(),
            ignition_event=events(ev or "automatic", IGNITION, "ignition event", f"{path}/motormount/ignitionevent"),
            ignition_delay_s=r.number((dl or "0").strip(), f"{path}/motormount/ignitiondelay"),
            cluster=cl, count=cluster_count(cl) if cl != "single" else 1))
    for path, comp, el in r.recovery:
        ev, alt, dl = comp.deploy_event, comp.deploy_altitude_m, comp.deploy_delay_s
        for dc in el.findall("deploymentconfiguration"):
            if dc.get("configid") == cid:
                w = f"{path}/deploymentconfiguration"
                ev = events(dc.findtext("deployevent") or "ejection", DEPLOY, "deployment event", w + "/deployevent")
                alt = r.number((dc.findtext("deployaltitude") or str(alt)).strip(), w + "/deployaltitude")
                dl = r.number((dc.findtext("deploydelay") or str(dl)).strip(), w + "/deploydelay")
        sim.recovery.append(OrkRecovery(path, comp.name, comp.kind, ev, alt, dl))
    for path, number, stage, el in r.stages:
        if number == 0:
            continue
        ev, alt, dl = stage.separation_event, stage.separation_altitude_m, stage.separation_delay_s
        for sc in el.findall("separationconfiguration"):
            if sc.get("configid") == cid:
                w = f"{path}/separationconfiguration"
                ev = events(sc.findtext("separationevent") or "upperignition", SEPARATION, "separation event",
                             w + "/separationevent")
                alt = r.number((sc.findtext("separationaltitude") or str(alt)).strip(), w + "/separationaltitude")
                dl = r.number((sc.findtext("separationdelay") or str(dl)).strip(), w + "/separationdelay")
        sim.separations.append(OrkSeparation(path, stage.name, number, ev, alt, dl))


def _read_simulations(sel: ET.Element | None, r: Reader, configs: dict) -> list[OrkSimulation]:
    out = []
    if sel is None:
        return out
    for n, s in enumerate(sel.findall("simulation"), start=1):
        name = (s.findtext("name") or f"Simulation {n}").strip()
        path = f"simulations/{name}"
        cel = s.find("conditions")
        if cel is None:
            raise InputError(f"{path}/conditions", None, "a <conditions> element in each simulation")
        cond, cid = _conditions(cel, f"{path}/conditions", r)
        sim = OrkSimulation(name=name, number=n, conditions=cond, motors=[], recovery=[], separations=[],
                            config_id=cid, status=s.get("status", ""), simulator=(s.findtext("simulator") or "").strip(),
                            calculator=(s.findtext("calculator") or "").strip())
        for ch in s:
            if ch.tag in ("name", "simulator", "calculator", "conditions", "flightdata"):
                continue
            if ch.tag in ("listener", "extension", "simulationextension"):
                r.warn(f"{path}/{ch.tag}: simulation extension {(ch.text or ch.get('extensionid', '')).strip()!r} "
                       "is not run by motionsim")
            elif ch.tag in ("plotappearance", "plotconfiguration"):
                continue
            else:
                r.warn(f"{path}/{ch.tag}: simulation setting not read")
        fd = s.find("flightdata")
        if fd is not None:
            _flightdata(fd, f"{path}/flightdata", r, sim)
        _sim_settings(sim, r, configs)
        out.append(sim)
    return out


# ---- the reader -------------------------------------------------------------------------------

def read_ork(path_or_bytes, name: str | None = None) -> OrkFile:
    """Read an OpenRocket design (zip, plain or gzipped XML) with its stored simulations.

    ``name`` labels the file in messages (an upload's file name); a path's own name otherwise."""
    data, label = read_source(path_or_bytes, name)
    xml = unpack(data, label)
    root = parse_xml(xml, label)
    if root.tag != "openrocket":
        raise InputError("design", label, f"an OpenRocket document (<openrocket>; this one starts <{root.tag}>)")
    r = Reader(label)
    try:
        rel = root.find("rocket")
        if rel is None:
            raise InputError("rocket", None, "a <rocket> element (the file holds no rocket)")
        rocket, configs = read_rocket(rel, r)
        r.rocket_ref = rocket
        layout(rocket)
        resolve_pods(r)
        check_autos(r)
        sims = _read_simulations(root.find("simulations"), r, configs)
    except InputError as e:
        where = f"{label}: {e.where}" if e.where else label
        raise InputError(e.field, e.value, e.accepted, where=where) from None
    for ch in root:
        if ch.tag in ("rocket", "simulations", "docprefs"):
            continue
        if ch.tag == "photostudio":
            if len(ch) or (ch.text or "").strip():
                r.warn("photostudio: OpenRocket's photo settings are not used (looks only)")
            continue
        r.warn(f"{ch.tag}: document element not read")
    return OrkFile(rocket=rocket, simulations=sims, warnings=r.warnings, version=root.get("version", ""),
                   creator=root.get("creator", ""))
