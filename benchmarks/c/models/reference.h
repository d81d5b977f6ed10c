/* BENCHMARK-ONLY: src/motionsim/models/reference.py restated in C. */
#include "../common.h"
#define N_POS 1
#define N_VEL 1
#define N_EV 1
#define N_OUT 1
static const int EV_DIR[N_EV] = {-1};
static const int EV_TERM[N_EV] = {1};
enum { F, K, C, GROUND, USE_GROUND };

static inline void deriv(double t, const double *y, const double *p, const Tab *T, double *a) {
    a[0] = p[F] - p[K] * y[0] - p[C] * y[1];
}
static inline void events(double t, const double *y, const double *p, const Tab *T, double *g) {
    g[0] = p[USE_GROUND] > 0 ? y[0] - p[GROUND] : 1.0;
}
static inline void outputs(double t, const double *y, const double *p, const Tab *T, double *o) {
    o[0] = 0.5 * y[1] * y[1] + 0.5 * p[K] * y[0] * y[0];
}
