"""Ride evaluation for the suspension models: statics, modes, step checks, ISO 2631-1 weighting, figures.

Nothing here repeats the physics: the static equilibrium and the modes
(natural frequencies and damping ratios) come from the models' compiled
``deriv`` (Newton iteration and a finite-difference Jacobian), and the ride
figures from the simulated trajectory.  This module imports no model: it asks
each model (a :class:`~.common.CarModel`) for what it needs (the indices of the
speed and start position in ``p``, its modes' names, its wheels), and each model
module registers its ``MODEL`` here for :func:`model_for`.

ISO 2631-1:1997 Annex A gives the Wk weighting (vertical, seated) as a cascade
of analog filters: band limits (high pass f1 = 0.4 Hz, low pass f2 = 100 Hz,
Q = 1/sqrt 2), acceleration-velocity transition (f3 = f4 = 12.5 Hz, Q4 = 0.63)
and upward step (f5 = 2.37 Hz, Q5 = 0.91, f6 = 3.35 Hz, Q6 = 0.91). The
weighted acceleration is computed by applying that transfer function in the
frequency domain (FFT of the zero-padded record); its comfort bands are
Annex C's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...core.errors import InputError
from ...core.firstrun import eval_kernels

# ---------------------------------------------------------------------------
# statics and modes from the compiled deriv
# ---------------------------------------------------------------------------

def _static_p(model, pk, x):
    """The parameters of the car standing still at road position x (each model names its indices)."""
    q = pk.p.copy()
    q[model.speed_index] = 0.0
    q[model.start_index] = x
    return q


def equilibrium(model, pk, x, guess, n_free=None, iters=30):
    """Static equilibrium at road position x: positions where every acceleration is zero (Newton)."""
    kern = eval_kernels(model)  # (interpreted while the compiled code builds: a first run)
    n_pos = model.n_pos
    nf = n_pos if n_free is None else n_free
    q = _static_p(model, pk, x)
    y = np.array(guess, float)
    y[n_pos:] = 0.0
    dy = np.empty(y.size)

    def resid(yy):
        kern.deriv_at(0.0, yy, q, pk.tab, dy)
        return dy[n_pos:n_pos + nf].copy()

    for _ in range(iters):
        r = resid(y)
        J = np.empty((nf, nf))
        for j in range(nf):
            h = 1e-7 * max(1.0, abs(y[j]))
            yp = y.copy()
            yp[j] += h
            ym = y.copy()
            ym[j] -= h
            J[:, j] = (resid(yp) - resid(ym)) / (2 * h)
        try:
            step = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            raise InputError("params", "", "springs, tyres and masses with a static equilibrium (the stiffness "
                             "matrix is singular to working precision: a stiffness far out of any car's range?)") from None
        y[:nf] += step
        if np.max(np.abs(step)) < 1e-13:
            break
    return y


@dataclass
class Mode:
    name: str
    natural_frequency_hz: float
    damping_ratio: float
    damped_frequency_hz: float

    def as_dict(self):
        return {"name": self.name, "natural_frequency_hz": self.natural_frequency_hz,
                "damping_ratio": self.damping_ratio, "damped_frequency_hz": self.damped_frequency_hz}


def jacobian(model, pk, y_eq):
    kern = eval_kernels(model)  # (interpreted while the compiled code builds: a first run)
    q = _static_p(model, pk, pk.p[model.start_index])
    n = y_eq.size
    J = np.empty((n, n))
    f1, f2 = np.empty(n), np.empty(n)
    for j in range(n):
        h = 1e-7 * max(1.0, abs(y_eq[j]))
        yp, ym = y_eq.copy(), y_eq.copy()
        yp[j] += h
        ym[j] -= h
        kern.deriv_at(0.0, yp, q, pk.tab, f1)
        kern.deriv_at(0.0, ym, q, pk.tab, f2)
        J[:, j] = (f1 - f2) / (2 * h)
    return J


def modes(model, pk, y_eq=None) -> list[Mode]:
    """Natural frequencies and damping ratios of the model linearised about its static equilibrium.

    Each complex pair of eigenvalues lambda = -zeta w +- i w sqrt(1 - zeta^2)
    of the Jacobian gives a mode with w = |lambda|, zeta = -Re(lambda) / |lambda|;
    a pair of real eigenvalues (an overdamped mode) gives w = sqrt(l1 l2),
    zeta = -(l1 + l2) / (2 w). Modes are named by the largest entry of their
    position eigenvector (pitch scaled by the radius of gyration).
    """
    if y_eq is None:
        y_eq = np.asarray(pk.y0, float)
    J = jacobian(model, pk, y_eq)
    if not np.all(np.isfinite(J)):
        raise InputError("params", "", "finite forces near the static equilibrium "
                         "(a spring, damper or mass out of any physical range?)")
    lam, vec = np.linalg.eig(J)
    n_pos = model.n_pos
    scale = model.mode_scale(pk)
    keep = np.abs(lam) > 1e-6
    lam, vec = lam[keep], vec[:, keep]
    out = []
    used = set()
    cplx = [i for i in range(lam.size) if lam[i].imag > 1e-9]
    reals = sorted([i for i in range(lam.size) if abs(lam[i].imag) <= 1e-9], key=lambda i: lam[i].real)
    entries = []
    for i in cplx:
        w = abs(lam[i])
        entries.append((w, -lam[i].real / w, abs(lam[i].imag), vec[:n_pos, i]))
    # pair real eigenvalues (overdamped modes) by their dominant coordinate
    by_dom = {}
    for i in reals:
        dom = int(np.argmax(np.abs(vec[:n_pos, i]) * scale))
        by_dom.setdefault(dom, []).append(i)
    for dom, idx in by_dom.items():
        while len(idx) >= 2:
            i, j = idx.pop(0), idx.pop(0)
            w = math.sqrt(lam[i].real * lam[j].real)
            entries.append((w, -(lam[i].real + lam[j].real) / (2 * w), 0.0, vec[:n_pos, i]))
    names = list(model.mode_names)
    for w, z, wd, v in sorted(entries, key=lambda e: e[0]):
        dom = int(np.argmax(np.abs(v) * scale))
        name = names[dom] if dom < len(names) else f"mode {len(out) + 1}"
        if name in used:
            name = f"{name} ({len(out) + 1})"
        used.add(name)
        out.append(Mode(name, w / (2 * math.pi), z, wd / (2 * math.pi)))
    return out


def max_rate(model, pk, y_eq=None) -> float:
    """Largest |eigenvalue| of the linearised model (1/s): the stiffest mode the step must follow."""
    if y_eq is None:
        y_eq = np.asarray(pk.y0, float)
    lam = np.linalg.eigvals(jacobian(model, pk, y_eq))
    return float(np.max(np.abs(lam))) if lam.size else 0.0


# ---------------------------------------------------------------------------
# step checks
# ---------------------------------------------------------------------------

#: largest omega * dt at which each fixed-step method follows an oscillation safely
#: (well inside its stability limit; rk4 is stable to 2.8, the seed's ABM4 to about 1.2)
SAFE_OMEGA_DT = {
    "euler": 0.05, "semi-implicit-euler": 0.2, "heun": 0.3, "seed-pc2": 0.3,
    "rk4": 1.0, "seed-abm4": 0.75, "seed-abm4-rk4start": 0.75,
}
NICE = (1.0, 2.0, 2.5, 4.0, 5.0)
#: the longest step chosen automatically: 200 samples a second keep the Wk band (to 80 Hz) in view
AUTO_DT_MAX = 0.005


def nice_floor(x: float) -> float:
    """The largest 1, 2, 2.5, 4, 5 x 10^k not above x."""
    if x <= 0 or not math.isfinite(x):
        return x
    e = math.floor(math.log10(x))
    for m in reversed(NICE):
        v = m * 10.0 ** e
        if v <= x * (1 + 1e-12):
            return float(f"{v:.12g}")
    return float(f"{10.0 ** (e - 1) * 5:.12g}")


def stable_step(method_name: str, rate: float) -> float | None:
    lim = SAFE_OMEGA_DT.get(method_name)
    if lim is None or rate <= 0:
        return None
    return nice_floor(lim / rate)


def road_step(road_table, speed):
    """Longest step that keeps the seed's rule (distance per step below the table's interval)."""
    return nice_floor(0.999 * road_table.min_interval / speed)


def step_warnings(model, pk, method_name, dt, speed, rate=None) -> list[str]:
    """Warnings (each naming the step to use) when dt is too long for the stiffest mode or the road table."""
    out = []
    road = pk.road
    rate = max_rate(model, pk) if rate is None else rate
    need = stable_step(method_name, rate)
    if need is not None and dt > need * (1 + 1e-9):
        out.append(
            f"step {dt:g} s is too long for the stiffest mode ({rate / (2 * math.pi):.3g} Hz, "
            f"omega*dt = {rate * dt:.3g} > {SAFE_OMEGA_DT[method_name]:g} for {method_name}): "
            f"use a step dt of {need:g} s or shorter")
    w = road.table.spacing_warning(speed, dt)
    if w:
        out.append(f"road table: {w} (use a step dt of {road_step(road.table, speed):g} s)")
    return out


def check_step(prm, method="rk4", dt=None) -> list[str]:
    """The step warnings for a run of ``prm`` (empty when dt is None: the automatic step is safe)."""
    from ...core.methods import get_method

    meth = get_method(method or "rk4")
    if dt is None or meth.adaptive:
        return []
    model = model_for(prm)
    pk = model.pack(prm)
    return step_warnings(model, pk, meth.name, dt, prm.speed_mps)


def auto_step(model, pk, method_name, speed, classic=False):
    rate = max_rate(model, pk)
    cands = [AUTO_DT_MAX]
    s = stable_step(method_name, rate)
    if s:
        cands.append(s)
    cands.append(road_step(pk.road.table, speed))
    return min(cands)


def advice_text(model, params, method, dt):
    try:
        pk = model.pack(params)
        s = stable_step(method.name, max_rate(model, pk))
    except Exception:  # pragma: no cover - advice must never fail
        return ""
    if s:
        return f"the step is too long for the model's stiffest mode: use a step dt of {s:g} s or shorter"
    return ""


# ---------------------------------------------------------------------------
# ISO 2631-1 Wk weighting and comfort
# ---------------------------------------------------------------------------

WK = {"f1": 0.4, "f2": 100.0, "q1": 1 / math.sqrt(2), "f3": 12.5, "f4": 12.5, "q4": 0.63,
      "f5": 2.37, "q5": 0.91, "f6": 3.35, "q6": 0.91}


def wk_response(f):
    """Complex Wk transfer function H(j 2 pi f) of ISO 2631-1:1997 Annex A (f in Hz)."""
    f = np.asarray(f, float)
    s = 2j * math.pi * f
    w1, w2, w3, w4, w5, w6 = (2 * math.pi * WK[k] for k in ("f1", "f2", "f3", "f4", "f5", "f6"))
    q1, q4, q5, q6 = WK["q1"], WK["q4"], WK["q5"], WK["q6"]
    with np.errstate(divide="ignore", invalid="ignore"):
        hh = s * s / (s * s + w1 / q1 * s + w1 * w1)  # high pass
        hl = w2 * w2 / (s * s + w2 / q1 * s + w2 * w2)  # low pass
        ht = (1 + s / w3) / (1 + s / (q4 * w4) + (s / w4) ** 2)  # a-v transition
        hs = (1 + s / (q5 * w5) + (s / w5) ** 2) / (1 + s / (q6 * w6) + (s / w6) ** 2) * (w5 / w6) ** 2  # upward step
    h = hh * hl * ht * hs
    return np.where(f == 0, 0.0, h)


def wk_filter(acc, fs):
    """The Wk-weighted signal of acceleration samples ``acc`` taken at ``fs`` Hz."""
    acc = np.asarray(acc, float)
    n = acc.size
    nfft = 1 << int(math.ceil(math.log2(max(2 * n, 2))))
    spec = np.fft.rfft(acc, nfft)
    f = np.fft.rfftfreq(nfft, 1.0 / fs)
    return np.fft.irfft(spec * wk_response(f), nfft)[:n]


def weighted_rms(acc, fs):
    aw = wk_filter(acc, fs)
    return float(np.sqrt(np.mean(aw * aw))) if aw.size else 0.0


#: ISO 2631-1:1997 Annex C: likely reactions to weighted r.m.s. acceleration (m/s^2); the bands overlap
COMFORT_BANDS = (
    (0.0, 0.315, "not uncomfortable"),
    (0.315, 0.63, "a little uncomfortable"),
    (0.5, 1.0, "fairly uncomfortable"),
    (0.8, 1.6, "uncomfortable"),
    (1.25, 2.5, "very uncomfortable"),
    (2.0, math.inf, "extremely uncomfortable"),
)


def comfort(aw: float) -> str:
    """Annex C's reaction(s) for a weighted r.m.s. acceleration (two names where the bands overlap)."""
    names = [n for lo, hi, n in COMFORT_BANDS if (lo <= aw < hi) or (lo == 0.0 and aw < hi)]
    return " / ".join(names) if names else COMFORT_BANDS[-1][2]


# ---------------------------------------------------------------------------
# one run with its figures
# ---------------------------------------------------------------------------


#: Params class -> its model; each model module registers its MODEL (so this module imports none of them)
_MODELS: dict[type, object] = {}


def register(model):
    """Make ``model`` the one that runs its Params (and their subclasses that have no model of their own)."""
    _MODELS[model.Params] = model
    return model


def model_for(prm):
    """The suspension model that runs ``prm``: the one registered for the nearest class of its type."""
    for cls in type(prm).__mro__:
        if cls in _MODELS:
            return _MODELS[cls]
    raise InputError("params", type(prm).__name__, "SuspensionParams, QuarterCarParams or HalfCarParams")


def time_off_road(result, model):
    """Total time each wheel spent off the road (s), from the lift/land events."""
    out = {}
    t_end = float(result.t[-1])
    for name, lift, land in model.wheel_contacts:
        evs = sorted([(e.t, 0) for e in result.events_named(lift)] + [(e.t, 1) for e in result.events_named(land)])
        total, up_since = 0.0, None
        for t, kind in evs:
            if kind == 0 and up_since is None:
                up_since = t
            elif kind == 1 and up_since is not None:
                total += t - up_since
                up_since = None
        if up_since is not None:
            total += t_end - up_since
        out[name] = total
    return out


def settling_time(t, dev, t_from, frac=0.02, floor=1e-4):
    """Time after t_from until |dev| stays within frac x its peak (or floor m); None if it never does."""
    peak = float(np.max(np.abs(dev))) if dev.size else 0.0
    band = max(frac * peak, floor)
    after = t >= t_from
    if not np.any(after):
        return None
    outside = np.nonzero(after & (np.abs(dev) > band))[0]
    if outside.size == 0:
        return 0.0
    last = outside[-1]
    if last >= t.size - 1:
        return None
    return round(float(t[last + 1] - t_from), 9)


def _rms(x):
    return float(np.sqrt(np.mean(np.asarray(x) ** 2))) if len(x) else 0.0


def figures(result, model, pk, prm, mode_list):
    """The ride figures of one run (the dict behind ``--json``)."""
    t = result.t
    dt = result.meta["dt"]
    fs = 1.0 / dt
    acc = result["body_accel"]
    steps = np.diff(t)
    if steps.size and np.max(np.abs(steps[:-1] - dt)) > 1e-9 * dt if steps.size > 1 else False:
        # uneven samples (adaptive method): the weighting needs an even record, at the run's typical
        # step but at most 1 ms (1 kHz: the weighting's band ends at 80 Hz); not at dt, which is an
        # adaptive run's first step (one chosen by the method may be a microsecond or a quarter second)
        ds = min(float(np.median(steps)), 1e-3)
        fs = 1.0 / ds
        tu = np.arange(t[0], t[-1] + 0.5 * ds, ds)
        acc_w = np.interp(tu, t, acc)
    else:
        acc_w = acc
    travel = np.concatenate([np.abs(result[c]) for c in model.travel_columns])
    travel_rms = max(_rms(result[c]) for c in model.travel_columns)
    tyre = np.concatenate([np.abs(result[c]) for c in model.tyre_columns])
    tyre_rms = max(_rms(result[c]) for c in model.tyre_columns)
    aw = weighted_rms(acc_w, fs)
    off = time_off_road(result, model)
    # settling after the last road feature has passed under the (last) wheel
    road = pk.road
    settle = None
    if road.features_end_m is not None:
        lag = model.rear_lag_m(pk)
        t_from = (road.features_end_m + lag - prm.start_m) / prm.speed_mps
        if t_from < t[-1]:
            y_end = model.static_state(pk, road.table.x[-1] + lag)
            dev = result[model.positions[0].name] - y_end[0]
            settle = settling_time(t, dev, t_from)
    body = mode_list[0] if mode_list else None
    out = {
        "model": model.kind,
        "road": road.name,
        "speed_mps": prm.speed_mps,
        "mass_kg": prm.mass,
        "natural_frequency_hz": body.natural_frequency_hz if body else None,
        "damping_ratio": body.damping_ratio if body else None,
        "modes": [m.as_dict() for m in mode_list],
        "max_body_accel_mps2": float(np.max(np.abs(acc))),
        "rms_body_accel_mps2": _rms(acc),
        "weighted_rms_accel_mps2": aw,
        "comfort": comfort(aw),
        "max_travel_m": float(np.max(travel)),
        "rms_travel_m": travel_rms,
        "max_dynamic_tyre_load_n": float(np.max(tyre)),
        "rms_dynamic_tyre_load_n": tyre_rms,
        "time_off_road_s": (sum(off.values()) if off and not model.wheels_follow_road(pk) else None),
        "settling_time_s": settle,
        "duration_s": float(t[-1] - t[0]),
        "distance_m": float(prm.speed_mps * (t[-1] - t[0])),
    }
    if model.kind == "half":
        out["pitch_natural_frequency_hz"] = next((m.natural_frequency_hz for m in mode_list if m.name.startswith("pitch")), None)
        out["max_pitch_accel_radps2"] = float(np.max(np.abs(result["pitch_accel"])))
    if len(off) > 1:
        out["time_off_road_by_wheel_s"] = off
    if model.kind != "single":
        hop = [m for m in mode_list if "wheel hop" in m.name]
        if hop:
            out["wheel_hop_frequency_hz"] = hop[0].natural_frequency_hz
    return out


def run_ride(prm, method=None, dt=None, check=True, **options):
    """Run one suspension model (chosen by the type of ``prm``) and attach the ride figures.

    method: default rk4. dt: default the longest "nice" step that suits the
    stiffest mode, the road table's spacing and the Wk band (at most 5 ms).
    ``result.summary`` holds the figures, ``result.meta["warnings"]`` the step
    warnings (also in the summary as ``warnings``).
    A fresh install's first run is interpreted while the compiled code builds; later
    runs are compiled (:func:`~motionsim.core.simulate.simulate`).
    """
    from ...core.methods import get_method
    from ...core.simulate import simulate

    model = model_for(prm)
    meth = get_method(method or "rk4")
    pk = model.pack(prm)
    if dt is None:
        dt = auto_step(model, pk, meth.name, prm.speed_mps) if not meth.adaptive else 0.001
        warns = []
    else:
        warns = step_warnings(model, pk, meth.name, dt, prm.speed_mps) if check and not meth.adaptive else []
    if meth.adaptive:
        # the figures need evenly spaced samples: dopri5 steps are capped at dt (and resampled)
        options.setdefault("dt_max", dt)
    res = simulate(model, prm, method=meth, dt=dt, packed=pk, **options)  # summary: model.summary -> summary_of
    res.summary["warnings"] = warns
    res.meta["warnings"] = warns
    res.meta["road"] = pk.road.note
    return res


def summary_of(model, result):
    """The ride figures of a finished run (``Model.summary``): re-packs its parameters for the road and modes."""
    prm = model.Params(**result.meta["params"])
    pk = model.pack(prm)
    mode_list = modes(model, pk, pk.y0 - _offset(model, prm))
    out = figures(result, model, pk, prm, mode_list)
    out["method"] = result.meta["method"]
    out["dt_s"] = result.meta["dt"]
    return out


def _offset(model, prm):
    y = np.zeros(model.n_pos + model.n_vel)
    y[0] = prm.initial_offset_m
    return y
