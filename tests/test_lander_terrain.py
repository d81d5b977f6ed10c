"""The lander's ground (models/lander/terrain.py): a flat field, hills beyond, met by the physics' own event."""

import math

import pytest

from motionsim.models.lander import MODEL, LanderParams, LanderSession
from motionsim.models.lander import terrain as T


def test_the_field_is_flat_and_the_hills_rise_beyond_it():
    assert all(T.terrain_height(x) == 0.0 for x in (-150.0, -60.0, 0.0, 99.0, 150.0))
    assert T.terrain_height(300.0) == pytest.approx(16.111, abs=1e-3)   # 18 + 9 sin(300/41) + 6 sin(...) + 12 sin(...)
    x = 300.0
    expect = 18 + 9 * math.sin(x / 41) + 6 * math.sin(x / 17.3 + 1) + 12 * math.sin(x / 173 + 2)
    assert T.terrain_height(x) == pytest.approx(expect, rel=1e-12)
    prof = T.profile(-400.0, 400.0, 4.0)
    assert len(prof["x"]) == 201 and prof["h"][100] == 0.0
    assert prof["h"][-1] == pytest.approx(T.terrain_height(400.0), abs=1e-3)


def hold(x, terrain):
    """A slow vertical descent (the assist holds -1 m/s) at range x, no side thrust."""
    prm = LanderParams(altitude_m=120.0, vspeed_mps=-1.0, range_m=x, burn_rate_kg_per_ns=0.0, terrain=terrain,
                       assist=True, vs_cmd_mps=-1.0)
    return LanderSession(prm).run()


def test_a_slope_off_the_field_is_a_crash_at_any_speed():
    x = 300.0                                    # a 20-degree flank: slope 0.36 > 0.2
    assert abs(T.terrain_slope(x)) > T.SLOPE_LIMIT
    flat = hold(x, terrain=False).result()
    hilly = hold(x, terrain=True)
    r = hilly.result()
    assert flat["outcome"] == "long walk" and flat["altitude_m"] == pytest.approx(4.0)
    assert r["touchdown_speed_mps"] == pytest.approx(1.0, abs=1e-6)
    assert r["outcome"] == "crash" and r["terrain_crash"] and r["score"] == 0
    assert r["altitude_m"] == pytest.approx(4.0 + T.terrain_height(x), abs=1e-6)   # legs on the ground
    assert r["flight_time_s"] < flat["flight_time_s"] - 10                          # the hill is 16 m up


def test_a_gentle_valley_floor_is_no_crash_and_the_field_is_unchanged():
    r = hold(400.0, terrain=True).result()      # slope 0.05
    assert r["outcome"] == "long walk" and not r["terrain_crash"]
    assert r["altitude_m"] == pytest.approx(4.0 + T.terrain_height(400.0), abs=1e-6)
    a, b = hold(5.0, terrain=True).result(), hold(5.0, terrain=False).result()
    assert a["outcome"] == b["outcome"] == "good"   # 1 m/s: just outside "perfect"
    assert a["flight_time_s"] == b["flight_time_s"]


def test_the_compiled_event_meets_the_same_ground():
    from motionsim.core.simulate import simulate

    prm = LanderParams(altitude_m=120.0, vspeed_mps=-1.0, range_m=300.0, burn_rate_kg_per_ns=0.0, terrain=True,
                       assist=True, vs_cmd_mps=-1.0)
    res = simulate(MODEL, prm, method="semi-implicit-euler", dt=0.01)
    ev = res.event("touchdown")
    assert ev.state["altitude"] == pytest.approx(4.0 + T.terrain_height(300.0), abs=1e-3)
    assert MODEL.summary(res)["outcome"] == "crash"
