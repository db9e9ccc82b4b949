//! The paper-scale study kept in `data/study-paper-scale` is this version's: its plan is the one
//! the current defaults give, every run is there and whole, and runs retrained now give the
//! stored rewards bit for bit over their first episodes (the trainer's numbers do not depend on
//! how many episodes follow). When the defaults or the trainer change, this test fails until the
//! study is made again ([`STORED_STUDY_COMMAND`], about 2.7 h on 2 cores).

use benthic_report::study::{
    paper_scale_plan, stored_dir, stored_study_dir, STORED_ALGORITHM_STUDIES,
    STORED_RUNS_PER_WEIGHTING, STORED_STUDY_COMMAND,
};
use benthic_rl::study::{Plan, RunResult, Study, Sweep};
use benthic_rl::train::{TrainConfig, Trainer};

/// Converged runs of DDPG, TD3 and SAC in `data/study-algorithms-5000` (its README).
const CONVERGED_5000: [usize; 3] = [18, 19, 0];

/// Episodes retrained per checked run (a few seconds in all).
const PREFIX: usize = 40;

/// Run `r` of `plan`, retrained now for `episodes` episodes, gives its stored rewards bit for bit.
fn assert_retrains_bit_for_bit(plan: &Plan, r: &RunResult, episodes: usize, study: &str) {
    let mut cfg = plan.config(&r.spec);
    cfg.episodes = episodes;
    let mut t = Trainer::new(cfg).unwrap();
    let mut rewards = Vec::new();
    t.run(None, |rec, _| rewards.push(rec.reward)).unwrap();
    let stored: Vec<u64> = r.rewards[..episodes].iter().map(|x| x.to_bits()).collect();
    let now: Vec<u64> = rewards.iter().map(|x| x.to_bits()).collect();
    assert_eq!(
        now, stored,
        "{study} {}: retrained rewards differ from the stored ones",
        r.spec.id
    );
}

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
        assert_retrains_bit_for_bit(&s.plan, r, PREFIX, "data/study-paper-scale");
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

/// The algorithms studies kept in `data/` ([`STORED_ALGORITHM_STUDIES`]; their READMEs say how
/// each was made) are this version's too: planned at the current defaults, whole, one run of each
/// algorithm retrained gives its stored first rewards bit for bit, and the report gives the counts
/// their READMEs and the README quote.
#[test]
fn the_stored_algorithms_studies_are_this_versions() {
    // Converged runs of DDPG, TD3 and SAC, as the READMEs say.
    let quoted: &[(&str, [usize; 3])] = &[
        ("study-algorithms-600", [9, 9, 0]),
        ("study-algorithms-5000", CONVERGED_5000),
    ];
    assert_eq!(quoted.len(), STORED_ALGORITHM_STUDIES.len());
    for (&(name, k, episodes), &(quoted_name, counts)) in
        STORED_ALGORITHM_STUDIES.iter().zip(quoted)
    {
        assert_eq!(name, quoted_name);
        let s = Sweep::open(&stored_study_dir(name))
            .unwrap_or_else(|e| panic!("data/{name} opens as a study: {e}"));
        let plan = Plan::new(Study::Algorithms, TrainConfig::default(), episodes, k).unwrap();
        assert!(
            s.plan == plan,
            "data/{name} was planned with other settings than the current defaults: make it again"
        );
        let results = s.results().unwrap();
        assert_eq!(results.len(), 3 * k, "{name}");
        // Repeat 1 of DDPG, the middle repeat of TD3, the last of SAC.
        for index in [1, k + k / 2, 3 * k - 1] {
            let r = results
                .iter()
                .find(|r| r.spec.study_index == index)
                .unwrap();
            assert_retrains_bit_for_bit(&s.plan, r, 20, name);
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
            [
                ("ddpg".into(), counts[0]),
                ("td3".into(), counts[1]),
                ("sac".into(), counts[2])
            ],
            "{name}"
        );
    }
}
