"""The FastAPI app: pages, the JSON API under /api and the lander's WebSocket."""


import contextlib
import math
import importlib
import threading
from pathlib import Path

from fastapi import FastAPI, Request, WebSocket
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, HTMLResponse, JSONResponse, PlainTextResponse, Response
from fastapi.staticfiles import StaticFiles

from .. import __version__
from ..core.errors import InputError, SimulationError
from . import runner
from .jobs import Busy, Jobs
from .lander_session import LanderAdapter, LanderHub, serve_socket
from .limits import MAX_BODY_BYTES, BodySizeLimit
from .programs import SIM_PROGRAMS, StudyRequest, discover, study_preset

STATIC = Path(__file__).with_name("static")
PAGES = {"/": "index.html", "/lander": "lander.html", "/evel": "evel.html", "/suspension": "sim.html",
         "/quarter_car": "sim.html", "/half_car": "sim.html",
         "/rocket": "sim.html", "/boat": "sim.html", "/study/suspension": "study.html",
         "/study/rocket": "study.html", "/study/boat": "study.html", "/reference": "sim.html",
         "/study/reference": "study.html"}


def plotly_js() -> Path | None:
    """plotly.min.js from the installed plotly package (nothing from the internet)."""
    try:
        import plotly
    except ImportError:
        return None
    base = Path(plotly.__file__).parent
    for cand in (base / "package_data" / "plotly.min.js", *base.rglob("plotly.min.js")):
        if cand.is_file():
            return cand
    return None


def _field_error(field: str, msg: str, loc_prefix=("body", "params"), value=None):
    loc = list(loc_prefix) + [p for p in str(field).split(".") if p]
    return JSONResponse(status_code=422, content={"detail": [{"type": "value_error", "loc": loc, "msg": msg,
                                                              "field": field}]})


def _input_error_response(exc: InputError, prefix=("body", "params")):
    field = exc.field
    if field in ("dt", "method"):
        prefix = ("body",)
    return _field_error(field, str(exc), prefix)


def default_logbook(lander_module):
    """The lander's SQLite logbook (``motionsim.logbook``), as a callable (flight, verdict) -> entry
    with ``.listing(limit)`` and ``.best(limit)``; (None, None) when it is not installed."""
    try:
        lb = importlib.import_module("motionsim.logbook")
    except ModuleNotFoundError:
        return None, None
    if not (hasattr(lb, "add_flight") and hasattr(lb, "flights")):
        return None, None

    def record(flight, verdict):
        rec = flight.adapter.record() or {"format": "web", "start": flight.start}
        fid = lb.add_flight(verdict, rec, mode="autopilot" if flight.autopilot else "manual", pilot="web")
        return {"id": fid}

    record.listing = lambda limit=20: lb.flights(limit=limit)
    record.best = lambda limit=10: lb.flights(limit=limit, best=True)
    return record, lb


def grid_points(p, base, req):
    """(point, params) for every point of the grid, all validated before anything runs."""
    points = runner.study_points(req.grid, set(base))
    checked = []
    for pt in points:
        try:
            vals = p.params_model.model_validate({**base, **pt}).model_dump()
            prm = runner.make_params(p, vals)
            runner.check_size(p, prm, req.dt)
        except InputError:
            raise
        except Exception as exc:  # pydantic ValidationError: name the grid field
            errs = getattr(exc, "errors", lambda: [])()
            fld = ".".join(str(x) for x in errs[0]["loc"]) if errs else "grid"
            raise InputError(f"grid.{fld}", pt.get(fld), errs[0]["msg"] if errs else str(exc)) from None
        checked.append((pt, prm))
    return checked


def variant_points(p, base, req):
    """The suspension's compare: vehicle classes of the seed's table x heavy duty x load, over one road,
    built by the model's own ``ride.variants`` and run at one common step (sample by sample)."""
    try:
        ride = importlib.import_module(p.module.__name__.rsplit(".", 1)[0] + ".studies")
    except ModuleNotFoundError:
        raise InputError("mode", req.mode, "grid (variants needs the suspension's ride module)") from None
    allowed = {"vehicle", "heavy_duty", "load"}
    for k in req.grid:
        if k not in allowed:
            raise InputError(f"grid.{k}", k, "vehicle, heavy_duty or load for a comparison of variants")
    names = req.grid.get("vehicle") or ["base", *ride.vehicles()]
    hds = req.grid.get("heavy_duty") or [False]
    loads = req.grid.get("load") or [0.0]
    if len(names) * len(hds) * len(loads) > runner.MAX_STUDY_RUNS:
        raise InputError("grid", len(names) * len(hds) * len(loads), f"at most {runner.MAX_STUDY_RUNS} runs in one study")
    base_prm = runner.make_params(p, base)
    checked = []
    for nm in names:
        for hd in hds:
            if not isinstance(hd, bool):
                raise InputError("grid.heavy_duty", hd, "true or false")
            vs = ride.variants(base_prm, [str(nm)], heavy_duty=hd)
            prm = vs[-1].params
            for load in loads:
                if isinstance(load, bool) or not isinstance(load, (int, float)) or not 0 <= load <= 10_000:
                    raise InputError("grid.load", load, "a load in [0, 10000] kg")
                q = prm.replace(load=float(load)) if load else prm
                runner.check_size(p, q, req.dt)
                checked.append(({"vehicle": nm, "heavy_duty": hd, "load": load,
                                 "label": vs[-1].label + (f" +{load:g} kg" if load else "")}, q))
    dt = None
    if req.dt is None and hasattr(ride, "common_step"):
        dt = ride.common_step([q for _, q in checked], req.method or "rk4")
    return checked, dt


def _warm_lander(hub):
    try:
        flight = hub.new_flight({"type": "start"})
        flight.adapter.step()
        flight.frame()
    except Exception:  # noqa: BLE001  (a warm-up only: a real start reports its own errors)
        pass


def create_app(lander_module=None, logbook="default", include_reference=True, lander_time_scale: float = 1.0) -> FastAPI:
    """Build the web app.

    lander_module: the module giving ``LanderSession`` (default ``motionsim.models.lander`` if it exists;
    tests may pass a stand-in).  logbook: "default" (the lander's SQLite logbook if present), None,
    or a callable ``(flight, verdict) -> entry`` with ``.listing()`` and ``.best()``.
    lander_time_scale: simulated seconds per wall second of the real-time lander (1 in play; tests fly faster).
    """
    progs = discover(include_reference=include_reference)
    lm = progs["lander"].module
    if lander_module is None and lm is not None and (hasattr(lm, "LanderSession") or hasattr(lm, "make_scenario")):
        lander_module = lm
    if logbook == "default":
        logbook, _ = default_logbook(lander_module)
    @contextlib.asynccontextmanager
    async def lifespan(app):
        hub = app.state.hub
        if hub is not None:
            # compile (or load from numba's cache) the lander's step now, not when the first player starts:
            # on a fresh install that is a few seconds the player would otherwise wait
            threading.Thread(target=_warm_lander, args=(hub,), name="motionsim-warm-lander", daemon=True).start()
        yield
        app.state.jobs.shutdown()

    # docs_url/redoc_url off: FastAPI's Swagger and ReDoc pages load their scripts from a CDN, and
    # the app must work offline; the schema itself is at /openapi.json.
    app = FastAPI(title="motionsim", lifespan=lifespan, version=__version__, docs_url=None, redoc_url=None,
                  description="Simulation of motion after the BYTE series (1977-78): the same parameters and "
                              "summaries as the CLI's --json. Every request is validated: unknown fields are refused.")
    app.add_middleware(BodySizeLimit, limit=MAX_BODY_BYTES)
    app.state.programs = progs
    app.state.jobs = Jobs()
    app.state.hub = LanderHub(lander_module, logbook=logbook, time_scale=lander_time_scale) if lander_module is not None else None
    app.state.preview_cache = {}
    app.state.preview_lock = threading.Lock()

    @app.exception_handler(InputError)
    async def _input_error(request: Request, exc: InputError):
        return _input_error_response(exc)

    @app.exception_handler(SimulationError)
    async def _sim_error(request: Request, exc: SimulationError):
        return _field_error("simulation", str(exc), ("body",))

    @app.exception_handler(RequestValidationError)
    async def _validation(request: Request, exc: RequestValidationError):
        errs = []
        for e in exc.errors():
            e = {k: v for k, v in e.items() if k in ("type", "loc", "msg", "input")}
            e["loc"] = list(e.get("loc", ()))
            names = [str(p) for p in e["loc"] if p not in ("body", "params")]
            e["field"] = ".".join(names)
            e["msg"] = f"{e['field'] or 'body'}: {e['msg']}"
            inp = e.get("input")
            if not isinstance(inp, (int, float, str, bool, type(None))):
                e.pop("input", None)
            elif isinstance(inp, float) and not math.isfinite(inp):
                e["input"] = str(inp)
            errs.append(e)
        return JSONResponse(status_code=422, content={"detail": errs})

    # ---------------------------------------------------------------- pages and static files
    js = plotly_js()

    @app.get("/static/plotly.min.js", include_in_schema=False)
    def _plotly():
        if js is None:
            return PlainTextResponse("// plotly is not installed: pip install plotly\n", media_type="text/javascript")
        return FileResponse(js, media_type="text/javascript")

    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    def page(name):
        def handler():
            return HTMLResponse((STATIC / name).read_text(encoding="utf-8"))
        return handler

    for route, name in PAGES.items():
        app.add_api_route(route, page(name), methods=["GET"], include_in_schema=False, response_class=HTMLResponse)

    @app.get("/favicon.ico", include_in_schema=False)
    def _favicon():
        return Response(status_code=204)

    # ---------------------------------------------------------------- API
    @app.get("/api/programs", tags=["programs"], summary="The programs, their parameters and availability")
    def programs():
        out = []
        for p in progs.values():
            out.append({"name": p.name, "title": p.title, "blurb": p.blurb, "available": p.available,
                        "page": "/evel" if p.name == "jump" else f"/{p.name}",
                        "realtime": p.name == "lander",
                        "params": p.describe(), "presets": p.presets,
                        "study": p.name in SIM_PROGRAMS, "study_preset": study_preset(p),
                        "variant_of": p.variant_of})
        return {"version": __version__, "programs": out,
                "lander_session": app.state.hub is not None,
                "limits": {"max_steps": runner.MAX_STEPS, "max_points": runner.MAX_POINTS,
                           "max_study_runs": runner.MAX_STUDY_RUNS, "max_body_bytes": MAX_BODY_BYTES}}

    def add_program_routes(p):
        Req = p.request_model

        def do_run(req):
            params = runner.make_params(p, req.params.model_dump(exclude_unset=False))
            return runner.run(p, params, method=req.method, dt=req.dt)

        # the payloads are JSON-safe already (runner.jsonable): returned as JSONResponse, FastAPI does not
        # walk them again (its jsonable_encoder took a fifth of the server's time under load)
        def run_endpoint(req: Req):  # type: ignore[valid-type]
            return JSONResponse(runner.run_payload(p, do_run(req)))

        def csv_endpoint(req: Req):  # type: ignore[valid-type]
            res = do_run(req)
            return Response(runner.to_csv(res), media_type="text/csv",
                            headers={"Content-Disposition": f'attachment; filename="{p.name}.csv"'})

        def summary_endpoint(req: Req):  # type: ignore[valid-type]
            return JSONResponse(runner.summary_of(do_run(req)))

        def params_endpoint():
            return {"program": p.name, "params": p.describe(), "presets": p.presets,
                    "schema": p.params_model.model_json_schema()}

        def study_endpoint(req: StudyRequest):
            base = p.params_model.model_validate(req.params).model_dump()
            if req.mode == "variants":
                checked, dt_common = variant_points(p, base, req)
            else:
                checked, dt_common = grid_points(p, base, req), None
            dt = req.dt if req.dt is not None else dt_common
            metrics = list(req.metrics)
            rao = getattr(p.module, "rao", None)
            if req.mode == "rao" and (rao is None or "period_s" not in req.grid):
                raise InputError("mode", req.mode, "grid (rao needs a model with a response curve and period_s in the grid)")

            def point(pt, prm):
                if req.mode == "rao":
                    r = rao(prm, [prm.period_s], method=req.method, dt=dt)
                    return runner.jsonable({k: (v[0] if hasattr(v, "__len__") and not isinstance(v, str) else v) for k, v in r.items()})
                return runner.summary_of(runner.run(p, prm, method=req.method, dt=dt))

            def work(job):
                for pt, prm in checked:
                    if job["cancel"]:
                        return
                    try:
                        s = point(pt, prm)
                        row = {"point": pt, "summary": {k: s.get(k) for k in metrics} if metrics else s}
                    except (InputError, SimulationError) as exc:
                        row = {"point": pt, "error": str(exc)}
                    job["rows"].append(row)
                    job["done"] += 1

            try:
                jid = app.state.jobs.submit(len(checked), work)
            except Busy:
                return JSONResponse(status_code=429, content={"detail": [{"type": "busy", "loc": ["body"], "field": "",
                                                                          "msg": "two studies are running: try again soon"}]})
            return JSONResponse(status_code=202, content={"job": jid, "total": len(checked), "status": f"/api/jobs/{jid}"})

        def preview_endpoint():
            with app.state.preview_lock:
                if p.name not in app.state.preview_cache:
                    res = runner.run(p, p.params_cls())
                    app.state.preview_cache[p.name] = runner.run_payload(p, res, limit=300)
            return app.state.preview_cache[p.name]

        tag = [p.name]
        app.add_api_route(f"/api/{p.name}/params", params_endpoint, methods=["GET"], tags=tag,
                          summary=f"{p.title}: parameters (unit, range, help) and presets")
        app.add_api_route(f"/api/{p.name}/run", run_endpoint, methods=["POST"], tags=tag,
                          summary=f"{p.title}: run; the summary equals the CLI's --json, plus the trajectory")
        app.add_api_route(f"/api/{p.name}/summary", summary_endpoint, methods=["POST"], tags=tag,
                          summary=f"{p.title}: run; exactly the CLI's --json summary")
        app.add_api_route(f"/api/{p.name}/csv", csv_endpoint, methods=["POST"], tags=tag,
                          summary=f"{p.title}: run; the trajectory as CSV", response_class=Response)
        app.add_api_route(f"/api/{p.name}/preview", preview_endpoint, methods=["GET"], tags=tag,
                          summary=f"{p.title}: the default run, small (for the home page)")
        if p.name in SIM_PROGRAMS or p.name == "reference":
            app.add_api_route(f"/api/{p.name}/study", study_endpoint, methods=["POST"], tags=tag, status_code=202,
                              summary=f"{p.title}: a grid of runs in the background (poll /api/jobs/{{id}})")

    for p in progs.values():
        if p.available:
            add_program_routes(p)

    @app.get("/api/jobs/{job_id}", tags=["studies"], summary="Progress and rows of a study")
    def job(job_id: str):
        j = app.state.jobs.get(job_id) if len(job_id) == 32 else None
        if j is None:
            return JSONResponse(status_code=404, content={"detail": [{"type": "not_found", "loc": ["path", "job_id"],
                                                                      "field": "job_id", "msg": "no such study"}]})
        return {k: j[k] for k in ("id", "state", "done", "total", "rows", "error")}

    @app.delete("/api/jobs/{job_id}", tags=["studies"], summary="Cancel a study")
    def cancel(job_id: str):
        j = app.state.jobs.get(job_id)
        if j is None:
            return JSONResponse(status_code=404, content={"detail": [{"type": "not_found", "loc": ["path", "job_id"],
                                                                      "field": "job_id", "msg": "no such study"}]})
        j["cancel"] = True
        return {"id": job_id, "state": "cancelling"}

    @app.get("/api/lander/options", tags=["lander"], summary="Scenarios, bodies and difficulties for a flight")
    def lander_options():
        hub = app.state.hub
        if hub is None:
            return {"available": False, "scenarios": [], "bodies": [], "difficulties": []}
        return {"available": True, **LanderAdapter.options(hub.module)}

    @app.get("/api/lander/preview", tags=["lander"], summary="An autopilot flight, stepped at full speed (for the home page)")
    def lander_preview():
        hub = app.state.hub
        if hub is None:
            return JSONResponse(status_code=404, content={"detail": [{"type": "not_found", "loc": ["path"], "field": "lander",
                                                                      "msg": "the lander model is not installed yet"}]})
        with app.state.preview_lock:
            if "lander" not in app.state.preview_cache:
                flight = hub.new_flight({"autopilot": True, "seed": 7})
                flight.run_unpaced()
                from .lander_session import _safe

                app.state.preview_cache["lander"] = {"history": _safe(flight.history), "verdict": _safe(flight.adapter.verdict())}
        return app.state.preview_cache["lander"]

    @app.get("/api/lander/logbook", tags=["lander"], summary="Recent flights and best scores")
    def lander_logbook(limit: int = 20):
        if not 1 <= limit <= 200:
            raise InputError("limit", limit, "an integer in [1, 200]")
        hub = app.state.hub
        lb = hub.logbook if hub is not None else None
        if lb is None or not hasattr(lb, "listing"):
            return {"available": False, "flights": [], "best": []}
        from .lander_session import _safe

        return {"available": True, "flights": _safe(lb.listing(limit)), "best": _safe(lb.best(min(limit, 20)))}

    @app.websocket("/ws/lander")
    async def lander_socket(ws: WebSocket):
        hub = app.state.hub
        if hub is None:
            await ws.accept()
            await ws.send_json({"type": "error", "field": "lander", "msg": "the lander model is not installed yet"})
            await ws.close(code=1011)
            return
        await serve_socket(ws, hub)

    return app
