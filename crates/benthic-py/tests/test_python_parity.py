"""The Python front end takes the CLI's settings by the library's names and defaults, and applies
them as the CLI does: `Walker.alternating` is the gait of `benthic simulate`, `robot(config=...)`
applies its shortcuts before the rig is checked, `rollout(config=...)` checks the whole train
config, and `study` reports the shard it starts from (the CLI's `warning:` lines)."""

import json
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

import benthic
from test_tasks import CLI, cli_error, needs_cli, run_cli, same, without_files

DATA = pathlib.Path(__file__).parent / "data"


def same_stances(a, b):
    assert sorted(a) == sorted(b)
    for k in a:
        assert np.array_equal(a[k], b[k]), k


# --- Walker.alternating: the settings of benthic.simulate --------------------------------------


def test_alternating_walker_is_the_simulate_gait_by_the_same_names():
    s = dict(alpha0=2.2, v0=1.2, steps=12, first_leg="left", decouple=False, kappa=0.05)
    sim = benthic.simulate(gamma=0.15, inertia_ratio=0.5, **s)
    w = benthic.Walker.alternating(torque=0.15, inertia=0.5, **s)
    same_stances(w.stances(), sim.stances)
    assert sim.stances["leg"][0] == -1.0 and sim.stances["w_start"][0] == pytest.approx(1.2)
    # In SI units: the torque and inertia of `benthic simulate --torque T --mass ...`.
    m, l, f, t = 0.35, 0.08, 1.3, 0.002
    sim = benthic.simulate(torque=t, mass=m, leg_length=l, frequency=f, **s)
    w = benthic.Walker.alternating(torque=t, mass=m, leg_length=l, frequency=f,
                                   inertia=0.5 * m * l * l, **s)
    same_stances(w.stances(), sim.stances)


def test_alternating_walker_defaults_are_simulates():
    d = benthic.defaults("simulate")
    assert (d["v0"], d["first_leg"], d["decouple"], d["kappa"]) == (0.0, "right", True, 0.0)
    sim = benthic.simulate(alpha0=2.25, gamma=0.1, steps=6)
    same_stances(benthic.Walker.alternating(2.25, 0.1, 6, inertia=d["inertia_ratio"]).stances(),
                 sim.stances)
    # Without the decoupling spin the heading drifts, as `benthic simulate --no-decouple`.
    drift = benthic.Walker.alternating(2.25, 0.1, 6, inertia=0.5, decouple=False)
    same_stances(drift.stances(), benthic.simulate(steps=6, decouple=False).stances)
    assert drift.state["heading"] != sim.walker.state["heading"]


def test_alternating_walker_old_name_is_refused():
    with pytest.raises(TypeError, match="decoupled"):
        benthic.Walker.alternating(2.25, 0.1, 4, decoupled=False)


# --- robot, rollout and study as the CLI runs them ---------------------------------------------


@needs_cli
def test_robot_shortcuts_apply_before_the_config_is_checked(tmp_path):
    # Too much work with the file's own trials, refused by name; fine with --trials 1.
    rig = tmp_path / "rig.toml"
    rig.write_text("[protocol]\ngammas = [0.1]\nrest = false\ntrials = 10000\nsteps = 200\n")
    with pytest.raises(ValueError) as e:
        benthic.robot(config=rig)
    assert "leg transitions" in str(e.value)
    assert str(e.value) == cli_error("robot", "--config", str(rig), "--out", str(tmp_path / "x"))
    g = run_cli(tmp_path, "robot", "--config", str(rig), "--trials", "1")
    r = benthic.robot(config=rig, trials=1)
    same(r.to_dict(), without_files(g))
    assert r.settings["protocol"]["trials"] == 1 and r.settings["protocol"]["steps"] == 200


@needs_cli
def test_rollout_checks_the_whole_train_config_as_the_cli(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("average_window = 0\n[env]\nmax_steps = 5\n")
    actions = DATA / "actions_alternating.csv"
    with pytest.raises(ValueError) as e:
        benthic.rollout(actions=actions, config=bad)
    assert str(e.value) == "invalid average_window = 0: expected at least 1"
    assert str(e.value) == cli_error("rollout", "--actions", str(actions), "--config", str(bad))
    good = tmp_path / "good.toml"
    good.write_text("[env]\nmax_steps = 5\n")
    p = subprocess.run([CLI, "rollout", "--actions", str(actions), "--config", str(good),
                        "--json"], check=True, capture_output=True, text=True)
    r = benthic.rollout(actions=actions, config=good)
    same(r.to_dict(), json.loads(p.stdout))
    assert len(r.steps["step"]) == 5


@needs_cli
def test_study_reports_the_shard_it_starts_from(tmp_path):
    r = benthic.study(tmp_path / "py", study="reward-weights", episodes=2, runs_per_weighting=1,
                      threads=1)
    assert r.shard_state == {"finished": 0, "resumed": 0, "todo": 3, "episodes_left": 6,
                             "damaged": []}
    # One result file cut short: both front ends say why and run that run again.
    results = sorted((tmp_path / "py" / "runs").glob("*.json"))
    assert len(results) == 3
    results[1].write_text(results[1].read_text()[:20])
    shutil.copytree(tmp_path / "py", tmp_path / "cli")
    p = subprocess.run([CLI, "study", "--threads", "1", "--out", str(tmp_path / "cli"), "--json"],
                       check=True, capture_output=True, text=True)
    warned = [l[len("warning: "):-len(": running the run again")].replace(
                  str(tmp_path / "cli"), str(tmp_path / "py"))
              for l in p.stderr.splitlines() if l.startswith("warning: ")]
    again = benthic.study(tmp_path / "py", threads=1)
    assert len(warned) == 1 and again.shard_state["damaged"] == warned
    assert again.shard_state["finished"] == 2 and again.shard_state["todo"] == 1
    assert again.runs_done == 1
    same(again.to_dict(), json.loads(p.stdout))
    merged = benthic.study(tmp_path / "merged", merge=[tmp_path / "py"])
    assert merged.shard_state is None


@needs_cli
def test_train_reports_its_env_steps_as_the_cli(tmp_path):
    p = subprocess.run([CLI, "train", "--episodes", "2", "--seed", "4", "--out",
                        str(tmp_path / "cli")], check=True, capture_output=True, text=True)
    said = [l for l in p.stderr.splitlines() if " env steps in " in l]
    assert said and said[0].startswith("2 episodes, ")
    steps = int(said[0].split(", ")[1].split(" env steps")[0])
    r = benthic.train(tmp_path / "py", episodes=2, seed=4)
    assert r.env_steps == steps == int(r.curve["steps"].sum())
    assert r.seconds > 0
    # A resumed run counts only its own part.
    more = benthic.train(tmp_path / "py", resume=True, episodes=3)
    assert more.env_steps == int(more.curve["steps"][2:].sum())


def test_settings_a_task_would_ignore_are_refused_as_the_cli_refuses_them(tmp_path):
    # The critical drag is located, not swept: the diagrams' drags and ranges do not apply.
    for key, value in [("cd", [0.3]), ("kappa", [0.1]), ("gamma_max", 1.0), ("v_max", 4.0)]:
        with pytest.raises(ValueError, match=f"^{key} is not a setting of the critical drag"):
            benthic.drag(critical=True, **{key: value})
    c = benthic.drag(critical=True, alpha0=2.25)
    assert c.summary["kappa_critical"] == pytest.approx(0.2137, abs=1e-3)
    # The list makes nothing, so it takes no folder, quick or selection.
    for kw in [{"quick": True}, {"only": "fig3"}, {"out": tmp_path}]:
        (name,) = kw
        with pytest.raises(ValueError, match=f"takes no {name}"):
            benthic.reproduce(list=True, **kw)
    listed = benthic.reproduce(list=True)
    assert [i["id"] for i in listed][:3] == ["table1", "fig2", "fig3"]
