"""Waves: part 4's table of sea states, the dispersion relation, spectra and irregular seas."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ...core.errors import InputError
from .physics import AMP

if TYPE_CHECKING:
    from .params import BoatParams

SEAS = ("river", "lake", "inlet", "bay", "open-sea")
WINDS = (2.0, 5.0, 10.0, 20.0)


def sea_state(water: str, wind_mps: float) -> dict:
    """Part 4 table 1: period (s), length (m) and height (m) of waves by wind and body of water."""
    from ...data import read_csv

    for r in read_csv("waves.csv"):
        if r["water"] == water and float(r["wind_mps"]) == float(wind_mps):
            return {"period_s": float(r["period_s"]), "length_m": float(r["length_m"]), "height_m": float(r["height_m"])}
    if water not in SEAS:
        raise InputError("sea", water, "one of " + ", ".join(SEAS))
    raise InputError("wind_mps", wind_mps, "one of " + ", ".join(f"{w:g}" for w in WINDS) + " m/s (the table's winds)")


def wavenumber(period_s: float, depth_m: float | None, g: float = 9.8) -> float:
    """k (rad/m) from the dispersion relation omega^2 = g k tanh(k h) (deep water if depth is None)."""
    om = 2.0 * math.pi / period_s
    k0 = om * om / g
    if depth_m is None or depth_m * k0 > 20:
        return k0
    k = max(k0, om / math.sqrt(g * depth_m))
    for _ in range(100):
        th = math.tanh(k * depth_m)
        fk = g * k * th - om * om
        dfk = g * th + g * k * depth_m * (1 - th * th)
        dk = fk / dfk
        k -= dk
        if abs(dk) < 1e-15 * k:
            break
    return k


def wave_length(period_s: float, depth_m: float | None = None, g: float = 9.8) -> float:
    """Wave length (m) of a wave of this period (deep water if depth is None)."""
    return 2.0 * math.pi / wavenumber(period_s, depth_m, g)


def implied_depth(period_s: float, length_m: float, g: float = 9.8) -> float | None:
    """Water depth for which a wave of this period has this length (None: longer than deep water allows)."""
    k = 2.0 * math.pi / length_m
    om = 2.0 * math.pi / period_s
    ratio = om * om / (g * k)
    if ratio >= 1.0:
        return None
    return math.atanh(ratio) / k


def depth_note(period_s: float, length_m: float, g: float = 9.8) -> str:
    """The note on a table wave whose length is not deep-water consistent: the depth it implies."""
    deep = g * period_s ** 2 / (2 * math.pi)
    h = implied_depth(period_s, length_m, g)
    if h is None:
        return (f"note: the table's wave (period {period_s:g} s, length {length_m:g} m) is longer than any water depth "
                f"allows (deep water gives {deep:.3g} m at {period_s:g} s); it is used as given")
    return (f"note: the table's wave (period {period_s:g} s, length {length_m:g} m) is not deep-water consistent "
            f"(deep water gives {deep:.3g} m at {period_s:g} s): it implies a water depth of {h:.3g} m "
            f"(give depth_m to derive the length from period and depth instead)")


def spectrum(omega, hs_m: float, tp_s: float, kind: str = "pm", gamma: float = 3.3):
    """Wave spectrum S(omega) (m^2 s/rad): Pierson-Moskowitz (Hs, Tp form) or JONSWAP."""
    om = np.asarray(omega, float)
    wp = 2 * math.pi / tp_s
    s = 5.0 / 16.0 * hs_m ** 2 * wp ** 4 / om ** 5 * np.exp(-1.25 * (wp / om) ** 4)
    if kind == "jonswap":
        sig = np.where(om <= wp, 0.07, 0.09)
        r = np.exp(-((om - wp) ** 2) / (2 * sig ** 2 * wp ** 2))
        s = s * (1 - 0.287 * math.log(gamma)) * gamma ** r
    return s


def irregular_components(hs_m, tp_s, kind="pm", gamma=3.3, n=64, seed=1, depth_m=None, g=9.8):
    """Sine components (amplitude, period, length, phase) of a seeded random sea with that spectrum."""
    rng = np.random.default_rng(seed)
    wp = 2 * math.pi / tp_s
    lo, hi = 0.5 * wp, 3.5 * wp
    dw = (hi - lo) / n
    om = lo + (np.arange(n) + rng.uniform(0.0, 1.0, n)) * dw   # jittered: no exact repeat
    amp = np.sqrt(2.0 * spectrum(om, hs_m, tp_s, kind, gamma) * dw)
    phase = rng.uniform(0.0, 2 * math.pi, n)
    per = 2 * math.pi / om
    lens = np.array([wave_length(T, depth_m, g) for T in per])
    return np.column_stack([amp, per, lens, phase])


def resolve_wave(prm: BoatParams) -> tuple[dict, list]:
    """The regular wave (height, period, length) from the options or the sea table, and notes."""
    notes = []
    height, period, length = prm.height_m, prm.period_s, prm.length_m
    source = "given"
    if prm.sea is None and prm.wind_mps is not None:
        raise InputError("sea", None, f"a body of water of part 4 table 1 for the wind of {prm.wind_mps:g} m/s: "
                         + ", ".join(SEAS))
    if prm.sea is not None and prm.wind_mps is None:
        raise InputError("wind_mps", None, f"a wind speed of part 4 table 1 for the sea {prm.sea!r}: 2, 5, 10 or 20 m/s")
    if prm.sea is not None:
        st = sea_state(prm.sea, prm.wind_mps)
        height, period = st["height_m"], st["period_s"]
        source = f"part 4 table 1: {prm.sea}, wind {prm.wind_mps:g} m/s"
        if prm.depth_m is None:
            length = st["length_m"]
            notes.append(depth_note(period, length, prm.gravity_mps2))
        else:
            length = wave_length(period, prm.depth_m, prm.gravity_mps2)
            notes.append(f"note: length {length:.4g} m from period {period:g} s and depth {prm.depth_m:g} m "
                         f"(the table gives {st['length_m']:g} m)")
    elif length is None:
        length = wave_length(period, prm.depth_m, prm.gravity_mps2)
        where = "deep water" if prm.depth_m is None else f"depth {prm.depth_m:g} m"
        notes.append(f"note: wave length {length:.4g} m from period {period:g} s in {where} (dispersion relation)")
    return {"height_m": height, "period_s": period, "length_m": length, "source": source}, notes


def wave_table(prm: BoatParams, wave: dict) -> tuple[np.ndarray, dict]:
    """The wave rows of ``tab`` (amplitude, period, length, phase, unused): the regular wave, or the
    irregular sea's components; and ``wave`` with the irregular sea's figures added."""
    if prm.spectrum == "none":
        comps = np.array([[wave["height_m"] / 2, wave["period_s"], wave["length_m"], 0.0, 0.0]])
        if wave["height_m"] == 0:
            comps[0, AMP] = 0.0
    else:
        hs = prm.hs_m if prm.hs_m is not None else wave["height_m"]
        tp = prm.tp_s if prm.tp_s is not None else wave["period_s"]
        if not hs > 0:
            raise InputError("hs_m", hs, "a significant wave height > 0 m for an irregular sea")
        c = irregular_components(hs, tp, prm.spectrum, prm.gamma, prm.components, prm.seed, prm.depth_m, prm.gravity_mps2)
        comps = np.column_stack([c, np.zeros(c.shape[0])])
        wave = {**wave, "spectrum": prm.spectrum, "hs_m": hs, "tp_s": tp, "components": prm.components, "seed": prm.seed}
        if prm.spectrum == "jonswap":
            wave["gamma"] = prm.gamma
    return comps, wave
