"""A bottle hull's hydrodynamic coefficients (strip method), cached on disk, and their figures."""

from __future__ import annotations

import hashlib
import math
import os
from pathlib import Path

import numpy as np

from .coefficients import HydroCoefficients, natural_period
from .strip import section_contours, strip_coefficients

#: the frequencies the coefficients are computed at (rad/s): periods 0.4 to 31 s
OMEGAS = np.round(np.concatenate([np.linspace(0.2, 2.0, 10), np.linspace(2.2, 8.0, 30), np.linspace(8.5, 16.0, 10)]), 6)
#: panel size on the sections (m): 0.05 m panels agree within 1 %
PANEL_M = 0.1


def hull_sections(x, yl, draft, area) -> list:
    """(contours, length) of each station of a bottle hull: one section for a half-section of bottles
    (its length the bottles' area over their spacing), one per station along a grid hull."""
    x, yl, draft, area = (np.asarray(v, float) for v in (x, yl, draft, area))
    out = []
    for y in np.unique(yl):
        sel = yl == y
        xs = x[sel]
        u = np.unique(np.round(xs, 12))
        dx = float(np.min(np.diff(u))) if u.size > 1 else 0.1
        out.append((section_contours(xs, draft[sel], dx), float(np.mean(area[sel])) / dx))
    return out


def _cache_file(sections, rho, g) -> Path | None:
    root = os.environ.get("MOTIONSIM_CACHE")
    if not root:
        return None
    h = hashlib.sha256()
    for contours, length in sections:
        for c in contours:
            h.update(np.round(c, 9).tobytes())
        h.update(repr(round(length, 9)).encode())
    h.update(OMEGAS.tobytes() + repr((PANEL_M, rho, g, 1)).encode())
    return Path(root) / "hydro" / f"strip-{h.hexdigest()[:20]}.npz"


_MEMO: dict = {}


def strip_for(name, sections, rho, g) -> HydroCoefficients:
    """The strip coefficients of these sections, from memory, the disk cache or computed (about 2 s a section)."""
    path = _cache_file(sections, rho, g)
    key = str(path) if path else repr(sections)
    if key in _MEMO:
        return _MEMO[key]
    coef = None
    if path is not None and path.exists():
        try:
            d = np.load(path)
            coef = HydroCoefficients(d["omega"], d["added_mass"], d["damping"], d["excitation"], d["added_mass_inf"],
                                     "strip", name, 0.0, {"method": "Frank close-fit sections, strip theory",
                                                          "panel_m": PANEL_M, "sections": len(sections), "cached": True})
        except (OSError, KeyError, ValueError):
            coef = None
    if coef is None:
        coef = strip_coefficients(sections, OMEGAS, name, h=PANEL_M, rho=rho, g=g)
        if path is not None:
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                tmp = path.with_suffix(f".{os.getpid()}.tmp.npz")
                np.savez(tmp, omega=coef.omega, added_mass=coef.added_mass, damping=coef.damping,
                         excitation=coef.excitation, added_mass_inf=coef.added_mass_inf)
                os.replace(tmp, path)
            except OSError:
                pass
    _MEMO[key] = coef
    return coef


def usable(coef: HydroCoefficients) -> bool:
    """Whether the strip method's damping is physical up to 8 rad/s (periods from 0.79 s): no radiation damping
    below -10 % of its peak in heave or roll (Frank's method fails near its irregular frequencies, at shorter
    periods, and on sections with shallow bridges between deep hulls)."""
    sel = coef.omega <= 8.0
    for d in (1, 2):
        b = coef.damping[sel, d, d]
        if np.min(b) < -0.1 * max(np.max(b), 1e-12):
            return False
    return True


def figures(coef: HydroCoefficients, mass, inertia, k_heave, k_roll) -> dict:
    """Natural periods with added mass, added-mass ratios and radiation damping ratios in heave and roll."""
    th, ah, zh = natural_period(coef, mass, k_heave, 1)
    tr, ar, zr = natural_period(coef, inertia, k_roll, 2)
    fin = lambda v: float(v) if math.isfinite(v) else None
    return {"natural_heave_period_s": fin(th), "natural_roll_period_s": fin(tr),
            "added_mass_ratio_heave": fin(ah), "added_mass_ratio_roll": fin(ar),
            "damping_ratio_heave": fin(zh), "damping_ratio_roll": fin(zr)}
