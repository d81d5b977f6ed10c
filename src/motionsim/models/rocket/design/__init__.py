"""A rocket from its parts: components, materials, layout, mass properties, aerodynamics, files.

* :mod:`.components`: the parts (nose cone, tubes, fins, inner parts, recovery) and :class:`Rocket`;
* :mod:`.materials`: densities of the usual materials;
* :mod:`.aero`: normal force, centre of pressure, drag and damping from the geometry (OpenRocket's
  extended Barrowman method);
"""

from .components import (
    KINDS, BodyTube, Component, FinSet, InnerTube, LaunchLug, MassComponent, NoseCone, Parachute, PodSet,
    RailButton, Ring, Rocket, ShockCord, Stage, Streamer, Transition, TubeFinSet,
)
from .aero import Drag, Normal, damping, drag, normal_force, parachute_cda, reference, streamer_cda, tables
from .materials import TABLE as MATERIALS, Material, material

__all__ = [
    "KINDS", "BodyTube", "Component", "FinSet", "InnerTube", "LaunchLug", "MassComponent", "NoseCone", "Parachute",
    "PodSet", "RailButton", "Ring", "Rocket", "ShockCord", "Stage", "Streamer", "Transition", "TubeFinSet",
    "MATERIALS", "Material", "material",
    "Drag", "Normal", "damping", "drag", "normal_force", "parachute_cda", "reference", "streamer_cda", "tables",
]
