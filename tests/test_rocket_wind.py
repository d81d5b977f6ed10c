"""Wind as OpenRocket and RocketPy model it, and gravity by latitude and altitude: seeded turbulence
(OpenRocket's pink noise: its intensity and spectrum), a wind that grows with height (power law,
table), the launcher's direction to the wind, WGS84 gravity with the free-air gradient, and what a
stored .ork simulation feeds them."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.signal import welch

from motionsim.core.errors import InputError
from motionsim.models.rocket import physics as P
from motionsim.models.rocket import wind as W
from motionsim.models.rocket import RocketParams, run, run_many
from motionsim.models.rocket.design.flight import simulation_values
from motionsim.models.rocket.design.ork import OrkConditions, OrkSimulation
from motionsim.models.rocket.wind import (ar2_std, gravity_wgs84, kasdin_coefficients, read_wind_profile,
                                          turbulence_series)

FLIGHT = dict(motor="C6-5", wind_mps=5.0, parachute_diameter_m=0.3, t_end_s=300.0)
SIMPLE = Path(__file__).resolve().parent / "data" / "ork" / "A simple model rocket.ork"


def _p(**kw):
    return P.MODEL.pack(RocketParams(**kw)).p


def _run(**kw):
    return run(RocketParams(**{**FLIGHT, **kw}))


def _wind(p, t, z):
    """The compiled step's wind along the plane (m/s) at time t and altitude z."""
    return W.wind_at(t, z, p, P.WIND_BLOCK)


def _gravity(p, z):
    return W.gravity(p[P.GRAV], p, z, P.WIND_BLOCK)


def _flight(**kw):
    return _run(**kw).summary


# ---- turbulence --------------------------------------------------------------------------------

def test_same_seed_same_flight_another_seed_another():
    ra, rb = _run(wind_turbulence=0.2, wind_seed=7), _run(wind_turbulence=0.2, wind_seed=7)
    a, b, c = ra.summary, rb.summary, _flight(wind_turbulence=0.2, wind_seed=8)
    assert np.array_equal(ra["x"], rb["x"]) and np.array_equal(ra["z"], rb["z"]) and a == b
    assert abs(a["landing_range_m"] - c["landing_range_m"]) > 0.05
    steady = _flight()
    assert a["landing_range_m"] != steady["landing_range_m"]


def test_no_turbulence_is_the_steady_wind_whatever_the_seed():
    p = _p(wind_mps=5.0)
    assert p.size == P.NP and p[P.WIND_BLOCK + W.W_MORE] == 0.0
    assert _flight(wind_seed=3) == _flight(wind_seed=1)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_turbulence_intensity_over_a_long_record(seed):
    """std / mean of the wind over 1000 s is the intensity given, within 10 %."""
    p = _p(wind_mps=5.0, wind_turbulence=0.1, wind_seed=seed, t_end_s=1000.0)
    w = np.array([_wind(p, t, 10.0) for t in np.arange(0.0, 1000.0, 0.01)])
    assert w.std() / w.mean() == pytest.approx(0.1, rel=0.1)
    assert w.mean() == pytest.approx(5.0, rel=0.02)


def test_turbulence_is_openrocket_pink_noise():
    """Kasdin's two-pole filter of exponent 5/3 (standard deviation 2.252 before scaling, as Niskanen's
    thesis gives), unit variance, and a spectrum falling as about f^(-5/3) above 0.5 Hz."""
    a = kasdin_coefficients()
    assert a == pytest.approx([1.0, -5.0 / 6.0, -5.0 / 72.0])
    assert ar2_std(a) == pytest.approx(2.252, abs=1e-3)
    x = turbulence_series(1, 8192)
    assert x.std() == pytest.approx(1.0, rel=0.1)
    f, s = welch(x, fs=20.0, nperseg=1024)
    sel = (f > 0.5) & (f < 3.0)
    assert np.polyfit(np.log(f[sel]), np.log(s[sel]), 1)[0] == pytest.approx(-5.0 / 3.0, abs=0.25)


def test_turbulence_holds_between_steps_and_a_batch_reads_each_rows_own():
    """The wind at a time does not depend on the step (a series on its own 20 Hz grid), and run_many's
    rows (turbulent or not: the shorter rows are padded) fly as their single runs."""
    p = _p(wind_mps=5.0, wind_turbulence=0.1)
    s = turbulence_series(1, int(p[P.WIND_BLOCK + W.W_TURB_N]))
    assert _wind(p, 0.35, 0.0) == pytest.approx(5.0 * (1.0 + 0.1 * s[7]), rel=1e-12)
    assert _wind(p, 0.375, 0.0) == pytest.approx(5.0 * (1.0 + 0.05 * (s[7] + s[8])), rel=1e-12)
    rows = [RocketParams(**FLIGHT, wind_turbulence=0.2, wind_seed=k) for k in (1, 2)] + [RocketParams(**FLIGHT)]
    batch = run_many(rows, dt=0.01)
    for i, prm in enumerate(rows):
        assert batch["landing_range_m"][i] == pytest.approx(run(prm).summary["landing_range_m"], rel=1e-6, abs=1e-6)


# ---- the wind by height ------------------------------------------------------------------------

def test_power_law_gives_the_closed_form():
    p = _p(wind_mps=4.0, wind_shear_exponent=1.0 / 7.0, wind_ref_height_m=10.0)
    for z in (0.5, 2.0, 10.0, 100.0, 800.0):
        assert _wind(p, 0.0, z) == pytest.approx(4.0 * (z / 10.0) ** (1.0 / 7.0), rel=1e-12)
    assert _wind(p, 0.0, 0.0) == 0.0 and _wind(p, 0.0, -0.01) == 0.0


def test_table_gives_the_closed_form_and_holds_past_its_ends():
    p = _p(wind_profile="0:2, 100:6, 300:10")
    for z, w in ((-5.0, 2.0), (0.0, 2.0), (50.0, 4.0), (100.0, 6.0), (200.0, 8.0), (300.0, 10.0), (900.0, 10.0)):
        assert _wind(p, 0.0, z) == pytest.approx(w, rel=1e-12)


def test_table_directions_enter_as_their_component_along_the_plane():
    # the plane holds the surface wind (from 270 deg); at 1000 m the wind blows from 360 deg: across it
    p = _p(wind_profile="0:4:270, 1000:8:360")
    assert _wind(p, 0.0, 0.0) == pytest.approx(4.0)
    assert _wind(p, 0.0, 1000.0) == pytest.approx(0.0, abs=1e-12)
    assert _wind(p, 0.0, 500.0) == pytest.approx(2.0)
    # launched 60 deg off the surface wind: cos(60) of it, and 8 cos(30) of the wind at 1000 m
    p = _p(wind_profile="0:4:270, 1000:8:360", wind_angle_deg=60.0)
    assert _wind(p, 0.0, 0.0) == pytest.approx(2.0)
    assert _wind(p, 0.0, 1000.0) == pytest.approx(8.0 * math.cos(math.radians(30.0)))


def test_a_one_level_table_flies_as_the_uniform_wind(tmp_path):
    csv = tmp_path / "sounding.csv"
    csv.write_text("altitude_m,speed_mps,direction_deg\n0,5,270\n")
    toml = tmp_path / "sounding.toml"
    toml.write_text("[[level]]\naltitude_m = 0\nspeed_mps = 5\n")
    uniform = _flight()
    for spec in ("0:5", str(csv), str(toml)):
        assert _flight(wind_mps=0.0, wind_profile=spec) == uniform


def test_launch_across_the_wind_has_no_wind_in_the_plane():
    across = _p(wind_mps=5.0, wind_angle_deg=90.0)
    assert abs(across[P.WIND]) < 1e-15
    assert _p(wind_mps=5.0, wind_angle_deg=180.0)[P.WIND] == pytest.approx(-5.0)
    still = _flight(wind_mps=0.0)
    side = _flight(wind_angle_deg=90.0)
    assert side["landing_range_m"] == pytest.approx(still["landing_range_m"], abs=1e-9)
    assert side["apogee_m"] == pytest.approx(still["apogee_m"], rel=1e-12)


BAD_TABLES = [
    ("0:2, 300:6, 100:8", "increasing order"),
    ("0:2, 100:-3", "speed >= 0"),
    ("0:2, 100:4:90", "direction"),
    ("0:2, 100:1e999", "finite"),
    ("", "a table"),
    ("/nonexistent/sounding.csv", "readable file"),
]


@pytest.mark.parametrize("spec,words", BAD_TABLES)
def test_bad_tables_are_refused(spec, words):
    with pytest.raises(InputError) as e:
        RocketParams(wind_profile=spec)
    assert e.value.field == "wind_profile" and words in str(e.value) and "\n" not in str(e.value)


def test_bad_table_files_are_refused_with_their_line(tmp_path):
    out_of_order = tmp_path / "w.csv"
    out_of_order.write_text("altitude_m,speed_mps\n0,2\n500,5\n200,4\n")
    with pytest.raises(InputError, match=r"w.csv line 4.*increasing order"):
        read_wind_profile(str(out_of_order))
    header = tmp_path / "h.csv"
    header.write_text("alt,speed\n0,2\n")
    with pytest.raises(InputError, match="header altitude_m,speed_mps"):
        read_wind_profile(str(header))
    toml = tmp_path / "w.toml"
    toml.write_text("[[level]]\naltitude_m = 0\n")
    with pytest.raises(InputError, match="level 1"):
        read_wind_profile(str(toml))


def test_a_table_and_another_wind_are_refused():
    with pytest.raises(InputError, match="wind_mps"):
        RocketParams(wind_mps=3.0, wind_profile="0:2")
    with pytest.raises(InputError, match="wind_shear_exponent"):
        RocketParams(wind_shear_exponent=0.14, wind_profile="0:2")


def test_cli_refuses_a_table_out_of_order_with_one_line(run_cli):
    rc, out, err = run_cli("rocket", "--wind-profile", "0:2,300:6,100:8", "--json")
    assert rc == 2, (out, err)
    lines = [ln for ln in err.strip().splitlines() if ln.startswith("motionsim: error")]
    assert len(lines) == 1 and "increasing order" in lines[0] and "Traceback" not in err, err
    rc, out, err = run_cli("rocket", "--wind", "4", "--wind-turbulence", "0.1", "--wind-seed", "3",
                           "--wind-shear-exponent", "0.14", "--wind-angle", "30", "--json")
    assert rc == 0, err


# ---- gravity -----------------------------------------------------------------------------------

def test_wgs84_gravity_at_45_deg_and_its_free_air_gradient():
    assert gravity_wgs84(45.0, 0.0) == pytest.approx(9.80620, abs=5e-6)
    assert gravity_wgs84(0.0) == pytest.approx(9.7803253, abs=1e-7)
    assert gravity_wgs84(90.0) == pytest.approx(9.8321849, abs=1e-6)
    p = _p(gravity_model="wgs84", latitude_deg=45.0)
    assert _gravity(p, 0.0) == pytest.approx(9.80620, abs=5e-6)
    assert (_gravity(p, 0.0) - _gravity(p, 1000.0)) / 1000.0 == pytest.approx(3.086e-6, rel=1e-9)
    high = _p(gravity_model="wgs84", latitude_deg=45.0, site_altitude_m=1500.0)
    assert _gravity(high, 0.0) == pytest.approx(_gravity(p, 1500.0), rel=1e-12)


def test_constant_gravity_is_the_default_and_unchanged():
    p = _p()
    assert _gravity(p, 0.0) == _gravity(p, 5000.0) == 9.80665
    low = run(RocketParams(motor="C6-5", gravity_model="wgs84", latitude_deg=0.0)).summary["apogee_m"]
    assert low > run(RocketParams(motor="C6-5")).summary["apogee_m"]


# ---- a stored .ork simulation --------------------------------------------------------------------

def test_stored_simulation_feeds_turbulence_latitude_and_gravity():
    prm = RocketParams(design=str(SIMPLE), simulation=4)
    assert (prm.wind_turbulence, prm.latitude_deg, prm.gravity_model) == (0.1, 45.0, "wgs84")
    assert prm.wind_mps == 2.0 and prm.wind_profile is None and prm.wind_angle_deg == 0.0


def test_stored_multilevel_wind_becomes_a_table_above_the_site():
    c = OrkConditions(wind_model="multilevel", site_altitude_m=100.0, rod_angle_deg=5.0, rod_direction_deg=0.0,
                      wind_levels=[(600.0, 8.0, 270.0, 0.8), (100.0, 4.0, 300.0, 0.4)])
    v = simulation_values(OrkSimulation("s", 1, c, [], [], []))
    assert "wind_mps" not in v
    assert read_wind_profile(v["wind_profile"]) == pytest.approx(np.array([[0.0, 4.0, 300.0], [500.0, 8.0, 270.0]]))
    assert v["wind_angle_deg"] == pytest.approx(60.0)  # the rod leans north, the surface wind is from 300 deg
    into = simulation_values(OrkSimulation("s", 1, OrkConditions(launch_into_wind=True, rod_angle_deg=5.0), [], [], []))
    assert "wind_angle_deg" not in into
