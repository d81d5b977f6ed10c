"""Many starts at once (tests, benchmark, sweeps): the best-burn bound and autopilot flights in batches."""

from __future__ import annotations

import math

import numpy as np

from ...core.jit import njit
from .model import MODEL
from .physics import ALT, DRY, FHMAX, FMAX, G, HS, LAND_ALT, MASS, OUT_THR, PASS_RANGE, PASS_SPEED, QN, RNG, THR_H, \
    THR_V, VS, LanderParams, bound, deriv
from .scenarios import classic_arrays, fair_arrays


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
    from ...core.batch import run_batch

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


# ---- a model of a human pilot --------------------------------------------------
#: the human model's reaction delay (s), the longest it takes to get a full burn going (s), and
#: the fraction of the engine's braking it plans with (a pilot keeps a margin)
HUMAN_DELAY_S = 0.5
HUMAN_WAIT_S = 3.0
HUMAN_BRAKE = 0.6


@njit(cache=True)
def _human_throttles(o, p, a_frac, delay):
    """The human model's throttle requests from what it sees (``o``: a state ``delay`` s old), in key steps of 10 %.

    Vertical: the height extrapolated over the delay with the speed seen; aim at the descent speed
    that braking at ``a_frac`` of the engine's deceleration would bring to 1 m/s at 3 m above the
    landing height, and below about 10 m at 1 m/s plus half a metre per second per metre; brake at
    that deceleration with a proportional correction (1 m/s^2 per m/s).  Horizontal:
    drift toward the base no faster than can be braked at a quarter of the side thruster, stop over it.
    """
    g, F, Fh = p[G], p[FMAX], p[FHMAX]
    m = o[MASS]
    h = o[ALT] - p[LAND_ALT] + o[VS] * delay
    down = -o[VS]
    b = a_frac * max(F / m - g, 0.0)
    v_fast = math.sqrt(2.0 * b * max(h - 3.0, 0.0)) + 1.0
    v_slow = 1.0 + 0.5 * max(h - 3.0, 0.0)
    if v_slow <= v_fast:
        v_aim, ff = v_slow, 0.5 * down
    else:
        v_aim, ff = v_fast, b
    uv = m * (g + ff + 1.0 * (down - v_aim)) / F if F > 0.0 else 0.0
    uv = min(max(round(uv * 10.0) / 10.0, 0.0), 1.0)
    r = o[RNG]
    a_h = 0.25 * Fh / m
    hs_aim = -math.copysign(min(math.sqrt(2.0 * a_h * abs(r)) * 0.5, abs(r) / 20.0), r) if h > 20.0 else 0.0
    err = hs_aim - o[HS]
    uh = 0.0
    if abs(err) > 0.3 and Fh > 0.0:
        uh = min(max(round(m * err / Fh * 10.0) / 10.0, -1.0), 1.0)
    return uv, uh


@njit(cache=True)
def _fly_human(P, Y0, dt, t1, delay, wait, a_frac, out):
    """Each start flown by the human model through the model's ``deriv`` (semi-implicit Euler steps).

    Nothing until ``wait`` s (reading the HUD), then :func:`_human_throttles` on the state seen
    ``delay`` s ago, a new decision every 0.1 s.  ``out[i]`` = (touchdown speed, range, fuel left, time).
    """
    nd = max(int(round(delay / dt)), 1)
    every = max(int(round(0.1 / dt)), 1)
    tab = np.zeros((2, 2))
    for i in range(P.shape[0]):
        p = P[i].copy()
        y = Y0[i].copy()
        hist = np.empty((nd, 5))
        a = np.empty(3)
        k = 0
        t = 0.0
        out[i, 0] = np.nan
        p[THR_V] = 0.0
        p[THR_H] = 0.0
        while t < t1:
            hist[k % nd] = y
            if t >= wait and k % every == 0 and k >= nd:
                p[THR_V], p[THR_H] = _human_throttles(hist[(k + 1) % nd], p, a_frac, delay)
            deriv(t, y, p, tab, a)
            y[VS] += a[0] * dt
            y[HS] += a[1] * dt
            y[MASS] = max(y[MASS] + a[2] * dt, p[DRY])
            y[ALT] += y[VS] * dt
            y[RNG] += y[HS] * dt
            k += 1
            t = k * dt
            if y[ALT] < p[LAND_ALT]:
                out[i, 0] = math.hypot(y[VS], y[HS])
                break
        out[i, 1] = y[RNG]
        out[i, 2] = y[MASS] - p[DRY]
        out[i, 3] = t


def fly_human(starts: dict, dt: float = 0.01, t1: float = 1200.0, delay: float = HUMAN_DELAY_S,
              wait: float = HUMAN_WAIT_S, brake: float = HUMAN_BRAKE) -> dict:
    """Every start flown by the model of a human (reaction ``delay``, first input at ``wait`` s).

    Returns arrays as :func:`fly_batch`: speed, range, fuel_left, t, well.
    """
    n = len(starts["mass"])
    base = MODEL.pack(LanderParams(), dt).p
    P = np.tile(base, (n, 1))
    P[:, G] = starts["gravity"]
    P[:, FMAX] = starts["thrust"]
    P[:, FHMAX] = starts.get("hthrust", starts["thrust"])
    P[:, QN] = starts["burn_rate"]
    P[:, DRY] = starts["mass"] - starts["fuel"]
    Y0 = np.ascontiguousarray(np.column_stack([starts["altitude"], starts["range"], starts["vspeed"], starts["hspeed"],
                                               starts["mass"]]))
    out = np.empty((n, 4))
    _fly_human(P, Y0, float(dt), float(t1), float(delay), float(wait), float(brake), out)
    speed = out[:, 0]
    well = np.isfinite(speed) & (speed < PASS_SPEED) & (np.abs(out[:, 1]) < PASS_RANGE)
    return {"speed": speed, "range": out[:, 1], "fuel_left": out[:, 2], "t": out[:, 3], "well": well}
