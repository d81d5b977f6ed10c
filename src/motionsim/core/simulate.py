"""The one entry point: ``simulate(model, params, method=..., dt=..., t1=...)``.

The model (its physics and events), the method (a :class:`~.methods.Method`),
the step control and the saving are separate small things; this function
packs them for the compiled driver and unpacks a :class:`~.results.Result`.
"""

from __future__ import annotations

import contextlib
import contextvars
import dataclasses
import math

import numpy as np

from .errors import InputError, MotionsimError, SimulationError
from .firstrun import first_run_arithmetic, note_compile
from .methods import get_method
from .model import address_of
from .results import EventRecord, Result
from .status import Status

#: most fixed steps one run may take (each is stored: 20 million steps of 8 states is 1.3 GB)
MAX_STEPS = 20_000_000
#: the longest event log simulate() keeps (it starts at max_events and grows 8x when that fills up)
MAX_EVENT_LOG = 1_000_000


class Cancelled(MotionsimError):
    """A run stopped because its stop flag was raised (see :func:`budget`)."""


class StepCap(InputError):
    """An adaptive run reached its budget's step cap at time ``t_reached`` (s), from ``t0``."""

    def __init__(self, field, value, accepted, t0=0.0, t_reached=0.0, steps=0):
        super().__init__(field, value, accepted)
        self.t0, self.t_reached, self.steps = t0, t_reached, steps


@dataclasses.dataclass
class Budget:
    """What a caller allows the runs made under :func:`budget` (a web request's share).

    stop: int64[1] the compiled driver reads every few thousand steps; another thread sets it to 1
    to cancel the run (a client gone, its time over): the run raises :class:`Cancelled`.
    max_steps: the most steps (stored rows) an adaptive run may take before it is refused."""

    stop: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(1, np.int64))
    max_steps: int | None = None

    def cancel(self):
        self.stop[0] = 1

    @property
    def cancelled(self) -> bool:
        return bool(self.stop[0])


_BUDGET: contextvars.ContextVar[Budget | None] = contextvars.ContextVar("motionsim_budget", default=None)


@contextlib.contextmanager
def budget(b: Budget):
    """Runs started inside (in this thread or context) obey ``b``: its stop flag and step cap."""
    token = _BUDGET.set(b)
    try:
        yield b
    finally:
        _BUDGET.reset(token)


def check_step(dt, t0, t1):
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and dt > 0):
        raise InputError("dt", dt, "a step > 0 s")
    if t1 is not None and dt > (t1 - t0):
        raise InputError("dt", dt, f"a step no longer than the run ({t1 - t0:g} s)")
    if t1 is not None and (t1 - t0) / dt > MAX_STEPS:
        raise InputError("dt", dt, f"a step of at least {(t1 - t0) / MAX_STEPS:.3g} s "
                         f"(at most {MAX_STEPS:,} steps in a {t1 - t0:g} s run)")


class Runner:
    """Runs of one model with one method, prepared once for many calls: its buffers and the
    compiled driver's arguments are built here, so that a call costs little more than the compiled
    run itself (what :func:`simulate` runs, without checking its input, growing its buffers or
    building a :class:`Result`; for loops of many short runs).

    outputs: store the model's outputs after the state (False: OUTPUTS is not evaluated).
    cap: rows of trajectory storage (a run that needs more returns Status.FULL);
    max_events: the event log's length (a run with more returns n_events = max_events + 1).
    arithmetic: an :class:`~.arithmetic.Arithmetic` (the interpreted, rounded driver) or None.

    ``runner(packed, t1, dt)`` returns ``(status, n_stored, n_events, t_end, steps)``; the run is
    then in ``ts[:n_stored]``, ``ys[:n_stored]`` (the state, then the outputs) and the event log
    ``ev_t``, ``ev_y``, ``ev_k`` (its first n_events entries): views of the runner's buffers,
    overwritten by its next call.  dt is the fixed step, or an adaptive method's first step
    (0: chosen from the derivatives, as :func:`simulate` with ``dt=None``).
    """

    def __init__(self, model, method="rk4", outputs=True, cap=20000, max_events=256, arithmetic=None):
        self.model, self.method, self.arithmetic = model, get_method(method), arithmetic
        self.kern = kern = model.kernels() if arithmetic is None else arithmetic.kernels(model)
        self.n = n = model.n_pos + model.n_vel
        self.width = width = n + (len(model.outputs) if outputs else 0)  # outputs after the state
        self.cap, self.max_events = cap, max_events
        m = self.method
        tableau = m.packed_tableau
        spec = model.event_spec
        s, ne = tableau.shape[1], spec.shape[1]
        # everything but the run's own numbers, in the compiled run()'s two arrays (kernel_drive.py: run_layout)
        head = np.array([m.kind_code, m.start_code, cap, width, max_events, s, ne, 0], np.int64)
        f_ts, f_ys, f_et, f_ey, f_os, f_end, i_dir, i_term, i_ek, i_end = (int(v) for v in kern.run_layout(head))
        ws = np.zeros(f_end)
        ws[:f_ts] = tableau.ravel()
        wsi = np.zeros(i_end, np.int64)
        wsi[:head.size] = head
        wsi[i_dir:i_ek] = spec.ravel()
        # the stop flag the driver polls: the budget's this runner is made under (core.simulate.budget), else its own
        b = _BUDGET.get()
        self.stop = b.stop if b is not None else np.zeros(1, np.int64)
        wsi[7] = address_of(self.stop)
        if arithmetic is not None:
            ws = arithmetic.array(ws)
        self._ws, self._wsi = ws, wsi
        self.ts, self.ys = ws[f_ts:f_ys], ws[f_ys:f_et].reshape(cap, width)
        self.ev_t, self.ev_y, self.ev_k = ws[f_et:f_ey], ws[f_ey:f_os].reshape(max_events, n), wsi[i_ek:i_end]
        self._adaptive = m.adaptive
        self._interpreted = None
        if arithmetic is not None:  # the interpreted driver (ws holds its own numbers): run() itself
            self._interpreted = _in_arithmetic(arithmetic, kern.run)
        else:
            note_compile(model)
            # the compiled run_at(): the arrays by address, through the Packed's header and this
            # one (the runner keeps it, ws and wsi alive), its code for its one signature called
            # without numba's dispatch
            from numba import types

            from .jit import compiled_for  # (numba is imported only when something runs)

            self._header = np.array([address_of(ws), ws.size, address_of(wsi), wsi.size], np.int64)
            self._at = address_of(self._header)
            self._run = compiled_for(kern.run_at, (types.int64, types.int64) + (types.float64,) * 6)

    def __call__(self, pk, t1, dt, rtol=1e-9, atol=1e-12, dt_max=math.inf):
        if self._interpreted is None:
            # the Packed's arrays and the runner's own by address; the numbers are converted to
            # floats by the compiled code's unboxing.  A short run's call is mostly this line.
            return self._run(pk.at, self._at, pk.t0, t1, dt, rtol if self._adaptive else 0.0, atol, dt_max)
        return self._interpreted(pk.y0, pk.p, pk.tab, self._ws, self._wsi, float(pk.t0), float(t1), float(dt),
                                 float(rtol) if self._adaptive else 0.0, float(atol), float(dt_max))


def _run_first(first_run, model, method, outputs, cap, max_events, arithmetic, *args):
    """``_run_growing``, and (arithmetic, runner, outcome). A first run interpreted whose Python floats
    raise (x / 0, math.sqrt(-1)) where compiled code gives inf or nan compiles here instead."""
    try:
        return (arithmetic, *_run_growing(model, method, outputs, cap, max_events, arithmetic, *args))
    except (ArithmeticError, ValueError):
        if not first_run or arithmetic is None:
            raise
        return (None, *_run_growing(model, method, outputs, cap, max_events, None, *args))


def simulate(model, params=None, method="rk4", dt=0.01, t1=None, rtol=1e-9, atol=1e-12,
             dt_max=math.inf, packed=None, outputs=True, max_events=256, arithmetic=None) -> Result:
    """Run ``model`` with ``params`` and return its :class:`Result`.

    method: a method name or object (see ``motionsim.core.methods.METHODS``).
    dt: the fixed step, or the first step of an adaptive method (s); None with an adaptive method:
    the first step is chosen from the model's derivatives (Hairer, Norsett and Wanner's rule, as
    solve_ivp does), and the result's meta["dt"] is the first step taken.
    t1: end time (s); default from the model's parameters.
    max_events: the event log's first length (it grows, and the run is repeated, when a run has more).
    outputs: False stores the states only (the model's outputs are not evaluated, and the Result
    has no summary figures): the cheapest run.
    arithmetic: None (compiled, IEEE doubles) or a :class:`~.arithmetic.Arithmetic`: the same
    driver and physics interpreted with every operation rounded to its significand (slow; for
    classic runs that reproduce a 1977 machine's printed digits).

    First run on a fresh install: until a model's compiled driver is in the cache, its runs are
    interpreted (the same driver and physics run by Python, the compiled figures to the printed
    digits; ``meta["arithmetic"]`` says so) while a background process compiles it (about 20 s),
    and one line on stderr says so; later runs are compiled and start at once (core/firstrun.py).
    """
    params = params if params is not None else model.Params()
    method = get_method(method)
    pk = packed if packed is not None else model.pack(params)
    t0 = pk.t0
    t_end = pk.t1 if t1 is None else float(t1)
    if not (math.isfinite(t_end) and t_end > t0):
        raise InputError("t_end", t_end, f"an end time after the start ({t0:g} s)")
    if dt is None and method.adaptive:
        pass  # the driver chooses the first step
    else:
        check_step(dt, t0, t_end)
    warnings = _step_warnings(model, params, method, dt)
    cap = int(math.ceil((t_end - t0) / dt)) + 3 if not method.adaptive else 20000
    first_run = arithmetic is None
    if first_run:  # a model not compiled yet: its first runs interpreted (core/firstrun.py)
        arithmetic = first_run_arithmetic(model, None if method.adaptive else cap)
    arithmetic, runner, (status, n_st, n_e, t_stop, n_steps) = _run_first(
        first_run, model, method, outputs, cap, max_events, arithmetic, pk, t_end, dt, rtol, atol, dt_max)
    max_events = runner.max_events
    ts, ys, ev_t, ev_y, ev_k = runner.ts[:n_st], runner.ys[:n_st], runner.ev_t, runner.ev_y, runner.ev_k
    if arithmetic is not None:
        ts, ys, ev_t, ev_y = (np.asarray(a, float) for a in (ts, ys, ev_t, ev_y))
        t_stop = float(t_stop)
    if n_e > max_events:
        n_e = max_events
        warnings.append(f"more than {max_events:,} events: those after t = {float(ev_t[-1]):.6g} s are not listed")
    names = [v.name for v in model.state_vars]
    _check_status(model, params, method, dt, Status(status), float(t_stop), ts, ys, names, warnings)
    columns, units = _columns(model, ys, outputs)
    events = [EventRecord(model.events[int(ev_k[e])].name, float(ev_t[e]), {nm: float(ev_y[e, j]) for j, nm in enumerate(names)})
              for e in range(n_e)]
    if dt is None:  # the first step was chosen: the one taken is the run's dt (summaries sample at it)
        dt = float(ts[1] - ts[0]) if len(ts) > 1 else float(t_stop) - t0
    meta = {
        "model": model.name,
        "method": method.name,
        "method_order": method.order,
        "dt": dt,
        "t_end": float(t_stop),
        "steps": int(n_steps),
        "status": Status(status).text,
        "params": params.as_dict() if hasattr(params, "as_dict") else {},
        "units": {"t": "s", **units},
        "notes": list(pk.notes),
        "warnings": warnings,
    }
    if method.adaptive:
        meta.update(rtol=rtol, atol=atol)
    if arithmetic is not None:
        meta["arithmetic"] = arithmetic.label
    res = Result(t=ts.copy(), columns=columns, units=units, events=events, meta=meta)
    # the model's summary reads its outputs: a run without them (outputs=False) has none
    res.summary = model.summary(res) if outputs and hasattr(model, "summary") else {}
    res.summary.setdefault("method", method.name)
    res.summary.setdefault("dt_s", dt)
    if warnings:
        res.summary.setdefault("warnings", warnings)
    return res


def _check_status(model, params, method, dt, status, t_stop, ts, ys, names, warnings):
    """Raise for a run cancelled (:class:`Cancelled`), diverged or whose step underflowed; warn of
    one whose storage filled up before its end."""
    if status == Status.CANCELLED:
        raise Cancelled(f"{model.name}: run cancelled at t = {t_stop:.6g} s")
    if status == Status.FULL:
        warnings.append(f"trajectory storage full: the run stopped at t = {t_stop:.6g} s, before its end")
    if status in (Status.NONFINITE, Status.UNDERFLOW):
        raise _failed(model, params, method, dt, status, float(ts[-1]), {nm: float(ys[-1, j]) for j, nm in enumerate(names)})


def _step_warnings(model, params, method, dt):
    """A warning (in a list) when a fixed step is too long for the model's fastest motion."""
    if not method.adaptive and hasattr(model, "fastest_mode"):
        from .stability import step_warning

        w = step_warning(method.name, float(model.fastest_mode(params)), dt)
        if w:
            return [w]
    return []


def _failed(model, params, method, dt, status, t, last):
    """The SimulationError of a run that diverged or whose step underflowed (at t, in state last)."""
    advice = model.advice(params, method, dt) if hasattr(model, "advice") else ""
    return SimulationError(
        f"{model.name}: {status.text} ({method.name}, " + (f"dt = {dt:g} s)" if dt is not None else "first step chosen)"),
        t=t, state=last,
        advice=advice or "the step is probably too long for the model's fastest motion: try a step 4x smaller or method dopri5",
    )


def _run_growing(model, method, outputs, cap, max_events, arithmetic, pk, t_end, dt, rtol, atol, dt_max):
    """Run, again with more storage or a longer event log while the run needs them.  Returns the
    Runner (its buffers hold the run) and what it returned."""
    runner = None
    b = _BUDGET.get()
    most = 50_000_000 if b is None or b.max_steps is None else int(b.max_steps) + 3
    cap = min(cap, most)
    while True:
        if runner is None or runner.cap != cap or runner.max_events != max_events:
            runner = Runner(model, method, outputs, cap, max_events, arithmetic)
        got = runner(pk, t_end, dt if dt is not None else 0.0, rtol, atol, dt_max)
        status, n_e = got[0], got[2]
        if status == Status.FULL and cap < most:
            cap = min(cap * 4, most)
            continue
        if status == Status.FULL and b is not None and b.max_steps is not None:
            raise StepCap("t_end", t_end, f"a run of at most {b.max_steps:,} steps here (its {method.name} steps "
                                          f"reached t = {float(got[3]):.6g} s): a shorter run, or the CLI",
                          t0=float(pk.t0), t_reached=float(got[3]), steps=int(got[4]))
        if n_e > max_events and max_events < MAX_EVENT_LOG:
            max_events = min(8 * max_events, MAX_EVENT_LOG)  # the log filled up: run again, none lost
            continue
        return runner, got


def _columns(model, ys, outputs):
    """The Result's columns (the state, then the outputs if stored) and their units."""
    n = model.n_pos + model.n_vel
    columns = {v.name: ys[:, j].copy() for j, v in enumerate(model.state_vars)}
    units = {v.name: v.unit for v in model.state_vars}
    if outputs and model.outputs:
        out = ys[:, n:]
        for j, v in enumerate(model.outputs):
            columns[v.name] = out[:, j].copy()
            units[v.name] = v.unit
    return columns, units


def _in_arithmetic(ar, run):
    """``run`` called with its arguments as the arithmetic's numbers (float arrays become object arrays)."""

    def converted(*args):
        out = []
        for a in args:
            if isinstance(a, np.ndarray) and a.dtype == np.float64:
                out.append(ar.array(a))
            elif isinstance(a, float):
                out.append(ar.number(a))
            else:
                out.append(a)
        return run(*out)

    return converted
