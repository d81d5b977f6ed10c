"""The compiled driver, part 2 of 2: the run loop (steps, events, outputs, storage), its entry
points and the batch.  A template appended to kernel_step.py's source (see that file's doc)."""

# N, N_EV, N_OUT and EVENTS are bound by core/kernels.py; _step ... _locate come from kernel_step.py:
# ruff: noqa: F821

import numpy as np
from numba import njit, prange

from motionsim.core.intrinsics import block, borrow, claim, floats_at, ints_at, stack
from motionsim.core.stepping import all_finite, bidiagonal, crossed, fsal, logged


@njit(cache=True)
def drive(y0, t0, t1, h, p, tab, kind, start, A, b, c, berr, rtol, atol, hmax,
          ev_dir, ev_term, store, ts, ys, ev_t, ev_y, ev_k, ostats, first_only, halt):
    """Integrate from t0 to t1 (or a terminal event).

    h: the fixed step, or an adaptive method's first step (h <= 0: chosen by _first_step).
    store: keep every accepted step in ts/ys (capacity ts.size); when ys has N + N_OUT columns
    the outputs at each stored state follow the state.
    ev_t/ev_y/ev_k: event log (capacity ev_t.size): time, state, event index.  When it fills up,
    later events are not logged and n_events is returned as ev_t.size + 1 (the caller runs again
    with a longer log: simulate does).
    first_only: log only the first occurrence of each event (a batch's summary: an event that
    recurs, e.g. a wheel hopping, cannot then crowd out the first occurrence of another).
    ostats[3, N_OUT]: running max, min and sum of squares (time weighted) of OUTPUTS (not kept
    when the run stores its states without the outputs: OUTPUTS is then not evaluated at all).
    halt: int64[1], read every HALT_EVERY steps: not 0 ends the run, CANCELLED (another thread
    raises it: a web request whose client left or whose time ran out).
    Returns (status, n_stored, n_events, t_end, n_steps).
    """
    # the stages' scratch, two separate blocks: LLVM then knows that they do not overlap
    K = np.empty((max(b.size, 4), N))
    hist = np.empty((4, N))
    return _drive(y0, t0, t1, h, p, tab, kind, start, A, b, c, berr, rtol, atol, hmax,
                  ev_dir, ev_term, store, ts, ys, ev_t, ev_y, ev_k, ostats, first_only, K, hist, halt)


#: how often (in steps, a power of 2) the run reads its halt flag: a poll costs an atomic read
HALT_EVERY = 1024

#: the kind and flags of ABM4's RK4 start steps (see _drive)
_ERK_KIND = np.int64(ERK)
_FALSE, _TRUE = np.bool_(False), np.bool_(True)


# One function on purpose, its parts marked "# --": numba types and compiles each helper on its
# own, once for each caller's argument types, before inlining it, and the loop's parts written as
# nine helpers made the cold compile about a fifth slower (benchmarks/bench_compile.py).
# long: see above
@njit(cache=True)
def _drive(y0, t0, t1, h, p, tab, kind, start, A, b, c, berr, rtol, atol, hmax,
           ev_dir, ev_term, store, ts, ys, ev_t, ev_y, ev_k, ostats_out, first_only, K, hist, halt):
    """:func:`drive`'s step loop, on borrowed views of its arrays (the caller owns the memory)."""
    # (borrowed: views of them are then free of reference counting)
    p, tab, A, b, c, berr = borrow(p), borrow(tab), borrow(A), borrow(b), borrow(c), borrow(berr)
    ts, ys, ev_t, ev_y, ev_k = borrow(ts), borrow(ys), borrow(ev_t), borrow(ev_y), borrow(ev_k)
    ostats_out, K, hist = borrow(ostats_out), borrow(K), borrow(hist)
    # the state rows, the event values, the outputs and their running statistics on the stack:
    # LLVM then keeps what it read from p and tab in registers across the writes to them, and the
    # statistics of neighbouring runs of a batch do not share cache lines between threads
    W = stack(8, N)
    G = stack(3, _NE)
    o = stack(1, _NO)[0]
    ostats = stack(3, _NO)
    y, f0, f1, y1, yp, fp, err, yt = W[0], W[1], W[2], W[3], W[4], W[5], W[6], W[7]
    g0, g1, gt = G[0], G[1], G[2]

    # -- the first state: y, f0, the event values g0, the outputs' statistics, ABM4's history (f0
    # copied, as listing 2 does) and the first stored row.  One-off evaluations go through the
    # separately compiled entry points: the model's code is inlined only where it runs every step.
    t = t0
    for j in range(N):
        y[j] = y0[j]
    deriv_at(t, y, p, tab, f0)
    events_at(t, y, p, tab, g0)
    keep_out = store and ys.shape[1] >= N + N_OUT  # (ys may carry the outputs after the state)
    want_out = keep_out or not store  # a run storing the states only does not evaluate OUTPUTS
    if want_out:
        outputs_at(t, y, p, tab, o)
    for j in range(N_OUT):
        ostats[0, j] = o[j] if want_out else np.nan
        ostats[1, j] = o[j] if want_out else np.nan
        ostats[2, j] = 0.0 if want_out else np.nan
    for r in range(4):
        for j in range(N):
            hist[r, j] = f0[j]
    n_stored = 0
    if store:
        ts[0] = t
        for j in range(N):
            ys[0, j] = y[j]
        if keep_out:
            for j in range(N_OUT):
                ys[0, N + j] = o[j]
        n_stored = 1

    n_ev, lost, n_steps, en = 0, False, 0, 1.0

    # -- the method: adaptive or not, first-same-as-last (its last stage is the next step's first),
    # bidiagonal; the first step (an adaptive method given none: _first_step's); a fixed step not
    # > 0 ends the run where it starts (UNDERFLOW)
    adaptive = kind == ERK and rtol > 0.0
    is_fsal = kind == ERK and fsal(A, b, c)
    bidiag = kind == ERK and bidiagonal(A)
    hh = h
    status = ST_DONE
    if adaptive and not h > 0.0 and t1 > t:  # (none for a run of no length)
        hh = _first_step(t, y, f0, t1, p, tab, rtol, atol, hmax, y1, f1)
    elif not adaptive and not h > 0.0:
        status = ST_UNDERFLOW  # a fixed step must be > 0 (simulate checks it; so does this)
        t1 = t
    # an adaptive step underflows below about 45 units in the last place of the time it starts from
    # (near t = 0, of the first step): the local time scale, not the span, which would let a longer
    # run step less finely through a kink in the forces (a rocket's rod clearance)
    h_local = abs(hh)

    while True:
        # -- one step
        remaining = t1 - t
        if remaining <= 1e-12 * max(1.0, abs(t1)):
            break
        if adaptive:
            hh = min(hh, hmax, remaining)
        else:
            hh = h if remaining > h * (1.0 + 1e-9) else remaining  # the last fixed step lands on t1
        if kind == SEED_ABM4 and start == 1 and n_steps < 3:  # ABM4 started by RK4 steps
            # (the constants borrowed and the flags numpy scalars: typed as the main call's arguments
            # are, not as literals, _step is compiled once for both calls)
            _step(t, y, f0, hist, hh, p, tab, _ERK_KIND, borrow(_RK4_A), borrow(_RK4_B), borrow(_RK4_C),
                  borrow(_RK4_E), K, yp, fp, y1, f1, err, _FALSE, _TRUE, o, want_out)
        else:
            _step(t, y, f0, hist, hh, p, tab, kind, A, b, c, berr, K, yp, fp, y1, f1, err, is_fsal, bidiag, o, want_out)
        if adaptive:
            en = _error_norm(y, y1, err, rtol, atol)
            if en > 1.0:  # rejected: try a shorter step
                hh = hh * max(0.2, 0.9 * en ** (-0.2))
                if hh < 1e-14 * max(abs(t), h_local):
                    status = ST_UNDERFLOW
                    break
                continue
        t_new = t + hh
        n_steps += 1
        if (n_steps & (HALT_EVERY - 1)) == 0 and claim(halt, 0) != 0:  # (an atomic read: never hoisted out of the loop)
            status = ST_CANCELLED
            break
        if not all_finite(y1) or not all_finite(f1):
            status = ST_NONFINITE
            break

        # -- the events that crossed inside the step, located and logged; the earliest terminal
        # one ends the run there (the log then keeps the events up to it, y1 and f1 move to it)
        EVENTS(t_new, y1, p, tab, g1)
        t_stop = t_new
        stop = False
        any_crossed = False  # (first, in a loop short enough to unroll: most steps cross nothing)
        for k in range(N_EV):
            any_crossed = any_crossed | crossed(g0[k], g1[k], ev_dir[k])
        if any_crossed:
            for k in range(N_EV):
                if crossed(g0[k], g1[k], ev_dir[k]):
                    te = _locate(k, t, y, f0, g0[k], t_new, y1, f1, g1[k], p, tab, yt, gt)
                    if ev_term[k] and te <= t_stop:
                        t_stop = te
                        stop = True
                    if first_only and logged(ev_k, n_ev, k):
                        pass
                    elif n_ev < ev_t.size:
                        ev_t[n_ev] = te
                        ev_k[n_ev] = k
                        _hermite(t, y, f0, t_new, y1, f1, te, yt)
                        for j in range(N):
                            ev_y[n_ev, j] = yt[j]
                        n_ev += 1
                    else:
                        lost = True
        if stop:
            kept = 0
            for e in range(n_ev):
                if ev_t[e] <= t_stop:
                    ev_t[kept] = ev_t[e]
                    ev_k[kept] = ev_k[e]
                    for j in range(N):
                        ev_y[kept, j] = ev_y[e, j]
                    kept += 1
            n_ev = kept
            _hermite(t, y, f0, t_new, y1, f1, t_stop, yt)
            for j in range(N):
                y1[j] = yt[j]
            deriv_at(t_stop, y1, p, tab, f1)
            t_new = t_stop
            status = ST_EVENT

        # -- the outputs' running max, min and time-weighted sum of squares, with the outputs the
        # step computed at y1 (again after a terminal event, which has moved y1)
        if want_out:
            if stop:
                outputs_at(t_new, y1, p, tab, o)
            for j in range(N_OUT):
                if o[j] > ostats[0, j]:
                    ostats[0, j] = o[j]
                if o[j] < ostats[1, j]:
                    ostats[1, j] = o[j]
                ostats[2, j] += o[j] * o[j] * (t_new - t)

        # -- the step's end becomes the next step's start (and, for ABM4, the newest of its history)
        if kind == SEED_ABM4:
            for r in range(3, 0, -1):
                for j in range(N):
                    hist[r, j] = hist[r - 1, j]
            for j in range(N):
                hist[0, j] = f1[j]
        for j in range(N):
            y[j] = y1[j]
            f0[j] = f1[j]
        for k in range(N_EV):
            g0[k] = g1[k]
        t = t_new
        if store:
            if n_stored >= ts.size:
                status = ST_FULL
                break
            ts[n_stored] = t
            for j in range(N):
                ys[n_stored, j] = y[j]
            if keep_out:
                for j in range(N_OUT):
                    ys[n_stored, N + j] = o[j]
            n_stored += 1
        if adaptive:
            en = max(en, 1e-10)
            # the growth is capped at 5x, which 0.9 * en ** -0.2 exceeds for any en < 1e-4: no power then
            hh = hh * (5.0 if en < 1e-4 else min(5.0, 0.9 * en ** (-0.2)))
        if status == ST_EVENT:
            break

    # -- the last state as the only row of a run that stores none; the outputs' statistics out
    if not store:
        ts[0] = t
        for j in range(N):
            ys[0, j] = y[j]
    for r in range(3):
        for j in range(N_OUT):
            ostats_out[r, j] = ostats[r, j]
    return status, n_stored, ev_t.size + 1 if lost else n_ev, t, n_steps


@njit(forceinline=True)
def _error_norm(y, y1, err, rtol, atol):
    """The RMS of the error estimate scaled by the tolerances (1e10 when not finite)."""
    en = 0.0
    for j in range(N):
        sc = atol + rtol * max(abs(y[j]), abs(y1[j]))
        en += (err[j] / sc) ** 2
    en = np.sqrt(en / N)
    if not np.isfinite(en):
        en = 1e10
    return en


#: run()'s integer header: kind, start, cap, width, cap_e, stages, events, the halt flag's address
#: (the rest of wsi: run_layout)
RUN_HEAD = 8


@njit(cache=True, forceinline=True)  # (cached: simulate.Runner calls it from Python too)
def run_layout(wsi):
    """Where run()'s parts lie in its two arrays, from wsi's header (kind, start, cap, width,
    cap_e, s = the method's stages, ne = max(N_EV, 1), then the address of the int64 halt flag):
    ws (floats): the tableau's A (s x s), b, c, berr (s each); ts (cap); ys (cap x width: the
    state, then the outputs when width is N + N_OUT); the event log's ev_t (cap_e) and ev_y
    (cap_e x N); ostats (3 x max(N_OUT, 1)); then the stages' scratch (K: max(s, 4) x N, hist: 4 x N);
    wsi (int64): the header, each event's direction (ne) and 1 if terminal (ne), the event log's
    ev_k (cap_e).
    Returns the offsets (ts, ys, ev_t, ev_y, ostats, end) in ws and (dir, term, ev_k, end) in wsi."""
    cap, width, cap_e, s, ne = wsi[2], wsi[3], wsi[4], wsi[5], wsi[6]
    f_ts = (s + 3) * s
    f_ys = f_ts + cap
    f_et = f_ys + cap * width
    f_ey = f_et + cap_e
    f_os = f_ey + cap_e * N
    f_end = _scratch_at(f_os + 3 * max(N_OUT, 1), s)[1]
    i_dir = RUN_HEAD
    i_term = i_dir + ne
    i_ek = i_term + ne
    return f_ts, f_ys, f_et, f_ey, f_os, f_end, i_dir, i_term, i_ek, i_ek + cap_e


@njit(forceinline=True)
def _scratch_at(f_k, s):
    """Where the stages' scratch lies in run()'s ws when it starts at f_k: K (max(s, 4) x N) at
    f_k, then hist (4 x N).  Returns the offset of hist and the end."""
    f_h = f_k + max(s, 4) * N
    return f_h, f_h + 4 * N


@njit(cache=True, nogil=True)
def run(y0, p, tab, ws, wsi, t0, t1, h, rtol, atol, hmax):
    """:func:`drive` storing every step, with everything but the run's own numbers (and the
    stages' scratch) packed in two arrays made once (``core.simulate.Runner``; their layout:
    :func:`run_layout`): few arguments to dispatch, no allocation, nothing reference counted.
    Returns what drive returns.  The GIL is released: other threads run while it steps.
    """
    ws = borrow(ws)  # borrowed: the caller owns them (views of them are then free of reference counting)
    wsi = borrow(wsi)
    y0 = borrow(y0)
    p = borrow(p)
    tab = borrow(tab)
    kind, start, cap, width, cap_e, s = wsi[0], wsi[1], wsi[2], wsi[3], wsi[4], wsi[5]
    f_ts, f_ys, f_et, f_ey, f_os, f_end, i_dir, i_term, i_ek, i_end = run_layout(wsi)
    A = block(ws, 0, s, s)
    b = ws[s * s:s * s + s]
    c = ws[s * s + s:s * s + 2 * s]
    berr = ws[s * s + 2 * s:f_ts]
    n_o = max(N_OUT, 1)
    f_k = f_os + 3 * n_o
    f_h = _scratch_at(f_k, s)[0]
    return _drive(y0, t0, t1, h, p, tab, kind, start, A, b, c, berr, rtol, atol, hmax,
                  wsi[i_dir:i_term], wsi[i_term:i_ek], True, ws[f_ts:f_ys], block(ws, f_ys, cap, width),
                  ws[f_et:f_ey], block(ws, f_ey, cap_e, N), wsi[i_ek:i_end], block(ws, f_os, 3, n_o), False,
                  block(ws, f_k, max(s, 4), N), block(ws, f_h, 4, N), ints_at(wsi[7], 1))


@njit(cache=True, nogil=True)
def run_at(packed_at, runner_at, t0, t1, h, rtol, atol, hmax):
    """:func:`run`, its five arrays given by address: ``packed_at`` is that of a ``Packed``'s
    header (int64: y0's address and length, p's address and length, tab's address, rows and
    columns), ``runner_at`` that of a ``Runner``'s (ws's address and length, wsi's).
    Kept because two ints unbox faster than five arrays: a short Runner call, 4.3 -> 3.1 us.
    Nothing is checked: the owners of the headers keep them and their arrays alive and right.
    The GIL is released while it runs (a web server's other requests go on meanwhile)."""
    hp = ints_at(packed_at, 7)
    hr = ints_at(runner_at, 4)
    rows, cols = hp[5], hp[6]
    return run(floats_at(hp[0], hp[1]), floats_at(hp[2], hp[3]), block(floats_at(hp[4], rows * cols), 0, rows, cols),
               floats_at(hr[0], hr[1]), ints_at(hr[2], hr[3]), t0, t1, h, rtol, atol, hmax)


@njit(cache=True)
def step_once(t, y, h, p, tab, kind, A, b, c, berr, y1):
    """One fixed step from (t, y); the real-time shell's building block (ABM4 steps as seed-pc2)."""
    f0 = np.empty(N)
    f1 = np.empty(N)
    yp = np.empty(N)
    fp = np.empty(N)
    err = np.empty(N)
    K = np.empty((max(b.size, 1), N))
    hist = np.empty((4, N))
    _f(t, y, p, tab, f0)
    _step(t, y, f0, hist, h, p, tab, kind if kind < SEED_ABM4 else SEED_PC2, A, b, c, berr, K, yp, fp, y1, f1, err,
          kind == ERK and fsal(A, b, c), kind == ERK and bidiagonal(A), err, False)  # (no outputs: err unused as o)


@njit(cache=True)
def events_at(t, y, p, tab, g):
    EVENTS(t, y, p, tab, g)


@njit(cache=True)
def outputs_at(t, y, p, tab, o):
    OUTPUTS(t, y, p, tab, o)


@njit(cache=True)
def deriv_at(t, y, p, tab, dy):
    _f(t, y, p, tab, dy)


@njit(cache=True, parallel=True)
def batch(Y0, t0, t1, h, P, tabs, tab_idx, kind, start, A, b, c, berr, rtol, atol, hmax,
          ev_dir, ev_term, status, t_end, y_end, ev_first_t, ev_first_y, ostats, n_steps, workers, chunk):
    """Run many parameter sets (rows of P, initial states rows of Y0), in parallel.

    Run r reads the table tabs[tab_idx[r]] (the distinct tables of the batch, stacked: one for
    runs that share theirs, one a run when a parameter changes the table, e.g. a rocket's dry mass).

    Summaries only: final state, first occurrence of each event (time and
    state, NaN if none), output statistics.

    Scheduling: ``workers`` loop iterations (one a thread), each taking the next ``chunk`` runs
    not yet taken until none is left (a shared counter, added to atomically).  numba's prange
    hands each thread one fixed block of the iterations whatever its chunk size (omp and workqueue
    layers alike): a prange over the runs themselves left a thread idle for as long as
    the other was slowed, by other work or by longer runs, as a dynamic schedule does not.
    """
    n_runs = P.shape[0]
    cap = 4 * max(N_EV, 1) + 4
    taken = np.zeros(1, np.int64)
    chunk = max(chunk, 1)  # (0 would claim nothing, for ever; no worker would run nothing)
    for w in prange(max(workers, 1)):
        ts = np.empty(1)
        ys = np.empty((1, N))
        ev_t = np.empty(cap)
        ev_y = np.empty((cap, N))
        ev_k = np.empty(cap, np.int64)
        halt = np.zeros(1, np.int64)  # (a batch is not cancelled from outside: never raised)
        while True:
            r0 = claim(taken, chunk)
            if r0 >= n_runs:
                break
            for r in range(r0, min(r0 + chunk, n_runs)):
                st, _, n_ev, te, ns = drive(Y0[r], t0, t1, h, P[r], tabs[tab_idx[r]], kind, start, A, b, c, berr,
                                            rtol, atol, hmax, ev_dir, ev_term, False, ts, ys,
                                            ev_t, ev_y, ev_k, ostats[r], True, halt)
                status[r] = st
                t_end[r] = te
                n_steps[r] = ns
                for j in range(N):
                    y_end[r, j] = ys[0, j]
                for k in range(ev_first_t.shape[1]):  # (all: a model without events has one column all the same)
                    ev_first_t[r, k] = np.nan
                    for j in range(N):
                        ev_first_y[r, k, j] = np.nan
                for e in range(min(n_ev, cap) - 1, -1, -1):  # (first_only: at most N_EV entries, cap >= N_EV)
                    k = ev_k[e]
                    ev_first_t[r, k] = ev_t[e]
                    for j in range(N):
                        ev_first_y[r, k, j] = ev_y[e, j]
