//! `benthic fixed-points`: every fixed point of the step map at one torque.

use super::MapOptions;
use crate::output::print_json;
use anyhow::Result;
use benthic_model::show;
use benthic_tasks::fixed_points::{self as task, FixedPointSettings};

/// Every fixed point (periodic gait) in a speed range, with multiplier, stability and family.
///
/// Example: `benthic fixed-points --alpha0 2.25 --gamma 0.1 --json`
#[derive(clap::Args, Debug)]
#[command(
    allow_negative_numbers = true,
    after_help = "Example:\n  benthic fixed-points --alpha0 2.25 --gamma 0.1\n  benthic fixed-points --alpha0 2.25 --gamma 0 --v-max 12 --json"
)]
pub struct Args {
    #[command(flatten)]
    pub map: MapOptions,
    /// Nondimensional torque gamma = T / (omega^2 L^2 m), >= 0.
    #[arg(long)]
    pub gamma: f64,
    /// Lowest speed searched.
    #[arg(long, default_value_t = FixedPointSettings::default().v_min)]
    pub v_min: f64,
    /// Highest speed searched (raise it to see more pirouette families).
    #[arg(long, default_value_t = FixedPointSettings::default().v_max)]
    pub v_max: f64,
    /// Print JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

impl TryFrom<&Args> for FixedPointSettings {
    type Error = benthic_tasks::TaskError;
    fn try_from(a: &Args) -> Result<Self, Self::Error> {
        let s = FixedPointSettings {
            map: a.map.settings(),
            gamma: a.gamma,
            v_min: a.v_min,
            v_max: a.v_max,
            ..FixedPointSettings::default()
        };
        s.validate()?;
        Ok(s)
    }
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let r = task::run(&FixedPointSettings::try_from(a)?)?;
    let (map, fps) = (r.map, &r.fixed_points);
    if a.json {
        print_json(&benthic_report::maps::fixed_points_json(&r))
    } else {
        crate::outln!(
            "alpha0 = {}, gamma = {}, kappa = {}: {} fixed point(s) in [{}, {}]",
            // Short forms: Display writes a tiny value out in full (330 digits for 5e-324).
            show(map.alpha0),
            show(map.gamma),
            show(map.kappa),
            fps.len(),
            show(a.v_min),
            show(a.v_max)
        );
        crate::outln!(
            "{:>16} {:>12} {:>9} {:>7} {:>5} {:>10}",
            "v*",
            "multiplier",
            "stability",
            "family",
            "root",
            "CoT"
        );
        for f in fps {
            crate::outln!(
                "{:>16.12} {:>12.6} {:>9} {:>7} {:>5} {:>10}",
                f.v,
                f.multiplier,
                format!("{:?}", f.stability).to_lowercase(),
                f.family,
                if f.multiplicity == 2 {
                    "double"
                } else {
                    "simple"
                },
                crate::output::cell(f.cost_of_transport, 4)
            );
        }
        Ok(())
    }
}
