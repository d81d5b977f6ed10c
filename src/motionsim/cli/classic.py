"""``motionsim classic <listing>``: the four listings run as published.

Each listing is a configuration of the same model the modern command uses
(integrator and quirks as flags); its subcommand lives in
``motionsim/cli/classic_<name>.py``.
"""

from __future__ import annotations

import importlib

LISTINGS = [
    ("lander", "listing 1: the real-time lunar landing teletype game"),
    ("suspension", "listing 2: automobile suspension simulator"),
    ("rocket", "listing 3: pitch plane trajectory simulation"),
    ("boat", "listing 4: ship motion simulation (the listing with published output)"),
]


def register(sub, help_text):
    p = sub.add_parser("classic", help=help_text, description=__doc__.split("\n\n")[0])
    inner = p.add_subparsers(dest="listing", metavar="LISTING")
    for name, h in LISTINGS:
        try:
            mod = importlib.import_module(f"motionsim.cli.classic_{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"motionsim.cli.classic_{name}":
                raise
            continue
        mod.register(inner, h)
    p.set_defaults(func=lambda args: (p.print_help(), 0)[1])


def add_format_option(p):
    p.add_argument("--format", choices=["text", "csv"], default="text",
                   help="text: the listing's rows as printed; csv: a header and full double precision (repr)")


def basic_number(x: float) -> str:
    """A number the way the Tektronix 4051 printed it in the published tables (up to 12 significant digits)."""
    if x == 0:
        return "0"
    s = f"{x:.12g}"
    if "e" in s:
        return s.upper()
    return s


def print_rows(rows, headers, fmt, text_header=None):
    """Print rows as the listing does (text) or as CSV with repr() numbers."""
    if fmt == "csv":
        print(",".join(headers))
        for r in rows:
            print(",".join(repr(float(v)) for v in r))
        return
    if text_header:
        print(text_header)
    for r in rows:
        print("\t".join(basic_number(float(v)) for v in r))
