"""`motionsim classic suspension` against listing 2 run by PC-BASIC in double precision (tests/golden/)."""

from pathlib import Path

import numpy as np
import pytest

GOLDEN = Path(__file__).parent / "golden"


def golden_rows(name="listing2_pcbasic.txt"):
    rows = []
    lines = (GOLDEN / name).read_text().splitlines()
    for line in lines:
        parts = line.split()
        try:
            vals = [float(p.replace("D", "E")) for p in parts]
        except ValueError:
            continue
        if len(vals) == 3:
            rows.append(vals)
    return np.array(rows), lines


def test_golden_file_is_the_listing_run_to_out_of_data():
    rows, lines = golden_rows()
    assert lines[-1].strip() == "Out of DATA in 650"
    assert len(rows) == 199 and rows[-1][0] == pytest.approx(9.95)
    assert rows[0][2] == pytest.approx(9.8 * 500 / -100000)  # P1 = 9.8 * M / K1


def test_classic_csv_matches_pcbasic_row_for_row(run_cli):
    rc, out, err = run_cli("classic", "suspension", "--format", "csv")
    assert rc == 0
    lines = out.strip().splitlines()
    assert lines[0] == "t_s,speed_mps,position_m"
    ours = np.array([[float(v) for v in ln.split(",")] for ln in lines[1:]])
    gold, _ = golden_rows()
    assert ours.shape == gold.shape  # ends at the same row (T = 9.95)
    assert np.max(np.abs(ours - gold)) < 1e-6
    assert "Out of DATA" in err and "x = 100 m" in err


def test_classic_text_ends_with_one_line(run_cli):
    rc, out, _ = run_cli("classic", "suspension")
    assert rc == 0
    lines = out.strip().splitlines()
    assert len(lines) == 200
    assert lines[-2].startswith("9.95\t")
    assert "Out of DATA" in lines[-1]


def test_classic_options_change_the_run(run_cli, tmp_path):
    road = tmp_path / "r.csv"
    road.write_text("x_m,height_m\n0,0\n5,0\n6,0.05\n20,0.05\n")
    rc, out, _ = run_cli("classic", "suspension", "--format", "csv", "--road", str(road), "--speed", "5",
                         "--dt", "0.02", "--spring", "50000", "--damper", "1000", "--mass", "400")
    assert rc == 0
    rows = np.array([[float(v) for v in ln.split(",")] for ln in out.strip().splitlines()[1:]])
    assert len(rows) == 199  # X = 5 * 0.02 * n < 20: n = 1 ... 199
    assert rows[0][2] == pytest.approx(9.8 * 400 / -50000)
    # settles on the raised road: P -> 0.05 + 9.8 M / K1
    assert rows[-1][2] == pytest.approx(0.05 - 9.8 * 400 / 50000, abs=2e-3)
    rc, _, err = run_cli("classic", "suspension", "--spring", "-100000")
    assert rc == 2 and "--spring" in err


def test_classic_matches_pcbasic_on_a_road_disturbed_from_the_start(run_cli):
    """listing2_ramp.bas: the listing with ramp_road.csv's DATA; here the copied history start matters."""
    from motionsim.cli.classic_suspension import listing_rows

    road = str(GOLDEN / "ramp_road.csv")
    rc, out, err = run_cli("classic", "suspension", "--format", "csv", "--road", road)
    assert rc == 0
    ours = np.array([[float(v) for v in ln.split(",")] for ln in out.strip().splitlines()[1:]])
    gold, lines = golden_rows("listing2_ramp_pcbasic.txt")
    assert lines[-1].strip() == "Out of DATA in 650"
    assert ours.shape == gold.shape == (59, 3)  # X = 0.5 n < 30
    assert np.max(np.abs(ours - gold)) < 1e-6
    # the same run with the history started by RK4 steps is not the listing
    rk, _ = listing_rows(road=road, method="seed-abm4-rk4start")
    assert np.max(np.abs(np.array(rk) - gold)) > 1e-4
