"""Background studies with progress: a small, bounded job table."""

from __future__ import annotations

import threading
import time
import uuid
from concurrent.futures import ThreadPoolExecutor

MAX_JOBS_RUNNING = 2
MAX_JOBS_KEPT = 50


class Busy(Exception):
    pass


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
