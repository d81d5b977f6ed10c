"""Reinforcement-learning environments (optional extra ``rl``: gymnasium).

Importing this package registers ``motionsim/Lander1977-v0`` when gymnasium is importable.
"""

from __future__ import annotations

try:
    import gymnasium as _gym
except ImportError:  # the extra is not installed
    _gym = None

ENV_ID = "motionsim/Lander1977-v0"

if _gym is not None and ENV_ID not in _gym.registry:
    _gym.register(id=ENV_ID, entry_point="motionsim.envs.lander_env:Lander1977Env", max_episode_steps=20000)
