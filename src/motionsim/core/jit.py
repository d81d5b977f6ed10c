"""How motionsim compiles its physics: numba's ``njit``, with code from numba's disk cache loaded
quickly.

Every physics function is ``@njit(cache=True)``: compiled once, then loaded from numba's cache.
Before it looks in that cache, numba "refreshes" its contexts: it imports and installs every
implementation it has (all of its numpy overloads, the typed containers, linear algebra, whose
check for a BLAS imports scipy.linalg).  That is 0.5-0.8 s of a warm ``motionsim rocket --json``
that took 1.8 s, and none of it is needed to load compiled code: the cached functions' own
modules are imported as their environments are unpickled, and the one piece of run-time state the
code needs, numba's allocator (NRT), is initialised here.

So the functions made here load through :class:`QuickLoadingCache`.  A cache miss compiles as
before (numba's compiler refreshes the contexts itself), and a quick load that fails for any reason
falls back to numba's own.  numba's behaviour for anyone else's functions is unchanged.
"""

from __future__ import annotations

from types import ModuleType

import numba
from numba.core.caching import FunctionCache
from numba.core.registry import CPUDispatcher
from numba.core.runtime import rtsys


class QuickLoadingCache(FunctionCache):
    """numba's on-disk function cache, loading without the registry refresh (see the module's doc)."""

    def load_overload(self, sig, target_context):
        try:
            rtsys.initialize(target_context)
            return self._load_overload(sig, target_context)
        except Exception:  # numba's own path: refresh, then load (or None: compile)
            return super().load_overload(sig, target_context)


def load_quickly(fn):
    """Give a numba function with ``cache=True`` the quick-loading cache; return it."""
    if isinstance(fn, CPUDispatcher) and type(getattr(fn, "_cache", None)) is FunctionCache:
        fn._cache.__class__ = QuickLoadingCache
    return fn


def load_module_quickly(module: ModuleType) -> None:
    """:func:`load_quickly` for each of the module's numba functions (the generated drivers)."""
    for v in vars(module).values():
        load_quickly(v)


def njit(fn=None, **options):
    """``numba.njit``, same options; a function with ``cache=True`` loads quickly from the cache."""
    if fn is None:
        return lambda f: njit(f, **options)
    return load_quickly(numba.njit(**options)(fn))


def compiled_for(fn, argtypes):
    """The machine code of numba function ``fn`` for exactly ``argtypes`` (numba types), compiled or
    loaded from the cache now, as a plain callable that skips numba's dispatch.

    Dispatch works out each argument's numba type to choose (or compile) the code: about 0.1 us an
    array.  The callable returned does not: it unboxes its arguments as ``argtypes`` say, and an
    array of another dtype, rank or layout is read as if it were of those types (memory garbage, or
    worse).  So it is only for a caller whose arguments are built to these types, always (the one
    user: ``core.simulate.Runner``, calling the driver's ``run_at`` with two ints and six floats).
    Numbers are converted as ``float()`` would (``PyNumber_Float``): an int passed for a float64 is
    fine."""
    return fn.compile(tuple(argtypes))
