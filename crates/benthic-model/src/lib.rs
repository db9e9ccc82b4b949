//! The benthic walker's physics: parameters, the step map, the stance-and-impact engine and drag.
//!
//! This crate implements the minimal model of "Models of benthic bipedalism" (Giardina and
//! Mahadevan) with the conventions and corrections of `docs/model.md`:
//!
//! * [`params`]: physical (`m, I, L, omega, T, alpha0`) and nondimensional (`gamma`, `v`) parameters.
//! * [`stance`]: the tangential motion of the body about its foot during one stance, in closed form,
//!   with and without fluid drag (paper eqs. 6-7, docs/model.md section 4).
//! * [`map`]: the post-impact speed map (paper eq. 2), its multiplier (eq. 5), and per-step energy
//!   bookkeeping.
//! * [`engine`]: the planar stance-and-impact engine (docs/model.md sections 2-3) that every simulator in
//!   the workspace (learning environment, robot rig, synthetic kinematics) runs on.
//! * [`metrics`]: gait metrics computed from sampled motion, shared with the kinematics pipeline.
//! * [`names`]: one spelling per enum value for serde, `Display`, `FromStr` and the CLI.
//!
//! All closed forms are written once, generically over a [`Scalar`] (plain `f64` or a dual number of
//! the `num-dual` crate), so exact derivatives for multipliers and continuation come from the same
//! code that computes the values.
//!
//! ```
//! use benthic_model::map::StepMap;
//! // The zero-cost gait of Fig. 3 (alpha0 = 2.25, gamma = 0) is v = 2 alpha0 - pi.
//! let map = StepMap::ideal(2.25, 0.0).unwrap();
//! let v = 2.0 * 2.25 - std::f64::consts::PI;
//! assert!((map.next(v) - v).abs() < 1e-15);
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod drag;
pub mod engine;
pub mod error;
pub mod map;
pub mod metrics;
pub mod names;
pub mod params;
pub mod stance;
pub mod vec2;

pub use error::{show, show_significant, ModelError};
pub use names::ParseNameError;

/// A real number the closed forms can be evaluated on: `f64`, or a dual number for exact derivatives.
pub trait Scalar: num_dual::DualNum<Primitive = f64> + Copy {}
impl<T: num_dual::DualNum<Primitive = f64> + Copy> Scalar for T {}

/// Checks that `value` is finite, naming it otherwise.
pub fn require_finite(name: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::invalid(name, value, "a finite number"))
    }
}

/// Checks that `value` is finite and at least `min`.
pub fn require_at_least(name: &'static str, value: f64, min: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value >= min {
        Ok(value)
    } else {
        Err(ModelError::invalid(
            name,
            value,
            &format!("a finite number >= {min}"),
        ))
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(name: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::invalid(name, value, "a finite number > 0"))
    }
}
