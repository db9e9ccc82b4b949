//! The robot experiment of Fig. 6 on the simulated rig (`benthic-robot`): the paper's protocol
//! (20 steps, 5 trials, from rest and from flying starts) and the model's diagram at the rig's
//! placement angle, which Fig. 6C is drawn over.

use crate::{Progress, Result};
use benthic_analysis::continuation::SpecialKind;
use benthic_analysis::diagram::{bifurcation_diagram, Diagram, DiagramSettings};
use benthic_model::map::StepMap;
pub use benthic_robot::config::RigConfig as RobotSettings;
use benthic_robot::protocol::{run_experiment, Experiment};
use benthic_robot::rig::{Start, Trial};
use std::sync::atomic::{AtomicU64, Ordering};

/// The trials and the model they are compared with.
pub struct RobotResult {
    /// Every trial and the per-gamma summaries.
    pub experiment: Experiment,
    /// The model's diagram at the rig's touchdown angle, over the gammas tried.
    pub model: Diagram,
    /// The upper end of the gamma axis of Fig. 6C.
    pub gamma_max: f64,
    /// The two trials from rest of Fig. 6B ([`fig6b_gammas`]): one at the paper's slow gamma
    /// that stays on the slow gait, and the first trial from rest at a gamma >= the paper's fast
    /// one that reaches the fast gait (on the simulated rig the jump from rest comes at a larger
    /// target gamma, because the applied gamma falls short of the target). If no trial from rest
    /// reaches the fast gait, the second is a run at the paper's fast gamma.
    pub snapshots: Vec<(f64, Trial)>,
    /// Every trial with a measured speed, as Fig. 6C plots it.
    pub points: Vec<TrialPoint>,
    /// The speed that separates the gaits: halfway between the model's lower fold (the fastest
    /// slow gait) and its zero-cost fold, the two ends of the unstable branch.
    pub fast_threshold: f64,
}

/// One trial of Fig. 6C: where it ended, at the torque it asked for and the torque it got.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TrialPoint {
    /// Target `gamma` (sets the voltage).
    pub gamma: f64,
    /// Mean `gamma` the rig applied over the measured stances.
    pub applied_gamma: f64,
    /// Measured nondimensional speed.
    pub speed: f64,
    /// Started from rest (else a flying start).
    pub from_rest: bool,
    /// The speed had settled by the measured transition: the last [`SETTLE_STEPS`] post-impact
    /// speeds spread by at most [`SETTLE_RELATIVE`] of their mean plus [`SETTLE_ABSOLUTE`].
    pub converged: bool,
    /// It ended on the fast gait (speed above [`RobotResult::fast_threshold`]).
    pub fast: bool,
}

/// Post-impact speeds looked at to decide whether a trial had settled.
pub const SETTLE_STEPS: usize = 4;
/// The relative part of their largest spread for a settled trial.
pub const SETTLE_RELATIVE: f64 = 0.02;
/// The absolute part (nondimensional speed): the rig's step-to-step noise on a slow gait.
pub const SETTLE_ABSOLUTE: f64 = 0.005;

/// Whether the trial's speed had settled by its measured transition.
pub fn settled(t: &Trial) -> bool {
    let Some(k) = t.measured_transition else {
        return false;
    };
    let end = (k + 1).min(t.stances.len());
    if end < SETTLE_STEPS {
        return false;
    }
    let v: Vec<f64> = t.stances[end - SETTLE_STEPS..end]
        .iter()
        .map(|s| s.post_impact_speed)
        .collect();
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    let (lo, hi) = v
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    hi - lo <= SETTLE_RELATIVE * mean.abs() + SETTLE_ABSOLUTE
}

/// The torques of the paper's Fig. 6B trials, slow and fast (registry ids
/// `robot_fig6b_slow_gamma`, `robot_fig6b_fast_gamma`).
pub fn fig6b_gammas() -> [f64; 2] {
    [
        benthic_paper::paper("robot_fig6b_slow_gamma"),
        benthic_paper::paper("robot_fig6b_fast_gamma"),
    ]
}

/// Runs the protocol, with no progress reports.
pub fn run(c: &RobotSettings) -> Result<RobotResult> {
    run_with(c, &crate::Silent)
}

/// Runs the protocol, reporting one unit of progress per trial.
pub fn run_with(c: &RobotSettings, progress: &dyn Progress) -> Result<RobotResult> {
    c.validate()?;
    let p = &c.protocol;
    let kinds = usize::from(p.rest) + usize::from(p.flying);
    let total = (p.gammas.len() * kinds * p.trials) as u64;
    let done = AtomicU64::new(0);
    let experiment = run_experiment(c, &|| {
        let d = done.fetch_add(1, Ordering::Relaxed) + 1;
        progress.update(d, total, "trials");
    })?;
    let a0 = c.body.alpha_touchdown.min(std::f64::consts::PI - 1e-9);
    let gamma_max = p.gammas.iter().copied().fold(0.0, f64::max).max(0.2) * 1.15;
    let model = bifurcation_diagram(
        &StepMap::ideal(a0, 0.0)?,
        &DiagramSettings::gamma(gamma_max, 3.0),
    )?;
    // Between the gaits: halfway along the unstable branch, from the lower fold (the fastest
    // slow gait) to the zero-cost fold. Past the fold a trial from rest lingers near the fold's
    // speed for many steps before it accelerates: that is not yet the fast gait.
    let fold_speed = |kind: SpecialKind| {
        model
            .special_of(kind)
            .iter()
            .filter(|s| s.point.period == 1)
            .map(|s| s.point.v)
            .fold(f64::NAN, f64::max)
    };
    let (lower, upper) = (
        fold_speed(SpecialKind::Fold),
        fold_speed(SpecialKind::ZeroCostFold),
    );
    let fast_threshold = match (lower.is_finite(), upper.is_finite()) {
        (true, true) => 0.5 * (lower + upper),
        (true, false) => 2.0 * lower,
        // Without a fold (no bistability) every speed counts as fast.
        _ => 0.0,
    };
    let points: Vec<TrialPoint> = experiment
        .trials
        .iter()
        .filter_map(|(g, t)| {
            let speed = t.measured_speed?;
            Some(TrialPoint {
                gamma: *g,
                applied_gamma: t.mean_gamma(),
                speed,
                from_rest: t.start.kind() == "rest",
                converged: settled(t),
                fast: speed > fast_threshold,
            })
        })
        .collect();
    let rig = &experiment.rig;
    let from_rest = |g: f64| {
        rig.run_trial(rig.voltage_for_gamma(g), Start::Rest, p.steps, p.seed)
            .map(|t| (g, t))
    };
    let [slow_gamma, fast_gamma] = fig6b_gammas();
    let slow = from_rest(slow_gamma)?;
    let fast = experiment
        .trials
        .iter()
        .find(|(g, t)| {
            *g >= fast_gamma
                && t.start.kind() == "rest"
                && t.measured_speed.is_some_and(|v| v > fast_threshold)
        })
        .cloned();
    let fast = match fast {
        Some(t) => t,
        None => from_rest(fast_gamma)?,
    };
    Ok(RobotResult {
        experiment,
        model,
        gamma_max,
        snapshots: vec![slow, fast],
        points,
        fast_threshold,
    })
}
