"""The autopilot handed the controls mid-flight (issue 27): it lands when a landing is still possible and
says at once when it is not (the best-burn bound from the state and fuel at the handover)."""

import numpy as np
import pytest

from motionsim.models import lander as L


def _handovers(n, seed):
    """Handover states drawn around fair starts: any height below the start, slower, faster or climbing,
    off to the side, drifting, with 5-100 % of the fuel left (arrays as ``fair_arrays``)."""
    rng = np.random.default_rng(seed)
    st = L.fair_arrays(n, seed)
    V = -st["vspeed"]
    h = dict(st)
    h["altitude"] = 4.0 + (st["altitude"] - 4.0) * rng.uniform(0.02, 1.0, n)
    h["vspeed"] = rng.uniform(-1.2, 0.05, n) * V + rng.uniform(-2, 5, n)
    h["range"] = st["range"] * rng.uniform(-1, 1, n)
    h["hspeed"] = rng.uniform(-3, 3, n)
    h["fuel"] = st["fuel"] * rng.uniform(0.05, 1.0, n)
    h["mass"] = st["mass"] - st["fuel"] + h["fuel"]
    return h


def test_issue_handover_at_2182_m_with_28_percent_fuel():
    """It held -1 m/s from 2,182 m and ran dry; now it coasts to the last-moment burn and lands."""
    f = L.make_scenario("fair", 5)
    fuel = 0.28 * f.fuel_kg
    prm = f.replace(altitude_m=2182.0, vspeed_mps=-1.0, range_m=50.0, mass_kg=f.dry_kg + fuel, fuel_kg=fuel,
                    scenario="custom")
    s = L.LanderSession(prm)
    r = s.set_mode("autopilot")
    assert r["landable"] and s.notice is None and s.state()["notice"] is None
    s.run()
    v = s.result()
    assert v["outcome"] in ("perfect", "good") and v["fuel_left_kg"] > 0


def test_autopilot_mid_flight_lands_whenever_the_bound_leaves_a_margin():
    """2,000 handover states: every one the best burn lands with 80 % of the fuel and 90 % of the thrust
    (under 1 m/s) the autopilot lands well; none the bound rejects is landed well by it."""
    h = _handovers(2000, 3)
    lean = dict(h, fuel=0.8 * h["fuel"], mass=h["mass"] - 0.2 * h["fuel"], thrust=0.9 * h["thrust"])
    margin = L.bound_speeds(lean) < 1.0
    hopeless = L.bound_speeds(h) >= L.PASS_SPEED
    fl = L.fly_batch(h)
    print(f"\nhandovers: {100 * margin.mean():.1f} % landable with a margin, {100 * hopeless.mean():.1f} % hopeless; "
          f"the autopilot lands well {100 * fl['well'][margin].mean():.2f} % of the first")
    assert margin.sum() > 600 and hopeless.sum() > 300
    assert fl["well"][margin].all()
    assert fl["well"][hopeless].mean() < 0.01


@pytest.mark.parametrize("i", range(6))
def test_autopilot_says_at_once_when_no_landing_is_possible(i):
    """Switched on where the bound says no landing is possible, the session says so at once (``notice``,
    in the state and the HUD) and the flight indeed ends outside the pass line; where it is possible, nothing."""
    from motionsim.models.lander.hud import hud_lines

    h = _handovers(400, 11)
    b = L.bound_speeds(h)
    idx = np.where(b >= 6.0)[0][i]   # hopeless: the best burn hits at 6 m/s or more
    prm = L.LanderParams(mass_kg=h["mass"][idx], fuel_kg=h["fuel"][idx], max_thrust_n=h["thrust"][idx],
                         burn_rate_kg_per_ns=h["burn_rate"][idx], altitude_m=h["altitude"][idx],
                         vspeed_mps=h["vspeed"][idx], range_m=h["range"][idx], hspeed_mps=h["hspeed"][idx])
    s = L.LanderSession(prm)
    r = s.set_mode("autopilot")
    assert not r["landable"] and r["best_speed_mps"] == pytest.approx(b[idx], rel=1e-9)
    assert s.state()["notice"].startswith("AUTOPILOT: no landing is possible")
    assert any("no landing is possible" in ln for ln in hud_lines(s))
    s.run()
    assert s.result()["outcome"] in ("hard", "crash")
    s2 = L.LanderSession("fair", i)
    assert s2.set_mode("autopilot")["landable"] and s2.notice is None
