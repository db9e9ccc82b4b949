"""Env, VecEnv and Walker used from two Python threads at once. Some of their calls release the GIL
while they compute (VecEnv.step, Walker.run, every render), and a call from another thread then
raised `RuntimeError: Already borrowed` (PyO3's borrow flag). Now the calls take turns, as they do
for a pure-Python Gymnasium environment (crates/benthic-py/src/shared.rs): each sees the object
before or after the other, and nothing hangs.

Each test runs a long GIL-releasing call in one thread while another thread calls the same object
over and over until it returns, so that the calls overlap; it retries (a bounded number of times)
only in the unlikely case that no call of the second thread was made while the first ran."""

import threading

import numpy as np
import pytest

import benthic

ROUNDS = 20


def alongside(long_call, short_call, timeout=120):
    """Calls `long_call` in one thread and `short_call` over and over in another, from just before
    `long_call` starts until it returns. Returns the values of `short_call`; raises what either
    raised; fails if they are not done in `timeout` seconds (a deadlock)."""
    started, done = threading.Event(), threading.Event()
    values, errors = [], []

    def long():
        started.set()
        try:
            long_call()
        except BaseException as e:
            errors.append(e)
        finally:
            done.set()

    def short():
        started.wait()
        try:
            while not done.is_set():
                values.append(short_call())
        except BaseException as e:
            errors.append(e)

    threads = [threading.Thread(target=f, daemon=True) for f in (long, short)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout)
    assert not any(t.is_alive() for t in threads), "the calls did not return: a deadlock"
    if errors:
        raise errors[0]
    return values


def test_a_walker_read_during_a_run_waits_for_it():
    n = 50_000
    commands = np.tile([0.3, 1.0, 2.25, 1.0], (n, 1))
    for _ in range(ROUNDS):
        w = benthic.Walker()
        seen = alongside(lambda: w.run(commands), lambda: len(w))
        # Before the run or after it: never partway, never "Already mutably borrowed".
        assert set(seen) <= {0, n}, set(seen)
        assert len(w) == n
        if n in seen:  # a read made while the run went on, which waited for it
            return
    pytest.fail(f"in {ROUNDS} rounds no call was made while Walker.run ran")


def test_vector_env_steps_from_two_threads_take_turns():
    n = 20_000
    actions = np.tile([0.2, -0.4, 0.6, 1.0], (n, 1))
    for _ in range(ROUNDS):
        venv = benthic.VecEnv(n)
        venv.reset(seed=0)
        seen = alongside(lambda: venv.step(actions), lambda: venv.step(actions)[0])
        # Every step was taken whole, one after the other: the environments (all alike) are where
        # 1 + len(seen) steps in one thread take one.
        one = benthic.VecEnv(1)
        one.reset(seed=0)
        for _ in range(1 + len(seen)):
            one.step(actions[:1])
        np.testing.assert_array_equal(venv.step(actions)[0], np.repeat(one.step(actions[:1])[0], n, axis=0))
        if seen:
            return
    pytest.fail(f"in {ROUNDS} rounds no VecEnv.step overlapped another")


def test_an_env_steps_while_another_thread_renders_it():
    for _ in range(ROUNDS):
        env = benthic.Env()
        frames = []

        def step():
            _, _, terminated, truncated, info = env.step([0.2, -0.4, 0.6, 1.0])
            if terminated or truncated:
                env.reset()
            return info["step"]

        seen = alongside(lambda: frames.append(env.render()), step)
        assert frames[0].shape == (400, 600, 3)
        # No step lost or taken twice: the episode counts 1, 2, ..., max_steps, 1, 2, ...
        max_steps = env.config["max_steps"]
        assert seen == [k % max_steps + 1 for k in range(len(seen))], seen
        if seen:
            return
    pytest.fail(f"in {ROUNDS} rounds no Env.step was made while Env.render ran")


def test_a_vector_env_steps_while_another_thread_renders_it():
    actions = np.tile([0.2, -0.4, 0.6, 1.0], (4, 1))
    for _ in range(ROUNDS):
        venv = benthic.VecEnv(4)
        frames = []
        seen = alongside(lambda: frames.extend(venv.render()), lambda: venv.step(actions)[0])
        assert len(frames) == 4 and frames[0].shape == (400, 600, 3)
        # The settings are read without waiting for the step.
        assert venv.num_envs == 4 and venv.config["max_steps"] == 30
        one = benthic.VecEnv(1)
        for _ in range(len(seen)):
            one.step(actions[:1])
        np.testing.assert_array_equal(venv.step(actions)[0], np.repeat(one.step(actions[:1])[0], 4, axis=0))
        if seen:
            return
    pytest.fail(f"in {ROUNDS} rounds no VecEnv.step was made while VecEnv.render ran")
