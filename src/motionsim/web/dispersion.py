"""The rocket's dispersion study on the web: ``POST /api/rocket/dispersion`` and its page
``/rocket/dispersion``.

The request holds the rocket's parameters (as a run's), the number of flights, the seed and the
spreads (the CLI's ``motionsim rocket dispersion``, models/rocket/dispersion.py).  The answer holds
the range safety officer's figures, the landing points and the 1- and 2-sigma ellipses as curves:
the page draws what it is sent.
"""

from __future__ import annotations

from pathlib import Path

from fastapi import Request
from fastapi.responses import HTMLResponse, JSONResponse
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from ..core.errors import InputError
from ..models.rocket.dispersion import SIGMAS, SPREADS, dispersion
from . import runner

API = "/api/rocket/dispersion"
PAGE = "/rocket/dispersion"
#: the pages this module adds, by program: /api/programs lists them, the program's page links them
PAGES = {"rocket": [{"href": PAGE, "label": "landing dispersion"}]}
#: the most flights one request flies (the CLI has no such bound)
MAX_SAMPLES = 2000
#: the request's own fields (an error naming another is the rocket's parameter, or a spread)
TOP = ("samples", "seed", "method", "dt", "dispersion")


class DispersionRequest(BaseModel):
    """A dispersion study: the rocket's parameters, the flights, the seed and the spreads (SPREADS)."""

    model_config = ConfigDict(extra="forbid")
    params: dict = Field(default_factory=dict, description="the rocket's parameters, as a run's (SI units)")
    samples: int = Field(200, description=f"number of flights, 2-{MAX_SAMPLES}")
    seed: int = Field(1, ge=0, description="random seed (the same seed, the same flights)")
    spreads: dict[str, float] = Field(default_factory=dict, description="standard deviations: " + ", ".join(
        f"{k} ({v[2] or 'fraction'}, default {v[0]:g})" for k, v in SPREADS.items()))
    method: str = "seed-pc2"
    dt: float = Field(0.01, gt=0.0, le=0.1)


def study(w, req: DispersionRequest) -> dict:
    """The study's answer: its figures, the landing points and the ellipses' curves."""
    if not 2 <= req.samples <= MAX_SAMPLES:
        raise InputError("samples", req.samples, f"an integer in [2, {MAX_SAMPLES}]")
    try:
        values = w.params_model.model_validate(req.params).model_dump()
    except ValidationError as exc:
        e = exc.errors()[0]
        fld = ".".join(str(x) for x in e["loc"])
        raise InputError(fld, e.get("input"), e["msg"]) from None
    base = runner.make_params(w.program, values)
    d = dispersion(base, samples=req.samples, seed=req.seed, method=req.method, dt=req.dt, **req.spreads)
    return runner.jsonable({
        "summary": d.summary(), "x_m": d.points[:, 0], "y_m": d.points[:, 1], "mean": d.mean,
        "ellipses": [{"sigma": k, "x_m": d.outline(k)[:, 0], "y_m": d.outline(k)[:, 1]} for k in SIGMAS],
        "frame": "x along the mean wind (+ upwind: the wind blows toward -x), y across it; the pad at (0, 0)"})


def add_dispersion_routes(app):
    async def endpoint(req: DispersionRequest, request: Request):
        # (in the app's run pool, as a run: its workers, its time limit, cancelled if the client leaves)
        try:
            return JSONResponse(await app.state.runs.run(request, lambda: study(app.state.programs["rocket"], req)))
        except InputError as exc:
            spread = exc.field in SPREADS or exc.field in req.spreads
            where = ["body", "spreads"] if spread else ["body"] if exc.field in TOP else ["body", "params"]
            field = ".".join(where[1:] + [exc.field])
            return JSONResponse(status_code=422, content={"detail": [
                {"type": "value_error", "loc": where + [exc.field], "msg": str(exc), "field": field}]})

    def page():
        return HTMLResponse((Path(__file__).with_name("static") / "dispersion.html").read_text(encoding="utf-8"))

    app.add_api_route(API, endpoint, methods=["POST"], tags=["rocket"],
                      summary="Rocket: where it lands, a Monte Carlo of flights with its 1- and 2-sigma ellipses")
    app.add_api_route(PAGE, page, methods=["GET"], include_in_schema=False, response_class=HTMLResponse)
