//! Periodic orbits of the step map as zeros of a system, the continuation parameters, and the
//! [`ContinuableMap`] trait through which continuation sees any one-parameter family of maps.
//!
//! A period-`k` orbit `(v_1, ..., v_k)` solves `P(v_j) - v_{j+1} = 0` (indices mod `k`); `k = 1`
//! is a fixed point (eq. 4). Its multiplier is the product of the map's multipliers along it
//! (eq. 5 for the `k`-th iterate), so a fold has product 1 and a period doubling product -1.

use benthic_model::map::{impact_angle_generic, step_map_generic, StepMap};
use benthic_model::Scalar;
use num_dual::Dual64;
use serde::{Deserialize, Serialize};

/// A one-parameter family of one-dimensional maps `x -> f(x; p)` that the continuation of
/// [`crate::continuation`] can follow: fixed points, period-`k` orbits, folds, period doublings
/// and the branches born at them.
///
/// The one required method evaluates the map on any [`Scalar`]: plain `f64` for values, dual
/// numbers for exact derivatives in `x` and `p` (the provided [`d_state`](Self::d_state) and
/// [`d_param`](Self::d_param)), so a map is written once and continuation never differentiates
/// numerically. For the step map this is [`StepMapFamily`] (eq. 2, multiplier eq. 5).
///
/// The logistic map `x -> r x (1 - x)`, continued from its stable fixed point at `r = 2.5`, loses
/// stability in a period doubling at `r = 3`:
///
/// ```
/// use benthic_analysis::continuation::{fixed_point_branch, ContinuationSettings, SpecialKind};
/// use benthic_analysis::orbit::ContinuableMap;
/// use benthic_model::Scalar;
///
/// struct Logistic;
/// impl ContinuableMap for Logistic {
///     fn eval<S: Scalar>(&self, x: S, r: S) -> S {
///         r * x * (S::from(1.0) - x)
///     }
/// }
///
/// assert_eq!(Logistic.d_state(0.5, 3.0), 0.0); // r (1 - 2x)
/// assert_eq!(Logistic.d_param(0.5, 3.0), 0.25); // x (1 - x)
/// let settings = ContinuationSettings {
///     p_min: 2.5,
///     p_max: 3.2,
///     v_min: 0.0,
///     v_max: 1.0,
///     ..Default::default()
/// };
/// let branch = fixed_point_branch(&Logistic, 0.6, 2.5, &settings);
/// let pd = branch
///     .special_points
///     .iter()
///     .find(|s| s.kind == SpecialKind::PeriodDoubling)
///     .unwrap();
/// assert!((pd.param - 3.0).abs() < 1e-10);
/// assert!((pd.v - 2.0 / 3.0).abs() < 1e-8); // x* = 1 - 1/r
/// ```
pub trait ContinuableMap {
    /// `f(x; p)` on plain numbers or dual numbers (seed `x` or `p` to get that derivative).
    fn eval<S: Scalar>(&self, x: S, p: S) -> S;

    /// `f(x; p)`.
    fn value(&self, x: f64, p: f64) -> f64 {
        self.eval(x, p)
    }

    /// `df/dx`, exact: a fixed point's multiplier (eq. 5 for the step map).
    fn d_state(&self, x: f64, p: f64) -> f64 {
        self.eval(Dual64::from(x).derivative(), Dual64::from(p)).eps
    }

    /// `df/dp`, exact: the last column of the continuation's Jacobian.
    fn d_param(&self, x: f64, p: f64) -> f64 {
        self.eval(Dual64::from(x), Dual64::from(p).derivative()).eps
    }

    /// A test function whose sign changes where the map is not smooth at `x` (a kink), or `None`
    /// for a smooth map. Continuation refines its zeros as [`crate::continuation::SpecialKind::Kink`].
    fn kink_test(&self, x: f64, p: f64) -> Option<f64> {
        let _ = (x, p);
        None
    }
}

impl<M: ContinuableMap + ?Sized> ContinuableMap for &M {
    fn eval<S: Scalar>(&self, x: S, p: S) -> S {
        (**self).eval(x, p)
    }
    fn value(&self, x: f64, p: f64) -> f64 {
        (**self).value(x, p)
    }
    fn d_state(&self, x: f64, p: f64) -> f64 {
        (**self).d_state(x, p)
    }
    fn d_param(&self, x: f64, p: f64) -> f64 {
        (**self).d_param(x, p)
    }
    fn kink_test(&self, x: f64, p: f64) -> Option<f64> {
        (**self).kink_test(x, p)
    }
}

/// The step map of eq. (2) (with drag, if `map.kappa > 0`) as a family in one of its parameters:
/// `x` is the post-impact speed `v`, `p` the value of `parameter` (the map's own value of it is
/// ignored). Kinks are where `cos d = 0` (docs/model.md section 1: `|cos d|` is not smooth there).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepMapFamily {
    /// The map at the other parameters.
    pub map: StepMap,
    /// The parameter `p` stands for.
    pub parameter: Parameter,
}

impl StepMapFamily {
    /// `(gamma, alpha0, kappa)` with `parameter` replaced by `p`.
    fn params<S: Scalar>(&self, p: S) -> [S; 3] {
        let m = &self.map;
        let mut q = [S::from(m.gamma), S::from(m.alpha0), S::from(m.kappa)];
        let i = match self.parameter {
            Parameter::Gamma => 0,
            Parameter::Alpha0 => 1,
            Parameter::Kappa => 2,
        };
        q[i] = p;
        q
    }
}

impl ContinuableMap for StepMapFamily {
    fn eval<S: Scalar>(&self, x: S, p: S) -> S {
        let [gamma, alpha0, kappa] = self.params(p);
        step_map_generic(x, gamma, alpha0, kappa, self.map.sweep, self.map.impact)
    }

    fn kink_test(&self, x: f64, p: f64) -> Option<f64> {
        let [gamma, alpha0, kappa] = self.params(p);
        Some(impact_angle_generic(x, gamma, alpha0, kappa, self.map.sweep).cos())
    }
}

benthic_model::named_enum! {
    /// The parameter a branch is continued in.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
    #[serde(rename_all = "lowercase")]
    pub enum Parameter: "parameter" {
        /// Nondimensional torque `gamma`.
        Gamma = "gamma",
        /// Foot placement angle `alpha0`.
        Alpha0 = "alpha0",
        /// Nondimensional drag `kappa`.
        Kappa = "kappa",
    }
}

impl Parameter {
    /// The parameter's value in `map`.
    pub fn get(self, map: &StepMap) -> f64 {
        match self {
            Parameter::Gamma => map.gamma,
            Parameter::Alpha0 => map.alpha0,
            Parameter::Kappa => map.kappa,
        }
    }

    /// `map` with the parameter set to `value`.
    pub fn set(self, map: &StepMap, value: f64) -> StepMap {
        match self {
            Parameter::Gamma => map.with_gamma(value),
            Parameter::Alpha0 => map.with_alpha0(value),
            Parameter::Kappa => map.with_kappa(value),
        }
    }

    /// `dP/dparameter` at `v`.
    pub fn map_derivative(self, map: &StepMap, v: f64) -> f64 {
        let p = map.partials(v);
        match self {
            Parameter::Gamma => p.d_gamma,
            Parameter::Alpha0 => p.d_alpha0,
            Parameter::Kappa => p.d_kappa,
        }
    }
}

/// Residual `P(v_j) - v_{j+1}` of a period-`k` orbit.
pub fn cycle_residual(map: &StepMap, orbit: &[f64]) -> Vec<f64> {
    let k = orbit.len();
    (0..k)
        .map(|j| map.next(orbit[j]) - orbit[(j + 1) % k])
        .collect()
}

/// Multiplier of a period-`k` orbit: the product of `P'(v_j)`.
pub fn cycle_multiplier(map: &StepMap, orbit: &[f64]) -> f64 {
    orbit.iter().map(|&v| map.multiplier(v)).product()
}

/// The smallest period of a sequence that repeats with period `orbit.len()` (to `tol`).
pub fn minimal_period(orbit: &[f64], tol: f64) -> usize {
    let k = orbit.len();
    (1..=k)
        .find(|&p| {
            k.is_multiple_of(p) && (0..k).all(|j| (orbit[j] - orbit[(j + p) % k]).abs() <= tol)
        })
        .unwrap_or(k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_map_family_matches_the_map() {
        let map = StepMap::new(
            2.25,
            0.3,
            0.1,
            benthic_model::stance::SweepModel::Consistent,
            benthic_model::map::ImpactRule::Magnitude,
        )
        .unwrap();
        for &parameter in Parameter::ALL {
            let fam = StepMapFamily { map, parameter };
            let p = parameter.get(&map);
            for &v in &[0.2, 0.9, 1.7, 2.6] {
                // Bit for bit: the continuation sees the same numbers as the map's own methods.
                assert_eq!(fam.value(v, p), map.next(v));
                assert_eq!(fam.d_state(v, p), map.multiplier(v));
                assert_eq!(fam.d_param(v, p), parameter.map_derivative(&map, v));
                assert_eq!(fam.kink_test(v, p), Some(map.impact_angle(v).cos()));
                let moved = parameter.set(&map, p + 0.01);
                assert_eq!(fam.value(v, p + 0.01), moved.next(v));
            }
        }
    }
}
