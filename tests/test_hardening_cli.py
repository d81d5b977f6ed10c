"""CLI argument fuzzing: every subcommand gets >= 1000 generated argument vectors.

Each vector is run in-process through ``motionsim.cli.main.main``.  Accepted outcomes:
exit code 0, or exit code 2 with one ``motionsim: error: ...`` line on stderr that names
the flag or field (argparse's usage lines may precede it), and never a traceback.

The flags of each subcommand are read from the parser itself, so a program merged later
(suspension, lander, sweep, ...) is fuzzed as soon as its ``cli/<name>.py`` exists.  Values
that only make a run long (the step, the end time, counts of runs) are drawn from short
lists so that every run stays tiny; everything else gets random and malformed text.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import math
import os
import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motionsim.cli.main import build_parser, main

N_EXAMPLES = int(os.environ.get("MOTIONSIM_FUZZ_EXAMPLES", 1000))  # lower only to debug

# ---- the subcommands, read from the parser ------------------------------------------------


def _subparsers(parser):
    for a in parser._actions:
        if isinstance(a, argparse._SubParsersAction):
            return a.choices
    return {}


def commands():
    out = {}
    for name, sp in _subparsers(build_parser()).items():
        inner = _subparsers(sp)
        if inner:
            for n2, sp2 in inner.items():
                out[f"{name} {n2}"] = sp2
        else:
            out[name] = sp
    return out


COMMANDS = commands()

# commands that must not really start (a server, a terminal game): they are fuzzed with
# their run function replaced, see _neutralise
# (the lander games are fuzzed with --fast appended: no pacing, no keyboard)
INTERACTIVE = {"serve"}

# ---- values ---------------------------------------------------------------------------------

JUNK = ["", " ", "abc", "nan", "NaN", "inf", "-inf", "1e309", "-1e309", "0x10", "1,5", "--", "-", "1:2:3",
        "0:0:0", "5:1:1", "1:2:0", "a:b:c", "::", "é", "None", "true", "[]", "{}", "1e-320", "-0"]
NUMBERS = ["0", "-1", "1", "2", "0.5", "-0.5", "3", "10", "90", "1e-9", "1e9", "1e300", "-1e300", "180", "360", "1000"]
number_text = st.one_of(st.sampled_from(NUMBERS + JUNK),
                        st.floats(allow_nan=True, allow_infinity=True).map(repr),
                        st.integers(-10**9, 10**9).map(str))
# no control characters: a real argument vector cannot hold NUL, and a newline would split the one line
printable = st.characters(blacklist_categories=("Cc", "Cs", "Zl", "Zp"))
random_text = st.one_of(st.sampled_from(JUNK), st.text(printable, max_size=12),
                        st.text(alphabet="0123456789.:-+eE,_ab", max_size=10))

# values that decide how long a run is: short lists only (bad ones are refused at once)
BOUNDED = {
    "--dt": ["0", "-0.01", "nan", "abc", "1e-12", "0.05", "0.02", "1", "5", "1e9", "inf", ""],
    "--t-end": ["0", "-1", "nan", "abc", "0.1", "0.3", "1", "1e9", "inf", ""],
    "--t-max": ["0", "-1", "nan", "abc", "0.1", "0.3", "1", "1e9", ""],
    "--duration": ["0", "-1", "nan", "abc", "0.1", "0.3", "1e9", ""],
    "--samples": ["-3", "0", "1", "2", "3", "abc", "1e3", "", "10000000"],
    "--n": ["-3", "0", "1", "2", "3", "abc", ""],
    "--runs": ["-3", "0", "1", "2", "3", "abc", ""],
    "--components": ["-1", "0", "3", "4", "8", "abc", "100000"],
    "--grid-stations": ["-1", "0", "1", "2", "5", "abc", "100000"],
    "--periods": ["1:2:3", "0.5:2:2", "abc", "2:1:3", "1:2:0", "1:2:-3", "0:1:2", "1:2:1e9", "nan:1:2", ""],
    "--angles": ["85:90:5", "80:90:10", "abc", "90:80:1", "0:200:1", "85:90:0", "1:2:3:4", ""],
    "--speeds": ["1:2:3", "abc", ""],
    "--workers": ["-1", "0", "1", "abc"],
    "--port": ["-1", "0", "70000", "abc", "8000", ""],
    "--host": ["127.0.0.1", "0.0.0.0", "::1", "localhost", "abc", ""],
    "--steps": ["-1", "0", "1", "10", "100", "abc", "1e9", "", "1000000000"],
    "--rounds": ["-1", "0", "1", "2", "abc", "1.5"],
    "--limit": ["-1", "0", "1", "5", "abc", "1000000000"],
    "--time-scale": ["-1", "0", "1", "10", "abc", "nan", "1e-300"],
    "--road-length": ["-1", "0", "0.1", "1", "60", "1e9", "abc", "nan"],
    "--speed": ["-1", "0", "1", "10", "45", "1e-9", "1e9", "abc", "nan"],
    "--springs": ["1e5:2e5:2", "abc", "2e5:1e5:2", "1:2:0", "0:1e5:2", "1e5:2e5:1e9", ""],
    "--dampers": ["1e3:2e3:2", "abc", "2e3:1e3:2", "1:2:0", "0:1e3:2", "1e3:2e3:1e9", ""],
}
# per command: shorter lists where a program has no end time (the run lasts road / speed)
BOUNDED_FOR = {
    "classic suspension": {"--speed": ["10", "20", "-1", "0", "abc", "1e9", "nan", ""],
                           "--dt": ["0.05", "0.1", "0", "-1", "abc", "1e9", "nan", "1e-12"]},
}
# per command: argument vectors end with these (the later flag wins in argparse), so that
# an accepted run stays small; fuzzed values for the same flags come from BOUNDED
SUFFIX = {
    "rocket": ["--t-end", "1"],
    "boat": ["--t-end", "0.5"],
    "suspension": ["--t-end", "0.5"],
    "lander": ["--fast", "--no-logbook", "--json"],  # whole flights, to touchdown (or --steps, --t-end)
    "classic lander": ["--fast", "--autopilot"],
    "classic boat": ["--t-end", "0.3"],  # the 4051 arithmetic is interpreted: ~10 ms a step
}
# actions (first positional) and what a run of each needs to stay small
ACTIONS = {
    "rocket": (["fly", "best-angle", "dispersion", "x.toml", "bogus", "missing.toml", "bad.toml", "ok.toml"],
               {"best-angle": ["--angles", "85:90:5", "--wind", "0:2:2"], "dispersion": ["--samples", "3"]}),
    "boat": (["run", "rao", "bogus"], {"rao": ["--periods", "1:2:2"]}),
    "suspension": (["run", "compare", "tune", "bogus"],
                   {"compare": ["--no-plot"], "tune": ["--springs", "1e5:2e5:2", "--dampers", "1e3:2e3:2"]}),
}
# file-like values: created in the test's directory
FILES = ["road.csv", "hull.csv", "ok.toml", "bad.toml", "bad.eng", "missing.csv", "dir.csv", "", ".", "x.txt",
         "sub/out.csv", "out.json", "dir.csv/", "../outside.csv"]
OUT_NAMES = ["o.csv", "o.json", "o.txt", "", ".", "dir.csv", "sub/deeper/o.json", "o.CSV", "o.csv/", "o.png"]
PLOT_NAMES = ["p.txt", "", ".", "p", "dir.csv"]  # no good names: a plot is slow, and tested elsewhere


def _value_strategy(action, flag, name=""):
    if flag in BOUNDED_FOR.get(name, {}):
        return st.sampled_from(BOUNDED_FOR[name][flag])
    if flag in BOUNDED:
        return st.sampled_from(BOUNDED[flag])
    if flag == "--out":
        return st.sampled_from(OUT_NAMES)
    if flag == "--plot":
        return st.sampled_from(PLOT_NAMES)
    if action.choices:
        return st.one_of(st.sampled_from(list(action.choices)), random_text)
    if flag == "--road":
        return st.one_of(st.sampled_from(FILES + ["seed", "bump", "pothole", "step", "washboard", "iso-c", "iso-z",
                                                  "bump:height=0.05,length=1,at=10", "bump:height=-1", "bump:x=1",
                                                  "washboard:cycles=1e9", "step:height=nan", "bump:height=1e300"]),
                         random_text)
    if flag in ("--hull", "--motor", "--config", "--logbook", "--db", "--file", "--replay", "--spec", "--inputs",
                "--scenario-file", "--record", "--export"):
        return st.one_of(st.sampled_from(FILES + ["seed", "Estes_C6", "seed-c6", "deep-vee", "bump", "x.eng:C6"]), random_text)
    if action.type is not None and action.type is not str:
        return number_text
    return st.one_of(number_text, random_text)


def _flag_items(parser, name):
    items = []
    for a in parser._actions:
        if not a.option_strings or isinstance(a, (argparse._HelpAction, argparse._VersionAction)):
            continue
        flag = max(a.option_strings, key=len)
        if a.nargs == 0:
            items.append(st.just([flag]))
        elif a.nargs in ("+", "*") or isinstance(a.nargs, int):
            k = a.nargs if isinstance(a.nargs, int) else None
            vals = st.lists(_value_strategy(a, flag, name), min_size=k or 0, max_size=k or 3)
            items.append(vals.map(lambda vs, f=flag: [f, *vs]))
        else:
            items.append(_value_strategy(a, flag, name).map(lambda v, f=flag: [f, v]))
    return items


def argv_strategy(name, parser):
    prefix = name.split()
    items = _flag_items(parser, name)
    acts, act_suffix = ACTIONS.get(name, ([], {}))
    pos = [a for a in parser._actions if not a.option_strings and not isinstance(a, argparse._SubParsersAction)]
    if not acts and pos and pos[0].choices:
        acts = list(pos[0].choices) + ["bogus"]
    action = st.sampled_from(acts + [None]) if acts else st.just(None)
    flags = st.lists(st.one_of(*items), max_size=5) if items else st.just([])
    stray = st.lists(random_text, max_size=1)

    @st.composite
    def build(draw):
        act = draw(action)
        argv = list(prefix) + ([act] if act else [])
        for f in draw(flags):
            argv += f
        if draw(st.integers(0, 9)) == 0:
            argv += draw(stray)  # stray positional or unknown text
        argv += SUFFIX.get(name, [])
        argv += act_suffix.get(act, [])
        return argv

    return build()


# ---- the check ---------------------------------------------------------------------------

NAMING = re.compile(r"(argument [-\w/]+|unrecognized arguments|the following arguments are required|"
                    r"invalid choice|[\w ()/\-\[\]'.]+ = .* is not accepted: expected|expected one argument|"
                    r"not allowed with argument|ambiguous option|"
                    r"at t = [-+\d.e]+ s|"  # a SimulationError: the time, the state and the advice
                    r"which is not a physical result)")  # a summary refused by core.checks, with advice


def _run(argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = main(list(argv))
        except SystemExit as exc:
            rc = exc.code
    return rc, out.getvalue(), err.getvalue()


def check_clear(argv, rc, out, err):
    assert "Traceback" not in err and "Traceback" not in out, (argv, err)
    # `suspension tune` exits 1 when no setting of the grid meets the travel limit: a result, said on stdout
    tune_none = rc == 1 and argv[:2] == ["suspension", "tune"] and "no setting keeps the travel" in out
    assert rc in (0, 2) or tune_none, (argv, rc, err[-2000:])
    if rc == 2:
        lines = [ln for ln in err.splitlines() if ln.strip()]
        errors = [ln for ln in lines if ln.startswith("motionsim: error:")]
        assert len(errors) == 1 and lines[-1] == errors[0], (argv, err)
        assert NAMING.search(errors[0]), (argv, errors[0])
    if rc == 0 and "--json" in argv and out.lstrip().startswith(("{", "[")):
        data = json.loads(out)
        check_figures_sane(argv, data)
        if argv[0] in ("jump", "boat", "rocket", "suspension") and isinstance(data, dict):
            from motionsim import programs
            from motionsim.core.checks import check_figures

            check_figures(argv[0], data, programs.get(argv[0]).model.figure_ranges)  # the documented range
        if argv[0] == "lander" and not {"--steps", "--t-end", "--replay"} & set(argv):
            # a flight ends at touchdown (its touchdown speed given), or at the longest flight (3600 s)
            assert data.get("touchdown_speed_mps") is not None or data["flight_time_s"] >= 3600 - 1e-6, (argv, data)


def check_figures_sane(argv, data, path="$"):
    """Every number of a JSON answer at exit 0 finite and of a physical magnitude (core.checks.ABSURD)."""
    from motionsim.core.checks import ABSURD

    if isinstance(data, dict):
        for k, v in data.items():
            check_figures_sane(argv, v, f"{path}.{k}")
    elif isinstance(data, list):
        for i, v in enumerate(data):
            check_figures_sane(argv, v, f"{path}[{i}]")
    elif isinstance(data, (int, float)) and not isinstance(data, bool):
        assert math.isfinite(data) and abs(data) <= ABSURD, (argv, path, data)


def _files(tmp):
    (tmp / "road.csv").write_text("x_m,height_m\n0,0\n1,0.1\n2,0\n")
    (tmp / "hull.csv").write_text("x,draft\n-1,0.3\n0,0.4\n1,0.3\n")
    (tmp / "bad.eng").write_text("C6 18 70 0-3 0.01 0.02 Estes\n0.1 5\n0.05 3\n")
    (tmp / "ok.toml").write_text('dry_mass = 0.04\nangle = 85\nt_end = 1\n')
    (tmp / "bad.toml").write_text('dry_mass = "heavy"\n[[x\n')
    (tmp / "dir.csv").mkdir(exist_ok=True)


COUNTS: dict[str, int] = {}


def _neutralise(monkeypatch, name):
    """Interactive commands: parse and validate, but do not start a server or a game loop."""
    if name == "serve":
        try:
            import uvicorn
            import webbrowser

            import motionsim.web as web
        except ImportError:
            return

        def no_serve(self, *a, **k):
            self.should_exit = True

        monkeypatch.setattr(uvicorn, "run", lambda *a, **k: None)
        monkeypatch.setattr(uvicorn.Server, "run", no_serve)
        monkeypatch.setattr(web, "create_app", lambda *a, **k: None)
        monkeypatch.setattr(webbrowser, "open", lambda *a, **k: None)
    if name == "classic lander":  # a whole round takes seconds: fuzz the options and files, not the flight
        import motionsim.cli.classic_lander as CL

        monkeypatch.setattr(CL, "play_round", lambda seed, args, inputs, keys, out: (0.0, 0.0, "", None))


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_cli_fuzz(name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    monkeypatch.setenv("MOTIONSIM_HOME", str(tmp_path / "home"))  # the logbook of this test only
    _files(tmp_path)
    _neutralise(monkeypatch, name)
    parser = COMMANDS[name]
    COUNTS[name] = 0

    @settings(max_examples=N_EXAMPLES, deadline=None, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(argv=argv_strategy(name, parser))
    def feed(argv):
        COUNTS[name] += 1
        rc, out, err = _run(argv)
        check_clear(argv, rc, out, err)

    feed()
    print(f"\nCLI fuzz `motionsim {name}`: {COUNTS[name]} argument vectors fed")
    assert COUNTS[name] >= N_EXAMPLES
