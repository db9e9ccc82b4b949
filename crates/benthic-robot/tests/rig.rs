//! The rig against the ideal engine, each effect's direction, the motor's closed forms.

use benthic_model::engine::{alternating_commands, state_entering_gait, BodyState, Walker};
use benthic_robot::config::RigConfig;
use benthic_robot::motor::{DcGearmotor, MotorSpec, KGF_CM};
use benthic_robot::protocol::run_experiment;
use benthic_robot::rig::{Rig, Start};

/// A rig with nothing but the named effect, and a plate long enough to keep the robot in view.
fn bare() -> RigConfig {
    let mut c = RigConfig::ideal();
    c.camera.plate_length = 1000.0;
    c
}

#[test]
fn ideal_rig_is_the_engine_bit_for_bit() {
    let c = RigConfig::ideal();
    let rig = Rig::new(c.clone()).unwrap();
    for &(gamma, start) in &[
        (0.15, Start::Rest),
        (0.05, Start::Rest),
        (0.10, Start::Flying { speed: 2.4 }),
        (0.30, Start::Flying { speed: 0.7 }),
    ] {
        let v = rig.voltage_for_gamma(gamma);
        let torque = rig.motor.stall_torque(v);
        // The voltage gives the target gamma exactly (ideal torque source).
        assert!((torque / c.torque_unit() - gamma).abs() < 1e-12);
        let trial = rig.run_trial(v, start, 20, 11).unwrap();
        let cmds = alternating_commands(
            c.body.first_leg,
            torque,
            c.body.switching_frequency,
            c.body.alpha_touchdown,
            21,
        );
        let s0 = match start {
            Start::Rest => BodyState::decoupled_start(&rig.body, 0.0, &cmds[0]),
            Start::Flying { speed } => {
                state_entering_gait(&rig.body, &cmds[0], speed * c.speed_unit(), true)
            }
        };
        let mut w = Walker::new(rig.body, s0);
        w.run(&cmds).unwrap();
        let n = trial.walker.stances.len();
        assert!(n >= 5, "too few stances in view: {n}");
        for (a, b) in trial.walker.stances.iter().zip(&w.stances[..n]) {
            assert_eq!(a, b, "gamma {gamma} start {start:?}");
        }
        // Without camera noise the measured speed is the post-impact speed up to the fit's
        // window (the body speeds up by about 0.2 gamma to its middle).
        let (m, t) = (trial.measured_speed.unwrap(), trial.true_speed.unwrap());
        assert!((m - t).abs() < 0.3 * gamma + 0.01, "measured {m} true {t}");
        assert!(trial.stances.iter().all(|s| s.slip == 0.0 && !s.stop_hit));
    }
}

/// The engine's post-impact speed at transition `k` of a flying start.
fn speed_after(c: &RigConfig, gamma: f64, v0: f64, k: usize) -> (f64, f64) {
    let rig = Rig::new(c.clone()).unwrap();
    let t = rig
        .run_trial(
            rig.voltage_for_gamma(gamma),
            Start::Flying { speed: v0 },
            k,
            5,
        )
        .unwrap();
    let slip: f64 = t.stances.iter().map(|s| s.slip).sum();
    (t.stances[k].post_impact_speed, slip)
}

#[test]
fn more_bearing_friction_means_lower_speed() {
    let mut last = f64::INFINITY;
    for &fr in &[0.0856, 0.095, 0.11, 0.13] {
        let mut c = bare();
        c.bearing.enabled = true;
        c.bearing.friction_decel = fr;
        let (v, _) = speed_after(&c, 0.12, 1.6, 8);
        assert!(v < last, "friction {fr}: {v} not below {last}");
        last = v;
    }
    // Friction equal to the tilt's pull cancels it: the ideal speed comes back closely.
    let mut c = bare();
    let (ideal, _) = speed_after(&c, 0.12, 1.6, 8);
    c.bearing.enabled = true;
    c.bearing.friction_decel = benthic_robot::GRAVITY * 0.5f64.to_radians().sin();
    let (balanced, _) = speed_after(&c, 0.12, 1.6, 8);
    assert!((balanced - ideal).abs() < 2e-3, "{balanced} vs {ideal}");
}

/// End-of-stance speed of the first stance of a flying start (no impact in between).
fn first_stance_end(c: &RigConfig, gamma: f64, v0: f64) -> f64 {
    let rig = Rig::new(c.clone()).unwrap();
    let t = rig
        .run_trial(
            rig.voltage_for_gamma(gamma),
            Start::Flying { speed: v0 },
            0,
            5,
        )
        .unwrap();
    assert_eq!(t.walker.stances.len(), 1);
    t.walker.state.velocity.norm()
}

#[test]
fn tilt_pulls_and_friction_brakes_within_a_stance() {
    let flat = first_stance_end(&bare(), 0.1, 1.2);
    let mut c = bare();
    c.bearing.enabled = true;
    c.bearing.friction_decel = 0.0;
    let tilted = first_stance_end(&c, 0.1, 1.2);
    assert!(tilted > flat, "{tilted} vs {flat}");
    let mut last = tilted;
    for &fr in &[0.05, 0.0856, 0.1, 0.2] {
        c.bearing.friction_decel = fr;
        let v = first_stance_end(&c, 0.1, 1.2);
        assert!(v < last, "friction {fr}: {v} vs {last}");
        last = v;
    }
    // Friction far above the drive stops a slow body.
    c.bearing.friction_decel = 2.0;
    assert_eq!(first_stance_end(&c, 0.1, 0.1), 0.0);
}

#[test]
fn lower_slip_limit_means_more_slip() {
    // A torque source pushing hard from a slow start: the tangential force T/L dominates.
    let mut slips = Vec::new();
    for &mu in &[5.0, 0.4, 0.2, 0.1, 0.04] {
        let mut c = bare();
        c.pads.enabled = true;
        c.pads.mu_static = mu;
        c.pads.mu_kinetic = 0.75 * mu;
        slips.push(speed_after(&c, 1.0, 0.3, 6).1);
    }
    eprintln!("{slips:?}");
    // A massless leg behind a torque source slides all the way once the pad lets go, so the
    // slip grows in jumps: never less for a lower limit, and more at the lowest.
    assert_eq!(slips[0], 0.0, "{slips:?}");
    for w in slips.windows(2) {
        assert!(w[1] >= w[0], "{slips:?}");
    }
    assert!(slips[4] > slips[1] && slips[1] > 0.0, "{slips:?}");
    // With back-EMF the leg turns at the motor's speed for the transmitted torque.
    let mut slips = Vec::new();
    for &mu in &[5.0, 0.4, 0.1, 0.04] {
        let mut c = bare();
        c.motor.back_emf = true;
        c.pads.enabled = true;
        c.pads.mu_static = mu;
        c.pads.mu_kinetic = 0.75 * mu;
        slips.push(speed_after(&c, 1.0, 0.3, 6).1);
    }
    eprintln!("{slips:?}");
    for w in slips.windows(2) {
        assert!(w[1] >= w[0], "{slips:?}");
    }
    assert_eq!(slips[0], 0.0, "{slips:?}");
    assert!(slips[3] > slips[1], "{slips:?}");
}

#[test]
fn stops_cap_the_swept_angle() {
    let mut c = bare();
    c.stops.enabled = true;
    let rig = Rig::new(c.clone()).unwrap();
    let t = rig
        .run_trial(
            rig.voltage_for_gamma(0.3),
            Start::Flying { speed: 2.8 },
            10,
            1,
        )
        .unwrap();
    assert!(t.stop_hits() > 0);
    for s in &t.stances {
        assert!(s.swept_angle <= s.alpha_touchdown - c.stops.alpha_min + 1e-9);
    }
    // The same start without stops sweeps past the cap.
    let free = Rig::new(bare()).unwrap();
    let t = free
        .run_trial(
            free.voltage_for_gamma(0.3),
            Start::Flying { speed: 2.8 },
            10,
            1,
        )
        .unwrap();
    assert!(t.stances[0].swept_angle > 2.15);
    // Stopping loses energy: without pads the body stops dead at the stop, so the stance after a
    // stop hit starts from rest. (Comparing speeds some steps later says nothing: the shortened
    // stances put the feet elsewhere, and the capped run may then be the faster one.)
    let capped = Rig::new(c.clone())
        .unwrap()
        .run_trial(
            rig.voltage_for_gamma(0.3),
            Start::Flying { speed: 2.8 },
            10,
            5,
        )
        .unwrap();
    let mut after_stop = 0;
    for w in capped.stances.windows(2) {
        if w[0].stop_hit {
            assert_eq!(w[1].post_impact_speed, 0.0, "{:?}", w[1]);
            after_stop += 1;
        }
    }
    assert!(after_stop > 0);
}

#[test]
fn servo_delay_lowers_the_torque_impulse() {
    // From rest the robot stays on the slow branch; a delay shortens each push.
    let c = bare();
    let (v0, _) = speed_after(&c, 0.08, 0.0, 10);
    let mut d = bare();
    d.servo.delay = 0.1;
    let (v1, _) = speed_after(&d, 0.08, 0.0, 10);
    assert!(v1 < v0, "{v1} vs {v0}");
}

#[test]
fn motor_matches_its_closed_forms() {
    let spec = MotorSpec {
        back_emf: true,
        ..MotorSpec::default()
    };
    let m = DcGearmotor::new(spec).unwrap();
    let w0 = spec.no_load_rpm * std::f64::consts::PI / 30.0;
    // Datasheet stall torque and no-load speed at the rated voltage.
    assert!((m.stall_torque(6.0) - spec.stall_torque_kgcm * KGF_CM).abs() < 1e-12);
    assert!((m.no_load_speed(6.0) - w0).abs() < 1e-9);
    assert!(m.torque(6.0, w0).abs() < 1e-12);
    // The current at stall is the datasheet's; at no load it is the no-load current.
    assert!((m.current(6.0, 0.0) - spec.stall_current).abs() < 1e-12);
    assert!((m.current(6.0, w0) - spec.no_load_current).abs() < 1e-12);
    // An independent evaluation of I = (V - Ke N w)/R, T = eta N Kt (I - I0) at 3 V.
    let n = spec.gear_ratio;
    for &(v, w) in &[(3.0, 0.0), (3.0, 5.0), (4.5, 12.0), (1.0, 2.0)] {
        let i = (v - m.k_motor * n * w) / m.resistance;
        let t = (m.efficiency * n * m.k_motor * (i - spec.no_load_current)).max(0.0);
        assert!((m.torque(v, w) - t).abs() < 1e-12, "V {v} w {w}");
        // The line through stall and no load.
        let line = m.stall_torque(v) * (1.0 - w / m.no_load_speed(v));
        assert!((m.torque(v, w) - line.max(0.0)).abs() < 1e-12);
        // voltage_for inverts torque.
        if t > 0.0 {
            assert!((m.voltage_for(t, w) - v).abs() < 1e-9);
            assert!((m.speed_at_torque(v, t) - w).abs() < 1e-9);
        }
    }
    // Half the rated voltage: a little under half the stall torque (the friction current).
    let half = m.stall_torque(3.0) / m.stall_torque(6.0);
    assert!(half < 0.5 && half > 0.45, "{half}");
    // Efficiency of a sensible gearbox.
    assert!(m.efficiency > 0.5 && m.efficiency < 1.0);
    // Without back-EMF the torque ignores the speed.
    let flat = DcGearmotor::new(MotorSpec {
        back_emf: false,
        ..spec
    })
    .unwrap();
    assert_eq!(flat.torque(3.0, 40.0), flat.stall_torque(3.0));
    // Inconsistent datasheets are refused.
    assert!(DcGearmotor::new(MotorSpec {
        stall_torque_kgcm: 5.0,
        ..spec
    })
    .is_err());
}

#[test]
fn back_emf_lowers_the_torque_of_a_moving_leg() {
    let mut c = bare();
    c.motor.back_emf = true;
    let rig = Rig::new(c).unwrap();
    let v = rig.voltage_for_gamma(0.12);
    let slow = rig
        .run_trial(v, Start::Flying { speed: 0.3 }, 2, 1)
        .unwrap();
    let fast = rig
        .run_trial(v, Start::Flying { speed: 2.0 }, 2, 1)
        .unwrap();
    assert!(slow.stances[0].motor_torque > fast.stances[0].motor_torque);
}

#[test]
fn experiment_is_deterministic_and_thread_independent() {
    let mut c = RigConfig::default();
    c.protocol.gammas = vec![0.1, 0.2];
    c.protocol.trials = 3;
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap()
        .install(|| run_experiment(&c, &|| {}).unwrap());
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap()
        .install(|| run_experiment(&c, &|| {}).unwrap());
    assert_eq!(one.rows, two.rows);
    assert_eq!(one.summaries, two.summaries);
    c.protocol.seed = 2;
    let other = run_experiment(&c, &|| {}).unwrap();
    assert_ne!(one.rows, other.rows);
}

#[test]
fn config_toml_round_trip_and_errors() {
    let c = RigConfig::default();
    let back = RigConfig::from_toml(&c.to_toml()).unwrap();
    assert_eq!(back, c);
    let part = RigConfig::from_toml("[pads]\nmu_static = 0.4\nmu_kinetic = 0.3\n").unwrap();
    assert_eq!(part.pads.mu_static, 0.4);
    assert_eq!(part.body.mass, 0.35);
    assert!(RigConfig::from_toml("[pads]\nmu = 0.4\n").is_err());
    let e = RigConfig::from_toml("[body]\nmass = -1.0\n").unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid body.mass = -1: expected a number in [1e-9, 1e9] (SI units)"
    );
    let e = RigConfig::from_toml("[protocol]\ngammas = [0.1, 3.0]\n").unwrap_err();
    assert!(e.to_string().contains("gamma = 3"));
}
