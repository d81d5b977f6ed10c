"""Part 2's automobile suspension: one body on a spring and shock absorber, the wheel following the road.

Description
    The seed's model (listing 2): the body moves up and down on a spring and a
    shock absorber whose lower end (the wheel) follows the road exactly while
    the car drives at a constant forward speed; the road height comes from a
    table interpolated with the seed's 2-point rule. The wheel's vertical speed
    is the road's slope times the forward speed (modern, exact for the
    piecewise-linear road) or, as the listing does it, the backward difference
    of two road heights one step apart (``wheel_speed="difference"``, needs the
    step in ``difference_step_s``). ``motionsim classic suspension`` is this model
    with ``seed-abm4`` (history copied), the difference, g = 9.8 and the
    listing's constants. This module is also the front end of the program
    ``suspension``: :func:`run` accepts the parameters of this model, of the
    quarter car (:mod:`.quarter`) and of the half car (:mod:`.half`).
State
    z (m, body height; up positive; the spring is at its free length when
    z equals the road height), v (m/s).
Parameters
    See :class:`SuspensionParams` (SI units; the spring and damper constants
    are positive: the listing stores K1 = -spring, K2 = -damper).
Forces
    spring (z - road) * (-k) / m, damper (v - wheel speed) * (-c) / m, gravity -g:
    listing 2 lines 291-300, F1 = (P - I1) * K1 / M, F2 = (S - I2) * K2 / M,
    A = F1 + F2 - 9.8.
Events
    none (the run ends when the car reaches the end of the road table, as the
    listing does).
Source article
    S. P. Smith, "Simulation of Motion, part 2: an automobile suspension",
    BYTE 1977; listing 2 "Automobile Suspension Simulator", tables 1 and 2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...core.jit import njit
from ...core.model import Packed, Var
from ...core.params import Params, param
from ...core.tables import lookup, slope
from . import ride
from .common import CarModel, check_sag, end_time, road_of
from .roads import ISO_LENGTH, SHAPE_LENGTH

# indices into p
M, K, C, G, U, X0, DT, DIFF, ZSTAT = range(9)
N_P = 9


@njit(cache=True)
def road_input(t, p, tab):
    """Road height under the wheel and the wheel's vertical speed at time t."""
    x = p[X0] + p[U] * t
    zr = lookup(tab, 1, x, False)
    if p[DIFF] > 0.0:
        # listing 2 lines 183 and 284: I2 = (Y - I1) / D, I1 the previous step's road
        # height (0 before the first step, line 175)
        if t < 0.5 * p[DT]:
            prev = 0.0
        else:
            prev = lookup(tab, 1, x - p[U] * p[DT], False)
        vr = (zr - prev) / p[DT]
    else:
        vr = slope(tab, 1, x) * p[U]
    return zr, vr


@njit(cache=True)
def deriv(t, y, p, tab, a):
    zr, vr = road_input(t, p, tab)
    _accel(y, p, zr, vr, a)


@njit(cache=True)
def _accel(y, p, zr, vr, a):
    f1 = (y[0] - zr) * (-p[K]) / p[M]  # spring (listing: F1 = (P - I1) * K1 / M)
    f2 = (y[1] - vr) * (-p[C]) / p[M]  # shock absorber (F2 = (S - I2) * K2 / M)
    a[0] = f1 + f2 - p[G]


@njit(cache=True)
def events(t, y, p, tab, g):
    g[0] = 1.0


@njit(cache=True)
def outputs(t, y, p, tab, o):
    zr, vr = road_input(t, p, tab)
    _outputs_of(t, y, p, zr, vr, o)


@njit(cache=True)
def deriv_outputs(t, y, p, tab, a, o):
    """deriv and outputs at one state from one look at the road (the compiled driver takes the
    outputs at each step's end with the step's last derivative)."""
    zr, vr = road_input(t, p, tab)
    _accel(y, p, zr, vr, a)
    _outputs_of(t, y, p, zr, vr, o)


@njit(cache=True)
def _outputs_of(t, y, p, zr, vr, o):
    force = p[K] * (zr - y[0]) + p[C] * (vr - y[1])  # spring + damper on the body (= road on wheel)
    o[0] = force / p[M] - p[G]  # body acceleration
    o[1] = zr
    o[2] = vr
    o[3] = (y[0] - zr) - p[ZSTAT]  # suspension travel from static (extension positive)
    o[4] = force  # road (tyre) load
    o[5] = force - p[M] * p[G]  # dynamic tyre load
    o[6] = p[X0] + p[U] * t


WHEEL_SPEEDS = ("slope", "difference")


@dataclass(frozen=True)
class SuspensionParams(Params):
    body_mass_kg: float = param(500.0, "kg", lo=0, lo_open=True, hi=1e6, help="mass supported by the spring (listing: M = 500)")
    spring_npm: float = param(100000.0, "N/m", lo=0, lo_open=True, hi=1e9, help="spring constant (listing: K1 = -100000)",
                              label="Spring constant")
    damper_nspm: float = param(2000.0, "N s/m", lo=0, hi=1e8, help="shock absorber damping constant (listing: K2 = -2000)",
                               label="Shock absorber damping")
    speed_mps: float = param(10.0, "m/s", hi=100, lo=0, lo_open=True, help="forward speed (listing: U = 10)")
    load_kg: float = param(0.0, "kg", lo=0, hi=1e6,
                           help="extra load on the body, e.g. a box in the back seat (the half car carries it at load_position_m)",
                               label="Load carried")
    gravity_mps2: float = param(9.80665, "m/s^2", hi=100, lo=0, help="gravitational acceleration (listing: 9.8)", advanced=True)
    road: str = param("seed", "", help=("the road: seed (part 2's table 2), a CSV file (x_m,height_m), bump, pothole, step, washboard "
                                    "(e.g. bump:height=0.05,length=1,at=10), or iso-A ... iso-H (ISO 8608 random road)"))
    road_length_m: float | None = param(None, "m", lo=0, lo_open=True, hi=100_000,
                                        help=f"length of a generated road (default {SHAPE_LENGTH:g} m for a shape, "
                                             f"{ISO_LENGTH:g} m for an ISO road)", label="Road length")
    road_seed: int = param(0, "", lo=0, help="random seed of an ISO 8608 road", label="Random road seed")
    start_m: float = param(0.0, "m", lo=-1e5, hi=1e5, help="position along the road at t = 0",
                           label="Start position on the road", advanced=True)
    initial_offset_m: float = param(0.0, "m", lo=-1, hi=1, help="body displaced from static equilibrium at t = 0 (free decay)",
                                    label="Start offset from rest")
    t_end_s: float | None = param(None, "s", hi=1e5, lo=0, lo_open=True, help="end time (default: when the car reaches the road's end)",
                                  label="Run length", advanced=True)
    wheel_speed: str = param("slope", "", choices=WHEEL_SPEEDS,
                             help=("the wheel's vertical speed: slope (road slope x speed) or difference (listing 2's "
                                   "backward difference; the single car only)"), label="Wheel speed rule (listing)", advanced=True)
    difference_step_s: float = param(0.05, "s", lo=0, lo_open=True,
                                     help="step of the backward difference, for wheel_speed difference (listing: D)",
                                         label="Difference step (listing)", advanced=True)

    @property
    def mass(self):
        return self.body_mass_kg + self.load_kg


class SuspensionModel(CarModel):
    name = "suspension"
    module = __name__
    kind = "single"
    speed_index = U
    start_index = X0
    positions = (Var("z", "m", "body height"),)
    speeds = (Var("v", "m/s", "body vertical speed"),)
    events = ()
    outputs = (
        Var("body_accel", "m/s^2"), Var("road", "m"), Var("wheel_speed", "m/s"),
        Var("travel", "m", "suspension extension from static"), Var("tyre_load", "N"),
        Var("dynamic_tyre_load", "N"), Var("x", "m"),
    )
    Params = SuspensionParams
    fast_rk4 = True  # its program steps by RK4, and its physics is cheap (core/kernel_step.py _step)
    mode_names = ("body bounce",)
    wheel_contacts = ()
    travel_columns = ("travel",)
    tyre_columns = ("dynamic_tyre_load",)

    def pack(self, prm: SuspensionParams) -> Packed:
        road = road_of(prm)
        m = prm.mass
        check_sag("spring_npm", prm.spring_npm, prm.gravity_mps2 * m, "the body's weight")
        zstat = -(prm.gravity_mps2 * m) / prm.spring_npm
        p = np.zeros(N_P)
        p[M], p[K], p[C], p[G], p[U], p[X0] = m, prm.spring_npm, prm.damper_nspm, prm.gravity_mps2, prm.speed_mps, prm.start_m
        p[DT] = prm.difference_step_s
        p[DIFF] = 1.0 if prm.wheel_speed == "difference" else 0.0
        p[ZSTAT] = zstat
        zr0 = float(lookup(road.table.data, 1, prm.start_m, False))
        # static equilibrium over the road at the start (listing line 170: P1 = 9.8 * M / K1)
        y0 = np.array([zr0 + zstat + prm.initial_offset_m, 0.0])
        notes = [f"road: {road.note}"]
        if prm.load_kg:
            notes.append(f"load {prm.load_kg:g} kg added to the {prm.body_mass_kg:g} kg body")
        pk = Packed(p=p, tab=road.table.data, y0=y0, t1=end_time(prm, road), notes=notes)
        pk.road = road
        return pk

    def static_state(self, pk, x):
        """Equilibrium state with the car standing at x (road flat under it)."""
        zr = float(lookup(pk.tab, 1, x, False))
        return np.array([zr + pk.p[ZSTAT], 0.0])


MODEL = ride.register(SuspensionModel())


def run(params=None, method=None, dt=None, **options):
    """Run any of the three suspension models (by the type of ``params``); see :func:`.ride.run_ride`.

    A fresh install's first run is interpreted while the compiled code builds; later runs are
    compiled (:func:`~motionsim.core.simulate.simulate`).
    """
    return ride.run_ride(params if params is not None else SuspensionParams(), method=method, dt=dt, **options)
