"""``motionsim jump --play``: EVEL as the article's game, in the terminal.

The player types the ramp angle and the take-off speed, sees the jump drawn, reads the run's hint
("SHORT by 12.3 m: more speed", :func:`~motionsim.models.jump.hint`) and tries again.  Attempts
are counted; each clean landing adds one to the streak and one vehicle to the row (the canyon
stays the canyon); a miss ends the streak.  Enter keeps the last value, ``q`` (or end of input)
quits.  Every jump is the model's own run.
"""

from __future__ import annotations

from ..core.errors import InputError
from ..models.jump import course

PROMPTS = (("angle_deg", "Ramp angle, deg"), ("speed_mps", "Speed at the lip, m/s"))


def ask(label: str, value: float, read=input) -> float | None:
    """A number from the player (Enter keeps ``value``); None to quit."""
    while True:
        try:
            text = read(f"{label} [{value:g}]: ").strip()
        except (EOFError, OSError):  # end of input, or no input to read: the game ends
            return None
        if text.lower() in ("q", "quit", "exit"):
            return None
        if not text:
            return value
        try:
            return float(text)
        except ValueError:
            print(f"  {text!r} is not a number; q quits")


def course_line(prm, c) -> str:
    what = "the Snake River Canyon (1451 m)" if prm.obstacle == "canyon" else (
        f"{c.count} {prm.obstacle} ({c.count * c.unit:g} m)")
    return f"Jump {what}: the landing ramp runs from {c.ramp_start:.1f} m to {c.ramp_end:.1f} m past the lip."


def play(prm, prog, method, dt, picture, read=input) -> int:
    """The game loop (see the module's docstring); ``picture(res, course)`` draws a jump (None: no picture)."""
    attempts = landings = streak = best = 0
    print("EVEL, the motorcycle jump (BYTE, January 1978). Pick the ramp angle and the speed; land on the ramp.")
    print("Enter keeps the last value; q quits.")
    shown = None
    while True:
        if shown != (prm.obstacle, prm.count):
            print()
            print(course_line(prm, course(prm)))
            shown = (prm.obstacle, prm.count)
        values = {}
        for field, label in PROMPTS:
            v = ask(label, getattr(prm, field), read)
            if v is None:
                return _bye(attempts, landings, best)
            values[field] = v
        try:
            trial = prm.replace(**values)
        except InputError as exc:
            label = dict(PROMPTS).get(exc.field, exc.field)
            print(f"  {label} {exc.value:g} is not accepted: {exc.accepted}; try again")
            continue
        prm = trial
        attempts += 1
        res = prog.run(prm, method=method, dt=dt)
        s = res.summary
        if picture is not None:
            print(picture(res, res.course))
        print(f"Attempt {attempts}: {s['hint']}")
        print(s["verdict"])
        if s["outcome"] == "landed":
            landings += 1
            streak += 1
            best = max(best, streak)
            more = ""
            try:
                if prm.obstacle != "canyon":
                    prm = prm.replace(count=prm.count + 1)
                    more = f" Next: {prm.count} {prm.obstacle}."
            except InputError:                      # the longest row there is: stay on it
                pass
            print(f"Streak {streak} (best {best}).{more}")
        else:
            if streak:
                print(f"Streak over at {streak} (best {best}).")
            streak = 0
        print()


def _bye(attempts, landings, best) -> int:
    print()
    print(f"{attempts} attempt{'s' if attempts != 1 else ''}, {landings} landing{'s' if landings != 1 else ''}, "
          f"best streak {best}. Evel thanks you.")
    return 0
