"""The rocket model: independent reference solution, order, rod, events, parachute, studies, CLI."""

import json
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from motionsim.core.convergence import step_study
from motionsim.core.errors import InputError
from motionsim.models import rocket as R

VALIDATION = dict(motor="Estes_C6", dry_mass_kg=0.048, diameter_m=0.025, cd=0.62, rod_length_m=1.0, angle_deg=90.0)


def reference_apogee(prm):
    """A tight-tolerance adaptive solution of the same equations: scipy's DOP853 calling the model's
    compiled deriv (through the core's deriv_at), not a re-written copy of it."""
    pk = R.MODEL.pack(prm)
    kern = R.MODEL.kernels()

    def f(t, y):
        dy = np.empty(y.size)
        kern.deriv_at(t, y, pk.p, pk.tab, dy)
        return dy

    def apogee(t, y):
        return y[R.IVZ] if t > 0.5 else 1.0   # not the rocket resting on the pad at t = 0
    apogee.direction = -1
    apogee.terminal = True
    sol = solve_ivp(f, (0.0, 60.0), pk.y0, method="DOP853", rtol=1e-11, atol=1e-11, events=apogee, max_step=0.05)
    assert sol.status == 1
    return sol.y_events[0][0][R.IZ], sol.t_events[0][0]


@pytest.mark.parametrize("prm", [R.RocketParams(**VALIDATION), R.RocketParams(), R.classic_params(90.0, 0.0)],
                         ids=["estes-c6-validation", "default-seed-rocket", "classic-no-wind"])
def test_apogee_at_default_step_matches_tight_adaptive_solution(prm):
    ref, t_ref = reference_apogee(prm)
    res = R.run(prm)                               # default: seed-pc2, dt = 0.01 s
    assert res.summary["method"] == "seed-pc2" and res.summary["dt_s"] == 0.01
    assert abs(res.summary["apogee_m"] / ref - 1) < 1e-3
    assert abs(res.summary["apogee_time_s"] - t_ref) < 0.01
    # the core's own adaptive method agrees far more closely (same physics, error control)
    fine = R.run(prm, method="dopri5", dt=1e-3)
    assert abs(fine.summary["apogee_m"] / ref - 1) < 2e-6


def test_step_study_shows_second_order():
    prm = R.RocketParams()
    study = step_study(lambda dt: R.run(prm, dt=dt).summary["apogee_m"], "apogee", dt0=0.01, tol=1e-7,
                       max_halvings=5)
    assert study.observed_order == pytest.approx(2.0, abs=0.15)     # seed-pc2 is a 2nd-order method
    orders = [r[3] for r in study.rows if r[3] is not None]
    assert all(abs(o - 2) < 0.2 for o in orders[1:])
    # and Euler, on the same flight, is first order
    eu = step_study(lambda dt: R.run(prm, method="euler", dt=dt).summary["apogee_m"], "apogee", dt0=0.005,
                    tol=1e-9, max_halvings=3)
    assert eu.observed_order == pytest.approx(1.0, abs=0.15)


def test_json_summary_keys_exactly(run_cli):
    rc, out, err = run_cli("rocket", "--json")
    assert rc == 0, err
    s = json.loads(out)
    assert list(s) == ["apogee_m", "apogee_time_s", "max_speed_mps", "max_accel_mps2", "rod_clear_speed_mps",
                       "burnout_time_s", "range_at_apogee_m", "landing_range_m", "flight_time_s", "max_mach",
                       "optimum_delay_s", "ejection_altitude_m", "ejection_speed_mps", "method", "dt_s"]
    assert 300 < s["apogee_m"] < 900 and s["burnout_time_s"] == pytest.approx(1.7)
    assert s["flight_time_s"] > s["apogee_time_s"] > s["burnout_time_s"]


def test_fly_action_and_toml_file_same_as_flags(run_cli, tmp_path):
    cfg = tmp_path / "r.toml"
    cfg.write_text('motor = "Estes_C6"\ndry_mass = 0.048\ndiameter = 0.025\ncd = 0.62\nrod-length = 1.0\n'
                   'angle = 85\nwind = 2\n')
    rc1, out1, _ = run_cli("rocket", str(cfg), "--json")
    rc2, out2, _ = run_cli("rocket", "fly", "--motor", "Estes_C6", "--dry-mass", "0.048", "--diameter", "0.025",
                           "--cd", "0.62", "--angle", "85", "--wind", "2", "--json")
    assert rc1 == rc2 == 0 and json.loads(out1) == json.loads(out2)
    bad = tmp_path / "bad.toml"
    bad.write_text("colour = 'red'\n")
    rc, _, err = run_cli("rocket", str(bad))
    assert rc == 2 and "colour" in err


def test_rod_constrains_the_motion_until_clear():
    prm = R.RocketParams(**{**VALIDATION, "angle_deg": 60.0, "rod_length_m": 2.0, "wind_mps": 4.0})
    res = R.run(prm)
    rod = res.event("rod_clear")
    s = rod.state
    assert math.hypot(s["x"], s["z"]) == pytest.approx(2.0, rel=1e-6)
    # on the rod line (the located point is interpolated inside the step: micrometres off)
    assert math.atan2(s["z"], s["x"]) == pytest.approx(math.radians(60), abs=1e-4)
    assert s["theta"] == pytest.approx(math.radians(60), abs=1e-3)
    # before clearance every point lies on the rod, without rotation; the rocket never sinks below the pad
    on = res.t < rod.t
    assert np.all(res["theta"][on] == math.radians(60)) and np.all(res["q"][on] == 0.0)
    assert np.allclose(res["z"][on], res["x"][on] * math.tan(math.radians(60)), atol=1e-9)
    assert res["z"].min() >= -1e-9
    # Estes C6 thrust starts at 0 N: the rocket waits on the pad until thrust exceeds the weight's
    # component along the rod (0.697 N x sin 60 deg = 0.604 N)
    first_move = res.t[np.argmax(res["z"] > 0)]
    m = R.motor_of(prm)
    w_along = (0.048 + 0.0231) * 9.80665 * math.sin(math.radians(60))
    assert m.thrust_at(first_move - 0.01) < w_along <= m.thrust_at(first_move) + 1e-9


def test_rod_speed_warning_and_events():
    weak = R.run(R.RocketParams(motor="Estes_A8", dry_mass_kg=0.08, rod_length_m=0.5))
    assert any("leaves the rod" in w for w in weak.meta["warnings"])
    res = R.run(R.RocketParams(**VALIDATION, delay_s=7))
    names = [e.name for e in res.events]
    assert names == ["rod_clear", "burnout", "apogee", "ejection", "landing"]
    assert res.event("burnout").t == pytest.approx(1.86, abs=1e-9)
    assert res.event("ejection").t == pytest.approx(1.86 + 7, abs=1e-9)
    assert abs(res.event("apogee").state["vz"]) < 1e-6
    assert abs(res.event("landing").state["z"]) < 1e-6
    assert "alpha" in res.columns                           # angle of attack in the time series


def test_ballistic_without_parachute_and_terminal_speed_with_one():
    base = R.RocketParams(**VALIDATION)
    a3 = R.run(base.replace(delay_s=3)).summary
    a7 = R.run(base.replace(delay_s=7)).summary
    flight = [k for k in a3 if not k.startswith("ejection_")]  # (the charge fires, at another time)
    assert [a3[k] for k in flight] == [a7[k] for k in flight]  # no recovery device: ejection changes nothing
    chute = R.run(base.replace(parachute_diameter_m=0.3, delay_s=5, atmosphere="constant"))
    land = chute.event("landing")
    v_land = math.hypot(land.state["vx"], land.state["vz"])
    # closed form: terminal speed sqrt(2 m g / (rho (Cd_p A_p + Cd A)))
    m = 0.048 + 0.0231 - 0.0108
    cda = 0.8 * math.pi * 0.15 ** 2 + 0.62 * math.pi * 0.0125 ** 2
    assert v_land == pytest.approx(math.sqrt(2 * m * 9.80665 / (R.RHO_SEED * cda)), rel=2e-3)
    assert chute.summary["flight_time_s"] > 3 * a3["flight_time_s"]
    assert chute.event("deploy_1").t == pytest.approx(1.86 + 5)


def test_mass_and_isa_density():
    res = R.run(R.RocketParams(**VALIDATION))
    i = np.searchsorted(res.t, 3.0)
    assert res["mass"][0] == pytest.approx(0.048 + 0.0231)
    assert res["mass"][i] == pytest.approx(0.048 + 0.0231 - 0.0108)
    from motionsim.models.rocket import density
    p = R.MODEL.pack(R.RocketParams()).p
    assert density(p, 0.0) == pytest.approx(1.225, abs=5e-4)
    assert density(p, 1000.0) == pytest.approx(1.1117, abs=5e-4)     # ISA table
    assert density(p, 11000.0) == pytest.approx(0.3639, abs=5e-4)


def test_folded_coefficient_equals_physical_inputs():
    """The seed's DRAG = C_d V^2 with C_d = 1e-4 is 0.5 rho Cd A V^2 at 1.192 kg/m^3."""
    folded = R.run(R.RocketParams(atmosphere="constant")).summary
    d = 0.02
    cd = 2e-4 / (R.RHO_SEED * math.pi * d * d / 4)
    phys = R.run(R.RocketParams(atmosphere="constant", diameter_m=d, cd=cd)).summary
    assert phys["apogee_m"] == pytest.approx(folded["apogee_m"], rel=1e-12)


def test_best_angle_tilts_away_from_vertical_as_wind_grows(run_cli, tmp_path):
    fig = tmp_path / "fig3.png"
    rc, out, err = run_cli("rocket", "best-angle", "--wind", "0:10:5", "--angles", "80:125:1", "--json",
                           "--plot", str(fig))
    assert rc == 0, err
    rows = json.loads(out)["rows"]
    assert [r["wind_mps"] for r in rows] == [0.0, 5.0, 10.0]
    assert rows[0]["best_angle_deg"] == pytest.approx(90.0, abs=0.15)
    tilts = [r["tilt_downwind_deg"] for r in rows]
    assert tilts[0] < tilts[1] < tilts[2] and tilts[2] > 5.0
    assert all(r["apogee_m"] >= r["vertical_apogee_m"] - 1e-9 for r in rows)
    assert fig.stat().st_size > 20_000 and fig.read_bytes()[:4] == b"\x89PNG"


def test_dispersion_reproducible_with_ellipse(run_cli, tmp_path):
    args = ("rocket", "dispersion", "--samples", "120", "--seed", "4", "--wind", "4", "--json")
    rc, out, err = run_cli(*args, "--plot", str(tmp_path / "d.png"), "--out", str(tmp_path / "d.csv"))
    assert rc == 0, err
    rc2, out2, _ = run_cli(*args)
    s = json.loads(out)
    assert json.loads(out2) == s
    assert s["samples"] == s["landed"] == 120
    assert s["ellipse_2sigma_semi_major_m"] == pytest.approx(2 * s["ellipse_1sigma_semi_major_m"])
    assert s["ellipse_1sigma_semi_major_m"] >= s["ellipse_1sigma_semi_minor_m"] > 0
    # the wind blows toward -x but the ballistic rocket turns into it while burning: it lands upwind (+x)
    assert s["mean_landing_x_m"] > 0
    import csv
    pts = np.array([[float(r["x_m"]), float(r["y_m"])] for r in csv.DictReader(open(tmp_path / "d.csv"))])
    from motionsim.models.rocket.studies import dispersion
    d = dispersion(R.RocketParams(wind_mps=4.0), samples=120, seed=4)
    assert np.allclose(pts, d.points)
    inv = np.linalg.inv(d.cov)
    dev = pts - d.mean
    inside = np.einsum("ij,jk,ik->i", dev, inv, dev) <= 4.0
    assert inside.mean() == pytest.approx(s["inside_2sigma"])
    assert 0.78 <= inside.mean() <= 0.95                       # the 2-sigma ellipse holds about 86.5 %


def test_bad_inputs_one_line(run_cli):
    for argv in (["rocket", "--angle", "200"], ["rocket", "--cd", "0.5"], ["rocket", "--delay", "4"],
                 ["rocket", "best-angle", "--wind", "0:x"], ["rocket", "--motor", "nope"],
                 ["rocket", "--parachute-diameter", "0.3", "--motor", "Estes_C6-0_thrustcurve2015"]):
        rc, out, err = run_cli(*argv)
        assert rc == 2, argv
        assert err.startswith("motionsim: error:") and "Traceback" not in err


def test_gust_is_the_wind_at_that_moment():
    """A sinusoidal gust at a phase where it equals +2 m/s throughout the burn is no different from a
    steady wind of N + 2 m/s while the rocket is still rising fast: check the model sees the sum."""
    steady = R.MODEL.pack(R.RocketParams(wind_mps=5.0))
    gusty = R.MODEL.pack(R.RocketParams(wind_mps=3.0, gust_mps=2.0, gust_period_s=4.0))
    y = np.array([0.0, 50.0, 1.4, 3.0, 60.0, 0.0, 1.0])
    from motionsim.models.rocket import forces
    a = forces(1.0, y, steady.p, steady.tab)     # sin(2 pi 1/4) = 1: gust +2 m/s at t = 1 s
    b = forces(1.0, y, gusty.p, gusty.tab)
    assert np.allclose(a, b, rtol=1e-12)
    assert R.run(R.RocketParams(wind_mps=3.0, gust_mps=2.0)).summary["apogee_m"] > 0


def test_one_definition_of_the_figures_for_a_run_a_batch_and_run_many():
    """summary (one run), batch_summary (the sweep's columns) and run_many give the same figures, bit
    for bit, from figures.FIGURES: a flight that lands, one still climbing at its end time."""
    from motionsim.core.batch import run_batch
    from motionsim.models.rocket import figures

    names = [f.name for f in figures.FIGURES]
    dual = R.RocketParams(motor="Estes_C6", dry_mass_kg=0.1, drogue_diameter_m=0.2, parachute_diameter_m=0.5,
                          parachute_event="altitude", parachute_altitude_m=100.0, wind_mps=2.0)
    for prm in (dual, R.RocketParams(angle_deg=85.0, wind_mps=3.0), R.RocketParams(t_end_s=2.0)):
        P, Y0, tab = R.pack_many([prm, prm])
        batch = R.batch_summary(run_batch(R.MODEL, P, Y0, tab, prm.t_end_s, method="seed-pc2", dt=0.01), [prm, prm])
        many = R.run_many([prm])
        assert list(batch) == names and list(many) == names + ["status"]
        s = R.run(prm).summary
        # (a run without recovery leaves the recovery figures out of its summary; the dual deployment
        # has two slots of three)
        shown = [n for n in names if n in s]
        assert list(s)[:len(shown)] == shown
        assert set(names) - set(shown) <= set(figures.RECOVERY_FIGURES)
        assert len(shown) == (len(names) - 5 if prm is dual else len(names) - len(figures.RECOVERY_FIGURES))
        for k in shown:
            want = np.nan if s[k] is None else s[k]
            np.testing.assert_array_equal([*batch[k], *many[k]], [want] * 3, err_msg=k)
    assert s["landing_range_m"] is None and s["apogee_time_s"] is None and s["apogee_m"] > 0


def test_model_errors_name_fields_and_the_cli_names_flags(run_cli):
    with pytest.raises(InputError) as e:
        R.RocketParams(cd=0.5)
    assert e.value.field == "diameter_m" and "both cd and diameter_m" in e.value.accepted
    with pytest.raises(InputError) as e:
        R.MODEL.pack(R.RocketParams(parachute_diameter_m=0.3, motor="Estes_C6-0_thrustcurve2015"))
    assert e.value.field == "parachute_diameter_m"
    for argv, text in ((["--cd", "0.5"], "--diameter = None is not accepted: expected both --cd and --diameter "
                                         "for physical drag"),
                       (["--delay", "4"], "--delay = 4.0 is not accepted: expected one of the delays of seed-c6"),
                       (["--angle", "200"], "--angle = 200.0 is not accepted"),
                       (["--parachute-diameter", "0.3", "--motor", "Estes_C6-0_thrustcurve2015"],
                        "--parachute-diameter = 0.3 is not accepted: expected no parachute: C6-0 is plugged"),
                       (["--motor", "nope"], "--motor = 'nope' is not accepted: expected a shipped motor name ("),
                       (["best-angle", "--wind", "0:x"], "--wind = '0:x' is not accepted")):
        rc, out, err = run_cli("rocket", *argv)
        assert rc == 2 and err.startswith("motionsim: error: " + text), (argv, err)


def test_negative_numbers_in_exponent_form_are_values(run_cli):
    rc, out, err = run_cli("rocket", "--cm", "-3e-5", "--wind", "-2E0", "--site-altitude", "-1.5e2", "--json")
    rc2, out2, err2 = run_cli("rocket", "--cm", "-0.00003", "--wind", "-2", "--site-altitude", "-150", "--json")
    assert rc == rc2 == 0, err + err2
    assert json.loads(out) == json.loads(out2)


def _rocket_parser():
    import argparse

    from motionsim.cli.main import build_parser

    sub = next(a for a in build_parser("rocket")._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices["rocket"]


def test_cli_flags_are_the_params_fields_with_their_defaults():
    """Each RocketParams field but classic has its flag (named by Program.flag_of, with the user's names of
    today), and the parser's default of each is the Params default: the help's default is the model's."""
    from motionsim.cli.params_cli import help_of
    from motionsim.programs import get

    prog = get("rocket")
    fields = {f.name: f for f in prog.param_fields()}
    acts = {a.param_field: a for a in _rocket_parser()._actions if hasattr(a, "param_field")}
    assert set(acts) == set(fields) - {"classic"}
    for name, a in acts.items():
        assert a.default == fields[name].default and a.option_strings == [prog.flag_of(name)], name
        assert a.help.startswith(help_of(fields[name]).replace("%%", "%")), name
    flags = {a.option_strings[0] for a in acts.values()}
    assert flags >= {"--motor", "--dry-mass", "--diameter", "--cd", "--drag-coeff", "--cm", "--inertia", "--rod-length",
                     "--angle", "--wind", "--gust", "--gust-period", "--atmosphere", "--density", "--site-altitude",
                     "--gravity", "--parachute-diameter", "--parachute-cd", "--delay", "--deploy-lag", "--t-end"}


def test_toml_values_yield_only_to_flags_on_the_command_line(run_cli, tmp_path):
    """A TOML value holds against a parser default (every default is the Params default), and a flag on the
    command line wins over it even when the flag says the default (--wind 0)."""
    cfg = tmp_path / "r.toml"
    cfg.write_text("[rocket]\nwind = 3\nangle = 85\nt_end = 5\n")
    runs = {}
    for key, argv in {"toml": [str(cfg)], "flags": ["--wind", "3", "--angle", "85", "--t-end", "5"],
                      "toml, wind 0": [str(cfg), "--wind", "0"], "wind 0, toml": ["--wind", "0", str(cfg)],
                      "flags, wind 0": ["--angle", "85", "--t-end", "5"]}.items():
        rc, out, err = run_cli("rocket", *argv, "--json")
        assert rc == 0, (argv, err)
        runs[key] = json.loads(out)
    assert runs["toml"] == runs["flags"] != runs["toml, wind 0"]
    assert runs["toml, wind 0"] == runs["wind 0, toml"] == runs["flags, wind 0"]


def test_best_angle_wind_is_a_range_with_its_own_default(run_cli):
    rc, out, err = run_cli("rocket", "best-angle", "--angles", "85:95:5", "--t-end", "2", "--json")
    assert rc == 0, err
    assert [r["wind_mps"] for r in json.loads(out)["rows"]] == [0.0, 2.0, 4.0, 6.0, 8.0, 10.0]
    rc, out, err = run_cli("rocket", "best-angle", "--wind", "0", "--angles", "85:95:5", "--t-end", "2", "--json")
    assert rc == 0, err
    assert [r["wind_mps"] for r in json.loads(out)["rows"]] == [0.0]
