"""Four sines at once: :func:`sin4`, for physics that takes many sines per evaluation (the boat's
water surface at each bottle).

A compiled loop calls ``math.sin`` one number at a time, and numba from pip cannot vectorise it:
it has no vector maths library.  glibc ships one, ``libmvec``: ``_ZGVdN4v_sin`` takes four doubles
in one AVX2 register, several times faster a number when all four lanes are used (glibc documents
at most 4 ulp of error, against < 1 ulp for the scalar ``sin``).  ``sin4(a, b, c, d)`` calls it when this
machine has it (glibc's libmvec and an AVX2 CPU), and ``math.sin`` four times otherwise.

Called from Python, and in the interpreters of ``core.arithmetic`` (the classic runs' rounded
arithmetic rounds each of the four results), these functions give the numbers compiled code gets:
libmvec's, through a call compiled with llvmlite, when compiled code uses it.  So a run interpreted with 53-bit
arithmetic still equals the compiled run bit for bit.

Also :func:`fmod` and :func:`floor_mod` (Python's float ``%``), which compiled code computes with
the C library's ``fmod``.  numba computes ``%`` and ``np.fmod`` with its own helper
(``numba_fmod``, in numba's ``_helperlib``): an x87 ``fprem`` loop, a few times slower than
glibc's ``fmod``.  fmod is exact (its result is representable),
so every correct implementation gives the same number: only the time differs.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import math

import numpy as np
from numba import types
from numba.extending import intrinsic, overload

from .jit import njit

#: glibc's AVX2 variants (x86-64 vector ABI names: 'd' = AVX2, 4 lanes, one vector argument).
#: (A cosine would be "_ZGVdN4v_cos"; two such calls with lanes unused are no faster than the
#: scalar functions: four used lanes are what pays.)
_SYMBOLS = {"sin": "_ZGVdN4v_sin"}


def _load_libmvec() -> bool:
    """True if glibc's libmvec is loaded for compiled code and the CPU can run its AVX2 variants.

    It depends on the machine only (no switch): numba's on-disk cache is per machine, and a cached
    function calling libmvec must find it loaded.
    """
    name = ctypes.util.find_library("mvec")
    if not name:
        return False
    try:
        import llvmlite.binding as ll

        if "+avx2" not in ll.get_host_cpu_features().flatten().split(","):
            return False
        ll.load_library_permanently(name)
        return all(ll.address_of_symbol(s) for s in _SYMBOLS.values())
    except (OSError, RuntimeError):
        return False


#: whether compiled code calls libmvec (decided once, at import)
HAVE_LIBMVEC = _load_libmvec()


def _vector_call(symbol):
    """An intrinsic calling the libmvec function ``symbol`` on four doubles (LLVM <4 x double>)."""

    @intrinsic
    def call(typingctx, a, b, c, d):
        if not all(isinstance(x, types.Float) for x in (a, b, c, d)):
            return None
        sig = types.UniTuple(types.float64, 4)(types.float64, types.float64, types.float64, types.float64)

        def codegen(context, builder, signature, args):
            from llvmlite import ir

            vec = ir.VectorType(ir.DoubleType(), 4)
            fn = builder.module.globals.get(symbol)
            if fn is None:
                fn = ir.Function(builder.module, ir.FunctionType(vec, [vec]), symbol)
                fn.attributes.add("nounwind")
                fn.attributes.add("readnone")
            v = ir.Constant(vec, ir.Undefined)
            for i, x in enumerate(args):
                v = builder.insert_element(v, x, ir.Constant(ir.IntType(32), i))
            r = builder.call(fn, [v])
            lanes = [builder.extract_element(r, ir.Constant(ir.IntType(32), i)) for i in range(4)]
            return context.make_tuple(builder, signature.return_type, lanes)

        return sig, codegen

    return call


#: LLVM's JIT engines of the Python-callable libmvec calls (kept alive: their code runs from them)
_ENGINES: list = []


def _python_call(symbol):
    """The libmvec function ``symbol`` on four doubles as a Python callable ``(a, b, c, d) -> tuple``.

    A few lines of LLVM IR compiled by llvmlite's JIT, for this CPU as numba compiles: the same
    vector call, so the same numbers as compiled code, without numba's compiler (whose start-up a
    model's interpreted first run would otherwise wait for).  None if llvmlite cannot build it
    (numba compiles the call instead)."""
    try:
        import llvmlite.binding as ll
        from llvmlite import ir

        ll.initialize_native_target()
        ll.initialize_native_asmprinter()
        dbl, i32 = ir.DoubleType(), ir.IntType(32)
        vec = ir.VectorType(dbl, 4)
        mod = ir.Module(name=f"motionsim_vmath_{symbol}")
        callee = ir.Function(mod, ir.FunctionType(vec, [vec]), symbol)
        fn = ir.Function(mod, ir.FunctionType(ir.VoidType(), [dbl] * 4 + [dbl.as_pointer()]), "motionsim_call")
        b = ir.IRBuilder(fn.append_basic_block())
        v = ir.Constant(vec, ir.Undefined)
        for i in range(4):
            v = b.insert_element(v, fn.args[i], ir.Constant(i32, i))
        r = b.call(callee, [v])
        for i in range(4):
            b.store(b.extract_element(r, ir.Constant(i32, i)), b.gep(fn.args[4], [ir.Constant(i32, i)]))
        b.ret_void()
        machine = ll.Target.from_default_triple().create_target_machine(
            cpu=ll.get_host_cpu_name(), features=ll.get_host_cpu_features().flatten(), opt=2)
        code = ll.parse_assembly(str(mod))
        code.verify()
        engine = ll.create_mcjit_compiler(code, machine)
        engine.finalize_object()
        address = engine.get_function_address("motionsim_call")
        if not address:
            return None
    except (ImportError, OSError, RuntimeError):
        return None
    _ENGINES.append(engine)
    c_double = ctypes.c_double
    # (PYFUNCTYPE: called holding the GIL, which ctypes' CFUNCTYPE releases around each call: for a
    # call this short the release costs more than the call, the most in a thread beside an event
    # loop, as a web server's run is; the code touches no Python object)
    call = ctypes.PYFUNCTYPE(None, c_double, c_double, c_double, c_double, ctypes.POINTER(c_double))(address)
    out = (c_double * 4)()

    def four(a, b, c, d):
        call(a, b, c, d, out)
        return out[0], out[1], out[2], out[3]

    four._keep = call
    return four


def _define(name, scalar):
    """The Python function ``name``4, its compiled overload, and a compiled copy for Python to call."""
    vector = _vector_call(_SYMBOLS[name]) if HAVE_LIBMVEC else None

    def py(a, b, c, d):
        if native is not None:
            return native(float(a), float(b), float(c), float(d))
        return scalar(a), scalar(b), scalar(c), scalar(d)

    py.__name__ = py.__qualname__ = f"{name}4"
    py.__doc__ = f"({name} a, {name} b, {name} c, {name} d): one libmvec call in compiled code, when it has it."
    py.vmath = True  # core.arithmetic rounds each result of such a function to its arithmetic

    @overload(py, inline="always")
    def _compiled(a, b, c, d):
        if vector is not None:
            return lambda a, b, c, d: vector(float(a), float(b), float(c), float(d))
        return lambda a, b, c, d: (scalar(a), scalar(b), scalar(c), scalar(d))

    native = None
    if vector is not None:
        native = _python_call(_SYMBOLS[name]) or njit(lambda a, b, c, d: py(a, b, c, d))
    return py


sin4 = _define("sin", math.sin)


# ---- fmod: the C library's, called from compiled code ------------------------------------------

#: the name compiled code calls the C library's fmod by (numba binds the name "fmod" itself to its
#: own helper)
_FMOD_SYMBOL = "motionsim_libc_fmod"


def _register_fmod() -> bool:
    """True if the C library's fmod is found (ctypes) and given to LLVM as ``_FMOD_SYMBOL``.

    Like HAVE_LIBMVEC it depends on the machine only; compiled code loaded from the cache finds
    the symbol because this module is imported before it (it is the models' import)."""
    try:
        import llvmlite.binding as ll

        lib = ctypes.CDLL(ctypes.util.find_library("m") or ctypes.util.find_library("c"))
        address = ctypes.cast(lib.fmod, ctypes.c_void_p).value
        if not address:
            return False
        ll.add_symbol(_FMOD_SYMBOL, address)
        return True
    except (OSError, AttributeError, TypeError, RuntimeError):
        return False


#: whether compiled code calls the C library's fmod (else numba's own, through np.fmod)
HAVE_LIBC_FMOD = _register_fmod()


@intrinsic
def _libc_fmod(typingctx, x, y):
    """The C library's fmod(x, y) on two float64s (one call; LLVM treats it as frem)."""
    if not (isinstance(x, types.Float) and isinstance(y, types.Float)):
        return None
    sig = types.float64(types.float64, types.float64)

    def codegen(context, builder, signature, args):
        from llvmlite import ir

        fn = builder.module.globals.get(_FMOD_SYMBOL)
        if fn is None:
            fn = ir.Function(builder.module, ir.FunctionType(ir.DoubleType(), [ir.DoubleType()] * 2), _FMOD_SYMBOL)
            fn.attributes.add("nounwind")
            fn.attributes.add("readnone")
        return builder.call(fn, [context.cast(builder, a, t, types.float64) for a, t in zip(args, signature.args)])

    return sig, codegen


def fmod(x, y):
    """x - n y for the integer n of x / y rounded toward zero (C's fmod; exact); NaN where C's is
    (y = 0, x infinite), as compiled code gives (Python's ``math.fmod`` raises there)."""
    try:
        return math.fmod(x, y)
    except ValueError:
        return math.nan


fmod.vmath = True  # core.arithmetic rounds its result (exact: it is its own rounding)


@overload(fmod, inline="always")
def _fmod_compiled(x, y):
    if HAVE_LIBC_FMOD:
        return lambda x, y: _libc_fmod(float(x), float(y))
    return lambda x, y: np.fmod(float(x), float(y))  # numba's own helper


@njit(cache=True)
def floor_mod(x, y):
    """``x % y`` for floats, as Python computes it (CPython's float_rem: the result has the sign of
    y, a zero result is +0.0 or -0.0 as y), with the C library's fmod in compiled code (see the
    module's doc).  y = 0 gives NaN (Python raises), as numba's ``%`` does."""
    m = fmod(x, y)
    if m != 0.0:
        if (y < 0.0) != (m < 0.0):
            m += y
    else:
        m = math.copysign(0.0, y)
    return m
