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

import gzip
import io
import math
import os
import re
import zipfile
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from xml.etree import ElementTree as ET
from xml.parsers import expat

import numpy as np

from ....core.errors import InputError
from .components import (
    BodyTube, FinSet, InnerTube, LaunchLug, MassComponent, NoseCone, Parachute, PodSet, RailButton, Ring, Rocket,
    ShockCord, Stage, Streamer, Transition, TubeFinSet,
)
from .layout import aft_radius, fore_radius, layout
from .materials import Material

#: the largest XML accepted (bytes, uncompressed) and the largest file read
MAX_BYTES = 20 * 1024 * 1024

_REQUIRED = object()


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


# ---- bytes to XML, safely -------------------------------------------------------------------

def _read_source(src, name):
    if isinstance(src, (bytes, bytearray, memoryview)):
        data = bytes(src)
        return data, name or "design"
    if isinstance(src, str) and src.lstrip().startswith("<"):
        return src.encode("utf-8"), name or "design"
    if isinstance(src, (str, os.PathLike)):
        p = Path(src)
        label = name or p.name
        try:
            size = p.stat().st_size
            if size > MAX_BYTES:
                raise InputError("design", label, f"a file of at most {MAX_BYTES // 2**20} MB (it has {size} bytes)")
            with open(p, "rb") as fh:
                return fh.read(MAX_BYTES + 1), label
        except OSError as e:
            raise InputError("design", str(src), f"a readable .ork file ({e.strerror or e})") from None
    raise InputError("design", type(src).__name__, "a path, bytes or XML text")


def _too_big(label):
    return InputError("design", label, f"at most {MAX_BYTES // 2**20} MB of XML once uncompressed")


def _unpack(data: bytes, label: str) -> bytes:
    """The XML inside: from a zip archive's rocket.ork, a gzip stream, or the bytes themselves."""
    if len(data) > MAX_BYTES:
        raise _too_big(label)
    if data[:4] == b"PK\x03\x04" or data[:4] == b"PK\x05\x06":
        try:
            with zipfile.ZipFile(io.BytesIO(data)) as zf:
                infos = [i for i in zf.infolist() if not i.is_dir()]
                pick = [i for i in infos if i.filename == "rocket.ork"] or \
                       [i for i in infos if i.filename.lower().endswith((".ork", ".xml")) and "/" not in i.filename]
                if len(pick) != 1:
                    raise InputError("design", label, "a zip archive holding one rocket.ork (OpenRocket's .ork)")
                info = pick[0]
                if info.file_size > MAX_BYTES:
                    raise _too_big(label)
                with zf.open(info) as fh:
                    xml = fh.read(MAX_BYTES + 1)
        except InputError:
            raise
        except (zipfile.BadZipFile, zlib.error, EOFError, OSError, ValueError, NotImplementedError,
                RuntimeError) as e:
            raise InputError("design", label, f"a complete .ork zip archive (this one is truncated or damaged: {e})") \
                from None
        if len(xml) > MAX_BYTES:
            raise _too_big(label)
        return xml
    if data[:2] == b"\x1f\x8b":
        try:
            with gzip.GzipFile(fileobj=io.BytesIO(data)) as fh:
                xml = fh.read(MAX_BYTES + 1)
        except (OSError, EOFError, zlib.error, ValueError) as e:
            raise InputError("design", label, f"a complete gzipped .ork (this one is truncated or damaged: {e})") \
                from None
        if len(xml) > MAX_BYTES:
            raise _too_big(label)
        return xml
    return data


class _Refused(Exception):
    pass


def parse_xml(xml: bytes, label: str = "design") -> ET.Element:
    """The XML's element tree, refusing any DTD or entity declaration (so no entity is expanded)."""
    builder = ET.TreeBuilder()
    parser = expat.ParserCreate()
    parser.buffer_text = True

    def refuse_doctype(*_a):
        raise _Refused("a document type declaration (<!DOCTYPE ...>)")

    def refuse_entity(*_a):
        raise _Refused("an entity declaration (<!ENTITY ...>)")

    parser.StartDoctypeDeclHandler = refuse_doctype
    parser.EntityDeclHandler = refuse_entity
    parser.UnparsedEntityDeclHandler = refuse_entity
    parser.ExternalEntityRefHandler = refuse_entity
    parser.StartElementHandler = builder.start
    parser.EndElementHandler = builder.end
    parser.CharacterDataHandler = builder.data
    try:
        parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
        parser.Parse(xml, True)
        root = builder.close()
    except _Refused as e:
        raise InputError("design", label, f"plain XML without DTDs or entities (the file has {e})") from None
    except expat.ExpatError as e:
        raise InputError("design", label, f"well-formed XML (line {e.lineno}, column {e.offset}: "
                                          f"{expat.ErrorString(e.code)})") from None
    except (AssertionError, IndexError):   # a builder left with unclosed elements
        raise InputError("design", label, "well-formed XML (the document ends early)") from None
    return root


# ---- reading the component tree -------------------------------------------------------------

_APPEARANCE = {"appearance": "appearance (paint, shine)", "insideappearance": "inside appearance",
               "color": "colour", "linestyle": "line style"}
_NOT_NEEDED = {"id", "angleoffset", "radialdirection", "rotation", "masscomponenttype", "isdrogue", "angleposition",
               "angleoffsetmethod"}
_EXTERNAL_TAGS = ("nosecone", "bodytube", "transition")


def _events(word: str, table: dict, what: str, path: str) -> str:
    w = (word or "").strip().lower().replace("_", "")
    if w not in table:
        raise InputError(path, word, f"a {what} OpenRocket writes (" + ", ".join(sorted(table)) + ")")
    return table[w]


_DEPLOY = {"ejection": "ejection", "apogee": "apogee", "altitude": "altitude", "launch": "launch", "never": "never",
           "lowerstageseparation": "lower_stage_separation", "currentstageseparation": "current_stage_separation"}
_SEPARATION = {"upperignition": "upper_ignition", "ignition": "ignition", "burnout": "burnout", "ejection": "ejection",
               "launch": "launch", "never": "never"}
_IGNITION = {"automatic": "automatic", "launch": "launch", "ejectioncharge": "ejection_charge", "burnout": "burnout",
             "never": "never"}


class _Fields:
    """One element's settings being read: each tag read is marked, and :meth:`done` names the rest."""

    def __init__(self, el: ET.Element, path: str, reader: _Reader):
        self.el, self.path, self.r = el, path, reader
        self.used = {"name", "subcomponents"}

    def has(self, tag) -> bool:
        return self.el.find(tag) is not None

    def node(self, tag, required=False):
        self.used.add(tag)
        n = self.el.find(tag)
        if n is None and required:
            raise InputError(f"{self.path}/{tag}", None, f"a <{tag}> element (the file lacks it)")
        return n

    def text(self, tag, default=_REQUIRED) -> str:
        n = self.node(tag, required=default is _REQUIRED)
        if n is None:
            return default
        return (n.text or "").strip()

    def num(self, tag, default=_REQUIRED, auto=False):
        """A number (``auto`` accepts ``auto`` / ``auto 0.0125`` and gives None: an automatic value)."""
        n = self.node(tag, required=default is _REQUIRED)
        if n is None:
            return default
        t = (n.text or "").strip()
        if auto and t.lower().startswith("auto"):
            return None
        return self.r.number(t, f"{self.path}/{tag}")

    def auto_value(self, tag, default=_REQUIRED):
        """A number written ``auto 0.0273`` taken as its value (a packed size OpenRocket filled in)."""
        n = self.node(tag, required=default is _REQUIRED)
        if n is None:
            return default
        t = (n.text or "").strip()
        if t.lower().startswith("auto"):
            t = t[4:].strip()
            if not t:
                return default if default is not _REQUIRED else 0.0
        return self.r.number(t, f"{self.path}/{tag}")

    def integer(self, tag, default=_REQUIRED) -> int:
        v = self.num(tag, default)
        if v is default and default is not _REQUIRED:
            return v
        if not float(v).is_integer():
            raise InputError(f"{self.path}/{tag}", v, "a whole number")
        return int(v)

    def flag(self, tag, default=False) -> bool:
        t = self.text(tag, None)
        if t is None:
            return default
        if t.lower() not in ("true", "false"):
            raise InputError(f"{self.path}/{tag}", t, "true or false")
        return t.lower() == "true"

    def must_be_false(self, tag, what):
        if self.flag(tag, False):
            raise InputError(f"{self.path}/{tag}", "true", f"false: motionsim cannot represent {what}")

    def material(self, tag="material", default=_REQUIRED):
        n = self.node(tag, required=default is _REQUIRED)
        if n is None:
            return default
        return self.r.material(n, f"{self.path}/{tag}")

    def done(self):
        """Every tag not read: a warning where only looks or notes are lost, else an InputError."""
        for ch in self.el:
            t = ch.tag
            if t in self.used or t in _NOT_NEEDED:
                continue
            where = f"{self.path}/{t}"
            if t in _APPEARANCE:
                self.r.warn(f"{where}: the {_APPEARANCE[t]} is not used (looks only)")
                for d in ch.iter("decal"):
                    self.r.warn(f"{self.path}/decal: decal {d.get('name', '')!r} is not used (looks only)")
            elif t == "comment":
                txt = " ".join((ch.text or "").split())
                self.r.warn(f"{where}: comment not kept ({txt[:60]}{'...' if len(txt) > 60 else ''})")
            elif t == "preset":
                self.r.warn(f"{where}: component preset {ch.get('manufacturer', '')} {ch.get('partno', '')} is not "
                            "looked up (the stored dimensions are used)")
            else:
                txt = " ".join((ch.text or "").split())[:40]
                raise InputError(where, txt or t, f"a setting motionsim can represent (it cannot represent <{t}>)")


class _Reader:
    """The state of one read: warnings, the file's ids, and the parts simulations refer to."""

    def __init__(self, label):
        self.label = label
        self.warnings: list[str] = []
        self.ids: dict[str, str] = {}
        self.mounts: list = []       # (path, stage number, component, motormount element)
        self.recovery: list = []     # (path, component, element)
        self.stages: list = []       # (path, number, Stage, element)
        self.pods: list = []         # (podset, method, offset, parent)

    def warn(self, msg):
        self.warnings.append(msg)

    def number(self, text, where) -> float:
        try:
            v = float(text)
        except (TypeError, ValueError):
            raise InputError(where, text, "a number") from None
        if not math.isfinite(v):
            raise InputError(where, text, "a finite number")
        return v

    def material(self, n: ET.Element, where) -> Material:
        kind = (n.get("type") or "bulk").lower()
        if kind not in ("bulk", "surface", "line"):
            raise InputError(f"{where}/@type", kind, "bulk, surface or line")
        d = self.number(n.get("density"), f"{where}/@density")
        if d <= 0:
            raise InputError(f"{where}/@density", d, "a density > 0")
        return Material((n.text or "").strip() or f"custom {d:g}", d, kind)


def _child_paths(parent_path, elements):
    """Each element's path: its name, with [n] where siblings share the name."""
    names = [(e.findtext("name") or e.tag).strip() or e.tag for e in elements]
    counts = {}
    out = []
    for n in names:
        counts[n] = counts.get(n, 0) + 1
    seen = {}
    for e, n in zip(elements, names):
        seen[n] = seen.get(n, 0) + 1
        out.append(f"{parent_path}/{n}" + (f"[{seen[n]}]" if counts[n] > 1 else ""))
    return out


def _common(f: _Fields, default_from: str | None) -> dict:
    """Name, material, finish, placement and OpenRocket's overrides."""
    kw = {"name": f.text("name", "")}
    if f.has("material"):
        kw["material"] = f.material()
    if f.has("finish"):
        kw["finish"] = f.text("finish").lower()
    ax = f.node("axialoffset")
    pos = f.node("position")
    src = ax if ax is not None else pos
    if src is not None:
        how = (src.get("method") or src.get("type") or "top").lower()
        if how not in ("top", "middle", "bottom", "after", "absolute"):
            raise InputError(f"{f.path}/{src.tag}", how, "top, middle, bottom, after or absolute")
        kw["position_from"] = how
        kw["position"] = f.r.number((src.text or "0").strip(), f"{f.path}/{src.tag}")
    elif default_from is not None:
        kw["position_from"] = default_from
    m = f.num("overridemass", None)
    if m is not None:
        kw["override_mass_kg"] = m
        kw["override_subcomponents"] = f.flag("overridesubcomponentsmass", f.flag("overridesubcomponents", False))
    cg = f.num("overridecg", None)
    if cg is not None:
        kw["override_cg_m"] = cg
        f.must_be_false("overridesubcomponentscg", "a CG override standing for the subcomponents too")
    if f.has("overridecd"):
        raise InputError(f"{f.path}/overridecd", f.text("overridecd"),
                         "no drag override: motionsim computes each part's drag from its shape")
    f.used.update({"overridesubcomponentsmass", "overridesubcomponents", "overridesubcomponentscg",
                   "overridesubcomponentscd"})
    return kw


def _thickness(f: _Fields, tag="thickness", default=_REQUIRED):
    t = f.text(tag, None if default is not _REQUIRED else _REQUIRED)
    if t is None:
        return default, False
    if t.lower() == "filled":
        return 0.0, True
    return f.r.number(t, f"{f.path}/{tag}"), False


def _off_axis(f: _Fields):
    r = f.num("radialposition", 0.0)
    if abs(r) > 1e-9:
        f.r.warn(f"{f.path}/radialposition: placed {r:g} m off the axis; motionsim puts it on the axis "
                 "(its mass and axial position kept)")


def _one_instance(f: _Fields, what):
    n = f.integer("instancecount", 1)
    f.num("instanceseparation", 0.0)
    if n != 1:
        raise InputError(f"{f.path}/instancecount", n, f"1: motionsim reads one {what} per component")


def _motor_mount(f: _Fields, comp_kw: dict, stage_no: int):
    mm = f.node("motormount")
    if mm is not None:
        comp_kw["motor_mount"] = True
        ov = mm.findtext("overhang")
        comp_kw["overhang_m"] = f.r.number(ov.strip(), f"{f.path}/motormount/overhang") if ov else 0.0
    return mm


def _nosecone(f, stage_no):
    kw = _common(f, None)
    kw["length_m"] = f.num("length")
    kw["thickness_m"], kw["filled"] = _thickness(f)
    kw["shape"] = f.text("shape").lower()
    kw["shape_param"] = f.num("shapeparameter", 1.0)
    f.must_be_false("shapeclipped", "a clipped nose shape")
    f.must_be_false("isflipped", "a flipped nose cone (a tail cone)")
    kw["aft_radius_m"] = f.num("aftradius", None, auto=True)
    kw["shoulder_radius_m"] = f.num("aftshoulderradius", 0.0)
    kw["shoulder_length_m"] = f.num("aftshoulderlength", 0.0)
    kw["shoulder_thickness_m"] = f.num("aftshoulderthickness", 0.0)
    kw["shoulder_capped"] = f.flag("aftshouldercapped")
    kw.pop("position", None)
    kw.pop("position_from", None)
    return NoseCone(**kw)


def _transition(f, stage_no):
    kw = _common(f, None)
    kw["length_m"] = f.num("length")
    kw["thickness_m"], kw["filled"] = _thickness(f)
    kw["shape"] = f.text("shape").lower()
    kw["shape_param"] = f.num("shapeparameter", 1.0)
    f.must_be_false("shapeclipped", "a clipped transition shape")
    kw["fore_radius_m"] = f.num("foreradius", None, auto=True)
    kw["aft_radius_m"] = f.num("aftradius", None, auto=True)
    for end in ("fore", "aft"):
        kw[f"{end}_shoulder_radius_m"] = f.num(f"{end}shoulderradius", 0.0)
        kw[f"{end}_shoulder_length_m"] = f.num(f"{end}shoulderlength", 0.0)
        kw[f"{end}_shoulder_thickness_m"] = f.num(f"{end}shoulderthickness", 0.0)
        kw[f"{end}_shoulder_capped"] = f.flag(f"{end}shouldercapped")
    kw.pop("position", None)
    kw.pop("position_from", None)
    return Transition(**kw)


def _bodytube(f, stage_no):
    kw = _common(f, None)
    kw["length_m"] = f.num("length")
    thick, filled = _thickness(f)
    if filled:
        raise InputError(f"{f.path}/thickness", "filled", "a wall thickness: motionsim has no solid body tube")
    kw["thickness_m"] = thick
    tag = "radius" if f.has("radius") or not f.has("outerradius") else "outerradius"
    kw["outer_radius_m"] = f.num(tag, auto=True)
    mm = _motor_mount(f, kw, stage_no)
    kw.pop("position", None)
    kw.pop("position_from", None)
    return BodyTube(**kw), mm


def _fin_common(f: _Fields, kw: dict):
    n = f.integer("instancecount", None)
    fc = f.integer("fincount", None)
    kw["count"] = n if n is not None else (fc if fc is not None else 3)
    kw["thickness_m"] = f.num("thickness")
    kw["cross_section"] = f.text("crosssection", "square").lower()
    kw["cant_deg"] = f.num("cant", 0.0)
    ro = f.node("radiusoffset")
    if ro is not None and abs(f.r.number((ro.text or "0").strip(), f"{f.path}/radiusoffset")) > 1e-9:
        raise InputError(f"{f.path}/radiusoffset", ro.text, "0: fins standing off the body are not represented")
    kw["fillet_radius_m"] = f.num("filletradius", 0.0)
    fm = f.node("filletmaterial")
    if fm is not None and kw["fillet_radius_m"] > 0:
        mat = f.r.material(fm, f"{f.path}/filletmaterial")
        own = kw.get("material")
        if own is None or abs(mat.density - own.density) > 1e-9:
            f.r.warn(f"{f.path}/filletmaterial: fillets of {mat.name} ({mat.density:g} {mat.unit}) are taken as the "
                     "fin's own material")


def _tab(f: _Fields, kw: dict, root: float):
    h = f.num("tabheight", 0.0)
    ln = f.num("tablength", 0.0)
    kw["tab_height_m"], kw["tab_length_m"] = h, ln
    tps = f.el.findall("tabposition")
    f.used.add("tabposition")
    if not tps:
        return
    pick = {tp.get("relativeto", "").lower(): tp for tp in tps}
    for key in ("top", "middle", "bottom", "front", "center", "end"):
        if key in pick:
            tp = pick[key]
            break
    else:
        raise InputError(f"{f.path}/tabposition", tps[0].get("relativeto"), "relative to top, middle or bottom")
    off = f.r.number((tp.text or "0").strip(), f"{f.path}/tabposition")
    if key in ("top", "front"):
        kw["tab_position_m"] = off
    elif key in ("middle", "center"):
        kw["tab_position_m"] = (root - ln) / 2 + off
    else:
        kw["tab_position_m"] = root - ln + off


def _trapezoid(f, stage_no):
    kw = _common(f, "bottom")
    _fin_common(f, kw)
    kw.update(shape="trapezoidal", root_chord_m=f.num("rootchord"), tip_chord_m=f.num("tipchord"),
              span_m=f.num("height"), sweep_m=f.num("sweeplength"))
    if f.has("sweepangle") and not f.has("sweeplength"):
        raise InputError(f"{f.path}/sweepangle", f.text("sweepangle"), "a <sweeplength> (m)")
    _tab(f, kw, kw["root_chord_m"])
    return FinSet(**kw)


def _elliptical(f, stage_no):
    kw = _common(f, "bottom")
    _fin_common(f, kw)
    kw.update(shape="elliptical", root_chord_m=f.num("rootchord"), span_m=f.num("height"))
    _tab(f, kw, kw["root_chord_m"])
    return FinSet(**kw)


def _freeform(f, stage_no):
    kw = _common(f, "bottom")
    _fin_common(f, kw)
    fp = f.node("finpoints", required=True)
    pts = []
    for i, p in enumerate(fp.findall("point")):
        w = f"{f.path}/finpoints/point[{i + 1}]"
        pts.append((f.r.number(p.get("x"), w + "/@x"), f.r.number(p.get("y"), w + "/@y")))
    kw.update(shape="freeform", points=pts)
    root = pts[-1][0] - pts[0][0] if len(pts) >= 2 else 0.0
    _tab(f, kw, root)
    return FinSet(**kw)


def _tubefins(f, stage_no):
    kw = _common(f, "bottom")
    n = f.integer("instancecount", None)
    fc = f.integer("fincount", None)
    kw["count"] = n if n is not None else (fc if fc is not None else 6)
    kw["length_m"] = f.num("length")
    kw["thickness_m"] = f.num("thickness")
    tag = "radius" if f.has("radius") or not f.has("outerradius") else "outerradius"
    kw["outer_radius_m"] = f.num(tag, None, auto=True)
    f.used.add("radiusoffset")   # tube fins always touch the body
    return TubeFinSet(**kw)


def _launchlug(f, stage_no):
    kw = _common(f, "middle")
    kw["outer_radius_m"] = f.num("radius")
    kw["length_m"] = f.num("length")
    kw["thickness_m"] = f.num("thickness")
    kw["count"] = f.integer("instancecount", 1)
    kw["separation_m"] = f.num("instanceseparation", 0.0)
    return LaunchLug(**kw)


def _railbutton(f, stage_no):
    kw = _common(f, "middle")
    kw["outer_diameter_m"] = f.num("outerdiameter")
    kw["inner_diameter_m"] = f.num("innerdiameter", 0.0)
    kw["height_m"] = f.num("height")
    kw["base_height_m"] = f.num("baseheight", 0.0)
    kw["flange_height_m"] = f.num("flangeheight", 0.0)
    kw["screw_height_m"] = f.num("screwheight", 0.0)
    kw["count"] = f.integer("instancecount", 1)
    kw["separation_m"] = f.num("instanceseparation", 0.0)
    return RailButton(**kw)


def _innertube(f, stage_no):
    kw = _common(f, "bottom")
    kw["length_m"] = f.num("length")
    kw["outer_radius_m"] = f.num("outerradius")
    kw["thickness_m"] = f.num("thickness")
    _off_axis(f)
    cl = f.text("clusterconfiguration", "single").lower()
    kw["cluster"] = cl
    kw["cluster_scale"] = f.num("clusterscale", 1.0)
    kw["cluster_rotation_deg"] = f.num("clusterrotation", 0.0)
    if cl != "single":
        f.r.warn(f"{f.path}/clusterconfiguration: a {cl} cluster of {_cluster_count(cl)} tubes (recorded; "
                 "motionsim flies one motor per mount for now)")
    mm = _motor_mount(f, kw, stage_no)
    return InnerTube(**kw), mm


def _cluster_count(cl: str) -> int:
    m = re.match(r"\s*(\d+)", cl or "")
    return int(m.group(1)) if m else 1


def _ring(kind):
    def read(f, stage_no):
        kw = _common(f, "top")
        _one_instance(f, kind.replace("centeringring", "centering ring").replace("tubecoupler", "tube coupler")
                      .replace("engineblock", "engine block"))
        _off_axis(f)
        kw["ring"] = kind
        kw["length_m"] = f.num("length")
        kw["outer_radius_m"] = f.num("outerradius", None, auto=True)
        if kind == "centeringring":
            kw["inner_radius_m"] = f.num("innerradius", None, auto=True)
        elif kind == "bulkhead":
            kw["inner_radius_m"] = 0.0
        else:
            kw["thickness_m"] = f.num("thickness")
        return Ring(**kw)
    return read


def _packed(f, kw):
    kw["packed_length_m"] = f.auto_value("packedlength", 0.0)
    kw["packed_radius_m"] = f.auto_value("packedradius", 0.0)
    _off_axis(f)


def _masscomponent(f, stage_no):
    kw = _common(f, "top")
    kw["mass_kg"] = f.num("mass")
    kw["length_m"] = f.auto_value("packedlength", 0.0)
    kw["radius_m"] = f.auto_value("packedradius", 0.0)
    _off_axis(f)
    return MassComponent(**kw)


def _recovery_common(f, kw):
    _packed(f, kw)
    kw["cd"] = f.num("cd", None, auto=True)
    ev = f.text("deployevent", "ejection")
    kw["deploy_event"] = _events(ev, _DEPLOY, "deployment event", f"{f.path}/deployevent")
    if kw["deploy_event"] == "current_stage_separation":
        raise InputError(f"{f.path}/deployevent", ev, "ejection, apogee, altitude, launch, never or "
                         "lowerstageseparation (motionsim has no current-stage-separation deployment)")
    kw["deploy_altitude_m"] = f.num("deployaltitude", 200.0)
    kw["deploy_delay_s"] = f.num("deploydelay", 0.0)
    f.used.add("deploymentconfiguration")


def _parachute(f, stage_no):
    kw = _common(f, "top")
    _recovery_common(f, kw)
    kw["diameter_m"] = f.num("diameter")
    kw["line_count"] = f.integer("linecount", 6)
    kw["line_length_m"] = f.num("linelength", 0.0)
    if f.has("linematerial"):
        kw["line_material"] = f.material("linematerial")
    return Parachute(**kw)


def _streamer(f, stage_no):
    kw = _common(f, "top")
    _recovery_common(f, kw)
    kw["strip_length_m"] = f.num("striplength")
    kw["strip_width_m"] = f.num("stripwidth")
    return Streamer(**kw)


def _shockcord(f, stage_no):
    kw = _common(f, "top")
    _packed(f, kw)
    kw["cord_length_m"] = f.num("cordlength")
    return ShockCord(**kw)


def _podset(f, stage_no):
    kw = _common(f, "top")
    kw["count"] = f.integer("instancecount", 2)
    ro = f.node("radiusoffset")
    method = (ro.get("method") if ro is not None else "free") or "free"
    off = f.r.number((ro.text or "0").strip(), f"{f.path}/radiusoffset") if ro is not None else 0.0
    if method not in ("free", "relative", "surface", "coaxial"):
        raise InputError(f"{f.path}/radiusoffset", method, "free, relative or surface")
    if method == "coaxial":
        raise InputError(f"{f.path}/radiusoffset", method, "pods off the axis (free, relative or surface)")
    # relative and surface offsets are measured from the body's surface: resolved after layout
    kw["radial_offset_m"] = off if (method == "free" and off > 0) else 1.0
    pod = PodSet(**kw)
    return pod, (method, off)


_INNER = {
    "trapezoidfinset": _trapezoid, "ellipticalfinset": _elliptical, "freeformfinset": _freeform,
    "tubefinset": _tubefins, "launchlug": _launchlug, "railbutton": _railbutton, "innertube": _innertube,
    "centeringring": _ring("centeringring"), "bulkhead": _ring("bulkhead"), "engineblock": _ring("engineblock"),
    "tubecoupler": _ring("tubecoupler"), "masscomponent": _masscomponent, "parachute": _parachute,
    "streamer": _streamer, "shockcord": _shockcord, "podset": _podset,
}
_EXTERNAL = {"nosecone": _nosecone, "bodytube": _bodytube, "transition": _transition}
_UNSUPPORTED = {"parallelstage": "side boosters (a parallel stage)", "boosterset": "side boosters (a booster set)",
                "stage": "a stage inside a component"}


def _read_component(el, path, r: _Reader, stage_no: int, external_ok: bool, inner_ok: bool):
    tag = el.tag
    f = _Fields(el, path, r)
    known = ", ".join((list(_EXTERNAL) if external_ok else []) + (list(_INNER) if inner_ok else []))
    if tag in _UNSUPPORTED:
        raise InputError(path, tag, f"a part motionsim can represent (it has no {_UNSUPPORTED[tag]})")
    if tag in _EXTERNAL and external_ok:
        reader = _EXTERNAL[tag]
    elif tag in _INNER and inner_ok:
        reader = _INNER[tag]
    else:
        raise InputError(path, tag, f"a part motionsim can represent here ({known})")
    extra = None
    mm = None
    try:
        out = reader(f, stage_no)
    except InputError as e:
        if e.where or e.field.startswith(path):
            raise
        # a component's own check names the component's field: say where it sits in the file
        raise InputError(e.field, e.value, e.accepted, where=path) from None
    if isinstance(out, tuple):
        comp, extra = out
    else:
        comp = out
    if tag in ("bodytube", "innertube"):
        mm = extra
        if mm is not None:
            r.mounts.append((path, stage_no, comp, mm))
    if tag in ("parachute", "streamer"):
        r.recovery.append((path, comp, el))
    comp_id = el.findtext("id")
    if comp_id:
        r.ids[comp_id.strip()] = path
    subs = el.find("subcomponents")
    if subs is not None:
        kids = list(subs)
        for kel, kpath in zip(kids, _child_paths(path, kids)):
            if tag == "podset":
                kid = _read_component(kel, kpath, r, stage_no, external_ok=True, inner_ok=False)
            else:
                kid = _read_component(kel, kpath, r, stage_no, external_ok=False, inner_ok=True)
            comp.children.append(kid)
    if tag == "podset":
        r.pods.append((comp, extra[0], extra[1]))
        if not comp.children:
            raise InputError(path, "empty", "a pod set holding at least one body component")
    f.done()
    return comp


def _read_stage(el, path, number, r: _Reader) -> Stage:
    f = _Fields(el, path, r)
    kw = {"name": f.text("name", f"Stage {number + 1}")}
    m = f.num("overridemass", None)
    if m is not None:
        kw["override_mass_kg"] = m
        kw["override_subcomponents"] = f.flag("overridesubcomponentsmass", f.flag("overridesubcomponents", False))
    cg = f.num("overridecg", None)
    if cg is not None:
        kw["override_cg_m"] = cg
        f.must_be_false("overridesubcomponentscg", "a CG override standing for the subcomponents too")
    if f.has("overridecd"):
        raise InputError(f"{path}/overridecd", f.text("overridecd"),
                         "no drag override: motionsim computes each part's drag from its shape")
    f.used.update({"overridesubcomponentsmass", "overridesubcomponents", "overridesubcomponentscg",
                   "overridesubcomponentscd", "separationconfiguration"})
    if f.has("separationevent"):
        kw["separation_event"] = _events(f.text("separationevent"), _SEPARATION, "separation event",
                                         f"{path}/separationevent")
    kw["separation_delay_s"] = f.num("separationdelay", 0.0)
    kw["separation_altitude_m"] = f.num("separationaltitude", 200.0)
    f.used.update({"axialoffset", "position"})
    try:
        stage = Stage(**kw)
    except InputError as e:
        raise InputError(e.field, e.value, e.accepted, where=path) from None
    subs = el.find("subcomponents")
    kids = list(subs) if subs is not None else []
    for kel, kpath in zip(kids, _child_paths(path, kids)):
        stage.components.append(_read_component(kel, kpath, r, number, external_ok=True, inner_ok=False))
    if not stage.components:
        raise InputError(path, "empty", "a stage with at least one nose cone, body tube or transition")
    sid = el.findtext("id")
    if sid:
        r.ids[sid.strip()] = path
    r.stages.append((path, number, stage, el))
    f.done()
    return stage


def _read_rocket(rel: ET.Element, r: _Reader) -> tuple[Rocket, dict]:
    path = "rocket"
    f = _Fields(rel, path, r)
    rocket = Rocket(name=f.text("name", "rocket"), source=r.label)
    for t in ("designer", "designtype", "revision"):
        v = f.text(t, None)
        if v:
            rocket.notes.append(f"{t}: {v}")
    ref = f.text("referencetype", "maximum").lower()
    if ref != "maximum":
        f.text("customreference", None)
        r.warn(f"{path}/referencetype: reference {ref!r}; motionsim takes the largest body diameter (coefficients "
               "scale, the flight does not change)")
    configs = {}
    for mc in rel.findall("motorconfiguration"):
        cid = mc.get("configid", "")
        configs[cid] = {"name": (mc.findtext("name") or "").strip(), "default": mc.get("default") == "true",
                        "stages": [int(s.get("number", "0")) for s in mc.findall("stage")
                                   if s.get("active", "true") == "true"]}
    f.used.update({"motorconfiguration", "flightconfiguration", "axialoffset", "position"})
    rid = rel.findtext("id")
    if rid:
        r.ids[rid.strip()] = path
    subs = rel.find("subcomponents")
    kids = list(subs) if subs is not None else []
    if not kids:
        raise InputError(f"{path}/subcomponents", None, "a rocket with at least one stage")
    for n, (kel, kpath) in enumerate(zip(kids, _child_paths(path, kids))):
        if kel.tag != "stage":
            raise InputError(kpath, kel.tag, "a stage (the rocket holds stages)")
        rocket.stages.append(_read_stage(kel, kpath, n, r))
    f.done()
    return rocket, configs


def _resolve_pods(r: _Reader):
    """Pod offsets given from the body's surface, now that the radii are known."""
    for pod, method, off in r.pods:
        if method == "free":
            if off <= 0:
                raise InputError(f"{pod.name}.radial_offset_m", off, "a pod axis > 0 m from the body's axis")
            continue
        body = _pod_parent_radius(pod, r)
        own = max(max(fore_radius(c) or 0.0, aft_radius(c) or 0.0) for c in pod.children)
        pod.radial_offset_m = body + own + (off if method == "relative" else 0.0)


def _pod_parent_radius(pod, r):
    for c in r.rocket_ref.walk():
        if pod in c.children:
            return aft_radius(c) or 0.0
    return 0.0


# ---- simulations ------------------------------------------------------------------------------

def _conditions(cel: ET.Element, path: str, r: _Reader) -> tuple[OrkConditions, str]:
    c = OrkConditions()
    f = _Fields(cel, path, r)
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


def _flightdata(fd: ET.Element, path: str, r: _Reader, sim: OrkSimulation):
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


def _branch(el: ET.Element, path: str, r: _Reader) -> OrkBranch | None:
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


def _sim_settings(sim: OrkSimulation, r: _Reader, configs: dict):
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
            ignition_event=_events(ev or "automatic", _IGNITION, "ignition event", f"{path}/motormount/ignitionevent"),
            ignition_delay_s=r.number((dl or "0").strip(), f"{path}/motormount/ignitiondelay"),
            cluster=cl, count=_cluster_count(cl) if cl != "single" else 1))
    for path, comp, el in r.recovery:
        ev, alt, dl = comp.deploy_event, comp.deploy_altitude_m, comp.deploy_delay_s
        for dc in el.findall("deploymentconfiguration"):
            if dc.get("configid") == cid:
                w = f"{path}/deploymentconfiguration"
                ev = _events(dc.findtext("deployevent") or "ejection", _DEPLOY, "deployment event", w + "/deployevent")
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
                ev = _events(sc.findtext("separationevent") or "upperignition", _SEPARATION, "separation event",
                             w + "/separationevent")
                alt = r.number((sc.findtext("separationaltitude") or str(alt)).strip(), w + "/separationaltitude")
                dl = r.number((sc.findtext("separationdelay") or str(dl)).strip(), w + "/separationdelay")
        sim.separations.append(OrkSeparation(path, stage.name, number, ev, alt, dl))


def _read_simulations(sel: ET.Element | None, r: _Reader, configs: dict) -> list[OrkSimulation]:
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
    data, label = _read_source(path_or_bytes, name)
    xml = _unpack(data, label)
    root = parse_xml(xml, label)
    if root.tag != "openrocket":
        raise InputError("design", label, f"an OpenRocket document (<openrocket>; this one starts <{root.tag}>)")
    r = _Reader(label)
    try:
        rel = root.find("rocket")
        if rel is None:
            raise InputError("rocket", None, "a <rocket> element (the file holds no rocket)")
        rocket, configs = _read_rocket(rel, r)
        r.rocket_ref = rocket
        layout(rocket)
        _resolve_pods(r)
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
