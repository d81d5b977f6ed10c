"""Options and output shared by every simulation subcommand (--json, --out, --plot, --method, --dt)."""

from __future__ import annotations

import argparse
import json
import math
import sys

import re

from ..core.errors import InputError
from ..core.labels import tidy

# a negative number, also in exponent form ("-3e-5", the form --help prints), or a range or list
# starting with one ("-1e0:2:1"): argparse's own pattern ("-3", "-.5") takes "-3e-5" for a flag
_NUMBER = r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"
NEGATIVE_NUMBER = re.compile(rf"^-{_NUMBER}(?:[:,]-?{_NUMBER})*$")


def add_output_options(p: argparse.ArgumentParser):
    g = p.add_argument_group("output")
    g.add_argument("--json", action="store_true", help="print a JSON summary to stdout")
    g.add_argument("--out", metavar="FILE", help="write the trajectory: .csv, .json (or .parquet with pyarrow)")
    from ..io import PLOT_FORMATS

    g.add_argument("--plot", metavar="FILE", help=f"write a plot: {PLOT_FORMATS}")


def add_method_options(p: argparse.ArgumentParser, method: str, dt: float):
    from ..core.methods import METHODS

    g = p.add_argument_group("numerics")
    g.add_argument("--method", default=method, choices=list(METHODS), help=f"integration method (default {method})")
    g.add_argument("--dt", type=positive_float("--dt", "s"), default=dt, help=f"step in s (default {dt})")


def positive_float(name, unit=""):
    def conv(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: expected a number{' in ' + unit if unit else ''}")
        if not math.isfinite(v) or v <= 0:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: expected a number > 0{' ' + unit if unit else ''}")
        return v
    return conv


def finite_float(name, unit=""):
    def conv(text):
        try:
            v = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: expected a number{' in ' + unit if unit else ''}")
        if not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: expected a finite number")
        return v
    return conv


def seed_int(name="--seed"):
    """A random seed: a whole number in [0, 2^63) (what numpy's generators accept)."""
    def conv(text):
        try:
            v = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: expected a whole number in [0, 2^63)") from None
        if not 0 <= v < 2**63:
            raise argparse.ArgumentTypeError(f"{name} = {text!r}: expected a whole number in [0, 2^63)")
        return v
    return conv


def check_output_names(args):
    """Refuse bad --out/--plot/--record names and targets before running anything (a folder, a
    read-only place, a missing parent folder, an empty name: :func:`motionsim.io.check_output`)."""
    from ..io import check_output

    out = getattr(args, "out", None)
    if out is not None and not out.endswith((".csv", ".json", ".parquet")):
        raise InputError("--out", out, "a file name ending in .csv, .json or .parquet")
    plot = getattr(args, "plot", None)
    if plot is not None:
        from ..io import plot_format

        plot_format(plot)
    for flag, target in (("--out", out), ("--plot", plot), ("--record", getattr(args, "record", None))):
        if target is not None:
            check_output(target, flag)


def emit(result, args, text=None, summary=None, plot_columns=None):
    """Write --out / --plot, then print the JSON summary or the human text."""
    if getattr(args, "out", None):
        result.save(args.out)
        wrote(args.out)
    if getattr(args, "plot", None):
        result.plot(columns=plot_columns, path=args.plot)
        wrote(args.plot)
    if getattr(args, "json", False):
        data = summary if summary is not None else result.summary_json()
        from ..core.results import _clean

        print(json.dumps(_clean(data), indent=2))
    elif text is not None:
        text() if callable(text) else print(text)


def print_table(rows, headers, title=None):
    """A rich table to the terminal; 200 columns wide when the output is not a terminal (pipes see it whole)."""
    from rich.console import Console
    from rich.table import Table

    t = Table(title=title)
    for h in headers:
        t.add_column(h, justify="right")
    for r in rows:
        t.add_row(*[fmt(v) for v in r])
    con = Console(soft_wrap=True)
    if not con.is_terminal:
        con = Console(soft_wrap=True, width=200)
    con.print(t)


def fmt(v):
    if isinstance(v, float):
        return f"{tidy(v) + 0.0:.6g}"
    return str(v)


def shown(v: float, digits: int) -> float:
    """``v`` as it prints with ``digits`` decimals, without a minus on a zero ("-0.00" is 0.00)."""
    return 0.0 if round(v, digits) == 0 else v


def wrote(path):
    """Confirm on stderr a file a command wrote (every --out, --plot, --record, export and sweep file)."""
    print(f"wrote {path}", file=sys.stderr)


def warn(msg: str):
    print(f"warning: {msg}", file=sys.stderr)
