"""Every CLI flag's default is its Params default (a test walks every program's parser).

Flags made by ``params_cli.add_params`` carry ``param_field`` and must have the Params default itself.
The hand-written model CLIs (lander, suspension, rocket, boat) give a flag that sets a Params field
(its dest is the field, or ``Program.field_of_flag`` maps the flag to one) either the Params default
or None, which means "the Params default".
"""

from __future__ import annotations

import argparse
import dataclasses

import pytest

from motionsim import programs
from motionsim.cli.main import NO_COMMAND, build_parser

#: program -> the Params classes its command's flags may set (a variant's flags are its parent's options)
VARIANTS = {name: [name] + [v for v in programs.REGISTRY if programs.get(v).variant_of == name]
            for name in programs.REGISTRY if name not in NO_COMMAND and not programs.get(name).variant_of}


def _parsers(parser):
    """(name, parser) of a parser and of every subparser under it."""
    yield parser.prog, parser
    for a in parser._actions:
        if isinstance(a, argparse._SubParsersAction):
            for sp in a.choices.values():
                yield from _parsers(sp)


def _command_parser(name):
    top = build_parser(only=name)
    sub = next(a for a in top._actions if isinstance(a, argparse._SubParsersAction))
    return sub.choices[name]


def _defaults(name):
    return {f.name: f.default for f in programs.get(name).param_fields()}


def test_every_program_with_a_command_is_walked():
    assert set(VARIANTS) == {"lander", "jump", "suspension", "rocket", "boat"}
    assert VARIANTS["suspension"] == ["suspension", "quarter_car", "half_car"]


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_generated_flags_have_the_params_defaults(name):
    defaults = _defaults(name)
    for _, parser in _parsers(_command_parser(name)):
        for a in parser._actions:
            if hasattr(a, "param_field"):
                assert a.dest == a.param_field and a.default == defaults[a.param_field], (a.option_strings, a.default)
                assert a.option_strings == [programs.get(name).flag_of(a.param_field)]


def test_jump_flags_are_generated_with_todays_names():
    parser = _command_parser("jump")
    generated = {a.option_strings[0]: a.param_field for a in parser._actions if hasattr(a, "param_field")}
    for flag in ("--angle", "--speed", "--mass", "--cd", "--wind", "--lip-height", "--landing-slope"):
        assert flag in generated, flag
    assert "obstacle" not in generated.values() and "count" not in generated.values()  # --over sets them
    over = next(a for a in parser._actions if "--over" in a.option_strings)
    assert not hasattr(over, "param_field") and "12 buses" in over.help


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_hand_written_flags_default_to_the_params_default_or_none(name):
    """A flag that sets a field of any of the command's Params (by dest or through field_of_flag)."""
    mismatches = []
    for _, parser in _parsers(_command_parser(name)):
        for a in parser._actions:
            if hasattr(a, "param_field") or a.default is None or a.default is argparse.SUPPRESS:
                continue
            for prog_name in VARIANTS[name]:
                prog = programs.get(prog_name)
                defaults = _defaults(prog_name)
                fields = {a.dest} & set(defaults) or {prog.field_of_flag(o) for o in a.option_strings
                                                      if o.startswith("--")} - {None}
                for f in fields:
                    if a.default != defaults[f]:
                        mismatches.append((prog_name, a.option_strings, a.default, f, defaults[f]))
    assert not mismatches, mismatches


def test_flag_names_map_back_to_their_fields():
    for name, prog in programs.all_programs().items():
        for f in prog.param_fields():
            assert prog.field_of_flag(prog.flag_of(f.name)) == f.name, (name, f.name)
            assert prog.field_of_flag(f.name) == f.name


def test_generated_flags_parse_to_the_params_defaults():
    """No flag given: the Params made from the parsed flags are the Params defaults."""
    from motionsim.cli.params_cli import params_from

    args = build_parser(only="jump").parse_args(["jump"])
    prog = programs.get("jump")
    assert params_from(args, prog) == prog.params()
    assert dataclasses.asdict(params_from(args, prog, extra={"obstacle": "canyon"})) == \
        dataclasses.asdict(prog.params(obstacle="canyon"))
