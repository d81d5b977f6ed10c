"""``motionsim``: one subcommand per program of the registry, and the tools.

A program with a command of its own has it in the module :data:`COMMANDS` names, with a
``register(subparsers, help)`` function; any other program of the registry gets the generic command
of :mod:`motionsim.cli.program` (its Params as flags).  Help is the program's blurb
(:mod:`motionsim.programs`); heavy imports happen inside the command.  The tools (classic, sweep,
serve, logbook, warmup) are listed here.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from .. import __version__, programs
from ..core.errors import MotionsimError

#: programs of the registry without a subcommand: the reference problem is for sweeps and tests
#: (the variants, quarter_car and half_car, are options of their parent: ``suspension --model quarter``)
NO_COMMAND = ("reference",)

#: programs with a command of their own: name -> its module
COMMANDS = {
    "lander": "motionsim.cli.lander",
    "jump": "motionsim.cli.jump",
    "suspension": "motionsim.cli.suspension",
    "rocket": "motionsim.cli.rocket",
    "boat": "motionsim.cli.boat",
}

TOOLS = [
    ("classic", "the four listings run as published"),
    ("sweep", "grids and Monte Carlo sweeps over any model parameter"),
    ("serve", "the local web app"),
    ("logbook", "flights and best scores of the lander"),
    ("warmup", "compile every program now, so that its first run starts at once"),
]


def command_names() -> list[str]:
    """Every name a command may start with (without importing any program)."""
    return [n for n in programs.REGISTRY if n not in NO_COMMAND] + [n for n, _ in TOOLS]


class _Parser(argparse.ArgumentParser):
    def __init__(self, *args, **kwargs):
        from .common import NEGATIVE_NUMBER

        super().__init__(*args, **kwargs)
        # every program's flags take negative numbers in exponent form too (--cm -3e-5, --wind -2E0)
        self._negative_number_matcher = NEGATIVE_NUMBER  # (argparse has no public setting for it)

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
    for name in programs.REGISTRY:
        if name in NO_COMMAND or (only is not None and name != only):
            continue
        prog = programs.get(name)
        if name in COMMANDS:
            importlib.import_module(COMMANDS[name]).register(sub, prog.blurb)
        elif not prog.variant_of:
            from .program import register

            register(sub, prog)
    for name, help_text in TOOLS:
        if only is None or name == only:
            importlib.import_module(f"motionsim.cli.{name}").register(sub, help_text)
    if only is not None and not sub.choices:  # a variant's name (no command of its own): the whole list
        return build_parser()
    return parser


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    first = argv[0] if argv else None
    parser = build_parser(only=first if first in command_names() else None)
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
