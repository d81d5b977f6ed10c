"""Integration methods, defined as data.

Every method is a small frozen object with a ``name``, an ``order`` and a
``kind``.  Explicit Runge-Kutta methods (Euler, textbook Heun, RK4,
Dormand-Prince 5(4)) are a Butcher tableau plus an order; the three methods
that come from the seed article are "partitioned" (they treat positions and
speeds differently) and are named kinds of their own.

State layout (see :mod:`motionsim.core.model`): ``y = [q, v]`` with ``n_pos``
positions ``q`` and ``n_vel >= n_pos`` speeds ``v``; ``dq_i/dt = v_i`` and the
model returns ``dv/dt`` (forces divided by mass).  Speeds beyond ``n_pos`` are
plain first-order states (fuel mass, for instance).

Adding a method
---------------
Methods are data; the compiled driver (``core/kernel_step.py``) has one short stage function per
*kind* of method, and ``_step`` evaluates the model at one place for all of them.

An explicit Runge-Kutta method needs no code:

1. Build an :class:`ExplicitRK` with its tableau: ``a`` (strictly lower triangular rows),
   ``b`` (weights), ``c`` (nodes), its ``order``, and for an adaptive method ``adaptive=True``
   and the embedded weights ``b_err = b - b_hat`` (the error estimate is h * sum(b_err * K)).
   A "first same as last" tableau (``c[-1] = 1``, the last row of ``a`` equal to ``b``,
   ``b[-1] = 0``, as Dormand-Prince's) has its last stage reused as the next step's first.
2. Add it to :data:`METHODS` (its ``name`` is what ``--method`` and the web accept).
3. Add it with its order to ``ORDERS`` in ``tests/test_integrators.py`` (the order test).

A method that is not an explicit Runge-Kutta one (it treats positions and speeds apart, or keeps
a history) is a new kind:

1. Give it a code in :data:`KIND_CODES` and a constant of that name in ``kernel_step.py``.
2. Write its stage function in ``kernel_step.py`` (as ``_seed_pc2_stage``): for stage ``i`` of
   ``n`` it writes the state to evaluate in ``yp``, or on the last stage the result in ``y1``;
   ``_step`` then evaluates the model there (into ``fp``, or ``f1`` for the last).  Call it
   from ``_step``'s chain of kinds and give its number of evaluations (``n_eval``).  Never call
   the model from a stage function: its code would be compiled once more for each call site.
3. Define the method as a :class:`Method` (or a subclass carrying its settings, as
   :class:`SeedABM4`) with ``kind`` the new code's name, and add it to :data:`METHODS`.
4. Add it to ``ORDERS`` in ``tests/test_integrators.py``, and add a stand-in to
   ``core/arithmetic.py`` only if it uses a new intrinsic.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

#: kind codes understood by the compiled driver (core/kernel_step.py's _step)
KIND_CODES = {"erk": 0, "semi_implicit_euler": 1, "seed_pc2": 2, "seed_abm4": 3}


@dataclass(frozen=True)
class Method:
    """Base of all methods: a name, an order, and whether it adapts its step."""

    name: str
    order: int
    kind: str
    description: str = ""
    adaptive: bool = False

    @property
    def kind_code(self) -> int:
        return KIND_CODES[self.kind]

    def tableau_arrays(self):
        """Arrays handed to the compiled driver (a dummy 1-stage tableau for non-RK kinds)."""
        z = np.zeros((1, 1))
        return z, np.ones(1), np.zeros(1), np.zeros(1)

    @property
    def start_code(self) -> int:
        return 0

    @cached_property
    def packed_tableau(self) -> np.ndarray:
        """The tableau as the driver's ``run`` takes it: rows A (s of them), then b, c and the
        error weights (computed once; do not modify)."""
        a, b, c, berr = self.tableau_arrays()
        return np.ascontiguousarray(np.vstack([a, b, c, berr]), float)


@dataclass(frozen=True)
class ExplicitRK(Method):
    """An explicit Runge-Kutta method given by its Butcher tableau."""

    a: tuple = ()
    b: tuple = ()
    c: tuple = ()
    b_err: tuple | None = None

    def tableau_arrays(self):
        s = len(self.b)
        a = np.zeros((s, s))
        for i, row in enumerate(self.a):
            a[i, : len(row)] = row
        b_err = np.zeros(s) if self.b_err is None else np.array(self.b_err, float)
        return a, np.array(self.b, float), np.array(self.c, float), b_err


@dataclass(frozen=True)
class SeedABM4(Method):
    """The seed's 4th-order Adams-Bashforth-Moulton predictor-corrector (listing 2).

    ``start="copy"`` fills the history with the initial values as the listing
    does (this costs the method its order during the first steps);
    ``start="rk4"`` starts the history with three RK4 steps.
    """

    start: str = "copy"

    @property
    def start_code(self) -> int:
        return {"copy": 0, "rk4": 1}[self.start]


EULER = ExplicitRK(
    name="euler", order=1, kind="erk",
    description="explicit Euler: position and speed both stepped with the old values",
    a=((),), b=(1.0,), c=(0.0,),
)

SEMI_IMPLICIT_EULER = Method(
    name="semi-implicit-euler", order=1, kind="semi_implicit_euler",
    description="Euler, speed first, then position with the new speed (listing 1, part 1's worked example)",
)

HEUN = ExplicitRK(
    name="heun", order=2, kind="erk",
    description="textbook Heun (explicit trapezoid): positions corrected with the predicted speed",
    a=((), (1.0,)), b=(0.5, 0.5), c=(0.0, 1.0),
)

SEED_PC2 = Method(
    name="seed-pc2", order=2, kind="seed_pc2",
    description=(
        "the seed's 2nd-order predictor-corrector (listings 3 and 4): Euler predictor, "
        "speed corrected by the trapezoid rule, then position corrected with the corrected speed"
    ),
)

RK4 = ExplicitRK(
    name="rk4", order=4, kind="erk",
    description="classic 4th-order Runge-Kutta",
    a=((), (0.5,), (0.0, 0.5), (0.0, 0.0, 1.0)),
    b=(1 / 6, 1 / 3, 1 / 3, 1 / 6), c=(0.0, 0.5, 0.5, 1.0),
)

SEED_ABM4 = SeedABM4(
    name="seed-abm4", order=4, kind="seed_abm4",
    description=(
        "the seed's 4th-order Adams-Bashforth-Moulton predictor-corrector (listing 2), "
        "history copied from the initial values as the listing does"
    ),
    start="copy",
)

SEED_ABM4_RK4_START = SeedABM4(
    name="seed-abm4-rk4start", order=4, kind="seed_abm4",
    description="the seed's ABM4 with its history started by three RK4 steps",
    start="rk4",
)

_DP_B = (35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84, 0.0)
_DP_BHAT = (5179 / 57600, 0.0, 7571 / 16695, 393 / 640, -92097 / 339200, 187 / 2100, 1 / 40)

DOPRI5 = ExplicitRK(
    name="dopri5", order=5, kind="erk", adaptive=True,
    description="Dormand-Prince 5(4) with error control: 'the accurate answer'",
    a=(
        (),
        (1 / 5,),
        (3 / 40, 9 / 40),
        (44 / 45, -56 / 15, 32 / 9),
        (19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729),
        (9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656),
        (35 / 384, 0.0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84),
    ),
    b=_DP_B,
    c=(0.0, 1 / 5, 3 / 10, 4 / 5, 8 / 9, 1.0, 1.0),
    b_err=tuple(x - y for x, y in zip(_DP_B, _DP_BHAT)),
)

METHODS: dict[str, Method] = {
    m.name: m
    for m in (EULER, SEMI_IMPLICIT_EULER, HEUN, SEED_PC2, RK4, SEED_ABM4, SEED_ABM4_RK4_START, DOPRI5)
}


def get_method(name: str | Method) -> Method:
    """Look a method up by name; the error lists the accepted names."""
    if isinstance(name, Method):
        return name
    from .errors import InputError

    try:
        return METHODS[name]
    except KeyError:
        raise InputError("method", name, "one of " + ", ".join(METHODS)) from None
