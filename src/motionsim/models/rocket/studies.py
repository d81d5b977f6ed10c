"""Studies over many rocket flights (no plotting here: see cli/rocket.py).

* :func:`best_angle`: the article's figure 3 study, the launcher elevation
  that gives the highest apogee for each steady wind.
* :func:`dispersion`: Monte Carlo over wind (speed and direction), thrust and
  drag coefficient; landing points and their 95 % ellipse.

Both run their flights with :func:`.physics.run_many`, i.e.
``core.batch.run_batch``: the same compiled physics as a single flight.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...core.errors import InputError
from .physics import RocketParams, motor_of
from .runs import run, run_many

#: the best-angle study's defaults, the CLI's and the web study page's: the winds (m/s), the
#: elevations searched (low, high, step in deg) and the finer step around the best one
WINDS = "0:10:2"
ANGLES = (60.0, 120.0, 1.0)
REFINE = 0.1
#: the method and step of the study's flights (the rocket program's defaults)
METHOD, DT = "seed-pc2", 0.01


def parse_range(text: str, name: str = "winds") -> list[float]:
    """``5``, ``0,2,5`` or ``start:stop:step`` (stop included)."""
    text = str(text).strip()
    try:
        if ":" in text:
            parts = [float(s) for s in text.split(":")]
            if len(parts) == 2:
                parts.append(1.0)
            if len(parts) != 3:
                raise ValueError
            a, b, s = parts
            if s <= 0 or b < a or not all(math.isfinite(v) for v in parts):
                raise ValueError
            n = int(math.floor((b - a) / s + 1e-9)) + 1
            if n > 1000:
                raise ValueError
            return [a + i * s for i in range(n)]
        vals = [float(s) for s in text.split(",") if s.strip()]
        if not vals or not all(math.isfinite(v) for v in vals):
            raise ValueError
        return vals
    except ValueError:
        raise InputError(name, text, "a number, a list a,b,c or a range start:stop:step (stop included, step > 0)") from None


@dataclass
class BestAngleRow:
    wind_mps: float
    best_angle_deg: float
    apogee_m: float
    vertical_apogee_m: float

    @property
    def tilt_downwind_deg(self) -> float:
        return self.best_angle_deg - 90.0

    def as_dict(self):
        return {"wind_mps": self.wind_mps, "best_angle_deg": self.best_angle_deg,
                "tilt_downwind_deg": self.tilt_downwind_deg, "apogee_m": self.apogee_m,
                "vertical_apogee_m": self.vertical_apogee_m,
                "gain_m": self.apogee_m - self.vertical_apogee_m}


def _horizon(base: RocketParams, method, dt) -> float:
    """A flight time long enough to pass apogee at any elevation studied (from the vertical flight)."""
    res = run(base.replace(angle_deg=90.0, wind_mps=0.0, parachute_diameter_m=None), method=method, dt=dt)
    ap = res.event("apogee")
    return (ap.t if ap else base.t_end_s) * 1.3 + 2.0


def _apogees(out, missing=-np.inf):
    """Each flight's apogee, ``missing`` for a flight still climbing at the end (it cannot be the best)."""
    return np.where(np.isfinite(out["apogee_time_s"]), out["apogee_m"], missing)


def describe_best_angle(base: RocketParams, winds, lo=ANGLES[0], hi=ANGLES[1], step=ANGLES[2], refine=REFINE,
                        method=None, dt=None) -> str:
    """What a best-angle study runs, in one line: the CLI prints it and the web study page shows it."""
    m = motor_of(base)
    who = m.maker if m.designation == base.motor else f"{m.designation}, {m.maker}"
    ws = ", ".join(f"{float(w):g}" for w in winds)
    return (f"best elevation: motor {base.motor} ({who}, {m.total_impulse:.3g} N s), dry mass "
            f"{base.dry_mass_kg * 1000:.4g} g, no parachute; wind {ws} m/s; elevations {lo:g}-{hi:g} deg every "
            f"{step:g} deg, then every {refine:g} deg around the best; {method or METHOD}, dt {dt or DT:g} s")


def best_angle(base: RocketParams, winds, lo=ANGLES[0], hi=ANGLES[1], step=ANGLES[2], method=METHOD, dt=DT,
               refine=REFINE):
    """For each wind: the elevation (deg from the +x axis; > 90 leans downwind) maximising apogee.

    A grid at ``step`` degrees, then a finer grid (``refine``) around the best point.
    """
    if not (1.0 <= lo < hi <= 179.0):
        raise InputError("angles", f"{lo}:{hi}", "1 <= low < high <= 179 degrees")
    base = base.replace(parachute_diameter_m=None)  # apogee is never cut short by a recovery device
    t1 = min(_horizon(base, method, dt), base.t_end_s)
    coarse = np.arange(lo, hi + 1e-9, step)
    rows = []
    grids = {}
    for w in winds:
        plist = [base.replace(angle_deg=float(a), wind_mps=float(w)) for a in coarse]
        ap = _apogees(run_many(plist, method=method, dt=dt, t1=t1))
        i = int(np.argmax(ap))
        fine = np.arange(max(lo, coarse[i] - step), min(hi, coarse[i] + step) + 1e-9, refine)
        plist = [base.replace(angle_deg=float(a), wind_mps=float(w)) for a in fine]
        apf = _apogees(run_many(plist, method=method, dt=dt, t1=t1))
        j = int(np.argmax(apf))
        vert = _apogees(run_many([base.replace(angle_deg=90.0, wind_mps=float(w))], method=method, dt=dt, t1=t1),
                        np.nan)[0]
        rows.append(BestAngleRow(float(w), float(round(fine[j], 6)), float(apf[j]), float(vert)))
        grids[float(w)] = (coarse.copy(), ap.copy())
    return rows, grids


@dataclass
class Dispersion:
    samples: int
    seed: int
    points: np.ndarray          # (n, 2) landing points, m: x along the mean wind axis (+ upwind), y across
    apogee_m: np.ndarray
    wind_mps: np.ndarray
    wind_dir_deg: np.ndarray
    thrust_scale: np.ndarray
    cd_scale: np.ndarray
    mean: np.ndarray
    cov: np.ndarray
    level: float = 0.95

    @property
    def ellipse(self):
        """(semi-major, semi-minor, angle of the major axis from +x in degrees) at ``level``."""
        k = -2.0 * math.log(1.0 - self.level)  # chi-square quantile with 2 degrees of freedom
        vals, vecs = np.linalg.eigh(self.cov)
        vals = np.clip(vals, 0.0, None)
        major = math.sqrt(k * vals[1])
        minor = math.sqrt(k * vals[0])
        ang = math.degrees(math.atan2(vecs[1, 1], vecs[0, 1]))
        if ang > 90:
            ang -= 180
        if ang <= -90:
            ang += 180
        return major, minor, ang

    def summary(self) -> dict:
        major, minor, ang = self.ellipse
        d = np.hypot(self.points[:, 0], self.points[:, 1])
        return {
            "samples": self.samples, "seed": self.seed,
            "mean_landing_x_m": float(self.mean[0]), "mean_landing_y_m": float(self.mean[1]),
            "ellipse_level": self.level, "ellipse_semi_major_m": major, "ellipse_semi_minor_m": minor,
            "ellipse_angle_deg": ang, "max_distance_from_pad_m": float(d.max()),
            "mean_apogee_m": float(np.mean(self.apogee_m)), "sd_apogee_m": float(np.std(self.apogee_m, ddof=1)),
        }


def dispersion(base: RocketParams, samples=200, seed=1, wind_sd=1.0, wind_dir_sd_deg=15.0, thrust_sd=0.05,
               cd_sd=0.10, method="seed-pc2", dt=0.01, level=0.95) -> Dispersion:
    """Monte Carlo landing points.

    Each sample draws the wind speed (normal, mean ``base.wind_mps``, sd ``wind_sd``), the wind's
    direction (normal deviation, sd ``wind_dir_sd_deg``, from the mean wind axis), a thrust
    multiplier (1 +- ``thrust_sd``) and a drag multiplier (1 +- ``cd_sd``).  The model is planar:
    each flight is computed in the plane of its own wind and its landing point turned by that
    wind's direction (exact by symmetry for a vertical launcher; for a tilted one the tilt is
    taken to lie in each sample's wind plane).
    """
    if not (isinstance(samples, int) and 2 <= samples <= 100000):
        raise InputError("samples", samples, "an integer in [2, 100000]")
    # spreads the draws' clipping (thrust 0.5-1.5, drag 0.3-3) meets only past 3.3 sd: a wider one is refused
    for name, v, hi in (("thrust_sd", thrust_sd, 0.15), ("cd_sd", cd_sd, 0.2), ("wind_sd", wind_sd, 20.0),
                        ("wind_dir_sd", wind_dir_sd_deg, 90.0)):
        if not (isinstance(v, (int, float)) and 0.0 <= v <= hi):
            raise InputError(name, v, f"a spread in [0, {hi:g}]")
    rng = np.random.default_rng(seed)
    w = base.wind_mps + wind_sd * rng.standard_normal(samples)
    wd = wind_dir_sd_deg * rng.standard_normal(samples)
    ts = np.clip(1.0 + thrust_sd * rng.standard_normal(samples), 0.5, 1.5)
    cs = np.clip(1.0 + cd_sd * rng.standard_normal(samples), 0.3, 3.0)
    plist = []
    for i in range(samples):
        kw = {"wind_mps": float(np.clip(w[i], -50, 50)), "thrust_scale": float(ts[i])}
        if base.cd is not None:
            kw["cd"] = base.cd * float(cs[i])
        else:
            kw["drag_coeff_kgpm"] = base.drag_coeff_kgpm * float(cs[i])
        plist.append(base.replace(**kw))
    out = run_many(plist, method=method, dt=dt)
    x = out["landing_range_m"]
    ok = np.isfinite(x)
    if ok.sum() < 2:
        raise InputError("dispersion", int(ok.sum()), f"at least 2 flights that land within {base.t_end_s:g} s")
    phi = np.radians(wd)
    pts = np.column_stack([x * np.cos(phi), x * np.sin(phi)])[ok]
    return Dispersion(samples=int(ok.sum()), seed=seed, points=pts, apogee_m=out["apogee_m"][ok],
                      wind_mps=w[ok], wind_dir_deg=wd[ok], thrust_scale=ts[ok], cd_scale=cs[ok],
                      mean=pts.mean(axis=0), cov=np.cov(pts.T), level=level)
