"""One flight and many: :func:`run` (a single flight with its warnings and figures), :func:`run_many`
(a compiled batch), and the warnings a rocketeer reads after a flight.  The physics they fly is
:mod:`.physics`."""

from __future__ import annotations

import math

import numpy as np

from ...core.errors import InputError
from .figures import RECOVERY_FIGURES, batch_figures
from .physics import (
    C_CG, C_CP, C_INERTIA, CM_RHO, MACH_DM, MODEL, T_LAST_ROW, altitude_check, device_figures, ejection_delay,
    motor_of, recovery_slots, recovery_warnings,
)
from .params import RocketParams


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
    if prm.parachute_diameter_m is not None and prm.parachute_event == "ejection" and ej is not None and ap is not None:
        dt = ej.t - ap.t
        spd = math.hypot(ej.state["vx"], ej.state["vz"])
        if abs(dt) > 1.0:
            when = "before" if dt < 0 else "after"
            burn = res.event("burnout")
            best = f" (the optimum delay is {ap.t - burn.t:.1f} s)" if burn is not None else ""
            out.append(f"ejection {abs(dt):.1f} s {when} apogee at {spd:.1f} m/s: "
                       f"choose a {'longer' if dt < 0 else 'shorter'} delay{best}")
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
    from .stages import staged

    if staged(params):
        return _run_staged(params, method, dt, options)
    design = params.design is not None and not params.classic
    if design and "packed" not in options:
        options["packed"] = MODEL.pack(params)
    res = simulate(MODEL, params, method=method, dt=dt, **options)
    motor = motor_of(params)
    slots = recovery_slots(params, motor, ejection_delay(params, motor))[0]
    _recovery_figures(res, params, slots, method, dt)
    if design:
        from .design.flight import stability, stability_warnings

        pk = options["packed"]
        n_t = int(pk.p[T_LAST_ROW]) + 1
        fig = stability(res, params, (pk.tab[:n_t, 0], pk.tab[:n_t, C_CG]), pk.tab[:, C_CP], pk.p[MACH_DM])
        res.summary.update(fig)
        res.meta["warnings"] += stability_warnings(fig, params)
    return res


def _recovery_figures(res, params, slots, method, dt):
    """The warnings and each recovery device's figures of a flight (staged or not), in place."""
    altitude_check(res, slots)
    res.meta["warnings"] = (warnings_for(res, params) + recovery_warnings(res, params, slots)
                            + step_warnings(res, params, dt, method.adaptive))
    res.meta["recovery"] = device_figures(res, slots)
    keep = RECOVERY_FIGURES[: 1 + 5 * len(slots)] if slots else ()
    for name in RECOVERY_FIGURES:
        if name not in keep:
            res.summary.pop(name, None)  # a flight without recovery keeps the figures it always had


def _run_staged(params, method, dt, options):
    """A staged flight (:mod:`.stages`): the sustainer's Result with each stage's figures."""
    from .design.flight import stability, stability_warnings
    from .stages import fly, stage_summary

    res, figs, pk, slots, boosters = fly(params, method.name, dt, float(options.get("t1") or params.t_end_s))
    res.summary = MODEL.summary(res)
    _recovery_figures(res, params, slots, method, dt)
    n_t = int(pk.p[T_LAST_ROW]) + 1
    first = res.t <= pk.t1 + 1e-9
    head = type(res)(t=res.t[first], columns={k: v[first] for k, v in res.columns.items()}, units=res.units,
                     events=[e for e in res.events if e.t <= pk.t1 + 1e-9])
    fig = stability(head, params, (pk.tab[:n_t, 0], pk.tab[:n_t, C_CG]), pk.tab[:, C_CP], pk.p[MACH_DM])
    res.summary.update(fig)
    res.summary.update(stage_summary(figs))
    res.meta["warnings"] += stability_warnings(fig, params)
    res.meta["stages"] = figs
    # (each separated stage's own flight, for plots: an attribute, not meta, which --json writes)
    res.stage_flights = {f["stage"]: boosters[f["stage"] - 1] for f in figs if f["stage"] - 1 in boosters}
    return res


def pack_many(param_list):
    """Stack the p rows and initial states of several parameter sets that share one table."""
    from .stages import staged

    for q in param_list:
        if staged(q):
            raise InputError("stage_motors", q.stage_motors, "a single flight (a staged flight is not batched)")
    packs = [MODEL.pack(q) for q in param_list]
    tab = packs[0].tab
    for pk in packs[1:]:
        if pk.tab.shape != tab.shape or not np.array_equal(pk.tab, tab):
            raise InputError("batch", "tables differ", "parameter sets sharing one motor, mass and inertia")
    # (a row's wind table and turbulence series follow its named entries: shorter rows padded)
    P = np.zeros((len(packs), max(pk.p.size for pk in packs)))
    for i, pk in enumerate(packs):
        P[i, :pk.p.size] = pk.p
    return P, np.vstack([pk.y0 for pk in packs]), tab


def run_many(param_list, method="seed-pc2", dt=0.01, t1=None):
    """Many flights in one compiled parallel loop: apogee, landing range, ... per run (arrays)."""
    from ...core.batch import run_batch

    P, Y0, tab = pack_many(param_list)
    t1 = t1 or max(q.t_end_s for q in param_list)
    out = run_batch(MODEL, P, Y0, tab, t1, method=method, dt=dt)
    return {**batch_figures(out, MODEL), "status": out["status"]}
