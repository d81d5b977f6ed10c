"""motionsim classic lander: listing 1 as published (issue 3's classic-lander line)."""

import math

import numpy as np
import pytest

from motionsim.cli.classic import basic_number


@pytest.fixture(autouse=True)
def _home(tmp_path, monkeypatch):
    monkeypatch.setenv("MOTIONSIM_HOME", str(tmp_path / "home"))


def listing1(seed, inputs, S=1.3, abs_b=True, abs_x=True):
    """Independent reference: listing 1 transcribed line by line (double precision), with the
    same four RND(1.) draws (numpy default_rng(seed)) and USR(1), USR(2) from ``inputs``."""
    r = np.random.default_rng(seed).random((1, 4))[0]
    out = []
    D, K, G = 0.01, 1.0, 1.62
    M = 1024. + 1024. * r[0]
    out.append(f"LEM MASS =\t{basic_number(M)}")
    F = G * M * (4. + 4. * r[1])
    out.append(f"MAX THRUST =\t{basic_number(F)}")
    A = 1.333 * F / M - G
    V = F / M * 64. * r[2]
    U = 0.
    Y = V ** 2. / (2. * A) * (1. + r[3])
    X = V
    P = M / 2.
    I = (2. * Y + V ** 2. / G) / (1. + A / G)
    I = P / (math.sqrt(I / A) * F * S)
    out.append("ALTITUDE, SPEED, FUEL, RANGE")
    n = 0
    ii = 0
    a_pct = b_pct = 0.0
    line = 260
    while True:
        if line == 260:
            out.append("\t".join(basic_number(v) for v in (Y, V, M - P, X)))
            T = 0.
            line = 360 if M == P else 290
        if line == 290:
            t = n * D
            while ii < len(inputs) and inputs[ii][0] <= t + 1e-9:
                a_pct, b_pct = inputs[ii][1], inputs[ii][2]
                ii += 1
            A = a_pct * F / 100.
            B = b_pct * F / 100.
            M = M - (A + (abs(B) if abs_b else B)) * I * D
            if not M > P:
                out.append("FUEL EXHAUSTED")
                A = 0.
                B = 0.
                M = P
        V = V + D * (G - A / M)
        U = U + D * B / M
        Y = Y - V * D
        X = X - U * D
        n += 1
        if Y < 4.:
            break
        T = T + D
        line = 260 if T > K else 290
    out.append("MODULE HAS LANDED")
    out.append(f"SPEED =\t{basic_number(V)}")
    out.append(f"RANGE =\t{basic_number(X)}")
    if V < 3.:
        out.append("CONGRATULATIONS, GOOD LANDING" if (abs(X) if abs_x else X) < 128. else "ITS A LONG WALK TO BASE")
    else:
        out.append("BETTER LUCK NEXT TIME")
    return out


def test_seed_1_autopilot_fast(run_cli):
    """Must show: `motionsim classic lander --seed 1 --autopilot --fast` finishes with MODULE HAS LANDED and a verdict."""
    rc, out, err = run_cli("classic", "lander", "--seed", "1", "--autopilot", "--fast")
    assert rc == 0, err
    lines = out.splitlines()
    print("\n".join(lines[:4] + ["..."] + lines[-5:]))
    assert lines[0].startswith("LEM MASS =") and lines[1].startswith("MAX THRUST =")
    assert lines[2] == "ALTITUDE, SPEED, FUEL, RANGE"
    assert lines[-4] == "MODULE HAS LANDED"
    assert lines[-3].startswith("SPEED =") and lines[-2].startswith("RANGE =")
    assert lines[-1] == "CONGRATULATIONS, GOOD LANDING"
    assert float(lines[-3].split("\t")[1]) < 3.0


def _write(tmp_path, name, rows):
    f = tmp_path / name
    f.write_text("time,vertical,horizontal\n" + "".join(f"{t},{v},{h}\n" for t, v, h in rows))
    return f


def test_inputs_replay_identical_and_match_the_listing(run_cli, tmp_path):
    """Must show: --inputs replays the same flight twice to identical output; and it is listing 1's output."""
    rows = [(0, 0, 0), (10.0, 100, 20), (16.0, 60, -30), (22.0, 100, 0), (30.0, 30, 0)]
    f = _write(tmp_path, "in.csv", rows)
    rc1, out1, err1 = run_cli("classic", "lander", "--seed", "14", "--inputs", str(f), "--fast")
    rc2, out2, err2 = run_cli("classic", "lander", "--seed", "14", "--inputs", str(f), "--fast")
    assert rc1 == rc2 == 0
    assert out1 == out2
    ref = listing1(14, rows)
    got = out1.splitlines()
    assert len(got) == len(ref) > 40
    for g, r in zip(got, ref):
        if g == r:
            continue
        # the model computes thrust as (percent/100)*F, the listing USR*F/100: last-digit rounding only
        gn, rn = g.split("\t"), r.split("\t")
        assert len(gn) == len(rn)
        for a, b in zip(gn, rn):
            if a != b:
                assert float(a.replace("E", "e")) == pytest.approx(float(b.replace("E", "e")), rel=1e-9, abs=1e-9)


def test_fuel_exhausted_every_step_and_the_print_interval(run_cli, tmp_path):
    """After the fuel is gone, FUEL EXHAUSTED at every step that reads the stick (not the one after a print)."""
    f = _write(tmp_path, "burn.csv", [(0, 100, 0)])
    rc, out, err = run_cli("classic", "lander", "--seed", "3", "--inputs", str(f), "--fast")
    lines = out.splitlines()
    assert lines == listing1(3, [(0, 100, 0)])
    body = lines[3:-4]
    first = body.index("FUEL EXHAUSTED")
    after = body[first:]
    rows = [i for i, ln in enumerate(after) if ln != "FUEL EXHAUSTED"]
    # between two rows (100 steps) there are 99 messages: the step right after a print skips line 290
    assert rows and all(b - a == 100 for a, b in zip(rows, rows[1:]))
    rc, out, err = run_cli("classic", "lander", "--seed", "3", "--inputs", str(f), "--fast", "--format", "csv")
    t = [float(x.split(",")[0]) for x in out.splitlines()[3:] if x and x.split(",")[-1] == ""]
    assert np.allclose(np.diff(t), 1.0)  # one row per simulated second


def test_the_two_fixes_are_flags(run_cli, tmp_path):
    rc, out, err = run_cli("classic", "lander", "--help")
    assert "|B|" in out and "|X|<128" in out and "--as-printed-fuel" in out and "--as-printed-range" in out
    rows = [(0, 0, 0), (2.0, 50, -100), (6.0, 100, 0)]
    f = _write(tmp_path, "neg.csv", rows)
    rc, out, err = run_cli("classic", "lander", "--seed", "5", "--inputs", str(f), "--fast", "--as-printed-fuel")
    assert out.splitlines() == listing1(5, rows, abs_b=False)
    rc, out2, err = run_cli("classic", "lander", "--seed", "5", "--inputs", str(f), "--fast")
    assert out2 != out   # |B| burns fuel: a different flight


def test_csv_format_full_precision(run_cli):
    rc, out, err = run_cli("classic", "lander", "--seed", "1", "--autopilot", "--fast", "--format", "csv")
    lines = out.splitlines()
    assert lines[2] == "t,altitude,speed,fuel,range,event"
    first = lines[3].split(",")
    assert float(first[1]) == pytest.approx(float(listing1(1, [])[3].split("\t")[0]), rel=1e-11)
    assert "MODULE HAS LANDED: CONGRATULATIONS, GOOD LANDING" in lines[-1]


def test_bad_inputs_file_one_line(run_cli, tmp_path):
    f = tmp_path / "bad.csv"
    f.write_text("0,0,0\n1,150,0\n")
    rc, out, err = run_cli("classic", "lander", "--seed", "1", "--inputs", str(f), "--fast")
    assert rc == 2 and "bad.csv:2" in err and "Traceback" not in err
