"""`motionsim suspension`: run, compare, tune, the step check and bad input (issue 5)."""

import json

import pytest


def test_no_flags_answers_for_listing_2(run_cli):
    rc, out, err = run_cli("suspension")
    assert rc == 0 and err == ""
    assert "2.25079" in out and "0.141421" in out  # natural frequency (Hz), damping ratio
    assert "Wk-weighted" in out and "settling time" in out


def test_json_keys(run_cli):
    rc, out, _ = run_cli("suspension", "--model", "quarter", "--json")
    assert rc == 0
    s = json.loads(out)
    for k in ("natural_frequency_hz", "damping_ratio", "max_body_accel_mps2", "rms_body_accel_mps2",
              "weighted_rms_accel_mps2", "comfort", "max_travel_m", "rms_travel_m", "max_dynamic_tyre_load_n",
              "time_off_road_s", "settling_time_s", "wheel_hop_frequency_hz", "method", "dt_s"):
        assert k in s
    assert s["wheel_hop_frequency_hz"] > 10


def test_compare_compact_heavy_duty_prints_table_and_writes_plot(run_cli, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    rc, out, _ = run_cli("suspension", "compare", "--vehicle", "compact", "--heavy-duty")
    assert rc == 0
    assert "compact heavy-duty" in out and "compact" in out and "ranked" in out
    assert "0.37" in out  # compact: 2800 N/m on 500 kg, 0.377 Hz, shown next to the preset
    assert list(tmp_path.iterdir()) == []  # no plot unless --plot asks
    rc, _, err = run_cli("suspension", "compare", "--vehicle", "compact", "--heavy-duty", "--plot", "c.png")
    png = tmp_path / "c.png"
    assert rc == 0 and "wrote c.png" in err and png.read_bytes()[:4] == b"\x89PNG"
    rc, out, _ = run_cli("suspension", "compare", "--vehicle", "compact", "--heavy-duty", "--json",
                         "--plot", str(tmp_path / "c.svg"))
    data = json.loads(out)
    assert [v["variant"] for v in data["variants"]] == sorted(
        [v["variant"] for v in data["variants"]], key=lambda n: [v["weighted_rms_accel_mps2"] for v in data["variants"]
                                                                if v["variant"] == n][0])
    hd = next(v for v in data["variants"] if v["variant"] == "compact heavy-duty")
    assert hd["spring_npm"] == pytest.approx(2800 * 1.2) and hd["damper_nspm"] == pytest.approx(1000 * 1.2)
    assert (tmp_path / "c.svg").exists()


def test_quarter_car_at_seed_step_warns_and_names_stable_step(run_cli):
    rc, out, err = run_cli("suspension", "--model", "quarter", "--dt", "0.05", "--method", "seed-abm4")
    assert "warning" in err and "too long for the stiffest mode" in err and "use a step dt of 0.01 s" in err
    assert rc == 2  # and the run does diverge, in one line with the same advice
    assert "Traceback" not in err
    rc, out, err = run_cli("suspension", "--model", "quarter", "--dt", "0.01", "--method", "seed-abm4")
    assert rc == 0 and "warning" not in err
    # the single mass is fine at the seed's step
    rc, out, err = run_cli("suspension", "--dt", "0.05", "--method", "seed-abm4")
    assert rc == 0 and "warning" not in err


def test_road_spacing_warning(run_cli):
    rc, _, err = run_cli("suspension", "--road", "bump", "--dt", "0.01")
    assert rc == 0 and "road table" in err and "use a step dt of" in err


def test_vehicle_front_and_list(run_cli):
    rc, out, _ = run_cli("suspension", "--vehicle", "full-size", "--front", "--json")
    s = json.loads(out)
    assert rc == 0 and s["natural_frequency_hz"] == pytest.approx((3200 * 0.8 / 500) ** 0.5 / 6.283185307, rel=1e-6)
    rc, out, _ = run_cli("suspension", "--list-vehicles")
    assert rc == 0 and "subcompact" in out and "heavy-duty" in out


def test_tune_recommends_within_travel_limit(run_cli):
    rc, out, _ = run_cli("suspension", "tune", "--springs", "25000:100000:3", "--dampers", "1000:4000:3",
                         "--travel-limit", "0.07", "--json")
    assert rc == 0
    d = json.loads(out)
    ok = [r for r in d["grid"] if r["max_travel_m"] <= 0.07]
    assert d["best"]["max_travel_m"] <= 0.07
    assert d["best"]["weighted_rms_accel_mps2"] == min(r["weighted_rms_accel_mps2"] for r in ok)
    # a softer, unconstrained choice would ride better but travel further
    assert min(r["weighted_rms_accel_mps2"] for r in d["grid"]) <= d["best"]["weighted_rms_accel_mps2"]


@pytest.mark.parametrize("argv,field", [
    (["--vehicle", "tank"], "vehicle"),
    (["--road", "cobbles"], "road"),
    (["--wheel-mass", "40"], "--wheel-mass"),
    (["--model", "half", "--front", "--vehicle", "compact"], "--front"),
    (["--model", "half", "--load", "2000", "--load-position", "-5"], "load_position_m"),
    (["--mass", "-3"], "--mass"),
    # a spring too soft to hold the car (a denormal one once reached numpy.linalg as inf: CI fuzz case)
    (["run", "--spring", "1e-320", "--t-end", "0.5"], "spring_npm"),
    (["--model", "quarter", "--tyre-stiffness", "1e-300"], "tyre_stiffness_npm"),
    (["--model", "half", "--spring-rear", "1e-5"], "spring_rear_npm"),
])
def test_bad_input_one_line_exit_2(run_cli, argv, field):
    rc, _, err = run_cli("suspension", *argv)
    assert rc == 2 and field in err and "Traceback" not in err
    last = err.strip().splitlines()[-1]
    assert last.startswith("motionsim: error:") and field in last  # one line (argparse puts its usage above)


def test_half_car_and_out_files(run_cli, tmp_path):
    out_csv, plot = tmp_path / "h.csv", tmp_path / "h.png"
    rc, out, _ = run_cli("suspension", "--model", "half", "--load", "80", "--out", str(out_csv), "--plot", str(plot))
    assert rc == 0 and "pitch" in out
    assert out_csv.exists() and plot.exists()
    assert out_csv.read_text().splitlines()[0].startswith("t_s,z_m,theta_rad")


def test_compare_load_and_heavy_duty_of_the_base_car(run_cli):
    """The article's questions: heavy-duty shocks, and a box in the back seat (half car, load behind the CG)."""
    rc, out, _ = run_cli("suspension", "compare", "--model", "half", "--vehicle", "base", "--heavy-duty",
                         "--load", "50", "--no-plot", "--json")
    assert rc == 0
    v = {r["variant"]: r for r in json.loads(out)["variants"]}
    assert set(v) == {"base car", "base car +50 kg load", "base car heavy-duty", "base car heavy-duty +50 kg load"}
    assert v["base car +50 kg load"]["mass_kg"] == 1050.0 and v["base car"]["mass_kg"] == 1000.0
    assert v["base car +50 kg load"]["natural_frequency_hz"] < v["base car"]["natural_frequency_hz"]
    assert v["base car heavy-duty"]["spring_npm"] == pytest.approx(120000.0)
    assert v["base car heavy-duty"]["max_travel_m"] < v["base car"]["max_travel_m"]


def test_softest_spring_named_in_the_message(run_cli):
    """The limit is the static sag: 100 m under the body's weight (500 kg x 9.8 -> 49 N/m)."""
    rc, _, err = run_cli("suspension", "--spring", "40", "--t-end", "0.5")
    assert rc == 2 and "at least 49" in err and "100 m" in err
    rc, out, _ = run_cli("suspension", "--spring", "60", "--t-end", "0.5", "--json", "--no-plot")
    assert rc == 0 and json.loads(out)["natural_frequency_hz"] == pytest.approx((60 / 500) ** 0.5 / (2 * 3.141592653589793), rel=1e-6)


# ---- the flags made from the three cars' Params --------------------------------------------

def _suspension_parser():
    import argparse

    from motionsim.cli.main import build_parser

    top = build_parser(only="suspension")
    sub = next(a for a in top._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices["suspension"]


def test_every_params_field_is_one_flag_with_its_params_default():
    """Each field of the single, quarter and half car is one flag; its default is the Params default of the
    first car that has it (the single car's where they share a field: the half car's body is heavier)."""
    from motionsim import programs
    from motionsim.cli.suspension import MODEL_PROGRAMS

    progs = [programs.get(name) for name in MODEL_PROGRAMS.values()]
    defaults = {}
    for prog in progs:
        for f in prog.param_fields():
            defaults.setdefault(f.name, (prog.flag_of(f.name), f.default))
    acts = [a for a in _suspension_parser()._actions if getattr(a, "param_field", None)]
    assert sorted(a.param_field for a in acts) == sorted(defaults)  # one flag a field
    for a in acts:
        flag, default = defaults[a.param_field]
        assert a.option_strings == [flag] and a.default == default, (a.option_strings, a.default, default)


def test_flags_of_before_are_kept():
    flags = {s for a in _suspension_parser()._actions for s in a.option_strings}
    for f in ("--mass", "--spring", "--damper", "--speed", "--load", "--gravity", "--start", "--initial-offset", "--t-end",
              "--wheel-speed", "--wheel-mass", "--tyre-stiffness", "--tyre-damping", "--spring-front", "--spring-rear",
              "--damper-front", "--damper-rear", "--cg-to-front", "--cg-to-rear", "--radius-of-gyration", "--wheels",
              "--load-position", "--seat-position", "--road", "--road-length", "--seed", "--model", "--vehicle",
              "--heavy-duty", "--front", "--list-vehicles", "--method", "--dt", "--travel-limit", "--springs", "--dampers",
              "--json", "--out", "--plot", "--no-plot"):
        assert f in flags, f


def test_a_flag_left_out_keeps_the_models_own_default(run_cli):
    rc, out, _ = run_cli("suspension", "--model", "half", "--t-end", "0.3", "--json")
    assert rc == 0 and json.loads(out)["mass_kg"] == 1000.0  # the half car's own body
    rc, out, _ = run_cli("suspension", "--model", "half", "--mass", "500", "--t-end", "0.3", "--json")
    assert rc == 0 and json.loads(out)["mass_kg"] == 500.0  # typed: taken, even at the single car's default


@pytest.mark.parametrize("argv,flag", [
    (["--cg-to-front", "1.1"], "--cg-to-front"),  # a field the model lacks is refused when typed, even at its default
    (["--model", "quarter", "--wheels", "tyre"], "--wheels"),
])
def test_a_field_the_model_lacks_is_refused(run_cli, argv, flag):
    rc, _, err = run_cli("suspension", *argv, "--t-end", "0.3")
    assert rc == 2 and f"{flag} = " in err and "expected --model half" in err


def test_help_defaults_come_from_the_params(run_cli):
    from motionsim.models.suspension.quarter import QuarterCarParams

    rc, out, _ = run_cli("suspension", "--help")
    assert rc == 0
    text = " ".join(out.split())
    assert "default 500" in text and "default 100000" in text and "default 9.80665" in text
    assert f"default {QuarterCarParams().tyre_stiffness_npm:g}" in text
