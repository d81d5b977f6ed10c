"""The wind and gravity a flight packs: turbulence, a wind that grows with height, the launcher's
direction to the wind, and gravity by latitude and altitude: :func:`pack_wind` writes them into a
block of ``p`` (and a table and a series after it), which the compiled step reads through
:func:`wind_at` and :func:`gravity`.

* Turbulence, as OpenRocket models it (Niskanen 2009, section 4.1.2): pink noise of spectrum
  1/f^(5/3) (the high-frequency end of the Kaimal spectrum) made by Kasdin's IIR filter of two
  poles from seeded Gaussian white noise, scaled to a standard deviation of one, a sample every
  0.05 s (20 Hz) and linear between samples; the wind is U (1 + I n(t)) for an intensity I (the
  standard deviation over the average; OpenRocket's default is 0.1).  The series is as long as
  the flight's longest time, up to :data:`TURB_MAX_SAMPLES` samples, and then repeats.
* The average wind by height z above the launch site: uniform, a power law U_ref (z / z_ref)^a
  (a about 1/7 over open ground; zero at the ground), or a table of speed and direction by
  altitude as a user reads off a forecast sounding (linear between levels, held past the ends).
* The flight is planar: its plane is the vertical plane through the launcher's lean, at
  ``wind_angle_deg`` from the direction the (lowest level's) wind blows from.  Each level's wind
  enters as its component along the plane, speed cos(direction - plane's azimuth): 0 deg
  launches into the wind (all of it in the plane, as before), 90 deg across it (none of it),
  180 deg with it.
* Gravity (optional): the WGS84 normal gravity at the site's latitude (Somigliana's formula) less
  the free-air gradient 3.086e-6 s^-2 per metre of altitude above sea level, as OpenRocket's.
"""

from __future__ import annotations

import csv
import functools
import math
import os
import re
import tomllib

import numpy as np

from ...core.errors import InputError
from ...core.jit import njit

# ---- the block of p the compiled step reads (physics.WIND_BLOCK on): the wind along the plane,
# the turbulence, the power law, the table, gravity's site value and its fall with altitude
(W_MORE, W_BASE, W_TURB, W_TURB_DT, W_TURB_N, W_TURB_AT, W_SHEAR, W_SHEAR_REF, W_TAB_N, W_TAB_AT, W_GDZ,
 W_BLOCK_SIZE) = range(12)

#: OpenRocket's turbulence: samples every 0.05 s, Kasdin's filter with two poles, exponent 5/3
TURB_DT = 0.05
TURB_POLES = 2
TURB_ALPHA = 5.0 / 3.0
#: the longest turbulence series a flight packs (409.6 s at 20 Hz; a longer flight repeats it)
TURB_MAX_SAMPLES = 8192
#: samples the filter runs before the series starts (its memory fades as 0.91^k)
TURB_WARMUP = 400

#: WGS84 normal gravity (Somigliana): equatorial gravity, k and the first eccentricity squared
G_EQUATOR = 9.7803253359
G_K = 0.00193185265241
G_E2 = 0.00669437999013
#: the free-air gradient of gravity (s^-2: m/s^2 per metre)
G_FREE_AIR = 3.086e-6

#: the most levels a wind table may hold, and the largest file read
MAX_LEVELS = 1000
MAX_FILE_BYTES = 1 << 20

#: an inline table: numbers, colons between a level's values, commas (or semicolons) between levels
INLINE = re.compile(r"[0-9eE+\-.:,; ]+")

PROFILE_ACCEPTED = ("a wind table: a CSV (altitude_m,speed_mps[,direction_deg]) or TOML ([[level]] altitude_m, "
                    "speed_mps, direction_deg) file, or inline 'altitude:speed[:direction], ...' (m above the "
                    "launch site, m/s, degrees the wind blows from)")


def kasdin_coefficients(alpha: float = TURB_ALPHA, poles: int = TURB_POLES) -> np.ndarray:
    """The denominator a_0 = 1, a_k = (k - 1 - alpha/2) a_(k-1) / k of Kasdin's 1/f^alpha filter
    x_n = w_n - a_1 x_(n-1) - a_2 x_(n-2) - ..."""
    a = [1.0]
    for k in range(1, poles + 1):
        a.append((k - 1 - alpha / 2.0) * a[-1] / k)
    return np.array(a)


def ar2_std(a) -> float:
    """The standard deviation of x_n = w_n - a_1 x_(n-1) - a_2 x_(n-2) for unit white noise w (an
    AR(2) process: phi_1 = -a_1, phi_2 = -a_2); 2.252 for OpenRocket's filter."""
    p1, p2 = -a[1], -a[2]
    return math.sqrt((1.0 - p2) / ((1.0 + p2) * ((1.0 - p2) ** 2 - p1 * p1)))


@functools.lru_cache(maxsize=64)
def _series(seed: int, n: int) -> np.ndarray:
    from scipy.signal import lfilter

    a = kasdin_coefficients()
    w = np.random.default_rng(np.random.PCG64(seed)).standard_normal(n + TURB_WARMUP)
    x = lfilter([1.0], a, w)[TURB_WARMUP:] / ar2_std(a)
    x.setflags(write=False)
    return x


def turbulence_series(seed: int, n: int) -> np.ndarray:
    """n samples (every :data:`TURB_DT` s) of unit-variance pink noise for a seed."""
    return _series(int(seed), int(n))


def turbulence_samples(t_end: float) -> int:
    """How many samples cover a flight of t_end seconds (at most :data:`TURB_MAX_SAMPLES`)."""
    return int(min(TURB_MAX_SAMPLES, math.ceil(t_end / TURB_DT) + 2))


def gravity_wgs84(latitude_deg: float, altitude_m: float = 0.0) -> float:
    """Gravity (m/s^2) at a latitude and an altitude above sea level: WGS84's normal gravity at the
    ellipsoid less the free-air gradient (9.80620 at 45 deg and 0 m)."""
    s2 = math.sin(math.radians(latitude_deg)) ** 2
    return G_EQUATOR * (1.0 + G_K * s2) / math.sqrt(1.0 - G_E2 * s2) - G_FREE_AIR * altitude_m


# ---- the compiled step's wind and gravity ---------------------------------------------------------

@njit(cache=True)
def turbulence(p, t, b):
    """The unit-variance turbulence at time t: its series (a sample every W_TURB_DT s from index
    W_TURB_AT of p, W_TURB_N of them, then repeating), linear between samples."""
    n = int(p[b + W_TURB_N])
    at = int(p[b + W_TURB_AT])
    u = t / p[b + W_TURB_DT] if t > 0.0 else 0.0
    k = int(u)
    f = u - k
    i = k % n
    j = i + 1 if i + 1 < n else 0
    return p[at + i] + f * (p[at + j] - p[at + i])


@njit(cache=True)
def wind_table(p, z, b):
    """The table's wind along the plane at altitude z: W_TAB_N altitudes from index W_TAB_AT of p,
    then as many speeds; linear between levels, held past the ends."""
    n = int(p[b + W_TAB_N])
    at = int(p[b + W_TAB_AT])
    if z <= p[at]:
        return p[at + n]
    if z >= p[at + n - 1]:
        return p[at + 2 * n - 1]
    lo = 0
    hi = n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if p[at + mid] <= z:
            lo = mid
        else:
            hi = mid
    f = (z - p[at + lo]) / (p[at + hi] - p[at + lo])
    return p[at + n + lo] + f * (p[at + n + hi] - p[at + n + lo])


@njit(cache=True)
def wind_at(t, z, p, b):
    """The wind along the plane at altitude z and time t (m/s, toward -x; ``b``: where the block starts
    in p): uniform, a power law of the height or the table, times 1 + the intensity times the
    turbulence."""
    if p[b + W_TAB_N] > 0.0:
        wind = wind_table(p, z, b)
    elif p[b + W_SHEAR] != 0.0:
        wind = p[b + W_BASE] * (max(z, 0.0) / p[b + W_SHEAR_REF]) ** p[b + W_SHEAR]
    else:
        wind = p[b + W_BASE]
    if p[b + W_TURB] > 0.0:
        wind *= 1.0 + p[b + W_TURB] * turbulence(p, t, b)
    return wind


@njit(cache=True)
def gravity(g, p, z, b):
    """Gravity at altitude z: g at the site less the free-air gradient (W_GDZ; 0: constant gravity)."""
    return g - p[b + W_GDZ] * z


# ---- the wind table ----------------------------------------------------------------------------

def _bad(value, why: str, where: str | None = None):
    return InputError("wind_profile", value, f"{why}; {PROFILE_ACCEPTED}" if not where else why, where)


def _rows_csv(text: str, src: str) -> list[tuple[int, list[str]]]:
    try:
        rows = [(i, r) for i, r in enumerate(csv.reader(text.splitlines()), start=1)
                if r and any(c.strip() for c in r) and not r[0].lstrip().startswith("#")]
    except csv.Error as exc:  # a field over the csv module's limit, a NUL byte
        raise InputError("wind_profile", src, f"a CSV table ({exc})") from None
    if rows:
        head = [c.strip().lower() for c in rows[0][1]]
        try:
            float(head[0])
        except ValueError:
            want = ["altitude_m", "speed_mps", "direction_deg"]
            if head not in (want[:2], want):
                raise InputError("wind_profile", ",".join(head), "the header altitude_m,speed_mps[,direction_deg]",
                                 f"{src} line {rows[0][0]}") from None
            rows = rows[1:]
    return [(i, [c.strip() for c in r]) for i, r in rows]


def _rows_toml(text: str, src: str) -> list[tuple[int, list[str]]]:
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise InputError("wind_profile", src, f"a TOML file ({e})") from None
    levels = doc.get("level")
    if not isinstance(levels, list) or not levels:
        raise InputError("wind_profile", src, "a TOML table with [[level]] entries (altitude_m, speed_mps, "
                         "direction_deg)")
    out = []
    for i, lv in enumerate(levels, start=1):
        if not isinstance(lv, dict) or "altitude_m" not in lv or "speed_mps" not in lv:
            raise InputError("wind_profile", lv, "a level with altitude_m and speed_mps (and direction_deg)",
                             f"{src} level {i}")
        extra = set(lv) - {"altitude_m", "speed_mps", "direction_deg"}
        if extra:
            raise InputError("wind_profile", ", ".join(sorted(extra)), "only altitude_m, speed_mps, direction_deg",
                             f"{src} level {i}")
        out.append((i, [str(lv[k]) for k in ("altitude_m", "speed_mps", "direction_deg") if k in lv]))
    return out


def _rows_inline(text: str) -> list[tuple[int, list[str]]]:
    return [(i, [c.strip() for c in part.split(":")])
            for i, part in enumerate(text.replace(";", ",").split(","), start=1) if part.strip()]


def _levels(rows, src: str, unit: str) -> np.ndarray:
    if not rows:
        raise _bad(src, "at least one level")
    if len(rows) > MAX_LEVELS:
        raise InputError("wind_profile", len(rows), f"at most {MAX_LEVELS} levels", src)
    widths = {len(r) for _, r in rows}
    if not widths <= {2, 3} or len(widths) != 1:
        i, r = next((i, r) for i, r in rows if len(r) not in (2, 3) or len(r) != len(rows[0][1]))
        raise InputError("wind_profile", ":".join(r) if unit == "item" else ",".join(r),
                         "altitude, speed and (on every level or none) direction", f"{src} {unit} {i}")
    data = np.zeros((len(rows), 3))
    for j, (i, r) in enumerate(rows):
        for k, cell in enumerate(r):
            try:
                v = float(cell)
            except ValueError:
                v = math.nan
            if not math.isfinite(v):
                what = ("an altitude (m)", "a speed (m/s)", "a direction (deg)")[k]
                raise InputError("wind_profile", cell, f"{what}: a finite number", f"{src} {unit} {i}")
            data[j, k] = v
        if data[j, 1] < 0.0:
            raise InputError("wind_profile", r[1], "a speed >= 0 m/s (the direction gives the way it blows)",
                             f"{src} {unit} {i}")
        if j and not data[j, 0] > data[j - 1, 0]:
            raise InputError("wind_profile", r[0], f"altitudes in increasing order (above the previous level's "
                             f"{data[j - 1, 0]:g} m)", f"{src} {unit} {i}")
    return data


@functools.lru_cache(maxsize=64)
def _parse_cached(text: str, stamp) -> np.ndarray:
    if stamp is None:
        return _levels(_rows_inline(text), "inline table", "item")
    src = text
    if stamp[1] > MAX_FILE_BYTES:
        raise InputError("wind_profile", src, f"a table file of at most {MAX_FILE_BYTES} bytes")
    from ...io import input_text

    body = input_text(src, "wind_profile", "table file", limit=MAX_FILE_BYTES)
    if src.lower().endswith(".toml"):
        return _levels(_rows_toml(body, src), src, "level")
    return _levels(_rows_csv(body, src), src, "line")


def read_wind_profile(spec: str) -> np.ndarray:
    """A wind table (levels x 3: altitude above the launch site m, speed m/s, direction deg the wind
    blows from, 0 where not given) from a CSV or TOML file or an inline 'alt:speed[:dir], ...'."""
    text = str(spec).strip()
    if not text:
        raise _bad(spec, "a table")
    if not os.path.exists(text) and INLINE.fullmatch(text):
        data = _parse_cached(text, None)
    else:
        try:
            st = os.stat(text)
        except OSError as exc:
            raise InputError("wind_profile", text, f"a readable file ({exc.strerror}) or an inline table "
                             "'altitude:speed[:direction], ...'") from None
        data = _parse_cached(text, (st.st_mtime_ns, st.st_size))
    return data.copy()


def inline_profile(levels) -> str:
    """The inline form of (altitude, speed, direction) levels (how a stored .ork flight passes its
    multilevel wind)."""
    return ", ".join(f"{a:.10g}:{s:.10g}:{d:.10g}" for a, s, d in levels)


def plane_components(levels: np.ndarray, wind_angle_deg: float) -> np.ndarray:
    """Each level's wind along the flight's plane (m/s, toward -x): speed cos(direction - azimuth),
    the plane's azimuth ``wind_angle_deg`` from the lowest level's direction."""
    az = levels[0, 2] + wind_angle_deg
    return levels[:, 1] * np.cos(np.radians(levels[:, 2] - az))


def check_wind(prm) -> None:
    """The wind fields that cannot go together (each refused with one line)."""
    if prm.wind_profile is not None:
        read_wind_profile(prm.wind_profile)
        if prm.wind_mps != 0.0:
            raise InputError("wind_mps", prm.wind_mps, "0 with a wind profile (its table gives the wind)")
        if prm.wind_shear_exponent != 0.0:
            raise InputError("wind_shear_exponent", prm.wind_shear_exponent,
                             "0 with a wind profile (its table gives the wind by altitude)")


def pack_wind(prm, p, b) -> tuple[float, float, np.ndarray]:
    """Write the wind's block of ``p`` (from index ``b``; the table and the series follow it, from
    ``p.size`` on); return the steady wind along the plane, gravity at the site and that tail."""
    cos_a = math.cos(math.radians(prm.wind_angle_deg)) if prm.wind_angle_deg != 0.0 else 1.0
    wind = prm.wind_mps * cos_a
    g = prm.gravity_mps2
    p[b + W_BASE] = wind
    if prm.gravity_model == "wgs84":
        g = gravity_wgs84(prm.latitude_deg, prm.site_altitude_m)
        p[b + W_GDZ] = G_FREE_AIR
    at = p.size
    tail = []
    if prm.wind_profile is not None:
        levels = read_wind_profile(prm.wind_profile)
        p[b + W_TAB_N] = levels.shape[0]
        p[b + W_TAB_AT] = at
        tail += [levels[:, 0], plane_components(levels, prm.wind_angle_deg)]
    elif prm.wind_shear_exponent != 0.0:
        p[b + W_SHEAR] = prm.wind_shear_exponent
        p[b + W_SHEAR_REF] = prm.wind_ref_height_m
    if prm.wind_turbulence > 0.0:
        n = turbulence_samples(prm.t_end_s)
        p[b + W_TURB] = prm.wind_turbulence
        p[b + W_TURB_DT] = TURB_DT
        p[b + W_TURB_N] = n
        p[b + W_TURB_AT] = at + sum(x.size for x in tail)
        tail.append(turbulence_series(prm.wind_seed, n))
    shaped = p[b + W_TAB_N] > 0 or p[b + W_SHEAR] != 0.0 or p[b + W_TURB] > 0.0
    p[b + W_MORE] = 1.0 if shaped else 0.0
    return wind, g, (np.concatenate(tail) if tail else np.zeros(0))
