"""Part 2's automobile suspension and where it leads: one package for the three cars and their ride.

Modules, each importing only those above it:

* :mod:`.roads`: the road under the wheels (the seed's table, CSV files, shapes, ISO 8608);
* :mod:`.ride`: statics, modes, step advice, ISO 2631-1 weighting and the ride figures of a run;
* :mod:`.common`: what the cars share (road, end time, sag check, the :class:`~.common.CarModel` base);
* :mod:`.single`: listing 2's body on a spring, the wheel on the road (:class:`SuspensionParams`);
* :mod:`.quarter`: body and wheel masses on a tyre that never pulls;
* :mod:`.half`: bounce and pitch on two axles;
* :mod:`.studies`: part 2's vehicle classes, variants over one road, a spring/damper grid.

The package itself is the single car's module as it was (``SuspensionParams``, ``MODEL``, ``run``,
``deriv`` ...); :func:`run` runs any of the three cars by the type of its parameters.
"""

from .single import (  # noqa: F401
    C, DIFF, DT, G, K, M, MODEL, N_P, U, WHEEL_SPEEDS, X0, ZSTAT, SuspensionModel, SuspensionParams, deriv,
    deriv_outputs, events, outputs, road_input, run,
)
from .common import end_time, road_of  # noqa: F401
