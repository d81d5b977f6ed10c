"""``motionsim``: one subcommand per program.

Each program's subcommand lives in ``motionsim/cli/<name>.py`` with a
``register(subparsers)`` function; heavy imports happen inside the command so
that ``motionsim --help`` stays fast.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from .. import __version__
from ..core.errors import MotionsimError

PROGRAMS = [
    ("lander", "the real-time lunar lander game (part 1)"),
    ("suspension", "car suspension over a road (part 2)"),
    ("jump", "EVEL, the motorcycle ramp jump (part 3)"),
    ("rocket", "model rocket flight in the pitch plane (part 3)"),
    ("boat", "boat heave and roll in waves (part 4)"),
    ("classic", "the four listings run as published"),
    ("sweep", "grids and Monte Carlo sweeps over any model parameter"),
    ("serve", "the local web app"),
    ("logbook", "flights and best scores of the lander"),
]


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        # one line, naming the flag and what is accepted; the usage is one --help away
        print(f"motionsim: error: {message} (see '{self.prog} --help')", file=sys.stderr)
        sys.exit(2)


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The parser of every program, or of ``only`` (a program's name): a command names its
    program first, and building the other eight programs' parsers (importing their modules) was
    a tenth of a warm ``motionsim rocket --json``."""
    parser = _Parser(prog="motionsim", description=(
        "Simulation of motion, after Stephen P. Smith's BYTE series (1977-78): "
        "degrees of freedom, forces one by one, speed and position stepped into the future."))
    parser.add_argument("--version", action="version", version=f"motionsim {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="PROGRAM", parser_class=_Parser)
    for name, help_text in PROGRAMS:
        if only is not None and name != only:
            continue
        try:
            mod = importlib.import_module(f"motionsim.cli.{name}")
        except ModuleNotFoundError as exc:
            if exc.name != f"motionsim.cli.{name}":
                raise
            continue
        mod.register(sub, help_text)
    return parser


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    first = argv[0] if argv else None
    parser = build_parser(only=first if first in dict(PROGRAMS) else None)
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 0
    try:
        rc = args.func(args)
    except MotionsimError as exc:
        print(f"motionsim: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("motionsim: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    return int(rc or 0)


if __name__ == "__main__":
    sys.exit(main())
