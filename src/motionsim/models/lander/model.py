"""The lander as the core sees it: state, events, outputs, packing of the parameters, the summary."""

from __future__ import annotations

import numpy as np

from ...core.model import EventSpec, Model, Packed, Var
from .physics import (
    AP_KLO, AP_RTOL, AP_VF, ASSIST, AUTO, DRY, DT, FHMAX, FMAX, G, LAND_ALT, MASS_FIRST, NP, OUT_THR, QN, THR_GAP,
    TERRAIN, THR_H, THR_MIN, THR_V, VS_CMD, ABS_H, LanderParams,
)
from .scoring import flight_summary
from .terrain import contact


class LanderModel(Model):
    name = "lander"
    module = "motionsim.models.lander.physics"  # deriv, events and outputs: the compiled driver binds to them
    positions = (Var("altitude", "m", "up positive"), Var("range", "m", "to base, positive to the left"))
    speeds = (Var("vspeed", "m/s", "up positive"), Var("hspeed", "m/s", "positive to the left"), Var("mass", "kg"))
    events = (EventSpec("touchdown", direction=-1, terminal=True, help="altitude below the landing height"),
              EventSpec("fuel_out", direction=-1, terminal=False, help="mass reaches the dry mass"))
    outputs = (Var("speed", "m/s"), Var("fuel", "kg"), Var("throttle_v", ""), Var("throttle_h", ""))
    Params = LanderParams

    def pack(self, prm: LanderParams, dt: float = 0.01) -> Packed:
        p = np.zeros(NP)
        p[G] = prm.gravity_mps2
        p[FMAX] = prm.max_thrust_n
        p[FHMAX] = prm.hthrust
        p[QN] = prm.burn_rate
        p[DRY] = prm.dry_kg
        p[THR_V] = prm.throttle_v
        p[THR_H] = prm.throttle_h
        p[AUTO] = float(prm.autopilot)
        p[ASSIST] = float(prm.assist)
        p[VS_CMD] = prm.vs_cmd_mps
        p[THR_MIN] = prm.throttle_min
        p[THR_GAP] = prm.throttle_gap
        p[ABS_H] = float(prm.abs_h_burn)
        p[MASS_FIRST] = float(prm.mass_first)
        p[DT] = dt
        p[LAND_ALT] = prm.land_alt_m
        p[AP_VF] = prm.ap_touchdown_mps
        p[AP_KLO] = prm.ap_k_lo
        p[AP_RTOL] = prm.ap_range_tol_m
        p[OUT_THR] = 1.0
        p[TERRAIN] = float(prm.terrain)
        y0 = np.array([prm.altitude_m, prm.range_m, prm.vspeed_mps, prm.hspeed_mps, prm.mass_kg])
        notes = []
        if prm.max_thrust_n <= prm.mass_kg * prm.gravity_mps2:
            notes.append("the engine cannot lift the start mass (thrust <= weight)")
        return Packed(p=p, tab=np.zeros((2, 2)), y0=y0, t0=0.0, t1=prm.t_end_s, notes=notes)

    def summary(self, result) -> dict:
        prm = LanderParams(**result.meta["params"]) if result.meta.get("params") else LanderParams()
        ev = result.event("touchdown")
        fin = result.final
        if ev is not None:
            st = ev.state
            out = flight_summary(prm, st, ev.t, touched=True)
            return contact(out, st["range"]) if prm.terrain else out
        return flight_summary(prm, fin, float(result.t[-1]), touched=False)

    def advice(self, params, method, dt):
        return "the lander is stiff only through its controller: try a step dt = 0.01 s"


MODEL = LanderModel()
