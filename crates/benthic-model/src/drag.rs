//! Fluid drag in physical units: the body's `rho, Cd, A, m, L` and the nondimensional drag
//! `kappa = rho Cd A L / (2 m)` of docs/model.md section 4 (paper eqs. 6-7, supplementary Fig. S2).
//!
//! The nondimensional stance equation is `dv/dtau = gamma - kappa v^2` ([`crate::stance`]); the leg
//! frequency cancels out of `kappa`, so one body has one `kappa per unit Cd` whatever its gait.
//!
//! ## The default body: a little skate (*Leucoraja erinacea*) with 1.15 cm legs
//!
//! The paper gives only the leg length (`L = 1.15 cm`, Methods) and says the reference area was
//! "estimated from specimen dimensions" without stating it. The defaults below are our estimate for
//! a juvenile skate whose pelvic-fin "leg" is 1.15 cm long (skates walk with their pelvic fins; an
//! adult little skate, 40-50 cm long, has a far longer fin, so the filmed animals are juveniles):
//!
//! * disc width about 6 cm and disc length about 5 cm, thickness about 1 cm at the centre (a
//!   flattened batoid is roughly ten times wider than thick);
//! * **frontal area** `A = 4.0e-4 m^2`: the cross-section facing the motion, a lens of width 6 cm
//!   and thickness 1 cm, `(2/3) w t = 4 cm^2`;
//! * **mass** `m = 12 g`: a lenticular disc of `6 x 5 x 1 cm` holds `(pi/4) w l t / 2 ~ 11.8 cm^3`,
//!   plus a slender tail; tissue density about 1.05 g/cm^3 (close to neutral buoyancy);
//! * **seawater** `rho = 1025 kg/m^3`.
//!
//! With these, `rho A L / (2 m) = 0.196` per unit `Cd`. Added mass (which would raise the
//! effective `m` during acceleration) is ignored, as in the paper's eq. 6. The estimate is good to
//! a factor of about two; the model-level result is the critical `kappa`, which
//! [`DragBody::cd_for_kappa`] converts for any body the user gives.

use crate::{require_at_least, require_positive, ModelError};
use serde::{Deserialize, Serialize};

/// A body moving through a fluid, in SI units.
///
/// ```
/// use benthic_model::drag::DragBody;
/// let skate = DragBody::little_skate();
/// let kappa = skate.kappa();
/// assert!((kappa - 1025.0 * 0.5 * 4.0e-4 * 0.0115 / (2.0 * 0.012)).abs() < 1e-15);
/// // The conversion round-trips.
/// assert!((skate.cd_for_kappa(kappa) - skate.drag_coefficient).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DragBody {
    /// Fluid density `rho` (kg/m^3).
    pub fluid_density: f64,
    /// Drag coefficient `Cd` (dimensionless), referred to `frontal_area`.
    pub drag_coefficient: f64,
    /// Reference (frontal) area `A` (m^2).
    pub frontal_area: f64,
    /// Body mass `m` (kg).
    pub mass: f64,
    /// Leg length `L` (m).
    pub leg_length: f64,
}

/// Seawater density (kg/m^3).
pub const SEAWATER_DENSITY: f64 = 1025.0;
/// The little skate's leg length, paper Methods (m).
pub const SKATE_LEG_LENGTH: f64 = 0.0115;
/// Estimated frontal area of a juvenile little skate with 1.15 cm legs (m^2); see the module docs.
pub const SKATE_FRONTAL_AREA: f64 = 4.0e-4;
/// Estimated mass of a juvenile little skate with 1.15 cm legs (kg); see the module docs.
pub const SKATE_MASS: f64 = 0.012;
/// A sphere's drag coefficient at `Re ~ 10^3`, the paper's "conservative" case.
pub const SPHERE_CD: f64 = 0.5;

impl DragBody {
    /// A validated body: `rho, A, m, L > 0`, `Cd >= 0`.
    pub fn new(
        fluid_density: f64,
        drag_coefficient: f64,
        frontal_area: f64,
        mass: f64,
        leg_length: f64,
    ) -> Result<Self, ModelError> {
        require_positive("rho", fluid_density)?;
        require_at_least("cd", drag_coefficient, 0.0)?;
        require_positive("area", frontal_area)?;
        require_positive("mass", mass)?;
        require_positive("leg_length", leg_length)?;
        Ok(DragBody {
            fluid_density,
            drag_coefficient,
            frontal_area,
            mass,
            leg_length,
        })
    }

    /// The default skate-sized body of the module docs, with the sphere's `Cd = 0.5`.
    pub fn little_skate() -> Self {
        DragBody {
            fluid_density: SEAWATER_DENSITY,
            drag_coefficient: SPHERE_CD,
            frontal_area: SKATE_FRONTAL_AREA,
            mass: SKATE_MASS,
            leg_length: SKATE_LEG_LENGTH,
        }
    }

    /// The same body with another drag coefficient.
    pub fn with_cd(mut self, cd: f64) -> Self {
        self.drag_coefficient = cd;
        self
    }

    /// `rho A L / (2 m)`: the nondimensional drag per unit drag coefficient.
    pub fn kappa_per_cd(&self) -> f64 {
        self.fluid_density * self.frontal_area * self.leg_length / (2.0 * self.mass)
    }

    /// `kappa = rho Cd A L / (2 m)` (docs/model.md section 4).
    pub fn kappa(&self) -> f64 {
        self.drag_coefficient * self.kappa_per_cd()
    }

    /// The drag coefficient that gives `kappa` for this body (its own `Cd` is ignored).
    pub fn cd_for_kappa(&self, kappa: f64) -> f64 {
        kappa / self.kappa_per_cd()
    }

    /// The drag force `rho Cd A v^2 / 2` (N) at a speed `v` (m/s).
    pub fn force(&self, speed: f64) -> f64 {
        0.5 * self.fluid_density * self.drag_coefficient * self.frontal_area * speed * speed
    }
}

impl Default for DragBody {
    fn default() -> Self {
        DragBody::little_skate()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nondimensional_drag_matches_the_force() {
        // dv/dt = -F/m with v = V omega L, t = tau/omega gives dV/dtau = -kappa V^2.
        let b = DragBody::new(1000.0, 0.8, 2e-4, 0.02, 0.01).unwrap();
        let (omega, v_nd) = (1.3, 1.7);
        let v = v_nd * omega * b.leg_length;
        let accel_nd = b.force(v) / b.mass / (omega * omega * b.leg_length);
        assert!((accel_nd - b.kappa() * v_nd * v_nd).abs() < 1e-14);
        assert!(DragBody::new(1000.0, -0.1, 2e-4, 0.02, 0.01).is_err());
        assert!(DragBody::new(1000.0, 0.1, 0.0, 0.02, 0.01).is_err());
    }
}
