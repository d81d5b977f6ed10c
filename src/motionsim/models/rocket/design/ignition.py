"""What lights a stage's motor: the ignition events a staged flight flies (a stage's
``ignition_event``, a stored simulation's, or the ``stage_ignitions`` flag), read from their text."""

from __future__ import annotations

import math

#: what lights a stage's motor above the lowest: the ejection charge of the motor below (OpenRocket's
#: automatic), or that motor's burnout, plus the stage's ignition delay; or ``launch`` plus the delay
#: (an air-start at a time of the flight, at or after the burnout of the motor below)
IGNITIONS = ("automatic", "ejection_charge", "burnout", "launch")
#: an ignition at an altitude on the way up (``altitude 150``: m above the site), before its delay
ALTITUDE = "altitude"


def ignition_event(text) -> tuple | None:
    """An ignition event's name and altitude: (one of IGNITIONS, None), or ("altitude", h m) for
    ``altitude <h>``; None: not an ignition event."""
    words = str(text).split()
    if len(words) == 1 and words[0] in IGNITIONS:
        return words[0], None
    if len(words) == 2 and words[0] == ALTITUDE:
        try:
            h = float(words[1])
        except ValueError:
            return None
        return (ALTITUDE, h) if math.isfinite(h) and 0.0 < h < 1e5 else None
    return None
