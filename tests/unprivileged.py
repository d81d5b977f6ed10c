"""The CLI run as a user without root's powers, so that permission cases fail as they do for users.

As root (a container, a CI runner) a read-only folder or an unreadable file is no obstacle, and a
test of one passes for the wrong reason.  :class:`Unprivileged` runs ``python -m motionsim ...``
in a child process as ``nobody`` (``setpriv`` or ``runuser``), with a home, a logbook folder and a
cache of its own; where ``nobody`` cannot run this Python (an interpreter under root's 0700 home),
another interpreter of the same version that it can run with the same packages is used, and failing
that the child stays root but without any capability (``setpriv --bounding-set=-all``: the kernel
then checks file modes for it as for any owner, so a 0555 folder refuses it).  Not root: the child
runs as the user already.
"""

from __future__ import annotations

import glob
import os
import pwd
import shutil
import signal
import site
import subprocess
import sys
from functools import lru_cache
from pathlib import Path

import motionsim

SRC = str(Path(motionsim.__file__).resolve().parents[1])
PROBE = "import numpy, numba, pandas, motionsim"


def _pythonpath() -> str:
    return os.pathsep.join([SRC, *site.getsitepackages(), site.getusersitepackages()])


def _nobody():
    try:
        return pwd.getpwnam("nobody")
    except KeyError:
        return None


def _interpreters() -> list[str]:
    """This Python, then the same version found elsewhere (``/usr/bin/python3.11``)."""
    ver = f"python{sys.version_info[0]}.{sys.version_info[1]}"
    out = [sys.executable, os.path.realpath(sys.executable)]
    for name in (ver, "python3"):
        for folder in ("/usr/bin", "/usr/local/bin", "/bin"):
            out.append(os.path.join(folder, name))
    return [p for i, p in enumerate(out) if p not in out[:i] and os.path.exists(p)]


def _works(prefix: list[str], python: str, env: dict) -> bool:
    try:
        r = subprocess.run([*prefix, python, "-c", PROBE + f"; assert motionsim.__file__.startswith({SRC!r})"],
                           env=env, capture_output=True, timeout=120, cwd="/")
    except (OSError, subprocess.TimeoutExpired):
        return False
    return r.returncode == 0


@lru_cache(maxsize=1)
def how() -> tuple[str, tuple[str, ...], str] | None:
    """(mode, command prefix, interpreter): mode ``user`` (not root), ``nobody`` or ``no-capabilities``;
    None when root and neither setpriv nor runuser is there."""
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "PYTHONPATH": _pythonpath(), "HOME": "/tmp"}
    if os.geteuid() != 0:
        return "user", (), sys.executable
    setpriv, runuser, nobody = shutil.which("setpriv"), shutil.which("runuser"), _nobody()
    if nobody is not None:
        prefixes = []
        if setpriv:
            prefixes.append([setpriv, f"--reuid={nobody.pw_uid}", f"--regid={nobody.pw_gid}", "--clear-groups", "--"])
        if runuser:
            prefixes.append([runuser, "-u", "nobody", "--"])
        for prefix in prefixes:
            for python in _interpreters():
                if _works(prefix, python, env):
                    return "nobody", tuple(prefix), python
    if setpriv:
        prefix = [setpriv, "--inh-caps=-all", "--ambient-caps=-all", "--bounding-set=-all", "--"]
        if _works(prefix, sys.executable, env):
            return "no-capabilities", tuple(prefix), sys.executable
    return None


class Unprivileged:
    """``run(*argv)`` -> (exit code, stdout, stderr) of ``motionsim argv`` as the unprivileged user, in
    ``cwd`` (default: its home); ``own(path)`` gives a path to that user (as a user's own files are)."""

    def __init__(self, root: Path):
        found = how()
        assert found is not None
        self.mode, self.prefix, self.python = found
        self.root = Path(root)
        self.home = self.root / "home"
        self.cache = self.root / "cache"
        for d in (self.home, self.cache):
            d.mkdir(parents=True, exist_ok=True)
        self.uid, self.gid = os.geteuid(), os.getegid()
        if self.mode == "nobody":
            nb = _nobody()
            self.uid, self.gid = nb.pw_uid, nb.pw_gid
        os.chmod(self.root, 0o755)
        for d in (self.root, self.home, self.cache):
            self.own(d)

    def own(self, path):
        os.chown(path, self.uid, self.gid)
        return path

    def env(self, **extra) -> dict:
        env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "PYTHONPATH": _pythonpath(), "HOME": str(self.home),
               "MOTIONSIM_HOME": str(self.home / "motionsim"), "MOTIONSIM_CACHE": str(self.cache),
               "NUMBA_CACHE_DIR": str(self.cache / "numba"), "LANG": "C.UTF-8", "TERM": "dumb"}
        env.update(extra)
        return {k: v for k, v in env.items() if v is not None}

    def run(self, *argv, cwd=None, timeout=300, **env):
        try:
            r = subprocess.run([*self.prefix, self.python, "-m", "motionsim", *map(str, argv)], env=self.env(**env),
                               cwd=str(cwd or self.home), capture_output=True, text=True, timeout=timeout,
                               stdin=subprocess.DEVNULL)
        finally:
            self._stop_builds()
        return r.returncode, r.stdout, r.stderr

    def _stop_builds(self):
        """A first run starts a detached compile of its model (core/firstrun.py): stop the ones this
        user's runs started (their process ids are in the cache's ``.building`` files)."""
        for lock in glob.glob(str(self.cache / "**" / "*.building"), recursive=True):
            try:
                pid = int(Path(lock).read_text().split()[0])
                if str(self.cache).encode() in Path(f"/proc/{pid}/environ").read_bytes():  # still that build
                    os.kill(pid, signal.SIGKILL)
            except (OSError, ValueError, IndexError):
                pass
