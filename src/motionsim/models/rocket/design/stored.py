"""A design's flight against the flight OpenRocket stored with it (an acceptance test on real data).

:func:`compare` flies an .ork file's stored simulation from the geometry alone (the design, its
motor and launch conditions; no stored coefficient is an input) and reads OpenRocket's figures
beside motionsim's: apogee, maximum speed (over the flight, and in the climb), the flight time, the
landing speed and the altitude at which the last device opens (a dual deployment's main), the
stability margin at rod exit (OpenRocket's stored margin at the time motionsim's rocket leaves the
rod) and the drag coefficient at Mach 0.3 (or, when the flight stays slower, at its highest Mach on
the way up).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Comparison:
    design: str
    simulation: str
    motor: str
    figures: dict  # name -> (motionsim, OpenRocket)

    def error(self, name) -> float:
        """motionsim's relative error (apogee, speeds, Cd) or difference (the margin, calibers)."""
        ours, theirs = self.figures[name]
        if ours is None or theirs is None:
            return float("nan")
        return ours - theirs if name.startswith("margin") else (ours - theirs) / theirs


def representable(sim) -> str | None:
    """Why motionsim cannot fly this stored simulation as OpenRocket did (None: it can)."""
    active = sim.active_stages or sorted({m.stage for m in sim.motors})
    if len(active) > 1 and sorted({m.stage for m in sim.motors}) != sorted(active):
        return "several stages, not each with its motor"
    return None


def staged(sim) -> bool:
    """Whether a stored simulation flies several stages."""
    return len(sim.active_stages) > 1 or len({m.stage for m in sim.motors}) > 1


def _stage_figures(res, sim) -> dict:
    """Each stage's apogee and flight time beside OpenRocket's branch of that stage (stages from the
    top, as the design lists them and OpenRocket stores its branches)."""
    out = {}
    for k, f in enumerate(res.meta.get("stages", []), start=1):
        b = sim.branches[k - 1] if k - 1 < len(sim.branches) else None
        alt = np.asarray(b.data.get("Altitude", []), float) if b is not None else np.zeros(0)
        t = np.asarray(b.data.get("Time", []), float) if b is not None else np.zeros(0)
        out[f"stage_{k}_apogee_m"] = (f["apogee_m"], float(np.nanmax(alt)) if alt.size else None)
        out[f"stage_{k}_flight_time_s"] = (f["flight_time_s"], float(t[-1]) if t.size else None)
    return out


def _climb_max(t, speed, t_apogee):
    """The highest speed up to apogee (a flight whose recovery differs descends at another speed)."""
    sel = t <= t_apogee
    return float(np.max(speed[sel])) if np.any(sel) else None


def _stored_at(data, column, t):
    tt = np.asarray(data["Time"], float)
    col = np.asarray(data[column], float)
    ok = np.isfinite(col)
    return float(np.interp(t, tt[ok], col[ok])) if ok.any() else None


def _stored_last_deployment(sim):
    """OpenRocket's altitude at its last recovery-device deployment (None: none stored)."""
    if not sim.branches:
        return None
    b = sim.branches[0]
    times = [e.time_s for e in b.events if e.kind == "recoverydevicedeployment"]
    if not times or "Altitude" not in b.data:
        return None
    return float(np.interp(max(times), np.asarray(b.data["Time"], float), np.asarray(b.data["Altitude"], float)))


def _stored_cd(data, mach_target=0.3):
    """OpenRocket's Cd where its ascent passes Mach ``mach_target`` (or at its highest Mach below it)."""
    mach = np.asarray(data["Mach number"], float)
    cd = np.asarray(data["Drag coefficient"], float)
    vz = np.asarray(data["Vertical velocity"], float)
    up = np.nonzero((vz > 0) & np.isfinite(cd))[0]
    if up.size == 0:
        return None, None
    k = up[np.argmax(mach[up])]
    if mach[k] <= mach_target:
        return float(mach[k]), float(cd[k])
    first = up[np.argmax(mach[up] >= mach_target)]
    i0, i1 = first - 1, first
    f = (mach_target - mach[i0]) / (mach[i1] - mach[i0])
    return mach_target, float(cd[i0] + f * (cd[i1] - cd[i0]))


def _margin_in_stored_air(design, data, prm):
    """The margin at OpenRocket's first stored point past the rod, with motionsim's CP at the Mach
    number and angle of attack OpenRocket had there (its turbulent wind of that instant) and
    motionsim's CG at that time; beside OpenRocket's stored margin.  This compares the geometry's
    figures without the wind's random part."""
    from .flight import aero_of

    margin = np.asarray(data["Stability margin calibers"], float)
    ok = np.nonzero(np.isfinite(margin))[0]
    if ok.size == 0:
        return (None, None)
    k = ok[0]
    aero = aero_of(design, prm.site_altitude_m, prm.atmosphere == "isa")
    from .. import physics as P

    t = float(data["Time"][k])
    pk = P.MODEL.pack(prm)
    n = int(pk.p[P.T_LAST_ROW]) + 1
    cg = float(np.interp(t, pk.tab[:n, 0], pk.tab[:n, P.C_CG]))
    cp = float(aero.cp_at(float(data["Mach number"][k]), float(data["Angle of attack"][k])))
    return ((cp - cg) / aero.diameter, float(margin[k]))


def _last_opened(res):
    """motionsim's altitude at its last recovery-device opening (None: none opened)."""
    opened = [d for d in res.meta.get("recovery", []) if d["opened"]]
    return max(opened, key=lambda d: d["time_s"])["altitude_m"] if opened else None


def compare(path, number: int, method=None, dt=None) -> Comparison:
    """Fly stored simulation ``number`` of the .ork at ``path`` and set its figures beside OpenRocket's."""
    from ..physics import RocketParams
    from ..runs import run
    from .flight import aero_of, design_for

    prm = RocketParams(design=str(path), simulation=str(number))
    d = design_for(prm)
    sim = d.simulation(number)
    res = run(prm, method=method, dt=dt)
    s = res.summary
    stored = sim.summary
    data = sim.data
    rod = res.event("rod_clear")
    margin = _stored_at(data, "Stability margin calibers", rod.t) if rod is not None else None
    # (a staged flight's first part is not the design's one-motor table: that margin is left out)
    same_air = (None, None) if staged(sim) else _margin_in_stored_air(d, data, prm)
    mach, cd_or = _stored_cd(data)
    ours_cd = float(aero_of(d, prm.site_altitude_m, prm.atmosphere == "isa").at("cd_off", mach)) if mach else None
    figures = {
        "apogee_m": (s["apogee_m"], float(stored["maxaltitude"])),
        "max_speed_mps": (s["max_speed_mps"], float(stored["maxvelocity"])),
        "max_climb_speed_mps": (_climb_max(res.t, res["speed"], s["apogee_time_s"]),
                                _climb_max(np.asarray(data["Time"], float), np.asarray(data["Total velocity"], float),
                                           float(stored["timetoapogee"]))),
        "margin_rod_cal": (s.get("margin_rod_cal"), margin),
        "margin_rod_same_air_cal": same_air,
        "cd": (ours_cd, cd_or),
        "cd_mach": (mach, mach),
        "time_to_apogee_s": (s["apogee_time_s"], float(stored["timetoapogee"])),
        "flight_time_s": (s["flight_time_s"], float(stored["flighttime"]) if "flighttime" in stored else None),
        "landing_speed_mps": (s.get("landing_speed_mps"),
                              float(stored["groundhitvelocity"]) if "groundhitvelocity" in stored else None),
        "last_deploy_altitude_m": (_last_opened(res), _stored_last_deployment(sim)),
        "optimum_delay_s": (s["optimum_delay_s"], float(stored["optimumdelay"]) if "optimumdelay" in stored else None),
    }
    figures.update(_stage_figures(res, sim))
    motor = ", ".join(m.name + (f" x {m.count}" if m.count > 1 else "") for m in sim.motors)
    return Comparison(design=d.rocket.name, simulation=sim.name, motor=motor, figures=figures)
