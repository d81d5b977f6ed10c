"""Where the web app computes: a bounded pool for single runs (off the event loop, each with its
time limit, cancelled when its client goes away) and a small job table for studies."""

from __future__ import annotations

import asyncio
import os
import threading
import time
import uuid
from concurrent.futures import ThreadPoolExecutor

from ..core.errors import InputError
from ..core.simulate import Budget, Cancelled, budget
from .limits import MAX_STEPS_ADAPTIVE, RUN_SECONDS, RUN_WAITING, RUN_WORKERS

MAX_JOBS_RUNNING = 2
MAX_JOBS_KEPT = 50


class Busy(Exception):
    pass


class ClientGone(Exception):
    """The client closed the connection before its run ended (the run was cancelled)."""


class RunPool:
    """Runs of the web's requests in ``workers`` threads, at most ``waiting`` more queued: beyond that
    :class:`Busy` (the app answers 503).  Threads, not processes: the compiled driver releases the
    GIL while it steps, so the event loop (the lander's 50 Hz frames, every other request) goes
    on, and a run is cancelled through its stop flag, which the driver reads every 1024 steps.
    The workers run at a lower scheduling priority (nice +10, Linux: per thread) so that on a busy
    machine the event loop's thread, the lander's real-time frames, gets the CPU first."""

    def __init__(self, workers: int = RUN_WORKERS, waiting: int = RUN_WAITING, seconds: float = RUN_SECONDS):
        self.pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="motionsim-run", initializer=_nicer)
        self.slots = workers + waiting
        self.seconds = float(seconds)
        self.lock = threading.Lock()
        self.taken = 0

    def _release(self, _future):
        with self.lock:
            self.taken -= 1

    async def run(self, request, fn):
        """``fn()`` in a worker, under a :class:`~motionsim.core.simulate.Budget`; its result.  Raises
        Busy (no slot), ClientGone (the client left: the run is cancelled) or InputError (over
        its time: cancelled)."""
        with self.lock:
            if self.taken >= self.slots:
                raise Busy()
            self.taken += 1
        b = Budget(max_steps=MAX_STEPS_ADAPTIVE)

        def work():
            with budget(b):
                return fn()

        try:
            cf = self.pool.submit(work)
        except RuntimeError:  # shut down
            self._release(None)
            raise Busy() from None
        cf.add_done_callback(self._release)  # (the slot is free when the thread is, not when the request is)
        fut = asyncio.wrap_future(cf)
        gone = asyncio.ensure_future(_disconnected(request)) if request is not None else None
        waiters = {fut} | ({gone} if gone is not None else set())
        done, _ = await asyncio.wait(waiters, timeout=self.seconds, return_when=asyncio.FIRST_COMPLETED)
        if gone is not None and gone not in done:
            gone.cancel()
        if fut in done:
            try:
                return fut.result()
            except Cancelled:
                raise ClientGone() from None
        b.cancel()
        fut.add_done_callback(lambda f: f.exception())  # (its Cancelled is expected: not "never retrieved")
        if gone is not None and gone in done:
            raise ClientGone()
        raise InputError("time", f"over {self.seconds:g} s", f"a run the web app computes within {self.seconds:g} s "
                                              "(it was cancelled then): a shorter run, a longer step, or the CLI")

    def shutdown(self):
        self.pool.shutdown(wait=False, cancel_futures=True)


def _nicer():
    """Lower this worker thread's priority (a thread id is a process id to Linux's setpriority)."""
    try:
        tid = threading.get_native_id()
        os.setpriority(os.PRIO_PROCESS, tid, min(19, os.getpriority(os.PRIO_PROCESS, tid) + 10))
    except (AttributeError, OSError):  # (elsewhere: the same priority as the loop)
        pass


async def _disconnected(request):
    """Return when the client has closed the connection (its request body was read before)."""
    while True:
        msg = await request.receive()
        if msg.get("type") == "http.disconnect":
            return


class Jobs:
    def __init__(self, workers: int = 1):
        self.pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="motionsim-study")
        self.lock = threading.Lock()
        self.jobs: dict[str, dict] = {}

    def submit(self, total: int, work, **info) -> str:
        """``work(job)`` runs in a thread; it updates ``job['done']`` and appends to ``job['rows']``.
        ``info`` (what the study runs, in words) is kept on the job as it is."""
        with self.lock:
            running = sum(1 for j in self.jobs.values() if j["state"] in ("queued", "running"))
            if running >= MAX_JOBS_RUNNING:
                raise Busy()
            if len(self.jobs) >= MAX_JOBS_KEPT:
                for k in sorted((k for k, j in self.jobs.items() if j["state"] not in ("queued", "running")),
                                key=lambda k: self.jobs[k]["created"])[: len(self.jobs) - MAX_JOBS_KEPT + 1]:
                    del self.jobs[k]
            jid = uuid.uuid4().hex
            job = {"id": jid, "state": "queued", "done": 0, "total": total, "rows": [], "error": None,
                   "created": time.time(), "cancel": False, **info}
            self.jobs[jid] = job

        def runner():
            job["state"] = "running"
            try:
                work(job)
                job["state"] = "cancelled" if job["cancel"] else "done"
            except Exception as exc:  # reported to the client, never a traceback
                job["state"] = "error"
                job["error"] = str(exc)

        self.pool.submit(runner)
        return jid

    def get(self, jid: str):
        return self.jobs.get(jid)

    def shutdown(self):
        for j in self.jobs.values():
            j["cancel"] = True
        self.pool.shutdown(wait=False, cancel_futures=True)
