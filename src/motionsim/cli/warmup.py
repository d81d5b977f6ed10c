"""``motionsim warmup``: compile every program's model now, so that its first run starts at once.

A model's compiled driver is built once a machine (15-25 s each on two cores) and then loaded from
the cache (``$MOTIONSIM_CACHE`` or ~/.cache/motionsim).  Without this command a first run answers
uncompiled while the driver builds in the background (core/firstrun.py).
"""

from __future__ import annotations

import sys
import time


def register(sub, help_text):
    p = sub.add_parser("warmup", help=help_text, description=__doc__.split("\n\n")[0])
    p.add_argument("programs", nargs="*", metavar="PROGRAM", help="the programs to compile (default: all)")
    p.set_defaults(func=cmd)


def cmd(args) -> int:
    from .. import programs
    from ..core import firstrun
    from ..core.warm import warm

    names = args.programs or list(programs.REGISTRY)
    progs = [programs.get(n) for n in names]  # (an unknown name: one line naming it, exit 2)
    seen = set()
    t_all = time.perf_counter()
    for prog in progs:
        model = prog.model
        key = firstrun.model_key(model)
        if key in seen:
            continue
        seen.add(key)
        was = firstrun.compiled_ready(model)
        print(f"{prog.name}: " + ("loading" if was else "compiling") + " ...", end="", file=sys.stderr, flush=True)
        t = warm(model)
        print(f" {t:.1f} s" + (" (already compiled)" if was else ""), file=sys.stderr, flush=True)
    print(f"ready: {len(seen)} model{'s' if len(seen) != 1 else ''} in {time.perf_counter() - t_all:.1f} s; their first runs start at once",
          file=sys.stderr)
    return 0
