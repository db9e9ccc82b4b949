"""The Gymnasium environment: Gymnasium's own checker, determinism, equality with the Rust
environment (`benthic rollout --actions ... --json`) step by step, the vector variant, rendering
and keyword validation."""

import csv
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import benthic
from benthic.envs import SkateWalkEnv, SkateWalkVectorEnv, _observation_bounds
from conftest import DATA

# The Python spelling of tests/data/env_custom.toml's [env] section (all three range forms).
CUSTOM = dict(
    target_speed=0.5,
    speed_weight=3.0,
    progress_weight=1.0,
    lateral_bound=2.5,
    max_steps=25,
    torque=(0.0, 2.0),
    omega=(0.5, 50.0, "log"),
    alpha0={"lo": 0.2, "hi": 3.0, "scaling": "linear"},
)

ROLLOUTS = [
    ("rollout_alternating", "actions_alternating.csv", {}),
    ("rollout_mixed", "actions_mixed.csv", {}),
    ("rollout_custom", "actions_mixed.csv", CUSTOM),
]


def read_actions(name):
    with open(DATA / name) as f:
        return [
            (float(r["torque"]), float(r["omega"]), float(r["alpha0"]), int(float(r["leg"])))
            for r in csv.DictReader(f)
        ]


def no_warnings(fn, *args, **kwargs):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fn(*args, **kwargs)
    msgs = [str(w.message) for w in caught]
    assert not msgs, msgs


def test_check_env_passes_cleanly():
    env = gym.make("benthic/SkateWalk-v0")
    no_warnings(check_env, env.unwrapped)
    env = gym.make("benthic/SkateWalk-v0", render_mode="rgb_array", **CUSTOM)
    no_warnings(check_env, env.unwrapped)
    # Also through the module:id form, without importing benthic.envs by hand.
    env = gym.make("benthic.envs:SkateWalk-v0")
    assert isinstance(env.unwrapped, SkateWalkEnv)


def test_stable_baselines3_gets_float32_actions_and_a_symmetric_box():
    # What SB3's checker (stable_baselines3.common.env_checker.check_env) warns about: an action
    # space that is not float32 or not the symmetric [-1, 1]. SB3 itself (it needs torch) is
    # checked by scripts/sb3_compare.py outside CI; here its two conditions.
    env = gym.make("benthic/SkateWalk-v0").unwrapped
    a = env.action_space
    assert a.dtype == np.float32 and np.all(a.low == -1) and np.all(a.high == 1)
    # float32 actions reach the engine exactly: the same step as from the float64 action.
    rng = np.random.default_rng(4)
    e64 = SkateWalkEnv()
    e64.reset()
    env.reset()
    for _ in range(5):
        act = rng.uniform(-1, 1, 4).astype(np.float32)
        o32, r32, *_ = env.step(act)
        o64, r64, *_ = e64.step(act.astype(np.float64))
        assert np.array_equal(o32, o64) and r32 == r64 and o32.dtype == np.float64


def test_stable_baselines3_checker_passes_when_installed():
    sb3 = pytest.importorskip("stable_baselines3.common.env_checker")
    no_warnings(sb3.check_env, gym.make("benthic/SkateWalk-v0").unwrapped)


def test_observation_scale_is_the_agents():
    # Default (1, 0, 1, 1), the Rust agent's obs_scale: y hidden, the raw state in info.
    env = SkateWalkEnv()
    assert env.settings["obs_scale"] == [1.0, 0.0, 1.0, 1.0]
    raw = SkateWalkEnv(obs_scale=(1, 1, 1, 1))
    half = SkateWalkEnv(obs_scale=[0.5, -2.0, 1.0, 0.0])
    for e in (env, raw, half):
        e.reset()
    for i in range(6):
        c = (0.3, 1.0, 2.25, 1 if i % 2 == 0 else -1)
        o, r, *_, info = env.step_command(*c)
        o_raw, r_raw, *_, info_raw = raw.step_command(*c)
        o_half, *_ = half.step_command(*c)
        assert r == r_raw and info["state"] == o_raw.tolist() == info_raw["state"]
        assert o.tolist() == [o_raw[0], 0.0, o_raw[2], o_raw[3]]
        assert o_half.tolist() == [0.5 * o_raw[0], -2.0 * o_raw[1], o_raw[2], 0.0]
        assert o_raw[1] > 0.0 and np.array_equal(env.engine.state, o_raw)
        for e, obs in ((env, o), (raw, o_raw), (half, o_half)):
            assert e.observation_space.contains(obs) and np.array_equal(e.engine.observation, obs)
    no_warnings(check_env, gym.make("benthic/SkateWalk-v0", obs_scale=(1, 1, 1, 1)).unwrapped)
    # The vector environment scales alike.
    venv = SkateWalkVectorEnv(num_envs=2, obs_scale=(1, 1, 1, 1))
    venv.reset()
    vo, *_ = venv.step(np.tile(raw.engine.action(0.3, 1.0, 2.25, 1), (2, 1)))
    assert vo[0, 1] > 0.0
    vo, *_ = SkateWalkVectorEnv(num_envs=2).step(np.zeros((2, 4)))
    assert np.all(vo[:, 1] == 0.0)


def test_spaces_bound_every_observation():
    env = SkateWalkEnv()
    b = _observation_bounds(env.settings)
    assert env.observation_space.contains(env.reset()[0])
    rng = np.random.default_rng(3)
    for _ in range(20):
        env.reset()
        done = False
        while not done:
            obs, _, term, trunc, _ = env.step(rng.uniform(-1, 1, 4))
            assert np.all(np.abs(obs) <= b) and env.observation_space.contains(obs)
            done = term or trunc


def test_determinism_under_seeds():
    def episode(seed):
        env = gym.make("benthic/SkateWalk-v0")
        obs, _ = env.reset(seed=seed)
        env.action_space.seed(seed)
        out = [obs]
        rewards = []
        for _ in range(60):
            obs, r, term, trunc, _ = env.step(env.action_space.sample())
            out.append(obs)
            rewards.append(r)
            if term or trunc:
                out.append(env.reset()[0])
        return np.array(out), np.array(rewards)

    a, ra = episode(7)
    b, rb = episode(7)
    assert np.array_equal(a, b) and np.array_equal(ra, rb)
    c, _ = episode(8)
    assert not np.array_equal(a, c)  # different sampled actions
    # The dynamics themselves are deterministic: every reset starts at the origin at rest.
    env = SkateWalkEnv()
    assert np.array_equal(env.reset(seed=1)[0], env.reset(seed=2)[0])


@pytest.mark.parametrize("golden_name,actions,settings", ROLLOUTS)
def test_steps_equal_the_rust_rollout(golden, golden_name, actions, settings):
    g = golden(golden_name)
    cmds = read_actions(actions)
    env = SkateWalkEnv(obs_scale=(1, 1, 1, 1), **settings)
    env.reset(seed=0)
    assert g["target_speed"] == env.settings["target_speed"]
    total = 0.0
    for row, c in zip(g["steps"], cmds):
        obs, r, term, trunc, info = env.step_command(*c)
        # Bit for bit: one engine computes both.
        assert obs.tolist() == [row["x"], row["y"], row["vx"], row["vy"]], row["step"]
        assert r == row["reward"]
        assert (info["v"], info["gamma"], info["leg"]) == (row["v"], row["gamma"], row["leg"])
        assert info["foot"] == (row["foot_x"], row["foot_y"])
        total += r
    assert len(g["steps"]) == env.engine.steps
    assert (term, trunc) == (g["terminated"], g["truncated"])
    assert total == pytest.approx(g["total_reward"], abs=1e-12)
    # The same episode from actions in [-1, 1] (the agent's view): equal to rounding of the
    # linear / log range maps.
    env2 = SkateWalkEnv(obs_scale=(1, 1, 1, 1), **settings)
    env2.reset()
    for row, c in zip(g["steps"], cmds):
        obs, r, *_ = env2.step(env2.engine.action(*c))
        assert np.allclose(obs, [row["x"], row["y"], row["vx"], row["vy"]], rtol=1e-9, atol=1e-9)
        assert r == pytest.approx(row["reward"], rel=1e-9, abs=1e-9)


def test_mixed_rollout_terminates():
    # The golden mixed rollout ends by leaving the lateral bound (one-legged drift).
    env = SkateWalkEnv()
    env.reset()
    for c in read_actions("actions_mixed.csv"):
        obs, r, term, trunc, _ = env.step_command(*c)
        if term or trunc:
            break
    assert term and abs(obs[0]) > 1.0


@pytest.mark.parametrize("golden_name,actions,settings", ROLLOUTS[:1] + ROLLOUTS[2:])
def test_steps_equal_the_live_cli(cli_json, golden_name, actions, settings):
    args = ["rollout", "--actions", actions]
    if settings:
        args += ["--config", "env_custom.toml"]
    g = cli_json(*args)
    env = SkateWalkEnv(**settings)  # the default obs_scale: the unscaled state in info
    env.reset()
    for row, c in zip(g["steps"], read_actions(actions)):
        obs, r, *_, info = env.step_command(*c)
        assert info["state"] == [row["x"], row["y"], row["vx"], row["vy"]] and r == row["reward"]
        assert obs.tolist() == [row["x"], 0.0, row["vx"], row["vy"]]


def test_vector_env_equals_single_envs():
    n = 5
    venv = gym.make_vec("benthic/SkateWalk-v0", num_envs=n, vectorization_mode="vector_entry_point", max_steps=6)
    assert isinstance(venv.unwrapped, SkateWalkVectorEnv)
    singles = [SkateWalkEnv(max_steps=6) for _ in range(n)]
    obs, _ = venv.reset(seed=3)
    assert obs.shape == (n, 4)
    for e in singles:
        e.reset()
    venv.action_space.seed(3)
    need_reset = [False] * n
    for t in range(20):
        acts = venv.action_space.sample()
        vo, vr, vt, vtr, info = venv.step(acts)
        for i, e in enumerate(singles):
            if need_reset[i]:
                # Next-step autoreset: this step resets, reward 0, the action ignored.
                o = e.reset()[0]
                assert np.array_equal(vo[i], o) and vr[i] == 0.0 and info["reset"][i]
                assert not vt[i] and not vtr[i]
                need_reset[i] = False
                continue
            o, r, term, trunc, _ = e.step(acts[i])
            assert np.array_equal(vo[i], o) and vr[i] == r
            assert (vt[i], vtr[i]) == (term, trunc)
            need_reset[i] = term or trunc
    venv.close()
    with pytest.raises(ValueError, match=r"actions shape \(2, 4\): expected \(5, 4\)"):
        SkateWalkVectorEnv(num_envs=5).step(np.zeros((2, 4)))
    with pytest.raises(ValueError, match="num_envs = 0"):
        SkateWalkVectorEnv(num_envs=0)


def test_render_rgb_array():
    env = SkateWalkEnv(render_mode="rgb_array", render_size=(300, 200))
    env.reset()
    first = env.render()
    assert first.shape == (200, 300, 3) and first.dtype == np.uint8
    for i in range(10):
        env.step_command(0.3, 1.0, 2.25, 1 if i % 2 == 0 else -1)
    frame = env.render()
    assert not np.array_equal(first, frame)
    px = frame.reshape(-1, 3).astype(int)

    def count(rgb, tol=10):
        return int(np.sum(np.all(np.abs(px - np.array(rgb)) <= tol, axis=1)))

    # The walker scene of benthic-figures: left leg Okabe-Ito blue, right leg orange
    # (style::leg_colour), the body a black disc.
    # At 300 x 200 px a leg is a few dozen pixels, fewer at exactly its colour (anti-aliasing).
    assert count((0, 114, 178)) > 10 and count((230, 159, 0)) > 10  # left, right feet and legs
    assert count((0, 0, 0)) > 200  # the body
    assert SkateWalkEnv().render() is None
    venv = SkateWalkVectorEnv(num_envs=2, render_mode="rgb_array", render_size=(64, 48))
    venv.reset()
    frames = venv.render()
    assert len(frames) == 2 and frames[0].shape == (48, 64, 3)


@pytest.mark.parametrize(
    "kwargs,message",
    [
        ({"speed": 1.0}, r'unknown keyword argument "speed": expected one of target_speed, .*max_steps'),
        ({"max_steps": 0}, r"invalid max_steps = 0: expected 1 to 100000"),
        ({"max_steps": 2.5}, r"invalid max_steps = 2.5: expected an integer 1 to 100000"),
        ({"max_steps": True}, r"invalid max_steps = True"),
        ({"max_steps": -3}, r"invalid max_steps = -3"),
        ({"lateral_bound": -1.0}, r"invalid lateral_bound = -1: expected a number in \(0, 1000\] \(leg lengths\)"),
        ({"target_speed": "fast"}, r"invalid target_speed = 'fast': expected a finite number"),
        ({"target_speed": float("nan")}, r"invalid target_speed = NaN: expected a finite number"),
        ({"torque": (1.0, 0.0)}, r"invalid torque range \[1, 0\]"),
        ({"torque": (0.0, 1.0, "cubic")}, r"invalid torque scaling = 'cubic': expected \"linear\" or \"log\""),
        ({"torque": 1.0}, r"invalid torque = 1.0: expected \(lo, hi\)"),
        ({"omega": {"lo": 0.0, "scaling": "log"}}, r"invalid omega range \[0, 1000\]"),
        ({"omega": {"low": 1.0}}, r"invalid omega key 'low': expected lo, hi or scaling"),
        ({"alpha0": (0.0, 4.0)}, r"invalid alpha0 range \[0, 4\]: expected within \[0, pi\]"),
        ({"obs_scale": (1.0, 0.0, 1.0)}, r"invalid obs_scale = \(1.0, 0.0, 1.0\): expected four finite numbers"),
        ({"obs_scale": 1.0}, r"invalid obs_scale = 1.0: expected four finite numbers"),
        ({"obs_scale": (1.0, float("nan"), 1.0, 1.0)}, r"invalid obs_scale = \[1, NaN, 1, 1\]: expected four finite numbers in \[-1e6, 1e6\]"),
        ({"obs_scale": (1.0, "y", 1.0, 1.0)}, r"invalid obs_scale = \(1.0, 'y', 1.0, 1.0\)"),
        ({"render_mode": "human"}, r"invalid render_mode = 'human': expected None or 'rgb_array'"),
        ({"render_size": (8, 8)}, r"invalid render_size = \(8, 8\)"),
        # int() raised an OverflowError naming nothing, and cut 100.9 to 100.
        ({"render_size": (float("inf"), 100)}, r"invalid render_size = \(inf, 100\): expected \(width, height\) in whole pixels"),
        ({"render_size": (100.9, 100.9)}, r"invalid render_size = \(100.9, 100.9\): expected \(width, height\) in whole pixels"),
    ],
)
def test_bad_keywords_raise_value_error(kwargs, message):
    with pytest.raises(ValueError, match=message):
        SkateWalkEnv(**kwargs)
    if "render" not in next(iter(kwargs)):
        with pytest.raises(ValueError, match=message):
            gym.make("benthic/SkateWalk-v0", **kwargs)
        with pytest.raises(ValueError, match=message):
            benthic.VecEnv(2, **kwargs)


def test_bad_actions_raise_value_error():
    env = SkateWalkEnv(max_steps=1)
    env.reset()
    with pytest.raises(ValueError, match=r"action shape \[3\]|action shape \(3,\)"):
        env.step([0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="finite"):
        env.step([np.nan, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="torque = 2"):
        env.step_command(2.0, 1.0, 2.0, 1)
    with pytest.raises(ValueError, match="leg"):
        env.step_command(0.5, 1.0, 2.0, 0)
    env.step([0.0, 0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="call reset first"):
        env.step([0.0, 0.0, 0.0, 0.0])


def test_settings_round_trip():
    env = SkateWalkEnv(**CUSTOM)
    again = SkateWalkEnv(**env.settings)
    assert again.settings == env.settings
    assert env.settings["omega"] == {"lo": 0.5, "hi": 50.0, "scaling": "log"}
    assert set(env.settings) == set(benthic.ENV_SETTINGS)
    assert SkateWalkEnv().settings["max_steps"] == 30


def test_sb3_example_uses_the_agents_observation():
    # examples/sb3_ddpg.py trains on the observation the Rust agent sees (it imports SB3 only
    # in main, so its arguments are checked here without it).
    import importlib.util
    import pathlib

    path = pathlib.Path(__file__).parent.parent / "examples" / "sb3_ddpg.py"
    spec = importlib.util.spec_from_file_location("sb3_ddpg", path)
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    a = m.parse_args([])
    assert a.obs_scale == SkateWalkEnv().settings["obs_scale"] == [1.0, 0.0, 1.0, 1.0]
    assert m.parse_args(["--obs-scale", "1", "1", "1", "1"]).obs_scale == [1.0] * 4


def test_observation_bounds_is_internal():
    # An unchecked helper over the engine's complete config (a partial dict raised KeyError,
    # a string 'max_steps' gave a wrong bound): internal, the bounds are observation_space's.
    import benthic.envs

    assert "observation_bounds" not in benthic.envs.__all__
    assert not hasattr(benthic.envs, "observation_bounds")
    env = SkateWalkEnv()
    assert np.array_equal(env.observation_space.high, _observation_bounds(env.settings))
