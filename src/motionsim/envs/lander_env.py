"""``motionsim/Lander1977-v0``: the part 1 lander as a Gymnasium environment.

Action: Box([0, -1], [1, 1]): vertical throttle 0..1, horizontal -1..1 (positive
pushes left), held for ``frame_skip`` physics steps of 0.01 s.
Observation: altitude m, vertical speed m/s (up +), range m (left +),
horizontal speed m/s (left +), fuel kg, clipped to finite bounds.
Episode: a seeded fair start (landable by construction); terminated at
touchdown (altitude below 4 m) with the verdict in ``info["verdict"]``;
truncated after ``max_time_s``.  Reward: at touchdown score/100 (0..15),
minus 5 for a touchdown outside the speed pass line; nothing before.
The physics is the lander program's live session (``Program.session``), the same as the game's.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from .. import programs
from ..models.lander.hud import hud_lines

OBS_LOW = np.array([-10.0, -2000.0, -5000.0, -500.0, 0.0], np.float32)
OBS_HIGH = np.array([300000.0, 2000.0, 5000.0, 500.0, 5000.0], np.float32)


class Lander1977Env(gym.Env):
    metadata = {"render_modes": ["ansi"], "render_fps": 10}

    def __init__(self, render_mode=None, scenario: str = "fair", frame_skip: int = 10, max_time_s: float = 1200.0,
                 safety: float = 1.3):
        self.render_mode = render_mode
        self.scenario = scenario
        self.frame_skip = int(frame_skip)
        self.max_time_s = float(max_time_s)
        self.safety = safety
        self.action_space = spaces.Box(np.array([0.0, -1.0], np.float32), np.array([1.0, 1.0], np.float32), dtype=np.float32)
        self.observation_space = spaces.Box(OBS_LOW, OBS_HIGH, dtype=np.float32)
        self.session = None

    def _obs(self):
        s = self.session.state()
        o = np.array([s["altitude_m"], s["vspeed_mps"], s["range_m"], s["hspeed_mps"], s["fuel_kg"]], np.float32)
        return np.clip(o, OBS_LOW, OBS_HIGH)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        start_seed = int(self.np_random.integers(2**31))
        self.session = programs.get("lander").session(self.scenario, start_seed, safety=self.safety)
        return self._obs(), {"start_seed": start_seed, "landable": self.session.landable}

    def step(self, action):
        a = np.clip(np.asarray(action, np.float64).reshape(2), [0.0, -1.0], [1.0, 1.0])
        self.session.set_input(float(a[0]), float(a[1]))
        self.session.step(self.frame_skip)
        terminated = self.session.touchdown is not None
        truncated = (not terminated) and self.session.stepper.t >= self.max_time_s
        reward = 0.0
        info = {}
        if terminated:
            v = self.session.result()
            info["verdict"] = v
            reward = v["score"] / 100.0 - (5.0 if v["touchdown_speed_mps"] >= 3.0 else 0.0)
        return self._obs(), float(reward), bool(terminated), bool(truncated), info

    def render(self):
        if self.render_mode == "ansi" and self.session is not None:
            return "\n".join(hud_lines(self.session))
        return None
