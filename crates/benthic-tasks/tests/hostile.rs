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
