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
    assert len(done) == 5


def test_checker_catches_a_missing_section():
    from motionsim.models.reference import MODEL

    class Bad(type(MODEL)):
        module = "motionsim.core.methods"  # a module without physics functions

    with pytest.raises(AssertionError, match="no function deriv"):
        check_model(Bad())
