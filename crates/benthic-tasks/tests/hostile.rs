//! Hostile input (issue 14) to the files the tasks read: the TOML settings of `train`, `robot` and a
//! study, `policy.json` (then the rollout) and the actions CSV of `rollout` (then the rollout).
//! For any bytes and for mutated valid files, each returns `Ok` with finite numbers or an error of
//! one line, never panics, and finishes quickly.

use benthic_rl::env::EnvConfig;
use benthic_rl::train::{TrainConfig, Trainer};
use benthic_robot::config::RigConfig;
use benthic_tasks::rollout::{parse_actions, parse_policy, run, RolloutSettings};
use benthic_tasks::study::StudySettings;
use benthic_tasks::train::TrainSettings;
use proptest::prelude::*;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

const BOUND: Duration = Duration::from_secs(10);

fn assert_one_line(m: &str) {
    assert!(!m.is_empty() && !m.contains('\n'), "not one line: {m:?}");
}

fn ok_or_one_line<T, E: std::fmt::Display>(r: &Result<T, E>) -> Option<&T> {
    match r {
        Ok(v) => Some(v),
        Err(e) => {
            assert_one_line(&e.to_string());
            None
        }
    }
}

/// Which file a case is.
#[derive(Debug, Clone, Copy)]
enum Kind {
    Train,
    Robot,
    Study,
    Policy,
    Actions,
}

const KINDS: [Kind; 5] = [
    Kind::Train,
    Kind::Robot,
    Kind::Study,
    Kind::Policy,
    Kind::Actions,
];

/// Every entry point on `text` as `kind`.
fn entry(kind: Kind, text: &str) {
    let start = Instant::now();
    match kind {
        Kind::Train => {
            let r = benthic_tasks::from_toml::<TrainSettings>("train.toml", text);
            if let Some(s) = ok_or_one_line(&r) {
                ok_or_one_line(&s.validate());
            }
        }
        Kind::Robot => {
            ok_or_one_line(&RigConfig::from_toml(text));
        }
        Kind::Study => {
            let r = benthic_tasks::from_toml::<StudySettings>("study.toml", text);
            if let Some(s) = ok_or_one_line(&r) {
                ok_or_one_line(&s.plan());
            }
        }
        Kind::Policy => {
            if let Some(p) = ok_or_one_line(&parse_policy("policy.json", text)) {
                let r = run(&RolloutSettings::Policy(p.clone()));
                if let Some(r) = ok_or_one_line(&r) {
                    assert!(r.total_reward.is_finite());
                }
            }
        }
        Kind::Actions => {
            if let Some(c) = ok_or_one_line(&parse_actions("actions.csv", text)) {
                let s = RolloutSettings::Actions {
                    env: EnvConfig::default(),
                    commands: c.clone(),
                };
                if let Some(r) = ok_or_one_line(&run(&s)) {
                    assert!(r.total_reward.is_finite());
                }
            }
        }
    }
    assert!(
        start.elapsed() < BOUND,
        "{kind:?} took {:?}",
        start.elapsed()
    );
}

/// A valid file of each kind.
fn seeds() -> &'static [String; 5] {
    static S: OnceLock<[String; 5]> = OnceLock::new();
    S.get_or_init(|| {
        let mut c = TrainConfig::default();
        c.agent.hidden = vec![3];
        c.env.max_steps = 6;
        let policy = serde_json::to_string(&Trainer::new(c).unwrap().policy()).unwrap();
        [
            "seed = 4\nepisodes = 50\n[env]\ntarget_speed = 1.2\n[agent]\nnoise_sigma = 0.3\nhidden = [16, 8]\n".into(),
            RigConfig::default().to_toml(),
            "study = \"reward-weights\"\nepisodes = 10\nruns_per_weighting = 2\n[base.agent]\nhidden = [8]\n".into(),
            policy,
            "torque,omega,alpha0,leg\n0.5,10,1.2,1\n0.4,12,1.1,-1\n0.5,10,1.2,1\n".into(),
        ]
    })
}

fn mutate(b: &[u8], edits: &[(usize, u8, u8)]) -> String {
    let mut b = b.to_vec();
    for &(at, byte, kind) in edits {
        if b.is_empty() {
            b.push(byte);
            continue;
        }
        let i = at % b.len();
        match kind % 3 {
            0 => b[i] = byte,
            1 => b.insert(i, byte),
            _ => {
                b.remove(i);
            }
        }
    }
    String::from_utf8_lossy(&b).into_owned()
}

fn interesting() -> impl Strategy<Value = u8> {
    prop_oneof![
        any::<u8>(),
        prop::sample::select(b"[]{}\",:=.-+0123456789eE\n ".to_vec()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn any_bytes_give_ok_or_one_line(kind in 0..5usize, data in prop::collection::vec(interesting(), 0..300)) {
        entry(KINDS[kind], &String::from_utf8_lossy(&data));
    }

    #[test]
    fn mutated_files_give_ok_or_one_line(
        kind in 0..5usize,
        edits in prop::collection::vec((any::<usize>(), interesting(), any::<u8>()), 1..8),
    ) {
        entry(KINDS[kind], &mutate(seeds()[kind].as_bytes(), &edits));
    }
}

#[test]
fn the_seeds_are_valid() {
    for (k, s) in KINDS.iter().zip(seeds()) {
        entry(*k, s);
    }
    assert!(parse_policy("p", &seeds()[3]).is_ok());
    assert_eq!(parse_actions("a", &seeds()[4]).unwrap().len(), 3);
}

#[test]
fn a_policy_that_does_not_fit_its_environment_is_refused_naming_the_file() {
    let mut v: serde_json::Value = serde_json::from_str(&seeds()[3]).unwrap();
    v["actor"]["shape"]["sizes"] = serde_json::json!([4, 3, 5]);
    let e = parse_policy("policy.json", &v.to_string())
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "invalid policy policy.json: actor: layer sizes [4, 3, 5] do not fit the environment: expected 4 inputs and 4 outputs"
    );
    v["actor"]["shape"]["sizes"] = serde_json::json!([4, 1000000000000u64, 4]);
    let e = parse_policy("policy.json", &v.to_string())
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("invalid policy policy.json: actor: layer sizes"),
        "{e}"
    );
    v["actor"]["shape"]["sizes"] = serde_json::json!([4, 2, 4]);
    let e = parse_policy("policy.json", &v.to_string())
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "invalid policy policy.json: actor: 31 parameters where layer sizes [4, 2, 4] need 22"
    );
}

#[test]
fn a_policy_with_unknown_keys_is_refused_naming_the_key() {
    // A misspelt key would otherwise be dropped and the file taken for a policy without it.
    for path in [
        &["obscale"][..],
        &["actor", "layers"],
        &["actor", "shape", "activation"],
    ] {
        let mut v: serde_json::Value = serde_json::from_str(&seeds()[3]).unwrap();
        let (last, parents) = path.split_last().unwrap();
        let mut obj = &mut v;
        for p in parents {
            obj = &mut obj[*p];
        }
        obj[*last] = serde_json::json!(1);
        let e = parse_policy("policy.json", &v.to_string())
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("invalid policy policy.json")
                && e.contains(&format!("unknown field `{last}`"))
                && !e.contains('\n'),
            "{e}"
        );
    }
}

/// The committed seed corpus of the fuzz targets (`fuzz/seeds/<target>/`) is what the formats
/// write now: small valid files of every format, so the fuzzers start from inputs that parse. A
/// format change fails this test; `BENTHIC_BLESS=1 cargo test -p benthic-tasks --test hostile
/// fuzz_seeds` rewrites the seeds.
#[test]
fn fuzz_seeds_are_what_the_formats_write() {
    use benthic_kinematics::synth::{self, Rig};
    use benthic_rl::study::{Plan, Study, Sweep};
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fuzz/seeds");
    let bless = std::env::var_os("BENTHIC_BLESS").is_some();
    let stale = std::cell::RefCell::new(Vec::new());
    let put = |target: &str, name: &str, bytes: &[u8]| {
        let d = root.join(target);
        if bless {
            std::fs::create_dir_all(&d).unwrap();
            std::fs::write(d.join(name), bytes).unwrap();
        } else if std::fs::read(d.join(name)).ok().as_deref() != Some(bytes) {
            stale.borrow_mut().push(format!("{target}/{name}"));
        }
    };
    // Tracks: the first 30 frames of a noisy synthetic track in each format.
    let rig = Rig::default();
    let sim = synth::simulate(&synth::default_individuals()[0], &rig, true);
    let cut = |s: String| s.lines().take(34).collect::<Vec<_>>().join("\n") + "\n";
    let tracks = [
        ("plain", cut(synth::write_plain(&sim, &rig))),
        ("kinovea", cut(synth::write_kinovea(&sim, &rig))),
        ("dlc", cut(synth::write_dlc(&sim, &rig))),
    ];
    for (f, text) in &tracks {
        put(&format!("track_{f}"), &format!("{f}.csv"), text.as_bytes());
        put("track_detect", &format!("{f}.csv"), text.as_bytes());
    }
    put("train_toml", "train.toml", seeds()[0].as_bytes());
    put("robot_toml", "rig.toml", seeds()[1].as_bytes());
    put("study_toml", "study.toml", seeds()[2].as_bytes());
    put("policy_json", "policy.json", seeds()[3].as_bytes());
    put("actions_csv", "actions.csv", seeds()[4].as_bytes());
    // A checkpoint of a tiny run, as it is and (first byte odd) as a payload to seal.
    let mut c = TrainConfig {
        episodes: 2,
        eval_every: 1,
        ..TrainConfig::default()
    };
    c.env.max_steps = 4;
    c.agent.hidden = vec![3];
    c.agent.batch_size = 2;
    c.agent.buffer_size = 4;
    let mut t = Trainer::new(c).unwrap();
    t.run(None, |_, _| {}).unwrap();
    let ck = t.to_bytes().unwrap();
    put("checkpoint", "checkpoint.bin", &ck);
    let payload = [&[1u8][..], &ck[benthic_rl::train::CHECKPOINT_HEADER..]].concat();
    put("checkpoint", "payload.bin", &payload);
    // A study directory: the plan of the fuzz target, a result of its first run, a checkpoint.
    let plan = Plan::new(Study::RewardWeights, TrainConfig::default(), Some(3), 1).unwrap();
    let dir = tempfile_dir();
    let s = Sweep::create(&dir, plan.clone()).unwrap();
    s.run_one(&plan.runs[0], &|_| {}).unwrap();
    let result = std::fs::read(s.result_path(&plan.runs[0])).unwrap();
    put(
        "study_dir",
        "sweep.json",
        &[&[0u8][..], plan.to_json().as_bytes()].concat(),
    );
    // The run's wall-clock `seconds` is the one field no two runs share: compared without it.
    let mut result: serde_json::Value = serde_json::from_slice(&result).unwrap();
    result["seconds"] = serde_json::json!(0.0);
    let result = serde_json::to_vec(&result).unwrap();
    put("study_dir", "run.json", &[&[1u8][..], &result].concat());
    put("study_dir", "checkpoint.bin", &[&[2u8][..], &ck].concat());
    std::fs::remove_dir_all(&dir).unwrap();
    let stale = stale.into_inner();
    assert!(
        stale.is_empty(),
        "fuzz seeds differ from what the formats write: {stale:?} (BENTHIC_BLESS=1 rewrites them)"
    );
}

fn tempfile_dir() -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("benthic-seeds-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Found by the fuzzer (policy_json): serde's message quoted a string with a line break.
#[test]
fn a_quoted_line_break_stays_on_one_line() {
    let text = seeds()[3].replacen("\"linear\"", "\"\\n\"", 1);
    assert_ne!(text, seeds()[3]);
    let e = parse_policy("policy.json", &text).unwrap_err().to_string();
    assert_one_line(&e);
    assert!(e.contains("unknown variant `\\n`"), "{e}");
}

/// A leg of 1e308 was written out in full (309 digits) in the refusal.
#[test]
fn a_huge_number_in_actions_is_shown_short() {
    let e = parse_actions("a.csv", "torque,omega,alpha0,leg\n0.3,1,2.25,1e308\n")
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "invalid leg = 1e308 in a.csv row 1: expected -1 (left) or 1 (right)"
    );
}
