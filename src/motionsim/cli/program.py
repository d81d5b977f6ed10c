"""``motionsim NAME`` for a program of the registry that has no command of its own.

Its flags are its Params' fields (:func:`~motionsim.cli.params_cli.add_params`), with the method,
step and output options every simulation command has, and its terms in the help; it runs
``program.run`` and prints the summary (``--json``) or the figures one a line.
"""

from __future__ import annotations

import argparse

from .common import add_method_options, add_output_options, check_output_names, emit, fmt
from .params_cli import add_params, params_from, terms_epilog


def register(sub, program):
    p = sub.add_parser(program.name, help=program.blurb, description=f"{program.title}: {program.blurb}",
                       epilog=terms_epilog(program), formatter_class=argparse.RawDescriptionHelpFormatter)
    add_params(p, program)
    add_method_options(p, program.default_method, program.default_dt)
    add_output_options(p)
    p.set_defaults(func=lambda args: main(args, program))


def main(args, program) -> int:
    check_output_names(args)
    params = params_from(args, program)
    res = program.run(params, method=args.method, dt=args.dt)

    def text():
        for k, v in res.summary.items():
            print(f"  {k:28s} {fmt(v)}")

    emit(res, args, text=text, summary=dict(res.summary))
    return 0
