"""``motionsim classic suspension``: listing 2, the Automobile Suspension Simulator, as printed.

The listing is a configuration of the model behind ``motionsim suspension``
(``motionsim.models.suspension``): the seed's 4th-order Adams-Bashforth-Moulton
predictor-corrector with its history copied from the initial values
(``seed-abm4``), the wheel's speed by the backward difference of two road
heights one step apart (I2 = (Y - I1) / D, the road advanced before the
predicted forces), g = 9.8, the body started at P1 = 9.8 * M / K1, and one row
T, S1 (speed), P1 (position) per step. The listing ends when the car reaches
the end of the road table (x = 100 m on the seed road): its interpolation
routine then reads past the last DATA item and stops with "Out of DATA"; this
command says so in one line instead.
"""

from __future__ import annotations

import sys

from .classic import add_format_option, print_rows
from .common import positive_float

EPILOG = (
    "Sign convention: the listing stores K1 = -spring and K2 = -damper and computes the forces as "
    "(P - I1) * K1 / M and (S - I2) * K2 / M; give --spring and --damper as positive constants. "
    "The listing's interpolation starts from the point (0, 0) (X1 = Y1 = 0, lines 176-177), so a road CSV "
    "that starts after x = 0 gets that point in front, as the listing would. "
    "Verified against listing 2 run by PC-BASIC in double precision (tests/golden/)."
)


def register(sub, help_text):
    p = sub.add_parser("suspension", help=help_text, description=__doc__.split("\n\n")[1].replace("\n", " "),
                       epilog=EPILOG)
    p.add_argument("--spring", type=positive_float("--spring", "N/m"), default=100000.0,
                   help="spring constant, N/m (listing: K1 = -100000)")
    p.add_argument("--damper", type=positive_float("--damper", "N s/m"), default=2000.0,
                   help="shock absorber constant, N s/m (listing: K2 = -2000)")
    p.add_argument("--mass", type=positive_float("--mass", "kg"), default=500.0, help="mass on the spring, kg (listing: M = 500)")
    p.add_argument("--speed", type=positive_float("--speed", "m/s"), default=10.0, help="road speed, m/s (listing: U = 10)")
    p.add_argument("--dt", type=positive_float("--dt", "s"), default=0.05, help="step, s (listing: D = 0.05)")
    p.add_argument("--road", metavar="CSV", default=None, help="road table CSV (x_m,height_m); default the listing's DATA")
    add_format_option(p)
    p.set_defaults(func=cmd)


MAX_ROWS = 1_000_000


def listing_rows(spring=100000.0, damper=2000.0, mass=500.0, speed=10.0, dt=0.05, road=None, method="seed-abm4"):
    """Run listing 2's configuration; returns (rows of (T, S1, P1), end message).

    ``method`` is the listing's (``seed-abm4``: history copied); other methods are for comparison.
    """
    import numpy as np

    from ..core.tables import Table
    from ..models import suspension as S
    from ..models.suspension.roads import make_road

    road_spec = "seed" if road is None else road
    rd = make_road(road_spec)
    tab = rd.table
    if tab.x[0] > 0:  # the listing's interpolation starts from (X1, Y1) = (0, 0)
        data = np.vstack([[0.0, 0.0], tab.data])
        tab = Table(tab.x_name, tab.columns, data, policy="hold", source=tab.source)
    x_end = float(tab.x[-1])
    if x_end / (speed * dt) > MAX_ROWS:  # the loop below would count (and the listing print) forever
        from ..core.errors import InputError

        raise InputError("--dt", dt, f"a step of at least {x_end / (speed * MAX_ROWS):.3g} s at {speed:g} m/s "
                         f"(at most {MAX_ROWS:,} printed rows over the {x_end:g} m road)")
    # steps the listing completes: X = X + U * D, and the step that reaches x_end fails (Out of DATA)
    x, n = 0.0, 0
    while True:
        x += speed * dt
        if not x < x_end:
            break
        n += 1
    if n == 0:
        return [], f"the first step reaches the end of the road table (x = {x_end:g} m)"
    prm = S.SuspensionParams(body_mass_kg=mass, spring_npm=spring, damper_nspm=damper, speed_mps=speed, gravity_mps2=9.8,
                             wheel_speed="difference", difference_step_s=dt, t_end_s=n * dt)
    model = S.MODEL
    pk = model.pack(prm.replace(road="seed"))
    pk.tab = tab.data
    pk.road = rd
    # listing line 170: P1 = 9.8 * M / K1 (equilibrium over road height 0, whatever the table says)
    pk.y0 = np.array([9.8 * mass / (-spring), 0.0])
    from ..core.simulate import simulate

    res = simulate(model, prm, method=method, dt=dt, packed=pk)
    rows = [(res.t[i], res["v"][i], res["z"][i]) for i in range(1, len(res.t))]
    msg = (f"the car has reached the end of the road table at x = {x_end:g} m: the listing stops here "
           f"with \"Out of DATA\" (last row T = {rows[-1][0]:.6g})")
    return rows, msg


def cmd(args):
    rows, msg = listing_rows(args.spring, args.damper, args.mass, args.speed, args.dt, args.road)
    if args.format == "csv":
        print_rows(rows, ["t_s", "speed_mps", "position_m"], "csv")
        print(msg, file=sys.stderr)
    else:
        print_rows(rows, ["T", "S1", "P1"], "text")
        print(msg)
    return 0
