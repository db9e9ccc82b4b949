//! Hostile input (issue 14): checkpoints (`Trainer::from_bytes`, `load`), policies, and the files
//! of a study directory (`sweep.json`, run files, checkpoints). For any bytes, flipped, cut or
//! extended checkpoints, and mutated valid files, every reader returns `Ok` or an error of one
//! line, never panics, and finishes quickly.

use benthic_rl::study::{Plan, Shard, Study, Sweep};
use benthic_rl::train::{seal_checkpoint, Policy, TrainConfig, Trainer, CHECKPOINT_HEADER};
use proptest::prelude::*;
use std::sync::OnceLock;
use std::time::{Duration, Instant};

const BOUND: Duration = Duration::from_secs(10);

fn tiny() -> TrainConfig {
    let mut c = TrainConfig {
        episodes: 3,
        checkpoint_every: 1,
        average_window: 2,
        eval_every: 1,
        ..TrainConfig::default()
    };
    c.env.max_steps = 4;
    c.agent.hidden = vec![3];
    c.agent.batch_size = 2;
    c.agent.buffer_size = 6;
    c
}

/// A checkpoint of a tiny run after 3 episodes (a few kilobytes), and its trainer.
fn checkpoint() -> &'static (Vec<u8>, Vec<u8>) {
    static CK: OnceLock<(Vec<u8>, Vec<u8>)> = OnceLock::new();
    CK.get_or_init(|| {
        let mut t = Trainer::new(tiny()).unwrap();
        t.run(None, |_, _| {}).unwrap();
        let bytes = t.to_bytes().unwrap();
        let payload = bytes[CHECKPOINT_HEADER..].to_vec();
        (bytes, payload)
    })
}

fn assert_one_line(m: &str) {
    assert!(!m.is_empty() && !m.contains('\n'), "not one line: {m:?}");
}

/// `from_bytes` on `bytes`: an error of one line, or a trainer that runs an episode.
fn decode(bytes: &[u8]) -> bool {
    let start = Instant::now();
    let ok = match Trainer::from_bytes(bytes) {
        Err(e) => {
            assert_one_line(&e.to_string());
            false
        }
        Ok(mut t) => {
            // A state that passed the checks must be usable (small sizes only: the settings may
            // have been changed too).
            if t.config.agent.hidden.iter().sum::<usize>() <= 64
                && t.config.agent.buffer_size <= 10_000
                && t.config.env.max_steps <= 100
            {
                if let Err(e) = t.run_episode() {
                    assert_one_line(&e.to_string());
                }
            }
            true
        }
    };
    assert!(start.elapsed() < BOUND);
    ok
}

fn mutate(b: &[u8], edits: &[(usize, u8, u8)]) -> Vec<u8> {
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
    b
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn any_bytes_are_refused_on_one_line(data in prop::collection::vec(any::<u8>(), 0..400)) {
        prop_assert!(!decode(&data));
    }

    #[test]
    fn a_flipped_byte_is_refused(at in any::<usize>(), bit in 0..8u8) {
        let (bytes, _) = checkpoint();
        let mut b = bytes.clone();
        let i = at % b.len();
        b[i] ^= 1 << bit;
        prop_assert!(!decode(&b));
    }

    #[test]
    fn a_cut_or_extended_checkpoint_is_refused(cut in any::<usize>(), tail in prop::collection::vec(any::<u8>(), 1..20)) {
        let (bytes, _) = checkpoint();
        prop_assert!(!decode(&bytes[..cut % bytes.len()]));
        let mut long = bytes.clone();
        long.extend(&tail);
        prop_assert!(!decode(&long));
    }

    #[test]
    fn a_mutated_state_behind_a_valid_checksum_never_panics(
        edits in prop::collection::vec((any::<usize>(), any::<u8>(), any::<u8>()), 1..6),
    ) {
        let (_, payload) = checkpoint();
        decode(&seal_checkpoint(&mutate(payload, &edits)));
    }

    #[test]
    fn mutated_policies_are_checked(edits in prop::collection::vec((any::<usize>(), any::<u8>(), any::<u8>()), 1..6)) {
        let json = policy_json();
        let text = String::from_utf8_lossy(&mutate(json.as_bytes(), &edits)).into_owned();
        if let Ok(p) = serde_json::from_str::<Policy>(&text) {
            let start = Instant::now();
            match p.rollout() {
                Err(e) => assert_one_line(&e.to_string()),
                Ok(steps) => prop_assert!(steps.iter().all(|s| s.reward.is_finite())),
            }
            prop_assert!(start.elapsed() < BOUND);
        }
    }

    #[test]
    fn mutated_study_files_are_ok_or_one_line(
        which in 0..3usize,
        edits in prop::collection::vec((any::<usize>(), any::<u8>(), any::<u8>()), 1..6),
    ) {
        let dir = tempfile::tempdir().unwrap();
        let (plan, result) = study_files();
        let sweep = Sweep::create(dir.path(), plan.clone()).unwrap();
        let spec = &plan.runs[0];
        let run = sweep.result_path(spec);
        std::fs::create_dir_all(run.parent().unwrap()).unwrap();
        std::fs::create_dir_all(sweep.checkpoint_path(spec).parent().unwrap()).unwrap();
        match which {
            0 => std::fs::write(dir.path().join("sweep.json"), mutate(plan.to_json().as_bytes(), &edits)).unwrap(),
            1 => std::fs::write(&run, mutate(result.as_bytes(), &edits)).unwrap(),
            _ => std::fs::write(sweep.checkpoint_path(spec), mutate(&checkpoint().0, &edits)).unwrap(),
        }
        let start = Instant::now();
        match Sweep::open(dir.path()) {
            Err(e) => assert_one_line(&e.to_string()),
            Ok(s) => {
                let todo = s.todo(Shard::ALL).len();
                match s.results() {
                    Err(e) => assert_one_line(&e.to_string()),
                    Ok(r) => prop_assert_eq!(r.len() + todo, s.plan.runs.len()),
                }
                for spec in &s.plan.runs {
                    s.done_episodes(spec);
                }
            }
        }
        prop_assert!(start.elapsed() < BOUND);
    }
}

fn policy_json() -> &'static str {
    static P: OnceLock<String> = OnceLock::new();
    P.get_or_init(|| {
        let t = Trainer::from_bytes(&checkpoint().0).unwrap();
        serde_json::to_string(&t.policy()).unwrap()
    })
}

/// A plan of three tiny runs and a valid result file of its first run (the text as written).
fn study_files() -> &'static (Plan, String) {
    static S: OnceLock<(Plan, String)> = OnceLock::new();
    S.get_or_init(|| {
        let mut base = tiny();
        base.eval_every = 0;
        let plan = Plan::new(Study::RewardWeights, base, Some(2), 1).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let s = Sweep::create(dir.path(), plan.clone()).unwrap();
        s.run_one(&plan.runs[0], &|_| {}).unwrap();
        let text = std::fs::read_to_string(s.result_path(&plan.runs[0])).unwrap();
        (plan, text)
    })
}

#[test]
fn a_valid_checkpoint_round_trips() {
    let (bytes, _) = checkpoint();
    let t = Trainer::from_bytes(bytes).unwrap();
    assert_eq!(&t.to_bytes().unwrap(), bytes);
}

#[test]
fn load_names_the_file_and_the_way_forward() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("checkpoint.bin");
    let (bytes, _) = checkpoint();
    let cases: [(&[u8], &str); 4] = [
        (&bytes[..bytes.len() / 2], "truncated ("),
        (&bytes[..5], "truncated (5 bytes, not even a header)"),
        (
            b"old format without a header",
            "not a benthic-rl checkpoint",
        ),
        (
            &[bytes.as_slice(), b"xx"].concat(),
            "2 bytes of trailing garbage",
        ),
    ];
    for (b, want) in cases {
        std::fs::write(&p, b).unwrap();
        let e = Trainer::load(&p).err().unwrap().to_string();
        assert_one_line(&e);
        assert!(e.contains(want), "{e}");
        assert!(
            e.starts_with(&format!("checkpoint: {}: ", p.display())),
            "{e}"
        );
        assert!(
            e.ends_with("delete it to restart the run from scratch"),
            "{e}"
        );
    }
    let mut flipped = bytes.clone();
    let last = flipped.len() - 1;
    flipped[last] ^= 4;
    std::fs::write(&p, &flipped).unwrap();
    let e = Trainer::load(&p).err().unwrap().to_string();
    assert!(e.contains("corrupt (its checksum does not match)"), "{e}");
    let mut version = bytes.clone();
    version[8] = 9;
    std::fs::write(&p, &version).unwrap();
    let e = Trainer::load(&p).err().unwrap().to_string();
    assert!(
        e.contains("checkpoint format version 9, this program reads version 2 (written by a newer benthic)"),
        "{e}"
    );
    // A version 1 checkpoint (before TD3 and SAC) is refused with a message saying why.
    version[8] = 1;
    std::fs::write(&p, &version).unwrap();
    let e = Trainer::load(&p).err().unwrap().to_string();
    assert!(
        e.contains("checkpoint format version 1, this program reads version 2 (written by an older benthic, before TD3 and SAC)")
            && e.ends_with("delete it to restart the run from scratch"),
        "{e}"
    );
}

#[test]
fn policies_that_do_not_fit_are_refused() {
    let good: Policy = serde_json::from_str(policy_json()).unwrap();
    good.check().unwrap();
    type Edit = fn(&mut Policy);
    let cases: [(Edit, &str); 5] = [
        (|p| { p.actor.params.pop(); }, "actor: 30 parameters where layer sizes [4, 3, 4] need 31"),
        (|p| p.actor.shape.sizes = vec![], "actor: layer sizes []: expected two to 1000 widths in 1..=100000"),
        (|p| p.actor.shape.sizes = vec![5, 3, 4], "actor: layer sizes [5, 3, 4] do not fit the environment: expected 4 inputs and 4 outputs"),
        (|p| p.actor.shape.sizes = vec![4, 100_000, 100_000, 4], "actor: layer sizes [4, 100000, 100000, 4] give more than 100000000 parameters"),
        (|p| p.actor.params[0] = f32::INFINITY, "actor: parameter 0 is not finite"),
    ];
    for (edit, want) in cases {
        let mut p = good.clone();
        edit(&mut p);
        assert_eq!(p.check().unwrap_err().to_string(), want);
        assert_eq!(p.rollout().unwrap_err().to_string(), want);
    }
}

#[test]
fn a_truncated_run_file_does_not_count_as_finished() {
    let dir = tempfile::tempdir().unwrap();
    let (plan, result) = study_files();
    let s = Sweep::create(dir.path(), plan.clone()).unwrap();
    let spec = &plan.runs[0];
    std::fs::create_dir_all(s.result_path(spec).parent().unwrap()).unwrap();
    std::fs::write(s.result_path(spec), result).unwrap();
    assert!(s.is_finished(spec));
    std::fs::write(s.result_path(spec), &result[..result.len() / 2]).unwrap();
    assert!(!s.is_finished(spec));
    assert_eq!(s.todo(Shard::ALL).len(), 3);
    let e = s.results().unwrap_err().to_string();
    assert!(e.contains("delete it to run the run again"), "{e}");
    // Another plan's (or a hand-edited) result is not this run's.
    let other = result.replacen("\"episodes\":2", "\"episodes\":3", 1);
    std::fs::write(s.result_path(spec), other).unwrap();
    assert!(!s.is_finished(spec));
    // A temporary left by a killed writer is removed when the study starts.
    let tmp = dir
        .path()
        .join("runs")
        .join(format!("{}stale", benthic_io_prefix()));
    std::fs::write(&tmp, b"half").unwrap();
    std::fs::write(s.result_path(spec), result).unwrap();
    for r in &plan.runs[1..] {
        std::fs::write(s.result_path(r), result.replace(&spec.id, &r.id)).unwrap();
    }
    let _ = s.run(Shard::ALL, 1, &|_| {});
    assert!(!tmp.exists());
}

fn benthic_io_prefix() -> &'static str {
    ".benthic-tmp-"
}

#[test]
fn a_truncated_checkpoint_stops_the_resume_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let (plan, _) = study_files();
    let s = Sweep::create(dir.path(), plan.clone()).unwrap();
    let spec = &plan.runs[0];
    let ck = s.checkpoint_path(spec);
    std::fs::create_dir_all(ck.parent().unwrap()).unwrap();
    std::fs::write(&ck, &checkpoint().0[..100]).unwrap();
    let e = s.run_one(spec, &|_| {}).unwrap_err().to_string();
    assert_one_line(&e);
    assert!(
        e.contains(&ck.display().to_string()) && e.contains("truncated"),
        "{e}"
    );
    assert!(e.contains("delete it to restart the run"), "{e}");
}

#[test]
fn an_edited_plan_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (plan, _) = study_files();
    Sweep::create(dir.path(), plan.clone()).unwrap();
    let text = plan.to_json().replace("reward-weights-000", "../../escape");
    std::fs::write(dir.path().join("sweep.json"), text).unwrap();
    let e = Sweep::open(dir.path()).unwrap_err().to_string();
    assert!(
        e.contains("its runs are not the ones its settings plan"),
        "{e}"
    );
}

#[test]
fn a_quoted_line_break_in_a_study_file_stays_on_one_line() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("sweep.json"), "{\"study\": \"a\\nb\"}").unwrap();
    let e = Sweep::open(dir.path()).unwrap_err().to_string();
    assert_one_line(&e);
    assert!(e.contains("a\\nb"), "{e}");
}
