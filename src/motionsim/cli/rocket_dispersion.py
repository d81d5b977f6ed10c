"""``motionsim rocket dispersion``: where the rocket lands (the model's :mod:`~motionsim.models.rocket.dispersion`).

The options (its spreads, ``--samples``, ``--seed``, ``--scheduler``) are added to the rocket's parser
by :func:`add_options`; the command prints the range safety officer's figures and writes the landing
plot (``--plot``) and the landing points (``--out``)."""

from __future__ import annotations

from .common import finite_float, seed_int, wrote

#: the model's spread names -> their flags (and the defaults' source: models.rocket.dispersion.SPREADS)
SPREAD_FLAGS = {"wind_sd": "--wind-sd", "wind_dir_sd_deg": "--wind-dir-sd", "angle_sd_deg": "--angle-sd",
                "thrust_sd": "--thrust-sd", "mass_sd": "--mass-sd", "cd_sd": "--cd-sd"}


def add_options(s):
    """The dispersion's options, in the rocket parser's argument group ``s``."""
    from ..models.rocket.dispersion import SPREADS, TRUNCATE

    s.add_argument("--samples", type=int, default=200, help="dispersion: number of flights (default %(default)s)")
    s.add_argument("--seed", type=seed_int(), default=1, help="dispersion: random seed (default %(default)s)")
    for name, flag in SPREAD_FLAGS.items():
        default, hi, unit, what = SPREADS[name]
        s.add_argument(flag, dest=name, type=finite_float(flag, unit), default=default,
                       help=f"dispersion: sd of {what}, 0-{hi:g}{' ' + unit if unit else ''} (default %(default)s; "
                            f"draws within {TRUNCATE:g} sd)")
    s.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="dispersion: run the flights on an existing Dask scheduler, tcp://HOST:PORT")


def dask_mapper(address: str):
    """A ``mapper(fn, tasks)`` that runs the tasks on the Dask scheduler at ``address`` (results in order)."""
    from ..core.errors import InputError
    from ..sweep.runner import _check_reachable, _dask_config

    try:
        import distributed
    except ImportError:
        raise InputError("--scheduler", address, "an installation with dask.distributed (pip install "
                         "'motionsim[dist]')") from None
    from urllib.parse import urlsplit

    u = urlsplit(address if "://" in address else "tcp://" + address)
    try:
        port = u.port or 8786
    except ValueError:
        port = None
    if u.scheme not in ("tcp", "tls") or not u.hostname or port is None:
        raise InputError("--scheduler", address, "an address like tcp://HOST:8786")
    full = f"{u.scheme}://{u.hostname}:{port}"
    _check_reachable(full)

    def mapper(fn, todo):
        with _dask_config():
            try:
                client = distributed.Client(full, timeout="10s")
            except Exception as exc:  # (whatever answers there, if not a Dask scheduler)
                raise InputError("--scheduler", address, f"the address of a running dask scheduler ({type(exc).__name__})") from None
            try:
                futures = client.map(fn, todo, pure=False, retries=2)
                return client.gather(futures)
            finally:
                client.close(timeout=10)

    return mapper


def dispersion_cmd(args, base, write_rows) -> int:
    """The study of the rocket ``base``; ``write_rows(path, rows)`` writes ``--out`` (as the other studies)."""
    from ..models.rocket.dispersion import dispersion, inside_fraction
    from .rocket_plots import _fmt, plot_dispersion

    mapper = dask_mapper(args.scheduler) if args.scheduler else None
    d = dispersion(base, samples=args.samples, seed=args.seed, method=args.method, dt=args.dt, mapper=mapper,
                   **{name: getattr(args, name) for name in SPREAD_FLAGS})
    summary = {**d.summary(), "method": args.method, "dt_s": args.dt}
    if args.plot:
        plot_dispersion(d, args.plot)
        wrote(args.plot)
    if args.out:
        write_rows(args.out, d.rows())
        wrote(args.out)
    if args.json:
        import json

        from ..core.results import _clean

        print(json.dumps(_clean(summary), indent=2))
        return 0
    s = summary
    print(f"dispersion: {d.landed} of {d.samples} flights landed (seed {d.seed}); x along the mean wind axis "
          "(+ upwind: the wind blows toward -x), y across it")
    print(f"  mean landing point      x {s['mean_landing_x_m']:.1f} m, y {s['mean_landing_y_m']:.1f} m "
          f"({s['mean_landing_distance_m']:.1f} m from the pad)")
    print(f"  largest distance        {s['max_distance_from_pad_m']:.1f} m from the pad "
          f"(95 % land within {s['distance_95pct_m']:.1f} m)")
    for k in (1, 2):
        print(f"  {k}-sigma ellipse         semi-axes {s[f'ellipse_{k}sigma_semi_major_m']:.1f} m x "
              f"{s[f'ellipse_{k}sigma_semi_minor_m']:.1f} m, holds {s[f'inside_{k}sigma']:.1%} of the landings "
              f"({inside_fraction(k):.1%} for a normal spread)")
    print(f"  major axis              {s['ellipse_angle_deg']:.1f} deg from +x toward +y")
    print(f"  apogee                  {s['mean_apogee_m']:.1f} m, sd {s['sd_apogee_m']:.1f} m")
    print("  spreads (sd)            " + ", ".join(f"{SPREAD_FLAGS[n][2:]} {_fmt(s[n])}" for n in SPREAD_FLAGS))
    return 0
