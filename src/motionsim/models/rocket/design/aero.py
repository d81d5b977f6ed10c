"""Aerodynamics of a model rocket from its geometry: OpenRocket's extended Barrowman method.

The method is S. Niskanen's, "Development of an Open Source model rocket simulation software"
(2009, the OpenRocket technical documentation), as OpenRocket 24.12 applies it:

* **Normal force** (linear in the angle of attack): each nose cone and transition gives
  Barrowman's ``CNa = 2 (A_aft - A_fore) / A_ref`` at the centroid of its "missing" volume,
  ``x = (L A_aft - V) / (A_aft - A_fore)``; fins give Diederich's planform formula subsonic and
  Busemann's second-order expansion supersonic (a polynomial joins them between Mach 0.9 and 1.5),
  times the fin-count effect, the fin-body interference ``1 + r / (s + r)``, at the CP along the
  mean aerodynamic chord (a quarter chord below Mach 0.5, an empirical formula above Mach 2);
  tube fins Ribner's ring-wing slope.  Body lift (Galejs) is not linear: ``CN = K sin^2(alpha)``
  with ``K = 1.1 A_planform / A_ref`` at the planform centroid, given apart as ``body_lift_k``.
* **Drag** (at zero angle of attack, on the reference area): skin friction from the Reynolds
  number on the rocket's length (turbulent, or laminar below transition with a perfect finish),
  limited below by the surface roughness, with compressibility corrections, on the wetted areas
  (the body's corrected for its fineness, the fins' for their thickness); pressure drag of noses and
  shoulders by shape (NASA TR-R-100's fineness-3 data extrapolated to the actual fineness, ogives
  and cones in closed form), boattails from the base drag, steps up in radius as stagnation drag,
  fin leading and trailing edges by cross-section, launch lugs and tube fins as short pipes, rail
  buttons as cylinders in the boundary layer; base drag of every step down and of the tail.
* **Motor burning**: OpenRocket's calculator takes no account of the motor: the stored flights of
  its examples show the same base drag, ``0.12 + 0.13 M^2``, while the motor burns as after burnout.
  ``cd_on`` is therefore ``cd_off`` here (``thrusting`` is accepted and changes nothing).
* **Pitch damping**: OpenRocket's body and fin terms, tripled as OpenRocket does.

Every length is metres from the nose tip; the reference is the largest external diameter.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ....core.errors import InputError
from .components import (
    BodyTube, FinSet, LaunchLug, NoseCone, Parachute, PodSet, RailButton, Rocket, Streamer, Transition, TubeFinSet,
)
from .layout import layout, length as rocket_length, reference_radius

GAMMA = 1.4
BODY_LIFT_K = 1.1
#: OpenRocket's roughness heights of the surface finishes (m)
FINISH_ROUGHNESS_M = {"rough": 500e-6, "unfinished": 150e-6, "normal": 60e-6, "smooth": 20e-6,
                      "polished": 2e-6, "mirror": 0.0}
BODY_DIVISIONS = 128   # frusta along a body component
FIN_DIVISIONS = 48     # spanwise stations of a fin
STALL_ANGLE = math.radians(20.0)
CNA_SUBSONIC, CNA_SUPERSONIC = 0.9, 1.5


# ---- the published closed forms ------------------------------------------------------------

def stagnation_cd(mach: float) -> float:
    """Stagnation-pressure drag coefficient of a blunt face (on its own area)."""
    m2 = mach * mach
    if mach <= 1.0:
        p = 1.0 + m2 / 4.0 + m2 * m2 / 40.0
    else:
        p = 1.84 - 0.76 / m2 + 0.166 / (m2 * m2) + 0.035 / (m2 * m2 * m2)
    return 0.85 * p


def base_cd(mach: float) -> float:
    """Base drag coefficient of a blunt aft face (on its own area)."""
    return 0.12 + 0.13 * mach * mach if mach <= 1.0 else 0.25 / mach


def friction_coefficient(re: float, mach: float = 0.0, perfect_finish: bool = False) -> float:
    """Skin-friction coefficient at Reynolds number ``re`` before the roughness limit.

    Fully turbulent ``1 / (1.50 ln Re - 5.6)^2`` (0.0148 below Re 1e4) with the compressibility
    factors ``1 - 0.1 M^2`` subsonic and ``(1 + 0.15 M^2)^-0.58`` supersonic, blended linearly
    between Mach 0.9 and 1.1.  A perfect finish keeps a laminar layer: ``1.328 / sqrt(Re)`` below
    Re 5.39e5, then ``1 / (1.50 ln Re - 5.6)^2 - 1700 / Re``, with milder corrections above 1e6."""
    if not perfect_finish:
        cf = 1.48e-2 if re < 1e4 else 1.0 / (1.50 * math.log(re) - 5.6) ** 2
        c1 = 1.0 - 0.1 * mach * mach if mach < 1.1 else 1.0
        c2 = 1.0 / (1.0 + 0.15 * mach * mach) ** 0.58 if mach > 0.9 else 1.0
    else:
        if re < 1e4:
            cf = 1.33e-2
        elif re < 5.39e5:
            cf = 1.328 / math.sqrt(re)
        else:
            cf = 1.0 / (1.50 * math.log(re) - 5.6) ** 2 - 1700.0 / re
        c1 = c2 = 1.0
        ramp = min(max((re - 1e6) / 2e6, 0.0), 1.0)
        if mach < 1.1 and re > 1e6:
            c1 = 1.0 - 0.1 * mach * mach * ramp
        if mach > 0.9 and re > 1e6:
            c2 = 1.0 + (1.0 / (1.0 + 0.045 * mach * mach) ** 0.25 - 1.0) * ramp
    if mach < 0.9:
        return cf * c1
    if mach < 1.1:
        return cf * (c2 * (mach - 0.9) / 0.2 + c1 * (1.1 - mach) / 0.2)
    return cf * c2


def roughness_cf(roughness_m: float, length_m: float, mach: float = 0.0) -> float:
    """Roughness-limited skin friction ``0.032 (k / L)^0.2`` with its compressibility correction."""
    if mach < 0.9:
        corr = 1.0 - 0.1 * mach * mach
    elif mach > 1.1:
        corr = 1.0 / (1.0 + 0.18 * mach * mach)
    else:
        c1, c2 = 1.0 - 0.1 * 0.81, 1.0 / (1.0 + 0.18 * 1.21)
        corr = c2 * (mach - 0.9) / 0.2 + c1 * (1.1 - mach) / 0.2
    return 0.032 * (roughness_m / length_m) ** 0.2 * corr


def finish_roughness(finish: str) -> float:
    """The roughness height (m) of a surface finish."""
    if finish not in FINISH_ROUGHNESS_M:
        raise InputError("finish", finish, "one of " + ", ".join(FINISH_ROUGHNESS_M))
    return FINISH_ROUGHNESS_M[finish]


def fin_count_factor(n: int) -> float:
    """Fin-fin interference: the share of ``n`` isolated fins' lift that ``n`` fins around a body
    give, ``n / 2`` (averaged over roll for one or two fins) reduced for five to eight fins."""
    eff = {5: 0.948, 6: 0.913, 7: 0.854, 8: 0.81}.get(n, 1.0 if n <= 4 else 0.75)
    return n / 2.0 * eff


def interference_factor(body_radius: float, span: float) -> float:
    """Barrowman's fin-body interference ``K = 1 + r / (s + r)``."""
    return 1.0 + body_radius / (span + body_radius) if span + body_radius > 0 else 1.0


def fin_cna1(mach: float, span: float, area: float, cos_gamma: float, a_ref: float) -> float:
    """Normal-force slope of one isolated fin (per rad, on ``a_ref``) at zero angle of attack.

    Subsonic (Diederich): ``2 pi s^2 / (1 + sqrt(1 + beta^2 (s^2 / (A cos G))^2)) / A_ref`` with
    ``beta^2 = 1 - M^2``; supersonic (Mach >= 1.5): ``2 A / (beta A_ref)`` with
    ``beta = sqrt(M^2 - 1)``; between them the quartic matching both values, both slopes and a
    zero curvature at Mach 0.9."""
    if area <= 0 or span <= 0 or cos_gamma <= 1e-12:
        return 0.0
    b = span * span / (area * cos_gamma)

    def sub(m):
        return 2 * math.pi * span * span / (1 + math.sqrt(1 + (1 - m * m) * b * b)) / a_ref

    def sup(m):
        return area * 2.0 / math.sqrt(m * m - 1) / a_ref

    if mach <= CNA_SUBSONIC:
        return sub(mach)
    if mach >= CNA_SUPERSONIC:
        return sup(mach)
    m0, m1 = CNA_SUBSONIC, CNA_SUPERSONIC
    sq = math.sqrt(1 + (1 - m0 * m0) * b * b)
    d0 = 2 * math.pi * span * span * m0 * b * b / (sq * (1 + sq) ** 2) / a_ref
    d1 = -area / a_ref * 2 * m1 / (m1 * m1 - 1) ** 1.5
    c = _poly_fit([(m0, 0, sub(m0)), (m1, 0, sup(m1)), (m0, 1, d0), (m1, 1, d1), (m0, 2, 0.0)])
    return float(np.polyval(c, mach))


def _poly_fit(constraints):
    """Polynomial coefficients (highest first) meeting ``(x, derivative order, value)`` constraints."""
    n = len(constraints)
    a = np.zeros((n, n))
    rhs = np.zeros(n)
    for i, (x, k, v) in enumerate(constraints):
        for p in range(k, n):  # power p: d^k/dx^k x^p = p!/(p-k)! x^(p-k)
            a[i, n - 1 - p] = math.factorial(p) / math.factorial(p - k) * x ** (p - k)
        rhs[i] = v
    return np.linalg.solve(a, rhs)


def fin_cp_fraction(mach: float, aspect_ratio: float) -> float:
    """The fins' CP as a fraction of the mean aerodynamic chord behind its leading edge.

    A quarter chord below Mach 0.5; ``(AR beta - 0.67) / (2 AR beta - 1)`` above Mach 2; between,
    the quintic with the quarter chord and zero slope at Mach 0.5 and the supersonic value, slope
    and zero second and third derivatives at Mach 2.  ``AR = 2 s^2 / A`` (the fin pair's)."""
    def sup(m):
        x = aspect_ratio * math.sqrt(m * m - 1)
        return 0.25 if x <= 0.84 else (x - 0.67) / (2 * x - 1)

    if mach <= 0.5:
        return 0.25
    if mach >= 2.0:
        return sup(mach)
    beta = math.sqrt(3.0)
    x = aspect_ratio * beta
    if x <= 0.84:
        return 0.25
    slope = 0.34 / (2 * x - 1) ** 2 * aspect_ratio * 2.0 / beta
    c = _poly_fit([(0.5, 0, 0.25), (0.5, 1, 0.0), (2.0, 0, sup(2.0)), (2.0, 1, slope), (2.0, 2, 0.0), (2.0, 3, 0.0)])
    return float(np.polyval(c, mach))


# ---- body shapes ---------------------------------------------------------------------------

def shape_radius(shape: str, x: float, radius: float, length: float, param: float) -> float:
    """Radius at ``x`` from the tip of a nose of ``shape`` (OpenRocket's profiles), aft radius
    ``radius``, length ``length``."""
    if length <= 0:
        return radius
    x = min(max(x, 0.0), length)
    if shape == "conical":
        return radius * x / length
    if shape == "ogive":
        if length < radius:
            x, length = x * radius / length, radius
        if param < 1e-6:
            return radius * x / length
        big_r = math.sqrt((length ** 2 + radius ** 2) * (((2 - param) * length) ** 2 + (param * radius) ** 2)
                          / (4 * (param * radius) ** 2))
        ell = length / param
        y0 = math.sqrt(max(big_r * big_r - ell * ell, 0.0))
        return math.sqrt(max(big_r * big_r - (ell - x) ** 2, 0.0)) - y0
    if shape == "ellipsoid":
        x = x * radius / length
        return math.sqrt(max(2 * radius * x - x * x, 0.0))
    if shape == "power":
        if param <= 1e-5:
            return 0.0 if x <= 1e-5 else radius
        return radius * (x / length) ** param
    if shape == "parabolic":
        u = x / length
        return radius * (2 * u - param * u * u) / (2 - param)
    if shape == "haack":
        theta = math.acos(min(max(1 - 2 * x / length, -1.0), 1.0))
        v = theta - math.sin(2 * theta) / 2 + param * math.sin(theta) ** 3
        return radius * math.sqrt(max(v / math.pi, 0.0))
    raise InputError("shape", shape, "conical, ogive, ellipsoid, power, parabolic or haack")


_CLIPPABLE = ("ellipsoid", "power", "haack")


class _Profile:
    """The outer radius along one body component (nose cone, transition, body tube)."""

    def __init__(self, c):
        self.c = c
        self.length = c.length_m
        if isinstance(c, NoseCone):
            self.r0, self.r1 = 0.0, c.aft_radius_m
        elif isinstance(c, Transition):
            self.r0, self.r1 = c.fore_radius_m, c.aft_radius_m
        else:
            self.r0 = self.r1 = c.outer_radius_m
        self.shape = getattr(c, "shape", None)
        self.param = getattr(c, "shape_param", 0.0)
        self.clip = 0.0
        self.clipped = isinstance(c, Transition) and self.shape in _CLIPPABLE and getattr(c, "clipped", True)
        if self.clipped:
            self._solve_clip()

    def _solve_clip(self):
        lo_r, hi_r = sorted((self.r0, self.r1))
        if lo_r <= 0 or self.length <= 0:
            return
        a, b = 0.0, self.length
        for _ in range(11):
            if shape_radius(self.shape, b, hi_r, b + self.length, self.param) >= lo_r:
                break
            a, b = b, 2 * b
        while b - a > 1e-7:
            mid = 0.5 * (a + b)
            if shape_radius(self.shape, mid, hi_r, mid + self.length, self.param) > lo_r:
                b = mid
            else:
                a = mid
        self.clip = 0.5 * (a + b)

    def radius(self, x: float) -> float:
        if x <= 0:
            return self.r0
        if x >= self.length:
            return self.r1
        r0, r1 = self.r0, self.r1
        if r0 == r1 or self.shape is None:
            return r0
        if r0 > r1:
            x, r0, r1 = self.length - x, r1, r0
        if self.clipped:
            return shape_radius(self.shape, self.clip + x, r1, self.clip + self.length, self.param)
        return r0 + shape_radius(self.shape, x, r1 - r0, self.length, self.param)

    def integrals(self):
        """Wetted area, planform area, planform centroid (from the fore end) and full volume,
        summed over frusta as OpenRocket integrates."""
        n, ln = BODY_DIVISIONS, self.length
        if ln <= 0:
            return 0.0, 0.0, 0.0, 0.0
        xs = np.linspace(0.0, ln, n + 1)
        rs = np.array([self.radius(x) for x in xs])
        r1, r2, dx = rs[:-1], rs[1:], ln / n
        wet = math.pi * float(np.sum((r1 + r2) * np.sqrt((r1 - r2) ** 2 + dx * dx)))
        da = dx * (r1 + r2)
        plan = float(np.sum(da))
        moment = float(np.sum(da * xs[:-1] + 2 * dx * dx * (r1 / 6 + r2 / 3)))
        vol = math.pi / 3 * float(np.sum(dx * (r1 * r1 + r1 * r2 + r2 * r2)))
        return wet, plan, (moment / plan if plan > 0 else 0.0), vol


# ---- nose and shoulder pressure drag --------------------------------------------------------

# Zero-lift pressure drag of fineness-3 noses (NASA TR-R-100), (Mach, Cd) on the frontal area.
_TABLES = {
    "ellipsoid": ((1.2, 1.25, 1.3, 1.4, 1.6, 2.0, 2.4), (0.110, 0.128, 0.140, 0.148, 0.152, 0.159, 0.162)),
    "x14": ((1.2, 1.3, 1.4, 1.6, 1.8, 2.2, 2.6, 3.0, 3.6), (0.140, 0.156, 0.169, 0.192, 0.206, 0.227, 0.241, 0.249, 0.252)),
    "x12": ((0.925, 0.95, 1.0, 1.05, 1.1, 1.2, 1.3, 1.7, 2.0), (0, 0.014, 0.050, 0.060, 0.059, 0.081, 0.084, 0.085, 0.078)),
    "x34": ((0.8, 0.9, 1.0, 1.06, 1.2, 1.4, 1.6, 2.0, 2.8, 3.4),
            (0, 0.015, 0.078, 0.121, 0.110, 0.098, 0.090, 0.084, 0.078, 0.074)),
    "vonkarman": ((0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 2.0, 3.0),
                  (0, 0.010, 0.027, 0.055, 0.070, 0.081, 0.095, 0.097, 0.091, 0.083)),
    "lvhaack": ((0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 2.0), (0, 0.010, 0.024, 0.066, 0.084, 0.100, 0.114, 0.117, 0.113)),
    "parabolic": ((0.95, 0.975, 1.0, 1.05, 1.1, 1.2, 1.4, 1.7), (0, 0.016, 0.041, 0.092, 0.109, 0.119, 0.113, 0.108)),
    "parabolic12": ((0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.3, 1.5, 1.8), (0, 0.016, 0.042, 0.100, 0.126, 0.125, 0.100, 0.090, 0.088)),
    "parabolic34": ((0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.7), (0, 0.023, 0.073, 0.098, 0.107, 0.106, 0.089, 0.082)),
}
_BLUNT_M = np.arange(0.0, 3.0 - 1e-9, 0.05)
_BLUNT = (tuple(_BLUNT_M), tuple(stagnation_cd(m) for m in _BLUNT_M))


def _ogive_curve(param: float, sinphi: float):
    """Pressure drag of a cone or ogive from Mach 1 up: a cubic to Mach 1.3, then
    ``2.1 sin^2(phi) + 0.5 sin(phi) / sqrt(M^2 - 1)``, times a shape-parameter factor."""
    cd1, cd13 = sinphi, 2.1 * sinphi ** 2 + 0.6019 * sinphi
    c = _poly_fit([(1.0, 0, cd1), (1.3, 0, cd13), (1.0, 1, 4 / (GAMMA + 1) * (1 - 0.5 * cd1)), (1.3, 1, -1.1341 * sinphi)])
    mul = 0.72 * (param - 0.5) ** 2 + 0.82
    ms = [1.0 + 0.02 * i for i in range(16)]
    ys = [mul * float(np.polyval(c, m)) for m in ms]
    ms2 = [1.32 + 0.02 * i for i in range(134)]
    ys += [mul * (2.1 * sinphi ** 2 + 0.5 * sinphi / math.sqrt(m * m - 1)) for m in ms2]
    return ms + ms2, ys


def _value(curve, m):
    return float(np.interp(m, curve[0], curve[1]))


def _blend(c1, c2, p):
    xs = sorted(set(c1[0]) | set(c2[0]))
    return xs, [p * _value(c2, m) + (1 - p) * _value(c1, m) for m in xs]


def nose_pressure_curve(shape: str, param: float, fineness: float, sinphi: float):
    """(Mach points, Cd on the frontal area) of a nose or shoulder's pressure drag, OpenRocket's way."""
    cone = None
    if shape in ("conical", "ogive"):
        curve = _ogive_curve(0.0 if shape == "conical" else param, sinphi)
    else:
        cone = _ogive_curve(0.0, 1 / math.sqrt(1 + 4 * fineness ** 2))
        t = _TABLES
        if shape == "ellipsoid":
            base = t["ellipsoid"]
        elif shape == "power":
            pairs = ((_BLUNT, t["x14"]), (t["x14"], t["x12"]), (t["x12"], t["x34"]), (t["x34"], cone))
            k = min(int(param / 0.25), 3) if param < 1.0 else 3
            base = _blend(*pairs[k], (param - 0.25 * k) * 4)
        elif shape == "parabolic":
            if param <= 0.5:
                base = _blend(cone, t["parabolic12"], param * 2)
            elif param <= 0.75:
                base = _blend(t["parabolic12"], t["parabolic34"], (param - 0.5) * 4)
            else:
                base = _blend(t["parabolic34"], t["parabolic"], (param - 0.75) * 4)
        else:  # haack
            base = _blend(t["vonkarman"], t["lvhaack"], min(param * 3, 1.0))
        log4 = math.log(fineness + 1) / math.log(4)
        ys = []
        for m, v in zip(*base):
            stag = _value(_BLUNT, m)
            ys.append(stag * (v / stag) ** log4 if v > 0 else 0.0)
        curve = (list(base[0]), ys)
    # below the first point: Cd = a M^b + 0.8 sin^2(phi), when that is well posed
    m0 = curve[0][0]
    v0 = _value(curve, m0)
    if v0 < 0.001:
        return curve
    cd0 = 0.8 * sinphi ** 2
    d0 = (_value(curve, m0 + 0.01) - v0) / 0.01
    if cd0 >= v0 - 0.01 or d0 <= 0.01:
        return curve
    b = m0 * d0 / (v0 - cd0)
    a = (v0 - cd0) / m0 ** b
    sub = [0.05 * i for i in range(int(math.ceil(m0 / 0.05 - 1e-9)))]
    return sub + list(curve[0]), [a * m ** b + cd0 for m in sub] + list(curve[1])


# ---- fins ----------------------------------------------------------------------------------

def _polygon_area(pts) -> float:
    s = 0.0
    for (x1, y1), (x2, y2) in zip(pts, pts[1:] + pts[:1]):
        s += x1 * y2 - x2 * y1
    return abs(s) / 2


@dataclass
class FinGeometry:
    """What the method needs of one fin: span, planform area, the mean aerodynamic chord (its
    length and leading edge from the root's leading edge), the mean cosines of the mid-chord and
    leading-edge sweep, and the fin pair's aspect ratio ``2 s^2 / A``."""

    span: float
    area: float
    mac_length: float
    mac_lead: float
    mac_span: float
    cos_gamma: float
    cos_gamma_lead: float

    @property
    def aspect_ratio(self) -> float:
        return 2 * self.span ** 2 / self.area if self.area > 0 else 0.0


def fin_geometry(f: FinSet) -> FinGeometry:
    """Chords at 48 spanwise stations of the fin's outline, summed as OpenRocket sums them."""
    pts = [(float(x), float(y)) for x, y in f.outline()]
    x0 = pts[0][0]
    pts = [(x - x0, y) for x, y in pts]
    span = max(y for _, y in pts)
    area = _polygon_area(pts)
    n = FIN_DIVISIONS
    lead = np.full(n, np.inf)
    trail = np.full(n, -np.inf)
    closed = pts + [pts[0]]
    for (x1, y1), (x2, y2) in zip(closed[:-1], closed[1:]):
        if abs(y1 - y2) <= 0.001:  # OpenRocket skips edges within 1 mm of level
            continue
        i1 = min(max(int(y1 * 1.0001 / span * (n - 1)), 0), n - 1)
        i2 = min(max(int(y2 * 1.0001 / span * (n - 1)), 0), n - 1)
        for i in range(min(i1, i2), max(i1, i2) + 1):
            y = i * span / (n - 1)
            x = (y - y2) / (y1 - y2) * x1 + (y1 - y) / (y1 - y2) * x2
            x = min(max(x, min(x1, x2)), max(x1, x2))
            lead[i] = min(lead[i], x)
            trail[i] = max(trail[i], x)
    bad = ~np.isfinite(lead) | ~np.isfinite(trail)
    lead[bad] = 0.0
    trail[bad] = 0.0
    dy = span / (n - 1)
    chord = trail - lead
    ys = np.arange(n) * dy
    tot = float(np.sum(chord)) * dy
    if tot <= 0:
        return FinGeometry(span, area, 0.0, 0.0, 0.0, 0.0, 0.0)
    mid = (trail + lead) / 2
    cos_g = float(np.sum(dy / np.hypot(np.diff(mid), dy))) / (n - 1)
    cos_gl = float(np.sum(dy / np.hypot(np.diff(lead), dy))) / (n - 1)
    return FinGeometry(span, area, float(np.sum(chord * chord)) * dy / tot, float(np.sum(lead * chord)) * dy / tot,
                       float(np.sum(ys * chord)) * dy / tot, cos_g, cos_gl)


# ---- the rocket as the method sees it ------------------------------------------------------

@dataclass
class _Body:
    comp: object
    x: float
    count: int
    prof: _Profile
    wet: float
    plan: float
    plan_center: float
    volume: float
    prev_aft: float     # aft radius of the component before it (0: none)
    next_fore: float    # fore radius of the component after it (0: none)
    curve: tuple | None  # nose / shoulder pressure curve
    fineness: float


@dataclass
class _Fins:
    comp: FinSet
    x: float
    count: int
    geo: FinGeometry
    body_radius: float
    interfering: int


@dataclass
class _TubeFins:
    comp: TubeFinSet
    x: float
    count: int
    body_radius: float


@dataclass
class _Model:
    rocket: Rocket
    a_ref: float
    d_ref: float
    length: float
    bodies: list = field(default_factory=list)
    fins: list = field(default_factory=list)
    tubefins: list = field(default_factory=list)
    lugs: list = field(default_factory=list)      # (LaunchLug, count)
    buttons: list = field(default_factory=list)   # (RailButton, count)


def _radius_at(parent, x_abs: float) -> float:
    if isinstance(parent, (NoseCone, Transition, BodyTube)):
        return _Profile(parent).radius(x_abs - parent.x)
    return 0.0


def _body_chain(ext: list, count: int, m: _Model):
    for i, c in enumerate(ext):
        prof = _Profile(c)
        wet, plan, pc, vol = prof.integrals()
        prev_aft = _Profile(ext[i - 1]).r1 if i > 0 else 0.0
        next_fore = _Profile(ext[i + 1]).r0 if i + 1 < len(ext) else 0.0
        curve, fin = None, 0.0
        if prof.r0 != prof.r1:
            fin = prof.length / (2 * abs(prof.r1 - prof.r0))
        if prof.r0 < prof.r1 and prof.length >= 0.001:
            r99 = prof.radius(0.99 * prof.length)
            if prof.shape == "ogive" and prof.param == 1.0:
                sinphi = 0.0
            else:
                sinphi = (prof.r1 - r99) / math.hypot(prof.r1 - r99, 0.01 * prof.length)
            curve = nose_pressure_curve(prof.shape, prof.param, fin, sinphi)
        m.bodies.append(_Body(c, c.x, count, prof, wet, plan, pc, vol, prev_aft, next_fore, curve, fin))
        _attached(c, count, m)


def _attached(parent, count: int, m: _Model):
    fin_sets = [ch for ch in parent.children if isinstance(ch, FinSet)]
    for ch in parent.children:
        if isinstance(ch, FinSet):
            geo = fin_geometry(ch)
            lead, trail = ch.x, ch.x + ch.length_along
            if trail - lead < 0.007:
                n = ch.count
            else:
                n = sum(o.count for o in fin_sets if o.x < trail - 0.005 and o.x + o.length_along > lead + 0.005)
            m.fins.append(_Fins(ch, ch.x, count, geo, _radius_at(parent, ch.x), max(n, ch.count)))
        elif isinstance(ch, TubeFinSet):
            m.tubefins.append(_TubeFins(ch, ch.x, count, _radius_at(parent, ch.x)))
        elif isinstance(ch, LaunchLug):
            m.lugs.append((ch, count * max(int(getattr(ch, "count", 1)), 1)))
        elif isinstance(ch, RailButton):
            m.buttons.append((ch, count))
        elif isinstance(ch, PodSet):
            _body_chain(list(ch.children), count * ch.count, m)


def _model(rocket: Rocket) -> _Model:
    layout(rocket)
    r = reference_radius(rocket)
    for c in rocket.walk():
        if isinstance(c, PodSet):
            for pc in c.children:
                if isinstance(pc, (NoseCone, BodyTube, Transition)):
                    p = _Profile(pc)
                    r = max(r, p.r0, p.r1)
    if r <= 0:
        raise InputError("design", "no radius", "a rocket with a body of non-zero radius")
    m = _Model(rocket, math.pi * r * r, 2 * r, rocket_length(rocket))
    _body_chain(rocket.external(), 1, m)
    m.length = aerodynamic_length(m)
    return m


def aerodynamic_length(m: _Model) -> float:
    """The rocket's length as the air sees it (for the Reynolds number and the roughness): from the
    foremost to the aftmost point of its bodies and fins, fin tips swept behind the tail included."""
    lo = min((b.x for b in m.bodies), default=0.0)
    hi = max((b.x + b.prof.length for b in m.bodies), default=0.0)
    for f in m.fins:
        xs = [p[0] for p in f.comp.outline()]
        lo, hi = min(lo, f.x + min(xs) - xs[0]), max(hi, f.x + max(xs) - xs[0])
    for t in m.tubefins:
        lo, hi = min(lo, t.x), max(hi, t.x + t.comp.length_m)
    return hi - lo


def reference(rocket: Rocket) -> tuple[float, float]:
    """OpenRocket's reference: the area and diameter of the largest external diameter."""
    m = _model(rocket)
    return m.a_ref, m.d_ref


# ---- normal force --------------------------------------------------------------------------

@dataclass
class Normal:
    """The normal force of the whole rocket, linear in the angle of attack (per rad, on the
    reference area), its centre of pressure (m from the nose tip) and each component's share;
    ``body_lift_k`` and ``body_lift_cp_m``: the body lift ``CN = K sin^2(alpha)`` and where it acts.
    ``cn_alpha_body`` / ``cp_body_m``: the nose cones' and transitions' share (it scales with
    ``sin(alpha)``, the fins' with ``alpha``), for :meth:`cp_at`."""

    cn_alpha: float
    cp_m: float
    parts: list
    body_lift_k: float
    body_lift_cp_m: float
    cn_alpha_body: float = 0.0
    cp_body_m: float = 0.0

    def cn(self, alpha: float) -> float:
        """The normal-force coefficient at angle of attack ``alpha`` (rad), body lift included."""
        a = abs(alpha)
        s = math.sin(a)
        fins = self.cn_alpha - self.cn_alpha_body
        return math.copysign(self.cn_alpha_body * s + fins * min(a, STALL_ANGLE) + self.body_lift_k * s * s, alpha)

    def cp_at(self, alpha: float) -> float:
        """The centre of pressure at angle of attack ``alpha`` (rad), body lift included."""
        a = abs(alpha)
        if a < 1e-9:
            return self.cp_m
        sinc = math.sin(a) / a
        fins = self.cn_alpha - self.cn_alpha_body
        x_fins = (self.cn_alpha * self.cp_m - self.cn_alpha_body * self.cp_body_m) / fins if fins else 0.0
        w = [self.cn_alpha_body * sinc, fins * min(a, STALL_ANGLE) / a, self.body_lift_k * math.sin(a) * sinc]
        xs = [self.cp_body_m, x_fins, self.body_lift_cp_m]
        tot = sum(w)
        return sum(wi * xi for wi, xi in zip(w, xs)) / tot if tot else self.cp_m


def _normal(m: _Model, mach: float) -> Normal:
    parts = []
    k_sum = k_mom = 0.0
    body_cna = body_mom = 0.0
    for b in m.bodies:
        p = b.prof
        k = BODY_LIFT_K * b.plan / m.a_ref * b.count
        k_sum += k
        k_mom += k * (b.x + b.plan_center)
        if p.r0 != p.r1:
            a0, a1 = math.pi * p.r0 ** 2, math.pi * p.r1 ** 2
            cna = 2 * (a1 - a0) / m.a_ref * b.count
            cp = b.x + (p.length * a1 - b.volume) / (a1 - a0)
            parts.append((b.comp.name, cna, cp))
            body_cna += cna
            body_mom += cna * cp
    for f in m.fins:
        g = f.geo
        cna1 = fin_cna1(mach, g.span, g.area, g.cos_gamma, m.a_ref)
        cna = cna1 * fin_count_factor(f.interfering) * f.comp.count / f.interfering \
            * interference_factor(f.body_radius, g.span) * f.count
        cp = f.x + g.mac_lead + fin_cp_fraction(mach, g.aspect_ratio) * g.mac_length
        parts.append((f.comp.name, cna, cp))
    for t in m.tubefins:
        tf = t.comp
        r_in = tf.outer_radius_m - tf.thickness_m
        ar = 2 * r_in / tf.length_m
        arp = 2 * ar / math.pi
        cna = 2 * (arp / (1 + arp)) * math.pi ** 2 * r_in * tf.length_m / m.a_ref * tf.count * t.count
        parts.append((tf.name, cna, t.x + fin_cp_fraction(mach, ar) * tf.length_m))
    cna = sum(p[1] for p in parts)
    cp = sum(p[1] * p[2] for p in parts) / cna if cna else 0.0
    return Normal(cna, cp, parts, k_sum, k_mom / k_sum if k_sum else 0.0, body_cna,
                  body_mom / body_cna if body_cna else 0.0)


def normal_force(rocket: Rocket, mach: float) -> Normal:
    """Normal-force slope, centre of pressure and each component's share at Mach ``mach``."""
    _check_mach(mach)
    return _normal(_model(rocket), float(mach))


# ---- drag ----------------------------------------------------------------------------------

@dataclass
class Drag:
    """Zero-lift drag coefficient on the reference area: ``cd = friction + pressure + base``;
    ``parts``: (component name, friction, pressure, base) for each component."""

    cd: float
    friction: float
    pressure: float
    base: float
    parts: list
    reynolds: float = 0.0


def _tube_pressure(v, nu, length, r_out, r_in, roughness, stag, base, a_ref):
    """A short open tube (launch lug, tube fin): the pipe's pressure drop (Swamee-Jain friction
    factor, Darcy-Weisbach) on its bore plus 0.7 (stagnation + base) on its wall's face."""
    if v <= 0:
        return 0.0
    inner = math.pi * r_in * r_in
    face = math.pi * r_out * r_out - inner
    tube = 0.0
    if inner > 1e-12:
        d = 2 * r_in
        re = v * d / nu
        f = 0.25 / math.log10(roughness / (3.7 * d) + 5.74 / re ** 0.9) ** 2
        tube = f * length / d
    return (tube * inner + 0.7 * (stag + base) * face) / a_ref


_BUTTON_CD = ((0.0, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 1.0, 1.6, 2.0, 2.8, 100.0),
              (1.2, 1.22, 1.25, 1.3, 1.4, 1.5, 1.6, 2.1, 1.5, 1.45, 1.33, 1.33))


def _button_pressure(b: RailButton, mach, v, nu, stag, a_ref):
    """Rail buttons: cylinders across the flow (Gowen & Perkins' Cd), at the mean speed over their
    height in the turbulent boundary layer ``0.37 x / Re_x^0.2``."""
    ht = b.height_m
    od, idia = b.outer_diameter_m, b.inner_diameter_m
    inner_ht = max(ht - getattr(b, "base_height_m", 0.002) - getattr(b, "flange_height_m", 0.002), 0.0)
    area = ht * od - (od - idia) * inner_ht
    if mach <= 0 or v <= 0:
        mul = 8.786395072609939e-4
    else:
        mul = 0.0
        sep = getattr(b, "separation_m", 0.0)
        for i in range(b.count):
            x = max(b.x + i * sep, 1e-6)
            delta = 0.37 * x / (v * x / nu) ** 0.2
            mm = (ht - 0.5 * delta) * mach / ht if ht > delta else ht / 2 / delta * mach
            cd = float(np.interp(mm, *_BUTTON_CD))
            mul += cd * mm * mm / (mach * mach)
        mul /= b.count
    return mul * stag * area / a_ref * b.count


def _drag(m: _Model, mach: float, a: float, nu: float) -> Drag:
    v = mach * a
    re = v * m.length / nu
    perfect = bool(getattr(m.rocket, "perfect_finish", False))
    cf = friction_coefficient(re, mach, perfect)
    stag, base = stagnation_cd(mach), base_cd(mach)

    def comp_cf(c):
        rough = roughness_cf(finish_roughness(c.finish), m.length, mach)
        if perfect:
            return rough if (re > 1e6 and rough > cf) else cf
        return max(cf, rough)

    parts = []
    body_f = 0.0
    min_x, max_x, max_r = math.inf, 0.0, 0.0
    body_rows = []
    for b in m.bodies:
        p = b.prof
        fr = comp_cf(b.comp) * b.wet / m.a_ref * b.count
        body_f += fr
        min_x, max_x, max_r = min(min_x, b.x), max(max_x, b.x + p.length), max(max_r, p.r0, p.r1)
        pr = 0.0
        if p.r0 != p.r1:
            frontal = math.pi * abs(p.r0 ** 2 - p.r1 ** 2)
            if p.length < 0.001:
                pr = (stag if p.r0 < p.r1 else base) * frontal / m.a_ref
            elif p.r1 < p.r0:  # boattail
                cdb = base * frontal / m.a_ref
                pr = 0.0 if b.fineness >= 3 else (cdb if b.fineness <= 1 else cdb * (3 - b.fineness) / 2)
            else:
                pr = _value(b.curve, mach) * frontal / m.a_ref
        if b.prev_aft < p.r0:
            pr += stag * math.pi * (p.r0 ** 2 - b.prev_aft ** 2) / m.a_ref
        ba = base * math.pi * (p.r1 ** 2 - b.next_fore ** 2) / m.a_ref if b.next_fore < p.r1 else 0.0
        body_rows.append([b.comp.name, fr, pr * b.count, ba * b.count])
    fb = (max_x - min_x + 0.0001) / max_r if max_r > 0 else math.inf
    corr = 1 + 1 / (2 * fb)
    for row in body_rows:
        row[1] *= corr
    parts += [tuple(r) for r in body_rows]
    for f in m.fins:
        g, c = f.geo, f.comp
        n = c.count * f.count
        fr = comp_cf(c) * (1 + 2 * c.thickness_m / g.mac_length) * 2 * g.area / m.a_ref * n if g.mac_length > 0 else 0.0
        if c.cross_section == "square":
            le, te = stag, base
        else:
            if mach < 0.9:
                le = (1 - mach * mach) ** -0.417 - 1
            elif mach < 1:
                le = 1 - 1.785 * (mach - 0.9)
            else:
                le = 1.214 - 0.502 / mach ** 2 + 0.1095 / mach ** 4
            te = base / 2 if c.cross_section == "rounded" else 0.0
        pr = (le * g.cos_gamma_lead ** 2 + te) * g.span * c.thickness_m / m.a_ref * n
        parts.append((c.name, fr, pr, 0.0))
    for t in m.tubefins:
        tf = t.comp
        rb, ro = t.body_radius, tf.outer_radius_m
        ri = ro - tf.thickness_m
        d = math.sqrt((rb + ro) ** 2 - ro ** 2)
        th1 = math.acos(ro / (ro + rb))
        th2 = math.pi / 2 - th1
        interstice = d * ro - ro * ro * th1 - rb * rb * th2
        wet = tf.length_m * 2 * (math.pi - th1) * ro - tf.length_m * 2 * th2 * rb
        n = tf.count * t.count
        fr = comp_cf(tf) * wet / m.a_ref * n
        pr = (_tube_pressure(v, nu, tf.length_m, ro, ri, finish_roughness(tf.finish), stag, base, m.a_ref)
              + (stag + base) * interstice / m.a_ref) * n
        parts.append((tf.name, fr, pr, 0.0))
    for lug, n in m.lugs:
        pr = _tube_pressure(v, nu, lug.length_m, lug.outer_radius_m, max(lug.outer_radius_m - lug.thickness_m, 0.0),
                            finish_roughness(lug.finish), stag, base, m.a_ref) * n
        parts.append((lug.name, 0.0, pr, 0.0))
    for btn, n in m.buttons:
        parts.append((btn.name, 0.0, _button_pressure(btn, mach, v, nu, stag, m.a_ref) * n, 0.0))
    fr = sum(p[1] for p in parts)
    pr = sum(p[2] for p in parts)
    ba = sum(p[3] for p in parts)
    return Drag(fr + pr + ba, fr, pr, ba, parts, re)


def _check_mach(mach):
    if not (isinstance(mach, (int, float, np.floating)) and math.isfinite(mach) and 0 <= mach <= 10):
        raise InputError("mach", mach, "a Mach number from 0 to 10")


def _check_conditions(a, nu):
    if not (math.isfinite(a) and a > 0):
        raise InputError("speed_of_sound", a, "a speed of sound > 0 (m/s)")
    if not (math.isfinite(nu) and nu > 0):
        raise InputError("kinematic_viscosity", nu, "a kinematic viscosity > 0 (m^2/s)")


def drag(rocket: Rocket, mach: float, *, speed_of_sound: float = 340.3, kinematic_viscosity: float = 1.5e-5,
         thrusting: bool = False) -> Drag:
    """Zero-lift drag coefficient at Mach ``mach`` with its friction, pressure and base parts.

    ``thrusting`` changes nothing: OpenRocket keeps the full base drag while the motor burns."""
    _check_mach(mach)
    _check_conditions(speed_of_sound, kinematic_viscosity)
    return _drag(_model(rocket), float(mach), speed_of_sound, kinematic_viscosity)


# ---- damping, tables, recovery --------------------------------------------------------------

def damping(rocket: Rocket, cg_m: float) -> float:
    """Pitch-damping coefficient ``K`` (m^2) about the CG at ``cg_m``: the damping moment is
    ``-0.5 rho A_ref d_ref K q|q|`` (``q`` the pitch rate).

    OpenRocket's terms: the body ``0.275 d_mean (x_cg^4 + (L - x_cg)^4) / (A_ref d_ref)`` (``d_mean``
    the body's planform area over its length) and each fin set
    ``0.6 min(N, 4) A_fin |x_midchord - x_cg|^3 / (A_ref d_ref)``, the sum tripled as OpenRocket
    does.  It depends on the CG, which moves as the motor burns."""
    if not math.isfinite(cg_m):
        raise InputError("cg_m", cg_m, "a finite CG position (m from the nose tip)")
    m = _model(rocket)
    plan = sum(b.plan for b in m.bodies)
    ln = sum(b.prof.length for b in m.bodies)
    d_mean = plan / ln if ln > 0 else 0.0
    k = 0.275 * d_mean / (m.a_ref * m.d_ref) * (cg_m ** 4 + (ln - cg_m) ** 4)
    for f in m.fins:
        g = f.geo
        mid = f.x + g.mac_lead + 0.5 * g.mac_length
        k += 0.6 * min(f.comp.count, 4) * g.area * abs(mid - cg_m) ** 3 / (m.a_ref * m.d_ref)
    return 3.0 * k


def tables(rocket: Rocket, machs, *, speed_of_sound: float = 340.3, kinematic_viscosity: float = 1.5e-5
           ) -> dict[str, np.ndarray]:
    """Aerodynamic tables on a Mach grid: ``mach``, ``cn_alpha``, ``cp_m``, ``cd_off`` (motor off),
    ``cd_on`` (motor burning: the same, as OpenRocket), ``cd_friction``, ``cd_pressure``, ``cd_base``;
    and, constant, ``body_lift_k``, ``body_lift_cp_m``, ``a_ref``, ``d_ref``."""
    _check_conditions(speed_of_sound, kinematic_viscosity)
    ms = np.atleast_1d(np.asarray(machs, dtype=float))
    for mv in ms:
        _check_mach(float(mv))
    m = _model(rocket)
    cols = {k: np.zeros(len(ms)) for k in ("cn_alpha", "cp_m", "cd_off", "cd_on", "cd_friction", "cd_pressure",
                                            "cd_base")}
    nrm = None
    for i, mv in enumerate(ms):
        nrm = _normal(m, float(mv))
        d = _drag(m, float(mv), speed_of_sound, kinematic_viscosity)
        cols["cn_alpha"][i], cols["cp_m"][i] = nrm.cn_alpha, nrm.cp_m
        cols["cd_off"][i] = cols["cd_on"][i] = d.cd
        cols["cd_friction"][i], cols["cd_pressure"][i], cols["cd_base"][i] = d.friction, d.pressure, d.base
    cols["mach"] = ms
    n = len(ms)
    cols["body_lift_k"] = np.full(n, nrm.body_lift_k if nrm else 0.0)
    cols["body_lift_cp_m"] = np.full(n, nrm.body_lift_cp_m if nrm else 0.0)
    cols["a_ref"] = np.full(n, m.a_ref)
    cols["d_ref"] = np.full(n, m.d_ref)
    return cols


def parachute_cda(p: Parachute) -> float:
    """A parachute's drag area (m^2): its Cd (0.8 when auto) on the canopy's disc."""
    return p.cd_value * math.pi * p.diameter_m ** 2 / 4


def streamer_cd(s: Streamer) -> float:
    """A streamer's Cd on its strip area: given, or OpenRocket's estimate from the strip's length
    ``L`` (m) and the material's surface density ``rho_s`` (kg/m^2):
    ``0.034 (rho_s + 0.025) / 0.105 (L + 1) / L``, at most 0.4."""
    if s.cd is not None:
        return s.cd
    rho = s.material.density
    return min(0.034 * ((rho + 0.025) / 0.105) * (s.strip_length_m + 1) / s.strip_length_m, 0.4)


def streamer_cda(s: Streamer) -> float:
    """A streamer's drag area (m^2): its Cd on the strip's area, length x width."""
    return streamer_cd(s) * s.strip_length_m * s.strip_width_m
