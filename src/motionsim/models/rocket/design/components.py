"""A model rocket described by its parts, as OpenRocket users describe it.

A :class:`Rocket` is a tree: stages hold the external components in order from the nose
(:class:`NoseCone`, :class:`BodyTube`, :class:`Transition`), and each of those holds what is
attached to it or inside it (fin sets, lugs, motor mounts, rings, masses, parachutes...), placed
along its parent as OpenRocket places them: ``position`` in metres from the parent's ``top``, its
``middle`` or its ``bottom`` (the child's own top, middle or bottom aligned with it), ``after`` the
previous sibling, or ``absolute`` from the nose tip.

Lengths are metres, masses kilograms, densities kg/m^3 (bulk), kg/m^2 (surface) or kg/m (line);
angles are degrees only where a file says so.  ``None`` for a radius means "auto", as in
OpenRocket: the radius of the neighbouring tube (see :func:`.layout.layout`).  Every component
checks its own numbers when built and names the offending field with the component's name.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, fields

from ....core.errors import InputError
from .materials import Material, material

POSITIONS = ("top", "middle", "bottom", "after", "absolute")
NOSE_SHAPES = ("conical", "ogive", "ellipsoid", "power", "parabolic", "haack")
FINISHES = ("rough", "unfinished", "normal", "smooth", "polished", "mirror")
CROSS_SECTIONS = ("square", "rounded", "airfoil")
DEPLOY_EVENTS = ("ejection", "apogee", "altitude", "launch", "never", "lower_stage_separation")


def _check(comp, name, value, accepted, ok):
    if not ok:
        raise InputError(f"{comp.name}.{name}", value, accepted)


def positive(comp, name, allow_zero=False, allow_none=False):
    v = getattr(comp, name)
    if v is None and allow_none:
        return
    ok = isinstance(v, (int, float)) and math.isfinite(v) and (v >= 0 if allow_zero else v > 0)
    _check(comp, name, v, f"a finite length {'>= 0' if allow_zero else '> 0'} (m)" if name.removesuffix("_m").endswith(
        ("length", "radius", "thickness", "chord", "height", "span", "diameter", "width", "offset")) else
        f"a finite number {'>= 0' if allow_zero else '> 0'}", ok)


@dataclass
class Component:
    """What every part has: a name, a material and finish, its placement and OpenRocket's overrides.

    ``override_mass_kg`` / ``override_cg_m`` replace the computed mass / CG (the CG measured from
    the component's own top); ``override_subcomponents`` makes the mass override stand for the
    component and everything it holds."""

    name: str = ""
    material: Material | str | float | None = None
    finish: str = "normal"
    position: float = 0.0
    position_from: str = "top"
    override_mass_kg: float | None = None
    override_cg_m: float | None = None
    override_subcomponents: bool = False
    children: list = field(default_factory=list)
    #: filled by layout(): the fore end's distance from the nose tip (m)
    x: float = field(default=0.0, repr=False, compare=False)

    default_material = "cardboard"
    kind = "component"

    def __post_init__(self):
        if not self.name:
            self.name = self.kind
        self.material = material(self.material if self.material is not None else self.default_material,
                                 where=f"{self.name}.material")
        _check(self, "finish", self.finish, "one of " + ", ".join(FINISHES), self.finish in FINISHES)
        _check(self, "position_from", self.position_from, "one of " + ", ".join(POSITIONS),
               self.position_from in POSITIONS)
        _check(self, "position", self.position, "a finite number (m)",
               isinstance(self.position, (int, float)) and math.isfinite(self.position))
        positive(self, "override_mass_kg", allow_zero=True, allow_none=True)
        if self.override_cg_m is not None:
            _check(self, "override_cg_m", self.override_cg_m, "a finite number (m)", math.isfinite(self.override_cg_m))
        self.validate()

    def validate(self):
        """Check this component's own numbers (InputError naming the field)."""

    @property
    def length_along(self) -> float:
        """Length along the rocket's axis (for placement)."""
        return getattr(self, "length_m", 0.0) or 0.0

    def walk(self):
        """This component and everything under it, depth first."""
        yield self
        for c in self.children:
            yield from c.walk()

    def to_dict(self) -> dict:
        """Plain data (for JSON and the web's drawing)."""
        out = {"kind": self.kind}
        for f in fields(self):
            if f.name in ("children", "x"):
                continue
            v = getattr(self, f.name)
            out[f.name] = v.name if isinstance(v, Material) else v
        out["x"] = self.x
        if self.children:
            out["children"] = [c.to_dict() for c in self.children]
        return out


# ---- external components (the airframe) ---------------------------------------------------

@dataclass
class NoseCone(Component):
    """The nose: its shape (``haack`` with shape_param 0 is the Von Karman, 1/3 the LV-Haack), length
    and aft radius; a wall ``thickness`` or ``filled`` solid; an aft shoulder inside the next tube."""

    shape: str = "ogive"
    shape_param: float = 1.0
    length_m: float = 0.1
    aft_radius_m: float | None = None
    thickness_m: float = 0.002
    filled: bool = False
    shoulder_radius_m: float = 0.0
    shoulder_length_m: float = 0.0
    shoulder_thickness_m: float = 0.0
    shoulder_capped: bool = False

    kind = "nosecone"
    default_material = "polystyrene"

    def validate(self):
        _check(self, "shape", self.shape, "one of " + ", ".join(NOSE_SHAPES), self.shape in NOSE_SHAPES)
        positive(self, "length_m")
        positive(self, "aft_radius_m", allow_none=True)
        positive(self, "thickness_m", allow_zero=True)
        for n in ("shoulder_radius_m", "shoulder_length_m", "shoulder_thickness_m"):
            positive(self, n, allow_zero=True)
        _check(self, "shape_param", self.shape_param, "a number in [0, 1]",
               math.isfinite(self.shape_param) and 0.0 <= self.shape_param <= 1.0)


@dataclass
class BodyTube(Component):
    """A cylindrical body tube: length, outer radius (None: as the component before it) and wall."""

    length_m: float = 0.3
    outer_radius_m: float | None = None
    thickness_m: float = 0.0005
    motor_mount: bool = False
    overhang_m: float = 0.0

    kind = "bodytube"

    def validate(self):
        positive(self, "length_m")
        positive(self, "outer_radius_m", allow_none=True)
        positive(self, "thickness_m", allow_zero=True)


@dataclass
class Transition(Component):
    """A shoulder or boattail between two diameters (shapes as the nose cone's)."""

    shape: str = "conical"
    shape_param: float = 1.0
    length_m: float = 0.05
    fore_radius_m: float | None = None
    aft_radius_m: float | None = None
    thickness_m: float = 0.002
    filled: bool = False
    fore_shoulder_radius_m: float = 0.0
    fore_shoulder_length_m: float = 0.0
    fore_shoulder_thickness_m: float = 0.0
    fore_shoulder_capped: bool = False
    aft_shoulder_radius_m: float = 0.0
    aft_shoulder_length_m: float = 0.0
    aft_shoulder_thickness_m: float = 0.0
    aft_shoulder_capped: bool = False

    kind = "transition"
    default_material = "polystyrene"

    def validate(self):
        _check(self, "shape", self.shape, "one of " + ", ".join(NOSE_SHAPES), self.shape in NOSE_SHAPES)
        positive(self, "length_m")
        positive(self, "fore_radius_m", allow_zero=True, allow_none=True)
        positive(self, "aft_radius_m", allow_zero=True, allow_none=True)
        positive(self, "thickness_m", allow_zero=True)


# ---- attached outside ---------------------------------------------------------------------

@dataclass
class FinSet(Component):
    """``count`` fins around the tube.  ``shape``: ``trapezoidal`` (root and tip chord, span,
    leading-edge sweep length), ``elliptical`` (root chord and span) or ``freeform`` (``points``:
    (x, y) from the root's leading edge, x aft, y outward, the first and last on the root).
    Positions place the root chord along the parent.  ``cant_deg`` the cant angle; ``tab_*`` a
    through-the-wall tab (mass only): ``tab_height_m`` deep, ``tab_length_m`` long, its fore end
    ``tab_position_m`` aft of the root's leading edge."""

    shape: str = "trapezoidal"
    count: int = 3
    root_chord_m: float = 0.05
    tip_chord_m: float = 0.03
    span_m: float = 0.04
    sweep_m: float = 0.02
    points: list | None = None
    thickness_m: float = 0.003
    cross_section: str = "square"
    cant_deg: float = 0.0
    fillet_radius_m: float = 0.0
    tab_height_m: float = 0.0
    tab_length_m: float = 0.0
    tab_position_m: float = 0.0
    position_from: str = "bottom"

    kind = "finset"
    default_material = "balsa"

    def validate(self):
        _check(self, "shape", self.shape, "one of trapezoidal, elliptical, freeform",
               self.shape in ("trapezoidal", "elliptical", "freeform"))
        _check(self, "count", self.count, "a whole number of fins from 1 to 8",
               isinstance(self.count, int) and 1 <= self.count <= 8)
        _check(self, "cross_section", self.cross_section, "one of " + ", ".join(CROSS_SECTIONS),
               self.cross_section in CROSS_SECTIONS)
        positive(self, "thickness_m")
        for n in ("fillet_radius_m", "tab_height_m", "tab_length_m"):
            positive(self, n, allow_zero=True)
        if self.shape == "freeform":
            self._check_points()
            return
        positive(self, "root_chord_m")
        positive(self, "span_m")
        if self.shape == "trapezoidal":
            positive(self, "tip_chord_m", allow_zero=True)
            _check(self, "sweep_m", self.sweep_m, "a finite number (m)", math.isfinite(self.sweep_m))

    def _check_points(self):
        pts = self.points
        ok = isinstance(pts, (list, tuple)) and len(pts) >= 3 and all(
            isinstance(p, (list, tuple)) and len(p) == 2 and all(
                isinstance(c, (int, float)) and math.isfinite(c) for c in p) for p in pts)
        _check(self, "points", pts, "at least 3 (x, y) points in metres", ok)
        pts = [(float(a), float(b)) for a, b in pts]
        self.points = pts
        _check(self, "points", pts[0], "a first point on the root (y = 0)", abs(pts[0][1]) < 1e-9)
        _check(self, "points", pts[-1], "a last point on the root (y = 0)", abs(pts[-1][1]) < 1e-9)
        _check(self, "points", pts, "points with y >= 0 (outward from the tube)", all(y >= -1e-9 for _, y in pts))
        _check(self, "points", pts, "a fin with a span > 0", max(y for _, y in pts) > 0)
        _check(self, "points", pts, "a root from the first to the last point going aft (x increasing)",
               pts[-1][0] > pts[0][0])
        # the outline (closed along the root) must not cross itself
        closed = pts + [pts[0]]
        segs = list(zip(closed[:-1], closed[1:]))
        n = len(segs)
        for i in range(n):
            for j in range(i + 2, n):
                if i == 0 and j == n - 1:
                    continue
                if _segments_cross(*segs[i], *segs[j]):
                    raise InputError(f"{self.name}.points", [list(segs[i][0]), list(segs[j][0])],
                                     "an outline that does not cross itself (edges from these points cross)")

    def outline(self, n_ellipse: int = 48) -> list[tuple[float, float]]:
        """The fin's outline as (x, y) points from the root's leading edge (x aft, y outward)."""
        if self.shape == "freeform":
            return list(self.points)
        if self.shape == "trapezoidal":
            return [(0.0, 0.0), (self.sweep_m, self.span_m), (self.sweep_m + self.tip_chord_m, self.span_m),
                    (self.root_chord_m, 0.0)]
        c, s = self.root_chord_m, self.span_m
        pts = []
        for k in range(n_ellipse + 1):
            a = math.pi * k / n_ellipse
            pts.append((c / 2 * (1 - math.cos(a)), s * math.sin(a)))
        return pts

    @property
    def length_along(self) -> float:
        """The root chord (as OpenRocket places a fin set; a free-form tip may reach past it)."""
        if self.shape == "freeform":
            return self.points[-1][0] - self.points[0][0]
        return self.root_chord_m


def _segments_cross(p1, p2, p3, p4) -> bool:
    def orient(a, b, c):
        v = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        return 0 if abs(v) < 1e-15 else (1 if v > 0 else -1)
    o1, o2, o3, o4 = orient(p1, p2, p3), orient(p1, p2, p4), orient(p3, p4, p1), orient(p3, p4, p2)
    return o1 * o2 < 0 and o3 * o4 < 0


@dataclass
class TubeFinSet(Component):
    """Tube fins: ``count`` short tubes around the body, each touching it."""

    count: int = 6
    length_m: float = 0.1
    outer_radius_m: float | None = None
    thickness_m: float = 0.0005
    position_from: str = "bottom"

    kind = "tubefinset"

    def validate(self):
        _check(self, "count", self.count, "a whole number of tubes from 1 to 16",
               isinstance(self.count, int) and 1 <= self.count <= 16)
        positive(self, "length_m")
        positive(self, "outer_radius_m", allow_none=True)
        positive(self, "thickness_m", allow_zero=True)


@dataclass
class LaunchLug(Component):
    """A launch lug: a short tube on the body's side (``count`` of them, ``separation_m`` apart)."""

    outer_radius_m: float = 0.0035
    length_m: float = 0.035
    thickness_m: float = 0.0005
    count: int = 1
    separation_m: float = 0.0
    position_from: str = "middle"

    kind = "launchlug"

    def validate(self):
        positive(self, "outer_radius_m")
        positive(self, "length_m")
        positive(self, "thickness_m", allow_zero=True)


@dataclass
class RailButton(Component):
    """Rail buttons (``count`` of them, spaced ``separation_m`` apart); ``height_m`` the whole button,
    of which ``base_height_m`` the base and ``flange_height_m`` the flange (OpenRocket's profile), and
    ``screw_height_m`` a screw head standing in the body."""

    outer_diameter_m: float = 0.0097
    inner_diameter_m: float = 0.008
    height_m: float = 0.0081
    base_height_m: float = 0.0
    flange_height_m: float = 0.0
    screw_height_m: float = 0.0
    count: int = 2
    separation_m: float = 0.1
    default_material = "delrin"
    position_from: str = "middle"

    kind = "railbutton"

    def validate(self):
        positive(self, "outer_diameter_m")
        positive(self, "height_m")
        for n in ("inner_diameter_m", "base_height_m", "flange_height_m", "screw_height_m"):
            positive(self, n, allow_zero=True)


@dataclass
class PodSet(Component):
    """OpenRocket's pod set: ``count`` parallel airframes around the body, their axes
    ``radial_offset_m`` from the body's axis; ``children`` are the pod's own external components."""

    count: int = 2
    radial_offset_m: float = 0.05

    kind = "podset"

    def validate(self):
        _check(self, "count", self.count, "a whole number of pods from 1 to 8",
               isinstance(self.count, int) and 1 <= self.count <= 8)
        positive(self, "radial_offset_m")

    @property
    def length_along(self) -> float:
        """The pod's airframe length (as OpenRocket places a pod set)."""
        return sum(c.length_along for c in self.children)


# ---- inside -------------------------------------------------------------------------------

@dataclass
class InnerTube(Component):
    """An inner tube; ``motor_mount`` makes it hold the motor, its aft end ``overhang_m`` behind
    the tube's aft end (OpenRocket's motor overhang).  ``cluster`` names OpenRocket's cluster
    configuration (``single``, ``2``, ``3-ring``, ``4-ring``, ...; tubes spaced by ``cluster_scale``
    tube diameters, or on a ring of ``cluster_radius_m``, the pattern turned by ``cluster_rotation_deg``),
    or ``cluster_positions_m`` gives each tube's (y, z) offset from the axis."""

    length_m: float = 0.075
    outer_radius_m: float = 0.0095
    thickness_m: float = 0.0005
    motor_mount: bool = False
    overhang_m: float = 0.0
    cluster: str = "single"
    cluster_scale: float = 1.0
    cluster_rotation_deg: float = 0.0
    cluster_radius_m: float | None = None
    cluster_positions_m: list | None = None
    position_from: str = "bottom"

    kind = "innertube"

    @property
    def tube_count(self) -> int:
        """Tubes in the cluster (``4-ring``: 4), each holding its own motor when a mount."""
        if self.cluster_positions_m:
            return len(self.cluster_positions_m)
        m = re.match(r"\s*(\d+)", self.cluster or "")
        return int(m.group(1)) if m else 1

    def validate(self):
        positive(self, "length_m")
        positive(self, "outer_radius_m")
        positive(self, "thickness_m", allow_zero=True)


@dataclass
class Ring(Component):
    """A centering ring, bulkhead, engine block or tube coupler: a ring between an outer and an
    inner radius (None: auto, the tube around it and the inner tube it centres).  ``thickness_m``
    (tube couplers and engine blocks, as OpenRocket gives them) sets the inner radius to the outer
    one minus the wall."""

    ring: str = "centeringring"
    length_m: float = 0.002
    outer_radius_m: float | None = None
    inner_radius_m: float | None = None
    thickness_m: float | None = None

    kind = "ring"

    def validate(self):
        _check(self, "ring", self.ring, "one of centeringring, bulkhead, engineblock, tubecoupler",
               self.ring in ("centeringring", "bulkhead", "engineblock", "tubecoupler"))
        positive(self, "length_m")
        positive(self, "outer_radius_m", allow_none=True)
        positive(self, "inner_radius_m", allow_zero=True, allow_none=True)
        positive(self, "thickness_m", allow_zero=True, allow_none=True)


@dataclass
class MassComponent(Component):
    """A point of mass: payload, altimeter, wadding, ballast (a cylinder of ``length`` and
    ``radius`` for its inertia)."""

    mass_kg: float = 0.01
    length_m: float = 0.02
    radius_m: float = 0.01

    kind = "masscomponent"

    def validate(self):
        positive(self, "mass_kg", allow_zero=True)
        positive(self, "length_m", allow_zero=True)
        positive(self, "radius_m", allow_zero=True)


@dataclass
class Parachute(Component):
    """A parachute: canopy diameter, drag coefficient (None: 0.8, as OpenRocket's auto) on the
    canopy's disc, canopy and shroud-line materials, packed size; deployed by ``deploy_event``
    (``ejection``: the motor's charge) after ``deploy_delay_s``, or at ``deploy_altitude_m``."""

    diameter_m: float = 0.3
    cd: float | None = None
    line_count: int = 6
    line_length_m: float = 0.3
    line_material: Material | str | float | None = None
    packed_length_m: float = 0.04
    packed_radius_m: float = 0.01
    deploy_event: str = "ejection"
    deploy_delay_s: float = 0.0
    deploy_altitude_m: float = 200.0

    kind = "parachute"
    default_material = "ripstop nylon"

    def validate(self):
        positive(self, "diameter_m")
        positive(self, "cd", allow_none=True)
        positive(self, "line_length_m", allow_zero=True)
        positive(self, "deploy_delay_s", allow_zero=True)
        _check(self, "deploy_event", self.deploy_event, "one of " + ", ".join(DEPLOY_EVENTS),
               self.deploy_event in DEPLOY_EVENTS)
        self.line_material = material(self.line_material if self.line_material is not None else "elastic cord",
                                      where=f"{self.name}.line_material")

    @property
    def cd_value(self) -> float:
        return 0.8 if self.cd is None else self.cd

    @property
    def length_along(self) -> float:
        return self.packed_length_m


@dataclass
class Streamer(Component):
    """A streamer: a strip of ``length`` x ``width`` (drag from its area, as OpenRocket's)."""

    strip_length_m: float = 0.5
    strip_width_m: float = 0.05
    cd: float | None = None
    packed_length_m: float = 0.03
    packed_radius_m: float = 0.01
    deploy_event: str = "ejection"
    deploy_delay_s: float = 0.0
    deploy_altitude_m: float = 200.0

    kind = "streamer"
    default_material = "ripstop nylon"

    def validate(self):
        positive(self, "strip_length_m")
        positive(self, "strip_width_m")
        positive(self, "cd", allow_none=True)

    @property
    def length_along(self) -> float:
        return self.packed_length_m


@dataclass
class ShockCord(Component):
    """The shock cord: a length of cord (mass only), packed in a bundle."""

    cord_length_m: float = 0.4
    packed_length_m: float = 0.05
    packed_radius_m: float = 0.006

    kind = "shockcord"
    default_material = "elastic cord"

    def validate(self):
        positive(self, "cord_length_m", allow_zero=True)

    @property
    def length_along(self) -> float:
        return self.packed_length_m


# ---- the whole ----------------------------------------------------------------------------

SEPARATION_EVENTS = ("upper_ignition", "ignition", "burnout", "ejection", "launch", "never")


@dataclass
class Stage:
    """A stage: its external components from fore to aft; its motor lit at ``ignition_event`` plus
    ``ignition_delay_s`` (see design.staging.IGNITIONS); a lower stage separates from the one above at
    ``separation_event`` plus ``separation_delay_s``; mass and CG overrides as a component's."""

    name: str = "Sustainer"
    components: list = field(default_factory=list)
    separation_event: str = "upper_ignition"
    separation_delay_s: float = 0.0
    separation_altitude_m: float = 200.0
    ignition_event: str = "automatic"
    ignition_delay_s: float = 0.0
    override_mass_kg: float | None = None
    override_cg_m: float | None = None
    override_subcomponents: bool = False

    def __post_init__(self):
        _check(self, "separation_event", self.separation_event, "one of " + ", ".join(SEPARATION_EVENTS),
               self.separation_event in SEPARATION_EVENTS)
        positive(self, "separation_delay_s", allow_zero=True)
        positive(self, "override_mass_kg", allow_zero=True, allow_none=True)
        if self.override_cg_m is not None:
            _check(self, "override_cg_m", self.override_cg_m, "a finite number (m)", math.isfinite(self.override_cg_m))


@dataclass
class Rocket:
    """The whole design: stages from the top (the sustainer first)."""

    name: str = "rocket"
    stages: list = field(default_factory=list)
    source: str = ""
    notes: list = field(default_factory=list)

    def external(self):
        """The airframe's components from nose to tail (every stage, fore to aft)."""
        return [c for s in self.stages for c in s.components]

    def walk(self):
        for c in self.external():
            yield from c.walk()


#: the component classes by their TOML / .ork kind
KINDS = {cls.kind: cls for cls in (NoseCone, BodyTube, Transition, FinSet, TubeFinSet, LaunchLug, RailButton,
                                    PodSet, InnerTube, Ring, MassComponent, Parachute, Streamer, ShockCord)}
EXTERNAL = (NoseCone, BodyTube, Transition)
