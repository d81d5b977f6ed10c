"""The lunar lander of part 1 (BYTE 1977, listing 1) as a package.

physics: the compiled physics (throttles, thrusts, guidance, deriv/events/outputs, the best-burn
bound) and :class:`LanderParams`; model: :class:`LanderModel` (``MODEL``), whose ``module`` is
physics, the module the compiled driver is bound to; scoring: the verdict and the ``--json``
summary; scenarios: the starts; session: :class:`LanderSession` (one flight stepped by the caller)
and :func:`run`; studies: many starts in one batch; hud: the text HUD; terrain: the ground (flat field, hills); keys: the key map.
"""

from .model import MODEL, LanderModel
from .physics import (
    ABS_H, ALT, AP_KLO, AP_RTOL, AP_VF, ASSIST, AUTO, DRY, DT, FHMAX, FMAX, G, HS, LAND_ALT, MASS, MASS_FIRST, NP,
    OUT_THR, PASS_RANGE, PASS_SPEED, QN, RNG, TERRAIN, THR_GAP, THR_H, THR_MIN, THR_V, VS, VS_CMD, LanderParams, best_burn,
    bound, burn_distance, deriv, engine_throttle, events, guidance, horizontal_dv, outputs, throttles, thrusts,
)
from .scenarios import (
    DIFFICULTIES, GRAVITY_TABLE, SCENARIOS, apollo_start, bodies, classic_arrays, classic_draws, classic_start,
    FAIR_HOVER_S, FAIR_LEAD_S, fair_arrays, fair_start, full_burn_lead, full_burn_leads, gravity_of, make_scenario,
)
from .scoring import MESSAGES, OUTCOMES, REGOLITH_DENSITY, bound_speed, crater_depth, flight_summary, landable, verdict
from .session import MODES, LanderSession, run
from .studies import HUMAN_BRAKE, HUMAN_DELAY_S, HUMAN_WAIT_S, bound_speeds, fly_batch, fly_human, landability_study

__all__ = [
    "ABS_H", "ALT", "AP_KLO", "AP_RTOL", "AP_VF", "ASSIST", "AUTO", "DIFFICULTIES", "DRY", "DT", "FHMAX", "FMAX", "G",
    "FAIR_HOVER_S", "FAIR_LEAD_S", "GRAVITY_TABLE", "HUMAN_BRAKE", "HUMAN_DELAY_S", "HUMAN_WAIT_S", "HS", "LAND_ALT",
    "MASS", "MASS_FIRST", "MESSAGES", "MODEL", "MODES", "NP", "OUTCOMES", "OUT_THR", "PASS_RANGE", "PASS_SPEED", "QN",
    "REGOLITH_DENSITY", "RNG", "SCENARIOS", "TERRAIN", "THR_GAP", "THR_H", "THR_MIN", "THR_V", "VS", "VS_CMD", "LanderModel",
    "LanderParams", "LanderSession", "apollo_start", "best_burn", "bodies", "bound", "bound_speed", "bound_speeds",
    "burn_distance", "classic_arrays", "classic_draws", "classic_start", "crater_depth", "deriv", "engine_throttle",
    "events", "fair_arrays", "fair_start", "flight_summary", "fly_batch", "fly_human", "full_burn_lead",
    "full_burn_leads", "gravity_of", "guidance", "horizontal_dv", "landability_study", "landable", "make_scenario",
    "outputs", "run", "throttles", "thrusts", "verdict"
]
