"""The programs the web app offers, found at start-up, and their request schemas.

Each simulation program is a module ``motionsim.models.<name>`` with ``MODEL``,
its Params dataclass (``MODEL.Params``) and ``run(params, method=None, dt=None,
**options) -> Result`` (the front-end contract).  A model that has not been
written yet is simply absent: its page says so and its API routes are not made.

Request bodies are pydantic models built from the Params dataclass, field by
field (type, unit, accepted range, help), with ``extra="forbid"`` so that a
misspelt parameter is refused instead of running silently with its default.
"""

from __future__ import annotations

import dataclasses
import importlib
import math
import typing
from dataclasses import dataclass, field

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, create_model

from ..core.methods import METHODS

# Bounds on what one request may ask the server to compute.
MAX_STEPS = 400_000          # fixed steps in one run
MAX_POINTS = 4000            # trajectory points sent back as JSON
MAX_STUDY_RUNS = 240         # runs in one study
MAX_CSV_ROWS = 400_000


@dataclass
class Program:
    name: str                    # url name: lander, jump, suspension, rocket, boat, reference
    title: str
    blurb: str
    modules: tuple               # candidate module names, first found wins
    page: str                    # html page
    module: object = None
    model: object = None
    params_cls: type = None
    request_model: type = None
    params_model: type = None
    presets: dict = field(default_factory=dict)
    variant_of: str = ""         # another program's page this one is a variant of (quarter car -> suspension)

    def choices_of(self, f):
        if self.params_model is not None:
            ann = self.params_model.model_fields[f.name].annotation
            if typing.get_origin(ann) is typing.Literal:
                return list(typing.get_args(ann))
            args = [a for a in typing.get_args(ann) if a is not type(None)] or [ann]
            for a in args:
                if typing.get_origin(a) is typing.Literal:
                    return list(typing.get_args(a))
        return list(f.metadata["choices"]) if f.metadata.get("choices") else None

    @property
    def available(self) -> bool:
        return self.module is not None and self.params_cls is not None

    def describe(self) -> list[dict]:
        if not self.available:
            return []
        out = []
        for f in dataclasses.fields(self.params_cls):
            if not f.metadata:
                continue
            m = f.metadata
            default = f.default if f.default is not dataclasses.MISSING else None
            if isinstance(default, tuple):
                default = list(default)
            out.append({
                "name": f.name, "default": _json_safe(default), "unit": m.get("unit", ""),
                "lo": m.get("lo"), "hi": m.get("hi"), "help": m.get("help", ""),
                "choices": self.choices_of(f),
                "type": _kind(f),
            })
        return out


PROGRAMS: dict[str, Program] = {p.name: p for p in [
    Program("lander", "Lunar lander", "Part 1: land the LEM in real time, with keyboard or gamepad.",
            ("motionsim.models.lander",), "lander.html"),
    Program("jump", "EVEL", "Part 3: leap a motorcycle over cars, buses or the Snake River Canyon.",
            ("motionsim.models.jump", "motionsim.models.evel"), "evel.html"),
    Program("suspension", "Car suspension", "Part 2: a car body on its spring and shock absorber over a road.",
            ("motionsim.models.suspension.single",), "sim.html"),
    Program("rocket", "Model rocket", "Part 3: a model rocket in the pitch plane, with its launch rod and the wind.",
            ("motionsim.models.rocket",), "sim.html"),
    Program("boat", "Boat in waves", "Part 4: a hull of bottles heaving and rolling in the waves.",
            ("motionsim.models.boat",), "sim.html"),
    Program("quarter_car", "Quarter car", "Part 2 grown up: body and wheel masses, suspension spring and damper, "
            "a tyre that never pulls (the wheel can leave the road).",
            ("motionsim.models.suspension.quarter",), "sim.html", variant_of="suspension"),
    Program("half_car", "Half car", "Parts 3-4's suggestion: bounce and pitch, front and rear axles, the rear wheel "
            "on the road a wheelbase later; a box in the back seat moves mass and centre of gravity.",
            ("motionsim.models.suspension.half",), "sim.html", variant_of="suspension"),
]}

# The core's reference problem: always present, a closed-form check of the whole path.
REFERENCE = Program("reference", "Reference problem", "Free fall, spring and damper with closed forms.",
                    ("motionsim.models.reference",), "sim.html")

SIM_PROGRAMS = ("suspension", "rocket", "boat")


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


# Text fields a model may read as a file path: in the web app they accept only the shipped names.
# (No file path from a request reaches the filesystem.)
def _rocket_motors(mod):
    from ..models.rocket.motors import shipped_names

    return tuple(shipped_names())


def _boat_hulls(mod):
    return tuple(getattr(mod, "HULL_PRESETS", ("seed",)))


def _suspension_roads(mod):
    roads = importlib.import_module(mod.__name__.rsplit(".", 1)[0] + ".roads")
    return ("seed", *roads.SHAPES, *(f"iso-{c}" for c in roads.ISO_CLASSES))


def _boat_seas(mod):
    from ..data import read_csv

    return tuple(dict.fromkeys(r["water"] for r in read_csv("waves.csv")))


SAFE_CHOICES = {("rocket", "motor"): _rocket_motors, ("boat", "hull"): _boat_hulls, ("boat", "sea"): _boat_seas,
                ("suspension", "road"): _suspension_roads, ("lander", "scenario_file"): None}
NAME_PATTERN = r"^[A-Za-z0-9_+-][A-Za-z0-9 _.+-]{0,63}$"
FILE_SUFFIXES = (".csv", ".eng", ".rse", ".toml", ".json", ".txt", ".parquet", ".png", ".svg", ".py")


def _safe_name(v):
    if v is None:
        return v
    low = v.lower()
    if ".." in v or low.endswith(FILE_SUFFIXES):
        raise ValueError("a name, not a file (the web app reads no files named in a request)")
    return v


def _pyd_field(f, choices=None):
    """(annotation, Field) for one Params field."""
    m = f.metadata
    kind = _kind(f)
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
        ann = float
        kw["allow_inf_nan"] = False
    elif kind == "int":
        ann = int
    elif kind == "bool":
        ann = bool
    elif kind == "str":
        ann = typing.Annotated[str, Field(max_length=64, pattern=NAME_PATTERN), AfterValidator(_safe_name)]
    elif kind == "list":
        ann = typing.Annotated[list[typing.Union[float, typing.Annotated[str, Field(max_length=64, pattern=NAME_PATTERN),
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


def build_models(prog: Program):
    """Make the pydantic params model and the run-request model for a program."""
    cls = prog.params_cls
    fields = {}
    for f in dataclasses.fields(cls):
        if not f.metadata:
            continue
        key = (prog.name, f.name)
        choices = None
        if key in SAFE_CHOICES:
            fn = SAFE_CHOICES[key]
            try:
                choices = fn(prog.module) if fn is not None else (f.default,) if isinstance(f.default, str) else None
            except Exception:
                choices = (f.default,) if isinstance(f.default, str) else None
        fields[f.name] = _pyd_field(f, choices)
    base = prog.name.capitalize()
    forbid = ConfigDict(extra="forbid")
    params_model = create_model(f"{base}Params", __config__=forbid, __doc__=(cls.__doc__ or "").strip()[:500], **fields)
    method_ann = typing.Optional[typing.Literal[tuple(METHODS)]]
    request = create_model(
        f"{base}RunRequest", __config__=forbid,
        params=(params_model, Field(default_factory=params_model, description="model parameters (SI units, degrees in *_deg)")),
        method=(method_ann, Field(None, description="integration method (default: the model's)")),
        dt=(typing.Optional[float], Field(None, gt=0, le=10, allow_inf_nan=False, description="step in s (default: the model's)")),
    )
    return params_model, request


class StudyRequest(BaseModel):
    """A grid of runs around a base set of parameters (the study pages use it)."""

    model_config = ConfigDict(extra="forbid")
    params: dict = Field(default_factory=dict, description="base parameters (validated like a run)")
    grid: dict[str, list[typing.Union[float, int, str, bool]]] = Field(
        ..., description="parameter name -> values; the runs are the product of the lists")
    metrics: list[str] = Field(default_factory=list, max_length=20, description="summary keys to collect (default: all)")
    method: typing.Optional[typing.Literal[tuple(METHODS)]] = None
    dt: typing.Optional[float] = Field(None, gt=0, le=10, allow_inf_nan=False)
    mode: typing.Literal["grid", "rao", "variants"] = Field(
        "grid", description="grid: the run summary per point; rao (boat): the model's response amplitude per wave "
                            "period (the grid needs period_s); variants (suspension): vehicle classes x heavy_duty x load")


def load(prog: Program) -> Program:
    prog.module = prog.model = prog.params_cls = None
    for modname in prog.modules:
        try:
            mod = importlib.import_module(modname)
        except ModuleNotFoundError as exc:
            if exc.name and modname.startswith(exc.name) or exc.name == modname:
                continue
            raise
        model = getattr(mod, "MODEL", None)
        params_cls = getattr(model, "Params", None) if model is not None else None
        if params_cls is None:
            continue
        prog.module, prog.model, prog.params_cls = mod, model, params_cls
        prog.params_model, prog.request_model = build_models(prog)
        presets = getattr(mod, "PRESETS", None) or getattr(mod, "WEB_PRESETS", None)
        if isinstance(presets, dict):
            prog.presets = {str(k): (v.as_dict() if hasattr(v, "as_dict") else dict(v)) for k, v in presets.items()}
        else:
            try:
                prog.presets = seed_presets(prog)
            except Exception:  # a preset the model no longer offers is simply not shown
                prog.presets = {}
        break
    return prog


def seed_presets(prog: Program) -> dict:
    """Presets from the seed's tables (and the listings' own numbers), made by the models' helpers."""
    mod, out = prog.module, {}
    names = {f.name for f in dataclasses.fields(prog.params_cls)}
    if callable(getattr(mod, "classic_params", None)):
        label = {"rocket": "listing 3 (as published)", "boat": "listing 4 (as published)"}.get(prog.name, "classic listing")
        out[label] = mod.classic_params().as_dict()
    if prog.name == "half_car" and {"load", "load_position"} <= names:
        # part 2's question: is the heavy power supply in the back seat ruining the ride?
        out["a 50 kg power supply in the back seat"] = {"load": 50.0, "load_position": -0.8}
        out["a 150 kg load in the boot"] = {"load": 150.0, "load_position": -2.0}
        out["rear seat comfort (1 m behind the CG)"] = {"seat_position": -1.0}
    if prog.name in ("suspension", "quarter_car") and {"spring", "damper"} <= names:
        ride = importlib.import_module(mod.__name__.rsplit(".", 1)[0] + ".studies")
        for v, (k, c, example) in ride.vehicles().items():
            for hd in (False, True):
                k2, c2 = ride.vehicle_values(v, heavy_duty=hd)
                out[f"{v}{' heavy-duty' if hd else ''} ({example}; table 1)"] = {"spring": k2, "damper": c2}
    if prog.name == "boat" and {"sea", "wind_mps"} <= names:
        from ..data import read_csv

        for r in read_csv("waves.csv"):
            out[f"{r['water']}, wind {float(r['wind_mps']):g} m/s (table 1)"] = {"sea": r["water"], "wind_mps": float(r["wind_mps"])}
    return out


def discover(include_reference=True) -> dict[str, Program]:
    progs = {name: load(dataclasses.replace(p)) for name, p in PROGRAMS.items()}
    if include_reference:
        progs["reference"] = load(dataclasses.replace(REFERENCE))
    return progs


def study_preset(prog: Program) -> dict | None:
    """The study page's starting point: suspension compare, rocket best angle, boat RAO."""
    if not prog.available:
        return None
    names = {f.name for f in dataclasses.fields(prog.params_cls)}
    if prog.name == "suspension":
        try:
            ride = importlib.import_module(prog.module.__name__.rsplit(".", 1)[0] + ".studies")
            vehicles = ["base", *ride.vehicles()]
        except ModuleNotFoundError:
            return None
        return {"mode": "variants", "p1": "vehicle", "v1": vehicles, "p2": "heavy_duty", "v2": [False, True],
                "metric": "weighted_rms_accel_mps2", "goal": "min", "pseudo": ["vehicle", "heavy_duty", "load"]}
    if prog.name == "rocket" and {"angle_deg", "wind_mps"} <= names:
        return {"mode": "grid", "p1": "angle_deg", "v1": "60:120:5", "p2": "wind_mps", "v2": "0:10:2",
                "metric": "apogee_m", "goal": "max"}
    if prog.name == "boat" and "period_s" in names:
        hulls = list(_boat_hulls(prog.module))
        return {"mode": "rao" if hasattr(prog.module, "rao") else "grid", "p1": "period_s", "v1": "0.6:3:0.2",
                "p2": "hull", "v2": hulls[:3], "metric": "heave_rao" if hasattr(prog.module, "rao") else "max_heave_m",
                "goal": "max", "metrics": ["heave_rao", "roll_deg_per_m", "roll_rao_slope"]}
    return None
