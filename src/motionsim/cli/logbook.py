"""``motionsim logbook``: the lander's flights and best scores (a local SQLite file)."""

from __future__ import annotations

import json


def register(sub, help_text):
    p = sub.add_parser("logbook", help=help_text, description=__doc__.split("\n\n")[0] +
                       " Path: $MOTIONSIM_HOME/logbook.sqlite or ~/.local/share/motionsim/logbook.sqlite.")
    p.add_argument("--best", action="store_true", help="best scores first (default: latest flights first)")
    p.add_argument("--limit", type=int, default=20, help="rows to show (default 20)")
    p.add_argument("--json", action="store_true", help="print the rows as JSON")
    p.add_argument("--export", type=int, metavar="ID", help="write flight ID's record (for motionsim lander --replay)")
    p.add_argument("--out", metavar="FILE", help="with --export: the record file (default: stdout)")
    p.set_defaults(func=cmd)


def cmd(args) -> int:
    from .. import logbook
    from ..core.errors import InputError

    if args.limit < 1:
        raise InputError("--limit", args.limit, "a whole number >= 1")
    if args.export is not None:
        rec = logbook.record_of(args.export)
        if rec is None:
            raise InputError("--export", args.export, "the id of a flight in the logbook")
        text = json.dumps(rec, indent=1)
        if args.out:
            from ..io import atomic_write

            atomic_write(args.out, text)
        else:
            print(text)
        return 0
    rows = logbook.flights(args.limit, best=args.best)
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    if not rows:
        print(f"no flights yet in {logbook.db_path()}: fly one with `motionsim lander`")
        return 0
    from .common import print_table

    headers = ["id", "flown at", "scenario", "seed", "mode", "outcome", "speed m/s", "range m", "fuel kg", "time s",
               "score", "landable"]
    keys = ["id", "flown_at", "scenario", "seed", "mode", "outcome", "touchdown_speed_mps", "range_m", "fuel_left_kg",
            "flight_time_s", "score", "landable"]
    table = [[("" if r[k] is None else (("yes" if r[k] else "no") if k == "landable" else r[k])) for k in keys] for r in rows]
    print_table(table, headers, title=("best scores" if args.best else "latest flights") + f" ({logbook.db_path()})")
    return 0
