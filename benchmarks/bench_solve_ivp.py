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


def err(a_t, a_y, b_t, b_y):
    return max(float(np.max(np.abs(a_y - b_y) / (1 + np.abs(b_y)))), abs(a_t - b_t) / (1 + abs(b_t)))


def bench_model(name):
    from scipy.integrate import solve_ivp

    from motionsim.core.simulate import simulate

    mod = load(name)
    model = mod.MODEL
    params = base_of(name, mod)
    num = numerics(name, mod)
    method, dt = num["method"], num["dt"]
    f, evs, pk = ivp_problem(mod, params)
    # events where g starts at 0 (e.g. "on the pad") never fire in solve_ivp's first step either
    truth = solve_ivp(f, (pk.t0, pk.t1), pk.y0, method="DOP853", rtol=1e-13, atol=1e-13, events=evs or None)
    t_true, y_true = truth.t[-1], truth.y[:, -1]
    simulate(model, params, method=method, dt=dt)  # warm
    t_ms, res = best_of(lambda: simulate(model, params, method=method, dt=dt), reps=7)
    names = [v.name for v in model.state_vars]
    y_ms = np.array([res.columns[nm][-1] for nm in names])
    e_ms = err(res.t[-1], y_ms, t_true, y_true)
    chosen = None
    for k in range(3, 14):
        rtol = 10.0 ** -k
        sol = solve_ivp(f, (pk.t0, pk.t1), pk.y0, method="RK45", rtol=rtol, atol=rtol * 1e-3, events=evs or None)
        e = err(sol.t[-1], sol.y[:, -1], t_true, y_true)
        if e <= e_ms:
            chosen = (rtol, e, sol.nfev)
            break
    if chosen is None:
        return {"model": name, "method": method, "dt": dt, "t_ms": t_ms, "e_ms": e_ms, "note": "solve_ivp never matched"}
    rtol = chosen[0]
    t_ivp, _ = best_of(lambda: solve_ivp(f, (pk.t0, pk.t1), pk.y0, method="RK45", rtol=rtol, atol=rtol * 1e-3,
                                         events=evs or None), reps=3)
    return {"model": name, "method": method, "dt": dt, "t_ms": t_ms, "e_ms": e_ms, "rtol": rtol, "e_ivp": chosen[1],
            "nfev": chosen[2], "t_ivp": t_ivp, "ratio": t_ivp / t_ms, "steps": res.meta["steps"], "note": ""}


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
    table([[r["model"], r["method"], fmt(r["dt"]), fmt(r.get("steps")), fmt(r["t_ms"] * 1e3), fmt(r["e_ms"], 2),
            fmt(r.get("rtol"), 1), fmt(r.get("e_ivp"), 2), fmt(r.get("nfev")), fmt(r.get("t_ivp", 0) * 1e3),
            fmt(r.get("ratio"))] for r in rows],
          ["model", "method", "dt", "steps", "motionsim ms", "error", "ivp rtol", "ivp error", "ivp nfev", "solve_ivp ms",
           "solve_ivp/motionsim"])
    print("error: largest final-state (and end-time) difference from DOP853 at 1e-13, relative to 1+|y|.")
    for r in rows:
        if r["note"]:
            print(f"{r['model']}: {r['note']}")
    return rows


if __name__ == "__main__":
    main()
