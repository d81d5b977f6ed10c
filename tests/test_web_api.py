"""The web app's JSON API and lander socket, in-process (fastapi TestClient)."""

import json
import math
from pathlib import Path

import pytest

pytest.importorskip("fastapi")
from fastapi.testclient import TestClient  # noqa: E402

from motionsim import programs  # noqa: E402
from motionsim.web import create_app  # noqa: E402
from motionsim.web.programs import MAX_STUDY_RUNS  # noqa: E402


@pytest.fixture(scope="module", autouse=True)
def logbook_home(tmp_path_factory):
    """The lander's logbook goes to a temporary MOTIONSIM_HOME, never the user's."""
    import os

    old = os.environ.get("MOTIONSIM_HOME")
    home = tmp_path_factory.mktemp("home")
    os.environ["MOTIONSIM_HOME"] = str(home)
    yield home
    if old is None:
        os.environ.pop("MOTIONSIM_HOME", None)
    else:
        os.environ["MOTIONSIM_HOME"] = old


@pytest.fixture(scope="module")
def client(logbook_home):
    with TestClient(create_app()) as c:
        yield c


@pytest.fixture(scope="module")
def fast_lander_client():
    """The real lander, flown 50 times faster than the wall clock (the socket's pacing unchanged)."""
    with TestClient(create_app(logbook=None, lander_time_scale=50.0)) as c:
        yield c


def available(client):
    return [p["name"] for p in client.get("/api/programs").json()["programs"] if p["available"]]


def detail_fields(r):
    return [d.get("field") for d in r.json()["detail"]]


# ---------------------------------------------------------------- pages and static files
@pytest.mark.parametrize("path", ["/", "/lander", "/evel", "/suspension", "/rocket", "/boat", "/study/rocket",
                                  "/study/suspension", "/study/boat", "/reference"])
def test_pages_are_served(client, path):
    r = client.get(path)
    assert r.status_code == 200
    assert "<!doctype html>" in r.text.lower()
    for src in [s.split('"')[0] for s in r.text.split('src="')[1:]]:
        assert client.get(src).status_code == 200, src


def test_plotly_comes_from_the_installed_package(client):
    from plotly.offline import get_plotlyjs_version

    r = client.get("/static/plotly.min.js")
    assert r.status_code == 200
    assert r.headers["content-type"].startswith("text/javascript")
    assert len(r.content) > 1_000_000
    assert f"plotly.js v{get_plotlyjs_version()}" in r.text[:400]  # the bundled plotly.js banner


def test_no_page_loads_anything_from_the_internet(client):
    for name in (Path(__file__).parents[1] / "src/motionsim/web/static").iterdir():
        if name.suffix in (".html", ".js", ".css"):
            text = name.read_text()
            assert "http://" not in text and "https://" not in text, name


# ---------------------------------------------------------------- programs and parameters
def test_programs_lists_the_five_and_their_parameters(client):
    data = client.get("/api/programs").json()
    names = [p["name"] for p in data["programs"]]
    assert names[:5] == ["lander", "jump", "suspension", "rocket", "boat"]
    ref = next(p for p in data["programs"] if p["name"] == "reference")
    assert ref["available"]
    k = next(q for q in ref["params"] if q["name"] == "k_ps2")
    assert k["lo"] == 0 and k["unit"] == "1/s^2"


def test_status_says_which_models_are_compiled_and_which_build(client, monkeypatch, tmp_path):
    """GET /api/status: each program's model ready, compiling in the background, queued or cold; a
    background build is known by its lock file (a live process id, and "compiling" once it is at
    that model)."""
    import os

    from motionsim.core import firstrun

    monkeypatch.setattr(firstrun, "lock_of", lambda model: tmp_path / f"{model.name}.building")
    data = client.get("/api/status").json()
    assert set(data["programs"]) == set(programs.REGISTRY) and data["building"] is False
    for name, s in data["programs"].items():
        assert s["page"] == programs.get(name).page_url() and s["model"] == programs.get(name).model.name
        assert s["state"] in ("ready", "cold") and s["message"] and s["short"]
    (tmp_path / "boat.building").write_text(f"{os.getpid()} compiling\n")
    (tmp_path / "quarter_car.building").write_text(f"{os.getpid()}\n")
    data = client.get("/api/status").json()
    boat, quarter = data["programs"]["boat"], data["programs"]["quarter_car"]
    assert data["building"] is True
    assert boat["state"] == "compiling" and "compiling the boat model in the background" in boat["message"]
    assert "interpreted" in boat["message"] and quarter["state"] == "queued" and "interpreted" in quarter["message"]
    assert data["programs"]["rocket"]["state"] in ("ready", "cold")
    (tmp_path / "boat.building").write_text("999999999 compiling\n")  # (its process is gone: no build)
    (tmp_path / "quarter_car.building").unlink()
    data = client.get("/api/status").json()
    assert data["building"] is False and data["programs"]["boat"]["state"] in ("ready", "cold")


def test_params_endpoint_matches_the_dataclass(client):
    from motionsim.models.reference import ReferenceParams

    for name in available(client):
        if name == "lander":
            continue
        d = client.get(f"/api/{name}/params").json()
        assert d["schema"]["additionalProperties"] is False
    d = client.get("/api/reference/params").json()
    assert [(q["name"], q["default"], q["unit"], q["help"]) for q in d["params"]] == [tuple(x) for x in ReferenceParams.describe()]


def test_openapi_schema_describes_every_run_request(client):
    spec = client.get("/openapi.json").json()
    for name in available(client):
        if name == "lander":
            continue
        assert f"/api/{name}/run" in spec["paths"]
        body = spec["paths"][f"/api/{name}/run"]["post"]["requestBody"]["content"]["application/json"]["schema"]
        ref = body["$ref"].split("/")[-1]
        assert spec["components"]["schemas"][ref]["additionalProperties"] is False
    assert "/api/lander/options" in spec["paths"]


# ---------------------------------------------------------------- runs: the closed form, the same summary as the CLI
def test_reference_run_lands_where_the_closed_form_says(client):
    r = client.post("/api/reference/run", json={"params": {"accel_mps2": -9.8, "x0_m": 100, "ground_m": 0}, "method": "rk4", "dt": 0.01})
    assert r.status_code == 200
    d = r.json()
    ev = next(e for e in d["events"] if e["name"] == "ground")
    assert ev["t"] == pytest.approx(math.sqrt(2 * 100 / 9.8), rel=1e-9)
    assert d["summary"] == {"method": "rk4", "dt_s": 0.01}
    assert d["trajectory"]["units"]["x"] == "m"
    assert len(d["trajectory"]["t"]) == len(d["trajectory"]["columns"]["x"])


def test_trajectory_is_downsampled_but_csv_is_complete(client):
    body = {"params": {"k_ps2": 1.0, "x0_m": 1.0, "t_end_s": 100.0}, "method": "rk4", "dt": 0.01}
    d = client.post("/api/reference/run", json=body).json()
    assert d["trajectory"]["n_points"] == 10001
    assert len(d["trajectory"]["t"]) <= 4000
    r = client.post("/api/reference/csv", json=body)
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/csv")
    lines = r.text.strip().splitlines()
    assert lines[0] == "t_s,x_m,v_m/s,energy_J/kg"
    assert len(lines) == 10002
    t, x = map(float, lines[-1].split(",")[:2])
    assert x == pytest.approx(math.cos(t), abs=1e-6)


def test_rocket_summary_equals_the_cli_json(client, run_cli):
    rc, out, err = run_cli("rocket", "--motor", "Estes_C6", "--wind", "3", "--json")
    r = client.post("/api/rocket/summary", json={"params": {"motor": "Estes_C6", "wind_mps": 3}})
    assert r.status_code == 200
    from motionsim.models.rocket import RocketParams, run

    direct = run(RocketParams(motor="Estes_C6", wind_mps=3)).summary
    assert r.json()["apogee_m"] == pytest.approx(direct["apogee_m"], rel=1e-12)
    assert rc == 0, err
    cli = json.loads(out)
    for k, v in r.json().items():
        assert cli[k] == (pytest.approx(v, rel=1e-12) if isinstance(v, float) else v), k


def test_boat_run_and_rao_study(client):
    r = client.post("/api/boat/run", json={"params": {"hull": "deep-vee", "t_end_s": 10}})
    assert r.status_code == 200, r.text
    assert r.json()["summary"]["hull"] == "deep-vee"
    r = client.post("/api/boat/study", json={"params": {"t_end_s": 10}, "grid": {"period_s": [6.0]}, "mode": "rao"})
    assert r.status_code == 202, r.text
    job = wait(client, r.json()["job"])
    assert job["state"] == "done"
    assert job["rows"][0]["summary"]["heave_rao"] == pytest.approx(1.0, abs=0.1)  # long waves: the boat follows


# ---------------------------------------------------------------- bad input: 422 naming the field
@pytest.mark.parametrize("body,field", [
    ({"params": {"grond": 0}}, "grond"),                  # misspelt: refused, never run with the default
    ({"params": {"k_ps2": -1}}, "k_ps2"),                 # below the accepted range
    ({"params": {"k_ps2": "stiff"}}, "k_ps2"),            # not a number
    ({"params": {"t_end_s": 0}}, "t_end_s"),              # open lower bound
    ({"params": {}, "method": "magic"}, "method"),
    ({"params": {}, "dt": -0.1}, "dt"),
    ({"params": {}, "dt": 1e-7}, "dt"),                    # more steps than the server runs
    ({"params": {}, "speed": 3}, "speed"),                 # unknown top-level field
    ({"params": {"ground_m": 1e9, "x0_m": float("nan")}}, "x0_m"),
])
def test_bad_input_gets_422_naming_the_field(client, body, field):
    r = client.post("/api/reference/run", content=json.dumps(body).replace("NaN", "NaN"),
                    headers={"content-type": "application/json"})
    assert r.status_code == 422, r.text
    assert field in detail_fields(r)
    assert any(field in d["msg"] for d in r.json()["detail"])


def test_simulation_error_is_422_not_500(client):
    # omega dt = 0.5: inside the step Euler is allowed, growing 12 % a step until it overflows
    r = client.post("/api/reference/run", json={"params": {"k_ps2": 2.5e5, "x0_m": 1, "t_end_s": 50}, "method": "euler", "dt": 0.001})
    assert r.status_code == 422
    assert detail_fields(r) == ["simulation"]


def test_body_size_limit(client):
    r = client.post("/api/reference/run", content=b'{"params": {}, "x": "' + b"a" * 100_000 + b'"}',
                    headers={"content-type": "application/json"})
    assert r.status_code == 413


def test_not_json_is_422(client):
    r = client.post("/api/reference/run", content=b"{oops", headers={"content-type": "application/json"})
    assert r.status_code == 422


@pytest.mark.parametrize("motor", ["/etc/passwd", "../../motors/Estes_C6.eng", "Estes_C6.eng", "x:y"])
def test_no_file_path_reaches_the_filesystem(client, motor):
    r = client.post("/api/rocket/run", json={"params": {"motor": motor}})
    assert r.status_code == 422
    assert detail_fields(r) == ["motor"]


def test_boat_hull_file_refused(client):
    r = client.post("/api/boat/run", json={"params": {"hull": "/tmp/hull.csv"}})
    assert r.status_code == 422 and detail_fields(r) == ["hull"]


# ---------------------------------------------------------------- studies with progress
def wait(client, job_id, polls=2000):
    import time

    for _ in range(polls):
        j = client.get(f"/api/jobs/{job_id}").json()
        if j["state"] not in ("queued", "running"):
            return j
        time.sleep(0.02)
    raise AssertionError("study did not finish")


def test_study_runs_the_grid_with_progress(client):
    r = client.post("/api/reference/study", json={"params": {"accel_mps2": -9.8, "ground_m": 0}, "grid": {"x0_m": [5, 20, 80]},
                                                  "method": "rk4", "dt": 0.01})
    assert r.status_code == 202
    job = wait(client, r.json()["job"])
    assert job["state"] == "done" and job["done"] == job["total"] == 3
    assert [row["point"]["x0_m"] for row in job["rows"]] == [5, 20, 80]


@pytest.mark.parametrize("grid,field", [({"x9": [1]}, "grid.x9"), ({"x0_m": []}, "grid.x0_m"),
                                        ({"x0_m": list(range(MAX_STUDY_RUNS + 1))}, "grid"), ({"k_ps2": [1, -1]}, "grid.k_ps2")])
def test_study_bad_grid(client, grid, field):
    r = client.post("/api/reference/study", json={"grid": grid})
    assert r.status_code == 422
    assert field in detail_fields(r)


@pytest.mark.parametrize("params,field", [({"": None}, "params."), ({"k_ps2": -1}, "params.k_ps2"), ({"x9": 1}, "params.x9")])
def test_study_bad_base_params_are_422(client, params, field):
    r = client.post("/api/reference/study", json={"params": params, "grid": {"x0_m": [1, 2]}})
    assert r.status_code == 422, r.text
    assert field in detail_fields(r)


def test_unknown_job_is_404(client):
    assert client.get("/api/jobs/" + "0" * 32).status_code == 404
    assert client.delete("/api/jobs/nope").status_code == 404


def test_preview(client):
    d = client.get("/api/reference/preview").json()
    assert len(d["trajectory"]["t"]) <= 300


# ---------------------------------------------------------------- the lander socket (protocol, with a stand-in session)
def frames_until(ws, kind, limit=5000):
    seen = []
    for _ in range(limit):
        m = ws.receive_json()
        seen.append(m)
        if m["type"] == kind:
            return m, seen
    raise AssertionError(f"no {kind}")


def test_socket_flight_inputs_and_verdict(fast_lander_client):
    c = fast_lander_client
    assert "fair" in c.get("/api/lander/options").json()["scenarios"]
    with c.websocket_connect("/ws/lander") as ws:
        ws.send_json({"type": "start", "scenario": "fair", "seed": 3})
        started, _ = frames_until(ws, "started")
        assert started["start"]["scenario"] == "fair"
        ws.send_json({"type": "input", "vertical": 0.5, "horizontal": -0.25})
        state = None
        for _ in range(200):
            state = ws.receive_json()
            if state["type"] == "state" and state["throttle_v"] == 0.5:
                break
        assert state["throttle_h"] == -0.25        # the latest input reached the session
        ws.send_json({"type": "input", "vertical": 0.2, "horizontal": 0})
        ws.send_json({"type": "input", "vertical": 0.0, "horizontal": 0})   # latest wins
        verdict, seen = frames_until(ws, "verdict")
        assert verdict["verdict"]["outcome"] and verdict["verdict"]["touchdown_speed_mps"] > 0
        ts = [m["sim_t"] for m in seen if m["type"] == "state"]
        assert ts == sorted(ts) and verdict["history"]["t"][-1] > ts[-1] - 1.0 > 0   # the touchdown, interpolated
        steps = [m["steps"] for m in seen if m["type"] == "state"]
        assert steps == sorted(steps) and steps[-1] > 0
        assert [m["throttle_v"] for m in seen if m["type"] == "state"][-1] == 0.0


def test_socket_pause_stops_the_clock_and_reattach(fast_lander_client):
    c = fast_lander_client
    with c.websocket_connect("/ws/lander") as ws:
        ws.send_json({"type": "start", "scenario": "fair"})
        started, _ = frames_until(ws, "started")
        token = started["token"]
        ws.send_json({"type": "pause"})
        _, seen = frames_until(ws, "paused")
        t_paused = [m for m in seen if m["type"] == "state"][-1]["sim_t"] if any(m["type"] == "state" for m in seen) else 0
        ws.send_json({"type": "ping", "t": 1})
        pong, seen = frames_until(ws, "pong")
        assert all(m["type"] != "state" for m in seen)   # no physics while paused
    # the socket dropped mid-flight: the flight is parked, paused, and comes back with its token
    with c.websocket_connect("/ws/lander") as ws:
        ws.send_json({"type": "reattach", "token": token})
        again, _ = frames_until(ws, "started")
        assert again["reattached"] and again["state"]["sim_t"] >= t_paused
        frames_until(ws, "paused")
        ws.send_json({"type": "resume"})
        m, _ = frames_until(ws, "state")
        assert m["sim_t"] >= again["state"]["sim_t"]


@pytest.mark.parametrize("msg,field", [
    ({"type": "start", "scenario": "moon-base"}, "scenario"),
    ({"type": "start", "seed": -1}, "seed"),
    ({"type": "launch"}, "type"),
    ({"type": "reattach", "token": "x"}, "token"),
])
def test_socket_bad_messages_name_the_field(fast_lander_client, msg, field):
    with fast_lander_client.websocket_connect("/ws/lander") as ws:
        ws.send_json(msg)
        err, _ = frames_until(ws, "error")
        assert err["field"] == field


def test_socket_bad_input_values(fast_lander_client):
    with fast_lander_client.websocket_connect("/ws/lander") as ws:
        ws.send_json({"type": "start"})
        frames_until(ws, "started")
        ws.send_json({"type": "input", "vertical": 2, "horizontal": 0})
        err, _ = frames_until(ws, "error")
        assert err["field"] == "vertical"
        ws.send_text("x" * 5000)
        err, _ = frames_until(ws, "error")
        assert err["field"] == "message"


def test_socket_rate_limit_closes_a_flood(fast_lander_client):
    from starlette.websockets import WebSocketDisconnect

    with fast_lander_client.websocket_connect("/ws/lander") as ws:
        for _ in range(2000):
            ws.send_json({"type": "ping"})
        with pytest.raises(WebSocketDisconnect) as exc:
            for _ in range(5000):
                m = ws.receive_json()
                if m["type"] == "error":
                    assert m["field"] == "rate"
        assert exc.value.code == 1008


# ---------------------------------------------------------------- the real lander, flown by its autopilot
def test_socket_lands_with_the_autopilot(logbook_home):
    with TestClient(create_app(lander_time_scale=25.0)) as c:
        opts = c.get("/api/lander/options").json()
        assert "fair" in opts["scenarios"] and "mars" in opts["bodies"]
        with c.websocket_connect("/ws/lander") as ws:
            ws.send_json({"type": "start", "scenario": "fair", "seed": 11, "autopilot": True, "difficulty": "normal"})
            started, _ = frames_until(ws, "started")
            verdict, seen = frames_until(ws, "verdict", limit=100_000)
        book = c.get("/api/lander/logbook").json()
    v = verdict["verdict"]
    assert v["outcome"] in ("perfect", "good"), v
    states = [m for m in seen if m["type"] == "state"]
    assert states[0]["altitude_m"] > 100 and states[-1]["altitude_m"] == pytest.approx(4.0, abs=0.5)
    # the verdict is the model's own summary of the same flight, flown by the model's autopilot
    import motionsim.models.lander as L

    ref = L.run(L.make_scenario("fair", 11).replace(autopilot=True)).summary
    assert v["touchdown_speed_mps"] == pytest.approx(ref["touchdown_speed_mps"], abs=1e-3)
    assert v["range_m"] == pytest.approx(ref["range_m"], abs=1e-2)
    if book["available"]:   # the flight is in the SQLite logbook
        assert book["flights"][0]["score"] == v["score"]
        assert verdict["logbook"]["id"] == book["flights"][0]["id"]


def test_every_program_of_the_registry_is_served(client):
    """Every program is there (none is "not installed"): its page, its parameters, its runs; the real-time
    one its socket, the others a study."""
    data = client.get("/api/programs").json()
    assert [p["name"] for p in data["programs"]] == list(programs.REGISTRY)
    assert all(p["available"] for p in data["programs"]) and data["lander_session"]
    paths = client.get("/openapi.json").json()["paths"]
    for p in data["programs"]:
        prog = programs.get(p["name"])
        assert p["page"] == prog.page_url() and client.get(p["page"]).status_code == 200
        assert p["realtime"] == (prog.session is not None)
        assert [q["name"] for q in p["params"]] == [f.name for f in prog.param_fields()]
        assert ((f"/api/{prog.name}/study" in paths) == (not p["realtime"])), prog.name
    assert client.get("/api/lander/options").json()["available"]


@pytest.mark.parametrize("prog,mode", [("rocket", "rao"), ("reference", "variants"), ("boat", "variants")])
def test_a_study_mode_the_program_does_not_offer_is_refused(client, prog, mode):
    r = client.post(f"/api/{prog}/study", json={"grid": {"period_s": [6.0]} if prog == "boat" else {}, "mode": mode})
    assert r.status_code == 422 and detail_fields(r) == ["mode"]
    assert "grid" in r.json()["detail"][0]["msg"]


def test_rao_needs_the_period_in_its_grid(client):
    r = client.post("/api/boat/study", json={"grid": {"hull": ["seed"]}, "mode": "rao"})
    assert r.status_code == 422 and detail_fields(r) == ["mode"] and "period_s" in r.text


# ---------------------------------------------------------------- motionsim serve
def test_serve_refuses_a_remote_host_without_the_flag(run_cli):
    rc, out, err = run_cli("serve", "--host", "0.0.0.0")
    assert rc == 2
    assert "--allow-remote" in err


def test_loopback_detection():
    from motionsim.cli.serve import is_loopback

    assert is_loopback("127.0.0.1") and is_loopback("::1") and is_loopback("localhost") and is_loopback("127.8.0.1")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.168.1.2") and not is_loopback("example.org")


# ---------------------------------------------------------------- every program: the API's summary is the CLI's --json
CLI_CASES = [
    ("jump", ["jump", "--over", "12", "buses", "--angle", "30", "--speed", "45"],
     {"count": 12, "obstacle": "buses", "angle_deg": 30, "speed_mps": 45}),
    ("jump", ["jump", "--over", "canyon", "--angle", "45", "--speed", "150"], {"obstacle": "canyon", "angle_deg": 45, "speed_mps": 150}),
    ("rocket", ["rocket"], {}),
    ("rocket", ["rocket", "--motor", "Estes_C6", "--wind", "5"], {"motor": "Estes_C6", "wind_mps": 5}),
    ("boat", ["boat"], {}),
    ("boat", ["boat", "--sea", "inlet", "--wind", "5"], {"sea": "inlet", "wind_mps": 5}),
    ("suspension", ["suspension"], {}),
]


@pytest.mark.parametrize("prog,argv,params", CLI_CASES, ids=[" ".join(c[1]) for c in CLI_CASES])
def test_api_summary_is_the_cli_json(client, run_cli, prog, argv, params):
    rc, out, err = run_cli(*argv, "--json")
    assert rc == 0, err
    r = client.post(f"/api/{prog}/summary", json={"params": params})
    assert r.status_code == 200, r.text
    assert r.json() == json.loads(out)


def test_evel_run_has_a_verdict_and_the_course(client):
    d = client.post("/api/jump/run", json={"params": {"obstacle": "buses", "count": 12, "angle_deg": 30, "speed_mps": 45}}).json()
    assert d["summary"]["outcome"] == "crashed" and "bus number 11" in d["summary"]["verdict"]
    assert d["summary"]["hint"].startswith("SHORT by")
    prof = d["meta"]["course"]["profile"]
    assert prof[2] == [0.0, 8.0]   # the take-off lip the picture draws is the model's
    r = client.post("/api/jump/run", json={"params": {"obstacle": "trucks"}})
    assert r.status_code == 422 and detail_fields(r) == ["obstacle"]


def test_suspension_compare_ranks_the_models_own_variants(client):
    from motionsim.models.suspension import SuspensionParams, studies

    r = client.post("/api/suspension/study", json={"params": {}, "grid": {"vehicle": ["base", "compact"], "heavy_duty": [False, True]},
                                                   "mode": "variants", "metrics": ["weighted_rms_accel_mps2"]})
    assert r.status_code == 202, r.text
    job = wait(client, r.json()["job"])
    assert job["state"] == "done" and job["done"] == 4
    got = {row["point"]["label"]: row["summary"]["weighted_rms_accel_mps2"] for row in job["rows"]}
    ranked = studies.compare(studies.variants(SuspensionParams(), ["base", "compact"], heavy_duty=True))
    assert got == {v.label: pytest.approx(v.summary["weighted_rms_accel_mps2"], rel=1e-9) for v in ranked}
    r = client.post("/api/suspension/study", json={"grid": {"vehicle": ["limousine"]}, "mode": "variants"})
    assert r.status_code == 422 and "vehicle" in detail_fields(r)
    r = client.post("/api/suspension/study", json={"grid": {"spring_npm": [1.0]}, "mode": "variants"})
    assert r.status_code == 422 and "grid.spring_npm" in detail_fields(r)
    r = client.post("/api/suspension/run", json={"params": {"road": "roads/secret.csv"}})
    assert r.status_code == 422 and detail_fields(r) == ["road"]


def test_presets_are_valid_parameters(client):
    """Every preset on a form (the seed's tables, the listings' numbers) is accepted by the model's Params."""
    from motionsim.web.programs import web_programs
    from motionsim.web.runner import make_params

    progs = web_programs()
    seen = 0
    for name in available(client):
        p = progs[name]
        for label, values in p.presets.items():
            vals = p.params_model.model_validate(values).model_dump()
            prm = make_params(p.program, vals)
            assert all(getattr(prm, k) == (tuple(v) if isinstance(v, list) else v) for k, v in values.items()), label
            seen += 1
    assert "compact heavy-duty (Nova, Aspen, etc; table 1)" in progs["suspension"].presets
    assert progs["suspension"].presets["compact heavy-duty (Nova, Aspen, etc; table 1)"] == {"spring_npm": 2800 * 1.2,
                                                                                            "damper_nspm": 1000 * 1.2}
    r = client.post("/api/suspension/summary", json={"params": progs["suspension"].presets["compact (Nova, Aspen, etc; table 1)"]})
    assert r.status_code == 200 and r.json()["natural_frequency_hz"] == pytest.approx(
        math.sqrt(2800 / 500) / (2 * math.pi), rel=1e-6)
    assert seen >= 40 and client.get("/api/programs").json()["programs"][2]["presets"] == progs["suspension"].presets


def test_serve_warns_for_a_remote_host_with_the_flag(run_cli, monkeypatch):
    import uvicorn

    seen = {}
    monkeypatch.setattr(uvicorn.Server, "run", lambda self: seen.setdefault("host", self.config.host))
    rc, out, err = run_cli("serve", "--host", "0.0.0.0", "--allow-remote", "--port", "0")
    assert rc == 0 and seen["host"] == "0.0.0.0"
    assert "warning" in err and "anyone" in err
    rc, out, err = run_cli("serve", "--port", "70000")
    assert rc == 2 and "--port" in err


def test_no_page_needs_the_internet():
    """FastAPI's /docs and /redoc load scripts from a CDN: they are off; the schema is served."""
    from fastapi.testclient import TestClient

    from motionsim.web.app import create_app

    with TestClient(create_app()) as client:
        assert client.get("/docs").status_code == 404
        assert client.get("/redoc").status_code == 404
        assert client.get("/openapi.json").json()["info"]["title"] == "motionsim"
        for page in ("/", "/lander"):
            html = client.get(page).text
            assert "http://" not in html and "https://" not in html, page


# ---------------------------------------------------------------- the suspension's other models have their pages too
@pytest.mark.parametrize("prog,argv,params", [
    ("quarter_car", ["--model", "quarter"], {}),
    ("quarter_car", ["--model", "quarter", "--vehicle", "compact", "--heavy-duty"], None),
    ("half_car", ["--model", "half", "--load", "50"], {"load_kg": 50.0}),
], ids=["quarter", "quarter-compact-hd", "half-load"])
def test_quarter_and_half_car_summaries_are_the_cli_json(client, run_cli, prog, argv, params):
    if params is None:  # the page's preset for the same vehicle class
        presets = client.get(f"/api/{prog}/params").json()["presets"]
        params = presets[next(k for k in presets if k.startswith("compact heavy-duty"))]
    rc, out, err = run_cli("suspension", *argv, "--json", "--no-plot")
    assert rc == 0, err
    r = client.post(f"/api/{prog}/summary", json={"params": params})
    assert r.status_code == 200, r.text
    assert r.json() == json.loads(out)
    assert r.json()["model"] == {"quarter_car": "quarter", "half_car": "half"}[prog]


def test_quarter_and_half_car_pages_and_runs(client):
    progs = {p["name"]: p for p in client.get("/api/programs").json()["programs"]}
    assert progs["quarter_car"]["variant_of"] == progs["half_car"]["variant_of"] == "suspension"
    assert client.get("/quarter_car").status_code == client.get("/half_car").status_code == 200
    d = client.post("/api/quarter_car/run", json={"params": {"road": "bump"}}).json()
    assert {"zb", "zw", "road"} <= set(d["trajectory"]["columns"])
    d = client.post("/api/half_car/run", json={"params": {}}).json()
    assert {"z", "theta", "zwf", "zwr"} <= set(d["trajectory"]["columns"])
    r = client.post("/api/half_car/summary", json={"params": {"spring_rear_npm": 1e-5}})
    assert r.status_code == 422 and "spring_rear_npm" in r.text and "at least" in r.text
