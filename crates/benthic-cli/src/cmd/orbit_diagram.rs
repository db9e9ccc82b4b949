//! `benthic orbit-diagram`: the attractor after a transient over gamma, with the Lyapunov exponent
//! beside it and the period-doubling cascade past the paper's period doubling marked.

use super::MapOptions;
use crate::output::{print_json, report, Bar};
use anyhow::Result;
use benthic_tasks::orbit_diagram::{self as task, OrbitDiagramSettings};
use serde_json::json;
use std::path::PathBuf;

/// Orbit diagram (attractor over gamma) and largest Lyapunov exponent.
#[derive(clap::Args, Debug, Clone)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic orbit-diagram --alpha0 2.25 --out out/orbit-diagram\n  benthic orbit-diagram --gamma-range 0.6 1.6 --columns 2000 --json"
)]
pub struct Args {
    #[command(flatten)]
    pub map: MapOptions,
    /// Torque range LO HI.
    #[arg(long, num_args = 2, allow_negative_numbers = true, value_names = ["LO", "HI"], default_values_t = OrbitDiagramSettings::default().gamma_range)]
    pub gamma_range: Vec<f64>,
    /// Number of gamma columns, 2 to 100000.
    #[arg(long, default_value_t = OrbitDiagramSettings::default().columns)]
    pub columns: usize,
    /// Initial post-impact speed of every column (2.4: the robot's flying start).
    #[arg(long, default_value_t = OrbitDiagramSettings::default().v0)]
    pub v0: f64,
    /// Steps discarded before sampling.
    #[arg(long, default_value_t = OrbitDiagramSettings::default().transient)]
    pub transient: usize,
    /// Steps sampled per column (points and Lyapunov average).
    #[arg(long, default_value_t = OrbitDiagramSettings::default().samples)]
    pub samples: usize,
    /// Highest period followed by continuation for the cascade (power of two, up to 64).
    #[arg(long, default_value_t = OrbitDiagramSettings::default().max_period)]
    pub max_period: usize,
    /// Output folder.
    #[arg(long, default_value = "out/orbit-diagram")]
    pub out: PathBuf,
    /// Print JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

impl TryFrom<&Args> for OrbitDiagramSettings {
    type Error = benthic_tasks::TaskError;
    fn try_from(a: &Args) -> Result<Self, Self::Error> {
        let s = OrbitDiagramSettings {
            map: a.map.settings(),
            gamma_range: [a.gamma_range[0], a.gamma_range[1]],
            columns: a.columns,
            v0: a.v0,
            transient: a.transient,
            samples: a.samples,
            max_period: a.max_period,
        };
        s.validate()?;
        Ok(s)
    }
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let r = task::run_with(
        &OrbitDiagramSettings::try_from(a)?,
        &Bar::new("orbit-diagram"),
    )?;
    super::output_folder(&a.out)?;
    let w = benthic_report::orbit_diagram::write_outputs(&r, &a.out)?;
    if a.json {
        let mut j = benthic_report::orbit_diagram::summary_json(&r);
        j["files"] = json!(w);
        print_json(&j)?;
    } else {
        crate::outln!("period-doubling cascade (continuation):");
        for c in benthic_report::orbit_diagram::cascade_rows(&r.cascade) {
            crate::outln!(
                "  {:>2} -> {:<3} gamma = {:.12}  v = {:.10}  ratio {}",
                c.from_period,
                c.to_period,
                c.gamma,
                c.v,
                c.feigenbaum_ratio.map_or("-".into(), |x| format!("{x:.4}"))
            );
        }
        if let Some(g) = benthic_report::orbit_diagram::accumulation(
            &benthic_report::orbit_diagram::cascade_rows(&r.cascade),
        ) {
            crate::outln!("  accumulation point (geometric estimate): gamma = {g:.6}");
        }
        match r.summary.chaos_onset {
            Some(g) => crate::outln!(
                "chaos (lambda > 1e-3) first at gamma = {g:.4}; chaotic fraction beyond {:.2}",
                r.summary.chaotic_fraction
            ),
            None => crate::outln!("no positive Lyapunov exponent in the range"),
        }
        for wdw in &r.summary.windows {
            crate::outln!(
                "  periodic window gamma in [{:.4}, {:.4}], period {}",
                wdw.gamma_start,
                wdw.gamma_end,
                wdw.period.map_or("?".into(), |p| p.to_string())
            );
        }
        report(&w);
    }
    Ok(())
}
