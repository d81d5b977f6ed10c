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
    ``IF Y<4``) over the ground (flat, or with the ``terrain`` flag the hills of
    :func:`terrain.terrain_height`), terminal; speed, range and time are
    interpolated at the crossing.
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

from ...core.errors import InputError
from ...core.jit import njit
from ...core.params import Params, param
from .terrain import terrain_height

# ---- parameter array indices -------------------------------------------------
G, FMAX, FHMAX, QN, DRY, THR_V, THR_H, AUTO, ASSIST, VS_CMD, THR_MIN, THR_GAP, ABS_H, MASS_FIRST, DT, \
    LAND_ALT, AP_VF, AP_KLO, AP_RTOL, OUT_THR, TERRAIN = range(21)
NP = 21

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
    rides the full-thrust boundary, the fuel-optimal "coast, then full thrust",
    from any state (handed over mid-flight, slow or climbing, it coasts down to
    that boundary); near the ground it descends no faster than ``vf`` plus 0.4
    m/s per metre.  Horizontal: fly a speed that
    brings the range to zero in the time left, with a dead band (thrust burns
    fuel).
    """
    if F <= 0.0:
        return 0.0, 0.0
    fuel = m - dry
    hh = alt - land_alt
    mdot = F * qn
    uv = _vertical_request(vs, m, dry, g, F, fuel, hh, mdot, vf, k_lo)
    # low and far from base: descend no faster than the range can be closed
    # (braking sideways at a_h), so the LEM does not land short; only with the fuel
    # for that time in a hover beside the braking burn (a soft landing comes first)
    a_h = min(1.0, 0.5 * Fh / m)
    far = abs(rng) - 100.0
    a0 = F / m - g
    if hh < 300.0 and far > 0.0 and a_h > 0.0:
        t_h = 2.0 * math.sqrt(far / a_h) + max(0.0, hs * rng) / (abs(rng) * a_h)
        need = mdot * max(-vs, 0.0) / a0 + m * g * qn * t_h if a0 > 0.0 else 1e30
        vt = max(vf, hh / t_h)
        u3 = m * (g + 1.5 * (-vt - vs)) / F
        if u3 > uv and fuel > 1.2 * need:
            uv = u3
    if uv < 0.0:
        uv = 0.0
    if uv > 1.0:
        uv = 1.0
    # a lean tank, already inside the pass line: when flying on to the base would take the fuel the
    # vertical burn needs, only stop the drift (the landing comes first)
    r_aim = rng
    if a0 > 0.0 and 10.0 < abs(rng) < 120.0:
        need_v = mdot * math.sqrt(vs * vs + 2.0 * g * max(hh, 0.0)) / a0
        fuel_h = m * (abs(hs) + 2.0 * math.sqrt(a_h * abs(rng))) * qn
        if fuel - need_v < 1.5 * fuel_h:
            r_aim = 0.0
    uh = _horizontal_request(r_aim, vs, hs, m, Fh, hh, vf, a_h, r_tol)
    return uv, uh


@njit(cache=True)
def _vertical_request(vs, m, dry, g, F, fuel, hh, mdot, vf, k_lo):
    """The autopilot's vertical throttle request before the range limit and the clip to [0, 1]."""
    uv_hold = m * (g + 1.5 * (-vf - vs)) / F
    if hh <= 0.0:
        uv = uv_hold
    else:
        # slower than vf (or climbing) high up: coast, the burn below takes over in time; holding vf
        # from high up would burn the fuel in a hover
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
    return uv


@njit(cache=True)
def _horizontal_request(rng, vs, hs, m, Fh, hh, vf, a_h, r_tol):
    """The autopilot's horizontal throttle request in [-1, 1]."""
    # time to go: coast-and-brake estimate, at least a few seconds; fly a speed that
    # closes the range in that time, no faster than one that can still be braked
    # at a_h (1 m/s^2 or half the thruster's), and come to a stop sideways over the last 60 m of height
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
    return uh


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
    ground = terrain_height(y[RNG]) if p[TERRAIN] > 0.0 else 0.0
    g[0] = y[ALT] - p[LAND_ALT] - ground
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
    gravity_mps2: float = param(1.62, "m/s^2", lo=0, lo_open=True, help="surface gravity", label="Surface gravity")
    body: str = param("moon", "", help="the body the gravity is from (label)")
    mass_kg: float = param(1000.0, "kg", lo=0, lo_open=True, help="start mass, fuel included", label="Start mass, fuel included")
    fuel_kg: float = param(500.0, "kg", lo=0, help="fuel at the start")
    max_thrust_n: float = param(10000.0, "N", lo=0, help="thrust of the vertical engine at full throttle", label="Full thrust")
    max_hthrust_n: float | None = param(None, "N", help="horizontal thruster at full throttle (unset: as the vertical, the listing's)",
                                        label="Full side thrust")
    burn_rate_kg_per_ns: float | None = param(None, "kg/(N s)", help="fuel per N of thrust per s (listing's I; unset: 1/exhaust velocity)",
                                              label="Burn rate", advanced=True)
    exhaust_velocity_mps: float | None = param(None, "m/s", help="exhaust velocity v_e: the burn rate is 1/v_e when none is given",
                                               advanced=True)
    altitude_m: float = param(10000.0, "m", help="start altitude", label="Start altitude")
    vspeed_mps: float = param(-100.0, "m/s", help="start vertical speed (up positive)", label="Start vertical speed")
    range_m: float = param(100.0, "m", help="start range to base (positive to the left)", label="Start range to base")
    hspeed_mps: float = param(0.0, "m/s", help="start horizontal speed (positive to the left)", label="Start horizontal speed")
    throttle_v: float = param(0.0, "", lo=0, hi=1, help="vertical throttle (fixed input)", label="Vertical throttle")
    throttle_h: float = param(0.0, "", lo=-1, hi=1, help="horizontal throttle (fixed input; positive pushes left)", label="Side throttle")
    throttle_min: float = param(0.0, "", lo=0, hi=1, help="lowest non-zero engine setting, a fraction of full thrust (Apollo: 0.10)",
                                label="Lowest throttle", advanced=True)
    throttle_gap: float = param(1.0, "", lo=0, hi=1, help="highest engine setting below full thrust (Apollo: 0.60)",
                                label="Highest throttle below full", advanced=True)
    autopilot: bool = param(False, "", choices=(False, True), help="fly by the guidance law")
    assist: bool = param(False, "", choices=(False, True), help="descent-rate hold (vertical input = commanded speed)",
                         label="Descent-rate hold")
    vs_cmd_mps: float = param(-2.0, "m/s", help="commanded vertical speed in assist mode", label="Commanded vertical speed")
    abs_h_burn: bool = param(True, "", choices=(False, True), help="|horizontal thrust| burns fuel (fix of listing line 310)",
                             label="Side thrust burns fuel", advanced=True)
    mass_first: bool = param(False, "", choices=(False, True), help="listing's order: fuel off before the speed step",
                             label="Listing's order of steps", advanced=True)
    land_alt_m: float = param(4.0, "m", lo=0, help="touchdown height (listing: Y<4)", label="Touchdown height", advanced=True)
    t_end_s: float = param(3600.0, "s", lo=0, lo_open=True, help="longest flight simulated")
    scenario: str = param("custom", "", help="scenario name (label)")
    seed: int | None = param(None, "", help="seed of the random start (label)")
    ap_touchdown_mps: float = param(1.0, "m/s", lo=0.1, hi=2.9, help="autopilot touchdown speed", label="Autopilot touchdown speed")
    ap_k_lo: float = param(0.97, "", lo=0.5, hi=0.999, help="autopilot: burn ramp starts at this fraction of the height",
                           label="Autopilot burn start (fraction of height)", advanced=True)
    terrain: bool = param(False, "", choices=(False, True), help="hills beyond the landing field (touching a slope is a crash)",
                          label="Hills off the landing field", advanced=True)
    ap_range_tol_m: float = param(8.0, "m", lo=0, help="autopilot: range dead band", label="Autopilot range dead band", advanced=True)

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
