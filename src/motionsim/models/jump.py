"""EVEL: the motorcycle ramp jump (part 3).

Description
    The article's game: choose the ramp angle and speed with which to leap a
    motorcycle over a row of cars, of buses, or the Snake River Canyon, and
    land on the downward ramp.  Two degrees of freedom, vertical and
    horizontal; the forces are gravity and aerodynamic drag.  The rider
    leaves the lip of the take-off ramp with the speed along the ramp
    ("for the first simulation step set GAMA equal to the ramp angle"), flies,
    and the run ends where the path meets the ground profile: the landing
    ramp (a success), the obstacles, the gap, the canyon, or the flat beyond.
State
    positions x (m, from the take-off lip), z (m, above the ground in front of
    the ramp; the canyon's rim for the canyon); speeds vx, vz (m/s).
Parameters
    See :class:`JumpParams`.
Forces
    Gravity m g down; drag DRAG = C_d V^2 against the velocity (C_d folds in
    area and air density, part 3 table 1: 0.25 for motorcycle and rider),
    apportioned by the flight elevation GAMA = atan(vz / vx):
    D_v = DRAG sin(GAMA), D_h = DRAG cos(GAMA).
Events
    ``apex`` (vertical speed through zero); ``touchdown`` (the path meets
    the ground profile, a table of (x, height) with near-vertical faces;
    terminal).
Source article
    S. P. Smith, "Simulation of Motion, part 3", BYTE, January 1978: EVEL and
    its worked example (150 kg, C_d 0.25, 30 and 40 m/s: 625 N of drag at
    36.87 deg, 375 N and 500 N, speeds 28.77 and 39.667 m/s after 0.1 s).
    Cars 6 m, buses 15 m, the canyon 1451 m, as the article says.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..core.errors import InputError
from ..core.jit import njit
from ..core.model import EventSpec, Model, Packed, Var
from ..core.params import Params, param
from ..core.tables import lookup

MASS, CD, GRAV, WIND = range(4)
IX, IZ, IVX, IVZ = range(4)
EV_APEX, EV_TOUCH = range(2)

#: obstacles as the article sizes them (length along the jump), heights ours
OBSTACLES = {"cars": (6.0, 1.5), "buses": (15.0, 3.2)}
CANYON_WIDTH = 1451.0
FACE = 1e-3  # width of a "vertical" face in the ground table (x must increase)


@njit(cache=True)
def drag_of(vx, vz, p):
    """(DRAG, GAMA, D_h, D_v): the article's apportioning, relative to the air."""
    ux = vx + p[WIND]
    v2 = ux * ux + vz * vz
    drag = p[CD] * v2
    gama = math.atan2(vz, ux)
    return drag, gama, drag * math.cos(gama), drag * math.sin(gama)


@njit(cache=True)
def deriv(t, y, p, tab, a):
    drag, gama, dh, dv = drag_of(y[IVX], y[IVZ], p)
    a[0] = -dh / p[MASS]
    a[1] = -dv / p[MASS] - p[GRAV]


@njit(cache=True)
def events(t, y, p, tab, g):
    g[EV_APEX] = y[IVZ]
    g[EV_TOUCH] = y[IZ] - lookup(tab, 1, y[IX], False)


@njit(cache=True)
def outputs(t, y, p, tab, o):
    drag, gama, dh, dv = drag_of(y[IVX], y[IVZ], p)
    o[0] = math.sqrt(y[IVX] ** 2 + y[IVZ] ** 2)
    o[1] = gama * 57.29577951308232
    o[2] = drag
    o[3] = dh
    o[4] = dv
    o[5] = y[IZ] - lookup(tab, 1, y[IX], False)


@dataclass(frozen=True)
class JumpParams(Params):
    angle_deg: float = param(30.0, "deg", lo=1.0, hi=89.0, help="take-off ramp angle", label="Ramp angle")
    speed_mps: float = param(45.0, "m/s", lo=0.1, hi=5000.0, help="speed at the lip of the take-off ramp", label="Speed at the lip")
    obstacle: str = param("buses", choices=("cars", "buses", "canyon"), help="what to jump")
    count: int = param(12, "", lo=1, hi=500, help="number of cars or buses (ignored for the canyon)", label="Number of cars or buses")
    mass_kg: float = param(150.0, "kg", lo=1.0, hi=10000.0, help="motorcycle and rider", label="Motorcycle and rider mass",
                           advanced=True)
    cd_kgpm: float = param(0.25, "kg/m", lo=0.0, hi=100.0,
                           help="folded drag coefficient, DRAG = C_d V^2 (table 1: motorcycle and rider 0.25)", label="Drag constant",
                           advanced=True)
    gravity_mps2: float = param(9.8, "m/s^2", lo=0.1, hi=30.0, help="gravity (the article's 9.8)", advanced=True)
    wind_mps: float = param(0.0, "m/s", lo=-60.0, hi=60.0, help="head wind (+) or tail wind (-)", label="Head wind",
                           advanced=True)
    lip_height_m: float = param(8.0, "m", lo=0.0, hi=100.0, help="height of the take-off lip and of the landing ramp's top",
                                label="Ramp height", advanced=True)
    gap_m: float = param(2.0, "m", lo=0.0, hi=100.0, help="ground between each ramp and the obstacles", label="Gap to the obstacles",
                        advanced=True)
    landing_slope_deg: float = param(25.0, "deg", lo=2.0, hi=60.0, help="slope of the landing ramp", advanced=True)
    canyon_depth_m: float = param(150.0, "m", lo=1.0, hi=2000.0, help="depth of the canyon", advanced=True)
    safe_impact_mps: float = param(10.0, "m/s", lo=0.1, hi=1000.0, help="speed across the landing ramp a rider survives unhurt",
                                   label="Safe impact speed", advanced=True)
    t_end_s: float = param(600.0, "s", hi=36000.0, lo=0.0, lo_open=True, help="longest flight simulated",
                           label="Longest flight", advanced=True)

    def __post_init__(self):
        super().__post_init__()
        if isinstance(self.count, bool) or not float(self.count).is_integer():
            raise InputError("count", self.count, "a whole number of vehicles")


@dataclass(frozen=True)
class Course:
    """The ground profile and where things are along it (x from the take-off lip)."""

    profile: np.ndarray   # (rows, 2): x, ground height
    obstacle: str
    count: int
    first: float          # x where the obstacles (or the canyon) begin
    last: float           # x where they end
    unit: float           # length of one car or bus
    height: float         # their height (the canyon: -depth)
    ramp_start: float
    ramp_end: float
    lip: float
    slope: float          # landing ramp slope, rad

    def ramp_height(self, x):
        return self.lip - (x - self.ramp_start) * math.tan(self.slope)


def course(prm: JumpParams) -> Course:
    lip = prm.lip_height_m
    a = math.radians(prm.angle_deg)
    sl = math.radians(prm.landing_slope_deg)
    pts = []
    back = lip / math.tan(a) if lip > 0 else 1.0
    pts += [(-back - 50.0, 0.0), (-back, 0.0), (0.0, lip), (FACE, 0.0)]
    first = prm.gap_m + 2 * FACE
    if prm.obstacle == "canyon":
        depth = -prm.canyon_depth_m
        last = first + CANYON_WIDTH
        pts += [(first, 0.0), (first + FACE, depth), (last - FACE, depth), (last, 0.0)]
        unit, height, count = CANYON_WIDTH, depth, 1
        ramp_start = last + FACE
        # the landing ramp stands on the far rim
        pts += [(ramp_start, 0.0)]
    else:
        unit, height = OBSTACLES[prm.obstacle]
        count = int(prm.count)
        last = first + count * unit
        pts += [(first, 0.0), (first + FACE, height), (last - FACE, height), (last, 0.0)]
        ramp_start = last + prm.gap_m + FACE
        pts += [(ramp_start, 0.0)]
    ramp_top = ramp_start + FACE
    ramp_end = ramp_top + lip / math.tan(sl)
    pts += [(ramp_top, lip), (ramp_end, 0.0), (ramp_end + 1e6, 0.0)]
    prof = np.array(pts, float)
    if not np.all(np.diff(prof[:, 0]) > 0):
        raise InputError("course", "overlapping pieces", "a gap >= 0 m and a positive lip height")
    return Course(prof, prm.obstacle, count, first, last, unit, height, ramp_top, ramp_end, lip, sl)


class JumpModel(Model):
    name = "jump"
    module = __name__
    positions = (Var("x", "m", "from the take-off lip"), Var("z", "m", "height"))
    speeds = (Var("vx", "m/s"), Var("vz", "m/s"))
    events = (EventSpec("apex", direction=-1), EventSpec("touchdown", direction=-1, terminal=True))
    outputs = (Var("speed", "m/s"), Var("gama", "deg", "flight elevation"), Var("drag", "N"),
               Var("drag_h", "N", "horizontal component D_h"), Var("drag_v", "N", "vertical component D_v"),
               Var("clearance", "m", "height above the ground below"))
    Params = JumpParams

    def pack(self, prm: JumpParams) -> Packed:
        c = course(prm)
        a = math.radians(prm.angle_deg)
        p = np.array([prm.mass_kg, prm.cd_kgpm, prm.gravity_mps2, prm.wind_mps])
        y0 = np.array([0.0, prm.lip_height_m, prm.speed_mps * math.cos(a), prm.speed_mps * math.sin(a)])
        return Packed(p=p, tab=c.profile, y0=y0, t0=0.0, t1=prm.t_end_s)

    def time_scales(self, prm: JumpParams) -> list:
        """The flight without drag, lip to level ground: the step must cross it in 8 steps or more."""
        from ..core.checks import span

        a = math.radians(prm.angle_deg)
        vz, g = prm.speed_mps * math.sin(a), prm.gravity_mps2
        return [span("the flight (without drag, to the lip's level ground)",
                     (vz + math.sqrt(vz * vz + 2.0 * g * prm.lip_height_m)) / g, 8.0)]

    def summary(self, res) -> dict:
        td = res.event("touchdown")
        ap = res.event("apex")
        out = {
            "max_height_m": ap.state["z"] if ap else float(np.max(res["z"])),
            "apex_x_m": ap.state["x"] if ap else None,
            "flight_time_s": td.t if td else None,
            "touchdown_x_m": td.state["x"] if td else None,
            "touchdown_z_m": td.state["z"] if td else None,
            "touchdown_speed_mps": math.hypot(td.state["vx"], td.state["vz"]) if td else None,
        }
        return out


MODEL = JumpModel()


# ---------------------------------------------------------------------------
# verdicts
# ---------------------------------------------------------------------------

def _ordinal(k):
    return f"{k}{'th' if 10 <= k % 100 <= 20 else {1: 'st', 2: 'nd', 3: 'rd'}.get(k % 10, 'th')}"


def verdict(res, prm: JumpParams, c: Course | None = None) -> tuple[str, str, dict]:
    """(outcome, message, details): outcome is landed, hard-landing, short, long, crashed or airborne."""
    c = c or course(prm)
    td = res.event("touchdown")
    if td is None:
        return "airborne", f"Still in the air after {prm.t_end_s:g} s. Evel has left the atmosphere of reason.", {}
    x, z, vx, vz = (td.state[k] for k in ("x", "z", "vx", "vz"))
    speed = math.hypot(vx, vz)
    # signed distance from the landing ramp: < 0 short of it, > 0 beyond it, 0 on it
    miss = x - c.ramp_start if x < c.ramp_start - FACE else (x - c.ramp_end if x > c.ramp_end else 0.0)
    details = {"touchdown_x_m": x, "touchdown_speed_mps": speed, "miss_m": miss}
    plural = {"cars": "car", "buses": "bus"}.get(c.obstacle, "")
    if x < 0:
        return "crashed", "Flew backwards off the take-off ramp. The wind is not your friend today.", details
    if x >= c.ramp_start - FACE and x <= c.ramp_end:
        if z < c.lip - 0.05 and x < c.ramp_start + 0.01:
            return ("crashed", f"Smashed into the front of the landing ramp {c.lip - z:.1f} m below its top edge. "
                    "So close. So very close.", details)
        # speed across the ramp surface
        # the ramp's outward normal is (sin s, cos s): the speed across it is |v . n|
        v_n = abs(vx * math.sin(c.slope) + vz * math.cos(c.slope))
        details["impact_across_ramp_mps"] = v_n
        where = max(0.0, x - c.ramp_start)
        over = (f"{c.count} {c.obstacle}" if c.obstacle != "canyon" else "the Snake River Canyon")
        if v_n <= prm.safe_impact_mps:
            return ("landed", f"Cleared {over} and touched down {where:.1f} m down the landing ramp at "
                    f"{speed:.1f} m/s. The crowd goes wild! Evel waves, pops a wheelie, signs autographs.", details)
        return ("hard-landing", f"Cleared {over} and hit the landing ramp {where:.1f} m down it, "
                f"{v_n:.1f} m/s across its surface (safe: {prm.safe_impact_mps:g}). He's on the ramp... and in "
                "the ambulance. Fewer degrees or a gentler ramp next time.", details)
    if x > c.ramp_end:
        return ("long", f"Long! Overshot the landing ramp by {x - c.ramp_end:.1f} m and came down on flat "
                f"ground at {speed:.1f} m/s. Evel will be eating through a straw for a while.", details)
    # short of the landing ramp
    if c.obstacle == "canyon":
        if x < c.first:
            return "short", "Dropped off the near rim before the canyon even started. Embarrassing.", details
        if x >= c.last - 2 * FACE:
            return ("short", f"Slammed into the far canyon wall {-z:.0f} m below the rim. "
                    f"Needed {c.last - x:.2f} m more... and a lot more speed.", details)
        return ("short", f"Short. Fell into the Snake River Canyon {x - c.first:.0f} m out from the near rim "
                f"({c.last - x:.0f} m to go). The parachute had better work.", details)
    if x < c.first:
        return ("short", f"Short: came down {x:.1f} m from the lip, before the first {plural}. "
                "The pit crew helps him back up, red faced.", details)
    if x <= c.last:
        k = min(c.count, int((x - c.first) // c.unit) + 1)
        if z < c.height - 0.05:
            return ("crashed", f"Crashed into the side of {plural} number {k} ({_ordinal(k)} of {c.count}), "
                    f"{c.height - z:.1f} m below its roof.", details)
        return ("crashed", f"Short: landed on the roof of {plural} number {k} ({_ordinal(k)} of {c.count}) at "
                f"{speed:.1f} m/s. The {plural} is totalled. So is the motorcycle.", details)
    return ("short", f"Cleared the {c.obstacle} but dropped into the {c.ramp_start - c.last:.1f} m gap in front of "
            "the landing ramp. Ouch.", details)


def hint(s: dict, prm) -> str:
    """One line telling the player what to change, from the run's summary (the game's hint, terminal and web)."""
    out, miss = s["outcome"], s.get("miss_m")
    if out == "landed":
        return "LANDED!"
    if out == "airborne":
        return "Still flying: far too fast."
    if out == "long":
        return f"LONG by {miss:.1f} m: less speed (or a flatter ramp)."
    if out == "hard-landing":
        return (f"ON THE RAMP but {s['impact_across_ramp_mps']:.1f} m/s across it (safe {prm.safe_impact_mps:g}): "
                "a flatter ramp angle, or a little less speed.")
    if miss is not None and miss < 0:
        return f"SHORT by {-miss:.1f} m: more speed."
    if "backwards" in s["verdict"]:
        return "Backwards: more speed."
    return "SHORT by a hair: hit the front of the landing ramp. A little more speed."


def run(params: JumpParams | None = None, method=None, dt=None, **options):
    """One jump; ``result.summary`` is the CLI's --json (with outcome and verdict).

    A fresh install's first run is interpreted while the compiled code builds; later runs are
    compiled (:func:`~motionsim.core.simulate.simulate`)."""
    from ..core.simulate import simulate

    params = params or JumpParams()
    res = simulate(MODEL, params, method=method or "seed-pc2", dt=dt or 0.01, **options)
    c = course(params)
    outcome, message, details = verdict(res, params, c)
    s = res.summary
    s.update({
        "outcome": outcome, "verdict": message,
        "landing_ramp_start_m": c.ramp_start, "landing_ramp_end_m": c.ramp_end,
        "impact_across_ramp_mps": details.get("impact_across_ramp_mps"), "miss_m": details.get("miss_m"),
    })
    s["hint"] = hint(s, params)
    # keep method and dt last
    for k in ("method", "dt_s"):
        s[k] = s.pop(k)
    res.course = c  # the object, for the CLI's picture and plot
    # meta keeps plain values only (JSON: --out x.json, the web app's EVEL scene reads meta.course)
    res.meta["course"] = {k: (v.tolist() if isinstance(v, np.ndarray) else v) for k, v in vars(c).items()}
    return res


def solve_speed(params: JumpParams, method="seed-pc2", dt=0.01, tol=0.01, v_max=5000.0):
    """Smallest take-off speed whose jump reaches the landing ramp (bisection; the reach grows with speed).

    Returns (speed, result at that speed) or (None, None) when even ``v_max`` falls short.
    """
    def reaches(v):
        r = run(params.replace(speed_mps=v), method=method, dt=dt)
        return r.summary["outcome"] in ("landed", "hard-landing", "long"), r

    lo, hi = 0.1, 10.0
    ok, r_hi = reaches(hi)
    while not ok:
        lo = hi
        hi *= 2.0
        if hi > v_max:
            ok, r_hi = reaches(v_max)
            if not ok:
                return None, None
            hi = v_max
            break
        ok, r_hi = reaches(hi)
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        ok, r = reaches(mid)
        if ok:
            hi, r_hi = mid, r
        else:
            lo = mid
    return hi, r_hi
