"""Mass properties from the parts: mass, centre of gravity and pitch moment of inertia.

Each component's mass is its material's density times its volume (bulk), area (surface) or
length (line), its CG the centroid of that volume, its pitch inertia the integral of r^2 dm about
a lateral axis through its own CG; OpenRocket's overrides replace mass and CG (for the component,
or with ``override_subcomponents`` for it and all it holds; the inertia stays the geometry's, as
OpenRocket's).  The whole rocket adds them with the
parallel-axis rule, and the motor's mass falls as it burns (:func:`flight_table`).  Positions are
metres from the nose tip (call :func:`.layout.layout` first).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .components import (
    BodyTube, FinSet, InnerTube, LaunchLug, MassComponent, NoseCone, Parachute, PodSet, RailButton, Ring, ShockCord,
    Streamer, Transition, TubeFinSet,
)
from .layout import motor_mounts
from .shapes import radius, transition_radius


@dataclass(frozen=True)
class Mass:
    """A mass with its CG (m from the nose tip) and pitch inertia about that CG (kg m^2)."""

    mass: float
    cg: float
    inertia: float = 0.0

    def __add__(self, other: Mass) -> Mass:
        m = self.mass + other.mass
        if m <= 0:
            return Mass(0.0, 0.0, 0.0)
        cg = (self.mass * self.cg + other.mass * other.cg) / m
        i = (self.inertia + self.mass * (self.cg - cg) ** 2 + other.inertia + other.mass * (other.cg - cg) ** 2)
        return Mass(m, cg, i)


NONE = Mass(0.0, 0.0, 0.0)


def _shell(x, r_out, t, density, filled, x0) -> Mass:
    """A body of revolution (outer radius r_out(x)), hollow with wall t normal to the surface."""
    if filled or t <= 0:
        r_in = np.zeros_like(r_out) if filled else r_out
    else:
        slope = np.gradient(r_out, x)
        r_in = np.maximum(r_out - t * np.sqrt(1 + slope * slope), 0.0)
    area = math.pi * (r_out ** 2 - r_in ** 2)
    dm = density * area
    m = float(np.trapezoid(dm, x))
    if m <= 0:
        return NONE
    cg = float(np.trapezoid(dm * x, x)) / m
    i = float(np.trapezoid(dm * ((r_out ** 2 + r_in ** 2) / 4 + (x - cg) ** 2), x))
    return Mass(m, x0 + cg, i)


def tube(length, r_out, r_in, density, x0) -> Mass:
    """A cylindrical tube (or a disc, r_in = 0) from x0 to x0 + length."""
    m = density * math.pi * max(r_out ** 2 - r_in ** 2, 0.0) * length
    return Mass(m, x0 + length / 2, m * ((r_out ** 2 + r_in ** 2) / 4 + length ** 2 / 12))


def point(m, x0, length, r) -> Mass:
    """A solid cylinder of mass m (for mass components and packed recovery devices)."""
    return Mass(m, x0 + length / 2, m * (r * r / 4 + length * length / 12))


def _polygon_moments(pts):
    """Area, centroid and second moments (int x^2 dA, int y^2 dA about the origin) of a polygon."""
    a = cx = cy = ixx = iyy = 0.0
    n = len(pts)
    for k in range(n):
        x0, y0 = pts[k]
        x1, y1 = pts[(k + 1) % n]
        c = x0 * y1 - x1 * y0
        a += c
        cx += (x0 + x1) * c
        cy += (y0 + y1) * c
        ixx += (x0 * x0 + x0 * x1 + x1 * x1) * c
        iyy += (y0 * y0 + y0 * y1 + y1 * y1) * c
    a /= 2
    if abs(a) < 1e-18:
        return 0.0, 0.0, 0.0, 0.0, 0.0
    return abs(a), cx / (6 * a), cy / (6 * a), abs(ixx / 12), abs(iyy / 12)


def fin_planform(fins: FinSet):
    """The fin's (area, x centroid from the root's leading edge, y centroid, int x^2 dA, int y^2 dA)."""
    pts = fins.outline()
    xmin = min(p[0] for p in pts)
    return _polygon_moments([(x - xmin, y) for x, y in pts])


def _fins(fins: FinSet, body_radius: float) -> Mass:
    area, xc, yc, ix2, iy2 = fin_planform(fins)
    rho = fins.material.density
    mass_one = rho * area * fins.thickness_m
    tab = rho * fins.tab_height_m * fins.tab_length_m * fins.thickness_m
    n = fins.count
    m = n * (mass_one + tab)
    if m <= 0:
        return NONE
    x_tab = fins.tab_position_m + fins.tab_length_m / 2
    cg_local = (mass_one * xc + tab * x_tab) / (mass_one + tab)
    # about the set's CG: the spread along the axis, and half the radial spread (fins around the axis)
    i_axis = rho * fins.thickness_m * (ix2 - area * xc * xc) + mass_one * (xc - cg_local) ** 2
    r2 = body_radius ** 2 * area + 2 * body_radius * yc * area + iy2  # int (R + y)^2 dA
    i_radial = rho * fins.thickness_m * r2 / 2
    i_tab = tab * ((x_tab - cg_local) ** 2 + (body_radius - fins.tab_height_m / 2) ** 2 / 2)
    return Mass(m, fins.x + cg_local, n * (i_axis + i_radial + i_tab))


def own_mass(c, body_radius: float = 0.0, n: int = 2001) -> Mass:
    """The component's own mass properties, without what it holds (before overrides)."""
    rho = c.material.density
    if isinstance(c, NoseCone):
        x = np.linspace(0.0, c.length_m, n)
        m = _shell(x, radius(c.shape, c.shape_param, x, c.length_m, c.aft_radius_m), c.thickness_m, rho, c.filled,
                   c.x)
        if c.shoulder_length_m > 0 and c.shoulder_radius_m > 0:
            ri = max(c.shoulder_radius_m - c.shoulder_thickness_m, 0.0)
            m = m + tube(c.shoulder_length_m, c.shoulder_radius_m, ri, rho, c.x + c.length_m)
            if c.shoulder_capped:
                m = m + tube(c.shoulder_thickness_m, ri, 0.0, rho, c.x + c.length_m + c.shoulder_length_m
                             - c.shoulder_thickness_m)
        return m
    if isinstance(c, Transition):
        x = np.linspace(0.0, c.length_m, n)
        r = transition_radius(c.shape, c.shape_param, x, c.length_m, c.fore_radius_m, c.aft_radius_m)
        m = _shell(x, r, c.thickness_m, rho, c.filled, c.x)
        for end, x0 in (("fore", c.x - c.fore_shoulder_length_m), ("aft", c.x + c.length_m)):
            ln, rs, ts = (getattr(c, f"{end}_shoulder_length_m"), getattr(c, f"{end}_shoulder_radius_m"),
                          getattr(c, f"{end}_shoulder_thickness_m"))
            if ln > 0 and rs > 0:
                ri = max(rs - ts, 0.0)
                m = m + tube(ln, rs, ri, rho, x0)
                if getattr(c, f"{end}_shoulder_capped"):
                    m = m + tube(ts, ri, 0.0, rho, x0 if end == "fore" else x0 + ln - ts)
        return m
    if isinstance(c, (BodyTube, InnerTube)):
        return tube(c.length_m, c.outer_radius_m, max(c.outer_radius_m - c.thickness_m, 0.0), rho, c.x)
    if isinstance(c, TubeFinSet):
        one = tube(c.length_m, c.outer_radius_m, max(c.outer_radius_m - c.thickness_m, 0.0), rho, c.x)
        d = body_radius + c.outer_radius_m
        return Mass(one.mass * c.count, one.cg, c.count * (one.inertia + one.mass * d * d / 2))
    if isinstance(c, LaunchLug):
        one = tube(c.length_m, c.outer_radius_m, max(c.outer_radius_m - c.thickness_m, 0.0), rho, c.x)
        d = body_radius + c.outer_radius_m
        return Mass(one.mass * c.count, one.cg, c.count * (one.inertia + one.mass * d * d))
    if isinstance(c, RailButton):
        # a spool: two flanges of the outer diameter and a waist of the inner, about a third each
        r_o, r_i = c.outer_diameter_m / 2, c.inner_diameter_m / 2
        vol = math.pi * c.height_m * (2 * r_o * r_o + r_i * r_i) / 3
        m1 = rho * vol
        total = NONE
        for k in range(c.count):
            off = (k - (c.count - 1) / 2) * c.separation_m
            total = total + point(m1, c.x + off, c.outer_diameter_m, r_o)
        return total
    if isinstance(c, FinSet):
        return _fins(c, body_radius)
    if isinstance(c, Ring):
        return tube(c.length_m, c.outer_radius_m, c.inner_radius_m, rho, c.x)
    if isinstance(c, MassComponent):
        return point(c.mass_kg, c.x, c.length_m, c.radius_m)
    if isinstance(c, Parachute):
        m = (c.material.density * math.pi * c.diameter_m ** 2 / 4
             + c.line_count * c.line_length_m * c.line_material.density)
        return point(m, c.x, c.packed_length_m, c.packed_radius_m)
    if isinstance(c, Streamer):
        return point(c.material.density * c.strip_length_m * c.strip_width_m, c.x, c.packed_length_m,
                     c.packed_radius_m)
    if isinstance(c, ShockCord):
        return point(c.material.density * c.cord_length_m, c.x, c.packed_length_m, c.packed_radius_m)
    return NONE


def _with_cg(m: Mass, cg: float) -> Mass:
    return Mass(m.mass, cg, m.inertia)


def _override(c, m: Mass) -> Mass:
    if c.override_mass_kg is not None:
        # the inertia stays the geometry's, as OpenRocket keeps it (its stored flights show it)
        m = Mass(c.override_mass_kg, m.cg, m.inertia)
    if c.override_cg_m is not None:
        m = _with_cg(m, c.x + c.override_cg_m)
    return m


def component_mass(c, body_radius: float = 0.0) -> Mass:
    """The component with everything it holds, overrides applied."""
    r = body_radius
    if isinstance(c, (BodyTube, InnerTube)):
        r = c.outer_radius_m
    elif isinstance(c, NoseCone):
        r = c.aft_radius_m
    elif isinstance(c, Transition):
        r = max(c.fore_radius_m, c.aft_radius_m)
    own = own_mass(c, body_radius)
    if isinstance(c, PodSet):
        pod = NONE
        for ch in c.children:
            pod = pod + component_mass(ch, 0.0)
        if pod.mass <= 0:
            return NONE
        own = Mass(pod.mass * c.count, pod.cg, c.count * (pod.inertia + pod.mass * c.radial_offset_m ** 2 / 2))
        return _override(c, own) if c.override_subcomponents else own
    if isinstance(c, InnerTube) and c.tube_count > 1:
        # a cluster: each tube with its rings and blocks, spread on a ring around the axis
        one = _override(c, own)
        for ch in c.children:
            one = one + component_mass(ch, r)
        n = c.tube_count
        return Mass(one.mass * n, one.cg, n * (one.inertia + one.mass * cluster_spread(c)))
    if c.override_subcomponents:
        total = own
        for ch in c.children:
            total = total + component_mass(ch, r)
        return _override(c, total)
    total = _override(c, own)
    for ch in c.children:
        total = total + component_mass(ch, r)
    return total


def parts(rocket) -> list[tuple[str, Mass]]:
    """Each external component (with what it holds): name and mass properties."""
    return [(c.name, component_mass(c)) for c in rocket.external()]


def stage_mass(stage) -> Mass:
    """A stage with everything it holds, and its overrides (``override_subcomponents``: the mass is
    the whole stage's; else it adds to the parts, at the stage's middle).  A CG override is from the
    stage's fore end."""
    total = NONE
    for c in stage.components:
        total = total + component_mass(c)
    if not stage.components:
        return total
    x0 = stage.components[0].x
    x1 = stage.components[-1].x + stage.components[-1].length_m
    if stage.override_mass_kg is not None:
        if stage.override_subcomponents:
            total = Mass(stage.override_mass_kg, total.cg, total.inertia)
        else:
            total = total + Mass(stage.override_mass_kg, (x0 + x1) / 2, 0.0)
    if stage.override_cg_m is not None:
        total = _with_cg(total, x0 + stage.override_cg_m)
    return total


def structure(rocket) -> Mass:
    """The rocket without its motor."""
    total = NONE
    for stage in rocket.stages:
        total = total + stage_mass(stage)
    return total


def motor_mount(rocket):
    """The motor mount (the first tube marked as one; else the last inner tube, else the last body tube)."""
    mounts = motor_mounts(rocket)
    if mounts:
        return mounts[0]
    inner = [c for c in rocket.walk() if isinstance(c, InnerTube)]
    if inner:
        return inner[-1]
    tubes = [c for c in rocket.external() if isinstance(c, BodyTube)]
    return tubes[-1] if tubes else None


def motor_fore_x(rocket, motor_length: float) -> float:
    """Where the motor's fore end sits: the mount's aft end plus its overhang, less the motor's length."""
    mount = motor_mount(rocket)
    if mount is None:
        return rocket.external()[-1].x + rocket.external()[-1].length_m - motor_length
    return mount.x + mount.length_m + getattr(mount, "overhang_m", 0.0) - motor_length


def motor_mass(motor, mass_kg: float, fore_x: float) -> Mass:
    """The motor as a solid cylinder of its diameter and length (CG at its middle, as OpenRocket)."""
    r = motor.diameter_m / 2
    ln = motor.length_m
    return Mass(mass_kg, fore_x + ln / 2, mass_kg * (r * r / 4 + ln * ln / 12))


def cluster_ring(mount) -> float:
    """The radius of the ring a clustered inner tube's tubes sit on (m; 0 for one tube): its
    ``cluster_radius_m``, else adjacent tubes ``cluster_scale`` tube diameters apart, as OpenRocket's
    ring patterns."""
    n = mount.tube_count if isinstance(mount, InnerTube) else 1
    if n <= 1:
        return 0.0
    if mount.cluster_radius_m is not None:
        return mount.cluster_radius_m
    return mount.cluster_scale * mount.outer_radius_m / math.sin(math.pi / n)


def cluster_offsets(mount) -> list[tuple[float, float]]:
    """Each tube's (y, z) offset from the axis (m): the given positions, else the ring's, the first
    at ``cluster_rotation_deg`` from the y axis."""
    if not isinstance(mount, InnerTube) or mount.tube_count <= 1:
        return [(0.0, 0.0)]
    if mount.cluster_positions_m:
        return [(float(y), float(z)) for y, z in mount.cluster_positions_m]
    n, ring, a0 = mount.tube_count, cluster_ring(mount), math.radians(mount.cluster_rotation_deg)
    return [(ring * math.cos(a0 + 2 * math.pi * k / n), ring * math.sin(a0 + 2 * math.pi * k / n)) for k in range(n)]


def cluster_spread(mount) -> float:
    """The mean of r^2 / 2 over the cluster's tubes (m^2; r: a tube's distance from the axis): what a
    tube's mass adds to the pitch inertia per kg, averaged over the roll angle (R^2 / 2 on a ring)."""
    if not isinstance(mount, InnerTube) or mount.tube_count <= 1:
        return 0.0
    if not mount.cluster_positions_m:
        return cluster_ring(mount) ** 2 / 2
    return sum(y * y + z * z for y, z in cluster_offsets(mount)) / (2 * mount.tube_count)


def _check_cluster(c, inner: float, body_name: str) -> None:
    from ....core.errors import InputError

    pos = c.cluster_positions_m
    if pos is not None:
        ok = isinstance(pos, (list, tuple)) and len(pos) >= 1 and all(
            isinstance(p, (list, tuple)) and len(p) == 2 and all(
                isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in p) for p in pos)
        if not ok:
            raise InputError(f"{c.name}.cluster_positions_m", pos, "a list of (y, z) offsets from the axis in metres")
    if c.cluster_radius_m is not None and not (math.isfinite(c.cluster_radius_m) and c.cluster_radius_m > 0):
        raise InputError(f"{c.name}.cluster_radius_m", c.cluster_radius_m, "a finite ring radius > 0 (m)")
    field = "cluster_positions_m" if pos else "cluster_radius_m" if c.cluster_radius_m is not None else "cluster_scale"
    value = pos if pos else getattr(c, field)
    offs = cluster_offsets(c)
    reach = max(math.hypot(y, z) for y, z in offs) + c.outer_radius_m
    if reach > inner + 1e-9:
        raise InputError(f"{c.name}.{field}", value, f"a cluster inside {body_name}: its {c.tube_count} tubes reach "
                         f"{reach * 1000:.1f} mm from the axis, the body's inside is {inner * 1000:.1f} mm")
    given = pos is not None or c.cluster_radius_m is not None
    pairs = [math.hypot(a[0] - b[0], a[1] - b[1]) for i, a in enumerate(offs) for b in offs[i + 1:]] if given else []
    gap = min(pairs, default=math.inf)
    if gap < 2 * c.outer_radius_m - 1e-9:
        raise InputError(f"{c.name}.{field}", value, f"tubes that do not overlap: two of them are {gap * 1000:.1f} mm "
                         f"apart, a tube is {2000 * c.outer_radius_m:.1f} mm across")
    if pos and math.hypot(sum(y for y, _ in offs), sum(z for _, z in offs)) / len(offs) > 1e-6:
        raise InputError(f"{c.name}.cluster_positions_m", pos, "positions centred on the axis (their mean at (0, 0)): "
                         "the flight model has no thrust off the axis")


def check_clusters(rocket) -> None:
    """Refuse a cluster whose tubes do not fit inside the body tube that holds them (a tube's distance
    from the axis plus its outer radius beyond the body's inner radius), whose tubes overlap, or whose
    given positions are not centred on the axis."""
    for body in rocket.external():
        if not isinstance(body, BodyTube):
            continue
        inner = body.outer_radius_m - body.thickness_m
        for c in body.walk():
            if isinstance(c, InnerTube) and (c.tube_count > 1 or c.cluster_positions_m is not None
                                             or c.cluster_radius_m is not None):
                _check_cluster(c, inner, body.name)


def cluster_motors(mount, motor, mass_one: float, fore_x: float, count: int) -> Mass:
    """``count`` motors of ``mass_one`` each, on the mount's cluster: their pitch inertia about the
    axis adds m r^2 / 2 for each (:func:`cluster_spread`: exact for a ring of three or more about any
    lateral axis; otherwise averaged over the roll angle)."""
    one = motor_mass(motor, mass_one, fore_x)
    spread = cluster_spread(mount) if count > 1 else 0.0
    return Mass(count * one.mass, one.cg, count * (one.inertia + one.mass * spread))


def motor_count(rocket) -> int:
    """Motors the mount holds: one, or one per tube of a clustered inner tube."""
    mount = motor_mount(rocket)
    return mount.tube_count if isinstance(mount, InnerTube) else 1


def flight_table(rocket, motor, times) -> dict[str, np.ndarray]:
    """Mass, CG and pitch inertia (about the CG) of rocket and motors at each time."""
    check_clusters(rocket)
    s = structure(rocket)
    fore = motor_fore_x(rocket, motor.length_m)
    n = motor_count(rocket)
    mount = motor_mount(rocket)
    mm = np.asarray(motor.mass_at(np.asarray(times, float)), float)
    out = {"mass": np.empty(mm.size), "cg": np.empty(mm.size), "inertia": np.empty(mm.size)}
    for k, m in enumerate(mm):
        tot = s + cluster_motors(mount, motor, float(m), fore, n)
        out["mass"][k], out["cg"][k], out["inertia"][k] = tot.mass, tot.cg, tot.inertia
    return out
