"""A model's first run with an empty cache: an answer in seconds, one status line, the same figures.

The suite runs with MOTIONSIM_FIRST_RUN=compile (conftest.py: its numbers are the compiled ones);
these tests run the CLI in fresh processes without it, as a new user does.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from motionsim import programs
from motionsim.core.arithmetic import INTERPRETED
from motionsim.core.simulate import simulate


def _cli(cache, *argv):
    env = {k: v for k, v in os.environ.items() if k not in ("MOTIONSIM_FIRST_RUN", "NUMBA_CACHE_DIR")}
    env["MOTIONSIM_CACHE"] = str(cache)
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "motionsim.cli.main", *argv], capture_output=True, text=True, env=env,
                       timeout=300)
    return p, time.perf_counter() - t0


def _numbers(d):
    return {k: v for k, v in d.items() if isinstance(v, (int, float)) and not isinstance(v, bool)}


def test_first_run_answers_uncompiled_then_compiled(tmp_path):
    first, t_first = _cli(tmp_path, "jump", "--json")
    assert first.returncode == 0, first.stderr
    assert "first run of the jump model: running it uncompiled" in first.stderr
    assert t_first < 20, f"the first run took {t_first:.1f} s"
    lock = next((tmp_path / "kernels").glob("*.building"), None)
    deadline = time.time() + 240  # the background build compiles the driver into the same cache
    while lock is not None and lock.exists() and time.time() < deadline:
        time.sleep(1)
    assert lock is None or not lock.exists(), "the background build did not finish"
    second, _ = _cli(tmp_path, "jump", "--json")
    assert second.returncode == 0, second.stderr
    assert "first run" not in second.stderr and "compiling" not in second.stderr
    a, b = _numbers(json.loads(first.stdout)), _numbers(json.loads(second.stdout))
    assert a.keys() == b.keys() and a
    for k in a:
        assert a[k] == pytest.approx(b[k], rel=1e-9, abs=1e-12), k


@pytest.mark.parametrize("name", ["lander", "jump", "suspension", "rocket", "boat"])
def test_interpreted_equals_compiled(name):
    """Every program's default run, interpreted, gives the compiled figures to 9 digits (what the
    CLI and the web print: 4-6)."""
    prog = programs.get(name)
    prm = prog.params()
    kw = dict(method=prog.default_method, dt=prog.default_dt)
    if kw["dt"] is None and not prog.default_method.startswith("dopri"):
        kw["dt"] = 0.005
    comp = simulate(prog.model, prm, **kw)
    interp = simulate(prog.model, prm, arithmetic=INTERPRETED, **kw)
    assert interp.meta["arithmetic"] == INTERPRETED.label
    assert len(comp.t) == len(interp.t)
    a, b = _numbers(comp.summary), _numbers(interp.summary)
    assert a.keys() == b.keys() and a
    for k in a:
        if math.isfinite(a[k]):
            assert b[k] == pytest.approx(a[k], rel=1e-9, abs=1e-9), k
    assert Path  # (pathlib used by the test above)


def test_a_first_run_whose_interpreter_raises_runs_compiled(monkeypatch):
    """The interpreter's floats raise where compiled code gives inf or nan (x / 0.0, sqrt(-1)):
    such a first run compiles in its process and answers, rather than failing."""
    import importlib

    sim = importlib.import_module("motionsim.core.simulate")
    prog = programs.get("jump")
    monkeypatch.setattr(sim, "first_run_arithmetic", lambda model, steps: INTERPRETED)
    real = sim._run_growing

    def growing(model, method, outputs, cap, max_events, arithmetic, *rest):
        if arithmetic is not None:
            raise ZeroDivisionError("float division by zero")
        return real(model, method, outputs, cap, max_events, arithmetic, *rest)

    monkeypatch.setattr(sim, "_run_growing", growing)
    r = simulate(prog.model, prog.params(), method=prog.default_method, dt=prog.default_dt)
    assert "arithmetic" not in r.meta and r.summary["max_height_m"] > 0
    with pytest.raises(ZeroDivisionError):  # (an arithmetic asked for is not replaced)
        simulate(prog.model, prog.params(), method=prog.default_method, dt=prog.default_dt, arithmetic=INTERPRETED)


@pytest.mark.parametrize("name", list(programs.REGISTRY))
def test_the_run_a_notebook_calls_says_its_first_run_is_interpreted(name):
    """simulate() and each program's run() (what a notebook calls) say that a fresh install's first
    run is interpreted while the compiled code builds, and that later runs are compiled."""
    for fn in (simulate, programs.get(name).run):
        doc = " ".join((fn.__doc__ or "").split()).lower()
        assert "fresh install" in doc and "first run" in doc and "interpreted" in doc, fn
        assert "later runs" in doc and "are compiled" in doc, fn


def test_a_first_runs_one_off_evaluations_are_interpreted_too(monkeypatch):
    """A suspension's run evaluates its physics outside the run as well (its modes, its stable
    step): while the compiled code is not in the cache, interpreted (not compiled in the run's
    process), with the compiled numbers."""
    from numba.core.dispatcher import Dispatcher

    from motionsim.core import firstrun
    from motionsim.models.suspension import ride

    prog = programs.get("suspension")
    pk = prog.model.pack(prog.params())
    compiled = ride.modes(prog.model, pk)  # (the suite's compile mode)
    assert isinstance(firstrun.eval_kernels(prog.model).deriv_at, Dispatcher)
    monkeypatch.setenv("MOTIONSIM_FIRST_RUN", "interpret")
    monkeypatch.setattr(firstrun, "_cached", lambda fn: False)
    assert not isinstance(firstrun.eval_kernels(prog.model).deriv_at, Dispatcher)
    assert ride.modes(prog.model, pk) == compiled and compiled
    assert ride.max_rate(prog.model, pk) > 0


def test_compiled_ready_on_an_empty_cache_writes_and_loads_nothing(monkeypatch, tmp_path):
    """On a fresh install the server asks for every model whether it is compiled: with no driver
    module in the cache the answer is no, without writing or importing one (the driver module's
    name holds the digest of its code: core.kernels.kernel_file)."""
    from pathlib import Path

    from motionsim.core import firstrun, kernels

    model = programs.get("rocket").model
    assert Path(model.kernels().__file__) == kernels.kernel_file(*firstrun.model_key(model))[0]
    monkeypatch.setenv("MOTIONSIM_CACHE", str(tmp_path))
    monkeypatch.setattr(kernels, "_LOADED", {})
    monkeypatch.setattr(firstrun, "_READY", set())
    assert firstrun.compiled_ready(model) is False
    assert not any(tmp_path.rglob("*.py")) and not kernels._LOADED
