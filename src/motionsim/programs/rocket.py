"""The Model rocket program: Part 3: a model rocket in the pitch plane, with its launch rod and the wind."""

from __future__ import annotations

from ..core.program import Program, StudyMode, term
from ..models import rocket as M
from ..models.rocket import studies


class MotorNames(tuple):
    """The shipped motors, for a form's list, and ``accepts(name)``: also any name or digest of the motor
    database (``C6-5``, ``AeroTech H128W``), which a request may type; a front end never opens a file a
    request names."""

    @property
    def accepted(self) -> str:
        return ("a shipped motor (" + ", ".join(self) + ") or a motor of the database by name or digest "
                "(C6-5, Estes C6, AeroTech H128W: motionsim rocket motors lists them)")

    def accepts(self, name) -> bool:
        from ..models.rocket.motordb import is_database_name

        return name in self or is_database_name(name)


def motors() -> tuple:
    """The motors a request may name: the shipped ones listed, any of the database's accepted."""
    from ..models.rocket.motors import shipped_names

    return MotorNames(shipped_names())


#: the words of the rocket's flags and figures, for a newcomer (see ``Program.terms``)
TERMS = {
    "weathercocking": term(
        "Like a weathervane, the fins turn the rocket's nose toward the way it moves through the air. In a side wind "
        "that way leans into the wind, so once off the rod the rocket turns and flies upwind (toward +x here).",
        "cm", "wind_mps"),
    "turbulence": term(
        "The wind's random gusting, as OpenRocket draws it: its standard deviation over its average speed (0.1, "
        "10 %, is OpenRocket's default). The same seed blows the same gusts, so a flight repeats exactly.",
        "wind_turbulence", "wind_seed"),
    "wind shear": term(
        "The wind grows with height above the ground: a power law (z / reference height)^exponent, the exponent "
        "about 1/7 over open ground, or a table of speed and direction by altitude read off a forecast sounding.",
        "wind_shear_exponent", "wind_ref_height_m", "wind_profile"),
    "launch rod": term(
        "The guide rod the rocket slides up at the launcher's elevation (90 deg: vertical); on it the rocket cannot "
        "turn, so it keeps its direction until its fins have air speed enough to steer it.",
        "rod_length_m", "angle_deg"),
    "rod clear speed": term(
        "The speed as the rocket leaves the top of the rod. Below about 13.4 m/s (the 44 ft/s rule of thumb) the fins "
        "steer weakly and the wind turns the rocket much further.",
        "rod_clear_speed_mps", "safe_rod_speed_mps"),
    "Cd (drag coefficient)": term(
        "How much drag a shape makes: drag = 0.5 rho Cd A V^2 on the frontal area A (model rockets are near 0.4-0.75). "
        "The seed folds 0.5 rho Cd A into one number, DRAG = C_d V^2 (the field Drag constant (listing), in kg/m).",
        "cd", "drag_coeff_kgpm", "diameter_m", "parachute_cd"),
    "C_m (restoring moment coefficient)": term(
        "The seed's folded coefficient of the turning moment C_m V^2 alpha, where alpha (the angle of attack) is the "
        "angle between where the rocket points and where it moves through the air. Negative: the moment turns the "
        "nose back toward the flight direction, which is what makes the rocket weathercock.",
        "cm"),
    "moment of inertia": term(
        "The turning counterpart of mass (kg m^2): how hard the rocket is to swing about its centre, which depends on "
        "its mass and on how far from the centre that mass is spread.",
        "inertia_kgm2"),
    "motor designation (C6-5)": term(
        "The letter is the total impulse class (A 1.26-2.5 N s, B up to 5, C up to 10: each letter doubles), the "
        "number the average thrust in newtons, and the number after the dash the delay in seconds from burnout to "
        "the ejection charge.",
        "motor"),
    "thrust curve": term(
        "A motor's thrust against time as measured on a test stand, in the RASP .eng format that thrustcurve.org "
        "publishes; seed-c6 is listing 3's own table of thrust, mass and moment of inertia.",
        "motor", "thrust_scale"),
    "burnout": term(
        "The moment the propellant is spent and the thrust ends; the rocket then coasts upward on its speed.",
        "burnout_time_s"),
    "apogee": term(
        "The highest point of the flight, where the vertical speed passes through zero.",
        "apogee_m", "apogee_time_s", "range_at_apogee_m"),
    "ejection delay": term(
        "The seconds from burnout to the motor's ejection charge, which pushes the parachute out; a delay close to "
        "the coast time to apogee opens it near the top.",
        "delay_s", "deploy_lag_s", "parachute_diameter_m"),
    "ISA atmosphere": term(
        "The International Standard Atmosphere: the air's density falls with height from 1.225 kg/m^3 at sea level. "
        "The seed keeps a constant 1.192 kg/m^3, close enough within a few thousand metres of sea level.",
        "atmosphere", "density_kgm3", "site_altitude_m"),
    "pitch damping ratio": term(
        "How quickly the rocket's nodding about its flight direction dies out: 0 never (the seed), 1 just without "
        "overshoot; model rockets are usually designed for 0.05-0.3.",
        "pitch_damping_ratio"),
    "range": term(
        "The horizontal distance from the launcher: + is upwind, where a weathercocking rocket goes while it burns; "
        "under a parachute it drifts back downwind.",
        "range_at_apogee_m", "landing_range_m"),
    "classic": term(
        "Listing 3 as published, kept to reproduce it: no turning until the rocket is a rod's length up, none after "
        "burnout, the listing's mass and inertia table, 3.14159 for pi and g = 9.8.",
        "classic"),
}


def presets() -> dict:
    """The listing's own numbers."""
    return {"listing 3 (as published)": M.classic_params().as_dict()}


def best_angle_point(params, method=None, dt=None) -> dict:
    """The article's figure 3 answer for the params' own wind: the elevation of the highest apogee,
    searched as ``motionsim rocket best-angle`` searches it (:func:`studies.best_angle`)."""
    rows, _ = studies.best_angle(params, [params.wind_mps], method=method or studies.METHOD, dt=dt or studies.DT)
    return {**rows[0].as_dict(), "motor": params.motor}


def best_angle_describe(prms, method=None, dt=None) -> str:
    """The study's flights, in the words of ``motionsim rocket best-angle``."""
    text = studies.describe_best_angle(prms[0], sorted({p.wind_mps for p in prms}), method=method, dt=dt)
    varied = sorted(k for k, v in prms[0].as_dict().items() if k != "wind_mps" and any(p.as_dict()[k] != v for p in prms))
    return text + (f" (also varied: {', '.join(varied)})" if varied else "")


PROGRAM = Program(
    name="rocket",
    title="Model rocket",
    blurb="Part 3: a model rocket in the pitch plane, with its launch rod and the wind.",
    model=M.MODEL,
    params=M.RocketParams,
    run=M.run,
    default_method="seed-pc2",
    default_dt=0.01,
    presets=presets,
    choices={"motor": motors},
    # the article's figure 3: for each wind speed, the launcher elevation of the highest apogee, searched
    # as `motionsim rocket best-angle` searches it (its winds, elevations and step: models/rocket/studies.py)
    study={"mode": "best-angle", "p1": "wind_mps", "v1": studies.WINDS, "p2": "", "metric": "best_angle_deg",
           "goal": "max", "best": "each",
           "metrics": ["best_angle_deg", "apogee_m", "vertical_apogee_m", "gain_m", "tilt_downwind_deg"]},
    study_modes={"best-angle": StudyMode(
        "for each wind, the launcher elevation of the highest apogee, as `motionsim rocket best-angle` finds it "
        "(the grid needs wind_mps)", needs=("wind_mps",), figures=best_angle_point, describe=best_angle_describe)},
    batch_figures=M.batch_summary,
    terms=TERMS,
)
