"""The terminal game: raw keys, physics paced to the wall clock, an ANSI HUD.

Physics steps at 1/dt Hz (100 Hz by default) through ``LanderSession.step``
(``core.realtime.Stepper``), paced by ``core.realtime.Pacer``; the HUD is drawn
at 20 Hz.  Keys step the throttle (sticky): terminals send no key-up events.
The keys are the key map shared with the web page (``models/lander/keys.py``).
A flight starts with a "ready" screen and a countdown; the bell rings as LOW FUEL
comes on; the verdict offers the same start again, a new start, or quit.
"""

from __future__ import annotations

import json
import os
import select
import sys
import time

from ..models.lander.hud import hud_lines
from ..models.lander.keys import KEYMAP, action_of_terminal_key, shown
from .common import wrote

HUD_HZ = 20.0
ESC = "\x1b"
BELL = "\a"
COUNTDOWN_S = 3.0  # s of the "ready" countdown before the clock runs (wall seconds times --time-scale)


def keys_of(action) -> str:
    return "/".join(shown(k) for k in KEYMAP[action][:2])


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
    """Change the session's inputs for one key (the key map of models/lander/keys.py); returns the
    action for those the game loop handles ("quit", "pause", "abort"), else None."""
    act = action_of_terminal_key(key)
    if key == "\x03":
        act = "quit"
    if act in ("quit", "pause", "abort"):
        return act
    v, h, mode, cmd = sess.inputs
    if act == "throttle_up":
        if mode == "assist":
            sess.set_vs_command(min(cmd + 0.5, 10.0))
        else:
            sess.set_input(round(v + 0.1, 2), h)
    elif act == "throttle_down":
        if mode == "assist":
            sess.set_vs_command(max(cmd - 0.5, -5000.0))
        else:
            sess.set_input(round(v - 0.1, 2), h)
    elif act == "side_left":
        sess.set_input(v, round(h + 0.1, 2))
    elif act == "side_right":
        sess.set_input(v, round(h - 0.1, 2))
    elif act == "full_throttle":
        sess.set_input(1.0, h)
    elif act == "cut_throttle":
        sess.set_input(0.0, h)
    elif act == "cut_side":
        sess.set_input(v, 0.0)
    elif act == "assist":
        sess.set_mode("manual" if mode == "assist" else "assist",
                      vs_cmd=min(-0.5, round(sess.state()["vspeed_mps"] * 2) / 2) if mode != "assist" else None)
    elif act == "autopilot":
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


def ready(sess, args, title="MOTIONSIM LANDER") -> bool:
    """The "ready" screen, then a countdown: the clock runs only after it.  False if the pilot quit."""
    fd = sys.stdin.fileno()
    scale = getattr(args, "time_scale", 1.0) or 1.0
    draw(sys.stdout, hud_lines(sess, title=title) + ["", f"READY?  press any key to start the countdown, "
                                                         f"{keys_of('quit')} to quit"])
    while True:
        ks = read_keys(fd, 1.0)
        if any(action_of_terminal_key(k) == "quit" or k == "\x03" for k in ks):
            return False
        if ks:
            break
    end = time.monotonic() + COUNTDOWN_S / scale
    while (left := end - time.monotonic()) > 0:
        n = int(left * scale) + 1
        draw(sys.stdout, hud_lines(sess, title=title) + ["", f"READY?  {n} ..."])
        if any(action_of_terminal_key(k) == "quit" or k == "\x03" for k in read_keys(fd, min(left, 0.1))):
            return False
    return True


def fly(sess, args, keys=True, title="MOTIONSIM LANDER", replay=None):  # long: the real-time loop, one piece
    """Fly one session paced to the wall clock; returns "done", "abort" (the flight aborted) or "quit"."""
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
    low = sess.state()["low_fuel"]
    while not sess.done:
        for k in read_keys(fd, 0.0):
            act = "quit" if k == "\x03" else action_of_terminal_key(k)
            if act in ("quit", "abort"):
                sess.abort()
                return act
            if act == "pause":
                paused = not paused
                pacer.pause() if paused else pacer.resume()
            elif keys and not paused:
                apply_key(sess, k)
                if sess.notice:
                    sys.stdout.write(BELL)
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
            st = sess.state()
            if st["low_fuel"] and not low:
                sys.stdout.write(BELL)  # the low-fuel bell, once as the warning comes on
            low = st["low_fuel"]
            draw(sys.stdout, hud_lines(sess, paused, title))
            next_hud = now + hud_dt
        if sess.done:
            break
        wait = min(next_hud - time.monotonic(), sess.dt / scale)
        read_wait = max(wait, 0.001)
        r, _, _ = select.select([fd], [], [], read_wait)
    return "done"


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
    if log and not args.no_logbook and sess.done:
        kind = "assisted" if summary["assisted"] else "manual"
        mode = "manual" if kind == "manual" else ("autopilot" if summary["autopilot"] else "assist")
        try:
            best = logbook.best_score(kind)
            summary["logbook_id"] = logbook.add_flight(summary, sess.record, mode=mode)
        except logbook.LogbookError as exc:  # the flight's result stands: the logbook's problem is one line
            print(f"logbook not written: {exc}", file=sys.stderr)
        else:
            summary["new_record"] = logbook.is_new_record(summary, kind, best)
            summary["previous_best"] = best
    return summary


def verdict_lines(sess, summary, title="MOTIONSIM LANDER") -> list[str]:
    """The verdict screen: the HUD, the verdict, the score and its parts, a new record."""
    lines = hud_lines(sess, title=title)
    lines += ["", "VERDICT: " + summary["outcome"].upper() + "   " + summary["message"]]
    if summary.get("touchdown_speed_mps") is not None:
        lines.append(f"touchdown {summary['touchdown_speed_mps']:.2f} m/s, range {summary['range_m']:.1f} m, "
                     f"fuel left {summary['fuel_left_kg']:.1f} kg, time {summary['flight_time_s']:.2f} s, "
                     f"score {summary['score']}" + (f", logbook #{summary['logbook_id']}" if summary.get("logbook_id") else ""))
        parts = summary.get("score_parts") or {}
        if parts:
            lines.append("score: " + " + ".join(f"{k} {v}" for k, v in parts.items()))
    kind = "assisted" if summary.get("assisted") else "manual"
    if summary.get("new_record"):
        was = summary.get("previous_best")
        lines.append(f"*** NEW RECORD ({kind} flights): {summary['score']}"
                     + (f", the best was {was}" if was is not None else ", the first") + " ***")
    elif summary.get("previous_best") is not None and summary.get("logbook_id"):
        lines.append(f"best {kind} score so far: {summary['previous_best']}")
    return lines


def play(prm, dt, args, new_start=None) -> int:
    """The game: ready, fly, verdict; then fly this start again, a new start (``new_start(seed)``), or quit."""
    from ..models.lander import LanderSession

    fd = sys.stdin.fileno()
    mode = "autopilot" if prm.autopilot else ("assist" if prm.assist else "manual")
    with RawTerminal(fd):
        while True:
            sess = LanderSession(prm, dt=dt, mode=mode, keep_track=bool(getattr(args, "plot", None)))
            how = fly(sess, args) if ready(sess, args) else "quit"
            if how == "quit":  # the program ends: no offer to fly again
                if sess.n_steps:
                    finish(sess, args, log=True)
                draw(sys.stdout, hud_lines(sess) + ["", "Flight aborted.  Goodbye."])
                break
            summary = finish(sess, args, log=True)
            lines = verdict_lines(sess, summary)
            lines.append(f"{keys_of('fly_again')}: fly this start again   {keys_of('new_start')}: new start   "
                         f"{keys_of('quit')}: quit")
            draw(sys.stdout, lines)
            act = None
            while act not in ("fly_again", "new_start", "quit"):
                ks = read_keys(fd, 1.0)
                act = ("quit" if ks[0] == "\x03" else action_of_terminal_key(ks[0])) if ks else None
            if act == "quit":
                draw(sys.stdout, lines[:-1] + ["Goodbye."])
                break
            if act == "new_start" and new_start is not None and prm.scenario in ("fair", "classic"):
                import random

                prm = new_start(random.SystemRandom().randrange(2**31))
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
