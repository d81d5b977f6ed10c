"""Benchmark (not a test): the lander's WebSocket on loopback, 1 and 20 simultaneous sessions.

Starts ``motionsim serve`` (uvicorn, its own process) on a free loopback port, then flies N
sessions at once for DURATION seconds each (the listing's default start, engine off at first, a
player's input sent 20 times a second) and reports, over all sessions:

* state frames per second and the gaps between frames (mean, p95, max): target 50 Hz, p95 < 25 ms;
* simulated time against wall time: the server's own lag (wall - sim, from each frame) and the
  client's view (sim time elapsed - wall time elapsed since the first frame): target within 20 ms.

Usage: PYTHONPATH=src python3 benchmarks/web_lander_socket.py [--duration 30] [--sessions 1 20]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import socket
import statistics
import subprocess
import sys
import time
from pathlib import Path


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_server(port):
    env = dict(os.environ)
    src = str(Path(__file__).resolve().parents[1] / "src")
    env["PYTHONPATH"] = src + os.pathsep + env.get("PYTHONPATH", "")
    proc = subprocess.Popen([sys.executable, "-m", "motionsim", "serve", "--port", str(port)], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    for _ in range(600):
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=0.2):
                return proc
        except OSError:
            time.sleep(0.1)
    proc.kill()
    raise SystemExit("the server did not start: " + proc.stderr.read().decode()[-2000:])


async def session(url, duration, out, warm=2.0):
    import websockets

    async with websockets.connect(url, max_size=2**20) as ws:
        await ws.send(json.dumps({"type": "start", "scenario": "custom", "seed": 1}))
        recv = []      # (client time, sim_t, server lag)
        t_start = None
        last_input = 0.0
        while True:
            msg = json.loads(await ws.recv())
            now = time.monotonic()
            if msg["type"] == "verdict":
                break
            if msg["type"] != "state":
                continue
            if t_start is None:
                t_start = now
            if now - t_start >= warm:
                recv.append((now, msg["sim_t"], msg["lag_s"], msg.get("wall", float("nan"))))
            if now - last_input > 0.05:   # a player's stick, 20 times a second
                await ws.send(json.dumps({"type": "input", "vertical": 0.0, "horizontal": 0.0}))
                last_input = now
            if now - t_start >= warm + duration:
                break
        out.append(recv)


def pct(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))]


def cpu_seconds(pid):
    try:
        f = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        return (int(f[11]) + int(f[12])) / os.sysconf("SC_CLK_TCK")
    except OSError:
        return float("nan")


async def bench(url, n, duration, pid=None):
    out = []
    c0, w0 = cpu_seconds(pid), time.monotonic()
    cl0 = time.process_time()
    await asyncio.gather(*(session(url, duration, out) for _ in range(n)))
    wall = time.monotonic() - w0
    server_cpu = (cpu_seconds(pid) - c0) / wall
    client_cpu = (time.process_time() - cl0) / wall
    gaps, sgaps, lag_server, drift_client, rates = [], [], [], [], []
    for rec in out:
        ts = [r[0] for r in rec]
        gaps += [(b - a) * 1000 for a, b in zip(ts, ts[1:])]
        ws = [r[3] for r in rec]
        sgaps += [(b - a) * 1000 for a, b in zip(ws, ws[1:])]
        lag_server += [abs(r[2]) * 1000 for r in rec]
        t0, s0 = rec[0][0], rec[0][1]
        drift_client += [abs((s - s0) - (t - t0)) * 1000 for t, s, _, _ in rec]
        rates.append((len(rec) - 1) / (ts[-1] - ts[0]))
    return {
        "sessions": n, "duration_s": duration, "frames": sum(len(r) for r in out),
        "frame_rate_hz_min": min(rates), "frame_rate_hz_mean": statistics.mean(rates),
        "gap_ms_mean": statistics.mean(gaps), "gap_ms_p95": pct(gaps, 0.95), "gap_ms_max": max(gaps),
        "send_gap_ms_p95": pct(sgaps, 0.95),
        "server_lag_ms_p95": pct(lag_server, 0.95), "server_lag_ms_max": max(lag_server),
        "client_drift_ms_p95": pct(drift_client, 0.95), "client_drift_ms_max": max(drift_client),
        "server_cpu": server_cpu, "client_cpu": client_cpu, "load": os.getloadavg()[0],
    }


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=30.0)
    ap.add_argument("--sessions", type=int, nargs="+", default=[1, 20])
    args = ap.parse_args(argv)
    port = free_port()
    proc = start_server(port)
    url = f"ws://127.0.0.1:{port}/ws/lander"
    try:
        asyncio.run(bench(url, 1, 3.0))  # warm up: compile and load the model's kernels
        print(f"lander socket on loopback, {args.duration:g} s per run (targets: 50 Hz, p95 gap < 25 ms, |sim - wall| < 20 ms)")
        ok = True
        for n in args.sessions:
            r = asyncio.run(bench(url, n, args.duration, proc.pid))
            good = r["gap_ms_p95"] < 25 and r["server_lag_ms_max"] < 20 and r["client_drift_ms_max"] < 20
            ok &= good
            print(f"{n:3d} session(s): {r['frames']} frames, rate {r['frame_rate_hz_mean']:.2f} Hz (min {r['frame_rate_hz_min']:.2f}); "
                  f"gap mean {r['gap_ms_mean']:.2f} ms, p95 {r['gap_ms_p95']:.2f} ms, max {r['gap_ms_max']:.1f} ms "
                  f"(as sent: p95 {r['send_gap_ms_p95']:.2f} ms); "
                  f"sim vs wall: server lag p95 {r['server_lag_ms_p95']:.2f} ms, max {r['server_lag_ms_max']:.2f} ms; "
                  f"client drift p95 {r['client_drift_ms_p95']:.2f} ms, max {r['client_drift_ms_max']:.2f} ms  "
                  f"[{'ok' if good else 'MISSED'}]; CPU: server {100 * r['server_cpu']:.0f} %, "
                  f"client {100 * r['client_cpu']:.0f} % of a core; machine load {r['load']:.1f} on {os.cpu_count()} cores")
        return 0 if ok else 1
    finally:
        proc.terminate()
        proc.wait(10)


if __name__ == "__main__":
    sys.exit(main())
