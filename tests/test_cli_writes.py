"""Every file a command writes is asked for and confirmed on stderr ("wrote FILE"); --plot on every simulation subcommand.

The formats --plot accepts are the README's (.png, .svg, .pdf), and every --help says the same.
"""

from __future__ import annotations

from pathlib import Path

import pytest

# every simulation subcommand that the README says takes --plot, with small sizes (seconds each)
PLOTTING = {
    "lander": ["lander", "--start", "classic", "--seed", "1", "--autopilot", "--fast", "--no-logbook"],
    "lander-replay": None,  # built in the test from a record
    "jump": ["jump", "--over", "4", "buses"],
    "suspension": ["suspension", "--t-end", "1"],
    "suspension-compare": ["suspension", "compare", "--vehicle", "compact", "--t-end", "1"],
    "suspension-tune": ["suspension", "tune", "--springs", "1e5:2e5:2", "--dampers", "1e3:2e3:2", "--t-end", "1"],
    "rocket": ["rocket", "--t-end", "3"],
    "rocket-best-angle": ["rocket", "best-angle", "--angles", "85:95:5", "--wind", "0:2:2"],
    "rocket-dispersion": ["rocket", "dispersion", "--samples", "3", "--seed", "1"],
    "boat": ["boat", "--t-end", "2"],
    "boat-rao": ["boat", "rao", "--periods", "2:4:3"],
}


@pytest.fixture
def in_tmp(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MOTIONSIM_HOME", str(tmp_path / "home"))
    return tmp_path


def _files(folder):
    return sorted(p.name for p in Path(folder).iterdir() if p.is_file())


# every subcommand as .png; a few as .svg too (the others share the same save_figure)
@pytest.mark.parametrize("name, ext", [(k, "png") for k, v in PLOTTING.items() if v is not None]
                         + [(k, "svg") for k in ("lander", "rocket", "boat-rao")])
def test_plot_written_and_confirmed(run_cli, in_tmp, name, ext):
    rc, _, err = run_cli(*PLOTTING[name], "--plot", f"p.{ext}")
    assert rc in (0, 1), err  # `suspension tune` exits 1 when no setting meets the travel limit: still a result
    assert (in_tmp / f"p.{ext}").stat().st_size > 1000
    assert f"wrote p.{ext}" in err.splitlines()
    assert _files(in_tmp) == [f"p.{ext}"], "a file that was not asked for"


def test_lander_replay_plot(run_cli, in_tmp):
    rc, _, err = run_cli(*PLOTTING["lander"], "--record", "r.json")
    assert rc == 0 and "wrote r.json" in err.splitlines()
    rc, _, err = run_cli("lander", "--replay", "r.json", "--fast", "--plot", "replay.pdf")
    assert rc == 0 and "wrote replay.pdf" in err.splitlines()
    assert (in_tmp / "replay.pdf").read_bytes()[:4] == b"%PDF"


@pytest.mark.parametrize("name", ["lander", "jump", "suspension-compare", "rocket-best-angle", "boat-rao"])
def test_plot_refuses_other_formats(run_cli, in_tmp, name):
    rc, _, err = run_cli(*PLOTTING[name], "--plot", "x.jpg")
    assert rc == 2 and "--plot" in err and ".png, .svg or .pdf" in err
    assert _files(in_tmp) == []


@pytest.mark.parametrize("argv", [["lander"], ["jump"], ["suspension"], ["rocket"], ["boat"]])
def test_help_names_the_plot_formats(run_cli, argv):
    rc, out, _ = run_cli(*argv, "--help")
    assert rc == 0
    flat = " ".join(out.split())
    assert ".png, .svg or .pdf" in flat


def test_suspension_compare_writes_nothing_unasked(run_cli, in_tmp):
    rc, _, err = run_cli(*PLOTTING["suspension-compare"], "--json")
    assert rc == 0 and _files(in_tmp) == [] and "wrote" not in err


@pytest.mark.parametrize("argv, out", [
    (["jump", "--over", "4", "buses", "--out", "j.csv"], "j.csv"),
    (["rocket", "--t-end", "3", "--out", "r.json"], "r.json"),
    (["suspension", "compare", "--vehicle", "compact", "--t-end", "1", "--out", "c.csv"], "c.csv"),
    (["boat", "rao", "--periods", "2:4:3", "--out", "rao.csv"], "rao.csv"),
    (["lander", "--start", "classic", "--seed", "1", "--autopilot", "--fast", "--no-logbook", "--out", "l.csv"], "l.csv"),
    (["sweep", "rocket", "--param", "wind=0:2:2", "--set", "t_end_s=3", "--out", "s.csv", "--trajectories", "0",
      "--no-progress"], None),
])
def test_out_confirmed(run_cli, in_tmp, argv, out):
    rc, _, err = run_cli(*argv)
    assert rc == 0, err
    written = [ln[len("wrote "):] for ln in err.splitlines() if ln.startswith("wrote ")]
    assert sorted(Path(w).name for w in written) == _files(in_tmp), err
    if out is not None:
        assert written == [out]


def test_logbook_export_confirmed(run_cli, in_tmp):
    rc, out, _ = run_cli("lander", "--start", "classic", "--seed", "1", "--autopilot", "--fast", "--json")
    assert rc == 0
    import json

    fid = json.loads(out)["logbook_id"]
    rc, _, err = run_cli("logbook", "--export", str(fid), "--out", "f.json")
    assert rc == 0 and "wrote f.json" in err.splitlines() and (in_tmp / "f.json").exists()
