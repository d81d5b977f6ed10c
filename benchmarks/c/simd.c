/* BENCHMARK-ONLY "next target": runs blocked B at a time, state stored [var][lane] so that the
 * model's arithmetic (and sin/cos/exp through glibc's libmvec) vectorises across runs:
 * gcc -O3 -march=native -ffast-math -fopenmp.  The method is fixed at compile time (-DMETHOD).
 * Lanes step together; a lane that ends (event, non-finite) is frozen while the others go on.
 * Same physics header and step functions as scalar.c (the outputs taken with each step's last
 * evaluation, as there). */
#include <omp.h>
#include <string.h>
#define MS_SIMD 1
#include "common.h"
#include "steppers.h"
#include "io.h"
#ifndef B
#define B 8
#endif
#ifndef METHOD
#define METHOD M_RK4
#endif
#ifndef NP
#define NP 64
#endif

static inline void step(double t, const double *y, const double *f0, const double *hist, double h, const double *p,
                        const Tab *T, double *y1, double *f1, int n, double *o) {
#if METHOD == M_EULER
    st_euler(t, y, f0, h, p, T, y1, f1, o);
#elif METHOD == M_SIE
    st_sie(t, y, f0, h, p, T, y1, f1, o);
#elif METHOD == M_HEUN
    st_heun(t, y, f0, h, p, T, y1, f1, o);
#elif METHOD == M_PC2
    st_pc2(t, y, f0, h, p, T, y1, f1, o);
#elif METHOD == M_RK4
    st_rk4(t, y, f0, h, p, T, y1, f1, o);
#elif METHOD == M_ABM4RK
    if (n < 3) st_rk4(t, y, f0, h, p, T, y1, f1, o); else st_abm4(t, y, hist, h, p, T, y1, f1, o);
#else
    st_abm4(t, y, hist, h, p, T, y1, f1, o);
#endif
}

static void run_block(const Input *in, const Tab *T, int64_t r0, int nb, int64_t *status, double *t_end,
                      double *y_end, int64_t *nsteps) {
    double Y[N][B], F0[N][B], Y1[N][B], F1[N][B], H[4][N][B], P[NP][B];
    double G0[N_EV_ALLOC][B], G1[N_EV_ALLOC][B], O[N_OUT_ALLOC][B], OS[3][N_OUT_ALLOC][B], TE[B];
    int done[B], st[B], bad[B];
    int64_t ns[B];
    const int np = (int)in->n_p;
    for (int l = 0; l < B; l++) {
        int64_t r = r0 + (l < nb ? l : nb - 1);
        for (int k = 0; k < NP; k++) P[k][l] = k < np ? in->P[r * np + k] : 0.0;
        for (int j = 0; j < N; j++) Y[j][l] = in->Y0[r * N + j];
        done[l] = 0; st[l] = 0; ns[l] = 0;
    }
    double t = in->t0;
    #pragma omp simd
    for (int l = 0; l < B; l++) {
        double y[N], f[N], p[NP], g[N_EV_ALLOC], o[N_OUT_ALLOC];
        _Pragma("GCC unroll 64") for (int k = 0; k < NP; k++) p[k] = P[k][l];
        for (int j = 0; j < N; j++) y[j] = Y[j][l];
        fullf(t, y, p, T, f); events(t, y, p, T, g); outputs(t, y, p, T, o);
        for (int j = 0; j < N; j++) { F0[j][l] = f[j]; for (int r = 0; r < 4; r++) H[r][j][l] = f[j]; }
        for (int k = 0; k < N_EV; k++) G0[k][l] = g[k];
        for (int k = 0; k < N_OUT; k++) { OS[0][k][l] = o[k]; OS[1][k][l] = o[k]; OS[2][k][l] = 0.0; }
    }
    int n = 0, left = B;
    while (left > 0) {
        double rem = in->t1 - t;
        if (rem <= 1e-12 * fmax(1.0, fabs(in->t1))) break;
        double hh = rem > in->h * (1.0 + 1e-9) ? in->h : rem;
        double tn = t + hh;
        #pragma omp simd
        for (int l = 0; l < B; l++) {
            double y[N], f0[N], y1[N], f1[N], p[NP], hist[4 * N], g[N_EV_ALLOC], o[N_OUT_ALLOC];
            _Pragma("GCC unroll 64") for (int k = 0; k < NP; k++) p[k] = P[k][l];
            for (int j = 0; j < N; j++) { y[j] = Y[j][l]; f0[j] = F0[j][l]; }
#if METHOD == M_ABM4 || METHOD == M_ABM4RK
            for (int r = 0; r < 4; r++) for (int j = 0; j < N; j++) hist[r * N + j] = H[r][j][l];
#endif
            step(t, y, f0, hist, hh, p, T, y1, f1, n, o);  /* (the outputs at y1 with f1) */
            events(tn, y1, p, T, g);
            int ok = 1;
            for (int j = 0; j < N; j++) { Y1[j][l] = y1[j]; F1[j][l] = f1[j]; ok &= isfinite(y1[j]) && isfinite(f1[j]); }
            for (int k = 0; k < N_EV; k++) G1[k][l] = g[k];
            for (int k = 0; k < N_OUT; k++) O[k][l] = o[k];
            bad[l] = !ok;
        }
        n++;
        for (int l = 0; l < B; l++) {
            if (done[l]) continue;
            ns[l]++;
            if (bad[l]) { st[l] = 2; done[l] = 1; left--; TE[l] = t; continue; }
            double te_l = tn;
            int stop = 0;
            for (int k = 0; k < N_EV; k++) {
                if (crossed(G0[k][l], G1[k][l], EV_DIR[k])) {
                    double y[N], f0[N], y1[N], f1[N], p[NP];
                    for (int kk = 0; kk < NP; kk++) p[kk] = P[kk][l];
                    for (int j = 0; j < N; j++) { y[j] = Y[j][l]; f0[j] = F0[j][l]; y1[j] = Y1[j][l]; f1[j] = F1[j][l]; }
                    double te = locate(k, t, y, f0, G0[k][l], tn, y1, f1, G1[k][l], p, T);
                    if (EV_TERM[k] && te <= te_l) { te_l = te; stop = 1; }
                }
            }
            if (stop) {
                double y[N], f0[N], y1[N], f1[N], yt[N], p[NP], o[N_OUT_ALLOC];
                for (int kk = 0; kk < NP; kk++) p[kk] = P[kk][l];
                for (int j = 0; j < N; j++) { y[j] = Y[j][l]; f0[j] = F0[j][l]; y1[j] = Y1[j][l]; f1[j] = F1[j][l]; }
                hermite(t, y, f0, tn, y1, f1, te_l, yt);
                fullf(te_l, yt, p, T, f1);
                outputs(te_l, yt, p, T, o);
                for (int j = 0; j < N; j++) { Y1[j][l] = yt[j]; F1[j][l] = f1[j]; }
                for (int k = 0; k < N_OUT; k++) O[k][l] = o[k];
            }
            for (int k = 0; k < N_OUT; k++) {
                double o = O[k][l];
                if (o > OS[0][k][l]) OS[0][k][l] = o;
                if (o < OS[1][k][l]) OS[1][k][l] = o;
                OS[2][k][l] += o * o * (te_l - t);
            }
#if METHOD == M_ABM4 || METHOD == M_ABM4RK
            for (int r = 3; r > 0; r--) for (int j = 0; j < N; j++) H[r][j][l] = H[r - 1][j][l];
            for (int j = 0; j < N; j++) H[0][j][l] = F1[j][l];
#endif
            for (int j = 0; j < N; j++) { Y[j][l] = Y1[j][l]; F0[j][l] = F1[j][l]; }
            for (int k = 0; k < N_EV; k++) G0[k][l] = G1[k][l];
            if (stop) { st[l] = 1; done[l] = 1; left--; TE[l] = te_l; }
        }
        t = tn;
    }
    for (int l = 0; l < nb; l++) {
        status[r0 + l] = st[l]; t_end[r0 + l] = done[l] ? TE[l] : t; nsteps[r0 + l] = ns[l];
        for (int j = 0; j < N; j++) y_end[(r0 + l) * N + j] = Y[j][l];
    }
}

int main(int argc, char **argv) {
    if (argc < 3) { fprintf(stderr, "usage: %s input output [reps]\n", argv[0]); return 2; }
    Input in = read_input(argv[1]);
    if (in.n_p > NP) { fprintf(stderr, "n_p %ld > NP %d\n", (long)in.n_p, NP); return 3; }
    int reps = argc > 3 ? atoi(argv[3]) : 1;
    int64_t R = in.n_runs, nblk = (R + B - 1) / B;
    int64_t *status = malloc(R * 8), *steps = malloc(R * 8);
    double *t_end = malloc(R * 8), *y_end = malloc(R * N * 8);
    Tab T = {in.tab, (int)in.nr, (int)in.nc};
    if (in.method != METHOD) { fprintf(stderr, "compiled for method %d, input asks %ld\n", METHOD, (long)in.method); return 3; }
    double best = 1e300;
    for (int rep = 0; rep < reps; rep++) {
        double w0 = omp_get_wtime();
        #pragma omp parallel for schedule(dynamic, 8)
        for (int64_t b = 0; b < nblk; b++) {
            int64_t r0 = b * B;
            int nb = (int)(R - r0 < B ? R - r0 : B);
            run_block(&in, &T, r0, nb, status, t_end, y_end, steps);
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
