"""Questions the suspension answers directly: part 2's vehicle classes, variants over one road, a spring/damper grid.

Each variant or grid point is one :func:`.ride.run_ride`, all at one common step so that they compare
sample by sample.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ...core.errors import InputError
from .ride import auto_step, model_for, run_ride

# ---------------------------------------------------------------------------
# vehicles (part 2, table 1)
# ---------------------------------------------------------------------------


def vehicles() -> dict:
    from ...data import read_csv

    return {r["vehicle"]: (float(r["spring_npm"]), float(r["damping_nspm"]), r["example"]) for r in read_csv("vehicles.csv")}


def vehicle_values(name: str, heavy_duty=False, front=False):
    """(spring N/m, damping N s/m) of a vehicle class of table 1, +20 % heavy duty, -20 % front wheel."""
    table = vehicles()
    if name not in table:
        raise InputError("vehicle", name, "one of " + ", ".join(table))
    k, c, _ = table[name]
    f = (1.2 if heavy_duty else 1.0) * (0.8 if front else 1.0)
    return k * f, c * f


def apply_vehicle(prm, name, heavy_duty=False, front=False):
    """Parameters with a vehicle class's spring and damper (the half car: the front axle -20 %)."""
    k, c = vehicle_values(name, heavy_duty, front)
    if model_for(prm).kind == "half":
        if front:
            raise InputError("front", True, "single or quarter models (the half car has both axles; its front is -20 % already)")
        kf, cf = vehicle_values(name, heavy_duty, True)
        return prm.replace(spring_npm=k, damper_nspm=c, spring_front_npm=kf, damper_front_nspm=cf, spring_rear_npm=k, damper_rear_nspm=c)
    return prm.replace(spring_npm=k, damper_nspm=c)


# ---------------------------------------------------------------------------
# questions answered directly: variants and a spring/damper grid
# ---------------------------------------------------------------------------


@dataclass
class Variant:
    label: str
    params: object
    result: object = None

    @property
    def summary(self):
        return self.result.summary if self.result is not None else {}


def variants(base, names=None, heavy_duty=False, load=None, front=False):
    """Variants over the same road: each vehicle class, heavy duty or not, with a load or not.

    names: vehicle classes of table 1, or "base" for the car given by ``base`` itself (listing
    2's by default; heavy duty is then its spring and damper +20 %). None: the base car and
    every class.
    """
    table = vehicles()
    names = list(names) if names else ["base", *table]
    out = []
    for nm in names:
        if nm != "base" and nm not in table:
            raise InputError("vehicle", nm, "base or one of " + ", ".join(table))
        for hd in ([False, True] if heavy_duty else [False]):
            if nm == "base":
                f = 1.2 if hd else 1.0
                prm = _scale_base(base, f * (0.8 if front else 1.0))
                label = "base car" + (" heavy-duty" if hd else "") + (" front" if front else "")
            else:
                prm = apply_vehicle(base, nm, hd, front)
                label = nm + (" heavy-duty" if hd else "") + (" front" if front else "")
            out.append(Variant(label, prm))
            if load:
                out.append(Variant(f"{label} +{load:g} kg load", prm.replace(load_kg=load)))
    return out


def _scale_base(prm, f):
    if f == 1.0:
        return prm
    kw = {"spring_npm": prm.spring_npm * f, "damper_nspm": prm.damper_nspm * f}
    for k in ("spring_front_npm", "spring_rear_npm", "damper_front_nspm", "damper_rear_nspm"):
        v = getattr(prm, k, None)
        if v is not None:
            kw[k] = v * f
    return prm.replace(**kw)


def common_step(prms, method_name):
    """One step for a set of runs (the shortest of their automatic steps), so they compare sample by sample."""
    steps = []
    for prm in prms:
        model = model_for(prm)
        pk = model.pack(prm)
        steps.append(auto_step(model, pk, method_name, prm.speed_mps))
    return min(steps)


def describe_variants(prms, method, dt) -> str:
    """What a comparison runs, in one line: ``motionsim suspension compare`` prints it and the web's
    compare page shows it.  Table 1 gives each class a spring and a damper, not a mass: every class
    rides on the base car's body, and the line says which."""
    base = prms[0]
    masses = sorted({p.body_mass_kg for p in prms})
    loads = sorted({p.load_kg for p in prms if p.load_kg})
    body = " or ".join(f"{m:g}" for m in masses) + " kg"
    kind = {"single": "single-mass car", "quarter": "quarter car", "half": "half car"}.get(model_for(base).kind, "car")
    return (f"{len(prms)} variants of the {kind} over road {base.road} at {base.speed_mps:g} m/s; "
            f"every class on the base car's {body} body (table 1 gives springs and dampers, no masses)"
            + (f", loads {', '.join(f'{v:g}' for v in loads)} kg" if loads else "")
            + f"; {method}, dt {dt:g} s, one step for all")


def compare(vs, method="rk4", dt=None):
    """Run every variant; returns them ranked by weighted r.m.s. acceleration (best first)."""
    dt = common_step([v.params for v in vs], method) if dt is None else dt
    for v in vs:
        v.result = run_ride(v.params, method=method, dt=dt)
    return sorted(vs, key=lambda v: v.summary["weighted_rms_accel_mps2"])


#: most values of a tuning grid's axis (100 x 100 = 10,000 runs at most)
MAX_GRID = 100


def grid_values(spec, base, default_lo, default_hi, n_default, name):
    """lo:hi:n (geometric) or a comma list; default base x [default_lo, default_hi]."""
    if spec is None:
        return list(np.geomspace(base * default_lo, base * default_hi, n_default))
    try:
        if ":" in spec:
            lo, hi, n = spec.split(":")
            lo, hi, n = float(lo), float(hi), int(n)
            if not (0 < lo <= hi and 1 <= n <= MAX_GRID and math.isfinite(hi)):
                raise ValueError
            return list(np.geomspace(lo, hi, n)) if n > 1 else [lo]
        vals = [float(v) for v in spec.split(",")]
        if len(vals) > MAX_GRID or any(not (math.isfinite(v) and v >= 0) for v in vals):
            raise ValueError
        return vals
    except ValueError:
        raise InputError(name, spec, f"lo:hi:n (geometric grid, 0 < lo <= hi, n <= {MAX_GRID}) or a comma list of at "
                         f"most {MAX_GRID} values >= 0") from None


def tune(base, springs, dampers, travel_limit, method="rk4", dt=None):
    """Grid search: the (spring, damper) minimising weighted r.m.s. acceleration with max travel <= travel_limit.

    The half car gets the same spring and damper on both axles. Returns
    (best row or None, all rows); a row: spring, damper, natural frequency,
    damping ratio, weighted rms, max travel, feasible.
    """
    half = model_for(base).kind == "half"

    def with_kc(k, c):
        if half:
            return base.replace(spring_npm=k, damper_nspm=c, spring_front_npm=None, spring_rear_npm=None,
                                damper_front_nspm=None, damper_rear_nspm=None)
        return base.replace(spring_npm=k, damper_nspm=c)

    prms = [with_kc(k, c) for k in springs for c in dampers]
    dt = common_step(prms, method) if dt is None else dt
    rows = []
    for prm in prms:
        r = run_ride(prm, method=method, dt=dt)
        s = r.summary
        rows.append({
            "spring_npm": prm.spring_npm, "damper_nspm": prm.damper_nspm,
            "natural_frequency_hz": s["natural_frequency_hz"], "damping_ratio": s["damping_ratio"],
            "weighted_rms_accel_mps2": s["weighted_rms_accel_mps2"], "max_travel_m": s["max_travel_m"],
            "time_off_road_s": s["time_off_road_s"],
            "feasible": s["max_travel_m"] <= travel_limit,
        })
    ok = [r for r in rows if r["feasible"]]
    best = min(ok, key=lambda r: r["weighted_rms_accel_mps2"]) if ok else None
    return best, rows, dt
