"""Atomic file writing: a crash at any moment leaves the old file or the new one."""

from __future__ import annotations

import os
import secrets
import stat
from contextlib import contextmanager
from pathlib import Path


def atomic_write(path, data, mode="w"):
    path = Path(path)
    if path.is_dir() or str(path).endswith(("/", os.sep)) or path.name in ("", ".", ".."):
        from .core.errors import InputError

        raise InputError("output file", str(path), "a file name (this is a directory)")
    with replacing(path) as tmp:
        with open(tmp, mode) as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())


@contextmanager
def replacing(path):
    """A new, empty temporary file beside ``path`` (its name is yielded) that replaces ``path``
    when the block ends, or is removed when the block raises (Ctrl-C included): for writers that
    stream into a file (a sweep's output) as for :func:`atomic_write`."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    folder.mkdir(parents=True, exist_ok=True)
    tmp = _new_file_beside(folder, path.name)
    try:
        yield tmp
        # a file replaced keeps its permissions (as an editor or cp leaves them), given once the new
        # one is written (a read-only file's, given before, would stop the writing)
        try:
            os.chmod(tmp, stat.S_IMODE(os.stat(path).st_mode))
        except FileNotFoundError:
            pass
        os.replace(tmp, path)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise


def _new_file_beside(folder: Path, name: str) -> str:
    """Create a new, empty, uniquely named file in ``folder`` with the permissions the user's umask
    gives a new file (tempfile.mkstemp's are 0600: every result motionsim wrote was then unreadable
    to anyone else, a results folder shared or served included)."""
    for _ in range(100):
        tmp = os.path.join(folder, f".{name}.{secrets.token_hex(4)}.tmp")
        try:
            os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666))  # (the kernel applies the umask)
        except FileExistsError:
            continue
        return tmp
    raise FileExistsError(f"no free temporary name beside {os.path.join(folder, name)}")


def atomic_write_parquet(path, df):
    import io

    buf = io.BytesIO()
    try:
        df.to_parquet(buf)
    except ImportError:
        from .core.errors import InputError

        raise InputError("--out", str(path), "a .csv or .json file (.parquet needs pyarrow: pip install pyarrow)") from None
    atomic_write(path, buf.getvalue(), mode="wb")


#: the formats ``--plot`` writes (the README and every ``--help`` say the same); any case: ``P.PNG`` too
PLOT_SUFFIXES = (".png", ".svg", ".pdf")
PLOT_FORMATS = ".png, .svg or .pdf"


def plot_format(path) -> str:
    """The format of a plot file named ``path`` (``png``, ``svg`` or ``pdf``), else an InputError naming --plot."""
    path = str(path)
    if not path.lower().endswith(PLOT_SUFFIXES):
        from .core.errors import InputError

        raise InputError("--plot", path, f"a file name ending in {PLOT_FORMATS} (matplotlib's other formats are not offered)")
    return path.rsplit(".", 1)[-1].lower()


def save_figure(fig, path):
    import io

    path = str(path)
    fmt = plot_format(path)
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=110)
    atomic_write(path, buf.getvalue(), mode="wb")
