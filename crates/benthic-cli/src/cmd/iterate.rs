//! `benthic iterate`: the post-impact speed of every step from an initial speed.

use super::MapOptions;
use crate::output::print_json;
use anyhow::Result;
use benthic_tasks::iterate::{self as task, IterateSettings};

/// Iterates the step map (eq. 2) and prints every step with its energy bookkeeping.
#[derive(clap::Args, Debug)]
#[command(
    allow_negative_numbers = true,
    after_help = "Example:\n  benthic iterate --alpha0 2.25 --gamma 0.1 --v0 0 --steps 30\n  benthic iterate --alpha0 2.25 --gamma 0.1 --v0 2.4 --steps 30 --json"
)]
pub struct Args {
    #[command(flatten)]
    pub map: MapOptions,
    /// Nondimensional torque gamma, >= 0.
    #[arg(long)]
    pub gamma: f64,
    /// Initial post-impact speed v0 >= 0 (0: from rest).
    #[arg(long, default_value_t = IterateSettings::default().v0)]
    pub v0: f64,
    /// Number of steps, 1 to 10^5.
    #[arg(long, default_value_t = IterateSettings::default().steps)]
    pub steps: usize,
    /// Print JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

impl TryFrom<&Args> for IterateSettings {
    type Error = benthic_tasks::TaskError;
    fn try_from(a: &Args) -> Result<Self, Self::Error> {
        let s = IterateSettings {
            map: a.map.settings(),
            gamma: a.gamma,
            v0: a.v0,
            steps: a.steps,
        };
        s.validate()?;
        Ok(s)
    }
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let r = task::run(&IterateSettings::try_from(a)?)?;
    let records = &r.steps;
    if a.json {
        print_json(&benthic_report::maps::iterate_json(&r))
    } else {
        crate::outln!(
            "{:>5} {:>14} {:>14} {:>14} {:>12} {:>12} {:>10}",
            "step",
            "v_start",
            "v_pre",
            "v_post",
            "impact_loss",
            "torque_work",
            "CoT"
        );
        for r in records {
            crate::outln!(
                "{:>5} {:>14.10} {:>14.10} {:>14.10} {:>12.6} {:>12.6} {:>10}",
                r.index,
                r.v_start,
                r.v_pre,
                r.v_post,
                r.impact_loss,
                r.torque_work,
                crate::output::cell(r.cost_of_transport, 4)
            );
        }
        Ok(())
    }
}
