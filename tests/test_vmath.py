"""core.vmath: four sines in one vector call (glibc's libmvec) where the machine has it."""

import math

import numpy as np
import pytest
from numba import njit

from motionsim.core import vmath
from motionsim.core.vmath import sin4


@njit(cache=False)
def _compiled_sin4(x, out):
    for i in range(0, x.size, 4):
        out[i], out[i + 1], out[i + 2], out[i + 3] = sin4(x[i], x[i + 1], x[i + 2], x[i + 3])


def _args():
    rng = np.random.default_rng(0)
    x = np.concatenate([rng.uniform(-7, 7, 4000), rng.uniform(-1e5, 1e5, 400), [0.0, -0.0, 1e-300, -1e-300],
                        [math.pi, -math.pi / 2, 1e15, -3e17]])
    return x[: x.size // 4 * 4]


def test_compiled_sin4_is_the_sine_to_a_few_ulp_and_python_gets_the_same_numbers():
    x = _args()
    out = np.empty_like(x)
    _compiled_sin4(x, out)
    ref = np.array([math.sin(v) for v in x])
    # glibc documents libmvec's sine to 4 ulp (its scalar sine: < 1 ulp); in units of the result's
    # spacing, with an absolute floor for the results near zero
    ulp = np.maximum(np.spacing(np.abs(ref)), np.spacing(1.0) * 1e-16)
    assert np.max(np.abs(out - ref) / ulp) <= 4
    assert np.array_equal(out[:8], [v for i in range(0, 8, 4) for v in sin4(*x[i:i + 4])])
    py = np.array([v for i in range(0, x.size, 4) for v in sin4(*x[i:i + 4])])
    assert np.array_equal(py, out)  # Python (and so the interpreters) get the compiled numbers


def test_sin4_of_special_values():
    out = np.empty(4)
    _compiled_sin4(np.array([math.inf, -math.inf, math.nan, 0.0]), out)
    assert np.isnan(out[:3]).all() and out[3] == 0.0


@pytest.mark.skipif(not vmath.HAVE_LIBMVEC, reason="no glibc libmvec (or no AVX2) on this machine")
def test_the_compiled_boat_calls_the_vector_sine():
    """On a machine with libmvec (this project's CI has it) the boat's compiled physics calls it.

    The physics is inspected as the driver compiles it (``inline_clone``, never cached): numba's
    cached code cannot be inspected, and a warm cache gave an empty listing (CI, 2026-12-16).
    """
    from motionsim.core.kernels import inline_clone
    from motionsim.models import boat

    deriv = inline_clone(boat.deriv)
    pk = boat.MODEL.pack(boat.BoatParams())
    dy = np.empty(6)
    deriv(0.3, np.asarray(pk.y0, float), pk.p, pk.tab, dy)
    asm = "".join(deriv.inspect_asm().values())
    assert "_ZGVdN4v_sin" in asm
