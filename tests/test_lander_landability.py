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
    """10,000 seeded fair starts: every one landable by the bound, and landed well by the autopilot."""
    starts = L.fair_arrays(10000, seed=2)
    b = L.bound_speeds(starts)
    fl = L.fly_batch(starts)
    landable = b < L.PASS_SPEED
    print(f"\nfair starts (n = 10000): landable by the bound {100 * landable.mean():.2f} %, "
          f"autopilot lands well {100 * fl['well'].mean():.2f} % "
          f"(median touchdown {np.median(fl['speed']):.2f} m/s, median fuel left {np.median(fl['fuel_left']):.0f} kg)")
    assert landable.all()
    assert fl["well"].all()
    assert np.all(np.isfinite(fl["t"]))


def test_fair_starts_fair_to_a_human(monkeypatch):
    """Issue 27: every fair start gives 3 s before a full burn is needed, and is landed by the autopilot
    (all) and by the model of a human (0.5 s reaction, nothing for the first 3 s; at least 99 %).
    The same human model on starts drawn without the lead and the hover fuel (as before issue 27)
    fails often: the check can fail."""
    starts = L.fair_arrays(400, seed=7)
    lead = L.full_burn_leads(starts)
    assert lead.min() >= 3.0
    assert L.fly_batch(starts)["well"].all()
    hu = L.fly_human(starts)
    assert hu["well"].mean() >= 0.99
    from motionsim.models.lander import scenarios

    monkeypatch.setattr(scenarios, "FAIR_LEAD_S", 0.0)
    monkeypatch.setattr(scenarios, "FAIR_HOVER_S", 0.0)
    old = L.fair_arrays(400, seed=7)
    assert (L.full_burn_leads(old) < 1.0).mean() > 0.02
    assert L.fly_human(old)["well"].mean() < 0.95


def test_issue_seed_is_fair_now():
    """``--seed 1028941247`` started at 10.5 m falling at 9 m/s (lost in 0.68 s); now it has the lead."""
    prm = L.make_scenario("fair", 1028941247)
    lead = L.full_burn_lead(prm.altitude_m, prm.vspeed_mps, prm.mass_kg, prm.fuel_kg, prm.max_thrust_n, prm.burn_rate,
                            prm.gravity_mps2, prm.land_alt_m)
    assert lead >= 3.0
    s = L.LanderSession(prm)
    assert not s.state()["low_fuel"]
