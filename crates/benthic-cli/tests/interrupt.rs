//! SIGTERM (what SLURM sends before SIGKILL on preemption or `scancel`) stops `benthic train`
//! after the current episode with its checkpoint written (exit 143), and the resumed run is the
//! run that was never stopped, bit for bit.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Duration;

const CONFIG: &str = "seed = 7\nepisodes = 1000000\ncheckpoint_every = 100000\neval_every = 5\n[agent]\nhidden = [16, 16]\nbatch_size = 8\nbuffer_size = 200\n";

fn benthic() -> Command {
    Command::new(assert_cmd::cargo::cargo_bin("benthic"))
}

fn train(cfg: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    benthic()
        .args(["train", "--config"])
        .arg(cfg)
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

#[test]
fn sigterm_checkpoints_and_the_resumed_run_equals_an_unstopped_one() {
    let dir = tempfile::tempdir().unwrap();
    let cfg = dir.path().join("long.toml");
    std::fs::write(&cfg, CONFIG).unwrap();
    let stopped = dir.path().join("stopped");
    let child = benthic()
        .args(["train", "--config"])
        .arg(&cfg)
        .arg("--out")
        .arg(&stopped)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_secs(3));
    let pid = child.id().to_string();
    assert!(Command::new("kill")
        .args(["-TERM", &pid])
        .status()
        .unwrap()
        .success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(143), "{err}");
    let episode: usize = err
        .split("stopped at episode ")
        .nth(1)
        .and_then(|s| s.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no episode in {err}"));
    assert!(episode > 0);
    assert!(stopped.join("checkpoint.bin").is_file());
    // Resume to two episodes more, and run the same settings to there without a stop.
    let n = (episode + 2).to_string();
    let resumed = benthic()
        .args(["train", "--resume", "--episodes", &n, "--out"])
        .arg(&stopped)
        .output()
        .unwrap();
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    let straight = dir.path().join("straight");
    let r = train(&cfg, &straight, &["--episodes", &n]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    for f in ["learning_curve.csv", "evaluations.csv", "policy.json"] {
        assert_eq!(
            std::fs::read(stopped.join(f)).unwrap(),
            std::fs::read(straight.join(f)).unwrap(),
            "{f} differs after a SIGTERM at episode {episode}"
        );
    }
}

#[test]
fn sigint_stops_reproduce_between_items_keeping_the_finished_ones() {
    // One signal used to be ignored until a learning item looked at it: with none left,
    // `reproduce` ran to the end and exited 0.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("made");
    let child = benthic()
        .args(["reproduce", "--only", "table1,orbit-diagram", "--out"])
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The folder is made after the signal handlers are registered and before the first item
    // (the kinematics of Table 1, which has no stop point of its own), so the signal arrives
    // while that item is being made.
    let mut waited = 0;
    while !out.is_dir() {
        assert!(waited < 60_000, "reproduce made no folder in a minute");
        std::thread::sleep(Duration::from_millis(10));
        waited += 10;
    }
    assert!(Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap()
        .success());
    let done = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&done.stderr);
    assert_eq!(done.status.code(), Some(143), "{err}");
    assert!(
        err.lines()
            .any(|l| l.starts_with("stopped: stopped on request after 1 of 2 items")),
        "{err}"
    );
    let made: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(made.len(), 1, "{made:?} {err}");
    assert!(!made.iter().any(|m| m.contains("orbit")), "{made:?}");
}
