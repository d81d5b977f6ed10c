"""The rocket page's designs on the web: uploads of OpenRocket's examples, their stored simulations
flown, malformed files and paths refused (fastapi TestClient), and the page in a browser."""

from pathlib import Path

import pytest

pytest.importorskip("fastapi")
from fastapi.testclient import TestClient  # noqa: E402

from motionsim.web import create_app  # noqa: E402
from motionsim.web.designs import MAX_DESIGN_BYTES  # noqa: E402

ORK = Path(__file__).resolve().parent / "data" / "ork"  # the shared examples (its README)
SIMPLE = ORK / "A simple model rocket.ork"
EXAMPLES = sorted(ORK.glob("*.ork"))
TOML = (Path(__file__).resolve().parents[1] / "src/motionsim/data/designs/simple.toml").read_text()
TRAPEZOID = ('shape = "trapezoidal"\ncount = 3\nroot_chord_m = 0.0508\ntip_chord_m = 0.0508\nspan_m = 0.03\n'
             'sweep_m = 0.0254\n')



@pytest.fixture(scope="module")
def client():
    with TestClient(create_app(logbook=None)) as c:
        yield c


def upload(client, data: bytes, filename: str):
    return client.post("/api/rocket/design", params={"filename": filename}, content=data,
                       headers={"content-type": "application/octet-stream"})


def msg(r) -> str:
    return r.json()["detail"][0]["msg"]


@pytest.fixture(scope="module")
def simple(client):
    r = upload(client, SIMPLE.read_bytes(), SIMPLE.name)
    assert r.status_code == 200, r.text
    return r.json()


# ---------------------------------------------------------------- uploads
@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_every_example_uploads_with_its_view_and_simulations(client, path):
    from motionsim.models.rocket.design import read_ork

    r = upload(client, path.read_bytes(), path.name)
    assert r.status_code == 200, r.text
    d = r.json()
    assert d["design"].startswith("design-") and d["source"] == path.name
    assert d["name"] == read_ork(path).rocket.name
    assert len(d["simulations"]) == len(read_ork(path).simulations) >= 1
    shapes = d["view"]["shapes"]
    assert any(s["kind"] == "nosecone" for s in shapes) and any(s["kind"] == "motor" for s in shapes)
    assert all(len(s["points"]) >= 3 for s in shapes)
    st = d["stability"]
    assert 0 < st["cg_m"] < d["view"]["length_m"] and 0 < st["cp_m"] < d["view"]["length_m"]
    assert st["margin_launch_cal"] == pytest.approx((st["cp_m"] - st["cg_m"]) / st["reference_diameter_m"])
    assert d["labels"]["margin_launch_cal"] == "Stability margin at launch (cal)"
    # the same design, described again by its key
    again = client.get(f"/api/rocket/designs/{d['design']}")
    assert again.status_code == 200 and again.json()["view"] == d["view"]


def test_the_simple_rockets_simulations_are_listed_with_their_values(simple):
    sims = {s["name"]: s for s in simple["simulations"]}
    assert len(sims) == 5
    s5 = sims["Simulation 5"]
    assert s5["number"] == 5
    v = s5["values"]
    assert v["rod_length_m"] == 1.0 and v["motor"] == "Estes C6-7" and v["delay_s"] == 7.0
    assert v["angle_deg"] == 90.0 and v["wind_mps"] == 2.0
    assert s5["motor_choice"] == "Estes C6-7"            # the database's curve the file names
    assert s5["stored"]["apogee_m"] == 319.75           # OpenRocket's stored figure
    assert any("decal" in w for w in simple["warnings"])  # looks only, named, not silently dropped


def test_flying_the_simple_rockets_simulation_5(client, simple):
    v = next(s for s in simple["simulations"] if s["number"] == 5)["values"]
    params = {**v, "motor": "Estes_C6", "design": simple["design"]}
    r = client.post("/api/rocket/run", json={"params": params})
    assert r.status_code == 200, r.text
    out = r.json()
    s = out["summary"]
    assert s["apogee_m"] == pytest.approx(319.75, rel=0.03)
    for k in ("cg_m", "cp_m", "margin_launch_cal", "margin_rod_cal", "margin_min_cal", "cd_mach03"):
        assert k in s and out["labels"]["summary"][k]
    assert 1.0 < s["margin_rod_cal"] < 3.5
    d = out["design"]
    assert d["key"] == simple["design"] and any(sh["kind"] == "motor" and sh["name"] == "C6" for sh in d["view"]["shapes"])
    mach = d["aero"]["mach"]
    assert mach[0] == 0.02 and 1.2 * s["max_mach"] <= mach[-1] < 1.2 * s["max_mach"] + 0.05
    for k in ("cd_off", "cd_friction", "cd_pressure", "cd_base"):
        assert len(d["aero"][k]) == len(mach) and d["labels"][k]
    i = mach.index(0.3)
    assert d["aero"]["cd_off"][i] == pytest.approx(s["cd_mach03"])
    assert 0 < d["aero"]["cd_friction"][i] < d["aero"]["cd_off"][i]


def test_a_shipped_example_is_listed_described_and_flown(client):
    names = [d["name"] for d in client.get("/api/rocket/designs").json()["designs"]]
    assert "simple" in names
    d = client.get("/api/rocket/designs/simple", params={"motor": "Estes_C6"}).json()
    assert d["motor"] == "Estes_C6" and d["simulations"] == []
    r = client.post("/api/rocket/run", json={"params": {"design": "simple", "motor": "Estes_C6", "delay_s": 7}})
    assert r.status_code == 200, r.text
    assert r.json()["summary"]["margin_launch_cal"] == pytest.approx(d["stability"]["margin_launch_cal"], rel=1e-9)
    assert client.get("/api/rocket/designs/nothing-here").status_code == 404


# ---------------------------------------------------------------- refusals
def _freeform(points):
    return TOML.replace(TRAPEZOID, f'shape = "freeform"\ncount = 3\npoints_m = {points}\n')


def _bad_files():
    zipped = SIMPLE.read_bytes() if SIMPLE.is_file() else b"PK\x03\x04" + bytes(4000)
    bomb = (b'<?xml version="1.0"?>\n<!DOCTYPE lolz [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;">'
            b'<!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;">]>\n<openrocket><rocket>&lol3;</rocket></openrocket>')
    assert TRAPEZOID in TOML
    return {
        "truncated zip": ("cut.ork", zipped[: len(zipped) // 3], "truncated"),
        "entity bomb": ("bomb.ork", bomb, "entities"),
        "negative length": ("neg.toml", TOML.replace("length_m = 0.3\n", "length_m = -0.3\n", 1).encode(),
                            "length_m = -0.3"),
        "zero fin span": ("flat.toml", TOML.replace("span_m = 0.03", "span_m = 0.0").encode(), "span_m = 0.0"),
        "crossing fin": ("cross.toml", _freeform("[[0.0, 0.0], [0.04, 0.03], [0.01, 0.03], [0.05, 0.0]]").encode(),
                         "cross"),
        "not a design": ("photo.ork", b"\x89PNG\r\n\x1a\n" + bytes(200), "XML"),
        "one line naming a path": ("path.toml", b"/etc/passwd", "valid TOML"),
        "another format": ("rocket.rkt", b"<rocket/>", "filename"),
        "empty": ("empty.ork", b"", "empty"),
    }


BAD = _bad_files()


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_malformed_file_is_one_line_naming_the_problem(client, case):
    name, data, words = BAD[case]
    r = upload(client, data, name)
    assert r.status_code == 422, r.text
    text = msg(r)
    assert words in text and "\n" not in text and "Traceback" not in text


def test_an_oversized_upload_is_refused(client):
    r = upload(client, b"<openrocket>" + b" " * MAX_DESIGN_BYTES, "big.ork")
    assert r.status_code == 413
    assert msg(r) == f"request body larger than {MAX_DESIGN_BYTES} bytes"
    # the other routes keep their small limit
    assert client.post("/api/rocket/run", content=b"{" + b" " * 100_000 + b"}",
                       headers={"content-type": "application/json"}).status_code == 413


@pytest.mark.parametrize("design", ["../etc/passwd", "/tmp/x.ork", "x.ork", "README.md", "src",
                                    "design-0123456789abcdef01234567"])
def test_a_run_names_only_shipped_or_uploaded_designs(client, design):
    r = client.post("/api/rocket/run", json={"params": {"design": design}})
    assert r.status_code == 422
    d = r.json()["detail"][0]
    assert d["field"] == "design" and "uploaded to this server" in d["msg"]


def test_a_stored_simulations_motor_is_held_to_the_offered_names(client):
    """A name inside an uploaded file (here a stored simulation's motor) never reaches the filesystem."""
    from motionsim.models.rocket.design import flight

    r = upload(client, SIMPLE.read_bytes(), "tampered.ork")
    key = r.json()["design"]
    motor = flight.load_design(key).simulations[0].motors[0]
    motor.designation = "../../../../etc/passwd"
    r = client.post("/api/rocket/run", json={"params": {"design": key, "simulation": "1"}})
    assert r.status_code == 200  # the name is no motor of the database: the curve's digest flies
    motor.digest = "../../../../etc/passwd"
    r = client.post("/api/rocket/run", json={"params": {"design": key, "simulation": "1"}})
    assert r.status_code == 422
    d = r.json()["detail"][0]
    assert d["field"] == "motor" and "etc/passwd" in d["msg"] and "offers" in d["msg"]


def test_the_oldest_upload_is_forgotten_beyond_the_limit(client, monkeypatch):
    from motionsim.web import designs

    import collections

    monkeypatch.setattr(designs, "MAX_UPLOADS", 2)
    monkeypatch.setattr(designs, "_uploads", collections.OrderedDict())   # the other tests' uploads stay
    keys = [upload(client, TOML.encode(), f"keep{k}.toml").json()["design"] for k in range(3)]
    assert len(set(keys)) == 3
    assert client.get(f"/api/rocket/designs/{keys[0]}").status_code == 404
    assert client.post("/api/rocket/run", json={"params": {"design": keys[0]}}).status_code == 422
    assert client.get(f"/api/rocket/designs/{keys[2]}").status_code == 200


# ---------------------------------------------------------------- the page, in a browser
from test_web_browser import browser, page, server  # noqa: E402,F401  (the browser tests' own fixtures)


@pytest.mark.browser
def test_the_rocket_page_uploads_draws_and_flies_a_design(server, page):  # noqa: F811
    page.goto(server + "/rocket", wait_until="networkidle")
    page.wait_for_function("window.simRuns >= 1", timeout=60_000)
    page.set_input_files("#design-file", str(SIMPLE))
    page.wait_for_selector("#design-view polygon.part")
    assert int(page.get_attribute("#design-view", "data-shapes")) >= 5
    assert page.locator("#design-view circle.cg").count() == 1 and page.locator("#design-view circle.cp").count() == 1
    assert "Stability margin at launch (cal)" in page.text_content("#design-marks")
    assert page.locator("#design-sim option").count() == 6          # "(choose one)" and the five
    page.select_option("#design-sim", label="5: Simulation 5")
    page.wait_for_selector("#design-stored-table")
    assert page.input_value("select[name=motor]") == "Estes C6-7"   # the file's motor, added to the list
    assert page.input_value("input[name=delay_s]") == "7"
    assert page.input_value("input[name=rod_length_m]") == "1"
    page.click("#run")
    page.wait_for_function("window.simRuns >= 2", timeout=60_000)
    apogee = float(page.text_content('.figure[data-key="apogee_m"] .v'))
    assert apogee == pytest.approx(319.75, rel=0.03)
    margin = page.locator('.figure[data-key="margin_rod_cal"]')
    assert margin.locator(".k").text_content() == "Stability margin at rod exit (cal)"
    assert 1.0 < float(margin.locator(".v").text_content()) < 3.5
    assert "rod exit" in page.text_content("#design-marks")
    page.locator("#cd-plot .scatterlayer .trace").first.wait_for(timeout=20_000)
    assert page.locator("#cd-plot .scatterlayer .trace").count() == 4
    from test_web_browser import shot

    shot(page, "rocket_design")
    assert page.errors == []
