"""Hydrostatics: the hull's bottles packed for the physics, mass, inertia, equilibrium, natural periods."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...core.errors import InputError
from ...core.model import Packed
from .hulls import Hull, _spacing, grid_hull, load_hull
from .params import BoatParams
from .physics import (
    C_HEAVE, C_PITCH, C_ROLL1, C_ROLL2, COS_HEAD, DRAFT, GRAV, INERTIA_P, INERTIA_R, KB, MASS, N_P, NB, NW, PITCH_ON,
    SIN_HEAD, TWO_PI, TWO_PI_TRUE, BG, N_RAD, N_TAB_COLS, X, YL, forces,
)
from .seas import resolve_wave, wave_table


@dataclass
class BoatInfo:
    """What pack() worked out: hydrostatics, wave, notes (for summaries, warnings and reports)."""

    hull: Hull
    mass: float
    inertia_r: float
    inertia_p: float
    z_eq: float
    k_heave: float
    k_roll: float
    k_pitch: float
    heave_period: float
    roll_period: float
    pitch_period: float | None
    wave: dict
    damping: dict
    notes: list
    r_eq: float = 0.0
    kg: float = 0.0          # height of the CG above the keel (m)
    kb: float = 0.0          # height of the centre of buoyancy above the keel (m)
    bm: float = 0.0          # metacentric radius: waterplane's second moment / displaced volume (m)
    gm: float = 0.0          # metacentric height KB + BM - KG (m; < 0: unstable upright)
    hydro: object = None     # the hydrodynamic coefficients and their figures (None: the bottle model)


def _equilibrium_z(draft, kb, weight) -> float:
    """Heave z where sum kb max(draft - z, 0) = weight (monotone: bisection to round-off)."""
    lo, hi = float(np.min(draft)) - 1.0 - weight / kb.sum(), float(np.max(draft))
    f = lambda z: float(np.sum(kb * np.maximum(draft - z, 0.0))) - weight
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) > 0:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-15:
            break
    return 0.5 * (lo + hi)


def _equilibrium_heeled(bott, weight, z0, bg=0.0):
    """(z, r) where buoyancy balances the weight and the moment about the CG vanishes (calm water; Newton)."""
    p = np.zeros(N_P)
    p[NB] = bott.shape[0]
    p[NW] = 0
    p[TWO_PI] = TWO_PI_TRUE
    p[COS_HEAD] = 1.0
    tab = np.ascontiguousarray(bott, dtype=float)
    span = float(np.max(np.abs(bott[:, X])))

    def res(z, r):
        f, g, _, _, _, _ = forces(0.0, np.array([z, r, 0.0, 0.0, 0.0, 0.0]), p, tab)
        return np.array([(f - weight) / weight, (g + f * bg * math.sin(r)) / (weight * span)])

    z, r = z0, 0.0
    for _ in range(100):
        f0 = res(z, r)
        if np.max(np.abs(f0)) < 1e-14:
            break
        h = 1e-7
        J = np.column_stack([(res(z + h, r) - res(z - h, r)) / (2 * h), (res(z, r + h) - res(z, r - h)) / (2 * h)])
        try:
            dz, dr = np.linalg.solve(J, -f0)
        except np.linalg.LinAlgError:
            break
        lim = 0.2
        scale = min(1.0, lim / max(abs(dz), abs(dr), 1e-300))
        z += scale * dz
        r += scale * dr
    if not (np.max(np.abs(res(z, r))) < 1e-9 and abs(r) < math.radians(60)):
        return None
    return float(z), float(r)


def _coupled_periods(bott, z, r, mass, inertia, bg=0.0):
    """Periods (heave-like, roll-like) of the heave-roll system linearised at (z, r) in calm water."""
    p = np.zeros(N_P)
    p[NB] = bott.shape[0]
    p[TWO_PI] = TWO_PI_TRUE
    p[COS_HEAD] = 1.0
    tab = np.ascontiguousarray(bott, dtype=float)

    def fg(zz, rr):
        f, g, _, _, _, _ = forces(0.0, np.array([zz, rr, 0.0, 0.0, 0.0, 0.0]), p, tab)
        return np.array([f, g + f * bg * math.sin(rr)])

    h = 1e-7
    K = -np.column_stack([(fg(z + h, r) - fg(z - h, r)) / (2 * h), (fg(z, r + h) - fg(z, r - h)) / (2 * h)])
    s = np.diag([1 / math.sqrt(mass), 1 / math.sqrt(inertia)])
    w2, vec = np.linalg.eigh(s @ (0.5 * (K + K.T)) @ s)
    periods = [2 * math.pi / math.sqrt(v) if v > 0 else math.inf for v in w2]
    heave_first = abs(vec[0, 0]) >= abs(vec[0, 1])
    return (periods[0], periods[1]) if heave_first else (periods[1], periods[0])


def _hull_areas(prm: BoatParams) -> tuple[Hull, np.ndarray, np.ndarray]:
    """The hull (a grid if asked for), each bottle's area and its longitudinal position."""
    hull = load_hull(prm.hull)
    if prm.grid_length_m is not None:
        hull = grid_hull(hull, prm.grid_length_m, prm.grid_stations, prm.grid_taper)
    n = hull.x.size
    if prm.bottle_area_m2 is not None:
        area = np.full(n, prm.bottle_area_m2)
    elif hull.area is not None:
        area = np.asarray(hull.area, float)
    else:
        seg = prm.section_length_m if not hull.is_grid else prm.grid_length_m / prm.grid_stations
        area = np.full(n, _spacing(hull.x) * seg)
    yl = hull.yl if hull.yl is not None else np.zeros(n)
    return hull, area, yl


def _bottle_rows(prm: BoatParams, hull: Hull, area, yl, num):
    """The bottle rows of ``tab`` and the sums of the displaced mass and the moments of inertia, in
    the listing's order: for each bottle J, right (+x) then left (-x)."""
    rows = []
    mass_disp = 0.0
    inertia = 0.0
    inertia_p = 0.0
    off = prm.cg_offset_m
    rho, g = num(prm.rho_kgm3), num(prm.gravity_mps2)
    for j in range(hull.x.size):
        xj, dj = num(hull.x[j]), num(hull.draft[j])
        kb = num(area[j]) * rho * g                    # B = "bottle area" * density * 9.8 (line 200)
        m1 = kb / g * dj                               # M1 = B / 9.8 * Y(J)       (line 214)
        mass_disp = mass_disp + m1 * 2                 # M = M + M1 * 2            (line 216)
        if prm.inertia_rule == "listing":
            inertia = inertia + m1 * xj * 2            # I = I + M1 * X(J) * 2     (line 218, as printed)
        elif off == 0.0:
            inertia = inertia + m1 * hull.x[j] * hull.x[j] * 2
        else:                                          # about the CG
            inertia = inertia + m1 * ((hull.x[j] - off) ** 2 + (hull.x[j] + off) ** 2)
        inertia_p = inertia_p + m1 * yl[j] * yl[j] * 2
        for side in (1.0, -1.0):
            # x is measured from the CG (the listing: from the centre line, CG on it)
            rows.append((side * hull.x[j] - off, yl[j], hull.draft[j], kb, 0.0))
    return np.array(rows), mass_disp, inertia, inertia_p


def _mass_inertia(prm: BoatParams, hull: Hull, bott, mass_disp, inertia, inertia_p):
    """(mass, roll inertia, pitch inertia, pitch on) from the sums and the options; refuses a hull
    that cannot roll, pitch or float."""
    mass = mass_disp if prm.mass_kg is None else float(prm.mass_kg)
    if prm.mass_kg is not None:
        inertia *= mass / mass_disp
        inertia_p *= mass / mass_disp
    if prm.radius_of_gyration_m is not None:
        inertia = mass * prm.radius_of_gyration_m ** 2
    if inertia <= 0:
        raise InputError("hull", prm.hull, "bottles away from the centre line (the roll inertia is zero)")
    pitch_on = hull.is_grid
    if pitch_on and inertia_p <= 0:
        raise InputError("hull", prm.hull, "a grid with bottles along the hull")
    kb_all = bott[:, KB]
    if kb_all.sum() * (bott[:, DRAFT].max() + 1.0) < mass * prm.gravity_mps2:
        raise InputError("mass_kg", prm.mass_kg, "a mass the hull can float")
    return mass, inertia, inertia_p, pitch_on


def _equilibrium(prm: BoatParams, bott, mass, notes: list, bg=0.0) -> tuple[float, float]:
    """(z, heel) at rest in calm water."""
    off = prm.cg_offset_m
    z_eq = 0.0 if prm.mass_kg is None else _equilibrium_z(bott[:, DRAFT], bott[:, KB], mass * prm.gravity_mps2)
    r_eq = 0.0
    if off != 0.0:
        eq = _equilibrium_heeled(bott, mass * prm.gravity_mps2, z_eq, bg)
        if eq is None:
            raise InputError("cg_offset_m", off, "a CG position the hull floats with (no equilibrium within 60 deg of heel)")
        z_eq, r_eq = eq
        notes.append(f"note: the CG {off:+g} m off the centre line heels the boat {math.degrees(r_eq):+.3g} deg at rest")
    return z_eq, r_eq


def _metacentre(prm: BoatParams, hull: Hull, area, bott, mass) -> tuple[float, float, float, float]:
    """(KG, KB, BM, BG): heights above the keel of the CG and of the centre of buoyancy, the metacentric
    radius (rho g sum A x^2 over the weight: the bottles' roll stiffness per unit weight) and KG - KB."""
    kb = hull.kb(area)
    kg = prm.kg_m if prm.kg_m is not None else (hull.kg_m if hull.kg_m is not None else kb)
    bm = float(np.sum(bott[:, KB] * bott[:, X] ** 2)) / (mass * prm.gravity_mps2)
    bg = kg - kb
    if abs(bg) < 1e-9:             # G at B (the listing's assumption): no lever at all
        bg = 0.0
    return kg, kb, bm, bg


def _stiffness(bott, z_eq, r_eq, weight=0.0, bg=0.0) -> tuple[float, float, float]:
    """Hydrostatic stiffness in heave, roll and pitch of the bottles wet at rest, less the weight's
    lever ``W BG`` when the CG sits above the centre of buoyancy (roll stiffness W GM)."""
    kb_all = bott[:, KB]
    d_eq = bott[:, DRAFT] - z_eq - math.sin(r_eq) * bott[:, X]
    wet = d_eq > 0
    k_heave = float(np.sum(kb_all[wet]))
    k_roll = float(np.sum(kb_all[wet] * bott[wet, X] ** 2)) * math.cos(r_eq)
    k_pitch = float(np.sum(kb_all[wet] * bott[wet, YL] ** 2))
    if bg != 0.0:
        k_roll -= weight * bg * math.cos(r_eq)
        k_pitch -= weight * bg
    return k_heave, k_roll, k_pitch


def _natural_periods(prm: BoatParams, bott, z_eq, r_eq, mass, i_phys, inertia_p, ks, pitch_on, notes: list, bg=0.0):
    """Natural periods (heave, roll, pitch or None), coupled when the boat floats heeled."""
    k_heave, k_roll, k_pitch = ks
    off = prm.cg_offset_m
    if prm.inertia_rule == "listing":
        notes.append("note: the moment of inertia is summed as listing 4 prints it (I = sum 2 m x, line 218): "
                     "the physical value is sum(2 m x^2); `motionsim boat` uses that")
    heave_period = 2 * math.pi * math.sqrt(mass / k_heave)
    roll_period = 2 * math.pi * math.sqrt(i_phys / k_roll) if k_roll > 0 else math.inf
    if off != 0.0:
        # heeled: heave and roll are coupled; periods of the linearised 2 x 2 system at rest
        heave_period, roll_period = _coupled_periods(bott, z_eq, r_eq, mass, i_phys, bg)
        notes.append("note: heeled at rest, heave and roll are coupled: the natural periods are those of the "
                     "linearised coupled system")
    pitch_period = 2 * math.pi * math.sqrt(inertia_p / k_pitch) if pitch_on and k_pitch > 0 else None
    return heave_period, roll_period, pitch_period


def _damping(prm: BoatParams, ks, mass, i_phys, inertia_p, pitch_on):
    """Damping coefficients (heave, roll linear, roll quadratic, pitch) and their summary."""
    k_heave, k_roll, k_pitch = ks
    c_heave = 2 * prm.heave_zeta * math.sqrt(k_heave * mass)
    c_r1 = 2 * prm.roll_zeta * math.sqrt(max(k_roll, 0.0) * i_phys) if prm.roll_damping != "none" else 0.0
    c_r2 = prm.roll_quad * i_phys if prm.roll_damping == "quadratic" else 0.0
    c_p = 2 * prm.pitch_zeta * math.sqrt(max(k_pitch, 0.0) * inertia_p) if pitch_on else 0.0
    damping = {"heave_zeta": prm.heave_zeta, "roll": prm.roll_damping,
               "roll_zeta": prm.roll_zeta if prm.roll_damping != "none" else 0.0,
               "roll_quad_per_rad": prm.roll_quad if prm.roll_damping == "quadratic" else 0.0}
    if pitch_on:
        damping["pitch_zeta"] = prm.pitch_zeta
    return (c_heave, c_r1, c_r2, c_p), damping


def _param_array(prm: BoatParams, nb, nw, mass, inertia, inertia_p, pitch_on, coefs, bg=0.0) -> np.ndarray:
    """The parameter array ``p`` of the physics."""
    c_heave, c_r1, c_r2, c_p = coefs
    hd = math.radians(prm.heading_deg)
    p = np.zeros(N_P)
    p[NB] = nb
    p[NW] = nw
    p[MASS] = mass
    p[INERTIA_R] = inertia
    p[INERTIA_P] = inertia_p if pitch_on else 1.0
    p[GRAV] = prm.gravity_mps2
    p[TWO_PI] = prm.two_pi
    p[C_HEAVE] = c_heave
    p[C_ROLL1] = c_r1
    p[C_ROLL2] = c_r2
    p[C_PITCH] = c_p
    p[PITCH_ON] = 1.0 if pitch_on else 0.0
    p[COS_HEAD] = 1.0 if prm.heading_deg == 0 else math.cos(hd)
    p[SIN_HEAD] = 0.0 if prm.heading_deg == 0 else math.sin(hd)
    p[BG] = bg
    return p


def _hydro(prm: BoatParams, hull: Hull, area, yl, z_eq, kg, mass, inertia, ks, notes: list):
    """The coefficients (strip method or Capytaine; roll about the CG) and figures, or None (the bottle model)."""
    if prm.hydrodynamics == "none":
        return None
    if prm.axis != "roll":
        notes.append("note: hydrodynamics for longitudinal sections (axis pitch) are not modelled: the bottle model")
        return None
    from .hydro.build import figures, hull_sections, strip_for, usable

    draft = hull.draft - z_eq
    sections = hull_sections(hull.x, yl, draft, area)
    if prm.hydrodynamics == "bem":
        from .hydro.bem import bem_for

        coef = bem_for(hull.name, sections, prm.rho_kgm3, prm.gravity_mps2)
    else:
        coef = strip_for(hull.name, sections, prm.rho_kgm3, prm.gravity_mps2)
    if coef.source == "strip" and not usable(coef):
        notes.append(f"note: the strip method gives negative radiation damping for the {hull.name} hull's sections "
                     "(irregular frequencies of the close-fit method): the bottle model alone")
        return None
    coef = coef.about(kg - float(np.max(hull.draft)))
    figs = figures(coef, mass, inertia, ks[0], ks[1])
    if any(z is not None and z <= 0 for z in (figs["damping_ratio_heave"], figs["damping_ratio_roll"])):
        notes.append(f"note: the strip method gives negative radiation damping for the {hull.name} hull's sections "
                     "at its natural period (a multi-hull's gap resonance): the bottle model alone")
        return None
    return {"coefficients": coef, **figs}


def _resonance_notes(prm: BoatParams, wave: dict, periods, notes: list, hydro=None) -> None:
    """The seed's warning about resonance, made real: a regular wave within 15 % of a natural period (with
    added mass when the hydrodynamics are modelled)."""
    heave_period, roll_period, pitch_period = periods
    if hydro is not None:
        heave_period = hydro["natural_heave_period_s"] or math.inf
        roll_period = hydro["natural_roll_period_s"] or math.inf
    if prm.spectrum == "none" and wave["height_m"] > 0:
        for name, tn in (("heave", heave_period), (prm.axis, roll_period), ("pitch", pitch_period)):
            if tn and math.isfinite(tn) and abs(wave["period_s"] / tn - 1) < 0.15:
                undamped = (hydro is None and ((name == "heave" and prm.heave_zeta == 0)
                                               or (name == prm.axis and prm.roll_damping == "none")))
                notes.append(f"warning: the wave period {wave['period_s']:g} s is within 15 % of the {name} natural period "
                             f"{tn:.3g} s (resonance" + (": without damping the boat will leap out of the water, as the "
                                                          "seed warns)" if undamped else ")"))


def pack_info(prm: BoatParams, arithmetic=None) -> tuple[Packed, BoatInfo]:
    """The packed arrays and the hydrostatics.  ``arithmetic`` (core.arithmetic): the listing's
    sums of mass and inertia computed in that machine's numbers, as the run will be."""
    num = float if arithmetic is None else arithmetic.number
    hull, area, yl = _hull_areas(prm)
    bott, mass_disp, inertia, inertia_p = _bottle_rows(prm, hull, area, yl, num)
    mass, inertia, inertia_p, pitch_on = _mass_inertia(prm, hull, bott, mass_disp, inertia, inertia_p)
    notes = []
    kg, kb, bm, bg = _metacentre(prm, hull, area, bott, mass)
    z_eq, r_eq = _equilibrium(prm, bott, mass, notes, bg)
    ks = _stiffness(bott, z_eq, r_eq, mass * prm.gravity_mps2, bg)
    if kb + bm - kg < 0:
        notes.append(f"warning: GM = KB + BM - KG = {kb + bm - kg:.3g} m < 0: the boat is unstable upright "
                     f"(CG {kg:g} m above the keel, metacentre {kb + bm:.3g} m): it lolls to one side or capsizes")
    periods = _natural_periods(prm, bott, z_eq, r_eq, mass, inertia, inertia_p, ks, pitch_on, notes, bg)
    wave, wnotes = resolve_wave(prm)
    notes += wnotes
    comps, wave = wave_table(prm, wave)
    tab = np.vstack([bott, comps]).astype(float)
    tab = np.hstack([tab, np.zeros((tab.shape[0], N_TAB_COLS - tab.shape[1]))])
    coefs, damping = _damping(prm, ks, mass, inertia, inertia_p, pitch_on)
    p = _param_array(prm, bott.shape[0], comps.shape[0], mass, inertia, inertia_p, pitch_on, coefs, bg)
    y0 = np.zeros(6 + 2 * N_RAD)
    y0[:3] = (z_eq + prm.z0_m, r_eq + math.radians(prm.roll0_deg), math.radians(prm.pitch0_deg) if pitch_on else 0.0)
    hydro = _hydro(prm, hull, area, yl, z_eq, kg, mass, inertia, ks, notes)
    if hydro is not None:
        from .hydro.timedomain import pack_hydro

        hydro["memory"] = pack_hydro(p, tab, hydro["coefficients"], prm.heading_deg == 0)
    _resonance_notes(prm, wave, periods, notes, hydro)
    info = BoatInfo(hull, mass, inertia, inertia_p, z_eq, *ks, *periods, wave, damping, notes, r_eq, kg, kb, bm, kb + bm - kg,
                    hydro)
    return Packed(p=p, tab=tab, y0=y0, t1=prm.t_end_s, notes=notes), info
