//! The files of a study directory, as `benthic_rl::study::Sweep::open` and the readers of results
//! and checkpoints read them. The first byte picks the file the rest is: `sweep.json` (0), or,
//! beside a valid small plan, the result file of its first run (1) or its checkpoint (2).
#![no_main]
use benthic_fuzz::check;
use benthic_rl::study::{Plan, Shard, Study, Sweep};
use benthic_rl::train::TrainConfig;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&mode, rest)) = data.split_first() else {
        return;
    };
    let dir = tempfile::tempdir().expect("a temporary directory");
    let d = dir.path();
    std::fs::create_dir_all(d.join("runs")).unwrap();
    std::fs::create_dir_all(d.join("checkpoints")).unwrap();
    let plan = Plan::new(Study::RewardWeights, TrainConfig::default(), Some(3), 1).unwrap();
    let first = plan.runs[0].id.clone();
    match mode % 3 {
        0 => std::fs::write(d.join("sweep.json"), rest).unwrap(),
        m => {
            std::fs::write(d.join("sweep.json"), plan.to_json()).unwrap();
            let file = if m == 1 {
                d.join("runs").join(format!("{first}.json"))
            } else {
                d.join("checkpoints").join(format!("{first}.bin"))
            };
            std::fs::write(file, rest).unwrap();
        }
    }
    let s = Sweep::open(d);
    check(&s, |_| true);
    let Ok(s) = s else { return };
    assert!(mode % 3 == 0 || s.plan == plan, "the valid plan reads back");
    let todo = s.todo(Shard::ALL).len();
    assert!(todo <= s.plan.runs.len());
    let results = s.results();
    check(&results, |r| r.len() + todo == s.plan.runs.len());
    for spec in &s.plan.runs {
        let _ = s.done_episodes(spec);
    }
});
