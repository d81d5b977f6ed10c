"""The lander's key map: one definition of which key does what, for the terminal and the web page.

``KEYMAP`` maps an action to its keys, named once ("Up", "w", "Space", "Escape"); the terminal
reads them with :func:`terminal_key` (the names its key reader gives) and the web page with
:func:`browser_code` (``KeyboardEvent.code``, which does not depend on the keyboard layout).
:func:`keymap` is the JSON form the web API serves, so both front ends show and obey one table.
"""

from __future__ import annotations

#: action -> keys, in the order they are shown
KEYMAP: dict[str, tuple[str, ...]] = {
    "throttle_up": ("Up", "w", "k"),
    "throttle_down": ("Down", "s", "j"),
    "full_throttle": ("f",),
    "cut_throttle": ("Space",),
    "side_left": ("Left", "a", "h"),
    "side_right": ("Right", "d", "l"),
    "cut_side": ("x",),
    "assist": ("m",),
    "autopilot": ("t",),
    "pause": ("p",),
    "abort": ("b",),
    "fly_again": ("r",),
    "new_start": ("n",),
    "quit": ("q", "Escape"),
}

#: what each action does, in a few words (shown beside its keys)
LABELS: dict[str, str] = {
    "throttle_up": "raise the throttle (hold on the web)",
    "throttle_down": "lower the throttle (hold on the web)",
    "full_throttle": "full throttle",
    "cut_throttle": "cut the vertical throttle",
    "side_left": "side thrust to the left",
    "side_right": "side thrust to the right",
    "cut_side": "cut the side thrust",
    "assist": "descent-rate hold on/off",
    "autopilot": "autopilot on/off",
    "pause": "pause / resume",
    "abort": "abort the flight",
    "fly_again": "fly this start again",
    "new_start": "a new start",
    "quit": "quit (the terminal); leave the flight (the web)",
}

_NAMED = {"Up": ("up", "ArrowUp"), "Down": ("down", "ArrowDown"), "Left": ("left", "ArrowLeft"),
          "Right": ("right", "ArrowRight"), "Space": (" ", "Space"), "Escape": ("\x1b", "Escape"),
          "Enter": ("\r", "Enter")}
_SHOWN = {"Up": "↑", "Down": "↓", "Left": "←", "Right": "→", "Space": "Space", "Escape": "Esc", "Enter": "Enter"}


def terminal_key(name: str) -> str:
    """The key as the terminal's reader names it: "up" for an arrow, " " for Space, the letter itself."""
    return _NAMED[name][0] if name in _NAMED else name


def browser_code(name: str) -> str:
    """The key as the browser's ``KeyboardEvent.code`` names it: "ArrowUp", "Space", "KeyW", "Digit1"."""
    if name in _NAMED:
        return _NAMED[name][1]
    if len(name) == 1 and name.isalpha():
        return "Key" + name.upper()
    if len(name) == 1 and name.isdigit():
        return "Digit" + name
    raise ValueError(f"no browser code for the key {name!r}")


def shown(name: str) -> str:
    """The key as a person reads it on a key cap."""
    return _SHOWN.get(name, name.upper() if len(name) == 1 else name)


def action_of_terminal_key(key: str) -> str | None:
    """The action a key read by the terminal stands for (None: no action)."""
    return _BY_TERMINAL.get(key)


def keymap() -> list[dict]:
    """The key map as JSON: [{action, label, keys (names), shown (key caps), codes (browser)}, ...]."""
    return [{"action": a, "label": LABELS[a], "keys": list(ks), "shown": [shown(k) for k in ks],
             "codes": [browser_code(k) for k in ks]} for a, ks in KEYMAP.items()]


_BY_TERMINAL = {terminal_key(k): a for a, ks in KEYMAP.items() for k in ks}
