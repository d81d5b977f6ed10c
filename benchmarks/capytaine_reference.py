"""Reference hydrodynamic coefficients from Capytaine (linear potential flow, boundary elements).

Run in a separate environment (Capytaine 3.0.0 pins pandas < 3)::

    python3 -m venv /work/venv-bem && /work/venv-bem/bin/pip install capytaine==3.0.0
    /work/venv-bem/bin/python benchmarks/capytaine_reference.py [barge|seed ...]

Bodies: the 6 m x 2 m barge at 0.5 m draft, and the seed hull's half-section (part 4 figure 3)
extruded over 6 m, each meshed with ~0.2 m quadrilaterals (and a lid on the waterplane to
remove irregular frequencies).  Axes: x along the hull, y across it (motionsim's x), z up;
beam seas travel toward +y.  Degrees of freedom sway, heave, roll about the point on the
centre line at the waterline (0, 0, 0); deep water; rho 1025, g 9.8.  Complex amplitudes in
Capytaine's convention Re(X exp(-i omega t)), excitation per metre of wave amplitude, the wave
elevation at the origin being Re(exp(-i omega t)).

Writes tests/data/capytaine/<body>.json.  Capytaine's matrix engine keeps the last matrices; they
are dropped after each frequency so that memory stays flat.
"""

import json
import math
import sys
import time
from pathlib import Path

import numpy as np

import capytaine as cpt

RHO, G, LENGTH, PANEL = 1025.0, 9.8, 6.0, 0.2
PERIODS = [round(0.8 + 0.1 * i, 3) for i in range(33)] + [4.5, 5.0, 6.0, 8.0, 12.0]
DOFS = ("Sway", "Heave", "Roll")
OUT = Path(__file__).resolve().parent.parent / "tests" / "data" / "capytaine"
SEED = [(0.05, 0.50), (0.15, 0.49), (0.25, 0.47), (0.35, 0.45), (0.45, 0.42), (0.55, 0.39), (0.65, 0.36), (0.75, 0.31),
        (0.85, 0.27), (0.95, 0.22)]


def half_contour(name):
    """Half-section from the keel on the centre line to the waterline at the side: (y, z) points."""
    if name == "barge":
        return [(0.0, -0.5), (1.0, -0.5), (1.0, 0.0)]
    pts = [(0.0, -SEED[0][1])] + [(x, -d) for x, d in SEED] + [(1.0, -SEED[-1][1]), (1.0, 0.0)]
    return pts


def refine(pts, h):
    out = [pts[0]]
    for (y0, z0), (y1, z1) in zip(pts[:-1], pts[1:]):
        n = max(1, math.ceil(math.hypot(y1 - y0, z1 - z0) / h - 1e-9))
        out += [(y0 + (y1 - y0) * k / n, z0 + (z1 - z0) * k / n) for k in range(1, n + 1)]
    return out


def extruded_mesh(name, h=PANEL):
    """Quadrilaterals over the hull's sides and bottom (x from -L/2 to L/2) and its two flat ends."""
    half = refine(half_contour(name), h)
    full = [(-y, z) for y, z in reversed(half[1:])] + half           # waterline left -> keel -> waterline right
    nx = math.ceil(LENGTH / h)
    xs = np.linspace(-LENGTH / 2, LENGTH / 2, nx + 1)
    verts, faces = [], []
    for x in xs:
        verts += [(x, y, z) for y, z in full]
    m = len(full)
    for i in range(nx):
        for j in range(m - 1):
            a, b = i * m + j, i * m + j + 1
            faces.append((a, b, b + m, a + m))
    # ends: strips between the contour's points at equal depth on each side
    for x, sign in ((-LENGTH / 2, -1), (LENGTH / 2, 1)):
        for (y0, z0), (y1, z1) in zip(half[:-1], half[1:]):
            ny = max(1, math.ceil(2 * max(y0, y1) / h))
            base = len(verts)
            for k in range(ny + 1):
                f = -1 + 2 * k / ny
                verts += [(x, f * y0, z0), (x, f * y1, z1)]
            for k in range(ny):
                a = base + 2 * k
                q = (a, a + 2, a + 3, a + 1)
                faces.append(q if sign > 0 else q[::-1])
    return cpt.Mesh(np.array(verts, float), np.array(faces), name=name)


def main(names):
    OUT.mkdir(parents=True, exist_ok=True)
    solver = cpt.BEMSolver()
    for name in names:
        mesh = extruded_mesh(name)
        lid = mesh.generate_lid(z=0.0, faces_max_radius=PANEL / 2)
        body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid, dofs=cpt.rigid_body_dofs(only=DOFS, rotation_center=(0, 0, 0)),
                                center_of_mass=(0, 0, 0), name=name)
        rows = []
        t0 = time.time()
        for T in PERIODS:
            omega = 2 * math.pi / T
            common = dict(body=body, omega=omega, water_depth=np.inf, rho=RHO, g=G)
            A = np.zeros((3, 3))
            B = np.zeros((3, 3))
            for j, dof in enumerate(DOFS):
                r = solver.solve(cpt.RadiationProblem(radiating_dof=dof, **common), keep_details=False)
                for i, d2 in enumerate(DOFS):
                    A[i, j] = r.added_masses[d2]
                    B[i, j] = r.radiation_dampings[d2]
            pb = cpt.DiffractionProblem(wave_direction=math.pi / 2, **common)
            dr = solver.solve(pb, keep_details=False)
            fk = cpt.bem.airy_waves.froude_krylov_force(pb)
            exc = [complex(dr.forces[d]) + complex(fk[d]) for d in DOFS]
            rows.append({"period_s": T, "omega": omega, "added_mass": A.tolist(), "damping": B.tolist(),
                         "excitation_re": [e.real for e in exc], "excitation_im": [e.imag for e in exc],
                         "froude_krylov_re": [complex(fk[d]).real for d in DOFS],
                         "froude_krylov_im": [complex(fk[d]).imag for d in DOFS]})
            solver.engine.last_computed_matrices = None      # the engine's cache: ~0.3 GB a frequency otherwise
            solver.engine.last_computed_inputs = None
            print(f"{name} T={T:g} s  A33={A[1, 1]:.1f} B33={B[1, 1]:.1f} |F3|={abs(exc[1]):.0f}", flush=True)
        data = {"body": name, "capytaine_version": cpt.__version__, "panel_size_m": PANEL, "faces": int(mesh.nb_faces),
                "lid_faces": int(lid.nb_faces), "length_m": LENGTH, "half_section_yz": half_contour(name),
                "rho_kgm3": RHO, "g_mps2": G, "water_depth": "deep", "dofs": list(DOFS), "rotation_center": [0, 0, 0],
                "wave_direction_rad": math.pi / 2, "convention": "Re(X exp(-i omega t)); excitation per m of wave amplitude",
                "seconds": round(time.time() - t0, 1), "rows": rows}
        (OUT / f"{name}.json").write_text(json.dumps(data, indent=1))


if __name__ == "__main__":
    main(sys.argv[1:] or ["barge", "seed"])
