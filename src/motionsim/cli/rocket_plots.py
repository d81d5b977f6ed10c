"""The rocket's plots for ``--plot``: a flight, a design's flight (its side view with CG and CP,
Cd against Mach), the best-angle study and the dispersion's landing ellipse.  Plots only: every
number comes from the model."""

from __future__ import annotations

import math

from ..core.labels import tidy


def _fmt(v):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{tidy(v) + 0.0:.4g}"
    return str(v)


def plot_design_flight(res, prm, path):
    """The design's side view with its CG and CP (as OpenRocket's design view), its Cd against Mach,
    and the flight."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import save_figure
    from ..models import rocket as R
    from ..models.rocket.design.drawing import side_view
    from ..models.rocket.design.flight import aero_of, design_for

    d = design_for(prm)
    view = side_view(d.rocket, R.motor_of(prm))
    aero = aero_of(d, prm.site_altitude_m, prm.atmosphere == "isa")
    s = res.summary
    fig = plt.figure(figsize=(12, 9))
    grid = fig.add_gridspec(3, 2, height_ratios=[1.0, 1.3, 1.3])
    side = fig.add_subplot(grid[0, :])
    draw_side_view(side, view, s["cg_m"], s["cp_m"])
    side.set_title(f"{d.rocket.name}: stability {s['margin_launch_cal']:.2f} cal at launch, "
                   f"{_fmt(s['margin_rod_cal'])} cal at rod exit")
    cd = fig.add_subplot(grid[1, 0])
    top = max(1.0, 1.2 * (s.get("max_mach") or 0.0))
    sel = aero.machs <= top
    cd.plot(aero.machs[sel], aero.cd_off[sel], label="Cd, motor off")
    cd.plot(aero.machs[sel], aero.cd_on[sel], label="Cd, motor burning", lw=0.8)
    cd.plot(aero.machs[sel], aero.cd_friction[sel], ":", label="friction")
    cd.plot(aero.machs[sel], aero.cd_pressure[sel], ":", label="pressure")
    cd.plot(aero.machs[sel], aero.cd_base[sel], ":", label="base")
    cd.set_xlabel("Mach number")
    cd.set_ylabel("drag coefficient")
    cd.legend(fontsize=7)
    cd.grid(alpha=0.3)
    alt = fig.add_subplot(grid[1, 1])
    alt.plot(res.t, res["z"], label="sustainer" if getattr(res, "stage_flights", None) else None)
    flights = getattr(res, "stage_flights", {}) or {}
    for k, r in sorted(flights.items()):  # each separated stage's own flight
        alt.plot(r.t, r["z"], lw=0.8, label=f"stage {k}")
    if flights:
        alt.legend(fontsize=7)
    alt.set_xlabel("t [s]")
    alt.set_ylabel("altitude [m]")
    alt.grid(alpha=0.3)
    spd = fig.add_subplot(grid[2, 0])
    spd.plot(res.t, res["speed"], label="ground speed")
    spd.plot(res.t, res["airspeed"], label="airspeed", lw=0.8)
    spd.set_xlabel("t [s]")
    spd.set_ylabel("speed [m/s]")
    spd.legend(fontsize=7)
    spd.grid(alpha=0.3)
    arc = fig.add_subplot(grid[2, 1])
    arc.plot(res["x"], res["z"])
    for k, r in sorted(flights.items()):
        arc.plot(r["x"], r["z"], lw=0.8)
    arc.set_xlabel("range x [m] (+ upwind)")
    arc.set_ylabel("altitude z [m]")
    arc.set_aspect("equal", adjustable="datalim")
    arc.grid(alpha=0.3)
    fig.suptitle(f"rocket flight: apogee {s['apogee_m']:.1f} m, max speed {s['max_speed_mps']:.1f} m/s")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)


def draw_side_view(ax, view, cg, cp):
    """The side view's shapes on a matplotlib axis, with OpenRocket's CG (blue) and CP (red) marks."""
    from matplotlib.patches import Polygon

    for sh in view["shapes"]:
        inner = sh["inner"]
        ax.add_patch(Polygon(sh["points"], closed=True, fill=not inner, facecolor="#d9d4c7",
                             edgecolor="#555" if inner else "#222", lw=0.6 if inner else 1.0,
                             ls="--" if inner else "-", zorder=1 if not inner else 2,
                             alpha=1.0 if not inner else 0.8))
    r = max([abs(pt[1]) for sh in view["shapes"] for pt in sh["points"]] + [view["radius_m"]])
    ax.plot([cg], [0], marker="o", ms=11, mfc="none", mec="#1f5fbf", mew=2, zorder=5, label=f"CG {cg:.3f} m")
    ax.plot([cp], [0], marker="o", ms=11, mfc="#d62728", mec="#d62728", alpha=0.7, zorder=5, label=f"CP {cp:.3f} m")
    x1 = max([pt[0] for sh in view["shapes"] for pt in sh["points"]] + [view["length_m"]])
    ax.set_xlim(-0.02 * x1, 1.02 * x1)
    ax.set_ylim(-1.3 * r, 1.3 * r)
    ax.set_aspect("equal")
    ax.set_xlabel("from the nose tip [m]")
    ax.legend(loc="upper right", fontsize=8)


def plot_flight(res, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import save_figure

    fig, ax = plt.subplots(2, 2, figsize=(10, 7))
    ax[0, 0].plot(res["x"], res["z"])
    for e in res.events:
        ax[0, 0].plot(e.state["x"], e.state["z"], "o", ms=4)
        ax[0, 0].annotate(e.name, (e.state["x"], e.state["z"]), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax[0, 0].set_xlabel("range x [m] (+ upwind)")
    ax[0, 0].set_ylabel("altitude z [m]")
    ax[0, 0].set_aspect("equal", adjustable="datalim")
    ax[0, 1].plot(res.t, res["z"])
    ax[0, 1].set_ylabel("altitude [m]")
    ax[1, 0].plot(res.t, res["speed"], label="ground speed")
    ax[1, 0].plot(res.t, res["airspeed"], label="airspeed", lw=0.8)
    ax[1, 0].legend()
    ax[1, 0].set_ylabel("speed [m/s]")
    ax[1, 1].plot(res.t, res["alpha"])
    ax[1, 1].set_ylabel("angle of attack [deg]")
    for a in (ax[0, 1], ax[1, 0], ax[1, 1]):
        a.set_xlabel("t [s]")
        a.grid(alpha=0.3)
    ax[0, 0].grid(alpha=0.3)
    fig.suptitle(f"rocket flight: apogee {res.summary['apogee_m']:.1f} m")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)

def plot_best_angle(base, rows, path, method, dt):
    """Figure 3 of the article: (a) trajectories without wind, (b) 90 deg launches in wind,
    (c) trajectories in the strongest wind, the best elevation drawn bold."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..io import save_figure
    from ..models import rocket as R

    def traj(**kw):
        r = R.run(base.replace(parachute_diameter_m=None, **kw), method=method, dt=dt)
        return r["x"], r["z"]

    wmax = max(r.wind_mps for r in rows)
    best_max = max(rows, key=lambda r: r.wind_mps)
    fig, ax = plt.subplots(1, 3, figsize=(15, 5.2), sharey=True)
    for a in (90, 85, 80, 75, 70):
        x, z = traj(angle_deg=float(a), wind_mps=0.0)
        ax[0].plot(x, z, label=f"{a} deg")
    ax[0].set_title("(a) trajectories with no wind")
    for r in rows:
        x, z = traj(angle_deg=90.0, wind_mps=r.wind_mps)
        ax[1].plot(x, z, label=f"wind {r.wind_mps:g} m/s")
    ax[1].set_title("(b) 90 deg launch with wind")
    angles = sorted({90.0, 95.0, 100.0, 105.0, 85.0, best_max.best_angle_deg})
    for a in angles:
        x, z = traj(angle_deg=float(a), wind_mps=wmax)
        bold = abs(a - best_max.best_angle_deg) < 1e-9
        ax[2].plot(x, z, lw=2.6 if bold else 1.0, label=f"{a:g} deg" + (" (best)" if bold else ""))
    ax[2].set_title(f"(c) trajectories with {wmax:g} m/s wind")
    for a in ax:
        a.axhline(0, color="0.5", lw=0.6)
        a.set_xlabel("range x [m] (wind blows toward -x)")
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    ax[0].set_ylabel("altitude z [m]")
    txt = "; ".join(f"{r.wind_mps:g} m/s: {r.best_angle_deg:.1f} deg" for r in rows)
    fig.suptitle("best launcher elevation (deg from horizontal, > 90 leans downwind): " + txt, fontsize=9)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)

def plot_dispersion(d, path):
    """The landing points on a map of the field: the pad, range rings, the wind's arrow, the mean
    landing point and the 1- and 2-sigma ellipses (all from the study :class:`~motionsim.models.rocket.
    dispersion.Dispersion`)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from ..io import save_figure

    s = d.summary()
    th = np.linspace(0, 2 * np.pi, 241)
    fig, ax = plt.subplots(figsize=(11, 7.5))
    reach = max(s["max_distance_from_pad_m"], 1.0)
    ring = float(10 ** math.floor(math.log10(reach / 3)))
    ring *= 5 if reach / ring > 15 else 2 if reach / ring > 6 else 1
    for r in np.arange(ring, reach + ring, ring):
        ax.plot(r * np.cos(th), r * np.sin(th), color="0.8", lw=0.7, zorder=0)
        ax.annotate(f"{r:g} m", (r * math.cos(math.radians(100)), r * math.sin(math.radians(100))), fontsize=7,
                    color="0.5")
    ax.scatter(d.points[:, 0], d.points[:, 1], s=6, alpha=0.5, color="#1f5fbf", label=f"{d.landed} landings")
    styles = {1: ("#d62728", 0.18), 2: ("#ff7f0e", 0.10)}
    for k in (1, 2):
        major, minor, _ = d.ellipse(k)
        ex, ey = d.outline(k, 241).T
        color, alpha = styles[k]
        ax.fill(ex, ey, color=color, alpha=alpha, zorder=1)
        ax.plot(ex, ey, color=color, lw=1.6, label=f"{k}-sigma ellipse: {major:.0f} x {minor:.0f} m,\n"
                f"holds {s[f'inside_{k}sigma']:.0%} of landings")
    ax.plot(*d.mean, "kx", ms=10, mew=2, label=f"mean landing point,\n{s['mean_landing_distance_m']:.0f} m from the pad")
    ax.plot(0, 0, "k^", ms=10, label="launch pad")
    far = int(np.argmax(np.hypot(d.points[:, 0], d.points[:, 1])))
    ax.plot(*d.points[far], "o", mfc="none", mec="k", ms=9,
            label=f"farthest landing: {s['max_distance_from_pad_m']:.0f} m")
    wind = float(np.mean(d.draws.get("wind_mps", [0.0]))) if d.draws else 0.0
    if wind:
        ax.annotate("", xy=(0.80, 0.92), xytext=(0.95, 0.92), xycoords="axes fraction",
                    arrowprops={"arrowstyle": "-|>", "color": "0.2", "lw": 2})
        ax.text(0.875, 0.95, f"wind {wind:.1f} m/s", transform=ax.transAxes, ha="center", fontsize=8)
    ax.set_xlabel("x [m] along the mean wind (+ upwind; the wind blows toward -x)")
    ax.set_ylabel("y [m] across the wind")
    lo = np.minimum(d.points.min(axis=0), 0.0)
    hi = np.maximum(d.points.max(axis=0), 0.0)
    mid, half = (lo + hi) / 2, 0.55 * float(np.max(hi - lo)) + 1.0
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_aspect("equal", adjustable="box")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    ax.set_title(f"where it lands: {d.landed} of {d.samples} flights, seed {d.seed}; major axis "
                 f"{s['ellipse_angle_deg']:.0f} deg from +x", fontsize=10)
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
