"""The program contract: what every front end (CLI, web, sweep, Gymnasium) may ask of a program.

A *program* is one thing a user runs: the lander, the jump, the suspension (and its quarter and
half cars), the rocket, the boat, the core's reference problem.  Each model package builds one
:class:`Program` and the registry (:mod:`motionsim.programs`) lists them by name.  Front ends call
these fields and nothing else: no module names guessed, no attribute probed, no signature read.

* ``params``: the frozen Params dataclass.  CLI flags, web forms and sweep columns are made from its
  fields' metadata (unit, range, help, choices); ``flags`` only renames a field's CLI flag.
* ``run(params, method=None, dt=None) -> Result``: one run, ``result.summary`` its key figures (a
  fresh install's first run is interpreted while the compiled code builds; later runs are compiled).
* ``figures(result) -> dict``: the key figures of a run, the one definition the single run, the web
  and the sweep use (a batch row is reduced by ``batch_figures`` with the same names).
* ``presets()``: named starting points, ``{label: {field: value}}``.
* ``choices``: the accepted names of each text field that a request may set (hulls, roads, motors):
  ``{field: callable returning a tuple}``; the web refuses any other text.
* ``terms``: the words a newcomer meets on the program's help and page (bottles, RAO, weathercocking),
  ``{word: Term}``, each explained in a sentence or two; a Term's ``keys`` name the Params fields and key
  figures it explains, whose labels carry it as a tooltip (a plain string is a Term with no keys).
  ``glossary()`` lists them as the CLI's help ("terms:") and ``/api/programs`` show them.
* ``session``: for the real-time programs, the :class:`LiveSession` class that the terminal game, the
  web's socket and the Gymnasium environment all drive; ``keys``: its key map (one for the terminal and
  the web page), a callable giving ``[{action, label, keys, shown, codes}, ...]``.
* ``default_method``, ``default_dt``: what ``run`` uses when given None; ``default_dt`` is None for a
  program that picks its own step (the suspension's, from its stiffest mode and its road).
* ``page``, ``url``: the web page (a file of ``web/static``) and its path (``""``: ``/<name>``).
* ``study``: the web study page's starting point (``mode``, ``p1``/``v1``, ``p2``/``v2``, ``metric``,
  ``goal``, ``params`` the base parameters it sets on the form, ``best`` "each" where every point is
  already the best of a search), or None for a program with no study of its own to suggest.
* ``study_modes``: the studies a program offers beside the plain grid of runs, ``{mode: StudyMode}``.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol

from .model import Model
from .params import Params


class LiveSession(Protocol):
    """A real-time run, stepped by a front end at its own pace (the lander's game).

    Made as ``session(scenario, seed, **options)`` from a start the front end offers from
    ``choices()``; the inputs hold until changed; ``state()`` holds one JSON-ready value a figure.
    """

    done: bool

    @staticmethod
    def choices() -> dict: ...
    def set_input(self, vertical: float, horizontal: float = 0.0) -> None: ...
    def set_mode(self, mode: str, vs_cmd: float | None = None) -> None: ...
    def step(self, n: int = 1) -> list: ...
    def state(self) -> dict: ...
    def result(self) -> dict: ...


def _no_presets() -> dict:
    return {}


@dataclass(frozen=True)
class Term:
    """A word a newcomer does not know, explained in one or two plain sentences (``text``).

    ``keys``: the Params fields and key figures (summary names) the word explains: the web shows the
    text as their labels' tooltip.  A term with no keys is only listed.
    """

    text: str
    keys: tuple[str, ...] = ()


def term(text: str, *keys: str) -> Term:
    """A :class:`Term`: ``term("The highest point of the flight.", "apogee_m")``."""
    return Term(text, tuple(keys))


@dataclass(frozen=True)
class StudyMode:
    """A study beside the plain grid of runs (the boat's response curve, the suspension's variants).

    * ``help``: one line for the request schema.
    * ``needs``: the fields the grid must have.
    * ``points(base, grid, max_runs) -> [(point, params)]``: the runs, from the base Params and the
      request's grid (the mode's own names); None: the product of the grid, field by field.
    * ``common_dt(params_list, method) -> dt``: one step for every run when the request gives none
      (so they compare sample by sample); None: each run's default.
    * ``figures(params, method, dt) -> dict``: one point's figures; None: the run's summary.
    * ``describe(params_list, method, dt) -> str``: one line saying what the study runs (wave height,
      periods, motor, winds, step), the words the CLI prints for the same study; None: a plain count.
    """

    help: str
    needs: tuple[str, ...] = ()
    points: Callable[..., list] | None = None
    common_dt: Callable[..., float] | None = None
    figures: Callable[..., dict] | None = None
    describe: Callable[..., str] | None = None


@dataclass(frozen=True)
class Program:
    """One program as the front ends see it (see the module docstring for each field)."""

    name: str
    title: str
    blurb: str
    model: Model
    params: type[Params]
    run: Callable[..., Any]
    default_method: str
    default_dt: float | None
    figures: Callable[[Any], dict] | None = None
    batch_figures: Callable[..., dict] | None = None
    presets: Callable[[], dict] = _no_presets
    choices: Mapping[str, Callable[[], tuple]] = field(default_factory=dict)
    flags: Mapping[str, str] = field(default_factory=dict)
    terms: Mapping[str, Term | str] = field(default_factory=dict)
    session: type | None = None
    keys: Callable[[], list] | None = None
    variant_of: str = ""
    page: str = "sim.html"
    url: str = ""
    study: Mapping[str, Any] | None = None
    study_modes: Mapping[str, StudyMode] = field(default_factory=dict)

    def page_url(self) -> str:
        """The path of the program's web page (``url``, else ``/<name>``)."""
        return self.url or "/" + self.name

    def glossary(self) -> list[dict]:
        """The terms in their order, JSON-ready: ``[{"term": word, "text": ..., "keys": [...]}]``."""
        out = []
        for word, t in self.terms.items():
            t = Term(t) if isinstance(t, str) else t
            out.append({"term": word, "text": t.text, "keys": list(t.keys)})
        return out

    def param_fields(self) -> list[dataclasses.Field]:
        """The Params fields a user may set (those made with ``param``)."""
        return [f for f in dataclasses.fields(self.params) if f.metadata]

    def flag_of(self, field_name: str) -> str:
        """The CLI flag of a field: ``flags`` if it names one, else the field's name without its unit
        suffix, dashed (``dry_mass_kg`` -> ``--dry-mass``)."""
        if field_name in self.flags:
            return self.flags[field_name]
        return "--" + strip_unit(field_name).replace("_", "-")

    def field_of_flag(self, flag: str) -> str | None:
        """The field a CLI flag (with or without its dashes) or a field name sets, or None."""
        names = {f.name for f in self.param_fields()}
        key = flag if flag in names else None
        if key is None:
            dashed = "--" + flag.lstrip("-")
            for f in self.param_fields():
                if self.flag_of(f.name) == dashed:
                    return f.name
        return key


#: unit suffixes of parameter names, longest first (``_kgm2`` before ``_m``)
UNIT_SUFFIXES = ("_kgm3", "_kgm2", "_kgpm", "_m2", "_m3", "_mps2", "_radps", "_nms", "_npm", "_nspm", "_mps", "_kg", "_deg",
                 "_rad", "_hz", "_m", "_s", "_n", "_pa", "_k", "_w")


def strip_unit(name: str) -> str:
    for suffix in UNIT_SUFFIXES:
        if name.endswith(suffix) and len(name) > len(suffix):
            return name[: -len(suffix)]
    return name
