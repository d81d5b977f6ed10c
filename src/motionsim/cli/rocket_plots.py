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
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from ..io import save_figure

    major, minor, ang = d.ellipse
    th = np.linspace(0, 2 * np.pi, 200)
    c, s = math.cos(math.radians(ang)), math.sin(math.radians(ang))
    ex = d.mean[0] + major * np.cos(th) * c - minor * np.sin(th) * s
    ey = d.mean[1] + major * np.cos(th) * s + minor * np.sin(th) * c
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.scatter(d.points[:, 0], d.points[:, 1], s=8, alpha=0.6, label="landing points")
    ax.plot(ex, ey, "r-", label=f"{d.level:.0%} ellipse")
    ax.plot(0, 0, "k^", ms=9, label="launch pad")
    ax.set_xlabel("x [m] (wind blows toward -x)")
    ax.set_ylabel("y [m]")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title(f"dispersion: {d.samples} flights, seed {d.seed}")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
