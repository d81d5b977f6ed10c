"""The programs the web app offers and their request schemas, made from each program's contract
(:class:`motionsim.core.program.Program`, listed by :mod:`motionsim.programs`).

Request bodies are pydantic models built from the Params dataclass, field by field (type, unit,
accepted range, help; a text field the program lists in ``choices`` accepts only those names), with
``extra="forbid"`` so that a misspelt parameter is refused instead of running silently with its default.
"""

from __future__ import annotations

import dataclasses
import math
import typing
from dataclasses import dataclass

from pydantic import AfterValidator, BaseModel, BeforeValidator, ConfigDict, Field, create_model

from .. import programs
from ..core import labels
from ..core.methods import METHODS
from ..core.program import Program

# Bounds on what one request may ask the server to compute.
MAX_STEPS = 400_000          # fixed steps in one run
MAX_POINTS = 4000            # trajectory points sent back as JSON
MAX_STUDY_RUNS = 240         # runs in one study
MAX_CSV_ROWS = 400_000


@dataclass
class WebProgram:
    """A program as the web app serves it: its contract, its request models and its presets."""

    program: Program
    params_model: type
    request_model: type
    presets: dict

    @property
    def name(self) -> str:
        return self.program.name

    def choices_of(self, f):
        if f.name in self.program.choices:  # (an open list, such as the motors, is no Literal)
            return list(self.program.choices[f.name]())
        ann = self.params_model.model_fields[f.name].annotation
        if typing.get_origin(ann) is typing.Literal:
            return list(typing.get_args(ann))
        args = [a for a in typing.get_args(ann) if a is not type(None)] or [ann]
        for a in args:
            if typing.get_origin(a) is typing.Literal:
                return list(typing.get_args(a))
        return list(f.metadata["choices"]) if f.metadata.get("choices") else None

    def words(self, keys=()) -> dict:
        """Labels for names a page shows: a parameter's own label, else the figure's words (core/labels.py)."""
        fields = {f.name: f for f in self.program.param_fields()}
        return {k: labels.param_label(fields[k]) if k in fields else labels.figure_label(k) for k in keys}

    def describe(self) -> list[dict]:
        out = []
        for f in self.program.param_fields():
            m = f.metadata
            default = f.default if f.default is not dataclasses.MISSING else None
            if isinstance(default, tuple):
                default = list(default)
            out.append({
                "name": f.name, "label": labels.param_label(f), "advanced": bool(m.get("advanced")),
                "default": _json_safe(default), "unit": m.get("unit", ""),
                "lo": m.get("lo"), "hi": m.get("hi"), "help": m.get("help", ""),
                "choices": self.choices_of(f),
                "type": _kind(f),
            })
        return out


def _json_safe(v):
    if isinstance(v, float) and not math.isfinite(v):
        return None
    if isinstance(v, (list, tuple)):
        return [_json_safe(x) for x in v]
    if isinstance(v, (int, float, str, bool)) or v is None:
        return v
    return str(v)


def _annotation_text(f) -> str:
    a = f.type
    return a if isinstance(a, str) else getattr(a, "__name__", str(a))


def _kind(f) -> str:
    """float, int, bool, str, list or any, from the annotation (or the default)."""
    text = _annotation_text(f).replace("typing.", "")
    d = f.default
    if f.metadata.get("choices"):
        return "choice"
    for name in ("bool", "int", "float", "str"):
        if text.split("|")[0].strip() == name:
            return name
    if text.startswith(("tuple", "list", "Tuple", "List")):
        return "list"
    if isinstance(d, bool):
        return "bool"
    if isinstance(d, int):
        return "int"
    if isinstance(d, float):
        return "float"
    if isinstance(d, str):
        return "str"
    if isinstance(d, (tuple, list)):
        return "list"
    return "any"


# Text fields in the web app accept only a name (the program's choices, else NAME_PATTERN):
# no file path from a request reaches the filesystem.
NAME_PATTERN = r"^[A-Za-z0-9_+-][A-Za-z0-9 _.+-]{0,63}$"
FILE_SUFFIXES = (".csv", ".eng", ".rse", ".toml", ".json", ".txt", ".parquet", ".png", ".svg", ".py")


def _safe_name(v):
    if v is None:
        return v
    low = v.lower()
    if ".." in v or low.endswith(FILE_SUFFIXES):
        raise ValueError("a name, not a file (the web app reads no files named in a request)")
    return v


def _known_design(v):
    from ..models.rocket.design.flight import known_design, shipped_designs

    if v is None or known_design(v):
        return v
    raise ValueError("a shipped example design (" + ", ".join(shipped_designs()) + ") or the key of a design "
                     "uploaded to this server (POST /api/rocket/design); never a file's path")


def _motor_names(v, what="motor names separated by ';' (Estes C6-0; Estes C6-0)"):
    """A staged flight's motors: names separated by ';', each one a name as NAME_PATTERN accepts."""
    import re

    if v is None:
        return v
    for part in v.split(";"):
        if re.match(NAME_PATTERN, part.strip()) is None or _safe_name(part.strip()) != part.strip():
            raise ValueError(what)
    return v


def _ignitions(v):
    """A staged flight's ignitions: events separated by ';' (launch + 4; automatic)."""
    return _motor_names(v, "ignition events separated by ';' (launch + 4; automatic)")


#: text fields with their own rule (names that change while the server runs, lists of names):
#: (program, field) -> check
LIVE_NAMES = {("rocket", "design"): _known_design, ("rocket", "stage_motors"): _motor_names,
              ("rocket", "stage_ignitions"): _ignitions}


def _pyd_field(f, choices=None, check=None):
    """(annotation, Field) for one Params field (``check``: a text field's own validator)."""
    m = f.metadata
    kind = _kind(f)
    if choices is not None and hasattr(choices, "accepts"):
        # an open list (the motors): the names listed, or any other the program accepts
        kw = {"description": (m.get("help", "") + " (for example " + ", ".join(map(str, choices)) + ")").strip()}

        def accepted(v, choices=choices):
            if v is not None and not choices.accepts(v):
                raise ValueError(getattr(choices, "accepted", "one of " + ", ".join(map(str, choices))))
            return v
        ann = typing.Annotated[str, Field(max_length=64, pattern=NAME_PATTERN), AfterValidator(_safe_name),
                               AfterValidator(accepted)]
        return (typing.Optional[ann] if f.default is None else ann), Field(f.default, **kw)
    if choices is not None:
        m = {**m, "choices": tuple(choices)}
        kind = "choice"
    optional = "None" in _annotation_text(f) or f.default is None
    kw = {"description": (m.get("help", "") + (f" [{m['unit']}]" if m.get("unit") else "")).strip()}
    if kind in ("float", "int"):
        lo, hi = m.get("lo"), m.get("hi")
        if lo is not None:
            kw["gt" if m.get("lo_open") else "ge"] = lo
        if hi is not None:
            kw["lt" if m.get("hi_open") else "le"] = hi
    if kind == "choice":
        choices = tuple(m["choices"])
        kw["description"] += " (one of " + ", ".join(map(str, choices)) + ")"
        ann = typing.Literal[choices] if all(isinstance(c, (str, int, bool)) for c in choices) else typing.Any
    elif kind == "float":
        ann = Float
        kw["allow_inf_nan"] = False
    elif kind == "int":
        ann = Int
    elif kind == "bool":
        ann = bool
    elif kind == "str":
        ann = typing.Annotated[str, Field(max_length=64, pattern=NAME_PATTERN), AfterValidator(_safe_name)]
        if check is not None:   # its own names only (a stricter rule than the pattern's, in its own words)
            ann = typing.Annotated[str, Field(max_length=200), AfterValidator(check)]
    elif kind == "list":
        ann = typing.Annotated[list[typing.Union[Float, typing.Annotated[str, Field(max_length=64, pattern=NAME_PATTERN),
                                                                           AfterValidator(_safe_name)]]], Field(max_length=1000)]
    else:
        ann = typing.Union[float, int, bool, None]
    if optional:
        ann = typing.Optional[ann]
    default = f.default if f.default is not dataclasses.MISSING else None
    if isinstance(default, tuple):
        default = list(default)
    if isinstance(default, float) and not math.isfinite(default):
        default = None
        ann = typing.Optional[ann]
    return ann, Field(default, **kw)


def _not_bool(v):
    """A number field refuses true and false (JSON's booleans are not 1 and 0 here)."""
    if isinstance(v, bool):
        raise ValueError("a number, not true or false")
    return v


#: a float (or int) field of a request: JSON numbers only
Float = typing.Annotated[float, BeforeValidator(_not_bool)]
Int = typing.Annotated[int, BeforeValidator(_not_bool)]


def build_models(prog: Program):
    """Make the pydantic params model and the run-request model for a program."""
    fields = {}
    for f in prog.param_fields():
        choices = prog.choices[f.name]() if f.name in prog.choices else None
        fields[f.name] = _pyd_field(f, choices, LIVE_NAMES.get((prog.name, f.name)))
    base = prog.name.capitalize()
    forbid = ConfigDict(extra="forbid")
    params_model = create_model(f"{base}Params", __config__=forbid, __doc__=(prog.params.__doc__ or "").strip()[:500], **fields)
    method_ann = typing.Optional[typing.Literal[tuple(METHODS)]]
    request = create_model(
        f"{base}RunRequest", __config__=forbid,
        params=(params_model, Field(default_factory=params_model, description="model parameters (SI units, degrees in *_deg)")),
        method=(method_ann, Field(None, description="integration method (default: the model's)")),
        dt=(typing.Optional[Float], Field(None, gt=0, le=10, allow_inf_nan=False, description="step in s (default: the model's)")),
    )
    return params_model, request


def study_request_model(progs) -> type[BaseModel]:
    """The study request: a grid of runs around a base set of parameters, in the plain grid mode or in
    a mode one of the programs offers (``Program.study_modes``)."""
    modes = {"grid": "grid: the run summary per point"}
    for p in progs:
        for mode, sm in p.study_modes.items():
            modes[mode] = f"{modes[mode]}; ({p.name}) {sm.help}" if mode in modes else f"{mode} ({p.name}): {sm.help}"
    mode_help = "; ".join(modes.values())
    return create_model(
        "StudyRequest", __config__=ConfigDict(extra="forbid"),
        __doc__="A grid of runs around a base set of parameters (the study pages use it).",
        params=(dict, Field(default_factory=dict, description="base parameters (validated like a run)")),
        grid=(dict[str, list[typing.Union[float, int, str, bool]]],
              Field(..., description="parameter name -> values; the runs are the product of the lists")),
        metrics=(list[str], Field(default_factory=list, max_length=20, description="summary keys to collect (default: all)")),
        method=(typing.Optional[typing.Literal[tuple(METHODS)]], None),
        dt=(typing.Optional[Float], Field(None, gt=0, le=10, allow_inf_nan=False)),
        mode=(typing.Literal[tuple(modes)], Field("grid", description=mode_help)),
    )


def web_program(prog: Program) -> WebProgram:
    params_model, request = build_models(prog)
    presets = {str(k): dict(v) for k, v in prog.presets().items()}
    return WebProgram(prog, params_model, request, presets)


def web_programs() -> dict[str, WebProgram]:
    """Every program of the registry, in its order, ready to serve."""
    return {name: web_program(p) for name, p in programs.all_programs().items()}
