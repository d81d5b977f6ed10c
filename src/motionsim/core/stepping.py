"""The compiled driver's helpers that know no model: tests of a tableau's shape, of an event's
crossing, of a diverged state (compiled into each model's driver, see core/kernels.py)."""

from __future__ import annotations

from numba import njit


@njit(forceinline=True)
def fsal(A, b, c):
    """True if the tableau's last stage is evaluated at the step's result (c = 1, its row of A
    equal to b, and b's last weight 0): that stage is then f(t + h, y1), the next step's first."""
    s = b.size
    if s < 2 or b[s - 1] != 0.0 or c[s - 1] != 1.0:
        return False
    for m in range(s - 1):
        if A[s - 1, m] != b[m]:
            return False
    return True


@njit(forceinline=True)
def bidiagonal(A):
    """True if each stage of the tableau uses only the stage before it (A[i, m] = 0 for m < i - 1:
    Euler, Heun, the classic RK4): a stage's state is then y + h * (A[i, i-1] * K[i-1]), the same
    number as the full sum (its other terms are zeros), at a fraction of the work."""
    for i in range(A.shape[0]):
        for m in range(i - 1):
            if A[i, m] != 0.0:
                return False
    return True


@njit(forceinline=True)
def crossed(g0, g1, direction):
    """True if an event function went from g0 to g1 through zero in its direction (+1 rising,
    -1 falling, 0 either)."""
    if direction > 0:
        return g0 < 0.0 and g1 >= 0.0
    if direction < 0:
        return g0 > 0.0 and g1 <= 0.0
    return (g0 < 0.0 and g1 >= 0.0) or (g0 > 0.0 and g1 <= 0.0)


@njit(forceinline=True)
def logged(ev_k, n_ev, k):
    """True if event k is among the first n_ev entries of the log."""
    for e in range(n_ev):
        if ev_k[e] == k:
            return True
    return False


@njit(forceinline=True)
def all_finite(y):
    """False at NaN, inf or a magnitude past 1e100 (a run that has diverged)."""
    for j in range(y.size):
        if not abs(y[j]) <= 1e100:  # one comparison: false for NaN and inf too
            return False
    return True
