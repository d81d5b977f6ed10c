import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from motionsim.core.errors import InputError
from motionsim.core.tables import Table, integral, lookup, slope
from motionsim.data import seed_road


def test_seed_road_interpolates_at_11():
    """Part 2: x = 11 lies halfway between (10, 0) and (12, 0.08): 0.04."""
    road = seed_road()
    assert road(11.0) == pytest.approx(0.04, abs=1e-15)
    assert road(12.5) == pytest.approx(0.08)
    assert road(50.5) == pytest.approx(0.05)


def test_wheel_speed_by_difference():
    """Part 2: the wheel from 0.08 m to 0.04 m in 0.01 s moves at -4.0 m/s."""
    wheel = Table("t_s", ("height_m",), np.array([[0.0, 0.08], [0.01, 0.04]]))
    assert slope(wheel.data, 1, 0.005) == pytest.approx(-4.0)
    assert (wheel(0.01) - wheel(0.0)) / 0.01 == pytest.approx(-4.0)


def test_bad_row_is_named(tmp_path):
    f = tmp_path / "road.csv"
    f.write_text("x_m,height_m\n0,0\n10,0\n9,0.1\n")
    with pytest.raises(InputError) as exc:
        Table.from_csv(f, "x_m", ["height_m"])
    msg = str(exc.value)
    assert "row 3" in msg and "strictly increasing" in msg and "9.0" in msg


def test_non_number_names_line(tmp_path):
    f = tmp_path / "road.csv"
    f.write_text("x_m,height_m\n0,0\n10,abc\n")
    with pytest.raises(InputError) as exc:
        Table.from_csv(f, "x_m", ["height_m"])
    assert "line 3" in str(exc.value) and "'abc'" in str(exc.value)


@pytest.mark.parametrize("bad", [math.nan, math.inf])
def test_non_finite_rejected(bad):
    with pytest.raises(InputError, match="row 2"):
        Table("x", ("y",), np.array([[0, 0], [1, bad]]))


def test_too_few_rows():
    with pytest.raises(InputError, match="at least 2 rows"):
        Table("x", ("y",), np.array([[0.0, 0.0]]))


def test_policies_past_the_ends():
    d = np.array([[0.0, 0.0], [1.0, 2.0]])
    assert Table("x", ("y",), d, policy="hold")(3.0) == 2.0
    assert Table("x", ("y",), d, policy="extrapolate")(3.0) == pytest.approx(6.0)
    with pytest.raises(InputError, match="within the table"):
        Table("x", ("y",), d, policy="error")(3.0)


def test_step_too_long_for_spacing_gives_numbers():
    road = seed_road()  # shortest interval 1 m
    msg = road.spacing_warning(rate=10.0, dt=0.2, what="m")
    assert msg is not None
    assert "2" in msg and "shortest interval is 1" in msg and "below 0.1 s" in msg
    assert road.spacing_warning(rate=10.0, dt=0.05) is None


def _reference(xs, ys, x, extrapolate):
    """The 2-point rule with the segment from numpy's searchsorted (the compiled lookup bisects)."""
    n = xs.size
    if x <= xs[0] and not extrapolate:
        return ys[0]
    if x >= xs[-1] and not extrapolate:
        return ys[-1]
    i = min(max(int(np.searchsorted(xs, x, "right")) - 1, 0), n - 2)
    return ys[i] + (ys[i + 1] - ys[i]) * (x - xs[i]) / (xs[i + 1] - xs[i])


@settings(max_examples=60, deadline=None)
@given(gaps=st.lists(st.floats(0.01, 10.0), min_size=1, max_size=40),
       values=st.lists(st.floats(-100.0, 100.0), min_size=41, max_size=41),
       fractions=st.lists(st.floats(-0.2, 1.2), min_size=1, max_size=20))
def test_compiled_lookup_and_slope_match_the_rule_at_every_row(gaps, values, fractions):
    """lookup and slope (compiled, and as Python for core.arithmetic) against the 2-point rule with
    numpy's segment: at every row (where the bisection turns), between rows and past both ends,
    the same numbers bit for bit; a NaN position gives NaN."""
    xs = np.concatenate([[0.0], np.cumsum(gaps)])
    ys = np.array(values[:xs.size])
    tab = np.column_stack([xs, ys, -ys])
    span = xs[-1] - xs[0]
    points = list(xs) + [xs[0] + f * span for f in fractions]
    for x in points:
        for extrapolate in (False, True):
            want = _reference(xs, ys, x, extrapolate)
            assert lookup(tab, 1, x, extrapolate) == want
            assert lookup.py_func(tab, 1, x, extrapolate) == want
            assert lookup(tab, 2, x, extrapolate) == _reference(xs, -ys, x, extrapolate)
        i = int(np.searchsorted(xs, x, "right")) - 1
        want = 0.0 if not 0 <= i < xs.size - 1 else (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i])
        assert slope(tab, 1, x) == want
        assert slope.py_func(tab, 1, x) == want
    assert math.isnan(lookup(tab, 1, math.nan, False)) and math.isnan(lookup(tab, 1, math.nan, True))


@settings(max_examples=40, deadline=None)
@given(gaps=st.lists(st.floats(0.01, 10.0), min_size=1, max_size=30),
       values=st.lists(st.floats(0.0, 100.0), min_size=31, max_size=31),
       fractions=st.lists(st.floats(-0.2, 1.2), min_size=1, max_size=20))
def test_integral_is_the_area_under_the_piecewise_linear_curve(gaps, values, fractions):
    """integral (compiled, and as Python) against the trapezoids of the curve cut at x: 0 before
    the first row, the given total past the last, the given running total at every row."""
    xs = np.concatenate([[0.0], np.cumsum(gaps)])
    ys = np.array(values[:xs.size])
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (ys[1:] + ys[:-1]) * np.diff(xs))])
    tab = np.column_stack([xs, ys, cum])
    span = xs[-1] - xs[0]
    for x in list(xs) + [xs[0] + f * span for f in fractions]:
        inside = xs[(xs > xs[0]) & (xs < x)]
        cut = np.concatenate([[xs[0]], inside, [min(max(x, xs[0]), xs[-1])]])
        want = float(np.trapezoid(np.interp(cut, xs, ys), cut))
        for fn in (integral, integral.py_func):
            assert fn(tab, 1, 2, x) == pytest.approx(want, rel=1e-12, abs=1e-9)
    assert integral(tab, 1, 2, xs[0] - 1.0) == 0.0 and integral(tab, 1, 2, xs[-1] + 1.0) == cum[-1]
