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


def _spawn(tmp_path, *lander_args):
    env = dict(os.environ)
    env["MOTIONSIM_HOME"] = str(tmp_path / "home")
    env["PYTHONPATH"] = str(ROOT / "src") + os.pathsep + env.get("PYTHONPATH", "")
    env.setdefault("MOTIONSIM_CACHE", str(tmp_path / "cache"))
    env["TERM"] = "xterm"
    pid, fd = pty.fork()
    if pid == 0:  # the child: the game on the pty
        os.chdir(tmp_path)
        os.execve(sys.executable, [sys.executable, "-m", "motionsim", "lander", *lander_args], env)
    return pid, fd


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
        out = _read(fd, r"READY\?  press any key")                 # the ready screen: the clock waits
        assert re.search(r"THROTTLE V \[\.{20}\]\s+0 %", out) and re.search(r"T\s+0\.00 s", out)
        assert "T autopilot" in out and "B abort" in out and "X side off" in out   # the shared key map
        os.write(fd, b" ")
        out = _read(fd, r"READY\?  1 \.\.\.")                       # the countdown
        out = _read(fd, r"T\s+0\.[1-9]\d s")                         # the clock runs
        os.write(fd, b"www")                                       # three steps of +10 %
        out = _read(fd, r"THROTTLE V \[#{6}\.{14}\]\s+30 %")      # the HUD shows 30 %
        os.write(fd, b"a")                                         # horizontal +10 % (pushes left)
        out = _read(fd, r"THROTTLE H \[\.{9}#\|\.{10}\]\s+\+10 %")
        out = _read(fd, r"VERDICT: (PERFECT|GOOD|LONG WALK|HARD|CRASH)(.|\n)*R: fly this start again\s+N: new start\s+"
                        r"Q/Esc: quit", timeout=120)
        verdict = re.search(r"VERDICT: ([A-Z ]+?)\s{2,}", out).group(1).strip().lower()
        line = re.findall(r"touchdown ([0-9.]+) m/s, range (-?[0-9.]+) m, fuel left ([0-9.]+) kg, time ([0-9.]+) s, "
                          r"score (\d+), logbook #(\d+)", out)[-1]
        if int(line[4]) > 0:    # the first scoring flight of its kind is a record
            assert "NEW RECORD (manual flights)" in out
        os.write(fd, b"r")                                         # the same start again
        out = _read(fd, r"READY\?  press any key")
        assert re.search(r"ALTITUDE\s+40\.0 m", out)
        os.write(fd, b" ")
        out = _read(fd, r"VERDICT: CRASH(.|\n)*fly this start again", timeout=120)   # engine off: a crash, no record
        assert "NEW RECORD" not in out
        if int(line[4]) > 0:
            assert f"best manual score so far: {line[4]}" in out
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
    rows = json.loads(lb.stdout)[::-1]
    assert len(rows) == 2 and rows[0]["id"] == int(fid) and rows[0]["outcome"] == verdict
    assert rows[1]["outcome"] == "crash" and not rows[0]["assisted"] and rows[0]["mode"] == "manual"
    first, again = (json.loads(run("logbook", "--export", str(r["id"])).stdout) for r in rows)
    assert first["params"] == again["params"]                     # the retry flew the same start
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


def test_terminal_low_fuel_bell_and_quit_offers_nothing(tmp_path):
    """The bell rings once as LOW FUEL comes on (not before); quitting mid-flight with q ends the program
    without offering to fly again (issue 27)."""
    pid, fd = _spawn(tmp_path, "--start", "custom", "--mass", "1000", "--fuel", "20", "--max-thrust", "5000",
                     "--burn-rate", "0.0003", "--altitude", "3000", "--vspeed", "0", "--range", "0", "--time-scale", "4")
    try:
        out = _read(fd, r"READY\?  press any key")
        os.write(fd, b" ")
        _read(fd, r"T\s+0\.[1-9]\d s")
        os.write(fd, b"f")                                   # full throttle: 1.5 kg/s of 20 kg
        before = _read(fd, r"FUEL\s+\s[0-9.]+ kg\s+[2-9][0-9]\.\d %", timeout=30)
        assert "LOW FUEL" not in before and "\a" not in before
        out = _read(fd, r"\*\*\* LOW FUEL \*\*\*", timeout=60)
        assert out.count("\a") == 1
        os.write(fd, b"q")
        out = _read(fd, r"Goodbye", timeout=30)
        _, status = os.waitpid(pid, 0)
        assert os.WEXITSTATUS(status) == 0
        rest = out.split("LOW FUEL")[-1]
        assert "fly this start again" not in rest and "fly again" not in rest and "VERDICT" not in rest
    finally:
        try:
            os.close(fd)
        except OSError:
            pass


def test_terminal_abort_is_logged_but_in_no_best_list(tmp_path):
    """b aborts the flight: the verdict says so and offers the start again; the logbook keeps the flight,
    the best lists do not."""
    pid, fd = _spawn(tmp_path, "--seed", "12", "--time-scale", "4")
    try:
        _read(fd, r"READY\?  press any key")
        os.write(fd, b"t")                                    # any key starts the countdown
        _read(fd, r"T\s+0\.[1-9]\d s")
        os.write(fd, b"b")
        out = _read(fd, r"VERDICT: ABORTED(.|\n)*R: fly this start again", timeout=30)
        assert "NEW RECORD" not in out
        os.write(fd, b"q")
        _read(fd, r"Goodbye", timeout=30)
        _, status = os.waitpid(pid, 0)
        assert os.WEXITSTATUS(status) == 0
    finally:
        try:
            os.close(fd)
        except OSError:
            pass
    env = dict(os.environ, MOTIONSIM_HOME=str(tmp_path / "home"), PYTHONPATH=str(ROOT / "src"))
    run = lambda *a: json.loads(subprocess.run([sys.executable, "-m", "motionsim", *a], env=env, capture_output=True,
                                               text=True, cwd=tmp_path).stdout)
    rows = run("logbook", "--json")
    assert [r["outcome"] for r in rows] == ["aborted"] and rows[0]["seed"] == 12
    assert run("logbook", "--best", "--json") == {"manual": [], "assisted": []}
