"""The terminal game driven end to end through a pseudo-terminal (issue 4, must show).

Keys go in through the pty, the HUD comes out of it: throttle keys change the
HUD, the flight ends with a verdict, the logbook has the flight, and the
flight's replay reproduces the same touchdown numbers.
"""

import json
import os
import re
import select
import subprocess
import sys
import time
from pathlib import Path

import pytest

pty = pytest.importorskip("pty")

ROOT = Path(__file__).resolve().parents[1]


def _read(fd, until, timeout=60.0):
    """Read the pty until the regex ``until`` shows up in the text so far (no timing asserted)."""
    buf = b""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        r, _, _ = select.select([fd], [], [], 0.2)
        if r:
            try:
                chunk = os.read(fd, 65536)
            except OSError:
                break
            if not chunk:
                break
            buf += chunk
            if re.search(until, buf.decode("utf-8", "replace")):
                return buf.decode("utf-8", "replace")
    raise AssertionError(f"never saw {until!r}; last output: {buf[-1500:]!r}")


def test_terminal_game_end_to_end(tmp_path):
    env = dict(os.environ)
    env["MOTIONSIM_HOME"] = str(tmp_path / "home")
    env["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + env.get("PYTHONPATH", "")
    env.setdefault("MOTIONSIM_CACHE", str(tmp_path / "cache"))
    env["TERM"] = "xterm"
    args = [sys.executable, "-m", "motionsim", "lander", "--start", "custom", "--mass", "1000", "--fuel", "300",
            "--max-thrust", "5000", "--burn-rate", "0.0003", "--altitude", "40", "--vspeed", "-3", "--range", "15", "--time-scale", "2"]
    pid, fd = pty.fork()
    if pid == 0:  # the child: the game on the pty
        os.chdir(tmp_path)
        os.execve(sys.executable, args, env)
    try:
        out = _read(fd, r"THROTTLE V \[\.{20}\]\s+0 %")          # the HUD is up, engine off
        os.write(fd, b"www")                                       # three steps of +10 %
        out = _read(fd, r"THROTTLE V \[#{6}\.{14}\]\s+30 %")      # the HUD shows 30 %
        os.write(fd, b"a")                                         # horizontal +10 % (pushes left)
        out = _read(fd, r"THROTTLE H \[\.{9}#\|\.{10}\]\s+\+10 %")
        out = _read(fd, r"VERDICT: (PERFECT|GOOD|LONG WALK|HARD|CRASH)", timeout=120)
        verdict = re.search(r"VERDICT: ([A-Z ]+?)\s{2,}", out).group(1).strip().lower()
        line = re.findall(r"touchdown ([0-9.]+) m/s, range (-?[0-9.]+) m, fuel left ([0-9.]+) kg, time ([0-9.]+) s, "
                          r"score (\d+), logbook #(\d+)", out)[-1]
        os.write(fd, b"q")
        _, status = os.waitpid(pid, 0)
        assert os.WEXITSTATUS(status) == 0
    finally:
        try:
            os.close(fd)
        except OSError:
            pass
    speed, rng, fuel, t, score, fid = line
    run = lambda *a: subprocess.run([sys.executable, "-m", "motionsim", *a], env=env, capture_output=True, text=True,
                                    cwd=tmp_path)
    # the logbook has the flight
    lb = run("logbook", "--json")
    rows = json.loads(lb.stdout)
    assert len(rows) == 1 and rows[0]["id"] == int(fid) and rows[0]["outcome"] == verdict
    assert f"{rows[0]['touchdown_speed_mps']:.2f}" == speed and f"{rows[0]['range_m']:.1f}" == rng
    # its record has the key presses, and its replay reproduces the same touchdown numbers
    rec = run("logbook", "--export", fid, "--out", "flight.json")
    assert rec.returncode == 0, rec.stderr
    record = json.loads((tmp_path / "flight.json").read_text())
    assert any(r[1] == 0.3 for r in record["inputs"]) and any(r[2] == 0.1 for r in record["inputs"])
    rp = run("lander", "--replay", "flight.json", "--fast", "--json")
    assert rp.returncode == 0, rp.stderr
    s = json.loads(rp.stdout)
    assert s["outcome"] == verdict
    assert s["touchdown_speed_mps"] == rows[0]["touchdown_speed_mps"]
    assert s["range_m"] == rows[0]["range_m"]
    assert s["fuel_left_kg"] == rows[0]["fuel_left_kg"]
    assert s["flight_time_s"] == rows[0]["flight_time_s"]
    assert f"{s['fuel_left_kg']:.1f}" == fuel and f"{s['flight_time_s']:.2f}" == t and str(s["score"]) == score
