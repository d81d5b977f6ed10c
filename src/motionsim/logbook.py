"""The lander's logbook: every flight and the best scores, in a local SQLite file.

Path: ``$MOTIONSIM_HOME/logbook.sqlite`` or ``~/.local/share/motionsim/logbook.sqlite``; a
``MOTIONSIM_HOME`` set but empty is refused (it never silently means the user's own home).
A flight is "assisted" when the autopilot or the descent-rate assist flew any part of it; the best
lists are kept apart for manual and assisted flights, and aborted or unfinished flights are in no best list.
The database is opened in WAL mode (a game and a web app may write at once);
each flight row keeps its full record (JSON), so any flight can be replayed.  A logbook that
cannot be used (read-only, corrupt, truncated, another program's database, locked for longer
than :data:`LOCK_WAIT_S`) is a :class:`LogbookError`: one line, which costs a flight nothing.
"""

from __future__ import annotations

import json
import os
import sqlite3
import time
from contextlib import contextmanager
from pathlib import Path

from .core.errors import MotionsimError

#: how long a logbook locked by another writer is waited for (s) before it is given up
LOCK_WAIT_S = 10.0


class LogbookError(MotionsimError):
    """The logbook cannot be opened, read or written: the message says which file and why."""


SCHEMA = """
CREATE TABLE IF NOT EXISTS flights (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    flown_at TEXT NOT NULL,
    pilot TEXT,
    scenario TEXT,
    seed INTEGER,
    mode TEXT,
    outcome TEXT,
    touchdown_speed_mps REAL,
    range_m REAL,
    fuel_left_kg REAL,
    flight_time_s REAL,
    score INTEGER,
    landable INTEGER,
    record TEXT NOT NULL,
    assisted INTEGER
);
CREATE INDEX IF NOT EXISTS flights_score ON flights(score DESC);
"""


def db_path() -> Path:
    home = os.environ.get("MOTIONSIM_HOME")
    if home is not None and not home.strip():
        raise LogbookError("MOTIONSIM_HOME is set but empty: name a folder, or unset it for "
                           "~/.local/share/motionsim")
    base = Path(home) if home else Path.home() / ".local" / "share" / "motionsim"
    return base / "logbook.sqlite"


def _why(path: Path, exc: Exception) -> LogbookError:
    text = str(exc) or type(exc).__name__
    if isinstance(exc, sqlite3.OperationalError) and "locked" in text:
        text += f" (another program holds it; waited {LOCK_WAIT_S:g} s)"
    elif isinstance(exc, sqlite3.DatabaseError) and not isinstance(exc, sqlite3.OperationalError):
        text += " (a damaged file, or not a motionsim logbook)"
    elif isinstance(exc, sqlite3.OperationalError) and ("no such" in text or "has no column" in text):
        text += " (not a motionsim logbook)"
    elif isinstance(exc, OSError):
        text = exc.strerror or text
    return LogbookError(f"{path}: {text}")


def connect(path: Path | None = None) -> sqlite3.Connection:
    """The logbook, created if missing, in WAL mode with the flights table; a LogbookError if unusable."""
    path = Path(path) if path else db_path()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        con = sqlite3.connect(str(path), timeout=LOCK_WAIT_S)
    except (OSError, sqlite3.Error) as exc:
        raise _why(path, exc) from None
    try:  # (only a new logbook is written to here: a write lock taken per flight is a wait for the others)
        if con.execute("PRAGMA journal_mode").fetchone()[0].lower() != "wal":
            con.execute("PRAGMA journal_mode=WAL")
        if con.execute("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'flights'").fetchone() is None:
            con.executescript(SCHEMA)
        if "assisted" not in {r[1] for r in con.execute("PRAGMA table_info(flights)")}:
            con.execute("ALTER TABLE flights ADD COLUMN assisted INTEGER")  # a logbook of an older version
    except sqlite3.Error as exc:
        con.close()
        raise _why(path, exc) from None
    con.row_factory = sqlite3.Row
    return con


KINDS = ("manual", "assisted")
#: outcomes that are no finished flight: kept in the logbook, never in a best list
UNFINISHED = ("aborted", "in flight")


def assisted_of(summary: dict, record: dict | None, mode: str = "manual") -> bool:
    """Did the autopilot or the assist fly any part of this flight?  The summary's flag, else the
    record's input rows (each names the mode in force), else the mode given."""
    if "assisted" in summary:
        return bool(summary["assisted"])
    rows = (record or {}).get("inputs") if isinstance(record, dict) else None
    if rows:
        return any(len(r) > 3 and r[3] in ("autopilot", "assist") for r in rows)
    return mode in ("autopilot", "assist")


def _reader(path: Path) -> sqlite3.Connection:
    """A read-only connection: a logbook the user may read but not write (or whose folder takes no
    WAL index file, read then as an unchanging file) still lists its flights."""
    last = None
    for query in ("mode=ro", "mode=ro&immutable=1"):
        try:
            con = sqlite3.connect(f"{path.absolute().as_uri()}?{query}", uri=True, timeout=LOCK_WAIT_S)
        except sqlite3.Error as exc:
            last = exc
            continue
        try:
            con.execute("SELECT id FROM flights LIMIT 1").fetchall()
        except sqlite3.Error as exc:
            con.close()
            last = exc
            continue
        con.row_factory = sqlite3.Row
        return con
    raise _why(path, last)


@contextmanager
def _using(path, write: bool):
    """A connection for one read or write (None for a read of a logbook not made yet); every
    sqlite error inside, a LogbookError naming the file."""
    path = Path(path) if path else db_path()
    if not write and not path.exists():
        yield None
        return
    con = connect(path) if write else _reader(path)
    try:
        yield con
    except (sqlite3.Error, ValueError) as exc:  # ValueError: a record that is no JSON
        raise _why(path, exc) from None
    finally:
        con.close()


def add_flight(summary: dict, record: dict, mode: str = "manual", pilot: str | None = None, path=None) -> int:
    """Store one flight; returns its id (a LogbookError when the logbook cannot take it).  ``mode``
    is "manual" only if no part was assisted."""
    assisted = assisted_of(summary, record, mode)
    if assisted and mode == "manual":
        mode = "autopilot" if summary.get("autopilot") else "assist"
    with _using(path, write=True) as con:
        with con:
            cur = con.execute(
                "INSERT INTO flights (flown_at, pilot, scenario, seed, mode, outcome, touchdown_speed_mps, range_m,"
                " fuel_left_kg, flight_time_s, score, landable, record, assisted) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
                (time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), pilot or os.environ.get("USER", "pilot"),
                 summary.get("scenario"), summary.get("seed"), mode, summary.get("outcome"),
                 summary.get("touchdown_speed_mps"), summary.get("range_m"), summary.get("fuel_left_kg"),
                 summary.get("flight_time_s"), int(summary.get("score") or 0), int(bool(summary.get("landable"))),
                 json.dumps(record), int(assisted)))
            return int(cur.lastrowid)


COLUMNS = ("id", "flown_at", "scenario", "seed", "mode", "outcome", "touchdown_speed_mps", "range_m",
           "fuel_left_kg", "flight_time_s", "score", "landable", "assisted")


def _kind_filter(kind):
    if kind is None:
        return ""
    if kind not in KINDS:
        from .core.errors import InputError

        raise InputError("kind", kind, "one of " + ", ".join(KINDS))
    # a row of an older logbook has no flag: its mode column tells
    return (" AND COALESCE(assisted, mode IN ('autopilot', 'assist')) = "
            + ("0" if kind == "manual" else "1"))


def flights(limit: int = 20, best: bool = False, path=None, kind: str | None = None) -> list[dict]:
    """The latest flights, or (``best``) the best scores of finished flights; ``kind``: "manual",
    "assisted" or None (both)."""
    where = "WHERE 1=1" + _kind_filter(kind)
    with _using(path, write=False) as con:
        if con is None:
            return []
        if best:
            where += " AND outcome NOT IN (" + ", ".join(f"'{o}'" for o in UNFINISHED) + ")"
        cols = ", ".join(COLUMNS)
        if "assisted" not in {r[1] for r in con.execute("PRAGMA table_info(flights)")}:
            cols = cols.replace("assisted", "NULL AS assisted")  # an older logbook, read only
            where = where.replace("COALESCE(assisted, ", "COALESCE(NULL, ")
        order = "score DESC, id ASC" if best else "id DESC"
        rows = con.execute(f"SELECT {cols} FROM flights {where} ORDER BY {order} LIMIT ?",
                           (min(int(limit), 2**63 - 1),)).fetchall()
        out = [dict(r) for r in rows]
    for r in out:
        r["assisted"] = bool(r["assisted"]) if r["assisted"] is not None else r["mode"] in ("autopilot", "assist")
    return out


def best_score(kind: str, path=None) -> int | None:
    """The best score so far of finished flights of this kind (None: no such flight yet)."""
    rows = flights(1, best=True, path=path, kind=kind)
    return rows[0]["score"] if rows else None


def is_new_record(summary: dict, kind: str, previous_best: int | None) -> bool:
    """A finished, scoring flight above the previous best of its kind (the first such flight counts)."""
    if summary.get("outcome") in UNFINISHED or not summary.get("score"):
        return False
    return previous_best is None or summary["score"] > previous_best


def record_of(flight_id: int, path=None) -> dict | None:
    if not -2**63 <= int(flight_id) < 2**63:  # no SQLite integer: no such flight
        return None
    with _using(path, write=False) as con:
        if con is None:
            return None
        row = con.execute("SELECT record FROM flights WHERE id = ?", (int(flight_id),)).fetchone()
        return json.loads(row["record"]) if row else None
