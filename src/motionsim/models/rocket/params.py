"""The rocket's parameters: :class:`RocketParams` (SI units; angles in degrees at the edge only).

A rocket is given either by the seed's folded coefficients (dry mass, ``cd`` or the listing's drag
constant, ``cm``, inertia) or by its parts (``design``: an OpenRocket or TOML file, whose geometry
gives mass, inertia, drag and stability); the launch, wind, atmosphere and recovery are the same
for both.  ``classic_params`` is listing 3's set.
"""

from __future__ import annotations

from dataclasses import dataclass

from ...core.errors import InputError
from ...core.params import Params, param

RHO_SEED = 1.192      # the density folded into the seed's coefficients (part 3, table 1)


@dataclass(frozen=True)
class RocketParams(Params):
    motor: str = param("seed-c6", help="the motor: seed-c6 (listing 3's thrust table), a shipped name such as "
                                       "Estes_C6, a motor of the database by name with or without its delay "
                                       "(C6-5, Estes C6, AeroTech H128W) or digest, or a RASP .eng file")
    dry_mass_kg: float = param(0.0333, "kg", lo=0.001, hi=1000.0,
                               help="rocket without its motor, whose loaded mass is added (the default is listing 3's "
                                    "burnt-out rocket, as seed-c6 is propellant only)")
    diameter_m: float | None = param(None, "m", lo=0.0, lo_open=True, hi=1.0,
                                     help="body diameter (with cd: physical drag 0.5 rho Cd A V^2)")
    cd: float | None = param(None, "", lo=0.0, lo_open=True, hi=5.0, help="drag coefficient on the body's frontal area",
                             label="Drag coefficient Cd")
    drag_coeff_kgpm: float = param(1.0e-4, "kg/m", hi=10.0, lo=0.0,
                                   help="the seed's folded drag coefficient, DRAG = C_d V^2 at 1.192 kg/m^3 "
                                        "(used unless a body diameter and cd are given)", label="Drag constant (listing)")
    cm: float = param(-3.0e-5, "N m s^2/m^2/rad", lo=-1.0, hi=0.0, hi_open=True,
                      help="folded moment coefficient: moment = C_m V^2 ALPHA at 1.192 kg/m^3 (negative: restoring)",
                          label="Restoring moment coefficient (listing)", advanced=True)
    inertia_kgm2: float | None = param(None, "kg m^2", hi=1e4, lo=0.0, lo_open=True,
                                       help="pitch moment of inertia (default: listing 3's table for seed-c6, "
                                            "else 1.1e-4 scaled by mass)", label="Pitch inertia", advanced=True)
    rod_length_m: float = param(1.0, "m", lo=0.0, hi=20.0, help="launch rod length")
    angle_deg: float = param(90.0, "deg", lo=1.0, hi=179.0,
                             help="launcher elevation from the horizontal (below 90: tilted toward +x, upwind)", label="Launch angle")
    wind_mps: float = param(0.0, "m/s", lo=-50.0, hi=50.0, help="steady wind of speed N blowing toward -x", label="Wind")
    gust_mps: float = param(0.0, "m/s", lo=0.0, hi=30.0,
                            help="gust amplitude: the wind is N + gust sin(2 pi t / gust period)")
    gust_period_s: float = param(4.0, "s", lo=0.1, hi=600.0, help="gust period")
    wind_turbulence: float = param(0.0, "", lo=0.0, hi=1.0,
                                   help="turbulence intensity: the wind's standard deviation over its average, as "
                                        "OpenRocket's pink noise (its default 0.1; 0: a steady wind)")
    wind_seed: int = param(1, "", lo=0, help="random seed of the turbulence (the same seed, the same gusts)",
                           label="Turbulence seed", advanced=True)
    wind_shear_exponent: float = param(0.0, "", lo=0.0, hi=1.0,
                                       help="the wind grows with height z as (z / reference height)^exponent (about "
                                            "0.14 over open ground; 0: the same wind at every height)",
                                       label="Wind shear exponent")
    wind_ref_height_m: float = param(10.0, "m", lo=0.1, hi=1000.0,
                                     help="the height at which the wind has its given speed (power law)",
                                     label="Wind reference height", advanced=True)
    wind_profile: str | None = param(None, help="the wind by altitude above the site, as read off a forecast "
                                                "sounding: a CSV (altitude_m,speed_mps[,direction_deg]) or TOML "
                                                "file, or inline 'altitude:speed[:direction], ...' (the direction "
                                                "the wind blows from, deg)", label="Wind table")
    wind_angle_deg: float = param(0.0, "deg", lo=-180.0, hi=180.0,
                                  help="the launcher's lean from the (lowest) wind's direction: 0 into the wind, 90 "
                                       "across it (no wind in this planar flight), 180 with it",
                                  label="Launcher to wind angle")
    atmosphere: str = param("isa", choices=("constant", "isa"), help="constant density or the ISA standard atmosphere")
    density_kgm3: float = param(RHO_SEED, "kg/m^3", lo=0.01, hi=2.0, help="density of the constant atmosphere",
                                label="Air density (constant)", advanced=True)
    site_altitude_m: float = param(0.0, "m", lo=-500.0, hi=8000.0, help="launch site altitude (ISA)")
    gravity_mps2: float = param(9.80665, "m/s^2", lo=0.1, hi=30.0, help="gravitational acceleration", advanced=True)
    gravity_model: str = param("constant", choices=("constant", "wgs84"),
                               help="constant gravity, or WGS84's by the site's latitude falling 3.086e-6 m/s^2 per "
                                    "metre of altitude (as OpenRocket)", advanced=True)
    latitude_deg: float = param(28.61, "deg", lo=-90.0, hi=90.0,
                                help="launch site latitude (gravity wgs84; OpenRocket's default site)",
                                label="Site latitude", advanced=True)
    parachute_diameter_m: float | None = param(None, "m", lo=0.0, lo_open=True, hi=10.0,
                                               help="parachute diameter (none: ballistic, no recovery device)")
    parachute_cd: float = param(0.8, "", lo=0.05, hi=3.0, help="parachute drag coefficient on its disc area")
    parachute_event: str = param("ejection", choices=("ejection", "apogee", "altitude", "time", "after_drogue"),
                                 help="what opens the parachute: the motor's ejection charge, apogee, an altitude on "
                                      "the way down (parachute_altitude_m), a time after launch (parachute_time_s) "
                                      "or the drogue's opening (dual deployment)", label="Parachute opens at")
    parachute_altitude_m: float = param(150.0, "m", lo=0.0, lo_open=True, hi=30000.0,
                                        help="altitude on the way down at which the parachute opens (parachute_event "
                                             "altitude: a main; above the apogee it is refused)", advanced=True)
    parachute_time_s: float | None = param(None, "s", lo=0.0, hi=3600.0,
                                           help="time after launch at which the parachute opens (parachute_event time)",
                                           advanced=True)
    drogue_diameter_m: float | None = param(None, "m", lo=0.0, lo_open=True, hi=10.0,
                                            help="a drogue parachute's diameter (none: no drogue)", advanced=True)
    drogue_cd: float = param(0.8, "", lo=0.05, hi=3.0, help="drogue drag coefficient on its disc area", advanced=True)
    drogue_event: str = param("apogee", choices=("ejection", "apogee", "time"),
                              help="what opens the drogue: the motor's ejection charge, apogee or a time after launch "
                                   "(drogue_time_s)", advanced=True)
    drogue_time_s: float | None = param(None, "s", lo=0.0, hi=3600.0,
                                        help="time after launch at which the drogue opens (drogue_event time)",
                                        advanced=True)
    delay_s: float | None = param(None, "s", lo=0.0, hi=30.0,
                                  help="ejection delay after burnout: one of the motor's (default its longest)", label="Ejection delay")
    deploy_lag_s: float = param(0.0, "s", lo=0.0, hi=10.0,
                                help="time from a recovery device's event (ejection, apogee, ...) to its opening, "
                                     "added to a design's own deployment delay",
                                label="Parachute opening lag", advanced=True)
    thrust_scale: float = param(1.0, "", lo=0.1, hi=3.0, help="thrust multiplier (dispersion studies)", advanced=True)
    pitch_damping_ratio: float = param(0.0, "", lo=0.0, hi=2.0,
                                       help="damping ratio of the pitch (weathercock) oscillation; the seed has none (0)", advanced=True)
    safe_rod_speed_mps: float = param(13.4, "m/s", hi=1000.0, lo=0.0, help="warn when the rocket leaves the rod slower (44 ft/s rule)",
                                      label="Safe rod clear speed", advanced=True)
    safe_landing_speed_mps: float = param(6.0, "m/s", hi=1000.0, lo=0.0, lo_open=True,
                                          help="warn when the rocket lands faster under its recovery (about 20 ft/s: "
                                               "the parachute is too small)", advanced=True)
    safe_deploy_speed_mps: float = param(30.0, "m/s", hi=1000.0, lo=0.0, lo_open=True,
                                         help="warn when a parachute opens faster (about 100 ft/s: the limit for a "
                                              "nylon main; faster, the opening shock may tear it)", advanced=True)
    z0_m: float = param(0.0, "m", lo=0.0, hi=1000.0, help="initial altitude of the rocket (listing 3: 1 m)",
                        label="Start height", advanced=True)
    classic: bool = param(False, help="listing 3's behaviour (see the module docstring)", label="Listing 3's behaviour", advanced=True)
    t_end_s: float = param(600.0, "s", lo=0.0, lo_open=True, hi=36000.0, help="longest flight simulated",
                           label="Longest flight", advanced=True)
    design: str | None = param(None, help="the rocket from its parts: an OpenRocket .ork or a TOML design (mass, "
                                          "inertia, drag and stability from its geometry; dry mass, cm and the folded "
                                          "drag are then not used)", label="Design file")
    simulation: str | None = param(None, help="an .ork design's stored simulation (number or name): its motor, delay, "
                                              "rod, launch angle, wind and site replace those left at their defaults",
                                   label="Stored simulation")
    motor_count: int | None = param(None, "", lo=1, hi=12, help="a cluster without a design: this many of the motor, "
                                                            "thrust and mass multiplied (a design's cluster is its "
                                                            "inner tube's)", label="Motors in the cluster",
                                    advanced=True)
    stage_motors: str | None = param(None, help="the motors of a design's stages below the sustainer, from the one "
                                                "just below it down, separated by ';' (Estes B6-0; Estes B6-0): the "
                                                "design then flies as stages, the lowest lit at launch, each next by "
                                                "the ejection charge of the one below; each stage lands on its own "
                                                "(an .ork simulation gives its own)", label="Booster motors",
                                     advanced=True)
    stage_ignitions: str | None = param(None, help="what lights each stage above the lowest, from the sustainer down, "
                                                   "separated by ';': automatic, ejection_charge, burnout or launch, "
                                                   "each with an optional '+ delay s' (launch + 4: an air-start 4 s "
                                                   "after launch); default the design's (or the .ork simulation's)",
                                        label="Stage ignitions", advanced=True)
    fin_span_m: float | None = param(None, "m", lo=0.0, lo_open=True, hi=2.0,
                                     help="a design's fin span, for every fin set (sweeps and studies of a design)",
                                     advanced=True)
    fin_root_chord_m: float | None = param(None, "m", lo=0.0, lo_open=True, hi=2.0,
                                           help="a design's fin root chord, for every fin set", advanced=True)
    fin_tip_chord_m: float | None = param(None, "m", lo=0.0, hi=2.0,
                                          help="a design's fin tip chord, for every trapezoidal fin set", advanced=True)
    nose_length_m: float | None = param(None, "m", lo=0.0, lo_open=True, hi=5.0, help="a design's nose cone length",
                                        advanced=True)
    nose_weight_kg: float | None = param(None, "kg", lo=0.0, hi=10.0,
                                         help="ballast added in a design's nose cone (to move the CG forward)",
                                         advanced=True)

    def design_edits(self) -> tuple:
        """((field, value), ...) of the edit fields set (DESIGN_EDITS): how this run changes its design."""
        return tuple((n, getattr(self, n)) for n in DESIGN_EDITS if getattr(self, n) is not None)

    def __post_init__(self):
        super().__post_init__()
        from .wind import check_wind

        check_wind(self)
        if self.design is not None and not isinstance(self.design, str):
            from .design.flight import register

            object.__setattr__(self, "design", register(self.design))
        if self.design is None:
            for name in DESIGN_EDITS:
                if getattr(self, name) is not None:
                    raise InputError(name, getattr(self, name), "a design to change (give --design)")
            if self.simulation is not None:
                raise InputError("simulation", self.simulation, "a design (.ork) whose stored simulation to fly")
            for name in ("stage_motors", "stage_ignitions"):
                if getattr(self, name) is not None:
                    raise InputError(name, getattr(self, name), "a design of several stages (give --design)")
            if self.motor_count is not None and self.classic and self.motor_count != 1:
                raise InputError("motor_count", self.motor_count, "1 for listing 3's rocket (leave out classic)")
            if (self.cd is None) != (self.diameter_m is None):
                raise InputError("cd" if self.cd is None else "diameter_m",
                                 None, "both cd and diameter_m for physical drag (or neither: the folded coefficient)")
            return
        if self.classic:
            raise InputError("classic", True, "no design: listing 3's rocket is its own (leave out classic or design)")
        if self.motor_count is not None:
            raise InputError("motor_count", self.motor_count, "no design: a design's cluster is its inner tube's "
                             "(cluster = \"4-ring\", or the .ork's)")
        from .design.flight import apply_defaults

        for name, value in apply_defaults(self).items():
            object.__setattr__(self, name, value)
        check_wind(self)
        if self.stage_ignitions is not None and self.stage_motors is None:
            raise InputError("stage_ignitions", self.stage_ignitions, "a staged flight (give stage_motors too)")


#: the fields that change a design's parts (see design.flight.design_for)
DESIGN_EDITS = ("fin_span_m", "fin_root_chord_m", "fin_tip_chord_m", "nose_length_m", "nose_weight_kg")


def classic_params(angle_deg: float = 90.0, wind_mps: float = 5.0) -> RocketParams:
    """Listing 3: H = 0.01, Z1 = 1, R = Z1 + 1, D = -1.0E-4, P = -3.0E-5, g = 9.8, its DATA table."""
    return RocketParams(motor="seed-c6", classic=True, angle_deg=angle_deg, wind_mps=wind_mps,
                        drag_coeff_kgpm=1.0e-4, cm=-3.0e-5, rod_length_m=1.0, z0_m=1.0,
                        atmosphere="constant", density_kgm3=RHO_SEED, gravity_mps2=9.8)
