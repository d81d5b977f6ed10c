/* BENCHMARK-ONLY: the fixed-step integrators, Hermite interpolation and Illinois event location
 * of src/motionsim/core/kernel_step.py and core/kernel_drive.py, restated in C (same operation order). */
#ifndef MS_STEPPERS_H
#define MS_STEPPERS_H
#include MODEL_H
#define N (N_POS + N_VEL)
#ifndef N_EV_ALLOC
#define N_EV_ALLOC (N_EV > 0 ? N_EV : 1)
#define N_OUT_ALLOC (N_OUT > 0 ? N_OUT : 1)
#endif

/* macros, not an enum: simd.c selects the method with #if (the preprocessor does not see enums) */
#define M_EULER 0
#define M_SIE 1
#define M_HEUN 2
#define M_PC2 3
#define M_RK4 4
#define M_ABM4 5
#define M_ABM4RK 6

static inline void fullf(double t, const double *y, const double *p, const Tab *T, double *dy) {
    double a[N_VEL];  /* not deriv(..., dy + N_POS): gcc's omp simd lowering mishandles that offset */
    deriv(t, y, p, T, a);
    for (int i = 0; i < N_VEL; i++) dy[N_POS + i] = a[i];
    for (int i = 0; i < N_POS; i++) dy[i] = y[N_POS + i];
}

/* fullf and the outputs at the same state: the model's deriv_outputs (its forces computed once for
 * both) when it defines HAS_DERIV_OUTPUTS, as the driver's _f_out does (core/kernel_step.py) */
static inline void fullf_out(double t, const double *y, const double *p, const Tab *T, double *dy, double *o) {
#ifdef HAS_DERIV_OUTPUTS
    double a[N_VEL];
    deriv_outputs(t, y, p, T, a, o);
    for (int i = 0; i < N_VEL; i++) dy[N_POS + i] = a[i];
    for (int i = 0; i < N_POS; i++) dy[i] = y[N_POS + i];
#else
    fullf(t, y, p, T, dy);
    outputs(t, y, p, T, o);
#endif
}

/* a step's last evaluation, f1 = f(t + h, y1), with the outputs there when o is not NULL */
static inline void fullf_last(double t, const double *y, const double *p, const Tab *T, double *dy, double *o) {
    if (o) fullf_out(t, y, p, T, dy, o); else fullf(t, y, p, T, dy);
}

static inline void st_euler(double t, const double *y, const double *f0, double h, const double *p, const Tab *T,
                            double *y1, double *f1, double *o) {
    for (int j = 0; j < N; j++) y1[j] = y[j] + h * (0.0 + 1.0 * f0[j]);
    fullf_last(t + h, y1, p, T, f1, o);
}

static inline void st_sie(double t, const double *y, const double *f0, double h, const double *p, const Tab *T,
                          double *y1, double *f1, double *o) {
    for (int i = 0; i < N_VEL; i++) y1[N_POS + i] = y[N_POS + i] + h * f0[N_POS + i];
    for (int i = 0; i < N_POS; i++) y1[i] = y[i] + h * y1[N_POS + i];
    fullf_last(t + h, y1, p, T, f1, o);
}

static inline void st_heun(double t, const double *y, const double *f0, double h, const double *p, const Tab *T,
                           double *y1, double *f1, double *o) {
    double yp[N], k1[N];
    for (int j = 0; j < N; j++) yp[j] = y[j] + h * (0.0 + 1.0 * f0[j]);
    fullf(t + h, yp, p, T, k1);
    for (int j = 0; j < N; j++) y1[j] = y[j] + h * ((0.0 + 0.5 * f0[j]) + 0.5 * k1[j]);
    fullf_last(t + h, y1, p, T, f1, o);
}

static inline void st_pc2(double t, const double *y, const double *f0, double h, const double *p, const Tab *T,
                          double *y1, double *f1, double *o) {
    double yp[N], fp[N];
    for (int j = 0; j < N; j++) yp[j] = y[j] + h * f0[j];
    fullf(t + h, yp, p, T, fp);
    for (int i = 0; i < N_VEL; i++) { int k = N_POS + i; y1[k] = y[k] + 0.5 * h * (f0[k] + fp[k]); }
    for (int i = 0; i < N_POS; i++) y1[i] = y[i] + 0.5 * h * (y[N_POS + i] + y1[N_POS + i]);
    fullf_last(t + h, y1, p, T, f1, o);
}

static inline void st_rk4(double t, const double *y, const double *f0, double h, const double *p, const Tab *T,
                          double *y1, double *f1, double *o) {
    double k2[N], k3[N], k4[N], yt[N];
    for (int j = 0; j < N; j++) yt[j] = y[j] + h * (0.0 + 0.5 * f0[j]);
    fullf(t + 0.5 * h, yt, p, T, k2);
    for (int j = 0; j < N; j++) yt[j] = y[j] + h * (0.0 * f0[j] + 0.5 * k2[j]);
    fullf(t + 0.5 * h, yt, p, T, k3);
    for (int j = 0; j < N; j++) yt[j] = y[j] + h * (0.0 * f0[j] + 0.0 * k2[j] + 1.0 * k3[j]);
    fullf(t + h, yt, p, T, k4);
    for (int j = 0; j < N; j++)
        y1[j] = y[j] + h * ((((0.0 + (1.0 / 6.0) * f0[j]) + (1.0 / 3.0) * k2[j]) + (1.0 / 3.0) * k3[j]) + (1.0 / 6.0) * k4[j]);
    fullf_last(t + h, y1, p, T, f1, o);
}

/* hist[r*N + j]: r = 0 newest */
static inline void st_abm4(double t, const double *y, const double *hist, double h, const double *p, const Tab *T,
                           double *y1, double *f1, double *o) {
    double yp[N], fp[N];
    for (int j = 0; j < N; j++)
        yp[j] = y[j] + h / 24.0 * (55.0 * hist[j] - 59.0 * hist[N + j] + 37.0 * hist[2 * N + j] - 9.0 * hist[3 * N + j]);
    fullf(t + h, yp, p, T, fp);
    for (int i = 0; i < N_VEL; i++) {
        int k = N_POS + i;
        y1[k] = y[k] + h / 24.0 * (9.0 * fp[k] + 19.0 * hist[k] - 5.0 * hist[N + k] + hist[2 * N + k]);
    }
    for (int i = 0; i < N_POS; i++) {
        int k = N_POS + i;
        y1[i] = y[i] + h / 24.0 * (9.0 * y1[k] + 19.0 * hist[i] - 5.0 * hist[N + i] + hist[2 * N + i]);
    }
    fullf_last(t + h, y1, p, T, f1, o);
}

static inline void hermite(double t0, const double *y0, const double *f0, double t1, const double *y1,
                           const double *f1, double t, double *out) {
    double h = t1 - t0, s = (t - t0) / h;
    double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    for (int j = 0; j < N; j++) out[j] = h00 * y0[j] + h10 * h * f0[j] + h01 * y1[j] + h11 * h * f1[j];
}

static double locate(int k, double t0, const double *y0, const double *f0, double g0k, double t1, const double *y1,
                     const double *f1, double g1k, const double *p, const Tab *T) {
    double a = t0, b = t1, ga = g0k, gb = g1k, tm = t1, yt[N], gt[N_EV_ALLOC];
    int side = 0;
    for (int it = 0; it < 100; it++) {
        tm = (gb == ga) ? 0.5 * (a + b) : (a * gb - b * ga) / (gb - ga);
        if (tm <= a || tm >= b) tm = 0.5 * (a + b);
        hermite(t0, y0, f0, t1, y1, f1, tm, yt);
        events(tm, yt, p, T, gt);
        double gm = gt[k];
        if (gm == 0.0 || (b - a) < 1e-14 * (1.0 + fabs(t1))) break;
        if ((gm > 0) == (gb > 0)) { b = tm; gb = gm; if (side == 1) ga *= 0.5; side = 1; }
        else { a = tm; ga = gm; if (side == -1) gb *= 0.5; side = -1; }
    }
    return tm;
}

static inline int crossed(double g0, double g1, int dir) {
    if (dir > 0) return g0 < 0.0 && g1 >= 0.0;
    if (dir < 0) return g0 > 0.0 && g1 <= 0.0;
    return (g0 < 0.0 && g1 >= 0.0) || (g0 > 0.0 && g1 <= 0.0);
}

static inline int all_finite(const double *y) {
    for (int j = 0; j < N; j++) if (!isfinite(y[j]) || fabs(y[j]) > 1e100) return 0;
    return 1;
}
#endif
