"""How a run of the compiled driver ended: one code for the driver, the single run and the batch."""

from __future__ import annotations

from enum import IntEnum


class Status(IntEnum):
    """The driver's return status (the compiled code uses these values as int constants)."""

    DONE = 0        #: reached the end time
    EVENT = 1       #: stopped by a terminal event
    NONFINITE = 2   #: a non-finite (or diverged) value appeared
    FULL = 3        #: the trajectory storage is full
    UNDERFLOW = 4   #: the adaptive step shrank to nothing (or a fixed step was not > 0)
    CANCELLED = 5   #: its stop flag was raised (a web request cancelled or over its time)

    @property
    def text(self) -> str:
        """The status in words, as a run's metadata and error messages give it."""
        return _TEXT[self]


_TEXT = {
    Status.DONE: "reached the end time",
    Status.EVENT: "stopped by an end condition",
    Status.NONFINITE: "a non-finite value appeared",
    Status.FULL: "trajectory storage full",
    Status.UNDERFLOW: "adaptive step underflow",
    Status.CANCELLED: "cancelled",
}
