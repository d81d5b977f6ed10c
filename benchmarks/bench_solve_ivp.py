"""Benchmark 2: one run of motionsim vs scipy.integrate.solve_ivp of the same equations at matched accuracy.

solve_ivp calls the model's own compiled physics through a thin wrapper (the generated kernel's
``deriv_at``/``events_at``: no rewrite of the equations).  The truth is solve_ivp DOP853 at
rtol = atol = 1e-13.  motionsim runs its program's own method and step (``simulate``, with the
Result built); solve_ivp (RK45) gets the loosest rtol in 1e-3 ... 1e-13 whose final-state error
is no larger than motionsim's.  Both are timed (best of several) in the same process.

    PYTHONPATH=src python3 benchmarks/bench_solve_ivp.py [models...]
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from _harness import base_of, best_of, contention_note, fmt, load, numerics, table

DEFAULT_MODELS = ["suspension", "rocket", "boat", "lander", "jump"]


def ivp_problem(mod, params):
    model = mod.MODEL
    kern = model.kernels()
    pk = model.pack(params)
    n = model.n_pos + model.n_vel
    p, tab = np.asarray(pk.p, float), np.asarray(pk.tab, float)

    def f(t, y):  # the thin wrapper: the model's compiled deriv, nothing else
        dy = np.empty(n)
        kern.deriv_at(t, y, p, tab, dy)
        return dy

    evs = []
    g = np.empty(max(len(model.events), 1))
    for k, spec in enumerate(model.events):
        if not spec.terminal:
            continue

        def ev(t, y, k=k):
            kern.events_at(t, y, p, tab, g)
            return g[k]

        ev.terminal = True
        ev.direction = spec.direction
        evs.append(ev)
    return f, evs, pk


def err(a_y, b_y):
    return float(np.max(np.abs(a_y - b_y) / (1 + np.abs(b_y))))


def compiled_run(model, pk, method, dt):
    """The compiled driver with the trajectory stored: what ``simulate`` runs, without the Result."""
    from motionsim.core.methods import get_method
    from motionsim.core.simulate import method_arrays

    kern = model.kernels()
    meth = get_method(method)
    A, b, c, berr = method_arrays(meth)
    ev_dir = np.array([e.direction for e in model.events] or [0], np.int64)
    ev_term = np.array([e.terminal for e in model.events] or [False], np.bool_)
    n = model.n_pos + model.n_vel
    cap = int(math.ceil((pk.t1 - pk.t0) / dt)) + 3
    y0 = np.asarray(pk.y0, float)

    def go():
        ts = np.empty(cap)
        ys = np.empty((cap, n))
        ev_t = np.empty(4096)
        ev_y = np.empty((4096, n))
        ev_k = np.empty(4096, np.int64)
        ost = np.empty((3, max(len(model.outputs), 1)))
        st, n_st, n_e, t_stop, n_steps = kern.drive(y0, float(pk.t0), float(pk.t1), float(dt), pk.p, pk.tab,
                                                    meth.kind_code, meth.start_code, A, b, c, berr, 0.0, 1e-12,
                                                    math.inf, ev_dir, ev_term, True, ts, ys, ev_t, ev_y, ev_k, ost)
        return ts[:n_st], ys[:n_st], n_steps

    return go


def bench_model(name):
    from scipy.integrate import solve_ivp

    from motionsim.core.simulate import simulate

    mod = load(name)
    model = mod.MODEL
    params = base_of(name, mod)
    num = numerics(name, mod)
    method, dt = num["method"], num["dt"]
    f, evs, pk = ivp_problem(mod, params)
    go = compiled_run(model, pk, method, dt)
    go()  # warm
    t_ms, (ts, ys, steps) = best_of(go, reps=7)
    simulate(model, params, method=method, dt=dt)
    t_sim, _ = best_of(lambda: simulate(model, params, method=method, dt=dt), reps=3)
    # compare at a grid time before any terminal event (the state after it depends on where it is located)
    k = int(0.9 * (len(ts) - 1)) if len(ts) > 10 else len(ts) - 1
    t_cmp, y_ms = float(ts[k]), ys[k]
    truth = solve_ivp(f, (pk.t0, t_cmp), pk.y0, method="DOP853", rtol=1e-13, atol=1e-13)
    y_true = truth.y[:, -1]
    e_ms = err(y_ms, y_true)
    chosen = None
    for kk in range(3, 14):
        rtol = 10.0 ** -kk
        sol = solve_ivp(f, (pk.t0, t_cmp), pk.y0, method="RK45", rtol=rtol, atol=rtol * 1e-3)
        e = err(sol.y[:, -1], y_true)
        if e <= e_ms:
            chosen = (rtol, e, sol.nfev)
            break
    row = {"model": name, "method": method, "dt": dt, "t_ms": t_ms, "t_sim": t_sim, "e_ms": e_ms, "steps": steps,
           "t_cmp": t_cmp, "note": ""}
    if chosen is None:
        row["note"] = "solve_ivp never matched"
        return row
    rtol = chosen[0]
    t_ivp, _ = best_of(lambda: solve_ivp(f, (pk.t0, t_cmp), pk.y0, method="RK45", rtol=rtol, atol=rtol * 1e-3), reps=3)
    row.update(rtol=rtol, e_ivp=chosen[1], nfev=chosen[2], t_ivp=t_ivp, ratio=t_ivp / t_ms, ratio_sim=t_ivp / t_sim)
    return row


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="*")
    a = ap.parse_args(argv)
    names = a.models or DEFAULT_MODELS
    avail = []
    for n in names:
        try:
            load(n)
            avail.append(n)
        except Exception as exc:
            print(f"{n}: skipped ({exc})")
    if not avail:
        avail = ["reference"]
        print("none of the models is in this tree yet: benchmarking the reference model")
    print(f"# one run vs solve_ivp, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    rows = [bench_model(n) for n in avail]
    table([[r["model"], r["method"], fmt(r["dt"]), fmt(r.get("steps")), fmt(r["t_ms"] * 1e3), fmt(r["t_sim"] * 1e3),
            fmt(r["e_ms"], 2), fmt(r.get("rtol"), 1), fmt(r.get("e_ivp"), 2), fmt(r.get("nfev")),
            fmt(r.get("t_ivp", 0) * 1e3), fmt(r.get("ratio")), fmt(r.get("ratio_sim"))] for r in rows],
          ["model", "method", "dt", "steps", "run ms", "simulate() ms", "error", "ivp rtol", "ivp error", "ivp nfev",
           "solve_ivp ms", "ivp/run", "ivp/simulate()"])
    print("run: the compiled driver with the trajectory stored (what simulate() runs); simulate(): plus the Result and the"
          " model's summary figures.  error: largest state difference from DOP853 at 1e-13 at 90 % of the run (before"
          " any terminal event), relative to 1+|y|; solve_ivp (RK45) takes the loosest rtol that is as accurate.")
    for r in rows:
        if r["note"]:
            print(f"{r['model']}: {r['note']}")
    return rows


if __name__ == "__main__":
    main()
