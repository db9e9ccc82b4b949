//! Property tests of the step map's invariants.

use benthic_analysis::fixed_points::{fixed_points, SearchOptions};
use benthic_model::map::{ImpactRule, StepMap};
use benthic_model::stance::{end_of_stance, SweepModel};
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use std::f64::consts::PI;

/// Checks every fixed point of the ideal map at `(alpha0, gamma)` in `[0, 6]` against quantities
/// computed without the search or the map's dual numbers; returns how many were checked.
fn check_fixed_points(alpha0: f64, gamma: f64) -> Result<usize, TestCaseError> {
    let m = StepMap::ideal(alpha0, gamma).unwrap();
    let fps = fixed_points(
        &m,
        SearchOptions {
            v_max: 6.0,
            samples: 2000,
            ..Default::default()
        },
    );
    for fp in &fps {
        let v = fp.v;
        prop_assert!((m.next(v) - v).abs() <= 1e-12 * (1.0 + v), "{fp:?}");
        // Eq. (5) by hand: P(v) = |cos d| (v + gamma) with d = 2 alpha0 - v - gamma/2 - pi, so
        // P'(v) = |cos d| + (v + gamma) sgn(cos d) sin d.
        let d = 2.0 * alpha0 - v - 0.5 * gamma - PI;
        let closed = d.cos().abs() + (v + gamma) * d.cos().signum() * d.sin();
        prop_assert!(
            (fp.multiplier - closed).abs() < 1e-12 * (1.0 + closed.abs()),
            "{fp:?} vs {closed}"
        );
        // A central difference of the map itself, where the kink of |cos d| is not within h.
        let h = 1e-6;
        if v > h && (d - h).cos().signum() == (d + h).cos().signum() {
            let fd = (m.next(v + h) - m.next(v - h)) / (2.0 * h);
            prop_assert!(
                (fp.multiplier - fd).abs() < 1e-6 * (1.0 + fd.abs()),
                "{fp:?} vs {fd}"
            );
        }
        if fp.multiplicity == 2 {
            // A double root is a fold: the map's slope is 1 there.
            prop_assert!((closed - 1.0).abs() < 1e-6, "{fp:?} vs {closed}");
        } else if (closed.abs() - 1.0).abs() > 1e-6 {
            prop_assert_eq!(
                fp.stability.is_stable(),
                closed.abs() < 1.0,
                "{:?} vs {}",
                fp,
                closed
            );
        }
    }
    Ok(fps.len())
}

/// The property above at the bistable torques of Fig. 3, where there certainly are fixed points
/// (slow stable, unstable, fast stable on the walking family).
#[test]
fn fixed_point_multipliers_at_fig3() {
    for gamma in [0.0, 0.05, 0.1, 0.12, 0.3, 0.7] {
        let n = check_fixed_points(2.25, gamma).unwrap();
        assert!(n >= 2, "gamma={gamma}: {n} fixed points");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// An impact never increases the speed: v_post <= v_pre.
    #[test]
    fn impact_never_increases_speed(alpha0 in 0.05f64..3.09, gamma in 0.0f64..2.0, kappa in 0.0f64..2.0, v in 0.0f64..8.0) {
        let m = StepMap::new(alpha0, gamma, kappa, SweepModel::Consistent, ImpactRule::Magnitude).unwrap();
        let pre = end_of_stance(v, gamma, kappa, SweepModel::Consistent).speed;
        let post = m.next(v);
        prop_assert!(post >= 0.0);
        prop_assert!(post <= pre * (1.0 + 1e-15));
        let r = m.step_record(1, v);
        prop_assert!(r.impact_loss >= -1e-14);
    }

    /// Every reported fixed point is fixed, its multiplier is the map's derivative there (closed
    /// form and finite difference), and its stability agrees with that derivative.
    #[test]
    fn fixed_points_are_fixed(alpha0 in 1.6f64..3.0, gamma in 0.0f64..1.5) {
        check_fixed_points(alpha0, gamma)?;
    }

    /// The analytic multiplier equals a central finite difference away from kinks.
    #[test]
    fn multiplier_is_the_derivative(alpha0 in 0.3f64..3.0, gamma in 0.0f64..1.5, kappa in 0.0f64..1.0, v in 0.0f64..5.0) {
        let m = StepMap::new(alpha0, gamma, kappa, SweepModel::Consistent, ImpactRule::Magnitude).unwrap();
        let h = 1e-6;
        prop_assume!(v > h);
        prop_assume!(m.impact_angle(v - h).cos().signum() == m.impact_angle(v + h).cos().signum());
        let fd = (m.next(v + h) - m.next(v - h)) / (2.0 * h);
        prop_assert!((m.multiplier(v) - fd).abs() < 1e-6 * (1.0 + fd.abs()));
    }
}
