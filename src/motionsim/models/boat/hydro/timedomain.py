"""The hydrodynamic coefficients packed for the compiled physics: A_inf, the memory systems, the wave force."""

from __future__ import annotations

import numpy as np

from ....core.errors import SimulationError

from ..physics import (
    AINF_H, AINF_R, C_H, C_R, DH_C, DH_S, DR_C, DR_S, HYD_ON, KB, LEN, N_RAD, NB, NW, PER, Q_H, Q_R, TWO_PI, W0_H,
    W0_R, X,
)
from .coefficients import HydroCoefficients
from .statespace import RadiationFit, fit_radiation

#: the memory is fitted up to this frequency (rad/s; periods from 0.79 s): the fit stays smooth above it
FIT_OMEGA_MAX = 8.0


_FITS: dict = {}


def radiation_fits(coef: HydroCoefficients) -> tuple[RadiationFit, RadiationFit]:
    """The heave and roll memory systems fitted to the coefficients (about the CG; kept for the process)."""
    key = (coef.hull, coef.roll_axis_m, coef.damping.tobytes(), coef.added_mass.tobytes())
    if key not in _FITS:
        _FITS[key] = _fit(coef)
    return _FITS[key]


def _fit(coef: HydroCoefficients) -> tuple[RadiationFit, RadiationFit]:
    sel = coef.omega <= FIT_OMEGA_MAX
    fits = []
    for d in (1, 2):
        b = np.maximum(coef.damping[sel, d, d], 0.0)
        try:
            fits.append(fit_radiation(coef.omega[sel], b, coef.added_mass[sel, d, d], coef.added_mass_inf[d, d], N_RAD))
        except np.linalg.LinAlgError as exc:
            raise SimulationError(f"boat: the radiation memory of hull {coef.hull} cannot be fitted ({exc}): "
                                  "try --hydrodynamics none (the bottles alone)") from None
    return fits[0], fits[1]


def pack_hydro(p: np.ndarray, tab: np.ndarray, coef: HydroCoefficients, beam_seas: bool) -> dict:
    """Fill ``p`` (A_inf, memory) and the wave rows of ``tab`` (the wave force beyond the bottles', beam seas only:
    the coefficients are for waves across the hull; other headings keep the bottles' wave force)."""
    fh, fr = radiation_fits(coef)
    p[HYD_ON] = 1.0
    p[AINF_H] = coef.added_mass_inf[1, 1]
    p[AINF_R] = coef.added_mass_inf[2, 2]
    p[W0_H], p[W0_R] = fh.w0, fr.w0
    p[Q_H:Q_H + N_RAD], p[C_H:C_H + N_RAD] = fh.q, fh.c
    p[Q_R:Q_R + N_RAD], p[C_R:C_R + N_RAD] = fr.q, fr.c
    nb, nw = int(p[NB]), int(p[NW])
    if beam_seas:
        xb, kb = tab[:nb, X], tab[:nb, KB]
        for c in range(nb, nb + nw):
            k = p[TWO_PI] / tab[c, LEN]
            _, _, f = coef.at(p[TWO_PI] / tab[c, PER])
            # the coefficients' wave runs toward +x, the model's toward -x: heave alike, roll reversed
            f3, f4 = f[1], -f[2]
            tab[c, DH_S] = f3.real - np.sum(kb * np.cos(k * xb))
            tab[c, DH_C] = -f3.imag - np.sum(kb * np.sin(k * xb))
            tab[c, DR_S] = f4.real - np.sum(kb * xb * np.cos(k * xb))
            tab[c, DR_C] = -f4.imag - np.sum(kb * xb * np.sin(k * xb))
    om = coef.omega[coef.omega <= FIT_OMEGA_MAX]
    err = []
    for fit, d in ((fh, 1), (fr, 2)):
        b = coef.damping[coef.omega <= FIT_OMEGA_MAX, d, d]
        err.append(float(np.max(np.abs(fit.damping(om) - b)) / max(np.max(b), 1e-12)))
    fastest = max(float(np.max(np.abs(np.roots(np.concatenate([[1.0], f.q[::-1]]))))) * f.w0 for f in (fh, fr))
    return {"memory_states": 2 * N_RAD, "fastest_memory_radps": fastest, "memory_fit_error_heave": err[0], "memory_fit_error_roll": err[1],
            "beam_seas_excitation": bool(beam_seas), "fit_omega_max": FIT_OMEGA_MAX}
