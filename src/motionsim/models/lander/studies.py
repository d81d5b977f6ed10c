"""Many starts at once (tests, benchmark, sweeps): the best-burn bound and autopilot flights in batches."""

from __future__ import annotations

import numpy as np

from ...core.jit import njit
from .model import MODEL
from .physics import ALT, DRY, FHMAX, FMAX, G, HS, LAND_ALT, MASS, OUT_THR, PASS_RANGE, PASS_SPEED, QN, RNG, VS, \
    LanderParams, bound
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
