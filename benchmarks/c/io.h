/* BENCHMARK-ONLY: input/output files shared with benchmarks/_c.py. */
#include <stdio.h>
#include <stdlib.h>
typedef struct { int64_t n_runs, n_p, n_state, nr, nc, method; double t0, t1, h; double *P, *Y0, *tab; } Input;

static void *xread(FILE *f, size_t n, size_t sz) {
    void *b = malloc(n * sz > 0 ? n * sz : 1);
    if (fread(b, sz, n, f) != n) { fprintf(stderr, "short input\n"); exit(3); }
    return b;
}
static Input read_input(const char *path) {
    Input in; FILE *f = fopen(path, "rb");
    if (!f) { perror(path); exit(3); }
    int64_t hd[6]; double tt[3];
    if (fread(hd, 8, 6, f) != 6 || fread(tt, 8, 3, f) != 3) { fprintf(stderr, "bad header\n"); exit(3); }
    in.n_runs = hd[0]; in.n_p = hd[1]; in.n_state = hd[2]; in.nr = hd[3]; in.nc = hd[4]; in.method = hd[5];
    in.t0 = tt[0]; in.t1 = tt[1]; in.h = tt[2];
    if (in.n_state != N) { fprintf(stderr, "state size %ld != %d\n", (long)in.n_state, N); exit(3); }
    in.P = xread(f, in.n_runs * in.n_p, 8); in.Y0 = xread(f, in.n_runs * N, 8); in.tab = xread(f, in.nr * in.nc, 8);
    fclose(f);
    return in;
}
static void write_output(const char *path, int64_t n, const int64_t *status, const double *t_end, const double *y_end,
                         const int64_t *steps) {
    FILE *f = fopen(path, "wb");
    fwrite(status, 8, n, f); fwrite(t_end, 8, n, f); fwrite(y_end, 8, n * N, f); fwrite(steps, 8, n, f);
    fclose(f);
}
