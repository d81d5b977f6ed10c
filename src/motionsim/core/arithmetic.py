"""Run a model in another machine's arithmetic: every operation rounded to a shorter significand.

The 1977 listings ran on a Tektronix 4051, whose BASIC did not compute in IEEE doubles: listing
4's published table is reproduced to every printed digit only when each operation is rounded to
a 47-bit significand (53 bits gives three values off by one in the 12th digit).  This module
replays *the same code* (the compiled driver, ``kernel_step.py`` and ``kernel_drive.py``, and the model's own
``deriv``/``events``/``outputs``) in the Python interpreter, with numbers of a float type whose
every arithmetic operation rounds its result.  Nothing of the physics or the integrator is
copied: their numba functions are rebuilt from their own Python code (``py_func``) with the
module globals ``math`` and ``np`` replaced by rounding stand-ins.

It is slow (a few microseconds per operation) and meant for classic runs of a few hundred steps:
``simulate(model, params, ..., arithmetic=Arithmetic(47))``.

Rounding is to nearest, ties to even, of the binary significand (``math.frexp``); the exponent
range is the double's.  Library functions (``math.sin`` ...) are computed in double precision
and their result rounded, as a machine with a correctly rounded library would.
"""

from __future__ import annotations

import builtins
import ctypes
import math
import types
from dataclasses import dataclass

import numpy as np

from .errors import InputError


def _claimed(counter, n):
    """The batch's claim of n runs (an atomic add in the template): the counter's old value."""
    old = int(counter[0])
    counter[0] = old + n
    return old


#: core/intrinsics.py's functions (reference-count-free array views, the batch's claim) as plain Python
_INTRINSICS = {
    "borrow": lambda arr: arr,
    "block": lambda buf, at, rows, cols: buf[at:at + rows * cols].reshape(rows, cols),
    "stack": lambda rows, cols: np.empty((rows, cols)),  # (rebound to the arithmetic's numbers: _build_kernels)
    "claim": _claimed,
    "floats_at": lambda address, n: np.ctypeslib.as_array((ctypes.c_double * int(n)).from_address(int(address))),
    "ints_at": lambda address, n: np.ctypeslib.as_array((ctypes.c_int64 * int(n)).from_address(int(address))),
}

#: what the templates import from numba, as plain Python: the jit decorators do nothing
_NUMBA_STANDINS = {"njit": lambda *a, **k: _identity_decorator(*a, **k), "prange": range}


def _rounder(bits: int):
    scale = float(2 ** bits)

    def rnd(x: float) -> float:
        if x == 0.0 or not math.isfinite(x):
            return x
        m, e = math.frexp(x)
        try:
            return math.ldexp(round(m * scale) / scale, e)
        except OverflowError:  # rounded up past the largest double: infinity, as IEEE rounding gives
            return math.copysign(math.inf, x)
    return rnd


def _divide_by_zero(num, den, name) -> float:
    """num / den for den = +-0 as IEEE arithmetic (numpy's error model) gives it."""
    num, den = float(num), float(den)
    if "truediv" not in name or num == 0.0 or num != num:
        return math.nan
    return math.inf if (math.copysign(1.0, num) > 0) == (math.copysign(1.0, den) > 0) else -math.inf


def _number_type(bits: int):
    """A float subclass whose arithmetic rounds every result to ``bits`` bits of significand."""
    rnd = _rounder(bits)

    class Rounded(float):
        __slots__ = ()
        BITS = bits

        def __repr__(self):
            return float.__repr__(self)

    def wrap(name):
        op = getattr(float, name)

        def f(a, b):
            try:
                r = op(a, b)
            except OverflowError:  # Python's float ** raises where the compiled code gives inf
                r = math.inf
            except ZeroDivisionError:  # numpy's error model, as the compiled driver: inf or nan
                r = _divide_by_zero(*((b, a) if name.startswith("__r") else (a, b)), name)
            if r is NotImplemented:
                return r
            return Rounded(rnd(r))
        f.__name__ = name
        return f

    for name in ("__add__", "__radd__", "__sub__", "__rsub__", "__mul__", "__rmul__",
                 "__truediv__", "__rtruediv__", "__pow__", "__rpow__", "__mod__", "__rmod__",
                 "__floordiv__", "__rfloordiv__"):
        setattr(Rounded, name, wrap(name))
    Rounded.__neg__ = lambda a: Rounded(-float(a))
    Rounded.__pos__ = lambda a: a
    Rounded.__abs__ = lambda a: Rounded(abs(float(a)))
    Rounded.__name__ = Rounded.__qualname__ = f"Rounded{bits}"
    return Rounded


class _MathShim(types.SimpleNamespace):
    """``math`` whose float-valued functions round their result (constants rounded too)."""

    def __init__(self, num, rnd):
        super().__init__()
        for name in dir(math):
            if name.startswith("_"):
                continue
            obj = getattr(math, name)
            if isinstance(obj, float):
                setattr(self, name, num(rnd(obj)))
            elif callable(obj):
                setattr(self, name, self._wrap(obj, num, rnd))
        self.rounded = lambda x: num(rnd(float(x)))  # a result computed elsewhere (core.vmath's)

    @staticmethod
    def _wrap(fn, num, rnd):
        def f(*args):
            try:
                r = fn(*args)
            except OverflowError:  # math.exp(1000): the compiled code gives inf
                r = math.inf
            except ValueError:  # math.sqrt(-1): the compiled code gives nan
                r = math.nan
            return num(rnd(r)) if isinstance(r, float) else r
        f.__name__ = fn.__name__
        return f


class _NumpyShim:
    """The few ``numpy`` names the driver and models use, making object arrays of rounded numbers.

    Anything else falls through to numpy itself (``np.isfinite``, ``np.searchsorted`` ... work on
    object arrays of a float subclass)."""

    def __init__(self, num, rnd, math_shim):
        self._num, self._rnd, self._math = num, rnd, math_shim

    def _conv(self, a):
        if self._num is float:  # (native: numpy converts each element to a Python float itself)
            return np.asarray(a, dtype=float).astype(object)
        out = np.empty(np.shape(a), dtype=object)
        flat = np.asarray(a, dtype=object).ravel()
        out.ravel()[:] = [self._num(self._rnd(float(v))) for v in flat] if flat.size else []
        return out

    def empty(self, shape, dtype=float):
        return self.zeros(shape, dtype)

    def zeros(self, shape, dtype=float):
        if dtype not in (float, np.float64):
            return np.zeros(shape, dtype)
        out = np.empty(shape, dtype=object)
        out.fill(self._num(0.0))
        return out

    def ones(self, shape, dtype=float):
        out = self.zeros(shape, dtype)
        out.fill(self._num(1.0))
        return out

    def array(self, values, dtype=float):
        if dtype not in (float, np.float64):
            return np.array(values, dtype)
        return self._conv(values)

    def sqrt(self, x):
        return self._math.sqrt(x)

    def __getattr__(self, name):
        return getattr(np, name)


@dataclass(frozen=True)
class Arithmetic:
    """Binary floating point with a ``bits``-bit significand (IEEE double: 53; Tektronix 4051: 47)."""

    bits: int = 47
    name: str = ""
    #: plain IEEE doubles (bits must be 53): the driver interpreted with Python's floats, nothing
    #: rounded; what a first run uses while its compiled code builds.  Its arrays are object arrays
    #: of floats, as the rounded arithmetic's: a float64 array's elements would be numpy scalars,
    #: whose arithmetic is several times slower than a float's (and raises no ZeroDivisionError:
    #: a float's does, where compiled code gives inf or nan)
    native: bool = False

    def __post_init__(self):
        if not (isinstance(self.bits, int) and 8 <= self.bits <= 53):
            raise InputError("bits", self.bits, "an integer number of significand bits from 8 to 53")
        if self.native and self.bits != 53:
            raise InputError("bits", self.bits, "53 for native (IEEE double) arithmetic")

    @property
    def label(self) -> str:
        return self.name or f"{self.bits}-bit significand"

    # -- numbers -----------------------------------------------------------------------------
    def _parts(self):
        if self.native:
            cached = _PARTS.get("native")
            if cached is None:
                cached = _PARTS["native"] = (float, float, math, _NumpyShim(float, float, math))
            return cached
        cached = _PARTS.get(self.bits)
        if cached is None:
            num = _number_type(self.bits)
            rnd = _rounder(self.bits)
            m = _MathShim(num, rnd)
            cached = _PARTS[self.bits] = (num, rnd, m, _NumpyShim(num, rnd, m))
        return cached

    def number(self, x: float):
        num, rnd, _, _ = self._parts()
        return num(rnd(float(x)))

    def array(self, a):
        """An object array of this arithmetic's numbers (values rounded on the way in)."""
        return self._parts()[3]._conv(a)

    def empty(self, shape):
        return self._parts()[3].zeros(shape)

    # -- code ---------------------------------------------------------------------------------
    def kernels(self, model):
        """The compiled driver of ``model`` rebuilt as Python functions over this arithmetic."""
        key = (self.bits, self.native, model.module, model.n_pos, model.n_vel, len(model.events), len(model.outputs),
               model.fast_rk4)
        mod = _KERNELS.get(key)
        if mod is None:
            mod = _KERNELS[key] = self._build_kernels(model)
        return mod

    def _build_kernels(self, model):
        import importlib

        from .kernels import template_source

        phys = importlib.import_module(model.module)
        _, _, m, npshim = self._parts()
        rebuild = _Rebuilder(m, npshim)
        ns = {
            "__name__": f"motionsim_arith{'native' if self.native else self.bits}_{model.module.replace('.', '_')}",
            "__builtins__": dict(vars(builtins), __import__=_importer(rebuild, m, npshim)),
            "DERIV": rebuild.function(phys.deriv), "EVENTS": rebuild.function(phys.events),
            "OUTPUTS": rebuild.function(phys.outputs),
            "DERIV_OUTPUTS": rebuild.function(phys.deriv_outputs) if hasattr(phys, "deriv_outputs") else None,
            "N_POS": model.n_pos, "N_VEL": model.n_vel, "N_EV": len(model.events), "N_OUT": len(model.outputs),
            "FAST_RK4": model.fast_rk4,
        }
        exec(compile(template_source(), "<motionsim driver templates>", "exec"), ns)
        ns["stack"] = lambda rows, cols: npshim.empty((rows, cols))  # (scratch of this arithmetic's numbers)
        return types.SimpleNamespace(**{k: v for k, v in ns.items() if callable(v)})


def _importer(rebuild, math_shim, np_shim):
    """``__import__`` for the driver's unmodified source: its imports answered in this arithmetic.

    ``numpy`` and ``math`` are the rounding stand-ins, ``numba`` gives decorators that do nothing,
    core/intrinsics.py plain-Python equivalents (_INTRINSICS), and any other module its names with
    numba functions rebuilt over this arithmetic (constants as they are)."""
    import importlib

    def stand_in(module, table, what):
        def get(name):
            if name not in table:
                raise RuntimeError(f"core/arithmetic.py has no plain-Python stand-in for {what} {name} "
                                   f"(imported by the driver's templates from {module})")
            return table[name]
        return get

    def imp(name, globals=None, locals=None, fromlist=(), level=0):
        if level or not fromlist:
            if name == "numpy":
                return np_shim
            if name == "math":
                return math_shim
            return builtins.__import__(name, globals, locals, fromlist, level)
        if name == "numba":
            get = stand_in(name, _NUMBA_STANDINS, "numba's")
        elif name == "motionsim.core.intrinsics":
            get = stand_in(name, _INTRINSICS, "the intrinsic")
        else:
            mod = importlib.import_module(name)

            def get(n):
                v = getattr(mod, n)
                return rebuild.function(v) if hasattr(v, "py_func") else v
        return types.SimpleNamespace(**{n: get(n) for n in fromlist})

    return imp


def _identity_decorator(*args, **kwargs):
    if len(args) == 1 and callable(args[0]) and not kwargs:
        return args[0]
    return lambda fn: fn


class _Rebuilder:
    """Plain-Python copies (same code objects) of numba functions, with rounding ``math``/``np``."""

    def __init__(self, math_shim, np_shim):
        self.m, self.np = math_shim, np_shim
        self.globals_of: dict[int, dict] = {}
        self.done: dict[int, types.FunctionType] = {}

    def _globals(self, g: dict) -> dict:
        """One shared copy of a module's globals for all the functions rebuilt from that module."""
        new = self.globals_of.get(id(g))
        if new is None:
            new = self.globals_of[id(g)] = dict(g)  # registered first: mutual recursion ends here
            for k, v in g.items():
                if v is math:
                    new[k] = self.m
                elif v is np:
                    new[k] = self.np
                elif getattr(v, "vmath", False):  # core.vmath's sin4, fmod: the compiled code's numbers, rounded
                    new[k] = self._rounding(v)
                elif hasattr(v, "py_func"):
                    new[k] = self.function(v)
        return new

    def _rounding(self, fn):
        rounded = getattr(self.m, "rounded", None)
        if rounded is None:  # the real math: nothing to round
            return fn

        def f(*args):
            r = fn(*args)
            return tuple(rounded(x) for x in r) if isinstance(r, tuple) else rounded(r)

        return f

    def function(self, fn):
        py = getattr(fn, "py_func", fn)
        if id(py) not in self.done:
            g = self._globals(py.__globals__)
            if id(py) not in self.done:  # (building the globals may have rebuilt it already)
                out = types.FunctionType(py.__code__, g, py.__name__, py.__defaults__, py.__closure__)
                out.__kwdefaults__ = py.__kwdefaults__
                self.done[id(py)] = out
        return self.done[id(py)]


def python_function(fn):
    """A numba function of a model as plain Python: its own code (``py_func``), and every numba
    function it calls likewise, with the real ``math`` and ``numpy``.  Nothing is copied: this is
    the model's physics run by the interpreter (what a program calling it from scipy would run)."""
    return _Rebuilder(math, np).function(fn)


_PARTS: dict = {}
_KERNELS: dict[tuple, types.SimpleNamespace] = {}

#: the arithmetic of the Tektronix 4051 as listing 4's published table shows it
TEK4051 = Arithmetic(47, "Tektronix 4051 (47-bit significand)")
#: IEEE doubles, the compiled driver's arithmetic, run by the interpreter (core/firstrun.py)
INTERPRETED = Arithmetic(53, "IEEE double, interpreted", native=True)
