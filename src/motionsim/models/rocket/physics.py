"""Model rocket flight in the pitch plane (part 3, listing 3).

Description
    Three degrees of freedom in the vertical plane that holds the wind: range
    x, altitude z and body elevation theta (the direction the rocket points,
    from the horizontal).  Thrust acts along theta; drag acts against the
    velocity relative to the air; a restoring aerodynamic moment turns the body
    toward the flight elevation GAMA (weathercocking).  The rocket rides a
    launch rod first, then flies free until it returns to the ground.

    Two configurations of the same physics (``classic`` selects one):

    * modern (default): motion constrained along the rod (any length and
      angle: the rod's reaction cancels the force across it, and the rocket
      sits on the pad until thrust exceeds weight); mass falls in proportion
      to the impulse delivered; the moment uses sin(ALPHA) (equal to ALPHA
      for the article's small angles, and smooth when the rocket tumbles at
      apogee); rotation integrated for the whole flight; constant density or
      the ISA standard atmosphere; parachute at the motor's ejection delay.
    * classic (listing 3 as read in SEED-NOTES.md): no rod constraint, but no
      rotation and GAMA = THETA (the launch angle) until the altitude reaches
      the rod top; the listing's mass and inertia table; rotation not
      integrated after burnout (the angular speed is frozen when the thrust is
      zero); GAMA = ATN(W/(U+N)) + 3.14159 when U+N <= 0; degrees converted
      with 0.01745 (in ``pack``); g = 9.8.
State
    positions x (m, range, + upwind), z (m, altitude), theta (rad);
    speeds vx, vz (m/s, ground relative), q (rad/s); first-order state
    ``rod`` (m): distance travelled along the rod, frozen once the rod is
    cleared (it latches the launcher phase).
Parameters
    See :class:`RocketParams` (SI units; angles in degrees at the edge only).
Forces
    Wind N toward -x (its component along the plane; turbulent, by height:
    :mod:`.wind`), plus an optional gust G sin(2 pi t / T).  Air-relative
    velocity (vx + N, vz),
    speed V, GAMA its angle.  Drag 0.5 rho CdA V^2 against it (the seed's
    folded DRAG = C_d V^2 is CdA = 2 C_d / 1.192), plus the parachute's
    0.5 rho Cd_p A_p V^2 once deployed.  Thrust T(t) along theta (RASP curve
    or the seed's table).  Gravity (constant or WGS84's).  Moment C_m (rho/1.192) V^2 sin(theta -
    GAMA), C_m < 0, divided by the moment of inertia.
Events
    ``rod_clear`` (the rod's length travelled), ``burnout``, ``apogee``
    (vertical speed through zero), ``ejection`` (burnout + delay),
    ``deploy`` (parachute open), ``landing`` (altitude 0, terminal).
Source article
    S. P. Smith, "Simulation of Motion, part 3: Model Rockets and Other
    Flying Objects", BYTE, January 1978, listing 3 (printed as "Listing 1")
    and figure 3.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from ...core.errors import InputError
from ...core.jit import njit
from ...core.model import EventSpec, Model, Packed, Var
from ...core.tables import integral, integral_upto, lookup, lookup_upto
from ...core.vmath import floor_mod
from .figures import batch_figures, summary as run_summary
from .motordb import resolve_motor
from .recovery import (  # noqa: F401 (the slot layout, given here too)
    DEV_CDA, DEV_FIELDS, DEV_KIND, DEV_LAG, DEV_VALUE, K_AFTER, K_ALTITUDE, K_APOGEE, K_NONE, K_TIME, N_DEV,
    altitude_check, device_figures, recovery_warnings,
)
from .recovery import fill as fill_slots, slots_for as recovery_slots
from .wind import W_BLOCK_SIZE, W_MORE, gravity, pack_wind, wind_at
from .params import DESIGN_EDITS, RHO_SEED, RocketParams, classic_params  # noqa: F401 (the names physics has always given)

# ---- parameter indices ------------------------------------------------------
(MODE, GRAV, WIND, ATM, RHO_C, SITE_ALT, CDA, CM_RHO, N_DEVICES, T_EJECT, T_BURN,
 ROD_LEN, ROD_EX, ROD_EZ, MASS_FROM_IMPULSE, M_LOADED, M_PROP, I_TOT, THRUST_SCALE, Z_GROUND,
 ZETA, Z0, GUST, GUST_T, DESIGN, A_REF, D_REF, DAMP_K, MACH_DM, CD_FIXED, T_LAST_ROW, BL_K, BL_CP,
 DEV0) = range(34)
# ---- recovery devices: recovery.N_DEV slots of DEV_FIELDS entries from DEV0, slot k's at
# DEV0 + k * DEV_FIELDS (the layout in recovery.py)
WIND_BLOCK = DEV0 + N_DEV * DEV_FIELDS  # the wind's and gravity's entries (wind.py's block), then a table and a series
NP = WIND_BLOCK + W_BLOCK_SIZE
# ---- table columns ----------------------------------------------------------
C_THRUST, C_IMPULSE, C_MASS, C_INERTIA = 1, 2, 3, 4
# a rocket from its parts (DESIGN): the CG by time (the time columns fill rows 0..T_LAST_ROW), and by
# Mach number on a uniform grid of MACH_DM (row k at Mach k * MACH_DM) the normal-force slope, the CP
# and the drag coefficients
C_CG, C_CNA, C_CP, C_CD_OFF, C_CD_ON, NCOL_DESIGN = 5, 6, 7, 8, 9, 10
# ---- state ------------------------------------------------------------------
IX, IZ, ITH, IVX, IVZ, IQ, IROD, ILATCH = range(8)  # ILATCH + k: slot k's latch (N_DEV of them)
# ---- events -----------------------------------------------------------------
EV_ROD, EV_BURN, EV_APOGEE, EV_EJECT, EV_DEPLOY = range(5)  # EV_DEPLOY + k: slot k opens
EV_LAND = EV_DEPLOY + N_DEV

LATCH_SURE = 0.05  # s: a latch this long past its event no longer reads the trigger
PI_CLASSIC = 3.14159  # listing 3 lines 515 and 754
DEG_CLASSIC = 0.01745  # listing 3 line 260
NEVER = 1.0e30


@njit(cache=True)
def density(p, z):
    """Air density: constant, or the ISA troposphere / lower stratosphere."""
    return air(p, z)[0]


@njit(cache=True)
def air(p, z):
    """Air density and temperature (K): constant density at 15 C, or the ISA troposphere / lower
    stratosphere."""
    if p[ATM] < 0.5:
        return p[RHO_C], 288.15
    h = p[SITE_ALT] + z
    if h < 11000.0:
        temp = 288.15 - 0.0065 * h
        if temp < 1.0:
            temp = 1.0
        pres = 101325.0 * (temp / 288.15) ** 5.255877
    else:
        temp = 216.65
        pres = 22632.06 * math.exp(-9.80665 * (h - 11000.0) / (287.05287 * 216.65))
    return pres / (287.05287 * temp), temp


@njit(cache=True)
def by_mach(tab, col, mach, dm):
    """Linear interpolation of a column tabulated at Mach k * dm in row k (held past the last row)."""
    u = mach / dm
    last = tab.shape[0] - 1
    if u >= last:
        return tab[last, col]
    if u <= 0.0:
        return tab[0, col]
    i = int(u)
    f = u - i
    return tab[i, col] + f * (tab[i + 1, col] - tab[i, col])


@njit(cache=True)
def impulse_delivered(tab, t):
    """Impulse of the piecewise-linear thrust curve from the first row to t (exact)."""
    return integral(tab, C_THRUST, C_IMPULSE, t)


@njit(cache=True)
def motor_and_mass(t, p, tab, design):
    """Thrust, mass and pitch inertia at time t (a design's time columns end at row T_LAST_ROW)."""
    if design:
        last = int(p[T_LAST_ROW])
        thrust = lookup_upto(tab, C_THRUST, t, last) * p[THRUST_SCALE]
        m = p[M_LOADED] - p[M_PROP] * integral_upto(tab, C_THRUST, C_IMPULSE, t, last) / p[I_TOT]
        return thrust, m, lookup_upto(tab, C_INERTIA, t, last)
    thrust = lookup(tab, C_THRUST, t, False) * p[THRUST_SCALE]
    if p[MASS_FROM_IMPULSE] > 0.5:
        m = p[M_LOADED] - p[M_PROP] * impulse_delivered(tab, t) / p[I_TOT]
    else:
        m = lookup(tab, C_MASS, t, False)
    return thrust, m, lookup(tab, C_INERTIA, t, False)


@njit(cache=True)
def design_cda(p, tab, mach, thrust):
    """A design's drag area Cd(Mach) A_ref (m^2), or a given Cd on its reference area."""
    if p[CD_FIXED] > 0.0:
        return p[CD_FIXED] * p[A_REF]
    return by_mach(tab, C_CD_ON if thrust > 0.0 else C_CD_OFF, mach, p[MACH_DM]) * p[A_REF]


@njit(cache=True)
def design_moment(t, p, tab, mach, rho, v, alpha, q):
    """A design's pitch moment (N m): the corrective 0.5 rho V^2 A CN_alpha (CP - CG) sin(alpha), the
    body lift's 0.5 rho V^2 A K sin^2(alpha) about the CG, and the damping 0.5 rho A d K q|q| from the
    body's and fins' geometry."""
    lever = by_mach(tab, C_CP, mach, p[MACH_DM]) - lookup_upto(tab, C_CG, t, int(p[T_LAST_ROW]))
    # (body lift: K sin^2(alpha) at the bodies' planform centroid, ahead of the CG: it destabilises)
    k = -0.5 * rho * p[A_REF] * by_mach(tab, C_CNA, mach, p[MACH_DM]) * lever
    sa = math.sin(alpha)
    cg = lookup_upto(tab, C_CG, t, int(p[T_LAST_ROW]))
    moment = (k * v * v * sa - 0.5 * rho * p[A_REF] * p[D_REF] * p[DAMP_K] * q * abs(q)
              - 0.5 * rho * v * v * p[A_REF] * p[BL_K] * sa * abs(sa) * (p[BL_CP] - cg))
    if p[ZETA] > 0.0 and k < 0.0:
        moment -= 2.0 * p[ZETA] * math.sqrt(-k * lookup_upto(tab, C_INERTIA, t, int(p[T_LAST_ROW]))) * v * q
    return moment


@njit(cache=True)
def slot_open(k, t, y, p, g_first, g_second):
    """Recovery slot k: its event function (rising through zero as the device opens: its event, then
    its lag) and its latch's rate (1 once its event has happened).  ``g_first``, ``g_second``: the
    event functions of slots 0 and 1 (a slot may open after an earlier one).

    An event that depends on the flight (apogee; an altitude on the way down, reached once the
    rocket descends through it or, when the apogee is lower, at apogee; another device) is latched
    by a first-order state, the time since the event (as the rod's is); a time needs none."""
    b = DEV0 + k * DEV_FIELDS
    kind = p[b + DEV_KIND]
    lag = p[b + DEV_LAG]
    if kind == K_TIME:
        return t - p[b + DEV_VALUE] - lag, 0.0
    if kind == K_NONE:
        return -1.0, 0.0
    flying = y[IROD] >= p[ROD_LEN] or t > p[T_BURN]
    if kind == K_APOGEE:
        trig = -y[IVZ] if flying else -1.0
    elif kind == K_ALTITUDE:
        trig = min(p[b + DEV_VALUE] - (y[IZ] - p[Z_GROUND]), -y[IVZ]) if flying else -1.0
    else:
        trig = g_first if p[b + DEV_VALUE] < 0.5 else g_second
    d = y[ILATCH + k]
    if d > LATCH_SURE:
        return d - lag, 1.0
    # (just after the event the trigger still counts: inside the step that latches it the state's
    # interpolation is already above 0 before the event, and the event is located by the trigger)
    return min(trig, 0.0) + d - lag, (1.0 if trig >= 0.0 or d > 0.0 else 0.0)


@njit(cache=True)
def recovery(t, y, p):
    """The drag area of the recovery devices open at (t, y) (m^2), and the three slots' event
    functions and latch rates (see :func:`slot_open`)."""
    g0, r0 = slot_open(0, t, y, p, -1.0, -1.0)
    g1, r1 = slot_open(1, t, y, p, g0, -1.0)
    g2, r2 = slot_open(2, t, y, p, g0, g1)
    cda = 0.0
    if g0 >= 0.0:
        cda += p[DEV0 + DEV_CDA]
    if g1 >= 0.0:
        cda += p[DEV0 + DEV_FIELDS + DEV_CDA]
    if g2 >= 0.0:
        cda += p[DEV0 + 2 * DEV_FIELDS + DEV_CDA]
    return cda, g0, g1, g2, r0, r1, r2


@njit(cache=True)
def forces(t, y, p, tab):
    """Everything the rocket feels at (t, y).

    Returns (ax, az, qdot, roddot, gama, v_air, thrust, mass, drag, rho, temperature).
    """
    z = y[IZ]
    th = y[ITH]
    vx = y[IVX]
    vz = y[IVZ]
    classic = p[MODE] > 0.5
    design = p[DESIGN] > 0.5
    thrust, m, inertia = motor_and_mass(t, p, tab, design)
    rho, temp = air(p, z)
    wind = p[WIND] if p[WIND_BLOCK + W_MORE] == 0.0 else wind_at(t, z, p, WIND_BLOCK)
    if p[GUST] != 0.0:
        wind += p[GUST] * math.sin(2.0 * math.pi * t / p[GUST_T])
    ux = vx + wind
    uz = vz
    v2 = ux * ux + uz * uz
    v = math.sqrt(v2)
    on_rod = y[IROD] < p[ROD_LEN]
    # ---- flight elevation GAMA -------------------------------------------
    if classic and on_rod:
        gama = th  # the listing does not update G on the launcher: G = L = launch angle
    elif classic and ux != 0.0:
        gama = math.atan(uz / ux)
        if ux <= 0.0:
            gama += PI_CLASSIC
    else:
        gama = math.atan2(uz, ux) if v > 0.0 else th
    # ---- drag (body, and the parachute once open) ------------------------
    mach = v / math.sqrt(401.87430 * temp) if design else 0.0  # speed of sound sqrt(gamma R T), gamma 1.4
    cda = design_cda(p, tab, mach, thrust) if design else p[CDA]
    if p[N_DEVICES] > 0.0:
        cda += recovery(t, y, p)[0]
    drag = 0.5 * rho * cda * v2
    if classic or v == 0.0:
        cg = math.cos(gama)
        sg = math.sin(gama)
    else:
        cg = ux / v
        sg = uz / v
    fx = -drag * cg + thrust * math.cos(th)
    fz = -drag * sg + thrust * math.sin(th)
    ax = fx / m
    az = fz / m - gravity(p[GRAV], p, z, WIND_BLOCK)
    # ---- moment ------------------------------------------------------------
    if classic:
        if on_rod or thrust == 0.0:
            qdot = 0.0  # no rotation on the launcher; rotation neglected after burnout
        else:
            qdot = p[CM_RHO] * rho * v2 * (th - gama) / inertia
    elif on_rod:
        qdot = 0.0
    elif design:
        qdot = design_moment(t, p, tab, mach, rho, v, th - gama, y[IQ]) / inertia
    else:
        k = p[CM_RHO] * rho
        qdot = k * v2 * math.sin(th - gama) / inertia
        if p[ZETA] > 0.0:
            # pitch damping as a damping ratio of the weathercock oscillation (independent of speed)
            qdot -= 2.0 * p[ZETA] * math.sqrt(abs(k) / inertia) * v * y[IQ]
    # ---- the launch rod ----------------------------------------------------
    roddot = 0.0
    if on_rod:
        ex = p[ROD_EX]
        ez = p[ROD_EZ]
        if not classic:
            a_s = ax * ex + az * ez  # the rod takes the force across it
            v_s = vx * ex + vz * ez
            if y[IROD] <= 0.0 and v_s <= 0.0 and a_s < 0.0:
                a_s = 0.0  # sitting on the pad until thrust exceeds weight
            ax = a_s * ex
            az = a_s * ez
        roddot = vx * ex + vz * ez
    return ax, az, qdot, roddot, gama, v, thrust, m, drag, rho, temp


@njit(cache=True)
def deriv(t, y, p, tab, a):
    _deriv_of(forces(t, y, p, tab), a)
    _latch_rates(t, y, p, a)


@njit(cache=True)
def _latch_rates(t, y, p, a):
    if p[N_DEVICES] > 0.0:
        _, _, _, _, r0, r1, r2 = recovery(t, y, p)
        a[4] = r0
        a[5] = r1
        a[6] = r2
    else:
        a[4] = 0.0
        a[5] = 0.0
        a[6] = 0.0


@njit(cache=True)
def _deriv_of(f, a):
    ax, az, qdot, roddot, gama, v, thrust, m, drag, rho, temp = f
    a[0] = ax
    a[1] = az
    a[2] = qdot
    a[3] = roddot


@njit(cache=True)
def events(t, y, p, tab, g):
    # the distance along the rod from the positions (smooth inside a step, unlike the latched state)
    g[EV_ROD] = y[IX] * p[ROD_EX] + (y[IZ] - p[Z0]) * p[ROD_EZ] - p[ROD_LEN]
    g[EV_BURN] = t - p[T_BURN]
    # on the pad or the rod while the motor burns, a thrust dipping below the weight (Estes A8: 1.08 N at
    # 16 ms, then 0.3 N) lets the rocket hop and settle back: no apogee and no landing until it flies
    flying = y[IROD] >= p[ROD_LEN] or t > p[T_BURN]
    g[EV_APOGEE] = y[IVZ] if flying else 1.0
    g[EV_EJECT] = t - p[T_EJECT]
    if p[N_DEVICES] > 0.0:
        _, g0, g1, g2, _, _, _ = recovery(t, y, p)
        g[EV_DEPLOY] = g0
        g[EV_DEPLOY + 1] = g1
        g[EV_DEPLOY + 2] = g2
    else:
        g[EV_DEPLOY] = -1.0
        g[EV_DEPLOY + 1] = -1.0
        g[EV_DEPLOY + 2] = -1.0
    g[EV_LAND] = y[IZ] - p[Z_GROUND] if flying else 1.0


@njit(cache=True)
def outputs(t, y, p, tab, o):
    _outputs_of(y, forces(t, y, p, tab), o)


@njit(cache=True)
def deriv_outputs(t, y, p, tab, a, o):
    """deriv and outputs at one state from one evaluation of forces() (the compiled driver takes
    the outputs at each step's end with the step's last derivative)."""
    f = forces(t, y, p, tab)
    _deriv_of(f, a)
    _latch_rates(t, y, p, a)
    _outputs_of(y, f, o)


@njit(cache=True)
def _outputs_of(y, f, o):
    ax, az, qdot, roddot, gama, v, thrust, m, drag, rho, temp = f
    alpha = y[ITH] - gama
    alpha = floor_mod(alpha + math.pi, 2.0 * math.pi) - math.pi  # (alpha + pi) % 2 pi - pi
    o[0] = math.sqrt(y[IVX] ** 2 + y[IVZ] ** 2)
    o[1] = v
    o[2] = math.sqrt(ax * ax + az * az)
    o[3] = alpha * 57.29577951308232
    o[4] = gama * 57.29577951308232
    o[5] = thrust
    o[6] = m
    o[7] = drag
    o[8] = rho
    o[9] = v / math.sqrt(401.87430 * temp)



@functools.lru_cache(maxsize=32)
def _motor(spec):
    return resolve_motor(spec)


def motor_of(prm: RocketParams):
    return _motor(prm.motor)


def ejection_delay(prm: RocketParams, motor) -> float | None:
    """The delay: delay_s, else the one the motor's name gives (C6-5), else the motor's longest."""
    if motor.plugged:
        if prm.delay_s is not None:
            motor.check_delay(prm.delay_s)
        return None
    named = motor.name_delay
    if prm.delay_s is not None and named is not None and abs(prm.delay_s - named) > 1e-9:
        raise InputError("delay_s", prm.delay_s, f"{named:g} s, the delay of the motor {prm.motor} (or the motor "
                         "named without its delay)")
    if prm.delay_s is not None:
        return motor.check_delay(prm.delay_s)
    if named is not None:
        return motor.check_delay(named)
    return max(motor.delays) if motor.delays else None


class RocketModel(Model):
    name = "rocket"
    module = __name__
    positions = (Var("x", "m", "range (+ toward the wind's source)"), Var("z", "m", "altitude"),
                 Var("theta", "rad", "body elevation"))
    speeds = (Var("vx", "m/s"), Var("vz", "m/s"), Var("q", "rad/s", "pitch rate"),
              Var("rod", "m", "distance travelled along the launch rod (latched at its length)"),
              Var("latch_1", "s", "time since recovery slot 1's event (0 before it)"),
              Var("latch_2", "s", "time since recovery slot 2's event (0 before it)"),
              Var("latch_3", "s", "time since recovery slot 3's event (0 before it)"))
    events = (
        EventSpec("rod_clear", direction=1, help="the rocket leaves the launch rod"),
        EventSpec("burnout", direction=1, help="thrust ends"),
        EventSpec("apogee", direction=-1, help="vertical speed through zero"),
        EventSpec("ejection", direction=1, help="ejection charge (burnout + delay)"),
        EventSpec("deploy_1", direction=1, help="recovery slot 1 open (the flags' parachute; a design's first)"),
        EventSpec("deploy_2", direction=1, help="recovery slot 2 open"),
        EventSpec("deploy_3", direction=1, help="recovery slot 3 open"),
        EventSpec("landing", direction=-1, terminal=True, help="back on the ground"),
    )
    outputs = (Var("speed", "m/s", "ground-relative"), Var("airspeed", "m/s"), Var("accel", "m/s^2"),
               Var("alpha", "deg", "angle of attack THETA - GAMA"), Var("gama", "deg", "flight elevation"),
               Var("thrust", "N"), Var("mass", "kg"), Var("drag", "N"), Var("density", "kg/m^3"),
               Var("mach", "", "airspeed over the speed of sound"))
    Params = RocketParams

    def table(self, prm: RocketParams, motor=None) -> np.ndarray:
        motor = motor or motor_of(prm)
        t = motor.time
        cols = np.empty((t.size, 5))
        cols[:, 0] = t
        cols[:, C_THRUST] = motor.thrust
        cols[:, C_IMPULSE] = motor.cumulative_impulse
        if motor.mass_table is not None:
            mass = np.interp(t, motor.mass_table[:, 0], motor.mass_table[:, 1])
            if not prm.classic:
                mass = prm.dry_mass_kg + (prm.motor_count or 1) * motor.mass_at(t)
        else:
            mass = prm.dry_mass_kg + (prm.motor_count or 1) * motor.mass_at(t)
        cols[:, C_MASS] = mass
        if prm.inertia_kgm2 is not None:
            cols[:, C_INERTIA] = prm.inertia_kgm2
        elif motor.inertia_table is not None:
            cols[:, C_INERTIA] = np.interp(t, motor.inertia_table[:, 0], motor.inertia_table[:, 1])
        else:
            cols[:, C_INERTIA] = 1.1e-4 * mass / 0.0458
        return cols

    def pack(self, prm: RocketParams) -> Packed:
        motor = motor_of(prm)
        notes = list(motor.notes)
        p = np.zeros(NP)
        classic = bool(prm.classic)
        p[MODE] = 1.0 if classic else 0.0
        p[ATM] = 1.0 if prm.atmosphere == "isa" else 0.0
        p[RHO_C] = prm.density_kgm3
        p[SITE_ALT] = prm.site_altitude_m
        if prm.cd is not None:
            p[CDA] = prm.cd * math.pi * prm.diameter_m ** 2 / 4.0
        else:
            p[CDA] = 2.0 * prm.drag_coeff_kgpm / RHO_SEED
        p[CM_RHO] = prm.cm / RHO_SEED
        tb = motor.burnout_time
        p[T_BURN] = tb
        delay = ejection_delay(prm, motor)
        p[T_EJECT] = tb + delay if delay is not None else NEVER
        slots, said = recovery_slots(prm, motor, delay)
        notes.extend(said)
        fill_slots(p, slots, DEV0, N_DEVICES)
        theta0 = prm.angle_deg * (DEG_CLASSIC if classic else math.pi / 180.0)
        if classic:
            p[ROD_LEN] = prm.rod_length_m   # rod top R = Z1 + rod length (listing: Z1 + 1)
            p[ROD_EX], p[ROD_EZ] = 0.0, 1.0  # the listing tests altitude, not distance along the rod
        else:
            p[ROD_LEN] = prm.rod_length_m
            p[ROD_EX], p[ROD_EZ] = math.cos(theta0), math.sin(theta0)
        p[MASS_FROM_IMPULSE] = 0.0 if classic else 1.0
        n = prm.motor_count or 1  # (a cluster from the flags; a design's is its mount's)
        p[M_LOADED] = prm.dry_mass_kg + n * motor.total_kg
        p[M_PROP] = n * motor.propellant_kg
        p[I_TOT] = max(motor.total_impulse, 1e-12)
        p[THRUST_SCALE] = n * prm.thrust_scale
        p[Z_GROUND] = 0.0
        p[ZETA] = 0.0 if classic else prm.pitch_damping_ratio
        p[Z0] = prm.z0_m
        p[GUST] = prm.gust_mps
        p[GUST_T] = prm.gust_period_s
        p[WIND], p[GRAV], tail = pack_wind(prm, p, WIND_BLOCK)
        if prm.design is not None and not classic:
            tab = self._pack_design(prm, motor, p, delay, notes)
        else:
            tab = self.table(prm, motor)
        y0 = np.zeros(ILATCH + N_DEV)
        y0[IZ], y0[ITH] = prm.z0_m, theta0
        weight = p[GRAV] * (tab[0, C_MASS] if classic else p[M_LOADED])
        if motor.peak_thrust * p[THRUST_SCALE] <= weight:
            notes.append(f"peak thrust {motor.peak_thrust * p[THRUST_SCALE]:.3g} N does not exceed the weight "
                         f"{weight:.3g} N: the rocket stays on the pad")
        if tail.size:
            p = np.concatenate((p, tail))
        return Packed(p=p, tab=tab, y0=y0, t0=0.0, t1=prm.t_end_s, notes=notes)

    def _pack_design(self, prm, motor, p, delay, notes):
        """A rocket from its parts: its table (time and Mach columns) and the p entries it sets."""
        from .design.flight import MACH_DM as GRID_DM, design_for, design_table
        from .design.mass import motor_count

        d = design_for(prm)
        tab, aero, struct, damp = design_table(d, motor, motor.time, motor.thrust, motor.cumulative_impulse,
                                         prm.site_altitude_m, prm.atmosphere == "isa")
        if prm.inertia_kgm2 is not None:
            tab[:, C_INERTIA] = prm.inertia_kgm2
        p[DESIGN] = 1.0
        p[T_LAST_ROW] = motor.time.size - 1
        p[A_REF] = aero.area
        p[D_REF] = aero.diameter
        p[DAMP_K] = damp
        p[BL_K] = aero.body_lift_k
        p[BL_CP] = aero.body_lift_cp
        p[MACH_DM] = GRID_DM
        p[CD_FIXED] = prm.cd if prm.cd is not None else 0.0
        n = motor_count(d.rocket)
        p[M_LOADED] = struct.mass + n * motor.total_kg
        p[M_PROP] = n * motor.propellant_kg
        p[THRUST_SCALE] = n * prm.thrust_scale
        return tab

    def advice(self, params, method, dt):
        return ("the pitch motion is the fastest (about sqrt(|C_m| rho/1.192 V^2 / I) rad/s): "
                "use a step below 0.01 s, or method dopri5")

    def summary(self, res) -> dict:
        return run_summary(res, self)


MODEL = RocketModel()


def batch_summary(out, params_rows) -> dict:
    """The ``--json`` figures of each run of a compiled batch (``motionsim sweep rocket``'s columns),
    by the definitions of :mod:`.figures`, as :meth:`RocketModel.summary`."""
    return batch_figures(out, MODEL)
