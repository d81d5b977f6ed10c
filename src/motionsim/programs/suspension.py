"""The Car suspension program: Part 2: a car body on its spring and shock absorber over a road.

Also what its two variants (the quarter and the half car) share: the roads a request may name and
the vehicle classes of the seed's table 1 as presets.
"""

from __future__ import annotations

from ..core.errors import InputError
from ..core.program import Program, StudyMode, term
from ..models.suspension import roads, studies
from ..models import suspension as M

#: the CLI's short flags of the three cars' fields (the others are the field's name, dashed)
FLAGS = {"body_mass_kg": "--mass", "road_seed": "--seed"}
#: the words of the ride figures, shared by the three cars (see ``Program.terms``)
TERMS = {
    "spring and damper": term(
        "The spring pushes back by its constant (N/m) times how far it is compressed; the shock absorber (damper) "
        "resists by its constant (N s/m) times how fast it is compressed.",
        "spring_npm", "damper_nspm"),
    "natural frequency": term(
        "How many times a second the body bounces on its springs once disturbed and left alone, sqrt(k/m) / (2 pi) "
        "for one mass; cars ride near 1-1.5 Hz (listing 2's car 2.25 Hz, part 2's table 1 values only 0.4 Hz).",
        "natural_frequency_hz", "modes"),
    "damping ratio": term(
        "A mode's damping over the damping that would just stop it without overshoot (1): at 0 it bounces for "
        "ever; cars ride at 0.2-0.4.",
        "damping_ratio", "modes"),
    "r.m.s.": term(
        "Root mean square: the square root of the mean of the squares of a signal, its typical size whether it "
        "swings up or down.",
        "rms_body_accel_mps2", "rms_travel_m", "rms_dynamic_tyre_load_n"),
    "weighted r.m.s. acceleration": term(
        "The body's acceleration filtered by ISO 2631-1's Wk curve, which weights each frequency by how strongly a "
        "seated person feels it (most at 4-8 Hz), then r.m.s.: the figure the comfort band and the ranking use.",
        "weighted_rms_accel_mps2"),
    "comfort": term(
        "ISO 2631-1 Annex C's likely reaction to a weighted r.m.s. acceleration, from not uncomfortable (below "
        "0.315 m/s^2) to extremely uncomfortable (above 2 m/s^2).",
        "comfort"),
    "suspension travel": term(
        "The spring's stretch from its length at rest (positive: extended, negative: compressed): how much of "
        "the suspension's room a road uses.",
        "max_travel_m", "rms_travel_m"),
    "dynamic tyre load": term(
        "The road's push on the tyre minus its share of the car's weight at rest; the grip follows it, and when it "
        "falls to minus that share the tyre leaves the road.",
        "max_dynamic_tyre_load_n", "rms_dynamic_tyre_load_n"),
    "settling time": term(
        "The time after the last road feature until the body stays within 2 % of its largest excursion.",
        "settling_time_s"),
    "ISO 8608 road class": term(
        "A random road drawn from ISO 8608's roughness spectrum, class A (very smooth) to H (very rough); each "
        "class is twice as rough, in height, as the one before.",
        "road", "road_seed", "road_length_m"),
    "wheel speed": term(
        "How the damper gets the wheel's vertical speed: slope multiplies the road's slope by the forward speed; "
        "difference divides the change between two road heights one difference step apart by that step, as "
        "listing 2 does (the single car only).",
        "wheel_speed", "difference_step_s"),
    "heavy duty": term(
        "Part 2's table 1: spring and damping constants 20 % higher than standard."),
}



def road_names() -> tuple:
    """The roads a request may name: the seed's, the shapes and the ISO 8608 classes (never a CSV file)."""
    return ("seed", *roads.SHAPES, *(f"iso-{c}" for c in roads.ISO_CLASSES))


def vehicle_presets() -> dict:
    """Spring and damper of every vehicle class of table 1, standard and heavy duty."""
    out = {}
    for v, (k, c, example) in studies.vehicles().items():
        for hd in (False, True):
            k2, c2 = studies.vehicle_values(v, heavy_duty=hd)
            out[f"{v}{' heavy-duty' if hd else ''} ({example}; table 1)"] = {"spring_npm": k2, "damper_nspm": c2}
    return out


def variant_points(base, grid, max_runs) -> list:
    """The compare study's runs: vehicle classes of table 1 (or "base") x heavy duty x load, over the
    base car's road, made by the model's own :func:`studies.variants`; ``[(point, params)]``."""
    for k in grid:
        if k not in ("vehicle", "heavy_duty", "load_kg"):
            raise InputError(f"grid.{k}", k, "vehicle, heavy_duty or load for a comparison of variants")
    names = grid.get("vehicle") or ["base", *studies.vehicles()]
    hds = grid.get("heavy_duty") or [False]
    loads = grid.get("load_kg") or [0.0]
    if len(names) * len(hds) * len(loads) > max_runs:
        raise InputError("grid", len(names) * len(hds) * len(loads), f"at most {max_runs} runs in one study")
    out = []
    for nm in names:
        for hd in hds:
            if not isinstance(hd, bool):
                raise InputError("grid.heavy_duty", hd, "true or false")
            vs = studies.variants(base, [str(nm)], heavy_duty=hd)
            prm = vs[-1].params
            for load in loads:
                if isinstance(load, bool) or not isinstance(load, (int, float)) or not 0 <= load <= 10_000:
                    raise InputError("grid.load_kg", load, "a load in [0, 10000] kg")
                q = prm.replace(load_kg=float(load)) if load else prm
                out.append(({"vehicle": nm, "heavy_duty": hd, "load_kg": load,
                             "label": vs[-1].label + (f" +{load:g} kg" if load else "")}, q))
    return out


def variants_describe(prms, method=None, dt=None) -> str:
    """The comparison's runs, in the words of ``motionsim suspension compare``."""
    return studies.describe_variants(prms, method or "rk4", dt if dt is not None else studies.common_step(prms, method or "rk4"))


PROGRAM = Program(
    name="suspension",
    title="Car suspension",
    blurb="Part 2: a car body on its spring and shock absorber over a road.",
    model=M.MODEL,
    params=M.SuspensionParams,
    run=M.run,
    default_method="rk4",
    default_dt=None,  # run() picks the step from the stiffest mode, the road table and the Wk band (at most 5 ms)
    presets=vehicle_presets,
    choices={"road": road_names},
    study={"mode": "variants", "p1": "vehicle", "v1": ["base", *studies.vehicles()], "p2": "heavy_duty", "v2": [False, True],
           "metric": "weighted_rms_accel_mps2", "goal": "min", "pseudo": ["vehicle", "heavy_duty", "load_kg"]},
    study_modes={"variants": StudyMode("vehicle classes x heavy_duty x load, over one road, at one common step",
                                       points=variant_points, common_dt=studies.common_step,
                                       describe=variants_describe)},
    flags=FLAGS,
    terms=TERMS,
)
