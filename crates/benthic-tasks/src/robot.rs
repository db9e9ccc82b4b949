//! The robot experiment of Fig. 6 on the simulated rig (`benthic-robot`): the paper's protocol
//! (20 steps, 5 trials, from rest and from flying starts) and the model's diagram at the rig's
//! placement angle, which Fig. 6C is drawn over.

use crate::{Progress, Result};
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
    /// The two trials from rest of Fig. 6B, at gamma = 0.123 and 0.148.
    pub snapshots: Vec<(f64, Trial)>,
}

/// The torques of the paper's Fig. 6B trials.
pub const FIG6B_GAMMAS: [f64; 2] = [0.123, 0.148];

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
    let rig = &experiment.rig;
    let snapshots = FIG6B_GAMMAS
        .iter()
        .map(|&g| {
            rig.run_trial(rig.voltage_for_gamma(g), Start::Rest, p.steps, p.seed)
                .map(|t| (g, t))
        })
        .collect::<std::result::Result<_, _>>()?;
    Ok(RobotResult {
        experiment,
        model,
        gamma_max,
        snapshots,
    })
}
