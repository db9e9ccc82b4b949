//! `benthic simulate`: the planar walker in motion (Fig. 1C/1D look, Fig. 2B in motion).

use crate::output::{print_json, report};
use anyhow::Result;
use benthic_model::engine::Leg;
use benthic_tasks::simulate::{self as task, SimulateSettings};
use serde_json::json;
use std::path::PathBuf;

/// Simulates the walker with the open-loop bipedal strategy: alternating legs, constant controls.
#[derive(clap::Args, Debug, Clone)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic simulate --alpha0 2.25 --gamma 0.1 --v0 2.4 --steps 20 --out out/sim\n  benthic simulate --alpha0 2.15 --gamma 0.15 --steps 20 --mass 0.35 --leg-length 0.08 --frequency 1.3 --out out/robot-sim --json\n  benthic simulate --alpha0 2.25 --gamma 0.2 --v0 1.2 --steps 12 --no-decouple --out out/drift"
)]
pub struct Args {
    /// Foot placement angle alpha0 (rad), in (0, pi).
    #[arg(long, default_value_t = SimulateSettings::default().alpha0)]
    pub alpha0: f64,
    /// Nondimensional torque gamma = T / (omega^2 L^2 m) (ignored if --torque is given).
    #[arg(long, default_value_t = SimulateSettings::default().gamma)]
    pub gamma: f64,
    /// Initial post-impact speed v0 = v / (omega L) (0: from rest).
    #[arg(long, default_value_t = SimulateSettings::default().v0)]
    pub v0: f64,
    /// Number of stances.
    #[arg(long, default_value_t = SimulateSettings::default().steps)]
    pub steps: usize,
    /// The leg of the first stance: left or right.
    #[arg(long, default_value_t = SimulateSettings::default().first_leg)]
    pub first_leg: Leg,
    /// Nondimensional moment of inertia I / (m L^2).
    #[arg(long, default_value_t = SimulateSettings::default().inertia_ratio)]
    pub inertia_ratio: f64,
    /// Start without the decoupling spin of docs/model.md section 3 (the heading then drifts).
    #[arg(long)]
    pub no_decouple: bool,
    /// Nondimensional drag kappa.
    #[arg(long, default_value_t = SimulateSettings::default().kappa)]
    pub kappa: f64,
    /// Body mass m (kg): with --leg-length and --frequency, simulate and report in SI units.
    #[arg(long)]
    pub mass: Option<f64>,
    /// Leg length L (m).
    #[arg(long)]
    pub leg_length: Option<f64>,
    /// Switching frequency omega (Hz).
    #[arg(long)]
    pub frequency: Option<f64>,
    /// Torque T (N m), instead of --gamma (needs the physical parameters).
    #[arg(long)]
    pub torque: Option<f64>,
    /// Samples per stance in the time series.
    #[arg(long, default_value_t = SimulateSettings::default().samples_per_step)]
    pub samples_per_step: usize,
    /// Skip the animated GIF.
    #[arg(long)]
    pub no_gif: bool,
    /// Output folder.
    #[arg(long, default_value = "out/simulate")]
    pub out: PathBuf,
    /// Print JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

impl TryFrom<&Args> for SimulateSettings {
    type Error = benthic_tasks::TaskError;
    fn try_from(a: &Args) -> Result<Self, Self::Error> {
        let s = SimulateSettings {
            alpha0: a.alpha0,
            gamma: a.gamma,
            v0: a.v0,
            steps: a.steps,
            first_leg: a.first_leg,
            inertia_ratio: a.inertia_ratio,
            decouple: !a.no_decouple,
            kappa: a.kappa,
            mass: a.mass,
            leg_length: a.leg_length,
            frequency: a.frequency,
            torque: a.torque,
            samples_per_step: a.samples_per_step,
        };
        s.validate()?;
        Ok(s)
    }
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let sim = task::run(&SimulateSettings::try_from(a)?)?;
    super::output_folder(&a.out)?;
    let written = benthic_report::simulate::write_outputs(&sim, &a.out, !a.no_gif)?;
    if a.json {
        let mut v = benthic_report::simulate::summary_json(&sim);
        v["files"] = json!(written);
        return print_json(&v);
    }
    let m = &sim.metrics;
    // A metric with no samples (too few steps of each leg to define it) reads "-", not NaN.
    let f = |x: f64, digits: usize| {
        if x.is_finite() {
            format!("{x:.digits$}")
        } else {
            "-".to_string()
        }
    };
    crate::outln!(
        "{} steps, gamma = {:.6}: mean speed {}, phase {} deg, peak angle {} rad, step length {}, lateral undulation {}, cost of transport {} (nondimensional)",
        sim.walker.stances.len(),
        sim.gamma,
        f(m.mean_speed.mean, 4),
        f(m.phase_deg.mean, 1),
        f(m.peak_angle.mean, 4),
        f(m.step_length.mean, 4),
        f(m.lateral_amplitude, 4),
        f(m.cost_of_transport.unwrap_or(f64::NAN), 4)
    );
    if let Some(last) = sim.walker.stances.last() {
        crate::outln!(
            "final post-impact speed {:.6} (nondimensional)",
            last.w_start / sim.speed_unit
        );
    }
    report(&written);
    Ok(())
}
