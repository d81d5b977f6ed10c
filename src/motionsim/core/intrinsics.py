"""Array views and an atomic add for the compiled driver, written as numba intrinsics.

Each gives an array without numba's reference counting (a NULL meminfo, as ``numba.carray``
does): numba increfs and decrefs every array argument of every call LLVM does not inline, which
in the step loop cost as much as the physics.  The memory of a view must be kept alive by the
caller.  ``core/arithmetic.py`` has a plain-Python stand-in for each (its ``_INTRINSICS``).
"""

from __future__ import annotations

from numba import types
from numba.core import cgutils
from numba.extending import intrinsic


@intrinsic
def borrow(typingctx, arr):
    """The same array without its reference count.

    A read-only array (a global, which numba freezes into the code) comes back typed writable, so
    that a function called with it and with ordinary arrays is compiled once (it must only be read).
    """
    if not isinstance(arr, types.Array):
        return None
    ret = arr.copy(readonly=False)

    def codegen(context, builder, sig, args):
        src = context.make_array(sig.args[0])(context, builder, args[0])
        dst = context.make_array(sig.return_type)(context, builder)
        dst.meminfo = cgutils.get_null_value(dst.meminfo.type)
        dst.parent = cgutils.get_null_value(dst.parent.type)
        dst.nitems = src.nitems
        dst.itemsize = src.itemsize
        dst.data = src.data
        dst.shape = src.shape
        dst.strides = src.strides
        return dst._getvalue()

    return ret(arr), codegen


@intrinsic(prefer_literal=True)
def stack(typingctx, rows, cols):
    """An uninitialised (rows, cols) float64 C-contiguous array on the stack of the compiled
    function that calls this (rows and cols: constants), living until that function returns.

    LLVM knows that nothing else points into it, so values read from other arrays stay in
    registers across the writes to it.
    """
    if not (isinstance(rows, types.IntegerLiteral) and isinstance(cols, types.IntegerLiteral)):
        return None
    r, k = rows.literal_value, cols.literal_value
    ret = types.Array(types.float64, 2, "C")

    def codegen(context, builder, sig, args):
        dt = context.get_data_type(types.float64)
        size = context.get_constant(types.intp, max(r * k, 1))
        data = cgutils.alloca_once(builder, dt, size=size)  # (in the function's entry block: once a call)
        dst = context.make_array(ret)(context, builder)
        item = context.get_constant(types.intp, context.get_abi_sizeof(dt))
        shape = [context.get_constant(types.intp, r), context.get_constant(types.intp, k)]
        strides = [context.get_constant(types.intp, k * context.get_abi_sizeof(dt)), item]
        context.populate_array(dst, data=data, shape=cgutils.pack_array(builder, shape),
                               strides=cgutils.pack_array(builder, strides), itemsize=item, meminfo=None)
        return dst._getvalue()

    return ret(rows, cols), codegen


@intrinsic
def block(typingctx, buf, at, rows, cols):
    """buf[at:at + rows * cols] as a borrowed (rows, cols) C-contiguous array (a reshaped slice
    without numba's reshape helper call)."""
    if not (isinstance(buf, types.Array) and buf.ndim == 1 and buf.layout == "C"):
        return None
    ret = types.Array(buf.dtype, 2, "C")

    def codegen(context, builder, sig, args):
        src = context.make_array(sig.args[0])(context, builder, args[0])
        at, rows, cols = (context.cast(builder, v, t, types.intp) for v, t in zip(args[1:], sig.args[1:]))
        dst = context.make_array(ret)(context, builder)
        item = context.get_constant(types.intp, context.get_abi_sizeof(context.get_data_type(buf.dtype)))
        data = builder.gep(src.data, [at])
        context.populate_array(dst, data=data, shape=cgutils.pack_array(builder, [rows, cols]),
                               strides=cgutils.pack_array(builder, [builder.mul(cols, item), item]),
                               itemsize=item, meminfo=None)
        return dst._getvalue()

    return ret(buf, at, rows, cols), codegen


@intrinsic
def floats_at(typingctx, address, n):
    """The n float64s at ``address`` (an int) as a borrowed 1-D array; nothing is checked."""
    if not (isinstance(address, types.Integer) and isinstance(n, types.Integer)):
        return None
    return _at_codegen(types.float64, address, n)


@intrinsic
def ints_at(typingctx, address, n):
    """:func:`floats_at` for int64s."""
    if not (isinstance(address, types.Integer) and isinstance(n, types.Integer)):
        return None
    return _at_codegen(types.int64, address, n)


def _at_codegen(dtype, address, n):
    ret = types.Array(dtype, 1, "C")

    def codegen(context, builder, sig, args):
        addr, count = (context.cast(builder, v, t, types.intp) for v, t in zip(args, sig.args))
        dst = context.make_array(ret)(context, builder)
        item = context.get_constant(types.intp, context.get_abi_sizeof(context.get_data_type(dtype)))
        data = builder.inttoptr(addr, context.get_data_type(dtype).as_pointer())
        context.populate_array(dst, data=data, shape=cgutils.pack_array(builder, [count]),
                               strides=cgutils.pack_array(builder, [item]), itemsize=item, meminfo=None)
        return dst._getvalue()

    return ret(address, n), codegen


@intrinsic
def claim(typingctx, counter, n):
    """Atomically add n to counter[0] (int64) and return its value before: each value is
    returned to one caller only (the batch's workers claim their next runs with it)."""
    if not (isinstance(counter, types.Array) and counter.dtype == types.int64 and isinstance(n, types.Integer)):
        return None

    def codegen(context, builder, sig, args):
        arr = context.make_array(sig.args[0])(context, builder, args[0])
        add = context.cast(builder, args[1], sig.args[1], types.int64)
        return builder.atomic_rmw("add", arr.data, add, "monotonic")

    return types.int64(counter, n), codegen
