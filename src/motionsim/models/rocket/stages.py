"""A staged flight: the stack flies until a stage separates, then the stack above flies on and the
separated stage flies on its own from the separation's state, each recovered and landing by itself.

Every part is the same compiled flight (:mod:`.physics`) with its own packed table: the stack's
structure, motors and aerodynamics (:func:`.design.staging.stack_table`), its motor lit at its
ignition time, its recovery devices (the sustainer's: the flags' or its stage's components; a
booster's: its own stage's).  The times of ignition and separation follow from the motors
(:func:`.design.staging.plan`), so each part of the stack's flight runs between two known times.
The sustainer's flight (the stack's parts joined) is the run's Result; each stage's figures are in
its summary (``stage_<k>_apogee_m``..., stages counted from the top as the design lists them: 1 is
the sustainer) and in ``meta["stages"]``.
"""

from __future__ import annotations

import math

import numpy as np

from ...core.errors import InputError
from ...core.model import Packed
from ...core.results import EventRecord, Result
from .motordb import resolve_motor
from .physics import (
    A_REF, BL_CP, BL_K, C_CG, CD_FIXED, D_REF, DAMP_K, DEV0, I_TOT, ILATCH, M_LOADED, M_PROP, MODEL, N_DEVICES, NEVER,
    T_BURN, T_EJECT, T_LAST_ROW, THRUST_SCALE, ejection_delay, motor_of,
)
from .design.ignition import ALTITUDE, IGNITIONS, ignition_event
from .recovery import N_DEV, design_devices, fill as fill_slots, flag_devices, plan as plan_slots

#: a stage's figures (the summary's ``stage_<k>_<name>``)
STAGE_FIGURES = ("apogee_m", "apogee_time_s", "ignition_time_s", "burnout_time_s", "separation_time_s",
                 "landing_range_m", "flight_time_s", "landing_speed_mps")


def staged(prm) -> bool:
    """Whether a RocketParams flies as stages."""
    return prm.stage_motors is not None and prm.design is not None and not prm.classic


def _delay(name, motor):
    if motor.plugged:
        return None
    if motor.name_delay is not None:
        return motor.name_delay
    return max(motor.delays) if motor.delays else None


def burns(prm, lit=None):
    """The staged flight's plan (:func:`.design.staging.plan`): the lowest stage's first (``lit``:
    the ignitions to fly, default :func:`ignitions`; a stage lit at an altitude is left unlit)."""
    from .design.flight import design_for
    from .design.staging import plan

    d = design_for(prm)
    names = [n.strip() for n in prm.stage_motors.split(";")]
    if any(not n for n in names):
        raise InputError("stage_motors", prm.stage_motors, "motor names separated by ';' (Estes B6-0; Estes B6-0)")
    if len(d.rocket.stages) < 2:
        raise InputError("stage_motors", prm.stage_motors, "a design of several stages (this one has one)")
    if len(names) != len(d.rocket.stages) - 1:
        raise InputError("stage_motors", prm.stage_motors, f"{len(d.rocket.stages) - 1} motors separated by ';', one "
                         f"for each stage below the sustainer (the design has {len(d.rocket.stages)} stages)")
    top = motor_of(prm)
    motors = [(prm.motor, top, ejection_delay(prm, top))]
    for n in names:
        m = resolve_motor(n)
        motors.append((n, m, _delay(n, m)))
    ign = lit if lit is not None else ignitions(prm, d)
    return d, plan(d.rocket, motors, [(e[0], e[1]) if e[0] != ALTITUDE else ("launch", UNLIT_S - 40.0 * k)
                                      for k, e in enumerate(ign)])


#: the time a stage lit at an altitude is first left unlit until (s; past the flights that climb
#: through it; each stage below such a one 40 s earlier, so that its motor has burnt out by then)
UNLIT_S = 999.0


def ignitions(prm, design):
    """Each stage's ignition (event, delay s), from the sustainer down: the flag's (``stage_ignitions``),
    else the stored simulation's, else the design's stages' own (``ignition_event``, ``ignition_delay_s``)."""
    stages = design.rocket.stages
    if prm.stage_ignitions is None:
        stored = stored_ignitions(prm, design)
        if stored is not None:
            return stored
        out = []
        for st in stages:
            ev, h = ignition_event(st.ignition_event) or ("automatic", None)
            out.append((ev, float(st.ignition_delay_s), h))
        return out
    accepted = (f"{len(stages) - 1} ignitions separated by ';', from the sustainer down to the stage above the lowest: "
                f"each one of {', '.join(IGNITIONS)} or altitude <m>, with an optional '+ delay s' (launch + 4)")
    items = [x.strip() for x in prm.stage_ignitions.split(";")]
    if len(items) != len(stages) - 1:
        raise InputError("stage_ignitions", prm.stage_ignitions, accepted)
    out = []
    for item in items:
        ev, _, lag = (x.strip() for x in item.partition("+"))
        try:
            lag_s = float(lag) if lag else 0.0
        except ValueError:
            raise InputError("stage_ignitions", prm.stage_ignitions, accepted) from None
        parsed = ignition_event(ev)
        if parsed is None or not (0.0 <= lag_s < 1e3):
            raise InputError("stage_ignitions", prm.stage_ignitions, accepted)
        out.append((parsed[0], lag_s, parsed[1]))
    return out + [("automatic", 0.0)]


def stored_ignitions(prm, design):
    """A stored simulation's ignition event and delay for each stage (None: no stored simulation;
    an event this flight does not fly is left at the ejection charge below, and noted)."""
    if prm.simulation is None:
        return None
    by_stage = {m.stage: m for m in design.simulation(prm.simulation).motors}
    out = []
    for k in range(len(design.rocket.stages)):
        m = by_stage.get(k)
        ev = m.ignition_event if m is not None else "automatic"
        out.append((ev if ev in IGNITIONS else "automatic", float(m.ignition_delay_s or 0.0) if m else 0.0))
    return out


def ignition_notes(prm, design) -> list[str]:
    """What a stored simulation sets about its motors' ignition that this flight does not follow (each
    stage is lit at launch, or by the ejection charge of the one below, with no delay)."""
    lowest = len(design.rocket.stages) - 1
    if prm.simulation is None:
        st = design.rocket.stages[lowest]
        if prm.stage_ignitions is None and (st.ignition_event not in ("automatic", "launch") or st.ignition_delay_s):
            return [f"the lowest stage is set to ignite at {st.ignition_event} + {st.ignition_delay_s:g} s: it is lit "
                    "at launch"]
        return []
    out = []
    for m in design.simulation(prm.simulation).motors:
        ok = ("automatic", "launch") if m.stage == lowest else IGNITIONS
        if m.ignition_event not in ok or (m.stage == lowest and m.ignition_delay_s):
            out.append(f"the motor of stage {m.stage + 1} is set to ignite at {m.ignition_event.replace('_', ' ')}"
                       f"{f' + {m.ignition_delay_s:g} s' if m.ignition_delay_s else ''}: it is lit "
                       + ("at launch" if m.stage == lowest else "by the ejection charge of the stage below"))
    return out


def _devices(prm, design, stage_design, stage: int, b):
    """The recovery slots of a stage flying alone: the sustainer's (flags or its stage's components),
    a booster's (its stage's components)."""
    t_eject = b.burnout_s + b.delay if b.delay is not None else NEVER
    if stage == 0 and (prm.parachute_diameter_m is not None or prm.drogue_diameter_m is not None):
        devices, notes = flag_devices(prm, b.delay, b.motor.designation), []
    else:
        sim = design.simulation(prm.simulation) if prm.simulation is not None else None
        devices, notes = design_devices(stage_design, sim, prm.deploy_lag_s)
        if b.delay is None:
            devices = [x for x in devices if x.event != "ejection"]
    return plan_slots(devices, t_eject, N_DEV), notes


def _pack(base: Packed, tabinfo, b, prm, slots, t0, t1, y0) -> Packed:
    tab, aero, m0, m_prop, damp, last = tabinfo
    p = base.p.copy()
    p[T_LAST_ROW] = last
    p[A_REF], p[D_REF], p[DAMP_K] = aero.area, aero.diameter, damp
    p[BL_K], p[BL_CP] = aero.body_lift_k, aero.body_lift_cp
    p[M_LOADED], p[M_PROP] = m0, m_prop
    if isinstance(b, list):  # motors burning at once: the table's thrust their sum, counts included
        p[I_TOT], p[THRUST_SCALE] = max(float(tab[last, 2]), 1e-12), prm.thrust_scale
        p[T_BURN] = max(x.burnout_s for x in b)
        b = next(x for x in b if x.stage == min(y.stage for y in b))
    else:
        p[I_TOT] = max(b.motor.total_impulse, 1e-12)
        p[THRUST_SCALE] = b.count * prm.thrust_scale
        p[T_BURN] = b.burnout_s
    p[T_EJECT] = b.burnout_s + b.delay if (slots and b.delay is not None) else NEVER
    fill_slots(p, slots, DEV0, N_DEVICES)
    return Packed(p=p, tab=tab, y0=np.asarray(y0, float), t0=float(t0), t1=float(t1), notes=[])


#: the angle of attack (deg) past which an unstable stage without recovery tumbles (OpenRocket's 20 degrees)
TUMBLE_ALPHA_DEG = 20.0


def _tumble_index(res):
    """The first sample at which the flight's angle of attack passes TUMBLE_ALPHA_DEG (None: never)."""
    over = np.nonzero(np.abs(res["alpha"]) > TUMBLE_ALPHA_DEG)[0]
    return int(over[0]) if over.size and over[0] < res.t.size - 1 else None


def _upto(res, k) -> Result:
    """The flight's first k + 1 samples and the events up to then."""
    return Result(t=res.t[:k + 1], columns={n: v[:k + 1] for n, v in res.columns.items()}, units=res.units,
                  events=[e for e in res.events if e.t <= res.t[k]], meta=dict(res.meta))


def _unstable(tabinfo, t) -> bool:
    """Whether a stack's CP (at Mach 0) lies ahead of its CG at time t."""
    tab, aero, _, _, _, last = tabinfo
    cg = float(np.interp(t, tab[:last + 1, 0], tab[:last + 1, C_CG]))
    return float(aero.cp[0]) < cg


def _state(res, k=-1):
    return [float(res[v.name][k]) for v in MODEL.state_vars]


def _rename(events, kind):
    return [EventRecord(kind + e.name, e.t, e.state) if e.name in ("burnout", "ejection") else e for e in events]


def _join(parts) -> Result:
    t = [parts[0].t]
    cols = {k: [v] for k, v in parts[0].columns.items()}
    for r in parts[1:]:
        skip = 1 if r.t.size > 1 and t[-1].size and r.t[0] <= t[-1][-1] else 0
        t.append(r.t[skip:])
        for k in cols:
            cols[k].append(r.columns[k][skip:])
    events = [e for r in parts for e in r.events]
    return Result(t=np.concatenate(t), columns={k: np.concatenate(v) for k, v in cols.items()},
                  units=dict(parts[0].units), events=events, meta=dict(parts[-1].meta))


def _crossing(res, h):
    """The first time the path climbs through the altitude h (None: it never does)."""
    z, vz = res["z"], res["vz"]
    up = np.nonzero((z[1:] >= h) & (z[:-1] < h) & (vz[1:] > 0))[0]
    if not up.size:
        return None
    k = int(up[0])
    return float(res.t[k] + (h - z[k]) / (z[k + 1] - z[k]) * (res.t[k + 1] - res.t[k]))


def fly(prm, method, dt, t_end):
    """The staged flight: (the sustainer's Result, each stage's figures from the top, the packed
    table of the first part, the sustainer's recovery slots, each separated stage's Result).

    A stage lit at an altitude: the flight is flown first with it unlit (its path up to its ignition
    does not depend on when that is), then again lit at the time the stack climbs through it."""
    design, bs0 = burns(prm)
    _check_step(design, bs0, method, dt)
    ign = list(ignitions(prm, design))
    for k in range(len(ign) - 1, -1, -1):
        if ign[k][0] != ALTITUDE:
            continue
        res = _fly(prm, method, dt, t_end, ign)[0]
        t_h = _crossing(res, ign[k][2])
        name = design.rocket.stages[k].name
        below = next(b for b in burns(prm, ign)[1] if b.stage == k + 1)
        if t_h is None or t_h < below.burnout_s - 1e-9:
            got = (f"it climbs to {float(np.max(res['z'])):.0f} m unlit" if t_h is None else
                   f"it passes it at {t_h:.2f} s, the motor below burns until {below.burnout_s:.2f} s")
            raise InputError(f"{name}.ignition", f"altitude {ign[k][2]:g} m", "an altitude the stack climbs through "
                             f"after the burnout of the motor below ({got})")
        ign[k] = ("launch", t_h + ign[k][1], None)
    return _fly(prm, method, dt, t_end, ign)


def _check_step(design, bs, method, dt):
    """The user's step against each stage's burn (4 steps across the shortest), before any part flies."""
    from ...core.checks import span, step_refusal
    from ...core.methods import get_method

    m = get_method(method) if isinstance(method, str) else method
    if dt is None or getattr(m, "adaptive", False):
        return
    scales = [span(f"the {design.rocket.stages[b.stage].name} motor's burn", b.burnout_s - b.ignition_s)
              for b in bs if b.burnout_s > b.ignition_s]
    text = step_refusal(scales, m.name, float(dt))
    if text:
        raise InputError("dt", dt, text)


def _fly(prm, method, dt, t_end, ign):  # long: the stack's parts and each separated stage, in turn
    from ...core.simulate import simulate
    from .design.staging import stack_table, sub_design, tumble_cd

    design, bs = burns(prm, ign)
    base = MODEL.pack(prm)
    site, isa = prm.site_altitude_m, prm.atmosphere == "isa"
    y = np.array(base.y0, float)
    t = 0.0
    parts, boosters, notes = [], {}, list(base.notes) + ignition_notes(prm, design)
    first_pack = None
    landed = False
    slots: list = []
    for b in bs:
        stack = [x for x in bs if x.stage <= b.stage]
        sub = sub_design(design, 0, b.stage)
        last = b.stage == 0
        t_stop = t_end if last else b.separation_s
        slots = _devices(prm, design, sub_design(design, 0, 0), 0, bs[-1])[0] if last else []
        if t_stop > t + 1e-9 and not landed:
            lit = [x for x in stack if x is b or t - 1e-9 < x.burnout_s and x.ignition_s < t_stop - 1e-9]
            tabinfo = stack_table(sub, stack, 0, b if len(lit) == 1 else lit, t, site, isa)
            pk = _pack(base, tabinfo, b if len(lit) == 1 else lit, prm, slots, t, t_stop, y)
            first_pack = first_pack or pk
            r = simulate(MODEL, prm, method=method, dt=min(dt, (t_stop - t) / 2), packed=pk)
            if not last:
                r.events = _rename(r.events, "stage_")
            parts.append(r)
            landed = r.event("landing") is not None
            y = np.array(_state(r), float)
            t = float(r.t[-1])
        if last or landed:
            if last:
                break
            continue
        # the stage separates: it flies on alone from the stack's state, its motor's table its own
        y[ILATCH:ILATCH + N_DEV] = 0.0
        parts[-1].events.append(EventRecord("separation", t, dict(zip([v.name for v in MODEL.state_vars], y))))
        alone = sub_design(design, b.stage, b.stage)
        bslots, said = _devices(prm, design, alone, b.stage, b)
        notes.extend(said)
        ti = stack_table(alone, [b], b.stage, b, t, site, isa)
        pk_b = _pack(base, ti, b, prm, bslots, t, t_end, y.copy())
        r_b = simulate(MODEL, prm, method=method, dt=dt, packed=pk_b)
        k = _tumble_index(r_b) if not bslots and _unstable(ti, t) else None
        if k is not None:  # from then on it tumbles: OpenRocket's tumbling drag
            head = _upto(r_b, k)
            pk_t = Packed(p=pk_b.p.copy(), tab=pk_b.tab, y0=np.array(_state(head), float), t0=float(head.t[-1]),
                          t1=pk_b.t1, notes=[])
            pk_t.p[CD_FIXED] = tumble_cd(alone.rocket)
            tail = simulate(MODEL, prm, method=method, dt=dt, packed=pk_t)
            head.events.append(EventRecord("tumble", float(head.t[-1]), dict(zip([v.name for v in MODEL.state_vars],
                                                                                  _state(head)))))
            r_b = _join([head, tail])
        r_b.meta["tumbling"] = k is not None
        boosters[b.stage] = r_b
    res = _join(parts)
    res.meta["notes"] = notes
    return res, _figures(design, bs, res, boosters), first_pack, slots, boosters


def _path_figures(paths, b) -> dict:
    """A stage's figures from its path (the stack's flight up to its separation, then its own)."""
    z = np.concatenate([p["z"] for p in paths])
    t = np.concatenate([p.t for p in paths])
    k = int(np.argmax(z))
    top_z, top_t = float(z[k]), float(t[k])
    for p in paths:  # (the apogee event, located between samples, where the path has it)
        e = p.event("apogee")
        if e is not None and e.state["z"] >= top_z - 1e-6:
            top_z, top_t = e.state["z"], e.t
    land = paths[-1].event("landing")
    out = {"apogee_m": top_z, "apogee_time_s": top_t, "ignition_time_s": b.ignition_s,
           "burnout_time_s": b.burnout_s, "separation_time_s": b.separation_s,
           "landing_range_m": float(land.state["x"]) if land else None,
           "flight_time_s": float(land.t) if land else None,
           "landing_speed_mps": float(math.hypot(land.state["vx"], land.state["vz"])) if land else None}
    return out


def _figures(design, bs, res, boosters) -> list[dict]:
    out = []
    for b in sorted(bs, key=lambda x: x.stage):
        if b.stage == 0:
            paths = [res]
        elif b.stage in boosters:
            sep = b.separation_s
            upto = res.t <= sep + 1e-9
            head = Result(t=res.t[upto], columns={k: v[upto] for k, v in res.columns.items()}, units=res.units)
            paths = [head, boosters[b.stage]]
        else:
            continue
        f = _path_figures(paths, b)
        f["stage"] = b.stage + 1
        f["tumbling"] = bool(b.stage in boosters and boosters[b.stage].meta.get("tumbling"))
        f["name"] = design.rocket.stages[b.stage].name
        shown = b.name
        if len(shown) == 32 and all(ch in "0123456789abcdef" for ch in shown):  # a digest: the motor's own name
            shown = f"{b.motor.maker} {b.motor.designation}" + (f"-{b.delay:g}" if b.delay is not None else "-P")
        f["motor"] = shown if b.count == 1 else f"{b.count} x {shown}"
        out.append(f)
    return out


def stage_summary(figs) -> dict:
    """The summary's ``stage_<k>_<figure>`` entries."""
    out = {}
    for f in figs:
        for name in STAGE_FIGURES:
            out[f"stage_{f['stage']}_{name}"] = f[name]
    return out
