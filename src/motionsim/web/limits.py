"""What the web app allows: request body sizes (ASGI middleware), the Host and Origin a request may
come with (ASGI middleware: no page on another site drives the API by DNS rebinding), the work one
request may ask for, and a token-bucket rate limiter for the lander's socket."""

from __future__ import annotations

import json
import time
from urllib.parse import urlsplit

MAX_BODY_BYTES = 64 * 1024
WS_MAX_MESSAGE_BYTES = 4096
WS_RATE_PER_S = 250.0        # messages per second allowed on one socket (sustained)
WS_BURST = 500

#: the names a request's Host header may give (with the address ``motionsim serve --host`` binds)
LOOPBACK_HOSTS = ("localhost", "127.0.0.1", "::1")
#: runs computed at once (threads: the compiled driver releases the GIL) and runs waiting for one
RUN_WORKERS = 2
RUN_WAITING = 32
#: the longest a run request may compute before it is cancelled (s)
RUN_SECONDS = 60.0
#: the most work one run may ask for: steps times the work of each step (the boat's irregular sea
#: sums its wave components at every evaluation of the forces: a step costs one unit a component)
MAX_WORK = 4_000_000
#: the most steps an adaptive run may take (its step count is not known before it runs)
MAX_STEPS_ADAPTIVE = 400_000


class BodySizeLimit:
    """Refuse request bodies above ``limit`` bytes with 413, whether announced or streamed; ``paths``
    gives the few routes that take a larger body (a design file) their own limit."""

    def __init__(self, app, limit: int = MAX_BODY_BYTES, paths: dict | None = None):
        self.app = app
        self.default = limit
        self.paths = dict(paths or {})

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        limit = self.paths.get(scope.get("path", ""), self.default)
        for k, v in scope.get("headers", []):
            if k == b"content-length":
                try:
                    n = int(v)
                except ValueError:
                    n = limit + 1
                if n > limit:
                    return await self._refuse(send, limit)
        seen = 0
        started = False

        async def limited_receive():
            nonlocal seen
            msg = await receive()
            if msg["type"] == "http.request":
                seen += len(msg.get("body", b""))
                if seen > limit:
                    raise _TooLarge()
            return msg

        async def tracking_send(msg):
            nonlocal started
            if msg["type"] == "http.response.start":
                started = True
            await send(msg)

        try:
            await self.app(scope, limited_receive, tracking_send)
        except _TooLarge:
            if not started:
                await self._refuse(send, limit)

    async def _refuse(self, send, limit):
        body = json.dumps({"detail": [{"type": "too_large", "loc": ["body"],
                                       "msg": f"request body larger than {limit} bytes"}]}).encode()
        await send({"type": "http.response.start", "status": 413,
                    "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]})
        await send({"type": "http.response.body", "body": body})


class _TooLarge(Exception):
    pass


class RateLimiter:
    """Token bucket: ``allow()`` is False once a client sends faster than ``rate`` for ``burst`` messages."""

    def __init__(self, rate: float = WS_RATE_PER_S, burst: int = WS_BURST, clock=time.monotonic):
        self.rate = rate
        self.burst = burst
        self.tokens = float(burst)
        self.clock = clock
        self.last = clock()

    def allow(self) -> bool:
        now = self.clock()
        self.tokens = min(self.burst, self.tokens + (now - self.last) * self.rate)
        self.last = now
        if self.tokens >= 1.0:
            self.tokens -= 1.0
            return True
        return False


def host_name(value: str) -> str:
    """The host of a Host header's ``host[:port]`` (an IPv6 address without its brackets), lower case."""
    v = value.strip().lower()
    if v.startswith("["):
        return v[1:v.index("]")] if "]" in v else v
    return v.rsplit(":", 1)[0] if v.count(":") == 1 else v


class HostCheck:
    """Refuse a request whose Host header names another host than this app's (403), and a WebSocket
    whose Origin is not the app's own page (closed before it opens): a page on another site that
    points a name of its own at 127.0.0.1 (DNS rebinding) can then neither read the API nor fly
    the lander.  Requests without an Origin (scripts, curl) are not browsers' and pass.

    The in-process test client (Starlette's TestClient, whose peer is "testclient", never an
    address a socket gives) may name its "testserver"."""

    def __init__(self, app, hosts=()):
        self.app = app
        self.hosts = {host_name(h) for h in (*LOOPBACK_HOSTS, *hosts) if h}

    def allowed(self, scope) -> str | None:
        """None if the request may pass, else why not."""
        headers = {k: v.decode("latin-1") for k, v in scope.get("headers", [])}
        host = headers.get(b"host", "")
        name = host_name(host)
        client = (scope.get("client") or ("",))[0]
        if name not in self.hosts and not (name == "testserver" and client == "testclient"):
            return f"Host {host[:80]!r} is not this app's (it answers to " + ", ".join(sorted(self.hosts)) + ")"
        origin = headers.get(b"origin")
        if scope["type"] == "websocket" and origin is not None:
            o = urlsplit(origin)
            if o.scheme not in ("http", "https") or o.netloc.lower() != host.strip().lower():
                return f"Origin {origin[:80]!r} is not this app's page"
        return None

    async def __call__(self, scope, receive, send):
        if scope["type"] not in ("http", "websocket"):
            return await self.app(scope, receive, send)
        why = self.allowed(scope)
        if why is None:
            return await self.app(scope, receive, send)
        if scope["type"] == "websocket":  # closed before it is accepted: the server answers 403
            await send({"type": "websocket.close", "code": 1008, "reason": why[:120]})
            return
        body = json.dumps({"detail": [{"type": "forbidden", "loc": ["header", "host"], "field": "host",
                                       "msg": why}]}).encode()
        await send({"type": "http.response.start", "status": 403,
                    "headers": [(b"content-type", b"application/json"), (b"content-length", str(len(body)).encode())]})
        await send({"type": "http.response.body", "body": body})
