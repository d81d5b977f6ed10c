"""What a model is, to the core.

A model module (``motionsim/models/<name>.py``) holds:

* plain scalar physics functions, compiled with ``motionsim.core.jit.njit``
  (numba's, loading quickly from its cache) and read like the article:
  ``deriv(t, y, p, tab, a)`` fills the accelerations (forces summed, divided by
  mass), ``events(t, y, p, tab, g)`` fills the event functions,
  ``outputs(t, y, p, tab, o)`` fills derived outputs; and, optionally,
  ``deriv_outputs(t, y, p, tab, a, o)``, both of the first and the last at one
  state with the model's forces computed once (the compiled driver takes each
  step's outputs with the step's last derivative: a model whose ``deriv`` and
  ``outputs`` share a ``forces()`` gives it to save an evaluation a step; it
  must give their numbers to the last bit, which ``core.check`` checks);
* a frozen :class:`~motionsim.core.params.Params` dataclass;
* a :class:`Model` instance that names the state, events and outputs and packs
  parameters into the arrays the compiled functions read.

The state is ``y = [q, v]``: ``n_pos`` positions, then ``len(speeds)`` speeds
(``dq_i/dt = v_i``; speeds past ``n_pos`` are first-order states such as mass).
The same functions serve a single run, the real-time stepper and the batch.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numpy as np


@dataclass(frozen=True)
class Var:
    name: str
    unit: str
    help: str = ""


@dataclass(frozen=True)
class EventSpec:
    """An end condition or marker: event function g crosses zero.

    direction: +1 only rising crossings, -1 only falling, 0 both.
    terminal: the run stops there.
    """

    name: str
    direction: int = 0
    terminal: bool = False
    help: str = ""


#: the rank of each of Packed's arrays
PACKED_RANKS = {"p": 1, "tab": 2, "y0": 1}


@dataclass
class Packed:
    """Arrays the compiled physics reads.

    ``p``, ``tab`` and ``y0`` are always C-contiguous float64 arrays, of rank 1, 2 and 1: whatever is
    given or assigned later is converted (a copy only when it is not already so), and another rank
    is refused.  That is the compiled driver's one signature (anything else would compile another).

    ``at`` is the address of an int64 header of the three (y0's address and length, p's address and
    length, tab's address, rows and columns), rebuilt whenever one of them is assigned: the compiled
    ``run_at`` that :class:`~.simulate.Runner` calls reads the arrays through it, unchecked.  So
    change the arrays' contents in place as you like, but their shapes only by assigning new arrays.
    The header is not pickled or copied: it is rebuilt for the copy's own arrays."""

    p: np.ndarray
    tab: np.ndarray
    y0: np.ndarray
    t0: float = 0.0
    t1: float = 60.0
    notes: list = field(default_factory=list)

    def __setattr__(self, name, value):
        rank = PACKED_RANKS.get(name)
        if rank is not None:
            value = np.ascontiguousarray(value, float)
            if value.ndim != rank:
                raise ValueError(f"Packed.{name} must be an array of rank {rank}, not of shape {value.shape}")
        object.__setattr__(self, name, value)
        if rank is not None and all(k in self.__dict__ for k in PACKED_RANKS):
            y0, p, tab = self.y0, self.p, self.tab
            header = np.array([address_of(y0), y0.size, address_of(p), p.size, address_of(tab), *tab.shape], np.int64)
            object.__setattr__(self, "_header", header)  # kept alive with the arrays it points at
            object.__setattr__(self, "at", address_of(header))

    def __getstate__(self):  # (pickle, copy) the arrays, not their addresses
        return {k: v for k, v in self.__dict__.items() if k not in ("_header", "at")}

    def __setstate__(self, state):
        for k, v in state.items():
            setattr(self, k, v)


def address_of(a: np.ndarray) -> int:
    """The address of an array's first element (what the compiled ``run_at`` reads through the
    headers of a Packed and of a Runner)."""
    return a.__array_interface__["data"][0]


class Model:
    """Base class of the five models (and of test problems)."""

    name: str = "model"
    module: str = ""          # module holding deriv/events/outputs
    positions: tuple[Var, ...] = ()
    speeds: tuple[Var, ...] = ()
    events: tuple[EventSpec, ...] = ()
    outputs: tuple[Var, ...] = ()
    Params: type = None
    #: True: the driver compiles RK4 steps as a loop of their own (faster for cheap physics stepped
    #: by RK4, e.g. the suspension: the model's code is then compiled twice more, a longer compile)
    fast_rk4: bool = False

    @property
    def n_pos(self) -> int:
        return len(self.positions)

    @property
    def n_vel(self) -> int:
        return len(self.speeds)

    @property
    def state_vars(self) -> tuple[Var, ...]:
        return self.positions + self.speeds

    def pack(self, params) -> Packed:  # pragma: no cover - each model defines it
        raise NotImplementedError

    @cached_property
    def event_spec(self) -> np.ndarray:
        """(2, events) int64 for the compiled driver: each event's direction, and 1 if terminal
        (one column of zeros for a model without events; computed once)."""
        return np.array([[e.direction for e in self.events] or [0],
                         [int(e.terminal) for e in self.events] or [0]], np.int64)

    def kernels(self):
        from .kernels import kernels_for

        return kernels_for(self.module, self.n_pos, self.n_vel, len(self.events), len(self.outputs), self.fast_rk4)

    #: the documented physical range of key figures, ``{figure: (lo, hi)}`` (core/checks.py): a run
    #: whose summary leaves it (or holds a non-finite or absurd number) is an error with advice
    figure_ranges: dict = {}

    # Optional: ``time_scales(params) -> [core.checks.TimeScale]`` lets simulate() refuse a fixed step
    # too long for the model's periods and intervals (core/checks.py).
    # Optional: ``fastest_mode(params) -> float`` (rad/s) lets simulate() warn, with the
    # step to use, when the step is too long for the method (core/stability.py).

    def summary(self, result) -> dict:
        """Key figures of a run (models extend this)."""
        return {}
