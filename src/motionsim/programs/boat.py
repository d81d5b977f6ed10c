"""The Boat in waves program: Part 4: a hull of bottles heaving and rolling in the waves."""

from __future__ import annotations

import numpy as np

from ..core.program import Program, StudyMode, term
from ..data import read_csv
from ..models import boat as M


def hulls() -> tuple:
    """The hulls a request may name: the presets (never a CSV file)."""
    return tuple(M.HULL_PRESETS)


def seas() -> tuple:
    """The waters of the seed's wave table."""
    return tuple(dict.fromkeys(r["water"] for r in read_csv("waves.csv")))


def presets() -> dict:
    """The listing's own numbers and every row of the seed's wave table."""
    out = {"listing 4 (as published)": M.classic_params().as_dict()}
    for r in read_csv("waves.csv"):
        out[f"{r['water']}, wind {float(r['wind_mps']):g} m/s (table 1)"] = {"sea": r["water"], "wind_mps": float(r["wind_mps"])}
    return out


#: the words of the boat's flags and figures, for a newcomer (see ``Program.terms``)
TERMS = {
    "bottles": term(
        "Part 4 cuts the hull into narrow vertical slices it calls bottles (figure 3): each floats like a bottle, "
        "pushing up with the weight of the water it displaces where it stands. Their pushes summed heave the boat, "
        "and their moments about the CG roll it.",
        "hull", "bottle_area_m2", "section_length_m"),
    "bottle out": term(
        "A bottle is out when the water surface falls below its bottom: it pushes no more. When every bottle is out, "
        "the hull has left the water: the boat leaps.",
        "left_water", "first_bottle_out_s", "max_bottles_out", "hull_left_water", "hull_left_water_s"),
    "heave": term(
        "The boat's up-and-down motion: the height of its centre of gravity above where it floats at rest.",
        "z0_m", "max_heave_m", "rms_heave_m", "heave_period_s"),
    "roll": term(
        "The boat's side-to-side tilt about its fore-and-aft line, in degrees (+: the right side rises).",
        "axis", "roll0_deg", "max_roll_deg", "rms_roll_deg", "roll_period_s"),
    "pitch": term(
        "The bow-up or bow-down tilt about the crosswise line; fore-and-aft sections or a grid hull give it.",
        "axis", "pitch0_deg"),
    "RAO": term(
        "Response amplitude operator: how far the boat moves per unit of wave, as a curve over the wave period, from "
        "runs in small regular waves (heave amplitude over wave amplitude; roll degrees per metre of wave height). "
        "It peaks near the natural periods.",
        "heave_rao", "roll_deg_per_m", "roll_rao_slope"),
    "natural period": term(
        "The period at which the boat heaves or rolls by itself once disturbed, set by its mass (or moment of "
        "inertia) against the water's springiness. Waves near it build up large motions (resonance): the seed "
        "hull rolls past 45 deg in waves of 1.1-1.3 s.",
        "natural_heave_period_s", "natural_roll_period_s"),
    "regular wave": term(
        "One sine wave of a single height (crest to trough), period and length, as the article's: "
        "surface = height/2 sin(2 pi (t/period + x/length)).",
        "height_m", "period_s", "length_m", "wave_height_m", "wave_period_s", "wave_length_m"),
    "wave length and depth": term(
        "A wave's period fixes its length (the dispersion relation): L = g T^2 / (2 pi) in deep water, 6.25 m at "
        "2 s, and shorter in shallow water. Part 4's table 1 lists shorter waves than deep water would give.",
        "length_m", "depth_m", "wave_length_m"),
    "sea state table": term(
        "Part 4's table 1: the average height, period and length of waves on a body of water (river to open sea) "
        "for a wind speed.",
        "sea", "wind_mps", "wave_source"),
    "beam and head seas": term(
        "Waves arriving from the side (beam seas) roll a boat; waves from ahead (head seas) pitch it.",
        "heading_deg"),
    "significant wave height (Hs)": term(
        "The mean height, crest to trough, of the highest third of the waves: about what an observer calls the "
        "wave height of a rough sea.",
        "hs_m"),
    "peak period (Tp)": term(
        "The wave period that carries the most energy in an irregular sea.",
        "tp_s"),
    "Pierson-Moskowitz, JONSWAP": term(
        "Two wave spectra: how an irregular sea's energy is spread over the wave periods (the run adds many sines "
        "with random phases drawn from it). Pierson-Moskowitz is a fully grown sea; JONSWAP a younger one with a "
        "sharper peak, gamma times higher (3.3 typical; 1 gives Pierson-Moskowitz).",
        "spectrum", "gamma", "components", "seed"),
    "centre of gravity (CG)": term(
        "The balance point of the boat's mass, where the motions are measured; a CG off the centre line makes the "
        "boat float heeled (the static heel).",
        "cg_offset_m", "static_heel_deg"),
    "radius of gyration": term(
        "The distance from the CG at which all the mass, put at that one distance, would give the same moment of "
        "inertia (I = m k^2); by default the mass is spread like the displaced water.",
        "radius_of_gyration_m", "inertia_kg_m2"),
    "inertia rule": term(
        "physical: I = sum m x^2, the true moment of inertia; listing: I = sum 2 m x, the slip of listing 4's "
        "line 218 that produced the published table.",
        "inertia_rule"),
    "metacentric height (GM)": term(
        "Naval architects' measure of a boat's stiffness in roll: at a small roll angle r the righting moment is "
        "m g GM sin r, GM = KB + BM - KG: the centre of buoyancy's height above the keel plus the metacentric "
        "radius (sum A x^2 / displaced volume) less the CG's height. A negative GM: an unstable boat.",
        "kg_m", "gm_m"),
    "added mass and radiation damping": term(
        "A hull that moves pushes water with it (added mass: longer natural periods) and makes waves that carry "
        "energy away (radiation damping); the wave pushes it with less than the surface's full height "
        "(the pressure decays with depth; the hull diffracts it). From the hull's sections by a strip method.",
        "hydrodynamics", "natural_heave_period_s", "hydrostatic_heave_period_s", "damping_ratio_heave"),
    "two pi": term(
        "2 pi = 6.28319 turns a fraction of a wave cycle (t/period + x/length) into radians for the sine; "
        "listing 4's 6.28318 is an option because the published table was computed with it.",
        "two_pi"),
    "damping ratio": term(
        "How fast a motion dies out: 0 never (the seed has no water damping), 1 just without overshoot. Quadratic "
        "roll damping adds a drag-like moment that grows with the roll speed squared.",
        "heave_zeta", "roll_damping", "roll_zeta", "roll_quad", "pitch_zeta", "damping"),
    "grid hull": term(
        "A 3-D hull: the section repeated along a length as columns of bottles, tapering toward the ends, so that "
        "heave, roll and pitch move together.",
        "grid_length_m", "grid_stations", "grid_taper"),
}


def rao_point(params, method=None, dt=None) -> dict:
    """The response amplitudes at the params' own wave period (one point of a response curve)."""
    r = M.rao(params, [params.period_s], method=method, dt=dt, height_m=params.height_m)
    return {k: (v[0] if isinstance(v, np.ndarray) else v) for k, v in r.items()}


def rao_describe(prms, method=None, dt=None) -> str:
    """The response curves a study runs, in the words of ``motionsim boat rao``."""
    heights = sorted({p.height_m for p in prms})
    depths = {p.depth_m for p in prms}
    text = M.describe_rao([p.hull for p in prms], [p.period_s for p in prms], heights[0],
                          depths.pop() if len(depths) == 1 else None, method, dt)
    if len(heights) > 1:
        text = text.replace(f"wave height {heights[0]:g} m", "wave heights " + ", ".join(f"{h:g}" for h in heights) + " m")
    return text


PROGRAM = Program(
    name="boat",
    title="Boat in waves",
    blurb="Part 4: a hull of bottles heaving and rolling in the waves.",
    model=M.MODEL,
    params=M.BoatParams,
    run=M.run,
    default_method="seed-pc2",
    default_dt=0.01,
    presets=presets,
    choices={"hull": hulls, "sea": seas},
    # the response curve of `motionsim boat rao`: its periods and its small wave (models/boat/response.py)
    study={"mode": "rao", "p1": "period_s", "v1": M.rao_grid_text(), "p2": "hull", "v2": list(M.HULL_PRESETS[:3]),
           "metric": "heave_rao", "goal": "max", "metrics": ["heave_rao", "roll_deg_per_m", "roll_rao_slope"],
           "params": {"height_m": M.RAO_HEIGHT_M}},
    study_modes={"rao": StudyMode("the model's response amplitude per wave period, at the params' wave height "
                                  "(the grid needs period_s)", needs=("period_s",), figures=rao_point,
                                  describe=rao_describe)},
    terms=TERMS,
)
