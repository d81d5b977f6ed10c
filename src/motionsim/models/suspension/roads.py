"""Roads for the suspension models: the seed's table, CSV files, named shapes, ISO 8608.

Every road becomes one :class:`~motionsim.core.tables.Table` (``x_m``,
``height_m``) that the compiled physics interpolates with the seed's 2-point
rule (``core.tables.lookup``), so the models never know where a road came from.

Road specifications (``--road``):

* ``seed``: part 2, table 2 (listing 2's DATA), 0-100 m;
* a CSV file with a header ``x_m,height_m``;
* ``bump``, ``pothole``, ``step``, ``washboard``, optionally with parameters,
  e.g. ``bump:height=0.05,length=1,at=10`` (metres);
* ``iso-A`` ... ``iso-H``: a random road of that ISO 8608 class, generated from
  the class's displacement PSD ``Gd(n) = Gd(n0) (n/n0)^-2`` (n0 = 0.1 cycle/m)
  over 0.011-2.83 cycle/m, as a sum of cosines with random phases (seeded).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ...core.errors import InputError
from ...core.tables import Table

#: ISO 8608 classes: geometric mean Gd(n0) in m^3 (n0 = 0.1 cycle/m); waviness w = 2
ISO_CLASSES = {
    "A": 16e-6, "B": 64e-6, "C": 256e-6, "D": 1024e-6,
    "E": 4096e-6, "F": 16384e-6, "G": 65536e-6, "H": 262144e-6,
}
ISO_N0 = 0.1  # cycle/m
ISO_BAND = (0.011, 2.83)  # cycle/m, the standard's range of spatial frequency
ISO_DX = 0.1  # m, sample spacing of generated random roads (Nyquist 5 cycle/m)

SHAPES = {
    # name: (defaults, help)
    "bump": ({"height": 0.05, "length": 1.0, "at": 10.0}, "a (1 - cos) bump: height and length in m, starting at x = at"),
    "pothole": ({"depth": 0.05, "length": 0.5, "at": 10.0}, "a (1 - cos) dip: depth and length in m"),
    "step": ({"height": 0.05, "ramp": 0.05, "at": 10.0}, "a step up of height m over a ramp of ramp m"),
    "washboard": ({"amplitude": 0.01, "wavelength": 0.5, "at": 10.0, "cycles": 40},
                  "sinusoidal corrugation: amplitude (m, half the peak-to-peak), wavelength (m), cycles"),
}
SHAPE_LENGTH = 60.0  # m, default length of a named shape road
ISO_LENGTH = 200.0  # m, default length of a random road

ROAD_HELP = ("seed (part 2's table, default), a CSV file (x_m,height_m), "
             + ", ".join(SHAPES) + " (e.g. bump:height=0.05,length=1,at=10), or iso-A ... iso-H (ISO 8608 random road)")


@dataclass(frozen=True)
class Road:
    table: Table
    name: str
    #: x after which the road no longer changes (for the settling time); None: it never stops changing
    features_end_m: float | None
    note: str = ""
    iso_class: str | None = None


def iso_psd(n, iso_class: str):
    """ISO 8608 displacement PSD Gd(n) (m^3, one-sided, per cycle/m) of a class."""
    return ISO_CLASSES[iso_class] * (np.asarray(n, float) / ISO_N0) ** -2.0


def iso_profile(iso_class: str, length: float, seed: int = 0, dx: float = ISO_DX):
    """Heights (m) at x = 0, dx, ... of a random road of that class.

    Sum of cosines at n_k = k / (N dx) inside the ISO band, amplitudes
    sqrt(2 Gd(n_k) dn) (so that the one-sided PSD is Gd), phases uniform in
    [0, 2 pi) from ``numpy.random.default_rng(seed)``; evaluated with an
    inverse FFT. The profile is periodic over its length.
    """
    n_pts = int(round(length / dx))
    if n_pts < 16:
        raise InputError("road_length_m", length, f"a length of at least {16 * dx:g} m for a random road")
    n_fft = n_pts
    dn = 1.0 / (n_fft * dx)
    k = np.arange(n_fft // 2 + 1)
    n = k * dn
    band = (n >= ISO_BAND[0]) & (n <= ISO_BAND[1])
    amp = np.zeros_like(n)
    amp[band] = np.sqrt(2.0 * iso_psd(n[band], iso_class) * dn)
    rng = np.random.default_rng(seed)
    phase = rng.uniform(0.0, 2.0 * math.pi, n.size)
    spec = amp * np.exp(1j * phase) * (n_fft / 2.0)
    h = np.fft.irfft(spec, n_fft)
    x = np.arange(n_fft + 1) * dx
    return x, np.append(h, h[0])


def _params(text: str, defaults: dict, name: str) -> dict:
    out = dict(defaults)
    if not text:
        return out
    for item in text.split(","):
        if "=" not in item:
            raise InputError("road", f"{name}:{text}", f"key=value pairs, keys: {', '.join(defaults)}")
        k, v = (s.strip() for s in item.split("=", 1))
        if k not in defaults:
            raise InputError("road", f"{name}:{text}", f"keys {', '.join(defaults)} for {name}")
        try:
            out[k] = float(v)
        except ValueError:
            raise InputError("road", f"{name}:{text}", f"a number for {k}") from None
        if not math.isfinite(out[k]):
            raise InputError("road", f"{name}:{text}", f"a finite number for {k}")
        if abs(out[k]) > 1e6:  # (a road of a thousand km is the longest anyone means; 1e308 overflowed)
            raise InputError("road", f"{name}:{text}", f"{k} within +-1e6 (m)")
    return out


def _shape(name: str, q: dict, length: float | None) -> Road:
    at = q["at"]
    if at < 0:
        raise InputError("road", f"{name} at={at}", "at >= 0 m")
    if name in ("bump", "pothole"):
        ln = q["length"]
        h = q["height"] if name == "bump" else -q["depth"]
        if ln <= 0:
            raise InputError("road", f"{name} length={ln}", "a length > 0 m")
        m = 24
        xs = at + ln * np.arange(m + 1) / m
        ys = h * 0.5 * (1.0 - np.cos(2.0 * math.pi * (xs - at) / ln))
        ys[0] = ys[-1] = 0.0
        end = at + ln
        note = f"{name}: {abs(h):g} m {'high' if h > 0 else 'deep'}, {ln:g} m long at x = {at:g} m"
        total = max(length or SHAPE_LENGTH, end + 1.0)
        x = np.concatenate(([0.0] if at > 0 else [], xs, [total]))
        y = np.concatenate(([0.0] if at > 0 else [], ys, [0.0]))
    elif name == "step":
        ramp = q["ramp"]
        if ramp <= 0:
            raise InputError("road", f"step ramp={ramp}", "a ramp > 0 m")
        end = at + ramp
        total = max(length or SHAPE_LENGTH, end + 1.0)
        x = np.array(([0.0] if at > 0 else []) + [at, end, total])
        y = np.array(([0.0] if at > 0 else []) + [0.0, q["height"], q["height"]])
        note = f"step: {q['height']:g} m over {ramp:g} m at x = {at:g} m"
    else:  # washboard
        wl, cycles = q["wavelength"], q["cycles"]
        if wl <= 0 or cycles <= 0:
            raise InputError("road", f"washboard wavelength={wl} cycles={cycles}", "wavelength > 0 m and cycles > 0")
        if cycles > 10_000:  # 64 table rows per cycle
            raise InputError("road", f"washboard cycles={cycles:g}", "at most 10000 cycles")
        m = max(int(round(64 * cycles)), 2)
        end = at + cycles * wl
        xs = at + (end - at) * np.arange(m + 1) / m
        ys = q["amplitude"] * np.sin(2.0 * math.pi * (xs - at) / wl)
        total = max(length or SHAPE_LENGTH, end + 1.0)
        x = np.concatenate(([0.0] if at > 0 else [], xs, [total]))
        y = np.concatenate(([0.0] if at > 0 else [], ys, [ys[-1]]))
        note = f"washboard: amplitude {q['amplitude']:g} m, wavelength {wl:g} m, {cycles:g} cycles from x = {at:g} m"
    tab = Table("x_m", ("height_m",), np.column_stack([x, y]), policy="hold", source=name)
    return Road(tab, name, end, note)


def make_road(spec: str = "seed", length: float | None = None, seed: int = 0) -> Road:
    """Build the road named by ``spec`` (see the module docstring)."""
    spec = (spec or "seed").strip()
    low = spec.lower()
    if low == "seed":
        from ...data import seed_road

        tab = seed_road()
        tab = Table(tab.x_name, tab.columns, tab.data, policy="hold", source="seed road (part 2, table 2)")
        return Road(tab, "seed", _features_end(tab), "part 2, table 2 (listing 2's DATA)")
    m = re.fullmatch(r"iso[-:_ ]?([a-h])", low)
    if m:
        cls = m.group(1).upper()
        total = float(length or ISO_LENGTH)
        x, h = iso_profile(cls, total, seed)
        tab = Table("x_m", ("height_m",), np.column_stack([x, h]), policy="hold", source=f"ISO 8608 class {cls}")
        return Road(tab, f"iso-{cls}", None,
                    f"ISO 8608 class {cls} (Gd(n0) = {ISO_CLASSES[cls] * 1e6:g}e-6 m^3), seed {seed}, {x[-1]:g} m",
                    iso_class=cls)
    name, _, rest = low.partition(":")
    if name in SHAPES:
        return _shape(name, _params(rest, SHAPES[name][0], name), length)
    path = Path(spec)
    if path.suffix.lower() == ".csv" or path.exists():
        tab = Table.from_csv(path, "x_m", ["height_m"], policy="hold")
        return Road(tab, path.name, _features_end(tab), f"CSV {path}")
    raise InputError("road", spec, ROAD_HELP)


def _features_end(tab: Table) -> float | None:
    """x where the last change of height ends (None if the road is flat everywhere)."""
    y = tab.data[:, 1]
    x = tab.data[:, 0]
    changing = np.nonzero(np.diff(y) != 0.0)[0]
    if changing.size == 0:
        return None
    return float(x[changing[-1] + 1])
