"""Rocket motors: RASP ``.eng`` thrust curves and the seed's own table.

The RASP format (the one thrustcurve.org, OpenRocket and RocketPy read)::

    ; comment lines start with a semicolon
    C6 18 70 0-3-5-7 0.0108 0.0231 Estes
    0.031 0.946
    ...
    1.86 0

* a header of 7 fields: designation, diameter (mm), length (mm), delays
  (dash separated seconds, ``P`` for a plugged motor, ``0`` for a booster),
  propellant mass (kg), loaded motor mass (kg), manufacturer;
* then time (s) / thrust (N) rows, time increasing; the point (0, 0) is implied
  when the first row is later than t = 0, and the last row has zero thrust
  (the burnout);
* line endings may be CRLF; several motors may follow one another in a file
  (a new header line starts the next motor).

Mass falls in proportion to the impulse delivered (the usual assumption of
RASP, OpenRocket and RocketPy when only the propellant mass is known).

The seed's listing 3 carries its own table (time, thrust, mass, moment of
inertia) in DATA lines 960-970: it ships as ``data/tables/seed_c6.csv`` and is
the built-in motor ``seed-c6``.  Its masses are those of the whole rocket, so
as a motor it is the propellant only (12.5 g; the spent casing is in the
listing's burnt-out 33.3 g, the default dry mass of ``motionsim rocket``).  The
listing has no ejection; ``seed-c6`` is given the delays of the Estes C6 it
describes (0, 3, 5, 7 s) so that a parachute can be tried with it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np

from ...core.errors import InputError

SEED_NAME = "seed-c6"


@dataclass(frozen=True)
class Motor:
    """A thrust curve with its masses. ``time``/``thrust`` start at (0, 0) (implied) or the table's first row."""

    designation: str
    diameter_m: float
    length_m: float
    delays: tuple  # seconds (floats); empty for a plugged motor ("P")
    propellant_kg: float
    total_kg: float
    maker: str
    time: np.ndarray
    thrust: np.ndarray
    source: str = ""
    plugged: bool = False
    #: the seed's table only: whole-rocket mass and inertia at each row
    mass_table: np.ndarray | None = field(default=None, repr=False)
    inertia_table: np.ndarray | None = field(default=None, repr=False)
    #: a motor of the database (:mod:`.motordb`): OpenRocket's digest of the curve, its common name,
    #: the delay its name gave (``C6-5``: 5 s; None when the name gave none) and notes on the choice
    digest: str = ""
    common_name: str = ""
    name_delay: float | None = None
    notes: tuple = ()

    @property
    def manufacturer(self) -> str:
        return self.maker

    @cached_property
    def cumulative_impulse(self) -> np.ndarray:
        """Impulse delivered up to each row (trapezoid rule: exact for the piecewise-linear curve).

        Computed once per motor (a sweep packs thousands of runs of the same motor); read-only."""
        dt = np.diff(self.time)
        ci = np.concatenate([[0.0], np.cumsum(0.5 * dt * (self.thrust[1:] + self.thrust[:-1]))])
        ci.setflags(write=False)
        return ci

    @cached_property
    def total_impulse(self) -> float:
        return float(self.cumulative_impulse[-1])

    @property
    def burnout_time(self) -> float:
        """Time after which the thrust stays zero (the last row with thrust, or its zero row)."""
        nz = np.nonzero(self.thrust > 0)[0]
        if nz.size == 0:
            return 0.0
        i = nz[-1]
        return float(self.time[min(i + 1, self.time.size - 1)])

    @property
    def peak_thrust(self) -> float:
        return float(self.thrust.max())

    @property
    def peak_time(self) -> float:
        return float(self.time[int(np.argmax(self.thrust))])

    @property
    def average_thrust(self) -> float:
        tb = self.burnout_time
        return self.total_impulse / tb if tb > 0 else 0.0

    @property
    def impulse_class(self) -> str:
        """NAR letter: A up to 2.5 N s, each letter doubling (1/2A, 1/4A below).

        A 1 % allowance keeps a nominal 10 N s motor (the seed's 10.01 N s) a C.
        """
        it = self.total_impulse / 1.01
        if it <= 0.3125:
            return "1/8A"
        if it <= 0.625:
            return "1/4A"
        if it <= 1.25:
            return "1/2A"
        k = max(0, math.ceil(math.log2(it / 2.5)))
        return chr(ord("A") + k)

    def thrust_at(self, t):
        return np.interp(t, self.time, self.thrust, left=0.0, right=0.0)

    def impulse_at(self, t):
        """Impulse delivered by time t (exact for the linear interpolation of the curve)."""
        t = np.asarray(t, float)
        ci = self.cumulative_impulse
        i = np.clip(np.searchsorted(self.time, t, side="right") - 1, 0, self.time.size - 2)
        t0, f0 = self.time[i], self.thrust[i]
        s = (self.thrust[i + 1] - f0) / (self.time[i + 1] - self.time[i])
        tau = np.clip(t, self.time[0], self.time[-1]) - t0
        return ci[i] + f0 * tau + 0.5 * s * tau * tau

    def mass_at(self, t):
        """Motor mass at t: the loaded mass less the propellant in proportion to the impulse delivered."""
        it = self.total_impulse
        frac = self.impulse_at(t) / it if it > 0 else 0.0
        return self.total_kg - self.propellant_kg * frac

    def check_delay(self, delay_s: float) -> float:
        if self.plugged:
            raise InputError("delay_s", delay_s, f"no delay: {self.designation} is plugged (P), it has no ejection charge")
        if not any(abs(delay_s - d) < 1e-9 for d in self.delays):
            raise InputError("delay_s", delay_s, f"one of the delays of {self.designation}: "
                             + ", ".join(f"{d:g}" for d in self.delays) + " s")
        return float(delay_s)

    def describe(self) -> dict:
        return {
            "designation": self.designation, "maker": self.maker, "class": self.impulse_class,
            "diameter_mm": self.diameter_m * 1000, "length_mm": self.length_m * 1000,
            "delays_s": "P" if self.plugged else list(self.delays),
            "propellant_kg": self.propellant_kg, "total_kg": self.total_kg,
            "total_impulse_ns": self.total_impulse, "peak_thrust_n": self.peak_thrust,
            "average_thrust_n": self.average_thrust, "burnout_time_s": self.burnout_time,
            "source": self.source,
        }


# ---------------------------------------------------------------------------
# RASP .eng parser
# ---------------------------------------------------------------------------

def _num(text, field_name, where, lo=None, positive=False):
    try:
        v = float(text)
    except ValueError:
        raise InputError(field_name, text, "a number", where) from None
    if not math.isfinite(v):
        raise InputError(field_name, text, "a finite number", where)
    if positive and v <= 0:
        raise InputError(field_name, text, "a number > 0", where)
    if lo is not None and v < lo:
        raise InputError(field_name, text, f"a number >= {lo:g}", where)
    return v


def _parse_delays(text, where):
    t = text.strip()
    if t.upper() == "P":
        return (), True
    parts = t.split("-")
    out = []
    for part in parts:
        if part.upper() == "P":  # some files list e.g. 3-5-P
            continue
        try:
            d = float(part)
        except ValueError:
            raise InputError("delays", text, "delays in seconds separated by '-' (e.g. 0-3-5-7) or P", where) from None
        if not math.isfinite(d) or d < 0:
            raise InputError("delays", text, "delays >= 0 s separated by '-' (e.g. 0-3-5-7) or P", where)
        out.append(d)
    return tuple(out), False


def _looks_like_header(fields):
    if len(fields) < 2:
        return False
    try:
        float(fields[0])
        return False
    except ValueError:
        return True


def parse_eng(text: str, source: str = "<text>") -> list[Motor]:
    """Parse RASP ``.eng`` text; every error names the source and its line number."""
    motors: list[Motor] = []
    header = None
    rows: list[tuple[float, float]] = []
    header_line = 0
    last_line = 0

    def where(n):
        return f"{source} line {n}"

    def finish():
        nonlocal header, rows
        if header is None:
            return
        hd = header
        if not rows:
            raise InputError("thrust rows", 0, "time/thrust rows after the header", where(header_line))
        t = [r[0] for r in rows]
        f = [r[1] for r in rows]
        if t[0] > 0:
            t.insert(0, 0.0)
            f.insert(0, 0.0)
        if f[-1] != 0.0:
            raise InputError("thrust", f"{f[-1]:g}", "a last row with zero thrust (the burnout)", where(rows_lines[-1]))
        motors.append(Motor(designation=hd["designation"], diameter_m=hd["diameter"] / 1000,
                            length_m=hd["length"] / 1000, delays=hd["delays"], propellant_kg=hd["prop"],
                            total_kg=hd["total"], maker=hd["maker"], time=np.array(t), thrust=np.array(f),
                            source=source, plugged=hd["plugged"]))
        header = None
        rows = []

    rows_lines: list[int] = []
    lines = text.replace("\r\n", "\n").replace("\r", "\n").split("\n")
    for n, raw in enumerate(lines, start=1):
        line = raw.strip()
        if line:
            last_line = n
        if not line or line.startswith(";"):
            continue
        if ";" in line:  # trailing comment
            line = line.split(";", 1)[0].strip()
            if not line:
                continue
        fields = line.split()
        if _looks_like_header(fields):
            finish()
            if len(fields) < 7:
                raise InputError("header", line, "7 fields: designation, diameter mm, length mm, delays, "
                                 "propellant kg, total kg, maker", where(n))
            w = where(n)
            diameter = _num(fields[1], "diameter (mm)", w, positive=True)
            length = _num(fields[2], "length (mm)", w, positive=True)
            delays, plugged = _parse_delays(fields[3], w)
            prop = _num(fields[4], "propellant mass (kg)", w, lo=0.0)
            total = _num(fields[5], "total mass (kg)", w, positive=True)
            if prop > total:
                raise InputError("propellant mass (kg)", fields[4],
                                 f"no more than the total mass {fields[5]} kg", w)
            header = {"designation": fields[0], "diameter": diameter, "length": length, "delays": delays,
                      "plugged": plugged, "prop": prop, "total": total, "maker": " ".join(fields[6:])}
            header_line = n
            rows_lines = []
            continue
        if header is None:
            raise InputError("line", line, "a header (designation diameter length delays propellant total maker) "
                             "before the thrust rows", where(n))
        if len(fields) != 2:
            raise InputError("row", line, "two numbers: time (s) and thrust (N)", where(n))
        t = _num(fields[0], "time (s)", where(n), lo=0.0)
        f = _num(fields[1], "thrust (N)", where(n), lo=0.0)
        if rows and not t > rows[-1][0]:
            raise InputError("time (s)", fields[0], f"a time after the previous row's {rows[-1][0]:g} s", where(n))
        rows.append((t, f))
        rows_lines.append(n)
    if header is None and not motors:
        raise InputError("file", source, "a RASP .eng file: a 7-field header line and time/thrust rows",
                         where(max(last_line, 1)))
    finish()
    return motors


def read_eng(path) -> list[Motor]:
    from ...io import read_input

    path = Path(path)
    data = read_input(path, "motor", ".eng file")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError:
        text = data.decode("latin-1")
    return parse_eng(text, str(path))


# ---------------------------------------------------------------------------
# RockSim .rse (XML): cheap to read, so read it
# ---------------------------------------------------------------------------

def read_rse(path) -> list[Motor]:
    import xml.etree.ElementTree as ET

    from ...io import read_input

    path = Path(path)
    data = read_input(path, "motor", ".rse file")
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        raise InputError("motor", str(path), f"a RockSim .rse XML file ({exc})") from None
    out = []
    for eng in root.iter("engine"):
        a = eng.attrib
        code = a.get("code", "?")
        w = f"{path} engine {code}"
        try:
            pts = [(float(d.attrib["t"]), float(d.attrib["f"])) for d in eng.iter("eng-data")]
        except (KeyError, ValueError) as exc:
            raise InputError("engine", code, f"complete eng-data rows ({exc})", str(path)) from None
        # the same rules as a RASP file: numbers finite, sizes > 0, time increasing, thrust >= 0
        diameter = _num(a.get("dia", "0"), "dia (mm)", w, positive=True)
        length = _num(a.get("len", "0"), "len (mm)", w, positive=True)
        prop = _num(a.get("propWt", "0"), "propWt (g)", w, lo=0.0)
        total = _num(a.get("initWt", "0"), "initWt (g)", w, positive=True)
        if prop > total:
            raise InputError("propWt (g)", a.get("propWt"), f"no more than initWt {a.get('initWt')} g", w)
        delays, plugged = _parse_delays(a.get("delays", "P").replace(",", "-"), w)
        if not pts:
            raise InputError("eng-data", 0, "time/thrust rows (<eng-data t=... f=...>)", w)
        for i, (ti, fi) in enumerate(pts):
            _num(repr(ti), "eng-data t (s)", f"{w} row {i + 1}", lo=0.0)
            _num(repr(fi), "eng-data f (N)", f"{w} row {i + 1}", lo=0.0)
            if i and not ti > pts[i - 1][0]:
                raise InputError("eng-data t (s)", ti, f"a time after the previous row's {pts[i - 1][0]:g} s",
                                 f"{w} row {i + 1}")
        if pts[-1][1] != 0.0:
            raise InputError("eng-data f (N)", pts[-1][1], "a last row with zero thrust (the burnout)", w)
        t = np.array([p[0] for p in pts])
        f = np.array([p[1] for p in pts])
        if t[0] > 0:
            t, f = np.r_[0.0, t], np.r_[0.0, f]
        out.append(Motor(designation=code, diameter_m=diameter / 1000, length_m=length / 1000, delays=delays,
                         propellant_kg=prop / 1000, total_kg=total / 1000, maker=a.get("mfg", ""),
                         time=t, thrust=f, source=str(path), plugged=plugged))
    if not out:
        raise InputError("file", str(path), "an .rse file with at least one <engine>")
    return out


# ---------------------------------------------------------------------------
# the seed's table and name resolution
# ---------------------------------------------------------------------------

def seed_c6() -> Motor:
    """Listing 3's DATA as a motor (see SEED-NOTES: 0 N at 1.7 s)."""
    from ...core.tables import Table
    from ...data import path

    tab = Table.from_csv(path("tables", "seed_c6.csv"), "t_s", ["thrust_n", "mass_kg", "inertia_kgm2"])
    t = tab.x
    f = tab.column("thrust_n")
    m = tab.column("mass_kg")
    # the table starts at 5.6 N at t = 0 (no implied (0, 0): the listing reads it as printed)
    keep = t <= 1.7 + 1e-12  # the (100, 0) row only holds the values; the curve ends at burnout
    prop = float(m[0] - m[-1])
    return Motor(designation="seed-c6", diameter_m=0.018, length_m=0.070, delays=(0.0, 3.0, 5.0, 7.0),
                 propellant_kg=prop, total_kg=prop, maker="BYTE 1978 listing 3 (an Estes C6)",
                 time=np.array(t[keep]), thrust=np.array(f[keep]), source=str(path("tables", "seed_c6.csv")),
                 mass_table=np.column_stack([t, m]), inertia_table=np.column_stack([t, tab.column("inertia_kgm2")]))


def motor_dir() -> Path:
    from ...data import path

    return path("motors")


def shipped_names() -> list[str]:
    d = motor_dir()
    return [SEED_NAME] + sorted(p.stem for p in d.iterdir() if p.suffix in (".eng", ".rse"))


def load_motor(spec: str, designation: str | None = None) -> Motor:
    """A motor from a shipped name (``seed-c6``, ``Estes_C6``), a file path, or ``file.eng:DESIGNATION``."""
    if not isinstance(spec, str) or not spec.strip():
        raise InputError("motor", spec, "a shipped motor name (" + ", ".join(shipped_names()) + ") or an .eng file")
    spec = spec.strip()
    if spec.lower() == SEED_NAME:
        return seed_c6()
    if ":" in spec and not Path(spec).exists() and not (len(spec) > 1 and spec[1] == ":"):
        spec, designation = spec.rsplit(":", 1)
    p = Path(spec)
    if not p.exists():
        d = motor_dir()
        for cand in (d / spec, d / f"{spec}.eng", d / f"{spec}.rse"):
            if cand.is_file():
                p = cand
                break
        else:
            lower = {q.stem.lower(): q for q in d.iterdir() if q.suffix in (".eng", ".rse")}
            if spec.lower() in lower:
                p = lower[spec.lower()]
            else:
                raise InputError("motor", spec, "a shipped motor name (" + ", ".join(shipped_names())
                                 + ") or the path of a RASP .eng file")
    motors = read_rse(p) if p.suffix.lower() == ".rse" else read_eng(p)
    if designation is None:
        return motors[0]
    for m in motors:
        if m.designation.lower() == designation.lower():
            return m
    raise InputError("designation", designation, "one of " + ", ".join(m.designation for m in motors), str(p))
