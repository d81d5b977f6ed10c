"""Bounded load test of the web app: the JSON API and the lander's WebSocket, loopback only.

Starts ``motionsim serve`` (uvicorn, its own process, 127.0.0.1, a free port, its own
MOTIONSIM_HOME), then runs CLIENTS concurrent clients for DURATION seconds and stops by itself
(each client stops at the deadline; the whole run is also cut at DURATION + 60 s):

* API clients (half): POST /api/<program>/summary with small valid bodies, in turn for each
  program, and GET /api/programs; latency per request;
* lander clients (the other half): start a flight on /ws/lander, send a stick input 20 times a
  second (well under the socket's rate limit), restart when a flight ends; latency from each
  input sent to the next state frame received.

Any error (a status other than 200, an exception, a socket closed by the server) is counted.
Prints requests/frames, errors and p50/p95/max latency for each kind of client; exit code 0
only with no error.

Usage: PYTHONPATH=src python3 benchmarks/load_test.py [--clients 50] [--duration 30]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BODIES = {
    "rocket": {"params": {"t_end_s": 30.0}},
    "boat": {"params": {"t_end_s": 2.0}},
    "suspension": {"params": {"t_end_s": 2.0}},
    "jump": {"params": {}},
    "reference": {"params": {}},
}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(port: int, home: str) -> subprocess.Popen:
    env = dict(os.environ)
    src = str(Path(__file__).resolve().parents[1] / "src")
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    env["MOTIONSIM_HOME"] = home
    # no --host: the default must be loopback (checked below)
    proc = subprocess.Popen([sys.executable, "-m", "motionsim", "serve", "--port", str(port)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError("the server exited: " + proc.stderr.read().decode()[-2000:])
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=0.2):
                return proc
        except OSError:
            time.sleep(0.1)
    proc.kill()
    raise RuntimeError("the server did not start within 120 s")


def listens_on_loopback_only(port: int) -> bool:
    """The server's socket is bound to 127.0.0.1 (not 0.0.0.0) per /proc/net/tcp (Linux)."""
    try:
        lines = Path("/proc/net/tcp").read_text().splitlines()[1:]
    except OSError:
        return True
    for ln in lines:
        local, state = ln.split()[1], ln.split()[3]
        ip, p = local.split(":")
        if int(p, 16) == port and state == "0A":  # LISTEN
            return ip == "0100007F"
    return True


def pct(xs, q):
    if not xs:
        return float("nan")
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


async def api_client(base, deadline, stats, k):
    import httpx

    progs = list(BODIES)
    i = k
    async with httpx.AsyncClient(base_url=base, timeout=30.0) as c:
        while time.monotonic() < deadline:
            prog = progs[i % len(progs)]
            i += 1
            t0 = time.monotonic()
            try:
                if i % 5 == 0:
                    r = await c.get("/api/programs")
                else:
                    r = await c.post(f"/api/{prog}/summary", json=BODIES[prog])
                ok = r.status_code == 200
                if not ok:
                    stats["errors"].append(f"{prog}: {r.status_code} {r.text[:200]}")
            except Exception as exc:  # noqa: BLE001 (any failure is an error of the run)
                ok = False
                stats["errors"].append(f"{prog}: {type(exc).__name__}: {exc}")
            stats["latency"].append(time.monotonic() - t0)
            stats["n"] += 1 if ok else 0


async def lander_client(ws_url, deadline, stats, k):
    import websockets

    try:
        async with websockets.connect(ws_url, max_size=2**20, open_timeout=30) as ws:
            await ws.send(json.dumps({"type": "start", "scenario": "custom", "seed": k + 1}))
            pending = None
            last_input = 0.0
            while time.monotonic() < deadline:
                try:
                    raw = await asyncio.wait_for(ws.recv(), timeout=max(0.05, deadline - time.monotonic()))
                except asyncio.TimeoutError:
                    break
                now = time.monotonic()
                msg = json.loads(raw)
                if msg.get("type") == "error":
                    stats["errors"].append(f"lander: {msg}")
                    continue
                if msg.get("type") == "verdict":  # the flight ended: fly again
                    pending = None
                    await ws.send(json.dumps({"type": "start", "scenario": "custom", "seed": k + 1}))
                    stats["flights"] += 1
                    continue
                if msg.get("type") != "state":
                    continue
                stats["n"] += 1
                if pending is not None:
                    stats["latency"].append(now - pending)
                    pending = None
                if now - last_input >= 0.05:  # a player's stick, 20 times a second
                    await ws.send(json.dumps({"type": "input", "vertical": 0.3, "horizontal": 0.0}))
                    last_input = pending = time.monotonic()
    except Exception as exc:  # noqa: BLE001
        stats["errors"].append(f"lander: {type(exc).__name__}: {exc}")


async def run_load(port, clients, duration):
    base = f"http://127.0.0.1:{port}"
    ws_url = f"ws://127.0.0.1:{port}/ws/lander"
    # warm up (compile each program's kernels once) before the clock starts
    import httpx

    async with httpx.AsyncClient(base_url=base, timeout=300.0) as c:
        for prog, body in BODIES.items():
            r = await c.post(f"/api/{prog}/summary", json=body)
            if r.status_code != 200:
                raise RuntimeError(f"warm-up {prog}: {r.status_code} {r.text[:300]}")
    # ... and fly the lander until its first state frame (its model's kernels compile on a cold cache)
    import websockets

    async with websockets.connect(ws_url, max_size=2**20, open_timeout=300) as ws:
        await ws.send(json.dumps({"type": "start", "scenario": "custom", "seed": 1}))
        while True:
            msg = json.loads(await asyncio.wait_for(ws.recv(), timeout=300))
            if msg.get("type") == "error":
                raise RuntimeError(f"warm-up lander: {msg}")
            if msg.get("type") == "state":
                break
    api = {"n": 0, "latency": [], "errors": []}
    lander = {"n": 0, "latency": [], "errors": [], "flights": 0}
    deadline = time.monotonic() + duration
    n_api = clients // 2
    tasks = [api_client(base, deadline, api, k) for k in range(n_api)]
    tasks += [lander_client(ws_url, deadline, lander, k) for k in range(clients - n_api)]
    t0 = time.monotonic()
    await asyncio.wait_for(asyncio.gather(*tasks), timeout=duration + 60)
    return api, lander, time.monotonic() - t0


def report(api, lander, wall, clients, duration):
    n_api = clients // 2
    lines = [
        f"load test: {clients} concurrent clients for {duration:g} s on 127.0.0.1 (ran {wall:.1f} s)",
        f"  API     {n_api:3d} clients: {api['n']} requests ok ({api['n'] / wall:.1f}/s), {len(api['errors'])} errors; "
        f"latency p50 {1000 * pct(api['latency'], 0.5):.1f} ms, p95 {1000 * pct(api['latency'], 0.95):.1f} ms, "
        f"max {1000 * max(api['latency'] or [float('nan')]):.1f} ms",
        f"  lander  {clients - n_api:3d} sockets: {lander['n']} state frames ({lander['n'] / wall:.0f}/s), "
        f"{lander['flights']} flights ended, {len(lander['errors'])} errors; input-to-frame latency "
        f"p50 {1000 * pct(lander['latency'], 0.5):.1f} ms, p95 {1000 * pct(lander['latency'], 0.95):.1f} ms, "
        f"max {1000 * max(lander['latency'] or [float('nan')]):.1f} ms",
        f"  machine load {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores",
    ]
    return "\n".join(lines)


def load_test(clients=50, duration=30.0):
    """Start a server, run the load, stop the server; returns (api, lander, wall, text)."""
    port = free_port()
    with tempfile.TemporaryDirectory(prefix="motionsim-load-") as home:
        proc = start_server(port, home)
        try:
            if not listens_on_loopback_only(port):
                raise RuntimeError("the server listens on more than the loopback address")
            api, lander, wall = asyncio.run(run_load(port, clients, duration))
        finally:
            proc.terminate()
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait()
    return api, lander, wall, report(api, lander, wall, clients, duration)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--clients", type=int, default=50, help="concurrent clients, half API, half lander (50)")
    ap.add_argument("--duration", type=float, default=30.0, help="seconds of load (30)")
    args = ap.parse_args(argv)
    if not (2 <= args.clients <= 200 and 0 < args.duration <= 120):
        ap.error("--clients in [2, 200] and --duration in (0, 120] s: the test is bounded")
    api, lander, wall, text = load_test(args.clients, args.duration)
    print(text)
    for e in (api["errors"] + lander["errors"])[:10]:
        print("  error:", e)
    return 0 if not api["errors"] and not lander["errors"] else 1


if __name__ == "__main__":
    sys.exit(main())
