"""Reference problem with closed-form solutions, for testing the core.

Description
    One degree of freedom: ``a = f - k x - c v`` (``f`` is ``accel_mps2``, ``k`` is
    ``k_ps2``, ``c`` is ``c_ps``).  With k = c = 0 it is free fall with constant
    thrust (f = F/m - g); with c = 0 an undamped harmonic oscillator
    (k = omega^2); with k = 0 the speed decays exponentially (dv/dt = -c v).
State
    x (m), v (m/s).
Parameters
    See :class:`ReferenceParams`.
Forces
    constant f, spring -k x, damper -c v (per unit mass).
Events
    ``ground``: x falls through ``ground_m`` (only when ``ground_m`` is set).
Source article
    Part 1's free fall and part 2's spring and damper, reduced to closed forms.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.jit import njit
from ..core.model import EventSpec, Model, Packed, Var
from ..core.params import Params, param

F, K, C, GROUND, USE_GROUND = 0, 1, 2, 3, 4


@njit(cache=True)
def deriv(t, y, p, tab, a):
    x = y[0]
    v = y[1]
    a[0] = p[F] - p[K] * x - p[C] * v


@njit(cache=True)
def events(t, y, p, tab, g):
    g[0] = y[0] - p[GROUND] if p[USE_GROUND] > 0 else 1.0


@njit(cache=True)
def outputs(t, y, p, tab, o):
    o[0] = 0.5 * y[1] ** 2 + 0.5 * p[K] * y[0] ** 2  # energy per unit mass


@dataclass(frozen=True)
class ReferenceParams(Params):
    accel_mps2: float = param(0.0, "m/s^2", lo=-1e6, hi=1e6, help="constant acceleration", label="Constant acceleration")
    k_ps2: float = param(0.0, "1/s^2", hi=1e12, lo=0, help="spring constant per unit mass", label="Spring per unit mass")
    c_ps: float = param(0.0, "1/s", hi=1e12, lo=0, help="damping per unit mass", label="Damping per unit mass")
    x0_m: float = param(0.0, "m", lo=-1e9, hi=1e9, help="initial position", label="Start position")
    v0_mps: float = param(0.0, "m/s", lo=-1e9, hi=1e9, help="initial speed", label="Start speed")
    ground_m: float | None = param(None, "m", lo=-1e9, hi=1e9, help="height of the ground event (None: no ground)", label="Ground height")
    t_end_s: float = param(10.0, "s", hi=1e9, lo=0, lo_open=True, help="end time")


class ReferenceModel(Model):
    name = "reference"
    module = __name__
    positions = (Var("x", "m"),)
    speeds = (Var("v", "m/s"),)
    events = (EventSpec("ground", direction=-1, terminal=True),)
    outputs = (Var("energy", "J/kg"),)
    Params = ReferenceParams

    def pack(self, prm: ReferenceParams) -> Packed:
        p = np.array([prm.accel_mps2, prm.k_ps2, prm.c_ps, prm.ground_m or 0.0, prm.ground_m is not None])
        return Packed(p=p, tab=np.zeros((2, 2)), y0=np.array([prm.x0_m, prm.v0_mps]), t1=prm.t_end_s)

    def time_scales(self, prm: ReferenceParams) -> list:
        """The spring's period (none without a spring)."""
        from ..core.checks import period

        return [period("the spring's period", 2.0 * math.pi / math.sqrt(prm.k_ps2))] if prm.k_ps2 > 0 else []


MODEL = ReferenceModel()


def run(params: ReferenceParams | None = None, method=None, dt=None):
    """One run of the reference problem; ``result.summary`` names the method and step.

    A fresh install's first run is interpreted while the compiled code builds; later runs are
    compiled (:func:`~motionsim.core.simulate.simulate`)."""
    from ..core.simulate import simulate

    method, dt = method or "rk4", dt or 0.01
    res = simulate(MODEL, params if params is not None else ReferenceParams(), method=method, dt=dt)
    res.summary = {**MODEL.summary(res), "method": method, "dt_s": dt}
    return res
