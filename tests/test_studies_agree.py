"""The same study gives the same numbers in the CLI and on the web, and each says what it ran.

Each web study here is the one its study page starts with (the program's ``study`` preset, posted as
static/study.js posts it); each CLI study is the command with its defaults.  Both take their defaults
from one place (models/boat/response.py, models/rocket/studies.py), so the boat's seed-hull heave peak,
the rocket's best elevations and the suspension's ranking agree, and the lines saying what ran
(wave height, periods, motor, winds, step) are the same words.
"""

from __future__ import annotations

import json
import time

import pytest

pytest.importorskip("fastapi")
from fastapi.testclient import TestClient  # noqa: E402

from motionsim import programs  # noqa: E402
from motionsim.web import create_app  # noqa: E402


@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(logbook=None)) as c:
        yield c


def page_values(text):
    """A study page's values box as study.js reads it: ``a:b:step`` (stop included, 12 digits) or ``a,b,c``."""
    if isinstance(text, list):
        return text
    if ":" in text:
        a, b, s = (float(v) for v in text.split(":"))
        out, x = [], a
        while x <= b + 1e-9 * abs(s):
            out.append(float(f"{x:.12g}"))
            x += s
        return out
    return [float(v) if v.replace(".", "", 1).isdigit() else v for v in text.split(",")]


def page_study(client, name):
    """Post the study page's starting study of program ``name``; the 202 answer and the finished job."""
    prog = client.get("/api/programs").json()
    preset = next(p for p in prog["programs"] if p["name"] == name)["study_preset"]
    grid = {preset["p1"]: page_values(preset["v1"])}
    if preset.get("p2"):
        grid[preset["p2"]] = page_values(preset["v2"])
    body = {"params": dict(preset.get("params") or {}), "grid": grid, "mode": preset["mode"]}
    r = client.post(f"/api/{name}/study", json=body)
    assert r.status_code == 202, r.text
    for _ in range(6000):
        job = client.get(f"/api/jobs/{r.json()['job']}").json()
        if job["state"] not in ("queued", "running"):
            break
        time.sleep(0.05)
    assert job["state"] == "done", job
    assert all("summary" in row for row in job["rows"]), [row.get("error") for row in job["rows"]]
    return r.json(), job


def test_boat_rao_peak_is_the_same_in_the_cli_and_on_the_web(client, run_cli):
    rc, out, err = run_cli("boat", "rao", "--json")
    assert rc == 0, err
    cli = json.loads(out)
    seed = cli["hulls"][0]
    i = max(range(len(seed["heave_rao"])), key=seed["heave_rao"].__getitem__)
    assert seed["hull"] == "seed" and seed["period_s"][i] == pytest.approx(2.2)      # with added mass (strip)

    answer, job = page_study(client, "boat")
    rows = [row for row in job["rows"] if row["point"]["hull"] == "seed"]
    assert [row["point"]["period_s"] for row in rows] == pytest.approx(cli["periods_s"], abs=1e-12)
    best = max(rows, key=lambda row: row["summary"]["heave_rao"])
    assert best["point"]["period_s"] == pytest.approx(seed["period_s"][i], abs=1e-12)
    assert best["summary"]["heave_rao"] == pytest.approx(seed["heave_rao"][i], rel=1e-9)
    # both say what they ran: the same wave height, periods, water and step
    said = cli["ran"].split(": ", 1)[1]
    assert "wave height 0.02 m, 35 wave periods 0.6-4 s every 0.1 s, deep water" in said
    assert answer["ran"].split(": ", 1)[1] == said and job["ran"] == answer["ran"]


def test_rocket_best_angle_is_the_same_in_the_cli_and_on_the_web(client, run_cli):
    rc, out, err = run_cli("rocket", "best-angle", "--json")
    assert rc == 0, err
    cli = json.loads(out)
    assert cli["motor"] == "seed-c6" and "motor seed-c6" in cli["ran"]
    by_wind = {r["wind_mps"]: r["best_angle_deg"] for r in cli["rows"]}
    assert by_wind[2.0] == pytest.approx(93.3)

    answer, job = page_study(client, "rocket")
    web = {row["point"]["wind_mps"]: row["summary"]["best_angle_deg"] for row in job["rows"]}
    assert web == pytest.approx(by_wind, abs=1e-9)
    apogee = {row["point"]["wind_mps"]: row["summary"]["apogee_m"] for row in job["rows"]}
    assert apogee == pytest.approx({r["wind_mps"]: r["apogee_m"] for r in cli["rows"]}, rel=1e-12)
    assert answer["ran"] == cli["ran"] and job["ran"] == cli["ran"]
    for words in ("motor seed-c6", "wind 0, 2, 4, 6, 8, 10 m/s", "every 1 deg, then every 0.1 deg", "dt 0.01 s"):
        assert words in cli["ran"]


def test_rocket_best_angle_states_a_motor_given(client, run_cli):
    rc, out, err = run_cli("rocket", "best-angle", "--motor", "Estes_A8", "--wind", "3", "--angles", "80:110:5")
    assert rc == 0, err
    assert "motor Estes_A8 (A8, Estes" in out and "wind 3 m/s" in out and "80-110 deg every 5 deg" in out


def test_suspension_compare_is_the_same_in_the_cli_and_on_the_web(client, run_cli):
    rc, out, err = run_cli("suspension", "compare", "--heavy-duty", "--json")
    assert rc == 0, err
    cli = json.loads(out)
    answer, job = page_study(client, "suspension")
    web = {row["point"]["label"]: row["summary"]["weighted_rms_accel_mps2"] for row in job["rows"]}
    assert web == pytest.approx({v["variant"]: v["weighted_rms_accel_mps2"] for v in cli["variants"]}, rel=1e-9)
    assert answer["ran"] == cli["ran"]
    assert "500 kg body (table 1 gives springs and dampers, no masses)" in cli["ran"] and "dt 0.005 s" in cli["ran"]


def test_a_plain_grid_says_its_runs_method_and_step(client):
    r = client.post("/api/reference/study", json={"grid": {"x0_m": [1, 2]}, "method": "rk4", "dt": 0.02})
    assert r.status_code == 202, r.text
    assert r.json()["ran"] == "2 runs of the reference problem; rk4, dt 0.02 s"


def test_the_programs_study_defaults_come_from_the_models():
    from motionsim.models.boat import response
    from motionsim.models.rocket import studies

    boat, rocket = programs.get("boat").study, programs.get("rocket").study
    assert page_values(boat["v1"]) == pytest.approx(list(response.rao_periods()), abs=1e-12)
    assert boat["params"] == {"height_m": response.RAO_HEIGHT_M}
    assert rocket["v1"] == studies.WINDS and rocket["mode"] == "best-angle"
