"""Physical sanity at the edges: nonsense is refused with a reason (InputError, CLI exit code 2).

One test per case per program: negative mass, zero diameter, a step longer than the end
time (or so short the run cannot be stored), a table that is not increasing.
"""

import pytest

from motionsim.core.errors import InputError


def _refused(run_cli, *argv, names):
    rc, out, err = run_cli(*argv)
    assert rc == 2, (argv, rc, out, err)
    assert "Traceback" not in err
    last = err.strip().splitlines()[-1]
    assert last.startswith("motionsim: error:"), err
    assert any(n in last for n in names), (names, last)
    return last


# ---- a step that cannot be taken -----------------------------------------------------------

@pytest.mark.parametrize("argv", [
    ("rocket", "--dt", "1e-12"),
    ("boat", "--dt", "1e-12", "--t-end", "1"),
    ("classic", "boat", "--dt", "1e-12"),
])
def test_step_so_short_the_run_cannot_be_stored_is_refused(run_cli, argv):
    """Was a numpy MemoryError traceback (petabytes asked for); now: the shortest accepted step."""
    last = _refused(run_cli, *argv, names=["dt"])
    assert "at least" in last and "steps" in last


def test_core_refuses_too_many_steps():
    from motionsim.core.simulate import MAX_STEPS, check_step

    check_step(1.0 / MAX_STEPS, 0.0, 1.0)  # the limit itself is accepted
    with pytest.raises(InputError) as e:
        check_step(0.5 / MAX_STEPS, 0.0, 1.0)
    assert e.value.field == "dt"


def test_boat_absurd_wave_period_is_refused(run_cli):
    """Was a ZeroDivisionError traceback (deep-water wavenumber underflowed to 0 at 1e162 s)."""
    _refused(run_cli, "boat", "--period", "1e162", "--t-end", "0.5", names=["--period"])
    _refused(run_cli, "boat", "--spectrum", "pm", "--tp", "1e162", "--t-end", "0.5", names=["--tp"])


# ---- tables that are not increasing -----------------------------------------------------

RSE = """<engine-database><engine-list>
<engine code="T1" dia="18." len="70." initWt="20" propWt="10" delays="0,3" mfg="Test"><data>
{rows}
</data></engine></engine-list></engine-database>"""


@pytest.mark.parametrize("rows, field", [
    ('<eng-data t="0.1" f="5"/><eng-data t="0.05" f="3"/><eng-data t="0.2" f="0"/>', "eng-data t"),  # time back
    ('<eng-data t="0.1" f="5"/><eng-data t="0.1" f="3"/><eng-data t="0.2" f="0"/>', "eng-data t"),   # time repeated
    ('<eng-data t="0.1" f="-5"/><eng-data t="0.2" f="0"/>', "eng-data f"),                          # negative thrust
    ('<eng-data t="0.1" f="nan"/><eng-data t="0.2" f="0"/>', "eng-data f"),
    ('', "eng-data"),                                                                                # no rows (was IndexError)
])
def test_rse_motor_bad_curve_is_refused(tmp_path, rows, field):
    from motionsim.models.rocket.motors import read_rse

    f = tmp_path / "m.rse"
    f.write_text(RSE.format(rows=rows))
    with pytest.raises(InputError) as e:
        read_rse(f)
    assert e.value.field.startswith(field) and "m.rse" in str(e.value)


@pytest.mark.parametrize("attr, field", [('dia="0."', "dia"), ('initWt="-20"', "initWt"), ('propWt="30"', "propWt")])
def test_rse_motor_bad_sizes_are_refused(tmp_path, attr, field):
    from motionsim.models.rocket.motors import read_rse

    text = RSE.format(rows='<eng-data t="0.1" f="5"/><eng-data t="0.2" f="0"/>')
    key = attr.split("=")[0]
    import re

    text = re.sub(key + r'="[^"]*"', attr, text)
    f = tmp_path / "m.rse"
    f.write_text(text)
    with pytest.raises(InputError) as e:
        read_rse(f)
    assert e.value.field.startswith(field)


def test_eng_motor_time_not_increasing_is_refused(tmp_path, run_cli):
    f = tmp_path / "back.eng"
    f.write_text("X1 18 70 0-3 0.01 0.02 Test\n0.1 5\n0.05 3\n0.2 0\n")
    last = _refused(run_cli, "rocket", "--motor", str(f), names=["time (s)"])
    assert "back.eng line 3" in last


# ---- files that are not text --------------------------------------------------------------

def test_rocket_toml_not_utf8_is_refused(tmp_path, run_cli):
    """Was a UnicodeDecodeError traceback from tomllib."""
    f = tmp_path / "r.toml"
    f.write_bytes(b"dry_mass = 0.04\n\x80\xff\n")
    last = _refused(run_cli, "rocket", str(f), names=["config"])
    assert "UTF-8" in last


def test_boat_hull_csv_not_utf8_is_refused(tmp_path, run_cli):
    """Was a UnicodeDecodeError traceback from Path.read_text."""
    f = tmp_path / "h.csv"
    f.write_bytes(b"x,draft\n0,0.3\n\x80,1\n")
    last = _refused(run_cli, "boat", "--hull", str(f), "--t-end", "0.5", names=["hull"])
    assert "UTF-8" in last


def test_suspension_huge_random_road_is_refused(run_cli):
    """Was a numpy MemoryError traceback (37 GiB asked for a 1e9 m ISO road)."""
    _refused(run_cli, "suspension", "--road", "iso-c", "--road-length", "1e9", "--t-end", "0.5", names=["road_length_m"])


def test_classic_suspension_step_too_short_is_refused(run_cli):
    """Was a hang: a Python loop counted 1e13 steps before running."""
    last = _refused(run_cli, "classic", "suspension", "--dt", "1e-12", names=["--dt"])
    assert "at least" in last
    rc, out, err = run_cli("classic", "suspension", "--format", "csv")  # the listing itself still runs
    assert rc == 0 and out.startswith("t_s,")


def test_suspension_washboard_with_a_billion_cycles_is_refused(run_cli):
    """Was a numpy MemoryError traceback (477 GiB for the table)."""
    _refused(run_cli, "suspension", "--road", "washboard:cycles=1e9", "--t-end", "0.5", names=["road"])
    _refused(run_cli, "classic", "suspension", "--road", "washboard:cycles=1e9", names=["road"])


def test_lander_replay_of_a_directory_or_binary_is_refused(tmp_path, run_cli, monkeypatch):
    """Was an IsADirectoryError traceback."""
    pytest.importorskip("motionsim.models.lander")
    monkeypatch.setenv("MOTIONSIM_HOME", str(tmp_path / "home"))
    (tmp_path / "d.json").mkdir()
    _refused(run_cli, "lander", "--replay", str(tmp_path / "d.json"), "--fast", "--no-logbook", names=["--replay"])
    (tmp_path / "b.json").write_bytes(b"\x80\xff")
    _refused(run_cli, "lander", "--replay", str(tmp_path / "b.json"), "--fast", "--no-logbook", names=["--replay"])


@pytest.mark.parametrize("prefix", [("lander",), ("classic", "lander")])
def test_lander_negative_seed_is_refused(run_cli, prefix):
    """Was a numpy ValueError traceback (expected non-negative integer)."""
    pytest.importorskip("motionsim.models.lander")
    _refused(run_cli, *prefix, "--seed", "-1", "--fast", "--autopilot", names=["--seed"])


def test_lander_scenario_file_directory_or_binary_is_refused(tmp_path, run_cli, monkeypatch):
    """Was an IsADirectoryError traceback."""
    pytest.importorskip("motionsim.models.lander")
    monkeypatch.setenv("MOTIONSIM_HOME", str(tmp_path / "home"))
    (tmp_path / "d.toml").mkdir()
    _refused(run_cli, "lander", "--scenario-file", str(tmp_path / "d.toml"), "--fast", "--no-logbook",
             names=["--scenario-file"])
    (tmp_path / "b.toml").write_bytes(b"\x80\xff")
    _refused(run_cli, "lander", "--scenario-file", str(tmp_path / "b.toml"), "--fast", "--no-logbook",
             names=["--scenario-file"])


@pytest.mark.parametrize("argv", [("boat", "--t-end", "0.5"), ("suspension", "--t-end", "0.5"),
                                  ("rocket", "--t-end", "1")])
def test_out_naming_a_directory_is_refused(tmp_path, run_cli, monkeypatch, argv):
    """Was an IsADirectoryError traceback from os.replace (and EBUSY for --record .); now refused
    before the run, naming the flag."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "dir.csv").mkdir()
    _refused(run_cli, *argv, "--out", "dir.csv", names=["--out = 'dir.csv'"])


def test_atomic_write_refuses_a_directory(tmp_path):
    from motionsim.io import atomic_write

    with pytest.raises(InputError):
        atomic_write(tmp_path, "x")
    assert tmp_path.is_dir()


def test_a_written_file_gets_the_umask_s_permissions_and_a_replaced_one_keeps_its_own(tmp_path):
    """Were 0600 whatever the umask (tempfile.mkstemp's temporary file, renamed into place): every
    CSV, JSON, plot and sweep output was unreadable to anyone else, and replacing a file reset its
    permissions."""
    import os
    import stat

    from motionsim.io import atomic_write

    old = os.umask(0o022)
    try:
        atomic_write(tmp_path / "new.csv", "a,b\n")
        assert stat.S_IMODE(os.stat(tmp_path / "new.csv").st_mode) == 0o644
        os.umask(0o077)
        atomic_write(tmp_path / "private.csv", "a,b\n")
        assert stat.S_IMODE(os.stat(tmp_path / "private.csv").st_mode) == 0o600
        os.chmod(tmp_path / "new.csv", 0o640)
        atomic_write(tmp_path / "new.csv", "c,d\n")  # replaced under umask 077: keeps its 0640
        assert stat.S_IMODE(os.stat(tmp_path / "new.csv").st_mode) == 0o640
        assert (tmp_path / "new.csv").read_text() == "c,d\n"
        os.chmod(tmp_path / "new.csv", 0o444)  # read-only: replaced all the same (its folder is writable), still 0444
        atomic_write(tmp_path / "new.csv", "e,f\n")
        assert stat.S_IMODE(os.stat(tmp_path / "new.csv").st_mode) == 0o444
        assert (tmp_path / "new.csv").read_text() == "e,f\n"
    finally:
        os.umask(old)
    assert sorted(f.name for f in tmp_path.iterdir()) == ["new.csv", "private.csv"]  # no temporary left


def test_jump_out_json_is_written(tmp_path, run_cli):
    """Was a TypeError traceback (the Course object on meta is not JSON)."""
    import json

    f = tmp_path / "j.json"
    rc, out, err = run_cli("jump", "--out", str(f), "--json")
    assert rc == 0, err
    assert json.loads(f.read_text())["trajectory"]["t"]


def test_suspension_absurd_body_mass_is_refused(run_cli):
    """Was a LinAlgError (a 500 in the web app) at 1.8e307 kg."""
    _refused(run_cli, "suspension", "--mass", "1.8e307", "--t-end", "0.5", names=["body_mass_kg"])
