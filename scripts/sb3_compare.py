#!/usr/bin/env python3
"""Stable-Baselines3's DDPG, TD3 and SAC beside benthic's on ``benthic/SkateWalk-v0``.

Runs each algorithm over several seeds, in SB3 and in the Rust trainer (``benthic train
--algorithm``), with the same settings: the environment's defaults (``obs_scale = (1, 0, 1, 1)``,
as ``[agent]``), networks 400/300 ReLU, Adam at 5e-4 for actor and critic with L2 1e-4, discount
0.99, minibatch 64, buffer 10^4, tau 1e-3, one update per step from the first minibatch on;
DDPG and TD3 explore with Ornstein-Uhlenbeck noise (theta 0.15, sigma 0.2, dt 1, reset at the
start of every episode); TD3 with policy_delay 2, target_policy_noise 0.2, target_noise_clip 0.5;
SAC with ent_coef "auto" and target_entropy "auto" (-4). Every ``--eval-every`` episodes the
greedy (deterministic) policy walks one episode, classified by benthic's gait rules
(``benthic.rollout`` replays its commands), as ``benthic train`` evaluates its own.

Differences that remain: SB3 takes uniformly random actions for its first ``learning_starts``
(here 64) steps, benthic explores with the policy from the start; SB3's OU noise does not decay
(benthic's ``noise_decay`` is set to 0 here, so this is not benthic's default of 2e-5: see
docs/learning.md); SB3 initialises with PyTorch's defaults, benthic as Lillicrap et al. (2015);
SB3 writes SAC's squashing term ``ln(1 - a^2 + 1e-6)``, benthic the exact form. The seeds seed
different generators, so runs pair by seed number only. Torch runs on ``--torch-threads`` (1)
threads, as benthic's trainer runs on one, and with ``--flush-denormal 1`` (the default) flushes
subnormal floats to zero (``torch.set_flush_denormal``), as benthic's Adam and target updates do
explicitly; torch's default (``--flush-denormal 0``) gives slightly different numbers, several
times slower.

Writes into OUT:

* ``runs.csv``: one row per finished run (columns in ``FIELDS``, described in
  docs/sb3-comparison.md), rewritten atomically after every run, so a run cut off loses only
  itself; a restart skips the runs already there (same implementation, algorithm, seed,
  episodes and eval_every);
* ``summary.json`` and ``summary.csv``: per implementation, algorithm and episodes, the runs,
  those alternating at the end, the first alternating evaluation (median, range) and the final
  greedy reward (median), seconds and environment steps per second;
* ``sb3-ALG-SEED/evaluations.csv`` (``episode, reward, steps, gait``) for SB3 (``sb3-noflush-...``
  with ``--flush-denormal 0``), and benthic's own
  run folders ``benthic-ALG-SEED/`` (``evaluations.csv``, ``summary.json``, figures, ...).

Not run in CI (it needs torch). Measured on a shared 2-core Xeon at nice 19 (docs/sb3-comparison.md,
600 episodes, 7 000 to 14 000 stances a run): SB3 trained at about 160 environment steps per second
(DDPG), 170 (TD3) and 100 (SAC) on one torch thread with subnormals flushed, benthic at about 490,
460 and 270; a 600-episode run took about 70, 50 and 140 s in SB3 and 23, 22 and 53 s in benthic.
Without flushing (``--flush-denormal 0``) SB3's DDPG slowed to 28 steps per second (452 s). Example:

    pip install stable-baselines3 gymnasium   # and the benthic wheel (.ci/python-test builds one)
    python scripts/sb3_compare.py --episodes 600 --seeds 0 1 2 --out sb3-compare \\
        --benthic target/release/benthic
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import os
import pathlib
import statistics
import subprocess
import sys
import time

import numpy as np

ALGORITHMS = ("ddpg", "td3", "sac")
IMPLEMENTATIONS = ("benthic", "sb3")
ALTERNATING = "alternating-periodic"

#: runs.csv columns.
FIELDS = [
    "implementation",  # benthic or sb3
    "algorithm",  # ddpg, td3 or sac
    "seed",
    "episodes",  # training episodes
    "eval_every",  # greedy evaluation every this many episodes
    "flush_denormal",  # sb3: torch.set_flush_denormal(True) (1) or not (0); benthic: empty
    "evaluations",  # greedy evaluations made
    "alternating_evaluations",  # of which alternating periodic
    "first_alternating",  # first episode whose greedy evaluation alternated (empty: never)
    "greedy_reward",  # reward of the last greedy evaluation (the final policy)
    "greedy_gait",  # its gait
    "best_greedy_reward",  # highest greedy evaluation reward
    "env_steps",  # training environment steps (stances)
    "train_seconds",  # wall time of training, greedy evaluations included
    "steps_per_second",  # env_steps / train_seconds
    "seconds",  # wall time of the whole run (benthic: also its figures and files)
]
KEY = ("implementation", "algorithm", "seed", "episodes", "eval_every", "flush_denormal")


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
    p.add_argument("--torch-threads", type=int, default=1, help="torch.set_num_threads (default 1)")
    p.add_argument("--flush-denormal", type=int, choices=(0, 1), default=1,
                   help="torch.set_flush_denormal: 1 (default) flushes subnormal floats to zero, as "
                        "benthic's Adam does; 0 is torch's default, several times slower here")
    a = p.parse_args(argv)
    if a.episodes < 1 or a.eval_every < 1:
        p.error("--episodes and --eval-every must be at least 1")
    return a


def write_atomic(path: pathlib.Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    with open(tmp, "w", newline="") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def csv_text(rows, fields) -> str:
    import io

    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=fields, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: "" if r.get(k) is None else r.get(k) for k in fields})
    return buf.getvalue()


def read_runs(path: pathlib.Path) -> list:
    """The rows of an existing runs.csv, typed."""
    if not path.exists():
        return []
    rows = []
    for r in csv.DictReader(open(path, newline="")):
        t = dict(r)
        for k in ("seed", "episodes", "eval_every", "evaluations", "alternating_evaluations", "env_steps"):
            t[k] = int(t[k])
        t["first_alternating"] = int(t["first_alternating"]) if t["first_alternating"] else None
        for k in ("greedy_reward", "best_greedy_reward", "train_seconds", "steps_per_second", "seconds"):
            t[k] = float(t[k]) if t[k] else float("nan")
        rows.append(t)
    return rows


def key(r) -> tuple:
    return tuple(str(r[k]) for k in KEY)


def from_evaluations(evals) -> dict:
    """Run fields from its greedy evaluations, a list of (episode, reward, gait)."""
    first = next((e for e, _, g in evals if g == ALTERNATING), None)
    return dict(
        evaluations=len(evals),
        alternating_evaluations=sum(g == ALTERNATING for _, _, g in evals),
        first_alternating=first,
        greedy_reward=evals[-1][1] if evals else float("nan"),
        greedy_gait=evals[-1][2] if evals else "",
        best_greedy_reward=max((r for _, r, _ in evals), default=float("nan")),
    )


def greedy_episode(model, env):
    """One deterministic episode: its reward, stances and gait (benthic's classifier)."""
    import benthic

    obs, _ = env.reset(seed=0)
    cmds, total, done = [], 0.0, False
    while not done:
        action, _ = model.predict(obs, deterministic=True)
        obs, r, term, trunc, info = env.step(action)
        cmds.append([info["torque"], info["omega"], info["alpha0"], info["leg"]])
        total += r
        done = term or trunc
    gait = benthic.rollout(actions=np.array(cmds, dtype=np.float64)).to_dict()["gait"]
    return total, len(cmds), gait


def run_sb3(algorithm: str, seed: int, a) -> dict:
    import gymnasium as gym
    import torch
    from stable_baselines3 import DDPG, SAC, TD3
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.noise import OrnsteinUhlenbeckActionNoise

    import benthic.envs  # noqa: F401  (registers benthic/SkateWalk-v0)

    torch.set_num_threads(a.torch_threads)
    if not torch.set_flush_denormal(bool(a.flush_denormal)) and a.flush_denormal:
        raise RuntimeError("torch.set_flush_denormal(True) is not supported on this CPU")
    t_start = time.time()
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
    n = env.action_space.shape[0]
    noise = OrnsteinUhlenbeckActionNoise(mean=np.zeros(n), sigma=0.2 * np.ones(n), theta=0.15, dt=1.0)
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
            self.episodes, self.evals = 0, []

        def _on_step(self) -> bool:
            if self.locals["dones"][0]:
                self.episodes += 1
                if self.episodes % a.eval_every == 0 or self.episodes == a.episodes:
                    reward, steps, gait = greedy_episode(self.model, eval_env)
                    self.evals.append((self.episodes, reward, steps, gait))
                return self.episodes < a.episodes
            return True

    cb = Evaluate()
    t0 = time.time()
    # An episode has at most max_steps (30) stances: 30 * episodes steps always reach the limit.
    model.learn(total_timesteps=env.unwrapped.settings["max_steps"] * a.episodes, callback=cb)
    train_seconds = time.time() - t0
    if cb.episodes != a.episodes:
        raise RuntimeError(f"sb3 {algorithm} seed {seed}: stopped after {cb.episodes} episodes")
    run_dir = a.out / (f"sb3-{algorithm}-{seed}" if a.flush_denormal else f"sb3-noflush-{algorithm}-{seed}")
    run_dir.mkdir(parents=True, exist_ok=True)
    write_atomic(run_dir / "evaluations.csv", csv_text(
        [dict(episode=e, reward=r, steps=s, gait=g) for e, r, s, g in cb.evals],
        ["episode", "reward", "steps", "gait"]))
    env_steps = int(model.num_timesteps)
    return dict(**from_evaluations([(e, r, g) for e, r, _, g in cb.evals]), env_steps=env_steps,
                train_seconds=train_seconds, steps_per_second=env_steps / train_seconds,
                seconds=time.time() - t_start)


def run_benthic(algorithm: str, seed: int, a) -> dict:
    out = a.out / f"benthic-{algorithm}-{seed}"
    config = a.out / f"benthic-{algorithm}-eval{a.eval_every}.toml"
    write_atomic(config, f"eval_every = {a.eval_every}\n[agent]\nnoise_decay = 0.0\n")
    env = dict(os.environ, RAYON_NUM_THREADS="1")
    t0 = time.time()
    p = subprocess.run([a.benthic, "train", "--config", str(config), "--algorithm", algorithm,
                        "--seed", str(seed), "--episodes", str(a.episodes), "--out", str(out)],
                       capture_output=True, text=True, env=env)
    seconds = time.time() - t0
    if p.returncode != 0:
        raise RuntimeError(f"benthic train exited with {p.returncode}:\n{p.stderr[-2000:]}")
    evals = [(int(e["episode"]), float(e["reward"]), e["gait"])
             for e in csv.DictReader(open(out / "evaluations.csv", newline=""))]
    summary = json.load(open(out / "summary.json"))
    env_steps = int(summary["env_steps"])
    train_seconds = float(summary.get("seconds_this_invocation", seconds))
    return dict(**from_evaluations(evals), env_steps=env_steps, train_seconds=train_seconds,
                steps_per_second=env_steps / train_seconds, seconds=seconds)


def finite(xs):
    return [x for x in xs if x is not None and not (isinstance(x, float) and math.isnan(x))]


def summarise(rows) -> list:
    groups = {}
    for r in rows:
        groups.setdefault((r["implementation"], r["algorithm"], int(r["episodes"]), int(r["eval_every"]),
                           str(r.get("flush_denormal", ""))), []).append(r)
    order = {k: i for i, k in enumerate(IMPLEMENTATIONS + ALGORITHMS)}
    out = []
    for (impl, alg, episodes, every, ftz), sel in sorted(
            groups.items(), key=lambda kv: (kv[0][2], order[kv[0][1]], order[kv[0][0]], kv[0][4])):
        firsts = finite(r["first_alternating"] for r in sel)
        rewards = finite(r["greedy_reward"] for r in sel)
        out.append(dict(
            implementation=impl, algorithm=alg, episodes=episodes, eval_every=every, flush_denormal=ftz,
            runs=len(sel), seeds=" ".join(str(r["seed"]) for r in sorted(sel, key=lambda r: int(r["seed"]))),
            alternating_at_end=sum(r["greedy_gait"] == ALTERNATING for r in sel),
            ever_alternating=len(firsts),
            median_first_alternating=statistics.median(firsts) if firsts else None,
            min_first_alternating=min(firsts) if firsts else None,
            max_first_alternating=max(firsts) if firsts else None,
            median_greedy_reward=statistics.median(rewards) if rewards else None,
            min_greedy_reward=min(rewards) if rewards else None,
            max_greedy_reward=max(rewards) if rewards else None,
            mean_alternating_share=statistics.mean(
                r["alternating_evaluations"] / r["evaluations"] for r in sel if r["evaluations"]),
            mean_train_seconds=statistics.mean(r["train_seconds"] for r in sel),
            mean_seconds=statistics.mean(r["seconds"] for r in sel),
            mean_steps_per_second=statistics.mean(r["steps_per_second"] for r in sel),
        ))
    return out


SUMMARY_FIELDS = ["implementation", "algorithm", "episodes", "eval_every", "flush_denormal", "runs", "seeds",
                  "alternating_at_end", "ever_alternating", "median_first_alternating",
                  "min_first_alternating", "max_first_alternating", "median_greedy_reward",
                  "min_greedy_reward", "max_greedy_reward", "mean_alternating_share",
                  "mean_train_seconds", "mean_seconds", "mean_steps_per_second"]


def write_summary(out: pathlib.Path, rows) -> list:
    s = summarise(rows)
    write_atomic(out / "summary.json", json.dumps(s, indent=1) + "\n")
    write_atomic(out / "summary.csv", csv_text(
        [{k: (round(v, 4) if isinstance(v, float) else v) for k, v in r.items()} for r in s],
        SUMMARY_FIELDS))
    return s


def main(argv=None) -> int:
    a = parse_args(argv)
    a.out.mkdir(parents=True, exist_ok=True)
    runs_csv = a.out / "runs.csv"
    rows = read_runs(runs_csv)
    done = {key(r) for r in rows}
    for algorithm in a.algorithms:
        for seed in a.seeds:
            for impl, run, skip in (("benthic", run_benthic, a.no_benthic), ("sb3", run_sb3, a.no_sb3)):
                if skip:
                    continue
                row = dict(implementation=impl, algorithm=algorithm, seed=seed, episodes=a.episodes,
                           eval_every=a.eval_every, flush_denormal=a.flush_denormal if impl == "sb3" else "")
                if key(row) in done:
                    print(f"skip {impl} {algorithm} seed {seed}: already in {runs_csv}", flush=True)
                    continue
                row.update(run(algorithm, seed, a))
                rows.append(row)
                done.add(key(row))
                write_atomic(runs_csv, csv_text(rows, FIELDS))
                write_summary(a.out, rows)
                print(json.dumps(row), flush=True)
    if not rows:
        print("no runs", file=sys.stderr)
        return 1
    s = write_summary(a.out, rows)
    print("\nimplementation algorithm episodes flush_denormal runs alternating_at_end "
          "median_first_alternating median_greedy_reward steps_per_second")
    for r in s:
        print(r["implementation"], r["algorithm"], r["episodes"], r["flush_denormal"] or "-", r["runs"],
              f"{r['alternating_at_end']}/{r['runs']}", r["median_first_alternating"],
              None if r["median_greedy_reward"] is None else round(r["median_greedy_reward"], 3),
              round(r["mean_steps_per_second"], 1))
    print(f"wrote {runs_csv}, {a.out / 'summary.json'} and {a.out / 'summary.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
