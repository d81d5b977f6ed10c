"""The compiled driver: steppers, event location and the batch loop.

This file is a *template*.  :mod:`motionsim.core.kernels` binds it to one
model by writing a small module that imports the model's scalar physics
functions under the names below and then this source, so that numba sees the
model's functions as module globals (which it can inline and cache on disk;
functions passed as arguments cannot be cached).  The physics is never copied:
the generated module imports it.

Names the binding provides:
    DERIV(t, y, p, tab, a)    fill a[:N_VEL] with dv/dt (forces / mass)
    EVENTS(t, y, p, tab, g)   fill g[:N_EV] with event functions (zero = event)
    OUTPUTS(t, y, p, tab, o)  fill o[:N_OUT] with derived outputs (speed, ...)
    DERIV_OUTPUTS(t, y, p, tab, a, o)   DERIV and OUTPUTS at one state, the model's forces
                              computed once (its ``deriv_outputs``), or None when it has none
    N_POS, N_VEL, N_EV, N_OUT integers
    FAST_RK4                  True: RK4 steps get a loop of their own (Model.fast_rk4)

Status codes returned by the driver: 0 reached t1, 1 stopped by a terminal
event, 2 a non-finite value appeared, 3 trajectory storage full,
4 adaptive step underflow.
"""

import numpy as np
from numba import njit, prange, types
from numba.core import cgutils
from numba.extending import intrinsic

N = N_POS + N_VEL  # noqa: F821  (bound by the generated header)
_NE = max(N_EV, 1)  # noqa: F821  (the event values' length: 1 for a model without events)
_NO = max(N_OUT, 1)  # noqa: F821  (the outputs' length)

ST_DONE = 0
ST_EVENT = 1
ST_NONFINITE = 2
ST_FULL = 3
ST_UNDERFLOW = 4

#: RK4's tableau (ABM4's first steps): constants of the compiled code (numba freezes global arrays)
_RK4_A = np.array([[0.0, 0.0, 0.0, 0.0], [0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
_RK4_B = np.array([1 / 6, 1 / 3, 1 / 3, 1 / 6])
_RK4_C = np.array([0.0, 0.5, 0.5, 1.0])
_RK4_E = np.zeros(4)


@intrinsic
def _borrow(typingctx, arr):
    """The same array without its reference count (a NULL meminfo, like numba.carray).

    numba increfs and decrefs (atomically) every array argument of every call that LLVM does not
    inline; in the step loop that was half the time.  A borrowed array skips those: its memory
    must be kept alive by the caller (the drive's arguments are owned by whoever called it).
    A read-only array (a global, which numba freezes into the code) comes back typed writable, so
    that a function called with it and with ordinary arrays is compiled once, not twice (it must
    then only be read).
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
def _stack(typingctx, rows, cols):
    """An uninitialised (rows, cols) float64 C-contiguous array on the stack of the compiled
    function that calls this (rows and cols: constants, e.g. N), borrowed (no reference count): it
    lives until that function returns.  (The driver's: 9 x N + 3 x (events + outputs) + outputs
    numbers, under 2 kB for this package's models: a thread's stack is megabytes.)

    An allocation of the function's own, which LLVM knows nothing else points into: a value read
    from the parameters or the table then stays in a register across the writes to it, where a
    write to a heap array could have changed it (see _drive).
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
def _block(typingctx, buf, at, rows, cols):
    """buf[at:at + rows * cols] as a borrowed (rows, cols) C-contiguous array (a reshaped slice of
    buf, without numba's reshape helper call and without reference counting: buf's memory must
    outlive it)."""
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
def _floats_at(typingctx, address, n):
    """The n float64s at ``address`` (an int) as a borrowed 1-D C-contiguous array: no reference
    count, and nothing checked; the memory's owner keeps it alive (see :func:`run_at`)."""
    if not (isinstance(address, types.Integer) and isinstance(n, types.Integer)):
        return None
    return _at_codegen(types.float64, address, n)


@intrinsic
def _ints_at(typingctx, address, n):
    """:func:`_floats_at` for int64s."""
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


@njit(cache=True, forceinline=True)
def _f(t, y, p, tab, dy):
    """Full first-order derivative: dq/dt = v[:N_POS], dv/dt = DERIV."""
    DERIV(t, y, p, tab, dy[N_POS:])  # noqa: F821
    for i in range(N_POS):  # noqa: F821
        dy[i] = y[N_POS + i]  # noqa: F821


if DERIV_OUTPUTS is None:  # noqa: F821  (the model has no deriv_outputs)

    @njit(cache=True, forceinline=True)
    def _f_out(t, y, p, tab, dy, o, with_out):
        """_f, and when ``with_out`` the outputs at (t, y) in o."""
        _f(t, y, p, tab, dy)
        if with_out:
            OUTPUTS(t, y, p, tab, o)  # noqa: F821

else:

    @njit(cache=True, forceinline=True)
    def _f_out(t, y, p, tab, dy, o, with_out):
        """_f, and when ``with_out`` the outputs at (t, y) in o, the model's forces computed once
        for both (its DERIV_OUTPUTS)."""
        if with_out:
            DERIV_OUTPUTS(t, y, p, tab, dy[N_POS:], o)  # noqa: F821
            for i in range(N_POS):  # noqa: F821
                dy[i] = y[N_POS + i]  # noqa: F821
        else:
            _f(t, y, p, tab, dy)


@njit(cache=True, forceinline=True)
def _fsal(A, b, c):
    """True if the tableau's last stage is evaluated at the step's result (c = 1, its row of A
    equal to b, and b's last weight 0): that stage is then f(t + h, y1), the next step's first."""
    s = b.size
    if s < 2 or b[s - 1] != 0.0 or c[s - 1] != 1.0:
        return False
    for m in range(s - 1):
        if A[s - 1, m] != b[m]:
            return False
    return True


@njit(cache=True, forceinline=True)
def _bidiagonal(A):
    """True if each stage of the tableau uses only the stage before it (A[i, m] = 0 for m < i - 1:
    Euler, Heun, the classic RK4): a stage's state is then y + h * (A[i, i-1] * K[i-1]), the same
    number as the full sum (its other terms are zeros), at a fraction of the work."""
    for i in range(A.shape[0]):
        for m in range(i - 1):
            if A[i, m] != 0.0:
                return False
    return True


@njit(cache=True, forceinline=True)
def _step(t, y, f0, hist, h, p, tab, kind, A, b, c, berr, K, yp, fp, y1, f1, err, fsal, bidiag, o, with_out):
    """One step of any method from (t, y) with f0 = f(t, y): y1 and f1 = f(t + h, y1), and when
    ``with_out`` the outputs at (t + h, y1) in o, from the same evaluation of the model as f1 (its
    forces computed once for both when the model gives DERIV_OUTPUTS).

    The stages build the state to evaluate, and the model is evaluated at ONE place (the model's
    code, inlined by LLVM, is then compiled once rather than once per method and stage; twice when
    the model has DERIV_OUTPUTS: a stage without the outputs, and the one with them).
    kind 0: explicit Runge-Kutta (tableau A, b, c; err = h * sum(berr * K), the local error
    estimate); 1: semi-implicit Euler; 2: the seed's predictor-corrector (listings 3/4: Euler
    predictor, speeds by the trapezoid rule, then positions with the corrected speed); 3: the seed's
    ABM4 (listing 2; hist[0] = f_n ... hist[3] = f_{n-3}; positions corrected with the corrected
    speed, as listing 2 line 330).
    """
    if FAST_RK4 and kind == 0 and bidiag and b.size == 4 and not fsal:  # noqa: F821
        # four stages, each from the one before (the classic RK4), in a loop of a fixed length that
        # LLVM can unroll: the same numbers as the general loop below (suspension batch, one thread:
        # 189 -> 170 ns a step).  The model's code is compiled twice more for it: a model asks for
        # it (Model.fast_rk4) when its physics is cheap and RK4 its method.
        for j in range(N):
            K[0, j] = f0[j]
        for i in range(1, 4):
            a = A[i, i - 1]
            for j in range(N):
                yp[j] = y[j] + h * (a * K[i - 1, j])
            _f(t + c[i] * h, yp, p, tab, K[i])
        for j in range(N):
            acc = 0.0
            e = 0.0
            for m in range(4):
                acc += b[m] * K[m, j]
                e += berr[m] * K[m, j]
            y1[j] = y[j] + h * acc
            err[j] = h * e
        _f_out(t + h, y1, p, tab, f1, o, with_out)
        return
    if kind == 0:
        s = b.size
        for j in range(N):
            K[0, j] = f0[j]
        n_eval = s
    elif kind == 1:
        n_eval = 1
    else:
        n_eval = 2
    for i in range(1, n_eval + 1):
        last = i == n_eval
        tt = t + h
        if kind == 0:
            if not last and bidiag:
                a = A[i, i - 1]
                for j in range(N):
                    yp[j] = y[j] + h * (a * K[i - 1, j])
                tt = t + c[i] * h
            elif not last:
                # the sums run over the stages outside and the state inside (N is a constant: that
                # loop is unrolled), each state's terms in the same order as a sum per state: the
                # same numbers, without a short loop of varying length per state (one dopri5 run,
                # A/B: the boat's 19.6 -> 18.6 ms, the suspension's 198 -> 191 us)
                for j in range(N):
                    yp[j] = 0.0
                for m in range(i):
                    a = A[i, m]
                    for j in range(N):
                        yp[j] += a * K[m, j]
                for j in range(N):
                    yp[j] = y[j] + h * yp[j]
                tt = t + c[i] * h
            else:
                for j in range(N):
                    y1[j] = 0.0
                    err[j] = 0.0
                for m in range(s):
                    bm = b[m]
                    em = berr[m]
                    for j in range(N):
                        y1[j] += bm * K[m, j]
                        err[j] += em * K[m, j]
                for j in range(N):
                    y1[j] = y[j] + h * y1[j]
                    err[j] = h * err[j]
        elif kind == 1:
            for m in range(N_VEL):  # noqa: F821
                y1[N_POS + m] = y[N_POS + m] + h * f0[N_POS + m]  # noqa: F821
            for m in range(N_POS):  # noqa: F821
                y1[m] = y[m] + h * y1[N_POS + m]  # noqa: F821
        elif kind == 2:
            if not last:
                # predictor: Euler on everything
                for j in range(N):
                    yp[j] = y[j] + h * f0[j]
            else:
                # corrector: speeds by the trapezoid rule ...
                for m in range(N_VEL):  # noqa: F821
                    k = N_POS + m  # noqa: F821
                    y1[k] = y[k] + 0.5 * h * (f0[k] + fp[k])
                # ... then positions with the corrected speed (the listings' order)
                for m in range(N_POS):  # noqa: F821
                    y1[m] = y[m] + 0.5 * h * (y[N_POS + m] + y1[N_POS + m])  # noqa: F821
        else:
            if not last:
                for j in range(N):
                    yp[j] = y[j] + h / 24.0 * (55.0 * hist[0, j] - 59.0 * hist[1, j] + 37.0 * hist[2, j] - 9.0 * hist[3, j])
            else:
                for m in range(N_VEL):  # noqa: F821
                    k = N_POS + m  # noqa: F821
                    y1[k] = y[k] + h / 24.0 * (9.0 * fp[k] + 19.0 * hist[0, k] - 5.0 * hist[1, k] + hist[2, k])
                for m in range(N_POS):  # noqa: F821
                    k = N_POS + m  # noqa: F821
                    y1[m] = y[m] + h / 24.0 * (9.0 * y1[k] + 19.0 * hist[0, m] - 5.0 * hist[1, m] + hist[2, m])
        if last and fsal:
            # first same as last (Dormand-Prince): the last stage was evaluated at y1 itself
            for j in range(N):
                f1[j] = K[s - 1, j]
        else:
            src = y1 if last else yp
            dst = f1 if last else (K[i] if kind == 0 else fp)
            # the outputs with the stage at y1: the last, or for "first same as last" the one before
            # it (c = 1 and its row of A equal to b: its state is summed as y1 is, whose sum only
            # adds b's last weight, 0, times that stage).  (A step the error control rejects has
            # computed outputs that are not kept.)
            _f_out(tt, src, p, tab, dst, o, with_out and (last or (fsal and i == n_eval - 1)))


@njit(cache=True, forceinline=True)
def _hermite(t0, y0, f0, t1, y1, f1, t, out):
    """Cubic Hermite interpolation of the state inside a step (exact for cubics)."""
    h = t1 - t0
    s = (t - t0) / h
    s2 = s * s  # (not s**2, s**3: Python's float power rounds once, the compiled one per product)
    s3 = s2 * s
    h00 = 2 * s3 - 3 * s2 + 1
    h10 = s3 - 2 * s2 + s
    h01 = -2 * s3 + 3 * s2
    h11 = s3 - s2
    for j in range(N):
        out[j] = h00 * y0[j] + h10 * h * f0[j] + h01 * y1[j] + h11 * h * f1[j]


@njit(cache=True, forceinline=True)
def _first_step(t, y, f0, t1, p, tab, rtol, atol, hmax, y1, f1):
    """A first step for the adaptive step control (Hairer, Norsett and Wanner, Solving Ordinary
    Differential Equations I, section II.4): the step over which an Euler step from y would change
    y by 1 % of its tolerance-scaled size, then limited by how fast f changes over it (one
    evaluation).  The exponent is the step control's (1/5: an error estimate of order 4)."""
    d0 = 0.0
    d1 = 0.0
    for j in range(N):
        sc = atol + rtol * abs(y[j])
        d0 += (y[j] / sc) ** 2
        d1 += (f0[j] / sc) ** 2
    d0 = np.sqrt(d0 / N)
    d1 = np.sqrt(d1 / N)
    h0 = 1e-6 if (d0 < 1e-5 or d1 < 1e-5) else 0.01 * d0 / d1
    h0 = min(h0, t1 - t, hmax)
    for j in range(N):
        y1[j] = y[j] + h0 * f0[j]
    deriv_at(t + h0, y1, p, tab, f1)
    d2 = 0.0
    for j in range(N):
        sc = atol + rtol * abs(y[j])
        d2 += ((f1[j] - f0[j]) / sc) ** 2
    d2 = np.sqrt(d2 / N) / h0
    dm = max(d1, d2)
    h1 = max(1e-6, h0 * 1e-3) if dm <= 1e-15 else (0.01 / dm) ** 0.2
    return min(100.0 * h0, h1, t1 - t, hmax)


@njit(cache=True)
def _locate(k, t0, y0, f0, g0k, t1, y1, f1, g1k, p, tab, yt, gt):
    """Time of the zero of event k inside [t0, t1] (Illinois false position)."""
    a, b = t0, t1
    ga, gb = g0k, g1k
    side = 0
    tm = t1
    for _ in range(100):
        if gb == ga:
            tm = 0.5 * (a + b)
        else:
            tm = (a * gb - b * ga) / (gb - ga)
        if tm <= a or tm >= b:
            tm = 0.5 * (a + b)
        _hermite(t0, y0, f0, t1, y1, f1, tm, yt)
        EVENTS(tm, yt, p, tab, gt)  # noqa: F821
        gm = gt[k]
        if gm == 0.0 or (b - a) < 1e-14 * (1.0 + abs(t1)):
            break
        if (gm > 0) == (gb > 0):
            b, gb = tm, gm
            if side == 1:
                ga *= 0.5
            side = 1
        else:
            a, ga = tm, gm
            if side == -1:
                gb *= 0.5
            side = -1
    return tm


@njit(cache=True, forceinline=True)
def _crossed(g0, g1, direction):
    if direction > 0:
        return g0 < 0.0 and g1 >= 0.0
    if direction < 0:
        return g0 > 0.0 and g1 <= 0.0
    return (g0 < 0.0 and g1 >= 0.0) or (g0 > 0.0 and g1 <= 0.0)


@njit(cache=True, forceinline=True)
def _logged(ev_k, n_ev, k):
    """True if event k is among the first n_ev entries of the log."""
    for e in range(n_ev):
        if ev_k[e] == k:
            return True
    return False


@njit(cache=True, forceinline=True)
def _all_finite(y):
    """False at NaN, inf or a magnitude past 1e100 (a run that has diverged)."""
    for j in range(y.size):
        if not abs(y[j]) <= 1e100:  # one comparison: false for NaN and inf too
            return False
    return True


@njit(cache=True)
def drive(y0, t0, t1, h, p, tab, kind, start, A, b, c, berr, rtol, atol, hmax,
          ev_dir, ev_term, store, ts, ys, ev_t, ev_y, ev_k, ostats, first_only):
    """Integrate from t0 to t1 (or a terminal event).

    h: the fixed step, or an adaptive method's first step (h <= 0: chosen by _first_step).
    store: keep every accepted step in ts/ys (capacity ts.size); when ys has N + N_OUT columns
    the outputs at each stored state follow the state (no second compiled function to load).
    ev_t/ev_y/ev_k: event log (capacity ev_t.size): time, state, event index.  When it fills up,
    later events are not logged and n_events is returned as ev_t.size + 1 (the caller runs again
    with a longer log: simulate does).
    first_only: log only the first occurrence of each event (a batch's summary: an event that
    recurs, e.g. a wheel hopping, cannot then crowd out the first occurrence of another).
    ostats[3, N_OUT]: running max, min and sum of squares (time weighted) of OUTPUTS (not kept
    when the run stores its states without the outputs: OUTPUTS is then not evaluated at all).
    Returns (status, n_stored, n_events, t_end, n_steps).

    This allocates the stages' scratch arrays (they live until _drive returns; _drive keeps the
    rest of its scratch on its own stack) and calls _drive, which works on borrowed
    (reference-count free) views of everything.
    """
    # separate blocks: LLVM then knows that they do not overlap (one block cut into views made the
    # suspension's batch 7 % slower: 152 -> 163 ns a step)
    K = np.empty((max(b.size, 4), N))
    hist = np.empty((4, N))
    return _drive(y0, t0, t1, h, p, tab, kind, start, A, b, c, berr, rtol, atol, hmax,
                  ev_dir, ev_term, store, ts, ys, ev_t, ev_y, ev_k, ostats, first_only, K, hist)


#: run()'s integer header: kind, start, cap, width, cap_e, stages, events (the rest of wsi: run_layout)
RUN_HEAD = 7


@njit(cache=True, forceinline=True)
def run_layout(wsi):
    """Where run()'s parts lie in its two arrays, from wsi's header (kind, start, cap, width,
    cap_e, s = the method's stages, ne = max(N_EV, 1)):
    ws (floats): the tableau's A (s x s), b, c, berr (s each); ts (cap); ys (cap x width: the
    state, then the outputs when width is N + N_OUT); the event log's ev_t (cap_e) and ev_y
    (cap_e x N); ostats (3 x max(N_OUT, 1)); then the stages' scratch (what drive allocates for
    a batch's run: K (max(s, 4) x N), hist (4 x N); the rest is on _drive's stack);
    wsi (int64): the header, each event's direction (ne) and 1 if terminal (ne), the event log's
    ev_k (cap_e).
    Returns the offsets (ts, ys, ev_t, ev_y, ostats, end) in ws and (dir, term, ev_k, end) in wsi."""
    cap, width, cap_e, s, ne = wsi[2], wsi[3], wsi[4], wsi[5], wsi[6]
    f_ts = (s + 3) * s
    f_ys = f_ts + cap
    f_et = f_ys + cap * width
    f_ey = f_et + cap_e
    f_os = f_ey + cap_e * N
    f_end = _scratch_at(f_os + 3 * max(N_OUT, 1), s)[1]  # noqa: F821
    i_dir = RUN_HEAD
    i_term = i_dir + ne
    i_ek = i_term + ne
    return f_ts, f_ys, f_et, f_ey, f_os, f_end, i_dir, i_term, i_ek, i_ek + cap_e


@njit(cache=True, forceinline=True)
def _scratch_at(f_k, s):
    """Where the stages' scratch lies in run()'s ws when it starts at f_k: K (max(s, 4) x N) at
    f_k, then hist (4 x N).  Returns the offset of hist and the end (one layout for run_layout
    and run)."""
    f_h = f_k + max(s, 4) * N
    return f_h, f_h + 4 * N


@njit(cache=True)
def run(y0, p, tab, ws, wsi, t0, t1, h, rtol, atol, hmax):
    """:func:`drive` storing every step, with everything but the run's own numbers packed in two
    arrays made once (``core.simulate.Runner``; their layout: :func:`run_layout`).  numba's
    dispatch costs about 0.05 us an argument: for a short run, 25 arguments were most of its time.
    The stages' scratch is carved from ws too (run() calls _drive itself, not drive; the rest is
    on _drive's stack): no allocation and nothing reference counted (the lander's 5-step dopri5
    run, one thread, A/B: 4.56 -> 4.14 us a call).
    Returns what drive returns.
    """
    ws = _borrow(ws)  # borrowed: the caller owns them (views of them are then free of reference counting)
    wsi = _borrow(wsi)
    y0 = _borrow(y0)
    p = _borrow(p)
    tab = _borrow(tab)
    kind, start, cap, width, cap_e, s = wsi[0], wsi[1], wsi[2], wsi[3], wsi[4], wsi[5]
    f_ts, f_ys, f_et, f_ey, f_os, f_end, i_dir, i_term, i_ek, i_end = run_layout(wsi)
    A = _block(ws, 0, s, s)
    b = ws[s * s:s * s + s]
    c = ws[s * s + s:s * s + 2 * s]
    berr = ws[s * s + 2 * s:f_ts]
    n_o = max(N_OUT, 1)  # noqa: F821
    f_k = f_os + 3 * n_o
    f_h = _scratch_at(f_k, s)[0]
    return _drive(y0, t0, t1, h, p, tab, kind, start, A, b, c, berr, rtol, atol, hmax,
                  wsi[i_dir:i_term], wsi[i_term:i_ek], True, ws[f_ts:f_ys], _block(ws, f_ys, cap, width),
                  ws[f_et:f_ey], _block(ws, f_ey, cap_e, N), wsi[i_ek:i_end], _block(ws, f_os, 3, n_o), False,
                  _block(ws, f_k, max(s, 4), N), _block(ws, f_h, 4, N))


@njit(cache=True)
def run_at(packed_at, runner_at, t0, t1, h, rtol, atol, hmax):
    """:func:`run`, its five arrays given by address: ``packed_at`` is that of a ``Packed``'s
    header (int64: y0's address and length, p's address and length, tab's address, rows and
    columns), ``runner_at`` that of a ``Runner``'s (ws's address and length, wsi's).  An int
    unboxes for a fraction of an array's cost (numba makes each array argument a MemInfo, counts
    its references and frees it on return).  The lander's 5-step dopri5 run through a Runner, A/B
    in one process (least of 15 x 5 x 10,000 calls): 4.3 us with the five arrays through numba's
    dispatch, 3.5 us without the dispatch, 3.1 us by address.
    Nothing is checked: the owners of the headers keep them and their arrays alive and right
    (``core.model.Packed`` rebuilds its header whenever an array is assigned)."""
    hp = _ints_at(packed_at, 7)
    hr = _ints_at(runner_at, 4)
    rows, cols = hp[5], hp[6]
    return run(_floats_at(hp[0], hp[1]), _floats_at(hp[2], hp[3]), _block(_floats_at(hp[4], rows * cols), 0, rows, cols),
               _floats_at(hr[0], hr[1]), _ints_at(hr[2], hr[3]), t0, t1, h, rtol, atol, hmax)


@njit(cache=True)
def _drive(y0, t0, t1, h, p, tab, kind, start, A, b, c, berr, rtol, atol, hmax,
           ev_dir, ev_term, store, ts, ys, ev_t, ev_y, ev_k, ostats, first_only, K, hist):
    # borrowed views: no reference counting in the step loop (the caller owns the memory)
    p = _borrow(p)
    tab = _borrow(tab)
    A = _borrow(A)
    b = _borrow(b)
    c = _borrow(c)
    berr = _borrow(berr)
    ts = _borrow(ts)
    ys = _borrow(ys)
    ev_t = _borrow(ev_t)
    ev_y = _borrow(ev_y)
    ev_k = _borrow(ev_k)
    ostats_out = _borrow(ostats)
    K = _borrow(K)
    hist = _borrow(hist)
    # the state rows, the event values and the outputs on this function's stack: LLVM then keeps
    # what it read from p and tab in registers across the writes to them (the state rows alone: the
    # suspension's batch, one thread, 149-151 -> 133-136 ns a step).  The stages K and hist stay
    # the caller's: on the stack too, the rocket's batch was 20 % slower (353-384 -> 417-450).
    W = _stack(9, N)
    G = _stack(3, _NE)
    o = _stack(1, _NO)[0]
    # the outputs' running statistics too, written every step, given to the caller at the end: in
    # a batch the rows of neighbouring runs share cache lines, and two threads writing them at once
    # (a run at the end of one claim, its neighbour at the start of the next) passed those lines
    # between the cores every step (the rocket's batch, 4000 runs, 8 rounds: numba's speed-up from
    # 1 to 2 threads 1.84 -> 1.95; the C loop's 1.98 and 2.06).  All of it, one thread, least CPU
    # time of 3 batches, old and new in turn, 3 rounds: the rocket 391-393 -> 350-372 ns a step,
    # the suspension 150-192 -> 141-167.
    ostats = _stack(3, _NO)
    y = W[0]
    f0 = W[1]
    f1 = W[2]
    y1 = W[3]
    yp = W[4]
    fp = W[5]
    err = W[6]
    yt = W[8]
    g0 = G[0]
    g1 = G[1]
    gt = G[2]
    for j in range(N):
        y[j] = y0[j]
    t = t0

    # one-off evaluations go through the (separately compiled) entry points: the model's code is
    # inlined only where it runs every step (compile time)
    deriv_at(t, y, p, tab, f0)
    events_at(t, y, p, tab, g0)
    keep_out = store and ys.shape[1] >= N + N_OUT  # noqa: F821  (ys may carry the outputs after the state)
    want_out = keep_out or not store  # a run storing the states only does not evaluate OUTPUTS
    if want_out:
        outputs_at(t, y, p, tab, o)
    for j in range(N_OUT):  # noqa: F821
        ostats[0, j] = o[j] if want_out else np.nan
        ostats[1, j] = o[j] if want_out else np.nan
        ostats[2, j] = 0.0 if want_out else np.nan
    for r in range(4):
        for j in range(N):
            hist[r, j] = f0[j]
    n_stored = 0
    if store:
        ts[0] = t
        for j in range(N):
            ys[0, j] = y[j]
        if keep_out:
            for j in range(N_OUT):  # noqa: F821
                ys[0, N + j] = o[j]
        n_stored = 1
    n_ev = 0
    lost = False
    n_steps = 0
    status = ST_DONE
    adaptive = kind == 0 and rtol > 0.0
    fsal = kind == 0 and _fsal(A, b, c)  # the tableau's last stage is the next step's first
    bidiag = kind == 0 and _bidiagonal(A)
    hh = h
    span = t1 - t0
    en = 1.0
    if adaptive and not h > 0.0 and t1 > t:  # no first step given: choose one (none for a run of no length)
        hh = _first_step(t, y, f0, t1, p, tab, rtol, atol, hmax, y1, f1)
    elif not adaptive and not h > 0.0:
        status = ST_UNDERFLOW  # a fixed step must be > 0 (simulate checks it; so does this)
        t1 = t
    while True:
        remaining = t1 - t
        if remaining <= 1e-12 * max(1.0, abs(t1)):
            break
        if adaptive:
            hh = min(hh, hmax, remaining)
        else:
            # fixed step: the last step may be shortened to land on t1
            hh = h if remaining > h * (1.0 + 1e-9) else remaining
        # ---- one step ---------------------------------------------------
        erk = kind == 0 or (kind == 3 and start == 1 and n_steps < 3)  # ABM4's RK4 start
        if erk and kind != 0:
            # (the constants borrowed: typed as A, b, c, berr are, _step is compiled once)
            _step(t, y, f0, hist, hh, p, tab, 0, _borrow(_RK4_A), _borrow(_RK4_B), _borrow(_RK4_C), _borrow(_RK4_E),
                  K, yp, fp, y1, f1, err, False, True, o, want_out)
        else:
            _step(t, y, f0, hist, hh, p, tab, kind, A, b, c, berr, K, yp, fp, y1, f1, err, fsal, bidiag,
                  o, want_out)
        if adaptive:
            en = 0.0
            for j in range(N):
                sc = atol + rtol * max(abs(y[j]), abs(y1[j]))
                en += (err[j] / sc) ** 2
            en = np.sqrt(en / N)
            if not np.isfinite(en):
                en = 1e10
            if en > 1.0:
                hh = hh * max(0.2, 0.9 * en ** (-0.2))
                if hh < 1e-14 * max(1.0, abs(span)):
                    status = ST_UNDERFLOW
                    break
                continue
        t_new = t + hh
        n_steps += 1
        if not _all_finite(y1) or not _all_finite(f1):
            status = ST_NONFINITE
            break
        # ---- events inside the step ---------------------------------------
        EVENTS(t_new, y1, p, tab, g1)  # noqa: F821
        t_stop = t_new
        stop = False
        # which events crossed, first, in a loop short enough for LLVM to unroll (the one below, with
        # the location and the log inline, stayed a loop that read its arrays again every event, at
        # every step); most steps cross nothing and skip the loop below
        crossed = False
        for k in range(N_EV):  # noqa: F821
            crossed = crossed | _crossed(g0[k], g1[k], ev_dir[k])
        if crossed:
            for k in range(N_EV):  # noqa: F821
                if _crossed(g0[k], g1[k], ev_dir[k]):
                    te = _locate(k, t, y, f0, g0[k], t_new, y1, f1, g1[k], p, tab, yt, gt)
                    if ev_term[k] and te <= t_stop:
                        t_stop = te
                        stop = True
                    if first_only and _logged(ev_k, n_ev, k):
                        pass
                    elif n_ev < ev_t.size:
                        ev_t[n_ev] = te
                        ev_k[n_ev] = k
                        _hermite(t, y, f0, t_new, y1, f1, te, yt)
                        for j in range(N):
                            ev_y[n_ev, j] = yt[j]
                        n_ev += 1
                    else:
                        lost = True
        if stop:
            # keep only events up to the terminal one, end on its state
            kept = 0
            for e in range(n_ev):
                if ev_t[e] <= t_stop:
                    ev_t[kept] = ev_t[e]
                    ev_k[kept] = ev_k[e]
                    for j in range(N):
                        ev_y[kept, j] = ev_y[e, j]
                    kept += 1
            n_ev = kept
            _hermite(t, y, f0, t_new, y1, f1, t_stop, yt)
            for j in range(N):
                y1[j] = yt[j]
            deriv_at(t_stop, y1, p, tab, f1)
            t_new = t_stop
            status = ST_EVENT
        # ---- output statistics --------------------------------------------
        if want_out:
            # the step computed the outputs at y1 with f1 (one evaluation of the model's forces for
            # both, when it has DERIV_OUTPUTS); a terminal event has moved y1 since
            if stop:
                outputs_at(t_new, y1, p, tab, o)
            for j in range(N_OUT):  # noqa: F821
                if o[j] > ostats[0, j]:
                    ostats[0, j] = o[j]
                if o[j] < ostats[1, j]:
                    ostats[1, j] = o[j]
                ostats[2, j] += o[j] * o[j] * (t_new - t)
        # ---- accept -------------------------------------------------------
        if kind == 3:
            for r in range(3, 0, -1):
                for j in range(N):
                    hist[r, j] = hist[r - 1, j]
            for j in range(N):
                hist[0, j] = f1[j]
        for j in range(N):
            y[j] = y1[j]
            f0[j] = f1[j]
        for k in range(N_EV):  # noqa: F821
            g0[k] = g1[k]
        t = t_new
        if store:
            if n_stored >= ts.size:
                status = ST_FULL
                break
            ts[n_stored] = t
            for j in range(N):
                ys[n_stored, j] = y[j]
            if keep_out:
                for j in range(N_OUT):  # noqa: F821
                    ys[n_stored, N + j] = o[j]  # OUTPUTS at this accepted state, computed above
            n_stored += 1
        if adaptive:
            en = max(en, 1e-10)
            # the growth is capped at 5x, which 0.9 * en ** -0.2 exceeds (> 5.6) for any en < 1e-4:
            # then no power to compute (a smooth run: the lander's 5-step run, A/B: 4.26 -> 4.10 us)
            hh = hh * (5.0 if en < 1e-4 else min(5.0, 0.9 * en ** (-0.2)))
        if status == ST_EVENT:
            break
    if not store:
        ts[0] = t
        for j in range(N):
            ys[0, j] = y[j]
    for r in range(3):
        for j in range(N_OUT):  # noqa: F821
            ostats_out[r, j] = ostats[r, j]
    return status, n_stored, ev_t.size + 1 if lost else n_ev, t, n_steps


@njit(cache=True)
def step_once(t, y, h, p, tab, kind, A, b, c, berr, y1):
    """One fixed step from (t, y); the real-time shell's building block (kinds 0-2; others: 2)."""
    f0 = np.empty(N)
    f1 = np.empty(N)
    yp = np.empty(N)
    fp = np.empty(N)
    err = np.empty(N)
    K = np.empty((max(b.size, 1), N))
    hist = np.empty((4, N))
    _f(t, y, p, tab, f0)
    _step(t, y, f0, hist, h, p, tab, kind if kind < 3 else 2, A, b, c, berr, K, yp, fp, y1, f1, err,
          kind == 0 and _fsal(A, b, c), kind == 0 and _bidiagonal(A), err, False)  # (no outputs: err unused as o)


@njit(cache=True)
def events_at(t, y, p, tab, g):
    EVENTS(t, y, p, tab, g)  # noqa: F821


@njit(cache=True)
def outputs_at(t, y, p, tab, o):
    OUTPUTS(t, y, p, tab, o)  # noqa: F821


@njit(cache=True)
def deriv_at(t, y, p, tab, dy):
    _f(t, y, p, tab, dy)


@intrinsic
def _claim(typingctx, counter, n):
    """Atomically add n to counter[0] and return its value before: the first of the n runs a
    worker of :func:`batch` takes (each value is returned to one worker only)."""
    if not (isinstance(counter, types.Array) and counter.dtype == types.int64 and isinstance(n, types.Integer)):
        return None

    def codegen(context, builder, sig, args):
        arr = context.make_array(sig.args[0])(context, builder, args[0])
        add = context.cast(builder, args[1], sig.args[1], types.int64)
        return builder.atomic_rmw("add", arr.data, add, "monotonic")

    return types.int64(counter, n), codegen


@njit(cache=True, parallel=True)
def batch(Y0, t0, t1, h, P, tabs, tab_idx, kind, start, A, b, c, berr, rtol, atol, hmax,
          ev_dir, ev_term, status, t_end, y_end, ev_first_t, ev_first_y, ostats, n_steps, workers, chunk):
    """Run many parameter sets (rows of P, initial states rows of Y0), in parallel.

    Run r reads the table tabs[tab_idx[r]] (the distinct tables of the batch, stacked: one for
    runs that share theirs, one a run when a parameter changes the table, e.g. a rocket's dry mass).

    Summaries only: final state, first occurrence of each event (time and
    state, NaN if none), output statistics.

    Scheduling: ``workers`` loop iterations (one a thread), each taking the next ``chunk`` runs
    not yet taken until none is left (a shared counter, added to atomically).  numba's prange
    hands each thread one fixed block of the iterations whatever its chunk size (omp and workqueue
    layers alike, measured): a prange over the runs themselves left a thread idle for as long as
    the other was slowed, by other work or by longer runs, as a dynamic schedule does not.
    """
    n_runs = P.shape[0]
    cap = 4 * max(N_EV, 1) + 4  # noqa: F821
    taken = np.zeros(1, np.int64)
    chunk = max(chunk, 1)  # (0 would claim nothing, for ever; no worker would run nothing)
    for w in prange(max(workers, 1)):
        ts = np.empty(1)
        ys = np.empty((1, N))
        ev_t = np.empty(cap)
        ev_y = np.empty((cap, N))
        ev_k = np.empty(cap, np.int64)
        while True:
            r0 = _claim(taken, chunk)
            if r0 >= n_runs:
                break
            for r in range(r0, min(r0 + chunk, n_runs)):
                st, _, n_ev, te, ns = drive(Y0[r], t0, t1, h, P[r], tabs[tab_idx[r]], kind, start, A, b, c, berr,
                                            rtol, atol, hmax, ev_dir, ev_term, False, ts, ys,
                                            ev_t, ev_y, ev_k, ostats[r], True)
                status[r] = st
                t_end[r] = te
                n_steps[r] = ns
                for j in range(N):
                    y_end[r, j] = ys[0, j]
                for k in range(ev_first_t.shape[1]):  # (all: a model without events has one column all the same)
                    ev_first_t[r, k] = np.nan
                    for j in range(N):
                        ev_first_y[r, k, j] = np.nan
                for e in range(min(n_ev, cap) - 1, -1, -1):  # (first_only: at most N_EV entries, cap >= N_EV)
                    k = ev_k[e]
                    ev_first_t[r, k] = ev_t[e]
                    for j in range(N):
                        ev_first_y[r, k, j] = ev_y[e, j]
