"""Reinforcement-learning environments (optional extra ``rl``: gymnasium).

Importing this package registers, when gymnasium is importable:

* ``motionsim/Lander1977-v1``: continuous throttles, the terminal reward;
* ``motionsim/Lander1977Shaped-v1``: the same with the shaped reward (``shaped_reward=True``);
* ``motionsim/Lander1977Discrete-v1``: four discrete actions (``shaped_reward`` may be passed to ``make``).

(v0 observed five numbers; v1 adds the thrust-to-weight ratio.)
"""

from __future__ import annotations

try:
    import gymnasium as _gym
except ImportError:  # the extra is not installed
    _gym = None

ENV_ID = "motionsim/Lander1977-v1"
SHAPED_ID = "motionsim/Lander1977Shaped-v1"
DISCRETE_ID = "motionsim/Lander1977Discrete-v1"
ENV_IDS = (ENV_ID, SHAPED_ID, DISCRETE_ID)

_ENTRIES = {ENV_ID: ("Lander1977Env", {}), SHAPED_ID: ("Lander1977Env", {"shaped_reward": True}),
            DISCRETE_ID: ("Lander1977DiscreteEnv", {})}

if _gym is not None:
    for _id, (_cls, _kw) in _ENTRIES.items():
        if _id not in _gym.registry:
            _gym.register(id=_id, entry_point=f"motionsim.envs.lander_env:{_cls}", kwargs=_kw, max_episode_steps=20000)
