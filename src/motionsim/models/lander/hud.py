"""The lander's text HUD: the terminal game draws it, the Gymnasium environment renders it (ansi)."""

from __future__ import annotations

from .keys import KEYMAP, shown
from .scenarios import gravity_of

#: the short names of the actions on the HUD's key line (the key map is models/lander/keys.py)
SHORT = {"throttle_up": "throttle +", "throttle_down": "throttle -", "full_throttle": "full", "cut_throttle": "off",
         "side_left": "side <", "side_right": "side >", "cut_side": "side off", "assist": "assist",
         "autopilot": "autopilot", "pause": "pause", "abort": "abort", "quit": "quit"}


def key_lines(actions=None, width: int = 78) -> list[str]:
    """The key map in lines of at most ``width``: "↑/W throttle +  ↓/S throttle -  ..." (two keys an action)."""
    acts = actions or [a for a in KEYMAP if a in SHORT]
    items = ["/".join(shown(k) for k in KEYMAP[a][:2]) + " " + SHORT.get(a, a.replace("_", " ")) for a in acts]
    lines = [""]
    for it in items:
        if lines[-1] and len(lines[-1]) + 2 + len(it) > width:
            lines.append("")
        lines[-1] += ("  " if lines[-1] else "") + it
    return lines


def body_line(prm):
    """The gravity line of a start on a body of the seed's table 2 (None for a custom gravity)."""
    if prm.body and prm.body != "custom":
        try:
            g77, gnow = gravity_of(prm.body)
        except Exception:
            return None
        return f"{prm.body}: gravity {prm.gravity_mps2:g} m/s^2 (1977 table {g77:g}, modern {gnow:g})"
    return None


def bar(frac: float, width: int = 20, signed: bool = False) -> str:
    if not signed:
        n = int(round(max(0.0, min(1.0, frac)) * width))
        return "[" + "#" * n + "." * (width - n) + "]"
    half = width // 2
    n = int(round(min(1.0, abs(frac)) * half))
    if frac >= 0:  # positive pushes left: draw to the left of the centre
        return "[" + "." * (half - n) + "#" * n + "|" + "." * half + "]"
    return "[" + "." * half + "|" + "#" * n + "." * (half - n) + "]"


def hud_lines(sess, paused=False, title="MOTIONSIM LANDER") -> list[str]:
    st = sess.state()
    prm = sess.params
    varrow = "^" if st["vspeed_mps"] > 0.05 else ("v" if st["vspeed_mps"] < -0.05 else "-")
    harrow = "<" if st["hspeed_mps"] > 0.05 else (">" if st["hspeed_mps"] < -0.05 else "-")
    base = "base is to the right >" if st["range_m"] > 0.5 else ("< base is to the left" if st["range_m"] < -0.5 else "over the base")
    hover = "  n/a" if st["hover_s"] is None else f"{st['hover_s']:5.1f}"
    mode = st["mode"].upper()
    if st["mode"] == "assist":
        mode += f" hold {st['vs_cmd_mps']:+.1f} m/s"
    lines = [
        f"{title}   {prm.scenario}" + (f" seed {prm.seed}" if prm.seed is not None else "")
        + f"   g {prm.gravity_mps2:g} m/s^2   T {st['t_s']:7.2f} s   {mode}" + ("   PAUSED" if paused else ""),
        "",
        f"ALTITUDE   {st['altitude_m']:10.1f} m",
        f"V SPEED  {varrow} {st['vspeed_mps']:10.2f} m/s",
        f"H SPEED  {harrow} {st['hspeed_mps']:10.2f} m/s",
        f"RANGE      {st['range_m']:10.1f} m   {base}",
        f"FUEL       {st['fuel_kg']:10.1f} kg  {st['fuel_pct']:5.1f} %   hover left {hover} s  {bar(st['fuel_pct'] / 100, 10)}",
        f"THROTTLE V {bar(st['throttle_v'])} {100 * st['throttle_v']:4.0f} %   (set {100 * st['input_v']:3.0f} %)",
        f"THROTTLE H {bar(st['throttle_h'], signed=True)} {100 * st['throttle_h']:+4.0f} %   (set {100 * st['input_h']:+4.0f} %)",
        ("*** LOW FUEL ***" if st["low_fuel"] else ""),
    ]
    if st.get("notice"):
        lines.append(st["notice"])
    bl = body_line(prm)
    if bl:
        lines.append(bl)
    lines.extend(key_lines())
    return lines
