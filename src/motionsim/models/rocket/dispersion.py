"""Where a rocket lands: a Monte Carlo dispersion study and its landing ellipses.

Each flight draws its wind (speed and direction), launcher elevation, motor impulse, dry mass and
drag coefficient from normal spreads around the base rocket (each draw truncated at ``TRUNCATE``
standard deviations, so that every flight is a physical one).  The flights run as compiled batches
(``core.batch.run_batch``: the single flight's physics), in chunks that a Dask cluster can take.

The landing points' mean and covariance give the k-sigma ellipses (Mahalanobis distance k): for a
two-dimensional normal the k-sigma ellipse holds 1 - exp(-k^2 / 2) of the points, 39.3 % for 1
sigma and 86.5 % for 2 (a chi-square with two degrees of freedom).

The model is planar: each flight is computed in the plane of its own wind and its landing point
turned by that wind's direction (exact by symmetry for a vertical launcher; a tilted one keeps its
lean relative to the wind, ``wind_angle_deg``, in every sample).  The mass spread scales the dry
mass (a design's structure: its inertia in proportion to the lift-off mass, its CG kept); the drag
spread scales the drag coefficient (a design's Cd-by-Mach table, or its given ``cd``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ...core.errors import InputError
from .physics import C_CD_OFF, C_CD_ON, C_INERTIA, CD_FIXED, CDA, M_LOADED, MODEL, THRUST_SCALE, motor_of
from .params import RocketParams

#: the spreads (standard deviations) a study draws from: name -> (default, largest accepted, unit,
#: what it spreads).  A fraction's largest keeps every draw (TRUNCATE sd away) a positive multiplier.
SPREADS = {
    "wind_sd": (1.0, 20.0, "m/s", "the wind speed"),
    "wind_dir_sd_deg": (15.0, 180.0, "deg", "the wind direction"),
    "angle_sd_deg": (1.0, 10.0, "deg", "the launcher elevation"),
    "thrust_sd": (0.05, 0.2, "", "the motor's total impulse, a fraction (certified motors: about 0.05)"),
    "mass_sd": (0.02, 0.2, "", "the dry mass, a fraction"),
    "cd_sd": (0.10, 0.2, "", "the drag coefficient, a fraction"),
}
#: a draw further than this many standard deviations from the mean is drawn again
TRUNCATE = 4.0
#: flights per compiled batch (a Dask task)
CHUNK = 250
#: the ellipses reported: k sigma
SIGMAS = (1, 2)


def inside_fraction(k: float) -> float:
    """The share of a two-dimensional normal inside its k-sigma ellipse: 1 - exp(-k^2 / 2)."""
    return 1.0 - math.exp(-0.5 * k * k)


@dataclass
class Dispersion:
    """Landing points (m; x along the mean wind axis, + upwind, the wind blowing toward -x; y across it)
    with each landed flight's draws, and the ellipses of their mean and covariance."""

    samples: int
    seed: int
    points: np.ndarray
    apogee_m: np.ndarray
    draws: dict = field(default_factory=dict)
    spreads: dict = field(default_factory=dict)

    def __post_init__(self):
        self.points = np.asarray(self.points, float)
        self.mean = self.points.mean(axis=0)
        self.cov = np.cov(self.points.T)

    @property
    def landed(self) -> int:
        return int(self.points.shape[0])

    def ellipse(self, k: float = 1.0):
        """(semi-major, semi-minor, angle of the major axis from +x toward +y in deg, in (-90, 90]) of
        the k-sigma ellipse."""
        vals, vecs = np.linalg.eigh(self.cov)
        vals = np.clip(vals, 0.0, None)
        ang = math.degrees(math.atan2(vecs[1, 1], vecs[0, 1]))
        if ang > 90.0:
            ang -= 180.0
        if ang <= -90.0:
            ang += 180.0
        return k * math.sqrt(vals[1]), k * math.sqrt(vals[0]), ang

    def outline(self, k: float = 1.0, n: int = 121) -> np.ndarray:
        """The k-sigma ellipse as n points (x, y) around it, closed (the plot's and the web page's curve)."""
        major, minor, ang = self.ellipse(k)
        th = np.linspace(0.0, 2.0 * np.pi, n)
        c, s = math.cos(math.radians(ang)), math.sin(math.radians(ang))
        u, v = major * np.cos(th), minor * np.sin(th)
        return np.column_stack([self.mean[0] + u * c - v * s, self.mean[1] + u * s + v * c])

    def inside(self, k: float) -> float:
        """The share of the landing points inside the k-sigma ellipse."""
        dev = self.points - self.mean
        d2 = np.einsum("ij,jk,ik->i", dev, np.linalg.pinv(self.cov), dev)
        return float(np.mean(d2 <= k * k))

    def summary(self) -> dict:
        """The figures a range safety officer asks for: the mean landing point, the largest distance
        from the pad, the ellipses' axes and orientation, and how many flights each holds."""
        d = np.hypot(self.points[:, 0], self.points[:, 1])
        mx, my = (float(v) for v in self.mean)
        out = {"samples": self.samples, "landed": self.landed, "seed": self.seed,
               "mean_landing_x_m": mx, "mean_landing_y_m": my, "mean_landing_distance_m": math.hypot(mx, my),
               "max_distance_from_pad_m": float(d.max()), "distance_95pct_m": float(np.percentile(d, 95)),
               "ellipse_angle_deg": self.ellipse(1)[2]}
        for k in SIGMAS:
            major, minor, _ = self.ellipse(k)
            out[f"ellipse_{k}sigma_semi_major_m"] = major
            out[f"ellipse_{k}sigma_semi_minor_m"] = minor
            out[f"inside_{k}sigma"] = self.inside(k)
        out["mean_apogee_m"] = float(np.mean(self.apogee_m))
        out["sd_apogee_m"] = float(np.std(self.apogee_m, ddof=1))
        out.update(self.spreads)
        return out

    def rows(self) -> list[dict]:
        """One row a landed flight: its landing point, apogee and draws."""
        names = list(self.draws)
        return [{"x_m": float(p[0]), "y_m": float(p[1]), "apogee_m": float(a),
                 **{n: float(self.draws[n][i]) for n in names}}
                for i, (p, a) in enumerate(zip(self.points, self.apogee_m))]


def check_spreads(base: RocketParams, spreads: dict) -> dict:
    """The spreads, each a finite number in its range (one line naming the first that is not)."""
    out = {}
    for name, v in spreads.items():
        if name not in SPREADS:
            raise InputError(name, v, "a spread's name: one of " + ", ".join(SPREADS))
        _, hi, unit, what = SPREADS[name]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (0.0 <= v <= hi):
            raise InputError(name, v, f"a standard deviation of {what} in [0, {hi:g}]{' ' + unit if unit else ''}")
        out[name] = float(v)
    for name, (default, *_rest) in SPREADS.items():
        out.setdefault(name, default)
    reach = TRUNCATE * out["angle_sd_deg"]
    if not (1.0 <= base.angle_deg - reach and base.angle_deg + reach <= 179.0):
        raise InputError("angle_sd_deg", out["angle_sd_deg"], f"at most {min(base.angle_deg - 1, 179 - base.angle_deg) / TRUNCATE:.3g} "
                         f"deg (the launcher at {base.angle_deg:g} deg, elevations 1-179 deg to {TRUNCATE:g} sd)")
    if out["wind_sd"] > 0.0 and base.wind_profile is not None:
        raise InputError("wind_sd", out["wind_sd"], "0 with a wind profile (its table gives the wind)")
    if abs(base.wind_mps) + TRUNCATE * out["wind_sd"] > 50.0:
        raise InputError("wind_sd", out["wind_sd"], f"at most {(50 - abs(base.wind_mps)) / TRUNCATE:.3g} m/s "
                         f"(wind {base.wind_mps:g} m/s, winds up to 50 m/s to {TRUNCATE:g} sd)")
    if base.thrust_scale * (1.0 + TRUNCATE * out["thrust_sd"]) > 3.0:
        raise InputError("thrust_sd", out["thrust_sd"], "a spread keeping thrust_scale within 0.1-3")
    return out


def _normal(rng, n, sd):
    """n normal draws of standard deviation sd, each within TRUNCATE sd (drawn again beyond)."""
    z = rng.standard_normal(n)
    while True:
        bad = np.abs(z) > TRUNCATE
        if not bad.any():
            return sd * z
        z[bad] = rng.standard_normal(int(bad.sum()))


def draw(base: RocketParams, samples: int, seed: int, sp: dict) -> dict:
    """Each flight's draws (arrays): wind, its direction, elevation and the three multipliers."""
    rng = np.random.default_rng(seed)
    out = {"wind_mps": base.wind_mps + _normal(rng, samples, sp["wind_sd"]),
           "wind_dir_deg": _normal(rng, samples, sp["wind_dir_sd_deg"]),
           "angle_deg": base.angle_deg + _normal(rng, samples, sp["angle_sd_deg"]),
           "thrust_scale": 1.0 + _normal(rng, samples, sp["thrust_sd"]),
           "mass_scale": 1.0 + _normal(rng, samples, sp["mass_sd"]),
           "cd_scale": 1.0 + _normal(rng, samples, sp["cd_sd"])}
    if base.wind_turbulence > 0.0:
        out["wind_seed"] = rng.integers(0, 2**31 - 1, samples).astype(float)
    return out


def _pack_one(base: RocketParams, dr: dict, i: int, design: bool, motor):
    kw = {"angle_deg": float(dr["angle_deg"][i]), "thrust_scale": base.thrust_scale * float(dr["thrust_scale"][i])}
    if base.wind_profile is None:
        kw["wind_mps"] = float(dr["wind_mps"][i])
    if "wind_seed" in dr:
        kw["wind_seed"] = int(dr["wind_seed"][i])
    if not design:
        kw["dry_mass_kg"] = base.dry_mass_kg * float(dr["mass_scale"][i])
    pk = MODEL.pack(base.replace(**kw))
    p, tab, cs = pk.p.copy(), pk.tab.copy(), float(dr["cd_scale"][i])
    if not design:
        p[CDA] *= cs
        return p, pk.y0, tab
    motors = p[THRUST_SCALE] / kw["thrust_scale"] * motor.total_kg
    loaded = (p[M_LOADED] - motors) * float(dr["mass_scale"][i]) + motors
    tab[:, C_INERTIA] *= loaded / p[M_LOADED]
    p[M_LOADED] = loaded
    if p[CD_FIXED] > 0.0:
        p[CD_FIXED] *= cs
    else:
        tab[:, C_CD_OFF] *= cs
        tab[:, C_CD_ON] *= cs
    return p, pk.y0, tab


def pack_draws(base: RocketParams, dr: dict):
    """The batch's arrays: P (one row a flight, padded), Y0 and the tables (one, or a stack of one a flight)."""
    n = len(dr["wind_mps"])
    design = base.design is not None and not base.classic
    motor = motor_of(base)
    packs = [_pack_one(base, dr, i, design, motor) for i in range(n)]
    P = np.zeros((n, max(p.size for p, _, _ in packs)))
    for i, (p, _, _) in enumerate(packs):
        P[i, :p.size] = p
    tab0 = packs[0][2]
    if all(t.shape == tab0.shape and np.array_equal(t, tab0) for _, _, t in packs):
        tabs = tab0
    else:
        tabs = np.stack([t for _, _, t in packs])
    return P, np.vstack([y for _, y, _ in packs]), tabs


def run_chunk(task: dict) -> dict:
    """One batch of flights (a Dask task): the figures of each, as arrays."""
    from ...core.batch import run_batch
    from .figures import batch_figures

    out = run_batch(MODEL, task["P"], task["Y0"], task["tab"], task["t1"], method=task["method"], dt=task["dt"])
    figs = batch_figures(out, MODEL)
    return {k: figs[k] for k in ("landing_range_m", "apogee_m", "flight_time_s")}


def tasks(P, Y0, tabs, t1, method, dt, chunk=CHUNK) -> list[dict]:
    """The batches of ``chunk`` flights each."""
    out = []
    for a in range(0, P.shape[0], chunk):
        b = min(a + chunk, P.shape[0])
        out.append({"P": P[a:b], "Y0": Y0[a:b], "tab": tabs if tabs.ndim == 2 else tabs[a:b], "t1": t1,
                    "method": method, "dt": dt})
    return out


def dispersion(base: RocketParams, samples=200, seed=1, method="seed-pc2", dt=0.01, mapper=None,
               chunk=CHUNK, **spreads) -> Dispersion:
    """Monte Carlo landing points of ``samples`` flights drawn around ``base`` (the spreads: SPREADS).

    ``mapper(fn, tasks)``: how the batches run (default: here, one after another; the CLI passes a
    Dask client's map for ``--scheduler``); the result is the same either way."""
    if isinstance(samples, bool) or not isinstance(samples, int) or not 2 <= samples <= 100000:
        raise InputError("samples", samples, "an integer in [2, 100000]")
    sp = check_spreads(base, spreads)
    dr = draw(base, samples, seed, sp)
    P, Y0, tabs = pack_draws(base, dr)
    todo = tasks(P, Y0, tabs, base.t_end_s, method, dt, chunk)
    res = list(mapper(run_chunk, todo)) if mapper is not None else [run_chunk(t) for t in todo]
    x = np.concatenate([r["landing_range_m"] for r in res])
    apogee = np.concatenate([r["apogee_m"] for r in res])
    ok = np.isfinite(x)
    if ok.sum() < 2:
        raise InputError("dispersion", int(ok.sum()), f"at least 2 flights that land within {base.t_end_s:g} s")
    phi = np.radians(dr["wind_dir_deg"])
    pts = np.column_stack([x * np.cos(phi), x * np.sin(phi)])[ok]
    return Dispersion(samples=samples, seed=seed, points=pts, apogee_m=apogee[ok],
                      draws={k: v[ok] for k, v in dr.items()}, spreads=sp)
