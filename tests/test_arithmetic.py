"""core.arithmetic: the compiled driver and a model's physics replayed with rounded numbers.

Two independent checks that it is the *same code* and that its rounding is what it says:
at 53 bits (an IEEE double's significand) the interpreted run equals the compiled one bit for
bit, events included; at fewer bits every operation's result has that many bits at most.
"""

import math

import numpy as np
import pytest

from motionsim.core.arithmetic import TEK4051, Arithmetic
from motionsim.core.errors import InputError
from motionsim.core.simulate import simulate


def significand_bits(x: float) -> int:
    """Bits of significand a double actually uses (trailing zeros dropped)."""
    if x == 0:
        return 0
    m, _ = math.frexp(abs(x))
    n = int(m * 2**53)
    return 53 - ((n & -n).bit_length() - 1)


def test_every_operation_rounds_to_the_significand():
    a = Arithmetic(24)
    x, y = a.number(1.0), a.number(3.0)
    third = x / y
    assert float(third) == float(np.float32(1 / 3))  # round to nearest at 24 bits = float32
    assert significand_bits(third) <= 24
    s = a.number(0.1)
    for _ in range(10):
        s = s + 0.1           # a float on the right is rounded through the subclass's reflected op
        s = 0.3 * s - 0.01    # ... and on the left
        assert significand_bits(s) <= 24
    assert type(s) is type(x) and abs(s) > 0
    assert float(a.number(1.0) + a.number(2.0**-30)) == 1.0  # below half an ulp at 24 bits
    assert float(Arithmetic(53).number(1.0) + 2.0**-30) == 1.0 + 2.0**-30


def test_math_functions_and_constants_are_rounded():
    from motionsim.core.arithmetic import _MathShim, _number_type, _rounder

    m = _MathShim(_number_type(20), _rounder(20))
    assert significand_bits(m.sin(0.7)) <= 20 and significand_bits(m.pi) <= 20
    assert m.sin(0.7) == pytest.approx(math.sin(0.7), rel=2**-19)
    assert m.floor(2.5) == 2  # integer-valued results are left alone


@pytest.mark.parametrize("model_name, method, dt", [
    ("reference", "rk4", 0.05), ("reference", "dopri5", 0.05), ("reference", "seed-abm4", 0.05),
    ("rocket", "seed-pc2", 0.05), ("suspension", "seed-abm4", 0.05),
    ("boat", "seed-pc2", 0.05),  # its water surface through core.vmath (libmvec's sines, where compiled code has them)
])
def test_53_bits_interpreted_equals_the_compiled_run_bit_for_bit(model_name, method, dt):
    import importlib

    mod = importlib.import_module(f"motionsim.models.{model_name}")
    M = mod.MODEL
    t1 = 2.0 if model_name != "rocket" else None
    # the reference: a damped spring thrown upward, with a ground event
    prm = M.Params(k_ps2=4.0, c_ps=0.3, v0_mps=2.0, x0_m=0.5, ground_m=0.0) if model_name == "reference" else M.Params()
    r1 = simulate(M, prm, method=method, dt=dt, t1=t1)
    r2 = simulate(M, prm, method=method, dt=dt, t1=t1, arithmetic=Arithmetic(53))
    assert len(r1.t) == len(r2.t) > 5 and max(np.ptp(r1[c]) for c in r1.columns) > 0.1
    for c in r1.columns:
        assert np.array_equal(r1[c], r2[c]), c
    assert [(e.name, e.t) for e in r1.events] == [(e.name, e.t) for e in r2.events]
    assert r2.meta["arithmetic"] == "53-bit significand" and "arithmetic" not in r1.meta


def test_fewer_bits_change_the_digits_but_not_the_answer():
    from motionsim.models import reference

    M = reference.MODEL
    prm = M.Params(k_ps2=4.0, c_ps=0.3, v0_mps=2.0, x0_m=0.5)
    r53 = simulate(M, prm, method="rk4", dt=0.05, t1=2.0)
    r30 = simulate(M, prm, method="rk4", dt=0.05, t1=2.0, arithmetic=Arithmetic(30))
    c = "x"
    diff = np.max(np.abs(r53[c] - r30[c]))
    assert 0 < diff < 1e-6 * (1 + np.max(np.abs(r53[c])))
    assert all(significand_bits(float(v)) <= 30 for v in r30[c])


def test_bad_bits_named():
    with pytest.raises(InputError, match="bits"):
        Arithmetic(60)
    assert TEK4051.bits == 47 and "4051" in TEK4051.label


def test_overflow_and_division_by_zero_give_what_ieee_gives():
    """The interpreted arithmetic follows the compiled driver (numpy's error model): a result past
    the largest double is inf (the fuzzer found 1.8e308 rounded up to an OverflowError), x/0 is
    +-inf, 0/0 nan, and math functions out of range give inf or nan instead of raising."""
    ar = Arithmetic(47)
    x, z, nz = ar.number(3.0), ar.number(0.0), ar.number(-0.0)
    assert float(ar.number(1.7976931348623095e308)) == math.inf  # rounds up to 2^1024
    assert x / z == math.inf and x / nz == -math.inf and math.isnan(z / z) and 1.0 / nz == -math.inf
    assert x ** ar.number(1e6) == math.inf and ar.number(1e308) * 10.0 == math.inf
    m = ar._parts()[2]
    assert m.exp(ar.number(1000.0)) == math.inf and math.isnan(m.sqrt(ar.number(-1.0)))


def test_the_address_intrinsics_stand_ins_read_the_memory_at_the_address():
    """core/intrinsics.py's floats_at/ints_at (run_at's views of arrays given by address) as plain
    Python, for the interpreted driver's copy of the template: the same memory, not a copy."""
    from motionsim.core.arithmetic import _INTRINSICS

    f, i = np.array([1.5, -2.0, 3.25]), np.array([7, -8], np.int64)
    view = _INTRINSICS["floats_at"](f.ctypes.data, 3)
    assert view.dtype == np.float64 and view.tolist() == [1.5, -2.0, 3.25]
    view[1] = 9.0
    assert f[1] == 9.0
    assert _INTRINSICS["ints_at"](i.ctypes.data, 2).tolist() == [7, -8]


@pytest.mark.parametrize("model_name", ["boat", "suspension", "rocket"])
def test_the_first_runs_interpreter_computes_in_python_floats_and_equals_the_compiled_run(model_name):
    """INTERPRETED (a first run's arithmetic while the compiled code builds) holds Python floats in
    object arrays, not numpy scalars (several times slower), and gives the compiled run's numbers."""
    import importlib

    from motionsim.core.arithmetic import INTERPRETED

    a = INTERPRETED.array(np.arange(3.0))
    assert a.dtype == object and all(type(v) is float for v in a) and list(a) == [0.0, 1.0, 2.0]
    M = importlib.import_module(f"motionsim.models.{model_name}").MODEL
    r1 = simulate(M, M.Params(), method="seed-pc2", dt=0.01, t1=3.0)
    r2 = simulate(M, M.Params(), method="seed-pc2", dt=0.01, t1=3.0, arithmetic=INTERPRETED)
    for c in r1.columns:
        assert np.array_equal(r1[c], r2[c]), c
    assert r2.meta["arithmetic"] == INTERPRETED.label
