"""Request body size limit (ASGI middleware) and a token-bucket rate limiter."""

from __future__ import annotations

import json
import time

MAX_BODY_BYTES = 64 * 1024
WS_MAX_MESSAGE_BYTES = 4096
WS_RATE_PER_S = 250.0        # messages per second allowed on one socket (sustained)
WS_BURST = 500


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
