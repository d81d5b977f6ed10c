"""Benchmark 1: batch throughput of motionsim's compiled batch vs hand-written C loops.

For each model: N runs (default 1e5) of the model's own method and step, timed side by side in
one process tree:
  * motionsim: ``core.batch.run_batch`` (numba, prange over runs, all threads);
  * C -O3 (BENCHMARK-ONLY, benchmarks/c/scalar.c + c/models/<model>.h): one run per OpenMP
    iteration, the same integrator, event location and output statistics, same thread count;
  * SIMD C (BENCHMARK-ONLY, benchmarks/c/simd.c): gcc -O3 -march=native -ffast-math, runs blocked
    8 at a time so the arithmetic and sin/cos vectorise: the next target.
Both take each step's outputs with its last evaluation of the model (the model's deriv_outputs: its
forces computed once for both); the interleaved slices also time the C loop without that
(-DMS_UNSHARED: outputs() after the step, as before).
Final states are compared (the C loop must be the same model and integrator).
numba and C are timed in turns: whole-batch repetitions (best of each side, and each repetition's
pair), then the same runs again in slices, numba and C alternating slice by slice (--chunks), which
cancels most of this machine's drift.

    PYTHONPATH=src python3 benchmarks/bench_batch.py [--runs 100000] [--reps 3] [--chunks 50] [--t1 SECONDS] [models...]
"""

from __future__ import annotations

import argparse
import dataclasses
import resource
import time

import numpy as np

from _harness import (C_DIR, METHOD_CODES, IdleMeter, agreement, best_of, build_c, contention_note, fmt, have_gcc, load,
                      numerics, perturbed_batch, run_c, table)

DEFAULT_MODELS = ["suspension", "rocket", "boat"]
#: runs per model when --runs is not given: 1e5 where the machine allows it in a few minutes (the
#: boat's 21 bottles x wave components cost ~3 us per step even in C: 1e5 boat runs take half an hour)
RUNS = {"suspension": 100_000, "rocket": 20_000, "boat": 2_000}


def bench_model(name, runs, reps, t1=None, chunks=0):
    import numba

    from motionsim.core.batch import run_batch

    mod = load(name)
    num = numerics(name, mod)
    method, dt = num["method"], num["dt"]
    note = ""
    if method not in METHOD_CODES:
        note = f"(program default {method} is adaptive: rk4 at dt {dt:g} used for all)"
        method = "rk4"
    P, Y0, pk = perturbed_batch(mod, runs)
    if t1 is not None:  # a shorter (or longer) run than the program's default, same model and step
        pk = dataclasses.replace(pk, t1=pk.t0 + t1)
    threads = numba.get_num_threads()
    run_batch(mod.MODEL, P[:64], Y0[:64], pk.tab, pk.t1, method=method, dt=dt, t0=pk.t0)  # compile / load
    have_c = have_gcc() and (C_DIR / "models" / f"{name}.h").exists()
    exe = build_c(name, "scalar", method, P.shape[1]) if have_c else None
    # the repetitions alternate numba and C (this machine's speed drifts over minutes: timing all of
    # one side and then all of the other measured the drift as much as the code); best of each
    # (and the machine's idle CPU share during each side's best repetition: threads that finish unevenly)
    # and the ratio of each pair of neighbouring repetitions (measured a minute apart at most: the
    # machine's drift cancels better there than between the two sides' best times), their median
    t_nb = t_c = float("inf")
    idle_nb = idle_c = None
    pairs = []
    for _ in range(reps):
        with IdleMeter() as m:
            t, out = best_of(lambda: run_batch(mod.MODEL, P, Y0, pk.tab, pk.t1, method=method, dt=dt, t0=pk.t0), 1)
        if t < t_nb:
            t_nb, idle_nb = t, m.share
        if have_c:
            t_n = t
            with IdleMeter() as m:
                t, st_c, oc = run_c(exe, P, Y0, pk.tab, pk.t0, pk.t1, dt, method, threads, 1)
            if t < t_c:
                t_c, idle_c = t, m.share
            pairs.append(t / t_n)
    steps = int(out["steps"].sum())
    row = {"model": name, "method": method, "dt": dt, "runs": runs, "steps/run": steps / runs,
           "nb_runs_s": runs / t_nb, "nb_steps_s": steps / t_nb, "threads": threads, "note": note,
           "idle_nb": idle_nb, "idle_c": idle_c, "pairs": pairs}
    if have_c:
        row.update(c_runs_s=runs / t_c, c_steps_s=st_c / t_c, ratio_c=t_c / t_nb, ratio_pairs=float(np.median(pairs)),
                   agree_c=agreement(oc["y_end"], out["y_end"]), same_steps=bool(np.array_equal(oc["steps"], out["steps"])))
        # slices of 1024 runs a thread at least: the C loop claims 64 runs at a time, and a slice's last claim
        # can leave a thread idle for up to 64 runs' time (2 threads, 2000-run slices: up to about 3 % of a
        # slice's wall time, an estimate; numba claims 8 runs or fewer)
        chunks = min(chunks, runs // (1024 * threads))
        if chunks > 1:
            # the same runs again in `chunks` slices, numba and C alternating slice by slice (which goes
            # first alternates too): this machine's speed drifts by 10-20 % over tens of seconds, so two
            # sides timed a minute apart (the repetitions above) can differ by that much with nothing
            # changed; a slice takes a second or two, and the drift mostly cancels in the totals.  C's time is
            # its loop's own (omp_get_wtime, as above: not the process start or the file I/O); numba's, the
            # run_batch call's (its output arrays' allocation included)
            # A third side, "c0": the C loop as it was before the driver took each step's outputs with
            # its last evaluation of the model (-DMS_UNSHARED: outputs() after the step, the model's
            # forces computed once more a step), for the figures measured against it before.
            exe0 = build_c(name, "scalar", method, P.shape[1], defines=("MS_UNSHARED",))
            tn, tc, tc0 = [], [], []
            sides = ("nb", "c", "c0")
            for k, sl in enumerate(np.array_split(np.arange(runs), chunks)):
                for side in sides[k % 3:] + sides[:k % 3]:  # each side first in turn
                    if side == "nb":
                        t0 = time.perf_counter()
                        run_batch(mod.MODEL, P[sl], Y0[sl], pk.tab, pk.t1, method=method, dt=dt, t0=pk.t0)
                        tn.append(time.perf_counter() - t0)
                    else:
                        (tc if side == "c" else tc0).append(
                            run_c(exe if side == "c" else exe0, P[sl], Y0[sl], pk.tab, pk.t0, pk.t1, dt, method,
                                  threads, 1)[0])
            q = np.array(tc) / np.array(tn)
            q0 = np.array(tc0) / np.array(tn)
            row.update(inter=sum(tc) / sum(tn), inter_q=np.quantile(q, [0.25, 0.5, 0.75]), inter_n=chunks,
                       inter_nb_runs_s=runs / sum(tn), inter_c_runs_s=runs / sum(tc),
                       inter0=sum(tc0) / sum(tn), inter0_q=np.quantile(q0, [0.25, 0.5, 0.75]),
                       inter_c0_runs_s=runs / sum(tc0))
        # one thread each, CPU time (getrusage): a ratio that other work on the machine does not skew
        m1 = max(64, min(runs, 2000 if name != "boat" else 200))
        cpu_nb = cpu_c = float("inf")
        for _ in range(max(reps, 3)):  # alternating too, least of each
            numba.set_num_threads(1)
            try:
                c0 = resource.getrusage(resource.RUSAGE_SELF).ru_utime
                run_batch(mod.MODEL, P[:m1], Y0[:m1], pk.tab, pk.t1, method=method, dt=dt, t0=pk.t0)
                cpu_nb = min(cpu_nb, resource.getrusage(resource.RUSAGE_SELF).ru_utime - c0)
            finally:
                numba.set_num_threads(threads)
            c0 = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
            run_c(exe, P[:m1], Y0[:m1], pk.tab, pk.t0, pk.t1, dt, method, 1, 1)
            cpu_c = min(cpu_c, resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - c0)
        row.update(cpu_ratio=cpu_c / cpu_nb, cpu_nb_step=cpu_nb / (m1 * steps / runs), cpu_c_step=cpu_c / (m1 * steps / runs))
        exe = build_c(name, "simd", method, P.shape[1], pk.tab.shape[0] if pk.tab.shape[0] <= 64 else None)
        t_s, st_s, os_ = run_c(exe, P, Y0, pk.tab, pk.t0, pk.t1, dt, method, threads, reps)
        row.update(simd_runs_s=runs / t_s, ratio_simd=t_nb / t_s, agree_simd=agreement(os_["y_end"], out["y_end"]))
    else:
        row["note"] += " (no gcc or no C header: C columns skipped)"
    return row


def _pct(x):
    return "-" if x is None else f"{100 * x:.1f}%"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="*")
    ap.add_argument("--runs", type=int, default=None, help="runs per model (default: RUNS in this file)")
    ap.add_argument("--reps", type=int, default=1, help="repetitions, numba and C alternating (best of each)")
    ap.add_argument("--chunks", type=int, default=50,
                    help="slices of the runs for the interleaved measurement (numba and C alternating slice by slice; "
                         "slices of 1024 runs a thread at least; 0 or 1: none)")
    ap.add_argument("--t1", type=float, default=None,
                    help="seconds of simulated time per run (default: the program's own run)")
    a = ap.parse_args(argv)
    from motionsim.sweep.engine import load_program  # noqa: F401

    names = a.models or DEFAULT_MODELS
    avail = []
    for n in names:
        try:
            load(n)
            avail.append(n)
        except Exception as exc:  # a model not merged yet
            print(f"{n}: skipped ({exc})")
    if not avail:
        avail = ["reference"]
        print("none of the models is in this tree yet: benchmarking the reference model")
    print(f"# batch throughput, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    rows = [bench_model(n, a.runs or RUNS.get(n, 100_000), a.reps, a.t1, a.chunks) for n in avail]
    table([[r["model"], r["method"], fmt(r["dt"]), fmt(r["runs"]), fmt(r["steps/run"], 4), fmt(r["nb_runs_s"]),
            fmt(r["nb_steps_s"]), fmt(r.get("c_runs_s")), fmt(r.get("c_steps_s")), fmt(r.get("ratio_c")),
            fmt(r.get("ratio_pairs")),
            fmt(r.get("simd_runs_s")), fmt(r.get("ratio_simd")), fmt(r.get("agree_c"), 2), fmt(r.get("agree_simd"), 2),
            fmt(r.get("cpu_nb_step", 0) * 1e9), fmt(r.get("cpu_c_step", 0) * 1e9), fmt(r.get("cpu_ratio")),
            _pct(r.get("idle_nb")), _pct(r.get("idle_c"))]
           for r in rows],
          ["model", "method", "dt", "runs", "steps/run", "numba runs/s", "numba steps/s", "C-O3 runs/s", "C steps/s",
           "numba/C-O3", "pairs", "SIMD-C runs/s", "SIMD/numba", "|dy| C", "|dy| SIMD", "1-thr CPU ns/step numba", "C",
           "numba/C (CPU)", "idle nb", "idle C"])
    th = rows[0]["threads"]
    print(f"threads: {th} (numba) = {th} (OpenMP).  numba/C-O3 = C time / numba time (>= 1.0: numba at least as fast),"
          " best of each side; pairs = the median of the same ratio over each repetition's numba and C runs, run one after"
          " the other;"
          " SIMD/numba = the gap to the blocked SIMD C loop (the next target).  |dy| = largest final-state difference"
          " relative to 1+|y| (same model and integrator: rounding only, or -ffast-math for SIMD).  gcc vectorises the"
          " blocked loop only partly (inner loops with run-time trip counts: table search, bottles, wave components)."
          "  1-thr CPU ... numba/C (CPU): one thread each, CPU time per step (robust to other load on the machine)."
          "  idle nb, idle C: the machine's idle CPU share during each side's best repetition (/proc/stat): the"
          " threads' uneven ends (the C loop is scheduled dynamically, 64 runs a claim; numba's batch since eb6ad82"
          " too, 8 at most), or other work's pauses.")
    for r in rows:
        if "inter" in r:
            q25, q50, q75 = r["inter_q"]
            print(f"{r['model']}: interleaved, the same {fmt(r['runs'])} runs in {r['inter_n']} slices, numba and C"
                  f" alternating: numba {fmt(r['inter_nb_runs_s'])} runs/s, C {fmt(r['inter_c_runs_s'])} runs/s,"
                  f" numba/C-O3 {r['inter']:.3f} (C time / numba time over all slices); per slice median {q50:.3f},"
                  f" quartiles {q25:.3f}-{q75:.3f}")
            q25, q50, q75 = r["inter0_q"]
            print(f"{r['model']}: interleaved with them, the C loop with outputs() after the step (-DMS_UNSHARED,"
                  f" the loop before the outputs came with each step's last evaluation): C {fmt(r['inter_c0_runs_s'])}"
                  f" runs/s, numba/C-O3 {r['inter0']:.3f}; per slice median {q50:.3f}, quartiles {q25:.3f}-{q75:.3f}")
        if len(r.get("pairs", ())) > 1:
            print(f"{r['model']}: numba/C-O3 of each repetition: " + ", ".join(f"{x:.3f}" for x in r["pairs"]))
        if r["note"].strip():
            print(f"{r['model']}: {r['note'].strip()}")
        if r.get("agree_simd") is not None and not r["agree_simd"] < 1e-6:
            print(f"{r['model']}: the SIMD loop's results differ from motionsim's ({r['agree_simd']:.3g}): its speed does not count")
        if "same_steps" in r and not r["same_steps"]:
            print(f"{r['model']}: step counts differ between C and numba (event located in a different step)")
    return rows


if __name__ == "__main__":
    main()
