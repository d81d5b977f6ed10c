"""The Gymnasium environments pass gymnasium's own checker and render frames (run only with the rl extra)."""

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")
envs = pytest.importorskip("motionsim.envs")


@pytest.mark.parametrize("env_id", envs.ENV_IDS)
@pytest.mark.parametrize("render_mode", [None, "rgb_array"])
def test_check_env_for_every_id(env_id, render_mode):
    from gymnasium.utils.env_checker import check_env

    env = gym.make(env_id, render_mode=render_mode)
    check_env(env.unwrapped)
    assert np.all(np.isfinite(env.observation_space.low)) and np.all(np.isfinite(env.observation_space.high))
    assert env.observation_space.shape == (6,)
    env.close()


def test_the_action_spaces():
    cont = gym.make(envs.ENV_ID)
    assert cont.action_space.low.tolist() == [0.0, -1.0] and cont.action_space.high.tolist() == [1.0, 1.0]
    disc = gym.make(envs.DISCRETE_ID)
    assert isinstance(disc.action_space, gym.spaces.Discrete) and disc.action_space.n == 4


def test_thrust_to_weight_is_observed():
    env = gym.make(envs.ENV_ID)
    ratios = []
    for seed in range(12):
        o, _ = env.reset(seed=seed)
        p = env.unwrapped.session.params
        assert o[5] == pytest.approx(p.max_thrust_n / (p.mass_kg * p.gravity_mps2), rel=1e-5)
        ratios.append(float(o[5]))
    assert min(ratios) >= 3.9 and max(ratios) <= 8.1 and max(ratios) - min(ratios) > 1.0   # the starts differ
    o0 = env.reset(seed=1)[0]
    for _ in range(20):                            # burning fuel lightens the craft
        o, *_ = env.step(np.array([1.0, 0.0], np.float32))
    assert o[5] > o0[5] and o[4] < o0[4]


def test_seeded_reset_and_terminal_verdict():
    env = gym.make(envs.ENV_ID)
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


def test_shaped_reward_is_the_change_of_the_potential():
    from motionsim.envs.lander_env import potential

    plain, shaped = gym.make(envs.ENV_ID).unwrapped, gym.make(envs.SHAPED_ID).unwrapped
    plain.reset(seed=5)
    shaped.reset(seed=5)
    total, phi0 = 0.0, potential(shaped.session.state())
    for _ in range(5):
        _, r0, *_ = plain.step(np.array([0.0, 0.0], np.float32))
        _, r1, *_ = shaped.step(np.array([0.0, 0.0], np.float32))
        assert r0 == 0.0 and r1 != 0.0
        total += r1
    assert total == pytest.approx(potential(shaped.session.state()) - phi0, rel=1e-9, abs=1e-12)


def test_discrete_actions_drive_the_engines():
    env = gym.make(envs.DISCRETE_ID).unwrapped
    env.reset(seed=2)
    env.step(2)
    assert env.session.state()["input_v"] == 1.0 and env.session.state()["input_h"] == 0.0
    env.step(1)
    assert env.session.state()["input_v"] == 0.0 and env.session.state()["input_h"] == 1.0
    env.step(3)
    assert env.session.state()["input_h"] == -1.0


def test_rgb_array_frames():
    env = gym.make(envs.ENV_ID, render_mode="rgb_array")
    env.reset(seed=7)
    a = env.render()
    assert a.shape == (400, 600, 3) and a.dtype == np.uint8
    for _ in range(30):                          # full burn: the craft moves and its flame shows
        env.step(np.array([1.0, 0.0], np.float32))
    b = env.render()
    assert b.shape == a.shape and not np.array_equal(a, b)
    assert np.any(np.all(b == (255, 150, 30), axis=-1)) and not np.any(np.all(a == (255, 150, 30), axis=-1))
    env.reset(seed=7)
    assert np.array_equal(env.render(), a)       # the same state, the same frame


def test_human_mode_shows_the_frames_in_a_window():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")                        # no display in the tests: the same calls, drawn off screen
    env = gym.make(envs.ENV_ID, render_mode="human")
    env.reset(seed=7)
    assert env.render() is None
    win = env.unwrapped._window
    first = np.array(win.im.get_array())
    env.step(np.array([1.0, 0.0], np.float32))
    assert first.shape == (400, 600, 3) and not np.array_equal(first, np.array(win.im.get_array()))
    env.close()
    assert env.unwrapped._window is None
