"""The lunar lander of part 1: two degrees of freedom and a fuel tank.

Description
    A lunar excursion module (LEM) falls toward a flat surface under constant
    gravity, braked by a vertical engine (throttle 0..1) and pushed sideways by
    a horizontal thruster (throttle -1..1), as in listing 1 of the seed
    ("Simulation of Motion", part 1, BYTE 1977).  Throttles are inputs set in
    ``p`` between steps (a joystick in 1977, a keyboard here); with the
    autopilot flag set, :func:`guidance` (a plain scalar compiled function)
    sets them from the state inside ``deriv``, so the same guidance flies the
    real-time game and batches of 100,000 starts (``core.batch.run_batch``).
    The descent-rate assist (flag) holds a commanded vertical speed.
    The classic configuration (listing 1) is the same model: semi-implicit
    Euler at D = 0.01 s, the listing's "mass first" order (the step's fuel is
    taken off before the speeds are stepped, and a step that would go below the
    dry mass has no thrust) and two quirk flags, |B| burns fuel and |X| < 128.
State
    positions: ``altitude`` (m, up positive), ``range`` (m, signed distance to
    base, positive to the left); speeds: ``vspeed`` (m/s, up positive),
    ``hspeed`` (m/s, positive to the left); first-order: ``mass`` (kg).
    The listing's V is -vspeed (positive down), its X is range and its U is
    -hspeed (it reduces X by U each step), its B (USR(2)) is -horizontal thrust.
Parameters
    :class:`LanderParams` (SI units): gravity, start mass, fuel, max thrust,
    burn rate in kg per N s (listing) or exhaust velocity (realistic), start
    state, fixed throttles, engine throttle limits (Apollo: 10-60 % or full),
    flags (autopilot, assist, classic order, |B| burns).
Forces
    gravity -m g (down); vertical thrust T_v = u_v F_max (up); horizontal
    thrust T_h = u_h F_h (positive pushes left); accelerations = forces / mass.
    Fuel: dm/dt = -(T_v + |T_h|) * burn_rate (kg per N s), burn_rate = 1/v_e.
    At the dry mass the engines stop (fuel exhaustion).
Events
    ``touchdown``: altitude falls below the landing height (4 m, the listing's
    ``IF Y<4``), terminal; speed, range and time are interpolated at the crossing.
    ``fuel_out``: the mass reaches the dry mass (not terminal).
Source article
    Stephen P. Smith, "Simulation of Motion", part 1, BYTE 1977: listing 1
    (LUNAR LANDING SIMULATION), the worked example (1000 kg, 10 000 N, 0.1 s:
    -100 -> -99.162 m/s, 10 000 -> 9990.08 m; -10 -> -9.5 m/s, 100 -> 99.05 m)
    and table 2 (surface gravity).  See shared/SEED-NOTES.md for the listing's
    reading (line 150 is ``V=F/M*64.*RND(1.)``) and why its random start is not
    always landable.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.errors import InputError
from ..core.jit import njit
from ..core.model import EventSpec, Model, Packed, Var
from ..core.params import Params, param

# ---- parameter array indices -------------------------------------------------
G, FMAX, FHMAX, QN, DRY, THR_V, THR_H, AUTO, ASSIST, VS_CMD, THR_MIN, THR_GAP, ABS_H, MASS_FIRST, DT, \
    LAND_ALT, AP_VF, AP_KLO, AP_RTOL, OUT_THR = range(20)
NP = 20

# state indices
ALT, RNG, VS, HS, MASS = range(5)

PASS_SPEED = 3.0     # m/s: the seed's pass line (IF V<3.)
PASS_RANGE = 128.0   # m:   the seed's pass line (IF X<128., read as |X|)


# ---- physics: plain scalar functions ------------------------------------------
@njit(cache=True)
def engine_throttle(u, lo, gap):
    """What an engine with throttle limits gives for a request ``u`` in [0, 1].

    ``lo``: lowest non-zero setting (requests below it give lo or 0, whichever is
    nearer); ``gap``: highest setting below full (requests in (gap, 1) give gap or
    1, whichever is nearer).  lo = 0, gap = 1 is a freely throttled engine.
    """
    if u <= 0.0:
        return 0.0
    if u >= 1.0:
        return 1.0
    if u < lo:
        return lo if u >= 0.5 * lo else 0.0
    if u > gap:
        return 1.0 if u >= 0.5 * (gap + 1.0) else gap
    return u


@njit(cache=True)
def burn_distance(vs, vt, m, fuel, F, mdot, g):
    """Height lost in a full-thrust burn from descent speed ``-vs`` down to ``vt``.

    The burn ends when the descent speed reaches ``vt`` or the fuel runs out,
    whichever comes first (rocket equation, closed form).  Returns (distance m,
    duration s, speed at the end m/s (down positive)).
    """
    v0 = -vs  # descent speed, positive down
    if v0 <= vt:
        return 0.0, 0.0, v0
    tf = fuel / mdot if mdot > 0.0 else 1e30
    if mdot > 0.0:
        ve = F / mdot
        # descent speed d(tau) = v0 + g tau - ve ln(m / (m - mdot tau)); find d = vt
        a0 = F / m - g
        if a0 > 1e-9:
            tau = min((v0 - vt) / a0, tf)
        else:
            tau = tf
        for _ in range(30):
            mm = m - mdot * tau
            d = v0 + g * tau - ve * math.log(m / mm) - vt
            dd = g - F / mm
            if dd >= -1e-12:
                break
            step = d / dd
            tau_new = tau - step
            if tau_new < 0.0:
                tau_new = 0.5 * tau
            if tau_new > tf:
                tau_new = tf
            if abs(tau_new - tau) < 1e-10 * (1.0 + tau):
                tau = tau_new
                break
            tau = tau_new
        if tau > tf:
            tau = tf
        mm = m - mdot * tau
        L = math.log(m / mm)
        dist = v0 * tau + 0.5 * g * tau * tau - ve * (tau - (m / mdot - tau) * L)
        dend = v0 + g * tau - ve * L
        return dist, tau, dend
    a0 = F / m - g
    if a0 <= 0.0:
        return 1e30, 1e30, v0
    tau = (v0 - vt) / a0
    return v0 * tau - 0.5 * a0 * tau * tau, tau, vt


@njit(cache=True)
def guidance(alt, rng, vs, hs, m, dry, g, F, Fh, qn, land_alt, vf, k_lo, r_tol):
    """The autopilot: throttle requests (vertical 0..1, horizontal -1..1).

    Vertical: coast, then brake at the last moment.  Each call predicts the
    height a full-thrust burn from now would use to slow to the touchdown speed
    ``vf`` (rocket equation, :func:`burn_distance`, ending early if the fuel
    runs out); the throttle ramps from 0 to full as that height goes from
    ``k_lo`` to 1 times the height left above the landing height.  The burn so
    rides the full-thrust boundary, the fuel-optimal "coast, then full thrust".
    Below ``vf`` it holds a descent of ``vf``.  Horizontal: fly a speed that
    brings the range to zero in the time left, with a dead band (thrust burns
    fuel).
    """
    if F <= 0.0:
        return 0.0, 0.0
    fuel = m - dry
    hh = alt - land_alt
    mdot = F * qn
    # -- vertical ---------------------------------------------------------
    uv_hold = m * (g + 1.5 * (-vf - vs)) / F
    if -vs <= vf or hh <= 0.0:
        uv = uv_hold
    else:
        # quick test first: braking all the way at the deceleration of the burn's
        # lightest mass needs less height than any real burn; if even that needs
        # much less height than is left, keep coasting
        a0 = F / m - g
        m_end = dry
        if a0 > 0.0:
            m_end = max(dry, m - mdot * (-vs - vf) / a0)  # the constant-mass burn is the longest
        a_hi = F / max(m_end, 1e-9) - g
        s_lo = (vs * vs - vf * vf) / (2.0 * a_hi) if a_hi > 0.0 else 1e30
        if s_lo < 0.5 * k_lo * hh:
            uv = 0.0
        else:
            dist, tau, dend = burn_distance(vs, vf, m, fuel, F, mdot, g)
            r = dist / max(hh, 1e-6)
            uv = (r - k_lo) / (1.0 - k_lo)
        # near the ground, a soft profile: descend no faster than vf + 0.4 h
        vt = vf + 0.4 * hh
        u2 = m * (g + 1.5 * (-vt - vs)) / F
        if u2 > uv:
            uv = u2
    # low and far from base: descend no faster than the range can be closed
    # (braking sideways at a_h), so the LEM does not land short
    a_h = min(0.3, 0.5 * Fh / m)
    far = abs(rng) - 100.0
    if hh < 300.0 and far > 0.0 and a_h > 0.0:
        t_h = 2.0 * math.sqrt(far / a_h) + max(0.0, hs * rng) / (abs(rng) * a_h)
        vt = max(vf, hh / t_h)
        u3 = m * (g + 1.5 * (-vt - vs)) / F
        if u3 > uv:
            uv = u3
    if uv < 0.0:
        uv = 0.0
    if uv > 1.0:
        uv = 1.0
    # -- horizontal -------------------------------------------------------
    # time to go: coast-and-brake estimate, at least a few seconds; fly a speed that
    # closes the range in that time, no faster than one that can still be braked
    # at a_h (0.3 m/s^2 or half the thruster's), and come to a stop sideways over the last 60 m of height
    vdown = max(-vs, vf)
    tgo = max(2.0 * hh / vdown, 4.0) if hh > 0.0 else 4.0
    hs_des = -rng / (0.5 * tgo)
    lim = math.sqrt(2.0 * a_h * abs(rng))
    if hs_des > lim:
        hs_des = lim
    if hs_des < -lim:
        hs_des = -lim
    if hh < 60.0:
        hs_des *= max(hh, 0.0) / 60.0
    err = hs_des - hs
    if abs(rng) < r_tol and abs(hs) < 0.1:
        uh = 0.0
    elif abs(err) < 0.05 + 0.02 * abs(hs_des):
        uh = 0.0
    else:
        uh = m * err / 1.0 / Fh if Fh > 0.0 else 0.0
    if uh > 1.0:
        uh = 1.0
    if uh < -1.0:
        uh = -1.0
    return uv, uh


@njit(cache=True)
def throttles(y, p):
    """Throttle requests in force now: fixed inputs, the assist or the autopilot."""
    uv = p[THR_V]
    uh = p[THR_H]
    if p[AUTO] > 0.0:
        uv, uh = guidance(y[ALT], y[RNG], y[VS], y[HS], y[MASS], p[DRY], p[G], p[FMAX], p[FHMAX], p[QN],
                          p[LAND_ALT], p[AP_VF], p[AP_KLO], p[AP_RTOL])
    elif p[ASSIST] > 0.0:
        # descent-rate hold: the vertical input is the commanded vertical speed VS_CMD
        uv = y[MASS] * (p[G] + 1.5 * (p[VS_CMD] - y[VS])) / p[FMAX] if p[FMAX] > 0.0 else 0.0
        if uv < 0.0:
            uv = 0.0
        if uv > 1.0:
            uv = 1.0
    return uv, uh


@njit(cache=True)
def thrusts(y, p):
    """(vertical N, horizontal N, fuel flow kg/s, mass used for the accelerations kg)."""
    uv, uh = throttles(y, p)
    uv = engine_throttle(uv, p[THR_MIN], p[THR_GAP])
    tv = uv * p[FMAX]
    th = uh * p[FHMAX]
    burn = tv + abs(th) if p[ABS_H] > 0.0 else tv - th  # as printed: (A+B) with B = -th
    rate = burn * p[QN]
    m = y[MASS]
    if p[MASS_FIRST] > 0.0:
        # listing 1, lines 310-350: M=M-(A+B)*I*D; IF M>P go on; else no thrust, M=P
        m_new = m - rate * p[DT]
        if m_new > p[DRY]:
            return tv, th, rate, m_new
        return 0.0, 0.0, (m - p[DRY]) / p[DT], p[DRY]
    if m <= p[DRY]:
        return 0.0, 0.0, 0.0, p[DRY]
    return tv, th, rate, m


@njit(cache=True)
def deriv(t, y, p, tab, a):
    tv, th, rate, m = thrusts(y, p)
    a[0] = tv / m - p[G]      # vertical: thrust/mass - gravity
    a[1] = th / m             # horizontal: thrust/mass
    a[2] = -rate              # fuel burned


@njit(cache=True)
def events(t, y, p, tab, g):
    g[0] = y[ALT] - p[LAND_ALT]
    g[1] = y[MASS] - p[DRY] - 1e-9 * (1.0 + p[DRY])


@njit(cache=True)
def outputs(t, y, p, tab, o):
    if p[OUT_THR] > 0.0:
        tv, th, rate, m = thrusts(y, p)
    else:  # batches skip the second guidance call (outputs are not needed there)
        tv, th = 0.0, 0.0
    o[0] = math.sqrt(y[VS] ** 2 + y[HS] ** 2)
    o[1] = max(y[MASS] - p[DRY], 0.0)
    o[2] = tv / p[FMAX] if p[FMAX] > 0 else 0.0
    o[3] = th / p[FHMAX] if p[FHMAX] > 0 else 0.0


# ---- the best-possible-burn bound --------------------------------------------
@njit(cache=True)
def _burn_from(h, v, m, fuel, F, mdot, g, land):
    """Full thrust from (h, v): (hit during burn?, speed at touchdown, burn time)."""
    dist, tau, dend = burn_distance(v, 0.0, m, fuel, F, mdot, g)
    if h - dist >= land:
        # the burn ends above the ground: stopped (speed 0) or out of fuel (then falls)
        if dend <= 1e-9:
            return False, 0.0, tau
        return False, math.sqrt(dend * dend + 2.0 * g * (h - dist - land)), tau
    # touchdown during the burn: find the burn time at which the height lost is h - land
    lo, hi = 0.0, tau
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        d2, t2, e2 = _burn_for(v, m, F, mdot, g, mid)
        if h - d2 >= land:
            lo = mid
        else:
            hi = mid
    d2, t2, e2 = _burn_for(v, m, F, mdot, g, hi)
    return True, abs(e2), hi


@njit(cache=True)
def _burn_for(v, m, F, mdot, g, tau):
    """Height lost and descent speed after ``tau`` s of full thrust from vertical speed v."""
    v0 = -v
    if mdot > 0.0:
        ve = F / mdot
        mm = m - mdot * tau
        L = math.log(m / mm)
        return v0 * tau + 0.5 * g * tau * tau - ve * (tau - (m / mdot - tau) * L), tau, v0 + g * tau - ve * L
    a0 = F / m - g
    return v0 * tau - 0.5 * a0 * tau * tau, tau, v0 - a0 * tau


@njit(cache=True)
def best_burn(alt, vs, m, fuel, F, qn, g, land):
    """The best possible vertical burn: coast, then full thrust at the last moment.

    Returns (touchdown speed m/s, flight time s).  A speed of 0 means the burn
    can stop the LEM at the landing height with fuel to spare.
    """
    mdot = F * qn
    if alt <= land:
        return abs(vs), 0.0
    t_apex = vs / g if vs > 0.0 else 0.0
    # coast time to the landing height
    t_hit = (vs + math.sqrt(vs * vs + 2.0 * g * (alt - land))) / g
    lo, hi = t_apex, t_hit
    h = alt + vs * lo - 0.5 * g * lo * lo
    hit, sp, tb = _burn_from(h, vs - g * lo, m, fuel, F, mdot, g, land)
    if hit:
        return sp, lo + tb
    best_sp, best_t = abs(vs - g * t_hit), t_hit
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        h = alt + vs * mid - 0.5 * g * mid * mid
        hit, sp, tb = _burn_from(h, vs - g * mid, m, fuel, F, mdot, g, land)
        if hit:
            hi = mid
            best_sp, best_t = sp, mid + tb
        else:
            lo = mid
        if hi - lo < 1e-9 * (1.0 + hi):
            break
    return best_sp, best_t


@njit(cache=True)
def horizontal_dv(rng, hs, T, limit):
    """Least speed change (two impulses) that brings |range| under ``limit`` in T s and stops."""
    if T <= 0.0:
        return 0.0 if abs(rng) < limit else 1e30
    a = (-limit - rng) / T
    b = (limit - rng) / T
    lo = min(0.0, hs)
    hi = max(0.0, hs)
    if b >= lo and a <= hi:
        return abs(hs)
    h1 = a if a > hi else b  # the interval lies entirely above or below [lo, hi]
    return abs(h1 - hs) + abs(h1)


@njit(cache=True)
def bound(alt, rng, vs, hs, m, fuel, F, qn, g, land):
    """Best-burn bound with the least horizontal fuel: (touchdown speed, flight time, fuel for |range|).

    The horizontal speed change is two impulses over the flight time of the
    vertical best burn; its fuel (at the start mass, the dearer end) is held
    back from the vertical burn and carried to the ground.  (Burning it early
    would lighten the LEM, and in starts that full thrust cannot stop in time a
    lighter LEM brakes harder; the bound does not count that trick.)
    """
    sp, T = best_burn(alt, vs, m, fuel, F, qn, g, land)
    dv = horizontal_dv(rng, hs, T, PASS_RANGE - 1.0)
    if dv <= 0.0:
        return sp, T, 0.0
    if dv > 1e29:
        return 1e30, T, 0.0
    fh = m * (1.0 - math.exp(-dv * qn)) if qn > 0.0 else 0.0
    if fh >= fuel:
        return 1e30, T, fh
    sp2, T2 = best_burn(alt, vs, m, fuel - fh, F, qn, g, land)
    return sp2, T2, fh


# ---- parameters -------------------------------------------------------------
@dataclass(frozen=True)
class LanderParams(Params):
    gravity_mps2: float = param(1.62, "m/s^2", lo=0, lo_open=True, help="surface gravity (moon 1.62)")
    body: str = param("moon", "", help="the body the gravity is from (label)")
    mass_kg: float = param(1000.0, "kg", lo=0, lo_open=True, help="start mass, fuel included")
    fuel_kg: float = param(500.0, "kg", lo=0, help="fuel at the start")
    max_thrust_n: float = param(10000.0, "N", lo=0, help="vertical engine, full throttle")
    max_hthrust_n: float | None = param(None, "N", help="horizontal thruster, full (None: as the vertical, the listing)")
    burn_rate_kg_per_ns: float | None = param(None, "kg/(N s)", help="fuel used per N of thrust per s (listing's I)")
    exhaust_velocity_mps: float | None = param(None, "m/s", help="exhaust velocity (burn rate = 1/v_e); used if no burn rate")
    altitude_m: float = param(10000.0, "m", help="start altitude")
    vspeed_mps: float = param(-100.0, "m/s", help="start vertical speed (up positive)")
    range_m: float = param(100.0, "m", help="start range to base (positive to the left)")
    hspeed_mps: float = param(0.0, "m/s", help="start horizontal speed (positive to the left)")
    throttle_v: float = param(0.0, "", lo=0, hi=1, help="vertical throttle (fixed input)")
    throttle_h: float = param(0.0, "", lo=-1, hi=1, help="horizontal throttle (fixed input; positive pushes left)")
    throttle_min: float = param(0.0, "", lo=0, hi=1, help="lowest non-zero engine setting (Apollo: 0.10)")
    throttle_gap: float = param(1.0, "", lo=0, hi=1, help="highest setting below full (Apollo: 0.60)")
    autopilot: bool = param(False, "", choices=(False, True), help="fly by the guidance law")
    assist: bool = param(False, "", choices=(False, True), help="descent-rate hold (vertical input = commanded speed)")
    vs_cmd_mps: float = param(-2.0, "m/s", help="commanded vertical speed in assist mode")
    abs_h_burn: bool = param(True, "", choices=(False, True), help="|horizontal thrust| burns fuel (fix of listing line 310)")
    mass_first: bool = param(False, "", choices=(False, True), help="listing's order: fuel off before the speed step")
    land_alt_m: float = param(4.0, "m", lo=0, help="touchdown height (listing: Y<4)")
    t_end_s: float = param(3600.0, "s", lo=0, lo_open=True, help="longest flight")
    scenario: str = param("custom", "", help="scenario name (label)")
    seed: int | None = param(None, "", help="seed of the random start (label)")
    ap_touchdown_mps: float = param(1.0, "m/s", lo=0.1, hi=2.9, help="autopilot touchdown speed")
    ap_k_lo: float = param(0.97, "", lo=0.5, hi=0.999, help="autopilot: burn ramp starts at this fraction of the height")
    ap_range_tol_m: float = param(8.0, "m", lo=0, help="autopilot: range dead band")

    def __post_init__(self):
        super().__post_init__()
        if self.fuel_kg >= self.mass_kg:
            raise InputError("fuel_kg", self.fuel_kg, f"less than the mass ({self.mass_kg:g} kg)")
        if self.burn_rate_kg_per_ns is None and self.exhaust_velocity_mps is None:
            pass  # defaulted in burn_rate
        if self.burn_rate_kg_per_ns is not None and not (math.isfinite(self.burn_rate_kg_per_ns) and self.burn_rate_kg_per_ns >= 0):
            raise InputError("burn_rate_kg_per_ns", self.burn_rate_kg_per_ns, "a number >= 0 kg/(N s)")
        if self.exhaust_velocity_mps is not None and not (math.isfinite(self.exhaust_velocity_mps) and self.exhaust_velocity_mps > 0):
            raise InputError("exhaust_velocity_mps", self.exhaust_velocity_mps, "a number > 0 m/s")
        if self.max_hthrust_n is not None and not (math.isfinite(self.max_hthrust_n) and self.max_hthrust_n >= 0):
            raise InputError("max_hthrust_n", self.max_hthrust_n, "a number >= 0 N")
        for name in ("altitude_m", "vspeed_mps", "range_m", "hspeed_mps"):
            v = getattr(self, name)
            if not math.isfinite(v):
                raise InputError(name, v, "a finite number")

    @property
    def burn_rate(self) -> float:
        """kg per N s."""
        if self.burn_rate_kg_per_ns is not None:
            return float(self.burn_rate_kg_per_ns)
        if self.exhaust_velocity_mps is not None:
            return 1.0 / self.exhaust_velocity_mps
        return 1.0 / 3050.0

    @property
    def hthrust(self) -> float:
        return self.max_thrust_n if self.max_hthrust_n is None else float(self.max_hthrust_n)

    @property
    def dry_kg(self) -> float:
        return self.mass_kg - self.fuel_kg


class LanderModel(Model):
    name = "lander"
    module = __name__
    positions = (Var("altitude", "m", "up positive"), Var("range", "m", "to base, positive to the left"))
    speeds = (Var("vspeed", "m/s", "up positive"), Var("hspeed", "m/s", "positive to the left"), Var("mass", "kg"))
    events = (EventSpec("touchdown", direction=-1, terminal=True, help="altitude below the landing height"),
              EventSpec("fuel_out", direction=-1, terminal=False, help="mass reaches the dry mass"))
    outputs = (Var("speed", "m/s"), Var("fuel", "kg"), Var("throttle_v", ""), Var("throttle_h", ""))
    Params = LanderParams

    def pack(self, prm: LanderParams, dt: float = 0.01) -> Packed:
        p = np.zeros(NP)
        p[G] = prm.gravity_mps2
        p[FMAX] = prm.max_thrust_n
        p[FHMAX] = prm.hthrust
        p[QN] = prm.burn_rate
        p[DRY] = prm.dry_kg
        p[THR_V] = prm.throttle_v
        p[THR_H] = prm.throttle_h
        p[AUTO] = float(prm.autopilot)
        p[ASSIST] = float(prm.assist)
        p[VS_CMD] = prm.vs_cmd_mps
        p[THR_MIN] = prm.throttle_min
        p[THR_GAP] = prm.throttle_gap
        p[ABS_H] = float(prm.abs_h_burn)
        p[MASS_FIRST] = float(prm.mass_first)
        p[DT] = dt
        p[LAND_ALT] = prm.land_alt_m
        p[AP_VF] = prm.ap_touchdown_mps
        p[AP_KLO] = prm.ap_k_lo
        p[AP_RTOL] = prm.ap_range_tol_m
        p[OUT_THR] = 1.0
        y0 = np.array([prm.altitude_m, prm.range_m, prm.vspeed_mps, prm.hspeed_mps, prm.mass_kg])
        notes = []
        if prm.max_thrust_n <= prm.mass_kg * prm.gravity_mps2:
            notes.append("the engine cannot lift the start mass (thrust <= weight)")
        return Packed(p=p, tab=np.zeros((2, 2)), y0=y0, t0=0.0, t1=prm.t_end_s, notes=notes)

    def summary(self, result) -> dict:
        prm = LanderParams(**result.meta["params"]) if result.meta.get("params") else LanderParams()
        ev = result.event("touchdown")
        fin = result.final
        if ev is not None:
            st = ev.state
            return flight_summary(prm, st, ev.t, touched=True)
        return flight_summary(prm, fin, float(result.t[-1]), touched=False)

    def advice(self, params, method, dt):
        return "the lander is stiff only through its controller: try --dt 0.01"


MODEL = LanderModel()


# ---- verdict and score --------------------------------------------------------
OUTCOMES = ("perfect", "good", "long walk", "hard", "crash", "in flight", "aborted")
MESSAGES = {
    "perfect": "The Eagle has landed. Textbook: they will name a crater after you (a small one).",
    "good": "Congratulations, good landing.",
    "long walk": "It's a long walk to base. Pack a lunch.",
    "hard": "Hard landing: the LEM will never fly again, but you will.",
    "crash": "Better luck next time. You have made a new crater",
    "in flight": "Still flying.",
    "aborted": "Flight aborted.",
}
REGOLITH_DENSITY = 1500.0  # kg/m^3


def crater_depth(mass_kg: float, speed_mps: float, g: float) -> float:
    """Crater depth (m), order of magnitude: gravity-regime scaling.

    Diameter D = (E / (rho g))^(1/4) with E = m v^2 / 2 and rho the regolith
    density; a simple bowl is about D/5 deep.
    """
    E = 0.5 * mass_kg * speed_mps**2
    return 0.2 * (E / (REGOLITH_DENSITY * g)) ** 0.25


def verdict(speed_mps: float, range_m: float, fuel_left_kg: float, fuel_start_kg: float,
            mass_kg: float = 1000.0, g: float = 1.62) -> dict:
    """Graded outcome around the seed's pass line (speed < 3 m/s and |range| < 128 m).

    perfect: speed < 1 m/s and |range| < 10 m; good: inside the pass line;
    long walk: speed inside, range outside; hard: 3 <= speed < 6 m/s;
    crash: 6 m/s or more (with a crater depth).  Score (0..1500): 500 for a
    landing inside the pass line, up to 300 for speed, 200 for range and 500
    for the fraction of fuel left; a long walk scores 100 plus the fuel part /5.
    """
    speed = abs(speed_mps)
    r = abs(range_m)
    frac = fuel_left_kg / fuel_start_kg if fuel_start_kg > 0 else 0.0
    crater = 0.0
    if speed < PASS_SPEED and r < PASS_RANGE:
        outcome = "perfect" if (speed < 1.0 and r < 10.0) else "good"
        score = 500 + 300 * (1 - speed / PASS_SPEED) + 200 * (1 - r / PASS_RANGE) + 500 * frac
    elif speed < PASS_SPEED:
        outcome = "long walk"
        score = 100 + 100 * frac
    elif speed < 6.0:
        outcome = "hard"
        score = 50.0
    else:
        outcome = "crash"
        score = 0.0
        crater = crater_depth(mass_kg, speed, g)
    msg = MESSAGES[outcome]
    if outcome == "crash":
        msg += f" {crater:.2f} m deep."
    return {"outcome": outcome, "message": msg, "score": round(score), "crater_depth_m": round(crater, 3),
            "well": outcome in ("perfect", "good")}


def landable(start: LanderParams) -> bool:
    """The best-burn bound's answer: can this start be landed inside the pass line at all?"""
    sp, T, fh = bound(start.altitude_m, start.range_m, start.vspeed_mps, start.hspeed_mps, start.mass_kg,
                      start.fuel_kg, start.max_thrust_n, start.burn_rate, start.gravity_mps2, start.land_alt_m)
    return bool(sp < PASS_SPEED)


def bound_speed(start: LanderParams) -> float:
    return float(bound(start.altitude_m, start.range_m, start.vspeed_mps, start.hspeed_mps, start.mass_kg,
                       start.fuel_kg, start.max_thrust_n, start.burn_rate, start.gravity_mps2, start.land_alt_m)[0])


def _r(x, nd=6):
    return round(float(x), nd)


def flight_summary(prm: LanderParams, st: dict, t: float, touched: bool, aborted: bool = False, mode=None) -> dict:
    """The --json summary of a flight from the state at touchdown (or the final state)."""
    mass = max(st["mass"], prm.dry_kg)
    fuel_left = mass - prm.dry_kg
    speed = math.hypot(st["vspeed"], st["hspeed"])
    out = {}
    if touched:
        v = verdict(speed, st["range"], fuel_left, prm.fuel_kg, mass, prm.gravity_mps2)
        out.update(outcome=v["outcome"], message=v["message"], touchdown_speed_mps=_r(speed),
                   touchdown_vspeed_mps=_r(st["vspeed"]), touchdown_hspeed_mps=_r(st["hspeed"]))
    else:
        v = {"score": 0, "crater_depth_m": 0.0}
        out.update(outcome="aborted" if aborted else "in flight", message=MESSAGES["aborted" if aborted else "in flight"],
                   touchdown_speed_mps=None)
    out.update(range_m=_r(st["range"]), fuel_left_kg=_r(fuel_left),
               fuel_left_pct=_r(100 * fuel_left / prm.fuel_kg if prm.fuel_kg > 0 else 0.0, 3),
               flight_time_s=_r(t), score=v["score"], crater_depth_m=v["crater_depth_m"],
               landable=landable(prm), bound_speed_mps=_r(min(bound_speed(prm), 1e9), 4),
               altitude_m=_r(st["altitude"]), vspeed_mps=_r(st["vspeed"]), hspeed_mps=_r(st["hspeed"]),
               mass_kg=_r(mass), scenario=prm.scenario, seed=prm.seed, body=prm.body,
               gravity_mps2=prm.gravity_mps2, autopilot=(mode == "autopilot") if mode else prm.autopilot)
    return out


def run(params: LanderParams | None = None, method=None, dt=None, steps=None, **options):
    """One non-interactive flight (fixed throttles or the autopilot), stepped by
    :class:`LanderSession` (the game's own loop), returned as a :class:`Result`.

    ``steps``: stop after that many steps (the final state is in the summary).
    ``result.summary`` is the CLI's ``--json`` dict.
    """
    from ..core.results import EventRecord, Result

    prm = params or LanderParams()
    sess = LanderSession(prm, dt=dt or 0.01, method=method or "semi-implicit-euler", keep_track=True)
    sess.run(steps)
    tr = np.array(sess.track)
    names = [v.name for v in MODEL.state_vars]
    cols = {nm: tr[:, 1 + j].copy() for j, nm in enumerate(names)}
    units = {v.name: v.unit for v in MODEL.state_vars}
    t = tr[:, 0].copy()
    events = []
    if sess.fuel_out_t is not None:
        events.append(EventRecord("fuel_out", sess.fuel_out_t, dict(sess.fuel_out_state)))
    if sess.touchdown is not None:
        tt, st = sess.touchdown
        events.append(EventRecord("touchdown", tt, dict(st)))
        t[-1] = tt
        for nm in names:
            cols[nm][-1] = st[nm]
    meta = {"model": MODEL.name, "method": sess.method, "method_order": 1, "dt": sess.dt, "t_end": float(t[-1]),
            "steps": sess.n_steps, "status": "stopped by an end condition" if sess.done else "reached the end time",
            "params": prm.as_dict(), "units": {"t": "s", **units}, "notes": []}
    res = Result(t=t, columns=cols, units=units, events=events, meta=meta)
    res.summary = sess.result()
    res.summary["method"] = sess.method
    res.summary["dt_s"] = sess.dt
    return res


# ---- the game session -----------------------------------------------------------
MODES = ("manual", "assist", "autopilot")


class LanderSession:
    """One flight, stepped by the caller: the terminal game, the web app and Gymnasium use it.

    ``LanderSession(scenario="fair", seed=None, *, dt=0.01, method="semi-implicit-euler",
    mode="manual", keep_track=False, **scenario_options)``

    * ``scenario``: a :class:`LanderParams` (used as given) or a name for
      :func:`make_scenario` ("fair", "classic", "apollo", "custom"); ``seed`` and
      ``scenario_options`` (``safety``, ``body``, ``modern_gravity`` and any
      LanderParams field) go to it.
    * ``set_input(vertical, horizontal=0.0)``: throttles, vertical 0..1,
      horizontal -1..1 (positive pushes left); sticky until changed, clipped.
    * ``set_mode(mode, vs_cmd=None)``: "manual", "assist" (descent-rate hold:
      the engine holds the commanded vertical speed ``vs_cmd`` m/s, up positive)
      or "autopilot" (the model's :func:`guidance`); ``set_vs_command(mps)``.
    * ``step(n=1) -> list[str]``: n physics steps of ``dt`` through
      ``core.realtime.Stepper`` (stops early when done); returns the event names.
    * ``run(max_steps=None)``: step to the end (or max_steps).
    * ``state() -> dict``: t_s, altitude_m, range_m, vspeed_mps, hspeed_mps,
      mass_kg, fuel_kg, fuel_pct, hover_s (seconds of hover left; None when the
      engine burns no fuel), throttle_v,
      throttle_h (what the engines give now, after the autopilot or assist and
      the engine's limits), input_v, input_h (the inputs set), mode, vs_cmd_mps,
      low_fuel, done, steps.  All values are JSON-ready (finite or None).
    * ``done`` (bool), ``touchdown`` (None or (t, state dict) interpolated at the
      crossing of the landing height), ``result()`` / ``verdict()`` -> the
      ``--json`` summary dict (outcome, touchdown_speed_mps, range_m,
      fuel_left_kg, flight_time_s, score, landable, final state, ...).
    * ``record`` (dict, JSON-ready): format, version, scenario, seed, params,
      dt, method, inputs = [[step, vertical, horizontal, mode, vs_cmd], ...]
      (one row per step at which an input changed; inputs hold until the next
      row), steps; ``LanderSession.replay(record)`` flies it again exactly and
      returns the finished session.
    * ``abort()`` ends the flight (outcome "aborted").
    """

    def __init__(self, scenario="fair", seed=None, *, dt=0.01, method="semi-implicit-euler", mode="manual",
                 keep_track=False, **scenario_options):
        from ..core.realtime import Stepper

        if isinstance(scenario, LanderParams):
            self.params = scenario
        else:
            self.params = make_scenario(scenario, seed, **scenario_options)
        if not (isinstance(dt, (int, float)) and math.isfinite(dt) and 0 < dt <= 1.0):
            raise InputError("dt", dt, "a step in (0, 1] s")
        self.dt = float(dt)
        self.method = method
        pk = MODEL.pack(self.params, self.dt)
        self.stepper = Stepper(MODEL, pk, method=method, dt=self.dt)
        self.n_steps = 0
        self.done = False
        self.aborted = False
        self.touchdown = None
        self.fuel_out_t = None
        self.fuel_out_state = None
        self.keep_track = keep_track
        self.track = []
        self._inputs = []
        self._cur = None
        self._o = np.empty(len(MODEL.outputs))
        self.landable = landable(self.params)
        p = self.params
        self._cur = (p.throttle_v, p.throttle_h, "autopilot" if p.autopilot else ("assist" if p.assist else "manual"),
                     p.vs_cmd_mps)
        if mode != "manual":
            self._cur = (self._cur[0], self._cur[1], mode, self._cur[3])
        self._apply(*self._cur)
        self._log()
        if keep_track:
            self.track.append((0.0, *self.stepper.y))
        if self.stepper.y[ALT] < p.land_alt_m:  # started below the landing height
            self.touchdown = (0.0, self._state_dict(self.stepper.y))
            self.done = True

    # -- inputs --------------------------------------------------------------
    def _apply(self, v, h, mode, cmd):
        if mode not in MODES:
            raise InputError("mode", mode, "one of " + ", ".join(MODES))
        sp = self.stepper.p
        sp[THR_V] = v
        sp[THR_H] = h
        sp[AUTO] = 1.0 if mode == "autopilot" else 0.0
        sp[ASSIST] = 1.0 if mode == "assist" else 0.0
        sp[VS_CMD] = cmd

    def _log(self):
        row = [self.n_steps, *self._cur]
        if self._inputs and self._inputs[-1][0] == self.n_steps:
            self._inputs[-1] = row
        elif not self._inputs or self._inputs[-1][1:] != row[1:]:
            self._inputs.append(row)

    def _set(self, v=None, h=None, mode=None, cmd=None):
        cv, ch, cm, cc = self._cur
        self._cur = (cv if v is None else v, ch if h is None else h, cm if mode is None else mode, cc if cmd is None else cmd)
        self._apply(*self._cur)
        self._log()

    def set_input(self, vertical: float, horizontal: float = 0.0):
        v = min(max(float(vertical), 0.0), 1.0)
        h = min(max(float(horizontal), -1.0), 1.0)
        if not (math.isfinite(v) and math.isfinite(h)):
            raise InputError("throttle", (vertical, horizontal), "finite numbers")
        self._set(v=v, h=h)

    def set_mode(self, mode: str, vs_cmd: float | None = None):
        self._set(mode=mode, cmd=None if vs_cmd is None else float(vs_cmd))

    def set_vs_command(self, vs_cmd: float):
        self._set(cmd=float(vs_cmd))

    @property
    def inputs(self):
        return self._cur

    # -- stepping ------------------------------------------------------------
    def step(self, n: int = 1) -> list:
        names = []
        st = self.stepper
        land = self.params.land_alt_m
        for _ in range(n):
            if self.done:
                break
            y0 = st.y.copy()
            t0 = st.t
            crossed = st.step()
            self.n_steps += 1
            # the integer step count is the clock (no drift from adding dt)
            st.t = self.n_steps * self.dt
            y1 = st.y
            if self.params.mass_first and y1[MASS] <= self.params.dry_kg + 1e-9 * (1 + self.params.dry_kg):
                y1[MASS] = self.params.dry_kg  # listing line 350: M=P
            names.extend(crossed)
            if "fuel_out" in crossed and self.fuel_out_t is None:
                self.fuel_out_t = st.t
                self.fuel_out_state = self._state_dict(y1)
            if self.keep_track:
                self.track.append((st.t, *y1))
            if "touchdown" in crossed or y1[ALT] < land:
                s = (y0[ALT] - land) / (y0[ALT] - y1[ALT]) if y0[ALT] != y1[ALT] else 1.0
                s = min(max(s, 0.0), 1.0)
                yt = y0 + s * (y1 - y0)
                yt[ALT] = land
                self.touchdown = (t0 + s * self.dt, self._state_dict(yt))
                if "touchdown" not in names:
                    names.append("touchdown")
                self.done = True
            elif st.t >= self.params.t_end_s - 1e-9:
                self.done = True
        return names

    def run(self, max_steps: int | None = None):
        if max_steps is None:
            while not self.done:
                self.step(1000)
        else:
            left = max_steps - self.n_steps
            while left > 0 and not self.done:
                k = min(left, 1000)
                self.step(k)
                left -= k
        return self

    def abort(self):
        self.aborted = True
        self.done = True

    # -- reading -------------------------------------------------------------
    @staticmethod
    def _state_dict(y):
        return {v.name: float(y[i]) for i, v in enumerate(MODEL.state_vars)}

    def state(self) -> dict:
        y = self.stepper.y
        p = self.params
        if self.touchdown is not None:
            y = np.array([self.touchdown[1][v.name] for v in MODEL.state_vars])
        self.stepper.kern.outputs_at(self.stepper.t, y, self.stepper.p, self.stepper.tab, self._o)
        fuel = max(y[MASS] - p.dry_kg, 0.0)
        hover_flow = y[MASS] * p.gravity_mps2 * p.burn_rate
        hover_s = fuel / hover_flow if hover_flow > 0 else None  # None: the engine burns no fuel
        t = self.touchdown[0] if self.touchdown else self.stepper.t
        return {
            "t_s": t, "altitude_m": float(y[ALT]), "range_m": float(y[RNG]), "vspeed_mps": float(y[VS]),
            "hspeed_mps": float(y[HS]), "mass_kg": float(max(y[MASS], p.dry_kg)), "fuel_kg": fuel,
            "fuel_pct": 100.0 * fuel / p.fuel_kg if p.fuel_kg > 0 else 0.0, "hover_s": hover_s,
            "throttle_v": float(self._o[2]), "throttle_h": float(self._o[3]),
            "input_v": self._cur[0], "input_h": self._cur[1], "mode": self._cur[2], "vs_cmd_mps": self._cur[3],
            "low_fuel": bool(fuel <= 0.1 * p.fuel_kg or (hover_s is not None and hover_s < 15.0)), "done": self.done,
            "steps": self.n_steps,
        }

    def result(self) -> dict:
        if self.touchdown is not None:
            t, st = self.touchdown
            return flight_summary(self.params, st, t, touched=True, mode=self._cur[2])
        return flight_summary(self.params, self._state_dict(self.stepper.y), self.stepper.t, touched=False,
                              aborted=self.aborted, mode=self._cur[2])

    verdict = result

    @property
    def record(self) -> dict:
        return {"format": "motionsim-lander-record", "version": 1, "scenario": self.params.scenario,
                "seed": self.params.seed, "params": self.params.as_dict(), "dt": self.dt, "method": self.method,
                "inputs": [list(r) for r in self._inputs], "steps": self.n_steps, "aborted": self.aborted}

    @classmethod
    def replay(cls, record: dict) -> "LanderSession":
        if not isinstance(record, dict) or record.get("format") != "motionsim-lander-record":
            raise InputError("record", type(record).__name__, "a motionsim lander record (JSON)")
        try:
            prm = LanderParams(**record["params"])
            rows = sorted(record["inputs"], key=lambda r: r[0])
            steps = int(record["steps"])
        except (KeyError, TypeError, ValueError) as exc:
            raise InputError("record", str(exc), "a motionsim lander record (JSON)") from None
        s = cls(prm, dt=record["dt"], method=record.get("method", "semi-implicit-euler"))
        for step, v, h, mode, cmd in rows:
            if step > s.n_steps:
                s.step(int(step) - s.n_steps)
            if s.done:
                break
            s._set(v=float(v), h=float(h), mode=mode, cmd=float(cmd))
        if not s.done:
            s.run(steps)
        if record.get("aborted") and not s.done:
            s.abort()
        return s


# ---- scenarios ----------------------------------------------------------------
GRAVITY_TABLE = "gravity.csv"


def gravity_of(body: str) -> tuple[float, float]:
    """(1977 value, modern value) in m/s^2 for a body of the seed's table 2."""
    from ..data import read_csv

    rows = {r["body"].strip().lower(): r for r in read_csv(GRAVITY_TABLE)}
    key = body.strip().lower()
    if key not in rows:
        raise InputError("body", body, "one of " + ", ".join(rows))
    r = rows[key]
    return float(r["seed_mps2"]), float(r["modern_mps2"])


def bodies() -> list[str]:
    from ..data import read_csv

    return [r["body"].strip() for r in read_csv(GRAVITY_TABLE)]


def classic_draws(n: int, seed: int | None) -> np.ndarray:
    """The listing's four RND(1) draws per start (lines 110, 120, 150, 170)."""
    return np.random.default_rng(seed).random((n, 4))


def classic_arrays(n: int, seed: int | None, safety: float = 1.3, g: float = 1.62) -> dict:
    """Listing 1, lines 110-230, for n starts (arrays, in the model's conventions).

    Line 150 is read V=F/M*64.*RND(1.) (SEED-NOTES.md; the scan's ".64." would
    start the LEM below the 4 m landing height).
    """
    r = classic_draws(n, seed)
    M = 1024.0 + 1024.0 * r[:, 0]
    F = g * M * (4.0 + 4.0 * r[:, 1])
    A = 1.333 * F / M - g
    V = F / M * 64.0 * r[:, 2]
    Y = V**2 / (2.0 * A) * (1.0 + r[:, 3])
    X = V.copy()
    P = M / 2.0
    I = (2.0 * Y + V**2 / g) / (1.0 + A / g)
    I = P / (np.sqrt(I / A) * F * safety)
    return {"mass": M, "thrust": F, "vspeed": -V, "altitude": Y, "range": X, "hspeed": np.zeros(n),
            "fuel": M - P, "burn_rate": I, "gravity": np.full(n, g)}


@njit(cache=True)
def _fair_rate(alt, vs, m, fuel, F, g, land, safety):
    """Burn rate (kg/(N s)) at which the fuel lasts ``safety`` times the best burn's duration.

    Fixed point q = fuel / (safety F tau(q)), tau(q) the duration of the
    last-moment full-thrust burn that stops at the landing height (it depends
    weakly on q, so the iteration converges fast).
    """
    q = fuel / (safety * F * max(-vs / (F / m - g), 1e-3))
    for _ in range(60):
        dist, tau, dend = _stop_burn(alt, vs, m, F, q, g, land)
        q_new = fuel / (safety * F * max(tau, 1e-6))
        if abs(q_new - q) < 1e-10 * q:
            q = q_new
            break
        q = q_new
    # make sure of the margin: the fuel the burn needs at this rate, times safety, fits
    dist, tau, dend = _stop_burn(alt, vs, m, F, q, g, land)
    if safety * F * q * tau > fuel:
        q = fuel / (safety * F * tau)
    return q


@njit(cache=True)
def _stop_gap(alt, vs, m, F, mdot, g, land, t):
    """Height above the landing height at which a full burn ignited at t stops (unlimited fuel)."""
    h = alt + vs * t - 0.5 * g * t * t
    d, ta, de = burn_distance(vs - g * t, 0.0, m, m * 0.999999, F, mdot, g)
    return h - d - land, d, ta, de


@njit(cache=True)
def _stop_burn(alt, vs, m, F, q, g, land):
    """The last-moment full-thrust burn that stops exactly at the landing height (unlimited fuel).

    Illinois false position on the ignition time.  Returns (height lost, duration, end speed).
    """
    mdot = F * q
    t_hit = (vs + math.sqrt(vs * vs + 2.0 * g * (alt - land))) / g
    a, b = 0.0, t_hit
    fa, da, ta_, ea = _stop_gap(alt, vs, m, F, mdot, g, land, a)
    fb, db, tb, eb = _stop_gap(alt, vs, m, F, mdot, g, land, b)
    if fa <= 0.0:
        return da, ta_, ea
    side = 0
    best = (da, ta_, ea)
    for _ in range(100):
        t = (a * fb - b * fa) / (fb - fa) if fb != fa else 0.5 * (a + b)
        if not (a < t < b):
            t = 0.5 * (a + b)
        ft, dt_, tt, et = _stop_gap(alt, vs, m, F, mdot, g, land, t)
        if ft >= 0.0:
            a, fa = t, ft
            best = (dt_, tt, et)
            if side == 1:
                fb *= 0.5
            side = 1
        else:
            b, fb = t, ft
            if side == -1:
                fa *= 0.5
            side = -1
        if abs(ft) < 1e-9 * (1.0 + alt) or b - a < 1e-12 * (1.0 + t_hit):
            break
    return best


def fair_arrays(n: int, seed: int | None, safety: float = 1.3, g: float = 1.62) -> dict:
    """The default start: drawn as the listing's, but landable by construction.

    Mass, thrust and speed as listing 1; altitude 1-2 times the stopping
    distance at the real full-thrust deceleration at the start mass; range
    uniform within +-V m (the listing puts it at V), no horizontal speed; and
    the burn rate set so that the fuel (half the mass) lasts ``safety`` times the
    last-moment full-thrust burn that stops at 4 m, computed with the rocket
    equation (the listing's formula assumes a 3/4 mass average and fails).
    Starts the bound still rejects (the horizontal fuel) are drawn again.
    """
    rng = np.random.default_rng(seed)
    out = {k: np.empty(n) for k in ("mass", "thrust", "vspeed", "altitude", "range", "hspeed", "fuel", "burn_rate", "gravity")}
    i = 0
    while i < n:
        r = rng.random(5)
        M = 1024.0 + 1024.0 * r[0]
        F = g * M * (4.0 + 4.0 * r[1])
        A = F / M - g
        V = max(F / M * 64.0 * r[2], 1.0)
        Y = 4.0 + V**2 / (2.0 * A) * (1.0 + r[3])
        X = V * (2.0 * r[4] - 1.0)
        fuel = M / 2.0
        q = _fair_rate(Y, -V, M, fuel, F, g, 4.0, safety)
        sp, T, fh = bound(Y, X, -V, 0.0, M, fuel, F, q, g, 4.0)
        if not sp < PASS_SPEED:
            continue
        for k, v in (("mass", M), ("thrust", F), ("vspeed", -V), ("altitude", Y), ("range", X), ("hspeed", 0.0),
                     ("fuel", fuel), ("burn_rate", q), ("gravity", g)):
            out[k][i] = v
        i += 1
    return out


def _params_from_arrays(a: dict, i: int, **kw) -> LanderParams:
    return LanderParams(gravity_mps2=float(a["gravity"][i]), mass_kg=float(a["mass"][i]), fuel_kg=float(a["fuel"][i]),
                        max_thrust_n=float(a["thrust"][i]), burn_rate_kg_per_ns=float(a["burn_rate"][i]),
                        altitude_m=float(a["altitude"][i]), vspeed_mps=float(a["vspeed"][i]),
                        range_m=float(a["range"][i]), hspeed_mps=float(a["hspeed"][i]), **kw)


def classic_start(seed: int | None = None, safety: float = 1.3, g: float = 1.62, **kw) -> LanderParams:
    return _params_from_arrays(classic_arrays(1, seed, safety, g), 0, scenario="classic", seed=seed, **kw)


def fair_start(seed: int | None = None, safety: float = 1.3, g: float = 1.62, **kw) -> LanderParams:
    return _params_from_arrays(fair_arrays(1, seed, safety, g), 0, scenario="fair", seed=seed, **kw)


def apollo_start(**kw) -> LanderParams:
    """Apollo-like: the LM from the low gate (public figures, rounded).

    About 15 t at powered descent initiation; the descent engine gave about
    45 kN, throttled 10-60 % or full, exhaust velocity about 3050 m/s.  About
    7 t of propellant were burned by the low gate (about 150 m up), so the
    start is 8,200 kg with 900 kg of fuel (about 2 minutes of hover), descending
    5 m/s and moving 15 m/s toward a base 400 m away.
    """
    base = dict(gravity_mps2=1.62, mass_kg=8200.0, fuel_kg=900.0, max_thrust_n=45000.0, max_hthrust_n=10000.0,
                exhaust_velocity_mps=3050.0, throttle_min=0.10, throttle_gap=0.60, altitude_m=150.0,
                vspeed_mps=-5.0, range_m=400.0, hspeed_mps=-15.0, scenario="apollo")
    base.update(kw)
    return LanderParams(**base)


SCENARIOS = ("fair", "classic", "apollo", "custom")


def make_scenario(name: str = "fair", seed: int | None = None, safety: float = 1.3, body: str | None = None,
                  modern_gravity: bool = False, **overrides) -> LanderParams:
    """A start by name: fair (default, landable), classic (listing 1), apollo, custom (flags only).

    ``body``: gravity from the seed's table (1977 value, or the modern one with
    ``modern_gravity``).  ``overrides``: any LanderParams field.
    """
    if name not in SCENARIOS:
        raise InputError("scenario", name, "one of " + ", ".join(SCENARIOS))
    g = 1.62
    bname = "moon"
    if body:
        g77, gnow = gravity_of(body)
        g = gnow if modern_gravity else g77
        bname = body.lower()
    if name == "fair":
        prm = fair_start(seed, safety, g)
    elif name == "classic":
        prm = classic_start(seed, safety, g)
    elif name == "apollo":
        prm = apollo_start(gravity_mps2=g)
    else:
        prm = LanderParams(gravity_mps2=g, burn_rate_kg_per_ns=0.0 if "exhaust_velocity_mps" not in overrides else None)
    prm = prm.replace(body=bname, scenario=name, seed=seed)
    if overrides:
        prm = prm.replace(**overrides)
    return prm


# ---- many starts at once (tests, benchmark, sweeps) -------------------------------
@njit(cache=True)
def _bound_many(alt, rng, vs, hs, m, fuel, F, qn, g, land, out):
    for i in range(alt.size):
        out[i] = bound(alt[i], rng[i], vs[i], hs[i], m[i], fuel[i], F[i], qn[i], g[i], land)[0]


def bound_speeds(starts: dict, land_alt: float = 4.0) -> np.ndarray:
    """Best-burn bound touchdown speed (m/s) of every start in ``starts`` (arrays as classic_arrays)."""
    out = np.empty(len(starts["mass"]))
    _bound_many(*(np.ascontiguousarray(starts[k], float) for k in
                  ("altitude", "range", "vspeed", "hspeed", "mass", "fuel", "thrust", "burn_rate", "gravity")),
                float(land_alt), out)
    return out


def fly_batch(starts: dict, dt: float = 0.01, t1: float = 1200.0, method: str = "semi-implicit-euler", **param_kw) -> dict:
    """Fly every start with the autopilot in one compiled parallel loop (``core.batch.run_batch``).

    Returns arrays: touchdown time, vspeed, hspeed, range, fuel left, speed,
    ``well`` (perfect or good: speed < 3 m/s and |range| < 128 m) and the batch status.
    A start below the landing height touches down at once with its start state.
    """
    from ..core.batch import run_batch

    n = len(starts["mass"])
    base = MODEL.pack(LanderParams(autopilot=True, **param_kw), dt).p
    P = np.tile(base, (n, 1))
    P[:, OUT_THR] = 0.0
    P[:, G] = starts["gravity"]
    P[:, FMAX] = starts["thrust"]
    P[:, FHMAX] = starts.get("hthrust", starts["thrust"])
    P[:, QN] = starts["burn_rate"]
    P[:, DRY] = starts["mass"] - starts["fuel"]
    Y0 = np.column_stack([starts["altitude"], starts["range"], starts["vspeed"], starts["hspeed"], starts["mass"]])
    r = run_batch(MODEL, P, Y0, np.zeros((2, 2)), t1, method=method, dt=dt)
    y = r["ev_y"][:, 0, :].copy()
    t = r["ev_t"][:, 0].copy()
    below = Y0[:, ALT] < base[LAND_ALT]
    y[below] = Y0[below]
    t[below] = 0.0
    speed = np.hypot(y[:, VS], y[:, HS])
    well = (speed < PASS_SPEED) & (np.abs(y[:, RNG]) < PASS_RANGE)
    well &= np.isfinite(t)
    return {"t": t, "vspeed": y[:, VS], "hspeed": y[:, HS], "range": y[:, RNG], "fuel_left": y[:, MASS] - P[:, DRY],
            "speed": speed, "well": well, "status": r["status"]}


def landability_study(n: int, seed: int = 1, kind: str = "classic", safety: float = 1.3, dt: float = 0.01) -> dict:
    """Fractions over n seeded starts: landable by the bound, landed well by the autopilot."""
    starts = (classic_arrays if kind == "classic" else fair_arrays)(n, seed, safety)
    b = bound_speeds(starts)
    land = b < PASS_SPEED
    fl = fly_batch(starts, dt=dt)
    well = fl["well"]
    return {"kind": kind, "n": n, "seed": seed, "safety": safety, "landable": float(land.mean()),
            "autopilot_well": float(well.mean()),
            "autopilot_well_of_landable": float(well[land].mean()) if land.any() else float("nan"),
            "autopilot_well_not_landable": int((well & ~land).sum()), "landable_count": int(land.sum())}
