"""Is every random start landable?  The best-burn bound against the autopilot (issue 4, must show).

Batches run compiled and in parallel through core.batch.run_batch (the
autopilot's guidance is called from the model's deriv), 0.01 s steps as the game.
Marked slow (statistical) but they run in CI: nothing deselects them.
"""

import numpy as np
import pytest

from motionsim.models import lander as L


@pytest.mark.slow
def test_classic_starts_landable_fraction_and_autopilot():
    """2,000 seeded classic starts at S = 1.3: landable by the bound, and the autopilot lands >= 99 % of those."""
    s = L.landability_study(2000, seed=1, kind="classic", safety=1.3)
    print(f"\nclassic starts (listing 1, S = 1.3, n = 2000): landable by the best-burn bound {100 * s['landable']:.1f} %, "
          f"autopilot lands well {100 * s['autopilot_well']:.1f} % of all, "
          f"{100 * s['autopilot_well_of_landable']:.2f} % of the landable ones; "
          f"{s['autopilot_well_not_landable']} landed that the bound calls unlandable")
    assert 0.78 < s["landable"] < 0.86          # SEED-NOTES: about 82 %, not "always"
    assert s["autopilot_well_of_landable"] >= 0.99


@pytest.mark.slow
def test_fair_starts_all_landable_and_autopilot():
    """10,000 seeded fair starts: every one landable by the bound; the autopilot lands >= 99.5 % well."""
    starts = L.fair_arrays(10000, seed=2)
    b = L.bound_speeds(starts)
    fl = L.fly_batch(starts)
    landable = b < L.PASS_SPEED
    print(f"\nfair starts (n = 10000): landable by the bound {100 * landable.mean():.2f} %, "
          f"autopilot lands well {100 * fl['well'].mean():.2f} % "
          f"(median touchdown {np.median(fl['speed']):.2f} m/s, median fuel left {np.median(fl['fuel_left']):.0f} kg)")
    assert landable.all()
    assert fl["well"].mean() >= 0.995
    assert np.all(np.isfinite(fl["t"]))
