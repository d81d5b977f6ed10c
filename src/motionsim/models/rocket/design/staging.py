"""A design flown as stages: when each motor burns and each stage separates, and the table of a stack.

A design's stages are listed from the top (the sustainer first).  The lowest stage's motor is lit at
launch; each stage above is lit by the ejection charge of the motor below it (a ``-0`` booster's
charge fires at its burnout: the usual low-power staging, OpenRocket's automatic ignition); a lower
stage separates at its ``separation_event`` (the upper stage's ignition, its own ignition, burnout or
ejection charge, or launch) plus its delay.  Until a stage separates the stack flies as one rocket:
the stages above it and it (structure and motors, the burning one losing its propellant), with the
aerodynamics of that stack; after it, the stage flies on its own (:func:`sub_design`: a design of
some of the stages, laid out again from its fore end).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np

from ....core.errors import InputError
from .components import BodyTube, InnerTube, Rocket
from .ignition import IGNITIONS
from .layout import layout
from .mass import Mass, check_clusters, cluster_motors, structure

#: the separation events a staged flight flies (``never`` is refused: the stages would never part)
FLOWN = ("upper_ignition", "ignition", "burnout", "ejection", "launch")


@dataclass(frozen=True)
class StageBurn:
    """One stage's motor in a staged flight: which stage (0: the sustainer), the motor (one of the
    cluster's ``count``), its ejection delay (None: plugged), when it is lit and burns out, and when
    the stage leaves the one above (None: the sustainer, which never separates)."""

    stage: int
    name: str
    motor: object
    delay: float | None
    count: int
    ignition_s: float
    burnout_s: float
    separation_s: float | None


def stage_mount(stage):
    """The component of a stage that holds its motor: the first marked as a mount, else its last inner
    tube (None: the stage has no mount)."""
    comps = [c for top in stage.components for c in top.walk()]
    marked = [c for c in comps if isinstance(c, (InnerTube, BodyTube)) and c.motor_mount]
    if marked:
        return marked[0]
    inner = [c for c in comps if isinstance(c, InnerTube)]
    return inner[-1] if inner else None


def plan(rocket: Rocket, motors: list, ignitions: list | None = None) -> list[StageBurn]:
    """The burn and separation times of a design's stages (``motors``: (name, motor, delay) for each
    stage from the sustainer down; ``ignitions``: (event, delay s) for each, from IGNITIONS, default
    the ejection charge below with no delay); the lowest first."""
    stages = rocket.stages
    ignitions = ignitions or [("automatic", 0.0)] * len(stages)
    if len(motors) != len(stages):
        raise InputError("stage_motors", len(motors) - 1, f"{len(stages) - 1} motors, one for each stage below the "
                         f"sustainer of {rocket.name or 'the design'} (it has {len(stages)} stages)")
    out: list[StageBurn] = []
    t_ign = 0.0
    for k in range(len(stages) - 1, -1, -1):
        stage = stages[k]
        name, motor, delay = motors[k]
        mount = stage_mount(stage)
        if mount is None:
            raise InputError("stage_motors", stage.name, f"a motor mount (an inner tube) in the stage '{stage.name}' "
                             "for its motor")
        count = mount.tube_count if isinstance(mount, InnerTube) else 1
        burnout = t_ign + motor.burnout_time
        t_next = None
        if k > 0:
            ev, lag = ignitions[k - 1]
            if ev not in IGNITIONS or not (lag >= 0.0 and lag < 1e3):
                raise InputError(f"{stages[k - 1].name}.ignition", f"{ev} + {lag:g} s", "an upper stage lit by the "
                                 "ejection charge or the burnout of the motor below, or at launch, after a delay of "
                                 "0 s or more (under 1000 s)")
            if delay is None and ev in ("automatic", "ejection_charge"):
                raise InputError("stage_motors", name, f"a booster motor with an ejection charge to light the stage "
                                 f"above ({name} is plugged): a -0 motor")
            t_next = {"burnout": burnout, "launch": 0.0}.get(ev, burnout + (delay or 0.0)) + lag
        sep = None
        if k > 0:
            ev = stage.separation_event
            if ev not in FLOWN:
                raise InputError(f"{stage.name}.separation_event", ev, "a separation that happens: one of "
                                 + ", ".join(FLOWN))
            if ev == "ejection" and delay is None:
                raise InputError(f"{stage.name}.separation_event", ev, f"a separation that happens ({name} is "
                                 "plugged: no ejection charge)")
            base = {"upper_ignition": t_next, "ignition": t_ign, "burnout": burnout,
                    "ejection": burnout + (delay or 0.0), "launch": 0.0}[ev]
            sep = base + stage.separation_delay_s
            if sep > t_next + 1e-9 and ignitions[k - 1][0] != "launch":  # (lit at a time: both may burn at once)
                raise InputError(f"{stage.name}.separation_delay_s", stage.separation_delay_s,
                                 "a separation at or before the ignition of the stage above (it is lit at "
                                 f"{t_next:.3g} s)")
            below = out[-1].separation_s if out and out[-1].separation_s is not None else 0.0
            if sep < below - 1e-9:
                raise InputError(f"{stage.name}.separation_event", f"{ev} + {stage.separation_delay_s:g} s",
                                 f"a separation at or after the stage below has left it (at {below:.3g} s; this one "
                                 f"would part at {sep:.3g} s)")
        out.append(StageBurn(k, name, motor, delay, count, t_ign, burnout, sep))
        if t_next is not None:
            t_ign = t_next
    return out


_SUB: dict = {}


def sub_design(design, first: int, last: int):
    """A design of the stages ``first``..``last`` of ``design`` (kept per design), laid out from the
    fore end of its top stage."""
    from .flight import Design

    if first == 0 and last == len(design.rocket.stages) - 1:
        return design
    key = (id(design), first, last)
    hit = _SUB.get(key)
    if hit is not None and hit[0] is design:
        return hit[1]
    r = design.rocket
    stages = copy.deepcopy(r.stages[first:last + 1])
    sub = Rocket(name=f"{r.name} ({', '.join(s.name for s in stages)})", stages=stages, source=r.source)
    out = Design(rocket=layout(sub), simulations=design.simulations, warnings=design.warnings, source=design.source)
    if len(_SUB) > 256:
        _SUB.clear()
    _SUB[key] = (design, out)
    return out


def stack_mass(rocket: Rocket, burns: list, first: int, t: float) -> Mass:
    """The stack's structure and motors at time t (``burns``: the StageBurn of each of its stages;
    ``first``: the design's index of the stack's top stage); each motor's mass falls from its ignition."""
    total = structure(rocket)
    for b in burns:
        mount = stage_mount(rocket.stages[b.stage - first])
        mm = float(b.motor.mass_at(max(t - b.ignition_s, 0.0)))
        total = total + _motors_at(mount, b.motor, mm, b.count)
    return total


def _motors_at(mount, motor, mass_one, count) -> Mass:
    fore = mount.x + mount.length_m + getattr(mount, "overhang_m", 0.0) - motor.length_m
    return cluster_motors(mount, motor, mass_one, fore, count)


def stack_table(design, burns: list, first: int, burning: StageBurn, t_start: float, site_altitude_m=0.0, isa=True):
    """The flight's table for the stack of the design's stages ``first`` down to the lowest in ``burns``
    (a :func:`sub_design`), with ``burning``'s motor lit at its ignition time (the time columns in the
    flight's time, from ``t_start``); the others' masses as they are at each time.

    Returns (table, aero, loaded mass at t_start less nothing burnt of the burning motor, the burning
    motors' propellant, the pitch-damping coefficient about the CG at t_start, the last time row);
    ``burning`` a list: those motors burning at once (the thrust column their sum, counts included)."""
    check_clusters(design.rocket)
    if isinstance(burning, (list, tuple)):
        return _together(design, burns, first, list(burning), t_start, site_altitude_m, isa)
    motor = burning.motor
    time = burning.ignition_s + np.asarray(motor.time, float)
    thrust = np.asarray(motor.thrust, float)
    impulse = np.asarray(motor.cumulative_impulse, float)
    return _table(design, burns, first, [burning], t_start, site_altitude_m, isa, time, thrust, impulse)


def _together(design, burns, first, burning, t_start, site_altitude_m, isa):
    """The table of a stack with several motors burning at once: their thrust (each times its cluster's
    count) summed on the union of their times, its impulse the summed thrust's integral."""
    time = np.unique(np.concatenate([b.ignition_s + np.asarray(b.motor.time, float) for b in burning]))
    thrust = sum(b.count * np.interp(time - b.ignition_s, b.motor.time, b.motor.thrust, left=0.0, right=0.0)
                 for b in burning)
    impulse = np.concatenate(([0.0], np.cumsum(np.diff(time) * (thrust[1:] + thrust[:-1]) / 2)))
    return _table(design, burns, first, burning, t_start, site_altitude_m, isa, time, thrust, impulse)


def _table(design, burns, first, burning, t_start, site_altitude_m, isa, time, thrust, impulse):
    from . import aero as aero_mod
    from .flight import MACH_DM, MACH_MAX, aero_of

    if t_start < time[0] - 1e-12:  # not lit yet: no thrust from the start until it is
        time = np.concatenate(([t_start], time))
        thrust = np.concatenate(([0.0], thrust))
        impulse = np.concatenate(([0.0], impulse))
    n_t = time.size
    rows = max(n_t, int(round(MACH_MAX / MACH_DM)) + 1)
    aero = aero_of(design, site_altitude_m, isa, rows)
    rocket = design.rocket
    tab = np.zeros((rows, 10))
    tab[:n_t, 0], tab[n_t:, 0] = time, time[-1]
    tab[:n_t, 1] = thrust
    tab[:n_t, 2], tab[n_t:, 2] = impulse, impulse[-1]
    for k, tk in enumerate(time):
        m = stack_mass(rocket, burns, first, float(tk))
        tab[k, 3], tab[k, 4], tab[k, 5] = m.mass, m.inertia, m.cg
    tab[n_t:, 3:6] = tab[n_t - 1, 3:6]
    tab[:, 6] = aero.cn_alpha[:rows]
    tab[:, 7] = aero.cp[:rows]
    tab[:, 8] = aero.cd_off[:rows]
    tab[:, 9] = aero.cd_on[:rows]
    # the loaded mass the flight's impulse law starts from: the burning motors full, the others as at t_start
    m0 = stack_mass(rocket, [b for b in burns if all(b is not x for x in burning)], first, t_start).mass \
        + sum(b.count * b.motor.total_kg for b in burning)
    cg0 = float(np.interp(t_start, time, tab[:n_t, 5]))
    damp = float(aero_mod.damping(rocket, about_m=cg0))
    return tab, aero, m0, sum(b.count * b.motor.propellant_kg for b in burning), damp, n_t - 1


#: a tumbling body's drag coefficients (OpenRocket's technical documentation, section 3.5: measured
#: on tumbling models): a fin's, on its planform area, and a body's, on its side (planform) area; and
#: the fins' efficiency by their count (index: fins in the set, 1 to 7; more take 7's)
TUMBLE_CD_FIN, TUMBLE_CD_BODY = 1.42, 0.56
TUMBLE_FIN_EFFICIENCY = (0.0, 0.5, 1.0, 1.41, 1.81, 1.73, 1.90, 1.85)


def tumble_cd(rocket: Rocket) -> float:
    """The drag coefficient (on the reference area) of the rocket tumbling end over end: the fins'
    1.42 on one fin's planform area times the efficiency of their count, and the bodies' 0.56 on
    their side area, summed (the published method of OpenRocket's tumbling stages)."""
    from . import aero
    from .components import FinSet, NoseCone, Transition
    from .mass import fin_planform
    from .shapes import radius, transition_radius

    fins = body = 0.0
    for c in rocket.walk():
        if isinstance(c, FinSet):
            fins += fin_planform(c)[0] * TUMBLE_FIN_EFFICIENCY[min(c.count, len(TUMBLE_FIN_EFFICIENCY) - 1)]
    for c in rocket.external():
        if isinstance(c, NoseCone):
            x = np.linspace(0.0, c.length_m, 201)
            body += float(np.trapezoid(2 * radius(c.shape, c.shape_param, x, c.length_m, c.aft_radius_m), x))
        elif isinstance(c, Transition):
            x = np.linspace(0.0, c.length_m, 201)
            r = transition_radius(c.shape, c.shape_param, x, c.length_m, c.fore_radius_m, c.aft_radius_m)
            body += float(np.trapezoid(2 * r, x))
        elif isinstance(c, BodyTube):
            body += 2 * c.outer_radius_m * c.length_m
    area, _ = aero.reference(rocket)
    return (TUMBLE_CD_FIN * fins + TUMBLE_CD_BODY * body) / area
