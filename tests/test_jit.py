"""core/jit.py: compiled code loaded from numba's disk cache without numba's registry refresh."""

import json
import subprocess
import sys

# A fresh interpreter, as a user's `motionsim rocket` is: a rocket flight, a parallel batch of three
# flights and a suspension run (whose pack() calls the cached table lookup from Python).  With
# "refresh" numba's registries are loaded first, which makes every cache load numba's own.
_FRESH = r"""
import hashlib, json, sys
if sys.argv[1] == "refresh":
    from numba.core.registry import cpu_target
    cpu_target.target_context.refresh()
import numpy as np
from motionsim.models import rocket as R, suspension as S
one = R.run(R.RocketParams(wind_mps=2.0))
many = R.run_many([R.RocketParams(wind_mps=w) for w in (0.0, 1.5, 3.0)])
car = S.run(S.SuspensionParams())
kern = R.MODEL.kernels()
def digest(res):
    return hashlib.sha1(b"".join(np.ascontiguousarray(v).tobytes() for v in (res.t, *res.columns.values()))).hexdigest()
print(json.dumps({
    "rocket": digest(one),
    "batch": hashlib.sha1(b"".join(np.ascontiguousarray(v).tobytes() for v in many.values())).hexdigest(),
    "car": digest(car),
    "compiled": sum(kern.run_at._cache_misses.values()) + sum(kern.batch._cache_misses.values()),
    "loaded": sum(kern.run_at._cache_hits.values()) + sum(kern.batch._cache_hits.values()),
    "registries": "numba.np.arraymath" in sys.modules,
}))
"""


def _fresh(mode):
    p = subprocess.run([sys.executable, "-c", _FRESH, mode], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-2000:]
    return json.loads(p.stdout.strip().splitlines()[-1])


def test_a_fresh_process_loads_the_cached_code_without_numba_s_registries_and_gets_the_same_numbers():
    normal = _fresh("refresh")  # also fills the cache if this test runs first
    quick = _fresh("quick")
    assert quick["compiled"] == 0 and quick["loaded"] == 2  # run_at() (what a Runner calls) and batch() from the cache, none compiled
    assert quick["registries"] is False  # numba's numpy overloads (and scipy.linalg with them) not imported
    assert normal["registries"] is True
    for k in ("rocket", "batch", "car"):
        assert quick[k] == normal[k], k


def test_the_quick_cache_is_given_only_to_cached_numba_functions():
    import numba
    from numba.core.caching import FunctionCache, NullCache

    from motionsim.core.jit import QuickLoadingCache, load_quickly, njit

    def f(x):
        return x + 1.0

    cached = njit(cache=True)(f)
    assert type(cached._cache) is QuickLoadingCache and isinstance(cached._cache, FunctionCache)
    assert type(njit(f)._cache) is NullCache  # not cached: nothing to load
    assert load_quickly(f) is f  # not a numba function: left as it is
    plain = numba.njit(cache=True)(f)
    assert type(plain._cache) is FunctionCache  # numba's own njit is not changed
    assert njit(f)(1.0) == 2.0
