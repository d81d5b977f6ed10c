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

``--availability``: while one request of the largest size the web app computes runs (the boat's
irregular sea, MAX_WORK component-steps), 20 clients GET parameters (5 a second each) and one lander
socket flies: the GETs' p99 latency (target: under 1 s) and the socket's state frames per
second (target: 45 or more); then a request over the cost cap (issue 28's boat probe: 400 k steps
x 2000 components) and the adaptive probe (about 1e12 steps) must get 422 at once.

Usage: PYTHONPATH=src python3 benchmarks/load_test.py [--clients 50] [--duration 30] [--availability]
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


def start_server(port: int, home: str, extra=()) -> subprocess.Popen:
    env = dict(os.environ)
    src = str(Path(__file__).resolve().parents[1] / "src")
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    env["MOTIONSIM_HOME"] = home
    # no --host: the default must be loopback (checked below)
    proc = subprocess.Popen([sys.executable, "-m", "motionsim", "serve", "--port", str(port), *extra], env=env,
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


#: the largest request the web app computes (100 k steps x 40 wave components = MAX_WORK), and two
#: over the caps (issue 28's probes)
MAX_REQUEST = {"params": {"spectrum": "jonswap", "components": 40, "t_end_s": 1000.0}, "dt": 0.01}
OVER_CAP = {"boat": {"params": {"spectrum": "jonswap", "components": 2000, "t_end_s": 4000}, "dt": 0.01},
            "reference": {"params": {"k_ps2": 1e8, "x0_m": 1, "t_end_s": 4e6}, "method": "dopri5", "dt": 10}}


#: what the GET clients ask for, in turn: each program's parameters, the lander's options
GETS = [f"/api/{p}/params" for p in BODIES] + ["/api/lander/options"]


#: seconds of the same load before the large request, for comparison
BASELINE_S = 5.0
#: each GET client's pace: one request every GET_EVERY_S (20 clients: 100 requests a second, a
#: busy page's worth each; unpaced, 20 loops saturate the one event loop the socket shares)
GET_EVERY_S = 0.2


async def get_client(base, stop, stats, k):
    """GETs in turn on one kept-alive connection, written by hand (an HTTP client library's own
    work in this process would be measured as the server's latency)."""
    host, port = base.rsplit("/", 1)[-1].split(":")
    i = k
    reader, writer = await asyncio.open_connection(host, int(port))
    try:
        await asyncio.sleep(GET_EVERY_S * (k % 10) / 10)   # (the clients' turns spread)
        while not stop.is_set():
            i += 1
            t0 = time.monotonic()
            try:
                writer.write(f"GET {GETS[i % len(GETS)]} HTTP/1.1\r\nHost: {host}:{port}\r\n\r\n".encode())
                head = await reader.readuntil(b"\r\n\r\n")
                status = int(head.split(b" ", 2)[1])
                n = next(int(ln.split(b":", 1)[1]) for ln in head.split(b"\r\n") if ln.lower().startswith(b"content-length"))
                await reader.readexactly(n)
                if status != 200:
                    stats["errors"].append(f"GET: {status}")
            except Exception as exc:  # noqa: BLE001
                stats["errors"].append(f"GET: {type(exc).__name__}: {exc}")
                return
            took = time.monotonic() - t0
            stats["latency"].append(took)
            await asyncio.sleep(max(0.0, GET_EVERY_S - took))
    finally:
        writer.close()


async def frame_counter(ws_url, stop, stats):
    import websockets

    async with websockets.connect(ws_url, max_size=2**20, open_timeout=30) as ws:
        await ws.send(json.dumps({"type": "start", "scenario": "custom", "seed": 7, "autopilot": True}))
        while not stop.is_set():
            try:
                msg = json.loads(await asyncio.wait_for(ws.recv(), timeout=0.5))
            except asyncio.TimeoutError:
                continue
            if msg.get("type") == "state":
                stats["times"].append(time.monotonic())
            elif msg.get("type") == "verdict":
                await ws.send(json.dumps({"type": "start", "scenario": "custom", "seed": 7, "autopilot": True}))
            elif msg.get("type") == "error":
                stats["errors"].append(f"lander: {msg}")


async def run_availability(port, getters=20):
    """The availability figures (see the module's doc) as a dict."""
    import httpx

    base = f"http://127.0.0.1:{port}"
    ws_url = f"ws://127.0.0.1:{port}/ws/lander"
    async with httpx.AsyncClient(base_url=base, timeout=300.0) as c:
        for body in (BODIES["boat"], {"params": {"spectrum": "jonswap", "t_end_s": 1.0}}):
            r = await c.post("/api/boat/summary", json=body)
            if r.status_code != 200:
                raise RuntimeError(f"warm-up boat: {r.status_code} {r.text[:300]}")
        r = await c.post("/api/reference/summary", json={"params": {"k_ps2": 4.0, "x0_m": 1.0}, "method": "dopri5"})
        if r.status_code != 200:
            raise RuntimeError(f"warm-up reference: {r.status_code} {r.text[:300]}")
        stop = asyncio.Event()
        gets = {"latency": [], "errors": []}
        frames = {"times": [], "errors": []}
        tasks = [asyncio.ensure_future(get_client(base, stop, gets, k)) for k in range(getters)]
        tasks.append(asyncio.ensure_future(frame_counter(ws_url, stop, frames)))
        await asyncio.sleep(1.0)                      # the socket flying, the getters going
        gets["latency"].clear()
        tb = time.monotonic()
        await asyncio.sleep(BASELINE_S)               # the same clients with no run going: the machine's own pace
        base_lat = list(gets["latency"])
        gets["latency"].clear()
        t0 = time.monotonic()
        base_frames = sum(1 for t in frames["times"] if tb <= t <= t0) / (t0 - tb)
        r = await c.post("/api/boat/summary", json=MAX_REQUEST)
        big = {"status": r.status_code, "seconds": time.monotonic() - t0}
        t1 = time.monotonic()
        stop.set()
        await asyncio.gather(*tasks, return_exceptions=True)
        during = [t for t in frames["times"] if t0 <= t <= t1]
        gaps = [b - a for a, b in zip(during, during[1:])]
        refused = {}
        for prog, body in OVER_CAP.items():
            t2 = time.monotonic()
            r = await c.post(f"/api/{prog}/summary", json=body)
            refused[prog] = {"status": r.status_code, "seconds": time.monotonic() - t2}
    return {"big": big, "gets": gets, "frames_per_s": len(during) / max(t1 - t0, 1e-9),
            "baseline": {"latency": base_lat, "frames_per_s": base_frames},
            "max_frame_gap_s": max(gaps or [float("nan")]), "frame_errors": frames["errors"], "refused": refused,
            "getters": getters}


def availability_report(a) -> str:
    g = a["gets"]["latency"]
    lines = [
        f"availability: one maximum-size request (boat, irregular sea, 100 k steps x 40 components) "
        f"answered {a['big']['status']} in {a['big']['seconds']:.1f} s; meanwhile",
        f"  {a['getters']} clients' GETs every {GET_EVERY_S:g} s (/api/<program>/params, /api/lander/options): "
        f"{len(g)} answered, "
        f"{len(a['gets']['errors'])} errors; "
        f"p50 {1000 * pct(g, 0.5):.0f} ms, p99 {1000 * pct(g, 0.99):.0f} ms, max {1000 * max(g or [float('nan')]):.0f} ms",
        f"  the lander's socket: {a['frames_per_s']:.1f} state frames/s, longest gap "
        f"{1000 * a['max_frame_gap_s']:.0f} ms, {len(a['frame_errors'])} errors",
        f"  the same clients for {BASELINE_S:g} s before it, no run going: GET p50 "
        f"{1000 * pct(a['baseline']['latency'], 0.5):.0f} ms, p99 {1000 * pct(a['baseline']['latency'], 0.99):.0f} ms; "
        f"{a['baseline']['frames_per_s']:.1f} frames/s",
        "  over the cost cap: " + "; ".join(f"{k} {v['status']} in {1000 * v['seconds']:.0f} ms" for k, v in a["refused"].items()),
        f"  machine load {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores",
    ]
    return "\n".join(lines)


def availability_ok(a) -> bool:
    return (a["big"]["status"] == 200 and not a["gets"]["errors"] and pct(a["gets"]["latency"], 0.99) < 1.0
            and a["frames_per_s"] >= 45 and all(v["status"] == 422 and v["seconds"] < 1.0 for v in a["refused"].values()))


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


def load_test(clients=50, duration=30.0, availability=False):
    """Start a server, run the load, stop the server; returns (api, lander, wall, text), or with
    ``availability`` the dict of :func:`run_availability`."""
    port = free_port()
    with tempfile.TemporaryDirectory(prefix="motionsim-load-") as home:
        # (the large request's own time limit long: on a busy machine it takes longer than the default)
        proc = start_server(port, home, ("--run-seconds", "300") if availability else ())
        try:
            if not listens_on_loopback_only(port):
                raise RuntimeError("the server listens on more than the loopback address")
            if availability:
                return asyncio.run(asyncio.wait_for(run_availability(port), timeout=600))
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
    ap.add_argument("--availability", action="store_true",
                    help="one maximum-size request, 20 GET clients and a lander socket meanwhile; the caps' 422s")
    args = ap.parse_args(argv)
    if args.availability:
        a = load_test(availability=True)
        print(availability_report(a))
        for e in (a["gets"]["errors"] + a["frame_errors"])[:10]:
            print("  error:", e)
        return 0 if availability_ok(a) else 1
    if not (2 <= args.clients <= 200 and 0 < args.duration <= 120):
        ap.error("--clients in [2, 200] and --duration in (0, 120] s: the test is bounded")
    api, lander, wall, text = load_test(args.clients, args.duration)
    print(text)
    for e in (api["errors"] + lander["errors"])[:10]:
        print("  error:", e)
    return 0 if not api["errors"] and not lander["errors"] else 1


if __name__ == "__main__":
    sys.exit(main())
