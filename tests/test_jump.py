"""EVEL: the text's worked example, closed forms, verdicts and the CLI."""

import json
import math

import numpy as np
import pytest

from motionsim.core.simulate import simulate
from motionsim.models import jump as J

# vertical 30 m/s, horizontal 40 m/s: speed 50 m/s along GAMA = atan(30/40)
#: the course before issue 27 (a 4 m lip, a 15 deg landing ramp): from 30 deg no speed lands clean on it
OLD_COURSE = {"lip_height_m": 4.0, "landing_slope_deg": 15.0}
EXAMPLE = J.JumpParams(mass_kg=150.0, cd_kgpm=0.25, speed_mps=50.0, angle_deg=math.degrees(math.atan2(30, 40)))


def test_worked_example_drag_and_components():
    pk = J.MODEL.pack(EXAMPLE)
    assert pk.y0[J.IVX] == pytest.approx(40.0) and pk.y0[J.IVZ] == pytest.approx(30.0)
    kern = J.MODEL.kernels()
    o = np.empty(len(J.MODEL.outputs))
    kern.outputs_at(0.0, pk.y0, pk.p, pk.tab, o)
    speed, gama, drag, d_h, d_v, _ = o
    assert speed == pytest.approx(50.0)
    assert drag == pytest.approx(625.0)                  # 0.25 x 50^2
    assert gama == pytest.approx(36.87, abs=0.005)       # atan(30/40)
    assert d_v == pytest.approx(375.0)                   # 625 sin(GAMA)
    assert d_h == pytest.approx(500.0)                   # 625 cos(GAMA)
    assert math.hypot(d_v, d_h) == pytest.approx(625.0)
    # the model's deriv: forces summed, divided by the mass
    dy = np.empty(4)
    kern.deriv_at(0.0, pk.y0, pk.p, pk.tab, dy)
    assert dy[J.IVX] == pytest.approx(-500 / 150)
    assert dy[J.IVZ] == pytest.approx(-375 / 150 - 9.8)


def test_worked_example_one_step_is_explicit_euler_on_speed():
    """The text's arithmetic, 30 - (375/150 + 9.8) x 0.1 = 28.77 and 40 - 500/150 x 0.1 = 39.667, is one
    explicit Euler step of the speed: the new speed from the acceleration at the start of the step."""
    res = simulate(J.MODEL, EXAMPLE, method="euler", dt=0.1, t1=0.1)
    assert res.t[-1] == pytest.approx(0.1)
    assert res.final["vz"] == pytest.approx(28.770, abs=0.01)
    assert res.final["vx"] == pytest.approx(39.667, abs=0.01)
    assert res.final["vz"] == pytest.approx(30 - (375 / 150 + 9.8) * 0.1, abs=1e-12)
    assert res.final["vx"] == pytest.approx(40 - 500 / 150 * 0.1, abs=1e-12)
    # the predictor-corrector the text recommends for the game differs in the third decimal
    pc = simulate(J.MODEL, EXAMPLE, method="seed-pc2", dt=0.1, t1=0.1)
    assert abs(pc.final["vx"] - 39.667) > 1e-3 and abs(pc.final["vx"] - 39.667) < 0.02


def test_no_drag_apex_matches_closed_form():
    prm = J.JumpParams(cd_kgpm=0.0, speed_mps=40.0, angle_deg=35.0, lip_height_m=4.0)
    res = J.run(prm)
    vz0 = 40 * math.sin(math.radians(35))
    assert res.summary["max_height_m"] == pytest.approx(4.0 + vz0 ** 2 / (2 * 9.8), rel=1e-9)
    ap = res.event("apex")
    assert ap.t == pytest.approx(vz0 / 9.8, rel=1e-9)
    assert ap.state["x"] == pytest.approx(40 * math.cos(math.radians(35)) * vz0 / 9.8, rel=1e-9)


def test_drag_shortens_the_jump():
    vac = J.run(J.JumpParams(cd_kgpm=0.0, obstacle="cars", count=1)).summary["touchdown_x_m"]
    air = J.run(J.JumpParams(obstacle="cars", count=1)).summary["touchdown_x_m"]
    assert air < vac


@pytest.mark.parametrize("speed,outcome,words", [
    (45.0, "crashed", "bus number 10"),
    (51.5, "hard-landing", "landing ramp"),
    (60.0, "long", "Overshot"),
    (5.0, "crashed", "bus number 1 "),
])
def test_verdicts_over_12_buses(speed, outcome, words):
    res = J.run(J.JumpParams(obstacle="buses", count=12, angle_deg=30, speed_mps=speed, **OLD_COURSE))
    assert res.summary["outcome"] == outcome
    assert words in res.summary["verdict"]


def test_a_clean_landing_needs_a_flatter_ramp():
    # from 30 deg the descent is too steep for the 15 deg landing ramp; from 20 deg it lands clean
    v, res = J.solve_speed(J.JumpParams(angle_deg=20, **OLD_COURSE))
    assert res.summary["outcome"] in ("landed", "hard-landing")
    ok = J.run(J.JumpParams(angle_deg=20, speed_mps=v + 0.5, **OLD_COURSE))
    assert ok.summary["outcome"] == "landed" and "crowd goes wild" in ok.summary["verdict"]
    assert ok.summary["impact_across_ramp_mps"] <= 10.0
    steep = J.run(J.JumpParams(angle_deg=30, speed_mps=52.0, **OLD_COURSE))
    assert steep.summary["outcome"] == "hard-landing" and steep.summary["impact_across_ramp_mps"] > 10.0


def test_canyon_solve_finds_the_smallest_speed():
    prm = J.JumpParams(obstacle="canyon", angle_deg=45)
    v, res = J.solve_speed(prm)
    assert res.summary["outcome"] in ("landed", "hard-landing")
    assert res.summary["touchdown_x_m"] >= J.CANYON_WIDTH
    short = J.run(prm.replace(speed_mps=v - 0.05))
    assert short.summary["outcome"] in ("short", "crashed")
    assert "landing ramp" in short.summary["verdict"] or "canyon wall" in short.summary["verdict"]
    wall = J.run(prm.replace(speed_mps=v - 3.0))
    assert wall.summary["outcome"] == "short" and "far canyon wall" in wall.summary["verdict"]
    # drag makes it much harder than in a vacuum (sqrt(g w) = 119 m/s at 45 deg)
    assert v > 3 * math.sqrt(9.8 * J.CANYON_WIDTH)


def test_cli_jump_and_solve(run_cli, tmp_path):
    png = tmp_path / "jump.png"
    rc, out, err = run_cli("jump", "--over", "12", "buses", "--angle", "30", "--speed", "45", "--plot", str(png))
    assert rc == 0, err
    assert "bus number 11" in out and "X" in out and "BBBB" in out     # verdict and the ASCII arc
    assert png.read_bytes()[:4] == b"\x89PNG"
    rc, out, err = run_cli("jump", "--over", "canyon", "--angle", "45", "--solve", "--json")
    assert rc == 0, err
    s = json.loads(out)
    assert s["outcome"] in ("landed", "hard-landing") and s["solved_speed_mps"] > 300
    rc, _, err = run_cli("jump", "--over", "3", "trucks")
    assert rc == 2 and "N cars, N buses, or canyon" in err


def test_the_defaults_can_be_won():
    """Issue 27: at the default angle some speed from 30 to 90 m/s lands clean over the default 12 buses; the
    default speed itself is a miss the hint measures (short of the landing ramp)."""
    d = J.JumpParams()
    outcomes = {v: J.run(d.replace(speed_mps=v)).summary["outcome"] for v in np.arange(30.0, 90.0, 0.5)}
    wins = [v for v, o in outcomes.items() if o == "landed"]
    assert wins, "no winning speed at the default angle"
    assert 1 <= len(wins) <= 10          # a window to find, not a gift
    miss = J.run(d).summary
    assert miss["outcome"] != "landed" and miss["miss_m"] < 0
    # the hints: short of the window is short, past it long, by the distance to the ramp's ends
    lo, hi = J.run(d.replace(speed_mps=min(wins) - 2)).summary, J.run(d.replace(speed_mps=max(wins) + 2)).summary
    assert lo["miss_m"] < 0 and hi["outcome"] == "long" and hi["miss_m"] > 0
    assert hi["miss_m"] == pytest.approx(hi["touchdown_x_m"] - hi["landing_ramp_end_m"])


@pytest.mark.parametrize("obstacle,word", [("cars", "car"), ("buses", "bus")])
def test_the_verdict_names_what_was_jumped(obstacle, word):
    res = J.run(J.JumpParams(obstacle=obstacle, count=20, speed_mps=20.0))
    v = res.summary["verdict"]
    assert res.summary["outcome"] == "crashed" and f"The {word} is totalled" in v
    assert ("bus" in v) == (obstacle == "buses") and ("car " in v) == (obstacle == "cars")
