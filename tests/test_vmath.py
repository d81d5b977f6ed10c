"""core.vmath: four sines in one vector call (glibc's libmvec) where the machine has it; Python's
float % (floor_mod) with the C library's fmod in compiled code."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit

from motionsim.core import vmath
from motionsim.core.vmath import floor_mod, fmod, sin4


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
    dy = np.empty(boat.MODEL.n_pos + boat.MODEL.n_vel)  # (deriv writes every speed, the memory states too)
    deriv(0.3, np.asarray(pk.y0, float), pk.p, pk.tab, dy)
    asm = "".join(deriv.inspect_asm().values())
    assert "_ZGVdN4v_sin" in asm


# ---- floor_mod: Python's float %, with the C library's fmod in compiled code ----------------------

def _same(a, b):
    """Equal as floats, a zero's sign included, NaN equal to NaN."""
    return (math.isnan(a) and math.isnan(b)) or (a == b and math.copysign(1.0, a) == math.copysign(1.0, b))


_FLOATS = st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(
    [0.0, -0.0, math.pi, -math.pi, 2 * math.pi, -2 * math.pi, 1e-310, -1e-310, 1e300])


@settings(max_examples=400, deadline=None)
@given(_FLOATS, _FLOATS)
def test_floor_mod_is_pythons_float_remainder_compiled_and_interpreted(x, y):
    ref = math.nan if y == 0.0 else x % y  # (Python raises for y = 0; compiled code gives NaN)
    assert _same(floor_mod(x, y), ref), (x, y)
    assert _same(floor_mod.py_func(x, y), ref), (x, y)


@settings(max_examples=200, deadline=None)
@given(_FLOATS, _FLOATS)
def test_fmod_is_cs_fmod_with_nan_where_python_raises(x, y):
    try:
        ref = math.fmod(x, y)
    except ValueError:
        ref = math.nan
    assert _same(fmod(x, y), ref)
    assert _same(_compiled_fmod(x, y), ref), (x, y)


@njit(cache=False)
def _compiled_fmod(x, y):
    return fmod(x, y)


@pytest.mark.skipif(not vmath.HAVE_LIBC_FMOD, reason="the C library's fmod was not found on this machine")
def test_compiled_floor_mod_calls_the_c_librarys_fmod_not_numbas_helper():
    assert _compiled_floor_mod(-7.0, 2.0) == 1.0  # (compiled now: its listing follows)
    asm = "".join(_compiled_floor_mod.inspect_asm().values())
    assert vmath._FMOD_SYMBOL in asm and "numba_fmod" not in asm


@njit(cache=False)
def _compiled_floor_mod(x, y):
    return floor_mod(x, y)


@pytest.mark.skipif(not vmath.HAVE_LIBMVEC, reason="no glibc libmvec (or no AVX2) on this machine")
def test_python_calls_libmvec_without_compiling_a_numba_function():
    """sin4 from Python (and so a first run's interpreter) calls libmvec through llvmlite's JIT: no
    numba compile, whose start-up an interpreted first run would otherwise wait for."""
    from numba.core.dispatcher import Dispatcher

    native = dict(zip(sin4.__code__.co_freevars, (c.cell_contents for c in sin4.__closure__)))["native"]
    assert native is not None and not isinstance(native, Dispatcher)
    assert native(0.5, 1.0, 2.0, 3.0) == sin4(0.5, 1.0, 2.0, 3.0)
