//! The rig's parts and the protocol, every number configurable from TOML (paper Methods "Robot
//! experiment", Fig. 6, docs/model.md section 6).
//!
//! Every section has `#[serde(default)]`: a TOML file lists only what it changes, e.g.
//!
//! ```toml
//! [bearing]
//! friction_decel = 0.1   # m/s^2
//! [pads]
//! mu_static = 0.4
//! [protocol]
//! gammas = [0.05, 0.1, 0.15]
//! ```
//!
//! Defaults are the paper's numbers where it gives them (mass, leg length, frequency, stops, tilt,
//! plate, frame rate, protocol) and stated assumptions elsewhere (marked ASSUMED).

use crate::motor::MotorSpec;
use crate::RobotError;
use benthic_model::engine::Leg;
use serde::{Deserialize, Serialize};

/// Body and gait.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BodySpec {
    /// Robot mass (kg). Paper: `m = 350 g`.
    pub mass: f64,
    /// Leg length (m). Paper: `L = 8 cm`.
    pub leg_length: f64,
    /// Moment of inertia about the centre of mass (kg m^2). ASSUMED: a 0.35 kg plate of about
    /// 10 cm x 6 cm, `m (a^2 + b^2) / 12 = 4e-4`. It matters only with `heading_locked = false`.
    pub inertia: f64,
    /// Leg-switching frequency (Hz): one stance lasts `1 / f`. Paper: 1.3 Hz.
    pub switching_frequency: f64,
    /// Commanded touchdown angle `alpha0` (rad). Paper: both legs start every trial at 2.15 rad and
    /// the front pins stop them there.
    pub alpha_touchdown: f64,
    /// The leg of the first stance.
    pub first_leg: Leg,
    /// The stiff support bar holds the body's heading (yaw) fixed. ASSUMED (the paper's bar is
    /// "long and stiff"); `false` lets the engine turn the body (docs/model.md section 3) from the
    /// decoupling start.
    pub heading_locked: bool,
}

impl Default for BodySpec {
    fn default() -> Self {
        BodySpec {
            mass: 0.35,
            leg_length: 0.08,
            inertia: 4e-4,
            switching_frequency: 1.3,
            alpha_touchdown: 2.15,
            first_leg: Leg::Right,
            heading_locked: true,
        }
    }
}

/// The mechanical stops: `alpha` in `[alpha_min, alpha_max]` relative to the body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Stops {
    /// Whether the stops act.
    pub enabled: bool,
    /// Rear limit (rad): the body keeps the leg angle from going negative. Paper: 0.
    pub alpha_min: f64,
    /// Front limit (rad): two pins. Paper: 2.15.
    pub alpha_max: f64,
}

impl Default for Stops {
    fn default() -> Self {
        Stops {
            enabled: true,
            alpha_min: 0.0,
            alpha_max: 2.15,
        }
    }
}

/// The foot servos (Power HD HD-1440A): lift one foot and lower the other at every switch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Servo {
    /// Time from the switch until the new foot touches the plate (s); both feet are up meanwhile.
    /// ASSUMED 0.03 s: the HD-1440A turns about 60 degrees in 0.1 s and a foot needs a few degrees.
    pub delay: f64,
}

impl Default for Servo {
    fn default() -> Self {
        Servo { delay: 0.03 }
    }
}

/// Rubber foot pads on glass.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Pads {
    /// Whether the pads can slip (`false`: infinite friction, the model's no-slip foot).
    pub enabled: bool,
    /// Force pressing the foot on the plate (N). ASSUMED 0.5 N: the servo presses the foot of a
    /// body hung from the bar.
    pub normal_force: f64,
    /// Static friction coefficient (slip limit `mu_static N`). ASSUMED 0.8, rubber on glass.
    pub mu_static: f64,
    /// Kinetic friction coefficient while slipping. ASSUMED 0.6.
    pub mu_kinetic: f64,
}

impl Default for Pads {
    fn default() -> Self {
        Pads {
            enabled: true,
            normal_force: 0.5,
            mu_static: 0.8,
            mu_kinetic: 0.6,
        }
    }
}

/// The ball bearing on the tilted steel rod that carries the support bar.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Bearing {
    /// Whether the bearing and the tilt act.
    pub enabled: bool,
    /// Rod tilt (degrees), downhill in the direction of travel. Paper: 0.5 degrees.
    pub tilt_deg: f64,
    /// Coulomb friction of the bearing as a deceleration of the moving robot (m/s^2). ASSUMED
    /// 0.090: a little above the tilt's `g sin(0.5 deg) = 0.0856`, so that, as the paper says, a
    /// robot started with some speed loses a marginal amount of it (net 0.0044 m/s^2, about 1.4 %
    /// per stance at v = 2.4). While the robot is at rest the bearing holds it (static friction).
    pub friction_decel: f64,
}

impl Default for Bearing {
    fn default() -> Self {
        Bearing {
            enabled: true,
            tilt_deg: 0.5,
            friction_decel: 0.090,
        }
    }
}

/// The webcam under the glass plate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Camera {
    /// Frame rate (Hz). Paper: 30 fps.
    pub fps: f64,
    /// Standard deviation of the tracked marker position, each coordinate (m). ASSUMED 1 mm.
    pub noise: f64,
    /// Length of the glass plate in the direction of travel (m): the field of view. Paper: 90 cm.
    pub plate_length: f64,
    /// Where the centre of mass starts, measured from the plate's near end (m). ASSUMED 5 cm.
    pub start_offset: f64,
    /// Frames in the straight-line fit that measures the speed after a transition (from the
    /// transition on). ASSUMED 10 (0.3 s, 40 % of a stance): with 1 mm noise the fit's speed
    /// error is about 0.03 `f L`; the body's acceleration over the window biases it up by about
    /// `0.2 gamma`.
    pub fit_frames: usize,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            fps: 30.0,
            noise: 0.001,
            plate_length: 0.9,
            start_offset: 0.05,
            fit_frames: 10,
        }
    }
}

/// Trial-to-trial and step-to-step randomness besides the camera's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Noise {
    /// Mean nondimensional speed of flying starts. Paper: 2.4.
    pub flying_mean: f64,
    /// Standard deviation of flying starts. Paper: 0.4.
    pub flying_sd: f64,
    /// Relative standard deviation of the motor torque, drawn per stance. ASSUMED 0.03.
    pub torque_sd: f64,
    /// Standard deviation (rad) of how far short of the front stop a foot lands. ASSUMED 0.01.
    pub touchdown_sd: f64,
}

impl Default for Noise {
    fn default() -> Self {
        Noise {
            flying_mean: 2.4,
            flying_sd: 0.4,
            torque_sd: 0.03,
            touchdown_sd: 0.01,
        }
    }
}

/// The experiment: which torques, how many trials, how long.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Protocol {
    /// Nondimensional torques `gamma` (each set through the supply voltage).
    pub gammas: Vec<f64>,
    /// Trials per `gamma` and start kind. Paper: 5 per error bar.
    pub trials: usize,
    /// Leg transitions per trial. Paper: 20.
    pub steps: usize,
    /// Master seed.
    #[serde(with = "benthic_io::seed")]
    pub seed: u64,
    /// Run flying starts (at every `gamma`; the paper ran them in the bistable region).
    pub flying: bool,
    /// Run starts from rest.
    pub rest: bool,
    /// Leg sweep (rad per stance) at which the supply voltage gives the target `gamma` through the
    /// motor curve; default (`None`) the zero-cost gait's `2 alpha0 - pi`.
    pub reference_sweep: Option<f64>,
}

impl Default for Protocol {
    fn default() -> Self {
        Protocol {
            gammas: vec![
                0.02, 0.05, 0.08, 0.10, 0.115, 0.123, 0.135, 0.148, 0.17, 0.20, 0.25,
            ],
            trials: 5,
            steps: 20,
            seed: 1,
            flying: true,
            rest: true,
            reference_sweep: None,
        }
    }
}

/// The whole rig.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(default, deny_unknown_fields)]
pub struct RigConfig {
    /// Body and gait.
    pub body: BodySpec,
    /// The leg motor (one per leg; the stance leg's drives the body).
    pub motor: MotorSpec,
    /// Mechanical stops.
    pub stops: Stops,
    /// Foot servos.
    pub servo: Servo,
    /// Foot pads.
    pub pads: Pads,
    /// Bearing and tilt.
    pub bearing: Bearing,
    /// Camera.
    pub camera: Camera,
    /// Randomness.
    pub noise: Noise,
    /// The experiment.
    pub protocol: Protocol,
}

/// The fastest camera of a rig (frames per second).
pub const MAX_FPS: f64 = 1e5;

/// The most camera frames one trial may keep.
pub const MAX_FRAMES_PER_TRIAL: f64 = 1e6;

/// The most trials per `gamma` and start kind (`protocol.trials`). Paper: 5.
pub const MAX_TRIALS: usize = 10_000;

/// The most leg transitions of one trial (`protocol.steps`). Paper: 20.
pub const MAX_STEPS: usize = 10_000;

/// The most trials of one run, over every `gamma` and start kind (about 10 kB each).
pub const MAX_TRIALS_IN_ALL: usize = 20_000;

/// The most leg transitions of one run (gammas x starts x trials x steps): each count may be in
/// range while their product (4e9 at the ranges' ends) runs for days and keeps hundreds of GB. The
/// paper's protocol is 11 x 2 x 5 x 20 = 2200 (and `benthic reproduce` runs it twice, with and
/// without back-EMF); 1e6 is about 450 times that and admits the most trials in all
/// ([`MAX_TRIALS_IN_ALL`]) at the paper's 20 steps. A transition keeps about 2 kB with its camera
/// frames: at the limit (1 x 2 x 50 x 10000 on a plate that never ends them, 2.3e7 frames) `benthic
/// robot` took 15 s in a debug build and 1.9 GB, and wrote 160 MB.
pub const MAX_TRANSITIONS: f64 = 1e6;

/// The most camera frames of one run (transitions x camera.fps / body.switching_frequency, 48 bytes
/// each): the paper's protocol films about 5e4 (2200 transitions of 23 frames at 30 fps and 1.3 Hz);
/// 2.5e7 is [`MAX_TRANSITIONS`] at the paper's camera, 1.2 GB. It bounds a fast camera over many
/// trials, each within [`MAX_FRAMES_PER_TRIAL`].
pub const MAX_FRAMES: f64 = 2.5e7;

/// The widest magnitudes of a rig's physical values (SI units): a mass of 1e300 kg or an inertia
/// of 1e-300 kg m^2 is no rig, and its run would return numbers without meaning.
pub const SI_RANGE: (f64, f64) = (1e-9, 1e9);

pub(crate) fn positive(name: &'static str, v: f64) -> Result<(), RobotError> {
    let (lo, hi) = SI_RANGE;
    if (lo..=hi).contains(&v) {
        Ok(())
    } else {
        Err(RobotError::invalid(
            name,
            v,
            "a number in [1e-9, 1e9] (SI units)",
        ))
    }
}

fn non_negative(name: &'static str, v: f64) -> Result<(), RobotError> {
    if (0.0..=SI_RANGE.1).contains(&v) {
        Ok(())
    } else {
        Err(RobotError::invalid(
            name,
            v,
            "a number in [0, 1e9] (SI units)",
        ))
    }
}

impl RigConfig {
    /// The rig with every departure from the model switched off: no stops, no slip, no bearing or
    /// tilt, no servo delay, no noise, an ideal torque source, a free heading. It must reproduce
    /// [`benthic_model::engine`] exactly.
    pub fn ideal() -> Self {
        let mut c = RigConfig::default();
        c.stops.enabled = false;
        c.pads.enabled = false;
        c.bearing.enabled = false;
        c.servo.delay = 0.0;
        c.camera.noise = 0.0;
        c.noise = Noise {
            flying_sd: 0.0,
            torque_sd: 0.0,
            touchdown_sd: 0.0,
            ..Noise::default()
        };
        c.motor.back_emf = false;
        c.body.heading_locked = false;
        c.camera.noise = 0.0;
        c
    }

    /// Parses a TOML file's text.
    pub fn from_toml(text: &str) -> Result<Self, RobotError> {
        let c = Self::parse_toml(text)?;
        c.validate()?;
        Ok(c)
    }

    /// The config of a TOML text, not yet validated: for a front end that overrides some of its
    /// values (`benthic robot --config rig.toml --trials 3`) and then validates the whole.
    pub fn parse_toml(text: &str) -> Result<Self, RobotError> {
        // One line, with the line of the error; a list for a section is refused.
        benthic_io::settings::from_toml(text).map_err(RobotError::Config)
    }

    /// The config as TOML (every value, for the record of a run).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Checks every value, naming the first bad one.
    pub fn validate(&self) -> Result<(), RobotError> {
        let b = &self.body;
        positive("body.mass", b.mass)?;
        positive("body.leg_length", b.leg_length)?;
        positive("body.inertia", b.inertia)?;
        positive("body.switching_frequency", b.switching_frequency)?;
        if !(b.alpha_touchdown.is_finite()
            && b.alpha_touchdown > 0.0
            && b.alpha_touchdown <= std::f64::consts::PI)
        {
            return Err(RobotError::invalid(
                "body.alpha_touchdown",
                b.alpha_touchdown,
                "an angle in (0, pi] rad",
            ));
        }
        crate::motor::DcGearmotor::new(self.motor)?;
        let s = &self.stops;
        if self.stops.enabled
            && !(s.alpha_min.is_finite()
                && s.alpha_max.is_finite()
                && s.alpha_min >= 0.0
                && s.alpha_min < b.alpha_touchdown
                && b.alpha_touchdown <= s.alpha_max + 1e-12)
        {
            return Err(RobotError::invalid(
                "stops.alpha_max",
                s.alpha_max,
                "stops with 0 <= alpha_min < alpha_touchdown <= alpha_max",
            ));
        }
        non_negative("servo.delay", self.servo.delay)?;
        if self.servo.delay >= 1.0 / b.switching_frequency {
            return Err(RobotError::invalid(
                "servo.delay",
                self.servo.delay,
                "a delay shorter than one stance (1 / switching_frequency)",
            ));
        }
        let p = &self.pads;
        positive("pads.normal_force", p.normal_force)?;
        positive("pads.mu_static", p.mu_static)?;
        positive("pads.mu_kinetic", p.mu_kinetic)?;
        if p.mu_kinetic > p.mu_static {
            return Err(RobotError::invalid(
                "pads.mu_kinetic",
                p.mu_kinetic,
                "a kinetic coefficient <= mu_static",
            ));
        }
        if !(self.bearing.tilt_deg.is_finite() && self.bearing.tilt_deg.abs() < 45.0) {
            return Err(RobotError::invalid(
                "bearing.tilt_deg",
                self.bearing.tilt_deg,
                "a tilt in (-45, 45) degrees",
            ));
        }
        non_negative("bearing.friction_decel", self.bearing.friction_decel)?;
        let c = &self.camera;
        positive("camera.fps", c.fps)?;
        non_negative("camera.noise", c.noise)?;
        positive("camera.plate_length", c.plate_length)?;
        non_negative("camera.start_offset", c.start_offset)?;
        if c.start_offset >= c.plate_length {
            return Err(RobotError::invalid(
                "camera.start_offset",
                c.start_offset,
                "an offset shorter than the plate",
            ));
        }
        // A faster camera than any real one would film billions of frames (and overflow).
        if c.fps > MAX_FPS {
            return Err(RobotError::invalid(
                "camera.fps",
                c.fps,
                "a frame rate in (0, 100000] frames per second",
            ));
        }
        // A position noise larger than the plate is no measurement (and overflows the figures).
        if c.noise > c.plate_length {
            return Err(RobotError::invalid(
                "camera.noise",
                c.noise,
                "a noise in [0, camera.plate_length] (m)",
            ));
        }
        // The fit uses frames after a transition, within one stance: more frames than a stance
        // lasts would leave no window to fit (and a NaN speed).
        let frames_per_stance = (c.fps / b.switching_frequency).floor();
        if c.fit_frames < 2 || c.fit_frames as f64 > frames_per_stance {
            return Err(RobotError::invalid(
                "camera.fit_frames",
                c.fit_frames as f64,
                &format!(
                    "an integer in [2, {frames_per_stance}] (the frames of one stance at camera.fps)"
                ),
            ));
        }
        let n = &self.noise;
        non_negative("noise.flying_mean", n.flying_mean)?;
        non_negative("noise.flying_sd", n.flying_sd)?;
        non_negative("noise.torque_sd", n.torque_sd)?;
        non_negative("noise.touchdown_sd", n.touchdown_sd)?;
        let pr = &self.protocol;
        // Each count in its range first: the products below are then small (no overflow).
        if pr.trials == 0 || pr.trials > MAX_TRIALS {
            return Err(RobotError::invalid(
                "protocol.trials",
                pr.trials as f64,
                "an integer in [1, 10000]",
            ));
        }
        if pr.steps == 0 || pr.steps > MAX_STEPS {
            return Err(RobotError::invalid(
                "protocol.steps",
                pr.steps as f64,
                "an integer in [1, 10000]",
            ));
        }
        if !pr.flying && !pr.rest {
            return Err(RobotError::Config(
                "protocol: at least one of rest, flying must be true".into(),
            ));
        }
        if pr.gammas.is_empty() {
            return Err(RobotError::Config("protocol.gammas is empty".into()));
        }
        // Memory: every trial keeps its camera frames and stances (about 10 kB a trial).
        let kinds = usize::from(pr.rest) + usize::from(pr.flying);
        let trials = pr
            .gammas
            .len()
            .checked_mul(kinds)
            .and_then(|n| n.checked_mul(pr.trials))
            .filter(|&n| n <= MAX_TRIALS_IN_ALL);
        // Named as the product it is: a long gamma list is as much the cause as the trials.
        let Some(trials) = trials else {
            return Err(RobotError::TooMuchWork {
                what: "gammas x starts x trials".into(),
                factors: format!("{} x {kinds} x {}", pr.gammas.len(), pr.trials),
                total: pr.gammas.len() as f64 * kinds as f64 * pr.trials as f64,
                unit: "trials (about 10 kB each)",
                max: MAX_TRIALS_IN_ALL as f64,
            });
        };
        for &g in &pr.gammas {
            if !(g.is_finite() && (0.0..=2.0).contains(&g)) {
                return Err(RobotError::invalid("gamma", g, "a finite number in [0, 2]"));
            }
        }
        // Sorted, a repeated gamma is next to its twin: O(n log n) for a long list.
        let mut sorted = pr.gammas.clone();
        sorted.sort_by(f64::total_cmp);
        if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
            return Err(RobotError::invalid(
                "gamma",
                w[0],
                "each gamma once (it is listed twice)",
            ));
        }
        // Memory: a trial keeps every camera frame of its stances.
        let frames = pr.steps as f64 * c.fps / b.switching_frequency;
        if frames > MAX_FRAMES_PER_TRIAL {
            return Err(RobotError::invalid(
                "camera.fps",
                c.fps,
                &format!(
                    "at most {MAX_FRAMES_PER_TRIAL:e} frames a trial (protocol.steps x camera.fps / body.switching_frequency = {})",
                    benthic_model::show(frames)
                ),
            ));
        }
        // Work and memory of the whole run: each count in range, their product hours and
        // hundreds of GB.
        let transitions = trials as f64 * pr.steps as f64;
        if transitions > MAX_TRANSITIONS {
            return Err(RobotError::TooMuchWork {
                what: "gammas x starts x trials x steps".into(),
                factors: format!(
                    "{} x {kinds} x {} x {}",
                    pr.gammas.len(),
                    pr.trials,
                    pr.steps
                ),
                total: transitions,
                unit: "leg transitions",
                max: MAX_TRANSITIONS,
            });
        }
        let frames = transitions * c.fps / b.switching_frequency;
        if frames > MAX_FRAMES {
            return Err(RobotError::TooMuchWork {
                what: "trials x steps x camera.fps / body.switching_frequency".into(),
                factors: format!(
                    "{trials} x {} x {} / {}",
                    pr.steps,
                    benthic_model::show(c.fps),
                    benthic_model::show(b.switching_frequency)
                ),
                total: frames,
                unit: "camera frames",
                max: MAX_FRAMES,
            });
        }
        if let Some(s) = pr.reference_sweep {
            non_negative("protocol.reference_sweep", s)?;
        }
        Ok(())
    }

    /// Speed unit `f L` (m/s): nondimensional speeds are `v / (f L)` (docs/model.md section 1).
    pub fn speed_unit(&self) -> f64 {
        self.body.switching_frequency * self.body.leg_length
    }

    /// Torque unit `m f^2 L^2` (N m): `gamma = T / (m f^2 L^2)`.
    pub fn torque_unit(&self) -> f64 {
        self.body.mass * self.speed_unit().powi(2)
    }

    /// Stance duration `1 / f` (s).
    pub fn stance_time(&self) -> f64 {
        1.0 / self.body.switching_frequency
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn refusal(c: &RigConfig) -> String {
        c.validate().unwrap_err().to_string()
    }

    #[test]
    fn huge_counts_are_refused_without_overflow() {
        // 11 gammas x 2 starts x 2^63 overflowed (a panic) before the range check.
        for trials in [1usize << 63, usize::MAX, 10_001] {
            let mut c = RigConfig::default();
            c.protocol.trials = trials;
            let e = refusal(&c);
            assert!(
                e.starts_with("invalid protocol.trials = ")
                    && e.ends_with("expected an integer in [1, 10000]"),
                "{e}"
            );
        }
        let mut c = RigConfig::default();
        c.protocol.trials = 1 << 63;
        assert_eq!(
            refusal(&c),
            "invalid protocol.trials = 9.223372036854776e18: expected an integer in [1, 10000]"
        );
        for steps in [0, usize::MAX, 10_001] {
            let mut c = RigConfig::default();
            c.protocol.steps = steps;
            assert!(refusal(&c).starts_with("invalid protocol.steps = "));
        }
        // A long list of distinct gammas: refused by the trials in all, at once.
        let mut c = RigConfig::default();
        c.protocol.gammas = (0..1_000_000).map(|i| i as f64 * 1e-6).collect();
        let start = std::time::Instant::now();
        let e = refusal(&c);
        assert_eq!(
            e,
            "invalid gammas x starts x trials = 1000000 x 2 x 5 = 1.0e7 trials (about 10 kB each): at most 20000"
        );
        assert!(start.elapsed() < std::time::Duration::from_secs(1));
        // The most in all is allowed, one more refused.
        c.protocol.gammas = (0..2000).map(|i| i as f64 * 1e-3).collect();
        c.protocol.trials = 5;
        assert_eq!(c.validate(), Ok(()));
        c.protocol.gammas.push(1.9999);
        assert!(
            refusal(&c).ends_with("2001 x 2 x 5 = 20010 trials (about 10 kB each): at most 20000"),
            "{}",
            refusal(&c)
        );
    }

    #[test]
    fn a_gamma_listed_twice_is_named() {
        let mut c = RigConfig::default();
        c.protocol.gammas = vec![0.3, 0.1, 0.2, 0.1];
        assert_eq!(
            refusal(&c),
            "invalid gamma = 0.1: expected each gamma once (it is listed twice)"
        );
        c.protocol.gammas = vec![0.0, -0.0];
        assert!(refusal(&c).contains("listed twice"));
    }

    #[test]
    fn the_work_of_a_run_is_bounded() {
        // The paper's protocol and benthic reproduce's runs are far inside the budget.
        let c = RigConfig::default();
        let p = &c.protocol;
        let transitions = (p.gammas.len() * 2 * p.trials * p.steps) as f64;
        assert_eq!(transitions, 2200.0);
        assert!(MAX_TRANSITIONS >= 100.0 * transitions);
        let frames = transitions * c.camera.fps / c.body.switching_frequency;
        assert!(MAX_FRAMES >= 100.0 * frames);
        // The most trials in all at the paper's steps fit.
        let mut c = RigConfig::default();
        c.protocol.gammas = (0..1000).map(|i| i as f64 * 1e-3).collect();
        c.protocol.trials = 10;
        assert_eq!(c.validate(), Ok(()));
        // Each count in range, their product days of work: refused with the product.
        let mut c = RigConfig::default();
        c.protocol.gammas = vec![0.1];
        c.protocol.trials = 200;
        c.protocol.steps = 10_000;
        assert_eq!(
            refusal(&c),
            "invalid gammas x starts x trials x steps = 1 x 2 x 200 x 10000 = 4.0e6 leg transitions: at most 1e6"
        );
        c.protocol.trials = 50;
        assert_eq!(c.validate(), Ok(()));
        // A fast camera over many trials, each within its frames.
        let mut c = RigConfig::default();
        c.camera.fps = 10_000.0;
        c.camera.fit_frames = 100;
        c.protocol.steps = 100;
        assert_eq!(
            refusal(&c),
            "invalid trials x steps x camera.fps / body.switching_frequency = 110 x 100 x 10000 / 1.3 = 8.5e7 camera frames: at most 2.5e7"
        );
    }
}
