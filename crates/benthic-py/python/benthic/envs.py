"""Gymnasium environments on the benthic learning environment (``benthic_rl::env``).

Importing this module registers

* ``benthic/SkateWalk-v0`` (and the alias ``SkateWalk-v0``, so that
  ``gymnasium.make("benthic.envs:SkateWalk-v0")`` imports and registers in one go):
  :class:`SkateWalkEnv`, one walker;
* its vector entry point :class:`SkateWalkVectorEnv`, many walkers stepped in one call to Rust:
  ``gymnasium.make_vec("benthic/SkateWalk-v0", num_envs=64, vectorization_mode="vector_entry_point")``.

The environment is the paper's (Methods, "Reinforcement learning framework"; docs/model.md section 5):
observation ``(x, y, vx, vy) * obs_scale`` of the centre of mass after each stance (``m = L = 1``,
at rest at the origin after ``reset``). ``obs_scale`` is the Rust agent's setting of the same name
(``[agent]``) with the same default ``(1, 0, 1, 1)``: the forward position ``y`` is hidden, because
with it in view DDPG finds the alternating gait and then loses it (docs/learning.md); pass
``obs_scale=(1, 1, 1, 1)`` for the raw state, which ``info["state"]`` always holds. Action ``(T, omega, alpha0, l)`` in ``[-1, 1]^4``, mapped to
``T in [0, 1]``, ``omega in [1, 1000]``, ``alpha0 in [0, pi]``, ``l = sign`` (negative: left);
reward ``-w_v |vy - vT| + w_d dy (1 - T/Tmax)``; ``terminated`` when ``|x|`` exceeds the lateral
bound, ``truncated`` after ``max_steps`` stances. Every ``EnvConfig`` setting is a keyword
argument (see :data:`benthic.ENV_SETTINGS`); unknown keywords and bad values raise ``ValueError``.

The action space is ``float32``: Stable-Baselines3's policies and replay buffers are ``float32`` (its
checker warns on a ``float64`` action space), the Rust agent's actor is ``float32`` too, and every
``float32`` is exactly a ``float64``, so the engine gets the same command either way. Observations
stay ``float64``: ``y`` grows to about 60 leg lengths over an episode and ``float32`` would round
the state that the engine computes in ``float64``.
"""

from __future__ import annotations

import operator
from typing import Any, Optional, Sequence, Tuple

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from benthic import _benthic

__all__ = ["SkateWalkEnv", "SkateWalkVectorEnv", "ENV_ID"]

#: The canonical id.
ENV_ID = "benthic/SkateWalk-v0"
RENDER_MODES = ("rgb_array",)


def _check_render(render_mode: Optional[str], render_size: Sequence[int]) -> Tuple[int, int]:
    if render_mode is not None and render_mode not in RENDER_MODES:
        raise ValueError(f"invalid render_mode = {render_mode!r}: expected None or 'rgb_array'")
    # Whole numbers only (``operator.index``): ``int()`` cut 100.9 to 100 and raised an
    # OverflowError that named nothing for an infinite size.
    try:
        width, height = (operator.index(x) for x in render_size)
    except (TypeError, ValueError, OverflowError):
        raise ValueError(
            f"invalid render_size = {render_size!r}: expected (width, height) in whole pixels"
        ) from None
    if not (16 <= width <= 4096 and 16 <= height <= 4096):
        raise ValueError(
            f"invalid render_size = {render_size!r}: expected 16 to 4096 pixels each"
        )
    return width, height


def _observation_bounds(config: dict) -> np.ndarray:
    """Bounds ``b`` with ``|obs| <= b`` for every reachable observation of an environment with
    these settings (``m = L = 1``): ``|x| <= lateral_bound + 2`` (the step that leaves the bound
    starts inside it; foot and body are each within a leg length), ``|y| <= 2 max_steps`` (a stance
    moves the body along a chord of its unit circle), ``|v| <= max_steps Tmax / omega_min`` (an
    impact never adds speed; a stance adds at most ``T / omega``), each times ``|obs_scale|``.

    Internal: ``config`` is the complete ``EnvConfig`` of an engine (``Env.config``, every setting
    filled in and validated in Rust); a partial or hand-written dict is not checked here. The
    bounds are public as ``observation_space.high``."""
    n = float(config["max_steps"])
    v = n * config["torque"]["hi"] / config["omega"]["lo"]
    b = np.array([config["lateral_bound"] + 2.0, 2.0 * n, v, v], dtype=np.float64)
    b = b * np.abs(np.asarray(config.get("obs_scale", (1.0, 1.0, 1.0, 1.0)), dtype=np.float64))
    return b * (1.0 + 1e-9) + 1e-9


def _spaces(config: dict) -> Tuple[spaces.Box, spaces.Box]:
    b = _observation_bounds(config)
    obs = spaces.Box(low=-b, high=b, shape=(4,), dtype=np.float64)
    act = spaces.Box(low=-1.0, high=1.0, shape=(4,), dtype=np.float32)
    return obs, act


class SkateWalkEnv(gym.Env):
    """One benthic walker learning to walk (the paper's environment, stepped by Rust).

    Args:
        render_mode: ``None`` or ``"rgb_array"`` (``render()`` returns an ``(H, W, 3)`` uint8
            array, the walker scene of ``benthic-figures``: lateral bounds, footfalls and legs
            (left blue, right red), path, body and heading).
        render_size: ``(width, height)`` of rendered frames in pixels.
        **settings: ``target_speed``, ``speed_weight``, ``progress_weight``, ``torque``,
            ``omega``, ``alpha0`` (ranges ``(lo, hi)``, ``(lo, hi, "linear" | "log")`` or dicts
            ``{"lo", "hi", "scaling"}``), ``lateral_bound``, ``max_steps``, ``obs_scale`` (four
            numbers, default ``(1, 0, 1, 1)``: the observation is the state times it).
    """

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": 4}

    def __init__(
        self,
        render_mode: Optional[str] = None,
        render_size: Sequence[int] = (600, 400),
        **settings: Any,
    ) -> None:
        self.render_size = _check_render(render_mode, render_size)
        self.render_mode = render_mode
        self.engine = _benthic.Env(**settings)
        #: Every setting (defaults filled in), accepted back as keyword arguments.
        self.settings = self.engine.config
        self.observation_space, self.action_space = _spaces(self.settings)

    def reset(
        self, *, seed: Optional[int] = None, options: Optional[dict] = None
    ) -> Tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        if options:
            raise ValueError(f"invalid options = {options!r}: SkateWalk-v0 takes no reset options")
        obs = self.engine.reset(seed)
        return obs, {"step": 0}

    def step(self, action: Any) -> Tuple[np.ndarray, float, bool, bool, dict]:
        obs, reward, terminated, truncated, info = self.engine.step(action)
        return obs, reward, terminated, truncated, info

    def step_command(
        self, torque: float, omega: float, alpha0: float, leg: Any
    ) -> Tuple[np.ndarray, float, bool, bool, dict]:
        """One stance from a physical command (``torque``, ``omega``, ``alpha0`` in rad, ``leg``
        -1 / 1), as replayed by ``benthic rollout --actions``."""
        return self.engine.step_command(torque, omega, alpha0, leg)

    def render(self) -> Optional[np.ndarray]:
        if self.render_mode == "rgb_array":
            return self.engine.render(*self.render_size)
        return None


class SkateWalkVectorEnv(VectorEnv):
    """``num_envs`` walkers with the same settings, stepped in one call to Rust.

    Autoreset is Gymnasium's default ``NEXT_STEP``: the step after an episode ends resets that
    walker and returns its first observation with reward 0 (its action is ignored).
    """

    metadata = {
        "render_modes": list(RENDER_MODES),
        "render_fps": 4,
        "autoreset_mode": AutoresetMode.NEXT_STEP,
    }

    def __init__(
        self,
        num_envs: int = 1,
        render_mode: Optional[str] = None,
        render_size: Sequence[int] = (600, 400),
        **settings: Any,
    ) -> None:
        self.render_size = _check_render(render_mode, render_size)
        self.render_mode = render_mode
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)):
            raise ValueError(f"invalid num_envs = {num_envs!r}: expected an integer >= 1")
        if num_envs < 1:
            raise ValueError(f"invalid num_envs = {num_envs!r}: expected an integer >= 1")
        self.engine = _benthic.VecEnv(int(num_envs), **settings)
        self.num_envs = int(num_envs)
        self.settings = self.engine.config
        self.single_observation_space, self.single_action_space = _spaces(self.settings)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)

    def reset(
        self, *, seed: Optional[int] = None, options: Optional[dict] = None
    ) -> Tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        if options:
            raise ValueError(f"invalid options = {options!r}: SkateWalk-v0 takes no reset options")
        return self.engine.reset(seed), {}

    def step(
        self, actions: Any
    ) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict]:
        # The engine checks the array (numbers, not complex or masked; shape; finite values).
        obs, rewards, terminated, truncated, reset = self.engine.step(actions)
        return obs, rewards, terminated, truncated, {"reset": reset, "_reset": reset}

    def render(self) -> Optional[Tuple[np.ndarray, ...]]:
        if self.render_mode == "rgb_array":
            return tuple(self.engine.render(*self.render_size))
        return None


for _id in (ENV_ID, "SkateWalk-v0"):
    if _id not in gym.registry:
        gym.register(
            id=_id,
            entry_point="benthic.envs:SkateWalkEnv",
            vector_entry_point="benthic.envs:SkateWalkVectorEnv",
        )
