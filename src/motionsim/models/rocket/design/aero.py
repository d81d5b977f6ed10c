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
* **Pitch damping**: OpenRocket's body and fin terms, tripled as OpenRocket does, about the nose
  tip as OpenRocket 24.12 takes them (its pitch centre is never moved to the CG).

Every length is metres from the nose tip; the reference is the largest external diameter.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ....core.errors import InputError
from .aero_forms import (  # noqa: F401  (the published pieces, re-exported)
    FINISH_ROUGHNESS_M, FinGeometry, _Profile, _value, base_cd, fin_cna1, fin_count_factor, fin_cp_fraction,
    fin_geometry, finish_roughness, friction_coefficient, interference_factor, nose_pressure_curve, roughness_cf,
    shape_radius, stagnation_cd,
)
from .components import (
    BodyTube, FinSet, LaunchLug, NoseCone, Parachute, PodSet, RailButton, Rocket, Streamer, Transition, TubeFinSet,
)
from .layout import layout, length as rocket_length, reference_radius

BODY_LIFT_K = 1.1
STALL_ANGLE = math.radians(20.0)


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
        return float(cp_with_alpha(self.cn_alpha, self.cp_m, self.cn_alpha_body, self.cp_body_m, self.body_lift_k,
                                   self.body_lift_cp_m, alpha))


def cp_with_alpha(cn_alpha, cp_m, cn_alpha_body, cp_body_m, body_lift_k, body_lift_cp_m, alpha):
    """The centre of pressure at angle of attack ``alpha`` (rad; arrays broadcast): the bodies' share
    scales with sin(alpha), the fins' with alpha (to their stall), the body lift with sin^2(alpha)."""
    a = np.abs(np.asarray(alpha, float))
    small = a < 1e-9
    a_safe = np.where(small, 1.0, a)
    sinc = np.where(small, 1.0, np.sin(a_safe) / a_safe)
    fins = cn_alpha - cn_alpha_body
    x_fins = np.where(fins != 0, (cn_alpha * cp_m - cn_alpha_body * cp_body_m) / np.where(fins != 0, fins, 1.0), 0.0)
    w_body = cn_alpha_body * sinc
    w_fins = fins * np.where(small, 1.0, np.minimum(a_safe, STALL_ANGLE) / a_safe)
    w_lift = body_lift_k * np.where(small, 0.0, np.sin(a_safe)) * sinc
    tot = w_body + w_fins + w_lift
    x = (w_body * cp_body_m + w_fins * x_fins + w_lift * body_lift_cp_m) / np.where(tot != 0, tot, 1.0)
    return np.where(tot != 0, x, cp_m)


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


def _fin_drag(f: _Fins, cf: float, mach, stag, base, a_ref):
    """A fin set's (name, friction, pressure, 0): friction on both faces corrected for thickness,
    ``(1 + 2 t / MAC)``; the leading edge by cross-section (blunt, or rounded as Hoerner) times the
    squared cosine of its sweep, and the trailing edge's base drag (half for a rounded one), on
    span x thickness."""
    g, c = f.geo, f.comp
    n = c.count * f.count
    fr = cf * (1 + 2 * c.thickness_m / g.mac_length) * 2 * g.area / a_ref * n if g.mac_length > 0 else 0.0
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
    pr = (le * g.cos_gamma_lead ** 2 + te) * g.span * c.thickness_m / a_ref * n
    return (c.name, fr, pr, 0.0)


def _tube_fin_drag(t: _TubeFins, cf: float, v, nu, stag, base, a_ref):
    """A tube-fin set's (name, friction, pressure, 0): friction on each tube's outside less what the
    body masks; each tube as a short pipe, plus stagnation and base drag on the interstice between
    tube and body."""
    tf = t.comp
    rb, ro = t.body_radius, tf.outer_radius_m
    ri = ro - tf.thickness_m
    d = math.sqrt((rb + ro) ** 2 - ro ** 2)
    th1 = math.acos(ro / (ro + rb))
    th2 = math.pi / 2 - th1
    interstice = d * ro - ro * ro * th1 - rb * rb * th2
    wet = tf.length_m * 2 * (math.pi - th1) * ro - tf.length_m * 2 * th2 * rb
    n = tf.count * t.count
    fr = cf * wet / a_ref * n
    pr = (_tube_pressure(v, nu, tf.length_m, ro, ri, finish_roughness(tf.finish), stag, base, a_ref)
          + (stag + base) * interstice / a_ref) * n
    return (tf.name, fr, pr, 0.0)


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
    parts += [_fin_drag(f, comp_cf(f.comp), mach, stag, base, m.a_ref) for f in m.fins]
    parts += [_tube_fin_drag(t, comp_cf(t.comp), v, nu, stag, base, m.a_ref) for t in m.tubefins]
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

def damping(rocket: Rocket, about_m: float = 0.0) -> float:
    """Pitch-damping coefficient ``K`` (m^2): the damping moment is ``-0.5 rho A_ref d_ref K q|q|``
    (``q`` the pitch rate), and OpenRocket caps its size at the restoring moment's.

    OpenRocket's terms about the point ``x0 = about_m``: the body
    ``0.275 d_mean (x0^4 + (L - x0)^4) / (A_ref d_ref)`` (``d_mean`` the bodies' planform area over
    their length ``L``) and each fin set ``0.6 min(N, 4) A_fin |x_midchord - x0|^3 / (A_ref d_ref)``,
    the sum tripled as OpenRocket does.  The published method takes ``x0`` at the CG; OpenRocket
    24.12 leaves its pitch centre at the nose tip, so its flights use ``x0 = 0`` (the default here:
    its stored damping coefficients match this to 0.1 %)."""
    if not (isinstance(about_m, (int, float)) and math.isfinite(about_m)):
        raise InputError("about_m", about_m, "a finite position (m from the nose tip)")
    m = _model(rocket)
    plan = sum(b.plan for b in m.bodies)
    ln = sum(b.prof.length for b in m.bodies)
    d_mean = plan / ln if ln > 0 else 0.0
    x0 = about_m
    k = 0.275 * d_mean / (m.a_ref * m.d_ref) * (x0 ** 4 + (ln - x0) ** 4)
    for f in m.fins:
        g = f.geo
        mid = f.x + g.mac_lead + 0.5 * g.mac_length
        k += 0.6 * min(f.comp.count, 4) * g.area * abs(mid - x0) ** 3 / (m.a_ref * m.d_ref)
    return 3.0 * k


def tables(rocket: Rocket, machs, *, speed_of_sound: float = 340.3, kinematic_viscosity: float = 1.5e-5
           ) -> dict[str, np.ndarray]:
    """Aerodynamic tables on a Mach grid: ``mach``, ``cn_alpha``, ``cp_m``, ``cd_off`` (motor off),
    ``cd_on`` (motor burning: the same, as OpenRocket), ``cd_friction``, ``cd_pressure``, ``cd_base``;
    and, constant, ``body_lift_k``, ``body_lift_cp_m``, ``cn_alpha_body``, ``cp_body_m`` (the bodies'
    share of the normal force), ``a_ref``, ``d_ref``."""
    _check_conditions(speed_of_sound, kinematic_viscosity)
    ms = np.atleast_1d(np.asarray(machs, dtype=float))
    for mv in ms:
        _check_mach(float(mv))
    m = _model(rocket)
    cols = {k: np.zeros(len(ms)) for k in ("cn_alpha", "cp_m", "cd_off", "cd_on", "cd_friction", "cd_pressure",
                                            "cd_base")}
    nrm = first = None
    for i, mv in enumerate(ms):
        nrm = _normal(m, float(mv))
        first = first or nrm
        d = _drag(m, float(mv), speed_of_sound, kinematic_viscosity)
        cols["cn_alpha"][i], cols["cp_m"][i] = nrm.cn_alpha, nrm.cp_m
        cols["cd_off"][i] = cols["cd_on"][i] = d.cd
        cols["cd_friction"][i], cols["cd_pressure"][i], cols["cd_base"][i] = d.friction, d.pressure, d.base
    cols["mach"] = ms
    n = len(ms)
    cols["body_lift_k"] = np.full(n, first.body_lift_k if first else 0.0)
    cols["body_lift_cp_m"] = np.full(n, first.body_lift_cp_m if first else 0.0)
    cols["cn_alpha_body"] = np.full(n, first.cn_alpha_body if first else 0.0)
    cols["cp_body_m"] = np.full(n, first.cp_body_m if first else 0.0)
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
