"""The rocket page's designs: an uploaded .ork or TOML read into a design that runs can fly, the
shipped examples, and what a design's run adds to its answer (the side view, Cd by Mach).

An upload is the file's bytes as the request body, with its name in the ``filename`` query
parameter (only its suffix is read: .ork or .toml). The bytes go to the design readers
(:func:`motionsim.models.rocket.design.flight.register`: no DTD or entity accepted, archive and
XML sizes bounded); no name from the request or the file reaches the filesystem. A run's
``design`` is then the key that answer gave, or a shipped example's name (``web/programs.py``).
Everything drawn is computed here: the page draws the polygons and curves it is sent.
"""

from __future__ import annotations

import collections
import re
import threading

import numpy as np
from fastapi import Query, Request
from fastapi.responses import JSONResponse
from starlette.concurrency import run_in_threadpool

from .. import programs as registry
from ..core import labels
from ..core.errors import InputError
from ..models.rocket.design import flight
from ..models.rocket.design.drawing import side_view
from ..models.rocket.design.mass import flight_table
from . import runner

#: the upload route and its body limit (the app's other routes keep the small limit of web/limits.py)
DESIGN_PATH = "/api/rocket/design"
MAX_DESIGN_BYTES = 5 * 1024 * 1024
#: uploads kept in this process (the oldest forgotten first: its page uploads it again)
MAX_UPLOADS = 64
SUFFIXES = (".ork", ".toml")

#: OpenRocket's stored figures of a simulation, under motionsim's names for the same figures
STORED = (("apogee_m", "maxaltitude"), ("max_speed_mps", "maxvelocity"), ("max_mach", "maxmach"),
          ("apogee_time_s", "timetoapogee"), ("rod_clear_speed_mps", "launchrodvelocity"),
          ("optimum_delay_s", "optimumdelay"), ("flight_time_s", "flighttime"))

#: the stability figures of a design before it flies (at launch, Mach 0, the motor loaded)
STATIC = ("cg_m", "cp_m", "margin_launch_cal", "reference_diameter_m", "length_m", "dry_mass_kg", "cn_alpha",
          "cd_mach03")

#: the drag coefficient's parts a design's run sends, by Mach number
CD_PARTS = ("cd_off", "cd_friction", "cd_pressure", "cd_base")

_uploads: collections.OrderedDict = collections.OrderedDict()
_lock = threading.Lock()


def _rocket():
    return registry.get("rocket")


def offered_motors() -> tuple:
    """The motors a request may name (the rocket program's choices)."""
    return tuple(_rocket().choices["motor"]())


def motor_choice(name: str | None, offered=None) -> str | None:
    """The motor a request may name for a file's motor: the name itself when the program accepts it
    (a database name or digest), else the shipped motor of its designation without the delay
    (``Estes C6-7`` -> ``Estes_C6``); None if none is it."""
    if not name:
        return None
    names = _rocket().choices["motor"]()
    offered = names if offered is None else offered
    if name in offered or (hasattr(names, "accepts") and names.accepts(name)):
        return name  # (a motor of the database by name or digest: the file's very curve)
    base = re.sub(r"-(\d+(\.\d+)?|P)$", "", name.strip()).replace(" ", "_")
    return base if base in offered else None


def _upload_name(filename: str) -> str:
    name = filename.replace("\\", "/").rsplit("/", 1)[-1].strip()
    if not name.lower().endswith(SUFFIXES) or len(name) > 200:
        raise InputError("filename", filename, "a design file's name ending .ork or .toml")
    return name


def register_upload(data: bytes, filename: str) -> str:
    """Read an upload's bytes into a design kept in this process; its key."""
    name = _upload_name(filename)
    if not data:
        raise InputError("design", name, "the file's bytes as the request body (this one is empty)")
    try:
        key = flight.register(data, name)
    except InputError:
        raise
    except (ValueError, TypeError, KeyError, IndexError, ArithmeticError, RecursionError) as e:
        # a reader's own fault on a file it should have refused in words: still one line, no traceback
        raise InputError("design", name, f"a design motionsim can read ({type(e).__name__}: {e})") from None
    with _lock:
        _uploads[key] = True
        _uploads.move_to_end(key)
        while len(_uploads) > MAX_UPLOADS:
            old, _ = _uploads.popitem(last=False)
            flight.forget(old)
    return key


def _motor_for_view(design, motor=None):
    """(motor, its name): ``motor`` (an offered name), else the first stored simulation's motor if
    offered, else the rocket's default motor."""
    from ..models.rocket.physics import motor_of as _motor_of

    def load_motor(name):  # an offered or database name only (checked first: never a path)
        return _motor_of(_rocket().params(motor=name))

    names_ok = _rocket().choices["motor"]()
    offered = offered_motors()
    if motor is not None and motor not in offered and not (hasattr(names_ok, "accepts") and names_ok.accepts(motor)):
        raise InputError("motor", motor, "one of " + ", ".join(offered) + ", or a motor of the database by name")
    names = [motor] + [flight.simulation_values(s).get("motor") for s in design.simulations[:1]]
    for n in names:
        pick = motor_choice(n, offered)
        if pick is not None:
            return load_motor(pick), pick
    default = _rocket().params().motor
    return load_motor(default), default


def static_stability(design, motor, site_altitude_m: float = 0.0) -> dict:
    """CG, CP and the margin (calibers) at launch with the motor loaded, at Mach 0: the figures a
    run's summary starts from (``margin_launch_cal``), before any flight."""
    from ..models.rocket.design.layout import length

    aero = flight.aero_of(design, site_altitude_m)
    cg = float(flight_table(design.rocket, motor, np.array([0.0]))["cg"][0])
    out = flight.launch_figures(design, aero, cg)
    out.pop("motors")
    return {**out, "length_m": float(length(design.rocket))}


def simulations_of(design, offered=None) -> list[dict]:
    """Each stored simulation: its number and name, its values as run parameters, the offered motor it
    stands for, and OpenRocket's stored figures (motionsim's names)."""
    offered = offered_motors() if offered is None else offered
    out = []
    for k, s in enumerate(design.simulations, start=1):
        values = flight.simulation_values(s)
        stored = {ours: float(s.summary[theirs]) for ours, theirs in STORED if theirs in (s.summary or {})}
        out.append({"number": k, "name": s.name, "values": values,
                    "motor_choice": motor_choice(values.get("motor"), offered), "stored": stored})
    return out


def describe(key: str, motor: str | None = None) -> dict:
    """What the page shows of a design: its name, side view, stored simulations, warnings and stability
    (with ``motor`` loaded, else the first stored simulation's)."""
    d = flight.load_design(key)
    motor, motor_name = _motor_for_view(d, motor)
    sims = simulations_of(d)
    site = sims[0]["values"].get("site_altitude_m", 0.0) if sims else 0.0
    stab = static_stability(d, motor, site)
    words = {k: labels.figure_label(k) for k in (*STATIC, *(o for o, _ in STORED))}
    return runner.jsonable({"design": key, "name": d.rocket.name or d.source, "source": d.source,
                            "view": side_view(d.rocket, motor), "motor": motor_name, "simulations": sims,
                            "warnings": list(d.warnings), "stability": stab, "labels": words})


def run_extras(params, res) -> dict:
    """What a design's run adds to its answer: the side view with the motor flown, and the drag
    coefficient and its parts by Mach number (motor off) up to 1.2 times the flight's highest Mach."""
    if getattr(params, "design", None) is None or params.classic:
        return {}
    from ..models.rocket.physics import motor_of

    d = flight.design_for(params)
    aero = flight.aero_of(d, params.site_altitude_m, params.atmosphere == "isa")
    top = max(1.2 * float(res.summary.get("max_mach") or 0.0), 0.1)
    n = int(np.searchsorted(aero.machs, top)) + 1
    # from the first Mach number above rest: at rest the Reynolds number is zero, skin friction undefined
    table = {"mach": aero.machs[1:n], **{k: getattr(aero, k)[1:n] for k in CD_PARTS}}
    words = {k: labels.figure_label(k) for k in ("mach", *CD_PARTS)}
    return {"design": runner.jsonable({"key": params.design, "name": d.rocket.name or d.source,
                                       "view": side_view(d.rocket, motor_of(params)), "aero": table,
                                       "labels": words})}


#: the programs whose runs add to their answer, and how
RUN_EXTRAS = {"rocket": run_extras}


def add_design_routes(app):
    """POST /api/rocket/design (an upload), GET /api/rocket/designs (the shipped examples) and
    GET /api/rocket/designs/{name} (a shipped or uploaded design, described)."""

    body = {"requestBody": {"required": True, "content": {"application/octet-stream": {
        "schema": {"type": "string", "format": "binary"}}}}}

    @app.post(DESIGN_PATH, tags=["rocket"], openapi_extra=body,
              summary=f"Rocket: read an .ork or TOML design (the raw file as the body, at most "
                      f"{MAX_DESIGN_BYTES // 2**20} MB); its key for runs' params.design, side view and simulations")
    async def upload(request: Request, filename: str = Query(..., max_length=200,
                                                             description="the file's name (.ork or .toml)")):
        data = await request.body()
        key = await run_in_threadpool(register_upload, data, filename)
        return JSONResponse(await run_in_threadpool(describe, key))

    @app.get("/api/rocket/designs", tags=["rocket"], summary="Rocket: the example designs shipped with motionsim")
    def designs():
        out = []
        for name, path in flight.shipped_designs().items():
            try:
                title = flight.load_design(name).rocket.name or name
            except InputError:
                continue
            out.append({"name": name, "title": title, "format": path.suffix.lstrip(".")})
        return {"designs": out}

    @app.get("/api/rocket/designs/{name}", tags=["rocket"],
             summary="Rocket: a shipped or uploaded design's side view, stored simulations and stability")
    def design(name: str, motor: str | None = Query(None, max_length=64, description="the motor loaded (CG, view)")):
        if not flight.known_design(name):
            return JSONResponse(status_code=404, content={"detail": [{
                "type": "not_found", "loc": ["path", "name"], "field": "design",
                "msg": f"design: no design {name!r} here (a shipped example: {', '.join(flight.shipped_designs())}; "
                       "or upload it again)"}]})
        return JSONResponse(describe(name, motor))
