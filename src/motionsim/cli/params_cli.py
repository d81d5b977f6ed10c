"""CLI flags made from a program's Params, and the model's errors spelt as the CLI's flags.

``add_params(parser, program)`` adds one flag per Params field (``program.flag_of`` names it), with the
field's type, its default and a help line built from its metadata (help text, unit, accepted values,
default), the same metadata the web forms are built from.  ``params_from(args, program)`` builds the
Params from the parsed flags; validation is the Params' own, and ``as_cli_error`` renames the field
of a model's InputError to its flag (``wind_mps`` -> ``--wind``).  ``terms_epilog(*programs)`` is the
help's "terms:" section, from the programs' ``terms`` (the words a newcomer does not know).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import textwrap
import typing

from ..core.errors import InputError
from ..core.params import accepted_text


def _number(kind, flag, unit):
    def conv(text):
        try:
            v = int(text) if kind is int else float(text)
        except ValueError:
            what = "a whole number" if kind is int else "a number"
            raise argparse.ArgumentTypeError(f"{flag} = {text!r}: expected {what}{' in ' + unit if unit else ''}") from None
        if kind is float and not math.isfinite(v):
            raise argparse.ArgumentTypeError(f"{flag} = {text!r}: expected a finite number")
        return v
    return conv


def _bool(flag):
    def conv(text):
        low = text.strip().lower()
        if low in ("1", "true", "yes", "on"):
            return True
        if low in ("0", "false", "no", "off"):
            return False
        raise argparse.ArgumentTypeError(f"{flag} = {text!r}: expected true or false")
    return conv


def field_kind(f: dataclasses.Field):
    """float, int, bool, str, "choice" or None (anything else: not a flag of its own) for a Params field."""
    d = f.default
    if isinstance(d, bool):  # before the choices: a bool's (False, True) are no words to type
        return bool
    if f.metadata.get("choices"):
        return "choice"
    if isinstance(d, int):
        return int
    if isinstance(d, float):
        return float
    if isinstance(d, str):
        return str
    text = f.type if isinstance(f.type, str) else getattr(f.type, "__name__", str(f.type))
    text = text.replace("typing.", "").split("|")[0].strip()
    return {"float": float, "int": int, "bool": bool, "str": str}.get(text)


def help_of(f: dataclasses.Field, default=dataclasses.MISSING) -> str:
    """The flag's help line: the field's help, what it accepts and its default (made once, here)."""
    m = f.metadata
    d = f.default if default is dataclasses.MISSING else default
    parts = [m.get("help", "").strip() or f.name.replace("_", " ")]
    if m.get("choices"):
        parts.append("one of " + ", ".join(map(str, m["choices"])))
    elif m.get("lo") is not None or m.get("hi") is not None:
        parts.append(accepted_text(m))
    elif m.get("unit"):
        parts.append(m["unit"])
    if d is not None and d is not dataclasses.MISSING:
        parts.append(f"default {d:g}" if isinstance(d, float) else f"default {d}")
    return "; ".join(p for p in parts if p).replace("%", "%%")


def terms_epilog(*progs, width: int = 92) -> str:
    """The help's "terms:" section: each word of the programs' ``terms`` once (the first program's text
    wins), wrapped under its word, for a parser with ``RawDescriptionHelpFormatter``; "" for none."""
    seen, lines = set(), []
    for prog in progs:
        for t in prog.glossary():
            if t["term"] in seen:
                continue
            seen.add(t["term"])
            lines.append(textwrap.fill(f"{t['term']}: {t['text']}", width, initial_indent="  ", subsequent_indent="      ",
                                       break_on_hyphens=False))
    return "terms:\n" + "\n".join(lines) + "\n" if lines else ""


def add_params(parser, program, skip: typing.Iterable[str] = (), title: str | None = None) -> dict[str, str]:
    """Add a flag for each of ``program``'s Params fields (but ``skip``) to ``parser``.

    Returns {argparse dest: field name}.  Each action's default is the Params default, and the action
    carries ``param_field`` (the field it sets).
    """
    group = parser.add_argument_group(title or program.name)
    skip = set(skip)
    dests = {}
    for f in program.param_fields():
        if f.name in skip:
            continue
        kind = field_kind(f)
        if kind is None:
            continue
        flag = program.flag_of(f.name)
        unit = f.metadata.get("unit", "")
        kw = {"default": f.default, "help": help_of(f), "dest": f.name}
        if kind == "choice":
            kw["choices"] = list(f.metadata["choices"])
        elif kind is bool:
            kw["type"] = _bool(flag)
            kw["metavar"] = "BOOL"
        elif kind in (int, float):
            kw["type"] = _number(kind, flag, unit)
            kw["metavar"] = "N"
        else:
            kw["metavar"] = "NAME"
        action = group.add_argument(flag, **kw)
        action.param_field = f.name
        dests[f.name] = f.name
    return dests


def params_from(args, program, extra=None, own=None):
    """The program's Params from parsed flags (fields without a flag keep their defaults) and ``extra``
    ({field: value}, from the command's own options).  An error names the flag that set the field:
    the generated one, or the command's own option that ``own`` ({field: option}) names."""
    kw = {}
    for f in program.param_fields():
        if hasattr(args, f.name):
            kw[f.name] = getattr(args, f.name)
    kw.update(extra or {})
    try:
        return program.params(**kw)
    except InputError as exc:
        raise as_cli_error(exc, program, own) from None


def as_cli_error(exc: InputError, program, own=None) -> InputError:
    """The same error with a Params field's name replaced by its CLI flag (or by ``own[field]``)."""
    own = own or {}
    if exc.field in own:
        return InputError(own[exc.field], exc.value, exc.accepted, exc.where)
    names = {f.name for f in program.param_fields()}
    if exc.field in names:
        return InputError(program.flag_of(exc.field), exc.value, exc.accepted, exc.where)
    return exc
