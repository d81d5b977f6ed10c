"""The strip method: Frank's close-fit source method on 2-D sections, summed along the hull.

Each section's wetted contour is cut into straight panels carrying sources of constant strength
(W. Frank, "Oscillation of cylinders in or below the free surface of deep fluids", NSRDC report
2375, 1967).  The potential of a unit source at (xi, eta) below the free surface of deep water,
with time factor exp(-i omega t) and nu = omega^2 / g (Wehausen and Laitone, "Surface waves", 1960)::

    G = ln r1 - ln r2 - 2 PV int_0^inf exp(k Y) cos(k X) / (k - nu) dk - 2 pi i exp(nu Y) cos(nu X)

with X = x - xi, Y = y + eta, r1 and r2 the distances to the source and to its image above the
surface; the integral is Re F(Y + i|X|), F(Z) = exp(nu Z) (E1(nu Z) + i pi).  G meets the free-surface
condition phi_y = nu phi and radiates outgoing waves.  The source strengths follow from the body's
normal velocity at the panels' midpoints; the pressure i omega rho phi, integrated, gives the added
mass and damping (sway, heave, roll about the waterline on the centre line) and, with the incident
wave's potential, the exciting force, directly (diffraction) and by the Haskind relation (a check).
A section's coefficients per metre, times the length it stands for, summed over the hull (beam seas:
every section meets the wave in phase), are the hull's.
"""

from __future__ import annotations

import numpy as np
from scipy.special import exp1

from .coefficients import HydroCoefficients

RHO, GRAV = 1025.0, 9.8
_GX, _GW = np.polynomial.legendre.leggauss(6)


def section_contours(x, draft, spacing=None) -> list[np.ndarray]:
    """Closed-at-the-waterline contours (points from the left waterline down and round to the right one)
    of a half-section of bottles: a polyline through the bottles' bottoms, each group of neighbouring
    wet bottles one hull; a group at the centre line joined to its mirror image."""
    x = np.asarray(x, float)
    d = np.asarray(draft, float)
    order = np.argsort(x)
    x, d = x[order], d[order]
    dx = spacing or (float(np.min(np.diff(np.unique(x)))) if x.size > 1 else 0.1)
    groups, cur = [], []
    for xi, di in zip(x, d):
        if di > 0 and (not cur or xi - cur[-1][0] < 1.5 * dx):
            cur.append((xi, di))
        else:
            if cur:
                groups.append(cur)
            cur = [(xi, di)] if di > 0 else []
    if cur:
        groups.append(cur)
    out = []
    for g in groups:
        x0, x1 = g[0][0] - dx / 2, g[-1][0] + dx / 2
        right = [(xi, -di) for xi, di in g] + [(x1, -g[-1][1]), (x1, 0.0)]
        if x0 <= 1e-9:
            half = [(0.0, -g[0][1])] + right
            pts = [(-px, py) for px, py in reversed(half[1:])] + half
            out.append(np.array(pts))
        else:
            pts = [(x0, 0.0), (x0, -g[0][1])] + right
            out.append(np.array(pts))
            out.append(np.array([(-px, py) for px, py in reversed(pts)]))
    return out


def _panels(contours, h):
    """Panel end points (a, b), midpoints, lengths and normals (out of the body, into the water)."""
    a, b = [], []
    for c in contours:
        for p, q in zip(c[:-1], c[1:]):
            n = max(1, int(np.ceil(np.hypot(*(q - p)) / h - 1e-9)))
            for k in range(n):
                a.append(p + (q - p) * k / n)
                b.append(p + (q - p) * (k + 1) / n)
    a, b = np.array(a), np.array(b)
    keep = np.hypot(*(b - a).T) > 1e-12
    a, b = a[keep], b[keep]
    t = b - a
    ln = np.hypot(t[:, 0], t[:, 1])
    nrm = np.column_stack([t[:, 1], -t[:, 0]]) / ln[:, None]
    return a, b, 0.5 * (a + b), ln, nrm


def _rankine(p, a, b):
    """Integral over the panels (a, b) of ln|p - q| and of its gradient at p, analytically: [np, nq] arrays."""
    t = b - a
    ln = np.hypot(t[:, 0], t[:, 1])
    e = t / ln[:, None]
    dp = p[:, None, :] - a[None, :, :]
    u = dp[..., 0] * e[None, :, 0] + dp[..., 1] * e[None, :, 1]          # along the panel
    v = -dp[..., 0] * e[None, :, 1] + dp[..., 1] * e[None, :, 0]         # across it
    def prim(s):                                                        # int (1/2) ln(s^2 + v^2) ds
        r2 = s * s + v * v
        return 0.5 * (s * np.log(np.where(r2 > 0, r2, 1.0)) - 2 * s + 2 * v * np.arctan2(s, np.where(v == 0, 1e-300, v)))
    pot = prim(ln[None, :] - u) - prim(-u)
    r0 = np.hypot(u, v)
    r1 = np.hypot(u - ln[None, :], v)
    gu = np.log(np.maximum(r0, 1e-300) / np.maximum(r1, 1e-300))         # d/du
    gv = np.arctan2(v, u - ln[None, :]) - np.arctan2(v, u)               # d/dv
    gv = np.where(np.abs(gv) > np.pi, gv - np.sign(gv) * 2 * np.pi, gv)
    gx = gu * e[None, :, 0] - gv * e[None, :, 1]
    gy = gu * e[None, :, 1] + gv * e[None, :, 0]
    return pot, gx, gy


def _wave_part(p, q, nu):
    """G - ln r1 and its gradient at p for sources at q: [np, nq] complex (nu None: infinite frequency)."""
    X = p[:, None, 0] - q[None, :, 0]
    Y = p[:, None, 1] + q[None, :, 1]
    r2 = X * X + Y * Y
    g = -0.5 * np.log(r2)
    gx = -X / r2
    gy = -Y / r2
    if nu is None:
        return g + 0j, gx + 0j, gy + 0j
    Z = Y + 1j * np.abs(X)
    F = np.exp(nu * Z) * (exp1(nu * Z) + 1j * np.pi)
    dF = nu * F - 1.0 / Z
    ew = np.exp(nu * Y)
    g = g - 2 * F.real - 2j * np.pi * ew * np.cos(nu * X)
    gx = gx + 2 * dF.imag * np.sign(X) + 2j * np.pi * nu * ew * np.sin(nu * X)
    gy = gy - 2 * dF.real - 2j * np.pi * nu * ew * np.cos(nu * X)
    return g, gx, gy


def _influence(pan, nu):
    """Potential and normal-velocity influence matrices [n, n] at the midpoints of unit source strengths."""
    a, b, mid, ln, nrm = pan
    pot, gx, gy = _rankine(mid, a, b)
    P = pot + 0j
    Ux, Uy = gx + 0j, gy + 0j
    for s, w in zip(_GX, _GW):
        q = a + (b - a) * (0.5 * (s + 1))[None]
        g, hx, hy = _wave_part(mid, q, nu)
        P = P + g * (0.5 * w * ln)[None, :]
        Ux = Ux + hx * (0.5 * w * ln)[None, :]
        Uy = Uy + hy * (0.5 * w * ln)[None, :]
    N = Ux * nrm[:, 0:1] + Uy * nrm[:, 1:2]
    # a panel's own source seen from the water side: pi, half of its 2 pi outflow
    idx = np.arange(ln.size)
    N[idx, idx] += np.pi - (gx[idx, idx] * nrm[:, 0] + gy[idx, idx] * nrm[:, 1])
    return P, N


def _modes(mid, nrm):
    """Normal velocity of sway, heave and roll about (0, 0) (counter-clockwise) at the midpoints: [n, 3]."""
    x, y = mid[:, 0], mid[:, 1]
    return np.column_stack([nrm[:, 0], nrm[:, 1], x * nrm[:, 1] - y * nrm[:, 0]])


def section_coefficients(contours, omegas, h=0.05, rho=RHO, g=GRAV) -> dict:
    """2-D coefficients per metre of a section: added mass, damping [n,3,3], excitation [n,3] (direct and by
    Haskind), A_inf [3,3], for a wave travelling toward +x of unit amplitude."""
    pan = _panels(contours, h)
    _, _, mid, ln, nrm = pan
    modes = _modes(mid, nrm)
    wl = modes * ln[:, None]
    P, N = _influence(pan, None)
    phi = P @ np.linalg.solve(N, modes.astype(complex))
    a_inf = -rho * (wl.T @ phi).real
    out = {k: [] for k in ("added_mass", "damping", "excitation", "excitation_haskind")}
    for w in np.atleast_1d(omegas):
        nu = w * w / g
        P, N = _influence(pan, nu)
        phi0 = -1j * g / w * np.exp(nu * mid[:, 1] + 1j * nu * mid[:, 0])
        dphi0 = phi0[:, None] * np.column_stack([1j * nu * np.ones_like(ln), nu * np.ones_like(ln)])
        dn0 = dphi0[:, 0] * nrm[:, 0] + dphi0[:, 1] * nrm[:, 1]
        rhs = np.column_stack([modes.astype(complex), -dn0])
        sol = P @ np.linalg.solve(N, rhs)
        phi_r, phi_7 = sol[:, :3], sol[:, 3]
        f = wl.T @ phi_r                                                 # int phi_j n_i ds
        out["added_mass"].append(-rho * f.real)
        out["damping"].append(-w * rho * f.imag)
        out["excitation"].append(-1j * w * rho * (wl.T @ (phi0 + phi_7)))
        out["excitation_haskind"].append(-1j * w * rho * (wl.T @ phi0 - (phi_r * (dn0 * ln)[:, None]).sum(axis=0)))
    res = {k: np.array(v) for k, v in out.items()}
    res["added_mass_inf"] = a_inf
    res["panels"] = int(ln.size)
    return res


def strip_coefficients(sections, omegas, name="", h=0.05, rho=RHO, g=GRAV) -> HydroCoefficients:
    """The hull's coefficients: ``sections`` a list of (contours, length it stands for in m)."""
    omegas = np.asarray(omegas, float)
    tot = None
    panels = 0
    for contours, length in sections:
        c = section_coefficients(contours, omegas, h, rho, g)
        panels = max(panels, c["panels"])
        c = {k: v * length for k, v in c.items() if k != "panels"}
        tot = c if tot is None else {k: tot[k] + c[k] for k in tot}
    return HydroCoefficients(omegas, tot["added_mass"], tot["damping"], tot["excitation"], tot["added_mass_inf"],
                             source="strip", hull=name, roll_axis_m=0.0,
                             info={"method": "Frank close-fit sections, strip theory", "panel_m": h,
                                   "panels_per_section": panels, "sections": len(sections),
                                   "excitation_haskind": tot["excitation_haskind"]})
