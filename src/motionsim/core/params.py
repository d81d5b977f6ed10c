"""Typed, validated, unit-labelled parameters.

A model's parameters are a frozen dataclass whose fields are made with
:func:`param` (unit, accepted range, one-line help).  Validation runs when the
object is built: a bad value raises :class:`InputError` naming the field, the
value and the accepted range.  SI units throughout; angles in degrees appear
only at the edges and are named ``*_deg``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field, fields


def param(default, unit: str = "", lo=None, hi=None, help: str = "", lo_open=False, hi_open=False, choices=None,
          label: str = "", advanced: bool = False):
    """A parameter field: default, unit, accepted range [lo, hi] (open ends if asked), help.

    ``label``: the words a form shows (default: the name in words, :mod:`motionsim.core.labels`);
    ``advanced``: a constant of nature or of the listing that only experts change (the web form
    folds it away under "Advanced").
    """
    return field(default=default, metadata={
        "unit": unit, "lo": lo, "hi": hi, "help": help, "lo_open": lo_open, "hi_open": hi_open,
        "choices": choices, "label": label, "advanced": advanced,
    })


def accepted_text(meta) -> str:
    if meta.get("choices"):
        return "one of " + ", ".join(map(str, meta["choices"]))
    lo, hi = meta.get("lo"), meta.get("hi")
    unit = f" {meta['unit']}" if meta.get("unit") else ""
    if lo is not None and hi is not None:
        lb = "(" if meta.get("lo_open") else "["
        rb = ")" if meta.get("hi_open") else "]"
        return f"a number in {lb}{lo}, {hi}{rb}{unit}"
    if lo is not None:
        return f"a number {'>' if meta.get('lo_open') else '>='} {lo}{unit}"
    if hi is not None:
        return f"a number {'<' if meta.get('hi_open') else '<='} {hi}{unit}"
    return f"a finite number{unit}"


@dataclass(frozen=True)
class Params:
    """Base class: validates every numeric field against its metadata."""

    def __post_init__(self):
        from .errors import InputError

        for f in fields(self):
            meta = f.metadata
            if not meta:
                continue
            v = getattr(self, f.name)
            if meta.get("choices"):
                if v not in meta["choices"]:
                    raise InputError(f.name, v, accepted_text(meta))
                continue
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                if isinstance(f.default, (int, float)) and not isinstance(f.default, bool):
                    raise InputError(f.name, v, accepted_text(meta))
                continue
            if not math.isfinite(v):
                raise InputError(f.name, v, accepted_text(meta))
            lo, hi = meta.get("lo"), meta.get("hi")
            if lo is not None and (v < lo or (meta.get("lo_open") and v == lo)):
                raise InputError(f.name, v, accepted_text(meta))
            if hi is not None and (v > hi or (meta.get("hi_open") and v == hi)):
                raise InputError(f.name, v, accepted_text(meta))

    def replace(self, **changes):
        from .errors import InputError

        names = {f.name for f in fields(self)}
        for k in changes:
            if k not in names:
                raise InputError("parameter", k, "one of " + ", ".join(sorted(names)))
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict:
        out = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, (int, float, str, bool)) or v is None:
                out[f.name] = v
            elif isinstance(v, (tuple, list)):
                out[f.name] = list(v)
            else:
                out[f.name] = str(v)
        return out

    @classmethod
    def units(cls) -> dict:
        return {f.name: f.metadata.get("unit", "") for f in fields(cls) if f.metadata}

    @classmethod
    def describe(cls) -> list[tuple[str, object, str, str]]:
        """(name, default, unit, help) for every parameter: for --help and docs."""
        return [(f.name, f.default, f.metadata.get("unit", ""), f.metadata.get("help", ""))
                for f in fields(cls) if f.metadata]
