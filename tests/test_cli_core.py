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
