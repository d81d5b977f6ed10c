"""The EVEL program: Part 3: leap a motorcycle over cars, buses or the Snake River Canyon."""

from __future__ import annotations

from ..core.program import Program, term
from ..models import jump as M

#: the words of the jump's flags and figures, for a newcomer (see ``Program.terms``)
TERMS = {
    "EVEL": term(
        "Part 3's game, named after Evel Knievel, the stunt rider who jumped rows of cars and buses and in 1974 tried "
        "to cross the Snake River Canyon on a rocket-driven cycle."),
    "take-off ramp": term(
        "The rider leaves the ramp's top edge, the lip, at the ramp's angle and the given speed: the article's first "
        "step sets the flight elevation to the ramp angle.",
        "angle_deg", "speed_mps", "lip_height_m"),
    "C_d (folded drag coefficient)": term(
        "The article's drag is DRAG = C_d V^2, with the body's size, its shape and the air's density (1.19 kg/m^3) "
        "folded into C_d (kg/m); its table 1 gives 0.25 for motorcycle and rider.",
        "cd_kgpm"),
    "flight elevation (GAMA)": term(
        "The angle of the path above the horizontal, atan(vertical speed / horizontal speed); drag acts back along "
        "the path and is split with sin GAMA (vertical) and cos GAMA (horizontal)."),
    "head wind": term(
        "Wind blowing against the rider (+): it adds to the speed through the air, so to the drag; a tail wind (-) "
        "helps.",
        "wind_mps"),
    "apex": term(
        "The top of the flight, where the vertical speed passes through zero.",
        "max_height_m", "apex_x_m"),
    "obstacles": term(
        "As the article sizes them along the jump: a car 6 m, a bus 15 m, the Snake River Canyon 1451 m.",
        "obstacle", "count", "canyon_depth_m"),
    "landing ramp": term(
        "The downward ramp beyond the obstacles and the gap, at the landing slope: touching down on it is a "
        "landing; anywhere else is short, long or a crash.",
        "landing_slope_deg", "gap_m", "landing_ramp_start_m", "landing_ramp_end_m"),
    "touchdown": term(
        "Where the path first meets the ground (ramp, obstacles, gap, canyon or the flat beyond); the run stops "
        "there and the outcome names what was hit.",
        "touchdown_x_m", "touchdown_z_m", "touchdown_speed_mps", "miss_m", "outcome", "verdict", "hint"),
    "impact across the ramp": term(
        "The part of the touchdown speed square to the landing ramp's surface: the blow the rider and the forks "
        "take. Above the safe impact speed the landing is a hard one.",
        "impact_across_ramp_mps", "safe_impact_mps"),
}

PROGRAM = Program(
    name="jump",
    title="EVEL",
    blurb="Part 3: leap a motorcycle over cars, buses or the Snake River Canyon.",
    model=M.MODEL,
    params=M.JumpParams,
    run=M.run,
    default_method="seed-pc2",
    default_dt=0.01,
    page="evel.html",
    url="/evel",
    terms=TERMS,
)
