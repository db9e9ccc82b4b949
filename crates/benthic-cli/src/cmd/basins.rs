//! `benthic basins`: basins of the slow and fast gaits over (gamma, initial speed), the threshold
//! speed between them, and the number of steps to converge.

use super::MapOptions;
use crate::output::{print_json, report};
use anyhow::Result;
use benthic_tasks::basins::{self as task, BasinsSettings};
use serde_json::json;
use std::path::PathBuf;

/// Basins of attraction of the two gaits and the smallest initial speed that reaches the fast one.
#[derive(clap::Args, Debug, Clone)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic basins --alpha0 2.25 --gamma 0.1 --out out/basins\n  benthic basins --alpha0 2.15 --gamma 0.05 --grid 1000 1000 --json"
)]
pub struct Args {
    #[command(flatten)]
    pub map: MapOptions,
    /// Torque at which the threshold and convergence times are reported.
    #[arg(long, default_value_t = BasinsSettings::default().gamma)]
    pub gamma: f64,
    /// Torque range of the picture LO HI.
    #[arg(long, num_args = 2, allow_negative_numbers = true, value_names = ["LO", "HI"], default_values_t = BasinsSettings::default().gamma_range)]
    pub gamma_range: Vec<f64>,
    /// Initial-speed range of the picture LO HI.
    #[arg(long, num_args = 2, allow_negative_numbers = true, value_names = ["LO", "HI"], default_values_t = BasinsSettings::default().v0_range)]
    pub v0_range: Vec<f64>,
    /// Grid: gamma rows by initial-speed columns, 2 to 4000 each.
    #[arg(long, num_args = 2, allow_negative_numbers = true, value_names = ["NG", "NV"], default_values_t = BasinsSettings::default().grid)]
    pub grid: Vec<usize>,
    /// Most steps per start.
    #[arg(long, default_value_t = BasinsSettings::default().max_steps)]
    pub max_steps: usize,
    /// Convergence tolerance on the speed.
    // Written out: clap's default from the f64 would print as 0.000001. The test of the CLI's
    // defaults (`cmd::tests`) holds it to the library's.
    #[arg(long, default_value = "1e-6")]
    pub tol: f64,
    /// Output folder.
    #[arg(long, default_value = "out/basins")]
    pub out: PathBuf,
    /// Print JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

impl TryFrom<&Args> for BasinsSettings {
    type Error = benthic_tasks::TaskError;
    fn try_from(a: &Args) -> Result<Self, Self::Error> {
        let s = BasinsSettings {
            map: a.map.settings(),
            gamma: a.gamma,
            gamma_range: [a.gamma_range[0], a.gamma_range[1]],
            v0_range: [a.v0_range[0], a.v0_range[1]],
            grid: [a.grid[0], a.grid[1]],
            max_steps: a.max_steps,
            tol: a.tol,
        };
        s.validate()?;
        Ok(s)
    }
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let r = task::run(&BasinsSettings::try_from(a)?)?;
    super::output_folder(&a.out)?;
    let w = benthic_report::basins::write_outputs(&r, &a.out)?;
    if a.json {
        let mut j = benthic_report::basins::summary_json(&r);
        j["files"] = json!(w);
        print_json(&j)?;
    } else {
        match &r.threshold {
            Some(t) => {
                crate::outln!(
                    "alpha0 = {}, gamma = {}, kappa = {}: slow gait v* = {:.10}, fast gait v* = {:.10}",
                    r.map.alpha0, r.map.gamma, r.map.kappa, t.slow, t.fast
                );
                crate::outln!(
                    "smallest initial speed reaching the fast gait (unstable fixed point): {:.12} (by iterating starts: {})",
                    t.unstable,
                    r.threshold_by_iteration.map_or("-".into(), |x| format!("{x:.12}"))
                );
            }
            None => crate::outln!(
                "alpha0 = {}, gamma = {}: not bistable",
                r.map.alpha0,
                r.map.gamma
            ),
        }
        for (v0, end, n) in &r.convergence {
            crate::outln!(
                "  from v0 = {v0:.4}: attractor v = {end:.10} after {} steps (tol {})",
                n.map_or("more than max".into(), |n| n.to_string()),
                a.tol
            );
        }
        report(&w);
    }
    Ok(())
}
