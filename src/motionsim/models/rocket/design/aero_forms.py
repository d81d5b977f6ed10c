"""The published pieces of OpenRocket's extended Barrowman method: closed forms and shapes.

Stagnation and base drag, skin friction and its roughness limit, the fins' normal-force slope
(Diederich subsonic, the second-order supersonic term, the joining polynomial), their CP along the
mean aerodynamic chord, the fin-count and fin-body interference factors; the body profiles of
OpenRocket's nose and transition shapes; the nose pressure-drag curves (NASA TR-R-100's data); the
fin's chord geometry.  :mod:`.aero` puts them together for a whole rocket.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ....core.errors import InputError
from .components import FinSet, NoseCone, Transition

GAMMA = 1.4
#: OpenRocket's roughness heights of the surface finishes (m)
FINISH_ROUGHNESS_M = {"rough": 500e-6, "unfinished": 150e-6, "normal": 60e-6, "smooth": 20e-6,
                      "polished": 2e-6, "mirror": 0.0}
BODY_DIVISIONS = 128   # frusta along a body component
FIN_DIVISIONS = 48     # spanwise stations of a fin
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
