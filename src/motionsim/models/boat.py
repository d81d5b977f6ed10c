"""Boat heave, roll (and pitch) in waves: part 4's hull of "bottles".

Description
    A hull is cut into vertical "bottles" (part 4, figure 3).  Each bottle ``i``
    sits at ``x_i`` across the hull (and ``yl_i`` along it, for a 3-D grid
    hull) from the centre of gravity, reaches ``draft_i`` below the
    equilibrium waterline and has a buoyancy factor ``k_i = area_i * rho * g``
    (newtons per metre of immersion).  Its immersion is the water surface at
    the bottle minus the bottle's height::

        d_i = ((draft_i - z) - sin(r) x_i) - sin(p) yl_i + w(t, x_i, yl_i)

    and it pushes up with ``k_i * max(d_i, 0)``: a bottle out of the water
    gives no force (never a negative one).  Forces are summed for heave,
    moments ``x_i F_i`` for roll (``yl_i F_i`` for pitch), and divided by the
    mass and the moments of inertia.  A half-section is mirrored (right bottle
    at +x, left at -x, in the listing's order).  Roll from lateral sections;
    pitch from longitudinal ones is the same model with other data (the angle
    is then the pitch angle).  A grid of columns gives heave, roll and pitch
    together.

    The water surface is a sum of sine components kept in ``tab``::

        w = sum_c a_c sin(two_pi (t / T_c + (x cos b + yl sin b) / L_c) + phase_c)

    one component for the seed's regular wave, many for an irregular sea
    (Pierson-Moskowitz or JONSWAP, seeded), so the physics stays one scalar
    ``deriv``.

    The classic configuration (``classic_params()``, listing 4) is the same
    function with the listing's numbers and quirks as flags: ``two_pi =
    6.28318``, bottle area 0.01 m^2 and "density" 1.03, mass ``sum 2 k/g y``
    and the moment of inertia summed as line 218 prints it, ``I = sum 2 m x``
    (``inertia_rule="listing"``: dimensionally wrong, but it produced the
    published table).  The physical rule is ``sum m x^2`` (or ``m k^2`` with a
    given radius of gyration).
State
    z (m, heave of the CG, up), roll r (rad, counter-clockwise: the right side
    +x rises), pitch p (rad, the +yl end rises); their speeds.
Parameters
    See :class:`BoatParams`: hull (preset or CSV), water density, mass and
    radius of gyration (default: from the displaced water), wave (regular:
    height, length, period, depth; sea-state table; spectrum), damping.
Forces
    Gravity ``-m g``; buoyancy ``k_i max(d_i, 0)`` per bottle; heave damping
    ``-c_z dz/dt``; roll damping ``-c_r1 dr/dt - c_r2 dr/dt |dr/dt|``; pitch
    damping ``-c_p dp/dt`` (linear coefficients from the damping ratios given:
    ``c = 2 zeta sqrt(K J)`` with the hydrostatic stiffness K).
Events
    ``bottle_out``: the first bottle leaves the water (lowest immersion falls
    through 0); ``hull_out``: the whole hull leaves the water (largest
    immersion falls through 0: the boat "leaps").
Source article
    Stephen P. Smith, "Simulation of Motion", part 4, BYTE 1978: listing 4
    (ship motion simulation), figure 3 (hull half-section), table 1 (waves).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core.errors import InputError
from ..core.jit import njit
from ..core.model import EventSpec, Model, Packed, Var
from ..core.params import Params, param
from ..core.vmath import sin4

# ---- parameter array indices -------------------------------------------------
NB, NW, MASS, INERTIA_R, INERTIA_P, GRAV, TWO_PI = 0, 1, 2, 3, 4, 5, 6
C_HEAVE, C_ROLL1, C_ROLL2, C_PITCH, PITCH_ON, COS_HEAD, SIN_HEAD = 7, 8, 9, 10, 11, 12, 13
N_P = 14

# ---- table columns: bottles first (rows 0..NB-1), then wave components --------
# bottle rows:  X (lateral, m), YL (longitudinal, m), DRAFT (m), KB (N/m), unused
# wave rows:    AMP (m), PER (s), LEN (m), PHASE (rad), unused
X, YL, DRAFT, KB = 0, 1, 2, 3
AMP, PER, LEN, PHASE = 0, 1, 2, 3
N_TAB_COLS = 5

TWO_PI_TRUE = 2.0 * math.pi
TWO_PI_LISTING = 6.28318


@njit(cache=True)
def wave_phase(t, x, yl, p, tab, c):
    """Phase (rad) of wave component c at (x, yl) and time t."""
    s = (x * p[COS_HEAD] + yl * p[SIN_HEAD]) / tab[c, LEN]
    return p[TWO_PI] * (t / tab[c, PER] + s) + tab[c, PHASE]


@njit(cache=True)
def surface(t, x, yl, p, tab):
    """Water surface height (m) at (x, yl) and time t: the sum of the wave components."""
    nb = int(p[NB])
    w = 0.0
    for c in range(nb, nb + int(p[NW])):
        w += tab[c, AMP] * math.sin(wave_phase(t, x, yl, p, tab, c))
    return w


@njit(cache=True)
def surface4(t, i, p, tab):
    """:func:`surface` at bottles i, i+1, i+2, i+3 at once (each component's four sines in one
    vector call, ``core.vmath.sin4``); a lane past the last bottle repeats the last bottle."""
    nb = int(p[NB])
    i1 = min(i + 1, nb - 1)
    i2 = min(i + 2, nb - 1)
    i3 = min(i + 3, nb - 1)
    w0 = 0.0
    w1 = 0.0
    w2 = 0.0
    w3 = 0.0
    for c in range(nb, nb + int(p[NW])):
        s0, s1, s2, s3 = sin4(wave_phase(t, tab[i, X], tab[i, YL], p, tab, c),
                              wave_phase(t, tab[i1, X], tab[i1, YL], p, tab, c),
                              wave_phase(t, tab[i2, X], tab[i2, YL], p, tab, c),
                              wave_phase(t, tab[i3, X], tab[i3, YL], p, tab, c))
        a = tab[c, AMP]
        w0 += a * s0
        w1 += a * s1
        w2 += a * s2
        w3 += a * s3
    return w0, w1, w2, w3


@njit(cache=True)
def immersion_in(z, r, pa, x, yl, draft, w):
    """Length of a bottle below a water surface at height w (negative: above it)."""
    return (((draft - z) - math.sin(r) * x) - math.sin(pa) * yl) + w


@njit(cache=True)
def immersion(t, z, r, pa, x, yl, draft, p, tab):
    """Length of a bottle below the water surface (negative: above it)."""
    return immersion_in(z, r, pa, x, yl, draft, surface(t, x, yl, p, tab))


@njit(cache=True)
def bottle_height(z, r, x):
    """Height of a point x from the CG (right +, left -) for heave z and roll r (the seed's worked example)."""
    return z + math.sin(r) * x


@njit(cache=True)
def forces(t, y, p, tab):
    """(F, roll moment, pitch moment, lowest immersion, largest immersion, bottles out).

    The bottles are taken four at a time (their water surface in one call, :func:`surface4`) and
    summed one by one, in order.
    """
    z = y[0]
    r = y[1]
    pa = y[2]
    f = 0.0
    gr = 0.0
    gp = 0.0
    dmin = 1e300
    dmax = -1e300
    nout = 0.0
    nb = int(p[NB])
    for i0 in range(0, nb, 4):
        w = surface4(t, i0, p, tab)
        for k in range(min(4, nb - i0)):
            i = i0 + k
            d = immersion_in(z, r, pa, tab[i, X], tab[i, YL], tab[i, DRAFT], w[k])
            if d < dmin:
                dmin = d
            if d > dmax:
                dmax = d
            if d > 0.0:
                fi = tab[i, KB] * d
            else:
                fi = 0.0
                nout += 1.0
            f = f + fi
            gr = gr + tab[i, X] * fi
            gp = gp + tab[i, YL] * fi
    return f, gr, gp, dmin, dmax, nout


@njit(cache=True)
def deriv(t, y, p, tab, a):
    _accel(y, p, forces(t, y, p, tab), a)


@njit(cache=True)
def _accel(y, p, fs, a):
    f, gr, gp, _, _, _ = fs
    w = y[3]
    q = y[4]
    qp = y[5]
    a[0] = (f - p[C_HEAVE] * w) / p[MASS] - p[GRAV]
    a[1] = ((gr - p[C_ROLL1] * q) - p[C_ROLL2] * q * abs(q)) / p[INERTIA_R]
    if p[PITCH_ON] > 0.0:
        a[2] = (gp - p[C_PITCH] * qp) / p[INERTIA_P]
    else:
        a[2] = 0.0


@njit(cache=True)
def events(t, y, p, tab, g):
    _, _, _, dmin, dmax, _ = forces(t, y, p, tab)
    g[0] = dmin
    g[1] = dmax


@njit(cache=True)
def outputs(t, y, p, tab, o):
    _outputs_of(t, y, p, tab, forces(t, y, p, tab), o)


@njit(cache=True)
def deriv_outputs(t, y, p, tab, a, o):
    """deriv and outputs at one state from one evaluation of forces() (the compiled driver takes
    the outputs at each step's end with the step's last derivative)."""
    fs = forces(t, y, p, tab)
    _accel(y, p, fs, a)
    _outputs_of(t, y, p, tab, fs, o)


@njit(cache=True)
def _outputs_of(t, y, p, tab, fs, o):
    f, gr, gp, dmin, dmax, nout = fs
    o[0] = y[1] * 180.0 / math.pi
    o[1] = y[2] * 180.0 / math.pi
    o[2] = surface(t, 0.0, 0.0, p, tab)
    o[3] = (f - p[C_HEAVE] * y[3]) / p[MASS] - p[GRAV]
    o[4] = nout


# ---- hulls ---------------------------------------------------------------------

@dataclass(frozen=True)
class Hull:
    """A half-section (x >= 0, mirrored to -x) or half-grid: bottles x, yl, draft, area."""

    name: str
    x: np.ndarray
    draft: np.ndarray
    area: np.ndarray | None = None     # m^2 per bottle (None: spacing x section length)
    yl: np.ndarray | None = None       # longitudinal position (3-D grid hulls)
    note: str = ""

    @property
    def is_grid(self) -> bool:
        return self.yl is not None and bool(np.any(self.yl != 0.0))


def _preset_xs():
    return np.round(np.arange(0.05, 1.0, 0.1), 2)


def _seed_hull() -> Hull:
    from ..data import read_csv

    rows = read_csv("seed_hull.csv")
    return Hull("seed", np.array([float(r["x_m"]) for r in rows]), np.array([float(r["draft_m"]) for r in rows]),
                note="part 4 figure 3 (listing 4 DATA; x = 0.85 m draft 0.27 as in the listing)")


def _presets() -> dict:
    xs = _preset_xs()
    return {
        "seed": _seed_hull,
        "flat-bottom": lambda: Hull("flat-bottom", xs, np.full(xs.size, 0.388),
                                    note="a punt: flat bottom, same displacement as the seed hull"),
        "deep-vee": lambda: Hull("deep-vee", xs, np.round(0.708 - 0.64 * xs, 4),
                                 note="deep vee: draft falls 0.64 m per m of half-beam, same displacement as the seed hull"),
        "catamaran": lambda: Hull("catamaran", np.array([0.65, 0.75, 0.85, 0.95]), np.array([0.95, 0.99, 0.99, 0.95]),
                                  note="two demi-hulls 0.4 m wide at 0.6-1.0 m from the centre, same displacement as the seed hull"),
        "trihull": lambda: Hull("trihull", xs, np.array([0.75, 0.70, 0.25, 0.10, 0.08, 0.08, 0.10, 0.47, 0.73, 0.62]),
                                note="centre hull with two sponsons (tri-hull), same displacement as the seed hull"),
    }


HULL_PRESETS = ("seed", "flat-bottom", "deep-vee", "catamaran", "trihull")


def load_hull(spec: str) -> Hull:
    """A preset name or a CSV file with columns x,draft[,area] (x >= 0: a half-section)."""
    presets = _presets()
    if spec in presets:
        return presets[spec]()
    path = Path(spec)
    if not path.suffix.lower() == ".csv":
        raise InputError("hull", spec, "one of " + ", ".join(HULL_PRESETS) + " or a CSV file x,draft[,area]")
    import csv

    try:
        text = path.read_text()
    except OSError as exc:
        raise InputError("hull", spec, f"a readable CSV file ({exc.strerror})") from None
    except UnicodeDecodeError as exc:
        raise InputError("hull", spec, f"a UTF-8 text CSV file (byte {exc.start}: {exc.reason})") from None
    rows = [r for r in csv.reader(text.splitlines()) if r and r[0].strip() and not r[0].lstrip().startswith("#")]
    header = [h.strip().lower() for h in rows[0]] if rows else []
    names = {"x": "x", "x_m": "x", "draft": "draft", "draft_m": "draft", "y": "draft", "area": "area", "area_m2": "area"}
    if not header or any(h not in names for h in header) or [names[h] for h in header][:2] != ["x", "draft"]:
        raise InputError("header", ",".join(header), "x,draft or x,draft,area (units m, m, m^2)", f"{spec} line 1")
    width = len(header)
    data = []
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != width:
            raise InputError("row", ",".join(row), f"{width} values ({','.join(header)})", f"{spec} line {i}")
        vals = []
        for name, cell in zip(header, row):
            try:
                v = float(cell)
            except ValueError:
                raise InputError(names[name], cell.strip(), "a number", f"{spec} line {i}") from None
            if not math.isfinite(v):
                raise InputError(names[name], cell.strip(), "a finite number", f"{spec} line {i}")
            vals.append(v)
        x, d = vals[0], vals[1]
        if x < 0:
            raise InputError("x", x, "a distance >= 0 m (a half-section: the other half is its mirror image)", f"{spec} line {i}")
        if d < 0:
            raise InputError("draft", d, "a draft >= 0 m", f"{spec} line {i}")
        if width == 3 and not vals[2] > 0:
            raise InputError("area", vals[2], "a bottle area > 0 m^2", f"{spec} line {i}")
        data.append(vals)
    if not data:
        raise InputError("rows", 0, "at least 1 bottle", spec)
    arr = np.array(data)
    if not np.any(arr[:, 1] > 0):
        raise InputError("draft", 0.0, "at least one bottle with a draft > 0 m", spec)
    return Hull(path.stem, arr[:, 0], arr[:, 1], arr[:, 2] if width == 3 else None, note=f"from {spec}")


def grid_hull(section: Hull, length_m: float, stations: int = 10, taper: float = 0.5) -> Hull:
    """A 3-D grid hull: the section extruded over ``length_m``, draft tapering to ``taper`` at the ends."""
    n = int(stations)
    yl = (np.arange(n) + 0.5) / n * length_m - 0.5 * length_m
    shape = 1.0 - (1.0 - taper) * (2.0 * np.abs(yl) / length_m) ** 2
    xs, ys, ds = [], [], []
    for j in range(n):
        xs.append(section.x)
        ys.append(np.full(section.x.size, yl[j]))
        ds.append(section.draft * shape[j])
    area = None
    if section.area is not None:
        area = np.concatenate([section.area * (length_m / n) for _ in range(n)])
    return Hull(f"{section.name}-grid", np.concatenate(xs), np.concatenate(ds), area, np.concatenate(ys),
                note=f"{section.name} extruded over {length_m:g} m ({n} stations, end draft x{taper:g})")


def _spacing(x: np.ndarray) -> float:
    u = np.unique(np.round(x, 12))
    if u.size < 2:
        return 0.1
    return float(np.min(np.diff(u)))


# ---- waves ---------------------------------------------------------------------

SEAS = ("river", "lake", "inlet", "bay", "open-sea")
WINDS = (2.0, 5.0, 10.0, 20.0)


def sea_state(water: str, wind_mps: float) -> dict:
    """Part 4 table 1: period (s), length (m) and height (m) of waves by wind and body of water."""
    from ..data import read_csv

    for r in read_csv("waves.csv"):
        if r["water"] == water and float(r["wind_mps"]) == float(wind_mps):
            return {"period_s": float(r["period_s"]), "length_m": float(r["length_m"]), "height_m": float(r["height_m"])}
    if water not in SEAS:
        raise InputError("sea", water, "one of " + ", ".join(SEAS))
    raise InputError("wind", wind_mps, "one of " + ", ".join(f"{w:g}" for w in WINDS) + " m/s (the table's winds)")


def wavenumber(period_s: float, depth_m: float | None, g: float = 9.8) -> float:
    """k (rad/m) from the dispersion relation omega^2 = g k tanh(k h) (deep water if depth is None)."""
    om = 2.0 * math.pi / period_s
    k0 = om * om / g
    if depth_m is None or depth_m * k0 > 20:
        return k0
    k = max(k0, om / math.sqrt(g * depth_m))
    for _ in range(100):
        th = math.tanh(k * depth_m)
        fk = g * k * th - om * om
        dfk = g * th + g * k * depth_m * (1 - th * th)
        dk = fk / dfk
        k -= dk
        if abs(dk) < 1e-15 * k:
            break
    return k


def wave_length(period_s: float, depth_m: float | None = None, g: float = 9.8) -> float:
    return 2.0 * math.pi / wavenumber(period_s, depth_m, g)


def implied_depth(period_s: float, length_m: float, g: float = 9.8) -> float | None:
    """Water depth for which a wave of this period has this length (None: longer than deep water allows)."""
    k = 2.0 * math.pi / length_m
    om = 2.0 * math.pi / period_s
    ratio = om * om / (g * k)
    if ratio >= 1.0:
        return None
    return math.atanh(ratio) / k


def depth_note(period_s: float, length_m: float, g: float = 9.8) -> str:
    deep = g * period_s ** 2 / (2 * math.pi)
    h = implied_depth(period_s, length_m, g)
    if h is None:
        return (f"note: the table's wave (period {period_s:g} s, length {length_m:g} m) is longer than any water depth "
                f"allows (deep water gives {deep:.3g} m at {period_s:g} s); it is used as given")
    return (f"note: the table's wave (period {period_s:g} s, length {length_m:g} m) is not deep-water consistent "
            f"(deep water gives {deep:.3g} m at {period_s:g} s): it implies a water depth of {h:.3g} m "
            f"(give --depth to derive the length from period and depth instead)")


def spectrum(omega, hs_m: float, tp_s: float, kind: str = "pm", gamma: float = 3.3):
    """Wave spectrum S(omega) (m^2 s/rad): Pierson-Moskowitz (Hs, Tp form) or JONSWAP."""
    om = np.asarray(omega, float)
    wp = 2 * math.pi / tp_s
    s = 5.0 / 16.0 * hs_m ** 2 * wp ** 4 / om ** 5 * np.exp(-1.25 * (wp / om) ** 4)
    if kind == "jonswap":
        sig = np.where(om <= wp, 0.07, 0.09)
        r = np.exp(-((om - wp) ** 2) / (2 * sig ** 2 * wp ** 2))
        s = s * (1 - 0.287 * math.log(gamma)) * gamma ** r
    return s


def irregular_components(hs_m, tp_s, kind="pm", gamma=3.3, n=64, seed=1, depth_m=None, g=9.8):
    """Sine components (amplitude, period, length, phase) of a seeded random sea with that spectrum."""
    rng = np.random.default_rng(seed)
    wp = 2 * math.pi / tp_s
    lo, hi = 0.5 * wp, 3.5 * wp
    dw = (hi - lo) / n
    om = lo + (np.arange(n) + rng.uniform(0.0, 1.0, n)) * dw   # jittered: no exact repeat
    amp = np.sqrt(2.0 * spectrum(om, hs_m, tp_s, kind, gamma) * dw)
    phase = rng.uniform(0.0, 2 * math.pi, n)
    per = 2 * math.pi / om
    lens = np.array([wave_length(T, depth_m, g) for T in per])
    return np.column_stack([amp, per, lens, phase])


# ---- parameters ----------------------------------------------------------------

@dataclass(frozen=True)
class BoatParams(Params):
    hull: str = param("seed", "", help="hull preset (seed, flat-bottom, deep-vee, catamaran, trihull) or CSV x,draft[,area]")
    bottle_area_m2: float | None = param(None, "m^2", lo=0, lo_open=True,
                                         help="area of each bottle (default: bottle spacing x section length)")
    section_length_m: float = param(1.0, "m", lo=0, lo_open=True, help="length of hull the section stands for")
    grid_length_m: float | None = param(None, "m", lo=0, lo_open=True,
                                        help="3-D grid hull: extrude the section over this length (heave, roll and pitch)")
    grid_stations: int = param(10, "", lo=2, hi=200, help="stations along a grid hull")
    grid_taper: float = param(0.5, "", lo=0, hi=1, help="draft at the ends of a grid hull, as a fraction of midships")
    axis: str = param("roll", "", choices=("roll", "pitch"),
                      help="roll (lateral sections) or pitch (longitudinal sections: the angle is pitch)")
    rho: float = param(1025.0, "kg/m^3", lo=0, lo_open=True, help="water density (sea water 1025)")
    g: float = param(9.8, "m/s^2", lo=0, lo_open=True, help="gravity (the seed's 9.8)")
    mass_kg: float | None = param(None, "kg", lo=0, lo_open=True,
                                  help="mass (default: the displaced water at the equilibrium drafts)")
    cg_offset_m: float = param(0.0, "m", lo=-10, hi=10,
                               help="CG across the hull from the centre line (+ right): the boat floats heeled")
    radius_of_gyration_m: float | None = param(None, "m", lo=0, lo_open=True,
                                               help="roll radius of gyration (default: sum m x^2, mass spread like the displaced water)")
    inertia_rule: str = param("physical", "", choices=("physical", "listing"),
                              help="physical: I = sum m x^2; listing: I = sum 2 m x as listing 4 line 218 prints it")
    two_pi: float = param(TWO_PI_TRUE, "rad", lo=6.28, hi=6.29, help="2 pi (the listing uses 6.28318)")
    # regular wave
    height_m: float = param(0.2, "m", lo=0, help="wave height, crest to trough (0: calm water)")
    length_m: float | None = param(None, "m", lo=0, lo_open=True,
                                   help="wave length (default: from period and depth by the dispersion relation)")
    period_s: float = param(2.0, "s", lo=0, lo_open=True, hi=1000, help="wave period")
    depth_m: float | None = param(None, "m", lo=0, lo_open=True, help="water depth (default: deep water)")
    heading_deg: float = param(0.0, "deg", lo=-180, hi=180,
                               help="wave direction: 0 along x (beam seas for roll), 90 along the hull (head seas for pitch)")
    # sea state table and irregular seas
    sea: str | None = param(None, "", help="body of water from part 4 table 1 (river, lake, inlet, bay, open-sea)")
    wind_mps: float | None = param(None, "m/s", help="wind speed of table 1 (2, 5, 10, 20)")
    spectrum: str = param("none", "", choices=("none", "pm", "jonswap"),
                          help="irregular sea: none (regular wave), pm (Pierson-Moskowitz) or jonswap")
    hs_m: float | None = param(None, "m", lo=0, lo_open=True, help="significant wave height (default: the wave height)")
    tp_s: float | None = param(None, "s", lo=0, lo_open=True, hi=1000, help="peak period (default: the wave period)")
    gamma: float = param(3.3, "", lo=1, hi=10, help="JONSWAP peak enhancement")
    components: int = param(64, "", lo=4, hi=2000, help="sine components of the irregular sea")
    seed: int = param(1, "", lo=0, help="random seed of the irregular sea")
    # damping
    heave_zeta: float = param(0.0, "", lo=0, hi=5, help="heave damping ratio (0: none, as the seed)")
    roll_damping: str = param("none", "", choices=("none", "linear", "quadratic"),
                              help="roll damping: none (the seed), linear, quadratic (= linear + quadratic)")
    roll_zeta: float = param(0.05, "", lo=0, hi=5, help="linear roll damping ratio (with roll_damping linear/quadratic)")
    roll_quad: float = param(0.0, "1/rad", lo=0, help="quadratic roll damping: moment = -roll_quad I q|q|")
    pitch_zeta: float = param(0.0, "", lo=0, hi=5, help="pitch damping ratio (grid hulls)")
    # start and end
    z0_m: float = param(0.0, "m", help="initial heave from equilibrium")
    roll0_deg: float = param(0.0, "deg", lo=-89, hi=89, help="initial roll angle")
    pitch0_deg: float = param(0.0, "deg", lo=-89, hi=89, help="initial pitch angle")
    t_end: float = param(60.0, "s", lo=0, lo_open=True, help="end time")


def classic_params(**overrides) -> BoatParams:
    """Listing 4 as published: the same model with the listing's numbers and quirks."""
    base = dict(hull="seed", bottle_area_m2=0.01, rho=1.03, g=9.8, inertia_rule="listing", two_pi=TWO_PI_LISTING,
                height_m=0.2, length_m=5.0, period_s=2.0, roll_damping="none", heave_zeta=0.0, t_end=10.0)
    base.update(overrides)
    return BoatParams(**base)


# ---- packing -------------------------------------------------------------------

@dataclass
class BoatInfo:
    """What pack() worked out: hydrostatics, wave, notes (for summaries, warnings and reports)."""

    hull: Hull
    mass: float
    inertia_r: float
    inertia_p: float
    z_eq: float
    k_heave: float
    k_roll: float
    k_pitch: float
    heave_period: float
    roll_period: float
    pitch_period: float | None
    wave: dict
    damping: dict
    notes: list
    r_eq: float = 0.0


def _equilibrium_z(draft, kb, weight) -> float:
    """Heave z where sum kb max(draft - z, 0) = weight (monotone: bisection to round-off)."""
    lo, hi = float(np.min(draft)) - 1.0 - weight / kb.sum(), float(np.max(draft))
    f = lambda z: float(np.sum(kb * np.maximum(draft - z, 0.0))) - weight
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) > 0:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-15:
            break
    return 0.5 * (lo + hi)


def _equilibrium_heeled(bott, weight, z0):
    """(z, r) where buoyancy balances the weight and the moment about the CG vanishes (calm water; Newton)."""
    p = np.zeros(N_P)
    p[NB] = bott.shape[0]
    p[NW] = 0
    p[TWO_PI] = TWO_PI_TRUE
    p[COS_HEAD] = 1.0
    tab = np.ascontiguousarray(bott, dtype=float)
    span = float(np.max(np.abs(bott[:, X])))

    def res(z, r):
        f, g, _, _, _, _ = forces(0.0, np.array([z, r, 0.0, 0.0, 0.0, 0.0]), p, tab)
        return np.array([(f - weight) / weight, g / (weight * span)])

    z, r = z0, 0.0
    for _ in range(100):
        f0 = res(z, r)
        if np.max(np.abs(f0)) < 1e-14:
            break
        h = 1e-7
        J = np.column_stack([(res(z + h, r) - res(z - h, r)) / (2 * h), (res(z, r + h) - res(z, r - h)) / (2 * h)])
        try:
            dz, dr = np.linalg.solve(J, -f0)
        except np.linalg.LinAlgError:
            break
        lim = 0.2
        scale = min(1.0, lim / max(abs(dz), abs(dr), 1e-300))
        z += scale * dz
        r += scale * dr
    if not (np.max(np.abs(res(z, r))) < 1e-9 and abs(r) < math.radians(60)):
        return None
    return float(z), float(r)


def _coupled_periods(bott, z, r, mass, inertia):
    """Periods (heave-like, roll-like) of the heave-roll system linearised at (z, r) in calm water."""
    p = np.zeros(N_P)
    p[NB] = bott.shape[0]
    p[TWO_PI] = TWO_PI_TRUE
    p[COS_HEAD] = 1.0
    tab = np.ascontiguousarray(bott, dtype=float)

    def fg(zz, rr):
        f, g, _, _, _, _ = forces(0.0, np.array([zz, rr, 0.0, 0.0, 0.0, 0.0]), p, tab)
        return np.array([f, g])

    h = 1e-7
    K = -np.column_stack([(fg(z + h, r) - fg(z - h, r)) / (2 * h), (fg(z, r + h) - fg(z, r - h)) / (2 * h)])
    s = np.diag([1 / math.sqrt(mass), 1 / math.sqrt(inertia)])
    w2, vec = np.linalg.eigh(s @ (0.5 * (K + K.T)) @ s)
    periods = [2 * math.pi / math.sqrt(v) if v > 0 else math.inf for v in w2]
    heave_first = abs(vec[0, 0]) >= abs(vec[0, 1])
    return (periods[0], periods[1]) if heave_first else (periods[1], periods[0])


def resolve_wave(prm: BoatParams) -> tuple[dict, list]:
    """The regular wave (height, period, length) from the options or the sea table, and notes."""
    notes = []
    height, period, length = prm.height_m, prm.period_s, prm.length_m
    source = "given"
    if (prm.sea is None) != (prm.wind_mps is None):
        raise InputError("sea" if prm.sea is None else "wind", None,
                         "--sea and --wind together (part 4 table 1: " + ", ".join(SEAS) + "; wind 2, 5, 10, 20 m/s)")
    if prm.sea is not None:
        st = sea_state(prm.sea, prm.wind_mps)
        height, period = st["height_m"], st["period_s"]
        source = f"part 4 table 1: {prm.sea}, wind {prm.wind_mps:g} m/s"
        if prm.depth_m is None:
            length = st["length_m"]
            notes.append(depth_note(period, length, prm.g))
        else:
            length = wave_length(period, prm.depth_m, prm.g)
            notes.append(f"note: length {length:.4g} m from period {period:g} s and depth {prm.depth_m:g} m "
                         f"(the table gives {st['length_m']:g} m)")
    elif length is None:
        length = wave_length(period, prm.depth_m, prm.g)
        where = "deep water" if prm.depth_m is None else f"depth {prm.depth_m:g} m"
        notes.append(f"note: wave length {length:.4g} m from period {period:g} s in {where} (dispersion relation)")
    return {"height_m": height, "period_s": period, "length_m": length, "source": source}, notes


def pack_info(prm: BoatParams, arithmetic=None) -> tuple[Packed, BoatInfo]:
    """The packed arrays and the hydrostatics.  ``arithmetic`` (core.arithmetic): the listing's
    sums of mass and inertia computed in that machine's numbers, as the run will be."""
    num = float if arithmetic is None else arithmetic.number
    hull = load_hull(prm.hull)
    if prm.grid_length_m is not None:
        hull = grid_hull(hull, prm.grid_length_m, prm.grid_stations, prm.grid_taper)
    n = hull.x.size
    if prm.bottle_area_m2 is not None:
        area = np.full(n, prm.bottle_area_m2)
    elif hull.area is not None:
        area = np.asarray(hull.area, float)
    else:
        seg = prm.section_length_m if not hull.is_grid else prm.grid_length_m / prm.grid_stations
        area = np.full(n, _spacing(hull.x) * seg)
    yl = hull.yl if hull.yl is not None else np.zeros(n)
    # the listing's order: for each bottle J, right (+x) then left (-x)
    rows = []
    mass_disp = 0.0
    inertia = 0.0
    inertia_p = 0.0
    off = prm.cg_offset_m
    rho, g = num(prm.rho), num(prm.g)
    for j in range(n):
        xj, dj = num(hull.x[j]), num(hull.draft[j])
        kb = num(area[j]) * rho * g                    # B = "bottle area" * density * 9.8 (line 200)
        m1 = kb / g * dj                               # M1 = B / 9.8 * Y(J)       (line 214)
        mass_disp = mass_disp + m1 * 2                 # M = M + M1 * 2            (line 216)
        if prm.inertia_rule == "listing":
            inertia = inertia + m1 * xj * 2            # I = I + M1 * X(J) * 2     (line 218, as printed)
        elif off == 0.0:
            inertia = inertia + m1 * hull.x[j] * hull.x[j] * 2
        else:                                          # about the CG
            inertia = inertia + m1 * ((hull.x[j] - off) ** 2 + (hull.x[j] + off) ** 2)
        inertia_p = inertia_p + m1 * yl[j] * yl[j] * 2
        for side in (1.0, -1.0):
            # x is measured from the CG (the listing: from the centre line, CG on it)
            rows.append((side * hull.x[j] - off, yl[j], hull.draft[j], kb, 0.0))
    bott = np.array(rows)
    mass = mass_disp if prm.mass_kg is None else float(prm.mass_kg)
    notes = []
    if prm.mass_kg is not None:
        inertia *= mass / mass_disp
        inertia_p *= mass / mass_disp
    if prm.radius_of_gyration_m is not None:
        inertia = mass * prm.radius_of_gyration_m ** 2
    if inertia <= 0:
        raise InputError("hull", prm.hull, "bottles away from the centre line (the roll inertia is zero)")
    pitch_on = hull.is_grid
    if pitch_on and inertia_p <= 0:
        raise InputError("hull", prm.hull, "a grid with bottles along the hull")
    kb_all = bott[:, KB]
    if kb_all.sum() * (bott[:, DRAFT].max() + 1.0) < mass * prm.g:
        raise InputError("mass_kg", prm.mass_kg, "a mass the hull can float")
    z_eq = 0.0 if prm.mass_kg is None else _equilibrium_z(bott[:, DRAFT], kb_all, mass * prm.g)
    r_eq = 0.0
    if off != 0.0:
        eq = _equilibrium_heeled(bott, mass * prm.g, z_eq)
        if eq is None:
            raise InputError("cg_offset_m", off, "a CG position the hull floats with (no equilibrium within 60 deg of heel)")
        z_eq, r_eq = eq
        notes.append(f"note: the CG {off:+g} m off the centre line heels the boat {math.degrees(r_eq):+.3g} deg at rest")
    d_eq = bott[:, DRAFT] - z_eq - math.sin(r_eq) * bott[:, X]
    wet = d_eq > 0
    k_heave = float(np.sum(kb_all[wet]))
    k_roll = float(np.sum(kb_all[wet] * bott[wet, X] ** 2)) * math.cos(r_eq)
    k_pitch = float(np.sum(kb_all[wet] * bott[wet, YL] ** 2))
    i_phys = inertia
    if prm.inertia_rule == "listing":
        notes.append("note: the moment of inertia is summed as listing 4 prints it (I = sum 2 m x, line 218): "
                     "the physical value is sum(2 m x^2); `motionsim boat` uses that")
    heave_period = 2 * math.pi * math.sqrt(mass / k_heave)
    roll_period = 2 * math.pi * math.sqrt(i_phys / k_roll) if k_roll > 0 else math.inf
    if off != 0.0:
        # heeled: heave and roll are coupled; periods of the linearised 2 x 2 system at rest
        heave_period, roll_period = _coupled_periods(bott, z_eq, r_eq, mass, i_phys)
        notes.append("note: heeled at rest, heave and roll are coupled: the natural periods are those of the "
                     "linearised coupled system")
    pitch_period = 2 * math.pi * math.sqrt(inertia_p / k_pitch) if pitch_on and k_pitch > 0 else None
    # waves
    wave, wnotes = resolve_wave(prm)
    notes += wnotes
    if prm.spectrum == "none":
        comps = np.array([[wave["height_m"] / 2, wave["period_s"], wave["length_m"], 0.0, 0.0]])
        if wave["height_m"] == 0:
            comps[0, AMP] = 0.0
    else:
        hs = prm.hs_m if prm.hs_m is not None else wave["height_m"]
        tp = prm.tp_s if prm.tp_s is not None else wave["period_s"]
        if not hs > 0:
            raise InputError("hs_m", hs, "a significant wave height > 0 m for an irregular sea")
        c = irregular_components(hs, tp, prm.spectrum, prm.gamma, prm.components, prm.seed, prm.depth_m, prm.g)
        comps = np.column_stack([c, np.zeros(c.shape[0])])
        wave = {**wave, "spectrum": prm.spectrum, "hs_m": hs, "tp_s": tp, "components": prm.components, "seed": prm.seed}
        if prm.spectrum == "jonswap":
            wave["gamma"] = prm.gamma
    tab = np.vstack([bott, comps]).astype(float)
    # damping
    c_heave = 2 * prm.heave_zeta * math.sqrt(k_heave * mass)
    c_r1 = 2 * prm.roll_zeta * math.sqrt(k_roll * i_phys) if prm.roll_damping != "none" else 0.0
    c_r2 = prm.roll_quad * i_phys if prm.roll_damping == "quadratic" else 0.0
    c_p = 2 * prm.pitch_zeta * math.sqrt(k_pitch * inertia_p) if pitch_on else 0.0
    damping = {"heave_zeta": prm.heave_zeta, "roll": prm.roll_damping,
               "roll_zeta": prm.roll_zeta if prm.roll_damping != "none" else 0.0,
               "roll_quad_per_rad": prm.roll_quad if prm.roll_damping == "quadratic" else 0.0}
    if pitch_on:
        damping["pitch_zeta"] = prm.pitch_zeta
    hd = math.radians(prm.heading_deg)
    p = np.zeros(N_P)
    p[NB] = bott.shape[0]
    p[NW] = comps.shape[0]
    p[MASS] = mass
    p[INERTIA_R] = inertia
    p[INERTIA_P] = inertia_p if pitch_on else 1.0
    p[GRAV] = prm.g
    p[TWO_PI] = prm.two_pi
    p[C_HEAVE] = c_heave
    p[C_ROLL1] = c_r1
    p[C_ROLL2] = c_r2
    p[C_PITCH] = c_p
    p[PITCH_ON] = 1.0 if pitch_on else 0.0
    p[COS_HEAD] = 1.0 if prm.heading_deg == 0 else math.cos(hd)
    p[SIN_HEAD] = 0.0 if prm.heading_deg == 0 else math.sin(hd)
    y0 = np.array([z_eq + prm.z0_m, r_eq + math.radians(prm.roll0_deg), math.radians(prm.pitch0_deg) if pitch_on else 0.0,
                   0.0, 0.0, 0.0])
    # the seed's warning about resonance, made real
    if prm.spectrum == "none" and wave["height_m"] > 0:
        for name, tn in (("heave", heave_period), (prm.axis, roll_period), ("pitch", pitch_period)):
            if tn and math.isfinite(tn) and abs(wave["period_s"] / tn - 1) < 0.15:
                undamped = (name == "heave" and prm.heave_zeta == 0) or (name == prm.axis and prm.roll_damping == "none")
                notes.append(f"warning: the wave period {wave['period_s']:g} s is within 15 % of the {name} natural period "
                             f"{tn:.3g} s (resonance" + (": without damping the boat will leap out of the water, as the "
                                                          "seed warns)" if undamped else ")"))
    info = BoatInfo(hull, mass, inertia, inertia_p, z_eq, k_heave, k_roll, k_pitch, heave_period, roll_period,
                    pitch_period, wave, damping, notes, r_eq)
    return Packed(p=p, tab=tab, y0=y0, t1=prm.t_end, notes=notes), info


class BoatModel(Model):
    name = "boat"
    module = __name__
    positions = (Var("z", "m", "heave of the CG from the equilibrium waterline"),
                 Var("roll", "rad", "roll angle (pitch for a longitudinal section)"),
                 Var("pitch", "rad", "pitch angle (grid hulls; 0 otherwise)"))
    speeds = (Var("w", "m/s"), Var("q", "rad/s"), Var("q_pitch", "rad/s"))
    events = (EventSpec("bottle_out", direction=-1, help="a bottle leaves the water"),
              EventSpec("hull_out", direction=-1, help="the whole hull leaves the water"))
    outputs = (Var("roll_deg", "deg"), Var("pitch_deg", "deg"), Var("wave_m", "m", "water surface at the CG"),
               Var("accel_z", "m/s^2", "vertical acceleration of the CG"), Var("bottles_out", "", "bottles out of the water"))
    Params = BoatParams

    def pack(self, params: BoatParams) -> Packed:
        return pack_info(params)[0]

    def summary(self, result) -> dict:
        """Key figures when run through ``simulate`` directly (``run`` gives the same dict)."""
        try:
            prm = BoatParams(**result.meta.get("params", {}))
        except (TypeError, InputError):
            return {}
        _, info = pack_info(prm)
        attach(result, info)
        return summarize(result, prm, info, result.meta.get("method", ""), result.meta.get("dt", 0.0))

    def advice(self, params, method, dt):
        return ("the boat left the water or the step is too long: try a smaller --dt, damping "
                "(--roll-damping linear, --heave-zeta 0.1) or a wave period away from the natural periods")


MODEL = BoatModel()

DEFAULT_METHOD = "seed-pc2"
DEFAULT_DT = 0.01


# ---- figures -------------------------------------------------------------------

def observed_period(t, x, skip=0.0) -> float | None:
    """Mean time between upward crossings of the mean (linear interpolation); None if < 2 crossings."""
    t = np.asarray(t)
    x = np.asarray(x)
    sel = t >= skip
    t, x = t[sel], x[sel]
    if x.size < 4:
        return None
    m = x.mean()
    d = x - m
    idx = np.nonzero((d[:-1] < 0) & (d[1:] >= 0))[0]
    if idx.size < 2:
        return None
    tc = t[idx] - d[idx] * (t[idx + 1] - t[idx]) / (d[idx + 1] - d[idx])
    return float((tc[-1] - tc[0]) / (tc.size - 1))


def peaks(t, x):
    """Times and values of the local maxima of x (parabolic refinement)."""
    x = np.asarray(x)
    t = np.asarray(t)
    i = np.nonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]))[0] + 1
    out_t, out_v = [], []
    for k in i:
        y0, y1, y2 = x[k - 1], x[k], x[k + 1]
        den = y0 - 2 * y1 + y2
        s = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        out_t.append(t[k] + s * (t[k + 1] - t[k]))
        out_v.append(y1 - 0.25 * (y0 - y2) * s)
    return np.array(out_t), np.array(out_v)


def damping_ratio_from_decay(t, x) -> float | None:
    """Damping ratio from the logarithmic decrement of successive peaks of a free decay (mean 0)."""
    _, v = peaks(t, x)
    v = v[v > 0]
    if v.size < 3:
        return None
    n = v.size - 1
    delta = math.log(v[0] / v[-1]) / n
    return delta / math.sqrt(4 * math.pi ** 2 + delta ** 2)


def wf_sos(fs: float):
    """ISO 2631-1 W_f weighting (motion sickness) as second-order sections at sample rate fs.

    Band limits 0.08 and 0.63 Hz (Q 0.71), acceleration-velocity transition 0.25 Hz (Q 0.86),
    upward step 0.0625 / 0.1 Hz (Q 0.80); each section discretised by the bilinear transform.
    |W_f| is about 1.0 at 0.16 Hz, 0.39 at 0.4 Hz, 0.12 at 0.63 Hz.
    """
    from scipy import signal

    w = lambda f: 2 * math.pi * f
    w1, w2, w4, w5, w6 = w(0.08), w(0.63), w(0.25), w(0.0625), w(0.1)
    sections = [
        ([1.0, 0.0, 0.0], [1.0, w1 / 0.71, w1 * w1]),                      # high pass
        ([0.0, 0.0, w2 * w2], [1.0, w2 / 0.71, w2 * w2]),                  # low pass
        ([0.0, 0.0, 1.0], [1 / w4 ** 2, 1 / (0.86 * w4), 1.0]),            # a-v transition
        ([1.0, w5 / 0.80, w5 * w5], [1.0, w6 / 0.80, w6 * w6]),            # upward step
    ]
    sos = []
    for num, den in sections:
        bz, az = signal.bilinear(num, den, fs=fs)
        bz = np.concatenate([np.zeros(3 - bz.size), bz]) if bz.size < 3 else bz
        sos.append(np.concatenate([bz / az[0], az / az[0]]))
    return np.array(sos)


def msdv(t, accel) -> float:
    """Motion sickness dose value (m/s^1.5) after ISO 2631-1: sqrt(integral a_w^2 dt).

    a_w is the vertical acceleration of the CG (the model's output ``accel_z``) weighted by
    W_f (:func:`wf_sos`): a post-processing figure, not physics.
    """
    from scipy import signal

    t = np.asarray(t, float)
    a = np.asarray(accel, float)
    if t.size < 8:
        return 0.0
    dt = float(np.median(np.diff(t)))
    aw = signal.sosfilt(wf_sos(1.0 / dt), a - a.mean())
    return float(math.sqrt(np.sum(aw ** 2) * dt))


def summarize(res, prm: BoatParams, info: BoatInfo, method: str, dt: float) -> dict:
    t = res.t
    z = res["z"] - info.z_eq
    ang = res["roll_deg"]
    skip = min(prm.t_end / 2, 10.0) if prm.t_end > 20 else 0.0
    out_ev = res.event("bottle_out")
    hull_ev = res.event("hull_out")
    a = "roll" if prm.axis == "roll" else "pitch"
    s = {
        "hull": info.hull.name,
        "mass_kg": info.mass,
        "inertia_kg_m2": info.inertia_r,
        "inertia_rule": prm.inertia_rule,
        "static_heel_deg": math.degrees(info.r_eq),
        "max_heave_m": float(np.max(np.abs(z))),
        f"max_{a}_deg": float(np.max(np.abs(ang))),
        "rms_heave_m": float(np.sqrt(np.mean(z ** 2))),
        f"rms_{a}_deg": float(np.sqrt(np.mean(ang ** 2))),
        "heave_period_s": observed_period(t, z, skip),
        f"{a}_period_s": observed_period(t, ang, skip),
        "natural_heave_period_s": info.heave_period,
        f"natural_{a}_period_s": info.roll_period,
        "left_water": bool(out_ev is not None),
        "first_bottle_out_s": out_ev.t if out_ev else None,
        "max_bottles_out": int(np.max(res["bottles_out"])),
        "hull_left_water": bool(hull_ev is not None),
        "hull_left_water_s": hull_ev.t if hull_ev else None,
        "wave_height_m": info.wave["height_m"],
        "wave_period_s": info.wave["period_s"],
        "wave_length_m": info.wave["length_m"],
        "wave_source": info.wave["source"],
        "damping": info.damping,
        "max_accel_z_mps2": float(np.max(np.abs(res["accel_z"]))),
    }
    if a == "pitch":
        # keep the roll names too, for tools that read them
        s["max_roll_deg"] = s["max_pitch_deg"]
        s["rms_roll_deg"] = s["rms_pitch_deg"]
        s["roll_period_s"] = s["pitch_period_s"]
        s["natural_roll_period_s"] = info.roll_period
    if info.pitch_period is not None:
        pd = res["pitch_deg"]
        s["max_pitch_deg"] = float(np.max(np.abs(pd)))
        s["rms_pitch_deg"] = float(np.sqrt(np.mean(pd ** 2)))
        s["pitch_period_s"] = observed_period(t, pd, skip)
        s["natural_pitch_period_s"] = info.pitch_period
    if prm.spectrum != "none":
        s["spectrum"] = prm.spectrum
        s["hs_m"] = info.wave["hs_m"]
        s["tp_s"] = info.wave["tp_s"]
        s["msdv_m_s1_5"] = msdv(t, res["accel_z"])
    notes = list(info.notes)
    if s[f"max_{a}_deg"] > 45:
        notes.append(f"warning: the {a} angle reached {s[f'max_{a}_deg']:.0f} deg: the bottle model (vertical bottles, "
                     "no deck edge) is not meant for such angles; the boat would capsize or ship water (try damping)")
    s["notes"] = notes
    s["method"] = method
    s["dt_s"] = dt
    return s


def attach(res, info: BoatInfo):
    """Keep the hydrostatics on the result: ``res.boat_info`` (object) and ``res.meta['hydrostatics']`` (JSON)."""
    res.boat_info = info
    res.meta["hydrostatics"] = {
        "mass_kg": info.mass, "inertia_roll_kg_m2": info.inertia_r, "z_eq_m": info.z_eq,
        "heel_eq_deg": math.degrees(info.r_eq), "natural_heave_period_s": info.heave_period,
        "natural_roll_period_s": info.roll_period, "natural_pitch_period_s": info.pitch_period,
        "hull": info.hull.name, "wave": info.wave, "damping": info.damping,
    }


def run(params: BoatParams | None = None, method=None, dt=None, **options):
    """Run the boat; ``result.summary`` is the ``--json`` dict; ``result.meta['boat']`` the BoatInfo."""
    from ..core.simulate import simulate

    prm = params if params is not None else BoatParams()
    method = method or DEFAULT_METHOD
    dt = dt or DEFAULT_DT
    packed, info = pack_info(prm, options.get("arithmetic"))
    res = simulate(MODEL, prm, method=method, dt=dt, packed=packed, **options)
    attach(res, info)
    _check_diverged(res, prm, info, method, dt)
    res.summary = summarize(res, prm, info, getattr(method, "name", method), dt)
    return res


def _check_diverged(res, prm: BoatParams, info: BoatInfo, method, dt):
    """Stop a fixed-step run that the step ruined: the step is past the method's stability limit for the
    fastest natural period and the heave grew past any physical size (10 x (wave height + deepest draft) + 1 m)."""
    from ..core.errors import SimulationError
    from ..core.methods import get_method
    from ..core.stability import LIMITS

    m = get_method(method)
    periods = [p for p in (info.heave_period, info.roll_period, info.pitch_period) if p and math.isfinite(p) and p > 0]
    limit = LIMITS.get(m.name)
    if m.adaptive or limit is None or not periods:
        return
    omega = 2.0 * math.pi / min(periods)
    if omega * dt <= limit:
        return
    height = prm.hs_m or prm.height_m if prm.spectrum != "none" else prm.height_m
    bound = 10.0 * (float(height or 0.0) + float(np.max(info.hull.draft))) + 1.0
    z = res["z"] - info.z_eq
    bad = np.nonzero(np.abs(z) > bound)[0]
    if bad.size == 0:
        return
    i = int(bad[0])
    safe = 0.5 * limit / omega
    raise SimulationError(
        f"boat: the heave grew to {z[i]:.3g} m, past any physical size ({bound:.3g} m) ({m.name}, dt = {dt:g} s)",
        t=float(res.t[i]), state={k: float(res[k][i]) for k in ("z", "roll", "w", "q")},
        advice=(f"the step is too long for the fastest natural period {min(periods):.3g} s "
                f"(omega*dt = {omega * dt:.3g} > {limit} for {m.name}): use --dt {safe:.3g} or shorter"))


# ---- response amplitude operator ------------------------------------------------

def _fit_amplitude(t, x, om, om_n):
    """Amplitude of the component of x at frequency om (least squares beside a constant and the free mode om_n)."""
    cols = [np.ones_like(t), np.cos(om * t), np.sin(om * t)]
    if om_n is not None and math.isfinite(om_n) and abs(om_n / om - 1) > 0.02:
        cols += [np.cos(om_n * t), np.sin(om_n * t)]
    A = np.column_stack(cols)
    coef, *_ = np.linalg.lstsq(A, x, rcond=None)
    return float(math.hypot(coef[1], coef[2]))


def rao(params: BoatParams, periods, method=None, dt=None, cycles=30, height_m=None):
    """Sweep the wave period; heave and roll amplitude per unit wave height, from simulations.

    Each run lasts ``cycles`` wave periods (at least 40 s); the steady response at the wave
    frequency is fitted by least squares beside the free oscillation at the natural frequency
    (which never dies out without damping).  Wave length from period and depth (deep water
    by default), height ``height_m`` (default: the params' height; keep it small for a linear RAO).
    Returns a dict of arrays: period_s, length_m, heave_rao (heave amplitude / wave amplitude:
    = heave height / wave height), roll_deg_per_m (roll amplitude per metre of wave height),
    roll_rao_slope (roll amplitude / wave slope amplitude k a), pitch_deg_per_m (grid hulls), and the
    natural periods.
    """
    method = method or DEFAULT_METHOD
    dt = dt or DEFAULT_DT
    h = params.height_m if height_m is None else height_m
    if not h > 0:
        raise InputError("height_m", h, "a wave height > 0 m for a response curve")
    out = {"period_s": [], "length_m": [], "heave_rao": [], "roll_deg_per_m": [], "roll_rao_slope": []}
    info0 = None
    for T in periods:
        L = wave_length(T, params.depth_m, params.g)
        t_end = max(40.0, cycles * T)
        prm = params.replace(period_s=float(T), length_m=L, height_m=h, sea=None, wind_mps=None, spectrum="none",
                             t_end=t_end)
        res = run(prm, method=method, dt=dt)
        info = res.boat_info
        info0 = info0 or info
        sel = res.t >= t_end * 0.25
        t = res.t[sel]
        om = 2 * math.pi / T
        za = _fit_amplitude(t, res["z"][sel] - info.z_eq, om, 2 * math.pi / info.heave_period)
        ra = _fit_amplitude(t, res["roll"][sel], om, 2 * math.pi / info.roll_period)
        out["period_s"].append(float(T))
        out["length_m"].append(L)
        out["heave_rao"].append(za / (h / 2))
        out["roll_deg_per_m"].append(math.degrees(ra) / h)
        out["roll_rao_slope"].append(ra / (2 * math.pi / L * h / 2))
        if info.pitch_period is not None:
            pa = _fit_amplitude(t, res["pitch"][sel], om, 2 * math.pi / info.pitch_period)
            out.setdefault("pitch_deg_per_m", []).append(math.degrees(pa) / h)
    res_d = {k: np.array(v) for k, v in out.items()}
    res_d["natural_heave_period_s"] = info0.heave_period
    res_d["natural_roll_period_s"] = info0.roll_period
    if info0.pitch_period is not None:
        res_d["natural_pitch_period_s"] = info0.pitch_period
    res_d["hull"] = info0.hull.name
    return res_d
