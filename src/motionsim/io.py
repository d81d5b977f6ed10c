"""Files in and out: atomic writing (a crash at any moment leaves the old file or the new one), the
check of an output target before any work, and the one reader of input files (regular files only,
of a bounded size: a FIFO or a device given as a file is refused instead of read for ever)."""

from __future__ import annotations

import glob
import hashlib
import os
import secrets
import stat
import time
from contextlib import contextmanager
from pathlib import Path

from .core.errors import InputError

#: the largest input file read (motors, designs, tables, records, scenario files), in bytes
MAX_INPUT_BYTES = 64 * 2**20
#: a temporary file of an output without a live writer is removed once this old (s); one naming a
#: dead writer's process at once
STALE_TEMP_S = 3600.0
#: this machine, in temporary files' names (a process id is this machine's only)
_HOST = hashlib.sha1(os.uname().nodename.encode()).hexdigest()[:6] if hasattr(os, "uname") else "host"


def atomic_write(path, data, mode="w", clean: bool = True):
    path = Path(path)
    _refuse_folder(path, "output file")
    with replacing(path, clean=clean) as tmp:
        with open(tmp, mode) as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())


@contextmanager
def replacing(path, clean: bool = True):
    """A new, empty temporary file beside ``path`` (its name is yielded) that replaces ``path``
    when the block ends, or is removed when the block raises (Ctrl-C included): for writers that
    stream into a file (a sweep's output) as for :func:`atomic_write`.  First the temporary files
    that killed writers of ``path`` left are removed (``clean``: a listing of the folder; a
    sweep's thousands of chunk files go without, their folder being removed whole)."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    if clean:
        clean_stale_temps(path)
    try:
        tmp = _new_file_beside(folder, path.name)
    except OSError as exc:  # no such folder, no permission, a read-only file system, /proc, ...
        raise InputError("output file", str(path), f"a file in a folder that can be written ({_why(exc)})") from None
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
        tmp = os.path.join(folder, f".{name}.{os.getpid()}-{_HOST}-{secrets.token_hex(4)}.tmp")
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
        raise InputError("--out", str(path), "a .csv or .json file (.parquet needs pyarrow: pip install pyarrow)") from None
    atomic_write(path, buf.getvalue(), mode="wb")


#: the formats ``--plot`` writes (the README and every ``--help`` say the same); any case: ``P.PNG`` too
PLOT_SUFFIXES = (".png", ".svg", ".pdf")
PLOT_FORMATS = ".png, .svg or .pdf"


def plot_format(path) -> str:
    """The format of a plot file named ``path`` (``png``, ``svg`` or ``pdf``), else an InputError naming --plot."""
    path = str(path)
    if not path.lower().endswith(PLOT_SUFFIXES):
        raise InputError("--plot", path, f"a file name ending in {PLOT_FORMATS} (matplotlib's other formats are not offered)")
    return path.rsplit(".", 1)[-1].lower()


def save_figure(fig, path):
    import io

    path = str(path)
    fmt = plot_format(path)
    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=110)
    atomic_write(path, buf.getvalue(), mode="wb")


def _why(exc: OSError) -> str:
    return exc.strerror or str(exc)


def _refuse_folder(path: Path, flag: str):
    text = str(path)
    if text.endswith(("/", os.sep)) or path.name in ("", ".", "..") or path.is_dir():
        raise InputError(flag, text, "a file name (this is a folder)")


def check_output(path, flag: str = "--out", mkdir: bool = False):
    """Refuse, before any work, an output target that cannot be written: an empty name, a folder, a
    device or FIFO (an atomic write would replace it), a missing parent folder (created only with
    ``mkdir``), or a folder that refuses a new file (read-only, /proc, no permission: a file is made
    and removed there to know).  Removes the temporary files that killed writers of it left."""
    text = str(path) if path is not None else ""
    if not text.strip():
        raise InputError(flag, text, "a file name")
    path = Path(text)
    _refuse_folder(path, flag)
    if path.exists() and not path.is_file():
        raise InputError(flag, text, "a regular file (this is a device, FIFO or socket)")
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.exists():
        if not mkdir:
            raise InputError(flag, text, f"a file in an existing folder ({folder} does not exist: create it first)")
        try:
            folder.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise InputError(flag, text, f"a folder that can be made ({_why(exc)})") from None
    elif not folder.is_dir():
        raise InputError(flag, text, f"a file in a folder ({folder} is not a folder)")
    clean_stale_temps(path)
    try:
        probe = _new_file_beside(folder, path.name)
    except OSError as exc:
        raise InputError(flag, text, f"a file in a folder that can be written ({_why(exc)})") from None
    try:
        os.unlink(probe)
    except OSError:
        pass


def clean_stale_temps(path) -> list[str]:
    """Remove the temporary files (``.NAME.PID-HOST-TOKEN.tmp``) that writers of ``path`` killed mid-write
    left: those of a process of this machine that is gone, and any older than :data:`STALE_TEMP_S` (a
    writer on another machine sharing the folder is judged by age only); returns their names."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    removed = []
    for tmp in glob.glob(os.path.join(glob.escape(str(folder)), glob.escape(f".{path.name}.") + "*.tmp")):
        words = os.path.basename(tmp)[len(path.name) + 2:-4].split("-")
        pid = words[0] if len(words) == 3 and words[1] == _HOST else ""
        try:
            old = time.time() - os.lstat(tmp).st_mtime > STALE_TEMP_S
            if old or (pid.isdigit() and int(pid) != os.getpid() and not _alive(int(pid))):
                os.unlink(tmp)
                removed.append(tmp)
        except OSError:
            continue
    return removed


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except (PermissionError, OverflowError):
        return True
    return True


def read_input(path, field: str, what: str = "file", limit: int = MAX_INPUT_BYTES) -> bytes:
    """The bytes of an input file, a regular file of at most ``limit`` bytes; anything else (missing,
    unreadable, a folder, a FIFO, a device such as /dev/zero, too big) an InputError naming ``field``.
    Opened without blocking, so a FIFO with no writer is refused at once."""
    text = str(path)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
    try:
        fd = os.open(text, flags)
    except FileNotFoundError:
        raise InputError(field, text, f"an existing {what}") from None
    except IsADirectoryError:
        raise InputError(field, text, f"a {what} (this is a folder)") from None
    except (OSError, ValueError) as exc:
        raise InputError(field, text, f"a readable {what} ({_why(exc) if isinstance(exc, OSError) else exc})") from None
    try:
        st = os.fstat(fd)
        if stat.S_ISDIR(st.st_mode):
            raise InputError(field, text, f"a {what} (this is a folder)")
        if not stat.S_ISREG(st.st_mode):
            raise InputError(field, text, f"a regular {what} (this is a device, FIFO or socket)")
        too_big = InputError(field, text, f"a {what} of at most {_size(limit)} (this one has {st.st_size} bytes)")
        if st.st_size > limit:
            raise too_big
        chunks, n = [], 0
        while n <= limit:
            chunk = os.read(fd, min(1 << 20, limit + 1 - n))
            if not chunk:
                break
            chunks.append(chunk)
            n += len(chunk)
        data = b"".join(chunks)
    except OSError as exc:
        raise InputError(field, text, f"a readable {what} ({_why(exc)})") from None
    finally:
        os.close(fd)
    if len(data) > limit:
        raise too_big
    return data


def _size(n: int) -> str:
    return f"{n // 2**20} MB" if n >= 2**20 and n % 2**20 == 0 else f"{n} bytes"


def input_text(path, field: str, what: str = "text file", limit: int = MAX_INPUT_BYTES) -> str:
    """:func:`read_input` decoded as UTF-8 (a BOM allowed); a binary file an InputError naming the byte."""
    data = read_input(path, field, what, limit)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError(field, str(path), f"a UTF-8 {what} (byte {exc.start}: {exc.reason})") from None
