"""Parser fuzzing: >= 1000 generated malformed inputs for each file format.

Formats: RASP ``.eng`` motor files (``motionsim.models.rocket.motors``), RockSim ``.rse`` motor files,
TOML rocket files (``motionsim rocket FILE.toml``), hull CSV files (``motionsim boat --hull``).
Inputs are random text, random bytes and mutations of valid files (lines dropped, doubled,
swapped; characters replaced; numbers made negative, huge, NaN).  The only accepted outcomes:
the input is accepted and then really is valid (a tiny run works or stops with a
SimulationError), or an ``InputError`` whose message names the file (and line) or the
field and says what is expected.  Anything else (a traceback, a hang) fails.
"""

from __future__ import annotations

import itertools
import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from motionsim.core.errors import InputError, SimulationError
from motionsim.data import path as data_path

N_EXAMPLES = int(os.environ.get("MOTIONSIM_FUZZ_EXAMPLES", 1000))  # lower only to debug
SETTINGS = settings(max_examples=N_EXAMPLES, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.function_scoped_fixture])
_ids = itertools.count()

# ---- generic mutation of a valid text ------------------------------------------------------

NASTY = ["-1", "0", "nan", "inf", "-inf", "1e309", "1e300", "-0", "", " ", ",", ";", "#", "x", "é", "\t",
         "0x1A", "1,5", "1e-320", "\ufeff", "\r", "\n", "\x00", "P", "-", "--", "1:2"]


@st.composite
def mutated(draw, text: str):
    """A valid text with 1-4 mutations at line or character level."""
    lines = text.splitlines()
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["drop", "dup", "swap", "replace_char", "insert", "token", "truncate", "blank"]))
        if not lines:
            lines = [""]
        i = draw(st.integers(0, len(lines) - 1))
        if kind == "drop":
            del lines[i]
        elif kind == "dup":
            lines.insert(i, lines[i])
        elif kind == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        elif kind == "replace_char" and lines[i]:
            k = draw(st.integers(0, len(lines[i]) - 1))
            lines[i] = lines[i][:k] + draw(st.sampled_from(NASTY + list("0123456789.-eE "))) + lines[i][k + 1:]
        elif kind == "insert":
            lines.insert(i, draw(st.text(max_size=20)))
        elif kind == "token":
            toks = lines[i].replace(",", " , ").split()
            if toks:
                k = draw(st.integers(0, len(toks) - 1))
                toks[k] = draw(st.one_of(st.sampled_from(NASTY), st.floats().map(repr)))
                lines[i] = " ".join(toks).replace(" , ", ",")
        elif kind == "truncate":
            lines[i] = lines[i][: draw(st.integers(0, max(len(lines[i]) - 1, 0)))]
        elif kind == "blank":
            lines[i] = ""
    return draw(st.sampled_from(["\n", "\r\n"])).join(lines)


def any_text(valid_texts):
    return st.one_of(
        st.sampled_from(valid_texts).flatmap(mutated),
        st.text(max_size=200),
        st.binary(max_size=200),  # raw bytes: not always UTF-8
    )


def _write(tmp_path, name, text):
    f = tmp_path / f"{next(_ids)}_{name}"
    f.write_bytes(text.encode("utf-8", "surrogatepass") if isinstance(text, str) else text)
    return f


def _clear(exc, filename=None):
    msg = str(exc)
    assert "expected" in msg, msg
    if filename is not None:
        assert filename in msg or exc.field.startswith("-") or exc.where, msg


COUNTS: dict[str, int] = {}


def _report(name):
    print(f"\nparser fuzz {name}: {COUNTS[name]} malformed inputs fed")
    assert COUNTS[name] >= N_EXAMPLES


# ---- RASP .eng motor files -----------------------------------------------------------------

ENG_VALID = [p.read_text(encoding="latin-1") for p in sorted(data_path("motors").glob("*.eng"))] + [
    "; minimal\nA1 18 70 0-3 0.01 0.02 Test\n0 0\n0.1 5\n0.2 0\n",
    "B1 18 70 P 0.01 0.02 Test\n0.1 5\n0.2 0\nC1 18 70 0 0.01 0.02 Test\n0.1 7\n0.3 0\n",
]


def _check_motor(m):
    assert np.all(np.diff(m.time) > 0) and np.all(m.thrust >= 0) and np.all(np.isfinite(m.thrust))
    assert m.thrust[-1] == 0 and m.total_kg > 0 and 0 <= m.propellant_kg <= m.total_kg
    assert m.diameter_m > 0 and m.length_m > 0


def _fly(motor_spec, **kw):
    """A tiny flight with an accepted motor: it works, or is refused/stopped clearly."""
    from motionsim.models import rocket as R

    try:
        R.run(R.RocketParams(motor=motor_spec, t_end_s=0.3, **kw), dt=0.01)
    except (InputError, SimulationError) as exc:
        assert "expected" in str(exc) or "t = " in str(exc), str(exc)


def test_fuzz_eng_files(tmp_path):
    from motionsim.models.rocket.motors import read_eng

    COUNTS["eng"] = 0

    @SETTINGS
    @given(text=any_text(ENG_VALID), fly=st.integers(0, 19))
    def feed(text, fly):
        COUNTS["eng"] += 1
        f = _write(tmp_path, "m.eng", text)
        try:
            motors = read_eng(f)
        except InputError as exc:
            _clear(exc, f.name)
            return
        assert motors
        for m in motors:
            _check_motor(m)
        if fly == 0:  # one accepted motor in 20 also flies (0.3 s)
            _fly(str(f))

    feed()
    _report("eng")


RSE_VALID = [p.read_text(encoding="latin-1") for p in sorted(data_path("motors").glob("*.rse"))]


def test_fuzz_rse_files(tmp_path):
    from motionsim.models.rocket.motors import read_rse

    COUNTS["rse"] = 0

    @SETTINGS
    @given(text=any_text(RSE_VALID))
    def feed(text):
        COUNTS["rse"] += 1
        f = _write(tmp_path, "m.rse", text)
        try:
            motors = read_rse(f)
        except InputError as exc:
            _clear(exc, f.name)
            return
        for m in motors:
            _check_motor(m)

    feed()
    _report("rse")


# ---- TOML rocket files ------------------------------------------------------------------

def _toml_value(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    return str(v)


ROCKET_KEYS = ["motor", "dry_mass", "dry-mass", "diameter", "cd", "cm", "inertia", "rod_length", "angle", "wind",
               "atmosphere", "parachute_diameter", "parachute_cd", "delay", "drag_coeff", "density",
               "site_altitude", "deploy_lag", "t_end", "gravity", "gust", "gust_period", "bogus", "mass", "Motor"]
toml_scalar = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**20, 10**20), st.booleans(),
    st.sampled_from(["seed-c6", "Estes_C6", "isa", "constant", "", "x.eng", "../../etc/passwd", "Estes_A8"]),
    st.text(max_size=10),
)
toml_value = st.one_of(toml_scalar, st.lists(toml_scalar, max_size=3))
TOML_VALID = ['dry_mass = 0.048\ndiameter = 0.025\ncd = 0.62\nmotor = "Estes_C6"\nangle = 85\n',
              '[rocket]\nmotor = "seed-c6"\nwind = 3\nparachute_diameter = 0.3\ndelay = 5\n',
              'dry-mass = 0.04\natmosphere = "constant"\ndensity = 1.2\n']


@st.composite
def toml_docs(draw):
    items = draw(st.lists(st.tuples(st.sampled_from(ROCKET_KEYS), toml_value), max_size=6, unique_by=lambda kv: kv[0]))
    body = "\n".join(f"{k} = {_toml_value(v)}" for k, v in items) + "\n"
    return ("[rocket]\n" + body) if draw(st.booleans()) else body


def test_fuzz_toml_rocket_files(tmp_path, run_cli):
    COUNTS["toml"] = 0
    from test_hardening_cli import check_clear

    @SETTINGS
    @given(text=st.one_of(toml_docs(), any_text(TOML_VALID)))
    def feed(text):
        COUNTS["toml"] += 1
        f = _write(tmp_path, "r.toml", text)
        argv = ["rocket", str(f), "--t-end", "0.3", "--json"]
        rc, out, err = run_cli(*argv)
        check_clear(argv, rc, out, err)

    feed()
    _report("toml")


# ---- hull CSV files -------------------------------------------------------------------------

HULL_VALID = ["x,draft\n0,0.3\n0.5,0.4\n1,0.3\n", "x_m,draft_m,area_m2\n0,0.3,0.1\n0.5,0.4,0.1\n1.0,0.2,0.05\n",
              "# a comment\nx,draft\n0.2,0.5\n0.8,0.1\n"]
hull_cell = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.integers(-5, 5).map(str),
                      st.sampled_from(NASTY), st.floats(0, 2).map(repr))


@st.composite
def hull_csvs(draw):
    header = draw(st.sampled_from(["x,draft", "x_m,draft_m,area_m2", "x,draft,area", "draft,x", "x", "", "x,y",
                                   "x,draft,area,extra"]))
    width = draw(st.integers(1, 4))
    rows = draw(st.lists(st.lists(hull_cell, min_size=width, max_size=width).map(",".join), max_size=8))
    return "\n".join([header] + rows) + "\n"


def test_fuzz_hull_csv_files(tmp_path):
    from motionsim.models import boat

    COUNTS["hull"] = 0

    @SETTINGS
    @given(text=st.one_of(hull_csvs(), any_text(HULL_VALID)), run=st.integers(0, 4))
    def feed(text, run):
        COUNTS["hull"] += 1
        f = _write(tmp_path, "hull.csv", text)
        try:
            hull = boat.load_hull(str(f))
        except InputError as exc:
            _clear(exc, f.name)
            return
        assert np.all(hull.x >= 0) and np.all(hull.draft >= 0) and np.any(hull.draft > 0)
        if run == 0:  # one accepted hull in 5 also floats for 0.05 s
            try:
                boat.run(boat.BoatParams(hull=str(f), t_end_s=0.05), dt=0.01)
            except (InputError, SimulationError) as exc:
                assert "expected" in str(exc) or "t = " in str(exc), str(exc)

    feed()
    _report("hull")


# ---- road CSV files (suspension) and road specs -------------------------------------------

ROAD_VALID = ["x_m,height_m\n0,0\n1,0.05\n2,0\n10,0\n", "x_m,height_m\n0,0\n5,0.1\n6,0.1\n7,0\n"]
road_cell = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr), st.integers(-5, 50).map(str),
                      st.sampled_from(NASTY), st.floats(-0.2, 0.2).map(repr))


@st.composite
def road_csvs(draw):
    header = draw(st.sampled_from(["x_m,height_m", "x,height", "height_m,x_m", "x_m", "", "x_m,height_m,extra"]))
    rows = draw(st.lists(st.lists(road_cell, min_size=1, max_size=3).map(",".join), max_size=8))
    return "\n".join([header] + rows) + "\n"


def test_fuzz_road_csv_files(tmp_path):
    from motionsim.models import suspension as S
    from motionsim.models.suspension import roads

    COUNTS["road"] = 0

    @SETTINGS
    @given(text=st.one_of(road_csvs(), any_text(ROAD_VALID)), run=st.integers(0, 4))
    def feed(text, run):
        COUNTS["road"] += 1
        f = _write(tmp_path, "road.csv", text)
        try:
            rd = roads.make_road(str(f))
        except InputError as exc:
            _clear(exc, f.name)
            return
        x = rd.table.x
        assert x.size >= 2 and np.all(np.diff(x) > 0) and np.all(np.isfinite(rd.table.data))
        if run == 0:  # one accepted road in 5 is driven for 0.1 s
            try:
                S.run(S.SuspensionParams(road=str(f), t_end_s=0.1))
            except (InputError, SimulationError) as exc:
                assert "expected" in str(exc) or "t = " in str(exc), str(exc)

    feed()
    _report("road")


ROAD_SPECS = ["bump", "pothole", "step", "washboard", "iso-a", "iso-h", "seed"]
ROAD_KEYS = ["height", "length", "at", "depth", "ramp", "amplitude", "wavelength", "cycles", "x", ""]


@st.composite
def road_specs(draw):
    name = draw(st.one_of(st.sampled_from(ROAD_SPECS), st.text(max_size=6)))
    pairs = draw(st.lists(st.tuples(st.sampled_from(ROAD_KEYS), st.one_of(st.sampled_from(NASTY),
                                                                        st.floats().map(repr))), max_size=3))
    if not pairs:
        return name
    return name + ":" + ",".join(f"{k}={v}" for k, v in pairs)


def test_fuzz_road_specs():
    from motionsim.models.suspension import roads

    COUNTS["road spec"] = 0

    @SETTINGS
    @given(spec=road_specs(), length=st.one_of(st.none(), st.sampled_from([0.5, 10.0, 60.0, 1000.0])))
    def feed(spec, length):
        COUNTS["road spec"] += 1
        try:
            rd = roads.make_road(spec, length)
        except InputError as exc:
            _clear(exc)
            return
        assert np.all(np.diff(rd.table.x) > 0) and np.all(np.isfinite(rd.table.data))

    feed()
    _report("road spec")


def test_fuzz_rocket_range_options():
    """The a:b:c ranges of best-angle (--wind, --angles) are parsed before any run."""
    from motionsim.cli.rocket import _angles
    from motionsim.models.rocket.studies import parse_range

    COUNTS["ranges"] = 0

    @SETTINGS
    @given(text=st.one_of(st.text(alphabet="0123456789.:-eEnaif ", max_size=14), st.text(max_size=10)))
    def feed(text):
        COUNTS["ranges"] += 1
        for fn in (parse_range, _angles):
            try:
                v = fn(text)
            except InputError as exc:
                _clear(exc)
                continue
            vals = np.atleast_1d(np.asarray(v, float))
            assert np.all(np.isfinite(vals)) and vals.size <= 100_000

    feed()
    _report("ranges")


if __name__ == "__main__":  # pragma: no cover
    pytest.main([__file__, "-s", "-q"])
