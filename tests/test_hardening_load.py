"""The CI variant of benchmarks/load_test.py: 50 concurrent clients for 5 s, no error.

Half the clients call the JSON API, half fly the lander over its WebSocket, against a real
uvicorn server in its own process on 127.0.0.1 (started without --host: loopback is the
default).  Bounded: the run stops by itself at 5 s (hard limit 65 s).  The p95 latencies are
printed (they depend on the machine's load, so they are reported, not asserted).
"""

import importlib.util
from pathlib import Path

import pytest

pytest.importorskip("fastapi")
pytest.importorskip("httpx")
pytest.importorskip("websockets")
pytest.importorskip("uvicorn")

ROOT = Path(__file__).resolve().parents[1]


def _load_test_module():
    spec = importlib.util.spec_from_file_location("load_test", ROOT / "benchmarks" / "load_test.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.slow
def test_load_50_clients_5_s_no_error():
    lt = _load_test_module()
    api, lander, wall, text = lt.load_test(clients=50, duration=5.0)
    print("\n" + text)
    assert not api["errors"], api["errors"][:5]
    assert not lander["errors"], lander["errors"][:5]
    assert api["n"] > 0 and lander["n"] > 0 and lander["latency"]
    assert wall < 65
