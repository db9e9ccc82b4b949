//! The planar walker in motion: the stance-and-impact engine under the open-loop bipedal strategy
//! (alternating legs, constant controls), in nondimensional or SI units (Fig. 1C/1D, Fig. 2B).

use crate::map::{GAMMA_MAX, KAPPA_MAX};
use crate::{check_count, check_range, input, Result};
use benthic_model::engine::{
    alternating_commands, state_entering_gait, Body, Leg, MotionSample, Walker,
};
use benthic_model::metrics::{gait_metrics, GaitMetrics};
use benthic_model::params::{validate_alpha0, validate_gamma, PhysicalParams};
use serde::{Deserialize, Serialize};

/// The most samples one simulation keeps (steps x samples per step; about 150 bytes each).
pub const MAX_SAMPLES: usize = 2_000_000;

/// The most stances of one simulation.
pub const MAX_STEPS: usize = 100_000;

/// `more` stances on a walker that has taken `taken`: at most [`MAX_STEPS`] a walker in all (5
/// million kept 1.6 GB).
pub fn check_stances(taken: usize, more: usize) -> Result<()> {
    if more > MAX_STEPS - taken.min(MAX_STEPS) {
        return Err(input(format!(
            "invalid commands: {more} rows after {taken} stances: expected at most {MAX_STEPS} stances a walker in all"
        )));
    }
    Ok(())
}

/// What to simulate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulateSettings {
    /// Foot placement angle alpha0 (rad), in (0, pi).
    pub alpha0: f64,
    /// Nondimensional torque gamma = T / (omega^2 L^2 m) (unused when `torque` is given).
    pub gamma: f64,
    /// Initial post-impact speed v0 = v / (omega L) (0: from rest).
    pub v0: f64,
    /// Number of stances.
    pub steps: usize,
    /// The leg of the first stance.
    pub first_leg: Leg,
    /// Nondimensional moment of inertia I / (m L^2).
    pub inertia_ratio: f64,
    /// Start with the decoupling spin of docs/model.md section 3 (false: the heading drifts).
    pub decouple: bool,
    /// Nondimensional drag kappa.
    pub kappa: f64,
    /// Body mass m (kg): with `leg_length` and `frequency`, simulate and report in SI units.
    pub mass: Option<f64>,
    /// Leg length L (m).
    pub leg_length: Option<f64>,
    /// Switching frequency omega (Hz).
    pub frequency: Option<f64>,
    /// Torque T (N m), instead of `gamma` (needs the physical parameters).
    pub torque: Option<f64>,
    /// Samples per stance in the time series.
    pub samples_per_step: usize,
}

impl Default for SimulateSettings {
    fn default() -> Self {
        SimulateSettings {
            alpha0: 2.25,
            gamma: 0.1,
            v0: 0.0,
            steps: 20,
            first_leg: Leg::Right,
            inertia_ratio: 0.5,
            decouple: true,
            kappa: 0.0,
            mass: None,
            leg_length: None,
            frequency: None,
            torque: None,
            samples_per_step: 40,
        }
    }
}

impl SimulateSettings {
    /// Checks every field, including the memory the samples need.
    pub fn validate(&self) -> Result<()> {
        validate_alpha0(self.alpha0)?;
        check_range("gamma", self.gamma, 0.0, GAMMA_MAX)?;
        check_range("v0", self.v0, 0.0, 1e3)?;
        check_count("steps", self.steps, 1, MAX_STEPS)?;
        check_range("inertia_ratio", self.inertia_ratio, 1e-6, 1e6)?;
        check_range("kappa", self.kappa, 0.0, KAPPA_MAX)?;
        check_count("samples_per_step", self.samples_per_step, 1, 10_000)?;
        let samples = self.steps.saturating_mul(self.samples_per_step);
        if samples > MAX_SAMPLES {
            return Err(input(format!(
                "invalid steps x samples-per-step = {} x {} = {samples} samples (about {} MB): at most {MAX_SAMPLES}",
                self.steps,
                self.samples_per_step,
                samples / 1_000_000 * 150
            )));
        }
        self.check_physical()
    }

    /// Checks the physical parameters by the names the user gave them, and the nondimensional
    /// torque `gamma = T / (m omega^2 L^2)` that `torque` gives, so that no unit of the run
    /// (inertia, speed, torque) is zero, infinite or NaN.
    fn check_physical(&self) -> Result<()> {
        match (self.mass, self.leg_length, self.frequency) {
            (Some(m), Some(l), Some(f)) => {
                check_range("mass", m, PHYSICAL_MIN, PHYSICAL_MAX)?;
                check_range("leg_length", l, PHYSICAL_MIN, PHYSICAL_MAX)?;
                check_range("frequency", f, PHYSICAL_MIN, PHYSICAL_MAX)?;
                if let Some(t) = self.torque {
                    let unit = m * (f * l) * (f * l);
                    let gamma = t / unit;
                    if !(t.is_finite() && t >= 0.0 && gamma <= GAMMA_MAX) {
                        return Err(input(format!(
                            "invalid torque = {}: expected a finite number in [0, {}] N m (gamma = T / (m omega^2 L^2) at most {GAMMA_MAX} for this mass, leg length and frequency)",
                            crate::show(t),
                            crate::show(GAMMA_MAX * unit)
                        )));
                    }
                }
                Ok(())
            }
            (None, None, None) if self.torque.is_some() => Err(input(
                "invalid torque: --torque needs --mass, --leg-length and --frequency",
            )),
            (None, None, None) => Ok(()),
            _ => Err(input(
                "invalid physical parameters: give all of --mass, --leg-length and --frequency, or none",
            )),
        }
    }
}

/// The smallest mass (kg), leg length (m) and frequency (Hz) of a run in SI units.
pub const PHYSICAL_MIN: f64 = 1e-6;
/// The largest mass (kg), leg length (m) and frequency (Hz) of a run in SI units.
pub const PHYSICAL_MAX: f64 = 1e6;

/// A finished simulation with its units.
pub struct Simulation {
    /// The walker after the run.
    pub walker: Walker,
    /// The samples.
    pub samples: Vec<MotionSample>,
    /// Gait metrics (nondimensional).
    pub metrics: GaitMetrics,
    /// Physical parameters, if the run is in SI units.
    pub physical: Option<PhysicalParams>,
    /// Nondimensional torque.
    pub gamma: f64,
    /// Speed unit (omega L; 1 when nondimensional).
    pub speed_unit: f64,
    /// Length unit (L; 1 when nondimensional).
    pub length_unit: f64,
    /// Time unit (1/omega; 1 when nondimensional).
    pub time_unit: f64,
}

/// Runs the simulation the settings describe (docs/model.md sections 2-3).
pub fn run(a: &SimulateSettings) -> Result<Simulation> {
    a.validate()?;
    let first = a.first_leg;
    let physical = match (a.mass, a.leg_length, a.frequency) {
        (Some(m), Some(l), Some(f)) => {
            let inertia = a.inertia_ratio * m * l * l;
            let probe = PhysicalParams::new(m, inertia, l, f, 0.0, a.alpha0)?;
            let torque = match a.torque {
                Some(t) => t,
                None => probe.torque_for_gamma(validate_gamma(a.gamma)?),
            };
            Some(PhysicalParams::new(m, inertia, l, f, torque, a.alpha0)?)
        }
        (None, None, None) => {
            if a.torque.is_some() {
                return Err(input(
                    "invalid torque: --torque needs --mass, --leg-length and --frequency",
                ));
            }
            None
        }
        _ => {
            return Err(input(
                "invalid physical parameters: give all of --mass, --leg-length and --frequency, or none",
            ))
        }
    };
    let (body, torque, frequency, gamma) = match &physical {
        Some(p) => (
            Body::new(p.mass, p.inertia, p.leg_length, a.kappa)?,
            p.torque,
            p.frequency,
            p.nondimensional().gamma,
        ),
        None => {
            let mut b = Body::unit(a.inertia_ratio)?;
            b.kappa = a.kappa;
            (b, validate_gamma(a.gamma)?, 1.0, a.gamma)
        }
    };
    let (speed_unit, length_unit, time_unit) = match &physical {
        Some(p) => (p.speed_unit(), p.leg_length, 1.0 / p.frequency),
        None => (1.0, 1.0, 1.0),
    };
    let cmds = alternating_commands(first, torque, frequency, a.alpha0, a.steps);
    let start = state_entering_gait(&body, &cmds[0], a.v0 * speed_unit, a.decouple);
    let mut walker = Walker::new(body, start);
    walker.run(&cmds)?;
    let samples = walker.sample(a.samples_per_step);
    // Metrics in nondimensional units whatever the run's units.
    let mut series = walker.gait_series(a.samples_per_step);
    let scale = |v: &mut Vec<f64>, k: f64| v.iter_mut().for_each(|x| *x /= k);
    scale(&mut series.time, time_unit);
    scale(&mut series.x, length_unit);
    scale(&mut series.y, length_unit);
    scale(&mut series.speed, speed_unit);
    for f in &mut series.footfalls {
        f[0] /= length_unit;
        f[1] /= length_unit;
    }
    let work_unit = match &physical {
        Some(p) => p.torque_unit(),
        None => 1.0,
    };
    series.torque_work = series.torque_work.map(|w| w / work_unit);
    let metrics = gait_metrics(&series, 0.02);
    Ok(Simulation {
        walker,
        samples,
        metrics,
        physical,
        gamma,
        speed_unit,
        length_unit,
        time_unit,
    })
}

/// One step for `--json` and `steps.csv`.
#[derive(Serialize, Clone)]
pub struct StepRow {
    /// Step number from 1.
    pub step: usize,
    /// The stance leg.
    pub leg: Leg,
    /// Post-impact speed at the start of the stance (signed along the leg's drive direction).
    pub v_post: f64,
    /// Speed at the end of the stance.
    pub v_pre: f64,
    /// Centre of mass at the end of the step.
    pub x: f64,
    /// Centre of mass at the end of the step.
    pub y: f64,
    /// Foot position.
    pub foot_x: f64,
    /// Foot position.
    pub foot_y: f64,
    /// Heading at the end of the step (rad).
    pub heading: f64,
    /// Energy lost at the impact that started the stance.
    pub impact_loss: f64,
    /// Work done by the torque during the stance.
    pub torque_work: f64,
}

/// The per-step table of a simulation.
pub fn step_rows(sim: &Simulation) -> Vec<StepRow> {
    sim.walker
        .stances
        .iter()
        .enumerate()
        .map(|(i, s)| StepRow {
            step: i + 1,
            leg: s.command.leg,
            v_post: s.w_start,
            v_pre: s.w_end,
            x: s.end.position.x,
            y: s.end.position.y,
            foot_x: s.foot.x,
            foot_y: s.foot.y,
            heading: s.end.heading,
            impact_loss: s.impact_loss,
            torque_work: s.torque_work,
        })
        .collect()
}
