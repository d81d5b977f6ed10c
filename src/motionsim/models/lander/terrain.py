"""The ground the LEM comes down on: a flat landing field around the base, hills beyond it.

``terrain_height(x)`` (m above the base's level, at range x m) is a plain scalar compiled function:
the touchdown event of the physics (``physics.events``, when the ``terrain`` flag is set) fires when
the legs reach it, so the single run, the real-time game and a batch meet the same ground, and the
web page draws the profile the server samples from it (:func:`profile`).  The field is flat for
``|x| <= FIELD_M`` (the seed's pass line, 128 m, lies inside it); beyond, the hills rise over
``RAMP_M`` to a sum of three sines (heights from about -9 to 45 m).  Legs that come down on ground
steeper than ``SLOPE_LIMIT`` tip the LEM over: a crash, whatever the speed (:func:`contact`).
"""

from __future__ import annotations

import math

from ...core.jit import njit

FIELD_M = 150.0       # half-width of the flat landing field around the base
RAMP_M = 80.0         # the hills grow to their full height over this distance beyond the field
SLOPE_LIMIT = 0.2     # steepest ground the legs stand on (rise per metre, about 11 degrees)


@njit(cache=True)
def terrain_height(x):
    """Height of the ground (m, up positive, 0 at the base) at range ``x`` m."""
    a = abs(x)
    if a <= FIELD_M:
        return 0.0
    f = min(1.0, (a - FIELD_M) / RAMP_M)
    return f * (18.0 + 9.0 * math.sin(x / 41.0) + 6.0 * math.sin(x / 17.3 + 1.0) + 12.0 * math.sin(x / 173.0 + 2.0))


def terrain_slope(x: float, dx: float = 0.25) -> float:
    """The ground's slope (rise per metre) at range ``x``: a central difference of :func:`terrain_height`."""
    return (terrain_height(x + dx) - terrain_height(x - dx)) / (2.0 * dx)


def profile(x_lo: float, x_hi: float, step: float = 4.0) -> dict:
    """The ground sampled for drawing: ``{"x": [...], "h": [...], "field_m", "slope_limit"}`` (JSON-ready)."""
    n = max(2, int(math.ceil((x_hi - x_lo) / step)) + 1)
    xs = [x_lo + (x_hi - x_lo) * i / (n - 1) for i in range(n)]
    return {"x": [round(x, 3) for x in xs], "h": [round(float(terrain_height(x)), 3) for x in xs],
            "field_m": FIELD_M, "slope_limit": SLOPE_LIMIT}


def contact(summary: dict, range_m: float) -> dict:
    """A touchdown's summary with the ground it met: ``ground_m``, ``ground_slope_deg``; a crash on a slope.

    Ground steeper than ``SLOPE_LIMIT`` tips the LEM over: the outcome becomes "crash" with score 0
    and ``terrain_crash`` true.
    """
    s = terrain_slope(range_m)
    out = dict(summary, ground_m=round(float(terrain_height(range_m)), 3),
               ground_slope_deg=round(math.degrees(math.atan(abs(s))), 2), terrain_crash=False)
    if abs(s) > SLOPE_LIMIT:
        if "score_parts" in out:
            out["score_parts"] = {k: 0 for k in out["score_parts"]}
        out.update(outcome="crash", score=0, terrain_crash=True,
                   message=f"You came down on a {out['ground_slope_deg']:.0f} degree slope off the landing field: "
                           "the LEM tipped over.")
    return out
