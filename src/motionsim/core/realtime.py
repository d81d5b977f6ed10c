"""Real-time pacing and a thin stateful stepper over the pure compiled step.

The article's point (part 1): choose the step and the print interval so that
simulated data appears when real data would.  :class:`Pacer` keeps simulated
time locked to the wall clock; :class:`Stepper` advances one model one fixed
step at a time with inputs changed between steps (thrust from a joystick).
"""

from __future__ import annotations

import time

import numpy as np

from .methods import get_method


class Pacer:
    """Say how many fixed steps are due now so that sim time tracks wall time."""

    def __init__(self, dt: float, clock=time.monotonic, max_catch_up: int = 50):
        self.dt = dt
        self.clock = clock
        self.t0 = clock()
        self.sim_time = 0.0
        self.max_catch_up = max_catch_up
        self.paused_at = None

    def due(self) -> int:
        if self.paused_at is not None:
            return 0
        wall = self.clock() - self.t0
        n = int((wall - self.sim_time) / self.dt + 1e-9)
        if n > self.max_catch_up:  # fell far behind (a stall): resynchronise rather than sprint
            self.t0 += (n - self.max_catch_up) * self.dt
            n = self.max_catch_up
        return max(n, 0)

    def advance(self, n: int = 1):
        self.sim_time += n * self.dt

    def lag(self) -> float:
        """Wall time minus simulated time (s)."""
        return (self.clock() - self.t0) - self.sim_time

    def sleep_until_next(self):
        wait = self.t0 + self.sim_time + self.dt - self.clock()
        if wait > 0:
            time.sleep(wait)

    def pause(self):
        if self.paused_at is None:
            self.paused_at = self.clock()

    def resume(self):
        if self.paused_at is not None:
            self.t0 += self.clock() - self.paused_at
            self.paused_at = None


class Stepper:
    """State of one run advanced by the model's compiled ``step_once``.

    ``p`` is the model's parameter array; a caller may change inputs in it
    (throttle, say) between steps.  Single-step methods only.  arithmetic: "first-run" (compiled,
    or interpreted while the compiled step builds: core/firstrun.py), None (compiled) or an
    :class:`~.arithmetic.Arithmetic`.
    """

    def __init__(self, model, packed, method="semi-implicit-euler", dt=0.01, arithmetic="first-run"):
        self.model = model
        self.method = get_method(method)
        if self.method.kind == "seed_abm4" or self.method.adaptive:
            from .errors import InputError

            raise InputError("method", self.method.name, "a single-step fixed-step method for real time")
        if arithmetic == "first-run":  # the compiled step, or interpreted while it builds (core/firstrun.py)
            from .firstrun import stepper_kernels

            self.kern = stepper_kernels(model)
        else:
            self.kern = model.kernels() if arithmetic is None else arithmetic.kernels(model)
        self.p = packed.p.copy()
        self.tab = packed.tab
        self.y = np.asarray(packed.y0, float).copy()
        self.t = packed.t0
        self.dt = dt
        self._arrays = self.method.tableau_arrays()
        self._y1 = np.empty_like(self.y)
        n_ev = max(len(model.events), 1)
        self._g0 = np.empty(n_ev)
        self._g1 = np.empty(n_ev)
        self.kern.events_at(self.t, self.y, self.p, self.tab, self._g0)

    def step(self):
        """Advance one step; return the names of events crossed in it (no location)."""
        A, b, c, berr = self._arrays
        self.kern.step_once(self.t, self.y, self.dt, self.p, self.tab, self.method.kind_code, A, b, c, berr, self._y1)
        self.t += self.dt
        self.kern.events_at(self.t, self._y1, self.p, self.tab, self._g1)
        crossed = []
        for k, spec in enumerate(self.model.events):
            g0, g1 = self._g0[k], self._g1[k]
            up = g0 < 0 <= g1
            down = g0 > 0 >= g1
            if (spec.direction > 0 and up) or (spec.direction < 0 and down) or (spec.direction == 0 and (up or down)):
                crossed.append(spec.name)
        self.y, self._y1 = self._y1, self.y
        self._g0, self._g1 = self._g1, self._g0
        return crossed

    def state(self) -> dict:
        return {v.name: float(self.y[i]) for i, v in enumerate(self.model.state_vars)}
