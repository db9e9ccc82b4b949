//! End-to-end tests of `benthic sweep` and `benthic sweep merge`: outputs, shards merged equal a
//! local run byte for byte, a killed sweep resumes without recomputing finished runs, bad input.

use assert_cmd::Command;
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

fn benthic() -> Command {
    Command::cargo_bin("benthic").unwrap()
}

const TINY: &str = "episodes = 6\ncheckpoint_every = 2\naverage_window = 3\n[agent]\nhidden = [8, 8]\nbatch_size = 8\nbuffer_size = 200\n";

fn config(dir: &Path, text: &str) -> PathBuf {
    let p = dir.join("tiny.toml");
    std::fs::write(&p, text).unwrap();
    p
}

fn sweep(args: &[&str]) -> std::process::Output {
    let out = benthic().arg("sweep").args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn sweep_writes_every_output_and_shards_merge_to_the_local_report() {
    let d = tempfile::tempdir().unwrap();
    let cfg = config(d.path(), TINY);
    let local = d.path().join("local");
    let common = [
        "--study",
        "all",
        "--runs-per-weighting",
        "2",
        "--config",
        s(&cfg),
    ];
    let out = sweep(
        &[
            &common[..],
            &["--threads", "2", "--json", "--out", s(&local)],
        ]
        .concat(),
    );
    let printed: Value = serde_json::from_slice(&out.stdout).unwrap();
    let report_text = std::fs::read_to_string(local.join("report.json")).unwrap();
    let report: Value = serde_json::from_str(&report_text).unwrap();
    assert_eq!(printed, report);
    assert_eq!(report["planned"], 33);
    assert_eq!(report["complete"], true);
    assert_eq!(report["runs"].as_array().unwrap().len(), 33);
    assert_eq!(report["paper"]["hyperparameters_converged"][0], 17);
    let run0 = &report["runs"][0];
    for k in ["seed", "settings", "greedy_gait", "converged", "first_seen"] {
        assert!(!run0[k].is_null(), "{k} missing");
    }
    assert_eq!(
        report["hyperparameters"]["by_value"]
            .as_array()
            .unwrap()
            .len(),
        9
    );
    for f in [
        "sweep.json",
        "runs.csv",
        "report.md",
        "curves_hyperparameters.png",
        "curves_reward_weights.svg",
        "table_hyperparameters.png",
        "runs/hyperparameters-000.json",
        "runs/reward-weights-005.json",
    ] {
        assert!(local.join(f).is_file(), "{f}");
    }
    let csv = std::fs::read_to_string(local.join("runs.csv")).unwrap();
    assert_eq!(csv.lines().count(), 34);
    assert!(csv.starts_with("id,study,index,study_index,label,seed,noise_sigma,discount,"));
    let md = std::fs::read_to_string(local.join("report.md")).unwrap();
    assert!(md.contains("17 of 27"));
    assert!(md.contains("## By hyperparameter value"));

    // Two shards on "two machines", merged.
    let mut shards = Vec::new();
    for i in 0..2 {
        let dir = d.path().join(format!("shard{i}"));
        sweep(
            &[
                &common[..],
                &[
                    "--shard",
                    &format!("{i}/2"),
                    "--threads",
                    "1",
                    "--out",
                    s(&dir),
                ],
            ]
            .concat(),
        );
        let part: Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("report.json")).unwrap())
                .unwrap();
        assert_eq!(part["complete"], false);
        assert_eq!(part["finished"], if i == 0 { 17 } else { 16 });
        shards.push(dir);
    }
    let merged = d.path().join("merged");
    let out = sweep(&[
        "merge",
        s(&shards[0]),
        s(&shards[1]),
        "--out",
        s(&merged),
        "--json",
    ]);
    assert_eq!(
        serde_json::from_slice::<Value>(&out.stdout).unwrap(),
        report
    );
    assert_eq!(
        std::fs::read_to_string(merged.join("report.json")).unwrap(),
        report_text
    );
    assert_eq!(
        std::fs::read(merged.join("report.md")).unwrap(),
        std::fs::read(local.join("report.md")).unwrap()
    );

    // Grown to 3 repeats per weighting from the local study: its 33 runs are taken (the
    // reward-weight ones under this plan's ids) and only the 3 third repeats run.
    let grown = d.path().join("grown");
    let common3 = [&common[..3], &["3"], &common[4..]].concat();
    let out = benthic()
        .arg("sweep")
        .args(&common3)
        .args(["--reuse", s(&local), "--json", "--out", s(&grown)])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(err.contains("took 33 finished runs from"), "{err}");
    assert!(err.contains("3 runs of all"), "{err}");
    let g: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(
        (g["planned"].as_u64(), g["complete"].as_bool()),
        (Some(36), Some(true))
    );
    let rewards = |dir: &Path, id: &str| {
        let r: Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join("runs").join(id)).unwrap())
                .unwrap();
        r["rewards"].clone()
    };
    // Repeat 1 of weighting 1:1 is run 3 of the K = 2 study and run 4 of the K = 3 study.
    assert_eq!(
        rewards(&grown, "reward-weights-004.json"),
        rewards(&local, "reward-weights-003.json")
    );
}

fn mtimes(dir: &Path) -> BTreeMap<String, SystemTime> {
    std::fs::read_dir(dir.join("runs"))
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .filter(|e| e.file_name().to_string_lossy().ends_with(".json"))
                .map(|e| {
                    (
                        e.file_name().to_string_lossy().into_owned(),
                        e.metadata().unwrap().modified().unwrap(),
                    )
                })
                .collect()
        })
        .unwrap_or_default()
}

#[test]
fn killed_sweep_resumes_without_recomputing_finished_runs() {
    let d = tempfile::tempdir().unwrap();
    // Slow enough (hundreds of ms a run) to be killed part way.
    let cfg = config(
        d.path(),
        "episodes = 40\ncheckpoint_every = 5\naverage_window = 5\n[agent]\nhidden = [32, 32]\nbatch_size = 16\nbuffer_size = 500\n",
    );
    let args = |out: &Path| {
        vec![
            "sweep".to_string(),
            "--study".into(),
            "hyperparameters".into(),
            "--config".into(),
            s(&cfg).into(),
            "--threads".into(),
            "1".into(),
            "--out".into(),
            s(out).into(),
        ]
    };
    let whole = d.path().join("whole");
    benthic().args(args(&whole)).assert().success();
    let killed = d.path().join("killed");
    let bin = assert_cmd::cargo::cargo_bin("benthic");
    let mut child = std::process::Command::new(&bin)
        .args(args(&killed))
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    while mtimes(&killed).len() < 3 && t0.elapsed() < Duration::from_secs(120) {
        std::thread::sleep(Duration::from_millis(10));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let before = mtimes(&killed);
    assert!(!before.is_empty(), "no run finished before the kill");
    assert!(before.len() < 27, "the sweep finished before the kill");
    std::thread::sleep(Duration::from_millis(20));
    // Resume with only --out: the plan is the directory's.
    let out = benthic()
        .args(["sweep", "--out", s(&killed)])
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(&format!("{} runs already finished", before.len())),
        "{err}"
    );
    let after = mtimes(&killed);
    assert_eq!(after.len(), 27);
    for (f, m) in &before {
        assert_eq!(after[f], *m, "{f} was recomputed");
    }
    assert_eq!(
        std::fs::read_to_string(killed.join("report.json")).unwrap(),
        std::fs::read_to_string(whole.join("report.json")).unwrap()
    );
    assert!(!killed
        .join("checkpoints")
        .read_dir()
        .map(|mut r| r.next().is_some())
        .unwrap_or(false));
}

#[test]
fn bad_input_exits_2_with_one_line() {
    let d = tempfile::tempdir().unwrap();
    let cfg = config(d.path(), TINY);
    let out = d.path().join("o");
    let o = s(&out);
    let c = s(&cfg);
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["--study", "all", "--shard", "3/2", "--out", o],
            "invalid shard",
        ),
        (
            vec!["--study", "all", "--shard", "x", "--out", o],
            "invalid shard",
        ),
        (vec!["--study", "everything", "--out", o], "unknown study"),
        (
            vec!["--study", "all", "--episodes", "0", "--out", o],
            "invalid --episodes 0",
        ),
        (
            vec!["--study", "all", "--runs-per-weighting", "0", "--out", o],
            "invalid --runs-per-weighting 0",
        ),
        (
            vec![
                "--study",
                "hyperparameters",
                "--runs-per-weighting",
                "5",
                "--out",
                o,
            ],
            "invalid runs_per_weighting = 5 for the hyperparameters study",
        ),
        (
            vec!["--study", "all", "--threads", "-2", "--out", o],
            "invalid --threads -2",
        ),
        (vec!["--study", "all"], "--out DIR is required"),
        (vec!["--out", o], "a new study needs its name"),
        (
            vec![
                "--study",
                "all",
                "--config",
                "/nonexistent.toml",
                "--out",
                o,
            ],
            "cannot read config",
        ),
        (vec!["merge", o, "--out", o], "not a sweep directory"),
        (
            vec!["--study", "all", "--reuse", "/nonexistent", "--out", o],
            "cannot reuse /nonexistent",
        ),
    ];
    for (args, want) in cases {
        let r = benthic().arg("sweep").args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
    // A directory holding another sweep.
    sweep(&[
        "--study",
        "hyperparameters",
        "--config",
        c,
        "--episodes",
        "2",
        "--out",
        o,
    ]);
    let r = benthic()
        .args([
            "sweep",
            "--study",
            "hyperparameters",
            "--config",
            c,
            "--episodes",
            "3",
            "--out",
            o,
        ])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("holds another sweep"));
    // A study cannot reuse itself.
    let r = benthic()
        .args(["sweep", "--reuse", o, "--out", o])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("in itself"));
    let bad = config(d.path(), "episodes = 5\n[agent]\nnoise = 1\n");
    let r = benthic()
        .args([
            "sweep",
            "--study",
            "all",
            "--config",
            s(&bad),
            "--out",
            s(&d.path().join("p")),
        ])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert_eq!(String::from_utf8_lossy(&r.stderr).trim().lines().count(), 1);
}

/// A result file with an impossible reward (1e308: finite, so it passed) stopped a merge at the
/// figure with exit code 1 and a half-written folder; it is refused by name, and a resumed study
/// says which files it runs again instead of replacing them without a word.
#[test]
fn a_damaged_result_is_named_by_merge_and_by_a_resumed_study() {
    let d = tempfile::tempdir().unwrap();
    let cfg = config(d.path(), TINY);
    let out = d.path().join("st");
    sweep(&[
        "--study",
        "reward-weights",
        "--runs-per-weighting",
        "1",
        "--episodes",
        "2",
        "--config",
        s(&cfg),
        "--out",
        s(&out),
    ]);
    let damaged = out.join("runs").join("reward-weights-000.json");
    let mut run: Value = serde_json::from_str(&std::fs::read_to_string(&damaged).unwrap()).unwrap();
    run["averages"][0] = serde_json::json!(1e308);
    std::fs::write(&damaged, run.to_string()).unwrap();
    let merged = d.path().join("merged");
    let r = benthic()
        .args(["sweep", "merge", s(&out), "--out", s(&merged)])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&r.stderr);
    assert_eq!(r.status.code(), Some(2), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains(&format!(
            "invalid {}: a reward of 1e308, beyond the +-1e12 any episode can earn",
            damaged.display()
        )),
        "{err}"
    );
    assert!(!merged.join("sweep.json").exists() && !merged.join("report.json").exists());
    let r = sweep(&["--out", s(&out)]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        err.contains(&format!(
            "warning: invalid {}: a reward of 1e308, beyond the +-1e12 any episode can earn: running the run again",
            damaged.display()
        )),
        "{err}"
    );
    let again: Value = serde_json::from_str(&std::fs::read_to_string(&damaged).unwrap()).unwrap();
    assert!(again["averages"][0].as_f64().unwrap().abs() < 1e3);
}
