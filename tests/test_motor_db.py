"""The motor database by name: resolution, ambiguity, unknown names, delays, the listing, the web."""

import csv
import json

import numpy as np
import pytest

from motionsim.core.errors import InputError
from motionsim.data import path
from motionsim.models import rocket as R
from motionsim.models.rocket.motordb import entries, find_motors, motor_of_entry, resolve_motor

ESTES_C6 = "c8743ef3fa99e14a89885cbe0ead47b2"     # the database's default Estes C6 curve (delays 0-3-5-7)
H128W = "501239de7374691072270406476cb243"        # AeroTech H128W, the default curve (delays 14)
H128W_6 = "c05e1fcbf5e9a4a9a60bd58122226ca3"      # its other curve (delays 6-10-14)
A8_OF_THE_ORK = "22aec01287ea1e3b8c6f66b26fe5fea6"  # "A simple model rocket.ork", Estes A8 with delay 3


def index_rows():
    with open(path("motors-db", "index.csv"), newline="") as fh:
        return list(csv.DictReader(fh))


@pytest.mark.parametrize("spec,maker,designation,digest,delay", [
    ("C6-5", "Estes", "C6", ESTES_C6, 5.0),
    ("C6-7", "Estes", "C6", ESTES_C6, 7.0),
    ("Estes C6", "Estes", "C6", ESTES_C6, None),
    ("estes c6-3", "Estes", "C6", ESTES_C6, 3.0),
    ("H128W-14", "AeroTech", "H128W", H128W, 14.0),
    ("AeroTech H128W", "AeroTech", "H128W", H128W, None),
    ("Aerotech H128W", "AeroTech", "H128W", H128W, None),
    ("AT H128W-14", "AeroTech", "H128W", H128W, 14.0),
    ("H128W", "AeroTech", "H128W", H128W, None),
    ("H128", "AeroTech", "H128W", H128W, None),              # the common name
    ("h128w-6", "AeroTech", "H128W", H128W_6, 6.0),           # the curve that lists delay 6
    ("Estes A8-3", "Estes", "A8", A8_OF_THE_ORK, 3.0),       # OpenRocket's choice for an A8-3
    ("CTI K160-6", "Cesaroni Technology Inc.", "1526K160-6", "3304b4590e09d81f24f4cc16538f5ba1", 6.0),
    (ESTES_C6, "Estes", "C6", ESTES_C6, None),               # a digest
])
def test_names_resolve(spec, maker, designation, digest, delay):
    m = resolve_motor(spec)
    assert (m.manufacturer, m.designation, m.digest, m.name_delay) == (maker, designation, digest, delay)
    row = next(r for r in index_rows() if r["digest"] == digest and r["manufacturer"] == maker)
    assert m.delays == tuple(float(d) for d in row["delays"].split("-") if d != "P")
    assert m.total_impulse == pytest.approx(float(row["total_impulse_ns"]), rel=1e-12)
    assert (maker, designation) in [(e.manufacturer, e.designation) for e in find_motors(spec)]
    if " " in spec:  # with its manufacturer, a name is one motor
        assert [e.designation for e in find_motors(spec)] == [designation]


def test_a_digest_picks_its_curve_and_the_name_its_delay():
    m = resolve_motor("A8-3", digest=A8_OF_THE_ORK)
    assert (m.digest, m.name_delay, m.notes) == (A8_OF_THE_ORK, 3.0, ())
    unknown = resolve_motor("Estes C6", digest="0" * 32)       # not in the database: the name decides
    assert unknown.digest == ESTES_C6 and "not in the motor database" in unknown.notes[0]
    with pytest.raises(InputError, match="a delay Estes A8 lists: 3-5"):
        resolve_motor("A8-4", digest=A8_OF_THE_ORK)


def test_a_name_with_its_delay_made_by_several_takes_estes_and_says_so():
    m = resolve_motor("C6-7")   # also Apogee C6 (4-7-10) and Klima C6 (0-3-5-7-P)
    assert m.manufacturer == "Estes"
    assert "Apogee C6" in m.notes[0] and "Klima C6" in m.notes[0]
    pk = R.MODEL.pack(R.RocketParams(motor="C6-7"))
    assert any("taken to be the Estes C6" in n for n in pk.notes)


def test_the_shipped_motors_and_files_are_as_before(tmp_path):
    assert resolve_motor("seed-c6").designation == "seed-c6"
    shipped = resolve_motor("Estes_C6")
    assert shipped.source.endswith("Estes_C6.eng") and shipped.digest == ""
    assert resolve_motor(str(path("motors", "Estes_A8.eng"))).designation == "A8"
    f = tmp_path / "two.eng"
    f.write_text(path("motors", "Estes_C6.eng").read_text() + path("motors", "Estes_A8.eng").read_text())
    assert resolve_motor(f"{f}:A8").designation == "A8"
    # the database's default Estes C6 is the curve of the shipped file: the same flight
    db = resolve_motor("Estes C6")
    np.testing.assert_array_equal(db.time, shipped.time)
    np.testing.assert_array_equal(db.thrust, shipped.thrust)
    a = R.run(R.RocketParams(motor="C6-5", parachute_diameter_m=0.3)).summary
    b = R.run(R.RocketParams(motor="Estes_C6", delay_s=5, parachute_diameter_m=0.3)).summary
    assert a == b


def test_the_delay_of_the_name_is_the_ejection_delay():
    tb = 1.86
    assert R.MODEL.pack(R.RocketParams(motor="C6-5")).p[R.T_EJECT] == pytest.approx(tb + 5)
    assert R.MODEL.pack(R.RocketParams(motor="Estes C6")).p[R.T_EJECT] == pytest.approx(tb + 7)  # the longest
    assert R.MODEL.pack(R.RocketParams(motor="C6-5", delay_s=5)).p[R.T_EJECT] == pytest.approx(tb + 5)
    with pytest.raises(InputError) as e:
        R.MODEL.pack(R.RocketParams(motor="C6-5", delay_s=3))
    assert e.value.field == "delay_s" and e.value.accepted.startswith("5 s, the delay of the motor C6-5")


def test_an_ambiguous_name_lists_its_candidates_one_a_line(run_cli):
    with pytest.raises(InputError) as e:
        resolve_motor("C6")
    lines = e.value.accepted.splitlines()
    assert lines[0].startswith("one motor: 6 match, name its manufacturer too (e.g. 'Estes C6')")
    cands = [ln.strip() for ln in lines[1:]]
    assert cands == ["WECO Feuerwerk C6 (C, 7.48 N s, 18 mm, delays 0-3-5)",
                     "Estes C6 (C, 8.82 N s, 18 mm, delays 0-3-5-7)",
                     "Quest C6 (C, 9.19 N s, 18 mm, delays 0)",
                     "Southern Cross Rocketry SCR-C6 (C, 9.75 N s, 18 mm, delays 0-3-5)",
                     "Apogee C6 (C, 9.98 N s, 13 mm, delays 4-7-10)",
                     "Klima C6 (C, 9.99 N s, 18 mm, delays 0-3-5-7-P)"]
    rc, out, err = run_cli("rocket", "--motor", "C6", "--json")
    assert rc == 2 and out == ""
    assert err.startswith("motionsim: error: --motor = 'C6' is not accepted: expected one motor: 6 match")
    assert "  Apogee C6 (C, 9.98 N s, 13 mm, delays 4-7-10)" in err.splitlines()


def test_an_unknown_name_suggests_the_closest(run_cli):
    with pytest.raises(InputError) as e:
        resolve_motor("H128X")
    assert "the closest names: AeroTech H128W" in e.value.accepted
    assert e.value.accepted.startswith("a shipped motor name (seed-c6, ")
    rc, out, err = run_cli("rocket", "--motor", "Estes C7")
    assert rc == 2 and "a motor of the database (motionsim rocket motors lists them); the closest names: " in err


def test_a_delay_the_motor_does_not_list_is_refused_with_its_delays(run_cli):
    with pytest.raises(InputError) as e:
        resolve_motor("Estes C6-4")
    assert e.value.accepted == ("a delay the motor lists; none of these lists 4 s:\n"
                                "  Estes C6 (C, 8.82 N s, 18 mm, delays 0-3-5-7)")
    rc, out, err = run_cli("rocket", "--motor", "H128W-9")
    assert rc == 2 and "none of these lists 9 s" in err and "AeroTech H128W (H, 178 N s, 29 mm, delays 14)" in err


def test_every_curve_of_the_database_loads_with_the_index_figures():
    rows = index_rows()
    assert len(entries()) == len(rows) == 1405
    for e, r in zip(entries(), rows):
        m = motor_of_entry(e)
        assert (m.manufacturer, m.designation, m.digest) == (r["manufacturer"], r["designation"], r["digest"])
        assert m.total_impulse == pytest.approx(float(r["total_impulse_ns"]), rel=1e-9), e.name
        assert m.peak_thrust == float(r["peak_thrust_n"]) and m.time[-1] == float(r["burn_time_s"])
        assert m.diameter_m * 1000 == pytest.approx(float(r["diameter_mm"]))
        assert m.total_kg == float(r["launch_mass_kg"]) and m.propellant_kg == pytest.approx(float(r["propellant_kg"]))


def test_the_listing_filters_and_sorts_by_impulse(run_cli):
    rc, out, err = run_cli("rocket", "motors", "--class", "D", "--diameter", "24", "--manufacturer", "Estes", "--json")
    assert rc == 0, err
    got = json.loads(out)["motors"]
    want = sorted((r for r in index_rows() if r["default_curve"] == "true" and r["impulse_class"] == "D"
                   and float(r["diameter_mm"]) == 24 and r["manufacturer"].startswith("Estes")),
                  key=lambda r: float(r["total_impulse_ns"]))
    assert [(m["manufacturer"], m["designation"]) for m in got] == [(r["manufacturer"], r["designation"]) for r in want]
    assert [m["designation"] for m in got] == ["D12", "D11"]
    rc, out, err = run_cli("rocket", "motors", "--class", "d", "--diameter", "24", "--manufacturer", "Estes")
    assert rc == 0 and "2 motors of the motor database" in out
    assert "D12" in out and "0-3-5-7" in out and "16.8391" in out and "42.6" in out
    # every default curve once, by total impulse
    rc, out, err = run_cli("rocket", "motors", "--json")
    allm = json.loads(out)["motors"]
    assert len(allm) == 1081 and [m["total_impulse_ns"] for m in allm] == sorted(m["total_impulse_ns"] for m in allm)
    rc, out, err = run_cli("rocket", "motors", "--motor", "C6", "--json")
    assert [m["manufacturer"] for m in json.loads(out)["motors"]] == [
        "WECO Feuerwerk", "Estes", "Quest", "Southern Cross Rocketry", "Apogee", "Klima"]
    rc, out, err = run_cli("rocket", "motors", "--search", "rms-29/180", "--class", "H", "--json")
    assert {m["designation"] for m in json.loads(out)["motors"]} >= {"H128W"}


@pytest.mark.parametrize("argv,text", [
    (["--class", "Q"], "--class = 'Q' is not accepted: expected impulse classes among 1/8A, 1/4A, 1/2A, A, B"),
    (["--manufacturer", "Acme"], "--manufacturer = 'Acme' is not accepted: expected a manufacturer: AeroTech"),
    (["--wind", "3"], "motors = '--wind' is not accepted: expected only --class, --diameter (mm)"),
])
def test_the_listing_refuses_bad_filters(run_cli, argv, text):
    rc, out, err = run_cli("rocket", "motors", *argv)
    assert rc == 2 and out == "" and err.startswith("motionsim: error: " + text), err


def test_the_web_lists_the_shipped_motors_and_accepts_the_database():
    from fastapi.testclient import TestClient

    from motionsim.web.app import create_app

    with TestClient(create_app(logbook=None)) as c:
        rocket = next(p for p in c.get("/api/programs").json()["programs"] if p["name"] == "rocket")
        motor = next(p for p in rocket["params"] if p["name"] == "motor")
        assert motor["choices"] == R.shipped_names()
        ok = c.post("/api/rocket/summary", json={"params": {"motor": "C6-5", "parachute_diameter_m": 0.3}})
        assert ok.status_code == 200
        assert ok.json()["apogee_m"] == pytest.approx(
            R.run(R.RocketParams(motor="C6-5", parachute_diameter_m=0.3)).summary["apogee_m"])
        amb = c.post("/api/rocket/summary", json={"params": {"motor": "C6"}})
        assert amb.status_code == 422 and "Klima C6" in json.dumps(amb.json())
        for bad in ("README.md", "Estes.eng", "index.csv", "nope"):  # no file a request names is read
            r = c.post("/api/rocket/summary", json={"params": {"motor": bad}})
            assert r.status_code == 422 and r.json()["detail"][0]["field"] == "motor", bad
            if bad in ("README.md", "nope"):
                assert "a motor of the database" in r.json()["detail"][0]["msg"]
