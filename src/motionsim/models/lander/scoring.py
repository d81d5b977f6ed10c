"""The verdict of a flight: outcome, message, score, crater depth, and the ``--json`` summary."""

from __future__ import annotations

import math

from .physics import PASS_RANGE, PASS_SPEED, LanderParams, bound

OUTCOMES = ("perfect", "good", "long walk", "hard", "crash", "in flight", "aborted")
MESSAGES = {
    "perfect": "The Eagle has landed. Textbook: they will name a crater after you (a small one).",
    "good": "Congratulations, good landing.",
    "long walk": "It's a long walk to base. Pack a lunch.",
    "hard": "Hard landing: the LEM will never fly again, but you will.",
    "crash": "Better luck next time. You have made a new crater",
    "in flight": "Still flying.",
    "aborted": "Flight aborted.",
}
REGOLITH_DENSITY = 1500.0  # kg/m^3


def crater_depth(mass_kg: float, speed_mps: float, g: float) -> float:
    """Crater depth (m), order of magnitude: gravity-regime scaling.

    Diameter D = (E / (rho g))^(1/4) with E = m v^2 / 2 and rho the regolith
    density; a simple bowl is about D/5 deep.
    """
    E = 0.5 * mass_kg * speed_mps**2
    return 0.2 * (E / (REGOLITH_DENSITY * g)) ** 0.25


#: the score's bands: every outcome's lowest score is above the highest of the outcome below it
BAND = {"perfect": 1000, "good": 500, "long walk": 100, "hard": 50, "crash": 0}
SPEED_PTS, RANGE_PTS, FUEL_PTS = 150, 50, 250  # within a band: at most 450, less than the gap to the next band


def verdict(speed_mps: float, range_m: float, fuel_left_kg: float, fuel_start_kg: float,
            mass_kg: float = 1000.0, g: float = 1.62) -> dict:
    """Graded outcome around the seed's pass line (speed < 3 m/s and |range| < 128 m).

    perfect: speed < 1 m/s and |range| < 10 m; good: inside the pass line;
    long walk: speed inside, range outside; hard: 3 <= speed < 6 m/s;
    crash: 6 m/s or more (with a crater depth).  Score: the outcome's band
    (perfect 1000, good 500, long walk 100, hard 50, crash 0) plus, for a
    landing inside the pass line, up to 150 for speed, 50 for range and 250 for
    the fraction of fuel left (at most 450, so a perfect landing always beats a
    good one, whatever the fuel); a long walk adds up to 100 for the fuel.
    ``score_parts`` names the parts.
    """
    speed = abs(speed_mps)
    r = abs(range_m)
    frac = min(max(fuel_left_kg / fuel_start_kg, 0.0), 1.0) if fuel_start_kg > 0 else 0.0
    crater = 0.0
    parts = {}
    if speed < PASS_SPEED and r < PASS_RANGE:
        outcome = "perfect" if (speed < 1.0 and r < 10.0) else "good"
        parts = {"speed": SPEED_PTS * (1 - speed / PASS_SPEED), "range": RANGE_PTS * (1 - r / PASS_RANGE),
                 "fuel": FUEL_PTS * frac}
    elif speed < PASS_SPEED:
        outcome = "long walk"
        parts = {"fuel": 100 * frac}
    elif speed < 6.0:
        outcome = "hard"
    else:
        outcome = "crash"
        crater = crater_depth(mass_kg, speed, g)
    parts = {"landing": BAND[outcome], **{k: round(v) for k, v in parts.items()}}
    msg = MESSAGES[outcome]
    if outcome == "crash":
        msg += f" {crater:.2f} m deep."
    return {"outcome": outcome, "message": msg, "score": sum(parts.values()), "score_parts": parts,
            "crater_depth_m": round(crater, 3), "well": outcome in ("perfect", "good")}


def landable(start: LanderParams) -> bool:
    """The best-burn bound's answer: can this start be landed inside the pass line at all?"""
    sp, T, fh = bound(start.altitude_m, start.range_m, start.vspeed_mps, start.hspeed_mps, start.mass_kg,
                      start.fuel_kg, start.max_thrust_n, start.burn_rate, start.gravity_mps2, start.land_alt_m)
    return bool(sp < PASS_SPEED)


def bound_speed(start: LanderParams) -> float:
    return float(bound(start.altitude_m, start.range_m, start.vspeed_mps, start.hspeed_mps, start.mass_kg,
                       start.fuel_kg, start.max_thrust_n, start.burn_rate, start.gravity_mps2, start.land_alt_m)[0])


def _r(x, nd=6):
    return round(float(x), nd)


def flight_summary(prm: LanderParams, st: dict, t: float, touched: bool, aborted: bool = False, mode=None,
                   modes=None) -> dict:
    """The --json summary of a flight from the state at touchdown (or the final state).

    ``modes``: every mode that flew a part of the flight (default: ``mode``, or the start's flags);
    ``autopilot`` and ``assist`` say whether that mode flew any part, ``assisted`` either.
    """
    if modes is None:
        modes = {mode} if mode else {"autopilot" if prm.autopilot else ("assist" if prm.assist else "manual")}
    mass = max(st["mass"], prm.dry_kg)
    fuel_left = mass - prm.dry_kg
    speed = math.hypot(st["vspeed"], st["hspeed"])
    out = {}
    if touched:
        v = verdict(speed, st["range"], fuel_left, prm.fuel_kg, mass, prm.gravity_mps2)
        out.update(outcome=v["outcome"], message=v["message"], score_parts=v["score_parts"], touchdown_speed_mps=_r(speed),
                   touchdown_vspeed_mps=_r(st["vspeed"]), touchdown_hspeed_mps=_r(st["hspeed"]))
    else:
        v = {"score": 0, "crater_depth_m": 0.0}
        out.update(outcome="aborted" if aborted else "in flight", message=MESSAGES["aborted" if aborted else "in flight"],
                   touchdown_speed_mps=None)
    out.update(range_m=_r(st["range"]), fuel_left_kg=_r(fuel_left),
               fuel_left_pct=_r(100 * fuel_left / prm.fuel_kg if prm.fuel_kg > 0 else 0.0, 3),
               flight_time_s=_r(t), score=v["score"], crater_depth_m=v["crater_depth_m"],
               landable=landable(prm), bound_speed_mps=_r(min(bound_speed(prm), 1e9), 4),
               altitude_m=_r(st["altitude"]), vspeed_mps=_r(st["vspeed"]), hspeed_mps=_r(st["hspeed"]),
               mass_kg=_r(mass), scenario=prm.scenario, seed=prm.seed, body=prm.body,
               gravity_mps2=prm.gravity_mps2, autopilot="autopilot" in modes, assist="assist" in modes,
               assisted=bool({"autopilot", "assist"} & set(modes)), modes=sorted(modes))
    return out

