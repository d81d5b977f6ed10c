"""A rocket design in TOML: the format a user writes by hand, and saves an .ork design in.

The layout follows OpenRocket's tree, in SI units named in the keys (docs/rocket-design.md
lists every kind and key)::

    name = "My rocket"

    [[stage]]
    name = "Sustainer"

    [[stage.part]]            # the airframe, nose first: nosecone, bodytube, transition
    kind = "nosecone"
    shape = "ogive"
    length_m = 0.10

    [[stage.part]]
    kind = "bodytube"
    length_m = 0.30
    outer_radius_m = 0.0125

    [[stage.part.part]]       # what the body tube holds or carries
    kind = "finset"
    count = 3
    root_chord_m = 0.05
    ...

A key is a component's field (see :mod:`.components`); ``position_m`` and ``position_from`` place
a part along its parent, ``points_m`` are a free-form fin's outline, a radius ``"auto"`` (or left
out, where the default is auto) takes the neighbouring tube's.  Unknown keys and kinds are errors
naming the key's path (``stage[1].part[2].span_mm``); each component checks its own numbers.
"""

from __future__ import annotations

import math
import os
import tomllib
from dataclasses import fields
from pathlib import Path

from ....core.errors import InputError
from .components import EXTERNAL, KINDS, PodSet, Ring, Rocket, SEPARATION_EVENTS, Stage
from .layout import layout
from .materials import TABLE, Material
from .ignition import IGNITIONS, ignition_event

MAX_BYTES = 2 * 1024 * 1024

#: kinds that name a ring type directly (kind = "bulkhead" is kind = "ring", ring = "bulkhead")
RING_KINDS = ("centeringring", "bulkhead", "engineblock", "tubecoupler")
#: TOML key for a field whose name does not carry its unit
_RENAME = {"position": "position_m", "points": "points_m"}
_UNNAME = {v: k for k, v in _RENAME.items()}
_STAGE_FIELDS = ("name", "separation_event", "separation_delay_s", "separation_altitude_m", "ignition_event",
                 "ignition_delay_s", "override_mass_kg", "override_cg_m", "override_subcomponents")


def _kind_fields(cls) -> dict:
    """The TOML keys of a component class: key -> (field name, annotation, default)."""
    out = {}
    for f in fields(cls):
        if f.name in ("children", "x"):
            continue
        out[_RENAME.get(f.name, f.name)] = (f.name, str(f.type), f.default)
    return out


def _autoable(fname: str, default) -> bool:
    return default is None and (fname.endswith("radius_m") or fname == "cd")


def _value(key_path: str, fname: str, ann: str, default, v):
    """A TOML value checked against the field's type (an InputError naming the key path)."""
    if "Material" in ann:
        if isinstance(v, bool) or not isinstance(v, (str, int, float, dict)):
            raise InputError(key_path, v, "a material name or a table {name, density, kind}")
        if isinstance(v, dict):
            extra = sorted(set(v) - {"name", "density", "kind"})
            if extra:
                raise InputError(f"{key_path}.{extra[0]}", v[extra[0]], "a material key: name, density, kind")
        return v
    if ann.startswith("float"):
        if isinstance(v, str) and v.strip().lower() == "auto" and _autoable(fname, default):
            return None
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            extra = ' or "auto"' if _autoable(fname, default) else ""
            raise InputError(key_path, v, f"a number{extra}")
        return float(v)
    if ann == "int":
        if isinstance(v, bool) or not isinstance(v, int):
            raise InputError(key_path, v, "a whole number")
        return v
    if ann == "bool":
        if not isinstance(v, bool):
            raise InputError(key_path, v, "true or false")
        return v
    if ann == "str":
        if not isinstance(v, str):
            raise InputError(key_path, v, "a text")
        return v
    if ann.startswith("list"):
        ok = isinstance(v, list) and all(isinstance(p, list) and len(p) == 2 and all(
            isinstance(c, (int, float)) and not isinstance(c, bool) for c in p) for p in v)
        if not ok:
            what = "[y, z] offsets from the axis" if fname == "cluster_positions_m" else "[x, y] points"
            raise InputError(key_path, v, f"a list of {what} in metres")
        return [(float(a), float(b)) for a, b in v]
    return v


def _part(tbl, path: str, external: bool):
    if not isinstance(tbl, dict):
        raise InputError(path, tbl, "a table of a part's keys ([[...part]])")
    kind = tbl.get("kind")
    allowed = [k for k in KINDS if (KINDS[k] in EXTERNAL) == external]
    if not external:
        allowed += list(RING_KINDS)
    if kind is None:
        raise InputError(f"{path}.kind", None, "a kind: " + ", ".join(allowed))
    if not isinstance(kind, str) or kind not in allowed:
        where = "the airframe (a stage's or a pod set's parts)" if external else "inside or on another part"
        raise InputError(f"{path}.kind", kind, f"a kind allowed in {where}: " + ", ".join(allowed))
    cls = Ring if kind in RING_KINDS else KINDS[kind]
    keys = _kind_fields(cls)
    if external:
        keys.pop("position_m")
        keys.pop("position_from")
    if kind in RING_KINDS:
        keys.pop("ring")
    kw = {"ring": kind} if kind in RING_KINDS else {}
    kids = []
    for k, v in tbl.items():
        if k == "kind":
            continue
        kp = f"{path}.{k}"
        if k == "part":
            if not isinstance(v, list):
                raise InputError(kp, v, "an array of tables ([[...part]])")
            kids = v
            continue
        if k not in keys:
            raise InputError(kp, v, f"a key of a {kind}: " + ", ".join(sorted(keys)) + ", part")
        fname, ann, default = keys[k]
        kw[fname] = _value(kp, fname, ann, default, v)
    try:
        comp = cls(**kw)
    except InputError as e:
        raise InputError(e.field, e.value, e.accepted, where=path) from None
    inner_of_pod = isinstance(comp, PodSet)
    for i, kt in enumerate(kids, start=1):
        comp.children.append(_part(kt, f"{path}.part[{i}]", external=inner_of_pod))
    if inner_of_pod and not comp.children:
        raise InputError(f"{path}.part", None, "a pod set with at least one body part (nosecone, bodytube, transition)")
    return comp


def _stage(tbl, path: str) -> Stage:
    if not isinstance(tbl, dict):
        raise InputError(path, tbl, "a table ([[stage]])")
    ann = {f.name: (str(f.type), f.default) for f in fields(Stage)}
    kw, parts = {}, None
    for k, v in tbl.items():
        kp = f"{path}.{k}"
        if k == "part":
            if not isinstance(v, list):
                raise InputError(kp, v, "an array of tables ([[stage.part]])")
            parts = v
            continue
        if k not in _STAGE_FIELDS:
            raise InputError(kp, v, "a stage key: " + ", ".join(_STAGE_FIELDS) + ", part")
        kw[k] = _value(kp, k, ann[k][0], ann[k][1], v)
    if ignition_event(kw.get("ignition_event", "automatic")) is None:
        raise InputError(f"{path}.ignition_event", kw["ignition_event"], "one of " + ", ".join(IGNITIONS)
                         + ", or altitude <m> (on the way up, above the site)")
    if not (0.0 <= kw.get("ignition_delay_s", 0.0) < 1e3):
        raise InputError(f"{path}.ignition_delay_s", kw["ignition_delay_s"], "a delay of 0 s or more (under 1000 s)")
    if not parts:
        raise InputError(f"{path}.part", None, "a stage with at least one part (nosecone, bodytube, transition)")
    try:
        st = Stage(**kw)
    except InputError as e:
        raise InputError(e.field, e.value, e.accepted, where=path) from None
    for i, pt in enumerate(parts, start=1):
        st.components.append(_part(pt, f"{path}.part[{i}]", external=True))
    return st


def _text_of(src) -> tuple[str, str]:
    if isinstance(src, (bytes, bytearray)):
        data = bytes(src)
        label = "design"
    elif isinstance(src, os.PathLike) or (isinstance(src, str) and "\n" not in src and "=" not in src):
        p = Path(src)
        label = p.name
        from ....io import read_input

        data = read_input(p, "design", "TOML file", limit=MAX_BYTES)
    elif isinstance(src, str):
        return src, "design"
    else:
        raise InputError("design", type(src).__name__, "a path or TOML text")
    if len(data) > MAX_BYTES:
        raise InputError("design", label, f"a TOML design of at most {MAX_BYTES // 2**20} MB")
    try:
        return data.decode("utf-8"), label
    except UnicodeDecodeError:
        raise InputError("design", label, "a TOML file in UTF-8") from None


def read_toml(path_or_text) -> Rocket:
    """A rocket from a TOML design (a path, or the text itself), laid out."""
    text, label = _text_of(path_or_text)
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise InputError("design", label, f"valid TOML ({e})") from None
    try:
        for k in doc:
            if k not in ("name", "stage"):
                raise InputError(k, doc[k], "a design key: name, stage")
        name = doc.get("name", "rocket")
        if not isinstance(name, str):
            raise InputError("name", name, "a text")
        stages = doc.get("stage")
        if not isinstance(stages, list) or not stages:
            raise InputError("stage", stages, "at least one [[stage]] table")
        rocket = Rocket(name=name, source=label)
        for i, st in enumerate(stages, start=1):
            rocket.stages.append(_stage(st, f"stage[{i}]"))
        layout(rocket)
    except InputError as e:
        where = f"{label}: {e.where}" if e.where else label
        raise InputError(e.field, e.value, e.accepted, where=where) from None
    return rocket


# ---- writing ---------------------------------------------------------------------------------

def _s(text: str) -> str:
    out = []
    for ch in text:
        o = ord(ch)
        if ch == '"':
            out.append('\\"')
        elif ch == "\\":
            out.append("\\\\")
        elif ch == "\n":
            out.append("\\n")
        elif ch == "\t":
            out.append("\\t")
        elif o < 0x20 or o == 0x7F:
            out.append(f"\\u{o:04X}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def _num(v: float) -> str:
    if not math.isfinite(v):
        raise InputError("design", v, "finite numbers (a TOML design cannot hold inf or nan)")
    t = repr(float(v))   # the shortest text that reads back to the same number
    return t if ("e" in t or "." in t) else t + ".0"


def _material(m: Material) -> str:
    known = TABLE.get(m.name)
    if known is not None and known == m:
        return _s(m.name)
    return "{ name = " + _s(m.name) + f", density = {_num(m.density)}, kind = {_s(m.kind)} }}"


def _emit(v, fname, default) -> str | None:
    if v is None:
        return _s("auto") if _autoable(fname, default) else None
    if isinstance(v, Material):
        return _material(v)
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return _num(v)
    if isinstance(v, str):
        return _s(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join("[" + ", ".join(_num(float(c)) for c in p) + "]" for p in v) + "]"
    raise InputError(fname, v, "a number, text, flag, material or list of points")


def _skip(comp, fname) -> bool:
    """Keys that do not apply to this part (or follow from others) are left out."""
    if fname in ("cluster_radius_m", "cluster_positions_m") and getattr(comp, fname) is None:
        return True
    if fname == "override_subcomponents" and comp.override_mass_kg is None:
        return True
    if isinstance(comp, Ring) and fname == "inner_radius_m" and comp.thickness_m is not None:
        return True
    if comp.kind == "finset":
        if comp.shape == "freeform":
            return fname in ("root_chord_m", "tip_chord_m", "span_m", "sweep_m")
        if comp.shape == "elliptical":
            return fname in ("points", "tip_chord_m", "sweep_m")
        return fname == "points"
    return False


def _write_part(comp, depth: int, lines: list, external: bool):
    lines.append("")
    lines.append("[[" + "stage" + ".part" * depth + "]]")
    is_ring_alias = isinstance(comp, Ring)
    lines.append(f"kind = {_s(comp.ring if is_ring_alias else comp.kind)}")
    for f in fields(comp):
        if f.name in ("children", "x") or (is_ring_alias and f.name == "ring") or _skip(comp, f.name):
            continue
        if external and f.name in ("position", "position_from"):
            continue
        txt = _emit(getattr(comp, f.name), f.name, f.default)
        if txt is not None:
            lines.append(f"{_RENAME.get(f.name, f.name)} = {txt}")
    for ch in comp.children:
        _write_part(ch, depth + 1, lines, external=isinstance(comp, PodSet))


def write_toml(rocket: Rocket) -> str:
    """The design as TOML that :func:`read_toml` reads back to the same rocket (every value explicit;
    a laid-out rocket's automatic radii are written as the numbers they resolved to)."""
    lines = ["# A rocket design for motionsim (the format: docs/rocket-design.md)"]
    if rocket.source:
        lines.append(f"# from: {' '.join(rocket.source.split())}")
    for n in rocket.notes:
        lines.append(f"# {' '.join(str(n).split())}")
    lines.append(f"name = {_s(rocket.name)}")
    for i, st in enumerate(rocket.stages):
        lines += ["", "[[stage]]", f"name = {_s(st.name)}"]
        for f in fields(Stage):
            if f.name in ("name", "components"):
                continue
            if (i == 0 and f.name.startswith("separation_")) or (
                    f.name.startswith("ignition_") and getattr(st, f.name) == f.default) or (
                    f.name == "override_subcomponents" and st.override_mass_kg is None):
                continue
            txt = _emit(getattr(st, f.name), f.name, f.default)
            if txt is not None:
                lines.append(f"{f.name} = {txt}")
        for c in st.components:
            _write_part(c, 1, lines, external=True)
    return "\n".join(lines) + "\n"


__all__ = ["read_toml", "write_toml", "RING_KINDS", "SEPARATION_EVENTS"]
