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
    Wind of speed N blows toward -x (optionally with a sinusoidal gust,
    N + G sin(2 pi t / T)): air-relative velocity (vx + N, vz),
    speed V, GAMA its angle.  Drag 0.5 rho CdA V^2 against it (the seed's
    folded DRAG = C_d V^2 is CdA = 2 C_d / 1.192), plus the parachute's
    0.5 rho Cd_p A_p V^2 once deployed.  Thrust T(t) along theta (RASP curve
    or the seed's table).  Gravity.  Moment C_m (rho/1.192) V^2 sin(theta -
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
from dataclasses import dataclass

import numpy as np

from ...core.errors import InputError
from ...core.jit import njit
from ...core.model import EventSpec, Model, Packed, Var
from ...core.params import Params, param
from ...core.tables import integral, lookup
from ...core.vmath import floor_mod
from .figures import batch_figures, summary as run_summary
from .motordb import resolve_motor

# ---- parameter indices ------------------------------------------------------
(MODE, GRAV, WIND, ATM, RHO_C, SITE_ALT, CDA, CM_RHO, CHUTE_CDA, T_DEPLOY, T_EJECT, T_BURN,
 ROD_LEN, ROD_EX, ROD_EZ, MASS_FROM_IMPULSE, M_LOADED, M_PROP, I_TOT, THRUST_SCALE, Z_GROUND,
 ZETA, Z0, GUST, GUST_T, NP) = range(26)
# ---- table columns ----------------------------------------------------------
C_THRUST, C_IMPULSE, C_MASS, C_INERTIA = 1, 2, 3, 4
# ---- state ------------------------------------------------------------------
IX, IZ, ITH, IVX, IVZ, IQ, IROD = range(7)
# ---- events -----------------------------------------------------------------
EV_ROD, EV_BURN, EV_APOGEE, EV_EJECT, EV_DEPLOY, EV_LAND = range(6)

RHO_SEED = 1.192      # the density folded into the seed's coefficients (part 3, table 1)
PI_CLASSIC = 3.14159  # listing 3 lines 515 and 754
DEG_CLASSIC = 0.01745  # listing 3 line 260
NEVER = 1.0e30


@njit(cache=True)
def density(p, z):
    """Air density: constant, or the ISA troposphere / lower stratosphere."""
    if p[ATM] < 0.5:
        return p[RHO_C]
    h = p[SITE_ALT] + z
    if h < 11000.0:
        temp = 288.15 - 0.0065 * h
        if temp < 1.0:
            temp = 1.0
        pres = 101325.0 * (temp / 288.15) ** 5.255877
    else:
        temp = 216.65
        pres = 22632.06 * math.exp(-9.80665 * (h - 11000.0) / (287.05287 * 216.65))
    return pres / (287.05287 * temp)


@njit(cache=True)
def impulse_delivered(tab, t):
    """Impulse of the piecewise-linear thrust curve from the first row to t (exact)."""
    return integral(tab, C_THRUST, C_IMPULSE, t)


@njit(cache=True)
def forces(t, y, p, tab):
    """Everything the rocket feels at (t, y).

    Returns (ax, az, qdot, roddot, gama, v_air, thrust, mass, drag, rho).
    """
    z = y[IZ]
    th = y[ITH]
    vx = y[IVX]
    vz = y[IVZ]
    classic = p[MODE] > 0.5
    thrust = lookup(tab, C_THRUST, t, False) * p[THRUST_SCALE]
    if p[MASS_FROM_IMPULSE] > 0.5:
        m = p[M_LOADED] - p[M_PROP] * impulse_delivered(tab, t) / p[I_TOT]
    else:
        m = lookup(tab, C_MASS, t, False)
    inertia = lookup(tab, C_INERTIA, t, False)
    rho = density(p, z)
    wind = p[WIND]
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
    cda = p[CDA]
    if t >= p[T_DEPLOY]:
        cda += p[CHUTE_CDA]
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
    az = fz / m - p[GRAV]
    # ---- moment ------------------------------------------------------------
    if classic:
        if on_rod or thrust == 0.0:
            qdot = 0.0  # no rotation on the launcher; rotation neglected after burnout
        else:
            qdot = p[CM_RHO] * rho * v2 * (th - gama) / inertia
    elif on_rod:
        qdot = 0.0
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
    return ax, az, qdot, roddot, gama, v, thrust, m, drag, rho


@njit(cache=True)
def deriv(t, y, p, tab, a):
    _deriv_of(forces(t, y, p, tab), a)


@njit(cache=True)
def _deriv_of(f, a):
    ax, az, qdot, roddot, gama, v, thrust, m, drag, rho = f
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
    g[EV_DEPLOY] = t - p[T_DEPLOY]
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
    _outputs_of(y, f, o)


@njit(cache=True)
def _outputs_of(y, f, o):
    ax, az, qdot, roddot, gama, v, thrust, m, drag, rho = f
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


# ---------------------------------------------------------------------------
# parameters
# ---------------------------------------------------------------------------

@dataclass(frozen=True)
class RocketParams(Params):
    motor: str = param("seed-c6", help="the motor: seed-c6 (listing 3's thrust table), a shipped name such as "
                                       "Estes_C6, a motor of the database by name with or without its delay "
                                       "(C6-5, Estes C6, AeroTech H128W) or digest, or a RASP .eng file")
    dry_mass_kg: float = param(0.0333, "kg", lo=0.0, lo_open=True,
                               help="rocket without its motor, whose loaded mass is added (the default is listing 3's "
                                    "burnt-out rocket, as seed-c6 is propellant only)")
    diameter_m: float | None = param(None, "m", lo=0.0, lo_open=True, hi=1.0,
                                     help="body diameter (with cd: physical drag 0.5 rho Cd A V^2)")
    cd: float | None = param(None, "", lo=0.0, lo_open=True, hi=5.0, help="drag coefficient on the body's frontal area",
                             label="Drag coefficient Cd")
    drag_coeff_kgpm: float = param(1.0e-4, "kg/m", lo=0.0,
                                   help="the seed's folded drag coefficient, DRAG = C_d V^2 at 1.192 kg/m^3 "
                                        "(used unless a body diameter and cd are given)", label="Drag constant (listing)")
    cm: float = param(-3.0e-5, "N m s^2/m^2/rad", lo=-1.0, hi=0.0, hi_open=True,
                      help="folded moment coefficient: moment = C_m V^2 ALPHA at 1.192 kg/m^3 (negative: restoring)",
                          label="Restoring moment coefficient (listing)", advanced=True)
    inertia_kgm2: float | None = param(None, "kg m^2", lo=0.0, lo_open=True,
                                       help="pitch moment of inertia (default: listing 3's table for seed-c6, "
                                            "else 1.1e-4 scaled by mass)", label="Pitch inertia", advanced=True)
    rod_length_m: float = param(1.0, "m", lo=0.0, hi=20.0, help="launch rod length")
    angle_deg: float = param(90.0, "deg", lo=1.0, hi=179.0,
                             help="launcher elevation from the horizontal (below 90: tilted toward +x, upwind)", label="Launch angle")
    wind_mps: float = param(0.0, "m/s", lo=-50.0, hi=50.0, help="steady wind of speed N blowing toward -x", label="Wind")
    gust_mps: float = param(0.0, "m/s", lo=0.0, hi=30.0,
                            help="gust amplitude: the wind is N + gust sin(2 pi t / gust period)")
    gust_period_s: float = param(4.0, "s", lo=0.1, hi=600.0, help="gust period")
    atmosphere: str = param("isa", choices=("constant", "isa"), help="constant density or the ISA standard atmosphere")
    density_kgm3: float = param(RHO_SEED, "kg/m^3", lo=0.01, hi=2.0, help="density of the constant atmosphere",
                                label="Air density (constant)", advanced=True)
    site_altitude_m: float = param(0.0, "m", lo=-500.0, hi=8000.0, help="launch site altitude (ISA)")
    gravity_mps2: float = param(9.80665, "m/s^2", lo=0.1, hi=30.0, help="gravitational acceleration", advanced=True)
    parachute_diameter_m: float | None = param(None, "m", lo=0.0, lo_open=True, hi=10.0,
                                               help="parachute diameter (none: ballistic, no recovery device)")
    parachute_cd: float = param(0.8, "", lo=0.05, hi=3.0, help="parachute drag coefficient on its disc area")
    delay_s: float | None = param(None, "s", lo=0.0, hi=30.0,
                                  help="ejection delay after burnout: one of the motor's (default its longest)", label="Ejection delay")
    deploy_lag_s: float = param(0.0, "s", lo=0.0, hi=10.0, help="time from ejection to an open parachute",
                                label="Parachute opening lag", advanced=True)
    thrust_scale: float = param(1.0, "", lo=0.1, hi=3.0, help="thrust multiplier (dispersion studies)", advanced=True)
    pitch_damping_ratio: float = param(0.0, "", lo=0.0, hi=2.0,
                                       help="damping ratio of the pitch (weathercock) oscillation; the seed has none (0)", advanced=True)
    safe_rod_speed_mps: float = param(13.4, "m/s", lo=0.0, help="warn when the rocket leaves the rod slower (44 ft/s rule)",
                                      label="Safe rod clear speed", advanced=True)
    z0_m: float = param(0.0, "m", lo=0.0, hi=1000.0, help="initial altitude of the rocket (listing 3: 1 m)",
                        label="Start height", advanced=True)
    classic: bool = param(False, help="listing 3's behaviour (see the module docstring)", label="Listing 3's behaviour", advanced=True)
    t_end_s: float = param(600.0, "s", lo=0.0, lo_open=True, hi=36000.0, help="longest flight simulated",
                           label="Longest flight", advanced=True)

    def __post_init__(self):
        super().__post_init__()
        if (self.cd is None) != (self.diameter_m is None):
            raise InputError("cd" if self.cd is None else "diameter_m",
                             None, "both cd and diameter_m for physical drag (or neither: the folded coefficient)")


def classic_params(angle_deg: float = 90.0, wind_mps: float = 5.0) -> RocketParams:
    """Listing 3: H = 0.01, Z1 = 1, R = Z1 + 1, D = -1.0E-4, P = -3.0E-5, g = 9.8, its DATA table."""
    return RocketParams(motor="seed-c6", classic=True, angle_deg=angle_deg, wind_mps=wind_mps,
                        drag_coeff_kgpm=1.0e-4, cm=-3.0e-5, rod_length_m=1.0, z0_m=1.0,
                        atmosphere="constant", density_kgm3=RHO_SEED, gravity_mps2=9.8)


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
              Var("rod", "m", "distance travelled along the launch rod (latched at its length)"))
    events = (
        EventSpec("rod_clear", direction=1, help="the rocket leaves the launch rod"),
        EventSpec("burnout", direction=1, help="thrust ends"),
        EventSpec("apogee", direction=-1, help="vertical speed through zero"),
        EventSpec("ejection", direction=1, help="ejection charge (burnout + delay)"),
        EventSpec("deploy", direction=1, help="parachute open"),
        EventSpec("landing", direction=-1, terminal=True, help="back on the ground"),
    )
    outputs = (Var("speed", "m/s", "ground-relative"), Var("airspeed", "m/s"), Var("accel", "m/s^2"),
               Var("alpha", "deg", "angle of attack THETA - GAMA"), Var("gama", "deg", "flight elevation"),
               Var("thrust", "N"), Var("mass", "kg"), Var("drag", "N"), Var("density", "kg/m^3"))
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
                mass = prm.dry_mass_kg + motor.mass_at(t)
        else:
            mass = prm.dry_mass_kg + motor.mass_at(t)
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
        p[GRAV] = prm.gravity_mps2
        p[WIND] = prm.wind_mps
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
        if prm.parachute_diameter_m is not None:
            if delay is None:
                raise InputError("parachute_diameter_m", prm.parachute_diameter_m,
                                 f"no parachute: {motor.designation} is plugged (no ejection charge)")
            p[CHUTE_CDA] = prm.parachute_cd * math.pi * prm.parachute_diameter_m ** 2 / 4.0
            p[T_DEPLOY] = p[T_EJECT] + prm.deploy_lag_s
        else:
            p[T_DEPLOY] = NEVER
        theta0 = prm.angle_deg * (DEG_CLASSIC if classic else math.pi / 180.0)
        if classic:
            p[ROD_LEN] = prm.rod_length_m   # rod top R = Z1 + rod length (listing: Z1 + 1)
            p[ROD_EX], p[ROD_EZ] = 0.0, 1.0  # the listing tests altitude, not distance along the rod
        else:
            p[ROD_LEN] = prm.rod_length_m
            p[ROD_EX], p[ROD_EZ] = math.cos(theta0), math.sin(theta0)
        p[MASS_FROM_IMPULSE] = 0.0 if classic else 1.0
        p[M_LOADED] = prm.dry_mass_kg + motor.total_kg
        p[M_PROP] = motor.propellant_kg
        p[I_TOT] = max(motor.total_impulse, 1e-12)
        p[THRUST_SCALE] = prm.thrust_scale
        p[Z_GROUND] = 0.0
        p[ZETA] = 0.0 if classic else prm.pitch_damping_ratio
        p[Z0] = prm.z0_m
        p[GUST] = prm.gust_mps
        p[GUST_T] = prm.gust_period_s
        tab = self.table(prm, motor)
        y0 = np.array([0.0, prm.z0_m, theta0, 0.0, 0.0, 0.0, 0.0])
        weight = p[GRAV] * (tab[0, C_MASS] if classic else p[M_LOADED])
        if motor.peak_thrust * prm.thrust_scale <= weight:
            notes.append(f"peak thrust {motor.peak_thrust * prm.thrust_scale:.3g} N does not exceed the weight "
                         f"{weight:.3g} N: the rocket stays on the pad")
        return Packed(p=p, tab=tab, y0=y0, t0=0.0, t1=prm.t_end_s, notes=notes)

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


def warnings_for(res, prm: RocketParams) -> list[str]:
    out = list(res.meta.get("notes", []))
    s = res.summary
    if s.get("rod_clear_speed_mps") is not None and s["rod_clear_speed_mps"] < prm.safe_rod_speed_mps:
        out.append(f"the rocket leaves the rod at {s['rod_clear_speed_mps']:.1f} m/s, below the safe "
                   f"{prm.safe_rod_speed_mps:g} m/s: it may weathercock or tip; use a longer rod or a stronger motor")
    if s.get("flight_time_s") is None:
        out.append(f"no landing within {prm.t_end_s:g} s")
    ej = res.event("ejection")
    ap = res.event("apogee")
    if prm.parachute_diameter_m is not None and ej is not None and ap is not None:
        dt = ej.t - ap.t
        spd = math.hypot(ej.state["vx"], ej.state["vz"])
        if abs(dt) > 1.0:
            when = "before" if dt < 0 else "after"
            out.append(f"ejection {abs(dt):.1f} s {when} apogee at {spd:.1f} m/s: "
                       f"choose a {'longer' if dt < 0 else 'shorter'} delay")
    return out


def step_warnings(res, prm: RocketParams, dt: float, adaptive: bool) -> list[str]:
    """The seed's step advice made concrete for this flight."""
    if adaptive:
        return []
    out = []
    motor = motor_of(prm)
    gaps = np.diff(motor.time)
    # (the file's times are decimals: 0.236 - 0.226 is 0.00999999999999998, an interval of 0.01 s)
    if gaps.size and dt > gaps.min() * (1 + 1e-9):
        out.append(f"step {dt:g} s is longer than the thrust curve's shortest interval {gaps.min():.4g} s "
                   f"(the seed's rule: table interval > movement per step): use dt <= {gaps.min():.4g} s")
    alpha = np.abs(res["alpha"])
    moving = res["airspeed"] > 1.0
    if moving.any() and np.max(alpha[moving & (res["thrust"] > 0)], initial=0.0) > 1.0:
        i = int(np.argmax(res["airspeed"] * (res["thrust"] > 0)))
        pk = MODEL.pack(prm)
        inertia = float(np.interp(res.t[i], pk.tab[:, 0], pk.tab[:, C_INERTIA]))
        omega = math.sqrt(abs(pk.p[CM_RHO]) * float(res["density"][i]) / inertia) * float(res["airspeed"][i])
        if omega * dt > 0.5:
            out.append(f"the weathercock (pitch) oscillation runs at {omega / (2 * math.pi):.1f} Hz at "
                       f"{float(res['airspeed'][i]):.0f} m/s: step {dt:g} s resolves it with only "
                       f"{2 * math.pi / (omega * dt):.0f} steps a period; use dt <= {0.5 / omega:.2g} s "
                       "for results that no longer change")
    return out


def run(params: RocketParams | None = None, method=None, dt=None, **options):
    """One flight; ``result.summary`` is the CLI's --json; warnings in ``result.meta['warnings']``.

    A fresh install's first run is interpreted while the compiled code builds; later runs are
    compiled (:func:`~motionsim.core.simulate.simulate`)."""
    from ...core.methods import get_method
    from ...core.simulate import simulate

    params = params or RocketParams()
    method = get_method(method or "seed-pc2")
    dt = dt or 0.01
    if not method.adaptive and isinstance(dt, (int, float)) and dt > 0:
        burn = motor_of(params).burnout_time
        if dt > burn / 4:
            # fewer than 4 steps of thrust: the flight is ruined, not merely coarse (dt 1 s: apogee 352 m
            # for 567; dt 2 s: the rocket never leaves the pad), so refused rather than warned
            raise InputError("dt", dt, f"a step of at most {burn / 4:.3g} s (the motor burns {burn:.3g} s: at least "
                             "4 steps of thrust; the seed's rule wants one step shorter than the thrust table's interval)")
    res = simulate(MODEL, params, method=method, dt=dt, **options)
    res.meta["warnings"] = warnings_for(res, params) + step_warnings(res, params, dt, method.adaptive)
    return res


def pack_many(param_list):
    """Stack the p rows and initial states of several parameter sets that share one table."""
    packs = [MODEL.pack(q) for q in param_list]
    tab = packs[0].tab
    for pk in packs[1:]:
        if pk.tab.shape != tab.shape or not np.array_equal(pk.tab, tab):
            raise InputError("batch", "tables differ", "parameter sets sharing one motor, mass and inertia")
    return np.vstack([pk.p for pk in packs]), np.vstack([pk.y0 for pk in packs]), tab


def run_many(param_list, method="seed-pc2", dt=0.01, t1=None):
    """Many flights in one compiled parallel loop: apogee, landing range, ... per run (arrays)."""
    from ...core.batch import run_batch

    P, Y0, tab = pack_many(param_list)
    t1 = t1 or max(q.t_end_s for q in param_list)
    out = run_batch(MODEL, P, Y0, tab, t1, method=method, dt=dt)
    return {**batch_figures(out, MODEL), "status": out["status"]}
