"""Starts: the seed's gravity table, listing 1's random start, the landable fair start, Apollo's low gate."""

from __future__ import annotations

import math

import numpy as np

from ...core.errors import InputError
from ...core.jit import njit
from .physics import PASS_SPEED, LanderParams, _burn_from, bound, burn_distance

GRAVITY_TABLE = "gravity.csv"


def gravity_of(body: str) -> tuple[float, float]:
    """(1977 value, modern value) in m/s^2 for a body of the seed's table 2."""
    from ...data import read_csv

    rows = {r["body"].strip().lower(): r for r in read_csv(GRAVITY_TABLE)}
    key = body.strip().lower()
    if key not in rows:
        raise InputError("body", body, "one of " + ", ".join(rows))
    r = rows[key]
    return float(r["seed_mps2"]), float(r["modern_mps2"])


def bodies() -> list[str]:
    from ...data import read_csv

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


#: a fair start's lead: a coast of this long (s) before the full-thrust burn still lands, so a
#: pilot has at least 3 s (and a 0.5 s reaction) before a full burn is needed
FAIR_LEAD_S = 4.0
#: a fair start's fuel beyond ``safety`` times the last-moment burn: this many seconds of hover
#: at the start mass, for a pilot's final approach
FAIR_HOVER_S = 10.0


@njit(cache=True)
def full_burn_lead(alt, vs, m, fuel, F, qn, g, land):
    """How long (s) the LEM can coast from this state before a full-thrust burn is needed to land
    inside the pass speed: the latest ignition of the coast-then-full-thrust burn (bisection).
    0 when even a burn now is too late."""
    if alt <= land:
        return 0.0
    mdot = F * qn
    if _burn_from(alt, vs, m, fuel, F, mdot, g, land)[1] >= PASS_SPEED:
        return 0.0
    lo = 0.0
    hi = (vs + math.sqrt(vs * vs + 2.0 * g * (alt - land))) / g
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        h = alt + vs * mid - 0.5 * g * mid * mid
        if h > land and _burn_from(h, vs - g * mid, m, fuel, F, mdot, g, land)[1] < PASS_SPEED:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-6:
            break
    return lo


@njit(cache=True)
def _leads(alt, vs, m, fuel, F, qn, g, land, out):
    for i in range(alt.size):
        out[i] = full_burn_lead(alt[i], vs[i], m[i], fuel[i], F[i], qn[i], g[i], land)


def full_burn_leads(starts: dict, land_alt: float = 4.0) -> np.ndarray:
    """:func:`full_burn_lead` of every start in ``starts`` (arrays as :func:`fair_arrays`)."""
    out = np.empty(len(starts["mass"]))
    _leads(*(np.ascontiguousarray(starts[k], float) for k in
             ("altitude", "vspeed", "mass", "fuel", "thrust", "burn_rate", "gravity")), float(land_alt), out)
    return out


def fair_arrays(n: int, seed: int | None, safety: float = 1.3, g: float = 1.62) -> dict:
    """The default start: drawn as the listing's, but landable by construction, and by a human.

    Mass, thrust and speed as listing 1; altitude: a coast of ``FAIR_LEAD_S``
    seconds, then 1-2 times the stopping distance at the full-thrust
    deceleration of the start mass (the real, lightening LEM stops shorter, so
    the latest full burn comes after the lead); range uniform within +-V m (the
    listing puts it at V), no horizontal speed; and the burn rate set so that
    the fuel (half the mass) lasts ``safety`` times the last-moment full-thrust
    burn that stops at 4 m, computed with the rocket equation (the listing's
    formula assumes a 3/4 mass average and fails), plus ``FAIR_HOVER_S`` of
    hover.  Starts the bound still rejects (the horizontal fuel) are drawn again.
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
        t = FAIR_LEAD_S
        Vb = V + g * t  # the speed at the end of the lead's coast
        Y = 4.0 + V * t + 0.5 * g * t * t + Vb**2 / (2.0 * A) * (1.0 + r[3])
        X = V * (2.0 * r[4] - 1.0)
        fuel = M / 2.0
        q = _fair_rate(Y, -V, M, fuel, F, g, 4.0, safety)
        q = fuel / (fuel / q + M * g * FAIR_HOVER_S)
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
#: the fuel safety factor of the random starts (``make_scenario``'s ``safety``) by difficulty
DIFFICULTIES = {"easy": 2.0, "normal": 1.3, "hard": 1.0}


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

