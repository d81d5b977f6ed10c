"""Reading an untrusted .ork safely, and the helpers that read one element's settings.

:func:`unpack` finds the XML in a zip archive's ``rocket.ork``, a gzip stream or plain bytes, under
:data:`MAX_BYTES` (archive entry sizes checked before reading); :func:`parse_xml` refuses any DTD or
entity declaration, so no entity can be expanded.  :class:`Fields` reads one element's tags and
names, at the end, each tag left: a warning where only looks are lost, else an InputError.
"""

from __future__ import annotations

import gzip
import io
import math
import os
import zipfile
import zlib
from pathlib import Path
from xml.etree import ElementTree as ET
from xml.parsers import expat

from ....core.errors import InputError
from .materials import Material

#: the largest XML accepted (bytes, uncompressed) and the largest file read
MAX_BYTES = 20 * 1024 * 1024

REQUIRED = object()


def read_source(src, name):
    if isinstance(src, (bytes, bytearray, memoryview)):
        data = bytes(src)
        return data, name or "design"
    if isinstance(src, str) and src.lstrip().startswith("<"):
        return src.encode("utf-8"), name or "design"
    if isinstance(src, (str, os.PathLike)):
        p = Path(src)
        label = name or p.name
        from ....io import read_input

        return read_input(p, "design", ".ork file", limit=MAX_BYTES), label
    raise InputError("design", type(src).__name__, "a path, bytes or XML text")


def _too_big(label):
    return InputError("design", label, f"at most {MAX_BYTES // 2**20} MB of XML once uncompressed")


def unpack(data: bytes, label: str) -> bytes:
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




_APPEARANCE = {"appearance": "appearance (paint, shine)", "insideappearance": "inside appearance",
               "color": "colour", "linestyle": "line style"}
_NOT_NEEDED = {"id", "angleoffset", "radialdirection", "rotation", "masscomponenttype", "isdrogue", "angleposition",
               "angleoffsetmethod"}


def events(word: str, table: dict, what: str, path: str) -> str:
    w = (word or "").strip().lower().replace("_", "")
    if w not in table:
        raise InputError(path, word, f"a {what} OpenRocket writes (" + ", ".join(sorted(table)) + ")")
    return table[w]


DEPLOY = {"ejection": "ejection", "apogee": "apogee", "altitude": "altitude", "launch": "launch", "never": "never",
           "lowerstageseparation": "lower_stage_separation", "currentstageseparation": "current_stage_separation"}
SEPARATION = {"upperignition": "upper_ignition", "ignition": "ignition", "burnout": "burnout", "ejection": "ejection",
               "launch": "launch", "never": "never"}
IGNITION = {"automatic": "automatic", "launch": "launch", "ejectioncharge": "ejection_charge", "burnout": "burnout",
             "never": "never"}


class Fields:
    """One element's settings being read: each tag read is marked, and :meth:`done` names the rest."""

    def __init__(self, el: ET.Element, path: str, reader: Reader):
        self.el, self.path, self.r = el, path, reader
        self.used = {"name", "subcomponents"}
        self.autos = []   # (tag, field, the value OpenRocket stored with "auto")

    def has(self, tag) -> bool:
        return self.el.find(tag) is not None

    def node(self, tag, required=False):
        self.used.add(tag)
        n = self.el.find(tag)
        if n is None and required:
            raise InputError(f"{self.path}/{tag}", None, f"a <{tag}> element (the file lacks it)")
        return n

    def text(self, tag, default=REQUIRED) -> str:
        n = self.node(tag, required=default is REQUIRED)
        if n is None:
            return default
        return (n.text or "").strip()

    def num(self, tag, default=REQUIRED, auto=None):
        """A number; ``auto`` (the field it fills) accepts ``auto`` / ``auto 0.0125`` and gives None, an
        automatic value, keeping what OpenRocket stored to compare after layout."""
        n = self.node(tag, required=default is REQUIRED)
        if n is None:
            return default
        t = (n.text or "").strip()
        if auto and t.lower().startswith("auto"):
            rest = t[4:].strip()
            if rest:
                self.autos.append((tag, auto, self.r.number(rest, f"{self.path}/{tag}")))
            return None
        return self.r.number(t, f"{self.path}/{tag}")

    def auto_value(self, tag, default=REQUIRED):
        """A number written ``auto 0.0273`` taken as its value (a packed size OpenRocket filled in)."""
        n = self.node(tag, required=default is REQUIRED)
        if n is None:
            return default
        t = (n.text or "").strip()
        if t.lower().startswith("auto"):
            t = t[4:].strip()
            if not t:
                return default if default is not REQUIRED else 0.0
        return self.r.number(t, f"{self.path}/{tag}")

    def integer(self, tag, default=REQUIRED) -> int:
        v = self.num(tag, default)
        if v is default and default is not REQUIRED:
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

    def material(self, tag="material", default=REQUIRED):
        n = self.node(tag, required=default is REQUIRED)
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


class Reader:
    """The state of one read: warnings, the file's ids, and the parts simulations refer to."""

    def __init__(self, label):
        self.label = label
        self.warnings: list[str] = []
        self.ids: dict[str, str] = {}
        self.mounts: list = []       # (path, stage number, component, motormount element)
        self.recovery: list = []     # (path, component, element)
        self.stages: list = []       # (path, number, Stage, element)
        self.pods: list = []         # (podset, method, offset, parent)
        self.autos: list = []        # (path, component, field, stored value) of "auto" radii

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
