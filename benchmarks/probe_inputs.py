"""Feed bad and extreme inputs to the CLI and count how each ended, per area (issue 28's closing count).

Areas: CLI single runs (every numeric flag of each program at 1e308, -1e308, 1e-300 and -1, and the
issue's cases), sweeps (the issue's cases and each grid at an extreme), classic (the issue's cases).
An input ends as: ``refused`` (exit 2, one line naming the field), ``error+advice`` (exit 2, a run
refused after it diverged), ``ok`` (exit 0, every JSON number finite and of a physical size),
``nonsense`` (exit 0 with a non-finite or absurd number), ``traceback``, ``other exit`` or ``hang``.

    PYTHONPATH=src python benchmarks/probe_inputs.py [--quick]
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import signal
import sys
import tempfile
from collections import Counter

from motionsim.cli.main import main
from motionsim.core.checks import ABSURD
from motionsim import programs

VALUES = ("1e308", "-1e308", "1e-300", "-1")
PROGRAMS = {"jump": (), "boat": ("--t-end", "5"), "rocket": (), "suspension": (), "lander": ("--fast",)}
ISSUE_SINGLE = [
    ["lander", "--altitude", "-100", "--fast"], ["lander", "--vspeed", "1e308", "--fast"],
    ["lander", "--hspeed", "1e308", "--fast"], ["lander", "--mass", "1e308", "--fast"],
    ["lander", "--dt", "1e-9", "--fast"], ["rocket", "--dry-mass", "1e-300"], ["boat", "--period", "1e-300"],
    ["boat", "--height", "100"], ["boat", "--hs", "1e308"], ["jump", "--dt", "10"],
    ["suspension", "--method", "euler", "--dt", "0.05"], ["suspension", "--speed", "1e308"],
    ["suspension", "--initial-offset", "1e308"], ["rocket", "dispersion", "--cd-sd", "-1"],
    ["rocket", "dispersion", "--thrust-sd", "100"],
    ["suspension", "tune", "--springs", "1e4:1e5:10000", "--dampers", "1e3:1e4:10000"],
    ["logbook", "--limit", "9223372036854775808"],
]
SWEEPS = [
    ["rocket", "--param", "angle=85:90:5", "--dt", "1"], ["boat", "--param", "height=0.1:0.2:0.1", "--dt", "5"],
    ["lander", "--param", "altitude=-100:0:100"], ["rocket", "--param", "dry-mass=1e-300,0.03"],
    ["jump", "--param", "speed=10:50:20", "--dt", "2"], ["rocket", "--param", "wind=0:10:5"],
    ["boat", "--param", "period=1e-300,2"], ["suspension", "--param", "speed=5,1e308"],
    ["reference", "--param", "k=1:3:1", "--set", "t_end=1"],
]
CLASSIC = [["classic", "boat", "--dt", "10"], ["classic", "lander", "--rounds", "1000000000"],
           ["classic", "boat", "--arithmetic", "ieee", "--t-end", "1e6"], ["classic", "boat"],
           ["classic", "suspension", "--format", "csv"], ["classic", "rocket"]]


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang


def sane(data) -> bool:
    if isinstance(data, dict):
        return all(sane(v) for v in data.values())
    if isinstance(data, list):
        return all(sane(v) for v in data)
    if isinstance(data, (int, float)) and not isinstance(data, bool):
        return math.isfinite(data) and abs(data) <= ABSURD
    return True


def run(argv, timeout=60) -> str:
    out, err = io.StringIO(), io.StringIO()
    signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(timeout)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                rc = main(list(argv))
            except SystemExit as exc:
                rc = exc.code
    except Hang:
        return "hang"
    except Exception:  # noqa: BLE001 - a traceback is what is counted
        return "traceback"
    finally:
        signal.alarm(0)
    o, e = out.getvalue(), err.getvalue()
    if "Traceback" in e:
        return "traceback"
    if rc == 2:
        errors = [ln for ln in e.splitlines() if ln.startswith("motionsim: error:")]
        if len(errors) != 1:
            return "other exit"
        return "error+advice" if "not a physical result" in errors[0] or " at t = " in errors[0] else "refused"
    if rc != 0:
        return "other exit"
    text = o.strip()
    if text.startswith(("{", "[")):
        try:
            return "ok" if sane(json.loads(text)) else "nonsense"
        except json.JSONDecodeError:
            return "ok"
    return "nonsense" if any(w in text.lower() for w in ("inf", "nan")) else "ok"


def single_inputs(quick: bool):
    yield from (a + ["--json"] if a[0] != "logbook" else a for a in ISSUE_SINGLE)
    for name, extra in PROGRAMS.items():
        prog = programs.get(name)
        for f in prog.param_fields():
            if f.metadata.get("choices") or not isinstance(f.default, (int, float)) or isinstance(f.default, bool):
                continue
            for v in VALUES[:2] if quick else VALUES:
                yield [name, prog.flag_of(f.name), v, *extra, "--json"]


def main_probe(quick: bool = False):
    tmp = tempfile.mkdtemp(prefix="probe-")
    os.environ["MOTIONSIM_HOME"] = tmp
    os.environ.setdefault("MPLBACKEND", "Agg")
    areas = {"CLI single runs": list(single_inputs(quick)),
             "sweeps": [["sweep", *a, "--out", os.path.join(tmp, f"s{i}.csv"), "--json"] for i, a in enumerate(SWEEPS)],
             "classic": CLASSIC}
    kinds = ("refused", "error+advice", "ok", "nonsense", "traceback", "other exit", "hang")
    table, bad = {}, []
    for area, inputs in areas.items():
        c = Counter()
        for argv in inputs:
            k = run(argv)
            c[k] += 1
            if k in ("nonsense", "traceback", "other exit", "hang"):
                bad.append((k, " ".join(argv)))
        table[area] = c
    print(f"| area | tried | {' | '.join(kinds)} |")
    print("|---|---:|" + "---:|" * len(kinds))
    for area, c in table.items():
        print(f"| {area} | {sum(c.values())} | " + " | ".join(str(c[k]) for k in kinds) + " |")
    for k, argv in bad:
        print(f"{k}: motionsim {argv}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main_probe("--quick" in sys.argv))
