"""Hydrodynamic coefficients over frequency, and what follows from them alone (RAOs, natural periods).

Degrees of freedom (sway, heave, roll): sway along the hull's x (across it), heave up, roll
counter-clockwise (the +x side rises), as the boat's roll.  Complex amplitudes in the convention
Re(X exp(-i omega t)) (Capytaine's); the excitation is per metre of wave amplitude, the wave
elevation at the origin being Re(exp(-i omega t)), the wave travelling toward +x.  The equation of
motion at one frequency::

    [-omega^2 (M + A(omega)) - i omega B(omega) + C] X = F(omega)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class HydroCoefficients:
    """Added mass A [n,3,3], radiation damping B [n,3,3] and excitation F [n,3] at frequencies omega [n],
    with the infinite-frequency added mass A_inf [3,3]; roll about the point ``roll_axis_m`` above the
    waterline on the centre line."""

    omega: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    excitation: np.ndarray
    added_mass_inf: np.ndarray
    source: str = "strip"
    hull: str = ""
    roll_axis_m: float = 0.0
    info: dict = field(default_factory=dict)

    def about(self, z_m: float) -> HydroCoefficients:
        """The same coefficients with roll about the point ``z_m`` above the waterline (e.g. the CG):
        the roll mode's normal velocity gains (z_m - roll_axis) times the sway mode's."""
        d = z_m - self.roll_axis_m
        t = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [d, 0.0, 1.0]])
        mv = lambda a: np.einsum("ij,...jk,lk->...il", t, a, t)
        return HydroCoefficients(self.omega, mv(self.added_mass), mv(self.damping), self.excitation @ t.T,
                                 mv(self.added_mass_inf), self.source, self.hull, z_m, dict(self.info))

    def at(self, omega: float):
        """(A, B, F) interpolated linearly in omega (clamped to the computed range)."""
        w = np.clip(omega, self.omega[0], self.omega[-1])
        i = int(np.clip(np.searchsorted(self.omega, w) - 1, 0, self.omega.size - 2))
        f = (w - self.omega[i]) / (self.omega[i + 1] - self.omega[i])
        lerp = lambda a: (1 - f) * a[i] + f * a[i + 1]
        return lerp(self.added_mass), lerp(self.damping), lerp(self.excitation)


def linear_rao(coef: HydroCoefficients, mass: float, inertia: float, k_heave: float, k_roll: float, omegas,
               sway: bool = True) -> dict:
    """Complex motion per metre of wave amplitude at each omega: sway (m/m), heave (m/m), roll (rad/m), about
    the coefficients' roll axis (the CG).  ``sway=False`` holds the boat in sway (the bottle model's freedom)."""
    m = np.diag([mass, mass, inertia])
    c = np.diag([0.0, k_heave, k_roll])
    out = []
    for w in np.atleast_1d(omegas):
        a, b, f = coef.at(float(w))
        h = -w * w * (m + a) - 1j * w * b + c
        if sway:
            out.append(np.linalg.solve(h, f))
        else:
            x = np.zeros(3, complex)
            x[1:] = np.linalg.solve(h[1:, 1:], f[1:])
            out.append(x)
    x = np.array(out)
    return {"omega": np.atleast_1d(np.asarray(omegas, float)), "sway": x[:, 0], "heave": x[:, 1], "roll": x[:, 2]}


def natural_period(coef: HydroCoefficients, inertia: float, stiffness: float, dof: int) -> tuple[float, float, float]:
    """(period with added mass, added-mass ratio A/inertia, radiation damping ratio) of one degree of freedom:
    the period T that solves T = 2 pi sqrt((inertia + A(2 pi / T)) / stiffness) (fixed point)."""
    if not stiffness > 0:
        return math.inf, math.nan, math.nan
    t = 2 * math.pi * math.sqrt(inertia / stiffness)
    for _ in range(100):
        a, _, _ = coef.at(2 * math.pi / t)
        t_new = 2 * math.pi * math.sqrt((inertia + a[dof, dof]) / stiffness)
        if abs(t_new - t) < 1e-10 * t:
            t = t_new
            break
        t = t_new
    a, b, _ = coef.at(2 * math.pi / t)
    zeta = b[dof, dof] / (2 * math.sqrt((inertia + a[dof, dof]) * stiffness))
    return t, a[dof, dof] / inertia, zeta
