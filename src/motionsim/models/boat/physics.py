"""Boat heave, roll (and pitch) in waves: part 4's hull of "bottles", the compiled physics.

Description
    A hull is cut into vertical "bottles" (part 4, figure 3).  Each bottle ``i``
    sits at ``x_i`` across the hull (and ``yl_i`` along it, for a 3-D grid
    hull) from the centre of gravity, reaches ``draft_i`` below the
    equilibrium waterline and has a buoyancy factor ``k_i = area_i * rho * g``
    (newtons per metre of immersion).  Its immersion is the water surface at
    the bottle minus the bottle's height::

        d_i = ((draft_i - z) - sin(r) x_i) - sin(p) yl_i + w(t, x_i, yl_i)

    and it pushes up with ``k_i * max(d_i, 0)``: a bottle out of the water
    gives no force (never a negative one).  Forces are summed for heave,
    moments ``x_i F_i`` for roll (``yl_i F_i`` for pitch), and divided by the
    mass and the moments of inertia.  A half-section is mirrored (right bottle
    at +x, left at -x, in the listing's order).  Roll from lateral sections;
    pitch from longitudinal ones is the same model with other data (the angle
    is then the pitch angle).  A grid of columns gives heave, roll and pitch
    together.

    The water surface is a sum of sine components kept in ``tab``::

        w = sum_c a_c sin(two_pi (t / T_c + (x cos b + yl sin b) / L_c) + phase_c)

    one component for the seed's regular wave, many for an irregular sea
    (Pierson-Moskowitz or JONSWAP, seeded), so the physics stays one scalar
    ``deriv``.

    The classic configuration (``classic_params()``, listing 4) is the same
    function with the listing's numbers and quirks as flags: ``two_pi =
    6.28318``, bottle area 0.01 m^2 and "density" 1.03, mass ``sum 2 k/g y``
    and the moment of inertia summed as line 218 prints it, ``I = sum 2 m x``
    (``inertia_rule="listing"``: dimensionally wrong, but it produced the
    published table).  The physical rule is ``sum m x^2`` (or ``m k^2`` with a
    given radius of gyration).
State
    z (m, heave of the CG, up), roll r (rad, counter-clockwise: the right side
    +x rises), pitch p (rad, the +yl end rises); their speeds.
Parameters
    See :class:`BoatParams`: hull (preset or CSV), water density, mass and
    radius of gyration (default: from the displaced water), wave (regular:
    height, length, period, depth; sea-state table; spectrum), damping.
Forces
    Gravity ``-m g``; buoyancy ``k_i max(d_i, 0)`` per bottle (its moment about the CG less
    ``-F BG sin(angle)`` when the CG sits ``BG = KG - KB`` above the centre of buoyancy); heave damping
    ``-c_z dz/dt``; roll damping ``-c_r1 dr/dt - c_r2 dr/dt |dr/dt|``; pitch
    damping ``-c_p dp/dt`` (linear coefficients from the damping ratios given:
    ``c = 2 zeta sqrt(K J)`` with the hydrostatic stiffness K).
Events
    ``bottle_out``: the first bottle leaves the water (lowest immersion falls
    through 0); ``hull_out``: the whole hull leaves the water (largest
    immersion falls through 0: the boat "leaps").
Source article
    Stephen P. Smith, "Simulation of Motion", part 4, BYTE 1978: listing 4
    (ship motion simulation), figure 3 (hull half-section), table 1 (waves).
"""

from __future__ import annotations

import math

from ...core.jit import njit
from ...core.vmath import sin4

# ---- parameter array indices -------------------------------------------------
NB, NW, MASS, INERTIA_R, INERTIA_P, GRAV, TWO_PI = 0, 1, 2, 3, 4, 5, 6
C_HEAVE, C_ROLL1, C_ROLL2, C_PITCH, PITCH_ON, COS_HEAD, SIN_HEAD = 7, 8, 9, 10, 11, 12, 13
BG = 14     # height of the CG above the centre of buoyancy (m): the weight's lever when heeled
# hydrodynamics (Cummins): on, infinite-frequency added mass (heave kg, roll kg m^2), the memory systems'
# time scales w0 and companion-form coefficients q (denominator) and c (numerator), N_RAD states each
HYD_ON, AINF_H, AINF_R, W0_H, W0_R = 15, 16, 17, 18, 19
N_RAD = 6
Q_H, C_H, Q_R, C_R = 20, 26, 32, 38
N_P = 44
#: the state: z, roll, pitch, their speeds, then the heave and the roll memory states
S_MEM_H, S_MEM_R = 6, 6 + N_RAD

# ---- table columns: bottles first (rows 0..NB-1), then wave components --------
# bottle rows:  X (lateral, m), YL (longitudinal, m), DRAFT (m), KB (N/m), unused
# wave rows:    AMP (m), PER (s), LEN (m), PHASE (rad), unused, then the wave force the hydrodynamics add
#               to the bottles' per metre of amplitude, heave (N) and roll (N m), in phase with the surface
#               at the CG (sin) and a quarter period ahead (cos)
X, YL, DRAFT, KB = 0, 1, 2, 3
AMP, PER, LEN, PHASE = 0, 1, 2, 3
DH_S, DH_C, DR_S, DR_C = 5, 6, 7, 8
N_TAB_COLS = 9

TWO_PI_TRUE = 2.0 * math.pi
TWO_PI_LISTING = 6.28318


@njit(cache=True)
def wave_phase(t, x, yl, p, tab, c):
    """Phase (rad) of wave component c at (x, yl) and time t."""
    s = (x * p[COS_HEAD] + yl * p[SIN_HEAD]) / tab[c, LEN]
    return p[TWO_PI] * (t / tab[c, PER] + s) + tab[c, PHASE]


@njit(cache=True)
def surface(t, x, yl, p, tab):
    """Water surface height (m) at (x, yl) and time t: the sum of the wave components."""
    nb = int(p[NB])
    w = 0.0
    for c in range(nb, nb + int(p[NW])):
        w += tab[c, AMP] * math.sin(wave_phase(t, x, yl, p, tab, c))
    return w


@njit(cache=True)
def surface4(t, i, p, tab):
    """:func:`surface` at bottles i, i+1, i+2, i+3 at once (each component's four sines in one
    vector call, ``core.vmath.sin4``); a lane past the last bottle repeats the last bottle."""
    nb = int(p[NB])
    i1 = min(i + 1, nb - 1)
    i2 = min(i + 2, nb - 1)
    i3 = min(i + 3, nb - 1)
    w0 = 0.0
    w1 = 0.0
    w2 = 0.0
    w3 = 0.0
    for c in range(nb, nb + int(p[NW])):
        s0, s1, s2, s3 = sin4(wave_phase(t, tab[i, X], tab[i, YL], p, tab, c),
                              wave_phase(t, tab[i1, X], tab[i1, YL], p, tab, c),
                              wave_phase(t, tab[i2, X], tab[i2, YL], p, tab, c),
                              wave_phase(t, tab[i3, X], tab[i3, YL], p, tab, c))
        a = tab[c, AMP]
        w0 += a * s0
        w1 += a * s1
        w2 += a * s2
        w3 += a * s3
    return w0, w1, w2, w3


@njit(cache=True)
def immersion_in(z, r, pa, x, yl, draft, w):
    """Length of a bottle below a water surface at height w (negative: above it)."""
    return (((draft - z) - math.sin(r) * x) - math.sin(pa) * yl) + w


@njit(cache=True)
def immersion(t, z, r, pa, x, yl, draft, p, tab):
    """Length of a bottle below the water surface (negative: above it)."""
    return immersion_in(z, r, pa, x, yl, draft, surface(t, x, yl, p, tab))


@njit(cache=True)
def bottle_height(z, r, x):
    """Height of a point x from the CG (right +, left -) for heave z and roll r (the seed's worked example)."""
    return z + math.sin(r) * x


@njit(cache=True)
def forces(t, y, p, tab):
    """(F, roll moment, pitch moment, lowest immersion, largest immersion, bottles out).

    The bottles are taken four at a time (their water surface in one call, :func:`surface4`) and
    summed one by one, in order.
    """
    z = y[0]
    r = y[1]
    pa = y[2]
    f = 0.0
    gr = 0.0
    gp = 0.0
    dmin = 1e300
    dmax = -1e300
    nout = 0.0
    nb = int(p[NB])
    for i0 in range(0, nb, 4):
        w = surface4(t, i0, p, tab)
        for k in range(min(4, nb - i0)):
            i = i0 + k
            d = immersion_in(z, r, pa, tab[i, X], tab[i, YL], tab[i, DRAFT], w[k])
            if d < dmin:
                dmin = d
            if d > dmax:
                dmax = d
            if d > 0.0:
                fi = tab[i, KB] * d
            else:
                fi = 0.0
                nout += 1.0
            f = f + fi
            gr = gr + tab[i, X] * fi
            gp = gp + tab[i, YL] * fi
    return f, gr, gp, dmin, dmax, nout


@njit(cache=True)
def deriv(t, y, p, tab, a):
    _accel(t, y, p, tab, forces(t, y, p, tab), a)


@njit(cache=True)
def wave_force(t, p, tab):
    """The wave force (heave N, roll N m) the hydrodynamics add to the bottles': excitation with the
    pressure's decay with depth and the diffraction, less what the bottles feel of the same wave."""
    nb = int(p[NB])
    fh = 0.0
    fr = 0.0
    for c in range(nb, nb + int(p[NW])):
        th = wave_phase(t, 0.0, 0.0, p, tab, c)
        s = math.sin(th)
        co = math.cos(th)
        fh += tab[c, AMP] * (tab[c, DH_S] * s + tab[c, DH_C] * co)
        fr += tab[c, AMP] * (tab[c, DR_S] * s + tab[c, DR_C] * co)
    return fh, fr


@njit(cache=True)
def memory(y, p, s0, w0, qi, ci, u, a):
    """One memory system: returns its force c . x (times w0) and puts dx/dt in a (companion form)."""
    mu = 0.0
    back = 0.0
    for k in range(N_RAD):
        mu += p[ci + k] * y[s0 + k]
        back += p[qi + k] * y[s0 + k]
    for k in range(N_RAD - 1):
        a[s0 - 3 + k] = w0 * y[s0 + k + 1]
    a[s0 - 3 + N_RAD - 1] = u - w0 * back
    return w0 * mu


@njit(cache=True)
def _accel(t, y, p, tab, fs, a):
    f, gr, gp, _, _, _ = fs
    w = y[3]
    q = y[4]
    qp = y[5]
    if p[BG] != 0.0:
        # the bottles push up at their own x; heeled, the CG sits BG above the centre of buoyancy and
        # the bottles (BG below it) swing BG sin(angle) to the high side: GM = BM - BG
        gr = gr + f * p[BG] * math.sin(y[1])
        gp = gp + f * p[BG] * math.sin(y[2])
    if p[HYD_ON] > 0.0:
        # Cummins: (m + A_inf) z'' = bottles - weight - memory + wave force (the same for roll)
        fh, fr = wave_force(t, p, tab)
        mh = memory(y, p, S_MEM_H, p[W0_H], Q_H, C_H, w, a)
        mr = memory(y, p, S_MEM_R, p[W0_R], Q_R, C_R, q, a)
        a[0] = ((f - p[C_HEAVE] * w) - mh + fh - p[MASS] * p[GRAV]) / (p[MASS] + p[AINF_H])
        a[1] = (((gr - p[C_ROLL1] * q) - p[C_ROLL2] * q * abs(q)) - mr + fr) / (p[INERTIA_R] + p[AINF_R])
    else:
        a[0] = (f - p[C_HEAVE] * w) / p[MASS] - p[GRAV]
        a[1] = ((gr - p[C_ROLL1] * q) - p[C_ROLL2] * q * abs(q)) / p[INERTIA_R]
        for k in range(2 * N_RAD):
            a[3 + k] = 0.0
    if p[PITCH_ON] > 0.0:
        a[2] = (gp - p[C_PITCH] * qp) / p[INERTIA_P]
    else:
        a[2] = 0.0


@njit(cache=True)
def events(t, y, p, tab, g):
    _, _, _, dmin, dmax, _ = forces(t, y, p, tab)
    g[0] = dmin
    g[1] = dmax


@njit(cache=True)
def outputs(t, y, p, tab, o):
    fs = forces(t, y, p, tab)
    _outputs_of(t, y, p, tab, fs, o, heave_accel(t, y, p, tab, fs[0]))


@njit(cache=True)
def heave_accel(t, y, p, tab, f):
    """The CG's vertical acceleration (what deriv puts in a[0]) from the bottles' force f."""
    if p[HYD_ON] > 0.0:
        mh = 0.0
        for k in range(N_RAD):
            mh += p[C_H + k] * y[S_MEM_H + k]
        fh, _ = wave_force(t, p, tab)
        return ((f - p[C_HEAVE] * y[3]) - p[W0_H] * mh + fh - p[MASS] * p[GRAV]) / (p[MASS] + p[AINF_H])
    return (f - p[C_HEAVE] * y[3]) / p[MASS] - p[GRAV]


@njit(cache=True)
def deriv_outputs(t, y, p, tab, a, o):
    """deriv and outputs at one state from one evaluation of forces() (the compiled driver takes
    the outputs at each step's end with the step's last derivative)."""
    fs = forces(t, y, p, tab)
    _accel(t, y, p, tab, fs, a)
    _outputs_of(t, y, p, tab, fs, o, a[0])


@njit(cache=True)
def _outputs_of(t, y, p, tab, fs, o, accel_z):
    f, gr, gp, dmin, dmax, nout = fs
    o[0] = y[1] * 180.0 / math.pi
    o[1] = y[2] * 180.0 / math.pi
    o[2] = surface(t, 0.0, 0.0, p, tab)
    o[3] = accel_z
    o[4] = nout
