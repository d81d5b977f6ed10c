"""From a design to what the flight reads: reference size, damping and the tables by Mach and time.

:func:`load_design` opens a design (a TOML or OpenRocket file, a shipped example by name, or one
registered in memory: an upload, a :class:`~.components.Rocket` built in Python) once and keeps
it; :func:`aero_of` evaluates its aerodynamics on a uniform Mach grid at the launch site's air;
:func:`design_table` joins them with the motor's curve and the mass properties over the burn
into the one table the compiled flight reads (columns in :mod:`..physics`).
"""

from __future__ import annotations

import functools
import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ....core.errors import InputError
from .components import Rocket
from .layout import layout

#: the Mach grid's spacing and its least extent (rows beyond it, if the thrust curve is longer,
#: continue the grid)
MACH_DM = 0.02
MACH_MAX = 4.0

#: designs registered in memory (uploads, Python objects), by key
_MEMORY: dict[str, Design] = {}


@dataclass
class Design:
    """A loaded design: the laid-out rocket, the file's stored simulations (an .ork) and what reading
    it found worth saying."""

    rocket: Rocket
    simulations: list = field(default_factory=list)
    warnings: list = field(default_factory=list)
    source: str = ""

    def simulation(self, which):
        """A stored simulation by its number (1-based) or name."""
        sims = self.simulations
        if not sims:
            raise InputError("simulation", which, f"a design with stored simulations ({self.source} has none)")
        text = str(which).strip()
        if text.isdigit() and 1 <= int(text) <= len(sims):
            return sims[int(text) - 1]
        for s in sims:
            if s.name.lower() == text.lower():
                return s
        raise InputError("simulation", which, "a number from 1 to " + str(len(sims)) + " or one of: "
                         + "; ".join(s.name for s in sims))


@functools.lru_cache(maxsize=1)
def shipped_designs() -> dict[str, Path]:
    """The example designs shipped with motionsim, by name (``simple``)."""
    from ....data import path

    d = path("designs")
    if not d.is_dir():
        return {}
    return {p.stem: p for p in sorted(d.iterdir()) if p.suffix in (".toml", ".ork")}


def register(obj, name: str = "design") -> str:
    """Keep a design in memory and give its key (``design-...``), for a Python object or an upload's
    bytes (``name``'s suffix says .ork or .toml)."""
    if isinstance(obj, Rocket):
        key = f"design-{id(obj):x}"
        _MEMORY[key] = Design(rocket=layout(obj), source=obj.name or name)
        return key
    data = bytes(obj)
    key = "design-" + hashlib.sha256(data + name.encode()).hexdigest()[:24]
    if key not in _MEMORY:
        _MEMORY[key] = _read_bytes(data, name)
    return key


def known_design(name) -> bool:
    """Whether ``name`` is a shipped example's name or a key :func:`register` gave in this process
    (never a path: what a front end that opens no file named in a request accepts)."""
    if not isinstance(name, str):
        return False
    return name in _MEMORY or name in shipped_designs()


def forget(key: str) -> None:
    """Drop a registered design (a front end bounding the uploads it keeps)."""
    _MEMORY.pop(key, None)


def _read_bytes(data: bytes, name: str) -> Design:
    suffix = Path(name).suffix.lower()
    if suffix == ".toml":
        from .toml_io import read_toml

        try:
            data.decode("utf-8")
        except UnicodeDecodeError as e:
            raise InputError("design", name, "a TOML file in UTF-8") from e
        # the bytes, not their text: a one-line text without "=" would be taken for a file's path
        return Design(rocket=read_toml(data), source=name)
    if suffix == ".ork":
        from .ork import read_ork

        f = read_ork(data, name=name)
        return Design(rocket=f.rocket, simulations=list(f.simulations), warnings=list(f.warnings), source=name)
    raise InputError("design", name, "an OpenRocket .ork or a TOML .toml design")


@functools.lru_cache(maxsize=16)
def _load_file(path: str, mtime: float, size: int) -> Design:
    p = Path(path)
    if size > 20_000_000:
        raise InputError("design", path, "a design file under 20 MB")
    from ....io import read_input

    return _read_bytes(read_input(p, "design", "design file", limit=20_000_000), p.name)


def load_design(spec) -> Design:
    """A design from a key of :func:`register`, a shipped example's name or a file's path."""
    if isinstance(spec, Rocket):
        spec = register(spec)
    if not isinstance(spec, str) or not spec.strip():
        raise InputError("design", spec, "a design file (.ork or .toml) or a shipped example's name")
    spec = spec.strip()
    if spec in _MEMORY:
        return _MEMORY[spec]
    if spec.startswith("design-") and not Path(spec).exists():
        raise InputError("design", spec, "a design registered in this process (upload it again)")
    shipped = shipped_designs()
    if spec in shipped and not Path(spec).exists():
        p = shipped[spec]
    else:
        p = Path(spec)
    if not p.is_file():
        raise InputError("design", spec, "an existing .ork or .toml file, or a shipped example: "
                         + (", ".join(shipped) or "none"))
    st = p.stat()
    return _load_file(str(p.resolve()), st.st_mtime, st.st_size)


_EDITED: dict = {}


def design_for(prm) -> Design:
    """The design a RocketParams flies: its file's, with the parts its edit fields change (fin span
    and chords, nose length, nose weight), so that sweeps and Monte Carlo runs can vary them."""
    import copy

    from .components import FinSet, MassComponent, NoseCone

    base = load_design(prm.design)
    edits = prm.design_edits()
    if not edits:
        return base
    key = (id(base), edits)
    hit = _EDITED.get(key)
    if hit is not None and hit[0] is base:
        return hit[1]
    rocket = copy.deepcopy(base.rocket)
    e = dict(edits)
    fins = [c for c in rocket.walk() if isinstance(c, FinSet) and c.shape != "freeform"]
    noses = [c for c in rocket.external() if isinstance(c, NoseCone)]
    for name, what in (("fin_span_m", fins), ("fin_root_chord_m", fins), ("fin_tip_chord_m", fins),
                       ("nose_length_m", noses), ("nose_weight_kg", noses)):
        if name in e and not what:
            raise InputError(name, e[name], f"a design with a {'fin set (not free-form)' if what is fins else 'nose cone'}")
    for c in fins:
        if "fin_span_m" in e:
            c.span_m = e["fin_span_m"]
        if "fin_root_chord_m" in e:
            c.root_chord_m = e["fin_root_chord_m"]
        if "fin_tip_chord_m" in e and c.shape == "trapezoidal":
            c.tip_chord_m = e["fin_tip_chord_m"]
        c.validate()
    if noses and "nose_length_m" in e:
        noses[0].length_m = e["nose_length_m"]
    if noses and e.get("nose_weight_kg"):
        n = noses[0]
        n.children.append(MassComponent(name="nose weight", mass_kg=e["nose_weight_kg"], length_m=0.0, radius_m=0.0,
                                        position=n.length_m * 0.6, position_from="top"))
    d = Design(rocket=layout(rocket), simulations=base.simulations, warnings=base.warnings,
               source=base.source)
    if len(_EDITED) > 512:
        _EDITED.clear()
    _EDITED[key] = (base, d)
    return d


# ---- air at the site, and the aerodynamic tables ----------------------------------------------

def site_air(site_altitude_m: float = 0.0, isa: bool = True, density: float | None = None):
    """(density, speed of sound, kinematic viscosity) at the launch site: ISA, or 15 C at a given density."""
    h = site_altitude_m if isa else 0.0
    temp = max(288.15 - 0.0065 * min(h, 11000.0), 216.65)
    pres = 101325.0 * (temp / 288.15) ** 5.255877
    rho = pres / (287.05287 * temp) if isa or density is None else density
    mu = 1.458e-6 * temp ** 1.5 / (temp + 110.4)  # Sutherland's law
    return rho, math.sqrt(1.4 * 287.05287 * temp), mu / rho


@dataclass(frozen=True)
class Aero:
    """A design's aerodynamics for the flight: reference area and diameter, damping coefficient,
    and the columns on the Mach grid ``machs``."""

    area: float
    diameter: float
    damping: float
    machs: np.ndarray
    cn_alpha: np.ndarray
    cp: np.ndarray
    cd_off: np.ndarray
    cd_on: np.ndarray
    cd_friction: np.ndarray
    cd_pressure: np.ndarray
    cd_base: np.ndarray
    body_lift_k: float = 0.0
    body_lift_cp: float = 0.0
    cn_alpha_body: float = 0.0
    cp_body: float = 0.0

    def at(self, name: str, mach) -> np.ndarray:
        return np.interp(mach, self.machs, getattr(self, name))

    def cp_at(self, mach, alpha) -> np.ndarray:
        """The CP at Mach number and angle of attack (rad): body lift moves it as the angle grows."""
        from .aero import cp_with_alpha

        return cp_with_alpha(self.at("cn_alpha", mach), self.at("cp", mach), self.cn_alpha_body, self.cp_body,
                             self.body_lift_k, self.body_lift_cp, alpha)


def mach_grid(rows: int = 0) -> np.ndarray:
    n = max(int(round(MACH_MAX / MACH_DM)) + 1, rows)
    return MACH_DM * np.arange(n)


_AERO: dict = {}


def aero_of(design: Design, site_altitude_m: float = 0.0, isa: bool = True, rows: int = 0) -> Aero:
    """The design's :class:`Aero` at the site's air (cached per design and site)."""
    from . import aero

    key = (id(design), round(site_altitude_m, 3), isa, rows)
    hit = _AERO.get(key)
    if hit is not None and hit[0] is design:
        return hit[1]
    rocket = design.rocket
    _, a, nu = site_air(site_altitude_m, isa)
    machs = mach_grid(rows)
    tab = aero.tables(rocket, machs, speed_of_sound=a, kinematic_viscosity=nu)
    area, diameter = aero.reference(rocket)
    out = Aero(area=area, diameter=diameter, damping=float(aero.damping(rocket)), machs=machs,
               cn_alpha=np.asarray(tab["cn_alpha"], float), cp=np.asarray(tab["cp_m"], float),
               cd_off=np.asarray(tab["cd_off"], float), cd_on=np.asarray(tab["cd_on"], float),
               cd_friction=np.asarray(tab["cd_friction"], float), cd_pressure=np.asarray(tab["cd_pressure"], float),
               cd_base=np.asarray(tab["cd_base"], float), body_lift_k=float(tab["body_lift_k"][0]),
               body_lift_cp=float(tab["body_lift_cp_m"][0]), cn_alpha_body=float(tab["cn_alpha_body"][0]),
               cp_body=float(tab["cp_body_m"][0]))
    for name in ("cn_alpha", "cp", "cd_off", "cd_on"):
        col = getattr(out, name)
        if not np.all(np.isfinite(col)):
            raise InputError("design", design.source, f"a rocket whose {name} is finite at every Mach number")
    if len(_AERO) > 512:
        _AERO.clear()
    _AERO[key] = (design, out)
    return out


_TABLES: dict = {}
_STRUCTURE: dict = {}


def _structure(design: Design):
    """The design's mass without motors (kept per design)."""
    from .mass import structure

    hit = _STRUCTURE.get(id(design))
    if hit is None or hit[0] is not design:
        if len(_STRUCTURE) > 512:
            _STRUCTURE.clear()
        hit = _STRUCTURE[id(design)] = (design, structure(design.rocket))
    return hit[1]


def design_table(design: Design, motor, time, thrust, impulse, site_altitude_m=0.0, isa=True):
    """:func:`build_table`, kept per design, motor and site (a sweep packs many runs of one design);
    the table returned is the caller's own copy."""
    key = (id(design), id(motor), round(float(site_altitude_m), 3), bool(isa))
    hit = _TABLES.get(key)
    if hit is None or hit[0] is not design or hit[1] is not motor:
        if len(_TABLES) > 256:
            _TABLES.clear()
        hit = (design, motor, build_table(design, motor, time, thrust, impulse, site_altitude_m, isa))
        _TABLES[key] = hit
    tab, aero, struct, damp = hit[2]
    return tab.copy(), aero, struct, damp


def build_table(design: Design, motor, time, thrust, impulse, site_altitude_m=0.0, isa=True):
    """The flight's table for a design: thrust and impulse by time (rows past the curve's end hold
    them), mass, inertia and CG by time, and the aerodynamic columns by Mach (row k: Mach k * MACH_DM).

    Returns (table, aero, structure mass, pitch-damping coefficient about the CG at launch: the
    published method; OpenRocket 24.12 takes it about the nose tip)."""
    from .mass import flight_table, structure

    n_t = time.size
    rows = max(n_t, int(round(MACH_MAX / MACH_DM)) + 1)
    aero = aero_of(design, site_altitude_m, isa, rows)
    # the time columns fill rows 0..n_t-1 (the flight reads them up to its T_LAST_ROW); the rows
    # below repeat the last, so that the array is a plain table to anyone else who reads it
    t = np.empty(rows)
    t[:n_t] = time
    t[n_t:] = time[-1]
    tab = np.zeros((rows, 10))
    tab[:, 0] = t
    tab[:n_t, 1] = thrust
    tab[:n_t, 2] = impulse
    tab[n_t:, 2] = impulse[-1]
    mp = flight_table(design.rocket, motor, time)
    for col, name in ((3, "mass"), (4, "inertia"), (5, "cg")):
        tab[:n_t, col] = mp[name]
        tab[n_t:, col] = mp[name][-1]
    tab[:, 6] = aero.cn_alpha[:rows]
    tab[:, 7] = aero.cp[:rows]
    tab[:, 8] = aero.cd_off[:rows]
    tab[:, 9] = aero.cd_on[:rows]
    from . import aero as aero_mod

    return tab, aero, structure(design.rocket), float(aero_mod.damping(design.rocket, about_m=float(mp["cg"][0])))


# ---- a stored simulation's conditions (its recovery: ..recovery.design_devices) ----------------------------------------------

#: the fields a stored simulation sets, when a run leaves them at their defaults
SIMULATION_FIELDS = ("motor", "delay_s", "rod_length_m", "angle_deg", "wind_mps", "site_altitude_m", "wind_turbulence",
                     "wind_profile", "wind_angle_deg", "gravity_model", "latitude_deg", "stage_motors")


def simulation_values(sim) -> dict:
    """A stored .ork simulation's launch conditions and motor as RocketParams fields (the sustainer's
    motor; the rod's angle from the vertical becomes the elevation; its turbulence, its multilevel
    wind as a table above the site, the rod's direction to the wind, and OpenRocket's WGS84 gravity
    at its latitude)."""
    from ..wind import inline_profile

    c = sim.conditions
    out = {"rod_length_m": float(c.rod_length_m), "angle_deg": 90.0 - float(c.rod_angle_deg),
           "wind_mps": float(c.wind_speed_mps), "site_altitude_m": float(c.site_altitude_m),
           "wind_turbulence": float(c.wind_turbulence), "gravity_model": "wgs84", "latitude_deg": float(c.latitude_deg)}
    wind_from = float(c.wind_direction_deg)
    if c.wind_model == "multilevel" and c.wind_levels:
        shift = float(c.site_altitude_m) if c.wind_levels_ref == "msl" else 0.0
        levels = sorted((a - shift, s, d) for a, s, d, _sd in c.wind_levels)
        out["wind_profile"] = inline_profile(levels)
        del out["wind_mps"]
        wind_from = levels[0][2]
    if not c.launch_into_wind and c.rod_angle_deg != 0.0:
        # the flight's plane holds the rod's lean (a vertical rod's: the wind's)
        out["wind_angle_deg"] = (float(c.rod_direction_deg) - wind_from + 180.0) % 360.0 - 180.0
    motors = sorted(sim.motors, key=lambda m: m.stage)
    if motors:
        m = motors[0]
        out["motor"] = _motor_name(m)
        if m.delay_s is not None and math.isfinite(m.delay_s):
            out["delay_s"] = float(m.delay_s)
    below = [m for m in motors[1:] if m.stage in (sim.active_stages or [m.stage])]
    if below:
        out["stage_motors"] = "; ".join(_motor_name(m) for m in below)
    return out


def _motor_name(m) -> str:
    """The shortest name of the database that gives the stored motor's very curve (a designation
    can have several): with its delay, without, else the curve's digest."""
    from ....core.errors import MotionsimError
    from ..motordb import database_motor

    for name in (m.name, f"{m.manufacturer} {m.designation}"):
        try:  # (the database only: a name from a file never opens a file)
            if not m.digest or database_motor(name).digest == m.digest:
                return name
        except MotionsimError:
            continue
    return m.digest


def apply_defaults(prm) -> dict:
    """The fields a stored simulation (``prm.simulation``) sets on ``prm`` (a RocketParams) where they
    are left at their defaults."""
    from dataclasses import fields as dc_fields

    d = load_design(prm.design)  # (a design that cannot be read is refused as the Params are made)
    if prm.simulation is None:
        return {}
    defaults = {f.name: f.default for f in dc_fields(prm)}
    values = simulation_values(d.simulation(prm.simulation))
    if prm.motor != defaults["motor"]:
        values.pop("delay_s", None)  # the stored delay is its motor's: another motor keeps its own
    out = {}
    for name, v in values.items():
        if getattr(prm, name) == defaults[name] and v != defaults[name]:
            out[name] = v
    return out


# ---- stability ---------------------------------------------------------------------------------

#: the margins a rocketeer is warned about (calibers): below it unstable, above it over-stable
MARGIN_LOW, MARGIN_HIGH = 1.0, 3.0


def launch_figures(design: Design, aero: Aero, cg: float) -> dict:
    """The design's figures before it flies, with its motor loaded (CG ``cg``): CG and CP (at Mach 0),
    the margin at launch, reference diameter, Cd at Mach 0.3, normal-force slope, dry mass, motors."""
    from .mass import motor_count

    cp = float(aero.at("cp", 0.0))
    return {"cg_m": cg, "cp_m": cp, "reference_diameter_m": aero.diameter,
            "margin_launch_cal": (cp - cg) / aero.diameter, "cd_mach03": float(aero.at("cd_off", 0.3)),
            "cn_alpha": float(aero.at("cn_alpha", 0.0)), "dry_mass_kg": float(_structure(design).mass),
            "motors": motor_count(design.rocket)}


def stability(res, prm, cg_table, cp_by_mach, dm) -> dict:
    """CP, CG and the stability margin (calibers) at launch, at rod exit and the least in powered and
    coasting flight up to apogee; the drag coefficient at Mach 0.3 (motor off).  ``cg_table``: (times,
    CG) over the burn; ``cp_by_mach``: the CP on the Mach grid of spacing ``dm``."""
    d = design_for(prm)
    aero = aero_of(d, prm.site_altitude_m, prm.atmosphere == "isa", cp_by_mach.size)
    dref = aero.diameter

    def cg_at(t):
        return np.interp(t, cg_table[0], cg_table[1])

    out = launch_figures(d, aero, float(cg_at(0.0)))
    # in flight the CP is taken at the angle of attack (body lift moves it forward), as OpenRocket's
    # stored margin is
    rod = res.event("rod_clear")
    if rod is not None:
        mach = float(np.interp(rod.t, res.t, res["mach"]))
        alpha = math.radians(float(np.interp(rod.t, res.t, res["alpha"])))
        out["margin_rod_cal"] = float((aero.cp_at(mach, alpha) - cg_at(rod.t)) / dref)
    else:
        out["margin_rod_cal"] = None
    t = res.t
    ap = res.event("apogee")
    t_top = ap.t if ap is not None else t[-1]
    # the powered and coasting climb, while the air flows well past the fins (above 10 m/s)
    sel = (t >= (rod.t if rod is not None else 0.0)) & (t <= t_top) & (res["airspeed"] > 10.0)
    if sel.any():
        margin = (aero.cp_at(res["mach"][sel], np.radians(res["alpha"][sel])) - cg_at(t[sel])) / dref
        out["margin_min_cal"] = float(np.min(margin))
    else:
        out["margin_min_cal"] = None
    return out


def stability_warnings(fig: dict, prm) -> list[str]:
    """What a rocketeer is told about the margin."""
    out = []
    m = fig.get("margin_rod_cal")
    m = fig["margin_launch_cal"] if m is None else m
    if m < 0:
        out.append(f"unstable: the centre of pressure is {abs(m):.2f} calibers ahead of the centre of gravity "
                   "(it will tumble): add nose weight or larger fins")
    elif m < MARGIN_LOW:
        out.append(f"marginally stable: {m:.2f} calibers at rod exit (at least {MARGIN_LOW:g} is the rule): add nose "
                   "weight or larger fins")
    elif m > MARGIN_HIGH:
        out.append(f"over-stable: {m:.2f} calibers at rod exit (above about {MARGIN_HIGH:g}): it will weathercock "
                   "strongly into any wind")
    return out
