"""Results: a trajectory with named, unit-labelled columns, events and metadata.

Plots and prints live here and in the front ends, never in the physics.
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass, field

import numpy as np

from .labels import tidy, tidy_array


@dataclass
class EventRecord:
    name: str
    t: float
    state: dict

    def as_dict(self):
        return {"name": self.name, "t": self.t, **self.state}


@dataclass
class Result:
    """A trajectory: ``t`` (s), ``columns`` (name -> array), ``units``, events, metadata."""

    t: np.ndarray
    columns: dict
    units: dict
    events: list = field(default_factory=list)
    meta: dict = field(default_factory=dict)
    summary: dict = field(default_factory=dict)

    def __getitem__(self, name):
        if name == "t":
            return self.t
        return self.columns[name]

    def __len__(self):
        return len(self.t)

    @property
    def final(self) -> dict:
        return {k: float(v[-1]) for k, v in self.columns.items()}

    def event(self, name):
        """First event of that name, or None."""
        for e in self.events:
            if e.name == name:
                return e
        return None

    def events_named(self, name):
        return [e for e in self.events if e.name == name]

    def to_dataframe(self):
        import pandas as pd

        df = pd.DataFrame({"t": self.t, **self.columns})
        df.attrs["units"] = {"t": "s", **self.units}
        df.attrs["meta"] = self.meta
        return df

    def header(self) -> list[str]:
        return ["t_s"] + [f"{k}_{self.units[k]}" if self.units.get(k) else k for k in self.columns]

    def summary_json(self) -> dict:
        return _clean({
            **self.summary,
            "events": [e.as_dict() for e in self.events],
            "meta": self.meta,
        })

    def to_json(self, indent=2) -> str:
        return json.dumps(self.summary_json(), indent=indent)

    def save(self, path):
        """Write .csv, .json or .parquet (atomically: temporary file, then rename)."""
        from ..io import atomic_write

        path = str(path)
        if path.endswith(".csv"):
            import csv
            import io

            buf = io.StringIO()
            w = csv.writer(buf)
            w.writerow(self.header())
            cols = [self.t, *self.columns.values()]
            for i in range(len(self.t)):
                w.writerow([repr(float(c[i])) for c in cols])
            atomic_write(path, buf.getvalue())
        elif path.endswith(".json"):
            data = self.summary_json()
            data["trajectory"] = {"t": self.t.tolist(), **{k: v.tolist() for k, v in self.columns.items()}}
            atomic_write(path, json.dumps(_clean(data)))
        elif path.endswith(".parquet"):
            from ..io import atomic_write_parquet

            atomic_write_parquet(path, self.to_dataframe())
        else:
            from .errors import InputError

            raise InputError("--out", path, "a file name ending in .csv, .json or .parquet")

    def plot(self, columns=None, path=None, title=None, x="t"):
        """Plot columns against time (or another column) in one call; save if ``path``."""
        import matplotlib

        if path is not None:
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        cols = list(columns or self.columns)
        fig, axes = plt.subplots(len(cols), 1, sharex=True, figsize=(7, 1.8 + 1.6 * len(cols)), squeeze=False)
        xs = self[x]
        for ax, name in zip(axes[:, 0], cols):
            ax.plot(xs, self[name])
            ax.set_ylabel(f"{name} [{self.units.get(name, '')}]")
            ax.grid(alpha=0.3)
            for e in self.events:
                if x == "t":
                    ax.axvline(e.t, color="0.6", lw=0.8, ls=":")
        axes[-1, 0].set_xlabel("t [s]" if x == "t" else f"{x} [{self.units.get(x, '')}]")
        fig.suptitle(title or f"{self.meta.get('model', '')} ({self.meta.get('method', '')}, dt={self.meta.get('dt', '')})")
        fig.tight_layout()
        if path is not None:
            from ..io import save_figure

            save_figure(fig, path)
            plt.close(fig)
        return fig


def _clean(obj):
    """JSON-safe and as shown: numpy scalars to float, NaN/inf to None, figures tidied
    (:func:`motionsim.core.labels.tidy`: rounding noise is no result)."""
    if isinstance(obj, dict):
        return {k: _clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_clean(v) for v in obj]
    if isinstance(obj, (np.floating, float)):
        f = float(obj)
        return tidy(f) if math.isfinite(f) else None
    if isinstance(obj, np.integer):
        return int(obj)
    if isinstance(obj, np.bool_):
        return bool(obj)
    if isinstance(obj, np.ndarray) and obj.dtype.kind == "f":
        a = tidy_array(obj)
        return [None if v is None or not math.isfinite(v) else v for v in a.tolist()] if a.ndim == 1 else _clean(a.tolist())
    if isinstance(obj, np.ndarray):
        return _clean(obj.tolist())
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return _clean({f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)})
    if obj is None or isinstance(obj, (str, int, bool)):
        return obj
    return str(obj)
