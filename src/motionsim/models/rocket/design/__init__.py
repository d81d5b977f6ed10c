"""A rocket from its parts: components, materials, layout, mass properties, aerodynamics, files.

* :mod:`.components`: the parts (nose cone, tubes, fins, inner parts, recovery) and :class:`Rocket`;
* :mod:`.materials`: densities of the usual materials;
"""

from .components import (
    KINDS, BodyTube, Component, FinSet, InnerTube, LaunchLug, MassComponent, NoseCone, Parachute, PodSet,
    RailButton, Ring, Rocket, ShockCord, Stage, Streamer, Transition, TubeFinSet,
)
from .materials import TABLE as MATERIALS, Material, material

__all__ = [
    "KINDS", "BodyTube", "Component", "FinSet", "InnerTube", "LaunchLug", "MassComponent", "NoseCone", "Parachute",
    "PodSet", "RailButton", "Ring", "Rocket", "ShockCord", "Stage", "Streamer", "Transition", "TubeFinSet",
    "MATERIALS", "Material", "material",
]
