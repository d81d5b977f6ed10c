"""The Gymnasium environment passes gymnasium's own checker (runs only with the rl extra)."""

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")


def test_check_env():
    from gymnasium.utils.env_checker import check_env

    import motionsim.envs  # noqa: F401  (registers the id)

    env = gym.make("motionsim/Lander1977-v0")
    check_env(env.unwrapped)
    assert env.action_space.low.tolist() == [0.0, -1.0] and env.action_space.high.tolist() == [1.0, 1.0]
    assert np.all(np.isfinite(env.observation_space.low)) and np.all(np.isfinite(env.observation_space.high))


def test_seeded_reset_and_terminal_verdict():
    import motionsim.envs  # noqa: F401

    env = gym.make("motionsim/Lander1977-v0")
    o1, _ = env.reset(seed=3)
    o2, _ = env.reset(seed=3)
    assert np.array_equal(o1, o2)
    o3, _ = env.reset(seed=4)
    assert not np.array_equal(o1, o3)
    env.reset(seed=3)
    terminated = truncated = False
    info = {}
    while not (terminated or truncated):   # no thrust: a crash, with its verdict
        _, reward, terminated, truncated, info = env.step(np.array([0.0, 0.0], np.float32))
    assert terminated and info["verdict"]["outcome"] == "crash"
    assert reward < 0
