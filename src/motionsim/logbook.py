"""The lander's logbook: every flight and the best scores, in a local SQLite file.

Path: ``$MOTIONSIM_HOME/logbook.sqlite`` or ``~/.local/share/motionsim/logbook.sqlite``.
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
    record TEXT NOT NULL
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
    con.row_factory = sqlite3.Row
    return con


def add_flight(summary: dict, record: dict, mode: str = "manual", pilot: str | None = None, path=None) -> int:
    """Store one flight; returns its id."""
    con = connect(path)
    try:
        with con:
            cur = con.execute(
                "INSERT INTO flights (flown_at, pilot, scenario, seed, mode, outcome, touchdown_speed_mps, range_m,"
                " fuel_left_kg, flight_time_s, score, landable, record) VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?)",
                (time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()), pilot or os.environ.get("USER", "pilot"),
                 summary.get("scenario"), summary.get("seed"), mode, summary.get("outcome"),
                 summary.get("touchdown_speed_mps"), summary.get("range_m"), summary.get("fuel_left_kg"),
                 summary.get("flight_time_s"), int(summary.get("score") or 0), int(bool(summary.get("landable"))),
                 json.dumps(record)))
            return int(cur.lastrowid)
    finally:
        con.close()


COLUMNS = ("id", "flown_at", "scenario", "seed", "mode", "outcome", "touchdown_speed_mps", "range_m",
           "fuel_left_kg", "flight_time_s", "score", "landable")


def flights(limit: int = 20, best: bool = False, path=None) -> list[dict]:
    con = connect(path)
    try:
        order = "score DESC, id ASC" if best else "id DESC"
        rows = con.execute(f"SELECT {', '.join(COLUMNS)} FROM flights ORDER BY {order} LIMIT ?", (int(limit),)).fetchall()
        return [dict(r) for r in rows]
    finally:
        con.close()


def record_of(flight_id: int, path=None) -> dict | None:
    con = connect(path)
    try:
        row = con.execute("SELECT record FROM flights WHERE id = ?", (int(flight_id),)).fetchone()
        return json.loads(row["record"]) if row else None
    finally:
        con.close()
