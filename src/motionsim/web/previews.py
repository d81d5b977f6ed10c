"""The home page's previews: each program's default run, small, stored with the package.

A preview is the default run's payload (what ``/api/<name>/run`` answers, 300 points) or, for the
lander, an autopilot flight.  Computing the five on a fresh install means interpreting them while
their compiled code builds (core/firstrun.py), up to half a minute on two loaded cores; the home
page would show blank cards meanwhile.  So the previews are stored in ``previews/<name>.json``
beside this module and served at once; ``tests/test_web_previews.py`` checks that each stored
preview is what the current physics computes (regenerate with ``python -m motionsim.web.previews``).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from . import runner

FOLDER = Path(__file__).with_name("previews")
POINTS = 300
#: the programs of the home page, in its order
HOME = ("lander", "jump", "suspension", "rocket", "boat")
#: the lander's preview flight
LANDER_FLIGHT = {"autopilot": True, "seed": 7}


def compute(prog, hub=None) -> dict:
    """The preview of program ``prog`` computed now (the lander's with ``hub``, a LanderHub)."""
    if prog.session is not None:
        from .lander_session import LanderHub, _safe

        hub = hub or LanderHub(prog, logbook=None)
        flight = hub.new_flight(dict(LANDER_FLIGHT))
        flight.run_unpaced()
        return {"history": _safe(flight.history), "verdict": _safe(flight.adapter.verdict())}
    return runner.run_payload(prog, runner.run(prog, prog.params()), limit=POINTS)


def stored(name: str) -> dict | None:
    """The stored preview of program ``name``, or None."""
    path = FOLDER / f"{name}.json"
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def main(argv=None) -> int:
    """Write the home page's previews (``python -m motionsim.web.previews [names...]``)."""
    from .. import programs

    names = (sys.argv[1:] if argv is None else argv) or list(HOME)
    FOLDER.mkdir(exist_ok=True)
    for name in names:
        data = compute(programs.get(name))
        path = FOLDER / f"{name}.json"
        path.write_text(json.dumps(data, separators=(",", ":"), allow_nan=False) + "\n")
        print(f"wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
