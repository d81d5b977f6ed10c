"""``motionsim/Lander1977-v1`` and its variants: the part 1 lander as Gymnasium environments.

Action (``Lander1977Env``): Box([0, -1], [1, 1]): vertical throttle 0..1, horizontal -1..1
(positive pushes left), held for ``frame_skip`` physics steps of 0.01 s.  ``Lander1977DiscreteEnv``:
Discrete(4) as Gymnasium's LunarLander: 0 coast, 1 push left, 2 main engine full, 3 push right.
Observation: altitude m, vertical speed m/s (up +), range m (left +), horizontal speed m/s (left +),
fuel kg, and the thrust-to-weight ratio (full thrust over the weight now: 4 to 8 at a fair start,
growing as the fuel burns), clipped to finite bounds.
Episode: a seeded fair start (landable by construction); terminated at touchdown (altitude below
4 m) with the verdict in ``info["verdict"]``; truncated after ``max_time_s``.
Reward: at touchdown score/100 (0..15), minus 5 for a touchdown outside the speed pass line; nothing
before.  With ``shaped_reward=True`` each step adds the change of a potential (Ng, Harada and Russell's
potential-based shaping, which keeps the best policies): minus a tenth of the misses from a glide
that sinks at 1 m/s plus a tenth of the altitude (capped at 50 m/s) and from hovering over the pad,
and a hundredth of the range.
Render modes: "ansi" (the terminal game's HUD), "rgb_array" (a numpy frame, see
:mod:`.lander_render`), "human" (those frames in a matplotlib window).
The physics is the lander program's live session (``Program.session``), the same as the game's.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .. import programs
from ..models.lander.hud import hud_lines
from .lander_render import HumanWindow, View, frame

OBS_LOW = np.array([-10.0, -2000.0, -5000.0, -500.0, 0.0, 0.0], np.float32)
OBS_HIGH = np.array([300000.0, 2000.0, 5000.0, 500.0, 5000.0, 1000.0], np.float32)

#: the discrete actions: (vertical throttle, horizontal throttle)
DISCRETE_ACTIONS = ((0.0, 0.0), (0.0, 1.0), (1.0, 0.0), (0.0, -1.0))


def potential(st: dict) -> float:
    """The shaping potential of a state: 0 on the glide path, over the pad, hovering; lower elsewhere."""
    alt = max(st["altitude_m"], 0.0)
    vs_ref = -min(1.0 + 0.1 * alt, 50.0)
    return -(abs(st["vspeed_mps"] - vs_ref) + abs(st["hspeed_mps"])) / 10.0 - abs(st["range_m"]) / 100.0


class Lander1977Env(gym.Env):
    metadata = {"render_modes": ["ansi", "rgb_array", "human"], "render_fps": 10}

    def __init__(self, render_mode=None, scenario: str = "fair", frame_skip: int = 10, max_time_s: float = 1200.0,
                 safety: float = 1.3, shaped_reward: bool = False):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r}: one of {self.metadata['render_modes']} or None")
        self.render_mode = render_mode
        self.scenario = scenario
        self.frame_skip = int(frame_skip)
        self.max_time_s = float(max_time_s)
        self.safety = safety
        self.shaped_reward = bool(shaped_reward)
        self.metadata = dict(self.metadata, render_fps=max(1, round(1.0 / (0.01 * self.frame_skip))))  # real time
        self.action_space = spaces.Box(np.array([0.0, -1.0], np.float32), np.array([1.0, 1.0], np.float32), dtype=np.float32)
        self.observation_space = spaces.Box(OBS_LOW, OBS_HIGH, dtype=np.float32)
        self.session = None
        self._view = None
        self._window = None
        self._phi = 0.0

    def _obs(self):
        s = self.session.state()
        p = self.session.params
        twr = p.max_thrust_n / (s["mass_kg"] * p.gravity_mps2)
        o = np.array([s["altitude_m"], s["vspeed_mps"], s["range_m"], s["hspeed_mps"], s["fuel_kg"], twr], np.float32)
        return np.clip(o, OBS_LOW, OBS_HIGH)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        start_seed = int(self.np_random.integers(2**31))
        self.session = programs.get("lander").session(self.scenario, start_seed, safety=self.safety)
        st = self.session.state()
        self._view = View(st)
        self._phi = potential(st)
        if self.render_mode == "human":
            self.render()
        return self._obs(), {"start_seed": start_seed, "landable": self.session.landable}

    def _throttles(self, action):
        a = np.clip(np.asarray(action, np.float64).reshape(2), [0.0, -1.0], [1.0, 1.0])
        return float(a[0]), float(a[1])

    def step(self, action):
        self.session.set_input(*self._throttles(action))
        self.session.step(self.frame_skip)
        terminated = self.session.touchdown is not None
        truncated = (not terminated) and self.session.stepper.t >= self.max_time_s
        reward = 0.0
        info = {}
        if self.shaped_reward:
            phi = potential(self.session.state())
            reward += phi - self._phi
            self._phi = phi
        if terminated:
            v = self.session.result()
            info["verdict"] = v
            reward += v["score"] / 100.0 - (5.0 if v["touchdown_speed_mps"] >= 3.0 else 0.0)
        if self.render_mode == "human":
            self.render()
        return self._obs(), float(reward), bool(terminated), bool(truncated), info

    def render(self):
        if self.session is None or self.render_mode is None:
            return None
        if self.render_mode == "ansi":
            return "\n".join(hud_lines(self.session))
        img = frame(self.session.state(), self._view, self.session.params.fuel_kg)
        if self.render_mode == "rgb_array":
            return img
        if self._window is None:
            self._window = HumanWindow(self.metadata["render_fps"])
        self._window.show(img)
        return None

    def close(self):
        if self._window is not None:
            self._window.close()
            self._window = None


class Lander1977DiscreteEnv(Lander1977Env):
    """The same lander with LunarLander's four discrete actions (:data:`DISCRETE_ACTIONS`)."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.action_space = spaces.Discrete(len(DISCRETE_ACTIONS))

    def _throttles(self, action):
        return DISCRETE_ACTIONS[int(action)]
