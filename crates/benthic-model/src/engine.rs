//! The planar stance-and-impact engine (docs/model.md sections 2-3, paper Fig. 2).
//!
//! The body is a point mass with moment of inertia; a massless leg of length `L` touches down at
//! `r = L (l sin alpha0, -cos alpha0)` in the body frame (heading `+y`, `+x` to the right, leg
//! `l = -1` left, `+1` right), turned by the heading `theta`. Touchdown is a perfectly inelastic
//! impact: the velocity component along the new leg is removed. During the stance the body circles
//! the foot, pushed forward round it by the torque (clockwise round a right foot, counter-clockwise
//! round a left one) for `1/omega`, with the closed forms of [`crate::stance`] (drag included).
//! The heading obeys `theta'' = l T / I` during a stance: the hip's reaction turns the body against
//! its orbit round the foot, so that angular momentum about the foot is conserved (docs/model.md
//! section 3).
//!
//! Under alternating legs and constant controls the engine's post-impact speeds are those of
//! [`crate::map::StepMap`] with [`crate::map::ImpactRule::Signed`], and of the paper's eq. (2)
//! wherever `cos d >= 0` at every impact (all of Fig. 3's walking branches). Units: whatever the
//! body's mass, length and time units are; with `m = L = 1` and `omega = 1` everything is
//! nondimensional.

use crate::stance::{motion_with_sweep, SweepModel};
use crate::vec2::Vec2;
use crate::{require_at_least, require_finite, require_positive, ModelError};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

crate::named_enum! {
    /// Which leg is on the ground.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
    #[serde(rename_all = "lowercase")]
    pub enum Leg: "leg" {
        /// The left leg, `l = -1`.
        Left = "left",
        /// The right leg, `l = +1`.
        Right = "right",
    }
}

impl Leg {
    /// `l`: -1 for the left leg, +1 for the right.
    pub fn sign(self) -> f64 {
        match self {
            Leg::Left => -1.0,
            Leg::Right => 1.0,
        }
    }
    /// The other leg.
    pub fn other(self) -> Leg {
        match self {
            Leg::Left => Leg::Right,
            Leg::Right => Leg::Left,
        }
    }
    /// The leg of a signed number (docs/model.md section 5: negative is left, zero and positive right).
    pub fn from_signum(x: f64) -> Leg {
        if x < 0.0 {
            Leg::Left
        } else {
            Leg::Right
        }
    }
    /// The leg used on step `i` (from 0) of an alternating gait that starts with `first`.
    pub fn alternating(first: Leg, i: usize) -> Leg {
        if i.is_multiple_of(2) {
            first
        } else {
            first.other()
        }
    }
}

/// The body: its inertia, leg length and the fluid around it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// Mass `m`.
    pub mass: f64,
    /// Moment of inertia `I` about the centre of mass.
    pub inertia: f64,
    /// Leg length `L`.
    pub leg_length: f64,
    /// Nondimensional drag `kappa = rho Cd A L / (2 m)` (0: no fluid drag).
    pub kappa: f64,
    /// Swept-angle model under drag.
    pub sweep: SweepModel,
}

impl Body {
    /// A nondimensional body: `m = L = 1`, inertia `I / (m L^2)`, no drag.
    pub fn unit(inertia_ratio: f64) -> Result<Self, ModelError> {
        Body::new(1.0, inertia_ratio, 1.0, 0.0)
    }

    /// A validated body.
    pub fn new(mass: f64, inertia: f64, leg_length: f64, kappa: f64) -> Result<Self, ModelError> {
        require_positive("mass", mass)?;
        require_positive("inertia", inertia)?;
        require_positive("leg_length", leg_length)?;
        crate::params::validate_kappa(kappa)?;
        Ok(Body {
            mass,
            inertia,
            leg_length,
            kappa,
            sweep: SweepModel::Consistent,
        })
    }
}

/// The commands for one stance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepCommand {
    /// The leg put down.
    pub leg: Leg,
    /// Torque `T >= 0` applied during the stance.
    pub torque: f64,
    /// Switching frequency `omega > 0`: the stance lasts `1/omega`.
    pub frequency: f64,
    /// Placement angle `alpha0` in `[0, pi]` (rad), relative to the body.
    pub alpha0: f64,
}

impl StepCommand {
    /// Checks the command.
    pub fn validate(&self) -> Result<(), ModelError> {
        require_at_least("torque", self.torque, 0.0)?;
        require_positive("frequency", self.frequency)?;
        require_finite("alpha0", self.alpha0)?;
        if !(0.0..=PI).contains(&self.alpha0) {
            return Err(ModelError::invalid(
                "alpha0",
                self.alpha0,
                "an angle in [0, pi] rad",
            ));
        }
        Ok(())
    }
}

/// The body's state between stances (or at rest before the first).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BodyState {
    /// Time since the start.
    pub time: f64,
    /// Centre of mass.
    pub position: Vec2,
    /// Centre-of-mass velocity.
    pub velocity: Vec2,
    /// Heading `theta` (rad, counter-clockwise from `+y`).
    pub heading: f64,
    /// Angular velocity `theta'`.
    pub heading_rate: f64,
}

impl BodyState {
    /// At the origin, at rest, heading `+y`.
    pub fn at_rest() -> Self {
        BodyState {
            time: 0.0,
            position: Vec2::ZERO,
            velocity: Vec2::ZERO,
            heading: 0.0,
            heading_rate: 0.0,
        }
    }

    /// Moving forward at `speed` with heading 0 and the decoupling angular velocity
    /// `theta'_0 = -l T / (2 I omega)` for a gait whose first stance is on `first` (docs/model.md section 3).
    pub fn decoupled_start(body: &Body, speed: f64, first: &StepCommand) -> Self {
        BodyState {
            velocity: Vec2::new(0.0, speed),
            heading_rate: -first.leg.sign() * first.torque / (2.0 * body.inertia * first.frequency),
            ..BodyState::at_rest()
        }
    }

    /// The largest position coordinate a start may have (leg lengths): far beyond any walk, and
    /// small enough that the stances' arithmetic stays exact to a leg length.
    pub const MAX_POSITION: f64 = 1e9;
    /// The largest velocity component and angular velocity a start may have (in leg lengths
    /// and radians per stance time), as for a post-impact speed: at 1e300 the energies
    /// overflowed to infinity.
    pub const MAX_RATE: f64 = 1e4;

    /// Checks a start given from outside (Python's `Walker(...)`): every number finite, the
    /// position within [`Self::MAX_POSITION`], the heading within a million radians, the velocity
    /// and heading rate within [`Self::MAX_RATE`].
    pub fn validate(&self) -> Result<(), ModelError> {
        let within = |name: &'static str, x: f64, max: f64| {
            if x.is_finite() && x.abs() <= max {
                Ok(())
            } else {
                Err(ModelError::invalid(
                    name,
                    x,
                    &format!("a finite number in [-{max:e}, {max:e}]"),
                ))
            }
        };
        within("time", self.time, 1e12)?;
        within("position.x", self.position.x, Self::MAX_POSITION)?;
        within("position.y", self.position.y, Self::MAX_POSITION)?;
        within("velocity.x", self.velocity.x, Self::MAX_RATE)?;
        within("velocity.y", self.velocity.y, Self::MAX_RATE)?;
        within("heading", self.heading, 1e6)?;
        within("heading_rate", self.heading_rate, Self::MAX_RATE)
    }

    /// The speed.
    pub fn speed(&self) -> f64 {
        self.velocity.norm()
    }
}

/// Everything about one stance: the impact that starts it and the motion during it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Stance {
    /// The command.
    pub command: StepCommand,
    /// The foot (contact point) during the stance.
    pub foot: Vec2,
    /// State just before touchdown.
    pub before: BodyState,
    /// State just after the impact (start of the stance).
    pub start: BodyState,
    /// State at the end of the stance (before the next impact).
    pub end: BodyState,
    /// Signed tangential speed after the impact (positive: in the leg's drive direction).
    pub w_start: f64,
    /// Signed tangential speed at the end of the stance.
    pub w_end: f64,
    /// Angle swept by the leg round the foot (rad, positive in the drive direction).
    pub swept_angle: f64,
    /// Translational kinetic energy lost at the impact.
    pub impact_loss: f64,
    /// Work done by the torque, `T s`.
    pub torque_work: f64,
    /// Energy dissipated by drag during the stance.
    pub drag_loss: f64,
}

impl Stance {
    /// Duration `1 / omega`.
    pub fn duration(&self) -> f64 {
        1.0 / self.command.frequency
    }
}

/// The engine: a body, its state, and the stances so far.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Walker {
    /// The body.
    pub body: Body,
    /// The current state.
    pub state: BodyState,
    /// Every stance taken.
    pub stances: Vec<Stance>,
}

/// Translational kinetic energy.
fn kinetic(mass: f64, v: Vec2) -> f64 {
    0.5 * mass * v.dot(v)
}

impl Walker {
    /// A walker in a given state.
    pub fn new(body: Body, state: BodyState) -> Self {
        Walker {
            body,
            state,
            stances: Vec::new(),
        }
    }

    /// Where the foot of `command` lands from the current state (docs/model.md section 2).
    pub fn touchdown_point(&self, command: &StepCommand) -> Vec2 {
        let (s, c) = command.alpha0.sin_cos();
        let r = Vec2::new(command.leg.sign() * s, -c) * self.body.leg_length;
        self.state.position + r.rotated(self.state.heading)
    }

    /// Takes one stance: impact at touchdown, then the stance in closed form.
    pub fn step(&mut self, command: &StepCommand) -> Result<Stance, ModelError> {
        command.validate()?;
        let body = self.body;
        let len = body.leg_length;
        let omega = command.frequency;
        let before = self.state;
        let foot = self.touchdown_point(command);
        // Inelastic impact: remove the velocity along the leg.
        let radial = (before.position - foot) * (1.0 / len);
        let v_post = before.velocity - radial * before.velocity.dot(radial);
        // Drive direction: counter-clockwise (+) round a left foot, clockwise (-) round a right one.
        let sense = -command.leg.sign();
        let drive = radial.perp() * sense;
        let w_start = v_post.dot(drive);
        let start = BodyState {
            velocity: v_post,
            ..before
        };
        // Stance in nondimensional form: speeds in omega L, torque in m omega^2 L^2.
        let unit_speed = omega * len;
        let gamma = command.torque / (body.mass * unit_speed * unit_speed);
        let m = motion_with_sweep(w_start / unit_speed, gamma, body.kappa, 1.0, body.sweep);
        let radial_end = radial.rotated(sense * m.angle);
        let w_end = m.speed * unit_speed;
        let dt = 1.0 / omega;
        let spin = command.leg.sign() * command.torque / body.inertia;
        let end = BodyState {
            time: before.time + dt,
            position: foot + radial_end * len,
            velocity: radial_end.perp() * (sense * w_end),
            heading: before.heading + before.heading_rate * dt + 0.5 * spin * dt * dt,
            heading_rate: before.heading_rate + spin * dt,
        };
        let torque_work = command.torque * m.angle;
        let stance = Stance {
            command: *command,
            foot,
            before,
            start,
            end,
            w_start,
            w_end,
            swept_angle: m.angle,
            impact_loss: kinetic(body.mass, before.velocity) - kinetic(body.mass, v_post),
            torque_work,
            drag_loss: torque_work
                - (kinetic(body.mass, end.velocity) - kinetic(body.mass, v_post)),
        };
        // A command far outside the body's scales (a vanishing frequency, a huge torque or entry
        // speed) overflows: refuse it rather than carry NaN into the state. The rotational
        // energy, largest at an end of the stance (the heading rate changes linearly), is what
        // `sample` reports: a tiny inertia under a large torque overflowed there alone.
        let rotational = |w: f64| 0.5 * body.inertia * w * w;
        let values = [
            rotational(before.heading_rate),
            rotational(end.heading_rate),
            end.time,
            end.position.x,
            end.position.y,
            end.velocity.x,
            end.velocity.y,
            end.heading,
            end.heading_rate,
            stance.w_end,
            stance.swept_angle,
            stance.impact_loss,
            stance.torque_work,
            stance.drag_loss,
        ];
        if values.iter().any(|x| !x.is_finite()) {
            return Err(ModelError::invalid(
                "gamma",
                gamma,
                &format!(
                    "a stance that stays finite (torque {}, frequency {}, entry speed {}: out of the body's range)",
                    crate::show(command.torque),
                    crate::show(command.frequency),
                    crate::show(w_start)
                ),
            ));
        }
        self.state = end;
        self.stances.push(stance);
        Ok(stance)
    }

    /// Takes every command in turn, all or none: after an error the walker is as it was before
    /// the call (its state and stances), not part-way through the list.
    pub fn run<'a>(
        &mut self,
        commands: impl IntoIterator<Item = &'a StepCommand>,
    ) -> Result<(), ModelError> {
        let (state, taken) = (self.state, self.stances.len());
        for c in commands {
            if let Err(e) = self.step(c) {
                self.state = state;
                self.stances.truncate(taken);
                return Err(e);
            }
        }
        Ok(())
    }

    /// The state `tau` (fraction of the stance, in `[0, 1]`) into stance `stance`.
    pub fn state_during(&self, stance: &Stance, tau: f64) -> BodyState {
        let body = self.body;
        let c = stance.command;
        let len = body.leg_length;
        let unit_speed = c.frequency * len;
        let gamma = c.torque / (body.mass * unit_speed * unit_speed);
        let m = motion_with_sweep(
            stance.w_start / unit_speed,
            gamma,
            body.kappa,
            tau,
            body.sweep,
        );
        let sense = -c.leg.sign();
        let radial0 = (stance.start.position - stance.foot) * (1.0 / len);
        let radial = radial0.rotated(sense * m.angle);
        let t = tau / c.frequency;
        let spin = c.leg.sign() * c.torque / body.inertia;
        BodyState {
            time: stance.start.time + t,
            position: stance.foot + radial * len,
            velocity: radial.perp() * (sense * m.speed * unit_speed),
            heading: stance.start.heading + stance.start.heading_rate * t + 0.5 * spin * t * t,
            heading_rate: stance.start.heading_rate + spin * t,
        }
    }

    /// The leg angle `alpha` of the stance leg relative to the body at `tau` into `stance`:
    /// `alpha0` minus the angle swept, corrected for the body's own turn.
    pub fn stance_leg_angle(&self, stance: &Stance, tau: f64) -> f64 {
        let st = self.state_during(stance, tau);
        leg_angle_in_body(stance.command.leg, stance.foot - st.position, st.heading)
    }

    /// Samples the motion at `per_stance` points per stance (plus the final state).
    ///
    /// The swing leg is massless and is only drawn: it moves linearly in angle from its lift-off
    /// angle to its next touchdown angle over the stance of the other leg.
    pub fn sample(&self, per_stance: usize) -> Vec<MotionSample> {
        let per = per_stance.max(1);
        let mut out = Vec::with_capacity(self.stances.len() * per + 1);
        let mut work = 0.0;
        // Last known angle of each leg: [left, right].
        let mut last_angle = [f64::NAN, f64::NAN];
        for (i, st) in self.stances.iter().enumerate() {
            let leg = st.command.leg;
            let other = leg.other();
            let idx = |l: Leg| if l == Leg::Left { 0 } else { 1 };
            let next_other = self.stances[i + 1..]
                .iter()
                .find(|s| s.command.leg == other)
                .map(|s| s.command.alpha0);
            let swing_from = if last_angle[idx(other)].is_nan() {
                next_other.unwrap_or(st.command.alpha0)
            } else {
                last_angle[idx(other)]
            };
            let swing_to = if self.stances.get(i + 1).map(|s| s.command.leg) == Some(other) {
                next_other.unwrap_or(swing_from)
            } else {
                swing_from
            };
            for k in 0..per {
                let tau = k as f64 / per as f64;
                out.push(self.sample_at(st, tau, work, swing_from, swing_to));
            }
            work += st.torque_work;
            last_angle[idx(leg)] = self.stance_leg_angle(st, 1.0);
            last_angle[idx(other)] = swing_to;
        }
        if let Some(st) = self.stances.last() {
            let s = self.sample_at(
                st,
                1.0,
                work - st.torque_work,
                last_angle[if st.command.leg == Leg::Left { 1 } else { 0 }],
                last_angle[if st.command.leg == Leg::Left { 1 } else { 0 }],
            );
            out.push(s);
        }
        out
    }

    fn sample_at(
        &self,
        st: &Stance,
        tau: f64,
        work_before: f64,
        swing_from: f64,
        swing_to: f64,
    ) -> MotionSample {
        let s = self.state_during(st, tau);
        let stance_angle = leg_angle_in_body(st.command.leg, st.foot - s.position, s.heading);
        let swing_angle = swing_from + (swing_to - swing_from) * tau;
        let (alpha_left, alpha_right) = match st.command.leg {
            Leg::Left => (stance_angle, swing_angle),
            Leg::Right => (swing_angle, stance_angle),
        };
        let body = self.body;
        let unit_speed = st.command.frequency * body.leg_length;
        let gamma = st.command.torque / (body.mass * unit_speed * unit_speed);
        let m = motion_with_sweep(st.w_start / unit_speed, gamma, body.kappa, tau, body.sweep);
        MotionSample {
            time: s.time,
            x: s.position.x,
            y: s.position.y,
            vx: s.velocity.x,
            vy: s.velocity.y,
            heading: s.heading,
            stance_leg: st.command.leg,
            alpha_left,
            alpha_right,
            foot_x: st.foot.x,
            foot_y: st.foot.y,
            kinetic_energy: kinetic(body.mass, s.velocity),
            rotational_energy: 0.5 * body.inertia * s.heading_rate * s.heading_rate,
            torque_work: work_before + st.command.torque * m.angle,
        }
    }
}

impl Walker {
    /// The sampled motion as a [`crate::metrics::GaitSeries`] (for [`crate::metrics::gait_metrics`]).
    pub fn gait_series(&self, per_stance: usize) -> crate::metrics::GaitSeries {
        let samples = self.sample(per_stance);
        crate::metrics::GaitSeries {
            time: samples.iter().map(|s| s.time).collect(),
            x: samples.iter().map(|s| s.x).collect(),
            y: samples.iter().map(|s| s.y).collect(),
            speed: samples.iter().map(|s| s.vx.hypot(s.vy)).collect(),
            alpha_left: samples.iter().map(|s| s.alpha_left).collect(),
            alpha_right: samples.iter().map(|s| s.alpha_right).collect(),
            footfalls: self.stances.iter().map(|s| [s.foot.x, s.foot.y]).collect(),
            slips: vec![0.0; self.stances.len()],
            torque_work: Some(self.stances.iter().map(|s| s.torque_work).sum()),
        }
    }
}

/// The angle of a leg vector (centre of mass to foot) relative to the body's rear centreline,
/// positive toward the leg's own side.
pub fn leg_angle_in_body(leg: Leg, leg_vector: Vec2, heading: f64) -> f64 {
    let b = leg_vector.rotated(-heading);
    (leg.sign() * b.x).atan2(-b.y)
}

/// One sample of the continuous motion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MotionSample {
    /// Time.
    pub time: f64,
    /// Centre of mass, lateral.
    pub x: f64,
    /// Centre of mass, forward.
    pub y: f64,
    /// Velocity, lateral.
    pub vx: f64,
    /// Velocity, forward.
    pub vy: f64,
    /// Heading `theta` (rad).
    pub heading: f64,
    /// The leg on the ground.
    pub stance_leg: Leg,
    /// Left leg angle relative to the body (rad).
    pub alpha_left: f64,
    /// Right leg angle relative to the body (rad).
    pub alpha_right: f64,
    /// The stance foot, lateral.
    pub foot_x: f64,
    /// The stance foot, forward.
    pub foot_y: f64,
    /// Translational kinetic energy.
    pub kinetic_energy: f64,
    /// Rotational kinetic energy `I theta'^2 / 2`.
    pub rotational_energy: f64,
    /// Work done by the torque since the start.
    pub torque_work: f64,
}

/// Constant controls, alternating legs, `steps` stances: the open-loop bipedal strategy of the paper.
pub fn alternating_commands(
    first: Leg,
    torque: f64,
    frequency: f64,
    alpha0: f64,
    steps: usize,
) -> Vec<StepCommand> {
    (0..steps)
        .map(|i| StepCommand {
            leg: Leg::alternating(first, i),
            torque,
            frequency,
            alpha0,
        })
        .collect()
}

/// The state just before the first impact of a gait at post-impact speed `v` (nondimensional) whose
/// first stance is on `first` with placement `alpha0`: the body moves perpendicular to the leg it
/// is about to put down, in that leg's drive direction, as if it came from the previous stance.
pub fn state_entering_gait(
    body: &Body,
    first: &StepCommand,
    speed: f64,
    decoupled: bool,
) -> BodyState {
    let mut state = if decoupled {
        BodyState::decoupled_start(body, 0.0, first)
    } else {
        BodyState::at_rest()
    };
    let (s, c) = first.alpha0.sin_cos();
    let radial = Vec2::new(-first.leg.sign() * s, c); // centre of mass relative to the foot
    let drive = radial.perp() * (-first.leg.sign());
    state.velocity = drive * speed;
    state
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::{ImpactRule, StepMap};

    fn run_alternating(alpha0: f64, gamma: f64, v0: f64, steps: usize) -> Walker {
        let body = Body::unit(0.5).unwrap();
        let cmds = alternating_commands(Leg::Right, gamma, 1.0, alpha0, steps);
        let start = state_entering_gait(&body, &cmds[0], v0, true);
        let mut w = Walker::new(body, start);
        w.run(&cmds).unwrap();
        w
    }

    #[test]
    fn engine_equals_signed_step_map() {
        for &alpha0 in &[2.25, 2.15, 1.9] {
            for &gamma in &[0.0, 0.05, 0.2, 0.8, 1.4] {
                for &v0 in &[0.0, 0.4, 1.3, 2.4, 3.5] {
                    let w = run_alternating(alpha0, gamma, v0, 40);
                    let map = StepMap {
                        impact: ImpactRule::Signed,
                        ..StepMap::ideal(alpha0, gamma).unwrap()
                    };
                    // Step by step: the map applied to the engine's previous speed (a chaotic
                    // orbit would amplify rounding if whole trajectories were compared).
                    let mut v = v0;
                    for st in &w.stances {
                        assert!(
                            (st.w_start - v).abs() < 1e-12,
                            "alpha0={alpha0} gamma={gamma} v0={v0}: {} vs {v}",
                            st.w_start
                        );
                        v = map.next(st.w_start);
                    }
                }
            }
        }
    }

    #[test]
    fn a_run_that_fails_leaves_the_walker_as_it_was() {
        let mut w = run_alternating(2.25, 0.3, 1.0, 3);
        let (state, stances) = (w.state, w.stances.clone());
        let good = alternating_commands(Leg::Right, 0.3, 1.0, 2.25, 2);
        // A frequency so small that the stance's gamma overflows: refused by the engine.
        let bad = StepCommand {
            frequency: 1e-300,
            ..good[1]
        };
        let e = w.run(&[good[0], bad]).unwrap_err().to_string();
        assert!(e.contains("expected a stance that stays finite"), "{e}");
        assert_eq!((w.state, &w.stances), (state, &stances));
        w.run(&good).unwrap();
        assert_eq!(w.stances.len(), 5);
    }

    #[test]
    fn a_start_from_outside_is_bounded() {
        assert_eq!(BodyState::at_rest().validate(), Ok(()));
        let fast = BodyState {
            heading_rate: 1e300,
            ..BodyState::at_rest()
        };
        assert_eq!(
            fast.validate().unwrap_err().to_string(),
            "invalid heading_rate = 1e300: expected a finite number in [-1e4, 1e4]"
        );
        let far = BodyState {
            position: Vec2::new(0.0, -2e9),
            ..BodyState::at_rest()
        };
        assert!(far
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("invalid position.y"));
    }

    #[test]
    fn a_stance_whose_rotational_energy_overflows_is_refused() {
        // Inertia 1e-300 under torque 1e6: every state value is finite, but the rotational
        // energy 0.5 I w^2 that `sample` reports was infinite.
        let body = Body::new(1e300, 1e-300, 1e-100, 0.0).unwrap();
        let mut w = Walker::new(body, BodyState::at_rest());
        let c = alternating_commands(Leg::Right, 1e6, 1.0, 2.25, 5);
        let e = w.run(&c).unwrap_err().to_string();
        assert!(e.contains("expected a stance that stays finite"), "{e}");
        assert!(w.stances.is_empty());
        // The same body under a moderate torque walks, and every sample is finite.
        w.run(&alternating_commands(Leg::Right, 1e-200, 1.0, 2.25, 5))
            .unwrap();
        for s in w.sample(10) {
            assert!(s.rotational_energy.is_finite() && s.kinetic_energy.is_finite());
        }
    }

    #[test]
    fn leg_names() {
        crate::assert_names_round_trip!(Leg, "leg");
        assert_eq!(format!("{:>6}|", Leg::Left), "  left|");
    }

    #[test]
    fn heading_returns_to_zero_when_decoupled() {
        let w = run_alternating(2.25, 0.3, 0.5, 20);
        for st in &w.stances {
            assert!(st.end.heading.abs() < 1e-12);
        }
    }
}
