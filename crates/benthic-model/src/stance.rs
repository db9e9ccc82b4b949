//! One stance in closed form: the body's tangential speed about its foot and the angle the leg sweeps
//! (paper eqs. 6-7 with the `1/m` of docs/model.md section 4).
//!
//! In nondimensional form (`tau = omega t` in `[0, 1]`, speeds in `omega L`) the signed tangential
//! speed `w` obeys `dw/dtau = gamma - kappa w |w|` with `kappa = rho Cd A L / (2 m)`: the torque
//! pushes the body forward round the foot, drag opposes the motion. The ideal walker is `kappa = 0`
//! of the same expressions, not a separate code path.
//!
//! While `w >= 0` the solution is `w = v_t tanh(k tau + atanh(w0 / v_t))` below the terminal speed
//! `v_t = sqrt(gamma / kappa)`, `w = v_t` at it and `v_t coth(...)` above it, with `k = sqrt(gamma kappa)`.
//! All three, and the torque-free case `w0 / (1 + kappa w0 tau)`, are the single expression
//!
//! `w(tau) = (w0 + gamma tau T(y)) / (1 + w0 kappa tau T(y))`,  `T(y) = tanh(sqrt y)/sqrt y`, `y = gamma kappa tau^2`,
//!
//! and the swept angle (the integral of `w`, the log-cosh / log-sinh forms) is
//!
//! `s(tau) = ln(1 + kappa B) / kappa`,  `B = w0 tau S(y) + gamma tau^2 S(y/4)^2 / 2`,  `S(y) = sinh(sqrt y)/sqrt y`.
//!
//! Written with `T`, `S` and `ln(1+z)/z` as power series near zero, these are smooth in `gamma` and
//! `kappa` down to zero, so `kappa -> 0` reaches the ideal map continuously and dual numbers give
//! exact derivatives there. A body moving backwards (`w < 0`, possible only under
//! [`crate::map::ImpactRule::Signed`]) decelerates by `gamma + kappa w^2` until it stops, then
//! accelerates forward; the same expressions with `gamma -> -gamma` (`tanh -> tan`) describe that phase.

use crate::Scalar;
use serde::{Deserialize, Serialize};

crate::named_enum! {
    /// How the angle swept by the leg over a stance is computed when there is drag (docs/model.md section 4).
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
    #[serde(rename_all = "kebab-case")]
    pub enum SweepModel: "sweep model" {
        /// The swept angle is the integral of the tangential speed over the stance (log-cosh form):
        /// geometry and speed agree.
        #[default]
        Consistent = "consistent",
        /// The paper's variant: drag changes only the speed gain `Delta v`; the angle stays
        /// `s = w0 + gamma/2` as without drag.
        VelocityOnly = "velocity-only",
    }
}

/// The state of the stance at a time `tau`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StanceMotion<S> {
    /// Signed tangential speed `w(tau)` (positive: forward round the foot).
    pub speed: S,
    /// Angle swept since touchdown, `int_0^tau w` (rad; positive: forward).
    pub angle: S,
}

/// Series cut-off: below `|y| = 1e-3` the five-term series are exact to rounding.
const SERIES_LIMIT: f64 = 1e-3;

/// `tanh(sqrt y)/sqrt y` for `y >= 0`, `tan(sqrt(-y))/sqrt(-y)` for `y < 0`.
fn tanh_ratio<S: Scalar>(y: S) -> S {
    let yr = y.re();
    if yr.abs() < SERIES_LIMIT {
        // 1 - y/3 + 2y^2/15 - 17y^3/315 + 62y^4/2835
        let one = S::from(1.0);
        one + y
            * (S::from(-1.0 / 3.0)
                + y * (S::from(2.0 / 15.0) + y * (S::from(-17.0 / 315.0) + y * (62.0 / 2835.0))))
    } else if yr > 0.0 {
        let x = y.sqrt();
        x.tanh() / x
    } else {
        let x = (-y).sqrt();
        x.tan() / x
    }
}

/// `sinh(sqrt y)/sqrt y` for `y >= 0`, `sin(sqrt(-y))/sqrt(-y)` for `y < 0`.
fn sinh_ratio<S: Scalar>(y: S) -> S {
    let yr = y.re();
    if yr.abs() < SERIES_LIMIT {
        let one = S::from(1.0);
        one + y
            * (S::from(1.0 / 6.0)
                + y * (S::from(1.0 / 120.0) + y * (S::from(1.0 / 5040.0) + y * (1.0 / 362880.0))))
    } else if yr > 0.0 {
        let x = y.sqrt();
        x.sinh() / x
    } else {
        let x = (-y).sqrt();
        x.sin() / x
    }
}

/// `ln(1 + z) / z`, smooth through `z = 0`.
fn log1p_ratio<S: Scalar>(z: S) -> S {
    if z.re().abs() < SERIES_LIMIT {
        let one = S::from(1.0);
        one + z * (S::from(-0.5) + z * (S::from(1.0 / 3.0) + z * (S::from(-0.25) + z * 0.2)))
    } else {
        z.ln_1p() / z
    }
}

/// `atan(sqrt w)/sqrt w` for `w >= 0`.
fn atan_ratio<S: Scalar>(w: S) -> S {
    if w.re().abs() < SERIES_LIMIT {
        let one = S::from(1.0);
        one + w * (S::from(-1.0 / 3.0) + w * (S::from(0.2) + w * (S::from(-1.0 / 7.0) + w / 9.0)))
    } else {
        let x = w.sqrt();
        x.atan() / x
    }
}

/// `du/dtau = accel - kappa u^2` from `u0 >= 0`, valid while `u >= 0` (always for `accel >= 0`).
fn forward_phase<S: Scalar>(u0: S, accel: S, kappa: S, tau: S) -> StanceMotion<S> {
    let y = accel * kappa * tau * tau;
    let t = tanh_ratio(y);
    let speed = (u0 + accel * tau * t) / (S::from(1.0) + u0 * kappa * tau * t);
    let s_half = sinh_ratio(y * 0.25);
    let b = u0 * tau * sinh_ratio(y) + accel * tau * tau * s_half * s_half * 0.5;
    let angle = b * log1p_ratio(kappa * b);
    StanceMotion { speed, angle }
}

/// Time for `du/dtau = -decel - kappa u^2` to bring `u0 > 0` to rest (`decel > 0`):
/// `u0 / decel * atan(sqrt w) / sqrt w` with `w = u0^2 kappa / decel`. Where `w` or `u0 / decel`
/// overflows (a vanishing torque, `decel` near 1e-300 or subnormal, under drag) it is evaluated as
/// `atan(u0 sqrt(kappa) / sqrt(decel)) / (sqrt(kappa) sqrt(decel))`: the long finite time it is,
/// not `inf * 0` (which once made such a stance stop at once and push the body forward). Elsewhere
/// the first form, so every other number keeps its bits.
fn time_to_stop<S: Scalar>(u0: S, decel: S, kappa: S) -> S {
    // No drag: `u0 / decel` (dual numbers divide through the reciprocal, so `0 / decel` would be
    // NaN for a subnormal `decel`).
    if kappa.re() == 0.0 {
        return u0 / decel;
    }
    let w = u0 * u0 * kappa / decel;
    let ratio = u0 / decel;
    if w.re().is_finite() && ratio.re().is_finite() {
        ratio * atan_ratio(w)
    } else {
        let (rk, rd) = (kappa.sqrt(), decel.sqrt());
        (u0 * rk / rd).atan() / (rk * rd)
    }
}

/// The stance from tangential speed `w0` under torque `gamma` and drag `kappa`, at time `tau`
/// (in stances). Consistent sweep: the angle is the integral of the speed.
///
/// ```
/// use benthic_model::stance::motion;
/// // Ideal walker: w = w0 + gamma tau, s = w0 tau + gamma tau^2 / 2.
/// let m = motion(0.5f64, 0.2, 0.0, 1.0);
/// assert!((m.speed - 0.7).abs() < 1e-15 && (m.angle - 0.6).abs() < 1e-15);
/// ```
pub fn motion<S: Scalar>(w0: S, gamma: S, kappa: S, tau: S) -> StanceMotion<S> {
    if w0.re() >= 0.0 {
        return forward_phase(w0, gamma, kappa, tau);
    }
    // Moving backwards: |w| decays under torque and drag, then the body is pushed forward.
    let back0 = -w0;
    if gamma.re() <= 0.0 {
        let m = forward_phase(back0, -gamma, kappa, tau);
        return StanceMotion {
            speed: -m.speed,
            angle: -m.angle,
        };
    }
    let stop = time_to_stop(back0, gamma, kappa);
    if stop.re() >= tau.re() {
        let m = forward_phase(back0, -gamma, kappa, tau);
        StanceMotion {
            speed: -m.speed,
            angle: -m.angle,
        }
    } else {
        let braking = forward_phase(back0, -gamma, kappa, stop);
        let pushing = forward_phase(S::from(0.0), gamma, kappa, tau - stop);
        StanceMotion {
            speed: pushing.speed,
            angle: pushing.angle - braking.angle,
        }
    }
}

/// The state at the end of a stance (`tau = 1`) with the chosen [`SweepModel`].
pub fn end_of_stance<S: Scalar>(w0: S, gamma: S, kappa: S, sweep: SweepModel) -> StanceMotion<S> {
    let m = motion(w0, gamma, kappa, S::from(1.0));
    match sweep {
        SweepModel::Consistent => m,
        SweepModel::VelocityOnly => StanceMotion {
            speed: m.speed,
            angle: w0 + gamma * 0.5,
        },
    }
}

/// The state at time `tau` with the chosen [`SweepModel`]; the velocity-only variant sweeps at the
/// ideal rate `w0 + gamma tau`.
pub fn motion_with_sweep<S: Scalar>(
    w0: S,
    gamma: S,
    kappa: S,
    tau: S,
    sweep: SweepModel,
) -> StanceMotion<S> {
    let m = motion(w0, gamma, kappa, tau);
    match sweep {
        SweepModel::Consistent => m,
        SweepModel::VelocityOnly => StanceMotion {
            speed: m.speed,
            angle: w0 * tau + gamma * tau * tau * 0.5,
        },
    }
}

/// Terminal speed `sqrt(gamma / kappa)` (infinite without drag).
pub fn terminal_speed(gamma: f64, kappa: f64) -> f64 {
    if kappa == 0.0 {
        f64::INFINITY
    } else {
        let v = (gamma / kappa).sqrt();
        // A subnormal kappa overflowed the ratio to infinity; the roots apart stay finite.
        if v.is_finite() {
            v
        } else {
            gamma.sqrt() / kappa.sqrt()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn terminal_speed_of_a_subnormal_drag_is_finite() {
        // gamma / kappa overflowed to infinity; sqrt(0.1 / 5e-324) is about 1.4e161.
        let v = terminal_speed(0.1, 5e-324);
        assert!(v.is_finite(), "{v}");
        assert!((v / (0.1f64.sqrt() / 5e-324f64.sqrt()) - 1.0).abs() < 1e-15);
        assert_eq!(terminal_speed(0.3, 0.2), (0.3f64 / 0.2).sqrt());
        assert_eq!(terminal_speed(0.3, 0.0), f64::INFINITY);
    }

    /// Classical RK4 on `dw/dtau = gamma - kappa w|w|`, `ds/dtau = w`.
    fn rk4(w0: f64, gamma: f64, kappa: f64, tau: f64, n: usize) -> (f64, f64) {
        let f = |w: f64| gamma - kappa * w * w.abs();
        let h = tau / n as f64;
        let (mut w, mut s) = (w0, 0.0);
        for _ in 0..n {
            let k1 = f(w);
            let k2 = f(w + 0.5 * h * k1);
            let k3 = f(w + 0.5 * h * k2);
            let k4 = f(w + h * k3);
            let (l1, l2, l3, l4) = (w, w + 0.5 * h * k1, w + 0.5 * h * k2, w + h * k3);
            w += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            s += h / 6.0 * (l1 + 2.0 * l2 + 2.0 * l3 + l4);
        }
        (w, s)
    }

    fn check(w0: f64, gamma: f64, kappa: f64) {
        let m = motion(w0, gamma, kappa, 1.0);
        // The backward case has a kink in the right-hand side at w = 0: integrate it finer.
        let (w, s) = rk4(w0, gamma, kappa, 1.0, 200_000);
        assert!(
            (m.speed - w).abs() < 1e-9 && (m.angle - s).abs() < 1e-9,
            "w0={w0} gamma={gamma} kappa={kappa}: closed ({}, {}) vs ode ({w}, {s})",
            m.speed,
            m.angle
        );
    }

    #[test]
    fn below_at_and_above_terminal_speed() {
        for &(gamma, kappa) in &[(0.3, 0.5), (1.0, 2.0), (0.05, 0.8), (0.7, 3e-4)] {
            let vt = terminal_speed(gamma, kappa);
            for &w0 in &[0.0, 0.3 * vt, vt, 1.7 * vt, 4.0 * vt] {
                check(w0, gamma, kappa);
            }
        }
        // Exactly at the terminal speed the speed stays put.
        let m = motion(2.0f64, 0.4, 0.1, 1.0);
        assert!((m.speed - 2.0).abs() < 1e-14 && (m.angle - 2.0).abs() < 1e-14);
    }

    #[test]
    fn no_torque_and_no_drag() {
        for &w0 in &[0.0, 0.4, 2.5] {
            check(w0, 0.0, 0.6);
            let m = motion(w0, 0.0, 0.6, 1.0);
            assert!((m.speed - w0 / (1.0 + 0.6 * w0)).abs() < 1e-15);
            assert!((m.angle - (0.6f64 * w0).ln_1p() / 0.6).abs() < 1e-15);
            let ideal = motion(w0, 0.3, 0.0, 1.0);
            assert_eq!(ideal.speed, w0 + 0.3);
            assert!((ideal.angle - (w0 + 0.15)).abs() < 1e-15);
        }
    }

    #[test]
    fn backward_motion_brakes_then_pushes() {
        for &(w0, gamma, kappa) in &[
            (-0.5, 0.3, 0.4),
            (-0.1, 0.8, 0.2),
            (-2.0, 0.2, 1.0),
            (-0.7, 0.0, 0.5),
            (-0.4, 1.0, 0.0),
            (-3.0, 0.5, 0.0),
        ] {
            check(w0, gamma, kappa);
        }
    }

    #[test]
    fn continuous_as_drag_vanishes() {
        for &w0 in &[0.0f64, 0.8, 3.0] {
            let ideal = motion(w0, 0.4, 0.0, 1.0);
            for &k in &[1e-6, 1e-9, 1e-12] {
                let m = motion(w0, 0.4, k, 1.0);
                // First-order in kappa: the change is bounded by kappa times a modest constant.
                assert!((m.speed - ideal.speed).abs() < 20.0 * k);
                assert!((m.angle - ideal.angle).abs() < 20.0 * k);
            }
        }
    }

    #[test]
    fn continuous_across_series_cut_off() {
        // y = gamma kappa crosses the series limit between these two kappas.
        let below = motion(1.0f64, 0.5, 1.999_999e-3, 1.0);
        let above = motion(1.0f64, 0.5, 2.000_001e-3, 1.0);
        assert!((below.speed - above.speed).abs() < 1e-8);
        assert!((below.angle - above.angle).abs() < 1e-8);
    }

    #[test]
    fn sweep_model_names() {
        crate::assert_names_round_trip!(SweepModel, "sweep model");
        assert_eq!(SweepModel::VelocityOnly.to_string(), "velocity-only");
    }

    #[test]
    fn derivatives_match_finite_differences() {
        use num_dual::Dual64;
        for &(w0, gamma, kappa) in &[(0.6, 0.3, 0.5), (0.6, 0.3, 0.0), (-0.3, 0.5, 0.4)] {
            let d = motion(
                Dual64::from(w0).derivative(),
                Dual64::from(gamma),
                Dual64::from(kappa),
                Dual64::from(1.0),
            );
            let h = 1e-6;
            let p = motion(w0 + h, gamma, kappa, 1.0);
            let m = motion(w0 - h, gamma, kappa, 1.0);
            assert!((d.speed.eps - (p.speed - m.speed) / (2.0 * h)).abs() < 1e-7);
            assert!((d.angle.eps - (p.angle - m.angle) / (2.0 * h)).abs() < 1e-7);
        }
    }
}
