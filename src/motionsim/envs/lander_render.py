"""Frames of the lander for Gymnasium's ``rgb_array`` and ``human`` render modes, drawn with numpy.

A frame is an (H, W, 3) uint8 picture of the session's state: the ground and the landing pad at
the bottom, the craft at its altitude and range (the scale fixed for the episode from the start,
so the descent is seen), its flame as long as the vertical throttle, a fuel gauge on the left and
a vertical-speed gauge on the right.  Nothing here moves the craft: it draws ``session.state()``.
"""

from __future__ import annotations

import numpy as np

SKY = (8, 10, 26)
GROUND = (110, 110, 110)
PAD = (240, 180, 41)
CRAFT = (220, 220, 220)
LEGS = (201, 162, 39)
FLAME = (255, 150, 30)
FUEL = (70, 200, 90)
LOW = (230, 60, 50)


class View:
    """The episode's scale: metres to pixels, fixed at the start (altitude and range with margins)."""

    def __init__(self, start: dict, width: int = 600, height: int = 400):
        self.w, self.h = int(width), int(height)
        self.ground = self.h - 30                        # pixel row of altitude 0
        top = max(float(start["altitude_m"]), 20.0) * 1.15
        self.k_alt = (self.ground - 20) / top            # px per metre, vertical
        half = max(abs(float(start["range_m"])), 20.0) * 1.3
        self.k_rng = (self.w / 2 - 30) / half            # px per metre, horizontal

    def pixel(self, altitude_m: float, range_m: float) -> tuple[int, int]:
        """(row, column) of a point; range is positive when the base lies to the right (the craft is left)."""
        r = self.ground - altitude_m * self.k_alt
        c = self.w / 2 - range_m * self.k_rng
        return int(round(r)), int(round(c))


def _box(img, r0, r1, c0, c1, color):
    h, w = img.shape[:2]
    r0, r1 = max(0, min(h, r0)), max(0, min(h, r1))
    c0, c1 = max(0, min(w, c0)), max(0, min(w, c1))
    if r1 > r0 and c1 > c0:
        img[r0:r1, c0:c1] = color


def frame(state: dict, view: View, fuel_start_kg: float) -> np.ndarray:
    """The picture of one state (see the module's docstring)."""
    img = np.empty((view.h, view.w, 3), np.uint8)
    img[:] = SKY
    _box(img, view.ground, view.h, 0, view.w, GROUND)
    _box(img, view.ground - 2, view.ground + 2, view.w // 2 - 20, view.w // 2 + 20, PAD)
    r, c = view.pixel(max(state["altitude_m"], 0.0), state["range_m"])
    s = 8                                                            # half the craft's width, px
    _box(img, r - 3 * s, r - s, c - s, c + s, CRAFT)                 # cabin and descent stage
    _box(img, r - s, r, c - s - 3, c - s + 1, LEGS)                  # legs
    _box(img, r - s, r, c + s - 1, c + s + 3, LEGS)
    flame = int(round(4 * s * max(0.0, min(1.0, state["throttle_v"]))))
    if flame:
        _box(img, r, r + flame, c - s // 2, c + s // 2, FLAME)
    side = float(state["throttle_h"])                                # positive pushes left: the jet points right
    if abs(side) > 0.01:
        jet = int(round(3 * s * min(1.0, abs(side))))
        if side > 0:
            _box(img, r - 2 * s - 2, r - 2 * s + 2, c + s, c + s + jet, FLAME)
        else:
            _box(img, r - 2 * s - 2, r - 2 * s + 2, c - s - jet, c - s, FLAME)
    # gauges: fuel (left) and vertical speed (right; the bar grows down with the sink rate, red past 3 m/s)
    frac = state["fuel_kg"] / fuel_start_kg if fuel_start_kg > 0 else 0.0
    full = view.ground - 40
    n = int(round(full * max(0.0, min(1.0, frac))))
    _box(img, 20 + full - n, 20 + full, 8, 16, LOW if state["low_fuel"] else FUEL)
    sink = max(0.0, -float(state["vspeed_mps"]))
    n = int(round(full * min(1.0, sink / 30.0)))
    _box(img, 20, 20 + n, view.w - 16, view.w - 8, LOW if sink >= 3.0 else FUEL)
    return img


class HumanWindow:
    """A matplotlib window showing the frames (matplotlib imported only when a window is asked for)."""

    def __init__(self, fps: float):
        import matplotlib.pyplot as plt

        self.plt = plt
        self.pause = 1.0 / fps
        self.fig, self.ax = plt.subplots()
        self.ax.set_axis_off()
        self.im = None
        plt.ion()

    def show(self, img: np.ndarray):
        if self.im is None:
            self.im = self.ax.imshow(img)
        else:
            self.im.set_data(img)
        self.fig.canvas.draw_idle()
        self.plt.pause(self.pause)

    def close(self):
        self.plt.close(self.fig)
