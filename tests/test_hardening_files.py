"""Files at the edges (issue 28, items 4-6): every write fails cleanly, the logbook never costs a flight,
and input files are regular files of a bounded size.

* an output target that cannot be written (a folder, '', a missing parent folder, /proc, a read-only
  folder) is refused with one line and exit 2 before any work, and nothing is created;
* the temporary files killed writers leave beside an output are removed by the next write of it;
* a lander flight with a read-only, corrupt, truncated, foreign or locked logbook still prints its
  result (exit 0) and says "logbook not written: ..." in one line; ``motionsim logbook`` exits 2;
* FIFOs, devices, folders, huge, binary and unreadable files and CSV fields over the csv module's limit,
  given to any reader of input files, are one line and exit 2, at once.

The permission cases run as a user without root's powers (the ``as_user`` fixture, tests/unprivileged.py).
"""

from __future__ import annotations

import json
import os
import shutil
import sqlite3
import threading
import time
import uuid

import pytest

LANDER = ["lander", "--start", "classic", "--seed", "1", "--autopilot", "--fast", "--json"]

# every kind of output target: (argv before the target, the flag, the target's suffix)
TARGETS = {
    "out": (["jump", "--over", "4", "buses", "--out"], "--out", ".csv"),
    "plot": (["jump", "--over", "4", "buses", "--plot"], "--plot", ".png"),
    "record": ([*LANDER, "--no-logbook", "--record"], "--record", ".json"),
    "export": (["logbook", "--export", "1", "--out"], "--out", ".json"),
    "sweep": (["sweep", "reference", "--param", "k=1:2:1", "--no-progress", "--out"], "--out", ".csv"),
}


def _one_line_refusal(rc, out, err, flag):
    assert rc == 2, (rc, out, err)
    assert out == "" and "Traceback" not in err, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"motionsim: error: {flag} = "), err
    return lines[0]


@pytest.fixture
def in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MOTIONSIM_HOME", str(tmp_path / "home"))
    return tmp_path


# ---- outputs -----------------------------------------------------------------------------------

@pytest.mark.parametrize("kind", list(TARGETS))
@pytest.mark.parametrize("target", ["", "folder", "folder/", "missing/x", "/proc/x", "/TOP/deeper/x"])
def test_an_output_that_cannot_be_written_is_refused_before_the_work(run_cli, in_tmp, kind, target):
    """A missing folder was made silently, even at /."""
    argv, flag, ext = TARGETS[kind]
    (in_tmp / f"folder{ext}").mkdir()
    top = f"/motionsim-test-{uuid.uuid4().hex[:12]}"
    name = target.replace("/TOP", top)
    name = name + ext if name and not name.endswith("/") else name.replace("folder", f"folder{ext}")
    before = sorted(os.listdir(in_tmp))
    try:
        rc, out, err = run_cli(*argv, name)
        made_at_top = os.path.exists(top)
    finally:
        shutil.rmtree(top, ignore_errors=True)
    line = _one_line_refusal(rc, out, err, flag)
    assert sorted(os.listdir(in_tmp)) == before and not made_at_top, "a file or folder was made"
    if "missing" in target or "TOP" in target:
        assert "does not exist: create it first" in line


def test_a_sweep_into_a_folder_is_refused_before_it_runs(run_cli, in_tmp, monkeypatch):
    """Was an IsADirectoryError after the whole sweep ran."""
    import motionsim.sweep

    def no_sweep(*a, **k):
        raise AssertionError("the sweep was planned before its output was checked")

    monkeypatch.setattr(motionsim.sweep, "plan", no_sweep)
    (in_tmp / "res.csv").mkdir()
    _one_line_refusal(*run_cli(*TARGETS["sweep"][0], "res.csv"), "--out")
    (in_tmp / "t.trajectories.csv").mkdir()  # the trajectories beside the results, too
    _one_line_refusal(*run_cli(*TARGETS["sweep"][0], "t.csv", "--trajectories", "0"), "--out")


def test_a_device_as_output_is_refused(run_cli, in_tmp):
    """An atomic write would have replaced the device node (as root: /dev/null itself)."""
    os.mkfifo("pipe.json")
    line = _one_line_refusal(*run_cli(*TARGETS["record"][0], "pipe.json"), "--record")
    assert "device, FIFO or socket" in line
    assert os.path.exists("pipe.json") and not os.path.isfile("pipe.json")


@pytest.mark.parametrize("kind", list(TARGETS))
def test_a_read_only_folder_is_refused_as_a_user_sees_it(as_user, kind):
    argv, flag, ext = TARGETS[kind]
    ro = as_user.home / "ro"
    ro.mkdir()
    as_user.own(ro)
    ro.chmod(0o555)
    line = _one_line_refusal(*as_user.run(*argv, f"ro/x{ext}"), flag)
    assert "a folder that can be written (Permission denied)" in line, line
    assert os.listdir(ro) == []


def test_stale_temporary_files_of_an_output_are_removed_by_its_next_write(run_cli, in_tmp):
    from motionsim.io import _HOST

    gone = 2**22 + 12345                                           # a process id above any pid_max
    dead = in_tmp / f".j.csv.{gone}-{_HOST}-0badc0de.tmp"          # a writer of this machine that is gone
    old = in_tmp / ".j.csv.1a2b3c4d.tmp"                           # the old naming, a day old
    live = in_tmp / f".j.csv.{os.getppid()}-{_HOST}-00c0ffee.tmp"  # a writer still running: kept
    remote = in_tmp / f".j.csv.{gone}-0f0f0f-0badc0de.tmp"         # another machine's writer, fresh: kept
    other = in_tmp / f".k.csv.{gone}-{_HOST}-0badc0de.tmp"         # another output's: not this write's business
    for p in (dead, old, live, remote, other):
        p.write_bytes(b"x" * 1000)
    os.utime(old, (time.time() - 86400, time.time() - 86400))
    rc, _, err = run_cli("jump", "--over", "4", "buses", "--out", "j.csv")
    assert rc == 0, err
    assert sorted(p.name for p in in_tmp.iterdir() if p.is_file()) == sorted(["j.csv", live.name, remote.name, other.name])


# ---- the logbook -------------------------------------------------------------------------------

def _flight_logged(run_cli, expect_logged: bool):
    rc, out, err = run_cli(*LANDER)
    assert rc == 0, err
    s = json.loads(out)
    assert s["outcome"] and s["touchdown_speed_mps"] is not None
    notes = [ln for ln in err.splitlines() if ln.startswith("logbook not written: ")]
    assert "Traceback" not in err
    if expect_logged:
        assert s.get("logbook_id") and not notes, err
    else:
        assert "logbook_id" not in s and len(notes) == 1, err
    return notes


def _a_logbook(home, flights=3):
    from motionsim import logbook

    path = home / "logbook.sqlite"
    for i in range(flights):
        logbook.add_flight({"scenario": "fair", "seed": i, "score": i}, {"inputs": [[0, 1, 0]] * 2000}, path=path)
    con = sqlite3.connect(str(path))
    con.execute("PRAGMA wal_checkpoint(TRUNCATE)")
    con.close()
    return path


def _corrupt(path):
    path.write_bytes(b"this is no database at all\n" * 100)


def _truncated(path):
    data = _a_logbook(path.parent, flights=20).read_bytes()
    path.write_bytes(data[: len(data) // 3])


def _foreign(path):
    con = sqlite3.connect(str(path))
    con.execute("CREATE TABLE flights (id INTEGER PRIMARY KEY, airline TEXT)")
    con.commit()
    con.close()


@pytest.mark.parametrize("spoil", [_corrupt, _truncated, _foreign], ids=["corrupt", "truncated", "foreign-schema"])
def test_a_spoilt_logbook_costs_the_flight_nothing(run_cli, in_tmp, spoil):
    home = in_tmp / "home"
    home.mkdir()
    spoil(home / "logbook.sqlite")
    (note,) = _flight_logged(run_cli, expect_logged=False)
    assert str(home / "logbook.sqlite") in note
    rc, out, err = run_cli("logbook", "--json")
    assert rc == 2 and out == "" and len(err.strip().splitlines()) == 1 and "logbook.sqlite" in err, err


def test_a_locked_logbook_is_waited_for_briefly_then_skipped(run_cli, in_tmp, monkeypatch):
    from motionsim import logbook

    monkeypatch.setattr(logbook, "LOCK_WAIT_S", 0.5)
    path = _a_logbook(in_tmp / "home", flights=1)
    holder = sqlite3.connect(str(path), isolation_level=None, check_same_thread=False)
    holder.execute("BEGIN EXCLUSIVE")
    try:
        t0 = time.monotonic()
        (note,) = _flight_logged(run_cli, expect_logged=False)
        assert time.monotonic() - t0 >= 0.5 and "locked" in note, note
        # a lock released while the flight waits: the flight is logged
        monkeypatch.setattr(logbook, "LOCK_WAIT_S", 10.0)
        threading.Timer(0.3, lambda: holder.execute("COMMIT")).start()
        _flight_logged(run_cli, expect_logged=True)
    finally:
        holder.close()


def test_an_empty_motionsim_home_is_refused_not_the_real_home(run_cli, in_tmp, monkeypatch):
    monkeypatch.setenv("MOTIONSIM_HOME", "")
    monkeypatch.setenv("HOME", str(in_tmp / "realhome"))
    (note,) = _flight_logged(run_cli, expect_logged=False)
    assert "MOTIONSIM_HOME is set but empty" in note
    rc, out, err = run_cli("logbook")
    assert rc == 2 and out == "" and "MOTIONSIM_HOME is set but empty" in err
    assert not (in_tmp / "realhome").exists()


@pytest.mark.parametrize("argv", [["logbook", "--limit", "9223372036854775808"], ["logbook", "--limit", "0"],
                                  ["logbook", "--export", "9223372036854775808"]])
def test_logbook_numbers_out_of_range(run_cli, in_tmp, argv):
    _a_logbook(in_tmp / "home", flights=1)
    _one_line_refusal(*run_cli(*argv), argv[1])


def test_a_read_only_logbook_as_a_user_sees_it(as_user):
    """The user's own logbook made read-only (0444 in a 0555 folder): the flight prints, the note says so,
    and ``motionsim logbook`` still lists it; an unreadable one (0000): ``motionsim logbook`` exits 2 in one line."""
    home = as_user.home / "motionsim"
    home.mkdir()
    path = _a_logbook(home, flights=1)
    for p in home.iterdir():
        as_user.own(p)
        p.chmod(0o444)
    as_user.own(home)
    home.chmod(0o555)
    rc, out, err = as_user.run(*LANDER)
    assert rc == 0, err
    s = json.loads(out)
    assert s["outcome"] and "logbook_id" not in s
    notes = [ln for ln in err.splitlines() if ln.startswith("logbook not written: ")]
    assert len(notes) == 1 and "Traceback" not in err, err
    rc, out, err = as_user.run("logbook", "--json")   # still read (read-only, without its WAL index)
    assert rc == 0 and [r["seed"] for r in json.loads(out)] == [0], err
    path.chmod(0o000)
    rc, out, err = as_user.run("logbook")
    assert rc == 2 and out == "" and len(err.strip().splitlines()) == 1, err
    assert err.startswith("motionsim: error: ") and "logbook.sqlite" in err


# ---- input files -------------------------------------------------------------------------------

# every reader of input files: (argv with {} for the file, the suffix, the error's field, text or not)
READERS = {
    "motor": (["rocket", "--motor", "{}", "--json"], ".eng", "--motor"),
    "hull": (["boat", "--hull", "{}", "--t-end", "1"], ".csv", "--hull"),
    "road": (["suspension", "--road", "{}", "--t-end", "1"], ".csv", None),
    "wind": (["rocket", "--wind-profile", "{}", "--json"], ".csv", None),
    "design": (["rocket", "--design", "{}", "--json"], ".toml", None),
    "config": (["rocket", "fly", "{}", "--json"], ".toml", None),
    "scenario": (["lander", "--scenario-file", "{}", "--fast", "--json"], ".toml", "--scenario-file"),
    "replay": (["lander", "--replay", "{}", "--fast", "--json"], ".json", "--replay"),
    "inputs": (["classic", "lander", "--inputs", "{}", "--fast"], ".csv", "--inputs"),
}
CSV_READERS = ("hull", "road", "wind", "inputs")


def _argv(name, path):
    return [a.replace("{}", str(path)) for a in READERS[name][0]]


def _refused_at_once(run_cli, name, path, *phrases):
    t0 = time.monotonic()
    rc, out, err = run_cli(*_argv(name, path))
    assert rc == 2 and out == "" and "Traceback" not in err, (rc, out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("motionsim: error: "), err
    field = READERS[name][2]
    assert field is None or lines[0].startswith(f"motionsim: error: {field} = "), lines[0]
    # (the design's reader takes regular files only already: "an existing .ork or .toml file")
    assert any(p in lines[0] for p in (*phrases, "an existing .ork or .toml file")), lines[0]
    assert time.monotonic() - t0 < 30


@pytest.mark.parametrize("name", list(READERS))
def test_a_fifo_is_refused_at_once(run_cli, in_tmp, name):
    """Was blocked for ever waiting for a writer."""
    fifo = in_tmp / f"pipe{READERS[name][1]}"
    os.mkfifo(fifo)
    unblock = threading.Timer(20, lambda: open(fifo, "wb").close())  # a reader stuck in open() fails the test
    unblock.daemon = True
    unblock.start()
    try:
        _refused_at_once(run_cli, name, fifo, "device, FIFO or socket")
    finally:
        unblock.cancel()


@pytest.mark.parametrize("name", list(READERS))
def test_a_device_a_folder_and_a_huge_file_are_refused(run_cli, in_tmp, name):
    ext = READERS[name][1]
    (in_tmp / f"zero{ext}").symlink_to("/dev/zero")   # was read until memory ran out (6 GB and growing)
    _refused_at_once(run_cli, name, in_tmp / f"zero{ext}", "device, FIFO or socket")
    (in_tmp / f"folder{ext}").mkdir()
    _refused_at_once(run_cli, name, in_tmp / f"folder{ext}", "this is a folder", "an existing")
    with open(in_tmp / f"huge{ext}", "wb") as fh:
        fh.truncate(200 * 2**20)  # sparse: no disk used
    _refused_at_once(run_cli, name, in_tmp / f"huge{ext}", "of at most", "a design file under 20 MB")


@pytest.mark.parametrize("name", CSV_READERS)
def test_a_csv_field_over_the_csv_module_s_limit_is_one_line(run_cli, in_tmp, name):
    p = in_tmp / "wide.csv"
    p.write_text("a,b\n" + "1," + "9" * 200_000 + "\n")
    _refused_at_once(run_cli, name, p, "field larger than field limit")


@pytest.mark.parametrize("name", ["inputs", "hull", "road", "wind", "scenario", "replay"])
def test_a_binary_file_is_one_line(run_cli, in_tmp, name):
    p = in_tmp / f"bin{READERS[name][1]}"
    p.write_bytes(bytes(range(256)) * 8)
    _refused_at_once(run_cli, name, p, "UTF-8", "line contains NUL", "a JSON record")


@pytest.mark.parametrize("name", list(READERS))
def test_an_unreadable_file_is_refused_as_a_user_sees_it(as_user, name):
    p = as_user.home / f"secret{READERS[name][1]}"
    p.write_text("x_m,height_m\n0,0\n")
    as_user.own(p)
    p.chmod(0o000)
    argv = _argv(name, p.name)
    rc, out, err = as_user.run(*argv)
    assert rc == 2 and out == "" and "Traceback" not in err, (rc, out, err)
    assert err.strip().splitlines()[-1].startswith("motionsim: error: ") and "Permission denied" in err, err
