"""Words for what a user reads: labels of parameters, key figures and columns, and figures rounded.

A parameter's label is its ``label`` metadata (see :func:`motionsim.core.params.param`), else its
name in words: the unit suffix dropped, the underscores spaces, the abbreviations of ``WORDS``
spelt out, the first letter capital, and the unit after it: ``dry_mass_kg`` -> "Dry mass (kg)".
A key figure's name carries its unit as a suffix (``max_speed_mps`` -> "Max speed (m/s)"); a
trajectory column's unit comes with the result. The CLI, the web and the plots all label through
here, so a name reads the same everywhere.

:func:`tidy` rounds a figure to what it means before it is shown: 12 significant digits (a sum's
last-bit noise, 3.299999999999997, is 3.3) and magnitudes under ``ZERO`` are zero (a vertical
flight's range, 4.96e-14 m, is 0 m). Every quantity here is SI, and nothing these models compute
is meaningful below a nanometre, a nanosecond or a nano-anything.
"""

from __future__ import annotations

import math

import numpy as np

#: below this magnitude a shown figure is zero (SI units)
ZERO = 1e-9

#: unit suffixes of names and the unit each stands for, longest first (``_kgm2`` before ``_m``)
SUFFIX_UNITS = (
    ("_kg_per_ns", "kg/(N s)"), ("_kg_m2", "kg m^2"), ("_radps2", "rad/s^2"), ("_kgm3", "kg/m^3"),
    ("_kgm2", "kg m^2"), ("_kgpm", "kg/m"), ("_nspm", "N s/m"),
    ("_radps", "rad/s"), ("_degps", "deg/s"), ("_mps2", "m/s^2"), ("_npm", "N/m"), ("_nms", "N m s"),
    ("_mps", "m/s"), ("_m2", "m^2"), ("_m3", "m^3"), ("_kg", "kg"), ("_deg", "deg"), ("_rad", "rad"),
    ("_hz", "Hz"), ("_pa", "Pa"), ("_ns", "N s"), ("_m", "m"), ("_s", "s"), ("_n", "N"), ("_k", "K"),
    ("_w", "W"), ("_g", "g"), ("_pct", "%"), ("_cal", "cal"),
)

#: words spelt out (or capitalised) in labels made from names
WORDS = {
    "accel": "acceleration", "rms": "r.m.s.", "cg": "CG", "cd": "Cd", "cm": "Cm", "cp": "CP", "iso": "ISO", "dt": "step",
    "hs": "Hs", "tp": "Tp", "rao": "RAO", "gm": "GM", "kb": "KB", "bm": "BM", "min": "min", "max": "max",
    "vs": "vertical speed", "hspeed": "horizontal speed", "vspeed": "vertical speed", "zeta": "damping ratio",
    "abm4": "ABM4", "rk4": "RK4", "pc2": "PC2", "ap": "autopilot", "lat": "lateral", "alt": "altitude",
    "pos": "position", "vel": "velocity", "num": "number", "avg": "mean", "std": "standard deviation",
    "wk": "Wk", "theta": "θ", "omega": "ω", "alpha": "α", "gama": "γ", "phi": "φ",
    "vdv": "VDV", "id": "id", "ok": "ok", "nan": "NaN", "hud": "HUD", "tui": "TUI",
}

_PRETTY_UNITS = (("^2", "²"), ("^3", "³"), ("^-1", "⁻¹"))


def split_unit(name: str) -> tuple[str, str]:
    """(name without its unit suffix, the unit it stands for); ("name", "") without one."""
    for suffix, unit in SUFFIX_UNITS:
        if name.endswith(suffix) and len(name) > len(suffix):
            return name[: -len(suffix)], unit
    return name, ""


#: whole names said in words
PHRASES = {"t_end": "run length", "t": "time", "x0": "start x", "z0": "start height", "v0": "start speed",
           "margin_launch": "stability margin at launch", "margin_rod": "stability margin at rod exit",
           "margin_min": "least stability margin in flight", "cd_mach03": "Cd at Mach 0.3",
           "cn_alpha": "normal force slope CNα", "cd_off": "Cd (motor off)", "cd_on": "Cd (motor burning)",
           "cd_friction": "Cd of skin friction", "cd_pressure": "Cd of pressure", "cd_base": "Cd of the base"}


def words(stem: str) -> str:
    """``max_body_accel`` -> "Max body acceleration": WORDS spelt out, the first letter capital."""
    if stem in PHRASES:
        stem = PHRASES[stem]
    parts = [WORDS.get(w.lower(), w) for w in stem.replace("-", "_").split("_") if w]
    text = " ".join(parts)
    return text[:1].upper() + text[1:] if text else text


def pretty_unit(unit: str) -> str:
    for a, b in _PRETTY_UNITS:
        unit = unit.replace(a, b)
    return unit


def with_unit(text: str, unit: str) -> str:
    return f"{text} ({pretty_unit(unit)})" if unit else text


def param_label(f) -> str:
    """A Params field's label: its ``label`` metadata, else its name in words, with its unit."""
    meta = f.metadata
    unit = meta.get("unit", "")
    text = meta.get("label") or words(split_unit(f.name)[0])
    return with_unit(text, unit)


def figure_label(key: str) -> str:
    """A key figure's label from its name: ``apogee_time_s`` -> "Apogee time (s)"."""
    stem, unit = split_unit(key)
    return with_unit(words(stem), unit)


def column_label(name: str, unit: str = "") -> str:
    """A trajectory column's label: its name (a symbol such as ``vz`` stays one) and its unit."""
    stem, suffix_unit = split_unit(name)
    text = stem if len(stem) <= 3 and "_" not in stem else words(stem)
    return with_unit(text, unit or suffix_unit)


def tidy(v: float) -> float:
    """A figure as it is shown: 12 significant digits, and zero below ``ZERO`` (never -0.0)."""
    if not math.isfinite(v):
        return v
    if abs(v) < ZERO:
        return 0.0
    return float(f"{v:.12g}")


def tidy_array(a: np.ndarray) -> np.ndarray:
    """:func:`tidy` for a float array, element by element (non-finite values kept)."""
    a = np.asarray(a, dtype=float)
    out = a.copy()
    mag = np.abs(a)
    ok = np.isfinite(a) & (mag >= ZERO)
    out[np.isfinite(a) & (mag < ZERO)] = 0.0
    if ok.any():
        scale = 10.0 ** (11 - np.floor(np.log10(mag[ok])))
        out[ok] = np.round(a[ok] * scale) / scale
    return out
