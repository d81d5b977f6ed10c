"""Stability limits of the fixed-step methods, for warnings before a run.

For an undamped oscillation of angular frequency omega the methods stay
bounded while ``omega * dt`` is below the limit on the imaginary axis of their
stability region.  Explicit Euler is never bounded there (its energy grows at
any step), so it is judged by a small accuracy limit instead.  A model that
knows its fastest mode (``Model.fastest_mode(params)`` in rad/s) gets a
warning naming a step that is safe.
"""

from __future__ import annotations

# omega * dt limits (imaginary-axis stability for an undamped mode)
LIMITS = {
    "euler": 0.1,                # unstable at any step; 0.1 keeps growth below 0.5 % per step
    "semi-implicit-euler": 2.0,  # symplectic Euler
    "heun": 0.5,                 # weakly unstable: energy grows ~(omega dt)^4/4 per step
    "seed-pc2": 2.0,
    "rk4": 2.83,
    "seed-abm4": 0.9,
    "seed-abm4-rk4start": 0.9,
}


def step_warning(method_name: str, omega: float, dt: float, what: str = "the fastest mode") -> str | None:
    """A warning (with the step to use) when dt is too long for a mode of omega rad/s."""
    limit = LIMITS.get(method_name)
    if limit is None or omega <= 0:
        return None
    if omega * dt <= limit:
        return None
    safe = 0.5 * limit / omega
    return (f"step {dt:g} s is too long for {what} ({omega / 6.283185307179586:.3g} Hz) with {method_name}: "
            f"omega*dt = {omega * dt:.3g} > {limit}; use dt <= {safe:.3g} s")
