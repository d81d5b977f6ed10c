/* BENCHMARK-ONLY C reference loops (not part of motionsim: the physics lives once, in
 * src/motionsim/models/NAME.py).  These files re-state a model's equations in C only to
 * measure how close the compiled numba batch gets to hand-written C.  Each model header
 * (models/<name>.h) defines N_POS, N_VEL, N_EV, N_OUT, EV_DIR[], EV_TERM[] and the inline
 * functions deriv/events/outputs with the same arguments as the Python model; the driver
 * (scalar.c or simd.c) supplies the integrators and event location of core/kernel_step.py and core/kernel_drive.py.
 */
#ifndef MS_COMMON_H
#define MS_COMMON_H
#include <math.h>
#include <stdint.h>

typedef struct { const double *d; int nr, nc; } Tab;

#define TAB(T, r, c) ((T)->d[(r) * (T)->nc + (c)])

/* index of the last row with x0 <= x (numpy searchsorted(side="right") - 1), for x0[0] < x < x0[n-1].
 * The SIMD build counts instead of bisecting: a fixed trip count, no data-dependent loop across lanes. */
static inline int seg(const Tab *T, double x) {
#if defined(MS_SIMD) && defined(TAB_ROWS)
    int c = 0;  /* TAB_ROWS: the table's row count, fixed at compile time so the loop unrolls */
    for (int r = 1; r < TAB_ROWS; r++) c += TAB(T, r, 0) <= x;
    return c;
#elif defined(MS_SIMD)
    int c = 0;
    for (int r = 1; r < T->nr; r++) c += TAB(T, r, 0) <= x;
    return c;
#else
    int lo = 0, hi = T->nr;
    while (lo < hi) { int mid = (lo + hi) >> 1; if (TAB(T, mid, 0) <= x) lo = mid + 1; else hi = mid; }
    return lo - 1;
#endif
}

/* core/tables.py lookup: linear interpolation of column col at x; hold or extrapolate past the ends */
static inline double lookup(const Tab *T, int col, double x, int extrapolate) {
    int n = T->nr, i;
    if (x <= TAB(T, 0, 0)) {
        if (!extrapolate) return TAB(T, 0, col);
        i = 0;
    } else if (x >= TAB(T, n - 1, 0)) {
        if (!extrapolate) return TAB(T, n - 1, col);
        i = n - 2;
    } else {
        i = seg(T, x);
    }
    double x0 = TAB(T, i, 0), x1 = TAB(T, i + 1, 0);
    return TAB(T, i, col) + (TAB(T, i + 1, col) - TAB(T, i, col)) * (x - x0) / (x1 - x0);
}

static inline double slope(const Tab *T, int col, double x) {
    int n = T->nr;
    if (x < TAB(T, 0, 0) || x >= TAB(T, n - 1, 0)) return 0.0;
    int i = seg(T, x);
    return (TAB(T, i + 1, col) - TAB(T, i, col)) / (TAB(T, i + 1, 0) - TAB(T, i, 0));
}
#endif
