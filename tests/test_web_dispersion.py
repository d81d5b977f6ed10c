"""The web's dispersion study: the server's points and ellipses, the CLI's figures, one-field refusals."""

import math

import numpy as np
import pytest

fastapi = pytest.importorskip("fastapi")
from fastapi.testclient import TestClient  # noqa: E402

from motionsim.models import rocket as R  # noqa: E402
from motionsim.models.rocket.dispersion import dispersion  # noqa: E402
from motionsim.web.app import create_app  # noqa: E402


@pytest.fixture(scope="module")
def client():
    return TestClient(create_app(logbook=None, run_seconds=600))  # (a cold cache compiles the batch first)


def test_the_study_answers_the_cli_figures_with_points_and_ellipses(client):
    r = client.post("/api/rocket/dispersion", json={"params": {"wind_mps": 4}, "samples": 80, "seed": 6,
                                                    "spreads": {"cd_sd": 0.05}})
    assert r.status_code == 200, r.text
    a = r.json()
    d = dispersion(R.RocketParams(wind_mps=4.0), samples=80, seed=6, cd_sd=0.05)
    assert np.allclose(a["x_m"], d.points[:, 0]) and np.allclose(a["y_m"], d.points[:, 1])
    s = a["summary"]
    for k, v in d.summary().items():
        assert s[k] == pytest.approx(v, rel=1e-6, abs=1e-9), k
    for e in a["ellipses"]:
        k = e["sigma"]
        dist = np.hypot(np.array(e["x_m"]) - a["mean"][0], np.array(e["y_m"]) - a["mean"][1])
        assert dist.max() == pytest.approx(s[f"ellipse_{k}sigma_semi_major_m"], rel=1e-3)
        assert dist.min() == pytest.approx(s[f"ellipse_{k}sigma_semi_minor_m"], rel=1e-3)
    assert math.isfinite(s["max_distance_from_pad_m"])


@pytest.mark.parametrize("body,field", [
    ({"spreads": {"cd_sd": -1}}, "spreads.cd_sd"), ({"spreads": {"thrust_sd": 100}}, "spreads.thrust_sd"),
    ({"samples": 1}, "samples"), ({"samples": 100000}, "samples"), ({"params": {"wind_mps": 400}}, "params.wind_mps"),
    ({"spreads": {"bogus": 1}}, "spreads.bogus")])
def test_refusals_name_the_field(client, body, field):
    r = client.post("/api/rocket/dispersion", json={"samples": 5, **body})
    assert r.status_code == 422
    assert r.json()["detail"][0]["field"] == field


def test_the_page_is_served(client):
    r = client.get("/rocket/dispersion")
    assert r.status_code == 200 and "/static/dispersion.js" in r.text
    assert client.get("/static/dispersion.js").status_code == 200


def test_the_rocket_page_lists_the_dispersion_page(client):
    progs = {p["name"]: p for p in client.get("/api/programs").json()["programs"]}
    assert progs["rocket"]["pages"] == [{"href": "/rocket/dispersion", "label": "landing dispersion"}]
    assert progs["boat"]["pages"] == []
