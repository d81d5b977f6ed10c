"""The registry of programs: each program's name and the module that builds its
:class:`~motionsim.core.program.Program`.

Written out here, one line a program, so that a front end finds a program by looking it up, never by
guessing module names.  A program's module (``motionsim/programs/<name>.py``) is imported when the
program is first asked for: ``motionsim --help`` stays fast.
"""

from __future__ import annotations

import importlib

from ..core.errors import InputError
from ..core.program import Program

#: program name -> its module, in the order the front ends list them (the five parts, the variants, the reference)
REGISTRY: dict[str, str] = {
    "lander": "motionsim.programs.lander",
    "jump": "motionsim.programs.jump",
    "suspension": "motionsim.programs.suspension",
    "rocket": "motionsim.programs.rocket",
    "boat": "motionsim.programs.boat",
    "quarter_car": "motionsim.programs.quarter_car",
    "half_car": "motionsim.programs.half_car",
    "reference": "motionsim.programs.reference",
}

_CACHE: dict[str, Program] = {}


def get(name: str) -> Program:
    """The program called ``name``; an unknown name is an InputError listing the known ones."""
    if name not in REGISTRY:
        raise InputError("program", name, "one of " + ", ".join(REGISTRY))
    if name not in _CACHE:
        _CACHE[name] = importlib.import_module(REGISTRY[name]).PROGRAM
    return _CACHE[name]


def all_programs() -> dict[str, Program]:
    return {name: get(name) for name in REGISTRY}
