"""What a sweep runs: grids (``NAME=START:STOP:STEP``), Monte Carlo draws, fixed values.

A sweep is a table of runs: one row per run, one column per varied parameter.
Grids are crossed (the first ``--param`` varies slowest, like nested loops);
``--sample`` draws ``--samples N`` values per sampled parameter, and when both
are given every grid point gets the same N draws (common random numbers, so
grid points differ only by the grid parameter).

Each sampled parameter has its own random stream, seeded by ``(seed,
crc32(name))``: adding or reordering ``--sample`` options does not change the
draws of the others, and the draws do not depend on the chunk size.

Names are spelt like the program's CLI flags without the dashes (``dry-mass``
for the field ``dry_mass_kg``) or as the fields of its Params; :func:`resolve_name`
maps them through the program's contract (:class:`~motionsim.core.program.Program`).
"""

from __future__ import annotations

import hashlib
import json
import math
import re
import zlib
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation

import numpy as np

from ..core.errors import InputError

DISTRIBUTIONS = {
    "normal": ("mu", "sigma"),
    "uniform": ("a", "b"),
    "lognormal": ("mu", "sigma"),
    "triangular": ("a", "m", "b"),
    "choice": None,  # any number of values
}
DIST_TEXT = "normal(mu,sigma), uniform(a,b), lognormal(mu,sigma), triangular(a,m,b) or choice(a,b,...)"
MAX_RUNS = 100_000_000


def _number(text: str, field_: str) -> Decimal:
    try:
        d = Decimal(text.strip())
    except InvalidOperation:
        raise InputError(field_, text, "a number") from None
    if not d.is_finite():
        raise InputError(field_, text, "a finite number")
    return d


def _value(text: str):
    """A value of --set or choice(): a number when it reads as one, else a string."""
    t = text.strip()
    low = t.lower()
    if low in ("true", "false"):
        return low == "true"
    if low in ("none", "null"):
        return None
    try:
        v = float(t)
    except ValueError:
        return t
    return int(v) if re.fullmatch(r"[+-]?\d+", t) else v


def grid_values(text: str, field_: str = "--param") -> list[float]:
    """``START:STOP:STEP`` (STOP included when it falls on the grid), ``a,b,c`` or one value.

    The arithmetic is decimal, so ``0:1:0.1`` gives 0.3, not 0.30000000000000004.
    """
    text = text.strip()
    if ":" in text:
        parts = text.split(":")
        if len(parts) != 3:
            raise InputError(field_, text, "START:STOP:STEP (three numbers)")
        start, stop, step = (_number(s, field_) for s in parts)
        if step == 0:
            raise InputError(field_, text, "a STEP other than 0")
        if (stop - start) * step < 0:
            raise InputError(field_, text, "a STEP whose sign leads from START to STOP")
        n = int((stop - start) / step) + 1  # truncation: STOP only when on the grid
        if n > MAX_RUNS:
            raise InputError(field_, text, f"at most {MAX_RUNS} values")
        return [float(start + i * step) for i in range(n)]
    if "," in text:
        return [float(_number(s, field_)) for s in text.split(",")]
    return [float(_number(text, field_))]


@dataclass(frozen=True)
class Sample:
    name: str
    dist: str
    args: tuple

    def draw(self, n: int, seed: int) -> np.ndarray:
        rng = np.random.default_rng([int(seed), zlib.crc32(self.name.encode())])
        a = self.args
        if self.dist == "normal":
            return rng.normal(a[0], a[1], n)
        if self.dist == "uniform":
            return rng.uniform(a[0], a[1], n)
        if self.dist == "lognormal":
            return rng.lognormal(a[0], a[1], n)
        if self.dist == "triangular":
            return rng.triangular(a[0], a[1], a[2], n)
        idx = rng.integers(0, len(a), n)
        if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in a):
            return np.asarray(a, float)[idx]
        return np.asarray(a, object)[idx]

    def center(self):
        """A typical value, checked against the parameter's range before running."""
        a = self.args
        if self.dist in ("normal",):
            return a[0]
        if self.dist == "lognormal":
            return math.exp(a[0])
        if self.dist == "uniform":
            return 0.5 * (a[0] + a[1])
        if self.dist == "triangular":
            return a[1]
        return a[0]


def parse_sample(text: str) -> tuple[str, Sample]:
    """``NAME=DIST(args)`` -> (NAME, Sample)."""
    name, _, rhs = text.partition("=")
    name = name.strip()
    m = re.fullmatch(r"\s*([a-z]+)\s*\((.*)\)\s*", rhs)
    if not name or not m:
        raise InputError("--sample", text, f"NAME=DIST(...), DIST one of {DIST_TEXT}")
    dist, argtext = m.group(1), m.group(2)
    if dist not in DISTRIBUTIONS:
        raise InputError("--sample", text, f"a distribution among {DIST_TEXT}")
    raw = [s for s in argtext.split(",")] if argtext.strip() else []
    if dist == "choice":
        if not raw:
            raise InputError("--sample", text, "choice(a,b,...) with at least one value")
        args = tuple(_value(s) for s in raw)
    else:
        want = DISTRIBUTIONS[dist]
        if len(raw) != len(want):
            raise InputError("--sample", text, f"{dist}({','.join(want)})")
        args = tuple(float(_number(s, "--sample")) for s in raw)
        if dist in ("normal", "lognormal") and args[1] < 0:
            raise InputError("--sample", text, "sigma >= 0")
        if dist == "uniform" and not args[0] <= args[1]:
            raise InputError("--sample", text, "uniform(a,b) with a <= b")
        if dist == "triangular" and not (args[0] <= args[1] <= args[2] and args[0] < args[2]):
            raise InputError("--sample", text, "triangular(a,m,b) with a <= m <= b and a < b")
    return name, Sample(name, dist, args)


def parse_assignment(text: str, option: str) -> tuple[str, str]:
    name, eq, rhs = text.partition("=")
    if not eq or not name.strip() or not rhs.strip():
        raise InputError(option, text, "NAME=VALUE")
    return name.strip(), rhs.strip()


# ---------------------------------------------------------------------------
# names


def resolve_name(name: str, program) -> str:
    """A sweep NAME -> the field of ``program``'s Params it sets; unknown names list the accepted ones.

    NAME is the field's name (``dry_mass_kg``, or dashed), the program's CLI flag without its dashes
    (``dry-mass``, :meth:`~motionsim.core.program.Program.field_of_flag`), or the start of exactly one
    field's name before its unit suffix (``dry_mass``).
    """
    fields = [f.name for f in program.param_fields()]
    text = name.strip()
    cand = text.replace("-", "_")
    if cand in fields:
        return cand
    found = program.field_of_flag(text)
    if found is not None:
        return found
    pref = [f for f in fields if f.startswith(cand + "_")]
    if len(pref) == 1:
        return pref[0]
    accepted = sorted({f.replace("_", "-") for f in fields} | {program.flag_of(f)[2:] for f in fields})
    raise InputError("parameter", name, "one of " + ", ".join(accepted))


# ---------------------------------------------------------------------------
# the spec


@dataclass
class SweepSpec:
    """Everything that defines the rows of a sweep (and so its hash)."""

    program: str
    grids: dict = field(default_factory=dict)      # field -> list of values
    samples: dict = field(default_factory=dict)    # field -> Sample
    n_samples: int = 0
    seed: int | None = None
    fixed: dict = field(default_factory=dict)      # field -> value (--set)
    method: str | None = None
    dt: float | None = None
    rtol: float = 1e-9
    atol: float = 1e-12
    chunk_size: int = 0

    @property
    def n_grid(self) -> int:
        n = 1
        for v in self.grids.values():
            n *= len(v)
        return n

    @property
    def n_runs(self) -> int:
        if self.samples:
            return self.n_grid * self.n_samples
        return self.n_grid if self.grids else (1 if not self.samples else 0)

    @property
    def names(self) -> list[str]:
        return list(self.grids) + [n for n in self.samples if n not in self.grids]

    def n_chunks(self) -> int:
        return max(1, math.ceil(self.n_runs / self.chunk_size))

    def chunk_bounds(self, i: int) -> tuple[int, int]:
        lo = i * self.chunk_size
        return lo, min(self.n_runs, lo + self.chunk_size)

    def canonical(self) -> dict:
        return {
            "program": self.program,
            "grids": {k: list(v) for k, v in self.grids.items()},
            "samples": {k: [s.dist, list(s.args)] for k, s in self.samples.items()},
            "n_samples": self.n_samples,
            "seed": self.seed,
            "fixed": self.fixed,
            "method": self.method,
            "dt": self.dt,
            "rtol": self.rtol,
            "atol": self.atol,
            "chunk_size": self.chunk_size,
        }

    def digest(self, extra: str = "") -> str:
        text = json.dumps(self.canonical(), sort_keys=True, default=repr) + extra
        return hashlib.sha256(text.encode()).hexdigest()[:20]

    def rows(self, lo: int, hi: int) -> dict[str, np.ndarray]:
        """Parameter values of runs lo..hi-1 (columns)."""
        idx = np.arange(lo, hi, dtype=np.int64)
        cols: dict[str, np.ndarray] = {}
        n_s = self.n_samples if self.samples else 1
        g_idx = idx // n_s
        s_idx = idx % n_s
        # grid: first name slowest (row-major unravel)
        sizes = [len(v) for v in self.grids.values()]
        if self.grids:
            parts = np.unravel_index(g_idx, sizes)
            for (name, vals), k in zip(self.grids.items(), parts):
                cols[name] = np.asarray(vals, float)[k]
        if self.samples:
            draws = self._draws()
            for name, arr in draws.items():
                cols[name] = arr[s_idx]
        return cols

    def _draws(self) -> dict[str, np.ndarray]:
        cache = getattr(self, "_draw_cache", None)
        if cache is None:
            cache = {n: s.draw(self.n_samples, self.seed) for n, s in self.samples.items()}
            object.__setattr__(self, "_draw_cache", cache)
        return cache


def default_chunk_size(n_runs: int) -> int:
    """Depends on the run count only, so that a resumed sweep cuts the same chunks."""
    return int(min(10_000, max(16, math.ceil(n_runs / 50))))
