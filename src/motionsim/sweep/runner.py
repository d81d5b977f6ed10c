"""Plan a sweep, run its chunks (in-process, a local Dask cluster, or a remote one), save them.

Chunks are the unit of work everywhere: a chunk is computed by
:func:`motionsim.sweep.engine.compute_chunk` (in this process or on a Dask
worker), then written by this process to the parts folder as soon as it
arrives (:class:`motionsim.sweep.store.PartStore`).  An interrupted sweep
(Ctrl-C, a crash, a lost client) leaves only whole chunk files; ``resume=True``
computes the missing ones.  A worker killed mid-sweep is Dask's business: the
scheduler hands its chunks to another worker.
"""

from __future__ import annotations

import math
import secrets
import time
from dataclasses import dataclass

from .. import __version__
from ..core.errors import InputError
from . import engine
from .checks import check_grid, check_ranges
from .spec import SweepSpec, _value, default_chunk_size, grid_values, parse_assignment, parse_sample, resolve_name
from .store import PartStore


class SweepInterrupted(KeyboardInterrupt):
    """Ctrl-C (or a test hook) stopped the sweep; the parts folder can be resumed."""

    def __init__(self, done: int, total: int, parts):
        self.done, self.total, self.parts = done, total, parts
        super().__init__(f"{done} of {total} chunks saved in {parts}; run the same command with --resume to finish")


@dataclass
class Plan:
    spec: SweepSpec
    program: object   # the :class:`~motionsim.core.program.Program` swept
    base: object
    digest: str

    @property
    def model(self):
        return self.program.model


def plan(program: str, params=(), samples=(), n_samples: int = 0, seed: int | None = None, fixed=(),
         method: str | None = None, dt: float | None = None, rtol: float = 1e-9, atol: float = 1e-12,
         chunk_size: int | None = None) -> Plan:
    """Parse the options of ``motionsim sweep`` into a checked :class:`Plan`.

    params: ``NAME=START:STOP:STEP`` (or ``NAME=a,b,c``) strings; samples:
    ``NAME=DIST(args)`` strings; fixed: ``NAME=VALUE`` strings (--set).
    """
    from ..core.methods import get_method
    from ..core.simulate import check_step

    prog = engine.load_program(program)
    P = prog.params
    fixed_d = {}
    for text in fixed:
        name, rhs = parse_assignment(text, "--set")
        fixed_d[resolve_name(name, prog)] = _value(rhs)
    base = engine.base_params(prog, fixed_d)
    grids = {}
    for text in params:
        name, rhs = parse_assignment(text, "--param")
        field_ = resolve_name(name, prog)
        if field_ in grids:
            raise InputError("--param", text, f"each parameter once ({name} is given twice)")
        grids[field_] = grid_values(rhs, f"--param {name}")
    sampled = {}
    for text in samples:
        name, s = parse_sample(text)
        field_ = resolve_name(name, prog)
        if field_ in grids or field_ in sampled:
            raise InputError("--sample", text, f"a parameter not already swept ({name})")
        sampled[field_] = type(s)(field_, s.dist, s.args)
    if sampled and n_samples <= 0:
        raise InputError("--samples", n_samples, "a number of draws >= 1 with --sample")
    if n_samples and not sampled:
        raise InputError("--samples", n_samples, "--sample NAME=DIST(...) to draw from")
    check_ranges(prog, grids, n_samples if sampled else 1)
    # check before running anything: the first run, each grid's ends, each draw's centre (with the
    # others at their first values: some parameters are only valid together, e.g. the boat's sea and wind)
    firsts = {name: engine.coerce(P, name, vals[0]) for name, vals in grids.items()}
    firsts.update({name: engine.coerce(P, name, s.args[0] if s.dist == "choice" else s.center())
                   for name, s in sampled.items()})
    first = base.replace(**firsts) if firsts else base
    pk = prog.model.pack(first)
    for name, vals in grids.items():
        for v in (min(vals), max(vals)):
            prog.model.pack(first.replace(**{name: engine.coerce(P, name, v)}))
    for name, s in sampled.items():
        for v in (s.args if s.dist == "choice" else (s.center(),)):
            first.replace(**{name: engine.coerce(P, name, v)})
    num = engine.default_numerics(prog, base)
    method = method or num["method"]
    dt = float(dt if dt is not None else num["dt"])
    get_method(method)
    engine.check_finite_step(dt)
    check_step(dt, pk.t0, pk.t1)
    spec = SweepSpec(program=program, grids=grids, samples=sampled, n_samples=int(n_samples), seed=seed,
                     fixed=fixed_d, method=method, dt=dt, rtol=rtol, atol=atol)
    if spec.n_runs > 100_000_000:
        raise InputError("sweep", spec.n_runs, "at most 100,000,000 runs")
    centres = {k: v for k, v in firsts.items() if k in sampled}
    check_grid(prog, base.replace(**centres) if centres else base, spec, engine.coerce)
    spec.chunk_size = int(chunk_size) if chunk_size else default_chunk_size(spec.n_runs)
    if spec.chunk_size < 1:
        raise InputError("--chunk-size", chunk_size, "a number of runs >= 1")
    return Plan(spec=spec, program=prog, base=base, digest=engine.model_digest(prog))


def _task(pl: Plan, i: int, in_worker: bool) -> dict:
    lo, hi = pl.spec.chunk_bounds(i)
    return {
        "program": pl.spec.program, "fixed": pl.spec.fixed, "rows": pl.spec.rows(lo, hi), "n": hi - lo,
        "method": pl.spec.method, "dt": pl.spec.dt, "rtol": pl.spec.rtol, "atol": pl.spec.atol,
        "index": i, "in_worker": in_worker, "digest": pl.digest,
    }


def compute_task(task: dict) -> dict:
    """What a worker runs: checks that it has the same physics as the client, then the chunk."""
    mine = engine.model_digest(engine.load_program(task["program"]))
    if task.get("digest") and mine != task["digest"]:
        raise RuntimeError(f"this worker's {task['program']} model differs from the client's "
                           f"({mine} != {task['digest']}): install the same motionsim on every machine")
    return engine.compute_chunk(task)


def _manifest(pl: Plan) -> dict:
    spec = pl.spec
    return {"hash": spec.digest(pl.digest), "spec": spec.canonical(), "n_runs": spec.n_runs,
            "n_chunks": spec.n_chunks(), "model_digest": pl.digest, "motionsim": __version__,
            "base_params": pl.base.as_dict()}


class _Progress:
    """A rich progress bar (runs, runs per second) on stderr; silent when disabled."""

    def __init__(self, enabled: bool, total: int, done: int, label: str):
        self.enabled = enabled
        self.t0 = time.perf_counter()
        self.new = 0
        if not enabled:
            return
        from rich.console import Console
        from rich.progress import (BarColumn, MofNCompleteColumn, Progress, ProgressColumn, TextColumn,
                                   TimeElapsedColumn, TimeRemainingColumn)
        from rich.text import Text

        outer = self

        class Rate(ProgressColumn):
            def render(self, task):
                el = time.perf_counter() - outer.t0
                rate = outer.new / el if el > 0 and outer.new else 0.0
                return Text(f"{rate:,.0f} runs/s", style="progress.data.speed")

        self.bar = Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(), Rate(),
                            TimeElapsedColumn(), TimeRemainingColumn(), console=Console(stderr=True),
                            transient=False)
        self.bar.start()
        self.task = self.bar.add_task(label, total=total, completed=done)

    def advance(self, runs: int):
        self.new += runs
        if self.enabled:
            self.bar.advance(self.task, runs)

    def close(self):
        if self.enabled:
            self.bar.stop()


def _dask_config():
    """Worker environment for numpy/numba-heavy chunks.

    dask.distributed's nanny sets MALLOC_TRIM_THRESHOLD_=65536 in every worker it
    spawns (config key ``distributed.nanny.pre-spawn-environ``).  Setting that
    variable at all switches off glibc's dynamic mmap threshold, so every large
    temporary array is mmap'ed and page-faulted afresh: numpy-heavy chunks ran
    about 1.9x slower.  A value of None removes the variable from the worker's
    environment.  It must be set after ``import distributed`` (which merges its
    defaults back in; dask/distributed#8143).  Remote workers read their own
    config: see the README's sweep section (a YAML file with the same key).
    """
    import dask
    import distributed  # noqa: F401  (merge its defaults first)

    return dask.config.set({"distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None})


def run_sweep(pl: Plan, out, resume: bool = False, workers: int = 0, scheduler: str | None = None,
              progress: bool = True, keep_parts: bool = False, on_chunk=None, cluster_kwargs=None) -> dict:
    """Run the plan's missing chunks, write them, then the output; return figures of the run.

    workers: 0 = in this process (numba over all cores); N >= 1 = a local Dask
    cluster of N single-threaded worker processes.  scheduler: the address of an
    existing dask.distributed scheduler (``tcp://host:8786``).  on_chunk(index,
    n_done): called after each chunk is saved (tests use it to interrupt).
    """
    store = PartStore(out)
    spec = pl.spec
    if spec.samples and spec.seed is None:
        old = store.read_manifest() if resume else None
        spec.seed = (old or {}).get("spec", {}).get("seed") if old else None
        if spec.seed is None:
            spec.seed = secrets.randbits(32)
    manifest = _manifest(pl)
    done = store.prepare(manifest, resume)
    n_chunks = spec.n_chunks()
    todo = [i for i in range(n_chunks) if i not in done]
    runs_done = sum(spec.chunk_bounds(i)[1] - spec.chunk_bounds(i)[0] for i in done)
    stats = {"n_runs": spec.n_runs, "n_chunks": n_chunks, "skipped": len(done), "computed": [], "n_invalid": 0,
             "n_diverged": 0, "first_invalid": "", "seed": spec.seed, "hash": manifest["hash"], "out": str(store.out)}
    bar = _Progress(progress, spec.n_runs, runs_done, f"{spec.program} sweep")
    t0 = time.perf_counter()
    saved = len(done)

    def save(res):
        nonlocal saved
        i = res["index"]
        store.write_chunk(i, res["columns"])
        saved += 1
        stats["computed"].append(i)
        stats["n_invalid"] += res["n_invalid"]
        stats["n_diverged"] += res.get("n_diverged", 0)
        if res["invalid"] and not stats["first_invalid"]:
            stats["first_invalid"] = res["invalid"]
        lo, hi = spec.chunk_bounds(i)
        bar.advance(hi - lo)
        if on_chunk is not None:
            on_chunk(i, saved)

    try:
        if todo:
            if scheduler or workers:
                _run_dask(pl, todo, save, workers, scheduler, cluster_kwargs or {})
            else:
                for i in todo:
                    save(compute_task(_task(pl, i, False)))
    except KeyboardInterrupt:
        bar.close()
        raise SweepInterrupted(len(store.done()), n_chunks, store.parts) from None
    except BaseException:
        bar.close()
        raise
    bar.close()
    wall = time.perf_counter() - t0
    stats["rows"] = store.assemble(n_chunks, keep_parts=keep_parts)
    if keep_parts:
        stats["parts"] = str(store.parts)
    stats["wall_s"] = wall
    computed_runs = sum(spec.chunk_bounds(i)[1] - spec.chunk_bounds(i)[0] for i in stats["computed"])
    stats["runs_per_s"] = computed_runs / wall if wall > 0 else math.inf
    stats["method"], stats["dt_s"] = spec.method, spec.dt
    return stats


def _run_dask(pl: Plan, todo, save, workers: int, scheduler: str | None, cluster_kwargs: dict):
    try:
        import distributed
    except ImportError:
        raise InputError("--workers" if workers else "--scheduler", workers or scheduler,
                         "an installation with dask.distributed (pip install 'motionsim[dist]')") from None
    cfg = _dask_config()
    cfg.__enter__()
    cluster = client = None
    futures = []
    try:
        if scheduler:
            _check_reachable(scheduler)
            try:
                client = distributed.Client(scheduler, timeout="10s")
            except (OSError, TimeoutError) as exc:
                raise InputError("--scheduler", scheduler, f"the address of a running dask scheduler ({exc})") from None
        else:
            kw = dict(n_workers=int(workers), threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=":0")
            kw.update(cluster_kwargs)
            cluster = distributed.LocalCluster(**kw)
            client = distributed.Client(cluster)
        key = pl.spec.digest(pl.digest)
        futures = [client.submit(compute_task, _task(pl, i, True), key=f"motionsim-chunk-{key}-{i}", pure=False,
                                 retries=2) for i in todo]
        for fut in distributed.as_completed(futures):
            res = fut.result()
            save(res)
            fut.release()
    finally:
        try:
            if client is not None:
                for f in futures:
                    f.cancel()
                client.close(timeout=10)
            if cluster is not None:
                cluster.close(timeout=10)
        finally:
            cfg.__exit__(None, None, None)


def _check_reachable(address: str):
    """Refuse an address nobody listens on at once (the Dask client would retry for its timeout)."""
    import socket
    from urllib.parse import urlsplit

    u = urlsplit(address if "://" in address else "tcp://" + address)
    if u.scheme not in ("tcp", "tls") or not u.hostname:
        raise InputError("--scheduler", address, "an address like tcp://HOST:8786")
    try:
        socket.create_connection((u.hostname, u.port or 8786), timeout=5).close()
    except OSError as exc:
        raise InputError("--scheduler", address, f"the address of a running dask scheduler ({exc})") from None


#: most runs one sweep stores whole (each is a full trajectory: a few MB)
MAX_TRAJECTORIES = 1000


def parse_runs(text: str, n_runs: int) -> list[int]:
    """``--trajectories`` run numbers: ``0,5,17`` or ranges ``10-19`` (row numbers of the results, from 0)."""
    runs: list[int] = []
    for part in str(text).split(","):
        part = part.strip()
        try:
            if "-" in part[1:]:  # a range a-b (a leading "-" is a negative number: refused below)
                lo, hi = int(part[0] + part[1:].split("-", 1)[0]), int(part[1:].split("-", 1)[1])
            else:
                lo = hi = int(part)
        except ValueError:
            lo, hi = 0, -1
        if hi < lo:
            raise InputError("--trajectories", text, "run numbers like 0,5,17 or a range 10-19")
        if hi - lo >= MAX_TRAJECTORIES:
            raise InputError("--trajectories", text, f"at most {MAX_TRAJECTORIES} runs stored whole ({part} is {hi - lo + 1})")
        runs.extend(range(lo, hi + 1))
    bad = [r for r in runs if not 0 <= r < n_runs]
    if bad:
        raise InputError("--trajectories", text, f"run numbers from 0 to {n_runs - 1} (the sweep has {n_runs} runs; "
                         f"{bad[0]} is not one)")
    runs = sorted(set(runs))
    if len(runs) > MAX_TRAJECTORIES:
        raise InputError("--trajectories", text, f"at most {MAX_TRAJECTORIES} runs stored whole ({len(runs)} asked)")
    return runs


def trajectories_path(out) -> "Path":  # noqa: F821
    """results.parquet -> results.trajectories.parquet (the same format as the results)."""
    from pathlib import Path

    out = Path(out)
    return out.with_name(f"{out.stem}.trajectories{out.suffix}")


def run_trajectories(pl: Plan, runs) -> "pd.DataFrame":  # noqa: F821
    """Full trajectories of some runs of a sweep: one row per step, the run's number first.

    Each run is the sweep's own (the same parameters, method and step) through ``simulate``;
    its last row is that run's final state in the results.  A run whose parameters are out of
    range (status 'invalid' in the results) or that diverges is left out.  Call after ``run_sweep`` when the sweep
    draws samples without a seed (it picks the seed)."""
    import dataclasses

    import pandas as pd

    from ..core.errors import MotionsimError
    from ..core.simulate import simulate

    spec = pl.spec
    model = pl.model
    conv = {k: engine.coercer(pl.program.params, k) for k in spec.names}
    frames = []
    for i in runs:
        vals = {k: conv[k](v[0]) for k, v in spec.rows(int(i), int(i) + 1).items()}
        try:
            prm = dataclasses.replace(pl.base, **vals) if vals else pl.base
            res = simulate(model, prm, method=spec.method, dt=spec.dt, rtol=spec.rtol, atol=spec.atol)
        except MotionsimError:
            continue
        df = res.to_dataframe()
        df.insert(0, "run", int(i))
        frames.append(df)
    if not frames:
        return pd.DataFrame({"run": pd.Series(dtype="int64"), "t": pd.Series(dtype=float)})
    out = pd.concat(frames, ignore_index=True)
    out.attrs = {"units": frames[0].attrs.get("units", {}), "program": spec.program}
    return out


def write_trajectories(pl: Plan, runs, out) -> tuple["Path", int]:  # noqa: F821
    """Write :func:`run_trajectories` next to the results (atomically); returns (path, rows)."""
    from ..io import atomic_write, atomic_write_parquet

    path = trajectories_path(out)
    df = run_trajectories(pl, runs)
    df.attrs = {}
    if path.suffix == ".parquet":
        atomic_write_parquet(path, df)
    else:
        atomic_write(path, df.to_csv(index=False))
    return path, len(df)


def read_results(path) -> "pd.DataFrame":  # noqa: F821
    import pandas as pd

    return pd.read_parquet(path) if str(path).endswith(".parquet") else pd.read_csv(path)


__all__ = ["plan", "run_sweep", "read_results", "run_trajectories", "write_trajectories", "SweepInterrupted", "Plan"]
