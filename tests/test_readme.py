"""Every command of the README's code blocks runs as written: exit 0 and no warning on stderr.

The ```sh blocks are run line by line with bash (a line ending in a backslash goes on), each in a
fresh temporary folder with its own logbook (``MOTIONSIM_HOME``); the ```python block is run as a
script with matplotlib's Agg backend. What cannot run in a test is in SKIP with the reason, and
sizes are made small by SHRINK (both listed here, so that the test says what it left out).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"

# Commands not run, with why. Each must still be in the README (the list does not go stale).
SKIP = {
    'pip install ".[web]" && motionsim serve --open': "installs the package and starts a web server that opens a browser",
    'pip install ".[all,test]" && python -m pytest': "installs the package and runs the whole test suite (this test among it)",
    "motionsim lander": "the real-time game: it waits for the keyboard",
    "motionsim classic lander --seed 1": "listing 1's teletype game: it waits for typed burns",
    "motionsim jump --play": "EVEL's game: it waits for typed angles and speeds (tests/test_jump_play.py plays it)",
    "dask scheduler --port 8786": "a Dask scheduler: a server that runs until stopped",
    "dask worker tcp://SCHEDULER-HOST:8786 --nworkers 1 --nthreads 2": "a Dask worker for a placeholder host",
    "motionsim sweep rocket --sample 'wind=uniform(0,10)' --samples 1000000 --out mc.csv --scheduler tcp://SCHEDULER-HOST:8786":
        "a sweep sent to a placeholder scheduler host",
}

# Sizes made small so that the test takes seconds: (README text, what the test runs instead).
SHRINK = [
    ("--samples 1000000", "--samples 300"),
    ("--samples 100000", "--samples 300"),
    ("motionsim warmup ", "motionsim warmup jump "),  # (every program: minutes on a cold cache)
]

TIMEOUT_S = 300  # a cold cache compiles a model on first use (20-40 s on 2 loaded cores)


def _blocks(lang):
    text = README.read_text()
    return re.findall(rf"^```{lang}\n(.*?)^```", text, flags=re.S | re.M)


def sh_commands():
    """The README's shell commands, one per logical line, comments left to bash."""
    cmds = []
    for block in _blocks("sh"):
        cur = ""
        for line in block.splitlines():
            if line.rstrip().endswith("\\"):
                cur += line.rstrip()[:-1].rstrip() + " "
                continue
            cur += line.strip()
            if cur.strip():
                cmds.append(cur.strip())
            cur = ""
    return cmds


def _bare(cmd):
    """The command without its trailing comment and extra spaces."""
    return re.sub(r"\s+", " ", re.sub(r"\s+#.*$", "", cmd)).strip()


def _shrunk(cmd):
    for big, small in SHRINK:
        cmd = cmd.replace(big, small)
    return cmd


def _env(tmp_path):
    env = dict(os.environ)
    env["MOTIONSIM_HOME"] = str(tmp_path / "home")
    env["MPLBACKEND"] = "Agg"
    return env


def _check(proc, what):
    assert proc.returncode == 0, f"{what}: exit {proc.returncode}\n{proc.stderr[-3000:]}"
    assert "warning" not in proc.stderr.lower(), f"{what} warned:\n{proc.stderr[-3000:]}"


def test_skip_list_is_current():
    bare = {_bare(c) for c in sh_commands()}
    stale = [c for c in SKIP if c not in bare]
    assert not stale, f"SKIP names commands that are no longer in the README: {stale}"


@pytest.mark.parametrize("cmd", [c for c in sh_commands() if _bare(c) not in SKIP])
def test_readme_command(cmd, tmp_path):
    proc = subprocess.run(["bash", "-c", _shrunk(cmd)], cwd=tmp_path, env=_env(tmp_path), capture_output=True, text=True,
                          timeout=TIMEOUT_S)
    _check(proc, cmd)


def test_readme_python_block(tmp_path):
    (block,) = _blocks("python")
    script = tmp_path / "readme_example.py"
    script.write_text("import matplotlib\nmatplotlib.use('Agg')\n" + block)
    proc = subprocess.run([sys.executable, "-W", "always", str(script)], cwd=tmp_path, env=_env(tmp_path), capture_output=True,
                          text=True, timeout=TIMEOUT_S)
    _check(proc, "the README's Python block")
