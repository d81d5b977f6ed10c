"""Is every random start of listing 1 landable?  The best-burn bound, the autopilot and a human over many starts.

    PYTHONPATH=src python3 benchmarks/lander_landability.py [--n 100000] [--safety 1.3] [--dt 0.01]

For the listing's own random start (lines 110-230, line 150 read as 64*RND)
and for the fair start (landable by construction) it reports the fraction that
the best possible burn (coast, then full thrust at the last moment, with the
horizontal fuel held back) can land at all, and the fraction the autopilot
lands well (speed < 3 m/s, |range| < 128 m), flown in one compiled parallel
batch (core.batch.run_batch) at the game's 0.01 s step.  It also reports the
lead (how long the LEM can coast before a full burn is needed) and the fraction
a model of a human lands well (``studies.fly_human``: nothing for the first
3 s, then a 0.5 s reaction delay, 10 % throttle steps, braking at 60 % of the
engine's deceleration).  A fair start must give every pilot 3 s of lead; the
autopilot must land all of them and the human model at least 99 %.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from motionsim.models import lander as L


def study(kind, n, seed, safety, dt):
    t0 = time.perf_counter()
    starts = (L.classic_arrays if kind == "classic" else L.fair_arrays)(n, seed, safety)
    t1 = time.perf_counter()
    b = L.bound_speeds(starts)
    t2 = time.perf_counter()
    fl = L.fly_batch(starts, dt=dt)
    t3 = time.perf_counter()
    hu = L.fly_human(starts, dt=dt)
    t4 = time.perf_counter()
    lead = L.full_burn_leads(starts)
    land = b < L.PASS_SPEED
    well = fl["well"]
    return {
        "start": kind, "n": n, "seed": seed, "safety": safety, "dt_s": dt,
        "landable_pct": round(100 * land.mean(), 2),
        "autopilot_well_pct": round(100 * well.mean(), 2),
        "autopilot_well_of_landable_pct": round(100 * well[land].mean(), 3) if land.any() else None,
        "autopilot_well_but_not_landable": int((well & ~land).sum()),
        "median_touchdown_speed_mps": round(float(np.nanmedian(fl["speed"][well])), 3) if well.any() else None,
        "human_well_pct": round(100 * hu["well"].mean(), 2),
        "lead_min_s": round(float(lead.min()), 3), "lead_under_1s_pct": round(100 * (lead < 1.0).mean(), 2),
        "lead_under_3s_pct": round(100 * (lead < 3.0).mean(), 2),
        "seconds": {"draw": round(t1 - t0, 2), "bound": round(t2 - t1, 2), "fly": round(t3 - t2, 2),
                    "human": round(t4 - t3, 2)},
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--safety", type=float, default=1.3)
    ap.add_argument("--dt", type=float, default=0.01)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    res = [study(k, a.n, a.seed, a.safety, a.dt) for k in ("classic", "fair")]
    if a.json:
        print(json.dumps(res, indent=2))
        return
    for r in res:
        print(f"{r['start']:8s} n={r['n']}: landable by the best-burn bound {r['landable_pct']:6.2f} %, "
              f"autopilot lands well {r['autopilot_well_pct']:6.2f} % "
              f"({r['autopilot_well_of_landable_pct']} % of the landable ones; "
              f"{r['autopilot_well_but_not_landable']} landed that the bound rejects); the human model lands well "
              f"{r['human_well_pct']:6.2f} %; lead before a full burn: least {r['lead_min_s']} s, under 1 s "
              f"{r['lead_under_1s_pct']} %, under 3 s {r['lead_under_3s_pct']} %  [{r['seconds']}]")


if __name__ == "__main__":
    main()
