"""Every model passes the conformance checker."""

import importlib
import pkgutil

import pytest

import motionsim.models
from motionsim.core.check import check_model


def all_models():
    found = []
    for info in pkgutil.iter_modules(motionsim.models.__path__):
        mod = importlib.import_module(f"motionsim.models.{info.name}")
        model = getattr(mod, "MODEL", None)
        if model is not None:
            found.append(pytest.param(model, id=info.name))
    return found


@pytest.mark.parametrize("model", all_models())
def test_model_conforms(model):
    done = check_model(model)
    assert len(done) == 6


def test_checker_catches_a_missing_section():
    from motionsim.models.reference import MODEL

    class Bad(type(MODEL)):
        module = "motionsim.core.methods"  # a module without physics functions

    with pytest.raises(AssertionError, match="no function deriv"):
        check_model(Bad())


def test_checker_catches_a_deriv_outputs_unlike_deriv_and_outputs(tmp_path, monkeypatch):
    """deriv_outputs (both at once, the model's forces computed once: the driver takes each step's
    outputs with it) must give deriv's and outputs' numbers; here it is one ulp off in dv/dt."""
    from motionsim.models.reference import MODEL

    (tmp_path / "reference_bad_both.py").write_text(
        "import math\n"
        "from motionsim.core.jit import njit\n"
        "from motionsim.models.reference import __doc__, deriv, events, outputs\n"
        "@njit\n"
        "def deriv_outputs(t, y, p, tab, a, o):\n"
        "    deriv(t, y, p, tab, a)\n"
        "    outputs(t, y, p, tab, o)\n"
        "    a[0] = math.nextafter(a[0], math.inf)\n")
    monkeypatch.syspath_prepend(str(tmp_path))

    class Bad(type(MODEL)):
        module = "reference_bad_both"

    with pytest.raises(AssertionError, match="deriv_outputs at t = 0.* differs from deriv and outputs"):
        check_model(Bad())


@pytest.mark.parametrize("model", all_models())
def test_every_model_runs_and_sums_up_with_a_chosen_first_step(model):
    """simulate(..., dt=None): dopri5 chooses its first step; the model's summary, which may sample
    the run at its dt (the ride figures do), gets the first step taken."""
    from motionsim.core.simulate import simulate

    prm = model.Params()
    t0 = model.pack(prm).t0
    res = simulate(model, prm, method="dopri5", dt=None, t1=t0 + 2.0, rtol=1e-6, atol=1e-9)
    assert res.t[-1] > t0 and res.meta["dt"] == pytest.approx(res.t[1] - res.t[0], rel=1e-12)
    assert res.summary["method"] == "dopri5" and res.summary["dt_s"] > 0
