//! End-to-end tests of `benthic train` and `benthic rollout`: files, resume after a kill, the
//! actions replay against hand-computed numbers, and bad input.

use assert_cmd::Command;
use serde_json::Value;
use std::path::Path;

fn benthic() -> Command {
    Command::cargo_bin("benthic").unwrap()
}

const SMALL: &str =
    "seed = 5\nepisodes = 8\ncheckpoint_every = 2\neval_every = 2\n[agent]\nhidden = [24, 16]\nbatch_size = 16\n";

fn train(dir: &Path, extra: &[&str]) {
    let cfg = dir.join("small.toml");
    std::fs::write(&cfg, SMALL).unwrap();
    let out = benthic()
        .args([
            "train",
            "--config",
            cfg.to_str().unwrap(),
            "--out",
            dir.join("run").to_str().unwrap(),
        ])
        .args(extra)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn train_json_prints_the_summary_file_and_the_files_on_stdout() {
    let d = tempfile::tempdir().unwrap();
    let cfg = d.path().join("small.toml");
    std::fs::write(&cfg, SMALL).unwrap();
    let run = d.path().join("run");
    let out = benthic()
        .args([
            "train",
            "--config",
            cfg.to_str().unwrap(),
            "--json",
            "--out",
        ])
        .arg(&run)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut printed: Value = serde_json::from_slice(&out.stdout).unwrap();
    let files = printed["files"].as_array().unwrap().clone();
    assert!(files
        .iter()
        .any(|f| f.as_str().unwrap().ends_with("policy.json")));
    printed.as_object_mut().unwrap().remove("files");
    let stored: Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("summary.json")).unwrap()).unwrap();
    assert_eq!(printed, stored);
    assert_eq!(stored["episodes"], 8);
}

#[test]
fn train_writes_every_output_and_rollout_replays_the_policy() {
    let d = tempfile::tempdir().unwrap();
    train(d.path(), &[]);
    let run = d.path().join("run");
    for f in [
        "learning_curve.csv",
        "learning_curve.png",
        "learning_curve.svg",
        "paths.png",
        "paths.csv",
        "best_episode.csv",
        "greedy_episode.csv",
        "best_controls.png",
        "best_on_bifurcation.png",
        "policy.json",
        "policy_final.json",
        "evaluations.csv",
        "summary.json",
        "config.toml",
        "checkpoint.bin",
    ] {
        assert!(run.join(f).exists(), "missing {f}");
    }
    let evals = std::fs::read_to_string(run.join("evaluations.csv")).unwrap();
    assert!(evals.starts_with("episode,reward,steps,distance,mean_torque,gait"));
    assert_eq!(
        evals.lines().count(),
        5,
        "evaluations at episodes 2, 4, 6, 8"
    );
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("summary.json")).unwrap()).unwrap();
    let curve = std::fs::read_to_string(run.join("learning_curve.csv")).unwrap();
    assert_eq!(curve.lines().count(), 9);
    assert!(curve
        .starts_with("episode,reward,average,steps,terminated,distance,final_x,gait,critic_loss"));
    let out = benthic()
        .args([
            "rollout",
            "--policy",
            run.join("policy.json").to_str().unwrap(),
            "--json",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let steps = v["steps"].as_array().unwrap();
    assert!(!steps.is_empty() && steps.len() <= 30);
    for k in ["x", "y", "vx", "vy", "reward"] {
        assert!(steps[0][k].is_number());
    }
    // policy.json is the best evaluated actor: its replay earns the best evaluation's reward.
    let replayed: f64 = steps.iter().map(|s| s["reward"].as_f64().unwrap()).sum();
    let best = summary["best_evaluation"]["reward"].as_f64().unwrap();
    assert!((replayed - best).abs() < 1e-9, "{replayed} vs {best}");
    assert_eq!(summary["greedy"]["reward"].as_f64().unwrap(), best);
}

#[test]
fn resume_after_kill_gives_the_uninterrupted_result() {
    let d = tempfile::tempdir().unwrap();
    let cfg = d.path().join("c.toml");
    std::fs::write(&cfg, "seed = 9\nepisodes = 40\ncheckpoint_every = 3\n[agent]\nhidden = [24, 16]\nbatch_size = 16\n").unwrap();
    let straight = d.path().join("straight");
    let out = benthic()
        .args([
            "train",
            "--config",
            cfg.to_str().unwrap(),
            "--out",
            straight.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    // Start, kill once a checkpoint exists, resume.
    let killed = d.path().join("killed");
    let bin = assert_cmd::cargo::cargo_bin("benthic");
    let mut child = std::process::Command::new(&bin)
        .args([
            "train",
            "--config",
            cfg.to_str().unwrap(),
            "--out",
            killed.to_str().unwrap(),
        ])
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    while !killed.join("checkpoint.bin").exists() {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    let _ = child.kill();
    let _ = child.wait();
    let out = benthic()
        .args(["train", "--resume", "--out", killed.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for f in [
        "learning_curve.csv",
        "policy.json",
        "best_episode.csv",
        "greedy_episode.csv",
    ] {
        assert_eq!(
            std::fs::read(straight.join(f)).unwrap(),
            std::fs::read(killed.join(f)).unwrap(),
            "{f} differs after resume"
        );
    }
}

#[test]
fn rollout_of_actions_matches_hand_computed_steps() {
    let d = tempfile::tempdir().unwrap();
    let csv = d.path().join("a.csv");
    // From rest, right foot straight to the side (alpha0 = pi/2), T = 0.5, omega = 1: the body
    // circles the foot at (1, 0) by s = 0.25 rad: (1 - cos s, sin s), velocity 0.5 (sin s, cos s).
    std::fs::write(
        &csv,
        "torque,omega,alpha0,leg\n0.5,1,1.5707963267948966,1\n0.2,1,2.2,-1\n",
    )
    .unwrap();
    let out = benthic()
        .args(["rollout", "--actions", csv.to_str().unwrap(), "--json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    let s0 = &v["steps"][0];
    let s: f64 = 0.25;
    let want = [
        ("x", 1.0 - s.cos()),
        ("y", s.sin()),
        ("vx", 0.5 * s.sin()),
        ("vy", 0.5 * s.cos()),
    ];
    for (k, w) in want {
        assert!(
            (s0[k].as_f64().unwrap() - w).abs() < 1e-12,
            "{k}: {} vs {w}",
            s0[k]
        );
    }
    let r = -(0.5 * s.cos() - 1.0f64).abs() + s.sin() * 0.5;
    assert!((s0["reward"].as_f64().unwrap() - r).abs() < 1e-12);
    assert_eq!(v["steps"].as_array().unwrap().len(), 2);
}

#[test]
fn bad_input_exits_with_code_2() {
    let d = tempfile::tempdir().unwrap();
    let csv = d.path().join("bad.csv");
    std::fs::write(&csv, "torque,omega,alpha0,leg\n0.5,1,1.0,0.5\n").unwrap();
    benthic()
        .args(["rollout", "--actions", csv.to_str().unwrap()])
        .assert()
        .code(2);
    std::fs::write(&csv, "torque,omega,alpha0,leg\n5,1,1.0,1\n").unwrap();
    benthic()
        .args(["rollout", "--actions", csv.to_str().unwrap()])
        .assert()
        .code(2);
    benthic()
        .args([
            "train",
            "--episodes",
            "0",
            "--out",
            d.path().to_str().unwrap(),
        ])
        .assert()
        .code(2);
    let cfg = d.path().join("c.toml");
    for bad in ["[agent]\ndiscount = 1.5\n", "[agent]\nunknown_key = 1\n"] {
        std::fs::write(&cfg, bad).unwrap();
        benthic()
            .args([
                "train",
                "--config",
                cfg.to_str().unwrap(),
                "--out",
                d.path().to_str().unwrap(),
            ])
            .assert()
            .code(2);
    }
    benthic()
        .args([
            "train",
            "--resume",
            "--out",
            d.path().join("none").to_str().unwrap(),
        ])
        .assert()
        .code(2);
}

/// A seed above 2^63 - 1 (TOML's largest integer; half of a study's run seeds are above it) was
/// written into `config.toml` as a number no TOML reader takes back: it is written as digits in
/// a string, and the run it gives again from that file is the same run.
#[test]
fn a_seed_above_tomls_integers_reads_back_from_config_toml() {
    let dir = tempfile::tempdir().unwrap();
    train(dir.path(), &["--seed", "18446744073709551615"]);
    let run = dir.path().join("run");
    let cfg = std::fs::read_to_string(run.join("config.toml")).unwrap();
    assert!(
        cfg.starts_with("seed = \"18446744073709551615\"\n"),
        "{cfg}"
    );
    let again = dir.path().join("again");
    benthic()
        .args(["train", "--config"])
        .arg(run.join("config.toml"))
        .arg("--out")
        .arg(&again)
        .assert()
        .success();
    let curve = |d: &Path| std::fs::read_to_string(d.join("learning_curve.csv")).unwrap();
    assert_eq!(curve(&run), curve(&again));
}

/// Adam with `beta2 = 1e-10` makes the weights overflow within a few episodes: the run ends
/// with exit code 2 and the settings to change, not the environment's refusal of a NaN action.
#[test]
fn a_diverging_run_names_the_settings_to_change() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join("diverge.toml");
    std::fs::write(&cfg, format!("{SMALL}beta2 = 1e-10\n")).unwrap();
    let out = benthic()
        .args(["train", "--config", cfg.to_str().unwrap(), "--out"])
        .arg(dir.path().join("run"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("training diverged in episode 8: the policy's action is [NaN, NaN, NaN, NaN]")
            && err.contains("take beta2 nearer 1"),
        "{err}"
    );
}
