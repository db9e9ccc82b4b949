//! The paper-scale study kept in `data/study-paper-scale` is this version's: its plan is the one
//! the current defaults give, every run is there and whole, and runs retrained now give the
//! stored rewards bit for bit over their first episodes (the trainer's numbers do not depend on
//! how many episodes follow). When the defaults or the trainer change, this test fails until the
//! study is made again ([`STORED_STUDY_COMMAND`], about 2.7 h on 2 cores).

use benthic_report::study::{
    paper_scale_plan, stored_dir, STORED_RUNS_PER_WEIGHTING, STORED_STUDY_COMMAND,
};
use benthic_rl::study::{Study, Sweep};
use benthic_rl::train::Trainer;

/// Episodes retrained per checked run (a few seconds in all).
const PREFIX: usize = 40;

#[test]
fn the_stored_paper_scale_study_is_this_versions() {
    let s = Sweep::open(&stored_dir()).expect("data/study-paper-scale opens as a study");
    assert!(
        s.plan == paper_scale_plan(),
        "data/study-paper-scale was planned with other settings than the current defaults: make it again"
    );
    // `results` checks each file is whole (5000 rewards, finite numbers, the greedy episode).
    let results = s.results().unwrap();
    assert_eq!(results.len(), s.plan.runs.len());
    let k = STORED_RUNS_PER_WEIGHTING;
    assert_eq!(results.len(), 27 + 3 * k);
    // One run of each study, a paired repeat of another weighting, one of the runs made by the
    // first launch and one made when the study grew from 7 to 20 repeats
    // (data/study-paper-scale/README.md).
    let picks = [
        ("hyperparameters", 1usize),   // σ 0.1 γ 0.8 lr 5e-3
        ("hyperparameters", 22),       // σ 0.3 γ 0.9 lr 5e-3
        ("reward-weights", 0),         // 1:3 #0
        ("reward-weights", 2 * k + 5), // 3:1 #5
        ("reward-weights", k + 12),    // 1:1 #12
    ];
    for (study, k) in picks {
        let r = results
            .iter()
            .find(|r| r.spec.study.name() == study && r.spec.study_index == k)
            .unwrap();
        let mut cfg = s.plan.config(&r.spec);
        cfg.episodes = PREFIX;
        let mut t = Trainer::new(cfg).unwrap();
        let mut rewards = Vec::new();
        t.run(None, |rec, _| rewards.push(rec.reward)).unwrap();
        let stored: Vec<u64> = r.rewards[..PREFIX].iter().map(|x| x.to_bits()).collect();
        let now: Vec<u64> = rewards.iter().map(|x| x.to_bits()).collect();
        assert_eq!(
            now, stored,
            "{}: retrained rewards differ from the stored ones",
            r.spec.id
        );
    }
    // The weightings' repeat r shares its seed.
    let rw: Vec<_> = s
        .plan
        .runs
        .iter()
        .filter(|r| r.study == Study::RewardWeights)
        .collect();
    assert_eq!(rw[5].seed, rw[2 * k + 5].seed);
    assert!(STORED_STUDY_COMMAND.contains(&format!("--runs-per-weighting {k} ")));
}

/// The algorithms study kept in `data/study-algorithms-600` (its README) is this version's too:
/// one run of each algorithm, retrained, gives its stored first rewards bit for bit, and the
/// report gives the counts its README and the README quote.
#[test]
fn the_stored_algorithms_study_is_this_versions() {
    let dir =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/study-algorithms-600");
    let s = Sweep::open(&dir).expect("data/study-algorithms-600 opens as a study");
    assert_eq!(s.plan.study, Study::Algorithms);
    let results = s.results().unwrap();
    assert_eq!(results.len(), 30);
    for index in [3usize, 14, 27] {
        let r = results
            .iter()
            .find(|r| r.spec.study_index == index)
            .unwrap();
        let mut cfg = s.plan.config(&r.spec);
        cfg.episodes = 20;
        let mut t = Trainer::new(cfg).unwrap();
        let mut rewards = Vec::new();
        t.run(None, |rec, _| rewards.push(rec.reward)).unwrap();
        let stored: Vec<u64> = r.rewards[..20].iter().map(|x| x.to_bits()).collect();
        let now: Vec<u64> = rewards.iter().map(|x| x.to_bits()).collect();
        assert_eq!(
            now, stored,
            "{}: retrained rewards differ from the stored ones",
            r.spec.id
        );
    }
    let report = s.report().unwrap();
    let al = report.algorithms.unwrap();
    let converged: Vec<(String, usize)> = al
        .by_algorithm
        .iter()
        .map(|g| (g.group.value.clone(), g.group.converged))
        .collect();
    assert_eq!(
        converged,
        [("ddpg".into(), 9), ("td3".into(), 9), ("sac".into(), 0)]
    );
}
