"""Train Stable-Baselines3's DDPG on ``benthic/SkateWalk-v0`` with the paper's settings.

The paper (Methods, "Reinforcement learning framework"; docs/model.md section 5) trained DDPG
(Lillicrap et al. 2015) in MATLAB: actor and critic with two hidden layers of 400 and 300 ReLU
units (tanh actor output), discount 0.99, minibatch 64, experience buffer 10^4, target smoothing
10^-3 every step, Ornstein-Uhlenbeck exploration noise with "variance" (scale) 0.3 and mean
attraction 0.15, Adam, 5000 episodes of at most 30 stances. The networks see the Rust agent's
observation, ``obs_scale = (1, 0, 1, 1)`` (the forward position hidden; with it in view DDPG finds
the alternating gait and then loses it, docs/learning.md). This script sets the same in SB3 and
is meant to show how the Python package plugs into the Python learning ecosystem; the Rust
trainer (``benthic train``) is the project's reference implementation and is much faster.

Not run in CI. Install and run (CPU is fine; an episode is at most 30 steps):

    pip install "benthic[sb3]"            # or: pip install stable-baselines3 gymnasium
    python crates/benthic-py/examples/sb3_ddpg.py --episodes 5000 --seed 0 --out sb3-ddpg

Prints the running episode reward every 100 episodes, saves the model to ``OUT/model.zip`` and
the greedy episode (one row per stance: leg, T, omega, alpha0, the state x, y, vx, vy, reward) to
``OUT/greedy.csv``. Exploration noise: MATLAB's OU step is
``x += theta (mu - x) dt + sigma sqrt(dt) N(0, 1)`` with the agent's sample time ``dt = 1``.
"""

from __future__ import annotations

import argparse
import csv
import pathlib
import sys

import gymnasium as gym
import numpy as np

import benthic.envs  # noqa: F401  (registers benthic/SkateWalk-v0)


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--episodes", type=int, default=5000, help="training episodes (paper: 5000)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--learning-rate", type=float, default=5e-4,
                   help="Adam step for actor and critic (paper's study: 5e-2, 5e-3, 5e-4)")
    p.add_argument("--noise", type=float, default=0.3, help="OU noise scale sigma (paper: 0.1, 0.2, 0.3)")
    p.add_argument("--gamma", type=float, default=0.99, help="discount (paper: 0.8, 0.9, 0.99)")
    p.add_argument("--speed-weight", type=float, default=1.0, help="reward weight w_v (paper: 1:3, 1:1, 3:1)")
    p.add_argument("--progress-weight", type=float, default=1.0, help="reward weight w_d")
    p.add_argument("--obs-scale", type=float, nargs=4, default=[1.0, 0.0, 1.0, 1.0],
                   metavar=("X", "Y", "VX", "VY"),
                   help="observation scale, as [agent] obs_scale (default 1 0 1 1: y hidden; 1 1 1 1: raw state)")
    p.add_argument("--out", type=pathlib.Path, default=pathlib.Path("sb3-ddpg"))
    p.add_argument("--device", default="cpu")
    return p.parse_args(argv)


def main(argv=None) -> int:
    a = parse_args(argv)
    try:
        from stable_baselines3 import DDPG
        from stable_baselines3.common.callbacks import BaseCallback, CallbackList, StopTrainingOnMaxEpisodes
        from stable_baselines3.common.noise import OrnsteinUhlenbeckActionNoise
    except ImportError:
        print("this example needs stable-baselines3: pip install stable-baselines3", file=sys.stderr)
        return 2
    import torch

    # Subnormal floats made torch's DDPG 5.7 times slower on this model (docs/sb3-comparison.md).
    torch.set_flush_denormal(True)

    env = gym.make("benthic/SkateWalk-v0", speed_weight=a.speed_weight, progress_weight=a.progress_weight,
                   obs_scale=tuple(a.obs_scale))
    n = env.action_space.shape[0]
    noise = OrnsteinUhlenbeckActionNoise(mean=np.zeros(n), sigma=a.noise * np.ones(n), theta=0.15, dt=1.0)
    model = DDPG(
        "MlpPolicy",
        env,
        learning_rate=a.learning_rate,
        buffer_size=10_000,
        learning_starts=64,
        batch_size=64,
        tau=1e-3,
        gamma=a.gamma,
        train_freq=(1, "step"),
        gradient_steps=1,
        action_noise=noise,
        policy_kwargs=dict(net_arch=dict(pi=[400, 300], qf=[400, 300])),  # ReLU, tanh actor output
        seed=a.seed,
        device=a.device,
        verbose=0,
    )

    class Progress(BaseCallback):
        def __init__(self):
            super().__init__()
            self.episode_reward, self.rewards = 0.0, []

        def _on_step(self) -> bool:
            self.episode_reward += float(self.locals["rewards"][0])
            if self.locals["dones"][0]:
                self.rewards.append(self.episode_reward)
                self.episode_reward = 0.0
                if len(self.rewards) % 100 == 0:
                    print(f"episode {len(self.rewards):5d}: mean reward (last 100) "
                          f"{np.mean(self.rewards[-100:]):8.3f}", flush=True)
            return True

    # An episode has at most 30 stances, so 30 * episodes steps always reach the episode limit.
    stop = StopTrainingOnMaxEpisodes(max_episodes=a.episodes)
    model.learn(total_timesteps=30 * a.episodes, callback=CallbackList([Progress(), stop]))

    a.out.mkdir(parents=True, exist_ok=True)
    model.save(a.out / "model.zip")
    # The greedy (noise-free) episode.
    obs, _ = env.reset(seed=a.seed)
    rows, done = [], False
    while not done:
        action, _ = model.predict(obs, deterministic=True)
        obs, r, term, trunc, info = env.step(action)
        # info["state"] is the raw (x, y, vx, vy): the observation has y scaled by obs_scale (0 by default).
        rows.append([info["leg"], info["torque"], info["omega"], info["alpha0"], *list(info["state"]), r])
        done = term or trunc
    with open(a.out / "greedy.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["leg", "torque", "omega", "alpha0", "x", "y", "vx", "vy", "reward"])
        w.writerows(rows)
    legs = "".join("L" if r[0] < 0 else "R" for r in rows)
    print(f"greedy episode: {len(rows)} stances, legs {legs}, reward {sum(r[-1] for r in rows):.3f}")
    print(f"wrote {a.out / 'model.zip'} and {a.out / 'greedy.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
