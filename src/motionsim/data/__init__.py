"""The seed's tables and motor files, shipped with the package."""

from __future__ import annotations

import csv
import functools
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
    """The seed road (part 2, table 2); parsed once per process, each caller gets its own array."""
    from ..core.tables import Table

    t = _seed_road()
    return Table(t.x_name, t.columns, t.data.copy(), policy=t.policy, source=t.source)


@functools.lru_cache(maxsize=1)
def _seed_road():
    from ..core.tables import Table

    return Table.from_csv(path("tables", "seed_road.csv"), "x_m", ["height_m"])
