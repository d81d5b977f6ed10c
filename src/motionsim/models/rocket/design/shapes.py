"""Profiles of nose cones and transitions: the radius at a distance x from the narrow end.

The shapes OpenRocket offers, with its shape parameter k: conical; ogive (k = 1 tangent ogive,
k -> 0 a cone); ellipsoid; power series r = R (x/L)^k; parabolic series (k = 0 cone, 1/2, 3/4,
1 the full parabola); Haack series (k = 0 Von Karman, k = 1/3 LV-Haack).
"""

from __future__ import annotations

import math

import numpy as np


def radius(shape: str, k: float, x, length: float, r: float):
    """The radius at ``x`` (0 at the tip, ``length`` at the full radius ``r``); numpy-vectorised."""
    x = np.clip(np.asarray(x, float), 0.0, length)
    u = x / length
    if shape == "conical" or (shape == "ogive" and k < 1e-3):
        return r * u
    if shape == "ogive":
        big_r = math.sqrt((length ** 2 + r ** 2) * (((2 - k) * length) ** 2 + (k * r) ** 2) / (4 * (k * r) ** 2))
        big_l = length / k
        y0 = math.sqrt(big_r ** 2 - big_l ** 2)
        return np.sqrt(np.maximum(big_r ** 2 - (big_l - x) ** 2, 0.0)) - y0
    if shape == "ellipsoid":
        return r * np.sqrt(np.maximum(2 * u - u * u, 0.0))
    if shape == "power":
        if k <= 0:
            return np.where(u > 0, r, 0.0)
        return r * u ** k
    if shape == "parabolic":
        return r * (2 * u - k * u * u) / (2 - k)
    if shape == "haack":
        th = np.arccos(np.clip(1 - 2 * u, -1.0, 1.0))
        return r / math.sqrt(math.pi) * np.sqrt(np.maximum(th - np.sin(2 * th) / 2 + k * np.sin(th) ** 3, 0.0))
    raise ValueError(shape)


def transition_radius(shape: str, k: float, x, length: float, r_fore: float, r_aft: float):
    """A transition's radius at ``x`` from its fore end: the shape grows from the narrower end."""
    x = np.asarray(x, float)
    if r_aft >= r_fore:
        return r_fore + radius(shape, k, x, length, r_aft - r_fore)
    return r_aft + radius(shape, k, length - x, length, r_fore - r_aft)

