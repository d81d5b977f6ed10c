"""The lander's logbook: every flight and the best scores, in a local SQLite file.

Path: ``$MOTIONSIM_HOME/logbook.sqlite`` or ``~/.local/share/motionsim/logbook.sqlite``.
A flight is "assisted" when the autopilot or the descent-rate assist flew any part of it; the best
lists are kept apart for manual and assisted flights, and aborted or unfinished flights are in no best list.
The database is opened in WAL mode (a game and a web app may write at once);
each flight row keeps its full record (JSON), so any flight can be replayed.
"""

from __future__ import annotations

import json
import os
import sqlite3
import time
from pathlib import Path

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
    base = Path(home) if home else Path.home() / ".local" / "share" / "motionsim"
    return base / "logbook.sqlite"


def connect(path: Path | None = None) -> sqlite3.Connection:
    path = Path(path) if path else db_path()
    path.parent.mkdir(parents=True, exist_ok=True)
    con = sqlite3.connect(str(path), timeout=10)
    con.execute("PRAGMA journal_mode=WAL")
    con.executescript(SCHEMA)
    if "assisted" not in {r[1] for r in con.execute("PRAGMA table_info(flights)")}:
        con.execute("ALTER TABLE flights ADD COLUMN assisted INTEGER")  # a logbook of an older version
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


def add_flight(summary: dict, record: dict, mode: str = "manual", pilot: str | None = None, path=None) -> int:
    """Store one flight; returns its id.  ``mode`` is "manual" only if no part was assisted."""
    assisted = assisted_of(summary, record, mode)
    if assisted and mode == "manual":
        mode = "autopilot" if summary.get("autopilot") else "assist"
    con = connect(path)
    try:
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
    finally:
        con.close()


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
    con = connect(path)
    try:
        where = "WHERE 1=1" + _kind_filter(kind)
        if best:
            where += " AND outcome NOT IN (" + ", ".join(f"'{o}'" for o in UNFINISHED) + ")"
        order = "score DESC, id ASC" if best else "id DESC"
        rows = con.execute(f"SELECT {', '.join(COLUMNS)} FROM flights {where} ORDER BY {order} LIMIT ?",
                           (int(limit),)).fetchall()
        out = [dict(r) for r in rows]
        for r in out:
            r["assisted"] = bool(r["assisted"]) if r["assisted"] is not None else r["mode"] in ("autopilot", "assist")
        return out
    finally:
        con.close()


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
    con = connect(path)
    try:
        row = con.execute("SELECT record FROM flights WHERE id = ?", (int(flight_id),)).fetchone()
        return json.loads(row["record"]) if row else None
    finally:
        con.close()
