"""The radiation memory as a few-state linear system (Cummins' equation in the time domain).

The radiation force is ``-A_inf x'' - int_0^t K(t - s) x'(s) ds`` with the retardation kernel
K(t) = (2/pi) int_0^inf B(omega) cos(omega t) d omega, whose transfer function is
K(i omega) = B(omega) + i omega (A(omega) - A_inf).  A rational function of order n (numerator of
order n - 1: K falls off as 1/s) is fitted to it over the computed frequencies by the iterated
weighted least squares of Sanathanan and Koerner (1963), with the poles kept stable, and realised
in companion form on the time scale 1/w0 (w0 the frequency of the largest damping)::

    x' = w0 F x + e_n u,  mu = w0 c . x        (u the body's speed, mu the memory force)

(Perez and Fossen, "Time- vs. frequency-domain identification of parametric radiation force models
for marine structures at zero speed", MIC 2008, survey such fits.)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

ORDER = 4


@dataclass(frozen=True)
class RadiationFit:
    """K(s) = w0 c (s I - w0 F)^-1 e_n: ``q`` the monic denominator's lower coefficients (F's last row is -q),
    ``c`` the numerator's, both in the scaled variable s / w0."""

    w0: float
    q: np.ndarray
    c: np.ndarray

    def transfer(self, omega) -> np.ndarray:
        """K(i omega) of the fitted system."""
        s = 1j * np.asarray(omega, float) / self.w0
        n = self.q.size
        den = s ** n + sum(self.q[j] * s ** j for j in range(n))
        num = sum(self.c[j] * s ** j for j in range(n))
        return num / den

    def damping(self, omega) -> np.ndarray:
        return self.transfer(omega).real

    def added_mass(self, omega, a_inf) -> np.ndarray:
        w = np.asarray(omega, float)
        return a_inf + self.transfer(w).imag / w


def fit_radiation(omega, damping, added_mass, a_inf, order=ORDER, iterations=30) -> RadiationFit:
    """Fit the kernel of one degree of freedom from B(omega) and A(omega) (see the module's note)."""
    w = np.asarray(omega, float)
    b = np.asarray(damping, float)
    k = b + 1j * w * (np.asarray(added_mass, float) - a_inf)
    w0 = float(w[np.argmax(b)]) if np.max(b) > 0 else float(np.median(w))
    s = 1j * w / w0
    n = order
    scale = np.max(np.abs(k)) or 1.0
    kk = k / scale
    weight = np.ones_like(w)
    q = np.zeros(n)
    c = np.zeros(n)
    for _ in range(iterations):
        # P(s) - K(s) Q(s) = K(s) s^n, unknowns c_0..c_{n-1}, q_0..q_{n-1}
        cols = [s ** j for j in range(n)] + [-kk * s ** j for j in range(n)]
        m = np.column_stack(cols) * weight[:, None]
        rhs = kk * s ** n * weight
        a = np.vstack([m.real, m.imag])
        r = np.concatenate([rhs.real, rhs.imag])
        sol, *_ = np.linalg.lstsq(a, r, rcond=None)
        c, q = sol[:n], sol[n:]
        roots = np.roots(np.concatenate([[1.0], q[::-1]]))
        if np.any(roots.real >= 0):
            roots = -np.abs(roots.real) + 1j * roots.imag
            q = np.real(np.poly(roots))[1:][::-1]
            m2 = np.column_stack([s ** j for j in range(n)]) * weight[:, None]
            den = s ** n + sum(q[j] * s ** j for j in range(n))
            rhs2 = kk * den * weight
            c, *_ = np.linalg.lstsq(np.vstack([m2.real, m2.imag]), np.concatenate([rhs2.real, rhs2.imag]), rcond=None)
        den = s ** n + sum(q[j] * s ** j for j in range(n))
        weight = 1.0 / np.maximum(np.abs(den), 1e-12)
    return RadiationFit(w0, np.asarray(q, float), np.asarray(c, float) * scale)
