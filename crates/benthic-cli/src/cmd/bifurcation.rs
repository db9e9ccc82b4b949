//! `benthic bifurcation`: branches of fixed points and period-doubled orbits (Fig. 3).

use super::MapOptions;
use crate::output::{print_json, report};
use anyhow::Result;
use benthic_analysis::orbit::Parameter;
use benthic_tasks::bifurcation::{self as task, BifurcationSettings};
use std::path::PathBuf;

/// One-parameter bifurcation diagram in gamma (Fig. 3) or alpha0, with special points refined.
#[derive(clap::Args, Debug)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic bifurcation --alpha0 2.25 --out out/fig3\n  benthic bifurcation --alpha0 2.15 --gamma-max 1.0 --json\n  benthic bifurcation --param alpha0 --gamma 0.1 --range 1.7 3.0 --v-max 4"
)]
pub struct Args {
    #[command(flatten)]
    pub map: MapOptions,
    /// Continuation parameter: gamma or alpha0.
    #[arg(long, default_value_t = BifurcationSettings::default().param)]
    pub param: Parameter,
    /// Upper end of the gamma range (with --param gamma; default 1.2).
    #[arg(long)]
    pub gamma_max: Option<f64>,
    /// Fixed torque (with --param alpha0; default 0.1).
    #[arg(long)]
    pub gamma: Option<f64>,
    /// Parameter range LO HI (with --param alpha0; default 1.65 3.1).
    #[arg(long, num_args = 2, allow_negative_numbers = true, value_names = ["LO", "HI"])]
    pub range: Option<Vec<f64>>,
    /// Highest speed followed (3 keeps the walking family; raise it for pirouettes).
    #[arg(long, default_value_t = BifurcationSettings::default().v_max)]
    pub v_max: f64,
    /// Highest orbit period followed through period doublings (1, 2, 4, ...).
    #[arg(long, default_value_t = BifurcationSettings::default().max_period)]
    pub max_period: usize,
    /// Output folder.
    #[arg(long, default_value = "out/bifurcation")]
    pub out: PathBuf,
    /// Print JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

impl TryFrom<&Args> for BifurcationSettings {
    type Error = benthic_tasks::TaskError;
    fn try_from(a: &Args) -> Result<Self, Self::Error> {
        let s = BifurcationSettings {
            map: a.map.settings(),
            param: a.param,
            gamma_max: a.gamma_max,
            gamma: a.gamma,
            range: a.range.as_deref().map(|r| [r[0], r[1]]),
            v_max: a.v_max,
            max_period: a.max_period,
        };
        s.validate()?;
        Ok(s)
    }
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let d = task::run(&BifurcationSettings::try_from(a)?)?;
    super::output_folder(&a.out)?;
    let written = benthic_report::bifurcation::write(&d, &a.out, a.v_max)?;
    if a.json {
        return print_json(&benthic_report::bifurcation::summary_json(&d, &written));
    }
    crate::outln!(
        "{} branch(es); special points ({}):",
        d.branches.len(),
        d.parameter.name()
    );
    for s in d.special_points() {
        let p = &s.point;
        crate::outln!(
            "  {:<16} period {:<2} {} = {:<16.12} v = {:<14.10} multiplier = {:<10.6} (param tol {:.1e})",
            benthic_report::serde_name(p.kind),
            p.period,
            d.parameter.name(),
            p.param,
            p.v,
            p.multiplier,
            p.param_tolerance
        );
    }
    report(&written);
    Ok(())
}
