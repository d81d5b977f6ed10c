"""`motionsim classic boat`: listing 4 against its published output table.

The published table (part 4, listing 4 output, seed: "TIME(SEC)	VERTICAL POSITION")
is copied below as printed, with the two scanning errors named in SEED-NOTES.md
corrected (0.3 s vertical 0.0248... -> 0.0240789139748; 0.9 s angle -3.48... ->
-3.40279261698).

Finding (see THREE_LAST_DIGIT): in IEEE double precision the listing, run as printed
(here as a configuration of motionsim.models.boat, and equally as a plain Python
transcription), reproduces 37 of the 40 printed values to every digit; three differ by one
unit in the 12th significant digit (1.7 s angle, 1.9 s and 2.0 s vertical).  No printing
rule fixes that: at 1.9 s the double result is -0.020688736307430 (12 digits:
...074) and the table prints ...075.  The printer's machine (a Tektronix 4051) did not
compute in IEEE doubles; a reference that rounds every operation of the listing to a
47-bit significand reproduces all 40 values (test_reduced_precision_reference_...), and so
does the classic command by default: the same model and driver interpreted in that
arithmetic (motionsim.core.arithmetic, --arithmetic tek4051); --arithmetic ieee is the
compiled model in doubles.
"""

import math

import pytest

from motionsim.cli.classic import basic_number

PUBLISHED = """\
0.1	0.00147774275297	0.579343661886
0.2	0.00834856069988	2.1484430172
0.3	0.0248789139748	4.23893821533
0.4	0.0488239037315	6.19033468235
0.5	0.0789839977127	7.30318099994
0.6	0.10789765357	7.01051374777
0.7	0.127464693145	5.02510841752
0.8	0.130129340759	1.41142156817
0.9	0.110974303806	-3.48279261698
1	0.0695560412445	-8.66151908825
1.1	0.0105695497413	-13.4108553239
1.2	-0.0568528427092	-16.6916991803
1.3	-0.12088364889	-17.7238637849
1.4	-0.169478381978	-16.0583471104
1.5	-0.193013619278	-11.6821229305
1.6	-0.18645821109	-5.06270420258
1.7	-0.150554633294	2.89082493065
1.8	-0.0917208520104	10.9686349622
1.9	-0.0206887363075	17.8818895739
2	0.0503241234783	22.5634234899"""

# the two scanning errors (SEED-NOTES.md) and their corrected values
SCAN_ERRORS = {("0.3", 1): ("0.0248789139748", "0.0240789139748"), ("0.9", 2): ("-3.48279261698", "-3.40279261698")}

# values that IEEE double precision gets one unit off in the 12th significant digit
THREE_LAST_DIGIT = {("1.7", 2): "2.89082493066", ("1.9", 1): "-0.0206887363074", ("2", 1): "0.0503241234784"}


def published_rows(corrected=True):
    rows = [line.split("\t") for line in PUBLISHED.splitlines()]
    if corrected:
        for (t, col), (scan, fixed) in SCAN_ERRORS.items():
            row = next(r for r in rows if r[0] == t)
            assert row[col] == scan
            row[col] = fixed
    return rows


def ulp12(s: str) -> float:
    """One unit in the 12th significant digit of a printed number."""
    x = abs(float(s))
    return 10 ** (math.floor(math.log10(x)) - 11)


@pytest.fixture(scope="module")
def classic_rows():
    from motionsim.cli.classic_boat import rows

    return rows()


@pytest.fixture(scope="module")
def ieee_rows():
    from motionsim.cli.classic_boat import rows

    return rows(t_end=2.0, arithmetic="ieee")


def test_classic_boat_matches_the_published_table_digit_for_digit(classic_rows):
    """The 4051's arithmetic (the default): all 40 printed values, digit for digit."""
    pub = published_rows()
    assert len(pub) == 20
    for (t, z, r), row in zip(classic_rows[:20], pub):
        assert [basic_number(t), basic_number(z), basic_number(r)] == row


def test_ieee_doubles_differ_in_three_last_digits(ieee_rows):
    """The compiled model in IEEE doubles: 37 of 40 exact, three one unit off in the 12th digit."""
    pub = published_rows()
    exact = 0
    for (t, z, r), row in zip(ieee_rows[:20], pub):
        assert basic_number(t) == row[0]
        for col, value in ((1, z), (2, r)):
            ours = basic_number(value)
            if (row[0], col) in THREE_LAST_DIGIT:
                assert ours == THREE_LAST_DIGIT[(row[0], col)]
                assert abs(float(ours) - float(row[col])) <= 1.01 * ulp12(row[col])
            else:
                assert ours == row[col], (row[0], col, ours, row[col])
                exact += 1
    assert exact == 37


def test_scanning_errors_are_scanning_errors(classic_rows):
    """The scan's 0.0248... and -3.48... are not what the listing computes; the corrected readings are."""
    by_t = {basic_number(t): (basic_number(z), basic_number(r)) for t, z, r in classic_rows[:20]}
    assert by_t["0.3"][0] == "0.0240789139748" != "0.0248789139748"
    assert by_t["0.9"][1] == "-3.40279261698" != "-3.48279261698"


def test_classic_runs_to_t_10_with_100_rows(classic_rows):
    assert len(classic_rows) == 100
    assert classic_rows[-1][0] == pytest.approx(10.0, abs=1e-9)
    ts = [r[0] for r in classic_rows]
    assert all(abs(b - a - 0.1) < 1e-9 for a, b in zip(ts, ts[1:]))


def test_classic_boat_csv_and_text(run_cli):
    rc, out, err = run_cli("classic", "boat", "--format", "csv")
    assert rc == 0
    lines = out.strip().splitlines()
    assert lines[0] == "time_s,vertical_position_m,angular_position_deg"
    assert len(lines) == 101
    t, z, r = (float(v) for v in lines[1].split(","))
    assert basic_number(z) == "0.00147774275297" and basic_number(r) == "0.579343661886"
    assert float(lines[-1].split(",")[0]) == pytest.approx(10.0)
    assert "2*m*x" in err and "sum(2*m*x^2)" in err and "motionsim boat" in err
    rc, out, err = run_cli("classic", "boat")
    assert rc == 0
    lines = out.splitlines()
    assert lines[0] == "TIME(SEC)   VERTICAL POSITION(M)   ANGULAR POSITION(DEG)"
    assert lines[1] == "0.1\t0.00147774275297\t0.579343661886"
    assert "I = sum 2*m*x" in out and "sum(2*m*x^2)" in out


def test_classic_options_change_the_wave_and_step(run_cli):
    rc, out, _ = run_cli("classic", "boat", "--format", "csv", "--height", "0", "--t-end", "2")
    assert rc == 0
    rows = [list(map(float, ln.split(","))) for ln in out.strip().splitlines()[1:]]
    assert len(rows) == 20
    # calm water: the listing's boat sits at equilibrium (to round-off)
    assert max(abs(r[1]) for r in rows) < 1e-12 and max(abs(r[2]) for r in rows) < 1e-9
    # K is never reset: with D = 0.05 the listing prints every step from K1 = 2 on
    rc, out, _ = run_cli("classic", "boat", "--format", "csv", "--dt", "0.05", "--t-end", "1")
    ts = [float(ln.split(",")[0]) for ln in out.strip().splitlines()[1:]]
    assert ts[0] == pytest.approx(0.1) and ts[1] == pytest.approx(0.15) and len(ts) == 19
    rc, out, err = run_cli("classic", "boat", "--period", "-1")
    assert rc == 2 and "--period" in err
    # the interpreted 4051 arithmetic is bounded; ieee runs any step
    rc, out, err = run_cli("classic", "boat", "--dt", "0.001")
    assert rc == 2 and "--dt" in err and "--arithmetic ieee" in err
    rc, out, _ = run_cli("classic", "boat", "--format", "csv", "--dt", "0.001", "--t-end", "6", "--arithmetic", "ieee")
    assert rc == 0 and len(out.strip().splitlines()) == 1 + 6000 - 99
    rc, out, err = run_cli("classic", "boat", "--arithmetic", "ibm360")
    assert rc == 2 and "--arithmetic" in err


def test_classic_is_the_modern_model_with_flags():
    """Same deriv: only the configuration (inertia rule, 2 pi, area, density) differs."""
    from motionsim.models import boat

    classic = boat.classic_params()
    _, ci = boat.pack_info(classic)
    _, mi = boat.pack_info(classic.replace(inertia_rule="physical"))
    # listing: I = sum 2 m x; physical: sum 2 m x^2 (m = 0.0103 * draft per bottle)
    xs = [0.05 + 0.1 * j for j in range(10)]
    ys = [0.5, 0.49, 0.47, 0.45, 0.42, 0.39, 0.36, 0.31, 0.27, 0.22]
    m1 = [0.01 * 1.03 * y for y in ys]
    assert ci.inertia_r == pytest.approx(sum(2 * m * x for m, x in zip(m1, xs)), rel=1e-12)
    assert mi.inertia_r == pytest.approx(sum(2 * m * x * x for m, x in zip(m1, xs)), rel=1e-12)
    assert ci.mass == pytest.approx(2 * sum(m1), rel=1e-12)
    assert any("2 m x" in n for n in ci.notes)


def _listing_reference(bits):
    """Listing 4 transcribed line by line, every operation rounded to a ``bits``-bit significand."""
    def r(x):
        if x == 0:
            return 0.0
        m, e = math.frexp(x)
        return math.ldexp(round(m * 2 ** bits) / 2 ** bits, e)

    X = [0.05, 0.15, 0.25, 0.35, 0.45, 0.55, 0.65, 0.75, 0.85, 0.95]
    Y = [0.5, 0.49, 0.47, 0.45, 0.42, 0.39, 0.36, 0.31, 0.27, 0.22]
    X, Y = [r(x) for x in X], [r(y) for y in Y]
    B = r(r(0.01 * 1.03) * 9.8)
    M = I = 0.0
    for j in range(10):
        M1 = r(r(B / 9.8) * Y[j])
        M = r(M + r(M1 * 2))
        I = r(I + r(r(M1 * X[j]) * 2))
    H, L, P, D = 0.2, 5.0, 2.0, r(0.1)
    sin = lambda v: r(math.sin(v))

    def forces(T, Z, R):
        F = G = 0.0
        for j in range(10):
            W = r(r(H / 2) * sin(r(6.28318 * r(r(T / P) + r(X[j] / L)))))
            W1 = max(r(r(r(Y[j] - Z) - r(sin(R) * X[j])) + W), 0.0)
            F1 = r(B * W1)
            G1 = r(X[j] * F1)
            W = r(r(H / 2) * sin(r(6.28318 * r(r(T / P) - r(X[j] / L)))))
            W1 = max(r(r(r(Y[j] - Z) + r(sin(R) * X[j])) + W), 0.0)
            F2 = r(B * W1)
            G2 = r(-X[j] * F2)
            F = r(r(F + F1) + F2)
            G = r(r(G + G1) + G2)
        return F, G

    Z = Z1 = U1 = R = R1 = Q1 = T = 0.0
    out = []
    for _ in range(20):
        F, G = forces(T, Z, R)
        A1 = r(r(F / M) - 9.8)
        Z = r(Z1 + r(D * U1))
        C1 = r(G / I)
        R = r(R1 + r(D * Q1))
        T = r(T + D)
        F, G = forces(T, Z, R)
        A = r(r(F / M) - 9.8)
        U = r(U1 + r(r(D / 2) * r(A + A1)))
        Z = r(Z1 + r(r(D / 2) * r(U + U1)))
        C = r(G / I)
        Q = r(Q1 + r(r(D / 2) * r(C + C1)))
        R = r(R1 + r(r(D / 2) * r(Q + Q1)))
        U1, Z1, Q1, R1 = U, Z, Q, R
        out.append((basic_number(Z), basic_number(r(R * 57.296))))
    return out


def test_reduced_precision_reference_reproduces_all_forty_values():
    """Why three digits differ: the listing's arithmetic at a 47-bit significand prints all 40 as published,
    while in IEEE doubles (53 bits) the same transcription gives the same three last-digit differences as the model."""
    pub = published_rows()
    at47 = _listing_reference(47)
    assert [list(v) for v in at47] == [row[1:] for row in pub]
    at53 = _listing_reference(53)
    diff = {(pub[k][0], c + 1) for k in range(20) for c in range(2) if at53[k][c] != pub[k][c + 1]}
    assert diff == set(THREE_LAST_DIGIT)


def test_classic_boat_with_a_wave_too_long_for_the_machine_is_refused(run_cli):
    """The CLI fuzzer's case: a wave length of 1.8e308 m rounds to infinity in 47 bits (it raised
    OverflowError, a traceback); no sea has such a wave, so the length is refused in one line (the
    longest accepted wave still runs)."""
    rc, out, err = run_cli("classic", "boat", "--length", "1.7976931348623095e+308", "--t-end", "0.3")
    assert rc == 2 and "Traceback" not in err and err.strip().startswith("motionsim: error:") and "length" in err
    rc, out, err = run_cli("classic", "boat", "--length", "1e5", "--t-end", "0.3")
    assert rc == 0 and "Traceback" not in err
    assert len([ln for ln in out.splitlines() if ln[:1].isdigit()]) == 3
