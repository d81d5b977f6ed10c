"""EVEL as a game in the terminal (issue 27): ``motionsim jump --play`` driven through tmux, and its hints."""

import os
import re
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from motionsim.models import jump as J

ROOT = Path(__file__).resolve().parents[1]


def _winning_speed():
    d = J.JumpParams()
    for v in np.arange(30.0, 90.0, 0.5):
        if J.run(d.replace(speed_mps=float(v))).summary["outcome"] == "landed":
            return float(v)
    raise AssertionError("no winning speed at the default angle")


@pytest.mark.parametrize("speed,words", [(45.0, "SHORT by 28.5 m: more speed"), (60.0, "LONG by 44.5 m: less speed")])
def test_the_hint_says_how_far_and_what_to_change(speed, words):
    prm = J.JumpParams(speed_mps=speed)
    s = J.run(prm).summary
    assert J.hint(s, prm).startswith(words)
    assert f"{abs(s['miss_m']):.1f}" in words and s["hint"] == J.hint(s, prm)


def test_the_hint_for_a_hard_landing_names_the_impact():
    prm = J.JumpParams(angle_deg=30, speed_mps=52.0, lip_height_m=4.0, landing_slope_deg=15.0)
    s = J.run(prm).summary
    assert s["outcome"] == "hard-landing" and J.hint(s, prm).startswith("ON THE RAMP but")


@pytest.mark.skipif(shutil.which("tmux") is None, reason="needs tmux")
def test_play_in_tmux(tmp_path):
    win = _winning_speed()
    sock = str(tmp_path / "tmux.sock")
    env = {"PYTHONPATH": str(ROOT / "src"), "MOTIONSIM_HOME": str(tmp_path / "home"),
           "MOTIONSIM_CACHE": os.environ.get("MOTIONSIM_CACHE", str(tmp_path / "cache")), "TERM": "xterm"}
    if os.environ.get("NUMBA_CACHE_DIR"):
        env["NUMBA_CACHE_DIR"] = os.environ["NUMBA_CACHE_DIR"]
    cmd = " ".join(f"{k}={shlex.quote(v)}" for k, v in env.items())
    cmd = f"env {cmd} {shlex.quote(sys.executable)} -m motionsim jump --play; echo EXIT=$?; sleep 60"
    tmux = ["tmux", "-S", sock]
    subprocess.run([*tmux, "new-session", "-d", "-x", "100", "-y", "50", "-c", str(tmp_path), cmd], check=True)

    def screen():
        return subprocess.run([*tmux, "capture-pane", "-p", "-J", "-S", "-2000"], capture_output=True, text=True).stdout

    def wait(pattern, count=1, timeout=90.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            text = screen()
            if len(re.findall(pattern, text)) >= count:
                return text
            time.sleep(0.2)
        raise AssertionError(f"never saw {pattern!r} x{count}; screen:\n{screen()[-3000:]}")

    def keys(text):
        subprocess.run([*tmux, "send-keys", "-l", text], check=True)
        subprocess.run([*tmux, "send-keys", "Enter"], check=True)

    try:
        wait(r"Ramp angle, deg \[30\]:")
        keys("")                                   # Enter keeps the default angle
        wait(r"Speed at the lip, m/s \[45\]:")
        keys("45")
        out = wait(r"Attempt 1: SHORT by [0-9.]+ m: more speed")
        assert "BBBB" in out and "X" in out and "The bus is totalled" in out
        wait(r"Ramp angle, deg \[30\]:", 2)
        keys("30")
        keys(f"{win:g}")
        out = wait(r"Streak 1 \(best 1\)\. Next: 13 buses\.")
        assert "Attempt 2: LANDED!" in out and "The crowd goes wild" in out
        wait(r"Jump 13 buses")
        keys("q")
        out = wait(r"EXIT=\d+")
        assert "2 attempts, 1 landing, best streak 1." in out and "EXIT=0" in out
    finally:
        subprocess.run([*tmux, "kill-server"], capture_output=True)


def test_play_and_solve_do_not_mix(run_cli):
    rc, _, err = run_cli("jump", "--play", "--solve")
    assert rc == 2 and "--play" in err and "one of --play or --solve" in err


def test_play_loop_counts_rejects_and_quits(capsys):
    """The loop without a terminal: typed lines in, a bad angle named and asked again, the tally at the end."""
    from motionsim import programs
    from motionsim.cli.jump import ascii_picture
    from motionsim.cli.jump_play import play

    lines = iter(["95", "45", "", "", "q"])
    rc = play(J.JumpParams(), programs.get("jump"), "seed-pc2", 0.01, ascii_picture, read=lambda prompt: next(lines))
    out = capsys.readouterr().out
    assert rc == 0
    assert "Ramp angle, deg 95 is not accepted: a number in [1.0, 89.0] deg; try again" in out
    assert out.count("Attempt 1: SHORT by 28.5 m") == 1 and "1 attempt, 0 landings, best streak 0." in out
