/* BENCHMARK-ONLY: src/motionsim/models/boat/physics.py (part 4's bottles in waves) restated in C to measure
 * motionsim's compiled batch against hand-written C.  Not used by motionsim. */
#include "../common.h"
#define N_POS 3
#define N_VEL 15   /* w, q, q_pitch, then the 12 radiation memory states (idle: the bottle model) */
#define N_EV 2
#define N_OUT 5
static const int EV_DIR[N_EV] = {-1, -1};
static const int EV_TERM[N_EV] = {0, 0};
enum { NB, NW, MASS, INERTIA_R, INERTIA_P, GRAV, TWO_PI, C_HEAVE, C_ROLL1, C_ROLL2, C_PITCH, PITCH_ON, COS_HEAD,
       SIN_HEAD };
enum { BX, BYL, BDRAFT, BKB };
enum { AMP, PER, LEN, PHASE };

static inline double surface(double t, double x, double yl, const double *p, const Tab *T) {
    int nb = (int)p[NB];
    double w = 0.0;
    for (int c = nb; c < nb + (int)p[NW]; c++) {
        double s = (x * p[COS_HEAD] + yl * p[SIN_HEAD]) / TAB(T, c, LEN);
        w += TAB(T, c, AMP) * sin(p[TWO_PI] * (t / TAB(T, c, PER) + s) + TAB(T, c, PHASE));
    }
    return w;
}

typedef struct { double f, gr, gp, dmin, dmax, nout; } BoatF;

static inline BoatF forces(double t, const double *y, const double *p, const Tab *T) {
    double z = y[0], r = y[1], pa = y[2], f = 0.0, gr = 0.0, gp = 0.0, dmin = 1e300, dmax = -1e300, nout = 0.0;
    double sr = sin(r), sp = sin(pa);
    for (int i = 0; i < (int)p[NB]; i++) {
        double x = TAB(T, i, BX), yl = TAB(T, i, BYL);
        double d = (((TAB(T, i, BDRAFT) - z) - sr * x) - sp * yl) + surface(t, x, yl, p, T);
        if (d < dmin) dmin = d;
        if (d > dmax) dmax = d;
        double fi;
        if (d > 0.0) fi = TAB(T, i, BKB) * d; else { fi = 0.0; nout += 1.0; }
        f = f + fi;
        gr = gr + x * fi;
        gp = gp + yl * fi;
    }
    BoatF F = {f, gr, gp, dmin, dmax, nout};
    return F;
}

static inline void accel(const double *y, const double *p, BoatF F, double *a) {
    double w = y[3], q = y[4], qp = y[5];
    a[0] = (F.f - p[C_HEAVE] * w) / p[MASS] - p[GRAV];
    a[1] = ((F.gr - p[C_ROLL1] * q) - p[C_ROLL2] * q * fabs(q)) / p[INERTIA_R];
    a[2] = p[PITCH_ON] > 0.0 ? (F.gp - p[C_PITCH] * qp) / p[INERTIA_P] : 0.0;
    for (int k = 3; k < N_VEL; k++) a[k] = 0.0;
}

static inline void deriv(double t, const double *y, const double *p, const Tab *T, double *a) {
    accel(y, p, forces(t, y, p, T), a);
}

static inline void events(double t, const double *y, const double *p, const Tab *T, double *g) {
    BoatF F = forces(t, y, p, T);
    g[0] = F.dmin;
    g[1] = F.dmax;
}

static inline void outputs_of(double t, const double *y, const double *p, const Tab *T, BoatF F, double *o) {
    o[0] = y[1] * 180.0 / M_PI;
    o[1] = y[2] * 180.0 / M_PI;
    o[2] = surface(t, 0.0, 0.0, p, T);
    o[3] = (F.f - p[C_HEAVE] * y[3]) / p[MASS] - p[GRAV];
    o[4] = F.nout;
}

static inline void outputs(double t, const double *y, const double *p, const Tab *T, double *o) {
    outputs_of(t, y, p, T, forces(t, y, p, T), o);
}

/* deriv and outputs at one state, forces() computed once (the model's deriv_outputs) */
#define HAS_DERIV_OUTPUTS 1
static inline void deriv_outputs(double t, const double *y, const double *p, const Tab *T, double *a, double *o) {
    BoatF F = forces(t, y, p, T);
    accel(y, p, F, a);
    outputs_of(t, y, p, T, F, o);
}
