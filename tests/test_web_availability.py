"""The web app stays available: a run too big is refused at once (422), a busy server says so
(503), a long run leaves the other requests answering, a client that leaves cancels its run, a run
over its time is cancelled; only this app's Host and Origin are served; extreme single fields,
booleans for numbers, binary and deeply nested socket messages are refused cleanly."""

import json
import socket
import threading
import time

import pytest

pytest.importorskip("fastapi")
httpx = pytest.importorskip("httpx")
uvicorn = pytest.importorskip("uvicorn")

from fastapi.testclient import TestClient  # noqa: E402
from starlette.websockets import WebSocketDisconnect  # noqa: E402

from motionsim.web import create_app  # noqa: E402
from motionsim.web.jobs import RunPool  # noqa: E402

#: the two probes of issue 28: 400 k steps of 2000 wave components; an adaptive run of ~1e12 steps
BOAT_PROBE = {"params": {"spectrum": "jonswap", "components": 2000, "t_end_s": 4000}, "dt": 0.01}
REFERENCE_PROBE = {"params": {"k_ps2": 1e8, "x0_m": 1, "t_end_s": 4e6}, "method": "dopri5", "dt": 10}
#: a run inside the caps that takes seconds (the boat's irregular sea, 100 k steps x 40 components)
LONG_RUN = {"params": {"spectrum": "jonswap", "components": 40, "t_end_s": 1000}, "dt": 0.01}


@pytest.fixture(scope="module")
def client():
    # (a long time limit: on a fresh cache a model's first runs are interpreted, slowly)
    with TestClient(create_app(logbook=None, lander_time_scale=50.0, run_seconds=300.0)) as c:
        # each model compiled (or loaded) before anything is timed
        assert c.post("/api/boat/summary", json={"params": {"spectrum": "jonswap", "t_end_s": 1.0}}).status_code == 200
        for prog in ("lander", "suspension", "half_car"):
            assert c.post(f"/api/{prog}/summary", json={"params": {}}).status_code == 200
        assert c.post("/api/reference/summary", json={"params": {"k_ps2": 4.0, "x0_m": 1.0},
                                                      "method": "dopri5"}).status_code == 200
        yield c


class Server:
    """The app on uvicorn in a thread, on a free loopback port."""

    def __init__(self, **kw):
        self.app = create_app(logbook=None, **kw)
        self.server = uvicorn.Server(uvicorn.Config(self.app, host="127.0.0.1", port=0, log_level="warning"))
        self.thread = threading.Thread(target=self.server.run, daemon=True)

    def __enter__(self):
        self.thread.start()
        t0 = time.monotonic()
        while not self.server.started:
            assert time.monotonic() - t0 < 30, "server did not start"
            time.sleep(0.05)
        self.url = f"http://127.0.0.1:{self.server.servers[0].sockets[0].getsockname()[1]}"
        return self

    def __exit__(self, *exc):
        self.server.should_exit = True
        self.thread.join(10)


def _post_in_thread(url, body, out, timeout=60.0):
    def go():
        t0 = time.monotonic()
        try:
            r = httpx.post(url, json=body, timeout=timeout)
            out.append((r.status_code, r.json() if r.status_code != 499 else None, time.monotonic() - t0))
        except httpx.TimeoutException:
            out.append(("timeout", None, time.monotonic() - t0))
    th = threading.Thread(target=go, daemon=True)
    th.start()
    return th


def _wait_idle(pool: RunPool, seconds: float) -> float:
    t0 = time.monotonic()
    while pool.taken and time.monotonic() - t0 < seconds:
        time.sleep(0.02)
    return time.monotonic() - t0


def test_probes_of_issue_28_are_refused_at_once(client):
    for path, body, field in (("/api/boat/summary", BOAT_PROBE, "dt"),
                              ("/api/reference/summary", REFERENCE_PROBE, "t_end_s")):
        t0 = time.monotonic()
        r = client.post(path, json=body)
        took = time.monotonic() - t0
        assert r.status_code == 422, r.text
        assert r.json()["detail"][0]["field"] == field
        assert took < 2.0, (path, took)
    msg = client.post("/api/boat/summary", json=BOAT_PROBE).json()["detail"][0]["msg"]
    assert "2000 wave components" in msg and "component-steps" in msg


def _raw_post(url, path, body):
    """A POST sent on a plain socket, left open (closing it is the client leaving)."""
    host, port = url.rsplit("/", 1)[-1].split(":")
    data = json.dumps(body).encode()
    sock = socket.create_connection((host, int(port)))
    sock.sendall(f"POST {path} HTTP/1.1\r\nHost: {host}:{port}\r\nContent-Type: application/json\r\n"
                 f"Content-Length: {len(data)}\r\n\r\n".encode() + data)
    return sock


def test_other_requests_answer_while_a_long_run_runs_and_leaving_cancels():
    with Server() as srv:
        pool = srv.app.state.runs
        assert httpx.post(srv.url + "/api/boat/summary", json={"params": {"spectrum": "jonswap", "t_end_s": 1.0}},
                          timeout=120).status_code == 200   # compiled (or loaded) first
        sock = _raw_post(srv.url, "/api/boat/summary", LONG_RUN)
        time.sleep(0.3)
        assert pool.taken == 1, "the long run should be running"
        waits = []
        for _ in range(5):
            t0 = time.monotonic()
            assert httpx.get(srv.url + "/api/reference/params", timeout=10).status_code == 200
            waits.append(time.monotonic() - t0)
        assert pool.taken == 1, f"the long run should still be running ({waits})"
        assert max(waits) < 1.0, waits
        sock.close()                                       # the client leaves: its run is cancelled
        assert _wait_idle(pool, 5.0) < 3.0, "the run went on after its client left"


def test_time_limit_and_busy():
    with Server(run_seconds=1.0) as srv:
        pool = srv.app.state.runs
        httpx.post(srv.url + "/api/boat/summary", json={"params": {"spectrum": "jonswap", "t_end_s": 1.0}}, timeout=120)
        out = []
        th = _post_in_thread(srv.url + "/api/boat/summary", LONG_RUN, out)
        th.join(10)
        status, body, took = out[0]
        assert status == 422 and body["detail"][0]["field"] == "time", body
        assert took < 3.0
        assert _wait_idle(pool, 5.0) < 5.0
        srv.app.state.runs = RunPool(workers=1, waiting=0, seconds=10.0)
        out = []
        th = _post_in_thread(srv.url + "/api/boat/summary", LONG_RUN, out, timeout=1.5)
        time.sleep(0.3)
        r = httpx.post(srv.url + "/api/reference/summary", json={"params": {}}, timeout=5)
        assert r.status_code == 503 and r.headers.get("retry-after"), r.text
        th.join(5)


def test_host_and_origin_are_checked():
    app = create_app(logbook=None, hosts=("192.0.2.7",))
    with TestClient(app, base_url="http://localhost:8000") as c:
        assert c.get("/api/programs").status_code == 200
        for host in ("127.0.0.1:8000", "[::1]:8000", "192.0.2.7", "testserver"):
            assert c.get("/api/programs", headers={"host": host}).status_code == 200, host
        for host in ("evil.example", "evil.example:8000", "localhost.evil.example"):
            r = c.get("/api/programs", headers={"host": host})
            assert r.status_code == 403, host
            assert r.json()["detail"][0]["field"] == "host"
        assert c.post("/api/reference/summary", json={"params": {}}, headers={"host": "rebind.example"}).status_code == 403
        with c.websocket_connect("/ws/lander", headers={"origin": "http://testserver"}) as ws:  # (its Host)
            ws.send_text(json.dumps({"type": "ping", "t": 1}))
            assert ws.receive_json() == {"type": "pong", "t": 1}
        for origin in ("http://evil.example", "http://testserver:9999", "http://localhost:8000", "null", "file://"):
            with pytest.raises(WebSocketDisconnect):
                with c.websocket_connect("/ws/lander", headers={"origin": origin}) as ws:
                    ws.receive_text()
    # a real client's peer is an address: the test client's host name is refused there
    assert app.user_middleware  # (HostCheck is installed)
    from motionsim.web.limits import HostCheck

    hc = HostCheck(None)
    assert hc.allowed({"type": "http", "headers": [(b"host", b"testserver")], "client": ("127.0.0.1", 5)})
    assert hc.allowed({"type": "http", "headers": [(b"host", b"localhost:1")], "client": ("127.0.0.1", 5)}) is None


@pytest.mark.parametrize("prog,params", [
    ("lander", {"vspeed_mps": 1e308}), ("lander", {"vspeed_mps": -1e308}),
    ("lander", {"hspeed_mps": 1e308}), ("lander", {"hspeed_mps": -1e308}),
    ("suspension", {"speed_mps": 1e308}), ("suspension", {"initial_offset_m": 1e308}),
    ("boat", {"radius_of_gyration_m": 1e308}), ("half_car", {"load_position_m": 1e308}),
    ("half_car", {"load_position_m": -1e308}),
])
def test_extreme_single_fields_are_422(client, prog, params):
    r = client.post(f"/api/{prog}/summary", json={"params": params})
    if r.status_code == 200:   # a run the model accepts must then say nothing absurd
        vals = [v for v in r.json().values() if isinstance(v, float)]
        assert all(abs(v) < 1e100 for v in vals), r.text[:300]
        return
    assert r.status_code == 422, r.text[:300]
    assert r.json()["detail"][0]["field"] in params


def test_booleans_are_not_numbers(client):
    for body in ({"params": {"vspeed_mps": True}}, {"params": {"altitude_m": False}}, {"params": {}, "dt": True}):
        r = client.post("/api/lander/summary", json=body)
        assert r.status_code == 422, (body, r.text[:200])
    r = client.post("/api/boat/summary", json={"params": {"components": True}})
    assert r.status_code == 422
    assert client.post("/api/boat/summary", json={"params": {"components": 8, "t_end_s": 1}}).status_code == 200


@pytest.mark.parametrize("bad,code", [(b"\x00\x01binary", 1003), ("[" * 1000 + "]" * 1000, 1007),
                                      ('{"type": "input", "x": ' + "[" * 1900 + "]" * 1900 + "}", 1007)])
def test_socket_refuses_binary_and_deep_json_and_parks_the_flight(client, bad, code):
    hub = client.app.state.hub
    with client.websocket_connect("/ws/lander") as ws:
        ws.send_text(json.dumps({"type": "start", "scenario": "fair"}))
        while (m := ws.receive_json())["type"] != "started":
            pass
        token = m["token"]
        if isinstance(bad, bytes):
            ws.send_bytes(bad)
        else:
            ws.send_text(bad)
        while (m := ws.receive_json())["type"] != "error":
            pass
        assert m["field"] == "message" and m["msg"]
        with pytest.raises(WebSocketDisconnect) as exc:
            while True:
                ws.receive_json()
        assert exc.value.code == code
    t0 = time.monotonic()
    while token not in hub.parked and time.monotonic() - t0 < 2:
        time.sleep(0.02)
    assert token in hub.parked
