//! `benthic two-param`: fold and period-doubling curves in the (gamma, alpha0) or (gamma, kappa)
//! plane, cusps on them, and a regime map (stable fixed points, attractor period) underneath.

use crate::output::{print_json, report, Bar};
use anyhow::Result;
use benthic_model::stance::SweepModel;
use benthic_tasks::two_param::{self as task, TwoParamSettings};
use serde_json::json;
use std::path::PathBuf;

/// Two-parameter continuation of folds (SN) and period doublings (PD), with a regime map.
#[derive(clap::Args, Debug, Clone)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic two-param --plane gamma-alpha0 --out out/two-param-alpha0\n  benthic two-param --plane gamma-kappa --range 0 0.4 --grid 1000 1000 --json\n  benthic two-param --plane gamma-kappa --sweep velocity-only"
)]
pub struct Args {
    /// Parameter plane: gamma-alpha0 or gamma-kappa.
    #[arg(long, default_value_t = TwoParamSettings::default().plane)]
    pub plane: task::Plane,
    /// Placement angle alpha0 (rad): fixed in gamma-kappa, the seed line in gamma-alpha0.
    #[arg(long, default_value_t = TwoParamSettings::default().alpha0)]
    pub alpha0: f64,
    /// Drag kappa: fixed in gamma-alpha0, the seed line in gamma-kappa.
    #[arg(long, default_value_t = TwoParamSettings::default().kappa)]
    pub kappa: f64,
    /// Swept angle under drag.
    #[arg(long, default_value_t = TwoParamSettings::default().sweep)]
    pub sweep: SweepModel,
    /// Torque range LO HI.
    #[arg(long, num_args = 2, allow_negative_numbers = true, value_names = ["LO", "HI"], default_values_t = TwoParamSettings::default().gamma_range)]
    pub gamma_range: Vec<f64>,
    /// Range of the second parameter LO HI (default 1.8 2.7 for alpha0, 0 0.4 for kappa).
    #[arg(long, num_args = 2, allow_negative_numbers = true, value_names = ["LO", "HI"])]
    pub range: Option<Vec<f64>>,
    /// Regime-map grid: columns (gamma) and rows (second parameter), 2 to 4000 each.
    #[arg(long, num_args = 2, allow_negative_numbers = true, value_names = ["NX", "NY"], default_values_t = TwoParamSettings::default().grid)]
    pub grid: Vec<usize>,
    /// Initial speed of the attractor run in each cell (0: from rest).
    #[arg(long, default_value_t = TwoParamSettings::default().v0)]
    pub v0: f64,
    /// Highest speed searched for fixed points and followed on curves.
    #[arg(long, default_value_t = TwoParamSettings::default().v_max)]
    pub v_max: f64,
    /// Highest period of the period-doubling curves (PD of period 1, 2, ... up to half of it).
    #[arg(long, default_value_t = TwoParamSettings::default().max_period)]
    pub max_period: usize,
    /// Output folder.
    #[arg(long, default_value = "out/two-param")]
    pub out: PathBuf,
    /// Print JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

impl TryFrom<&Args> for TwoParamSettings {
    type Error = benthic_tasks::TaskError;
    fn try_from(a: &Args) -> Result<Self, Self::Error> {
        let s = TwoParamSettings {
            plane: a.plane,
            alpha0: a.alpha0,
            kappa: a.kappa,
            sweep: a.sweep,
            gamma_range: [a.gamma_range[0], a.gamma_range[1]],
            range: a.range.as_deref().map(|r| [r[0], r[1]]),
            grid: [a.grid[0], a.grid[1]],
            v0: a.v0,
            v_max: a.v_max,
            max_period: a.max_period,
        };
        s.validate()?;
        Ok(s)
    }
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let t = task::run_with(&TwoParamSettings::try_from(a)?, &Bar::new("two-param"))?;
    super::output_folder(&a.out)?;
    let w = benthic_report::two_param::write_outputs(&t, &a.out)?;
    if a.json {
        let mut v = benthic_report::two_param::summary_json(&t);
        v["files"] = json!(w);
        print_json(&v)?;
    } else {
        crate::outln!(
            "{} curve(s) in the (gamma, {}) plane",
            t.curves.len(),
            t.second.name()
        );
        for (i, c) in t.curves.iter().enumerate() {
            crate::outln!(
                "  curve {i}: {} of period {} ({} points)",
                c.kind.label(),
                c.period,
                c.points.len()
            );
            for e in &c.events {
                crate::outln!(
                    "    {:?} at gamma = {:.12}, {} = {:.12}, v = {:.10}",
                    e.kind,
                    e.a,
                    t.second.name(),
                    e.b,
                    e.orbit[0]
                );
            }
        }
        report(&w);
    }
    Ok(())
}
