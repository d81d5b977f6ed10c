"""Where each part sits: positions from the nose tip and "auto" radii resolved, as OpenRocket does.

:func:`layout` sets each component's ``x`` (its fore end, metres aft of the nose tip) and fills the
radii left ``None``; afterwards every number the mass and aerodynamics need is explicit.
"""

from __future__ import annotations

import math

from ....core.errors import InputError
from .components import BodyTube, Component, InnerTube, NoseCone, PodSet, Ring, Rocket, Transition, TubeFinSet


def fore_radius(c) -> float | None:
    if isinstance(c, NoseCone):
        return 0.0
    if isinstance(c, BodyTube):
        return c.outer_radius_m
    if isinstance(c, Transition):
        return c.fore_radius_m
    return None


def aft_radius(c) -> float | None:
    if isinstance(c, NoseCone):
        return c.aft_radius_m
    if isinstance(c, BodyTube):
        return c.outer_radius_m
    if isinstance(c, Transition):
        return c.aft_radius_m
    return None


def _resolve_radii(ext: list, where: str):
    """Fill auto radii from the neighbours (forward first, then backward), as OpenRocket."""
    for _ in range(len(ext) + 1):
        changed = False
        for i, c in enumerate(ext):
            prev = ext[i - 1] if i > 0 else None
            nxt = ext[i + 1] if i + 1 < len(ext) else None
            if isinstance(c, BodyTube) and c.outer_radius_m is None:
                r = (aft_radius(prev) if prev is not None else None) or (fore_radius(nxt) if nxt is not None else None)
                if r:
                    c.outer_radius_m = r
                    changed = True
            elif isinstance(c, NoseCone) and c.aft_radius_m is None and nxt is not None and fore_radius(nxt):
                c.aft_radius_m = fore_radius(nxt)
                changed = True
            elif isinstance(c, Transition):
                if c.fore_radius_m is None and prev is not None and aft_radius(prev):
                    c.fore_radius_m = aft_radius(prev)
                    changed = True
                if c.aft_radius_m is None and nxt is not None and fore_radius(nxt):
                    c.aft_radius_m = fore_radius(nxt)
                    changed = True
        if not changed:
            break
    for c in ext:
        for r in ("outer_radius_m", "aft_radius_m", "fore_radius_m"):
            if hasattr(c, r) and getattr(c, r) is None:
                raise InputError(f"{c.name}.{r}", "auto", f"{where}a radius: no neighbouring tube to take it from")


def _place(child: Component, parent_x: float, parent_len: float, prev: Component | None) -> float:
    ln = child.length_along
    how, pos = child.position_from, child.position
    if how == "top":
        return parent_x + pos
    if how == "middle":
        return parent_x + (parent_len - ln) / 2 + pos
    if how == "bottom":
        return parent_x + parent_len - ln + pos
    if how == "after":
        return (prev.x + prev.length_along if prev is not None else parent_x) + pos
    return pos  # absolute


def inner_radius_of(c) -> float:
    """The radius inside a tube-like parent (where its inner parts fit)."""
    if isinstance(c, BodyTube):
        return c.outer_radius_m - c.thickness_m
    if isinstance(c, InnerTube):
        return c.outer_radius_m - c.thickness_m
    if isinstance(c, Ring) and c.ring == "tubecoupler":
        return c.inner_radius_m or 0.0
    if isinstance(c, NoseCone):
        return max(c.shoulder_radius_m - c.shoulder_thickness_m, 0.0)
    if isinstance(c, Transition):
        return max(c.aft_radius_m - c.thickness_m, 0.0)
    return 0.0


def _children(parent: Component, body_radius: float):
    """Place the children of ``parent`` (already placed) and resolve their auto radii."""
    plen = parent.length_along
    prev = None
    for ch in parent.children:
        ch.x = _place(ch, parent.x, plen, prev)
        prev = ch
        if isinstance(ch, TubeFinSet) and ch.outer_radius_m is None:
            s = math.sin(math.pi / ch.count)
            ch.outer_radius_m = body_radius * s / (1 - s) if ch.count > 1 else body_radius
        if isinstance(ch, Ring):
            if ch.outer_radius_m is None:
                ch.outer_radius_m = inner_radius_of(parent)
            if ch.inner_radius_m is None and ch.thickness_m is not None:
                ch.inner_radius_m = max(ch.outer_radius_m - ch.thickness_m, 0.0)
            if ch.inner_radius_m is None:
                ch.inner_radius_m = _inner_tube_radius_at(parent, ch) if ch.ring in ("centeringring", "engineblock",
                                                                                    "tubecoupler") else 0.0
                if ch.ring == "tubecoupler" and ch.inner_radius_m == 0.0:
                    ch.inner_radius_m = max(ch.outer_radius_m - 0.0008, 0.0)
            if ch.inner_radius_m > ch.outer_radius_m + 1e-12:
                raise InputError(f"{ch.name}.inner_radius_m", ch.inner_radius_m,
                                 f"an inner radius below the outer radius {ch.outer_radius_m:g} m")
        if isinstance(ch, PodSet):
            x = ch.x
            for pc in ch.children:
                pc.x = x
                x += pc.length_along
            _resolve_radii(ch.children, f"{ch.name}: ")
            for pc in ch.children:
                _children(pc, aft_radius(pc) or 0.0)
            continue
        if ch.children:
            r = ch.outer_radius_m if isinstance(ch, (InnerTube, Ring)) else body_radius
            _children(ch, r or 0.0)


def _inner_tube_radius_at(parent, ring) -> float:
    """The outer radius of an inner tube that overlaps the ring (0: none: a bulkhead-like disc)."""
    best = 0.0
    for sib in parent.children:
        if isinstance(sib, InnerTube) and sib.x - 1e-9 <= ring.x + ring.length_m and ring.x <= sib.x + sib.length_m + 1e-9:
            best = max(best, sib.outer_radius_m)
    if best == 0.0:
        # OpenRocket's auto inner radius takes the mount tube even when not overlapping, if there is one
        for sib in parent.children:
            if isinstance(sib, InnerTube):
                best = max(best, sib.outer_radius_m)
    return best


def layout(rocket: Rocket) -> Rocket:
    """Place every component and fill auto radii (in place; returns the rocket)."""
    ext = rocket.external()
    if not ext:
        raise InputError("design", "no components", "a rocket with at least a nose cone or a body tube")
    _resolve_radii(ext, "")
    x = 0.0
    for c in ext:
        c.x = x
        x += c.length_m
    for c in ext:
        _children(c, aft_radius(c) if not isinstance(c, Transition) else max(c.fore_radius_m, c.aft_radius_m))
    return rocket


def length(rocket: Rocket) -> float:
    """The airframe's length, nose tip to the aft end of the last external component."""
    ext = rocket.external()
    return ext[-1].x + ext[-1].length_m if ext else 0.0


def reference_radius(rocket: Rocket) -> float:
    """OpenRocket's reference ("maximum"): the largest external radius."""
    r = 0.0
    for c in rocket.external():
        r = max(r, fore_radius(c) or 0.0, aft_radius(c) or 0.0)
    return r


def motor_mounts(rocket: Rocket):
    """The components that hold a motor (inner tubes or body tubes marked ``motor_mount``)."""
    return [c for c in rocket.walk() if isinstance(c, (InnerTube, BodyTube)) and c.motor_mount]

