"""Boat heave, roll (and pitch) in waves: part 4's hull of "bottles" (BYTE 1978, listing 4).

Modules, each importing only those above it:
  physics       the compiled functions (water surface, immersion, forces, deriv, events, outputs)
  hulls         Hull, the presets, CSV hulls, grid hulls
  params        BoatParams and the listing's configuration (classic_params)
  seas          part 4's sea-state table, the dispersion relation, spectra, irregular seas
  hydrostatics  mass, inertia, equilibrium, natural periods: pack_info and BoatInfo
  analysis      periods, peaks and damping of a signal, the ISO 2631 W_f weighting
  model         BoatModel (MODEL), run and its summary
  response      rao: the response amplitude operator over the wave period
"""

from .analysis import damping_ratio_from_decay, fit_amplitude, msdv, observed_period, peaks, wf_sos
from .hulls import HULL_PRESETS, Hull, grid_hull, load_hull
from .hydrostatics import BoatInfo, pack_info
from .model import DEFAULT_DT, DEFAULT_METHOD, MODEL, BoatModel, attach, run, summarize
from .params import BoatParams, classic_params
from .physics import (
    AMP, BG, C_HEAVE, C_PITCH, C_ROLL1, C_ROLL2, COS_HEAD, DRAFT, GRAV, INERTIA_P, INERTIA_R, KB, LEN, MASS, N_P, N_TAB_COLS, NB,
    NW, PER, PHASE, PITCH_ON, SIN_HEAD, TWO_PI, TWO_PI_LISTING, TWO_PI_TRUE, X, YL, bottle_height, deriv, deriv_outputs,
    events, forces, immersion, immersion_in, outputs, surface, surface4, wave_phase,
)
from .response import RAO_HEIGHT_M, RAO_PERIODS, describe_rao, rao, rao_grid_text, rao_periods
from .seas import (
    SEAS, WINDS, depth_note, implied_depth, irregular_components, resolve_wave, sea_state, spectrum, wave_length, wave_table,
    wavenumber,
)

__all__ = [
    "AMP", "BG", "C_HEAVE", "C_PITCH", "C_ROLL1", "C_ROLL2", "COS_HEAD", "DEFAULT_DT", "DEFAULT_METHOD", "DRAFT", "GRAV",
    "HULL_PRESETS", "INERTIA_P", "INERTIA_R", "KB", "LEN", "MASS", "MODEL", "N_P", "N_TAB_COLS", "NB", "NW", "PER", "PHASE",
    "PITCH_ON", "RAO_HEIGHT_M", "RAO_PERIODS", "SEAS", "SIN_HEAD", "TWO_PI", "TWO_PI_LISTING", "TWO_PI_TRUE", "WINDS", "X", "YL",
    "BoatInfo", "BoatModel", "BoatParams", "Hull",
    "attach", "bottle_height", "classic_params", "damping_ratio_from_decay", "depth_note", "deriv", "deriv_outputs",
    "events", "fit_amplitude", "forces", "grid_hull", "immersion", "immersion_in", "implied_depth", "irregular_components",
    "describe_rao", "load_hull", "msdv", "observed_period", "outputs", "pack_info", "peaks", "rao", "rao_grid_text",
    "rao_periods", "resolve_wave", "run", "sea_state",
    "spectrum", "summarize", "surface", "surface4", "wave_length", "wave_phase", "wave_table", "wavenumber", "wf_sos",
]
