"""ARCHITECTURE.md's "How to add a model" and "How to add a method", followed step by step.

A toy model (a mass on a spring, in a module of its own outside the package) and a toy method (the
explicit midpoint rule) are added exactly as the steps say; then every front end serves them: the
Python API, the CLI's generic command, the web API and a sweep.
"""

from __future__ import annotations

import json
import math
import sys
import textwrap

import pytest

# Steps 1-4: the model's module (physics, Params, Model, run), written as a newcomer would.
TOY_MODEL = '''
"""A mass on a spring, released from rest.

Description
    One degree of freedom: x'' = -(k/m) x.
State
    x (m), v (m/s).
Parameters
    See ToyParams.
Forces
    the spring, -k x.
Events
    ``crossing``: x falls through 0 (terminal), a quarter period after the release.
Source article
    none: the architecture's worked example.
"""
from dataclasses import dataclass

import numpy as np

from motionsim.core.jit import njit
from motionsim.core.model import EventSpec, Model, Packed, Var
from motionsim.core.params import Params, param
from motionsim.core.simulate import simulate

K, M = 0, 1


@njit(cache=True)
def deriv(t, y, p, tab, a):
    a[0] = -p[K] / p[M] * y[0]


@njit(cache=True)
def events(t, y, p, tab, g):
    g[0] = y[0]


@njit(cache=True)
def outputs(t, y, p, tab, o):
    o[0] = 0.5 * p[M] * y[1] ** 2 + 0.5 * p[K] * y[0] ** 2


@dataclass(frozen=True)
class ToyParams(Params):
    spring_npm: float = param(4.0, "N/m", lo=0, lo_open=True, help="spring stiffness")
    mass_kg: float = param(1.0, "kg", lo=0, lo_open=True, help="mass on the spring")
    x0_m: float = param(1.0, "m", help="release position")
    t_end_s: float = param(10.0, "s", lo=0, lo_open=True, help="end time")


class ToyModel(Model):
    name = "toy"
    module = __name__
    positions = (Var("x", "m"),)
    speeds = (Var("v", "m/s"),)
    events = (EventSpec("crossing", direction=-1, terminal=True),)
    outputs = (Var("energy", "J"),)
    Params = ToyParams

    def pack(self, prm):
        return Packed(p=np.array([prm.spring_npm, prm.mass_kg]), tab=np.zeros((2, 2)),
                      y0=np.array([prm.x0_m, 0.0]), t1=prm.t_end_s)


MODEL = ToyModel()


def run(params=None, method=None, dt=None):
    method, dt = method or "rk4", dt or 0.01
    res = simulate(MODEL, params if params is not None else ToyParams(), method=method, dt=dt)
    ev = res.event("crossing")
    res.summary = {"crossing_time_s": ev.t if ev else None, "method": method, "dt_s": dt}
    return res
'''

# Step 5: the program.
TOY_PROGRAM = '''
from motionsim.core.program import Program

import toy_model as M

PROGRAM = Program(name="toy", title="Toy spring", blurb="A mass on a spring, for the architecture's steps.",
                  model=M.MODEL, params=M.ToyParams, run=M.run, default_method="rk4", default_dt=0.01)
'''


@pytest.fixture
def toy(tmp_path, monkeypatch):
    from motionsim import programs

    (tmp_path / "toy_model.py").write_text(textwrap.dedent(TOY_MODEL))
    (tmp_path / "toy_program.py").write_text(textwrap.dedent(TOY_PROGRAM))
    monkeypatch.syspath_prepend(str(tmp_path))
    # Step 6: one line in the registry.
    monkeypatch.setitem(programs.REGISTRY, "toy", "toy_program")
    monkeypatch.setattr(programs, "_CACHE", {})
    yield programs.get("toy")
    for name in ("toy_model", "toy_program"):
        sys.modules.pop(name, None)


def quarter_period(prog) -> float:
    p = prog.params()
    return 0.5 * math.pi * math.sqrt(p.mass_kg / p.spring_npm)


def test_a_toy_model_added_by_the_steps_runs_everywhere(toy, capsys):
    from fastapi.testclient import TestClient

    from motionsim.cli.main import main
    from motionsim.core.check import check_model
    from motionsim.sweep.runner import plan
    from motionsim.web.app import create_app

    exact = quarter_period(toy)
    # the Python API, through the contract
    res = toy.run(toy.params(), method="rk4", dt=0.01)
    assert res.summary["crossing_time_s"] == pytest.approx(exact, abs=1e-8)
    check_model(toy.model)
    # the CLI: the generic command, its flags made from the Params
    assert main(["toy", "--spring", "16", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["crossing_time_s"] == pytest.approx(exact / 2, abs=1e-8)
    assert main(["toy", "--spring", "-1"]) == 2
    assert "--spring" in capsys.readouterr().err
    # the web API
    client = TestClient(create_app(logbook=None))
    r = client.post("/api/toy/run", json={"params": {"mass_kg": 4.0}})
    assert r.status_code == 200, r.text
    assert r.json()["summary"]["crossing_time_s"] == pytest.approx(2 * exact, abs=1e-8)
    assert client.post("/api/toy/run", json={"params": {"mass_kg": 0}}).status_code == 422
    # a sweep names the same flags
    pl = plan("toy", params=["spring=1:4:3"])
    assert pl.spec.grids == {"spring_npm": [1.0, 4.0]}


def test_a_toy_method_added_by_the_steps_has_its_order(toy, monkeypatch):
    from motionsim.core import methods
    from motionsim.core.methods import ExplicitRK

    # Steps 1-2: a tableau, under its name in METHODS.
    midpoint = ExplicitRK(name="toy-midpoint", order=2, kind="erk", description="explicit midpoint rule",
                          a=((), (0.5,)), b=(0.0, 1.0), c=(0.0, 0.5))
    monkeypatch.setitem(methods.METHODS, midpoint.name, midpoint)
    exact = quarter_period(toy)
    # Step 4: its order on a closed form: halving the step quarters the error.
    errs = []
    for dt in (0.02, 0.01):
        res = toy.run(toy.params(), method="toy-midpoint", dt=dt)
        errs.append(abs(res.summary["crossing_time_s"] - exact))
    assert 3.0 < errs[0] / errs[1] < 5.0
