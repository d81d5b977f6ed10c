"""The response amplitude operator of a hull, from simulations over the wave period."""

from __future__ import annotations

import math

import numpy as np

from ...core.errors import InputError
from .analysis import fit_amplitude
from .model import DEFAULT_DT, DEFAULT_METHOD, run
from .params import BoatParams
from .seas import wave_length

#: a response curve's wave height when none is asked for, the CLI's and the web study's: small, so
#: that the response is linear (at the params' own 0.2 m bottles leave the water near resonance)
RAO_HEIGHT_M = 0.02
#: a response curve's periods when none are asked for: A to B s in N steps (0.6 to 4 s every 0.1 s,
#: around the seed hull's heave and roll periods of 1.1-1.3 s)
RAO_PERIODS = (0.6, 4.0, 35)
#: wave periods a run lasts (at least 40 s)
RAO_CYCLES = 30


def rao_periods(a=RAO_PERIODS[0], b=RAO_PERIODS[1], n=RAO_PERIODS[2]) -> np.ndarray:
    """``n`` periods from ``a`` to ``b`` s, rounded to 12 digits (0.6, 0.7, ... as typed, not 0.7000000000000001)."""
    return np.round(np.linspace(a, b, n), 12)


def rao_grid_text(a=RAO_PERIODS[0], b=RAO_PERIODS[1], n=RAO_PERIODS[2]) -> str:
    """The same periods as the study page's ``start:stop:step``."""
    return f"{a:g}:{b:g}:{(b - a) / (n - 1):.12g}"


def describe_rao(hulls, periods, height_m, depth_m, method, dt) -> str:
    """What a response curve runs, in one line: the CLI prints it and the web study page shows it."""
    ps = sorted({float(p) for p in periods})
    if len(ps) > 2:
        steps = np.diff(ps)
        every = f" every {steps[0]:.3g} s" if np.allclose(steps, steps[0], rtol=1e-6) else ""
        per = f"{len(ps)} wave periods {ps[0]:g}-{ps[-1]:g} s{every}"
    else:
        per = "wave period " + " and ".join(f"{p:g}" for p in ps) + " s"
    water = "deep water" if depth_m is None else f"depth {depth_m:g} m"
    return (f"response curve of {', '.join(dict.fromkeys(hulls))}: wave height {height_m:g} m, {per}, {water}; "
            f"{method or DEFAULT_METHOD}, dt {dt or DEFAULT_DT:g} s, {RAO_CYCLES} wave periods a run (at least 40 s)")


def linear_curves(info, periods) -> dict:
    """The linear frequency-domain RAOs from the hydrodynamic coefficients, sway free (exact for small waves):
    heave per unit wave height and roll per metre of wave height, and the natural periods with added mass."""
    from .hydro import linear_rao

    coef = info.hydro["coefficients"]
    om = 2 * math.pi / np.asarray(periods, float)
    r = linear_rao(coef, info.mass, info.inertia_r, info.k_heave, info.k_roll, om)
    return {"linear_heave_rao": np.abs(r["heave"]), "linear_roll_deg_per_m": np.degrees(np.abs(r["roll"])) / 2,
            "natural_heave_period_s": info.hydro["natural_heave_period_s"],
            "natural_roll_period_s": info.hydro["natural_roll_period_s"],
            "hydrostatic_heave_period_s": info.heave_period,
            "hydrostatic_roll_period_s": info.roll_period if math.isfinite(info.roll_period) else None}


def rao(params: BoatParams, periods, method=None, dt=None, cycles=RAO_CYCLES, height_m=RAO_HEIGHT_M):
    """Sweep the wave period; heave and roll amplitude per unit wave height, from simulations.

    Each run lasts ``cycles`` wave periods (at least 40 s); the steady response at the wave
    frequency is fitted by least squares beside the free oscillation at the natural frequency
    (which never dies out without damping).  Wave length from period and depth (deep water
    by default), height ``height_m`` (default ``RAO_HEIGHT_M`` = 0.02 m, as ``motionsim boat rao``: small, for
    a linear RAO; the params' own wave height is not used).
    Returns a dict of arrays: period_s, length_m, heave_rao (heave amplitude / wave amplitude:
    = heave height / wave height), roll_deg_per_m (roll amplitude per metre of wave height),
    roll_rao_slope (roll amplitude / wave slope amplitude k a), pitch_deg_per_m (grid hulls), and the
    natural periods; with the hydrodynamics, also linear_heave_rao and linear_roll_deg_per_m from the coefficients
    (sway free; the time domain holds the boat in sway) and the natural periods with added mass.
    """
    method = method or DEFAULT_METHOD
    dt = dt or DEFAULT_DT
    h = height_m
    if not h > 0:
        raise InputError("height_m", h, "a wave height > 0 m for a response curve")
    out = {"period_s": [], "length_m": [], "heave_rao": [], "roll_deg_per_m": [], "roll_rao_slope": []}
    info0 = None
    for T in periods:
        L = wave_length(T, params.depth_m, params.gravity_mps2)
        t_end = max(40.0, cycles * T)
        prm = params.replace(period_s=float(T), length_m=L, height_m=h, sea=None, wind_mps=None, spectrum="none",
                             t_end_s=t_end)
        res = run(prm, method=method, dt=dt)
        info = res.boat_info
        info0 = info0 or info
        sel = res.t >= t_end * 0.25
        t = res.t[sel]
        om = 2 * math.pi / T
        za = fit_amplitude(t, res["z"][sel] - info.z_eq, om, 2 * math.pi / info.heave_period)
        ra = fit_amplitude(t, res["roll"][sel], om, 2 * math.pi / info.roll_period)
        out["period_s"].append(float(T))
        out["length_m"].append(L)
        out["heave_rao"].append(za / (h / 2))
        out["roll_deg_per_m"].append(math.degrees(ra) / h)
        out["roll_rao_slope"].append(ra / (2 * math.pi / L * h / 2))
        if info.pitch_period is not None:
            pa = fit_amplitude(t, res["pitch"][sel], om, 2 * math.pi / info.pitch_period)
            out.setdefault("pitch_deg_per_m", []).append(math.degrees(pa) / h)
    res_d = {k: np.array(v) for k, v in out.items()}
    res_d["natural_heave_period_s"] = info0.heave_period
    res_d["natural_roll_period_s"] = info0.roll_period if math.isfinite(info0.roll_period) else None
    if info0.hydro is not None:
        res_d.update(linear_curves(info0, res_d["period_s"]))
    if info0.pitch_period is not None:
        res_d["natural_pitch_period_s"] = info0.pitch_period
    res_d["hull"] = info0.hull.name
    return res_d
