//! The post-impact speed map (paper eqs. 1-5, docs/model.md section 1).
//!
//! `v_i = |cos d_i| w(v_{i-1})`, `d_i = 2 alpha0 - s(v_{i-1}) - pi`, where `w` and `s` are the speed
//! at the end of the stance and the angle the leg swept ([`crate::stance`]); without drag
//! `w = v + gamma`, `s = v + gamma/2`, which is eq. (2).

use crate::params::{validate_alpha0, validate_gamma, validate_kappa};
use crate::stance::{end_of_stance, SweepModel};
use crate::{ModelError, Scalar};
use num_dual::Dual64;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

crate::named_enum! {
    /// How the impact at touchdown acts on the speed.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
    #[serde(rename_all = "kebab-case")]
    pub enum ImpactRule: "impact rule" {
        /// The paper's eq. (1): the speed is a magnitude and the impact multiplies it by `|cos d|`.
        #[default]
        Magnitude = "magnitude",
        /// The planar engine's rule: the post-impact velocity along the new leg's drive direction is
        /// `cos d` times the old speed, negative when the impact throws the body backwards (`cos d < 0`).
        /// Equal to [`ImpactRule::Magnitude`] wherever `cos d >= 0`.
        Signed = "signed",
    }
}

/// The step map `v_{i-1} -> v_i` for fixed controls.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepMap {
    /// Foot placement angle (rad).
    pub alpha0: f64,
    /// Nondimensional torque.
    pub gamma: f64,
    /// Nondimensional drag `kappa = rho Cd A L / (2 m)`; 0 for the ideal walker.
    pub kappa: f64,
    /// Swept-angle model under drag.
    pub sweep: SweepModel,
    /// Impact rule.
    pub impact: ImpactRule,
}

/// Derivatives of the map at a speed (for multipliers and continuation).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MapPartials {
    /// The map's value `P(v)`.
    pub value: f64,
    /// `dP/dv`: the multiplier of eq. (5).
    pub d_speed: f64,
    /// `dP/dgamma`.
    pub d_gamma: f64,
    /// `dP/dalpha0`.
    pub d_alpha0: f64,
    /// `dP/dkappa`.
    pub d_kappa: f64,
}

/// Evaluates the map generically (values or dual numbers), eqs. (1)-(2) and their drag form.
pub fn step_map_generic<S: Scalar>(
    v: S,
    gamma: S,
    alpha0: S,
    kappa: S,
    sweep: SweepModel,
    impact: ImpactRule,
) -> S {
    let end = end_of_stance(v, gamma, kappa, sweep);
    let d = alpha0 * 2.0 - end.angle - PI;
    let c = d.cos();
    match impact {
        ImpactRule::Magnitude if c.re() < 0.0 => -c * end.speed,
        _ => c * end.speed,
    }
}

/// The leg-angle difference `d = 2 alpha0 - s - pi` at the impact that ends a stance begun at `v`.
pub fn impact_angle_generic<S: Scalar>(
    v: S,
    gamma: S,
    alpha0: S,
    kappa: S,
    sweep: SweepModel,
) -> S {
    alpha0 * 2.0 - end_of_stance(v, gamma, kappa, sweep).angle - PI
}

impl StepMap {
    /// The ideal (drag-free) map of eq. (2) with validated parameters.
    ///
    /// ```
    /// use benthic_model::map::StepMap;
    /// let map = StepMap::ideal(2.25, 0.1).unwrap();
    /// let v1 = map.next(0.0);
    /// let d = 2.0 * 2.25 - 0.05 - std::f64::consts::PI;
    /// assert!((v1 - d.cos().abs() * 0.1).abs() < 1e-15);
    /// ```
    pub fn ideal(alpha0: f64, gamma: f64) -> Result<Self, ModelError> {
        StepMap::new(
            alpha0,
            gamma,
            0.0,
            SweepModel::Consistent,
            ImpactRule::Magnitude,
        )
    }

    /// A map with drag `kappa` and the given variants, validated.
    pub fn new(
        alpha0: f64,
        gamma: f64,
        kappa: f64,
        sweep: SweepModel,
        impact: ImpactRule,
    ) -> Result<Self, ModelError> {
        validate_alpha0(alpha0)?;
        validate_gamma(gamma)?;
        validate_kappa(kappa)?;
        Ok(StepMap {
            alpha0,
            gamma,
            kappa,
            sweep,
            impact,
        })
    }

    /// The same map at another torque.
    pub fn with_gamma(mut self, gamma: f64) -> Self {
        self.gamma = gamma;
        self
    }

    /// The same map at another placement angle.
    pub fn with_alpha0(mut self, alpha0: f64) -> Self {
        self.alpha0 = alpha0;
        self
    }

    /// The same map with another drag.
    pub fn with_kappa(mut self, kappa: f64) -> Self {
        self.kappa = kappa;
        self
    }

    /// `P(v)`: the post-impact speed after one stance begun at post-impact speed `v`.
    #[inline]
    pub fn next(&self, v: f64) -> f64 {
        step_map_generic(
            v,
            self.gamma,
            self.alpha0,
            self.kappa,
            self.sweep,
            self.impact,
        )
    }

    /// The multiplier `dv_i / dv_{i-1}` of eq. (5), exact (dual numbers).
    pub fn multiplier(&self, v: f64) -> f64 {
        self.eval_dual(Dual64::from(v).derivative(), 0).eps
    }

    fn eval_dual(&self, v: Dual64, seed: usize) -> Dual64 {
        let mut p = [
            Dual64::from(self.gamma),
            Dual64::from(self.alpha0),
            Dual64::from(self.kappa),
        ];
        if seed > 0 {
            p[seed - 1] = p[seed - 1].derivative();
        }
        step_map_generic(v, p[0], p[1], p[2], self.sweep, self.impact)
    }

    /// The value and all first derivatives of the map at `v`.
    pub fn partials(&self, v: f64) -> MapPartials {
        let dv = self.eval_dual(Dual64::from(v).derivative(), 0);
        let vv = Dual64::from(v);
        MapPartials {
            value: dv.re,
            d_speed: dv.eps,
            d_gamma: self.eval_dual(vv, 1).eps,
            d_alpha0: self.eval_dual(vv, 2).eps,
            d_kappa: self.eval_dual(vv, 3).eps,
        }
    }

    /// The impact angle `d` at the end of a stance begun at `v` (eq. 2's `delta`).
    pub fn impact_angle(&self, v: f64) -> f64 {
        impact_angle_generic(v, self.gamma, self.alpha0, self.kappa, self.sweep)
    }

    /// Post-impact speeds `v_0, v_1, ..., v_steps` from `v_0`.
    pub fn iterate(&self, v0: f64, steps: usize) -> Vec<f64> {
        let mut out = Vec::with_capacity(steps + 1);
        let mut v = v0;
        out.push(v);
        for _ in 0..steps {
            v = self.next(v);
            out.push(v);
        }
        out
    }

    /// One step with its energy bookkeeping.
    pub fn step_record(&self, index: usize, v_start: f64) -> StepRecord {
        let end = end_of_stance(v_start, self.gamma, self.kappa, self.sweep);
        let delta = self.alpha0 * 2.0 - end.angle - PI;
        let v_post = self.next(v_start);
        let ke_start = 0.5 * v_start * v_start;
        let ke_pre = 0.5 * end.speed * end.speed;
        let ke_post = 0.5 * v_post * v_post;
        let torque_work = self.gamma * end.angle;
        let displacement = 2.0 * (0.5 * end.angle).sin().abs();
        StepRecord {
            index,
            v_start,
            v_pre: end.speed,
            v_post,
            delta,
            swept_angle: end.angle,
            ke_start,
            ke_pre,
            ke_post,
            impact_loss: ke_pre - ke_post,
            torque_work,
            drag_loss: torque_work - (ke_pre - ke_start),
            displacement,
            cost_of_transport: if displacement > 0.0 {
                torque_work / displacement
            } else {
                f64::INFINITY
            },
        }
    }

    /// `steps` steps from `v0`, each with its energy bookkeeping.
    pub fn run(&self, v0: f64, steps: usize) -> Vec<StepRecord> {
        let mut v = v0;
        (1..=steps)
            .map(|i| {
                let r = self.step_record(i, v);
                v = r.v_post;
                r
            })
            .collect()
    }
}

/// One step of the map with its energy bookkeeping (nondimensional: energies in `m omega^2 L^2`,
/// distances in `L`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StepRecord {
    /// Step number, from 1.
    pub index: usize,
    /// Post-impact speed at the start of the stance.
    pub v_start: f64,
    /// Speed at the end of the stance, just before the impact.
    pub v_pre: f64,
    /// Speed just after the impact that ends this step.
    pub v_post: f64,
    /// Leg-angle difference at the impact, `d = 2 alpha0 - s - pi` (rad).
    pub delta: f64,
    /// Angle swept by the stance leg, `s` (rad).
    pub swept_angle: f64,
    /// Kinetic energy at the start of the stance, `v_start^2 / 2`.
    pub ke_start: f64,
    /// Kinetic energy just before the impact.
    pub ke_pre: f64,
    /// Kinetic energy just after the impact.
    pub ke_post: f64,
    /// Energy lost at the impact, `ke_pre - ke_post`.
    pub impact_loss: f64,
    /// Work done by the torque over the stance, `gamma s`.
    pub torque_work: f64,
    /// Energy dissipated by drag during the stance (0 without drag).
    pub drag_loss: f64,
    /// Straight-line displacement of the centre of mass over the stance, `2 |sin(s/2)|`.
    pub displacement: f64,
    /// Cost of transport: torque work per unit displacement (infinite if the body did not move).
    pub cost_of_transport: f64,
}

/// The zero-cost gaits at `gamma = 0` (docs/model.md section 1): `v = 2 alpha0 - n pi` for the integers `n`
/// that give `0 < v <= v_max`, as `(n, v)`. `n = 1` is directed walking; the others are pirouettes.
///
/// ```
/// let gaits = benthic_model::map::zero_cost_gaits(2.25, 10.0);
/// assert_eq!(gaits[0].0, 1);
/// assert!((gaits[0].1 - (4.5 - std::f64::consts::PI)).abs() < 1e-15);
/// ```
pub fn zero_cost_gaits(alpha0: f64, v_max: f64) -> Vec<(i64, f64)> {
    let mut out = Vec::new();
    let mut n = (2.0 * alpha0 / PI).ceil() as i64 - 1;
    loop {
        let v = 2.0 * alpha0 - n as f64 * PI;
        if v > v_max {
            break;
        }
        if v > 0.0 {
            out.push((n, v));
        }
        n -= 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eq2_by_hand() {
        let m = StepMap::ideal(2.25, 0.3).unwrap();
        let v = 0.8;
        let d: f64 = 4.5 - v - 0.15 - PI;
        assert!((m.next(v) - d.cos().abs() * (v + 0.3)).abs() < 1e-15);
        assert!((m.impact_angle(v) - d).abs() < 1e-15);
    }

    #[test]
    fn multiplier_closed_form_and_finite_difference() {
        let m = StepMap::ideal(2.25, 0.4).unwrap();
        for &v in &[0.1, 0.9, 1.7, 2.6, 3.5] {
            let d: f64 = 4.5 - v - 0.2 - PI;
            // d/dv |cos d| (v + gamma) = |cos d| + (v + gamma) sgn(cos d) sin d.
            let closed = d.cos().abs() + (v + 0.4) * d.cos().signum() * d.sin();
            let h = 1e-6;
            let fd = (m.next(v + h) - m.next(v - h)) / (2.0 * h);
            assert!((m.multiplier(v) - closed).abs() < 1e-14, "v={v}");
            assert!((m.multiplier(v) - fd).abs() < 1e-8, "v={v}");
        }
        let p = m.partials(0.9);
        let h = 1e-6;
        let fd = (m.with_gamma(0.4 + h).next(0.9) - m.with_gamma(0.4 - h).next(0.9)) / (2.0 * h);
        assert!((p.d_gamma - fd).abs() < 1e-8);
        let fd =
            (m.with_alpha0(2.25 + h).next(0.9) - m.with_alpha0(2.25 - h).next(0.9)) / (2.0 * h);
        assert!((p.d_alpha0 - fd).abs() < 1e-8);
    }

    /// RK4 on the stance ODE `dw/dtau = gamma - kappa w|w|`, with the swept angle `ds/dtau = w` and
    /// the energy drag dissipates, `dE/dtau = kappa |w|^3` (drag force per unit mass times speed),
    /// over one stance from `w0`: `(w(1), s(1), E(1))`.
    fn stance_by_rk4(w0: f64, gamma: f64, kappa: f64, n: usize) -> (f64, f64, f64) {
        let f = |w: f64| [gamma - kappa * w * w.abs(), w, kappa * w.abs().powi(3)];
        let h = 1.0 / n as f64;
        let mut y = [w0, 0.0, 0.0];
        for _ in 0..n {
            let k1 = f(y[0]);
            let k2 = f(y[0] + 0.5 * h * k1[0]);
            let k3 = f(y[0] + 0.5 * h * k2[0]);
            let k4 = f(y[0] + h * k3[0]);
            for j in 0..3 {
                y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
        (y[0], y[1], y[2])
    }

    #[test]
    fn energy_bookkeeping_against_the_integrated_stance() {
        // Each entry of the record from an independent computation: the stance ODE integrated
        // numerically (speed, angle, and the drag dissipation as the integral of the drag power
        // kappa |w|^3), the torque's work as gamma times the angle, and the inelastic impact losing
        // the speed component along the new leg, (v sin d)^2 / 2.
        for &(alpha0, gamma, kappa) in &[(2.25, 0.2, 0.0), (2.25, 0.2, 0.3), (2.0, 0.6, 1.5)] {
            let m = StepMap::new(
                alpha0,
                gamma,
                kappa,
                SweepModel::Consistent,
                ImpactRule::Magnitude,
            )
            .unwrap();
            let records = m.run(0.0, 30);
            let mut v = 0.0;
            for r in &records {
                let (w, s, dissipated) = stance_by_rk4(v, gamma, kappa, 2000);
                let d = 2.0 * alpha0 - s - PI;
                let case = format!(
                    "alpha0={alpha0} gamma={gamma} kappa={kappa} step {}",
                    r.index
                );
                assert_eq!(r.v_start, v, "{case}");
                assert!((r.v_pre - w).abs() < 1e-11, "{case}");
                assert!((r.swept_angle - s).abs() < 1e-11, "{case}");
                assert!((r.delta - d).abs() < 1e-11, "{case}");
                assert!((r.v_post - d.cos().abs() * w).abs() < 1e-11, "{case}");
                assert!((r.ke_start - 0.5 * v * v).abs() < 1e-11, "{case}");
                assert!((r.ke_pre - 0.5 * w * w).abs() < 1e-11, "{case}");
                assert!((r.torque_work - gamma * s).abs() < 1e-11, "{case}");
                assert!((r.drag_loss - dissipated).abs() < 1e-10, "{case}");
                let lost = 0.5 * (w * d.sin()).powi(2);
                assert!((r.impact_loss - lost).abs() < 1e-11, "{case}");
                assert!(
                    (r.displacement - 2.0 * (0.5 * s).sin().abs()).abs() < 1e-11,
                    "{case}"
                );
                v = r.v_post;
            }
            // The walker gets going: the run is not a trivial one at rest.
            assert!(
                records[29].v_post > 0.05,
                "alpha0={alpha0} gamma={gamma} kappa={kappa}: {}",
                records[29].v_post
            );
            if kappa == 0.0 {
                // Without drag the closed forms of eq. (2): w = v + gamma, s = v + gamma/2.
                for r in &records {
                    assert!((r.v_pre - (r.v_start + gamma)).abs() < 1e-14);
                    assert!((r.swept_angle - (r.v_start + 0.5 * gamma)).abs() < 1e-14);
                    assert!(r.drag_loss.abs() < 1e-14);
                }
            }
        }
    }

    #[test]
    fn zero_cost_gait_loses_nothing() {
        let a = 2.25;
        let m = StepMap::ideal(a, 0.0).unwrap();
        for (_, v) in zero_cost_gaits(a, 20.0) {
            let r = m.step_record(1, v);
            assert!((r.v_post - v).abs() < 1e-12);
            assert!(r.impact_loss.abs() < 1e-12 && r.torque_work == 0.0);
        }
        let n: Vec<i64> = zero_cost_gaits(a, 20.0).iter().map(|g| g.0).collect();
        assert_eq!(n, vec![1, 0, -1, -2, -3, -4]);
        // alpha0 < pi/2: directed walking does not exist, the first gait is n = 0.
        assert_eq!(zero_cost_gaits(1.0, 3.0), vec![(0, 2.0)]);
    }

    #[test]
    fn signed_rule_agrees_where_cos_is_positive() {
        let mag = StepMap::ideal(2.25, 0.3).unwrap();
        let signed = StepMap {
            impact: ImpactRule::Signed,
            ..mag
        };
        for i in 0..400 {
            let v = i as f64 * 0.01;
            let c = mag.impact_angle(v).cos();
            if c >= 0.0 {
                assert_eq!(mag.next(v), signed.next(v));
            } else {
                assert!((mag.next(v) + signed.next(v)).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn impact_rule_names() {
        crate::assert_names_round_trip!(ImpactRule, "impact rule");
        assert_eq!(
            ImpactRule::ALL,
            &[ImpactRule::Magnitude, ImpactRule::Signed]
        );
        assert_eq!(
            "foo".parse::<ImpactRule>().unwrap_err().to_string(),
            r#"invalid impact rule "foo": expected one of magnitude, signed"#
        );
    }

    #[test]
    fn validation() {
        assert!(StepMap::ideal(0.0, 0.1).is_err());
        assert!(StepMap::ideal(2.0, -0.1).is_err());
        let e = StepMap::ideal(2.0, 1e7).unwrap_err().to_string();
        assert!(e.starts_with("invalid gamma = 1e7: "), "{e}");
        let e = StepMap::new(2.0, 0.1, 1e7, SweepModel::Consistent, ImpactRule::Magnitude)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("invalid kappa = 1e7: "), "{e}");
        assert!(StepMap::new(
            2.0,
            0.1,
            f64::NAN,
            SweepModel::Consistent,
            ImpactRule::Magnitude
        )
        .is_err());
    }
}
