"""A model's first run on a machine: answered in seconds while its compiled code builds.

Compiling a model's driver takes 15-25 s on a small machine, once; later runs load it from the cache
in well under a second.  So a single run of a model whose compiled driver is not in the cache yet
runs the same driver source and physics interpreted (:data:`~.arithmetic.INTERPRETED`: IEEE doubles
in Python, the same figures to the printed digits though not always to the last bit), while a
detached process compiles the driver into the cache; the runs after it are compiled.  A run too long
to interpret in a few seconds compiles here instead.  Either way one line on stderr says so.

``MOTIONSIM_FIRST_RUN``: ``interpret`` (the default) or ``compile`` (compile in this process and
wait, without a status line, as the tests do: their numbers are the compiled ones, bit for bit).
"""

from __future__ import annotations

import os
import subprocess
import sys
import time

#: the longest fixed-step run interpreted when no terminal event ends it sooner (steps; the boat's
#: 6,000 take about 2 s)
MAX_INTERPRETED_STEPS = 20_000
#: the compile's duration in the status lines (2 cores, benchmarks/bench_compile.py)
ABOUT = "about 20 s"

_READY: set = set()
_TOLD: set = set()


def model_key(model):
    """What identifies a model's compiled driver (its module and sizes)."""
    return (model.module, model.n_pos, model.n_vel, len(model.events), len(model.outputs), bool(model.fast_rk4))


def _cached(fn) -> bool:
    """True if numba function ``fn`` has compiled code in memory or an index in its disk cache."""
    if getattr(fn, "overloads", None):
        return True
    try:
        return os.path.exists(fn._cache._cache_file._index_path)
    except AttributeError:
        return False


def compiled_ready(model) -> bool:
    """True if the model's compiled single-run driver is loaded or in the cache."""
    key = model_key(model)
    if key in _READY:
        return True
    from .kernels import is_loaded, kernel_file

    if not is_loaded(model.module) and not kernel_file(*key)[0].exists():
        return False  # (not even its driver's module in the cache: nothing to load it for)
    if _cached(model.kernels().run_at):
        _READY.add(key)
        return True
    return False


def ready(model) -> None:
    """Mark the model's compiled drivers as loaded in this process."""
    _READY.add(model_key(model))


def quiet(model) -> None:
    """No status line for this model's compile in this process (its caller says what it does)."""
    _TOLD.add(("compile", model.name))


def mode() -> str:
    m = os.environ.get("MOTIONSIM_FIRST_RUN", "interpret").strip().lower()
    return m if m in ("interpret", "compile") else "interpret"


def status(line: str, key=None) -> None:
    """One status line on stderr (once a process for ``key``; none in the ``compile`` mode)."""
    if mode() == "compile":
        return
    if key is not None:
        if key in _TOLD:
            return
        _TOLD.add(key)
    print(f"motionsim: {line}", file=sys.stderr, flush=True)


def first_run_arithmetic(model, steps: int | None):
    """The arithmetic for a single run (``steps``: its fixed steps, None if adaptive): None (compiled)
    when the compiled driver is ready or is to be compiled here, else INTERPRETED with the driver
    building in the background.  Prints the status line of either."""
    if compiled_ready(model):
        return None
    # (a run a terminal event ends, a landing say, is interpreted whatever its longest time)
    long = steps is not None and steps > MAX_INTERPRETED_STEPS and not any(e.terminal for e in model.events)
    if mode() == "compile" or long:
        return None  # (the Runner compiles it, and says so: note_compile)
    return _interpreted(model)


def _interpreted(model):
    """INTERPRETED, with the model's background build started and the status line said."""
    from .arithmetic import INTERPRETED

    started = start_build(model)
    status(f"first run of the {model.name} model: running it uncompiled while its compiled code builds in the background"
           f" ({ABOUT}{'' if started else ', already started'}); later runs start at once", ("interpret", model.name))
    return INTERPRETED


def note_compile(model) -> None:
    """The status line of a single run about to compile the model's driver here (not in the cache)."""
    if not compiled_ready(model):
        status(f"compiling the {model.name} model for its first run, {ABOUT}; later runs start at once",
               ("compile", model.name))


def note_batch_compile(model, kern) -> None:
    """The status line of a batch about to compile its parallel loop (not in the cache yet)."""
    if not _cached(kern.batch):
        status(f"compiling the {model.name} model's batch for its first use, about 15 s; later batches start at once",
               ("batch", model.name))


def lock_of(model):
    """The file that says a background build of the model runs (its process id)."""
    from .kernels import cache_dir

    return cache_dir() / f"{model.module.replace('.', '_')}.building"


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # (alive, another user's)
        pass
    return True


def _building(model) -> bool:
    return bool(_lock_words(model))


def _lock_words(model) -> list:
    """The words of the model's build lock (its process id, then "compiling" once that process is
    at this model), or [] when no background build of it runs."""
    try:
        lock = lock_of(model)
        words = lock.read_text().split()
        alive = _alive(int(words[0])) and time.time() - lock.stat().st_mtime < 900
    except (OSError, ValueError, IndexError):
        return []
    return words if alive else []


def build_status(model) -> dict:
    """Where the model's compiled code is, for a front end to show: ``state`` is "ready" (in the
    cache or loaded: runs start at once), "compiling" (the background build is at this model),
    "queued" (it builds the models before this one first), or "cold" (neither: the next run is
    interpreted and starts the build, or compiles in its process in the compile mode); with
    ``message``, one line saying so and what runs do meanwhile, and ``short`` (a few words)."""
    name = model.name.replace("_", " ")
    words = _lock_words(model)
    if words and "compiling" in words[1:]:
        state = "compiling"
        message = f"compiling the {name} model in the background ({ABOUT}); runs meanwhile are interpreted, slower"
        short = f"compiling in the background, {ABOUT}"
    elif words:
        state = "queued"
        message = (f"the {name} model compiles in the background after the models before it ({ABOUT} each); "
                   "runs meanwhile are interpreted, slower")
        short = "waiting to compile in the background"
    elif compiled_ready(model):
        state, message, short = "ready", f"the {name} model is compiled: runs start at once", "compiled: ready"
    elif mode() == "compile":
        state, short = "cold", "not compiled yet"
        message = f"the {name} model is not compiled yet: its first run compiles it, {ABOUT}"
    else:
        state, short = "cold", "not compiled yet"
        message = f"the {name} model is not compiled yet: its first run is interpreted while it compiles in the background"
    return {"model": model.name, "state": state, "message": message, "short": short}


def start_builds(models) -> list:
    """Start one detached process compiling, one after another, the drivers of those models that are
    neither in the cache nor being built; returns the models it will build."""
    todo, seen = [], set()
    for m in models:
        if model_key(m) not in seen and not compiled_ready(m) and not _building(m):
            seen.add(model_key(m))
            todo.append(m)
    if not todo:
        return []
    args = [sys.executable, "-m", "motionsim.core.warm"]
    for m in todo:
        args += [type(m).__module__, m.name]
    try:
        lock_of(todo[0]).parent.mkdir(parents=True, exist_ok=True)
        proc = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True, close_fds=True, env=dict(os.environ, MOTIONSIM_FIRST_RUN="compile"))
        for m in todo:
            lock_of(m).write_text(f"{proc.pid}\n")
    except OSError:
        return []
    return todo


def start_build(model) -> bool:
    """:func:`start_builds` for one model; True if this call started its build."""
    return bool(start_builds([model]))


def eval_kernels(model):
    """The kernels for one-off evaluations of the model's physics outside a run (``deriv_at`` for a
    Jacobian or an equilibrium): the compiled ones when the cache holds them, else the driver
    interpreted (the same numbers; compiling them here would keep a first run waiting for the
    compiler, and the background build compiles them with the run's driver)."""
    kern = model.kernels()
    if mode() == "compile" or _cached(kern.deriv_at):
        return kern
    from .arithmetic import INTERPRETED

    return INTERPRETED.kernels(model)


def stepper_kernels(model):
    """The kernels a real-time Stepper steps with: the compiled ones when they are in the cache, else
    the interpreted driver while they build in the background (with the status line)."""
    kern = model.kernels()
    if _cached(kern.step_once) or mode() == "compile":
        return kern
    return _interpreted(model).kernels(model)
