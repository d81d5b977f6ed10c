"""Half car: bounce and pitch of the body on front and rear suspensions, the rear wheel a wheelbase behind.

Description
    The body is a rigid beam with mass m and pitch inertia m r^2 (r the radius
    of gyration) about its centre of gravity; the front axle is a distance a
    ahead of the CG, the rear axle b behind, each with its spring and shock
    absorber. The front wheel meets the road at x, the rear wheel at x - (a + b),
    a wheelbase (and (a + b) / speed seconds) later. Each wheel is a mass on a
    tyre that never pulls (``wheels="tyre"``, time off the road recorded), or
    follows the road exactly like part 2's single wheel (``wheels="road"``: the
    two-degree-of-freedom bounce-pitch model). A load (a box in the back seat)
    adds its mass at its position: the CG moves toward it, a and b change, and
    the pitch inertia grows by the parallel-axis terms. Comfort is evaluated at
    the seat (``seat_position_m`` ahead of the unloaded CG).
State
    z (m, CG height, up positive), theta (rad, pitch, nose up positive),
    zwf, zwr (m, wheel heights; unused with wheels="road"), and their speeds.
Parameters
    See :class:`HalfCarParams` (per axle: spring, damper, wheel mass, tyre).
Forces
    front strut Ff = kf (uf - (z + a theta)) + cf (u'f - (z' + a theta')),
    rear Fr = kr (ur - (z - b theta)) + cr (u'r - (z' - b theta')), with u the
    wheel (or road) height; bounce m z'' = Ff + Fr - m g; pitch
    I theta'' = a Ff - b Fr; wheels as in :mod:`.quarter`.
Events
    lift_front, land_front, lift_rear, land_rear (wheels="tyre").
Source article
    S. P. Smith, "Simulation of Motion" (BYTE 1977-78): part 2's suspension
    with parts 3 and 4's rotation (pitch) added, as the series suggests.
"""

from __future__ import annotations

import math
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

(M, I, A, B, KF, KR, CF, CR, MWF, MWR, KTF, KTR, CTF, CTR, G, U, X0, RIGID, SEAT,
 SSF, SSR, TSF, TSR) = range(23)
N_P = 23


@njit(cache=True)
def tyre(k, c, zr, vr, zw, vw):
    if zw >= zr:
        return 0.0
    f = k * (zr - zw) + c * (vr - vw)
    return f if f > 0.0 else 0.0  # the tyre never pulls


@njit(cache=True)
def forces(t, y, p, tab, out):
    """out: Ff, Fr (struts, up on the body), tyre front, tyre rear, zrf, zrr."""
    xf = p[X0] + p[U] * t
    xr = xf - (p[A] + p[B])
    zrf = lookup(tab, 1, xf, False)
    zrr = lookup(tab, 1, xr, False)
    vrf = slope(tab, 1, xf) * p[U]
    vrr = slope(tab, 1, xr) * p[U]
    if p[RIGID] > 0.0:
        uf, vuf, ur, vur = zrf, vrf, zrr, vrr
    else:
        uf, vuf, ur, vur = y[2], y[6], y[3], y[7]
    zbf = y[0] + p[A] * y[1]
    vbf = y[4] + p[A] * y[5]
    zbr = y[0] - p[B] * y[1]
    vbr = y[4] - p[B] * y[5]
    out[0] = p[KF] * (uf - zbf) + p[CF] * (vuf - vbf)
    out[1] = p[KR] * (ur - zbr) + p[CR] * (vur - vbr)
    if p[RIGID] > 0.0:
        out[2] = out[0] + p[MWF] * p[G]
        out[3] = out[1] + p[MWR] * p[G]
    else:
        out[2] = tyre(p[KTF], p[CTF], zrf, vrf, y[2], y[6])
        out[3] = tyre(p[KTR], p[CTR], zrr, vrr, y[3], y[7])
    out[4] = zrf
    out[5] = zrr
    out[6] = zbf - uf
    out[7] = zbr - ur


@njit(cache=True)
def deriv(t, y, p, tab, a):
    f = np.empty(8)
    forces(t, y, p, tab, f)
    a[0] = (f[0] + f[1]) / p[M] - p[G]
    a[1] = (p[A] * f[0] - p[B] * f[1]) / p[I]
    if p[RIGID] > 0.0:
        a[2] = 0.0
        a[3] = 0.0
    else:
        a[2] = (f[2] - f[0]) / p[MWF] - p[G]
        a[3] = (f[3] - f[1]) / p[MWR] - p[G]


@njit(cache=True)
def events(t, y, p, tab, g):
    if p[RIGID] > 0.0:
        for k in range(4):
            g[k] = 1.0
        return
    xf = p[X0] + p[U] * t
    xr = xf - (p[A] + p[B])
    g[0] = lookup(tab, 1, xf, False) - y[2]
    g[1] = g[0]
    g[2] = lookup(tab, 1, xr, False) - y[3]
    g[3] = g[2]


@njit(cache=True)
def outputs(t, y, p, tab, o):
    f = np.empty(8)
    forces(t, y, p, tab, f)
    az = (f[0] + f[1]) / p[M] - p[G]
    al = (p[A] * f[0] - p[B] * f[1]) / p[I]
    o[0] = az + p[SEAT] * al  # vertical acceleration at the seat
    o[1] = az
    o[2] = al
    o[3] = f[4]
    o[4] = f[5]
    o[5] = f[6] - p[SSF]
    o[6] = f[7] - p[SSR]
    o[7] = f[2]
    o[8] = f[3]
    o[9] = f[2] - p[TSF]
    o[10] = f[3] - p[TSR]
    o[11] = 1.0 if (p[RIGID] > 0.0 or y[2] < f[4]) else 0.0
    o[12] = 1.0 if (p[RIGID] > 0.0 or y[3] < f[5]) else 0.0
    o[13] = p[X0] + p[U] * t


WHEELS = ("tyre", "road")


@dataclass(frozen=True)
class HalfCarParams(SuspensionParams):
    body_mass_kg: float = param(1000.0, "kg", lo=0, lo_open=True, hi=1e6, help="body mass (two of listing 2's 500 kg corners)")
    spring_front_npm: float | None = param(None, "N/m", lo=0, lo_open=True, hi=1e9, help="front spring (default: spring)",
                                           label="Front spring")
    spring_rear_npm: float | None = param(None, "N/m", lo=0, lo_open=True, hi=1e9, help="rear spring (default: spring)",
                                          label="Rear spring")
    damper_front_nspm: float | None = param(None, "N s/m", lo=0, hi=1e8, help="front damper (default: damper)", label="Front damper")
    damper_rear_nspm: float | None = param(None, "N s/m", lo=0, hi=1e8, help="rear damper (default: damper)", label="Rear damper")
    cg_to_front_m: float = param(1.1, "m", hi=10, lo=0, lo_open=True, help="a: front axle ahead of the CG", label="CG to front axle")
    cg_to_rear_m: float = param(1.5, "m", hi=10, lo=0, lo_open=True, help="b: rear axle behind the CG", label="CG to rear axle")
    radius_of_gyration_m: float = param(1.2, "m", hi=10, lo=0, lo_open=True, help="pitch radius of gyration (I = m r^2)",
                                        label="Pitch radius of gyration")
    wheel_mass_kg: float = param(60.0, "kg", lo=0, lo_open=True, hi=1e5, help="each wheel's unsprung mass")
    tyre_stiffness_npm: float = param(200000.0, "N/m", lo=0, lo_open=True, hi=1e9, help="each tyre's vertical stiffness")
    tyre_damping_nspm: float = param(0.0, "N s/m", lo=0, hi=1e8, help="each tyre's damping", advanced=True)
    wheels: str = param("tyre", "", choices=WHEELS, help="tyre: wheel masses on tyres; road: wheels follow the road (2 DOF)",
                        label="Wheels (tyres or road)")
    load_position_m: float = param(-0.8, "m", lo=-10, hi=10,
                                   help="where the load sits, ahead of the CG (negative: behind it; the default is the back seat)",
                                       label="Load ahead of the CG")
    seat_position_m: float = param(0.0, "m", lo=-10, hi=10, help="where comfort is evaluated, ahead of the CG",
                                   label="Seat ahead of the CG")

    def geometry(self):
        """Mass, inertia, a, b, seat position with the load in place."""
        m0 = self.body_mass_kg
        ml = self.load_kg
        m = m0 + ml
        d = ml * self.load_position_m / m  # CG shift forward
        inertia = m0 * self.radius_of_gyration_m ** 2 + m0 * d * d + ml * (self.load_position_m - d) ** 2
        a = self.cg_to_front_m - d
        b = self.cg_to_rear_m + d
        if a <= 0 or b <= 0:
            raise InputError("load_position_m", self.load_position_m, "a load that leaves the CG between the axles")
        return m, inertia, a, b, self.seat_position_m - d


class HalfCarModel(CarModel):
    name = "half_car"
    module = __name__
    kind = "half"
    speed_index = U
    start_index = X0
    positions = (Var("z", "m", "CG height"), Var("theta", "rad", "pitch, nose up"),
                 Var("zwf", "m"), Var("zwr", "m"))
    speeds = (Var("vz", "m/s"), Var("omega", "rad/s"), Var("vwf", "m/s"), Var("vwr", "m/s"))
    events = (EventSpec("lift_front", -1), EventSpec("land_front", 1),
              EventSpec("lift_rear", -1), EventSpec("land_rear", 1))
    outputs = (
        Var("body_accel", "m/s^2", "vertical acceleration at the seat"), Var("cg_accel", "m/s^2"),
        Var("pitch_accel", "rad/s^2"), Var("road_front", "m"), Var("road_rear", "m"),
        Var("travel_front", "m"), Var("travel_rear", "m"), Var("tyre_load_front", "N"), Var("tyre_load_rear", "N"),
        Var("dynamic_tyre_load_front", "N"), Var("dynamic_tyre_load_rear", "N"),
        Var("contact_front", ""), Var("contact_rear", ""), Var("x", "m"),
    )
    Params = HalfCarParams
    mode_names = ("bounce", "pitch", "front wheel hop", "rear wheel hop")
    wheel_contacts = (("front wheel", "lift_front", "land_front"), ("rear wheel", "lift_rear", "land_rear"))
    travel_columns = ("travel_front", "travel_rear")
    tyre_columns = ("dynamic_tyre_load_front", "dynamic_tyre_load_rear")

    def pack(self, prm: HalfCarParams) -> Packed:
        if prm.wheel_speed != "slope":
            raise InputError("wheel_speed", prm.wheel_speed, "slope (the backward difference is listing 2's single-mass quirk)")
        road = road_of(prm)
        m, inertia, a, b, seat = prm.geometry()
        p = np.zeros(N_P)
        p[M], p[I], p[A], p[B] = m, inertia, a, b
        p[KF] = prm.spring_front_npm if prm.spring_front_npm is not None else prm.spring_npm
        p[KR] = prm.spring_rear_npm if prm.spring_rear_npm is not None else prm.spring_npm
        p[CF] = prm.damper_front_nspm if prm.damper_front_nspm is not None else prm.damper_nspm
        p[CR] = prm.damper_rear_nspm if prm.damper_rear_nspm is not None else prm.damper_nspm
        p[MWF] = p[MWR] = prm.wheel_mass_kg
        p[KTF] = p[KTR] = prm.tyre_stiffness_npm
        p[CTF] = p[CTR] = prm.tyre_damping_nspm
        p[G], p[U], p[X0] = prm.gravity_mps2, prm.speed_mps, prm.start_m
        p[RIGID] = 1.0 if prm.wheels == "road" else 0.0
        w = m * prm.gravity_mps2
        ff, fr = w * b / (a + b), w * a / (a + b)
        check_sag("spring_front_npm" if prm.spring_front_npm is not None else "spring_npm", float(p[KF]), ff, "the front axle's load")
        check_sag("spring_rear_npm" if prm.spring_rear_npm is not None else "spring_npm", float(p[KR]), fr, "the rear axle's load")
        if prm.wheels != "road":
            wg = prm.wheel_mass_kg * prm.gravity_mps2
            check_sag("tyre_stiffness_npm", prm.tyre_stiffness_npm, max(ff, fr) + wg, "the heavier axle and its wheel")
        p[SEAT] = seat
        notes = [f"road: {road.note}", f"a = {a:.4g} m, b = {b:.4g} m, I = {inertia:.5g} kg m^2 (with the load)"]
        pk = Packed(p=p, tab=road.table.data, y0=np.zeros(8), t1=end_time(prm, road), notes=notes)
        pk.road = road
        y0 = self.static_state(pk, prm.start_m)
        # static strut deflections and tyre loads, from the equilibrium itself
        f = np.empty(8)
        q = p.copy()
        q[U] = 0.0
        forces(0.0, y0, q, pk.tab, f)
        p[SSF], p[SSR], p[TSF], p[TSR] = f[6], f[7], f[2], f[3]
        y0[0] += prm.initial_offset_m
        pk.y0 = y0
        return pk

    def static_state(self, pk, x):
        p = pk.p
        zf = float(lookup(pk.tab, 1, x, False))
        zr = float(lookup(pk.tab, 1, x - p[A] - p[B], False))
        w = p[M] * p[G]
        ff, fr = w * p[B] / (p[A] + p[B]), w * p[A] / (p[A] + p[B])
        wf = zf - (ff + p[MWF] * p[G]) / p[KTF] if p[RIGID] == 0 else zf
        wr = zr - (fr + p[MWR] * p[G]) / p[KTR] if p[RIGID] == 0 else zr
        bf, br = wf - ff / p[KF], wr - fr / p[KR]
        th = (bf - br) / (p[A] + p[B])
        guess = np.array([br + p[B] * th, th, wf, wr, 0, 0, 0, 0], float)
        return ride.equilibrium(self, pk, x, guess, n_free=2 if p[RIGID] > 0 else 4)

    def mode_scale(self, pk):
        """Pitch weighted by the radius of gyration, so that a mode is named by its largest motion."""
        scale = np.ones(self.n_pos)
        scale[1] = math.sqrt(pk.p[I] / pk.p[M])  # radius of gyration
        return scale

    def rear_lag_m(self, pk):
        """The wheelbase: the rear wheel meets the road a + b behind the front one."""
        return pk.p[A] + pk.p[B]

    def wheels_follow_road(self, pk):
        return pk.p[RIGID] > 0


MODEL = ride.register(HalfCarModel())


def run(params=None, method=None, dt=None, **options):
    """Run the half car (or the model of whatever suspension Params are given); see :func:`.ride.run_ride`.

    A half car's result also holds its axles (``meta["axles"]``: the CG to each axle with the load in
    place), so that a picture puts both wheels and the body's pitch where the model had them.
    A fresh install's first run is interpreted while the compiled code builds; later runs are
    compiled (:func:`~motionsim.core.simulate.simulate`).
    """
    prm = params if params is not None else HalfCarParams()
    res = ride.run_ride(prm, method=method, dt=dt, **options)
    if isinstance(prm, HalfCarParams):
        _, _, a, b, seat = prm.geometry()
        res.meta["axles"] = {"cg_to_front_m": a, "cg_to_rear_m": b, "seat_m": seat}
    return res
