"""`motionsim classic rocket`: listing 3 as read in SEED-NOTES.md."""

import csv
import io
import math

import numpy as np
import pytest

from motionsim.models import rocket as R


def rows(run_cli, *argv):
    rc, out, err = run_cli("classic", "rocket", "--format", "csv", *argv)
    assert rc == 0, err
    r = list(csv.reader(io.StringIO(out)))
    assert r[0] == ["time_s", "altitude_m", "range_m", "speed_mps"]
    return np.array([[float(v) for v in row] for row in r[1:]])


def test_no_wind_vertical_climbs_straight_up(run_cli):
    d = rows(run_cli, "--angle", "90", "--wind", "0")
    t, z, x, v = d.T
    # rows every 0.1 s (10 steps of H = 0.01) until the first printed altitude at or below 0
    assert np.allclose(np.diff(t), 0.1, atol=1e-9) and t[0] == pytest.approx(0.1)
    assert z[-1] <= 0 < z[-2]
    # a few hundred metres with the listing's motor table (10.0 N s, 45.8 g)
    assert 300 < z.max() < 900
    assert z.max() == pytest.approx(569.2, abs=0.5)
    # range within 1 m: only the listing's 0.01745 for pi/180 tilts the thrust (90 x 0.01745 = 1.5705 rad)
    assert np.abs(x).max() < 1.0
    assert np.abs(x).max() > 0.05           # ... and it does tilt it: with pi/180 the range would be ~1e-13 m
    # 0.1 s: about 5.6-13.3 N on 45.8-44.6 g, less g: ~20 m/s
    assert v[0] == pytest.approx(19.94, abs=0.01)


def test_wind_turns_the_rocket_into_the_wind(run_cli):
    """The wind of N = 5 m/s blows toward -x (air-relative velocity (U+N, W)), i.e. it comes from +x.
    The rocket turns into it: it points and flies toward +x while it burns, so in the listing's
    convention the RANGE grows positive (upwind), not downwind."""
    d = rows(run_cli)                                # defaults: --angle 90 --wind 5
    t, z, x, v = d.T
    burn = t <= 1.7
    assert np.all(np.diff(x[burn]) > 0)              # drifting upwind throughout the burn
    assert x[burn][-1] > 15.0
    assert x[np.argmax(z)] > 50.0                     # upwind at apogee
    assert x[-1] > 50.0                               # and still upwind where it lands
    # the SPEED printed is SQR(U2): relative to the air, so it includes the 5 m/s wind
    still = rows(run_cli, "--wind", "0")
    assert v[0] == pytest.approx(math.hypot(still[0, 3], 5.0), abs=0.02)
    # the body elevation THETA leans toward +x (below 90 deg) once off the launcher
    res = R.run(R.classic_params(90, 5))
    i = np.searchsorted(res.t, 1.0)
    assert math.degrees(res["theta"][i]) < 89.0
    assert z.max() < 569.2                            # weathercocking costs altitude


def test_text_output_and_help(run_cli):
    rc, out, _ = run_cli("classic", "rocket")
    lines = out.splitlines()
    assert lines[0] == "LAUNCH ELEVATION = 90  DEGREES"
    assert lines[1] == "WIND SPEED = 5  METERS/SECOND"
    assert lines[2].split() == ["TIME", "ALTITUDE", "RANGE", "SPEED"]
    assert lines[3].split() == ["(SEC)", "(METERS)", "(METERS)", "(M/SEC)"]
    assert lines[4].split("\t")[0] == "0.1"
    rc, out, _ = run_cli("classic", "rocket", "--help")
    assert "0.01745" in out and "**2" in out and "1.7 s" in out and "toward -x" in out


def test_classic_is_a_configuration_of_the_model():
    prm = R.classic_params(80.0, 3.0)
    pk = R.MODEL.pack(prm)
    assert pk.p[R.MODE] == 1.0 and pk.y0[R.ITH] == 80.0 * 0.01745 and pk.y0[R.IZ] == 1.0
    # the listing's table gives the mass: 45.8 g at lift-off, 33.3 g after burnout
    res = R.run(prm)
    assert res["mass"][0] == pytest.approx(0.0458) and res["mass"][-1] == pytest.approx(0.0333)
    # no rotation while below the rod top (altitude 2 m), gamma = theta there
    below = (res["z"] < 2.0) & (res.t < 1.0)
    assert np.all(res["theta"][below] == pk.y0[R.ITH])
    # after burnout the pitch rate is frozen (rotation neglected)
    after = res.t > 1.75
    assert np.all(res["q"][after] == res["q"][after][0])
