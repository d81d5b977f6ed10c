"""The seed's tables and motor files, shipped with the package."""

from __future__ import annotations

import csv
from importlib import resources
from pathlib import Path


def path(*parts) -> Path:
    return Path(str(resources.files(__name__).joinpath(*parts)))


def read_csv(name: str) -> list[dict]:
    """Rows of a shipped table (comment lines starting with # skipped)."""
    text = path("tables", name).read_text()
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.startswith("#")]
    return list(csv.DictReader(lines))


def seed_road():
    from ..core.tables import Table

    return Table.from_csv(path("tables", "seed_road.csv"), "x_m", ["height_m"])
