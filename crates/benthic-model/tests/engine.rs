//! The stance-and-impact engine against the step map, closed forms and energy balance.

use benthic_model::engine::{
    alternating_commands, state_entering_gait, Body, BodyState, Leg, StepCommand, Walker,
};
use benthic_model::map::{zero_cost_gaits, ImpactRule, StepMap};
use benthic_model::metrics::gait_metrics;
use benthic_model::stance::SweepModel;

fn walker(alpha0: f64, gamma: f64, v0: f64, steps: usize, decoupled: bool, inertia: f64) -> Walker {
    let body = Body::unit(inertia).unwrap();
    let cmds = alternating_commands(Leg::Right, gamma, 1.0, alpha0, steps);
    let start = state_entering_gait(&body, &cmds[0], v0, decoupled);
    let mut w = Walker::new(body, start);
    w.run(&cmds).unwrap();
    w
}

#[test]
fn equals_the_paper_map_wherever_cos_d_is_positive() {
    // The walking family of Fig. 3 never has cos d < 0: engine and eq. (2) agree to 1e-12.
    for &gamma in &[0.0, 0.03, 0.1, 0.2, 0.5, 0.69] {
        for &v0 in &[0.0, 0.5, 1.0, 1.5, 2.0, 2.4] {
            let w = walker(2.25, gamma, v0, 60, true, 0.7);
            let map = StepMap::ideal(2.25, gamma).unwrap();
            let mut v = v0;
            for st in &w.stances {
                if map.impact_angle(v).cos() < 0.0 {
                    break;
                }
                assert!((st.w_start - v).abs() < 1e-12, "gamma {gamma} v0 {v0}");
                v = map.next(v);
            }
        }
    }
}

#[test]
fn signed_map_holds_everywhere_including_backward_throws() {
    // alpha0 = 2.25, v0 = 3.5: the first impact has cos d < 0 and throws the body backwards.
    let w = walker(2.25, 0.3, 3.5, 30, true, 0.7);
    assert!(w.stances[1].w_start < 0.0);
    let map = StepMap {
        impact: ImpactRule::Signed,
        ..StepMap::ideal(2.25, 0.3).unwrap()
    };
    for pair in w.stances.windows(2) {
        assert!((map.next(pair[0].w_start) - pair[1].w_start).abs() < 1e-12);
    }
}

#[test]
fn heading_returns_to_zero_when_decoupled_and_drifts_linearly_otherwise() {
    let (gamma, inertia) = (0.2, 0.5);
    let w = walker(2.25, gamma, 1.0, 20, true, inertia);
    for st in &w.stances {
        assert!(st.end.heading.abs() < 1e-12);
    }
    // Started without spin, each pair of steps turns the body by +gamma / (I/(mL^2)): the first
    // stance (right foot) spins it counter-clockwise.
    let w = walker(2.25, gamma, 1.0, 20, false, inertia);
    for (i, st) in w.stances.iter().enumerate().skip(1).step_by(2) {
        let pairs = i.div_ceil(2);
        assert!((st.end.heading - pairs as f64 * gamma / inertia).abs() < 1e-12);
    }
    // A drifting heading moves the feet: the speeds no longer follow the map.
    let map = StepMap::ideal(2.25, gamma).unwrap();
    let v3 = map.iterate(1.0, 3)[3];
    assert!((w.stances[3].w_start - v3).abs() > 1e-3);
}

#[test]
fn angular_momentum_about_the_foot_is_conserved_in_every_stance() {
    // The foot is a pin and the leg massless, so without drag nothing exerts a torque about the
    // foot: the orbit's m (rho x v) and the spin I theta' must trade exactly. The torque speeds the
    // orbit up (clockwise round a right foot), so the spin must change the other way; a spin of
    // the wrong sign changes the total by 2 T t instead.
    for decoupled in [true, false] {
        let (gamma, inertia) = (0.3, 0.6);
        let w = walker(2.25, gamma, 1.2, 6, decoupled, inertia);
        let body = w.body;
        for st in &w.stances {
            let momentum = |s: &BodyState| {
                let rho = s.position - st.foot;
                body.mass * (rho.x * s.velocity.y - rho.y * s.velocity.x)
                    + body.inertia * s.heading_rate
            };
            let start = momentum(&st.start);
            let orbit_change = {
                let rho = st.end.position - st.foot;
                body.mass * (rho.x * st.end.velocity.y - rho.y * st.end.velocity.x)
            } - {
                let rho = st.start.position - st.foot;
                body.mass * (rho.x * st.start.velocity.y - rho.y * st.start.velocity.x)
            };
            // The torque's impulse over a stance is T / omega = gamma here (m = L = omega = 1),
            // clockwise (negative) round a right foot: the orbit's share, which the spin returns.
            let sense = -st.command.leg.sign();
            assert!(
                (orbit_change - sense * gamma).abs() < 1e-12,
                "{orbit_change}"
            );
            for tau in [0.25, 0.5, 0.75] {
                let s = w.state_during(st, tau);
                assert!((momentum(&s) - start).abs() < 1e-12, "tau {tau}");
            }
            assert!((momentum(&st.end) - start).abs() < 1e-12);
        }
    }
}

#[test]
fn zero_cost_gait_keeps_kinetic_energy_constant() {
    for (n, v) in zero_cost_gaits(2.25, 8.0) {
        if n % 2 == 0 {
            continue; // even n: the impact reverses the direction of travel (see the map docs)
        }
        let w = walker(2.25, 0.0, v, 12, true, 0.7);
        for st in &w.stances {
            assert!(st.impact_loss.abs() < 1e-12, "n = {n}");
            assert!((st.w_start - v).abs() < 1e-12);
        }
        for s in w.sample(25) {
            assert!((s.kinetic_energy - 0.5 * v * v).abs() < 1e-12);
        }
    }
}

#[test]
fn energy_balance_every_step() {
    for &kappa in &[0.0, 0.4] {
        let mut body = Body::unit(0.6).unwrap();
        body.kappa = kappa;
        body.sweep = SweepModel::Consistent;
        let cmds: Vec<StepCommand> = (0..25)
            .map(|i| StepCommand {
                leg: if i % 3 == 0 { Leg::Left } else { Leg::Right },
                torque: 0.05 + 0.02 * (i % 5) as f64,
                frequency: 1.0 + 0.1 * (i % 4) as f64,
                alpha0: 1.9 + 0.05 * (i % 7) as f64,
            })
            .collect();
        let mut w = Walker::new(body, BodyState::at_rest());
        w.run(&cmds).unwrap();
        for st in &w.stances {
            let ke = |v: benthic_model::vec2::Vec2| 0.5 * v.dot(v);
            let before = ke(st.before.velocity);
            let after = ke(st.end.velocity);
            // work in = kinetic energy change + impact loss + drag loss
            let balance = st.torque_work - (after - before) - st.impact_loss - st.drag_loss;
            assert!(balance.abs() < 1e-12);
            assert!(st.impact_loss >= -1e-15);
            // The drag loss is defined by that balance; check it independently as the work of
            // the drag force, the integral of kappa |w|^3 dt over the stance (m = L = 1; Simpson's
            // rule over the engine's own states along the stance).
            let n = 2000;
            let dt = 1.0 / (st.command.frequency * n as f64);
            let power = |k: usize| {
                let w = w.state_during(st, k as f64 / n as f64).velocity.norm();
                kappa * w * w * w
            };
            let simpson: f64 = (0..=n)
                .map(|k| {
                    let weight = if k == 0 || k == n {
                        1.0
                    } else {
                        [2.0, 4.0][k % 2]
                    };
                    weight * power(k)
                })
                .sum::<f64>()
                * dt
                / 3.0;
            assert!(
                (st.drag_loss - simpson).abs() < 1e-9 * (1.0 + simpson),
                "drag loss {} against the drag's work {simpson}",
                st.drag_loss
            );
            // Not vacuous: once moving, drag takes a visible share (the first stance starts at rest).
            if kappa > 0.0 && st.w_start > 0.1 {
                assert!(
                    simpson > 1e-4,
                    "stance at w_start = {}: drag work {simpson}",
                    st.w_start
                );
            }
        }
    }
}

#[test]
fn any_command_sequence_from_rest() {
    // The same leg twice, changing angles and torques, from rest.
    let body = Body::new(0.35, 2e-4, 0.08, 0.0).unwrap();
    let mut w = Walker::new(body, BodyState::at_rest());
    let cmds = [
        StepCommand {
            leg: Leg::Right,
            torque: 1e-3,
            frequency: 1.3,
            alpha0: 2.15,
        },
        StepCommand {
            leg: Leg::Right,
            torque: 2e-3,
            frequency: 1.3,
            alpha0: 2.0,
        },
        StepCommand {
            leg: Leg::Left,
            torque: 0.0,
            frequency: 2.0,
            alpha0: 1.5,
        },
    ];
    w.run(&cmds).unwrap();
    // From rest the first stance is the pure torque closed form: w = T/(m L omega) (dimensional).
    let first = &w.stances[0];
    assert!((first.w_end - 1e-3 / (0.35 * 0.08 * 1.3)).abs() < 1e-15);
    for st in &w.stances {
        assert!(((st.start.position - st.foot).norm() - 0.08).abs() < 1e-15);
        assert!(((st.end.position - st.foot).norm() - 0.08).abs() < 1e-15);
        // Touchdown leg angle relative to the body is the command's alpha0.
        assert!((w.stance_leg_angle(st, 0.0) - st.command.alpha0).abs() < 1e-12);
    }
    assert!(StepCommand {
        leg: Leg::Left,
        torque: -1.0,
        frequency: 1.0,
        alpha0: 1.0
    }
    .validate()
    .is_err());
}

#[test]
fn samples_are_continuous_and_end_at_the_stance_end() {
    let w = walker(2.25, 0.1, 1.6, 10, true, 0.7);
    for st in &w.stances {
        let e = w.state_during(st, 1.0);
        assert!((e.position - st.end.position).norm() < 1e-14);
        assert!((e.velocity - st.end.velocity).norm() < 1e-14);
    }
    let s = w.sample(50);
    assert_eq!(s.len(), 10 * 50 + 1);
    for p in s.windows(2) {
        assert!((p[1].x - p[0].x).hypot(p[1].y - p[0].y) < 0.1);
    }
}

#[test]
fn metrics_of_the_fast_gait() {
    // gamma = 0.1, alpha0 = 2.25 on the fast branch (stable: iterating the map converges to it):
    // strict alternation, peak angle alpha0.
    let map = StepMap::ideal(2.25, 0.1).unwrap();
    let v = *map.iterate(1.6, 2000).last().unwrap();
    assert!((map.next(v) - v).abs() < 1e-13 && (v - 1.648).abs() < 1e-3);
    let w = walker(2.25, 0.1, v, 20, true, 0.7);
    let m = gait_metrics(&w.gait_series(40), 0.05);
    assert!((m.phase_deg.mean - 180.0).abs() < 1e-9, "{:?}", m.phase_deg);
    assert!((m.peak_angle.mean - 2.25).abs() < 1e-9);
    // At a switch both feet are a leg length from the centre of mass, the departing one at
    // alpha0 - s behind on its side (s = v + gamma/2, the angle swept) and the new one at alpha0 on
    // the other: the feet are 2 L sin(alpha0 - s/2) apart, every step.
    let s = v + 0.05;
    let foot_to_foot = 2.0 * (2.25 - s / 2.0).sin();
    assert!(
        (m.step_length.mean - foot_to_foot).abs() < 1e-9 && m.step_length.sd < 1e-9,
        "{:?} against {foot_to_foot}",
        m.step_length
    );
    assert!(m.lateral_amplitude > 0.0 && m.lateral_amplitude < 1.0);
    // Mean speed between the post-impact speed v and the pre-impact speed v + gamma.
    assert!(m.mean_speed.mean > v && m.mean_speed.mean < v + 0.1);
}
