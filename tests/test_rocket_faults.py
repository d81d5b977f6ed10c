"""Faults found comparing with OpenRocket: a rocket on the pad cannot land; negative numbers in
exponent form are values of every program's flags; dopri5's smallest step does not grow with t_end."""

import argparse
import dataclasses

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from motionsim import programs
from motionsim.cli.main import build_parser
from motionsim.cli.params_cli import field_kind
from motionsim.models import rocket as R

A8_DIP = "f3a785e1523935caf239c7366cf81fee"  # Estes A8, the database's default curve: 1.08 N at 16 ms, then 0.29 N


def reference(prm, t_after=0.5):
    """Apogee and landing of a tight-tolerance DOP853 solution (scipy) of the model's own compiled
    deriv, with events counted only after t_after (the rocket has flown by then)."""
    pk = R.MODEL.pack(prm)
    kern = R.MODEL.kernels()

    def f(t, y):
        dy = np.empty(y.size)
        kern.deriv_at(t, y, pk.p, pk.tab, dy)
        return dy

    def apogee(t, y):
        return y[R.IVZ] if t > t_after else 1.0
    apogee.direction = -1

    def landing(t, y):
        return y[R.IZ] if t > t_after else 1.0
    landing.direction = -1
    landing.terminal = True
    sol = solve_ivp(f, (0.0, 60.0), pk.y0, method="DOP853", rtol=1e-11, atol=1e-11, events=(apogee, landing),
                    max_step=0.01)
    assert sol.status == 1
    return sol.y_events[0][0][R.IZ], sol.t_events[1][0]


def test_the_a8_curve_dips_below_the_weight_after_its_spike():
    m = R.resolve_motor("Estes A8")
    assert m.digest == A8_DIP
    assert m.thrust_at(0.016) == 1.08 and m.thrust_at(0.036) == 0.293 and m.thrust_at(0.05) == 0.259
    weight = (0.06 + m.total_kg) * 9.80665   # 0.725 N: above the dip, below the spike
    assert m.thrust_at(0.05) < weight < m.thrust_at(0.016)


@pytest.mark.parametrize("method", ["seed-pc2", "rk4", "dopri5"])
def test_a_rocket_whose_thrust_dips_below_its_weight_leaves_the_pad(method):
    """It hops on the spike and settles back; it did "land" at 0.05 s with apogee 0."""
    prm = R.RocketParams(motor="Estes A8", dry_mass_kg=0.06, diameter_m=0.025, cd=0.5)
    res = R.run(prm, method=method)
    names = [e.name for e in res.events]
    assert names[:2] == ["rod_clear", "burnout"] and names[-1] == "landing"
    assert res.event("rod_clear").t == pytest.approx(0.303, abs=0.002)
    apogee, t_land = reference(prm)
    assert apogee == pytest.approx(34.7, abs=0.1)
    assert res.summary["apogee_m"] == pytest.approx(apogee, rel=1e-5 if method == "dopri5" else 0.01)  # dt 0.01 s
    assert res.summary["flight_time_s"] == pytest.approx(t_land, rel=0.02)


def test_a_rocket_that_never_flies_ends_on_the_pad_at_burnout():
    prm = R.RocketParams(motor="Estes A8", dry_mass_kg=2.0)    # 19.8 N: the 9.6 N peak never lifts it
    res = R.run(prm)
    assert res.summary["flight_time_s"] == pytest.approx(0.534, abs=0.01) and res.summary["apogee_m"] == 0.0
    assert any("stays on the pad" in w for w in res.meta["warnings"])


def _negative_flags():
    """(command, flag, field) of every generated number flag whose field takes a negative value."""
    for name in programs.REGISTRY:
        prog = programs.get(name)
        if name == "reference" or prog.variant_of:
            continue
        top = build_parser(only=name)
        sub = next(a for a in top._actions if isinstance(a, argparse._SubParsersAction))
        for a in sub.choices[name]._actions:
            f = getattr(a, "param_field", None)
            fields = {x.name: x for x in dataclasses.fields(prog.params)}
            if f in fields and field_kind(fields[f]) is float and (fields[f].metadata.get("lo") is None
                                                                   or fields[f].metadata["lo"] < 0):
                yield name, a.option_strings[0], fields[f]


NEGATIVE = list(_negative_flags())


def test_every_program_has_a_flag_of_a_negative_number():
    assert {n for n, _, _ in NEGATIVE} >= {"rocket", "boat", "jump", "lander"}


@pytest.mark.parametrize("command,flag,field", NEGATIVE, ids=[f"{c}{fl}" for c, fl, _ in NEGATIVE])
def test_negative_numbers_in_exponent_form_parse_as_values(command, flag, field):
    lo = field.metadata.get("lo")
    v = max(-0.5, lo / 2) if lo is not None else -0.5
    top = build_parser(only=command)
    for text in (f"{v:e}", f"{v:E}", f"{v:g}", f"{v}"):   # -5.000000e-01, -5.000000E-01, -0.5
        args = top.parse_args([command, flag, text])
        assert float(getattr(args, field.name)) == pytest.approx(v), (flag, text)  # (the rocket's --wind: a text)


def test_jump_wind_in_exponent_form_runs_as_the_plain_form(run_cli):
    rc, out, err = run_cli("jump", "--wind", "-1e1", "--json")
    rc2, out2, err2 = run_cli("jump", "--wind", "-10", "--json")
    assert rc == rc2 == 0, err + err2
    assert out == out2


ROD_KINK = dict(motor="Estes_C6", dry_mass_kg=0.02, wind_mps=5.0, angle_deg=85.0, rod_length_m=3.0, cd=0.5,
                diameter_m=0.025)


@pytest.mark.parametrize("t_end", [600.0, 36000.0])
def test_dopri5_steps_through_rod_clearance_whatever_the_time_span(t_end):
    """At rod clearance the pitch acceleration jumps (0 on the rod, about 10^3 rad/s^2 off it): the step that
    meets it must shrink to ~1e-15 s; the smallest step was 1e-14 of the span (6e-12 s for 600 s)."""
    prm = R.RocketParams(**ROD_KINK, t_end_s=t_end)
    res = R.run(prm, method="dopri5")
    short = R.run(R.RocketParams(**ROD_KINK, t_end_s=60.0), method="dopri5")
    assert res.summary == short.summary
    apogee, _ = reference(prm)
    assert res.summary["apogee_m"] == pytest.approx(apogee, rel=1e-6)
