"""Shared helpers of the benchmarks (not tests): runs to time, the C reference loops, tables.

The C loops in benchmarks/c/ are BENCHMARK-ONLY restatements of a model's equations, used to
measure how close motionsim's compiled batch gets to hand-written C.  They are never used by
motionsim itself (physics once: src/motionsim/models/<name>.py).
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, os.environ.get("MOTIONSIM_SRC", str(ROOT / "src")))
os.environ.setdefault("MOTIONSIM_CACHE", "/tmp/mscache-bench")

C_DIR = HERE / "c"
BUILD = Path(os.environ.get("MOTIONSIM_BENCH_BUILD", "/tmp/motionsim-bench-build"))
METHOD_CODES = {"euler": 0, "semi-implicit-euler": 1, "heun": 2, "seed-pc2": 3, "rk4": 4, "seed-abm4": 5,
                "seed-abm4-rk4start": 6}
SKIP_FIELDS = {"t_end", "t1", "dt", "t0", "duration", "kg_m"}   # kg_m: the C boat keeps G at B
#: parameters set for the benchmarks where a model's defaults make a trivial run
#: (the boat: the bottle model with G at B, which benchmarks/c/models/boat.h restates)
FIXED = {"reference": {"k_ps2": 4.0, "x0_m": 1.0, "c_ps": 0.1},
         "boat": {"hydrodynamics": "none", "kg_m": 0.29523195876288655}}


def base_of(name, mod):
    return mod.MODEL.Params().replace(**FIXED.get(name, {}))


def fixed_options(name):
    return [f"{k.replace('_', '-')}={v!r}" for k, v in FIXED.get(name, {}).items()]


def load(name):
    """A program as the benchmarks use it: its ``MODEL``, ``run`` and ``program`` (the registry's)."""
    from types import SimpleNamespace

    from motionsim import programs

    prog = programs.get(name)
    return SimpleNamespace(__name__=name, MODEL=prog.model, run=prog.run, program=prog)


def numerics(name, mod):
    """The program's own method and step."""
    from motionsim.sweep.engine import default_numerics

    return default_numerics(mod.program)


def perturbed_batch(mod, n, seed=1, distinct=2000, spread=0.05, base=None):
    """P, Y0 rows for n runs: base parameters with numeric fields moved by up to +-spread.

    Only runs sharing the base run's table and end time are kept (run_batch takes one of each);
    ``distinct`` different parameter sets are tiled up to n.
    """
    model = mod.MODEL
    base = base if base is not None else base_of(mod.__name__.rsplit(".", 1)[-1], mod)
    pk0 = model.pack(base)
    rng = np.random.default_rng(seed)
    fields = []
    for f in dataclasses.fields(base):
        d = getattr(base, f.name)
        if f.name in SKIP_FIELDS or f.name.startswith("t_") or not f.metadata or f.metadata.get("choices"):
            continue
        if isinstance(d, float) and not isinstance(d, bool) and d != 0.0 and np.isfinite(d):
            # keep only fields that leave the table and the end time alone (run_batch takes one of each)
            try:
                pk1 = model.pack(dataclasses.replace(base, **{f.name: d * (1 + spread)}))
            except Exception:
                continue
            if pk1.tab.shape == pk0.tab.shape and np.array_equal(pk1.tab, pk0.tab) and pk1.t1 == pk0.t1:
                fields.append(f)
    P, Y0 = [], []
    tries = 0
    while len(P) < min(distinct, n) and tries < 20 * distinct:
        tries += 1
        ch = {}
        for f in fields:
            v = getattr(base, f.name) * (1 + spread * rng.uniform(-1, 1))
            lo, hi = f.metadata.get("lo"), f.metadata.get("hi")
            if lo is not None:
                v = max(v, lo)
            if hi is not None:
                v = min(v, hi)
            ch[f.name] = v
        try:
            prm = dataclasses.replace(base, **ch)
            pk = model.pack(prm)
        except Exception:
            continue
        if pk.tab.shape != pk0.tab.shape or not np.array_equal(pk.tab, pk0.tab) or pk.t1 != pk0.t1 or pk.t0 != pk0.t0:
            continue
        P.append(np.asarray(pk.p, float))
        Y0.append(np.asarray(pk.y0, float))
    if not P:
        P, Y0 = [pk0.p], [pk0.y0]
    P, Y0 = np.array(P), np.array(Y0)
    reps = -(-n // len(P))
    return np.tile(P, (reps, 1))[:n].copy(), np.tile(Y0, (reps, 1))[:n].copy(), pk0


# ---------------------------------------------------------------------------- C loops


def have_gcc() -> bool:
    return shutil.which("gcc") is not None


def build_c(model_name: str, kind: str, method: str, n_p: int, tab_rows: int | None = None,
            defines: tuple[str, ...] = ()) -> Path:
    """Compile benchmarks/c/<kind>.c for models/<model_name>.h (cached by source hash); ``defines``:
    macros to set (-D), e.g. MS_UNSHARED."""
    header = C_DIR / "models" / f"{model_name}.h"
    srcs = [C_DIR / f"{kind}.c", C_DIR / "steppers.h", C_DIR / "common.h", C_DIR / "io.h", header]
    if kind == "scalar":
        flags = ["-O3", "-fopenmp"]
    else:
        flags = ["-O3", "-march=native", "-ffast-math", "-fopenmp", f"-DMETHOD={METHOD_CODES[method]}", f"-DNP={max(n_p, 1)}"]
        if tab_rows:
            flags.append(f"-DTAB_ROWS={tab_rows}")
    flags += [f"-D{d}" for d in defines]
    digest = hashlib.sha1(b"".join(p.read_bytes() for p in srcs) + " ".join(flags).encode()).hexdigest()[:12]
    exe = BUILD / f"{model_name}_{kind}{''.join('_' + d.lower() for d in defines)}_{digest}"
    if not exe.exists():
        BUILD.mkdir(parents=True, exist_ok=True)
        cmd = ["gcc", *flags, f'-DMODEL_H="models/{model_name}.h"', "-I", str(C_DIR), "-o", str(exe) + ".tmp",
               str(C_DIR / f"{kind}.c"), "-lm"]
        subprocess.run(cmd, check=True, cwd=C_DIR)
        os.replace(str(exe) + ".tmp", exe)
    return exe


def run_c(exe: Path, P, Y0, tab, t0, t1, h, method: str, threads: int, reps: int = 1):
    """Run a C loop on the given rows; returns (seconds, total steps, dict of outputs)."""
    BUILD.mkdir(parents=True, exist_ok=True)
    inp = BUILD / f"in_{os.getpid()}.bin"
    out = BUILD / f"out_{os.getpid()}.bin"
    R, npar = P.shape
    n = Y0.shape[1]
    tab = np.ascontiguousarray(tab, float)
    with open(inp, "wb") as fh:
        np.array([R, npar, n, tab.shape[0], tab.shape[1], METHOD_CODES[method]], np.int64).tofile(fh)
        np.array([t0, t1, h], float).tofile(fh)
        np.ascontiguousarray(P, float).tofile(fh)
        np.ascontiguousarray(Y0, float).tofile(fh)
        tab.tofile(fh)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_PROC_BIND="false")
    res = subprocess.run([str(exe), str(inp), str(out), str(reps)], capture_output=True, text=True, env=env, check=True)
    info = dict(kv.split("=") for kv in res.stdout.split())
    raw = np.fromfile(out, np.float64)
    status = raw[:R].view(np.int64)
    t_end = raw[R:2 * R]
    y_end = raw[2 * R:2 * R + R * n].reshape(R, n)
    steps = raw[2 * R + R * n:].view(np.int64)
    inp.unlink(missing_ok=True)
    out.unlink(missing_ok=True)
    return float(info["seconds"]), int(info["steps"]), {"status": status, "t_end": t_end, "y_end": y_end, "steps": steps}


def agreement(a, b) -> float:
    """Largest difference of final states, relative to (1 + |value|)."""
    a, b = np.asarray(a), np.asarray(b)
    ok = np.isfinite(a) & np.isfinite(b)
    if not ok.any():
        return float("nan")
    return float(np.max(np.abs(a[ok] - b[ok]) / (1 + np.abs(b[ok]))))


# ---------------------------------------------------------------------------- timing and tables


def best_of(fn, reps=3, min_time=0.0):
    best = float("inf")
    out = None
    for _ in range(reps):
        t0 = time.perf_counter()
        out = fn()
        best = min(best, time.perf_counter() - t0)
        if best > min_time and min_time:
            break
    return best, out


def per_call(fn, reps=3, min_time=0.02):
    """Best time of one call of fn over ``reps`` repetitions, each calling it in a loop long enough
    (at least min_time s) that the clock's own cost and one call's cold caches do not count: a
    run of a few microseconds is timed as well as one of seconds.  Returns (seconds, last result)."""
    t0 = time.perf_counter()
    out = fn()
    once = max(time.perf_counter() - t0, 1e-9)
    n = max(1, int(min_time / once))
    best = float("inf")
    for _ in range(reps):
        t0 = time.perf_counter()
        for _ in range(n):
            out = fn()
        best = min(best, (time.perf_counter() - t0) / n)
    return best, out


def table(rows, headers):
    w = [max(len(str(h)), *(len(str(r[i])) for r in rows)) for i, h in enumerate(headers)]
    line = "  ".join(str(h).rjust(w[i]) for i, h in enumerate(headers))
    print(line)
    print("-" * len(line))
    for r in rows:
        print("  ".join(str(v).rjust(w[i]) for i, v in enumerate(r)))


class IdleMeter:
    """The machine's idle CPU share over a block (/proc/stat; None where there is none): a
    parallel loop whose threads finish unevenly leaves CPUs idle while its wall clock runs."""

    def __enter__(self):
        self._t0 = self._ticks()
        self.share = None
        return self

    def __exit__(self, *exc):
        t1 = self._ticks()
        if self._t0 and t1 and t1[1] > self._t0[1]:
            self.share = (t1[0] - self._t0[0]) / (t1[1] - self._t0[1])

    @staticmethod
    def _ticks():
        try:
            with open("/proc/stat") as fh:
                f = [int(x) for x in fh.readline().split()[1:]]
        except (OSError, ValueError):
            return None
        return f[3] + f[4], sum(f[:8])  # (idle + iowait, all)


def contention_note():
    try:
        load1 = os.getloadavg()[0]
    except OSError:
        return ""
    ncpu = os.cpu_count() or 1
    return (f"load average {load1:.2f} on {ncpu} cores" + (" (OTHER WORK RUNNING: figures under contention)"
                                                          if load1 > 0.5 else ""))


def fmt(x, d=3):
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    if abs(x) >= 1e4:
        return f"{x:,.0f}"
    return f"{x:.{d}g}"


def sample_options(mod, k=3, spread=0.05, prefer=()):
    """``--sample`` strings for a Monte Carlo: preferred fields, else the first k perturbable numeric fields."""
    base = base_of(mod.__name__.rsplit(".", 1)[-1], mod)
    out = []
    names = list(prefer)
    for f in dataclasses.fields(base):
        d = getattr(base, f.name)
        if len(names) >= k:
            break
        if f.name in names or f.name in SKIP_FIELDS or f.name.startswith("t_") or not f.metadata or f.metadata.get("choices"):
            continue
        if isinstance(d, float) and d != 0.0 and np.isfinite(d):
            names.append(f.name)
    for name in names[:k]:
        f = {f.name: f for f in dataclasses.fields(base)}[name]
        d = getattr(base, name)
        lo_, hi_ = sorted((d * (1 - spread), d * (1 + spread))) if d else (-spread, spread)
        if f.metadata.get("lo") is not None:
            lo_ = max(lo_, f.metadata["lo"])
        if f.metadata.get("hi") is not None:
            hi_ = min(hi_, f.metadata["hi"])
        out.append(f"{name.replace('_', '-')}=uniform({lo_!r},{hi_!r})")
    return out


def first_model(names):
    for n in names:
        try:
            load(n)
            return n
        except Exception:
            continue
    return "reference"
