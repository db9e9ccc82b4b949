//! Physical and nondimensional parameters (paper eqs. 2-3, docs/model.md section 1).
//!
//! Time is measured in stances: one stance lasts `1/omega` (`omega` in Hz, switches per second), so
//! the nondimensional time is `tau = omega t`, speeds are in units of `omega L` and torques in units
//! of `m omega^2 L^2`.

use crate::{require_positive, ModelError};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The walker in physical (SI) units.
///
/// ```
/// use benthic_model::params::PhysicalParams;
/// // The robot of Fig. 6: 0.35 kg, 8 cm legs, 1.3 Hz.
/// let robot = PhysicalParams::new(0.35, 1e-4, 0.08, 1.3, 0.0001, 2.15).unwrap();
/// let nd = robot.nondimensional();
/// assert!((nd.gamma - 0.0001 / (1.3f64.powi(2) * 0.08f64.powi(2) * 0.35)).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PhysicalParams {
    /// Body mass `m` (kg).
    pub mass: f64,
    /// Moment of inertia `I` about the centre of mass (kg m^2).
    pub inertia: f64,
    /// Leg length `L` (m).
    pub leg_length: f64,
    /// Leg-switching frequency `omega` (Hz): one stance lasts `1/omega` s.
    pub frequency: f64,
    /// Leg torque `T` (N m), constant over a stance.
    pub torque: f64,
    /// Foot placement angle `alpha0` (rad), from the body's rear centreline.
    pub alpha0: f64,
}

impl PhysicalParams {
    /// Validated physical parameters: `m, I, L, omega > 0`, `T >= 0`, `alpha0` in `(0, pi)`.
    pub fn new(
        mass: f64,
        inertia: f64,
        leg_length: f64,
        frequency: f64,
        torque: f64,
        alpha0: f64,
    ) -> Result<Self, ModelError> {
        let p = PhysicalParams {
            mass,
            inertia,
            leg_length,
            frequency,
            torque,
            alpha0,
        };
        p.validate()?;
        Ok(p)
    }

    /// Checks every field, naming the first bad one.
    pub fn validate(&self) -> Result<(), ModelError> {
        require_positive("mass", self.mass)?;
        require_positive("inertia", self.inertia)?;
        require_positive("leg_length", self.leg_length)?;
        require_positive("frequency", self.frequency)?;
        crate::require_at_least("torque", self.torque, 0.0)?;
        validate_alpha0(self.alpha0)?;
        Ok(())
    }

    /// Speed unit `omega L` (m/s).
    pub fn speed_unit(&self) -> f64 {
        self.frequency * self.leg_length
    }

    /// Torque unit `m omega^2 L^2` (N m).
    pub fn torque_unit(&self) -> f64 {
        self.mass * (self.frequency * self.leg_length).powi(2)
    }

    /// The nondimensional parameters `gamma = T / (omega^2 L^2 m)`, `alpha0`, `I / (m L^2)`.
    pub fn nondimensional(&self) -> NondimParams {
        NondimParams {
            gamma: self.torque / self.torque_unit(),
            alpha0: self.alpha0,
            inertia_ratio: self.inertia / (self.mass * self.leg_length.powi(2)),
        }
    }

    /// Nondimensional speed `v = v_dim / (omega L)` of a speed in m/s.
    pub fn to_nondim_speed(&self, speed: f64) -> f64 {
        speed / self.speed_unit()
    }

    /// Physical speed (m/s) of a nondimensional speed.
    pub fn to_physical_speed(&self, v: f64) -> f64 {
        v * self.speed_unit()
    }

    /// The torque (N m) that gives the nondimensional torque `gamma` for this body and frequency.
    pub fn torque_for_gamma(&self, gamma: f64) -> f64 {
        gamma * self.torque_unit()
    }
}

/// The nondimensional parameters of the step map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NondimParams {
    /// Nondimensional torque `gamma = T / (omega^2 L^2 m)`.
    pub gamma: f64,
    /// Foot placement angle `alpha0` (rad).
    pub alpha0: f64,
    /// Nondimensional moment of inertia `I / (m L^2)`.
    pub inertia_ratio: f64,
}

impl NondimParams {
    /// Validated nondimensional parameters: `gamma` in `[0, GAMMA_MAX]`, `alpha0` in `(0, pi)`,
    /// `I/(mL^2) > 0`.
    pub fn new(gamma: f64, alpha0: f64, inertia_ratio: f64) -> Result<Self, ModelError> {
        validate_gamma(gamma)?;
        validate_alpha0(alpha0)?;
        require_positive("inertia_ratio", inertia_ratio)?;
        Ok(NondimParams {
            gamma,
            alpha0,
            inertia_ratio,
        })
    }

    /// Physical parameters for a body of mass `m`, leg length `L` and frequency `omega`:
    /// the inverse of [`PhysicalParams::nondimensional`].
    pub fn to_physical(
        &self,
        mass: f64,
        leg_length: f64,
        frequency: f64,
    ) -> Result<PhysicalParams, ModelError> {
        require_positive("mass", mass)?;
        require_positive("leg_length", leg_length)?;
        require_positive("frequency", frequency)?;
        PhysicalParams::new(
            mass,
            self.inertia_ratio * mass * leg_length * leg_length,
            leg_length,
            frequency,
            self.gamma * mass * (frequency * leg_length).powi(2),
            self.alpha0,
        )
    }
}

/// `alpha0` must lie in the open interval `(0, pi)`.
pub fn validate_alpha0(alpha0: f64) -> Result<f64, ModelError> {
    if alpha0.is_finite() && alpha0 > 0.0 && alpha0 < PI {
        Ok(alpha0)
    } else {
        Err(ModelError::invalid(
            "alpha0",
            alpha0,
            "a finite angle in (0, pi) rad",
        ))
    }
}

/// The largest nondimensional torque `gamma` accepted (docs/model.md section 1): past `gamma ~ 1.5`
/// the walking orbits are already chaotic, and at 100 a single stance sweeps about 16 turns.
///
/// Together with [`KAPPA_MAX`] it keeps every stance finite: the closed forms of [`crate::stance`]
/// grow like `sinh(sqrt(gamma kappa))`, which at `gamma = kappa = 100` is `sinh(100) ~ 1e43`, far
/// from the overflow of `f64` at `sinh(710)` (reached near `gamma kappa = 5e5`).
pub const GAMMA_MAX: f64 = 100.0;

/// The largest drag `kappa = rho Cd A L / (2 m)` accepted (docs/model.md section 4): far past the
/// critical `kappa_c ~ 0.21` where bistability ends. See [`GAMMA_MAX`] for why the pair stays finite.
pub const KAPPA_MAX: f64 = 100.0;

/// Checks that `value` is finite and in `[0, max]`. The wording keeps `>= 0` first, as the
/// unbounded checks had it.
fn require_bounded(name: &'static str, value: f64, max: f64) -> Result<f64, ModelError> {
    if value.is_finite() && (0.0..=max).contains(&value) {
        Ok(value)
    } else {
        Err(ModelError::invalid(
            name,
            value,
            &format!("a finite number >= 0 and at most {max}"),
        ))
    }
}

/// `gamma` must be finite and in `[0, GAMMA_MAX]` ([`GAMMA_MAX`]).
pub fn validate_gamma(gamma: f64) -> Result<f64, ModelError> {
    require_bounded("gamma", gamma, GAMMA_MAX)
}

/// The drag parameter `kappa = rho Cd A L / (2 m)` must be finite and in `[0, KAPPA_MAX]`
/// ([`KAPPA_MAX`]).
pub fn validate_kappa(kappa: f64) -> Result<f64, ModelError> {
    require_bounded("kappa", kappa, KAPPA_MAX)
}

/// A time within a stance, `tau` (fractions of the stance), must lie in `[0, 1]`: outside it the
/// closed forms are not the stance (and overflow far out).
pub fn validate_tau(tau: f64) -> Result<f64, ModelError> {
    if (0.0..=1.0).contains(&tau) {
        Ok(tau)
    } else {
        Err(ModelError::invalid(
            "tau",
            tau,
            "fractions of the stance in [0, 1]",
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tau_is_a_fraction_of_the_stance() {
        assert_eq!(validate_tau(0.0).unwrap(), 0.0);
        assert_eq!(validate_tau(1.0).unwrap(), 1.0);
        for t in [-1e-12, 1.0 + 1e-12, f64::NAN, f64::INFINITY] {
            assert!(validate_tau(t).is_err(), "{t}");
        }
    }

    #[test]
    fn round_trip_physical_nondimensional() {
        let p = PhysicalParams::new(0.35, 2e-4, 0.08, 1.3, 3e-4, 2.15).unwrap();
        let nd = p.nondimensional();
        let back = nd.to_physical(0.35, 0.08, 1.3).unwrap();
        assert!((back.torque - p.torque).abs() < 1e-18);
        assert!((back.inertia - p.inertia).abs() < 1e-18);
        assert!((p.to_nondim_speed(p.to_physical_speed(1.7)) - 1.7).abs() < 1e-15);
        assert!((p.torque_for_gamma(nd.gamma) - p.torque).abs() < 1e-18);
    }

    #[test]
    fn gamma_and_kappa_are_bounded() {
        // The ends of the range are accepted, exactly.
        assert_eq!(validate_gamma(0.0).unwrap(), 0.0);
        assert_eq!(validate_gamma(GAMMA_MAX).unwrap(), GAMMA_MAX);
        assert_eq!(validate_kappa(0.0).unwrap(), 0.0);
        assert_eq!(validate_kappa(KAPPA_MAX).unwrap(), KAPPA_MAX);
        // 1e7 once went through and came out as NaN; it is refused by name, with the range.
        assert_eq!(
            validate_gamma(1e7).unwrap_err().to_string(),
            "invalid gamma = 1e7: expected a finite number >= 0 and at most 100"
        );
        assert_eq!(
            validate_kappa(1e7).unwrap_err().to_string(),
            "invalid kappa = 1e7: expected a finite number >= 0 and at most 100"
        );
        // Just past each end, and the non-finite values.
        let just_above = |x: f64| f64::from_bits(x.to_bits() + 1);
        for bad in [
            -1e-300,
            just_above(100.0),
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
        ] {
            let e = validate_gamma(bad).unwrap_err().to_string();
            assert!(e.starts_with("invalid gamma = "), "{e}");
            let e = validate_kappa(bad).unwrap_err().to_string();
            assert!(e.starts_with("invalid kappa = "), "{e}");
        }
        // The nondimensional parameters use the same check.
        let e = NondimParams::new(1e7, 2.0, 1.0).unwrap_err();
        assert!(e.to_string().starts_with("invalid gamma = 1e7"), "{e}");
        assert!(NondimParams::new(GAMMA_MAX, 2.0, 1.0).is_ok());
    }

    #[test]
    fn validation_names_the_value() {
        let e = PhysicalParams::new(-1.0, 1.0, 1.0, 1.0, 0.0, 2.0).unwrap_err();
        assert_eq!(
            e.to_string(),
            "invalid mass = -1: expected a finite number > 0"
        );
        let e = NondimParams::new(0.1, 3.2, 1.0).unwrap_err();
        assert!(e.to_string().contains("alpha0 = 3.2"));
        assert!(NondimParams::new(f64::NAN, 2.0, 1.0).is_err());
        assert!(NondimParams::new(-0.1, 2.0, 1.0).is_err());
        assert!(PhysicalParams::new(1.0, 0.0, 1.0, 1.0, 0.0, 2.0).is_err());
        assert!(PhysicalParams::new(1.0, 1.0, 1.0, f64::INFINITY, 0.0, 2.0).is_err());
    }
}
