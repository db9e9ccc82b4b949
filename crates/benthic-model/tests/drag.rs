//! The drag closed forms of `stance` (docs/model.md section 4) against an independent numerical
//! integration, and their continuity in `kappa -> 0` and across the terminal speed.

use benthic_model::drag::DragBody;
use benthic_model::map::{step_map_generic, ImpactRule, StepMap};
use benthic_model::stance::{end_of_stance, motion, motion_with_sweep, terminal_speed, SweepModel};

/// Classical RK4 on `dw/dtau = gamma - kappa w|w|`, `ds/dtau = w` (the swept angle).
fn rk4(w0: f64, gamma: f64, kappa: f64, tau: f64, n: usize) -> (f64, f64) {
    let f = |w: f64| gamma - kappa * w * w.abs();
    let h = tau / n as f64;
    let (mut w, mut s) = (w0, 0.0f64);
    for _ in 0..n {
        let k1 = f(w);
        let k2 = f(w + 0.5f64 * h * k1);
        let k3 = f(w + 0.5f64 * h * k2);
        let k4 = f(w + h * k3);
        s += h / 6.0f64
            * (w + 2.0f64 * (w + 0.5f64 * h * k1) + 2.0f64 * (w + 0.5f64 * h * k2) + (w + h * k3));
        w += h / 6.0f64 * (k1 + 2.0f64 * k2 + 2.0f64 * k3 + k4);
    }
    (w, s)
}

fn assert_matches_ode(w0: f64, gamma: f64, kappa: f64, tau: f64) {
    let m = motion(w0, gamma, kappa, tau);
    let (w, s) = rk4(w0, gamma, kappa, tau, 20_000);
    assert!(
        (m.speed - w).abs() < 1e-9 && (m.angle - s).abs() < 1e-9,
        "w0={w0} gamma={gamma} kappa={kappa} tau={tau}: closed ({}, {}) vs ode ({w}, {s})",
        m.speed,
        m.angle
    );
}

#[test]
fn tanh_case_below_terminal_speed() {
    for &(gamma, kappa) in &[
        (0.2f64, 0.1f64),
        (0.7f64, 1.2f64),
        (1.5f64, 0.05f64),
        (0.01f64, 2.0f64),
    ] {
        let vt = terminal_speed(gamma, kappa);
        for &frac in &[0.0f64, 0.1f64, 0.5f64, 0.99f64] {
            for &tau in &[0.25f64, 0.5f64, 1.0f64] {
                assert_matches_ode(frac * vt, gamma, kappa, tau);
            }
        }
    }
}

#[test]
fn coth_case_above_terminal_speed() {
    for &(gamma, kappa) in &[
        (0.2f64, 0.1f64),
        (0.7f64, 1.2f64),
        (0.05f64, 0.5f64),
        (0.3f64, 3.0f64),
    ] {
        let vt = terminal_speed(gamma, kappa);
        for &frac in &[1.01f64, 1.5f64, 3.0f64, 10.0f64] {
            for &tau in &[0.3f64, 1.0f64] {
                assert_matches_ode(frac * vt, gamma, kappa, tau);
            }
        }
    }
}

#[test]
fn at_terminal_speed_the_body_coasts() {
    for &(gamma, kappa) in &[(0.2f64, 0.1f64), (0.7f64, 1.2f64), (1.0f64, 1.0f64)] {
        let vt = terminal_speed(gamma, kappa);
        let m = motion(vt, gamma, kappa, 1.0f64);
        assert!((m.speed - vt).abs() < 1e-13, "{m:?}");
        assert!((m.angle - vt).abs() < 1e-13, "{m:?}");
        assert_matches_ode(vt, gamma, kappa, 1.0f64);
    }
}

#[test]
fn torque_free_decay() {
    for &kappa in &[0.05f64, 0.4f64, 2.0f64] {
        for &w0 in &[0.3f64, 1.0f64, 4.0f64] {
            for &tau in &[0.5f64, 1.0f64] {
                let m = motion(w0, 0.0f64, kappa, tau);
                let exact = w0 / (1.0f64 + kappa * w0 * tau);
                assert!((m.speed - exact).abs() < 1e-14);
                assert!((m.angle - (kappa * w0 * tau).ln_1p() / kappa).abs() < 1e-14);
                assert_matches_ode(w0, 0.0f64, kappa, tau);
            }
        }
    }
}

#[test]
fn ideal_case_is_kappa_zero() {
    for &(w0, gamma) in &[(0.0f64, 0.3f64), (1.2f64, 0.1f64), (2.5f64, 1.4f64)] {
        let m = motion(w0, gamma, 0.0f64, 1.0f64);
        assert_eq!(m.speed, w0 + gamma);
        assert!((m.angle - (w0 + gamma / 2.0f64)).abs() < 1e-15);
        assert_matches_ode(w0, gamma, 0.0f64, 1.0f64);
    }
}

#[test]
fn continuous_across_the_terminal_speed() {
    // The tanh and coth forms meet at v_t: a relative offset of 1e-10 moves the result by ~1e-10.
    for &(gamma, kappa) in &[(0.2f64, 0.1f64), (0.9f64, 0.7f64)] {
        let vt = terminal_speed(gamma, kappa);
        let at = motion(vt, gamma, kappa, 1.0f64);
        for &eps in &[1e-6, 1e-10] {
            let lo = motion(vt * (1.0f64 - eps), gamma, kappa, 1.0f64);
            let hi = motion(vt * (1.0f64 + eps), gamma, kappa, 1.0f64);
            for m in [lo, hi] {
                assert!((m.speed - at.speed).abs() < 2.0f64 * eps * vt);
                assert!((m.angle - at.angle).abs() < 2.0f64 * eps * vt);
            }
            // Monotone in the initial speed through v_t.
            assert!(lo.speed < at.speed && at.speed < hi.speed);
        }
    }
}

#[test]
fn continuous_as_kappa_vanishes_for_the_map_and_its_multiplier() {
    let ideal = StepMap::ideal(2.25f64, 0.3f64).unwrap();
    for sweep in [SweepModel::Consistent, SweepModel::VelocityOnly] {
        for &k in &[1e-4, 1e-7, 1e-10] {
            let m = StepMap::new(2.25f64, 0.3f64, k, sweep, ImpactRule::Magnitude).unwrap();
            for &v in &[0.0f64, 0.5f64, 1.6f64, 2.4f64] {
                // d P / d kappa is O(1): the difference is first order in kappa.
                assert!(
                    (m.next(v) - ideal.next(v)).abs() < 10.0f64 * k,
                    "{sweep:?} {k} {v}"
                );
                assert!((m.multiplier(v) - ideal.multiplier(v)).abs() < 30.0f64 * k);
            }
        }
    }
}

#[test]
fn kappa_derivative_matches_the_ode() {
    // d w(1) / d kappa by dual numbers against a central difference of the ODE solution.
    for &(w0, gamma, kappa) in &[
        (0.5f64, 0.3f64, 0.2f64),
        (2.0f64, 0.3f64, 0.2f64),
        (0.7f64, 0.4f64, 0.0f64),
    ] {
        let d = motion(
            num_dual::Dual64::from(w0),
            num_dual::Dual64::from(gamma),
            num_dual::Dual64::from(kappa).derivative(),
            num_dual::Dual64::from(1.0f64),
        );
        let h = 1e-5;
        let (wp, sp) = rk4(w0, gamma, kappa + h, 1.0f64, 20_000);
        let (wm, sm) = rk4(w0, gamma, kappa - h, 1.0f64, 20_000);
        assert!((d.speed.eps - (wp - wm) / (2.0f64 * h)).abs() < 1e-7);
        assert!((d.angle.eps - (sp - sm) / (2.0f64 * h)).abs() < 1e-7);
    }
}

#[test]
fn velocity_only_keeps_the_ideal_sweep() {
    for &(w0, gamma, kappa) in &[(0.5f64, 0.3f64, 0.2f64), (2.0f64, 0.1f64, 1.0f64)] {
        let c = end_of_stance(w0, gamma, kappa, SweepModel::Consistent);
        let v = end_of_stance(w0, gamma, kappa, SweepModel::VelocityOnly);
        assert_eq!(c.speed, v.speed);
        assert!((v.angle - (w0 + gamma / 2.0f64)).abs() < 1e-15);
        // Drag slows the body, so the consistent sweep is shorter.
        assert!(c.angle < v.angle);
        let half = motion_with_sweep(w0, gamma, kappa, 0.5f64, SweepModel::VelocityOnly);
        assert!((half.angle - (0.5f64 * w0 + gamma / 8.0f64)).abs() < 1e-15);
        // The map with the velocity-only sweep uses that angle in the impact.
        let p = step_map_generic(
            w0,
            gamma,
            2.25f64,
            kappa,
            SweepModel::VelocityOnly,
            ImpactRule::Magnitude,
        );
        let d: f64 = 4.5f64 - (w0 + gamma / 2.0f64) - std::f64::consts::PI;
        assert!((p - d.cos().abs() * c.speed).abs() < 1e-15);
    }
}

#[test]
fn skate_defaults_and_conversion() {
    let b = DragBody::little_skate();
    assert_eq!(b.leg_length, 0.0115f64);
    assert_eq!(b.fluid_density, 1025.0f64);
    let per_cd = b.kappa_per_cd();
    assert!((per_cd - 0.196_458_333_333_333_33).abs() < 1e-12);
    for &cd in &[0.0f64, 0.1f64, 0.5f64, 1.08f64] {
        let k = b.with_cd(cd).kappa();
        assert!((b.cd_for_kappa(k) - cd).abs() < 1e-14);
    }
}
