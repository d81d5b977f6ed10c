"""Errors that front ends turn into one clear line (CLI exit code 2, API 422)."""

from __future__ import annotations


class MotionsimError(Exception):
    """Base of the errors motionsim reports to a user without a traceback."""


class InputError(MotionsimError, ValueError):
    """A bad input: names the field (or file and line), the value and what is accepted."""

    def __init__(self, field: str, value, accepted: str, where: str | None = None):
        self.field = field
        self.value = value
        self.accepted = accepted
        self.where = where
        loc = f"{where}: " if where else ""
        super().__init__(f"{loc}{field} = {value!r} is not accepted: expected {accepted}")


class SimulationError(MotionsimError):
    """A run that the numerics ruined (non-finite values, step underflow), with advice."""

    def __init__(self, message: str, t: float | None = None, state: dict | None = None, advice: str = ""):
        self.t = t
        self.state = state or {}
        self.advice = advice
        text = message
        if t is not None:
            text += f" at t = {t:.6g} s"
        if self.state:
            text += " (state: " + ", ".join(f"{k}={v:.6g}" for k, v in self.state.items()) + ")"
        if advice:
            text += f"; {advice}"
        super().__init__(text)
