#!/usr/bin/env python3
"""Stable-Baselines3's DDPG, TD3 and SAC beside benthic's on ``benthic/SkateWalk-v0``.

Runs each algorithm over several seeds, in SB3 and in the Rust trainer (``benthic train
--algorithm``), with the same settings: the environment's defaults (``obs_scale = (1, 0, 1, 1)``,
as ``[agent]``), networks 400/300 ReLU, Adam at 5e-4 for actor and critic with L2 1e-4, discount
0.99, minibatch 64, buffer 10^4, tau 1e-3, one update per step from the first minibatch on;
DDPG and TD3 explore with Ornstein-Uhlenbeck noise (theta 0.15, sigma 0.2, dt 1); TD3 with
policy_delay 2, target_policy_noise 0.2, target_noise_clip 0.5; SAC with ent_coef "auto" and
target_entropy "auto" (-4). Every ``--eval-every`` episodes the greedy (deterministic) policy
walks one episode, classified by benthic's gait rules (``benthic.rollout``).

Differences that remain: SB3 takes uniformly random actions for its first ``learning_starts``
(here 64) steps, benthic explores with the policy from the start; SB3's OU noise does not decay
(benthic's ``noise_decay`` is set to 0 here for both); SB3 initialises with PyTorch's defaults,
benthic as Lillicrap et al. (2015); SB3 writes SAC's squashing term ``ln(1 - a^2 + 1e-6)``,
benthic the exact form. The seeds seed different generators, so runs pair by seed number only.

Writes ``OUT/runs.csv`` (one row per run: implementation, algorithm, seed, episodes, the first
episode whose greedy evaluation alternated, the final greedy reward and gait, seconds) and prints
per implementation and algorithm the share of runs that alternate at the end, the median first
alternating evaluation and the median final greedy reward.

Not run in CI (it needs torch; a run of 1000 episodes takes minutes for benthic and about an hour
for SB3 on one core). Example, a few seeds briefly:

    pip install stable-baselines3 gymnasium   # and the benthic wheel (.ci/python-test builds one)
    python scripts/sb3_compare.py --episodes 600 --seeds 0 1 2 --out sb3-compare \\
        --benthic target/release/benthic
"""

from __future__ import annotations

import argparse
import csv
import json
import pathlib
import statistics
import subprocess
import sys
import time

import numpy as np

ALGORITHMS = ("ddpg", "td3", "sac")


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--episodes", type=int, default=1000)
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--algorithms", nargs="+", default=list(ALGORITHMS), choices=ALGORITHMS)
    p.add_argument("--eval-every", type=int, default=10)
    p.add_argument("--out", type=pathlib.Path, default=pathlib.Path("sb3-compare"))
    p.add_argument("--benthic", default="benthic", help="the benthic CLI (skip with --no-benthic)")
    p.add_argument("--no-benthic", action="store_true")
    p.add_argument("--no-sb3", action="store_true")
    return p.parse_args(argv)


def greedy_gait(model, env):
    """One deterministic episode: its reward and gait (benthic's classifier)."""
    import benthic

    obs, _ = env.reset(seed=0)
    cmds, total, done = [], 0.0, False
    while not done:
        action, _ = model.predict(obs, deterministic=True)
        obs, r, term, trunc, info = env.step(action)
        cmds.append([info["torque"], info["omega"], info["alpha0"], info["leg"]])
        total += r
        done = term or trunc
    return total, benthic.rollout(actions=np.array(cmds, dtype=np.float64)).to_dict()["gait"]


def run_sb3(algorithm: str, seed: int, a) -> dict:
    import gymnasium as gym
    from stable_baselines3 import DDPG, SAC, TD3
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.noise import OrnsteinUhlenbeckActionNoise

    import benthic.envs  # noqa: F401  (registers benthic/SkateWalk-v0)

    env = gym.make("benthic/SkateWalk-v0")
    eval_env = gym.make("benthic/SkateWalk-v0")
    common = dict(
        learning_rate=5e-4,
        buffer_size=10_000,
        learning_starts=64,
        batch_size=64,
        tau=1e-3,
        gamma=0.99,
        train_freq=(1, "step"),
        gradient_steps=1,
        seed=seed,
        device="cpu",
        verbose=0,
    )
    arch = dict(net_arch=dict(pi=[400, 300], qf=[400, 300]), optimizer_kwargs=dict(weight_decay=1e-4))
    noise = OrnsteinUhlenbeckActionNoise(mean=np.zeros(4), sigma=0.2 * np.ones(4), theta=0.15, dt=1.0)
    if algorithm == "ddpg":
        model = DDPG("MlpPolicy", env, action_noise=noise, policy_kwargs=arch, **common)
    elif algorithm == "td3":
        model = TD3("MlpPolicy", env, action_noise=noise, policy_kwargs=arch, policy_delay=2,
                    target_policy_noise=0.2, target_noise_clip=0.5, **common)
    else:
        model = SAC("MlpPolicy", env, policy_kwargs=arch, ent_coef="auto", target_entropy="auto", **common)

    class Evaluate(BaseCallback):
        def __init__(self):
            super().__init__()
            self.episodes, self.first_alternating, self.last = 0, None, (float("nan"), "")

        def _on_step(self) -> bool:
            if self.locals["dones"][0]:
                self.episodes += 1
                if self.episodes % a.eval_every == 0 or self.episodes == a.episodes:
                    self.last = greedy_gait(self.model, eval_env)
                    if self.first_alternating is None and self.last[1] == "alternating-periodic":
                        self.first_alternating = self.episodes
                return self.episodes < a.episodes
            return True

    cb = Evaluate()
    t0 = time.time()
    model.learn(total_timesteps=30 * a.episodes, callback=cb)
    return dict(first_alternating=cb.first_alternating, greedy_reward=cb.last[0],
                greedy_gait=cb.last[1], seconds=time.time() - t0)


def run_benthic(algorithm: str, seed: int, a) -> dict:
    out = a.out / f"benthic-{algorithm}-{seed}"
    config = out.parent / f"benthic-{algorithm}.toml"
    config.write_text(f'eval_every = {a.eval_every}\n[agent]\nnoise_decay = 0.0\n')
    t0 = time.time()
    subprocess.run([a.benthic, "train", "--config", str(config), "--algorithm", algorithm,
                    "--seed", str(seed), "--episodes", str(a.episodes), "--out", str(out)],
                   check=True, capture_output=True)
    seconds = time.time() - t0
    evals = list(csv.DictReader(open(out / "evaluations.csv")))
    first = next((int(e["episode"]) for e in evals if e["gait"] == "alternating-periodic"), None)
    last = evals[-1]
    return dict(first_alternating=first, greedy_reward=float(last["reward"]),
                greedy_gait=last["gait"], seconds=seconds)


def main(argv=None) -> int:
    a = parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    rows = []
    for algorithm in a.algorithms:
        for seed in a.seeds:
            for impl, run, skip in (("benthic", run_benthic, a.no_benthic), ("sb3", run_sb3, a.no_sb3)):
                if skip:
                    continue
                r = run(algorithm, seed, a)
                rows.append(dict(implementation=impl, algorithm=algorithm, seed=seed, episodes=a.episodes, **r))
                print(json.dumps(rows[-1]), flush=True)
    with open(a.out / "runs.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print("\nimplementation algorithm runs alternating_at_end median_first_alternating median_greedy_reward")
    for impl in ("benthic", "sb3"):
        for algorithm in a.algorithms:
            sel = [r for r in rows if r["implementation"] == impl and r["algorithm"] == algorithm]
            if not sel:
                continue
            alt = sum(r["greedy_gait"] == "alternating-periodic" for r in sel)
            firsts = [r["first_alternating"] for r in sel if r["first_alternating"] is not None]
            med_first = statistics.median(firsts) if firsts else None
            print(impl, algorithm, len(sel), f"{alt}/{len(sel)}", med_first,
                  round(statistics.median(r["greedy_reward"] for r in sel), 3))
    print(f"wrote {a.out / 'runs.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
