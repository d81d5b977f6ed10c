"""The lander model, its bound, verdicts, session and CLI (issue 4)."""

import json
import math

import numpy as np
import pytest

from motionsim.models import lander as L


@pytest.fixture(autouse=True)
def _home(tmp_path, monkeypatch):
    monkeypatch.setenv("MOTIONSIM_HOME", str(tmp_path / "home"))


WORKED = ["lander", "--mass", "1000", "--max-thrust", "10000", "--fuel", "500", "--burn-rate", "0", "--altitude", "10000",
          "--vspeed", "-100", "--range", "100", "--hspeed", "-10", "--throttle", "100,50", "--dt", "0.1", "--steps", "1",
          "--fast", "--json"]


def test_worked_example_cli(run_cli):
    """Must show: the text's worked example, one 0.1 s step."""
    rc, out, err = run_cli(*WORKED)
    assert rc == 0, err
    s = json.loads(out)
    print(out)
    assert s["vspeed_mps"] == -99.162
    assert s["altitude_m"] == 9990.0838
    assert s["hspeed_mps"] == -9.5
    assert s["range_m"] == 99.05
    assert s["mass_kg"] == 1000.0
    for key in ("outcome", "touchdown_speed_mps", "range_m", "fuel_left_kg", "flight_time_s", "score", "landable"):
        assert key in s
    assert s["landable"] is True


def test_worked_example_model_unrounded():
    prm = L.LanderParams(mass_kg=1000, max_thrust_n=10000, fuel_kg=500, burn_rate_kg_per_ns=0, altitude_m=10000,
                         vspeed_mps=-100, range_m=100, hspeed_mps=-10, throttle_v=1, throttle_h=0.5)
    r = L.run(prm, dt=0.1, steps=1)
    f = r.final
    assert f["vspeed"] == pytest.approx(-100 + 0.1 * (10000 / 1000 - 1.62), abs=1e-12)
    assert f["altitude"] == pytest.approx(10000 + 0.1 * f["vspeed"], abs=1e-9)  # the new speed moves the LEM
    assert f["hspeed"] == pytest.approx(-9.5, abs=1e-12)
    assert f["range"] == pytest.approx(99.05, abs=1e-12)


def test_fuel_burn_rate_and_abs_horizontal():
    # listing's burn rate: kg per N s; |horizontal| burns too (fix); as printed, negative B... refuels
    base = dict(mass_kg=1000, max_thrust_n=10000, fuel_kg=500, burn_rate_kg_per_ns=1e-3, altitude_m=10000,
                vspeed_mps=0, range_m=0)
    r = L.run(L.LanderParams(throttle_v=0.5, throttle_h=-0.3, **base), dt=0.01, steps=100)
    # 1 s of (5000 + 3000) N at 1e-3 kg/(N s) = 8 kg
    assert r.final["mass"] == pytest.approx(1000 - 8.0, abs=1e-9)
    r2 = L.run(L.LanderParams(throttle_v=0.5, throttle_h=-0.3, abs_h_burn=False, **base), dt=0.01, steps=100)
    # as printed, (A+B) with B = USR(2) = -(model horizontal): +0.3*10000 adds: 5000 + 3000 as well
    assert r2.final["mass"] == pytest.approx(1000 - 8.0, abs=1e-9)
    r3 = L.run(L.LanderParams(throttle_v=0.1, throttle_h=0.3, abs_h_burn=False, **base), dt=0.01, steps=100)
    # as printed, B = -3000 N: (1000 - 3000) N burns negative fuel: the tank fills up by 2 kg
    assert r3.final["mass"] == pytest.approx(1000 + 2.0, abs=1e-9)


def test_rocket_equation_with_exhaust_velocity():
    """Full thrust until dry with g ~ 0: delta v = v_e ln(m0/m1) (closed form)."""
    prm = L.LanderParams(gravity_mps2=1e-9, mass_kg=15000, fuel_kg=5000, max_thrust_n=45000, exhaust_velocity_mps=3050,
                         altitude_m=1e6, vspeed_mps=0, range_m=0, throttle_v=1.0)
    burn_time = 5000 / (45000 / 3050)
    r = L.run(prm, dt=0.01, steps=int(burn_time / 0.01) + 200)
    dv = r.final["vspeed"]
    assert dv == pytest.approx(3050 * math.log(15000 / 10000), rel=1e-4)
    assert r.final["mass"] == pytest.approx(10000, abs=0.2)
    assert r.event("fuel_out").t == pytest.approx(burn_time, abs=0.02)


def test_fuel_exhaustion_stops_thrust():
    prm = L.LanderParams(mass_kg=1000, fuel_kg=10, max_thrust_n=10000, burn_rate_kg_per_ns=1e-3, altitude_m=5000,
                         vspeed_mps=0, range_m=0, throttle_v=1.0)
    s = L.LanderSession(prm)
    s.run(200)  # fuel lasts 1 s
    v1 = s.state()["vspeed_mps"]
    s.step(100)
    v2 = s.state()["vspeed_mps"]
    assert s.state()["fuel_kg"] == 0.0
    assert v2 - v1 == pytest.approx(-1.62, abs=1e-9)  # free fall: thrust 0 at the dry mass


def test_touchdown_interpolated_free_fall():
    """Free fall from rest at 100 m: the touchdown at 4 m, time and speed interpolated inside the step."""
    prm = L.LanderParams(mass_kg=1000, fuel_kg=100, altitude_m=100, vspeed_mps=0, range_m=20, hspeed_mps=1.0)
    s = L.LanderSession(prm, dt=0.01)
    s.run()
    t, st = s.touchdown
    t_exact = math.sqrt(2 * 96 / 1.62)
    assert st["altitude"] == 4.0
    assert t == pytest.approx(t_exact, abs=0.02)           # first-order method, 0.01 s step
    assert abs(t - round(t, 2)) > 1e-6                      # inside a step, not at a sample
    assert -st["vspeed"] == pytest.approx(1.62 * t_exact, abs=0.03)
    assert st["range"] == pytest.approx(20 + t, abs=1e-9)   # hspeed 1 m/s, interpolated with the time
    r = s.result()
    assert r["outcome"] == "crash" and r["crater_depth_m"] > 0


def test_verdict_grades():
    assert L.verdict(0.5, 5, 100, 200)["outcome"] == "perfect"
    assert L.verdict(2.9, 127, 0, 200)["outcome"] == "good"
    assert L.verdict(2.9, -128, 0, 200)["outcome"] == "long walk"
    assert L.verdict(3.0, 0, 100, 200)["outcome"] == "hard"
    c = L.verdict(20.0, 0, 100, 200, mass_kg=1500, g=1.62)
    assert c["outcome"] == "crash" and c["score"] == 0
    # gravity-regime scaling: depth = 0.2 (E / (rho g))^(1/4)
    assert c["crater_depth_m"] == pytest.approx(0.2 * (0.5 * 1500 * 400 / (1500 * 1.62)) ** 0.25, abs=1e-3)
    perfect_full = L.verdict(0.0, 0, 200, 200)
    assert perfect_full["score"] == 1450 and L.verdict(0.0, 0, 0, 200)["score"] == 1200
    assert perfect_full["score_parts"] == {"landing": 1000, "speed": 150, "range": 50, "fuel": 250}
    assert L.verdict(1.5, 64, 100, 200)["score"] == 500 + 75 + 25 + 125


@pytest.mark.parametrize("fuel_frac", np.linspace(0.0, 1.0, 21))
def test_perfect_beats_good_for_every_fuel_level(fuel_frac):
    """The worst perfect landing (0.99 m/s, 9.9 m, fuel_frac) outscores the best good one with all the fuel,
    and a good one with no fuel outscores a long walk with all of it (issue 27: it was perfect 908, good 961)."""
    worst_perfect = L.verdict(0.999, 9.99, fuel_frac * 200, 200)
    best_good = L.verdict(1.0, 10.0, 200, 200)
    assert worst_perfect["outcome"] == "perfect" and best_good["outcome"] == "good"
    assert worst_perfect["score"] > best_good["score"]
    worst_good = L.verdict(2.999, 127.9, fuel_frac * 0, 200)
    assert worst_good["score"] > L.verdict(0.0, 500.0, 200, 200)["score"]   # a long walk
    assert L.verdict(2.9, 0.0, 200, 200)["score"] > L.verdict(3.0, 0.0, 200, 200)["score"] > \
        L.verdict(6.0, 0.0, 200, 200)["score"]


def _brute_burn(alt, vs, m, fuel, F, q, g, land, ti, dt):
    """Coast to ti, then full thrust integrated with small Euler steps: (hit the ground in the burn?, speed)."""
    h = alt + vs * ti - 0.5 * g * ti * ti
    v = vs - g * ti
    mm, f = m, fuel
    while h > land:
        if f > 0:
            dm = F * q * dt
            a = F / mm - g
            mm -= dm
            f -= dm
        else:
            a = -g
        v += a * dt
        h += v * dt
        if v >= 0:
            return False, 0.0
    return f > 0, abs(v)


def _brute_best_burn(alt, vs, m, fuel, F, q, g, land, dt=1e-3):
    """Independent reference: bisect the ignition time with numerically integrated burns."""
    lo, hi = 0.0, (vs + math.sqrt(vs * vs + 2 * g * (alt - land))) / g
    hit, sp = _brute_burn(alt, vs, m, fuel, F, q, g, land, lo, dt)
    if hit:
        return sp
    best = abs(vs - g * hi)
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        hit, sp = _brute_burn(alt, vs, m, fuel, F, q, g, land, mid, dt)
        if hit or sp > 0:
            hi = mid
            best = sp
        else:
            lo = mid
    return best


@pytest.mark.parametrize("i", [0, 1, 8, 3])
def test_best_burn_against_brute_force(i):
    a = L.classic_arrays(12, 11, 1.3)
    args = (a["altitude"][i], a["vspeed"][i], a["mass"][i], a["fuel"][i], a["thrust"][i], a["burn_rate"][i], 1.62, 4.0)
    sp, _ = L.best_burn(*args)
    ref = _brute_best_burn(*args)
    assert sp == pytest.approx(ref, abs=max(0.3, 0.02 * ref))


def test_seed_notes_landable_fractions():
    """SEED-NOTES: with the best burn only ~82 % of the listing's starts land at S = 1.3 (89 % at 1.0, 75 % at 2.0)."""
    got = {}
    for S, expect in ((1.0, 0.89), (1.3, 0.82), (2.0, 0.75)):
        a = L.classic_arrays(4000, 7, S)
        sp = np.array([L.best_burn(a["altitude"][i], a["vspeed"][i], a["mass"][i], a["fuel"][i], a["thrust"][i],
                                   a["burn_rate"][i], 1.62, 4.0)[0] for i in range(4000)])
        got[S] = float((sp < 3).mean())
        assert got[S] == pytest.approx(expect, abs=0.02)
    print("vertical best-burn landable fractions:", got)
    assert got[1.0] > got[1.3] > got[2.0]  # a larger "safety factor" makes the game harder


def test_session_replay_exact():
    s = L.LanderSession("fair", 5)
    s.set_input(0.3, 0.0)
    s.step(300)
    s.set_input(0.0, -0.2)
    s.step(120)
    s.set_mode("assist", -3.0)
    s.step(500)
    s.set_vs_command(-1.5)
    s.run()
    rec = json.loads(json.dumps(s.record))
    assert rec["seed"] == 5 and rec["scenario"] == "fair"
    assert [r[0] for r in rec["inputs"]] == [0, 300, 420, 920]
    s2 = L.LanderSession.replay(rec)
    assert s2.touchdown == s.touchdown
    assert s2.result() == s.result()
    # and a different input changes the flight (the replay is not trivially equal)
    rec["inputs"][1][1] = 0.4
    assert L.LanderSession.replay(rec).touchdown != s.touchdown


def test_session_state_keys_and_hover():
    s = L.LanderSession("classic", 3)
    st = s.state()
    for k in ("t_s", "altitude_m", "range_m", "vspeed_mps", "hspeed_mps", "mass_kg", "fuel_kg", "fuel_pct", "hover_s",
              "throttle_v", "throttle_h", "mode", "low_fuel", "done"):
        assert k in st
    p = s.params
    assert st["hover_s"] == pytest.approx(p.fuel_kg / (p.mass_kg * p.gravity_mps2 * p.burn_rate))
    assert st["fuel_pct"] == 100.0


def test_autopilot_in_session_shows_throttle():
    s = L.LanderSession("fair", 8, mode="autopilot")
    seen = 0.0
    while not s.done:
        s.step(50)
        seen = max(seen, s.state()["throttle_v"])
    assert seen > 0.9  # the burn rides full thrust
    r = s.result()
    assert r["outcome"] in ("perfect", "good") and r["autopilot"] is True


def test_apollo_limits_and_landing():
    p = L.apollo_start()
    assert p.exhaust_velocity_mps == 3050 and p.max_thrust_n == 45000 and p.altitude_m == 150
    assert L.engine_throttle(0.03, 0.1, 0.6) == 0.0
    assert L.engine_throttle(0.07, 0.1, 0.6) == 0.1
    assert L.engine_throttle(0.7, 0.1, 0.6) == 0.6
    assert L.engine_throttle(0.9, 0.1, 0.6) == 1.0
    s = L.LanderSession("apollo", mode="autopilot")
    s.run()
    assert s.result()["outcome"] in ("perfect", "good")


def test_body_gravity_modern_beside_1977(run_cli):
    rc, out, err = run_cli("lander", "--body", "mars", "--seed", "2", "--autopilot", "--fast")
    assert rc == 0, err
    assert "mars: gravity 3.84 m/s^2 (1977 table 3.84, modern 3.71)" in out
    rc, out, err = run_cli("lander", "--body", "mars", "--modern-gravity", "--seed", "2", "--autopilot", "--fast", "--json")
    assert json.loads(out)["gravity_mps2"] == 3.71


def test_toml_scenario_and_flags_win(run_cli, tmp_path):
    f = tmp_path / "s.toml"
    f.write_text('start = "custom"\nmass = 2000\nfuel = 600\nmax_thrust = 12000\nburn_rate = 0.0005\n'
                 'altitude = 500\nvspeed = -20\nrange = 30\n')
    rc, out, err = run_cli("lander", "--scenario-file", str(f), "--altitude", "800", "--autopilot", "--fast", "--json")
    assert rc == 0, err
    s = json.loads(out)
    assert s["scenario"] == "custom" and s["outcome"] in ("perfect", "good")
    rc, out, err = run_cli("lander", "--scenario-file", str(f), "--steps", "1", "--fast", "--json", "--altitude", "800")
    s = json.loads(out)
    assert s["altitude_m"] == pytest.approx(800 - 0.01 * (20 + 0.01 * 1.62), abs=1e-6)
    bad = tmp_path / "b.toml"
    bad.write_text("masss = 3\n")
    rc, out, err = run_cli("lander", "--scenario-file", str(bad), "--fast")
    assert rc == 2 and "masss" in err and "Traceback" not in err


def test_bad_input_one_line(run_cli):
    rc, out, err = run_cli("lander", "--throttle", "120,0", "--fast")
    assert rc == 2 and "--throttle" in err and len(err.strip().splitlines()) == 1
    rc, out, err = run_cli("lander", "--fuel", "2000", "--mass", "1000", "--fast")
    assert rc == 2 and "--fuel = 2000.0 is not accepted: expected less than the mass (1000 kg)" in err


def test_json_landable_and_logbook(run_cli):
    rc, out, err = run_cli("lander", "--start", "classic", "--seed", "4", "--autopilot", "--fast", "--json")
    s = json.loads(out)
    assert s["landable"] is False and s["outcome"] == "crash"  # a start no burn can land
    rc, out, err = run_cli("lander", "--seed", "4", "--autopilot", "--fast", "--json")
    s2 = json.loads(out)
    assert s2["landable"] is True and s2["outcome"] in ("perfect", "good")
    rc, out, err = run_cli("logbook", "--json")
    rows = json.loads(out)
    assert [r["id"] for r in rows] == [s2["logbook_id"], s["logbook_id"]]
    assert rows[0]["outcome"] == s2["outcome"] and rows[0]["score"] == s2["score"]
    rc, out, err = run_cli("logbook", "--best", "--json")
    best = json.loads(out)
    assert best["assisted"][0]["id"] == s2["logbook_id"] and best["manual"] == []
    rc, out, err = run_cli("logbook")
    assert rc == 0 and "latest flights" in out


def test_replay_cli_from_logbook(run_cli, tmp_path):
    rc, out, err = run_cli("lander", "--seed", "6", "--throttle", "20,0", "--fast", "--json")
    s = json.loads(out)
    rec = tmp_path / "r.json"
    rc, _, err = run_cli("logbook", "--export", str(s["logbook_id"]), "--out", str(rec))
    assert rc == 0, err
    for src in (str(rec), f"@{s['logbook_id']}"):
        rc, out, err = run_cli("lander", "--replay", src, "--fast", "--json")
        r = json.loads(out)
        for k in ("touchdown_speed_mps", "range_m", "fuel_left_kg", "flight_time_s", "score"):
            assert r[k] == s[k]


def test_conventions_positive_thrust_pushes_left():
    prm = L.LanderParams(altitude_m=1000, vspeed_mps=0, range_m=0, hspeed_mps=0, throttle_h=0.5, burn_rate_kg_per_ns=0)
    s = L.LanderSession(prm)
    s.step(100)
    st = s.state()
    assert st["hspeed_mps"] > 0 and st["range_m"] > 0       # left is positive
    assert st["vspeed_mps"] == pytest.approx(-1.62, abs=1e-9)  # up is positive: falling


def test_assist_holds_the_descent_rate_and_hud_warns_low_fuel():
    from motionsim.cli.lander_tui import apply_key, hud_lines

    prm = L.LanderParams(mass_kg=1000, fuel_kg=18, max_thrust_n=5000, burn_rate_kg_per_ns=3e-4, altitude_m=2000,
                         vspeed_mps=-10, range_m=0)
    s = L.LanderSession(prm)
    assert not any("LOW FUEL" in ln for ln in hud_lines(s))
    s.set_mode("assist", -2.0)
    s.step(1500)
    assert s.state()["vspeed_mps"] == pytest.approx(-2.0, abs=0.01)
    apply_key(s, "w")                      # in assist the keys change the commanded rate
    assert s.inputs[3] == -1.5
    s.step(1000)
    assert s.state()["vspeed_mps"] == pytest.approx(-1.5, abs=0.01)
    st = s.state()
    assert not st["low_fuel"] and st["fuel_pct"] > 15 and st["hover_s"] > 5   # 19 %, 7 s of hover: not low yet
    s.step(300)
    st = s.state()
    assert st["low_fuel"] and st["fuel_pct"] < 15
    assert any("LOW FUEL" in ln for ln in hud_lines(s))
    apply_key(s, "m")                      # back to manual: keys step the throttle again
    apply_key(s, "w")
    apply_key(s, "w")
    assert s.inputs[2] == "manual" and s.inputs[0] == pytest.approx(0.2)


def test_odd_starts_never_break_the_session():
    """No engine, no fuel, no burn rate, start below the ground, heavy gravity: the session and its JSON stay sound."""
    rng = np.random.default_rng(0)
    for _ in range(12):
        m = float(rng.uniform(100, 20000))
        prm = L.LanderParams(mass_kg=m, fuel_kg=float(rng.uniform(0, 0.9)) * m,
                             max_thrust_n=float(rng.choice([0, rng.uniform(0, 10 * m * 1.62)])),
                             burn_rate_kg_per_ns=float(rng.choice([0, rng.uniform(0, 2e-3)])),
                             altitude_m=float(rng.uniform(-10, 3000)), vspeed_mps=float(rng.uniform(-100, 50)),
                             range_m=float(rng.uniform(-500, 500)), hspeed_mps=float(rng.uniform(-20, 20)),
                             gravity_mps2=float(rng.uniform(0.2, 25)), max_hthrust_n=float(rng.choice([0, 1000])),
                             t_end_s=60)
        for mode in ("autopilot", "assist", "manual"):
            s = L.LanderSession(prm, mode=mode)
            s.set_input(float(rng.uniform(0, 1)), float(rng.uniform(-1, 1)))
            s.run()
            assert s.done
            r = s.result()
            json.dumps(r, allow_nan=False)
            json.dumps(s.state(), allow_nan=False)
            assert r["outcome"] in L.OUTCOMES


# ---- the flags, made from LanderParams ----------------------------------------------------

#: the flags `motionsim lander` has always had for LanderParams fields, each the field it sets
TODAYS_FLAGS = {
    "--mass": "mass_kg", "--max-thrust": "max_thrust_n", "--max-hthrust": "max_hthrust_n", "--fuel": "fuel_kg",
    "--burn-rate": "burn_rate_kg_per_ns", "--exhaust-velocity": "exhaust_velocity_mps", "--altitude": "altitude_m",
    "--vspeed": "vspeed_mps", "--range": "range_m", "--hspeed": "hspeed_mps", "--gravity": "gravity_mps2",
}


def _lander_parser():
    import argparse

    from motionsim.cli.main import build_parser

    top = build_parser(only="lander")
    sub = next(a for a in top._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices["lander"]


def test_lander_flags_are_generated_with_todays_names():
    from motionsim import programs
    from motionsim.cli.lander import OWN_FIELDS, START_FIELDS
    from motionsim.cli.params_cli import help_of

    prog = programs.get("lander")
    fields = {f.name: f for f in prog.param_fields()}
    actions = _lander_parser()._actions
    # the start values: default None (the start's value), set only when given
    start = {a.option_strings[0]: a for a in actions if a.dest in START_FIELDS}
    for flag, name in TODAYS_FLAGS.items():
        assert flag in start and start[flag].dest == name, flag
    assert {a.dest for a in start.values()} == set(START_FIELDS)
    for flag, a in start.items():
        f = fields[a.dest]
        assert flag == prog.flag_of(f.name) and a.default is None
        assert a.help.replace("%%", "%").startswith(help_of(f, None) + "; default: the start's"), a.help
    # the other fields: add_params's flags, with the Params defaults
    gen = {a.option_strings[0]: a for a in actions if hasattr(a, "param_field")}
    assert {a.param_field for a in gen.values()} == set(fields) - set(OWN_FIELDS) - set(START_FIELDS)
    for flag, a in gen.items():
        f = fields[a.param_field]
        assert a.dest == f.name and flag == prog.flag_of(f.name) and a.default == f.default
        assert a.help.replace("%%", "%") == help_of(f)


def test_lander_flags_override_the_start_only_when_given(tmp_path):
    from motionsim.cli.lander import build_params

    parser = _lander_parser()

    def params(*argv):
        return build_params(parser.parse_args(list(argv)))[0]

    assert params("--seed", "3") == L.make_scenario("fair", 3)
    # difficulty levels as on the web: the random starts' fuel safety factor by name; --safety wins
    for level, safety in L.DIFFICULTIES.items():
        assert params("--seed", "3", "--difficulty", level) == L.make_scenario("fair", 3, safety=safety)
    assert params("--seed", "3", "--difficulty", "easy", "--safety", "1.7") == L.make_scenario("fair", 3, safety=1.7)
    assert params("--seed", "3", "--difficulty", "easy").burn_rate < params("--seed", "3", "--difficulty", "hard").burn_rate
    assert params("--start", "apollo") == L.make_scenario("apollo")
    assert params("--start", "apollo", "--throttle-min", "0.2").throttle_min == 0.2
    assert params("--seed", "3", "--t-end", "50") == L.make_scenario("fair", 3, t_end_s=50.0)  # no start value: fair
    assert params("--seed", "3", "--altitude", "500") == L.make_scenario("custom", 3, altitude_m=500.0)
    f = tmp_path / "s.toml"
    f.write_text('start = "apollo"\nt_end = 100\nland_alt_m = 2\n')
    assert params("--toml", str(f)).t_end_s == 100.0 and params("--toml", str(f)).land_alt_m == 2.0
    assert params("--toml", str(f), "--t-end", "50").t_end_s == 50.0  # the flag wins
    assert params("--toml", str(f), "--t-end", "3600").t_end_s == 100.0  # at its default, as --safety: the file's


def test_lander_model_errors_name_the_flag(run_cli, tmp_path):
    rc, _, err = run_cli("lander", "--mass", "-1", "--fast")
    assert rc == 2 and "--mass = -1.0 is not accepted: expected a number > 0 kg" in err
    rc, _, err = run_cli("lander", "--seed", "1", "--ap-k-lo", "2", "--fast")
    assert rc == 2 and "--ap-k-lo = 2.0 is not accepted" in err
    rc, _, err = run_cli("lander", "--mass-first", "maybe", "--fast")
    assert rc == 2 and "--mass-first = 'maybe': expected true or false" in err
    f = tmp_path / "s.toml"
    f.write_text("fuel = 5000\n")
    rc, _, err = run_cli("lander", "--toml", str(f), "--fast")
    assert rc == 2 and f"{f}: --fuel = 5000 is not accepted" in err


def test_again_flies_a_logbook_flights_start(run_cli):
    """--again @ID: the same start as a logbook flight, flown anew (the retry of a start from the logbook)."""
    rc, out, err = run_cli("lander", "--seed", "7", "--autopilot", "--fast", "--json")
    s = json.loads(out)
    rc, out, err = run_cli("lander", "--again", f"@{s['logbook_id']}", "--autopilot", "--fast", "--json")
    assert rc == 0, err
    a = json.loads(out)
    assert a["seed"] == 7 and a["scenario"] == s["scenario"] and a["logbook_id"] != s["logbook_id"]
    for k in ("touchdown_speed_mps", "range_m", "fuel_left_kg", "flight_time_s", "score"):
        assert a[k] == s[k]
    rc, out, err = run_cli("lander", "--again", f"@{s['logbook_id']}", "--fast", "--json")   # by hand, engine off
    m = json.loads(out)
    assert m["seed"] == 7 and m["outcome"] == "crash" and not m["assisted"]
    rc, out, err = run_cli("lander", "--again", "@99999", "--fast")
    assert rc == 2 and "--again" in err and len(err.strip().splitlines()) == 1
