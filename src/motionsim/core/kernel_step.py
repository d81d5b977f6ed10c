"""The compiled driver, part 1 of 2: the model's derivative and one step of each kind of method.

A *template*: :mod:`motionsim.core.kernels` writes a module that binds one model's physics to
the names below and then appends this source and ``kernel_drive.py``'s, so that numba sees the
model's functions as module globals (which it can inline and cache on disk; functions passed as
arguments cannot be cached).  The physics is imported, never copied.

Names the binding provides:
    DERIV(t, y, p, tab, a)    fill a[:N_VEL] with dv/dt (forces / mass)
    EVENTS(t, y, p, tab, g)   fill g[:N_EV] with event functions (zero = event)
    OUTPUTS(t, y, p, tab, o)  fill o[:N_OUT] with derived outputs (speed, ...)
    DERIV_OUTPUTS(t, y, p, tab, a, o)   DERIV and OUTPUTS at one state, the model's forces
                              computed once (its ``deriv_outputs``), or None when it has none
    N_POS, N_VEL, N_EV, N_OUT integers
    FAST_RK4                  True: RK4 steps get a loop of their own (Model.fast_rk4)
How to add a method: core/methods.py.
"""

# DERIV, EVENTS, OUTPUTS, DERIV_OUTPUTS, N_POS, N_VEL, N_EV, N_OUT and FAST_RK4 are bound by core/kernels.py:
# ruff: noqa: F821

import numpy as np
from numba import njit

from motionsim.core.methods import KIND_CODES
from motionsim.core.status import Status

N = N_POS + N_VEL
_NE = max(N_EV, 1)  # (the event values' length: 1 for a model without events)
_NO = max(N_OUT, 1)  # (the outputs' length)

ST_DONE = int(Status.DONE)
ST_EVENT = int(Status.EVENT)
ST_NONFINITE = int(Status.NONFINITE)
ST_FULL = int(Status.FULL)
ST_UNDERFLOW = int(Status.UNDERFLOW)
ST_CANCELLED = int(Status.CANCELLED)

ERK = KIND_CODES["erk"]
SEMI_IMPLICIT_EULER = KIND_CODES["semi_implicit_euler"]
SEED_PC2 = KIND_CODES["seed_pc2"]
SEED_ABM4 = KIND_CODES["seed_abm4"]

#: RK4's tableau (ABM4's first steps): constants of the compiled code (numba freezes global arrays)
_RK4_A = np.array([[0.0, 0.0, 0.0, 0.0], [0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
_RK4_B = np.array([1 / 6, 1 / 3, 1 / 3, 1 / 6])
_RK4_C = np.array([0.0, 0.5, 0.5, 1.0])
_RK4_E = np.zeros(4)


@njit(forceinline=True)
def _f(t, y, p, tab, dy):
    """Full first-order derivative: dq/dt = v[:N_POS], dv/dt = DERIV."""
    DERIV(t, y, p, tab, dy[N_POS:])
    for i in range(N_POS):
        dy[i] = y[N_POS + i]


if DERIV_OUTPUTS is None:  # (the model has no deriv_outputs)

    @njit(forceinline=True)
    def _f_out(t, y, p, tab, dy, o, with_out):
        """_f, and when ``with_out`` the outputs at (t, y) in o."""
        _f(t, y, p, tab, dy)
        if with_out:
            OUTPUTS(t, y, p, tab, o)

else:

    @njit(forceinline=True)
    def _f_out(t, y, p, tab, dy, o, with_out):
        """_f, and when ``with_out`` the outputs at (t, y) in o, the model's forces computed once
        for both (its DERIV_OUTPUTS)."""
        if with_out:
            DERIV_OUTPUTS(t, y, p, tab, dy[N_POS:], o)
            for i in range(N_POS):
                dy[i] = y[N_POS + i]
        else:
            _f(t, y, p, tab, dy)


@njit(forceinline=True)
def _erk_stage(i, last, t, y, h, A, b, c, berr, K, yp, y1, err, bidiag):
    """Explicit Runge-Kutta: the state of stage i in yp (the last: the result y1 and the error
    estimate err = h * sum(berr * K)); returns the time to evaluate it at."""
    if last:
        for j in range(N):
            y1[j] = 0.0
            err[j] = 0.0
        for m in range(b.size):
            bm = b[m]
            em = berr[m]
            for j in range(N):
                y1[j] += bm * K[m, j]
                err[j] += em * K[m, j]
        for j in range(N):
            y1[j] = y[j] + h * y1[j]
            err[j] = h * err[j]
        return t + h
    if bidiag:
        a = A[i, i - 1]
        for j in range(N):
            yp[j] = y[j] + h * (a * K[i - 1, j])
    else:
        # the sums run over the stages outside and the state inside (N is a constant: that loop
        # is unrolled), each state's terms in the same order as a sum per state: the same numbers
        for j in range(N):
            yp[j] = 0.0
        for m in range(i):
            a = A[i, m]
            for j in range(N):
                yp[j] += a * K[m, j]
        for j in range(N):
            yp[j] = y[j] + h * yp[j]
    return t + c[i] * h


@njit(forceinline=True)
def _semi_implicit_euler_stage(y, f0, h, y1):
    """Semi-implicit Euler (listing 1): speeds first, then positions with the new speeds."""
    for m in range(N_VEL):
        y1[N_POS + m] = y[N_POS + m] + h * f0[N_POS + m]
    for m in range(N_POS):
        y1[m] = y[m] + h * y1[N_POS + m]


@njit(forceinline=True)
def _seed_pc2_stage(last, y, f0, h, yp, fp, y1):
    """The seed's predictor-corrector (listings 3/4): an Euler predictor in yp; then (last, with
    fp = f(t + h, yp)) speeds by the trapezoid rule, positions with the corrected speed."""
    if not last:
        for j in range(N):
            yp[j] = y[j] + h * f0[j]
        return
    for m in range(N_VEL):
        k = N_POS + m
        y1[k] = y[k] + 0.5 * h * (f0[k] + fp[k])
    for m in range(N_POS):
        y1[m] = y[m] + 0.5 * h * (y[N_POS + m] + y1[N_POS + m])


@njit(forceinline=True)
def _seed_abm4_stage(last, y, hist, h, yp, fp, y1):
    """The seed's ABM4 (listing 2; hist[0] = f_n ... hist[3] = f_{n-3}): the Adams-Bashforth
    predictor in yp; then (last) the Adams-Moulton corrector, positions with the corrected speed
    (listing 2 line 330)."""
    if not last:
        for j in range(N):
            yp[j] = y[j] + h / 24.0 * (55.0 * hist[0, j] - 59.0 * hist[1, j] + 37.0 * hist[2, j] - 9.0 * hist[3, j])
        return
    for m in range(N_VEL):
        k = N_POS + m
        y1[k] = y[k] + h / 24.0 * (9.0 * fp[k] + 19.0 * hist[0, k] - 5.0 * hist[1, k] + hist[2, k])
    for m in range(N_POS):
        k = N_POS + m
        y1[m] = y[m] + h / 24.0 * (9.0 * y1[k] + 19.0 * hist[0, m] - 5.0 * hist[1, m] + hist[2, m])


@njit(forceinline=True)
def _step(t, y, f0, hist, h, p, tab, kind, A, b, c, berr, K, yp, fp, y1, f1, err, is_fsal, bidiag, o, with_out):
    """One step of method ``kind`` from (t, y) with f0 = f(t, y): y1 and f1 = f(t + h, y1), and
    when ``with_out`` the outputs at (t + h, y1) in o, from the same evaluation as f1.

    Each evaluation builds its state with the method's stage function, and the model is evaluated
    at ONE place in the loop below: its code, inlined, is compiled once, not once per method and stage.
    """
    if FAST_RK4 and kind == ERK and bidiag and b.size == 4 and not is_fsal:
        # the classic RK4 (four stages, each from the one before) in a loop of fixed length that LLVM
        # unrolls: the same numbers as the general loop, faster for cheap physics.  The model's code
        # is compiled twice more for it, so a model asks for it (Model.fast_rk4).  (Here, not in a
        # function of its own: that would be compiled to machine code on its own, model and all.)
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
    if kind == ERK:
        for j in range(N):
            K[0, j] = f0[j]
    n_eval = b.size if kind == ERK else (1 if kind == SEMI_IMPLICIT_EULER else 2)
    for i in range(1, n_eval + 1):
        last = i == n_eval
        tt = t + h
        if kind == ERK:
            tt = _erk_stage(i, last, t, y, h, A, b, c, berr, K, yp, y1, err, bidiag)
        elif kind == SEMI_IMPLICIT_EULER:
            _semi_implicit_euler_stage(y, f0, h, y1)
        elif kind == SEED_PC2:
            _seed_pc2_stage(last, y, f0, h, yp, fp, y1)
        else:
            _seed_abm4_stage(last, y, hist, h, yp, fp, y1)
        if last and is_fsal:
            # first same as last (Dormand-Prince): the last stage was evaluated at y1 itself
            for j in range(N):
                f1[j] = K[b.size - 1, j]
        else:
            src = y1 if last else yp
            dst = f1 if last else (K[i] if kind == ERK else fp)
            # the outputs with the stage at y1: the last, or for "first same as last" the one before
            # it (its state is summed as y1 is, plus b's last weight, 0, times the last stage).
            # (A step the error control rejects has computed outputs that are not kept.)
            _f_out(tt, src, p, tab, dst, o, with_out and (last or (is_fsal and i == n_eval - 1)))


@njit(forceinline=True)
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


@njit(forceinline=True)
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
        EVENTS(tm, yt, p, tab, gt)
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
