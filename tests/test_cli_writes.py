"""Every file a command writes is asked for and confirmed on stderr ("wrote FILE"); --plot on every simulation subcommand.

The formats --plot accepts are the README's (.png, .svg, .pdf, in any case; ``motionsim.io.PLOT_FORMATS``), every
--help says the same, and any other suffix is refused with one line and exit code 2 before anything runs.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from motionsim.io import PLOT_FORMATS

# every simulation subcommand that the README says takes --plot, with small sizes (seconds each)
PLOTTING = {
    "lander": ["lander", "--start", "classic", "--seed", "1", "--autopilot", "--fast", "--no-logbook"],
    "lander-replay": None,  # built in the test from a record
    "jump": ["jump", "--over", "4", "buses"],
    "suspension": ["suspension", "--t-end", "1"],
    "suspension-compare": ["suspension", "compare", "--vehicle", "compact", "--t-end", "1"],
    "suspension-quarter": ["suspension", "--model", "quarter", "--t-end", "1"],
    "suspension-half": ["suspension", "--model", "half", "--t-end", "1"],
    "suspension-compare-half": ["suspension", "compare", "--model", "half", "--vehicle", "base", "--load", "50", "--t-end", "1"],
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


@pytest.mark.parametrize("name", [k for k, v in PLOTTING.items() if v is not None])
@pytest.mark.parametrize("plot", ["x.jpg", "x.eps", "x", "x.png.txt"])
def test_plot_refuses_other_formats(run_cli, in_tmp, name, plot):
    rc, out, err = run_cli(*PLOTTING[name], "--plot", plot)
    assert rc == 2 and out == ""
    assert err.strip().splitlines() == [f"motionsim: error: --plot = {plot!r} is not accepted: expected a file name "
                                        f"ending in {PLOT_FORMATS} (matplotlib's other formats are not offered)"]
    assert _files(in_tmp) == []


@pytest.mark.parametrize("name, plot", [("rocket", "P.PNG"), ("boat-rao", "Rao.Svg"), ("suspension-compare", "C.PDF")])
def test_plot_suffix_in_any_case(run_cli, in_tmp, name, plot):
    rc, _, err = run_cli(*PLOTTING[name], "--plot", plot)
    assert rc == 0, err
    assert f"wrote {plot}" in err.splitlines() and _files(in_tmp) == [plot]
    head = (in_tmp / plot).read_bytes()[:5]
    assert head[:4] == b"\x89PNG" if plot.endswith("PNG") else (b"<" in head if plot.endswith("Svg") else head[:4] == b"%PDF")


@pytest.mark.parametrize("argv", [["lander"], ["jump"], ["suspension"], ["rocket"], ["boat"]])
def test_help_names_the_plot_formats(run_cli, argv):
    rc, out, _ = run_cli(*argv, "--help")
    assert rc == 0
    flat = " ".join(out.split())
    assert PLOT_FORMATS in flat


def test_readme_names_the_plot_formats():
    readme = " ".join((Path(__file__).resolve().parents[1] / "README.md").read_text().split())
    assert f"`--plot FILE` ({PLOT_FORMATS}, in any case; another suffix, such as .jpg, is refused" in readme
    for sub in ("lander", "jump", "suspension", "compare", "tune", "best-angle", "dispersion", "rao"):
        assert sub in readme.split("Every simulation subcommand (", 1)[1].split(")", 1)[0], sub


@pytest.mark.parametrize("argv", [["suspension", "--t-end", "1"], PLOTTING["suspension-compare"], PLOTTING["suspension-tune"]])
def test_suspension_no_plot_wins_over_plot(run_cli, in_tmp, argv):
    rc, _, err = run_cli(*argv, "--plot", "p.png", "--no-plot")
    assert rc in (0, 1), err
    assert _files(in_tmp) == [] and "wrote" not in err


@pytest.mark.parametrize("argv", [
    ["suspension", "--model", "half", "--t-end", "1", "--plot", "a.png", "--out", "b.csv"],
    ["rocket", "best-angle", "--angles", "85:95:5", "--wind", "0", "--plot", "a.svg", "--out", "b.json"],
    ["rocket", "dispersion", "--samples", "3", "--plot", "d.png", "--out", "d.csv"],
    ["boat", "rao", "--periods", "2:4:3", "--plot", "r.pdf", "--out", "r.csv", "--json"],
    ["jump", "--over", "4", "buses", "--plot", "j.svg", "--out", "j.json"],
])
def test_plot_and_out_both_confirmed(run_cli, in_tmp, argv):
    rc, _, err = run_cli(*argv)
    assert rc == 0, err
    written = sorted(ln[len("wrote "):] for ln in err.splitlines() if ln.startswith("wrote "))
    assert written == _files(in_tmp) == sorted(argv[argv.index("--plot") + 1: argv.index("--plot") + 2]
                                               + argv[argv.index("--out") + 1: argv.index("--out") + 2])


def test_sweep_keep_parts_confirmed(run_cli, in_tmp):
    rc, _, err = run_cli("sweep", "reference", "--param", "k=1:2:1", "--out", "s.csv", "--keep-parts", "--no-progress")
    assert rc == 0, err
    written = [ln[len("wrote "):] for ln in err.splitlines() if ln.startswith("wrote ")]
    assert written[0] == "s.csv" and written[1].startswith("s.csv.parts/ (")
    parts = sorted(p.name for p in (in_tmp / "s.csv.parts").iterdir())
    assert "manifest.json" in parts and len(parts) >= 2
    assert _files(in_tmp) == ["s.csv"]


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
