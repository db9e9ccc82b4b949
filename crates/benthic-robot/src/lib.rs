//! The supported bipedal robot of the paper's Fig. 6 as a simulated rig on the benthic engine.
//!
//! "Models of benthic bipedalism" tests its step map on a robot: a 0.35 kg body with 8 cm legs,
//! hung from a bar on a ball bearing that slides along a rod tilted 0.5 degrees, walking on a 90 cm
//! glass plate filmed from below at 30 fps. Two 50:1 DC gearmotors reverse at every switch
//! (1.3 Hz), servos lift one foot and lower the other, pins keep the leg angle in `[0, 2.15]`, and
//! the supply voltage sets the torque, hence `gamma` (paper Methods, docs/model.md section 6).
//!
//! This crate builds that rig around [`benthic_model::engine`]: every stance and every impact is
//! [`benthic_model::engine::Walker::step`] with one [`benthic_model::engine::StepCommand`]; the
//! rig's parts only decide what command each stance gets and what happens between stances:
//!
//! * [`motor`]: supply voltage to torque through the DC-motor line with back-EMF and the gearbox;
//!   the torque of a stance is the motor's at the stance's mean leg speed (solved in closed form).
//! * bearing friction and tilt: a constant force along the rod, added to the stance torque as its
//!   moment about the foot at mid-stance (a deceleration when friction wins).
//! * stops: the rear stop caps the angle a leg can sweep; the stance is cut when it is reached and
//!   the locked foot then drags.
//! * pads: when the foot force a stance needs exceeds `mu_static N`, the torque reaching the body
//!   is limited by kinetic friction and the foot slides; the slip per step is reported.
//! * servo delay: both feet are up for a moment after each switch; the body coasts.
//! * camera: 30 fps samples with tracking noise; the plate limits the view.
//!
//! [`rig`] runs one trial, [`protocol`] the experiment of Fig. 6C (5 trials per `gamma`, from
//! rest and from flying starts, 20 transitions or the last in view).
//!
//! ```
//! use benthic_robot::config::RigConfig;
//! use benthic_robot::rig::{Rig, Start};
//! let rig = Rig::new(RigConfig::default()).unwrap();
//! let v = rig.voltage_for_gamma(0.15);
//! let trial = rig.run_trial(v, Start::Rest, 20, 7).unwrap();
//! assert!(trial.measured_speed.is_some());
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod config;
pub mod motor;
pub mod protocol;
pub mod rig;

/// What can go wrong building or running the rig.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RobotError {
    /// A parameter is non-finite or out of range.
    #[error("invalid {name} = {}: expected {allowed}", benthic_model::show(*.value))]
    InvalidParameter {
        /// The parameter's name as the config writes it.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is allowed.
        allowed: String,
    },
    /// Counts each in range whose product is too much work or memory for one run
    /// ([`config::MAX_TRANSITIONS`], [`config::MAX_FRAMES`]).
    #[error("invalid {what} = {factors} = {} {unit}: at most {}", count(*.total), benthic_model::show(*.max))]
    TooMuchWork {
        /// The factors' names, e.g. `"gammas x starts x trials x steps"`.
        what: String,
        /// Their values, e.g. `"11 x 2 x 5 x 20"`.
        factors: String,
        /// Their product.
        total: f64,
        /// What the product counts.
        unit: &'static str,
        /// The most allowed.
        max: f64,
    },
    /// The config file is malformed.
    #[error("bad robot config: {0}")]
    Config(String),
    /// The engine refused a command.
    #[error(transparent)]
    Model(#[from] benthic_model::ModelError),
}

/// A product of counts for a message: whole below a million (20010 is not 2.0e4 beside a limit
/// of 20000), else to two figures.
fn count(total: f64) -> String {
    if total < 1e6 && total.fract() == 0.0 {
        format!("{total}")
    } else {
        format!("{total:.1e}")
    }
}

impl RobotError {
    /// An [`RobotError::InvalidParameter`].
    pub fn invalid(name: &'static str, value: f64, allowed: &str) -> Self {
        RobotError::InvalidParameter {
            name,
            value,
            allowed: allowed.to_string(),
        }
    }
}

/// Standard gravity (m/s^2).
pub const GRAVITY: f64 = 9.80665;
