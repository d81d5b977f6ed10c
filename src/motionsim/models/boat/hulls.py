"""Hulls as bottles: the presets of part 4 (and four of the same displacement), CSV hulls, grid hulls."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ...core.errors import InputError


@dataclass(frozen=True)
class Hull:
    """A half-section (x >= 0, mirrored to -x) or half-grid: bottles x, yl, draft, area."""

    name: str
    x: np.ndarray
    draft: np.ndarray
    area: np.ndarray | None = None     # m^2 per bottle (None: spacing x section length)
    yl: np.ndarray | None = None       # longitudinal position (3-D grid hulls)
    note: str = ""
    kg_m: float | None = None          # default height of the CG above the keel (None: at the centre of buoyancy)

    @property
    def is_grid(self) -> bool:
        return self.yl is not None and bool(np.any(self.yl != 0.0))

    def kb(self, area=None) -> float:
        """Height of the centre of buoyancy above the keel (the deepest bottle's bottom), bottles of ``area``."""
        a = np.ones(self.x.size) if area is None else np.asarray(area, float)
        d = np.maximum(self.draft, 0.0)
        return float(np.max(d) - np.sum(a * d * d) / (2.0 * np.sum(a * d)))


def _preset_xs():
    return np.round(np.arange(0.05, 1.0, 0.1), 2)


def _seed_hull() -> Hull:
    from ...data import read_csv

    rows = read_csv("seed_hull.csv")
    return Hull("seed", np.array([float(r["x_m"]) for r in rows]), np.array([float(r["draft_m"]) for r in rows]),
                note="part 4 figure 3 (listing 4 DATA; x = 0.85 m draft 0.27 as in the listing)")


def _at_waterline(make):
    """A preset with its CG at the waterline (a small open boat: crew, engine and hull near the water)."""
    def build():
        h = make()
        return Hull(h.name, h.x, h.draft, h.area, h.yl, h.note, float(np.max(h.draft)))
    return build


def _presets() -> dict:
    xs = _preset_xs()
    makers = {
        "seed": _seed_hull,
        "flat-bottom": lambda: Hull("flat-bottom", xs, np.full(xs.size, 0.388),
                                    note="a punt: flat bottom, same displacement as the seed hull"),
        "deep-vee": lambda: Hull("deep-vee", xs, np.round(0.708 - 0.64 * xs, 4),
                                 note="deep vee: draft falls 0.64 m per m of half-beam, same displacement as the seed hull"),
        "catamaran": lambda: Hull("catamaran", np.array([0.65, 0.75, 0.85, 0.95]), np.array([0.95, 0.99, 0.99, 0.95]),
                                  note="two demi-hulls 0.4 m wide at 0.6-1.0 m from the centre, same displacement as the seed hull"),
        "trihull": lambda: Hull("trihull", xs, np.array([0.75, 0.70, 0.25, 0.10, 0.08, 0.08, 0.10, 0.47, 0.73, 0.62]),
                                note="centre hull with two sponsons (tri-hull), same displacement as the seed hull"),
    }
    return {name: _at_waterline(make) for name, make in makers.items()}


HULL_PRESETS = ("seed", "flat-bottom", "deep-vee", "catamaran", "trihull")


def load_hull(spec: str) -> Hull:
    """A preset name or a CSV file with columns x,draft[,area] (x >= 0: a half-section)."""
    presets = _presets()
    if spec in presets:
        return presets[spec]()
    path = Path(spec)
    if not path.suffix.lower() == ".csv":
        raise InputError("hull", spec, "one of " + ", ".join(HULL_PRESETS) + " or a CSV file x,draft[,area]")
    import csv

    from ...io import input_text

    text = input_text(path, "hull", "CSV file")
    try:
        rows = [r for r in csv.reader(text.splitlines()) if r and r[0].strip() and not r[0].lstrip().startswith("#")]
    except csv.Error as exc:  # a field over the csv module's limit, a NUL byte
        raise InputError("hull", spec, f"a CSV file x,draft[,area] ({exc})") from None
    header = [h.strip().lower() for h in rows[0]] if rows else []
    names = {"x": "x", "x_m": "x", "draft": "draft", "draft_m": "draft", "y": "draft", "area": "area", "area_m2": "area"}
    if not header or any(h not in names for h in header) or [names[h] for h in header][:2] != ["x", "draft"]:
        raise InputError("header", ",".join(header), "x,draft or x,draft,area (units m, m, m^2)", f"{spec} line 1")
    width = len(header)
    data = []
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != width:
            raise InputError("row", ",".join(row), f"{width} values ({','.join(header)})", f"{spec} line {i}")
        vals = []
        for name, cell in zip(header, row):
            try:
                v = float(cell)
            except ValueError:
                raise InputError(names[name], cell.strip(), "a number", f"{spec} line {i}") from None
            if not math.isfinite(v):
                raise InputError(names[name], cell.strip(), "a finite number", f"{spec} line {i}")
            vals.append(v)
        x, d = vals[0], vals[1]
        if x < 0:
            raise InputError("x", x, "a distance >= 0 m (a half-section: the other half is its mirror image)", f"{spec} line {i}")
        if d < 0:
            raise InputError("draft", d, "a draft >= 0 m", f"{spec} line {i}")
        if width == 3 and not vals[2] > 0:
            raise InputError("area", vals[2], "a bottle area > 0 m^2", f"{spec} line {i}")
        data.append(vals)
    if not data:
        raise InputError("rows", 0, "at least 1 bottle", spec)
    arr = np.array(data)
    if not np.any(arr[:, 1] > 0):
        raise InputError("draft", 0.0, "at least one bottle with a draft > 0 m", spec)
    return Hull(path.stem, arr[:, 0], arr[:, 1], arr[:, 2] if width == 3 else None, note=f"from {spec}")


def grid_hull(section: Hull, length_m: float, stations: int = 10, taper: float = 0.5) -> Hull:
    """A 3-D grid hull: the section extruded over ``length_m``, draft tapering to ``taper`` at the ends
    (parabolically; ``taper = 1``: no taper, a prism)."""
    n = int(stations)
    yl = (np.arange(n) + 0.5) / n * length_m - 0.5 * length_m
    shape = 1.0 - (1.0 - taper) * (2.0 * np.abs(yl) / length_m) ** 2
    xs, ys, ds = [], [], []
    for j in range(n):
        xs.append(section.x)
        ys.append(np.full(section.x.size, yl[j]))
        ds.append(section.draft * shape[j])
    area = None
    if section.area is not None:
        area = np.concatenate([section.area * (length_m / n) for _ in range(n)])
    return Hull(f"{section.name}-grid", np.concatenate(xs), np.concatenate(ds), area, np.concatenate(ys),
                note=f"{section.name} extruded over {length_m:g} m ({n} stations, end draft x{taper:g})", kg_m=section.kg_m)


def _spacing(x: np.ndarray) -> float:
    u = np.unique(np.round(x, 12))
    if u.size < 2:
        return 0.1
    return float(np.min(np.diff(u)))
