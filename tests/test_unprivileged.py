"""The helper that runs the CLI without root's powers (tests/unprivileged.py) really has none: a file
mode that stops a user stops its child too, whichever way it drops them (nobody, or no capabilities)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile

import pytest

import unprivileged

TRY_WRITE = "import sys\ntry:\n    open(sys.argv[1], 'w')\nexcept PermissionError:\n    sys.exit(13)\n"


def test_the_cli_user_is_stopped_by_file_modes(as_user):
    ro = as_user.home / "ro"
    ro.mkdir()
    as_user.own(ro)
    ro.chmod(0o555)
    r = subprocess.run([*as_user.prefix, as_user.python, "-c", TRY_WRITE, str(ro / "x")], env=as_user.env(),
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 13, (as_user.mode, r.stderr)
    rc, out, _ = as_user.run("--version")
    assert rc == 0 and out.startswith("motionsim ")
    if os.geteuid() == 0:
        assert as_user.mode in ("nobody", "no-capabilities")


@pytest.mark.skipif(os.geteuid() != 0 or not shutil.which("setpriv"), reason="the fallback is for root with setpriv")
def test_the_fallback_without_capabilities_is_stopped_too():
    """Root without capabilities (where nobody cannot run this Python) is refused a 0555 folder of its own."""
    root = tempfile.mkdtemp(prefix="motionsim-caps-")
    try:
        os.chmod(root, 0o555)
        prefix = [shutil.which("setpriv"), "--inh-caps=-all", "--ambient-caps=-all", "--bounding-set=-all", "--"]
        r = subprocess.run([*prefix, sys.executable, "-c", TRY_WRITE, os.path.join(root, "x")],
                           capture_output=True, text=True, timeout=120)
        assert r.returncode == 13, r.stderr
    finally:
        os.chmod(root, 0o755)
        shutil.rmtree(root, ignore_errors=True)


def test_a_way_to_drop_root_is_found_here():
    """Root with setpriv or runuser (this machine, the CI's container) never skips the permission cases."""
    if os.geteuid() == 0 and (shutil.which("setpriv") or shutil.which("runuser")):
        assert unprivileged.how() is not None
