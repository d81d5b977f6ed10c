"""The rocket's side view as polygons (metres; x aft from the nose tip, y up), as OpenRocket's
design view draws it: the airframe's profile, the fins seen from the side, the inner parts and
the motor outlined.  The CLI's plot and the web page both draw these same shapes.
"""

from __future__ import annotations

import math

import numpy as np

from .components import (
    BodyTube, FinSet, InnerTube, LaunchLug, MassComponent, NoseCone, Parachute, PodSet, RailButton, Ring, ShockCord,
    Streamer, Transition, TubeFinSet,
)
from .layout import aft_radius, length, reference_radius
from .mass import motor_fore_x
from .shapes import radius, transition_radius


def _profile(c, n=40):
    """Upper profile (x, r) of an external component, from its fore to its aft end."""
    if isinstance(c, NoseCone):
        x = np.linspace(0.0, c.length_m, n)
        return x, radius(c.shape, c.shape_param, x, c.length_m, c.aft_radius_m)
    if isinstance(c, Transition):
        x = np.linspace(0.0, c.length_m, n)
        return x, transition_radius(c.shape, c.shape_param, x, c.length_m, c.fore_radius_m, c.aft_radius_m)
    return np.array([0.0, c.length_m]), np.array([c.outer_radius_m, c.outer_radius_m])


def _closed(x, r, x0=0.0, y0=0.0):
    xs = np.concatenate([x, x[::-1]]) + x0
    ys = np.concatenate([r, -r[::-1]]) + y0
    return [[float(a), float(b)] for a, b in zip(xs, ys)]


def _rect(x0, x1, y0, y1):
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


def _airframe(components, y0, shapes):
    for c in components:
        if isinstance(c, (NoseCone, BodyTube, Transition)):
            x, r = _profile(c)
            shapes.append({"kind": c.kind, "name": c.name, "points": _closed(x, r, c.x, y0), "inner": False})
            _attached(c, aft_radius(c) or 0.0, y0, shapes)


def _attached(parent, body_r, y0, shapes):
    for ch in parent.children:
        if isinstance(ch, FinSet):
            pts = ch.outline()
            xmin = min(p[0] for p in pts)
            for k in range(ch.count):
                phi = 2 * math.pi * k / ch.count
                c = math.cos(phi)
                if abs(c) < 0.3:
                    continue
                shapes.append({"kind": "fin", "name": ch.name, "inner": False, "points": [
                    [float(ch.x + x - xmin), float(y0 + math.copysign(body_r, c) + y * c)] for x, y in pts]})
        elif isinstance(ch, TubeFinSet):
            ro = ch.outer_radius_m
            for sign in (1, -1):
                yc = y0 + sign * (body_r + ro)
                shapes.append({"kind": "tubefin", "name": ch.name, "inner": False,
                               "points": _rect(ch.x, ch.x + ch.length_m, yc - ro, yc + ro)})
        elif isinstance(ch, LaunchLug):
            shapes.append({"kind": "launchlug", "name": ch.name, "inner": False, "points": _rect(
                ch.x, ch.x + ch.length_m, y0 + body_r, y0 + body_r + 2 * ch.outer_radius_m)})
        elif isinstance(ch, RailButton):
            for k in range(ch.count):
                xc = ch.x + (k - (ch.count - 1) / 2) * ch.separation_m
                shapes.append({"kind": "railbutton", "name": ch.name, "inner": False, "points": _rect(
                    xc - ch.outer_diameter_m / 2, xc + ch.outer_diameter_m / 2, y0 + body_r, y0 + body_r + ch.height_m)})
        elif isinstance(ch, PodSet):
            for sign in (1, -1) if ch.count > 1 else (1,):
                _airframe(ch.children, y0 + sign * ch.radial_offset_m, shapes)
            continue
        elif isinstance(ch, (InnerTube, Ring)):
            ro = ch.outer_radius_m
            shapes.append({"kind": ch.kind, "name": ch.name, "inner": True,
                           "points": _rect(ch.x, ch.x + ch.length_m, y0 - ro, y0 + ro)})
        elif isinstance(ch, (MassComponent, Parachute, Streamer, ShockCord)):
            ln = ch.length_m if isinstance(ch, MassComponent) else ch.packed_length_m
            rr = ch.radius_m if isinstance(ch, MassComponent) else ch.packed_radius_m
            shapes.append({"kind": ch.kind, "name": ch.name, "inner": True,
                           "points": _rect(ch.x, ch.x + ln, y0 - rr, y0 + rr)})
        if ch.children:
            _attached(ch, body_r, y0, shapes)


def side_view(rocket, motor=None) -> dict:
    """{"shapes": [{kind, name, points, inner}], "length_m", "radius_m"}; the motor (if given) is a
    shape of kind "motor"."""
    shapes: list = []
    _airframe(rocket.external(), 0.0, shapes)
    if motor is not None:
        fore = motor_fore_x(rocket, motor.length_m)
        r = motor.diameter_m / 2
        shapes.append({"kind": "motor", "name": motor.designation, "inner": True,
                       "points": _rect(fore, fore + motor.length_m, -r, r)})
    return {"shapes": shapes, "length_m": length(rocket), "radius_m": reference_radius(rocket)}
