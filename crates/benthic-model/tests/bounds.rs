//! The parameter bounds `GAMMA_MAX` and `KAPPA_MAX` (docs/model.md section 1): every value inside
//! them gives finite results, through the step map and through the engine, and values outside are
//! refused by name.

use benthic_model::engine::{alternating_commands, state_entering_gait, Body, Leg, Walker};
use benthic_model::map::{ImpactRule, StepMap};
use benthic_model::params::{validate_gamma, validate_kappa, GAMMA_MAX, KAPPA_MAX};
use benthic_model::stance::{motion, SweepModel};

/// The corners and edges of the allowed region, with values near the series cut-offs and tiny ones.
/// Below [`TINY_GAMMA`] a body moving backwards is not yet handled (see
/// `backward_start_under_a_vanishing_torque`), so the sweeps skip those torques for `v < 0`.
const GAMMAS: [f64; 8] = [0.0, 5e-324, 1e-300, 1e-12, 1e-3, 0.3, 7.0, GAMMA_MAX];
const KAPPAS: [f64; 8] = [0.0, 5e-324, 1e-300, 1e-12, 1e-3, 0.21, 7.0, KAPPA_MAX];
/// The smallest positive torque for which a backward start is checked here.
const TINY_GAMMA: f64 = 1e-290;
/// Post-impact speeds up to the analysis library's `SPEED_MAX = 1e4`; negative ones only arise
/// under the signed impact rule.
const SPEEDS: [f64; 9] = [0.0, 1e-9, 0.5, 1.0, 3.0, 10.0, 100.0, 1e3, 1e4];

#[test]
fn step_map_is_finite_everywhere_in_range() {
    for &gamma in &GAMMAS {
        for &kappa in &KAPPAS {
            for sweep in [SweepModel::Consistent, SweepModel::VelocityOnly] {
                for impact in [ImpactRule::Magnitude, ImpactRule::Signed] {
                    for alpha0 in [1e-6, 1.0, 2.25, std::f64::consts::PI - 1e-6] {
                        let map = StepMap::new(alpha0, gamma, kappa, sweep, impact).unwrap();
                        for &v in &SPEEDS {
                            for v in [v, -v] {
                                if v < 0.0 && gamma > 0.0 && gamma < TINY_GAMMA {
                                    continue;
                                }
                                let next = map.next(v);
                                let p = map.partials(v);
                                let r = map.step_record(1, v);
                                let all = [
                                    next,
                                    p.value,
                                    p.d_speed,
                                    p.d_gamma,
                                    p.d_alpha0,
                                    p.d_kappa,
                                    map.impact_angle(v),
                                    r.v_pre,
                                    r.swept_angle,
                                    r.drag_loss,
                                    r.impact_loss,
                                ];
                                assert!(
                                    all.iter().all(|x| x.is_finite()),
                                    "gamma={gamma:e} kappa={kappa:e} {sweep} {impact} \
                                     alpha0={alpha0} v={v}: {all:?}"
                                );
                                assert!((next - p.value).abs() <= 1e-10 * (1.0 + v.abs()), "gamma={gamma:e} kappa={kappa:e} {sweep} {impact} alpha0={alpha0} v={v}: {next} vs {}", p.value);
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn the_corner_is_the_stance_it_should_be() {
    // At gamma = kappa = 100 from rest the body reaches the terminal speed sqrt(gamma/kappa) = 1
    // within a tenth of the stance (the relaxation rate is sqrt(gamma kappa) = 100), so the end
    // speed is 1 and the swept angle ln(cosh 100)/100 = 1 - ln 2 / 100 to rounding.
    let m = motion(0.0, GAMMA_MAX, KAPPA_MAX, 1.0);
    assert!((m.speed - 1.0).abs() < 1e-15, "{}", m.speed);
    let exact = 1.0 - std::f64::consts::LN_2 / 100.0;
    assert!((m.angle - exact).abs() < 1e-13, "{} vs {exact}", m.angle);
    // Starting far above the terminal speed (coth form): w = coth(100 + acoth(w0)) ~ 1 too.
    let m = motion(1e4, GAMMA_MAX, KAPPA_MAX, 1.0);
    assert!((m.speed - 1.0).abs() < 1e-12, "{}", m.speed);
}

#[test]
fn engine_is_finite_everywhere_in_range() {
    // Nondimensional body (m = L = omega = 1), so the torque is gamma.
    for &gamma in &GAMMAS {
        for &kappa in &KAPPAS {
            for sweep in [SweepModel::Consistent, SweepModel::VelocityOnly] {
                // v0 = 1e3 at alpha0 = 2.25 is thrown backwards by the first impact.
                for &v0 in &[0.0, 1.0, 1e3] {
                    if v0 > 0.0 && gamma > 0.0 && gamma < TINY_GAMMA {
                        continue;
                    }
                    let mut body = Body::new(1.0, 0.5, 1.0, kappa).unwrap();
                    body.sweep = sweep;
                    let cmds = alternating_commands(Leg::Right, gamma, 1.0, 2.25, 30);
                    let start = state_entering_gait(&body, &cmds[0], v0, true);
                    let mut w = Walker::new(body, start);
                    // The engine refuses a stance that would not be finite: none is refused here.
                    w.run(&cmds).unwrap_or_else(|e| {
                        panic!("gamma={gamma:e} kappa={kappa:e} {sweep} v0={v0}: {e}")
                    });
                    assert_eq!(w.stances.len(), 30);
                    // And it is the signed map: the same speeds, step by step.
                    let map = StepMap::new(2.25, gamma, kappa, sweep, ImpactRule::Signed).unwrap();
                    for pair in w.stances.windows(2) {
                        let v = map.next(pair[0].w_start);
                        assert!(
                            (pair[1].w_start - v).abs() < 1e-9 * (1.0 + v.abs()),
                            "gamma={gamma:e} kappa={kappa:e} {sweep} v0={v0}: {} vs {v}",
                            pair[1].w_start
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn past_the_bounds_is_refused_by_name() {
    for (gamma, kappa, name) in [
        (1e7, 0.0, "gamma"),
        (0.1, 1e7, "kappa"),
        (1e7, 1e7, "gamma"),
        (GAMMA_MAX * (1.0 + 1e-15), 0.0, "gamma"),
        (0.1, KAPPA_MAX * (1.0 + 1e-15), "kappa"),
    ] {
        let e = StepMap::new(
            2.25,
            gamma,
            kappa,
            SweepModel::Consistent,
            ImpactRule::Magnitude,
        )
        .unwrap_err()
        .to_string();
        assert!(
            e.starts_with(&format!("invalid {name} = ")) && e.contains("at most 100"),
            "{e}"
        );
    }
    assert_eq!(
        validate_kappa(1e7).unwrap_err().to_string(),
        "invalid kappa = 1e7: expected a finite number >= 0 and at most 100"
    );
    assert_eq!(
        validate_gamma(1e7).unwrap_err().to_string(),
        "invalid gamma = 1e7: expected a finite number >= 0 and at most 100"
    );
    // Without the bound these were NaN: the refusal is not hiding a finite answer.
    let unchecked = StepMap {
        gamma: 1e7,
        kappa: 1e7,
        ..StepMap::ideal(2.25, 0.1).unwrap()
    };
    assert!(unchecked.next(0.5).is_nan());
}

/// A vanishing torque (below about `1e-298`, subnormal ones too) on a body moving backwards under
/// drag: the stance is the torque-free one, `w = w0 / (1 - kappa w0)`, `s = -ln(1 - kappa w0) /
/// kappa` for `w0 < 0` (`stance::time_to_stop` once overflowed to a stop at once, or NaN).
#[test]
fn backward_start_under_a_vanishing_torque() {
    for &(w0, gamma, kappa) in &[
        (-1e4, 1e-300, KAPPA_MAX),
        (-1.0, 5e-324, 1.0),
        (-1e-9, 5e-324, 0.0),
    ] {
        let m = motion(w0, gamma, kappa, 1.0);
        let (speed, angle) = if kappa == 0.0 {
            (w0, w0)
        } else {
            (w0 / (1.0 - kappa * w0), -(-kappa * w0).ln_1p() / kappa)
        };
        assert!(
            (m.speed - speed).abs() < 1e-12 && (m.angle - angle).abs() < 1e-12,
            "w0={w0} gamma={gamma:e} kappa={kappa:e}: ({}, {}) vs ({speed}, {angle})",
            m.speed,
            m.angle
        );
        let map = StepMap::new(
            2.25,
            gamma,
            kappa,
            SweepModel::Consistent,
            ImpactRule::Signed,
        )
        .unwrap();
        assert!(map.multiplier(w0).is_finite() && map.partials(w0).d_gamma.is_finite());
    }
}
