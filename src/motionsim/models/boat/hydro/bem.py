"""Hydrodynamic coefficients from Capytaine (linear potential flow, boundary elements): the optional extra.

``pip install "motionsim[bem]"``.  A bottle hull's section (the polyline through its bottles' bottoms,
as the strip method's) is extruded over the length it stands for, centred on the origin, and meshed
with quadrilaterals of about ``PANEL_M`` over the sides, the bottom and the two flat ends; a lid on
the waterplane removes the irregular frequencies.  Axes as Capytaine's: x along the hull, y across it
(the boat's x), z up; beam seas toward +y; sway, heave and roll about the centre line at the waterline;
deep water.  The results are those of ``HydroCoefficients`` (the strip method's interface), cached on
disk by mesh, frequency grid, rho, g and Capytaine's version.
"""

from __future__ import annotations

import hashlib
import logging
import math
import os
from pathlib import Path

import numpy as np

from motionsim.core.errors import InputError

from .coefficients import HydroCoefficients

#: panel size (m): 0.2 m agrees with 0.07 m within 0.5 % in the periods and 4 % in the RAO peaks
PANEL_M = 0.2
#: the frequencies (rad/s) Capytaine solves at: dense over the boats' resonances (periods 1-3.5 s); the
#: infinite-frequency added mass is solved directly
OMEGAS = np.round(np.concatenate([[0.3, 0.8, 1.3], np.linspace(1.6, 6.4, 17), [7.2, 8.0]]), 6)
DOFS = ("Sway", "Heave", "Roll")


def _capytaine():
    """Capytaine, imported only when asked for; a missing extra is an input error (one line, exit 2)."""
    try:
        import capytaine
    except ImportError:
        raise InputError("hydrodynamics", "bem", "strip or none, or install the extra: pip install \"motionsim[bem]\" "
                                                 "(Capytaine)") from None
    return capytaine


def _refine(pts, h):
    """The polyline's points, collinear ones dropped, with each segment cut into pieces no longer than h."""
    keep = [pts[0]]
    for p, q in zip(pts[1:-1], pts[2:]):
        o = keep[-1]
        if abs((p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])) > 1e-12:
            keep.append(p)
    pts = keep + [pts[-1]]
    out = [tuple(pts[0])]
    for (y0, z0), (y1, z1) in zip(pts[:-1], pts[1:]):
        n = max(1, math.ceil(math.hypot(y1 - y0, z1 - z0) / h - 1e-9))
        out += [(y0 + (y1 - y0) * k / n, z0 + (z1 - z0) * k / n) for k in range(1, n + 1)]
    return out


def extruded_mesh(sections, h: float = PANEL_M):
    """(vertices [n,3], quadrilaterals [m,4]) of a one-station hull: each contour (waterline to waterline,
    left to right) extruded over the section's length, and the two ends as columns from each stretch of
    the bottom up to the waterline; normals out of the body."""
    if len(sections) != 1:
        raise InputError("hydrodynamics", "bem", "a hull of one half-section (a grid hull of several stations: strip or none)")
    contours, length = sections[0]
    verts, faces = [], []
    nx = max(1, math.ceil(length / h - 1e-9))
    xs = np.linspace(-length / 2, length / 2, nx + 1)
    for c in contours:
        full = _refine([tuple(p) for p in c], h)
        base, m = len(verts), len(full)
        for x in xs:
            verts += [(x, y, z) for y, z in full]
        for i in range(nx):
            for j in range(m - 1):
                a = base + i * m + j
                faces.append((a, a + 1, a + 1 + m, a + m))
        for (y0, z0), (y1, z1) in zip(full[:-1], full[1:]):
            if y1 - y0 <= 1e-12:
                continue
            nz = max(1, math.ceil(max(-z0, -z1) / h - 1e-9))
            for x, sign in ((-length / 2, -1), (length / 2, 1)):
                for k in range(nz):
                    s0, s1 = 1 - k / nz, 1 - (k + 1) / nz
                    a = len(verts)
                    verts += [(x, y0, z0 * s0), (x, y1, z1 * s0), (x, y1, z1 * s1), (x, y0, z0 * s1)]
                    q = (a, a + 1, a + 2, a + 3)
                    faces.append(q if sign > 0 else q[::-1])
    return np.array(verts, float), np.array(faces, int)


def _solve(cpt, mesh, omegas, rho, g, h):
    """A [n,3,3], B [n,3,3], F [n,3] and A_inf from Capytaine at each omega (in the order given)."""
    logging.getLogger("capytaine").setLevel(logging.ERROR)      # its notes would land on stdout (--json)
    lid = mesh.generate_lid(z=0.0, faces_max_radius=h / 2)
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(only=DOFS, rotation_center=(0, 0, 0)),
                            center_of_mass=(0, 0, 0), name="hull")
    solver = cpt.BEMSolver()
    n = len(omegas)
    a, b, f = np.zeros((n + 1, 3, 3)), np.zeros((n + 1, 3, 3)), np.zeros((n, 3), complex)
    for k, w in enumerate(list(omegas) + [np.inf]):
        common = dict(body=body, omega=float(w), water_depth=np.inf, rho=rho, g=g)
        for j, dof in enumerate(DOFS):
            r = solver.solve(cpt.RadiationProblem(radiating_dof=dof, **common), keep_details=False)
            for i, d2 in enumerate(DOFS):
                a[k, i, j] = r.added_masses[d2]
                b[k, i, j] = r.radiation_dampings[d2] if math.isfinite(w) else 0.0
        if math.isfinite(w):
            pb = cpt.DiffractionProblem(wave_direction=math.pi / 2, **common)
            dr = solver.solve(pb, keep_details=False)
            fk = cpt.bem.airy_waves.froude_krylov_force(pb)
            f[k] = [complex(dr.forces[d]) + complex(fk[d]) for d in DOFS]
        solver.engine.last_computed_matrices = None      # the engine keeps ~0.3 GB a frequency otherwise
        solver.engine.last_computed_inputs = None
    return a[:n], b[:n], f, a[n]


def _cache_file(verts, faces, omegas, rho, g, version) -> Path | None:
    root = os.environ.get("MOTIONSIM_CACHE")
    if not root:
        return None
    h = hashlib.sha256(np.round(verts, 9).tobytes() + faces.tobytes() + np.asarray(omegas, float).tobytes())
    h.update(repr((rho, g, version, 1)).encode())
    return Path(root) / "hydro" / f"bem-{h.hexdigest()[:20]}.npz"


_MEMO: dict = {}


def bem_for(name, sections, rho, g, omegas=OMEGAS, h: float = PANEL_M) -> HydroCoefficients:
    """Capytaine's coefficients of a one-station hull, from memory, the disk cache or solved (about 2-3 s a
    frequency at 0.2 m panels on 2 cores)."""
    cpt = _capytaine()
    verts, faces = extruded_mesh(sections, h)
    omegas = np.sort(np.asarray(omegas, float))
    path = _cache_file(verts, faces, omegas, rho, g, cpt.__version__)
    key = str(path) if path else repr((verts.tobytes(), omegas.tobytes(), rho, g))
    if key in _MEMO:
        return _MEMO[key]
    info = {"method": f"Capytaine {cpt.__version__}, boundary elements with a lid", "panel_m": h,
            "faces": int(faces.shape[0])}
    data = None
    if path is not None and path.exists():
        try:
            with np.load(path) as d:
                data = {k: d[k] for k in ("added_mass", "damping", "excitation", "added_mass_inf")}
            info["cached"] = True
        except (OSError, KeyError, ValueError):
            data = None
    if data is None:
        a, b, f, a_inf = _solve(cpt, cpt.Mesh(verts, faces, name=name or "hull"), omegas, rho, g, h)
        data = {"added_mass": a, "damping": b, "excitation": f, "added_mass_inf": a_inf}
        if path is not None:
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                tmp = path.with_suffix(f".{os.getpid()}.tmp.npz")
                np.savez(tmp, omega=omegas, **data)
                os.replace(tmp, path)
            except OSError:
                pass
    coef = HydroCoefficients(omegas, data["added_mass"], data["damping"], data["excitation"], data["added_mass_inf"],
                             "bem", name, 0.0, info)
    _MEMO[key] = coef
    return coef
