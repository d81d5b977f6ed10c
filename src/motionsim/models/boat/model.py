"""The boat as a model of the core (:data:`MODEL`), its run and its key figures."""

from __future__ import annotations

import math

import numpy as np

from ...core.errors import InputError
from ...core.model import EventSpec, Model, Packed, Var
from .analysis import msdv, observed_period
from .hydrostatics import BoatInfo, pack_info
from .params import BoatParams
from .physics import N_RAD


class BoatModel(Model):
    name = "boat"
    module = "motionsim.models.boat.physics"  # its deriv, events, outputs, deriv_outputs: the driver binds them
    positions = (Var("z", "m", "heave of the CG from the equilibrium waterline"),
                 Var("roll", "rad", "roll angle (pitch for a longitudinal section)"),
                 Var("pitch", "rad", "pitch angle (grid hulls; 0 otherwise)"))
    speeds = (Var("w", "m/s"), Var("q", "rad/s"), Var("q_pitch", "rad/s"),
              *(Var(f"mem_heave{k}", "m", "heave radiation memory state (Cummins, fitted)") for k in range(N_RAD)),
              *(Var(f"mem_roll{k}", "rad", "roll radiation memory state (Cummins, fitted)") for k in range(N_RAD)))
    events = (EventSpec("bottle_out", direction=-1, help="a bottle leaves the water"),
              EventSpec("hull_out", direction=-1, help="the whole hull leaves the water"))
    outputs = (Var("roll_deg", "deg"), Var("pitch_deg", "deg"), Var("wave_m", "m", "water surface at the CG"),
               Var("accel_z", "m/s^2", "vertical acceleration of the CG"), Var("bottles_out", "", "bottles out of the water"))
    Params = BoatParams
    #: a section that rolls past 180 degrees has capsized; heave past 100 m is no wave's (hs <= 30 m)
    figure_ranges = {"max_roll_deg": (-180.0, 180.0), "max_heave_m": (-100.0, 100.0), "rms_roll_deg": (0.0, 180.0)}

    def pack(self, params: BoatParams) -> Packed:
        return pack_info(params)[0]

    def summary(self, result) -> dict:
        """Key figures when run through ``simulate`` directly (``run`` gives the same dict)."""
        try:
            prm = BoatParams(**result.meta.get("params", {}))
        except (TypeError, InputError):
            return {}
        _, info = pack_info(prm)
        attach(result, info)
        return summarize(result, prm, info, result.meta.get("method", ""), result.meta.get("dt", 0.0))

    def work_per_step(self, params: BoatParams) -> int:
        """How many wave components each evaluation of the forces sums (a web request's cost is its
        steps times this)."""
        return int(params.components) if params.spectrum != "none" else 1

    def time_scales(self, params: BoatParams) -> list:
        """The natural periods of heave, roll and pitch."""
        from ...core.checks import period

        info = pack_info(params)[1]
        named = (("the natural heave period", info.heave_period), ("the natural roll period", info.roll_period),
                 ("the natural pitch period", info.pitch_period))
        return [period(w, s) for w, s in named if s and math.isfinite(s) and s > 0]

    def advice(self, params, method, dt):
        info = pack_info(params)[1]
        if info.gm is not None and info.gm < 0:
            return (f"the boat is unstable and capsizes: GM = {info.gm:.3g} m < 0, its CG (kg_m = {info.kg:.3g} m) "
                    f"above the metacentre (KB + BM = {info.kb + info.bm:.3g} m): lower kg_m")
        return ("the boat left the water or the step is too long: try a smaller step dt, damping "
                "(roll_damping = linear, heave_zeta = 0.1) or a wave period away from the natural periods")


MODEL = BoatModel()

DEFAULT_METHOD = "seed-pc2"
DEFAULT_DT = 0.01


def summarize(res, prm: BoatParams, info: BoatInfo, method: str, dt: float) -> dict:
    """A run's key figures (the ``--json`` dict): extremes, rms, observed and natural periods, wave, notes."""
    t = res.t
    z = res["z"] - info.z_eq
    ang = res["roll_deg"]
    skip = min(prm.t_end_s / 2, 10.0) if prm.t_end_s > 20 else 0.0
    out_ev = res.event("bottle_out")
    hull_ev = res.event("hull_out")
    a = "roll" if prm.axis == "roll" else "pitch"
    s = {
        "hull": info.hull.name,
        "mass_kg": info.mass,
        "inertia_kg_m2": info.inertia_r,
        "inertia_rule": prm.inertia_rule,
        "static_heel_deg": math.degrees(info.r_eq),
        "max_heave_m": float(np.max(np.abs(z))),
        f"max_{a}_deg": float(np.max(np.abs(ang))),
        "rms_heave_m": float(np.sqrt(np.mean(z ** 2))),
        f"rms_{a}_deg": float(np.sqrt(np.mean(ang ** 2))),
        "heave_period_s": observed_period(t, z, skip),
        f"{a}_period_s": observed_period(t, ang, skip),
        "natural_heave_period_s": info.heave_period,
        f"natural_{a}_period_s": _finite(info.roll_period),
        "hydrostatic_heave_period_s": info.heave_period,
        f"hydrostatic_{a}_period_s": _finite(info.roll_period),
        "hydrodynamics": prm.hydrodynamics if info.hydro is not None else "none",
        "kg_m": info.kg,
        "kb_m": info.kb,
        "bm_m": info.bm,
        "gm_m": info.gm,
        "left_water": bool(out_ev is not None),
        "first_bottle_out_s": out_ev.t if out_ev else None,
        "max_bottles_out": int(np.max(res["bottles_out"])),
        "hull_left_water": bool(hull_ev is not None),
        "hull_left_water_s": hull_ev.t if hull_ev else None,
        "wave_height_m": info.wave["height_m"],
        "wave_period_s": info.wave["period_s"],
        "wave_length_m": info.wave["length_m"],
        "wave_source": info.wave["source"],
        "damping": info.damping,
        "max_accel_z_mps2": float(np.max(np.abs(res["accel_z"]))),
    }
    s.update(hydro_figures(info))
    if a == "pitch":
        # keep the roll names too, for tools that read them
        s["max_roll_deg"] = s["max_pitch_deg"]
        s["rms_roll_deg"] = s["rms_pitch_deg"]
        s["roll_period_s"] = s["pitch_period_s"]
        s["natural_roll_period_s"] = _finite(info.roll_period)
    if info.pitch_period is not None:
        pd = res["pitch_deg"]
        s["max_pitch_deg"] = float(np.max(np.abs(pd)))
        s["rms_pitch_deg"] = float(np.sqrt(np.mean(pd ** 2)))
        s["pitch_period_s"] = observed_period(t, pd, skip)
        s["natural_pitch_period_s"] = info.pitch_period
    if prm.spectrum != "none":
        s["spectrum"] = prm.spectrum
        s["hs_m"] = info.wave["hs_m"]
        s["tp_s"] = info.wave["tp_s"]
        s["msdv_m_s1_5"] = msdv(t, res["accel_z"])
    notes = list(info.notes)
    if s[f"max_{a}_deg"] > 45:
        notes.append(f"warning: the {a} angle reached {s[f'max_{a}_deg']:.0f} deg: the bottle model (vertical bottles, "
                     "no deck edge) is not meant for such angles; the boat would capsize or ship water (try damping)")
    s["notes"] = notes
    s["method"] = method
    s["dt_s"] = dt
    return s


def hydro_figures(info: BoatInfo) -> dict:
    """The figures of the hydrodynamic coefficients (natural periods with added mass, added-mass and damping
    ratios), or nothing for the bottle model."""
    if info.hydro is None:
        return {}
    out = {k: v for k, v in info.hydro.items() if k not in ("coefficients", "memory")}
    out.update({k: v for k, v in info.hydro.get("memory", {}).items() if k.startswith(("memory_fit", "fastest"))})
    return out


def _finite(x):
    """A period, or None for an unstable mode (no restoring force: no period)."""
    return x if x is not None and math.isfinite(x) else None


def attach(res, info: BoatInfo):
    """Keep the hydrostatics on the result: ``res.boat_info`` (object) and ``res.meta['hydrostatics']`` (JSON)."""
    res.boat_info = info
    res.meta["hydrostatics"] = {
        "mass_kg": info.mass, "inertia_roll_kg_m2": info.inertia_r, "z_eq_m": info.z_eq,
        "heel_eq_deg": math.degrees(info.r_eq), "natural_heave_period_s": info.heave_period,
        "natural_roll_period_s": _finite(info.roll_period), "natural_pitch_period_s": info.pitch_period,
        "kg_m": info.kg, "kb_m": info.kb, "bm_m": info.bm, "gm_m": info.gm,
        "hydrostatic_heave_period_s": info.heave_period, "hydrostatic_roll_period_s": _finite(info.roll_period),
        "hull": info.hull.name, "wave": info.wave, "damping": info.damping,
    }
    res.meta["hydrostatics"].update(hydro_figures(info))


def run(params: BoatParams | None = None, method=None, dt=None, **options):
    """Run the boat; ``result.summary`` is the ``--json`` dict; ``result.meta['boat']`` the BoatInfo.

    A fresh install's first run is interpreted while the compiled code builds; later runs are
    compiled (:func:`~motionsim.core.simulate.simulate`)."""
    from ...core.simulate import simulate

    prm = params if params is not None else BoatParams()
    method = method or DEFAULT_METHOD
    dt = dt or DEFAULT_DT
    packed, info = pack_info(prm, options.get("arithmetic"))
    res = simulate(MODEL, prm, method=method, dt=dt, packed=packed, **options)
    attach(res, info)
    _check_diverged(res, prm, info, method, dt)
    res.summary = summarize(res, prm, info, getattr(method, "name", method), dt)
    return res


def _check_diverged(res, prm: BoatParams, info: BoatInfo, method, dt):
    """Stop a fixed-step run that the step ruined: the step is past the method's stability limit for the
    fastest natural period and the heave grew past any physical size (10 x (wave height + deepest draft) + 1 m)."""
    from ...core.errors import SimulationError
    from ...core.methods import get_method
    from ...core.stability import LIMITS

    m = get_method(method)
    periods = [p for p in (info.heave_period, info.roll_period, info.pitch_period) if p and math.isfinite(p) and p > 0]
    if info.hydro is not None and info.hydro.get("memory", {}).get("fastest_memory_radps"):
        periods.append(2.0 * math.pi / info.hydro["memory"]["fastest_memory_radps"])   # the radiation memory's fastest pole
    limit = LIMITS.get(m.name)
    if m.adaptive or limit is None or not periods:
        return
    omega = 2.0 * math.pi / min(periods)
    if omega * dt <= limit:
        return
    height = prm.hs_m or prm.height_m if prm.spectrum != "none" else prm.height_m
    bound = 10.0 * (float(height or 0.0) + float(np.max(info.hull.draft))) + 1.0
    z = res["z"] - info.z_eq
    bad = np.nonzero(np.abs(z) > bound)[0]
    if bad.size == 0:
        return
    i = int(bad[0])
    safe = 0.5 * limit / omega
    raise SimulationError(
        f"boat: the heave grew to {z[i]:.3g} m, past any physical size ({bound:.3g} m) ({m.name}, dt = {dt:g} s)",
        t=float(res.t[i]), state={k: float(res[k][i]) for k in ("z", "roll", "w", "q")},
        advice=(f"the step is too long for the fastest natural period {min(periods):.3g} s "
                f"(omega*dt = {omega * dt:.3g} > {limit} for {m.name}): use a step dt of {safe:.3g} s or shorter"))
