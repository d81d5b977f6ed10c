"""Benchmark: time to the first result of each program on a fresh install (an empty cache), and warm.

For each program, each in fresh processes with an empty ``MOTIONSIM_CACHE``:

* CLI first: ``motionsim <program> --json``, from the process start to its answer;
* API first: ``simulate()`` of the program's default run in a fresh Python, start to answer;
* web first: ``motionsim serve``, then the request the program's page makes first (``POST
  /api/<name>/run`` with the page's defaults; the lander's page: ``GET /api/lander/options``), from
  the server's start-up done (its port accepting connections) to the answer;
* CLI warm: the CLI command again once the background build has put the compiled driver in the
  cache.

Then the home page on a fresh server: chromium (Playwright, Debian's /usr/bin/chromium) from the
navigation's start until every card's canvas is drawn from its preview (more than two colours in it,
as tests/test_web_browser.py checks).  Also the lander's first flight frame on that cold server:
its page's WebSocket, ``start`` to the first ``state`` message.  Printed as one table and two lines.

    PYTHONPATH=src python3 benchmarks/bench_coldstart.py [programs...] [--no-web]
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

from _harness import ROOT, contention_note, table

PROGRAMS = ["lander", "jump", "suspension", "rocket", "boat"]
#: a program's extra CLI flags (the lander's game, flown by its autopilot without real-time pacing)
CLI_FLAGS = {"lander": ["--autopilot", "--fast"]}
#: the request a program's page makes first, where it is not POST /api/<name>/run with its defaults
#: (the page sends every field at its default: the Params' defaults, as an empty params object gives)
PAGE_FIRST = {"lander": ("GET", "/api/lander/options", None)}
#: chromium's flags, as tests/test_web_browser.py launches it
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
                 "--disable-sync", "--no-first-run", "--disable-quic"]
#: the number of colours in each home-page card's canvas (as tests/test_web_browser.py counts them)
HOME_CARDS_JS = """() => [...document.querySelectorAll('#cards canvas')].map(cv => {
  if (!cv.width || !cv.height) return 0;
  const d = cv.getContext('2d').getImageData(0, 0, cv.width, cv.height).data, seen = new Set();
  for (let i = 0; i < d.length && seen.size < 8; i += 4 * 97) seen.add(d[i] * 65536 + d[i + 1] * 256 + d[i + 2]);
  return seen.size;
})"""

API = r"""
import sys
from motionsim import programs
from motionsim.core.simulate import simulate
prog = programs.get(sys.argv[1])
dt = prog.default_dt if prog.default_dt is not None or prog.default_method.startswith("dopri") else 0.005
r = simulate(prog.model, prog.params(), method=prog.default_method, dt=dt)
print(len(r.t))
"""


def _env(cache):
    """A fresh process's environment: the empty cache, and a logbook of its own beside it (the
    lander's flights are never written into the user's logbook)."""
    env = dict(os.environ, MOTIONSIM_CACHE=cache, MOTIONSIM_HOME=os.path.join(cache, "home"), PYTHONPATH=str(ROOT / "src"))
    for k in ("MOTIONSIM_FIRST_RUN", "NUMBA_CACHE_DIR", "PYTHONDONTWRITEBYTECODE"):
        env.pop(k, None)
    return env


def timed(cmd, env):
    t0 = time.perf_counter()
    p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)
    dt = time.perf_counter() - t0
    if p.returncode:
        raise SystemExit(f"{' '.join(cmd[2:])}: exit {p.returncode}\n{p.stderr[-1500:]}")
    return dt, p.stderr.strip()


def _locks(cache):
    folder = os.path.join(cache, "kernels")
    return [os.path.join(folder, n) for n in (os.listdir(folder) if os.path.isdir(folder) else []) if n.endswith(".building")]


def wait_built(cache, limit=600):
    """Wait for every background build of this cache to end; returns the seconds waited."""
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < limit and _locks(cache):
        time.sleep(0.5)
    return time.perf_counter() - t0


def stop_builds(cache):
    """End the background build a cold server started in this cache (its process id is in the lock
    files, which it leaves behind) and wait until it is gone."""
    pids = set()
    for lock in _locks(cache):
        try:
            pids.add(int(open(lock).read().split()[0]))
        except (OSError, ValueError, IndexError):
            continue
    for pid in pids:
        try:
            os.kill(pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
    t0 = time.perf_counter()
    while pids and time.perf_counter() - t0 < 20:
        for pid in list(pids):
            try:
                os.kill(pid, 0)
            except ProcessLookupError:
                pids.discard(pid)
        time.sleep(0.05)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class ColdServer:
    """``motionsim serve`` on a free loopback port with an empty cache; ``up`` is when its port first
    accepted a connection (its start-up done).  Leaving it ends the server and its background build."""

    def __enter__(self):
        self._dir = tempfile.TemporaryDirectory(prefix="mscache-coldstart-")
        self.cache = self._dir.name
        self.port = free_port()
        self.base = f"http://127.0.0.1:{self.port}"
        self.proc = subprocess.Popen([sys.executable, "-m", "motionsim", "serve", "--port", str(self.port)],
                                     env=_env(self.cache), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < 120:
            try:
                with socket.create_connection(("127.0.0.1", self.port), timeout=0.2):
                    break
            except OSError:
                if self.proc.poll() is not None:
                    raise SystemExit(f"motionsim serve exited {self.proc.returncode}: {self.proc.stderr.read()[-1500:]}")
                time.sleep(0.01)
        self.up = time.perf_counter()
        return self

    def request(self, method, path, body=None):
        data = None if body is None else json.dumps(body).encode()
        req = urllib.request.Request(self.base + path, data=data, method=method,
                                     headers={"content-type": "application/json"} if data else {})
        with urllib.request.urlopen(req, timeout=120) as r:
            return json.loads(r.read())

    def __exit__(self, *exc):
        self.proc.terminate()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(10)
        stop_builds(self.cache)
        self._dir.cleanup()


def web_first(name):
    """Seconds from a cold server's start-up done to the answer of the page's first request."""
    method, path, body = PAGE_FIRST.get(name, ("POST", f"/api/{name}/run", {"params": {}}))
    with ColdServer() as srv:
        srv.request(method, path, body)
        return time.perf_counter() - srv.up


async def _first_frame(port):
    import websockets

    async with websockets.connect(f"ws://127.0.0.1:{port}/ws/lander") as ws:
        await ws.send(json.dumps({"type": "start"}))
        while json.loads(await ws.recv()).get("type") != "state":
            pass


def lander_frame():
    """Seconds from a cold server's start-up done to the first state frame of a lander flight."""
    with ColdServer() as srv:
        asyncio.run(_first_frame(srv.port))
        return time.perf_counter() - srv.up


def home_complete(limit=30.0):
    """Seconds from the home page's navigation (a cold server) until every card is drawn; None past limit."""
    from playwright.sync_api import sync_playwright

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=chromium, headless=True, args=CHROMIUM_ARGS)
        try:
            with ColdServer() as srv:
                page = browser.new_context(viewport={"width": 1360, "height": 900}).new_page()
                t0 = time.perf_counter()
                page.goto(srv.base + "/", wait_until="commit")
                while time.perf_counter() - t0 < limit:
                    colours = page.evaluate(HOME_CARDS_JS)
                    if len(colours) == 5 and min(colours) > 2:
                        return time.perf_counter() - t0
                    time.sleep(0.02)
                return None
        finally:
            browser.close()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("programs", nargs="*")
    ap.add_argument("--no-web", action="store_true", help="the CLI and the API only")
    a = ap.parse_args(argv)
    print(f"# cold start, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}; {contention_note()}")
    rows = []
    for name in a.programs or PROGRAMS:
        cli = [sys.executable, "-m", "motionsim", name, *CLI_FLAGS.get(name, []), "--json"]
        with tempfile.TemporaryDirectory(prefix="mscache-coldstart-") as cache:
            t_cli, _ = timed(cli, _env(cache))
            wait_built(cache)
            t_warm, _ = timed(cli, _env(cache))
        with tempfile.TemporaryDirectory(prefix="mscache-coldstart-") as cache:
            t_api, _ = timed([sys.executable, "-c", API, name], _env(cache))
            wait_built(cache)
        t_web = None if a.no_web else web_first(name)
        rows.append([name, f"{t_cli:.2f}", f"{t_api:.2f}", "-" if t_web is None else f"{t_web:.2f}", f"{t_warm:.2f}"])
    table(rows, ["program", "CLI first s", "API first s", "web first s", "CLI warm s"])
    if not a.no_web:
        home = home_complete()
        print("home page complete in " + (f"{home:.2f} s" if home is not None else "more than 30 s"))
        print(f"lander flight's first frame (cold server, /ws/lander start) in {lander_frame():.2f} s")
    print(f"# end: {contention_note()}")
    print("first: a fresh process (web: a fresh server) with an empty cache, start (web: start-up done) to"
          " answer; warm: the same CLI command once the cache holds the compiled driver.  Targets: every first"
          " result within 3 s, the home page within 5 s, warm rocket under 1.5 s.")


if __name__ == "__main__":
    main()
