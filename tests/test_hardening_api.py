"""API fuzzing: >= 1000 random and mutated JSON bodies for each POST endpoint of the web app.

Bodies are built from the OpenAPI schema the app publishes: a tiny valid request (short end
time) with one to three fields replaced by random JSON, unknown fields added, fields of the
wrong type, whole random JSON documents and broken JSON text.  Every response must be 200 or
422 (413 for a body over the size limit), and a 422 must name the field in its detail; never a
500.  GET endpoints with query parameters get the same treatment.
"""

from __future__ import annotations

import json
import os

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

pytest.importorskip("fastapi")
pytest.importorskip("httpx")

N_EXAMPLES = int(os.environ.get("MOTIONSIM_FUZZ_EXAMPLES", 1000))  # lower only to debug
SETTINGS = settings(max_examples=N_EXAMPLES, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.function_scoped_fixture])

# a tiny valid request per program: runs in milliseconds once compiled
SMALL = {
    "rocket": {"t_end_s": 1.0},
    "boat": {"t_end_s": 0.3},
    "suspension": {"t_end_s": 0.3},
    "quarter_car": {"t_end_s": 0.3},
    "half_car": {"t_end_s": 0.3},
    "jump": {},
    "lander": {"t_end_s": 1.0},
    "reference": {},
}
END_KEYS = {"t_end", "t_end_s"}


@pytest.fixture(scope="module")
def app_client(tmp_path_factory):
    from fastapi.testclient import TestClient

    from motionsim.web import create_app

    os.environ.setdefault("MOTIONSIM_HOME", str(tmp_path_factory.mktemp("home")))
    with TestClient(create_app(logbook=None), raise_server_exceptions=False) as c:
        yield c


@pytest.fixture(scope="module")
def schema(app_client):
    return app_client.get("/openapi.json").json()


def _post_endpoints():
    # read from the app itself at collection time
    from fastapi.testclient import TestClient

    from motionsim.web import create_app

    s = TestClient(create_app(logbook=None)).get("/openapi.json").json()
    out = []
    for path, ops in s["paths"].items():
        if "post" in ops:
            out.append(path)
    return sorted(out)


POST_ENDPOINTS = _post_endpoints()

json_scalar = st.one_of(st.none(), st.booleans(), st.integers(-10**12, 10**12),
                        st.floats(allow_nan=False, allow_infinity=False), st.text(max_size=12),
                        st.sampled_from([0, -1, 1e300, -1e300, 1e-300, "", "nan", "inf", "../../etc/passwd",
                                         "/etc/passwd", "seed", "Estes_C6", "rk4", "euler", "x" * 300]))
json_value = st.recursive(json_scalar, lambda ch: st.one_of(st.lists(ch, max_size=3),
                                                            st.dictionaries(st.text(max_size=8), ch, max_size=3)),
                          max_leaves=8)


def _props(schema, ref):
    return schema["components"]["schemas"][ref.rsplit("/", 1)[-1]].get("properties", {})


def _request_schema(schema, path):
    op = schema["paths"][path]["post"]
    return op.get("requestBody", {}).get("content", {}).get("application/json", {}).get("schema", {})


@st.composite
def bodies(draw, schema, path):
    prog = path.split("/")[2]
    req = _request_schema(schema, path)
    top = _props(schema, req["$ref"]) if "$ref" in req else {}
    params_ref = top.get("params", {}).get("$ref")
    pnames = list(_props(schema, params_ref)) if params_ref else []
    small = dict(SMALL.get(prog, {}))
    kind = draw(st.integers(0, 9))
    if kind == 0:  # any JSON document
        return json.dumps(draw(json_value))
    if kind == 1:  # broken JSON text
        return draw(st.one_of(st.text(max_size=40), st.sampled_from(["{", "[1,", '{"params": }', "nul", '{"a":1}}'])))
    body = {"params": small}
    if path.endswith("/study"):
        body = {"params": small, "grid": draw(st.dictionaries(st.sampled_from(pnames or ["x"]), json_value, max_size=2)),
                "metrics": draw(st.lists(st.text(max_size=10), max_size=2)),
                "mode": draw(st.sampled_from(["grid", "variants", "x", ""]))}
    for _ in range(draw(st.integers(1, 3))):
        where = draw(st.sampled_from(["params", "params", "params", "top", "unknown"]))
        if where == "params" and pnames and isinstance(body.get("params"), dict):
            name = draw(st.sampled_from(pnames))
            if name in END_KEYS:  # keep accepted runs short: end times from a short list
                body["params"][name] = draw(st.sampled_from([0, -1, 0.5, 1.0, "x", None, 1e9, [], {}]))
            else:
                body["params"][name] = draw(json_value)
        elif where == "top":
            name = draw(st.sampled_from(sorted(top) or ["params"]))
            if name == "dt":  # a valid step may not be so short the run is long
                body[name] = draw(st.sampled_from([0, -1, 0.01, 0.1, 11, "x", None, 1e-12, []]))
            elif name == "params":
                body[name] = draw(json_value)
            else:
                body[name] = draw(json_value)
        else:
            body[draw(st.text(min_size=1, max_size=8))] = draw(json_value)
    return json.dumps(body)


def _check(path, body, r):
    # 202: a study accepted as a background job; 400: a body that is not even parseable (FastAPI's own answer)
    assert r.status_code in (200, 202, 400, 413, 422), (path, body[:300], r.status_code, r.text[:500])
    if r.status_code == 400:
        assert "detail" in r.json()
    if r.status_code == 422:
        detail = r.json()["detail"]
        assert isinstance(detail, list) and detail, r.text
        for d in detail:
            assert d.get("msg"), d
            assert "field" in d and "loc" in d, d


COUNTS: dict[str, int] = {}


@pytest.mark.parametrize("path", POST_ENDPOINTS)
def test_api_fuzz_post(app_client, schema, path):
    COUNTS[path] = 0

    @SETTINGS
    @given(body=bodies(schema, path))
    def feed(body):
        COUNTS[path] += 1
        r = app_client.post(path, content=body.encode("utf-8", "surrogatepass"),
                            headers={"content-type": "application/json"})
        _check(path, body, r)

    feed()
    print(f"\nAPI fuzz POST {path}: {COUNTS[path]} bodies fed")
    assert COUNTS[path] >= N_EXAMPLES


GET_QUERIES = ["/api/lander/logbook?limit={v}", "/api/jobs/{v}", "/api/programs?x={v}", "/static/{v}",
               "/api/rocket/params?motor={v}", "/api/lander/options?x={v}"]


def test_api_fuzz_get(app_client):
    COUNTS["GET"] = 0
    from urllib.parse import quote

    @SETTINGS
    @given(tpl=st.sampled_from(GET_QUERIES),
           v=st.one_of(st.text(max_size=20), st.sampled_from(["-1", "0", "1e9", "../../etc/passwd", "%2e%2e/x",
                                                               "..%2F..%2Fetc%2Fpasswd", "nan", "99999999999999999999"])))
    def feed(tpl, v):
        COUNTS["GET"] += 1
        url = tpl.format(v=quote(v, safe=""))
        r = app_client.get(url)
        assert r.status_code in (200, 404, 422), (url, r.status_code, r.text[:300])
        assert "root:x:0:0" not in r.text

    feed()
    print(f"\nAPI fuzz GET (query and path parameters): {COUNTS['GET']} requests fed")
    assert COUNTS["GET"] >= N_EXAMPLES
