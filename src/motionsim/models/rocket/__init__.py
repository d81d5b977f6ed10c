"""Model rocket flight in the pitch plane (BYTE part 3, listing 3).

* :mod:`.physics`: the compiled forces, deriv/events/outputs, ``MODEL`` and its packing;
* :mod:`.params`: :class:`RocketParams`; :mod:`.runs`: ``run`` (one flight, its warnings), ``run_many``;
* :mod:`.recovery`: parachutes and streamers opened by events; :mod:`.wind`: turbulence, wind by height,
  gravity by latitude;
* :mod:`.design`: a rocket from its parts (components, OpenRocket and TOML files, mass, aerodynamics);
* :mod:`.figures`: the key figures of a flight (apogee, ranges, speeds), one definition each for a
  single run, a compiled batch and ``run_many``;
* :mod:`.motors`: RASP ``.eng`` and RockSim ``.rse`` motor files, the shipped motors, the seed's table;
* :mod:`.motordb`: every motor of OpenRocket's database by name (``C6-5``, ``AeroTech H128W``) or digest;
* :mod:`.studies`: the best launcher elevation for each wind (figure 3) and Monte Carlo dispersion.

The names other code imports are re-exported here: ``from motionsim.models.rocket import RocketParams, run``.
"""

from .figures import FIGURES, UNITS, Figure, Flights
from .motordb import Entry, find_motors, resolve_motor
from .motors import SEED_NAME, Motor, load_motor, parse_eng, read_eng, read_rse, seed_c6, shipped_names
from .physics import (
    ATM, C_IMPULSE, C_INERTIA, C_MASS, C_THRUST, CDA, CM_RHO, DEG_CLASSIC, EV_APOGEE, EV_BURN,
    EV_DEPLOY, EV_EJECT, EV_LAND, EV_ROD, GRAV, GUST, GUST_T, I_TOT, IQ, IROD, ILATCH, ITH, IVX, IVZ, IX, IZ,
    N_DEV, N_DEVICES, DEV0, DEV_KIND, DEV_VALUE, DEV_LAG, DEV_CDA, DEV_FIELDS, K_NONE, K_TIME, K_APOGEE, K_ALTITUDE,
    K_AFTER,
    M_LOADED, M_PROP, MASS_FROM_IMPULSE, MODE, MODEL, NEVER, NP, PI_CLASSIC, RHO_C, RHO_SEED, ROD_EX, ROD_EZ,
    ROD_LEN, SITE_ALT, T_BURN, T_EJECT, THRUST_SCALE, WIND, Z0, Z_GROUND, ZETA, RocketModel,
    RocketParams, batch_summary, classic_params, density, deriv, deriv_outputs, ejection_delay, events, forces,
    impulse_delivered, motor_of, outputs,
)
from .runs import pack_many, run, run_many, step_warnings, warnings_for
from .studies import BestAngleRow, Dispersion, best_angle, dispersion, parse_range

__all__ = [
    "ATM", "C_IMPULSE", "C_INERTIA", "C_MASS", "C_THRUST", "CDA", "CM_RHO", "DEG_CLASSIC", "EV_APOGEE",
    "EV_BURN", "EV_DEPLOY", "EV_EJECT", "EV_LAND", "EV_ROD", "GRAV", "GUST", "GUST_T", "I_TOT", "IQ", "IROD", "ILATCH", "ITH",
    "IVX", "IVZ", "IX", "IZ", "M_LOADED", "M_PROP", "MASS_FROM_IMPULSE", "MODE", "MODEL", "NEVER", "NP",
    "N_DEV", "N_DEVICES", "DEV0", "DEV_KIND", "DEV_VALUE", "DEV_LAG", "DEV_CDA", "DEV_FIELDS",
    "K_NONE", "K_TIME", "K_APOGEE", "K_ALTITUDE", "K_AFTER", "PI_CLASSIC",
    "RHO_C", "RHO_SEED", "ROD_EX", "ROD_EZ", "ROD_LEN", "SITE_ALT", "T_BURN", "T_EJECT", "THRUST_SCALE",
    "WIND", "Z0", "Z_GROUND", "ZETA", "RocketModel", "RocketParams", "batch_summary", "classic_params", "density",
    "deriv", "deriv_outputs", "ejection_delay", "events", "forces", "impulse_delivered", "motor_of", "outputs",
    "pack_many", "run", "run_many", "step_warnings", "warnings_for",
    "FIGURES", "UNITS", "Figure", "Flights",
    "SEED_NAME", "Motor", "load_motor", "parse_eng", "read_eng", "read_rse", "seed_c6", "shipped_names",
    "Entry", "find_motors", "resolve_motor",
    "BestAngleRow", "Dispersion", "best_angle", "dispersion", "parse_range",
]
