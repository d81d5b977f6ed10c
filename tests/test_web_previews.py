"""The home page's stored previews (web/previews/) are what the current physics computes, and the
app serves them at once, before any model is compiled."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import time

import pytest

from motionsim import programs
from motionsim.web import previews


def _same(a, b, path="") -> list[str]:
    """Where two JSON documents differ (numbers to 1e-9 relative)."""
    if isinstance(a, dict) and isinstance(b, dict):
        if a.keys() != b.keys():
            return [f"{path}: keys {sorted(set(a) ^ set(b))}"]
        return [d for k in a for d in _same(a[k], b[k], f"{path}.{k}")]
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return [f"{path}: {len(a)} items, not {len(b)}"]
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in _same(x, y, f"{path}[{i}]")]
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        ok = (math.isnan(a) and math.isnan(b)) if (math.isnan(a) or math.isnan(b)) else math.isclose(
            a, b, rel_tol=1e-9, abs_tol=1e-12)
        return [] if ok else [f"{path}: {a!r} stored, {b!r} computed"]
    return [] if a == b else [f"{path}: {a!r} stored, {b!r} computed"]


@pytest.mark.parametrize("name", previews.HOME)
def test_stored_preview_is_what_the_physics_computes(name):
    stored = previews.stored(name)
    assert stored is not None, f"no stored preview of {name}: python -m motionsim.web.previews {name}"
    diff = _same(stored, previews.compute(programs.get(name)))
    assert not diff, f"{name}'s stored preview is stale (python -m motionsim.web.previews {name}):\n" + "\n".join(diff[:10])


def test_previews_are_served_at_once_on_an_empty_cache(tmp_path):
    """A fresh server on an empty cache answers every home preview within a second or two."""
    code = r"""
import sys, time
from fastapi.testclient import TestClient
from motionsim.web.app import create_app
with TestClient(create_app(logbook=None)) as c:
    for n in sys.argv[1:]:
        t0 = time.perf_counter()
        r = c.get(f"/api/{n}/preview")
        assert r.status_code == 200, (n, r.status_code)
        assert r.json(), n
        print(n, time.perf_counter() - t0)
"""
    env = {k: v for k, v in os.environ.items() if k not in ("MOTIONSIM_FIRST_RUN", "NUMBA_CACHE_DIR")}
    env["MOTIONSIM_CACHE"] = str(tmp_path)
    t0 = time.perf_counter()
    p = subprocess.run([sys.executable, "-c", code, *previews.HOME], capture_output=True, text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    times = {line.split()[0]: float(line.split()[1]) for line in p.stdout.splitlines()}
    assert set(times) == set(previews.HOME)
    assert max(times.values()) < 1.0, times
    assert time.perf_counter() - t0 < 60
