/* BENCHMARK-ONLY scalar C loop: one run per iteration, OpenMP over runs (gcc -O3 -fopenmp).
 * The same work per step as motionsim's compiled batch (core/kernel_drive.py `drive`/`batch`):
 * the integrator step, finite check, event functions with crossing test and location,
 * output statistics (max, min, time-weighted sum of squares), the outputs taken with the step's last
 * evaluation (the model's deriv_outputs, when its header has one; -DMS_UNSHARED: outputs() after the
 * step, as this loop did before the driver did so). */
#include <omp.h>
#include <string.h>
#include "common.h"
#include "steppers.h"
#include "io.h"

static void run_one(const double *y0, double t0, double t1, double h, const double *p, const Tab *T, int method,
                    int64_t *status, double *t_end, double *y_end, int64_t *nsteps, double *ostats) {
    double y[N], f0[N], y1[N], f1[N], hist[4 * N], yt[N];
    double g0[N_EV_ALLOC], g1[N_EV_ALLOC], o[N_OUT_ALLOC];
    memcpy(y, y0, sizeof y);
    double t = t0;
    fullf(t, y, p, T, f0);
    events(t, y, p, T, g0);
    outputs(t, y, p, T, o);
    for (int j = 0; j < N_OUT; j++) { ostats[j] = o[j]; ostats[N_OUT + j] = o[j]; ostats[2 * N_OUT + j] = 0.0; }
    for (int r = 0; r < 4; r++) for (int j = 0; j < N; j++) hist[r * N + j] = f0[j];
    int64_t n = 0; int st = 0;
#ifdef MS_UNSHARED
    double *os = NULL;  /* the loop before the driver took the outputs with f1: outputs() after the step */
#else
    double *os = o;     /* the outputs with the step's last evaluation, f1 (fullf_last) */
#endif
    for (;;) {
        double rem = t1 - t;
        if (rem <= 1e-12 * fmax(1.0, fabs(t1))) break;
        double hh = rem > h * (1.0 + 1e-9) ? h : rem;
        switch (method) {
        case M_EULER: st_euler(t, y, f0, hh, p, T, y1, f1, os); break;
        case M_SIE: st_sie(t, y, f0, hh, p, T, y1, f1, os); break;
        case M_HEUN: st_heun(t, y, f0, hh, p, T, y1, f1, os); break;
        case M_PC2: st_pc2(t, y, f0, hh, p, T, y1, f1, os); break;
        case M_RK4: st_rk4(t, y, f0, hh, p, T, y1, f1, os); break;
        case M_ABM4RK: if (n < 3) { st_rk4(t, y, f0, hh, p, T, y1, f1, os); break; } /* fall through */
        default: st_abm4(t, y, hist, hh, p, T, y1, f1, os); break;
        }
        double tn = t + hh;
        n++;
        if (!all_finite(y1) || !all_finite(f1)) { st = 2; break; }
        events(tn, y1, p, T, g1);
        double ts = tn; int stop = 0;
        for (int k = 0; k < N_EV; k++) {
            if (crossed(g0[k], g1[k], EV_DIR[k])) {
                double te = locate(k, t, y, f0, g0[k], tn, y1, f1, g1[k], p, T);
                if (EV_TERM[k] && te <= ts) { ts = te; stop = 1; }
            }
        }
        if (stop) {
            hermite(t, y, f0, tn, y1, f1, ts, yt);
            memcpy(y1, yt, sizeof yt);
            fullf(ts, y1, p, T, f1);
            tn = ts; st = 1;
        }
        if (stop || !os) outputs(tn, y1, p, T, o);  /* (a terminal event moved y1 from where the step took them) */
        for (int j = 0; j < N_OUT; j++) {
            if (o[j] > ostats[j]) ostats[j] = o[j];
            if (o[j] < ostats[N_OUT + j]) ostats[N_OUT + j] = o[j];
            ostats[2 * N_OUT + j] += o[j] * o[j] * (tn - t);
        }
        if (method == M_ABM4 || method == M_ABM4RK) {
            memmove(hist + N, hist, 3 * N * sizeof(double));
            memcpy(hist, f1, N * sizeof(double));
        }
        memcpy(y, y1, sizeof y); memcpy(f0, f1, sizeof f0);
        for (int k = 0; k < N_EV; k++) g0[k] = g1[k];
        t = tn;
        if (st == 1) break;
    }
    *status = st; *t_end = t; *nsteps = n;
    memcpy(y_end, y, sizeof y);
}

int main(int argc, char **argv) {
    if (argc < 3) { fprintf(stderr, "usage: %s input output [reps]\n", argv[0]); return 2; }
    Input in = read_input(argv[1]);
    int reps = argc > 3 ? atoi(argv[3]) : 1;
    int64_t R = in.n_runs;
    int64_t *status = malloc(R * 8), *steps = malloc(R * 8);
    double *t_end = malloc(R * 8), *y_end = malloc(R * N * 8);
    Tab T = {in.tab, (int)in.nr, (int)in.nc};
    double best = 1e300;
    for (int rep = 0; rep < reps; rep++) {
        double w0 = omp_get_wtime();
        #pragma omp parallel for schedule(dynamic, 64)
        for (int64_t r = 0; r < R; r++) {
            double ost[3 * N_OUT_ALLOC];
            run_one(in.Y0 + r * N, in.t0, in.t1, in.h, in.P + r * in.n_p, &T, (int)in.method,
                    status + r, t_end + r, y_end + r * N, steps + r, ost);
        }
        double w = omp_get_wtime() - w0;
        if (w < best) best = w;
    }
    long long tot = 0;
    for (int64_t r = 0; r < R; r++) tot += steps[r];
    printf("seconds=%.6f steps=%lld threads=%d\n", best, tot, omp_get_max_threads());
    write_output(argv[2], R, status, t_end, y_end, steps);
    return 0;
}
