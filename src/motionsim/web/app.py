"""The FastAPI app: pages, the JSON API under /api and the lander's WebSocket.

Every program is served the same way, through its contract (:class:`motionsim.core.program.Program`):
its page, its parameters and presets, its runs and its studies (the plain grid, or a mode it offers).
"""

import collections
import contextlib
import json
import math
import threading
from pathlib import Path

from fastapi import FastAPI, Request, WebSocket
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, HTMLResponse, JSONResponse, PlainTextResponse, Response
from fastapi.staticfiles import StaticFiles
from pydantic import ValidationError

from .. import __version__
from .. import programs as registry
from .. import logbook as flight_log
from ..core import firstrun, labels
from ..core.errors import InputError, SimulationError
from . import designs, previews, runner
from .dispersion import PAGES as DISPERSION_PAGES, add_dispersion_routes
from .jobs import Busy, ClientGone, Jobs, RunPool
from .lander_session import LanderAdapter, LanderHub, _safe, figure_labels, serve_socket
from .limits import MAX_BODY_BYTES, MAX_WORK, RUN_SECONDS, BodySizeLimit, HostCheck
from .programs import study_request_model, web_programs

STATIC = Path(__file__).with_name("static")


def pages(progs) -> dict:
    """URL path -> html page: the home page, each program's page and the study page of each program
    that is not real-time."""
    out = {"/": "index.html"}
    for w in progs.values():
        out[w.program.page_url()] = w.program.page
        if w.program.session is None:
            out[f"/study/{w.name}"] = "study.html"
    return out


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
    elif field == "filename":
        prefix = ("query",)
    return _field_error(field, str(exc), prefix)


def default_logbook():
    """The lander's SQLite logbook (``motionsim.logbook``), as a callable (flight, verdict) -> entry
    with ``.listing(limit)`` and ``.best(limit)``."""

    def record(flight, verdict):
        rec = flight.adapter.record() or {"format": "web", "start": flight.start}
        fid = flight_log.add_flight(verdict, rec, mode="autopilot" if flight.autopilot else "manual", pilot="web")
        return {"id": fid}

    record.listing = lambda limit=20: flight_log.flights(limit=limit)
    record.best = lambda limit=10: flight_log.flights(limit=limit, best=True)
    return record


def _validated(w, values, pt):
    """Params of one grid point, validated like a run; a pydantic error names the grid's field."""
    try:
        values = w.params_model.model_validate(values).model_dump()
    except ValidationError as exc:
        errs = exc.errors()
        fld = ".".join(str(x) for x in errs[0]["loc"]) if errs else "grid"
        raise InputError(f"grid.{fld}", pt.get(fld), errs[0]["msg"] if errs else str(exc)) from None
    return runner.make_params(w.program, values)


def study_runs(w, base, req):
    """(point, params) for every run of a study, all validated and size-checked before anything
    runs, and the step common to them (None: each run's own)."""
    prog = w.program
    if req.mode == "grid":
        checked = [(pt, _validated(w, {**base, **pt}, pt)) for pt in runner.study_points(req.grid, set(base))]
        mode = None
    else:
        mode = prog.study_modes.get(req.mode)
        if mode is None or any(k not in req.grid for k in mode.needs):
            offered = ", ".join(["grid", *prog.study_modes])
            needs = f"; {req.mode} needs " + ", ".join(mode.needs) + " in the grid" if mode is not None else ""
            raise InputError("mode", req.mode, f"one of {offered} for the {prog.name}{needs}")
        if mode.points is None:
            checked = [(pt, _validated(w, {**base, **pt}, pt)) for pt in runner.study_points(req.grid, set(base))]
        else:
            checked = mode.points(runner.make_params(prog, base), req.grid, runner.MAX_STUDY_RUNS)
    for _, prm in checked:
        runner.check_size(prog, prm, req.dt, req.method)
    dt = req.dt
    if dt is None and mode is not None and mode.common_dt is not None:
        dt = mode.common_dt([q for _, q in checked], req.method or prog.default_method)
    return checked, dt, mode


def _warm(hub, models):
    """Start the background build of the models not in the cache, then load (or, while that build
    runs, interpret) the lander's step before the first player starts."""
    if firstrun.mode() != "compile":
        firstrun.start_builds(models)
    try:
        flight = hub.new_flight({"type": "start"})
        flight.adapter.step()
        flight.frame()
    except Exception:  # noqa: BLE001  (a warm-up only: a real start reports its own errors)
        pass


def create_app(logbook="default", lander_time_scale: float = 1.0, hosts=(), run_seconds: float = RUN_SECONDS,
               ) -> FastAPI:
    """Build the web app.

    logbook: "default" (the lander's SQLite logbook), None, or a callable ``(flight, verdict) -> entry``
    with ``.listing()`` and ``.best()``.
    lander_time_scale: simulated seconds per wall second of the real-time lander (1 in play; tests fly faster).
    hosts: names the Host header may give besides the loopback ones (``motionsim serve --host``'s).
    run_seconds: the longest one run request computes before it is cancelled.
    """
    progs = web_programs()
    if logbook == "default":
        logbook = default_logbook()

    @contextlib.asynccontextmanager
    async def lifespan(app):
        # compile (or load from numba's cache) the lander's step now, not when the first player starts:
        # on a fresh install that is a few seconds the player would otherwise wait
        # and every model's compiled code, first, in one background process (none of it is in the cache
        # on a fresh install: each page's first run is interpreted meanwhile, core/firstrun.py)
        models = [w.program.model for w in progs.values()]
        threading.Thread(target=_warm, args=(app.state.hub, models), name="motionsim-warm", daemon=True).start()
        yield
        app.state.jobs.shutdown()
        app.state.runs.shutdown()

    # docs_url/redoc_url off: FastAPI's Swagger and ReDoc pages load their scripts from a CDN, and
    # the app must work offline; the schema itself is at /openapi.json.
    app = FastAPI(title="motionsim", lifespan=lifespan, version=__version__, docs_url=None, redoc_url=None,
                  description="Simulation of motion after the BYTE series (1977-78): the same parameters and "
                              "summaries as the CLI's --json. Every request is validated: unknown fields are refused.")
    app.add_middleware(BodySizeLimit, limit=MAX_BODY_BYTES, paths={designs.DESIGN_PATH: designs.MAX_DESIGN_BYTES})
    app.add_middleware(HostCheck, hosts=tuple(hosts))   # (added last: it runs first)
    app.state.programs = progs
    app.state.jobs = Jobs()
    app.state.runs = RunPool(seconds=run_seconds)
    # web/lander_session.py flies the lander model's own session (its scenarios, bodies and autopilot)
    app.state.hub = LanderHub(registry.get("lander"), logbook=logbook, time_scale=lander_time_scale)
    app.state.preview_cache = {}
    # one lock a program: the home page's previews are computed side by side (a cold cache interprets
    # each first run while its compiled code builds: core/firstrun.py)
    app.state.preview_locks = collections.defaultdict(threading.Lock)
    add_error_handlers(app)
    add_pages(app, progs)
    add_programs_route(app, progs)
    add_status_route(app, progs)
    study_request = study_request_model(w.program for w in progs.values())
    for w in progs.values():
        add_program_routes(app, w, study_request)
    add_job_routes(app)
    add_lander_routes(app)
    designs.add_design_routes(app)
    add_dispersion_routes(app)
    return app


def add_error_handlers(app):
    """Every refusal is a 422 naming the field (the request's spelling)."""

    @app.exception_handler(InputError)
    async def _input_error(request: Request, exc: InputError):
        return _input_error_response(exc)

    @app.exception_handler(SimulationError)
    async def _sim_error(request: Request, exc: SimulationError):
        return _field_error("simulation", str(exc), ("body",))

    @app.exception_handler(Busy)
    async def _busy(request: Request, exc: Busy):
        return JSONResponse(status_code=503, headers={"Retry-After": "5"}, content={"detail": [{
            "type": "busy", "loc": ["body"], "field": "", "msg": "the server is computing as many runs as it takes "
                                                                   "at once: try again in a few seconds"}]})

    @app.exception_handler(ClientGone)
    async def _gone(request: Request, exc: ClientGone):   # (nobody reads it: the client has left)
        return Response(status_code=499)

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


def add_pages(app, progs):
    """The html pages and the static files (plotly from the installed package)."""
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

    for route, name in pages(progs).items():
        app.add_api_route(route, page(name), methods=["GET"], include_in_schema=False, response_class=HTMLResponse)

    @app.get("/favicon.ico", include_in_schema=False)
    def _favicon():
        return Response(status_code=204)


def _study_names(study) -> list:
    """The names a study page shows before its first run: its parameters, pseudo-parameters, figures."""
    if not study:
        return []
    names = [study.get("p1"), study.get("p2"), study.get("metric"), *study.get("pseudo", ()), *study.get("metrics", ())]
    return [n for n in names if n]


def _once(build):
    """A GET handler answering ``build()``'s JSON, made at the first request and kept: the programs'
    descriptions do not change while the server runs, and making them costs tens of milliseconds
    of the interpreter (many clients asking at once would otherwise queue behind each other)."""
    kept = []

    async def handler():   # (on the event loop: no thread to hand it to, once made)
        if not kept:
            kept.append(json.dumps(runner.jsonable(build()), allow_nan=False, separators=(",", ":")).encode())
        return Response(kept[0], media_type="application/json")
    return handler


def add_programs_route(app, progs):
    def programs():
        out = []
        for w in progs.values():
            p = w.program
            out.append({"name": p.name, "title": p.title, "blurb": p.blurb, "available": True,
                        "page": p.page_url(), "realtime": p.session is not None,
                        "params": w.describe(), "presets": w.presets,
                        "study": p.study is not None, "study_preset": p.study,
                        "pages": DISPERSION_PAGES.get(p.name, []),
                        "variant_of": p.variant_of, "terms": p.glossary(), "labels": w.words(_study_names(p.study))})
        return {"version": __version__, "programs": out,
                "lander_session": True,
                "limits": {"max_steps": runner.MAX_STEPS, "max_work": MAX_WORK, "max_points": runner.MAX_POINTS,
                           "max_study_runs": runner.MAX_STUDY_RUNS, "max_body_bytes": MAX_BODY_BYTES}}

    app.add_api_route("/api/programs", _once(programs), methods=["GET"], tags=["programs"],
                      summary="The programs, their parameters and availability")


def add_status_route(app, progs):
    """GET /api/status: each program's compiled model, ready or building in the background (its runs
    meanwhile interpreted, slower): what the pages show while a fresh install compiles."""

    @app.get("/api/status", tags=["programs"], summary="Whether each program's compiled model is ready or building")
    def status():
        out = {w.name: {"page": w.program.page_url(), **firstrun.build_status(w.program.model)} for w in progs.values()}
        return {"building": any(s["state"] in ("compiling", "queued") for s in out.values()), "programs": out}


def add_program_routes(app, w, study_request):
    """A program's routes: params, run, summary, csv, preview, and (not real-time) study."""
    p, Req = w.program, w.request_model
    extras = designs.RUN_EXTRAS.get(p.name)   # what a program's run adds (a rocket design's side view, Cd)

    def do_run(req):
        params = runner.make_params(p, req.params.model_dump(exclude_unset=False))
        return params, runner.run(p, params, method=req.method, dt=req.dt)

    # the payloads are JSON-safe already (runner.jsonable): returned as JSONResponse, FastAPI does not
    # walk them again (its jsonable_encoder took a fifth of the server's time under load).
    # Each run is computed in the app's run pool (web/jobs.py: off the event loop, bounded, timed,
    # cancelled if its client leaves), the payload made there too.
    def run_payload(req):
        params, res = do_run(req)
        payload = runner.run_payload(p, res)
        if extras is not None:
            payload.update(extras(params, res))
        return payload

    def csv_text(req):
        return runner.to_csv(do_run(req)[1])

    async def run_endpoint(req: Req, request: Request):  # type: ignore[valid-type]
        return JSONResponse(await app.state.runs.run(request, lambda: run_payload(req)))

    async def csv_endpoint(req: Req, request: Request):  # type: ignore[valid-type]
        return Response(await app.state.runs.run(request, lambda: csv_text(req)), media_type="text/csv",
                        headers={"Content-Disposition": f'attachment; filename="{p.name}.csv"'})

    async def summary_endpoint(req: Req, request: Request):  # type: ignore[valid-type]
        return JSONResponse(await app.state.runs.run(request, lambda: runner.summary_of(do_run(req)[1])))

    def params_endpoint():
        return {"program": p.name, "params": w.describe(), "presets": w.presets,
                "schema": w.params_model.model_json_schema()}

    def study_endpoint(req: study_request):  # type: ignore[valid-type]
        return submit_study(app, w, req)

    def preview_endpoint():
        with app.state.preview_locks[p.name]:
            if p.name not in app.state.preview_cache:
                app.state.preview_cache[p.name] = previews.stored(p.name) or previews.compute(p)
        return app.state.preview_cache[p.name]

    tag = [p.name]
    app.add_api_route(f"/api/{p.name}/params", _once(params_endpoint), methods=["GET"], tags=tag,
                      summary=f"{p.title}: parameters (unit, range, help) and presets")
    app.add_api_route(f"/api/{p.name}/run", run_endpoint, methods=["POST"], tags=tag,
                      summary=f"{p.title}: run; the summary equals the CLI's --json, plus the trajectory")
    app.add_api_route(f"/api/{p.name}/summary", summary_endpoint, methods=["POST"], tags=tag,
                      summary=f"{p.title}: run; exactly the CLI's --json summary")
    app.add_api_route(f"/api/{p.name}/csv", csv_endpoint, methods=["POST"], tags=tag,
                      summary=f"{p.title}: run; the trajectory as CSV", response_class=Response)
    app.add_api_route(f"/api/{p.name}/preview", preview_endpoint, methods=["GET"], tags=tag,
                      summary=f"{p.title}: the default run, small (for the home page)")
    if p.session is None:
        app.add_api_route(f"/api/{p.name}/study", study_endpoint, methods=["POST"], tags=tag, status_code=202,
                          summary=f"{p.title}: a grid of runs in the background (poll /api/jobs/{{id}})")


def submit_study(app, w, req):
    """Check every run of a study, then run them in the background; 202 with the job's address."""
    p = w.program
    try:
        base = w.params_model.model_validate(req.params).model_dump()
    except ValidationError as exc:  # the study's base parameters: a 422 naming the field, as for a run
        e = exc.errors()[0]
        fld = ".".join(str(x) for x in e["loc"])
        raise InputError(f"params.{fld}", e.get("input"), e["msg"]) from None
    checked, dt, mode = study_runs(w, base, req)
    metrics = list(req.metrics)
    ran = describe_study(p, mode, [q for _, q in checked], req.method, dt)

    def point(prm):
        if mode is not None and mode.figures is not None:
            return runner.jsonable(mode.figures(prm, method=req.method, dt=dt))
        return runner.summary_of(runner.run(p, prm, method=req.method, dt=dt))

    def work(job):
        for pt, prm in checked:
            if job["cancel"]:
                return
            try:
                s = point(prm)
                row = {"point": pt, "summary": {k: s.get(k) for k in metrics} if metrics else s}
            except (InputError, SimulationError) as exc:
                row = {"point": pt, "error": str(exc)}
            job["rows"].append(row)
            job["done"] += 1

    try:
        jid = app.state.jobs.submit(len(checked), work, ran=ran, program=w)
    except Busy:
        return JSONResponse(status_code=429, content={"detail": [{"type": "busy", "loc": ["body"], "field": "",
                                                                  "msg": "two studies are running: try again soon"}]})
    return JSONResponse(status_code=202, content={"job": jid, "total": len(checked), "status": f"/api/jobs/{jid}",
                                                  "ran": ran})


def describe_study(prog, mode, prms, method, dt) -> str:
    """One line saying what a study runs: the mode's own words (those its CLI command prints), else a
    count of the runs, their method and their step."""
    if mode is not None and mode.describe is not None:
        return mode.describe(prms, method, dt)
    step = dt if dt is not None else prog.default_dt
    return (f"{len(prms)} runs of the {prog.title.lower()}; {method or prog.default_method}, "
            + (f"dt {step:g} s" if step is not None else "each run's own step (chosen from its stiffest mode)"))


def add_job_routes(app):
    @app.get("/api/jobs/{job_id}", tags=["studies"], summary="Progress and rows of a study")
    def job(job_id: str):
        j = app.state.jobs.get(job_id) if len(job_id) == 32 else None
        if j is None:
            return JSONResponse(status_code=404, content={"detail": [{"type": "not_found", "loc": ["path", "job_id"],
                                                                      "field": "job_id", "msg": "no such study"}]})
        out = {k: j.get(k) for k in ("id", "state", "done", "total", "rows", "error", "ran")}
        keys = {k for r in j.get("rows") or () for part in ("point", "summary") for k in (r.get(part) or {})}
        w = j.get("program")
        out["labels"] = w.words(sorted(keys)) if w is not None else {k: labels.figure_label(k) for k in keys}
        return out

    @app.delete("/api/jobs/{job_id}", tags=["studies"], summary="Cancel a study")
    def cancel(job_id: str):
        j = app.state.jobs.get(job_id)
        if j is None:
            return JSONResponse(status_code=404, content={"detail": [{"type": "not_found", "loc": ["path", "job_id"],
                                                                      "field": "job_id", "msg": "no such study"}]})
        j["cancel"] = True
        return {"id": job_id, "state": "cancelling"}


def add_lander_routes(app):
    """The real-time lander: its options, a preview flight, the logbook and the flight socket."""

    @app.get("/api/lander/options", tags=["lander"], summary="Scenarios, bodies and difficulties for a flight")
    def lander_options():
        return {"available": True, **LanderAdapter.options(app.state.hub.session_cls), "keys": app.state.hub.keys}

    @app.get("/api/lander/preview", tags=["lander"], summary="An autopilot flight, stepped at full speed (for the home page)")
    def lander_preview():
        with app.state.preview_locks["lander"]:
            if "lander" not in app.state.preview_cache:
                app.state.preview_cache["lander"] = previews.stored("lander") or previews.compute(
                    registry.get("lander"), app.state.hub)
        return app.state.preview_cache["lander"]

    @app.get("/api/lander/logbook", tags=["lander"], summary="Recent flights and best scores")
    def lander_logbook(limit: int = 20):
        if not 1 <= limit <= 200:
            raise InputError("limit", limit, "an integer in [1, 200]")
        lb = app.state.hub.logbook
        if lb is None:
            return {"available": False, "flights": [], "best": []}
        flights, best = lb.listing(limit), lb.best(min(limit, 20))
        return {"available": True, "flights": _safe(flights), "best": _safe(best), "labels": figure_labels(*flights, *best)}

    @app.websocket("/ws/lander")
    async def lander_socket(ws: WebSocket):
        await serve_socket(ws, app.state.hub)
