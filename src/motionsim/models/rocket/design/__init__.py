"""A rocket from its parts: components, materials, layout, mass properties, aerodynamics, files.

* :mod:`.components`: the parts (nose cone, tubes, fins, inner parts, recovery) and :class:`Rocket`;
* :mod:`.materials`: densities of the usual materials;
* :mod:`.aero`: normal force, centre of pressure, drag and damping from the geometry (OpenRocket's
  extended Barrowman method);
* :mod:`.layout`: where each part sits, auto radii resolved;
* :mod:`.ork`: OpenRocket's .ork files with their stored simulations (:func:`read_ork`);
* :mod:`.toml_io`: the TOML design format (:func:`read_toml`, :func:`write_toml`).
"""

from .components import (
    KINDS, BodyTube, Component, FinSet, InnerTube, LaunchLug, MassComponent, NoseCone, Parachute, PodSet,
    RailButton, Ring, Rocket, ShockCord, Stage, Streamer, Transition, TubeFinSet,
)
from .aero import Drag, Normal, damping, drag, normal_force, parachute_cda, reference, streamer_cda, tables
from .materials import TABLE as MATERIALS, Material, material
from .ork import (
    OrkBranch, OrkConditions, OrkEvent, OrkFile, OrkMotor, OrkRecovery, OrkSeparation, OrkSimulation, read_ork,
)
from .toml_io import read_toml, write_toml

__all__ = [
    "KINDS", "BodyTube", "Component", "FinSet", "InnerTube", "LaunchLug", "MassComponent", "NoseCone", "Parachute",
    "PodSet", "RailButton", "Ring", "Rocket", "ShockCord", "Stage", "Streamer", "Transition", "TubeFinSet",
    "MATERIALS", "Material", "material",
    "Drag", "Normal", "damping", "drag", "normal_force", "parachute_cda", "reference", "streamer_cda", "tables",
    "OrkBranch", "OrkConditions", "OrkEvent", "OrkFile", "OrkMotor", "OrkRecovery", "OrkSeparation", "OrkSimulation",
    "read_ork", "read_toml", "write_toml", "design_path",
]


def design_path(name: str):
    """The path of a design shipped with motionsim (``simple.toml``, ``payload-boattail.toml``)."""
    from ....data import path

    return path("designs", name)

