"""Materials with their densities: the usual ones of model rocketry, as OpenRocket's defaults.

A material is bulk (kg/m^3: tubes, fins, nose cones, rings), surface (kg/m^2: canopies,
streamers) or line (kg/m: shroud lines, shock cords).  A design names one of :data:`TABLE` (case
and spaces do not matter), or gives its own as ``{"density": 700, "kind": "bulk"}`` or a number
(a bulk density).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ....core.errors import InputError


@dataclass(frozen=True)
class Material:
    name: str
    density: float
    kind: str = "bulk"  # bulk kg/m^3, surface kg/m^2, line kg/m

    @property
    def unit(self) -> str:
        return {"bulk": "kg/m^3", "surface": "kg/m^2", "line": "kg/m"}[self.kind]


_BULK = {
    "acrylic": 1190, "aluminum": 2700, "balsa": 170, "basswood": 500, "birch": 670, "blue tube": 1300,
    "brass": 8600, "cardboard": 680, "carbon fiber": 1780, "cork": 240, "delrin": 1420, "depron": 40,
    "fibreglass": 1850, "fiberglass": 1850, "kraft phenolic": 950, "maple": 755, "nylon": 1150,
    "paper": 820, "pine": 530, "pla": 1250, "abs": 1050, "petg": 1270, "plywood": 630, "polycarbonate": 1200,
    "polystyrene": 1050, "pvc": 1390, "quantum tubing": 1050, "spruce": 450, "steel": 7850,
    "styrofoam": 20, "titanium": 4500, "lead": 11340,
}
_SURFACE = {
    "ripstop nylon": 0.067, "mylar": 0.021, "polyethylene": 0.015, "polyethylene heavy": 0.040,
    "silk": 0.060, "paper office": 0.080, "cellophane": 0.018, "crepe paper": 0.025,
}
_LINE = {
    "elastic cord": 0.0018, "elastic cord flat 6mm": 0.0043, "elastic cord flat 12mm": 0.008,
    "kevlar thread": 0.0003, "kevlar 1/8in": 0.0013, "nylon thread": 0.0003, "tubular nylon 1/2in": 0.013,
}

#: every named material, by its lower-case name
TABLE: dict[str, Material] = {}
for _kind, _tab in (("bulk", _BULK), ("surface", _SURFACE), ("line", _LINE)):
    for _n, _d in _tab.items():
        TABLE[_n] = Material(_n, float(_d), _kind)


def material(spec, where: str = "material") -> Material:
    """A :class:`Material` from a name, a number (bulk density), a dict or a Material."""
    if isinstance(spec, Material):
        return spec
    if isinstance(spec, bool):
        raise InputError(where, spec, "a material name or a density")
    if isinstance(spec, (int, float)):
        if not (math.isfinite(spec) and spec > 0):
            raise InputError(where, spec, "a density > 0 (kg/m^3)")
        return Material(f"custom {spec:g}", float(spec), "bulk")
    if isinstance(spec, dict):
        d = spec.get("density")
        kind = spec.get("kind", "bulk")
        if kind not in ("bulk", "surface", "line"):
            raise InputError(f"{where}.kind", kind, "one of bulk, surface, line")
        if not isinstance(d, (int, float)) or isinstance(d, bool) or not (math.isfinite(d) and d > 0):
            raise InputError(f"{where}.density", d, "a density > 0")
        return Material(str(spec.get("name", f"custom {d:g}")), float(d), kind)
    if isinstance(spec, str):
        key = " ".join(spec.lower().replace("_", " ").split())
        if key in TABLE:
            return TABLE[key]
        raise InputError(where, spec, "a material name (" + ", ".join(sorted(TABLE)) + ") or a density")
    raise InputError(where, spec, "a material name or a density")
