/* BENCHMARK-ONLY: src/motionsim/models/suspension/single.py (part 2's single-spring car) restated in C to
 * measure motionsim's compiled batch against hand-written C.  Not used by motionsim. */
#include "../common.h"
#define N_POS 1
#define N_VEL 1
#define N_EV 0
#define N_OUT 7
static const int EV_DIR[1] = {0};
static const int EV_TERM[1] = {0};
enum { M, K, C, G, U, X0, DT, DIFF, ZSTAT };

static inline void road_input(double t, const double *p, const Tab *T, double *zr, double *vr) {
    double x = p[X0] + p[U] * t;
    *zr = lookup(T, 1, x, 0);
    if (p[DIFF] > 0.0) {
        double prev = t < 0.5 * p[DT] ? 0.0 : lookup(T, 1, x - p[U] * p[DT], 0);
        *vr = (*zr - prev) / p[DT];
    } else {
        *vr = slope(T, 1, x) * p[U];
    }
}

static inline void accel(const double *y, const double *p, double zr, double vr, double *a) {
    double f1 = (y[0] - zr) * (-p[K]) / p[M];
    double f2 = (y[1] - vr) * (-p[C]) / p[M];
    a[0] = f1 + f2 - p[G];
}

static inline void events(double t, const double *y, const double *p, const Tab *T, double *g) { g[0] = 1.0; }

static inline void deriv(double t, const double *y, const double *p, const Tab *T, double *a) {
    double zr, vr;
    road_input(t, p, T, &zr, &vr);
    accel(y, p, zr, vr, a);
}

static inline void outputs_of(double t, const double *y, const double *p, double zr, double vr, double *o) {
    double force = p[K] * (zr - y[0]) + p[C] * (vr - y[1]);
    o[0] = force / p[M] - p[G];
    o[1] = zr;
    o[2] = vr;
    o[3] = (y[0] - zr) - p[ZSTAT];
    o[4] = force;
    o[5] = force - p[M] * p[G];
    o[6] = p[X0] + p[U] * t;
}

static inline void outputs(double t, const double *y, const double *p, const Tab *T, double *o) {
    double zr, vr;
    road_input(t, p, T, &zr, &vr);
    outputs_of(t, y, p, zr, vr, o);
}

/* deriv and outputs at one state, the road looked at once (the model's deriv_outputs) */
#define HAS_DERIV_OUTPUTS 1
static inline void deriv_outputs(double t, const double *y, const double *p, const Tab *T, double *a, double *o) {
    double zr, vr;
    road_input(t, p, T, &zr, &vr);
    accel(y, p, zr, vr, a);
    outputs_of(t, y, p, zr, vr, o);
}
