import subprocess
import sys

from motionsim import __version__


def test_version_and_help(run_cli):
    rc, out, _ = run_cli("--version")
    assert rc == 0 and __version__ in out
    rc, out, _ = run_cli("--help")
    assert rc == 0 and "PROGRAM" in out


def test_unknown_subcommand_exit_2(run_cli):
    rc, _, err = run_cli("no-such-program")
    assert rc == 2 and "invalid choice" in err


def test_module_entry_point():
    out = subprocess.run([sys.executable, "-m", "motionsim", "--version"], capture_output=True, text=True)
    assert out.returncode == 0 and __version__ in out.stdout


def test_bad_flag_is_one_line_naming_it(run_cli):
    rc, out, err = run_cli("jump", "--speed", "fast")
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert rc == 2 and len(lines) == 1, err
    assert lines[0].startswith("motionsim: error:") and "--speed" in lines[0] and "fast" in lines[0]
