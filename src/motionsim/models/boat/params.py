"""The boat's parameters (:class:`BoatParams`) and listing 4's configuration (:func:`classic_params`)."""

from __future__ import annotations

from dataclasses import dataclass

from ...core.params import Params, param
from .physics import TWO_PI_LISTING, TWO_PI_TRUE


@dataclass(frozen=True)
class BoatParams(Params):
    hull: str = param("seed", "", help="hull preset (seed, flat-bottom, deep-vee, catamaran, trihull) or CSV x,draft[,area]")
    bottle_area_m2: float | None = param(None, "m^2", hi=1e4, lo=0, lo_open=True,
                                         help="area of each bottle (default: bottle spacing x section length)", label="Area of each bottle")
    section_length_m: float = param(1.0, "m", hi=1000, lo=0, lo_open=True, help="length of hull the section stands for",
                                    label="Length of hull per section")
    grid_length_m: float | None = param(None, "m", hi=1000, lo=0, lo_open=True,
                                        help="3-D grid hull: extrude the section over this length (heave, roll and pitch)",
                                            label="3-D hull length", advanced=True)
    grid_stations: int = param(10, "", lo=2, hi=200, help="stations along a grid hull", label="3-D hull stations", advanced=True)
    grid_taper: float = param(0.5, "", lo=0, hi=1, help="draft at the ends of a grid hull, as a fraction of midships",
                              label="3-D hull end draft (fraction)", advanced=True)
    axis: str = param("roll", "", choices=("roll", "pitch"),
                      help="roll (lateral sections) or pitch (longitudinal sections: the angle is pitch)", label="Motion (roll or pitch)")
    rho_kgm3: float = param(1025.0, "kg/m^3", hi=20000, lo=1.0, help="water density (sea water; fresh water is 1000)",
                            label="Water density", advanced=True)
    gravity_mps2: float = param(9.8, "m/s^2", hi=100, lo=0.01,
                                help="gravitational acceleration (the seed's value)", advanced=True)
    mass_kg: float | None = param(None, "kg", hi=1e9, lo=0, lo_open=True,
                                  help="mass (default: the displaced water at the equilibrium drafts)")
    cg_offset_m: float = param(0.0, "m", lo=-10, hi=10,
                               help="CG across the hull from the centre line (+ right): the boat floats heeled",
                                   label="CG off the centre line")
    kg_m: float | None = param(None, "m", lo=-10, hi=10,
                               help="height of the CG above the keel (default: the preset's; a CSV hull: at the centre of "
                                    "buoyancy, GM = BM)", label="CG height above the keel (KG)")
    radius_of_gyration_m: float | None = param(None, "m", hi=100, lo=0, lo_open=True,
                                               help="roll radius of gyration (default: sum m x^2, mass spread like the displaced water)")
    inertia_rule: str = param("physical", "", choices=("physical", "listing"),
                              help="physical: I = sum m x^2; listing: I = sum 2 m x as listing 4 line 218 prints it",
                                  label="Inertia rule (physical or the listing's)", advanced=True)
    two_pi: float = param(TWO_PI_TRUE, "rad", lo=6.28, hi=6.29, help="2 pi (the listing uses 6.28318)",
                          label="Two pi (listing constant)", advanced=True)
    hydrodynamics: str = param("strip", "", choices=("strip", "bem", "none"),
                               help="strip: added mass, radiation damping and wave excitation from the hull's sections "
                                    "(strip method); bem: the same from Capytaine (the [bem] extra); none: the bottles "
                                    "alone, as the seed", label="Hydrodynamics (strip, bem or none)")
    # regular wave
    height_m: float = param(0.2, "m", hi=30, lo=0, help="wave height, crest to trough (0: calm water)", label="Wave height")
    length_m: float | None = param(None, "m", hi=1e5, lo=0, lo_open=True,
                                   help="wave length (default: from period and depth by the dispersion relation)", label="Wave length")
    period_s: float = param(2.0, "s", lo=0.1, hi=1000, help="wave period", label="Wave period")
    depth_m: float | None = param(None, "m", hi=1e5, lo=0, lo_open=True, help="water depth (default: deep water)", label="Water depth")
    heading_deg: float = param(0.0, "deg", lo=-180, hi=180,
                               help="wave direction: 0 along x (beam seas for roll), 90 along the hull (head seas for pitch)",
                                   label="Wave heading")
    # sea state table and irregular seas
    sea: str | None = param(None, "", help="body of water of part 4 table 1 (river, lake, inlet, bay, open-sea), with a wind",
                            label="Sea (table 1)")
    wind_mps: float | None = param(None, "m/s", help="wind speed of part 4 table 1 (2, 5, 10 or 20), with a sea", label="Wind (table 1)")
    spectrum: str = param("none", "", choices=("none", "pm", "jonswap"),
                          help="irregular sea: none (regular wave), pm (Pierson-Moskowitz) or jonswap", label="Irregular sea spectrum")
    hs_m: float | None = param(None, "m", hi=30, lo=0, lo_open=True, help="significant wave height (default: the wave height)",
                               label="Significant wave height Hs")
    tp_s: float | None = param(None, "s", lo=0, lo_open=True, hi=1000, help="peak period (default: the wave period)",
                               label="Peak period Tp")
    gamma: float = param(3.3, "", lo=1, hi=10, help="JONSWAP peak enhancement", label="JONSWAP peak factor γ", advanced=True)
    components: int = param(64, "", lo=4, hi=2000, help="sine components of the irregular sea", label="Wave components", advanced=True)
    seed: int = param(1, "", lo=0, help="random seed of the irregular sea", label="Sea seed")
    # damping
    heave_zeta: float = param(0.0, "", lo=0, hi=5, help="heave damping ratio (0: none, as the seed)", label="Heave damping ratio")
    roll_damping: str = param("none", "", choices=("none", "linear", "quadratic"),
                              help="roll damping: none (the seed), linear, quadratic (= linear + quadratic)")
    roll_zeta: float = param(0.05, "", lo=0, hi=5, help="linear roll damping ratio (with roll damping linear or quadratic)",
                             label="Roll damping ratio")
    roll_quad: float = param(0.0, "1/rad", hi=1000, lo=0, help="quadratic roll damping k: moment = -k I q|q| (with roll damping quadratic)",
                             label="Quadratic roll damping", advanced=True)
    pitch_zeta: float = param(0.0, "", lo=0, hi=5, help="pitch damping ratio (grid hulls)", label="Pitch damping ratio")
    # start and end
    z0_m: float = param(0.0, "m", lo=-100, hi=100, help="initial heave from equilibrium", label="Start heave")
    roll0_deg: float = param(0.0, "deg", lo=-89, hi=89, help="initial roll angle", label="Start roll")
    pitch0_deg: float = param(0.0, "deg", lo=-89, hi=89, help="initial pitch angle", label="Start pitch")
    t_end_s: float = param(60.0, "s", hi=1e5, lo=0, lo_open=True, help="end time of the run")


def classic_params(**overrides) -> BoatParams:
    """Listing 4 as published: the same model with the listing's numbers and quirks."""
    base = dict(hull="seed", bottle_area_m2=0.01, rho_kgm3=1.03, gravity_mps2=9.8, inertia_rule="listing", two_pi=TWO_PI_LISTING,
                height_m=0.2, length_m=5.0, period_s=2.0, roll_damping="none", heave_zeta=0.0, t_end_s=10.0,
                hydrodynamics="none")
    base.update(overrides)
    if "kg_m" not in overrides:
        from .hulls import load_hull

        base["kg_m"] = load_hull(base["hull"]).kb()      # the listing's G at the centre of buoyancy: GM = BM
    return BoatParams(**base)
