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


def main(argv=None) -> int:
    """``python -m motionsim.core.warm MODULE NAME``: compile the model called NAME (a Model
    instance in MODULE) into the cache, at a low priority (the background build)."""
    module, name = sys.argv[1:] if argv is None else argv
    os.environ["MOTIONSIM_FIRST_RUN"] = "compile"
    try:
        os.nice(10)
    except OSError:
        pass
    model = None
    try:
        mod = importlib.import_module(module)
        model = next(v for v in vars(mod).values() if isinstance(v, Model) and v.name == name)
        warm(model)
    finally:
        if model is not None:
            lock = firstrun.lock_of(model)
            try:
                if lock.read_text().split()[0] == str(os.getpid()):
                    lock.unlink()
            except (OSError, IndexError):
                pass
    return 0


if __name__ == "__main__":
    sys.exit(main())
