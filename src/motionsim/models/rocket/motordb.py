"""Every motor by name: OpenRocket's motor database, shipped as ``data/motors-db`` (RASP files, one a
manufacturer, and ``index.csv``, one row a curve; see its README).

A motor is named as a rocketeer names it: its designation with or without its delay (``C6-5``,
``H128W-14``, ``H128W``), its common name (``C6``), either after its manufacturer or one of the
manufacturer's short names (``Estes C6``, ``AeroTech H128W``, ``AT H128W``, ``CTI ...``), in any case;
or by OpenRocket's digest of the curve (what an .ork file stores), which picks that curve exactly.

* Of a designation's several curves, the database's ``default_curve`` (OpenRocket's choice) is
  taken; when the name carries a delay the default curve does not list, the first curve of that
  designation that lists it (OpenRocket's Estes A8-3 is the A8 curve whose delays are 3-5).
* A name matches a motor's designation or its common name (``B6`` is the Estes B6 and AeroTech's
  B6W, whose common name it is); a manufacturer's full name (``Estes``) means that one only, a short
  name all it names (``Estes`` in a listing also the ``Estes Industries, Inc.`` of the database).
* Several manufacturers' motors of one name make it ambiguous: an InputError lists them, one a
  line, with their impulse and diameter.  Only a name with its delay (``C6-7``, the code printed on
  a motor) is settled for one of :data:`PREFERRED` (Estes, AeroTech, Cesaroni: the motors every
  hobby shop sells) when exactly one candidate is theirs, with a note naming the others.
* A delay the motor does not list is refused with the delays it has; an unknown name with the
  closest names of the database.
"""

from __future__ import annotations

import csv
import dataclasses
import difflib
import functools
import re
from dataclasses import dataclass
from pathlib import Path

from ...core.errors import InputError
from .motors import Motor, read_eng

#: short names of manufacturers (lower case) beside each one's full name, file stem and first word
ALIASES = {
    "at": ("AeroTech",), "aerotech": ("AeroTech",),
    "cti": ("Cesaroni Technology Inc.",), "cesaroni": ("Cesaroni Technology Inc.",),
    "estes": ("Estes", "Estes Industries, Inc."),
    "amw": ("Animal Motor Works",), "prox": ("AMW/ProX", "AMWProX"), "amw/prox": ("AMW/ProX",),
    "kosdon": ("Kosdon by AeroTech",), "scr": ("Southern Cross Rocketry",), "weco": ("WECO Feuerwerk",),
    "pml": ("Public Missiles, Ltd.",), "wch": ("West Coast Hybrids",), "loki": ("Loki Research",),
    "hypertek": ("HyperTEK",), "gorilla": ("Gorilla Rocket Motors",), "ratt": ("RATT Works",),
    "contrail": ("Contrail Rockets",), "ellis": ("Ellis Mountain",), "rocketvision": ("Rocketvision",),
    "skyripper": ("Sky Ripper Systems",), "roadrunner": ("Roadrunner Rocketry",),
}
#: the manufacturers a name with its delay is taken to mean when others make a motor of that name too
PREFERRED = ("Estes", "AeroTech", "Cesaroni Technology Inc.")

_DELAY = re.compile(r"^(?P<base>.+?)-(?P<delay>\d+(?:\.\d+)?|[Pp])$")
_DIGEST = re.compile(r"^[0-9a-fA-F]{32}$")


@dataclass(frozen=True)
class Entry:
    """One curve of the database: a row of ``index.csv`` (SI units but the header's mm)."""

    manufacturer: str
    designation: str
    common_name: str
    impulse_class: str
    total_impulse_ns: float
    average_thrust_n: float
    peak_thrust_n: float
    burn_time_s: float
    diameter_mm: float
    length_mm: float
    delays: str  # as in the RASP header: seconds joined by "-", P plugged
    launch_mass_kg: float
    propellant_kg: float
    type: str
    case_info: str
    digest: str
    file: str
    default_curve: bool
    notes: str
    row: int  # position in the index (and in its file's order)

    @property
    def name(self) -> str:
        return f"{self.manufacturer} {self.designation}"

    @property
    def delay_values(self) -> tuple:
        return tuple(float(d) for d in self.delays.split("-") if d.upper() != "P")

    @property
    def plugged_option(self) -> bool:
        return "P" in self.delays.upper().split("-")

    def lists_delay(self, delay) -> bool:
        """Whether the curve lists ``delay`` (seconds, or "P" for plugged)."""
        if delay == "P":
            return self.plugged_option
        return any(abs(d - delay) < 1e-9 for d in self.delay_values)

    def line(self) -> str:
        """One line for a list of candidates: manufacturer, designation, impulse, diameter, delays."""
        return (f"{self.name} ({self.impulse_class}, {self.total_impulse_ns:.3g} N s, {self.diameter_mm:g} mm, "
                f"delays {self.delays})")

    def describe(self) -> dict:
        d = dataclasses.asdict(self)
        d.pop("row")
        return d


def _row(i, r) -> Entry:
    return Entry(manufacturer=r["manufacturer"], designation=r["designation"], common_name=r["common_name"],
                 impulse_class=r["impulse_class"], total_impulse_ns=float(r["total_impulse_ns"]),
                 average_thrust_n=float(r["average_thrust_n"]), peak_thrust_n=float(r["peak_thrust_n"]),
                 burn_time_s=float(r["burn_time_s"]), diameter_mm=float(r["diameter_mm"]),
                 length_mm=float(r["length_mm"]), delays=r["delays"], launch_mass_kg=float(r["launch_mass_kg"]),
                 propellant_kg=float(r["propellant_kg"]), type=r["type"], case_info=r["case_info"],
                 digest=r["digest"].lower(), file=r["file"], default_curve=r["default_curve"] == "true",
                 notes=r["notes"], row=i)


@functools.lru_cache(maxsize=1)
def entries() -> tuple:
    """Every curve of the database (skipped ones, without a file, left out), in the index's order."""
    from ...data import path

    with open(path("motors-db", "index.csv"), newline="", encoding="utf-8") as fh:
        return tuple(_row(i, r) for i, r in enumerate(csv.DictReader(fh)) if r["file"])


@functools.lru_cache(maxsize=1)
def _by_digest() -> dict:
    """digest -> its first curve (two manufacturers' entries may hold one curve: Estes, Estes Industries)."""
    out: dict = {}
    for e in entries():
        out.setdefault(e.digest, e)
    return out


def manufacturers() -> list[str]:
    return sorted({e.manufacturer for e in entries()}, key=str.lower)


@functools.lru_cache(maxsize=1)
def _maker_words() -> dict:
    """lower-case word(s) -> manufacturers they name: the full name, the file stem, the first word, ALIASES."""
    out: dict[str, set] = {}
    for e in entries():
        m = e.manufacturer
        stem = Path(e.file).stem
        for w in (m, m.replace(",", "").replace(".", ""), stem, stem.replace("_", " "), m.split()[0]):
            out.setdefault(w.lower(), set()).add(m)
    for w, ms in ALIASES.items():
        out.setdefault(w, set()).update(ms)
    return out


def makers_named(word: str, exact_first: bool = False) -> set:
    """The manufacturers a word names (``AT``, ``Estes``, ``Cesaroni Technology Inc.``); empty if none.
    ``exact_first``: a manufacturer's own full name names that one only."""
    w = word.strip().lower()
    if exact_first:
        exact = {m for m in manufacturers() if m.lower() == w}
        if exact:
            return exact
    return set(_maker_words().get(w, ()))


def split_maker(spec: str):
    """(manufacturers, rest) of a name that starts with a manufacturer's name, else (None, spec)."""
    words = spec.split()
    for n in range(len(words) - 1, 0, -1):  # the longest manufacturer name first
        makers = makers_named(" ".join(words[:n]), exact_first=True)
        if makers:
            return makers, " ".join(words[n:])
    return None, spec


def _interpretations(name: str) -> list:
    """(designation, delay) readings of a name: as it is, and split at a trailing delay (``C6-5``)."""
    out = [(name.lower(), None)]
    m = _DELAY.match(name)
    if m:
        d = m["delay"]
        out.append((m["base"].lower(), "P" if d.upper() == "P" else float(d)))
    return out


def _named(spec: str):
    """(curves matched by name with the delay each reading asks, the readings) for a name."""
    makers, name = split_maker(spec.strip())
    pool = [e for e in entries() if makers is None or e.manufacturer in makers]
    readings = _interpretations(name)
    named = [(e, d) for n, d in readings for e in pool if n in (e.designation.lower(), e.common_name.lower())]
    return named, readings


def _pick(named) -> list:
    """One curve a motor (manufacturer and designation), with the delay asked: the default curve if
    it lists that delay, else the first curve of the motor that does; [] where none does."""
    motors: dict = {}
    for e, d in named:
        if d is None or e.lists_delay(d):
            motors.setdefault((e.manufacturer, e.designation), []).append((e, d))
    out = []
    for cands in motors.values():
        cands.sort(key=lambda ed: (not ed[0].default_curve, ed[0].row))
        out.append(cands[0])
    return sorted(out, key=lambda ed: (ed[0].total_impulse_ns, ed[0].row))


def find_motors(query: str) -> list[Entry]:
    """The database's motors a name matches (one curve each: the one :func:`resolve_motor` would
    take), by impulse; a digest gives its curve.  [] for a name the database does not know."""
    q = str(query).strip()
    if _DIGEST.match(q):
        e = _by_digest().get(q.lower())
        return [e] if e else []
    named, _ = _named(q)
    return [e for e, _ in _pick(named)]


def suggestions(name: str, n: int = 5) -> list[str]:
    """The database's names closest to ``name`` (manufacturer and designation)."""
    makers, rest = split_maker(name.strip())
    base = _interpretations(rest)[-1][0]
    keys: dict[str, list] = {}
    for e in entries():
        if e.default_curve and (makers is None or e.manufacturer in makers):
            for k in (e.designation.lower(), e.common_name.lower()):
                keys.setdefault(k, []).append(e)
    out: list[str] = []
    for k in difflib.get_close_matches(base, list(keys), n=n, cutoff=0.5):
        for e in keys[k]:
            if e.name not in out:
                out.append(e.name)
    return out[:n]


def is_database_name(spec) -> bool:
    """Whether the database knows a name or digest (a name may still be ambiguous)."""
    if not isinstance(spec, str) or not spec.strip():
        return False
    q = spec.strip()
    if _DIGEST.match(q):
        return q.lower() in _by_digest()
    return bool(_named(q)[0])


@functools.lru_cache(maxsize=None)
def _file_motors(file: str) -> tuple:
    from ...data import path

    return tuple(read_eng(path("motors-db", file)))


def curve(digest: str) -> Motor:
    """The Motor of one curve of the database, by its digest."""
    return motor_of_entry(_by_digest()[digest.lower()])


@functools.lru_cache(maxsize=None)
def motor_of_entry(e: Entry) -> Motor:
    """The Motor of one curve of the database (its file's entry of the same place)."""
    in_file = [x for x in entries() if x.file == e.file]
    m = _file_motors(e.file)[in_file.index(e)]
    return dataclasses.replace(m, maker=e.manufacturer, digest=e.digest, common_name=e.common_name,
                               source=f"{m.source} ({e.name}, digest {e.digest})")


def _with_delay(m: Motor, delay, notes=()) -> Motor:
    if delay == "P":
        return dataclasses.replace(m, plugged=True, delays=(), notes=tuple(notes))
    return dataclasses.replace(m, name_delay=delay, notes=tuple(notes))


def _name_delay(e: Entry, spec: str):
    """The delay a name gives the curve ``e`` (None when the whole name is its designation or common name)."""
    readings = _interpretations(split_maker(spec)[1]) if spec else []
    if not readings or readings[0][0] in (e.designation.lower(), e.common_name.lower()):
        return None
    return readings[1][1] if len(readings) > 1 else None


def _check_name_delay(e: Entry, delay, spec):
    if delay is not None and not e.lists_delay(delay):
        raise InputError("motor", spec, f"a delay {e.name} lists: {e.delays} (its delays in s joined by '-'; "
                         "P plugged)")


def database_motor(spec: str, digest: str | None = None) -> Motor:
    """The database's motor a name (or a digest) means, with the delay the name gives.

    ``digest`` (an .ork file's) picks its curve exactly when the database has it, the name then
    giving only the delay; else the name alone decides, with a note that the digest is unknown."""
    if not isinstance(spec, str):
        raise InputError("motor", spec, "a motor's name, such as C6-5, Estes C6 or AeroTech H128W")
    q = spec.strip()
    notes = []
    if digest is not None and str(digest).strip():
        e = _by_digest().get(str(digest).strip().lower())
        if e is not None:
            delay = _name_delay(e, q)
            _check_name_delay(e, delay, spec)
            return _with_delay(motor_of_entry(e), delay)
        notes.append(f"motor digest {digest} is not in the motor database: {q} is taken by its name")
    if _DIGEST.match(q):
        e = _by_digest().get(q.lower())
        if e is None:
            raise InputError("motor", spec, "a digest of a curve of the motor database (this one is not there)")
        return motor_of_entry(e)
    named, readings = _named(q)
    if not named and makers_named(q):
        raise InputError("motor", spec, f"a motor's designation after its manufacturer, e.g. '{q} "
                         f"{select(manufacturer=q)[0].designation}' (motionsim rocket motors --manufacturer "
                         f"'{q}' lists them)")
    if not named:
        close = suggestions(q)
        raise InputError("motor", spec, "a motor of the database (motionsim rocket motors lists them)"
                         + (f"; the closest names: {', '.join(close)}" if close else ""))
    picks = _pick(named)
    if not picks:
        asked = readings[1][1]
        lines = "\n".join("  " + e.line() for e, _ in _pick([(e, None) for e, _ in named]))
        what = "P (plugged)" if asked == "P" else f"{asked:g} s"
        raise InputError("motor", spec, f"a delay the motor lists; none of these lists {what}:\n{lines}")
    if len(picks) > 1:
        ours = [(e, d) for e, d in picks if e.manufacturer in PREFERRED]
        if len(readings) > 1 and len(ours) == 1:  # a code with its delay: the preferred maker's
            e, d = ours[0]
            others = ", ".join(x.name for x, _ in picks if x is not e)
            notes.append(f"motor {q} is taken to be the {e.name}; also made by: {others} "
                         f"(name the manufacturer to choose another)")
            return _with_delay(motor_of_entry(e), d, notes)
        lines = "\n".join("  " + e.line() for e, _ in picks)
        example = (ours or picks)[0][0]
        raise InputError("motor", spec, f"one motor: {len(picks)} match, name its manufacturer too "
                         f"(e.g. '{example.manufacturer} {q.split()[-1]}'):\n{lines}")
    e, d = picks[0]
    return _with_delay(motor_of_entry(e), d, notes)


def _looks_like_file(spec: str) -> bool:
    """A file's name: ``x.eng``, ``x.rse``, or one of them with ``:DESIGNATION``."""
    low = spec.lower()
    return low.endswith((".eng", ".rse")) or (":" in low and low.rsplit(":", 1)[0].endswith((".eng", ".rse")))


def _is_file(spec: str) -> bool:
    try:
        return Path(spec).is_file()
    except (OSError, ValueError):  # a name too long for a path, a NUL
        return False


def resolve_motor(spec: str, digest: str | None = None) -> Motor:
    """The motor ``--motor`` names: ``seed-c6``, a shipped name (``Estes_C6``), a file (``my.eng``,
    ``my.eng:C6``), a digest or a name of the database (``C6-5``, ``Estes C6``, ``AeroTech H128W``).

    ``digest`` (from an .ork file) picks the database's curve exactly (:func:`database_motor`)."""
    from .motors import SEED_NAME, load_motor, shipped_names

    if digest is None and isinstance(spec, str) and spec.strip():
        s = spec.strip()
        if (s.lower() == SEED_NAME or _looks_like_file(s)
                or s.lower() in {n.lower() for n in shipped_names()}):
            return load_motor(s)
        if not is_database_name(s) and _is_file(s):  # a file without a suffix
            return load_motor(s)
    try:
        return database_motor(spec, digest)
    except InputError as exc:
        if exc.accepted.startswith("a motor of the database"):
            raise InputError("motor", spec, "a shipped motor name (" + ", ".join(shipped_names()) + "), "
                             + exc.accepted + " or the path of a RASP .eng file") from None
        raise


def select(impulse_class=None, diameter_mm=None, manufacturer=None, search=None) -> list[Entry]:
    """The database's motors (one curve each, the default) that pass every filter given, by impulse.

    ``impulse_class``: a class letter or several, comma separated (``D``, ``1/2A``, ``C,D``);
    ``diameter_mm`` within 0.5 mm; ``manufacturer`` one of its names; ``search`` a text found in the
    manufacturer, designation, common name, type or case."""
    out = [e for e in entries() if e.default_curve]
    if impulse_class is not None:
        wanted = {c.strip().upper() for c in str(impulse_class).split(",") if c.strip()}
        known = {e.impulse_class.upper() for e in entries()}
        bad = sorted(wanted - known)
        if bad or not wanted:
            order = sorted(known, key=_class_order)
            raise InputError("--class", impulse_class, "impulse classes among " + ", ".join(order)
                             + " (comma separated)")
        out = [e for e in out if e.impulse_class.upper() in wanted]
    if diameter_mm is not None:
        out = [e for e in out if abs(e.diameter_mm - float(diameter_mm)) <= 0.5]
    if manufacturer is not None:
        makers = makers_named(str(manufacturer))
        if not makers:
            raise InputError("--manufacturer", manufacturer, "a manufacturer: " + ", ".join(manufacturers()))
        out = [e for e in out if e.manufacturer in makers]
    if search:
        s = str(search).lower()
        out = [e for e in out if s in " ".join((e.manufacturer, e.designation, e.common_name, e.type,
                                                e.case_info)).lower()]
    return sorted(out, key=lambda e: (e.total_impulse_ns, e.row))


def _class_order(c: str):
    fractions = {"1/8A": -3, "1/4A": -2, "1/2A": -1}
    return fractions.get(c, ord(c[0]) - ord("A") if c else 99)
