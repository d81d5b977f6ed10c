"""The terminal game: raw keys, physics paced to the wall clock, an ANSI HUD.

Physics steps at 1/dt Hz (100 Hz by default) through ``LanderSession.step``
(``core.realtime.Stepper``), paced by ``core.realtime.Pacer``; the HUD is drawn
at 20 Hz.  Keys step the throttle (sticky): terminals send no key-up events.
"""

from __future__ import annotations

import json
import os
import select
import sys
import time

from ..models.lander.hud import hud_lines
from .common import wrote

HUD_HZ = 20.0
ESC = "\x1b"


def draw(out, lines):
    out.write(ESC + "[H" + "".join(line + ESC + "[K\r\n" for line in lines) + ESC + "[J")
    out.flush()


def read_keys(fd, timeout: float) -> list[str]:
    r, _, _ = select.select([fd], [], [], max(timeout, 0.0))
    if not r:
        return []
    data = os.read(fd, 1024).decode("utf-8", "replace")
    keys = []
    i = 0
    while i < len(data):
        if data[i] == ESC and data[i + 1: i + 2] == "[" and i + 2 < len(data):
            keys.append({"A": "up", "B": "down", "C": "right", "D": "left"}.get(data[i + 2], ""))
            i += 3
        elif data[i] == ESC:
            keys.append("q")
            i += 1
        else:
            keys.append(data[i])
            i += 1
    return keys


def apply_key(sess, key) -> str | None:
    """Change the session's inputs for one key; returns "quit" or "pause" for those."""
    v, h, mode, cmd = sess.inputs
    if key in ("q", "\x03"):
        return "quit"
    if key == "p":
        return "pause"
    if key in ("w", "up", "k"):
        if mode == "assist":
            sess.set_vs_command(min(cmd + 0.5, 10.0))
        else:
            sess.set_input(round(v + 0.1, 2), h)
    elif key in ("s", "down", "j"):
        if mode == "assist":
            sess.set_vs_command(max(cmd - 0.5, -5000.0))
        else:
            sess.set_input(round(v - 0.1, 2), h)
    elif key in ("a", "left", "h"):
        sess.set_input(v, round(h + 0.1, 2))
    elif key in ("d", "right", "l"):
        sess.set_input(v, round(h - 0.1, 2))
    elif key == "f":
        sess.set_input(1.0, h)
    elif key == " ":
        sess.set_input(0.0, 0.0)
    elif key == "x":
        sess.set_input(v, 0.0)
    elif key == "m":
        sess.set_mode("manual" if mode == "assist" else "assist",
                      vs_cmd=min(-0.5, round(sess.state()["vspeed_mps"] * 2) / 2) if mode != "assist" else None)
    elif key == "t":
        sess.set_mode("manual" if mode == "autopilot" else "autopilot")
    return None


class RawTerminal:
    def __init__(self, fd):
        self.fd = fd
        self.old = None

    def __enter__(self):
        import termios
        import tty

        self.old = termios.tcgetattr(self.fd)
        tty.setcbreak(self.fd)
        sys.stdout.write(ESC + "[?25l" + ESC + "[2J")
        return self

    def __exit__(self, *exc):
        import termios

        termios.tcsetattr(self.fd, termios.TCSADRAIN, self.old)
        sys.stdout.write(ESC + "[?25h\r\n")
        sys.stdout.flush()


def fly(sess, args, keys=True, title="MOTIONSIM LANDER", replay=None):
    """Fly one session paced to the wall clock; returns False if the pilot quit."""
    from ..core.realtime import Pacer

    fd = sys.stdin.fileno()
    scale = getattr(args, "time_scale", 1.0) or 1.0
    pacer = Pacer(sess.dt, clock=lambda: time.monotonic() * scale)
    paused = False
    next_hud = 0.0
    hud_dt = 1.0 / HUD_HZ
    rows = sorted(replay["inputs"], key=lambda r: r[0]) if replay else []
    ri = 0
    total = replay["steps"] if replay else None
    while not sess.done:
        for k in read_keys(fd, 0.0):
            if k == "q" or k == "\x03":
                sess.abort()
                return False
            if k == "p":
                paused = not paused
                pacer.pause() if paused else pacer.resume()
            elif keys:
                apply_key(sess, k)
        n = pacer.due()
        for _ in range(n):
            if replay:
                while ri < len(rows) and rows[ri][0] <= sess.n_steps:
                    _, v, h, mode, cmd = rows[ri]
                    sess._set(v=float(v), h=float(h), mode=mode, cmd=float(cmd))
                    ri += 1
                if total is not None and sess.n_steps >= total:
                    sess.abort() if replay.get("aborted") else None
                    break
            sess.step(1)
            pacer.advance(1)
            if sess.done:
                break
        now = time.monotonic()
        if now >= next_hud or sess.done:
            draw(sys.stdout, hud_lines(sess, paused, title))
            next_hud = now + hud_dt
        if sess.done:
            break
        wait = min(next_hud - time.monotonic(), sess.dt / scale)
        read_wait = max(wait, 0.001)
        r, _, _ = select.select([fd], [], [], read_wait)
    return True


def finish(sess, args, log=True):
    """The summary of a finished flight; writes --record and the logbook entry (the CLI and the game)."""
    from .. import logbook

    summary = sess.result()
    summary["method"] = sess.method
    summary["dt_s"] = sess.dt
    if args.record:
        from ..io import atomic_write

        atomic_write(args.record, json.dumps(sess.record, indent=1))
        wrote(args.record)
    if getattr(args, "plot", None) and sess.keep_track:
        plot_track(sess, args.plot)
        wrote(args.plot)
    fid = None
    if log and not args.no_logbook and sess.done:
        try:
            fid = logbook.add_flight(summary, sess.record, mode=sess.inputs[2])
        except logbook.LogbookError as exc:  # the flight's result stands: the logbook's problem is one line
            print(f"logbook not written: {exc}", file=sys.stderr)
        else:
            summary["logbook_id"] = fid
    return summary


def play(prm, dt, args) -> int:
    from ..models.lander import LanderSession, make_scenario

    fd = sys.stdin.fileno()
    mode = "autopilot" if prm.autopilot else ("assist" if prm.assist else "manual")
    with RawTerminal(fd):
        while True:
            sess = LanderSession(prm, dt=dt, mode=mode, keep_track=bool(getattr(args, "plot", None)))
            flown = fly(sess, args)
            summary = finish(sess, args, log=True)
            lines = hud_lines(sess, title="MOTIONSIM LANDER")
            lines += ["", "VERDICT: " + summary["outcome"].upper() + "   " + summary["message"]]
            if summary.get("touchdown_speed_mps") is not None:
                lines.append(f"touchdown {summary['touchdown_speed_mps']:.2f} m/s, range {summary['range_m']:.1f} m, "
                             f"fuel left {summary['fuel_left_kg']:.1f} kg, time {summary['flight_time_s']:.2f} s, "
                             f"score {summary['score']}" + (f", logbook #{summary['logbook_id']}" if summary.get("logbook_id") else ""))
            lines.append("r: fly again (new start)   q: quit")
            draw(sys.stdout, lines)
            if not flown:
                break
            key = None
            while key not in ("r", "q", "\x03"):
                ks = read_keys(fd, 1.0)
                key = ks[0] if ks else None
            if key != "r":
                break
            if prm.scenario in ("fair", "classic"):
                import random

                prm = make_scenario(prm.scenario, random.SystemRandom().randrange(2**31)).replace(
                    gravity_mps2=prm.gravity_mps2, body=prm.body, autopilot=prm.autopilot, assist=prm.assist)
    return 0


def play_replay(rec, args) -> int:
    from ..models.lander import LanderParams, LanderSession

    sess = LanderSession(LanderParams(**rec["params"]), dt=rec["dt"], method=rec.get("method", "semi-implicit-euler"),
                         keep_track=bool(getattr(args, "plot", None)))
    fd = sys.stdin.fileno()
    with RawTerminal(fd):
        fly(sess, args, keys=False, title="MOTIONSIM LANDER (REPLAY)", replay=rec)
        s = sess.result()
        lines = hud_lines(sess, title="MOTIONSIM LANDER (REPLAY)") + ["", "VERDICT: " + s["outcome"].upper() + "   " + s["message"]]
        draw(sys.stdout, lines)
    return 0


def plot_track(sess, path):
    """Altitude, vertical and horizontal speed and fuel against time, from the flight's track."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from ..io import save_figure

    tr = np.array(sess.track)
    t, alt, vs, hs, mass = tr[:, 0], tr[:, 1], tr[:, 3], tr[:, 4], tr[:, 5]
    if sess.touchdown is not None:  # the last step ends below the surface: end at the touchdown instead
        t_td, st = sess.touchdown
        t, alt, vs, hs, mass = (np.append(a[:-1], v) for a, v in
                                ((t, t_td), (alt, st["altitude"]), (vs, st["vspeed"]), (hs, st["hspeed"]), (mass, st["mass"])))
    fuel = np.maximum(mass - sess.params.dry_kg, 0.0)
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(7, 7))
    ax[0].plot(t, alt)
    ax[0].set_ylabel("altitude (m)")
    ax[1].plot(t, vs, label="vertical (up +)")
    ax[1].plot(t, hs, label="horizontal (left +)")
    ax[1].set_ylabel("speed (m/s)")
    ax[1].legend()
    ax[2].plot(t, fuel)
    ax[2].set_ylabel("fuel (kg)")
    ax[2].set_xlabel("time (s)")
    for a in ax:
        a.grid(alpha=0.3)
    s = sess.result()
    fig.suptitle(f"lander, scenario {s['scenario']}: {s['outcome']}")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
