"""Signal analysis of a boat run: periods, peaks, damping from a decay, the ISO 2631 W_f weighting, fits."""

from __future__ import annotations

import math

import numpy as np


def observed_period(t, x, skip=0.0) -> float | None:
    """Mean time between upward crossings of the mean (linear interpolation); None if < 2 crossings."""
    t = np.asarray(t)
    x = np.asarray(x)
    sel = t >= skip
    t, x = t[sel], x[sel]
    if x.size < 4:
        return None
    m = x.mean()
    d = x - m
    idx = np.nonzero((d[:-1] < 0) & (d[1:] >= 0))[0]
    if idx.size < 2:
        return None
    tc = t[idx] - d[idx] * (t[idx + 1] - t[idx]) / (d[idx + 1] - d[idx])
    return float((tc[-1] - tc[0]) / (tc.size - 1))


def peaks(t, x):
    """Times and values of the local maxima of x (parabolic refinement)."""
    x = np.asarray(x)
    t = np.asarray(t)
    i = np.nonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:]))[0] + 1
    out_t, out_v = [], []
    for k in i:
        y0, y1, y2 = x[k - 1], x[k], x[k + 1]
        den = y0 - 2 * y1 + y2
        s = 0.5 * (y0 - y2) / den if den != 0 else 0.0
        out_t.append(t[k] + s * (t[k + 1] - t[k]))
        out_v.append(y1 - 0.25 * (y0 - y2) * s)
    return np.array(out_t), np.array(out_v)


def damping_ratio_from_decay(t, x) -> float | None:
    """Damping ratio from the logarithmic decrement of successive peaks of a free decay (mean 0)."""
    _, v = peaks(t, x)
    v = v[v > 0]
    if v.size < 3:
        return None
    n = v.size - 1
    delta = math.log(v[0] / v[-1]) / n
    return delta / math.sqrt(4 * math.pi ** 2 + delta ** 2)


def wf_sos(fs: float):
    """ISO 2631-1 W_f weighting (motion sickness) as second-order sections at sample rate fs.

    Band limits 0.08 and 0.63 Hz (Q 0.71), acceleration-velocity transition 0.25 Hz (Q 0.86),
    upward step 0.0625 / 0.1 Hz (Q 0.80); each section discretised by the bilinear transform.
    |W_f| is about 1.0 at 0.16 Hz, 0.39 at 0.4 Hz, 0.12 at 0.63 Hz.
    """
    from scipy import signal

    w = lambda f: 2 * math.pi * f
    w1, w2, w4, w5, w6 = w(0.08), w(0.63), w(0.25), w(0.0625), w(0.1)
    sections = [
        ([1.0, 0.0, 0.0], [1.0, w1 / 0.71, w1 * w1]),                      # high pass
        ([0.0, 0.0, w2 * w2], [1.0, w2 / 0.71, w2 * w2]),                  # low pass
        ([0.0, 0.0, 1.0], [1 / w4 ** 2, 1 / (0.86 * w4), 1.0]),            # a-v transition
        ([1.0, w5 / 0.80, w5 * w5], [1.0, w6 / 0.80, w6 * w6]),            # upward step
    ]
    sos = []
    for num, den in sections:
        bz, az = signal.bilinear(num, den, fs=fs)
        bz = np.concatenate([np.zeros(3 - bz.size), bz]) if bz.size < 3 else bz
        sos.append(np.concatenate([bz / az[0], az / az[0]]))
    return np.array(sos)


def msdv(t, accel) -> float:
    """Motion sickness dose value (m/s^1.5) after ISO 2631-1: sqrt(integral a_w^2 dt).

    a_w is the vertical acceleration of the CG (the model's output ``accel_z``) weighted by
    W_f (:func:`wf_sos`): a post-processing figure, not physics.
    """
    from scipy import signal

    t = np.asarray(t, float)
    a = np.asarray(accel, float)
    if t.size < 8:
        return 0.0
    dt = float(np.median(np.diff(t)))
    aw = signal.sosfilt(wf_sos(1.0 / dt), a - a.mean())
    return float(math.sqrt(np.sum(aw ** 2) * dt))


def fit_amplitude(t, x, om, om_n):
    """Amplitude of the component of x at frequency om (least squares beside a constant and the free mode om_n)."""
    cols = [np.ones_like(t), np.cos(om * t), np.sin(om * t)]
    if om_n is not None and math.isfinite(om_n) and abs(om_n / om - 1) > 0.02:
        cols += [np.cos(om_n * t), np.sin(om_n * t)]
    A = np.column_stack(cols)
    coef, *_ = np.linalg.lstsq(A, x, rcond=None)
    return float(math.hypot(coef[1], coef[2]))
