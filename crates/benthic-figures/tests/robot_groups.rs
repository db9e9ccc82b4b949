//! Fig. 6C's error bars are the numbers of the experiment's own summaries (`summary.csv`): one
//! bar per target gamma and start kind, its centre the mean speed and its half-length the sample
//! standard deviation; a group of one trial has no bar.

use benthic_figures::robot::Fig6c;
use benthic_tasks::robot::{run, RobotSettings};

fn rig(trials: usize) -> RobotSettings {
    let mut c = RobotSettings::default();
    c.protocol.gammas = vec![0.05, 0.2];
    c.protocol.trials = trials;
    c
}

#[test]
fn the_bars_are_the_summaries_mean_and_sd() {
    let r = run(&rig(3)).unwrap();
    let fig = Fig6c::new(&r).unwrap();
    let groups = fig.groups();
    let summaries = &r.experiment.summaries;
    assert_eq!(groups.len(), summaries.len());
    assert_eq!(groups.len(), 4, "two gammas, from rest and flying");
    for (g, s) in groups.iter().zip(summaries) {
        assert_eq!(
            (g.gamma, g.from_rest, g.n),
            (s.gamma, s.start == "rest", s.n)
        );
        let (lo, hi) = g.bar().expect("three trials draw a bar");
        assert!((0.5 * (lo + hi) - s.mean).abs() < 1e-12, "{g:?} {s:?}");
        assert!((0.5 * (hi - lo) - s.sd).abs() < 1e-12, "{g:?} {s:?}");
    }
    assert!(benthic_figures::to_svg(&fig)
        .unwrap()
        .contains("mean ± s.d. of 3 trials"));
}

#[test]
fn one_trial_a_group_draws_no_bar() {
    let r = run(&rig(1)).unwrap();
    let fig = Fig6c::new(&r).unwrap();
    assert!(!fig.groups().is_empty());
    assert!(fig.groups().iter().all(|g| g.n == 1 && g.bar().is_none()));
    // Nor does its legend speak of bars.
    let svg = benthic_figures::to_svg(&fig).unwrap();
    assert!(svg.contains("one trial") && !svg.contains("s.d."));
}
