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
