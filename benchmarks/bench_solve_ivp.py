"""Benchmark 2: one run of motionsim vs scipy.integrate.solve_ivp of the same equations at matched accuracy.

solve_ivp calls the model's own compiled physics through a thin wrapper (the generated kernel's
``deriv_at``/``events_at``: no rewrite of the equations).

The rule for "matched accuracy" (printed with the output):
  * the span is [t0, t_cmp], t_cmp = 90 % of the program's default run (before any terminal
    event: the state after one depends on where it is located; for the rocket 90 % of the time to
    ejection: see COMPARE_BEFORE); both sides integrate exactly that span and are compared on the
    state at t_cmp;
  * the truth is solve_ivp DOP853 at rtol = atol = 1e-13; the error of a run is the largest
    state difference from it, relative to 1 + |y|;
  * the target error is fixed (``--target``, default 1e-6) and each side takes its *cheapest*
    setting that reaches it: motionsim among its program's own method, rk4 and seed-abm4-rk4start at the program's
    step times 2^k (the largest step that reaches the target) and dopri5 at rtol 1e-3, 5.6e-4, 3.2e-4
    ... 1e-12 (quarter decades; the loosest), its first step the program's or chosen (as solve_ivp
    chooses its own); solve_ivp among RK45, DOP853 and LSODA at rtol 1e-3 ...
    1e-13 (the same quarter decades; atol = rtol / 1000,
    the loosest); the finalists of each side are timed (best of several) and the fastest counts.
  * ``--default`` instead runs motionsim at the program's own method and step (whatever its error)
    and gives solve_ivp (RK45) the loosest rtol that is as accurate (the earlier rule).
Both are timed in the same process.  "run" is the compiled driver storing the states and locating the
events (what ``simulate(..., outputs=False)`` runs: what solve_ivp gives); "simulate()" is the whole
default call: the model's outputs at every step, packing the parameters, the Result and the summary.
solve_ivp is timed twice: calling the model's compiled deriv without events (the solver's own cost),
and on the same equations run by Python with the events located (what a scipy program costs).

    PYTHONPATH=src python3 benchmarks/bench_solve_ivp.py [--target 1e-6] [--default] [models...]
"""

from __future__ import annotations

import argparse
import math
import time

import numpy as np

from _harness import base_of, contention_note, fmt, load, numerics, per_call, table

DEFAULT_MODELS = ["suspension", "rocket", "boat", "lander", "jump"]
IVP_METHODS = ("RK45", "DOP853", "LSODA")
#: the tolerances both sides may choose from, loosest first: 1e-3, 5.6e-4, 3.2e-4, 1.8e-4 ... 1e-13
RTOLS = [10.0 ** (-k / 4) for k in range(12, 53)]
#: compare before this event of the default run (instead of before its end): the rocket's attitude
#: under the parachute (after ejection) is ill-conditioned (the pitch about the vertical wanders: two
#: accurate solutions differ by radians), so no setting of either side meets a target there
COMPARE_BEFORE = {"rocket": "ejection"}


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

    return f, pk


def python_problem(mod, pk):
    """The same equations as a scipy program would have them: the model's own deriv and events run
    by the interpreter (``core.arithmetic.python_function``: its py_func, no copy), and the model's
    events given to solve_ivp as event functions (motionsim's run locates them too)."""
    import importlib

    from motionsim.core.arithmetic import python_function

    model = mod.MODEL
    phys = importlib.import_module(model.module)
    deriv, events = python_function(phys.deriv), python_function(phys.events)
    n_pos, n = model.n_pos, model.n_pos + model.n_vel
    p = np.asarray(pk.p, float).tolist()  # a list reads faster than an array in Python
    tab = np.asarray(pk.tab, float)

    def f(t, y):
        dy = np.empty(n)
        dy[:n_pos] = y[n_pos:2 * n_pos]  # dq/dt = v[:N_POS], as the driver's _f
        deriv(t, y, p, tab, dy[n_pos:])
        return dy

    def event(k, spec):
        g = np.empty(max(len(model.events), 1))

        def fn(t, y):
            events(t, y, p, tab, g)
            return g[k]
        fn.direction = float(spec.direction)
        fn.terminal = False  # the span ends before any terminal event
        return fn

    return f, [event(k, e) for k, e in enumerate(model.events)]


def err(a_y, b_y):
    return float(np.max(np.abs(a_y - b_y) / (1 + np.abs(b_y))))


def compiled_run(model, pk, method, dt, t_end, rtol=1e-9, atol=1e-12):
    """The compiled driver storing the states and locating the events, called through a
    ``core.simulate.Runner`` (what ``simulate(..., outputs=False)`` runs, without the Result)."""
    import inspect

    from motionsim.core.methods import get_method
    from motionsim.core.simulate import Runner, simulate

    EV_LOG = inspect.signature(simulate).parameters["max_events"].default  # simulate's first event log
    meth = get_method(method)
    n = model.n_pos + model.n_vel
    cap = int(math.ceil((t_end - pk.t0) / dt)) + 3 if not meth.adaptive else 20000
    run = Runner(model, meth, outputs=False, cap=cap, max_events=EV_LOG)
    h = 0.0 if dt is None else dt  # (an adaptive method: None chooses the first step)

    def go():  # what is timed: the run; its states and events are then in the runner's views
        return run(pk, t_end, h, rtol, atol)

    def result():
        st, n_st, n_e, t_stop, n_steps = go()
        if n_e > EV_LOG:  # simulate would grow the log and run again: not what is timed here
            raise RuntimeError(f"{model.name}: more than {EV_LOG} events in the compared span")
        return run.ts[:n_st], run.ys[:n_st, :n], n_steps, st

    return go, result


def ms_candidates(method, dt, span):
    """(method, dt, rtol) settings motionsim may choose from, coarse first within each method."""
    out = []
    for m in dict.fromkeys([method, "rk4", "seed-abm4-rk4start"]):
        if m == "dopri5":
            continue
        ladder = [dt * 2.0 ** k for k in range(8, -5, -1) if span / (dt * 2.0 ** k) >= 4]
        out.append([(m, d, None) for d in ladder])
    out.append([("dopri5", min(dt, span / 10), r) for r in RTOLS if r >= 1e-12])
    out.append([("dopri5", None, r) for r in RTOLS if r >= 1e-12])  # the first step chosen (dt=None)
    return out


def bench_model(name, target, default_rule):
    from scipy.integrate import solve_ivp

    from motionsim.core.simulate import simulate

    mod = load(name)
    model = mod.MODEL
    params = base_of(name, mod)
    num = numerics(name, mod)
    method, dt = num["method"], num["dt"]
    f, pk = ivp_problem(mod, params)
    ref = simulate(model, params, method=method, dt=dt)
    t_last = float(ref.t[-1])
    for ev in ref.events:
        if ev.name == COMPARE_BEFORE.get(name):
            t_last = min(t_last, ev.t)
    t_cmp = pk.t0 + 0.9 * (t_last - pk.t0)
    span = t_cmp - pk.t0
    truth = solve_ivp(f, (pk.t0, t_cmp), pk.y0, method="DOP853", rtol=1e-13, atol=1e-13)
    y_true = truth.y[:, -1]

    def ms_error(m, d, rtol):
        go, result = compiled_run(model, pk, m, d, t_cmp, rtol=rtol or 1e-9, atol=(rtol or 1e-9) * 1e-3)
        ts, ys, steps, st = result()
        if st not in (0,) or not np.all(np.isfinite(ys[-1])) or abs(ts[-1] - t_cmp) > 1e-9 * (1 + abs(t_cmp)):
            return None, go, steps
        return err(ys[-1], y_true), go, steps

    # ---- motionsim's setting
    if default_rule:
        e0, go, steps = ms_error(method, dt, None)
        finalists = [((method, dt, None), e0, go, steps)]
        target = e0
    else:
        finalists = []
        for ladder in ms_candidates(method, dt, span):
            for m, d, rtol in ladder:
                e, go, steps = ms_error(m, d, rtol)
                if e is not None and e <= target:
                    finalists.append(((m, d, rtol), e, go, steps))
                    break
    if not finalists:
        return {"model": name, "note": f"motionsim never reached the target {target:.1g}", "target": target}
    best = None
    for setting, e, go, steps in finalists:
        go()
        t, _ = per_call(go, reps=7)
        if best is None or t < best[0]:
            best = (t, setting, e, steps)
    t_ms, (m, d, rtol), e_ms, steps = best
    kw = {"rtol": rtol, "atol": rtol * 1e-3} if rtol else {}
    simulate(model, params, method=m, dt=d, t1=t_cmp, **kw)
    t_sim, _ = per_call(lambda: simulate(model, params, method=m, dt=d, t1=t_cmp, **kw), reps=5)

    # ---- solve_ivp's setting
    ivp_fin = []
    for im in (("RK45",) if default_rule else IVP_METHODS):
        for r in RTOLS:
            sol = solve_ivp(f, (pk.t0, t_cmp), pk.y0, method=im, rtol=r, atol=r * 1e-3)
            if not sol.success:
                continue
            e = err(sol.y[:, -1], y_true)
            if e <= target:
                ivp_fin.append((im, r, e, sol.nfev))
                break
    row = {"model": name, "target": target, "ms_method": m, "ms_dt": d, "ms_rtol": rtol, "t_ms": t_ms,
           "t_sim": t_sim, "e_ms": e_ms, "steps": steps, "t_cmp": t_cmp, "note": ""}
    if not ivp_fin:
        row["note"] = "solve_ivp never reached the target"
        return row
    ib = None
    for im, r, e, nfev in ivp_fin:
        t, _ = per_call(lambda: solve_ivp(f, (pk.t0, t_cmp), pk.y0, method=im, rtol=r, atol=r * 1e-3), reps=3)
        if ib is None or t < ib[0]:
            ib = (t, im, r, e, nfev)
    t_ivp, im, r, e, nfev = ib
    row.update(ivp_method=im, rtol=r, e_ivp=e, nfev=nfev, t_ivp=t_ivp, ratio=t_ivp / t_ms, ratio_sim=t_ivp / t_sim)
    # the same solver setting with the equations in Python and the events located (a scipy program)
    f_py, evs = python_problem(mod, pk)
    sol = solve_ivp(f_py, (pk.t0, t_cmp), pk.y0, method=im, rtol=r, atol=r * 1e-3, events=evs or None)
    t_py, _ = per_call(lambda: solve_ivp(f_py, (pk.t0, t_cmp), pk.y0, method=im, rtol=r, atol=r * 1e-3,
                                        events=evs or None), reps=2)
    row.update(t_py=t_py, e_py=err(sol.y[:, -1], y_true), ratio_py=t_py / t_ms)
    return row


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="*")
    ap.add_argument("--target", type=float, default=1e-6, help="error both sides must reach (default 1e-6)")
    ap.add_argument("--default", action="store_true",
                    help="motionsim at its program's own method and step; solve_ivp RK45 as accurate (the old rule)")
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
    rule = "program defaults" if a.default else f"target error {a.target:.0e}, cheapest setting each"
    print(f"# one run vs solve_ivp ({rule}), {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    rows = [bench_model(n, a.target, a.default) for n in avail]
    table([[r["model"], fmt(r.get("target"), 2), r.get("ms_method", "-"),
            fmt(r.get("ms_rtol"), 1) if r.get("ms_rtol") else fmt(r.get("ms_dt")),
            ("chosen" if r.get("ms_dt") is None else fmt(r.get("ms_dt"))) if r.get("ms_rtol") else "-",
            fmt(r.get("steps")),
            fmt(r.get("e_ms"), 2), fmt(r.get("t_ms", 0) * 1e3), fmt(r.get("t_sim", 0) * 1e3),
            r.get("ivp_method", "-"), fmt(r.get("rtol"), 1), fmt(r.get("e_ivp"), 2), fmt(r.get("nfev")),
            fmt(r.get("t_ivp", 0) * 1e3), fmt(r.get("ratio")), fmt(r.get("ratio_sim")),
            fmt(r.get("e_py"), 2), fmt(r.get("t_py", 0) * 1e3), fmt(r.get("ratio_py"))] for r in rows],
          ["model", "target", "method", "dt|rtol", "first step", "steps", "error", "run ms", "simulate() ms", "ivp method",
           "ivp rtol", "ivp error", "ivp nfev", "solve_ivp ms", "ivp/run", "ivp/simulate()",
           "py error", "py solve_ivp ms", "py ivp/run"])
    print("rule: both sides integrate [t0, t_cmp] (t_cmp = 90 % of the program's default run, before any terminal"
          " event; rocket: 90 % of the time to ejection, its attitude under the parachute is ill-conditioned);"
          " truth: DOP853 at 1e-13; error: largest state difference at t_cmp relative to 1+|y|."
          + (" motionsim runs its program's method and step; solve_ivp (RK45) the loosest rtol as accurate."
             if a.default else
             " Each side takes its fastest setting that reaches the target: motionsim its program's method, rk4 or seed-abm4-rk4start at"
             " the largest step 2^k x the program's, or dopri5 at the loosest rtol (first step the program's, or chosen"
             " from the derivatives as solve_ivp chooses its own); solve_ivp RK45, DOP853 or"
             " LSODA at the loosest rtol (quarter decades 1e-3 ... 1e-13 for both; atol = rtol/1000)."))
    print("run: the compiled driver storing the states and locating the events, called through a core.simulate.Runner"
          " (what simulate(outputs=False) runs:"
          " the products of solve_ivp); simulate(): the whole call with the model's outputs at every step, the"
          " Result and the model's summary figures.  solve_ivp: calls the model's"
          " compiled deriv, no events (the solver's own cost).  py solve_ivp: the same solver setting on the same"
          " equations run by Python (the model's deriv and events, their py_func), with the events located: what a"
          " scipy program costs.")
    for r in rows:
        if r["note"]:
            print(f"{r['model']}: {r['note']}")
    return rows


if __name__ == "__main__":
    main()
