"""A rocket flown from its parts: OpenRocket's stored flights, the CLI, the API, sweeps and bad files."""

import csv
import json
import math
import statistics
from pathlib import Path

import pytest

from motionsim.models.rocket import RocketParams, run
from motionsim.models.rocket.design import read_ork, read_toml
from motionsim.models.rocket.design.stored import compare, representable, staged

ORK = Path(__file__).resolve().parent / "data" / "ork"  # the shared examples (its README)
SIMPLE = ORK / "A simple model rocket.ork"


def stored_flights():
    out = []
    for f in sorted(ORK.glob("*.ork")):
        for sim in read_ork(f).simulations:
            if representable(sim) is None and not staged(sim):
                out.append((f, sim.number))
    return out


def test_every_single_stage_stored_flight_from_the_geometry_alone():
    """The issue's lines: apogee within 3 % and on average within 2 %, max speed within 3 %, margin at
    rod exit within 0.15 cal, Cd at Mach 0.3 within 5 % (no stored coefficient is an input)."""
    flights = stored_flights()
    assert len(flights) == 17  # 5 simple, 5 clustered, 6 dual deployment, 1 tube fin
    comps = [compare(f, n) for f, n in flights]
    apogee = [c.error("apogee_m") for c in comps]
    assert max(map(abs, apogee)) < 0.03, apogee
    assert statistics.mean(map(abs, apogee)) < 0.02
    # speeds in the climb, and over the whole flight (the dual-deployment flights fly their drogue and main)
    assert max(abs(c.error("max_climb_speed_mps")) for c in comps) < 0.03
    assert max(abs(c.error("max_speed_mps")) for c in comps) < 0.03
    # the margin in OpenRocket's air of that instant (its turbulent wind), and in the flight's own
    assert max(abs(c.error("margin_rod_same_air_cal")) for c in comps) < 0.15
    assert max(abs(c.error("margin_rod_cal")) for c in comps) < 0.2
    assert max(abs(c.error("cd")) for c in comps) < 0.05


THREE = ORK / "Three stage low power rocket.ork"


@pytest.mark.parametrize("number", [1, 2, 3])
def test_three_stage_rocket_each_stage_flies_and_lands(number):
    """The issue's line: each stage's figures, the top stage's apogee within 5 % of OpenRocket's stored
    figure; the boosters (no recovery device, tumbling once alone) within 20 % of their branches'
    (docs/rocket-validation.md section 3)."""
    c = compare(THREE, number)
    assert abs(c.error("apogee_m")) < 0.05, c.figures["apogee_m"]
    assert abs(c.error("stage_1_apogee_m")) < 0.05
    assert c.figures["stage_1_apogee_m"][0] == c.figures["apogee_m"][0]
    assert abs(c.error("flight_time_s")) < 0.05, c.figures["flight_time_s"]
    ours = [c.figures[f"stage_{k}_apogee_m"][0] for k in (1, 2, 3)]
    theirs = [c.figures[f"stage_{k}_apogee_m"][1] for k in (1, 2, 3)]
    assert ours[0] > ours[1] > ours[2] > 0 and theirs[0] > theirs[1] > theirs[2]
    for k in (2, 3):  # each booster lands on its own, after separating, before the sustainer
        assert 0 < c.figures[f"stage_{k}_flight_time_s"][0] < c.figures["flight_time_s"][0]
        assert abs(c.error(f"stage_{k}_apogee_m")) < 0.2 and abs(c.error(f"stage_{k}_flight_time_s")) < 0.2


def test_staged_flight_summary_and_events():
    from motionsim.models.rocket.params import RocketParams as P

    res = run(P(design=str(THREE), simulation="3"))
    s = res.summary
    names = [e.name for e in res.events]
    assert names.count("separation") == 2 and names.count("stage_burnout") == 2 and names.count("burnout") == 1
    # the C6-0 boosters burn 1.86 s each: the sustainer is lit at 3.72 s and burns out 1.86 s later
    assert s["stage_3_ignition_time_s"] == 0.0
    assert s["stage_2_ignition_time_s"] == pytest.approx(1.86, abs=0.01)
    assert s["stage_1_ignition_time_s"] == pytest.approx(3.72, abs=0.02)
    assert s["burnout_time_s"] == pytest.approx(s["stage_1_ignition_time_s"] + 1.86, abs=0.02)
    assert s["stage_2_separation_time_s"] == s["stage_1_ignition_time_s"]
    assert s["optimum_delay_s"] == pytest.approx(s["apogee_time_s"] - s["burnout_time_s"])
    # the separated stages' own flights: starting where the stack was at separation
    sep = [e for e in res.events if e.name == "separation"]
    for k, e in zip((3, 2), sep):
        f = res.stage_flights[k]
        assert f.t[0] == pytest.approx(e.t) and f["z"][0] == pytest.approx(e.state["z"])
        assert f.event("landing") is not None and f["mass"][0] < res["mass"][0]
    assert [st["name"] for st in res.meta["stages"]] == ["Sustainer", "Booster stage", "Booster stage"]


def test_simple_rocket_simulation_5_on_the_command_line(run_cli):
    rc, out, err = run_cli("rocket", "--design", str(SIMPLE), "--simulation", "5", "--json")
    assert rc == 0, err
    s = json.loads(out)
    assert s["apogee_m"] == pytest.approx(319.75, rel=0.03)
    assert s["margin_rod_cal"] == pytest.approx(1.80, abs=0.15)
    for key in ("margin_launch_cal", "margin_min_cal", "cp_m", "cg_m", "cd_mach03", "max_mach", "optimum_delay_s",
                "ejection_altitude_m", "ejection_speed_mps"):
        assert s[key] is not None and math.isfinite(s[key]), key
    assert s["optimum_delay_s"] == pytest.approx(5.995, abs=0.15)  # OpenRocket's stored optimum delay
    assert 0.5 < s["cd_mach03"] < 0.8 and s["max_mach"] == pytest.approx(0.28, abs=0.01)


def test_a_flag_given_wins_over_the_stored_simulation(run_cli):
    rc, out, err = run_cli("rocket", "--design", str(SIMPLE), "--simulation", "5", "--motor", "B4-4", "--json")
    assert rc == 0, err
    assert json.loads(out)["apogee_m"] == pytest.approx(135.07, rel=0.03)  # Simulation 2's motor


def test_shipped_toml_and_python_api_fly_the_same_rocket():
    from motionsim.models.rocket.design import design_path

    toml = run(RocketParams(design="simple", motor="C6-7")).summary
    rocket = read_toml(design_path("simple.toml"))
    api = run(RocketParams(design=rocket, motor="C6-7")).summary
    assert api["apogee_m"] == pytest.approx(toml["apogee_m"], rel=1e-12)
    ork = run(RocketParams(design=str(SIMPLE), motor="C6-7")).summary
    assert ork["apogee_m"] == pytest.approx(toml["apogee_m"], rel=1e-9)


def test_stability_warnings_for_small_fins_and_a_heavy_nose():
    small = run(RocketParams(design="simple", motor="C6-5", fin_span_m=0.004))
    assert small.summary["margin_launch_cal"] < 1.0
    assert any("stable" in w for w in small.meta["warnings"])
    heavy = run(RocketParams(design="simple", motor="C6-5", nose_weight_kg=0.05, fin_span_m=0.06))
    assert heavy.summary["margin_launch_cal"] > 3.0
    assert any("over-stable" in w for w in heavy.meta["warnings"])
    plain = run(RocketParams(design="simple", motor="C6-5"))
    assert not any("stable" in w for w in plain.meta["warnings"])


def test_design_edits_need_a_design_and_classic_refuses_one():
    from motionsim.core.errors import InputError

    with pytest.raises(InputError, match="fin_span_m"):
        RocketParams(fin_span_m=0.03)
    with pytest.raises(InputError, match="classic"):
        RocketParams(design="simple", classic=True)
    with pytest.raises(InputError, match="simulation"):
        RocketParams(simulation="5")


def test_a_sweep_over_fin_span(run_cli, tmp_path):
    out = tmp_path / "fins.csv"
    rc, _, err = run_cli("sweep", "rocket", "--set", "design=simple", "--set", "motor=C6-5",
                         "--param", "fin-span=0.02:0.04:0.01", "--out", str(out), "--no-progress")
    assert rc == 0, err
    rows = list(csv.DictReader(out.open()))
    assert [float(r["fin_span_m"]) for r in rows] == [0.02, 0.03, 0.04]
    apogees = [float(r["apogee_m"]) for r in rows]
    assert all(200 < a < 400 for a in apogees)
    assert apogees[0] > apogees[2]  # larger fins: more drag
    one = run(RocketParams(design="simple", motor="C6-5", fin_span_m=0.03)).summary["apogee_m"]
    assert apogees[1] == pytest.approx(one, rel=1e-9)  # a sweep row is the single run


def test_plot_draws_the_rocket_and_its_drag(run_cli, tmp_path):
    png = tmp_path / "r.png"
    rc, _, err = run_cli("rocket", "--design", "simple", "--motor", "C6-5", "--plot", str(png))
    assert rc == 0, err
    assert png.stat().st_size > 20000


def test_dopri5_flies_a_design(run_cli):
    rc, out, err = run_cli("rocket", "--design", "simple", "--motor", "C6-5", "--method", "dopri5", "--json")
    assert rc == 0, err
    fixed = run(RocketParams(design="simple", motor="C6-5")).summary["apogee_m"]
    assert json.loads(out)["apogee_m"] == pytest.approx(fixed, rel=2e-3)


def _one_line_exit_2(run_cli, *argv):
    rc, out, err = run_cli(*argv)
    assert rc == 2, (out, err)
    lines = [ln for ln in err.strip().splitlines() if ln.startswith("motionsim: error")]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]


def test_bad_design_files_get_one_line_and_exit_2(run_cli, tmp_path):
    truncated = tmp_path / "cut.ork"
    truncated.write_bytes(SIMPLE.read_bytes()[:5000])
    assert "design" in _one_line_exit_2(run_cli, "rocket", "--design", str(truncated))
    bomb = tmp_path / "bomb.ork"
    bomb.write_text('<?xml version="1.0"?><!DOCTYPE r [<!ENTITY a "aaaaaaaaaa"><!ENTITY b "&a;&a;&a;&a;">]>'
                    "<openrocket><rocket>&b;</rocket></openrocket>")
    assert "without DTDs or entities" in _one_line_exit_2(run_cli, "rocket", "--design", str(bomb))
    neg = tmp_path / "neg.toml"
    neg.write_text('name = "n"\n[[stage]]\n[[stage.part]]\nkind = "bodytube"\nlength_m = -0.3\nouter_radius_m = 0.01\n')
    assert "length_m" in _one_line_exit_2(run_cli, "rocket", "--design", str(neg))
    assert "design" in _one_line_exit_2(run_cli, "rocket", "--design", str(tmp_path / "missing.ork"))


def test_an_unsupported_component_is_named(run_cli, tmp_path):
    import zipfile

    xml = zipfile.ZipFile(SIMPLE).read("rocket.ork").decode()
    xml = xml.replace("<launchlug>", "<widget><name>Odd part</name></widget><launchlug>", 1)
    odd = tmp_path / "odd.ork"
    odd.write_text(xml)
    line = _one_line_exit_2(run_cli, "rocket", "--design", str(odd))
    assert "widget" in line and "Body tube" in line
