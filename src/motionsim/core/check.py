"""A conformance checker for models (in the spirit of Gymnasium's env checker).

``check_model(model)`` raises ``AssertionError`` with a clear reason when a model
does not follow the contract of :mod:`motionsim.core.model`: the three physics
functions exist in its module and are compiled, the docstring has the fixed
sections, ``pack`` gives arrays of the right shapes, the physics gives finite
values at the start, a short run works and carries its metadata, and the outputs
it stored are the model's at each state (a model's optional ``deriv_outputs``,
both at once, giving the same numbers as ``deriv`` and ``outputs``).
"""

from __future__ import annotations

import importlib
import math

import numpy as np

SECTIONS = ("Description", "State", "Parameters", "Forces", "Events", "Source article")


def check_model(model, params=None, dt=None, t1=None) -> list[str]:
    """Check ``model``; returns the list of checks passed (for a report)."""
    done = []
    mod = importlib.import_module(model.module)
    for name in ("deriv", "events", "outputs"):
        fn = getattr(mod, name, None)
        assert fn is not None, f"{model.module} has no function {name}(t, y, p, tab, out)"
        assert hasattr(fn, "py_func"), f"{model.module}.{name} is not compiled with numba.njit"
    both = getattr(mod, "deriv_outputs", None)
    assert both is None or hasattr(both, "py_func"), f"{model.module}.deriv_outputs is not compiled with numba.njit"
    done.append("physics functions present and compiled")
    doc = mod.__doc__ or ""
    missing = [s for s in SECTIONS if s not in doc]
    assert not missing, f"{model.module} docstring lacks sections: {', '.join(missing)}"
    done.append("docstring sections")
    assert model.n_pos <= model.n_vel, "a model has at least as many speeds as positions"
    params = params if params is not None else model.Params()
    pk = model.pack(params)
    n = model.n_pos + model.n_vel
    assert pk.y0.shape == (n,), f"pack().y0 has shape {pk.y0.shape}, expected ({n},)"
    assert pk.p.dtype == np.float64 and pk.p.ndim == 1, "pack().p must be a 1-D float64 array"
    assert pk.tab.dtype == np.float64 and pk.tab.ndim == 2, "pack().tab must be a 2-D float64 array"
    assert math.isfinite(pk.t1) and pk.t1 > pk.t0, "pack() must give an end time after the start"
    done.append("pack shapes")
    n_out = len(model.outputs)
    if both is not None:
        _same_as_deriv_and_outputs(model, mod, both, pk.t0, np.ascontiguousarray(pk.y0, float), pk)
    kern = model.kernels()
    dy = np.empty(n)
    kern.deriv_at(pk.t0, pk.y0, pk.p, pk.tab, dy)
    assert np.all(np.isfinite(dy)), f"deriv is not finite at the start: {dy}"
    g = np.empty(max(len(model.events), 1))
    kern.events_at(pk.t0, pk.y0, pk.p, pk.tab, g)
    assert np.all(np.isfinite(g[: len(model.events)])), f"events are not finite at the start: {g}"
    o = np.empty(max(len(model.outputs), 1))
    kern.outputs_at(pk.t0, pk.y0, pk.p, pk.tab, o)
    assert np.all(np.isfinite(o[: len(model.outputs)])), f"outputs are not finite at the start: {o}"
    done.append("finite physics at the start")
    from .simulate import simulate

    span = pk.t1 - pk.t0 if t1 is None else t1 - pk.t0
    step = dt or min(0.01, span / 10)
    r = simulate(model, params, method="rk4", dt=step, t1=pk.t0 + min(span, 100 * step))
    assert r.meta["model"] == model.name and r.meta["dt"] == step and r.meta["method"] == "rk4"
    assert set(r.units) >= {v.name for v in model.state_vars}, "results carry a unit for every state variable"
    done.append("short run with metadata")
    # the driver takes the outputs with each step's last evaluation of the model (its deriv_outputs
    # when it has one): what it stored with each state must be the model's outputs there
    table = r.to_dataframe()
    names = [v.name for v in model.state_vars]
    for i in range(0, len(table), max(1, len(table) // 10)):
        t = float(table["t"].iloc[i])
        y = np.ascontiguousarray(table[names].iloc[i].to_numpy(float))
        kern.outputs_at(t, y, pk.p, pk.tab, o)
        stored = table[[v.name for v in model.outputs]].iloc[i].to_numpy(float)
        assert np.array_equal(o[:n_out], stored, equal_nan=True), (
            f"the outputs stored at t = {t} are not the model's outputs at that state: {stored} vs {o[:n_out]}")
        if both is not None:
            _same_as_deriv_and_outputs(model, mod, both, t, y, pk)
    done.append("stored outputs are the model's" + (" (deriv_outputs the same as deriv and outputs)" if both else ""))
    return done


def _same_as_deriv_and_outputs(model, mod, both, t, y, pk):
    """A model's deriv_outputs gives deriv's and outputs' numbers at (t, y), to the last bit."""
    n_out = len(model.outputs)
    a1, a2 = np.empty(model.n_vel), np.empty(model.n_vel)
    o1, o2 = np.empty(max(n_out, 1)), np.empty(max(n_out, 1))
    mod.deriv(t, y, pk.p, pk.tab, a1)
    mod.outputs(t, y, pk.p, pk.tab, o1)
    both(t, y, pk.p, pk.tab, a2, o2)
    assert np.array_equal(a1, a2, equal_nan=True) and np.array_equal(o1[:n_out], o2[:n_out], equal_nan=True), (
        f"{model.module}.deriv_outputs at t = {t} differs from deriv and outputs: {a2}, {o2[:n_out]} "
        f"against {a1}, {o1[:n_out]}")
