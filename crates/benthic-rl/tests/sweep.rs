//! Sweeps: the convergence rule on recorded and hand-made curves; a killed sweep resumes without
//! recomputing finished runs and ends with the same report; shards merged equal one local run.

use benthic_rl::gait::GaitKind;
use benthic_rl::sweep::{
    merge, ConvergenceRule, Event, Plan, Shard, Study, Sweep, SweepError, FIFTY_RUN_READING_REPEATS,
};
use benthic_rl::train::{TrainConfig, Trainer};
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Mutex;
use std::time::SystemTime;

/// Running average (window 50) every 100th episode of the recorded 5000-episode run of seed 0
/// (`benthic train`, issue 5): a plateau near -6, then a collapse after episode ~4600.
#[allow(clippy::approx_constant)] // Recorded data (-6.28 is not tau).
const RECORDED: [f64; 50] = [
    -5.79, -3.80, -3.59, -4.92, -5.50, -4.74, -6.27, -4.41, -5.25, -7.03, -4.63, -6.39, -8.88,
    -5.68, -5.52, -8.46, -5.00, -8.30, -8.50, -6.31, -8.73, -8.10, -7.43, -7.43, -7.77, -5.26,
    -6.23, -7.51, -7.33, -6.85, -6.28, -8.52, -8.41, -6.57, -7.09, -7.83, -7.11, -7.73, -6.55,
    -6.70, -6.74, -7.22, -6.82, -7.13, -8.72, -9.77, -23.91, -26.62, -29.65, -30.35,
];

#[test]
fn convergence_rule_on_recorded_and_hand_made_curves() {
    let r = ConvergenceRule::default();
    let alt = GaitKind::AlternatingPeriodic;
    // The recorded run collapsed: not converged even if its greedy policy had alternated.
    assert!(!r.settled(&RECORDED, 1));
    assert!(!r.converged(alt, &RECORDED, 1));
    // Its plateau (first 3000 episodes) ends at -6.85, 3.3 below its best of -3.59, with a lowest
    // of -8.88: it kept 38 % of that range, below the 75 % asked; a tolerance of 0.7 admits it.
    assert!(!r.settled(&RECORDED[..30], 1));
    let loose = ConvergenceRule {
        average_tolerance: 0.7,
        ..ConvergenceRule::default()
    };
    assert!(loose.settled(&RECORDED[..30], 1));
    // A collapse to the lowest point never settles.
    assert!(!loose.settled(&RECORDED, 1));
    // Hand-made: rises to ~30 and stays within noise.
    let rise: Vec<f64> = (0..400)
        .map(|i| {
            let x = i as f64;
            30.0 * (1.0 - (-x / 60.0).exp()) + if i % 2 == 0 { 1.5 } else { -1.5 }
        })
        .collect();
    assert!(r.settled(&rise, 50));
    assert!(r.converged(alt, &rise, 50));
    // Same curve, greedy policy one-legged or irregular: not converged.
    assert!(!r.converged(GaitKind::OneLegged, &rise, 50));
    assert!(!r.converged(GaitKind::TwoLeggedIrregular, &rise, 50));
    // Rises, then falls to 20 (it kept 62 % of its gain from 1.5 to 31.5): collapsed.
    let mut fall = rise.clone();
    fall.extend((0..100).map(|i| 30.0 - 0.1 * i as f64));
    assert!(!r.settled(&fall, 50));
    // Exactly at the edge: lowest 0, best 40, tolerance 10, final 30 settles, 29.99 does not.
    assert!(r.settled(&[0.0, 40.0, 30.0], 1));
    assert!(!r.settled(&[0.0, 40.0, 29.99], 1));
    // The verdict does not depend on the reward's scale or offset (a reward weighting).
    for (scale, shift) in [(0.01, 0.0), (3.0, -50.0), (100.0, 7.0)] {
        let t = |c: &[f64]| -> Vec<f64> { c.iter().map(|x| scale * x + shift).collect() };
        assert!(r.settled(&t(&rise), 50));
        assert!(!r.settled(&t(&fall), 50));
        assert!(!r.settled(&t(&RECORDED), 1));
    }
    // An early lucky average before the window is full does not set the best...
    assert!(r.settled(&[100.0, 5.0, 10.0, 9.0], 2));
    // ...but the lowest counts from the first episode: a fast learner (at 10 before the first
    // full window, 20 at best) that ends at 14 has kept 88 % of its gain from -30; at 7, 74 %.
    let fast = [-30.0, -5.0, 10.0, 15.0, 20.0, 14.0];
    assert!(r.settled(&fast, 3));
    assert!(!r.settled(&[-30.0, -5.0, 10.0, 15.0, 20.0, 7.0], 3));
    assert!(!r.settled(&[], 1));
}

fn tiny_base() -> TrainConfig {
    let mut c = TrainConfig {
        episodes: 6,
        checkpoint_every: 2,
        average_window: 3,
        ..TrainConfig::default()
    };
    c.agent.hidden = vec![8, 8];
    c.agent.batch_size = 8;
    c.agent.buffer_size = 200;
    c
}

fn tiny_plan() -> Plan {
    // All 27 hyperparameter runs plus one per weighting: 30 runs of 6 episodes.
    Plan::new(Study::All, tiny_base(), None, 1).unwrap()
}

fn report_json(s: &Sweep) -> String {
    serde_json::to_string_pretty(&s.report().unwrap()).unwrap()
}

fn mtimes(s: &Sweep) -> BTreeMap<String, SystemTime> {
    s.plan
        .runs
        .iter()
        .filter(|r| s.is_finished(r))
        .map(|r| {
            let m = std::fs::metadata(s.result_path(r))
                .unwrap()
                .modified()
                .unwrap();
            (r.id.clone(), m)
        })
        .collect()
}

fn local(dir: &Path) -> Sweep {
    let s = Sweep::create(dir, tiny_plan()).unwrap();
    assert_eq!(s.run(Shard::ALL, 2, &|_| {}).unwrap(), 30);
    s
}

#[test]
fn killed_sweep_resumes_only_unfinished_runs_and_ends_with_the_same_report() {
    let tmp = tempfile::tempdir().unwrap();
    let whole = local(&tmp.path().join("whole"));
    let report = report_json(&whole);
    assert!(report.contains("\"complete\": true"));

    // "Killed" sweep: half of the runs finished (shard 0/2), one run of the other half has a
    // checkpoint at episode 3, the rest never started.
    let dir = tmp.path().join("killed");
    let s = Sweep::create(&dir, tiny_plan()).unwrap();
    s.run("0/2".parse().unwrap(), 1, &|_| {}).unwrap();
    let partial = s.plan.runs[1].clone();
    let mut t = Trainer::new(s.plan.config(&partial)).unwrap();
    for _ in 0..3 {
        t.run_episode().unwrap();
    }
    t.save(&s.checkpoint_path(&partial)).unwrap();
    let before = mtimes(&s);
    assert_eq!(before.len(), 15);
    assert!(!s.report().unwrap().complete);

    // Restart (a new process would reopen the directory the same way).
    std::thread::sleep(std::time::Duration::from_millis(20));
    let s = Sweep::create(&dir, tiny_plan()).unwrap();
    let started = Mutex::new(Vec::new());
    let n = s
        .run(Shard::ALL, 2, &|e| {
            if let Event::Started { spec, from_episode } = e {
                started.lock().unwrap().push((spec.index, from_episode));
            }
        })
        .unwrap();
    assert_eq!(n, 15);
    let mut started = started.into_inner().unwrap();
    started.sort();
    // Only the 15 odd-index runs started; the checkpointed one resumed at episode 3.
    assert_eq!(started.len(), 15);
    assert!(started.iter().all(|(i, _)| i % 2 == 1));
    assert_eq!(started[0], (1, 3));
    assert!(started[1..].iter().all(|&(_, e)| e == 0));
    // Finished results were not rewritten.
    let after = mtimes(&s);
    for (id, m) in &before {
        assert_eq!(after[id], *m, "{id} was recomputed");
    }
    // No checkpoint is left; the report equals the uninterrupted sweep's byte for byte.
    assert!(!s.dir.join("checkpoints").read_dir().unwrap().any(|_| true));
    assert_eq!(report_json(&s), report);
    // A third start has nothing to do.
    assert_eq!(s.run(Shard::ALL, 2, &|_| {}).unwrap(), 0);
}

#[test]
fn merged_shards_equal_one_local_run() {
    let tmp = tempfile::tempdir().unwrap();
    let whole = local(&tmp.path().join("whole"));
    let mut dirs = Vec::new();
    for i in 0..3 {
        let d = tmp.path().join(format!("shard{i}"));
        let s = Sweep::create(&d, tiny_plan()).unwrap();
        s.run(format!("{i}/3").parse().unwrap(), 1, &|_| {})
            .unwrap();
        assert_eq!(s.results().unwrap().len(), 10);
        dirs.push(d);
    }
    let merged = merge(&dirs, &tmp.path().join("merged")).unwrap();
    assert_eq!(report_json(&merged), report_json(&whole));
    // Every run equals the local one except for its timing.
    for (a, b) in merged
        .results()
        .unwrap()
        .into_iter()
        .zip(whole.results().unwrap())
    {
        assert_eq!(a.rewards, b.rewards);
        assert_eq!(a.greedy, b.greedy);
    }
    // A partial merge reports what it has.
    let part = merge(&dirs[..2], &tmp.path().join("part")).unwrap();
    let r = part.report().unwrap();
    assert_eq!((r.finished, r.planned, r.complete), (20, 30, false));
    // Merging the rest into it completes it.
    let done = merge(&[part.dir.clone(), dirs[2].clone()], &part.dir).unwrap();
    assert_eq!(report_json(&done), report_json(&whole));
}

#[test]
fn another_plan_in_the_same_directory_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("s");
    Sweep::create(&d, tiny_plan()).unwrap();
    let other = Plan::new(Study::All, tiny_base(), Some(7), 1).unwrap();
    let e = Sweep::create(&d, other.clone()).unwrap_err();
    assert!(matches!(e, SweepError::Input(_)), "{e}");
    assert!(e.to_string().contains("another sweep"), "{e}");
    let d2 = tmp.path().join("s2");
    Sweep::create(&d2, other).unwrap();
    let e = merge(&[d.clone(), d2], &tmp.path().join("m")).unwrap_err();
    assert!(matches!(e, SweepError::Input(_)), "{e}");
    assert!(matches!(
        Sweep::open(&tmp.path().join("nothing")),
        Err(SweepError::Input(_))
    ));
}

#[test]
fn report_counts_match_the_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let s = local(&tmp.path().join("whole"));
    let results = s.results().unwrap();
    let r = s.report().unwrap();
    let hp = r.hyperparameters.as_ref().unwrap();
    assert_eq!((hp.total.planned, hp.total.runs), (27, 27));
    // Each parameter's three values partition the 27 runs, 9 each.
    for name in ["noise_sigma", "discount", "learning_rate"] {
        let g: Vec<_> = hp.by_value.iter().filter(|g| g.parameter == name).collect();
        assert_eq!(g.len(), 3);
        assert!(g.iter().all(|g| g.runs == 9));
        assert_eq!(
            g.iter().map(|g| g.converged).sum::<usize>(),
            hp.total.converged
        );
    }
    let rw = r.reward_weights.as_ref().unwrap();
    assert_eq!(rw.by_weighting.len(), 3);
    assert!(rw.by_weighting.iter().all(|g| g.runs == 1));
    // Counts recomputed independently from the result files.
    let alt = results
        .iter()
        .filter(|x| x.greedy.gait == GaitKind::AlternatingPeriodic)
        .count();
    let conv = results.iter().filter(|x| x.converged).count();
    assert_eq!((r.overall.alternating, r.overall.converged), (alt, conv));
    for x in &results {
        let rule = &s.plan.rule;
        let window = s.plan.base.average_window;
        assert_eq!(
            x.converged,
            rule.converged(x.greedy.gait, &x.averages, window)
        );
        assert_eq!(x.rewards.len(), 6);
        assert_eq!(x.greedy.commands.len(), x.greedy.steps);
        // The run's settings reached the trainer.
        let c = s.plan.config(&x.spec);
        assert_eq!(c.agent.noise_sigma, x.spec.settings.noise_sigma);
    }
    assert_eq!(r.paper.hyperparameters_converged, (17, 27));
}

#[test]
fn the_fifty_run_reading_is_the_study_with_seven_repeats() {
    // Seeds are per repeat, so the first 7 repeats of a larger reward study are the K = 7 study:
    // the report's `first_repeats` has that study's own counts (run ids differ: they number the
    // plan).
    let tmp = tempfile::tempdir().unwrap();
    let mut base = tiny_base();
    base.episodes = 4;
    base.eval_every = 2;
    let k = FIFTY_RUN_READING_REPEATS;
    let run = |name: &str, repeats: usize| {
        let plan = Plan::new(Study::RewardWeights, base.clone(), None, repeats).unwrap();
        let s = Sweep::create(&tmp.path().join(name), plan).unwrap();
        s.run(Shard::ALL, 2, &|_| {}).unwrap();
        s.report().unwrap().reward_weights.unwrap()
    };
    let short = run("short", k);
    let long = run("long", k + 1);
    assert!(short.first_repeats.is_none());
    assert_eq!((long.repeats, long.total.runs), (k + 1, 3 * (k + 1)));
    let first = long.first_repeats.expect("K > 7 has the 50-run reading");
    let counts = |g: &benthic_rl::sweep::Group| {
        (
            g.planned,
            g.runs,
            g.converged,
            g.alternating,
            g.found_alternating,
            g.lost_alternating,
            g.gaits.clone(),
            g.mean_final_average.to_bits(),
            g.median_first_seen.clone(),
            g.median_first_seen_greedy.clone(),
            g.best_greedy.as_ref().map(|b| b.0.to_bits()),
        )
    };
    assert_eq!(counts(&first.total), counts(&short.total));
    for (a, b) in first.by_weighting.iter().zip(&short.by_weighting) {
        assert_eq!(counts(a), counts(b));
    }
    assert_eq!(first.total.runs, 3 * k);
    // Evaluations ran (every 2nd episode), so "found" is counted from them.
    assert!(first
        .total
        .median_first_seen_greedy
        .values()
        .any(|&(_, n)| n > 0));
}

#[test]
fn a_grown_study_reuses_the_smaller_ones_runs_and_equals_one_run_from_scratch() {
    // `all` with 1 repeat per weighting (30 runs) grows to 2 repeats (33 runs): the 30 runs are
    // taken, only the 3 second repeats run, and the result equals the 33-run study run anew.
    let tmp = tempfile::tempdir().unwrap();
    let small = local(&tmp.path().join("small"));
    let plan2 = Plan::new(Study::All, tiny_base(), None, 2).unwrap();
    let grown = Sweep::create(&tmp.path().join("grown"), plan2.clone()).unwrap();
    // A study of other episodes has no run of this plan.
    let other = Sweep::create(
        &tmp.path().join("other"),
        Plan::new(Study::All, tiny_base(), Some(4), 1).unwrap(),
    )
    .unwrap();
    other.run(Shard::ALL, 2, &|_| {}).unwrap();
    assert_eq!(grown.reuse(std::slice::from_ref(&other)).unwrap(), 0);
    assert_eq!(grown.reuse(std::slice::from_ref(&small)).unwrap(), 30);
    // Taken runs carry this plan's entries (the reward-weight ids are renumbered).
    for r in grown.results().unwrap() {
        assert_eq!(&r.spec, &plan2.runs[r.spec.index]);
    }
    assert_eq!(grown.reuse(std::slice::from_ref(&small)).unwrap(), 0);
    assert_eq!(grown.run(Shard::ALL, 2, &|_| {}).unwrap(), 3);
    let fresh = Sweep::create(&tmp.path().join("fresh"), plan2).unwrap();
    assert_eq!(fresh.run(Shard::ALL, 2, &|_| {}).unwrap(), 33);
    assert_eq!(report_json(&grown), report_json(&fresh));
    for (a, b) in grown
        .results()
        .unwrap()
        .into_iter()
        .zip(fresh.results().unwrap())
    {
        assert_eq!(
            (&a.spec, &a.rewards, &a.greedy),
            (&b.spec, &b.rewards, &b.greedy)
        );
    }
    // A damaged run of the source stops the reuse, naming its file.
    let third = Sweep::create(
        &tmp.path().join("third"),
        Plan::new(Study::All, tiny_base(), None, 3).unwrap(),
    )
    .unwrap();
    let victim = &small.plan.runs[0];
    std::fs::write(small.result_path(victim), "{").unwrap();
    let e = third.reuse(std::slice::from_ref(&small)).unwrap_err();
    assert!(matches!(e, SweepError::Input(_)), "{e}");
    assert!(e.to_string().contains(&victim.id), "{e}");
}
