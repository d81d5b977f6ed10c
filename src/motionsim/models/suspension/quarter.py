"""Quarter car: body and wheel masses, suspension spring and damper, a tyre that never pulls.

Description
    Part 2's single wheel made two-mass: the body (sprung mass) sits on the
    suspension spring and shock absorber, which sit on the wheel (unsprung
    mass), which sits on the tyre, a spring (and optional damper) between the
    wheel and the road. The tyre force never pulls: when the wheel rises above
    the road surface it flies, and the time off the road is recorded (events
    ``lift_off`` and ``touch_down``). The road input is the road's height and
    slope times speed under the wheel (a table, the seed's interpolation).
State
    zb, zw (m, body and wheel heights, up positive; the suspension spring is
    at its free length when zb = zw, the tyre touches the road when zw equals
    the road height), vb, vw (m/s).
Parameters
    See :class:`QuarterCarParams`; defaults: listing 2's body, spring and damper
    (500 kg, 100 kN/m, 2000 N s/m) on a 60 kg wheel and a 200 kN/m tyre
    (wheel hop near 11 Hz, which needs a step near 0.01 s: the listing's
    0.05 s is unstable and the step check says so).
Forces
    suspension ks (zw - zb) + cs (vw - vb) up on the body and down on the wheel;
    tyre max(0, kt (zr - zw) + ct (vr - vw)) up on the wheel while zw < zr,
    0 while the wheel is off the road; gravity on both masses.
Events
    lift_off (the wheel leaves the road), touch_down (it lands again).
Source article
    S. P. Smith, "Simulation of Motion", part 2 (BYTE 1977): the single-wheel
    suspension; the wheel that can leave the road is the series' "where a model
    would go further".
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...core.errors import InputError
from ...core.jit import njit
from ...core.model import EventSpec, Packed, Var
from ...core.params import param
from ...core.tables import lookup, slope
from . import ride
from .common import CarModel, check_sag, end_time, road_of
from .single import SuspensionParams

MB, MW, KS, CS, KT, CT, G, U, X0, TSTAT, SSTAT = range(11)
N_P = 11


@njit(cache=True)
def forces(t, y, p, tab):
    """Suspension force (up on the body), tyre force (up on the wheel), road height and rate."""
    x = p[X0] + p[U] * t
    zr = lookup(tab, 1, x, False)
    vr = slope(tab, 1, x) * p[U]
    fs = p[KS] * (y[1] - y[0]) + p[CS] * (y[3] - y[2])
    ft = 0.0
    if y[1] < zr:
        ft = p[KT] * (zr - y[1]) + p[CT] * (vr - y[3])
        if ft < 0.0:
            ft = 0.0  # the tyre never pulls
    return fs, ft, zr, vr


@njit(cache=True)
def deriv(t, y, p, tab, a):
    fs, ft, zr, vr = forces(t, y, p, tab)
    a[0] = fs / p[MB] - p[G]
    a[1] = (ft - fs) / p[MW] - p[G]


@njit(cache=True)
def events(t, y, p, tab, g):
    x = p[X0] + p[U] * t
    g[0] = lookup(tab, 1, x, False) - y[1]  # tyre compression: falls through 0 at lift-off
    g[1] = g[0]


@njit(cache=True)
def outputs(t, y, p, tab, o):
    fs, ft, zr, vr = forces(t, y, p, tab)
    o[0] = fs / p[MB] - p[G]  # body acceleration
    o[1] = zr
    o[2] = (y[0] - y[1]) - p[SSTAT]  # suspension travel from static (extension positive)
    o[3] = ft  # tyre load
    o[4] = ft - p[TSTAT]  # dynamic tyre load
    o[5] = 1.0 if y[1] < zr else 0.0  # wheel on the road
    o[6] = p[X0] + p[U] * t


@dataclass(frozen=True)
class QuarterCarParams(SuspensionParams):
    wheel_mass_kg: float = param(60.0, "kg", lo=0, lo_open=True, hi=1e5, help="unsprung mass: wheel, tyre, brake, half the links")
    tyre_stiffness_npm: float = param(200000.0, "N/m", lo=0, lo_open=True, hi=1e9, help="tyre vertical stiffness")
    tyre_damping_nspm: float = param(0.0, "N s/m", lo=0, hi=1e8, help="tyre damping (acts only while the tyre touches the road)",
                                     advanced=True)


class QuarterCarModel(CarModel):
    name = "quarter_car"
    module = __name__
    kind = "quarter"
    speed_index = U
    start_index = X0
    positions = (Var("zb", "m", "body height"), Var("zw", "m", "wheel height"))
    speeds = (Var("vb", "m/s"), Var("vw", "m/s"))
    events = (EventSpec("lift_off", direction=-1, help="the wheel leaves the road"),
              EventSpec("touch_down", direction=1, help="the wheel lands"))
    outputs = (
        Var("body_accel", "m/s^2"), Var("road", "m"), Var("travel", "m", "suspension extension from static"),
        Var("tyre_load", "N"), Var("dynamic_tyre_load", "N"), Var("contact", ""), Var("x", "m"),
    )
    Params = QuarterCarParams
    mode_names = ("body bounce", "wheel hop")
    wheel_contacts = (("wheel", "lift_off", "touch_down"),)
    travel_columns = ("travel",)
    tyre_columns = ("dynamic_tyre_load",)

    def pack(self, prm: QuarterCarParams) -> Packed:
        if prm.wheel_speed != "slope":
            raise InputError("wheel_speed", prm.wheel_speed, "slope (the backward difference is listing 2's single-mass quirk)")
        road = road_of(prm)
        mb, mw, g = prm.mass, prm.wheel_mass_kg, prm.gravity_mps2
        check_sag("spring_npm", prm.spring_npm, mb * g, "the body's weight")
        check_sag("tyre_stiffness_npm", prm.tyre_stiffness_npm, (mb + mw) * g, "the weight of body and wheel")
        p = np.zeros(N_P)
        p[MB], p[MW], p[KS], p[CS], p[KT], p[CT] = mb, mw, prm.spring_npm, prm.damper_nspm, prm.tyre_stiffness_npm, prm.tyre_damping_nspm
        p[G], p[U], p[X0] = g, prm.speed_mps, prm.start_m
        p[TSTAT] = (mb + mw) * g
        p[SSTAT] = -mb * g / prm.spring_npm
        pk = Packed(p=p, tab=road.table.data, y0=np.zeros(4), t1=end_time(prm, road),
                    notes=[f"road: {road.note}"] + ([f"load {prm.load_kg:g} kg added to the body"] if prm.load_kg else []))
        pk.road = road
        y0 = self.static_state(pk, prm.start_m)
        y0[0] += prm.initial_offset_m
        pk.y0 = y0
        return pk

    def static_state(self, pk, x):
        zr = float(lookup(pk.tab, 1, x, False))
        p = pk.p
        guess = np.array([zr - p[TSTAT] / p[KT] + p[SSTAT], zr - p[TSTAT] / p[KT], 0.0, 0.0])
        return ride.equilibrium(self, pk, x, guess)


MODEL = ride.register(QuarterCarModel())


def run(params=None, method=None, dt=None, **options):
    """Run the quarter car (or the model of whatever suspension Params are given); see :func:`.ride.run_ride`.

    A fresh install's first run is interpreted while the compiled code builds; later runs are
    compiled (:func:`~motionsim.core.simulate.simulate`).
    """
    return ride.run_ride(params if params is not None else QuarterCarParams(), method=method, dt=dt, **options)
