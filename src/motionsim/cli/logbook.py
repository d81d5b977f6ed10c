"""``motionsim logbook``: the lander's flights and best scores (a local SQLite file).

The best scores are two lists, manual flights and assisted ones (the autopilot or the assist flew
a part); aborted flights are in neither.
"""

from __future__ import annotations

import json

from .common import wrote

#: the most rows ``--limit`` shows
MAX_LIMIT = 1_000_000


def register(sub, help_text):
    p = sub.add_parser("logbook", help=help_text, description=__doc__.split("\n\n")[0] +
                       " Path: $MOTIONSIM_HOME/logbook.sqlite or ~/.local/share/motionsim/logbook.sqlite"
                       " (a MOTIONSIM_HOME set but empty is refused). A logbook that cannot be read is one line, exit 2.")
    p.add_argument("--best", action="store_true", help="the best scores, manual and assisted flights apart "
                   "(default: latest flights first)")
    p.add_argument("--kind", choices=("manual", "assisted"), default=None,
                   help="only manual flights, or only those the autopilot or the assist flew a part of")
    p.add_argument("--limit", type=int, default=20, help="rows to show (default 20)")
    p.add_argument("--json", action="store_true", help="print the rows as JSON")
    p.add_argument("--export", type=int, metavar="ID", help="write flight ID's record (for motionsim lander --replay)")
    p.add_argument("--out", metavar="FILE", help="with --export: the record file (default: stdout)")
    p.set_defaults(func=cmd)


def cmd(args) -> int:
    from .. import logbook
    from ..core.errors import InputError

    if not 1 <= args.limit <= MAX_LIMIT:
        raise InputError("--limit", args.limit, f"a whole number from 1 to {MAX_LIMIT:,}")
    if args.export is not None and args.out is not None:
        from ..io import check_output

        check_output(args.out, "--out")
    if args.export is not None:
        rec = logbook.record_of(args.export)
        if rec is None:
            raise InputError("--export", args.export, "the id of a flight in the logbook")
        text = json.dumps(rec, indent=1)
        if args.out is not None:
            from ..io import atomic_write

            atomic_write(args.out, text)
            wrote(args.out)
        else:
            print(text)
        return 0
    if args.best and args.kind is None:
        lists = {k: logbook.flights(args.limit, best=True, kind=k) for k in logbook.KINDS}
        if args.json:
            print(json.dumps(lists, indent=2))
            return 0
        for k, rows in lists.items():
            _table(f"best {k} flights ({logbook.db_path()})", rows, f"no finished {k} flights yet")
        return 0
    rows = logbook.flights(args.limit, best=args.best, kind=args.kind)
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    if not rows and args.kind is None:
        print(f"no flights yet in {logbook.db_path()}: fly one with `motionsim lander`")
        return 0
    kind = f" {args.kind}" if args.kind else ""
    _table(("best" + kind + " flights" if args.best else "latest" + kind + " flights") + f" ({logbook.db_path()})",
           rows, f"no{kind} flights yet")
    return 0


def _table(title, rows, empty):
    print(title)
    if not rows:
        print("  " + empty)
        return
    fmt = "{:>5} {:16} {:8} {:>10} {:9} {:9} {:>9} {:>8} {:>8} {:>8} {:>5} {:>8}"
    print(fmt.format("id", "flown at (UTC)", "scenario", "seed", "mode", "outcome", "speed m/s", "range m", "fuel kg",
                     "time s", "score", "landable"))

    def num(x, nd):
        return "" if x is None else f"{x:.{nd}f}"

    for r in rows:
        print(fmt.format(r["id"], (r["flown_at"] or "")[:16].replace("T", " "), r["scenario"] or "",
                         "" if r["seed"] is None else r["seed"], r["mode"] or "", r["outcome"] or "",
                         num(r["touchdown_speed_mps"], 2), num(r["range_m"], 1), num(r["fuel_left_kg"], 1),
                         num(r["flight_time_s"], 1), r["score"], "yes" if r["landable"] else "no"))
