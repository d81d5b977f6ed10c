"""Studies over many rocket flights (no plotting here: see cli/rocket.py).

* :func:`best_angle`: the article's figure 3 study, the launcher elevation
  that gives the highest apogee for each steady wind.
* :func:`dispersion`: Monte Carlo over wind (speed and direction), launcher
  elevation, motor impulse, mass and drag coefficient; landing points and
  their 1- and 2-sigma ellipses (:mod:`.dispersion`).

Both run their flights on ``core.batch.run_batch``: the same compiled physics
as a single flight.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...core.errors import InputError
from .dispersion import SPREADS, Dispersion, dispersion  # noqa: F401 (the studies in one place)
from .physics import RocketParams, motor_of
from .runs import run, run_many

#: the best-angle study's defaults, the CLI's and the web study page's: the winds (m/s), the
#: elevations searched (low, high, step in deg) and the finer step around the best one
WINDS = "0:10:2"
ANGLES = (60.0, 120.0, 1.0)
REFINE = 0.1
#: the method and step of the study's flights (the rocket program's defaults)
METHOD, DT = "seed-pc2", 0.01


def parse_range(text: str, name: str = "winds") -> list[float]:
    """``5``, ``0,2,5`` or ``start:stop:step`` (stop included)."""
    text = str(text).strip()
    try:
        if ":" in text:
            parts = [float(s) for s in text.split(":")]
            if len(parts) == 2:
                parts.append(1.0)
            if len(parts) != 3:
                raise ValueError
            a, b, s = parts
            if s <= 0 or b < a or not all(math.isfinite(v) for v in parts):
                raise ValueError
            n = int(math.floor((b - a) / s + 1e-9)) + 1
            if n > 1000:
                raise ValueError
            return [a + i * s for i in range(n)]
        vals = [float(s) for s in text.split(",") if s.strip()]
        if not vals or not all(math.isfinite(v) for v in vals):
            raise ValueError
        return vals
    except ValueError:
        raise InputError(name, text, "a number, a list a,b,c or a range start:stop:step (stop included, step > 0)") from None


@dataclass
class BestAngleRow:
    wind_mps: float
    best_angle_deg: float
    apogee_m: float
    vertical_apogee_m: float

    @property
    def tilt_downwind_deg(self) -> float:
        return self.best_angle_deg - 90.0

    def as_dict(self):
        return {"wind_mps": self.wind_mps, "best_angle_deg": self.best_angle_deg,
                "tilt_downwind_deg": self.tilt_downwind_deg, "apogee_m": self.apogee_m,
                "vertical_apogee_m": self.vertical_apogee_m,
                "gain_m": self.apogee_m - self.vertical_apogee_m}


def _horizon(base: RocketParams, method, dt) -> float:
    """A flight time long enough to pass apogee at any elevation studied (from the vertical flight)."""
    res = run(base.replace(angle_deg=90.0, wind_mps=0.0, parachute_diameter_m=None), method=method, dt=dt)
    ap = res.event("apogee")
    return (ap.t if ap else base.t_end_s) * 1.3 + 2.0


def _apogees(out, missing=-np.inf):
    """Each flight's apogee, ``missing`` for a flight still climbing at the end (it cannot be the best)."""
    return np.where(np.isfinite(out["apogee_time_s"]), out["apogee_m"], missing)


def describe_best_angle(base: RocketParams, winds, lo=ANGLES[0], hi=ANGLES[1], step=ANGLES[2], refine=REFINE,
                        method=None, dt=None) -> str:
    """What a best-angle study runs, in one line: the CLI prints it and the web study page shows it."""
    m = motor_of(base)
    who = m.maker if m.designation == base.motor else f"{m.designation}, {m.maker}"
    ws = ", ".join(f"{float(w):g}" for w in winds)
    return (f"best elevation: motor {base.motor} ({who}, {m.total_impulse:.3g} N s), dry mass "
            f"{base.dry_mass_kg * 1000:.4g} g, no parachute; wind {ws} m/s; elevations {lo:g}-{hi:g} deg every "
            f"{step:g} deg, then every {refine:g} deg around the best; {method or METHOD}, dt {dt or DT:g} s")


def best_angle(base: RocketParams, winds, lo=ANGLES[0], hi=ANGLES[1], step=ANGLES[2], method=METHOD, dt=DT,
               refine=REFINE):
    """For each wind: the elevation (deg from the +x axis; > 90 leans downwind) maximising apogee.

    A grid at ``step`` degrees, then a finer grid (``refine``) around the best point.
    """
    if not (1.0 <= lo < hi <= 179.0):
        raise InputError("angles", f"{lo}:{hi}", "1 <= low < high <= 179 degrees")
    base = base.replace(parachute_diameter_m=None)  # apogee is never cut short by a recovery device
    t1 = min(_horizon(base, method, dt), base.t_end_s)
    coarse = np.arange(lo, hi + 1e-9, step)
    rows = []
    grids = {}
    for w in winds:
        plist = [base.replace(angle_deg=float(a), wind_mps=float(w)) for a in coarse]
        ap = _apogees(run_many(plist, method=method, dt=dt, t1=t1))
        i = int(np.argmax(ap))
        fine = np.arange(max(lo, coarse[i] - step), min(hi, coarse[i] + step) + 1e-9, refine)
        plist = [base.replace(angle_deg=float(a), wind_mps=float(w)) for a in fine]
        apf = _apogees(run_many(plist, method=method, dt=dt, t1=t1))
        j = int(np.argmax(apf))
        vert = _apogees(run_many([base.replace(angle_deg=90.0, wind_mps=float(w))], method=method, dt=dt, t1=t1),
                        np.nan)[0]
        rows.append(BestAngleRow(float(w), float(round(fine[j], 6)), float(apf[j]), float(vert)))
        grids[float(w)] = (coarse.copy(), ap.copy())
    return rows, grids

