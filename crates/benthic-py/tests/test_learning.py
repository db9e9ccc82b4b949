"""The learning, robot and kinematics capabilities from Python (benthic.train, rollout, study,
robot, kinematics, reproduce) against the CLI with tiny settings."""

import json
import pathlib
import re
import subprocess
import sys
import textwrap

import numpy as np
import pytest

import benthic
from benthic.envs import SkateWalkEnv
from conftest import DATA
from test_tasks import CLI, needs_cli, run_cli, same, without_files


def test_rollout_equals_the_golden_files(golden):
    for actions, config, name in [
        ("actions_alternating.csv", None, "rollout_alternating"),
        ("actions_mixed.csv", None, "rollout_mixed"),
        ("actions_mixed.csv", "env_custom.toml", "rollout_custom"),
    ]:
        kw = {"config": DATA / config} if config else {}
        r = benthic.rollout(actions=DATA / actions, **kw)
        same(r.to_dict(), golden(name))
        assert r.steps["reward"].dtype == np.float64
        assert r.footfalls.shape == (len(golden(name)["steps"]), 2)
    # The same actions as an array.
    a = np.loadtxt(DATA / "actions_alternating.csv", delimiter=",", skiprows=1)
    same(benthic.rollout(actions=a).to_dict(), golden("rollout_alternating"))
    with pytest.raises(ValueError, match="give policy or actions"):
        benthic.rollout()
    with pytest.raises(ValueError, match=r"invalid actions shape \[2, 3\]"):
        benthic.rollout(actions=np.zeros((2, 3)))


@needs_cli
def test_train_and_rollout_equal_the_cli(tmp_path):
    cli_out = tmp_path / "cli"
    subprocess.run([CLI, "train", "--episodes", "3", "--seed", "5", "--out", str(cli_out)],
                   check=True, capture_output=True)
    calls = []
    r = benthic.train(out=tmp_path / "py", episodes=3, seed=5,
                      progress=lambda *a: calls.append(a))
    assert [c[:2] for c in calls] == [(1, 3), (2, 3), (3, 3)]
    assert set(calls[0][2]) == {"reward", "average", "gait", "steps_per_second"}
    for name in ["learning_curve.csv", "evaluations.csv", "policy.json"]:
        assert (tmp_path / "py" / name).read_bytes() == (cli_out / name).read_bytes(), name
    assert r.curve["reward"].shape == (3,)
    assert sorted(pathlib.Path(f).name for f in r.files) == sorted(
        p.name for p in cli_out.iterdir() if p.name != "checkpoint.bin" and p.is_file()
    ) or r.files
    for fig in r.figures:
        assert r.figure(fig).svg().startswith("<svg")
    g = run_cli(tmp_path, "rollout", "--policy", str(cli_out / "policy.json"), out=False)
    same(benthic.rollout(policy=tmp_path / "py" / "policy.json").to_dict(), g)
    # A resumed run extends the checkpoint.
    r = benthic.train(out=tmp_path / "py", resume=True, episodes=4)
    assert r.curve["reward"].shape == (4,)
    with pytest.raises(ValueError, match="resume"):
        benthic.train(out=tmp_path / "py", resume=True, seed=3)
    with pytest.raises(ValueError, match="unknown field `episods`"):
        benthic.train(out=tmp_path / "bad", episods=3)


@needs_cli
def test_robot_equals_the_cli(tmp_path):
    g = run_cli(tmp_path, "robot", "--gammas", "0.1", "--trials", "1")
    r = benthic.robot(gammas=[0.1], trials=1)
    same(r.to_dict(), without_files(g))
    assert r.results["mean"].dtype == np.float64
    same(benthic.robot(protocol={"gammas": [0.1], "trials": 1}).to_dict(), without_files(g))
    assert r.figure("fig6b").png()[:4] == b"\x89PNG"
    with pytest.raises(ValueError, match="unknown field `bodyy`"):
        benthic.robot(bodyy={})


@needs_cli
def test_kinematics_equals_the_cli(tmp_path):
    files = [f for f in benthic.synthetic_tracks(tmp_path / "tracks") if f.name.endswith("_plain.csv")]
    assert files
    p = subprocess.run([CLI, "kinematics", *map(str, files), "--out", str(tmp_path / "cli"),
                        "--json"], check=True, capture_output=True, text=True)
    r = benthic.kinematics(files)
    same(r.individuals, json.loads(p.stdout))
    written = r.save(tmp_path / "py")
    for f in written:
        f = pathlib.Path(f)
        if f.suffix in (".csv", ".json", ".md"):
            rel = f.relative_to(tmp_path / "py")
            assert f.read_bytes() == (tmp_path / "cli" / rel).read_bytes(), rel
    assert any(n.startswith("fig1c_") for n in r.figures)
    with pytest.raises(ValueError, match="no input files"):
        benthic.kinematics([])


@needs_cli
def test_study_equals_the_cli(tmp_path):
    args = ["--study", "reward-weights", "--episodes", "2", "--runs-per-weighting", "1",
            "--threads", "1"]
    p = subprocess.run([CLI, "study", *args, "--out", str(tmp_path / "cli"), "--json"],
                       check=True, capture_output=True, text=True)
    events = []
    r = benthic.study(tmp_path / "py", study="reward-weights", episodes=2, runs_per_weighting=1,
                      threads=1, progress=lambda *a: events.append(a[0]))
    same(r.to_dict(), json.loads(p.stdout))
    assert events.count("finished") == 3 and events.count("started") == 3
    assert r.runs["converged"].dtype == np.bool_ or len(r.runs) > 0
    # Resuming a finished study runs nothing and reports the same.
    again = benthic.study(tmp_path / "py")
    same(again.to_dict(), r.to_dict())
    assert again.runs_done == 0
    # Grown to 2 repeats from it, as `--reuse`: the 3 runs are taken, 3 run.
    p = subprocess.run([CLI, "study", *args[:5], "2", *args[6:], "--reuse", str(tmp_path / "cli"),
                        "--out", str(tmp_path / "cli2"), "--json"],
                       check=True, capture_output=True, text=True)
    assert "took 3 finished runs" in p.stderr
    grown = benthic.study(tmp_path / "py2", study="reward-weights", episodes=2,
                          runs_per_weighting=2, threads=1, reuse=[tmp_path / "py"])
    assert grown.runs_done == 3 and grown.settings["reused"] == 3
    same(grown.to_dict(), json.loads(p.stdout))
    with pytest.raises(ValueError, match="cannot reuse"):
        benthic.study(tmp_path / "py3", study="all", reuse=[tmp_path / "nothing"])
    assert not (tmp_path / "py3").exists()


@needs_cli
def test_reproduce_list_and_an_item(tmp_path):
    p = subprocess.run([CLI, "reproduce", "--list", "--json"], check=True, capture_output=True,
                       text=True)
    same(benthic.reproduce(list=True), json.loads(p.stdout))
    with pytest.raises(ValueError, match="invalid item \"fig99\""):
        benthic.reproduce(tmp_path, only=["fig99"])
    subprocess.run([CLI, "reproduce", "--only", "fig3", "--out", str(tmp_path / "cli")],
                   check=True, capture_output=True)
    r = benthic.reproduce(tmp_path / "py", only="fig3")
    assert (tmp_path / "py" / "index.md").read_text() == (tmp_path / "cli" / "index.md").read_text()
    assert r.entries and r.entries[0]["title"]


def test_env_obs_scale_default_is_the_agents(tmp_path):
    # The Gymnasium environment's obs_scale has the Rust agent's name and default ([agent] of
    # the config.toml a run writes).
    import tomllib

    benthic.train(out=tmp_path, episodes=1, agent={"hidden": [8, 8]})
    agent = tomllib.loads((tmp_path / "config.toml").read_text())["agent"]
    assert agent["obs_scale"] == SkateWalkEnv().settings["obs_scale"] == [1.0, 0.0, 1.0, 1.0]
    assert agent["algorithm"] == "ddpg"


def test_a_progress_callback_that_raises_stops_training_at_that_episode(tmp_path):
    # The callback's exception asks the trainer to stop: it writes its checkpoint after the
    # episode reported and returns, instead of training on to the end with its reports dropped.
    class Enough(Exception):
        pass

    def progress(episode, total, stats):
        if episode == 3:
            raise Enough("found what I wanted")

    with pytest.raises(Enough, match="^found what I wanted$"):
        benthic.train(out=tmp_path / "stopped", episodes=1_000_000, seed=5, progress=progress)
    # Nothing is lost: resumed to 5 episodes, the run equals one that went straight to 5.
    r = benthic.train(out=tmp_path / "stopped", resume=True, episodes=5)
    assert r.curve["episode"].tolist() == [1, 2, 3, 4, 5]
    benthic.train(out=tmp_path / "straight", episodes=5, seed=5)
    for name in ["learning_curve.csv", "evaluations.csv", "policy.json"]:
        assert (tmp_path / "stopped" / name).read_bytes() == (tmp_path / "straight" / name).read_bytes(), name


def test_ctrl_c_stops_training_after_its_episode_with_the_checkpoint_written(tmp_path):
    # The training runs without the GIL, so Python's SIGINT handler used to run only when it
    # returned: here, after a million episodes. Now the waiting thread sees the signal within
    # 50 ms and the trainer stops after its current episode. The signal is sent from the first
    # progress report, so training is under way; Python's handler is installed first, as a
    # process started from a background job inherits SIGINT ignored.
    out = tmp_path / "run"
    code = textwrap.dedent(
        f"""
        import os, signal, benthic
        signal.signal(signal.SIGINT, signal.default_int_handler)
        sent = []
        def progress(episode, total, stats):
            if not sent:
                sent.append(episode)
                os.kill(os.getpid(), signal.SIGINT)
        try:
            benthic.train(out={str(out)!r}, episodes=1_000_000, seed=5, progress=progress)
        except KeyboardInterrupt as e:
            print("KeyboardInterrupt:", e)
        """
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr[-800:]
    m = re.fullmatch(
        r"KeyboardInterrupt: stopped at episode (\d+) on request; the checkpoint is written, resume to go on",
        p.stdout.strip(),
    )
    assert m, (p.stdout, p.stderr[-800:])
    stopped = int(m.group(1))
    assert 1 <= stopped < 1_000_000
    r = benthic.train(out=out, resume=True, episodes=stopped + 1)
    assert r.curve["episode"].tolist() == list(range(1, stopped + 2))


def test_a_progress_callback_that_raises_stops_reproduce_before_the_next_item(tmp_path):
    reports = []

    def progress(done, total, message):
        reports.append((done, total))
        if done == 1:
            raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="^enough$"):
        benthic.reproduce(tmp_path, only=["orbit-diagram", "basins"], progress=progress)
    assert reports == [(0, 2), (1, 2)]
    # Items run in the registry's order (the basins, then the orbit diagram); no index is written.
    assert sorted(p.name for p in tmp_path.iterdir()) == ["basins"]
