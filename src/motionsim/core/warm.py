"""Compile a model's drivers now: ``motionsim warmup``, and the background build of a first run.

``python -m motionsim.core.warm MODULE NAME`` is that background build (core/firstrun.py starts it).
"""

from __future__ import annotations

import importlib
import os
import sys
import time

from . import firstrun
from .model import Model
from .realtime import Stepper
from .simulate import Runner


def warm(model) -> float:
    """Compile (or load) ``model``'s drivers, single run and real-time step, in this process;
    returns the seconds taken.  A short run of each, with the argument types the runs use."""
    t0 = time.perf_counter()
    firstrun.quiet(model)  # (the caller says what this does)
    pk = model.pack(model.Params())
    Runner(model, "rk4", cap=8, max_events=4)(pk, pk.t0 + 1e-3, 1e-3)
    Stepper(model, pk, "rk4", 1e-3, arithmetic=None).step()
    firstrun.ready(model)
    return time.perf_counter() - t0


def _say(model, word: str) -> None:
    """Add ``word`` to the model's lock file if this process holds it."""
    lock = firstrun.lock_of(model)
    try:
        words = lock.read_text().split()
        if words and words[0] == str(os.getpid()):
            lock.write_text(f"{words[0]} {word}\n")
    except OSError:
        pass


def main(argv=None) -> int:
    """``python -m motionsim.core.warm MODULE NAME [MODULE NAME ...]``: compile each model called NAME
    (a Model instance in MODULE) into the cache, one after another, at a low priority (the
    background build of core/firstrun.py, which wrote each model's lock file with this process's id)."""
    args = sys.argv[1:] if argv is None else list(argv)
    os.environ["MOTIONSIM_FIRST_RUN"] = "compile"
    try:
        os.nice(10)
    except OSError:
        pass
    for module, name in zip(args[::2], args[1::2]):
        model = next(v for v in vars(importlib.import_module(module)).values() if isinstance(v, Model) and v.name == name)
        try:
            _say(model, "compiling")  # (core.firstrun.build_status: this model, not one queued after it)
            warm(model)
        finally:
            lock = firstrun.lock_of(model)
            try:
                if lock.read_text().split()[0] == str(os.getpid()):
                    lock.unlink()
            except (OSError, IndexError):
                pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
