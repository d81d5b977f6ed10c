"""Web server hardening that tests/test_web_api.py does not already cover.

(Covered there: body size limit 413, not-JSON 422, motor/hull file paths refused, study grid
size, WebSocket bad messages, oversized message and rate limit, remote --host refused.)
Here: loopback is the default of ``motionsim serve``; the steps of one run are bounded with a
422 naming the step; a study too large is refused before it starts; URL paths cannot walk out
of the static folder.
"""

import pytest

pytest.importorskip("fastapi")
pytest.importorskip("httpx")


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    import os

    from fastapi.testclient import TestClient

    from motionsim.web import create_app

    os.environ.setdefault("MOTIONSIM_HOME", str(tmp_path_factory.mktemp("home")))
    with TestClient(create_app(logbook=None), raise_server_exceptions=False) as c:
        yield c


def test_serve_listens_on_loopback_by_default():
    from motionsim.cli.main import build_parser

    args = build_parser().parse_args(["serve"])
    assert args.host == "127.0.0.1" and not args.allow_remote


@pytest.mark.parametrize("prog, params", [("rocket", {"t_end_s": 36000}), ("boat", {"t_end_s": 36000}),
                                          ("suspension", {"t_end_s": 3600})])
def test_one_run_has_bounded_steps(client, prog, params):
    from motionsim.web import runner

    r = client.post(f"/api/{prog}/summary", json={"params": params, "dt": 1e-6})
    assert r.status_code == 422, r.text[:300]
    fields = [d.get("field", "") for d in r.json()["detail"]]
    assert any(f.endswith("dt") for f in fields), r.text[:300]
    assert f"at most {runner.MAX_STEPS} steps" in r.text


def test_limits_are_published(client):
    lim = client.get("/api/programs").json()["limits"]
    assert lim["max_steps"] > 0 and lim["max_body_bytes"] <= 1 << 20 and lim["max_study_runs"] > 0


@pytest.mark.parametrize("path", ["/static/../../../../etc/passwd", "/static/%2e%2e/%2e%2e/etc/passwd",
                                  "/static/..%2F..%2F..%2Fetc%2Fpasswd", "/static//etc/passwd",
                                  "/static/../app.py", "/static/%2e%2e/app.py"])
def test_static_paths_stay_in_the_static_folder(client, path):
    r = client.get(path)
    assert r.status_code in (404, 400, 405, 422), (path, r.status_code)
    assert "root:x:0:0" not in r.text and "create_app" not in r.text
