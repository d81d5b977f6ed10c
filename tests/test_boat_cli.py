"""`motionsim boat` and `motionsim boat rao` from the command line."""

import json

import pytest

from motionsim.models.boat import load_hull

#: G at the centre of buoyancy (the bottle model's assumption, GM = BM), as the figures below
KB = repr(load_hull("seed").kb())


def test_boat_inlet_wind_5_uses_the_table_and_prints_the_implied_depth(run_cli):
    rc, out, err = run_cli("boat", "--sea", "inlet", "--wind", "5", "--kg", KB)
    assert rc == 0, err
    assert "height 0.2 m, period 2 s, length 5 m (part 4 table 1: inlet, wind 5 m/s)" in out
    assert "implies a water depth of 0.877 m" in out and "deep water gives 6.24 m" in out
    assert "natural periods: heave 1.250 s, roll 1.112 s" in out
    assert "damping: roll none (as the seed); heave none (as the seed)" in out
    assert "max heave" in out and "max roll" in out


def test_boat_json_summary(run_cli, tmp_path):
    out_csv = tmp_path / "run.csv"
    out_json = tmp_path / "run.json"
    plot = tmp_path / "run.png"
    rc, out, err = run_cli("boat", "--sea", "inlet", "--wind", "5", "--roll-damping", "linear", "--roll-zeta", "0.1",
                           "--heave-zeta", "0.1", "--t-end", "30", "--json", "--out", str(out_csv), "--plot", str(plot))
    assert rc == 0, err
    s = json.loads(out)
    for key in ("max_heave_m", "max_roll_deg", "rms_roll_deg", "heave_period_s", "roll_period_s", "left_water",
                "natural_heave_period_s", "natural_roll_period_s", "method", "dt_s"):
        assert key in s
    assert s["method"] == "seed-pc2" and s["dt_s"] == 0.01
    assert s["damping"] == {"heave_zeta": 0.1, "roll": "linear", "roll_zeta": 0.1, "roll_quad_per_rad": 0.0}
    assert s["hydrostatic_heave_period_s"] == pytest.approx(1.25, abs=0.005)
    assert s["natural_heave_period_s"] == pytest.approx(1.97, abs=0.01)             # with added mass
    # a forced run settles to the wave's period
    assert s["heave_period_s"] == pytest.approx(2.0, rel=0.05)
    assert "implies a water depth" in err
    assert out_csv.read_text().splitlines()[0].startswith("t_s,z_m,roll_rad")
    assert plot.stat().st_size > 1000
    rc, _, err = run_cli("boat", "--t-end", "2", "--out", str(out_json))
    assert rc == 0, err
    saved = json.loads(out_json.read_text())
    assert saved["meta"]["hydrostatics"]["hydrostatic_heave_period_s"] == pytest.approx(1.2502, abs=1e-4)
    assert len(saved["trajectory"]["t"]) == 201


def test_boat_rao_writes_a_comparison_plot(run_cli, tmp_path):
    plot = tmp_path / "rao.png"
    rc, out, err = run_cli("boat", "rao", "--hull", "seed", "--hull", "deep-vee", "--plot", str(plot))
    assert rc == 0, err
    assert plot.stat().st_size > 5000
    # with added mass (strip method), G at the waterline
    assert "seed: natural periods heave 1.965 s, roll 1.634 s" in out
    assert "hydrostatic periods heave 1.250 s, roll 1.274 s" in out
    assert "hydrostatic periods heave 1.250 s, roll 1.130 s" in out
    assert "linear (coefficients, sway free): peak heave RAO" in out
    assert f"wrote {plot}" in err.splitlines()


def test_boat_rao_json_and_csv(run_cli, tmp_path):
    f = tmp_path / "rao.csv"
    rc, out, err = run_cli("boat", "rao", "--hull", "catamaran", "--periods", "2:20:3", "--json", "--out", str(f))
    assert rc == 0, err
    d = json.loads(out)
    (c,) = d["hulls"]
    assert c["hull"] == "catamaran" and c["period_s"] == [2.0, 11.0, 20.0]
    assert c["heave_rao"][-1] == pytest.approx(1.0, abs=0.02)
    assert len(f.read_text().splitlines()) == 4


def test_boat_irregular_sea(run_cli):
    rc, out, err = run_cli("boat", "--spectrum", "pm", "--hs", "0.3", "--tp", "3", "--components", "16",
                           "--roll-damping", "linear", "--heave-zeta", "0.1", "--t-end", "30")
    assert rc == 0, err
    assert "pm spectrum, Hs 0.3 m, Tp 3 s" in out and "motion sickness dose value" in out


@pytest.mark.parametrize("argv, field", [
    (("boat", "--hull", "canoe"), "hull"),
    (("boat", "--sea", "inlet"), "wind"),
    (("boat", "--sea", "inlet", "--wind", "7"), "wind"),
    (("boat", "--hull", "seed", "--hull", "deep-vee"), "--hull"),
    (("boat", "rao", "--periods", "3:1:5"), "--periods"),
    (("boat", "--roll-zeta", "-1", "--roll-damping", "linear"), "--roll-zeta = -1.0"),
    (("boat", "--out", "x.txt"), "--out"),
])
def test_boat_bad_input_is_one_line_and_exit_2(run_cli, argv, field):
    rc, out, err = run_cli(*argv)
    assert rc == 2
    lines = [ln for ln in err.strip().splitlines() if ln]
    assert len(lines) == 1 and field in lines[0] and "Traceback" not in err


def test_boat_help_mentions_actions(run_cli):
    rc, out, _ = run_cli("boat", "--help")
    assert rc == 0 and "rao" in out and "--sea" in out and "--roll-damping" in out


# ---- the flags, made from BoatParams -------------------------------------------------------

#: the flags `motionsim boat` has always had, each the field it sets
TODAYS_FLAGS = {
    "--bottle-area": "bottle_area_m2", "--section-length": "section_length_m", "--grid-length": "grid_length_m",
    "--grid-stations": "grid_stations", "--cg-offset": "cg_offset_m", "--axis": "axis", "--mass": "mass_kg",
    "--radius-of-gyration": "radius_of_gyration_m", "--rho": "rho_kgm3", "--gravity": "gravity_mps2", "--sea": "sea", "--wind": "wind_mps",
    "--height": "height_m", "--length": "length_m", "--period": "period_s", "--depth": "depth_m",
    "--heading": "heading_deg", "--spectrum": "spectrum", "--hs": "hs_m", "--tp": "tp_s", "--gamma": "gamma",
    "--components": "components", "--seed": "seed", "--heave-zeta": "heave_zeta", "--roll-damping": "roll_damping",
    "--roll-zeta": "roll_zeta", "--roll-quad": "roll_quad", "--pitch-zeta": "pitch_zeta", "--z0": "z0_m",
    "--roll0": "roll0_deg", "--pitch0": "pitch0_deg", "--t-end": "t_end_s",
}


def _boat_parser():
    import argparse

    from motionsim.cli.main import build_parser

    top = build_parser(only="boat")
    sub = next(a for a in top._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices["boat"]


def _generated():
    return {a.option_strings[0]: a for a in _boat_parser()._actions if hasattr(a, "param_field")}


def test_boat_flags_are_generated_with_todays_names_and_the_params_defaults():
    from motionsim import programs
    from motionsim.cli.params_cli import help_of

    prog = programs.get("boat")
    fields = {f.name: f for f in prog.param_fields()}
    gen = _generated()
    for flag, name in TODAYS_FLAGS.items():
        assert flag in gen and gen[flag].param_field == name, flag
    for flag, a in gen.items():
        f = fields[a.param_field]
        assert a.dest == f.name and a.default == f.default and flag == prog.flag_of(f.name)
        assert a.help.replace("%%", "%") == help_of(f)  # the default in the help is the metadata's
    # every field is a generated flag, but the hull (--hull, which rao repeats, is the command's own)
    assert {a.param_field for a in gen.values()} == set(fields) - {"hull"}
    hull = next(a for a in _boat_parser()._actions if "--hull" in a.option_strings)
    assert hull.default is None and hull.dest == "hulls" and "default seed" in hull.help


def test_boat_no_flags_is_the_params_defaults():
    from motionsim.cli.boat import boat_params
    from motionsim.models.boat import BoatParams

    parser = _boat_parser()
    assert boat_params(parser.parse_args([])) == BoatParams()
    args = parser.parse_args(["--hull", "seed", "--hull", "trihull", "--gravity", "9.81", "--wind", "5"])
    assert boat_params(args) == BoatParams(hull="trihull", gravity_mps2=9.81, wind_mps=5.0)
    assert boat_params(args, hull="catamaran").hull == "catamaran"


def test_boat_params_errors_name_the_flag(run_cli):
    rc, _, err = run_cli("boat", "--period", "1e162")
    assert rc == 2 and "--period = 1e+162 is not accepted: expected a number in (0, 1000] s" in err
    rc, _, err = run_cli("boat", "rao", "--rao-height", "-1")
    assert rc == 2 and "--rao-height" in err


def test_boat_rao_csv_has_plain_numbers(run_cli, tmp_path):
    out = tmp_path / "r.csv"
    rc, _, err = run_cli("boat", "rao", "--periods", "1:2:2", "--out", str(out))
    assert rc == 0, err
    lines = out.read_text().splitlines()
    assert lines[0] == "hull,period_s,length_m,heave_rao,roll_deg_per_m,roll_rao_slope"
    assert "np." not in out.read_text()
    assert [float(v) for v in lines[1].split(",")[1:3]] == [1.0, pytest.approx(9.8 / (2 * 3.141592653589793), rel=1e-9)]
