"""RASP .eng parser over the shipped files and over malformed files."""

import numpy as np
import pytest

from motionsim.core.errors import InputError
from motionsim.data import path
from motionsim.models.rocket.motors import load_motor, parse_eng, read_eng, shipped_names

# (file, designation, delays, propellant kg, total kg, maker, total impulse N s, peak N, burnout s)
# figures of data/motors/README.md (trapezoid rule with the implied (0, 0) point)
SHIPPED = [
    ("Estes_C6.eng", "C6", (0.0, 3.0, 5.0, 7.0), 0.0108, 0.0231, "Estes", 8.82, 14.09, 1.86),
    ("Estes_C6-0_thrustcurve2015.eng", "C6-0", (), 0.01248, 0.0227, "E", 10.02, 11.635, 2.024),
    ("Estes_A8.eng", "A8", (3.0, 5.0), 0.0033, 0.01635, "Estes", 2.32, 9.73, 0.73),
    ("Estes_B6-0.eng", "B6-0", (0.0,), 0.0056, 0.0156, "E", 4.33, 12.149, 0.857),
]


@pytest.mark.parametrize("fname,des,delays,prop,total,maker,impulse,peak,burn", SHIPPED)
def test_shipped_eng_files(fname, des, delays, prop, total, maker, impulse, peak, burn):
    (m,) = read_eng(path("motors", fname))
    assert m.designation == des
    assert m.diameter_m == pytest.approx(0.018) and m.length_m == pytest.approx(0.070)
    assert m.delays == delays
    assert m.plugged == (fname.startswith("Estes_C6-0"))
    assert m.propellant_kg == pytest.approx(prop) and m.total_kg == pytest.approx(total)
    assert m.maker == maker
    assert m.time[0] == 0.0 and m.thrust[0] == 0.0          # (0, 0) implied
    assert m.thrust[-1] == 0.0                                # zero-thrust last row
    assert round(m.total_impulse, 2) == pytest.approx(impulse, abs=0.005)
    assert m.peak_thrust == pytest.approx(peak)
    assert m.burnout_time == pytest.approx(burn)


def test_estes_c6_figures_of_the_issue():
    m = load_motor("Estes_C6")                    # a shipped name resolves to data/motors/Estes_C6.eng
    assert f"{m.total_impulse:.2f}" == "8.82"
    assert m.burnout_time == 1.86
    assert m.time.size == 25                     # 24 rows in the file + the implied (0, 0)
    assert m.peak_time == pytest.approx(0.192)
    assert m.impulse_class == "C"


def test_mass_falls_in_proportion_to_impulse():
    m = load_motor("Estes_C6")
    assert m.mass_at(0.0) == pytest.approx(0.0231)
    assert m.mass_at(m.burnout_time) == pytest.approx(0.0231 - 0.0108)
    # find the time when half the impulse is delivered: half the propellant is gone
    ts = np.linspace(0, 1.86, 20001)
    t_half = ts[np.searchsorted(m.impulse_at(ts), m.total_impulse / 2)]
    assert m.mass_at(t_half) == pytest.approx(0.0231 - 0.0054, abs=2e-6)
    # impulse_at is the exact integral of the linear interpolation
    fine = np.linspace(0, 1.0, 200001)
    assert m.impulse_at(1.0) == pytest.approx(np.trapezoid(m.thrust_at(fine), fine), rel=1e-6)


def test_seed_c6_builtin():
    m = load_motor("seed-c6")
    assert m.total_impulse == pytest.approx(10.01, abs=1e-9)   # 0 N at 1.7 s (SEED-NOTES)
    assert m.burnout_time == pytest.approx(1.7)
    assert m.propellant_kg == pytest.approx(0.0458 - 0.0333)
    assert m.thrust[0] == 5.6                                  # listing's table as printed: no implied (0, 0)


def test_rse_file_reads():
    m = load_motor("Estes_B6")
    assert m.designation == "B6" and m.delays == (0.0, 2.0, 4.0, 6.0)
    assert m.total_impulse == pytest.approx(4.328, abs=0.01)


def test_crlf_and_several_motors_per_file():
    text = ("; two motors\n"
            "A1 13 50 3-P 0.001 0.005 Test\n0.1 2\n0.5 0\n"
            "; the second\n"
            "B2 18 70 P 0.002 0.010 Test Co\n0.2 4\n0.4 3\n1.0 0\n")
    lf = parse_eng(text, "two.eng")
    crlf = parse_eng(text.replace("\n", "\r\n"), "two.eng")
    assert [m.designation for m in lf] == ["A1", "B2"] == [m.designation for m in crlf]
    assert lf[1].maker == "Test Co" and lf[1].plugged and lf[0].delays == (3.0,)
    assert lf[0].total_impulse == pytest.approx(0.5 * 0.1 * 2 + 0.5 * 0.4 * 2)
    for a, b in zip(lf, crlf):
        assert np.array_equal(a.time, b.time) and np.array_equal(a.thrust, b.thrust)
    assert load_motor.__doc__  # names, paths and file:DESIGNATION are documented


GOOD_HEADER = "C6 18 70 0-3-5-7 0.0108 0.0231 Estes"
MALFORMED = [
    # (text, line number named, words in the message)
    (";c\n;c\nC6 18 70 0-3 0.0108 Estes\n0.1 1\n0.2 0\n", 3, "7 fields"),
    (f"{GOOD_HEADER}\n0.1 4\n0.2 abc\n0.3 0\n", 3, "thrust (N)"),
    (f"{GOOD_HEADER}\n0.1 4\n0.3 5\n0.2 3\n0.4 0\n", 4, "after the previous"),
    (f"{GOOD_HEADER}\n0.1 4\n0.2 3\n", 3, "zero thrust"),
    (f";x\n0.1 4\n{GOOD_HEADER}\n0.2 0\n", 2, "header"),
    (f"{GOOD_HEADER}\n0.1 4 7\n0.2 0\n", 2, "two numbers"),
    (f"{GOOD_HEADER}\n0.1 -4\n0.2 0\n", 2, ">= 0"),
    (";\n\nC6 18 70 0-x-5 0.0108 0.0231 Estes\n0.1 4\n0.2 0\n", 3, "delays"),
    ("C6 18 70 0-3 0.03 0.0231 Estes\n0.1 4\n0.2 0\n", 1, "total mass"),
    ("C6 zero 70 0-3 0.01 0.0231 Estes\n0.1 4\n0.2 0\n", 1, "diameter"),
    (f";a\n;b\n{GOOD_HEADER}\n", 3, "rows after the header"),
    (";only comments\n;\n", 2, "RASP .eng"),
    (f"{GOOD_HEADER}\r\n0.1 4\r\n0.2 nan\r\n0.3 0\r\n", 3, "finite"),
]


@pytest.mark.parametrize("text,line,words", MALFORMED)
def test_malformed_files_name_their_line(tmp_path, text, line, words):
    f = tmp_path / "bad.eng"
    f.write_bytes(text.encode())
    with pytest.raises(InputError) as exc:
        read_eng(f)
    msg = str(exc.value)
    assert f"{f} line {line}:" in msg, msg
    assert words in msg, msg


def test_malformed_motor_through_the_cli(tmp_path, run_cli):
    f = tmp_path / "bad.eng"
    f.write_text(f"{GOOD_HEADER}\n0.1 4\n0.2 x\n0.3 0\n")
    rc, out, err = run_cli("rocket", "--motor", str(f), "--json")
    assert rc == 2 and "line 3" in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1


def test_unknown_motor_lists_the_shipped_ones():
    with pytest.raises(InputError) as exc:
        load_motor("Estes_Z99")
    assert "Estes_C6" in str(exc.value) and "seed-c6" in str(exc.value)
    assert "seed-c6" in shipped_names()


def test_delay_must_be_one_of_the_motor():
    m = load_motor("Estes_C6")
    assert m.check_delay(5) == 5.0
    with pytest.raises(InputError, match="0, 3, 5, 7"):
        m.check_delay(4)
    with pytest.raises(InputError, match="plugged"):
        load_motor("Estes_C6-0_thrustcurve2015").check_delay(3)


@pytest.mark.parametrize("dt, warned", [(0.01, False), (0.0101, True), (0.02, True)])
def test_step_warning_takes_the_files_decimal_intervals(run_cli, dt, warned):
    """Estes_A8's shortest interval is 0.01 s (0.236 - 0.226, 0.00999999999999998 in binary): a step
    of 0.01 s resolves it and is not warned about; a longer one is."""
    import json

    rc, out, err = run_cli("rocket", "--motor", "Estes_A8", "--dt", str(dt), "--json")
    assert rc == 0, err
    warnings = [w for w in json.loads(out).get("warnings", []) + err.splitlines() if "shortest interval" in w]
    assert bool(warnings) is warned, warnings
