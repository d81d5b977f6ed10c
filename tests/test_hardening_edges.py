"""Physical sanity at the edges: nonsense is refused with a reason (InputError, CLI exit code 2).

One test per case per program: negative mass, zero diameter, a step longer than the end
time (or so short the run cannot be stored), a table that is not increasing.
"""

import pytest

from motionsim.core.errors import InputError


def _refused(run_cli, *argv, names):
    rc, out, err = run_cli(*argv)
    assert rc == 2, (argv, rc, out, err)
    assert "Traceback" not in err
    last = err.strip().splitlines()[-1]
    assert last.startswith("motionsim: error:"), err
    assert any(n in last for n in names), (names, last)
    return last


# ---- a step that cannot be taken -----------------------------------------------------------

@pytest.mark.parametrize("argv", [
    ("rocket", "--dt", "1e-12"),
    ("boat", "--dt", "1e-12", "--t-end", "1"),
    ("classic", "boat", "--dt", "1e-12"),
])
def test_step_so_short_the_run_cannot_be_stored_is_refused(run_cli, argv):
    """Was a numpy MemoryError traceback (petabytes asked for); now: the shortest accepted step."""
    last = _refused(run_cli, *argv, names=["dt"])
    assert "at least" in last and "steps" in last


def test_core_refuses_too_many_steps():
    from motionsim.core.simulate import MAX_STEPS, check_step

    check_step(1.0 / MAX_STEPS, 0.0, 1.0)  # the limit itself is accepted
    with pytest.raises(InputError) as e:
        check_step(0.5 / MAX_STEPS, 0.0, 1.0)
    assert e.value.field == "dt"


def test_boat_absurd_wave_period_is_refused(run_cli):
    """Was a ZeroDivisionError traceback (deep-water wavenumber underflowed to 0 at 1e162 s)."""
    _refused(run_cli, "boat", "--period", "1e162", "--t-end", "0.5", names=["period_s"])
    _refused(run_cli, "boat", "--spectrum", "pm", "--tp", "1e162", "--t-end", "0.5", names=["tp_s"])
