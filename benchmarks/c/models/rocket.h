/* BENCHMARK-ONLY: src/motionsim/models/rocket/physics.py (deriv, events, outputs) restated in C to measure
 * motionsim's compiled batch against hand-written C.  Not used by motionsim. */
#include "../common.h"
#define N_POS 3
#define N_VEL 7
#define N_EV 8
#define N_OUT 9
static const int EV_DIR[N_EV] = {1, 1, -1, 1, 1, 1, 1, -1};
static const int EV_TERM[N_EV] = {0, 0, 0, 0, 0, 0, 0, 1};
enum { MODE, GRAV, WIND, ATM, RHO_C, SITE_ALT, CDA, CM_RHO, N_DEVICES, T_EJECT, T_BURN,
       ROD_LEN, ROD_EX, ROD_EZ, MASS_FROM_IMPULSE, M_LOADED, M_PROP, I_TOT, THRUST_SCALE, Z_GROUND,
       ZETA, Z0, GUST, GUST_T, DESIGN, A_REF, D_REF, DAMP_K, MACH_DM, CD_FIXED, T_LAST_ROW, BL_K, BL_CP,
       DEV0 };
/* recovery slots: 3 of 5 entries from DEV0 (kind, value, lag, CdA) */
enum { DEV_KIND, DEV_VALUE, DEV_LAG, DEV_CDA, DEV_FIELDS };
enum { K_NONE, K_TIME, K_APOGEE, K_ALTITUDE, K_AFTER };
#define LATCH_SURE 0.05
enum { C_THRUST = 1, C_IMPULSE = 2, C_MASS = 3, C_INERTIA = 4 };
enum { IX, IZ, ITH, IVX, IVZ, IQ, IROD, ILATCH };
#define PI_CLASSIC 3.14159

static inline double density(const double *p, double z) {
    if (p[ATM] < 0.5) return p[RHO_C];
    double h = p[SITE_ALT] + z, temp, pres;
    if (h < 11000.0) {
        temp = 288.15 - 0.0065 * h;
        if (temp < 1.0) temp = 1.0;
        pres = 101325.0 * pow(temp / 288.15, 5.255877);
    } else {
        temp = 216.65;
        pres = 22632.06 * exp(-9.80665 * (h - 11000.0) / (287.05287 * 216.65));
    }
    return pres / (287.05287 * temp);
}

static inline double impulse_delivered(const Tab *T, double t) {
    int n = T->nr;
    if (t <= TAB(T, 0, 0)) return 0.0;
    if (t >= TAB(T, n - 1, 0)) return TAB(T, n - 1, C_IMPULSE);
    int i = seg(T, t);
    double tau = t - TAB(T, i, 0), f0 = TAB(T, i, C_THRUST);
    double s = (TAB(T, i + 1, C_THRUST) - f0) / (TAB(T, i + 1, 0) - TAB(T, i, 0));
    return TAB(T, i, C_IMPULSE) + f0 * tau + 0.5 * s * tau * tau;
}

/* slot k's event function (rising through zero as it opens) and its latch's rate (physics.slot_open) */
static inline double slot_open(int k, double t, const double *y, const double *p, double g_first, double g_second,
                               double *rate) {
    int b = DEV0 + k * DEV_FIELDS;
    double kind = p[b + DEV_KIND], lag = p[b + DEV_LAG], trig;
    *rate = 0.0;
    if (kind == K_TIME) return t - p[b + DEV_VALUE] - lag;
    if (kind == K_NONE) return -1.0;
    int flying = y[IROD] >= p[ROD_LEN] || t > p[T_BURN];
    if (kind == K_APOGEE) trig = flying ? -y[IVZ] : -1.0;
    else if (kind == K_ALTITUDE) trig = flying ? fmin(p[b + DEV_VALUE] - (y[IZ] - p[Z_GROUND]), -y[IVZ]) : -1.0;
    else trig = p[b + DEV_VALUE] < 0.5 ? g_first : g_second;
    double d = y[ILATCH + k];
    if (d > LATCH_SURE) { *rate = 1.0; return d - lag; }
    *rate = (trig >= 0.0 || d > 0.0) ? 1.0 : 0.0;
    return fmin(trig, 0.0) + d - lag;
}

/* the open devices' drag area, the slots' event functions g[3] and latch rates r[3] */
static inline double recovery(double t, const double *y, const double *p, double *g, double *r) {
    g[0] = slot_open(0, t, y, p, -1.0, -1.0, &r[0]);
    g[1] = slot_open(1, t, y, p, g[0], -1.0, &r[1]);
    g[2] = slot_open(2, t, y, p, g[0], g[1], &r[2]);
    double cda = 0.0;
    for (int k = 0; k < 3; k++) if (g[k] >= 0.0) cda += p[DEV0 + k * DEV_FIELDS + DEV_CDA];
    return cda;
}

typedef struct { double ax, az, qdot, roddot, gama, v, thrust, m, drag, rho, rate[3]; } Forces;

static inline Forces forces(double t, const double *y, const double *p, const Tab *T) {
    Forces F;
    double z = y[IZ], th = y[ITH], vx = y[IVX], vz = y[IVZ];
    int classic = p[MODE] > 0.5;
    double thrust = lookup(T, C_THRUST, t, 0) * p[THRUST_SCALE];
    double m = p[MASS_FROM_IMPULSE] > 0.5 ? p[M_LOADED] - p[M_PROP] * impulse_delivered(T, t) / p[I_TOT]
                                          : lookup(T, C_MASS, t, 0);
    double inertia = lookup(T, C_INERTIA, t, 0);
    double rho = density(p, z);
    double ux = vx + p[WIND], uz = vz, v2 = ux * ux + uz * uz, v = sqrt(v2);
    int on_rod = y[IROD] < p[ROD_LEN];
    double gama;
    if (classic && on_rod) gama = th;
    else if (classic && ux != 0.0) { gama = atan(uz / ux); if (ux <= 0.0) gama += PI_CLASSIC; }
    else gama = v > 0.0 ? atan2(uz, ux) : th;
    double cda = p[CDA], gd[3];
    F.rate[0] = F.rate[1] = F.rate[2] = 0.0;
    if (p[N_DEVICES] > 0.0) cda += recovery(t, y, p, gd, F.rate);
    double drag = 0.5 * rho * cda * v2, cg, sg;
    if (classic || v == 0.0) { cg = cos(gama); sg = sin(gama); } else { cg = ux / v; sg = uz / v; }
    double fx = -drag * cg + thrust * cos(th), fz = -drag * sg + thrust * sin(th);
    double ax = fx / m, az = fz / m - p[GRAV], qdot;
    if (classic) {
        qdot = (on_rod || thrust == 0.0) ? 0.0 : p[CM_RHO] * rho * v2 * (th - gama) / inertia;
    } else if (on_rod) {
        qdot = 0.0;
    } else {
        double k = p[CM_RHO] * rho;
        qdot = k * v2 * sin(th - gama) / inertia;
        if (p[ZETA] > 0.0) qdot -= 2.0 * p[ZETA] * sqrt(fabs(k) / inertia) * v * y[IQ];
    }
    double roddot = 0.0;
    if (on_rod) {
        double ex = p[ROD_EX], ez = p[ROD_EZ];
        if (!classic) {
            double a_s = ax * ex + az * ez, v_s = vx * ex + vz * ez;
            if (y[IROD] <= 0.0 && v_s <= 0.0 && a_s < 0.0) a_s = 0.0;
            ax = a_s * ex; az = a_s * ez;
        }
        roddot = vx * ex + vz * ez;
    }
    F.ax = ax; F.az = az; F.qdot = qdot; F.roddot = roddot; F.gama = gama; F.v = v; F.thrust = thrust; F.m = m;
    F.drag = drag; F.rho = rho;
    return F;
}

static inline void deriv_of(const Forces *F, double *a) {
    a[0] = F->ax; a[1] = F->az; a[2] = F->qdot; a[3] = F->roddot;
    a[4] = F->rate[0]; a[5] = F->rate[1]; a[6] = F->rate[2];
}

static inline void deriv(double t, const double *y, const double *p, const Tab *T, double *a) {
    Forces F = forces(t, y, p, T);
    deriv_of(&F, a);
}

static inline void events(double t, const double *y, const double *p, const Tab *T, double *g) {
    g[0] = y[IX] * p[ROD_EX] + (y[IZ] - p[Z0]) * p[ROD_EZ] - p[ROD_LEN];
    g[1] = t - p[T_BURN];
    /* no apogee and no landing on the pad or the rod while the motor burns (physics.events) */
    int flying = y[IROD] >= p[ROD_LEN] || t > p[T_BURN];
    g[2] = flying ? y[IVZ] : 1.0;
    g[3] = t - p[T_EJECT];
    double r[3];
    if (p[N_DEVICES] > 0.0) recovery(t, y, p, &g[4], r);
    else g[4] = g[5] = g[6] = -1.0;
    g[7] = flying ? y[IZ] - p[Z_GROUND] : 1.0;
}

static inline void outputs_of(const double *y, const Forces *Fp, double *o) {
    Forces F = *Fp;
    double alpha = y[ITH] - F.gama;
    /* Python's % (floor modulo) */
    double m2 = 2.0 * M_PI, a = fmod(alpha + M_PI, m2);
    if (a != 0.0 && a < 0.0) a += m2;
    alpha = a - M_PI;
    o[0] = sqrt(y[IVX] * y[IVX] + y[IVZ] * y[IVZ]);
    o[1] = F.v;
    o[2] = sqrt(F.ax * F.ax + F.az * F.az);
    o[3] = alpha * 57.29577951308232;
    o[4] = F.gama * 57.29577951308232;
    o[5] = F.thrust; o[6] = F.m; o[7] = F.drag; o[8] = F.rho;
}

static inline void outputs(double t, const double *y, const double *p, const Tab *T, double *o) {
    Forces F = forces(t, y, p, T);
    outputs_of(y, &F, o);
}

/* deriv and outputs at one state, forces() computed once (the model's deriv_outputs) */
#define HAS_DERIV_OUTPUTS 1
static inline void deriv_outputs(double t, const double *y, const double *p, const Tab *T, double *a, double *o) {
    Forces F = forces(t, y, p, T);
    deriv_of(&F, a);
    outputs_of(y, &F, o);
}
