//! One trial on the rig: the rig's parts layered on [`benthic_model::engine::Walker::step`].
//!
//! Each leg switch `i` (every `1/f` s) goes:
//!
//! 1. **Servo delay** `d`: both feet are up; the body coasts, slowed by the bearing (net of the
//!    tilt). The new stance lasts `t_s = 1/f - d`.
//! 2. **Touchdown angle**: the commanded `alpha0`, never past the front stop, short of it by a
//!    one-sided random amount (`noise.touchdown_sd`), and short of it if the swing leg, driven
//!    unloaded at the motor's no-load speed, could not get back in time.
//! 3. **Impact**: a probe copy of the walker takes the stance with zero torque; its post-impact
//!    tangential speed `w0` is the engine's own impact (no second copy of the impact law).
//! 4. **Motor torque**: the DC-motor line `T = A - B omega` ([`crate::motor`]) at the stance's
//!    mean leg speed `omega = w0/L + T t_s / (2 m L^2)` (the ideal stance's mean sweep rate, heading
//!    locked), solved for `T` in closed form: `T = (A - B w0/L) / (1 + B t_s / (2 m L^2))`. Why the
//!    mean: the engine takes one constant torque per stance, and the mean speed makes the torque's
//!    work over the stance equal to that of the linear torque-speed law to first order.
//! 5. **Bearing and tilt**: the rod carries a constant force `m (g sin(tilt) - a_f sgn(v_y))` along
//!    `y`; its moment about the foot, with the drive direction taken at mid-stance, is added to the
//!    motor torque. If friction wins (the sum is negative) the body is held while at rest
//!    (static friction) and otherwise runs the stance with no torque and loses the rest as a
//!    deceleration at the end of the stance. Why a torque: the body moves on the circle about the
//!    foot, so only the force's tangential part can act, and as a torque the engine integrates it
//!    exactly with the stance's closed forms.
//! 6. **Pads**: the foot must supply the tangential force `T/L` and the centripetal force
//!    `m w^2 / L` (largest at the end of the stance). If their resultant exceeds `mu_s N` the pad
//!    slides: the torque reaching the body is capped at what kinetic friction leaves after the
//!    centripetal part, `L sqrt((mu_k N)^2 - (m w^2/L)^2)`, and the foot slides back by `L` times the
//!    angle the leg turns (at the motor's speed for that torque, at most to the stop) beyond the
//!    angle the body swept. The slip is a displacement of the foot, reported per step; the body's
//!    motion is the engine's circle with the capped torque.
//! 7. **Stops**: with the heading locked the leg's angle to the body is `alpha0 - s`, so the rear
//!    stop caps the swept angle at `alpha0 - alpha_min`. If the stance would sweep more, it is cut
//!    (by bisection on [`benthic_model::stance::motion`]) where the leg meets the stop: the engine
//!    runs that shorter stance, and for the rest of the switching period the locked leg drags its
//!    pad (kinetic friction, reported as slip), or, with pads off, holds the body still.
//! 8. The engine's step with the resulting [`StepCommand`]; with `heading_locked` the bar resets
//!    the heading to 0 after it.
//!
//! With stops, pads, bearing, delay and noise off, an ideal torque source and a free heading, every
//! stance is exactly the engine's stance for the commands of
//! [`benthic_model::engine::alternating_commands`] (tested bit for bit).

use crate::config::RigConfig;
use crate::motor::DcGearmotor;
use crate::{RobotError, GRAVITY};
use benthic_model::engine::{state_entering_gait, Body, BodyState, Leg, StepCommand, Walker};
use benthic_model::stance::motion;
use benthic_model::vec2::Vec2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

/// How a trial starts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", tag = "kind")]
pub enum Start {
    /// At rest, both legs at the front stop.
    Rest,
    /// Pushed to a nondimensional speed (`v / (f L)`) perpendicular to the first stance leg.
    Flying {
        /// The initial nondimensional speed.
        speed: f64,
    },
}

impl Start {
    /// `"rest"` or `"flying"`.
    pub fn kind(&self) -> &'static str {
        match self {
            Start::Rest => "rest",
            Start::Flying { .. } => "flying",
        }
    }
    /// The initial nondimensional speed.
    pub fn speed(&self) -> f64 {
        match self {
            Start::Rest => 0.0,
            Start::Flying { speed } => *speed,
        }
    }
}

/// What the rig did in one stance.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StanceRecord {
    /// Stance index (0: the first touchdown; stance `k >= 1` starts with leg transition `k`).
    pub index: usize,
    /// The stance leg.
    pub leg: Leg,
    /// Touchdown time (s).
    pub touchdown_time: f64,
    /// Touchdown angle (rad).
    pub alpha_touchdown: f64,
    /// Post-impact nondimensional speed `w0 / (f L)`.
    pub post_impact_speed: f64,
    /// Motor torque at the stance's mean leg speed (N m).
    pub motor_torque: f64,
    /// Torque the engine applied (motor plus bearing and tilt, capped by the pads) (N m).
    pub torque: f64,
    /// `torque / (m f^2 L^2)`.
    pub gamma: f64,
    /// Angle swept by the body round the foot (rad).
    pub swept_angle: f64,
    /// The leg reached the rear stop.
    pub stop_hit: bool,
    /// The pad slid (force limit exceeded).
    pub pad_slipped: bool,
    /// Foot displacement over the stance (m): pad slip plus drag at the stop.
    pub slip: f64,
}

/// A piece of the trajectory.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub enum Segment {
    /// Engine stance `index` of the walker.
    Stance {
        /// Index into the walker's stances.
        index: usize,
    },
    /// Straight-line coasting (servo delay, drag at a stop).
    Coast {
        /// Start time (s).
        t0: f64,
        /// End time (s).
        t1: f64,
        /// Position at `t0`.
        p0: Vec2,
        /// Velocity at `t0`.
        v0: Vec2,
        /// Deceleration along the motion (m/s^2; negative accelerates).
        decel: f64,
    },
}

/// A camera frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Frame {
    /// Time (s).
    pub time: f64,
    /// True centre of mass (m).
    pub x: f64,
    /// True centre of mass (m).
    pub y: f64,
    /// Tracked (noisy) centre of mass (m).
    pub x_tracked: f64,
    /// Tracked (noisy) centre of mass (m).
    pub y_tracked: f64,
    /// Over the plate.
    pub in_view: bool,
}

/// A finished trial.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trial {
    /// Supply voltage (V).
    pub voltage: f64,
    /// The start.
    pub start: Start,
    /// Transitions asked for.
    pub steps: usize,
    /// The engine with every stance.
    pub walker: Walker,
    /// What the rig did per stance.
    pub stances: Vec<StanceRecord>,
    /// The trajectory's pieces in time order.
    pub segments: Vec<Segment>,
    /// Camera frames.
    pub frames: Vec<Frame>,
    /// The transition whose speed was measured: the `steps`-th or the last in view.
    pub measured_transition: Option<usize>,
    /// Nondimensional speed after it, from the camera (straight-line fit over `fit_frames`).
    pub measured_speed: Option<f64>,
    /// The engine's post-impact nondimensional speed at that transition.
    pub true_speed: Option<f64>,
}

impl Trial {
    /// Mean `gamma` the engine applied over stances `1..=measured_transition` (the motor's
    /// delivered torque net of the bearing, after pad limits).
    pub fn mean_gamma(&self) -> f64 {
        let k = self
            .measured_transition
            .unwrap_or(self.stances.len().saturating_sub(1));
        let s: Vec<f64> = self.stances[..=k.min(self.stances.len() - 1)]
            .iter()
            .map(|s| s.gamma)
            .collect();
        s.iter().sum::<f64>() / s.len() as f64
    }
    /// Total foot slip over the measured stances, in leg lengths.
    pub fn slip_per_step(&self, leg_length: f64) -> f64 {
        let k = self.measured_transition.unwrap_or(0).max(1);
        let n = k.min(self.stances.len());
        self.stances[..n].iter().map(|s| s.slip).sum::<f64>() / (n as f64 * leg_length)
    }
    /// Largest slip of one step, in leg lengths.
    pub fn max_slip(&self, leg_length: f64) -> f64 {
        self.stances.iter().map(|s| s.slip).fold(0.0, f64::max) / leg_length
    }
    /// Number of stances that hit the rear stop.
    pub fn stop_hits(&self) -> usize {
        self.stances.iter().filter(|s| s.stop_hit).count()
    }

    /// The true centre of mass at time `t` (s).
    pub fn position_at(&self, t: f64) -> Vec2 {
        self.position_from(t, &mut 0)
    }

    /// [`Trial::position_at`] from segment `*from` on, leaving `*from` at the segment that holds
    /// `t`: for increasing times (the camera's frames) the whole trial is one pass over its
    /// segments, not one per frame (which made a trial of 10^4 steps take minutes).
    fn position_from(&self, t: f64, from: &mut usize) -> Vec2 {
        while let Some(seg) = self.segments.get(*from) {
            match *seg {
                Segment::Stance { index } => {
                    let st = &self.walker.stances[index];
                    if t <= st.end.time {
                        let dur = st.end.time - st.start.time;
                        let tau = ((t - st.start.time) / dur).clamp(0.0, 1.0);
                        return self.walker.state_during(st, tau).position;
                    }
                }
                Segment::Coast {
                    t0,
                    t1,
                    p0,
                    v0,
                    decel,
                } => {
                    if t <= t1 {
                        return coast_position(p0, v0, decel, (t - t0).max(0.0));
                    }
                }
            }
            *from += 1;
        }
        self.walker.state.position
    }
}

/// Where a body coasting from `p0` at `v0` with deceleration `decel` along its motion is after `dt`.
fn coast_position(p0: Vec2, v0: Vec2, decel: f64, dt: f64) -> Vec2 {
    let s0 = v0.norm();
    if s0 == 0.0 {
        return p0;
    }
    let dir = v0 * (1.0 / s0);
    let dist = if decel > 0.0 {
        let t_stop = s0 / decel;
        let t = dt.min(t_stop);
        s0 * t - 0.5 * decel * t * t
    } else {
        s0 * dt - 0.5 * decel * dt * dt
    };
    p0 + dir * dist
}

/// The rig: configuration, motor and the engine's body.
#[derive(Debug, Clone, PartialEq)]
pub struct Rig {
    /// The configuration.
    pub config: RigConfig,
    /// The leg motor.
    pub motor: DcGearmotor,
    /// The engine's body (SI units, no fluid drag: the paper ignores drag for the robot).
    pub body: Body,
}

impl Rig {
    /// Validates the configuration and builds the parts.
    pub fn new(config: RigConfig) -> Result<Self, RobotError> {
        config.validate()?;
        let motor = DcGearmotor::new(config.motor)?;
        let b = &config.body;
        let body = Body::new(b.mass, b.inertia, b.leg_length, 0.0)?;
        Ok(Rig {
            config,
            motor,
            body,
        })
    }

    /// The leg speed (rad/s) at which the supply voltage is set to give the target `gamma`:
    /// `reference_sweep * f`, the sweep defaulting to the zero-cost gait's `2 alpha0 - pi`.
    pub fn reference_leg_speed(&self) -> f64 {
        let a0 = self.config.body.alpha_touchdown;
        let s = self
            .config
            .protocol
            .reference_sweep
            .unwrap_or((2.0 * a0 - std::f64::consts::PI).max(0.0));
        s * self.config.body.switching_frequency
    }

    /// The supply voltage for a target `gamma` (the inverse of the motor line at the reference leg
    /// speed).
    pub fn voltage_for_gamma(&self, gamma: f64) -> f64 {
        self.motor.voltage_for(
            gamma * self.config.torque_unit(),
            self.reference_leg_speed(),
        )
    }

    /// The nondimensional torque the motor gives at voltage `v` and leg speed `omega` (rad/s).
    pub fn gamma_at(&self, v: f64, omega: f64) -> f64 {
        self.motor.torque(v, omega) / self.config.torque_unit()
    }

    /// The net deceleration of a coasting body along its motion from the bearing and the tilt.
    fn bearing_decel(&self, velocity: Vec2) -> f64 {
        let b = &self.config.bearing;
        if !b.enabled {
            return 0.0;
        }
        let s = velocity.norm();
        if s == 0.0 {
            return 0.0;
        }
        let tilt = GRAVITY * b.tilt_deg.to_radians().sin();
        // Friction opposes the motion along the rod (y); the tilt pulls along +y.
        let uy = velocity.y / s;
        b.friction_decel * uy.abs() - tilt * uy
    }

    /// The start state of a trial.
    fn start_state(&self, start: Start, first: &StepCommand) -> BodyState {
        let decoupled = !self.config.body.heading_locked;
        match start {
            Start::Rest => {
                if decoupled {
                    BodyState::decoupled_start(&self.body, 0.0, first)
                } else {
                    BodyState::at_rest()
                }
            }
            Start::Flying { speed } => state_entering_gait(
                &self.body,
                first,
                speed * self.config.speed_unit(),
                decoupled,
            ),
        }
    }

    /// Runs one trial of `steps` leg transitions (`steps + 1` stances, fewer if the robot leaves
    /// the camera's view) at supply voltage `voltage`; `seed` drives the torque, touchdown and
    /// camera noise.
    pub fn run_trial(
        &self,
        voltage: f64,
        start: Start,
        steps: usize,
        seed: u64,
    ) -> Result<Trial, RobotError> {
        if !(voltage.is_finite() && voltage >= 0.0) {
            return Err(RobotError::invalid(
                "voltage",
                voltage,
                "a finite voltage >= 0",
            ));
        }
        let cfg = &self.config;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut normal = || -> f64 { StandardNormal.sample(&mut rng) };
        let m = cfg.body.mass;
        let len = cfg.body.leg_length;
        let f = cfg.body.switching_frequency;
        let delay = cfg.servo.delay;
        let t_switch = 1.0 / f;
        let (t_stance, f_stance) = if delay == 0.0 {
            (t_switch, f)
        } else {
            (t_switch - delay, 1.0 / (t_switch - delay))
        };
        let back_emf = cfg.motor.back_emf;
        let first = cfg.body.first_leg;
        let first_cmd = StepCommand {
            leg: first,
            torque: self.motor.stall_torque(voltage),
            frequency: f_stance,
            alpha0: cfg.body.alpha_touchdown,
        };
        let start_state = self.start_state(start, &first_cmd);
        let y0 = start_state.position.y;
        let mut walker = Walker::new(self.body, start_state);
        let mut records = Vec::new();
        let mut segments = Vec::new();
        // Per leg [left, right]: (angle to the body at lift-off, lift-off time).
        let mut lifted: [Option<(f64, f64)>; 2] = [None, None];
        let idx = |l: Leg| usize::from(l == Leg::Right);
        let tilt = GRAVITY * cfg.bearing.tilt_deg.to_radians().sin();
        let plate_end = cfg.camera.plate_length - cfg.camera.start_offset;
        for i in 0..=steps {
            let leg = Leg::alternating(first, i);
            // 1. Servo delay.
            if delay > 0.0 {
                let decel = self.bearing_decel(walker.state.velocity);
                push_coast(&mut walker.state, &mut segments, delay, decel);
            }
            // 2. Touchdown angle.
            let mut alpha = cfg.body.alpha_touchdown;
            if cfg.stops.enabled {
                alpha = alpha.min(cfg.stops.alpha_max);
            }
            if back_emf {
                if let Some((a_lift, t_lift)) = lifted[idx(leg)] {
                    let reach =
                        a_lift + self.motor.no_load_speed(voltage) * (walker.state.time - t_lift);
                    alpha = alpha.min(reach);
                }
            }
            let jitter = cfg.noise.touchdown_sd * normal();
            alpha -= jitter.abs();
            let alpha_floor = if cfg.stops.enabled {
                cfg.stops.alpha_min + 1e-3
            } else {
                1e-3
            };
            alpha = alpha.max(alpha_floor);
            if cfg.body.heading_locked {
                walker.state.heading = 0.0;
                walker.state.heading_rate = 0.0;
            }
            // 3. The engine's impact, by a zero-torque probe.
            let probe_cmd = StepCommand {
                leg,
                torque: 0.0,
                frequency: f_stance,
                alpha0: alpha,
            };
            let mut probe = Walker::new(self.body, walker.state);
            let ps = probe.step(&probe_cmd)?;
            let w0 = ps.w_start;
            let sense = -leg.sign();
            let radial0 = (ps.start.position - ps.foot) * (1.0 / len);
            let drive0 = radial0.perp() * sense;
            // 4. Motor torque at the stance's mean leg speed.
            let torque_noise = (1.0 + cfg.noise.torque_sd * normal()).max(0.0);
            let a_m = self.motor.stall_torque(voltage) * torque_noise;
            let b_m = self.motor.torque_speed_slope();
            let motor_torque = if b_m == 0.0 {
                a_m
            } else {
                ((a_m - b_m * w0.max(0.0) / len) / (1.0 + b_m * t_stance / (2.0 * m * len * len)))
                    .max(0.0)
            };
            let unit = len / t_stance; // engine's speed unit for this stance
            let w_nd = w0 / unit;
            let g_nd = |t: f64| t / (m * unit * unit);
            // 5. Bearing and tilt as a moment about the foot at mid-stance.
            let mut torque = motor_torque;
            let mut residual = 0.0;
            if cfg.bearing.enabled {
                let s_est = motion(w_nd, g_nd(motor_torque), 0.0, 1.0).angle;
                let drive_mid = drive0.rotated(sense * 0.5 * s_est);
                let a_y = tilt - cfg.bearing.friction_decel * drive_mid.y.signum();
                let t_ext = m * len * a_y * drive_mid.y;
                let net = motor_torque + t_ext;
                torque = net.max(0.0);
                // Friction that beats the drive only slows a moving body.
                if net < 0.0 && w0 > 0.0 {
                    residual = -net;
                }
            }
            // 6. Pads.
            let mut pad_slipped = false;
            if cfg.pads.enabled {
                let w_end = motion(w_nd, g_nd(torque), 0.0, 1.0).speed * unit;
                let centripetal = m * w_end * w_end / len;
                let need = (torque / len).hypot(centripetal);
                if need > cfg.pads.mu_static * cfg.pads.normal_force {
                    pad_slipped = true;
                    let fk = cfg.pads.mu_kinetic * cfg.pads.normal_force;
                    let tangential = (fk * fk - centripetal * centripetal).max(0.0).sqrt();
                    torque = torque.min(len * tangential);
                }
            }
            // 7. Stops.
            let cap = if cfg.stops.enabled {
                alpha - cfg.stops.alpha_min
            } else {
                f64::INFINITY
            };
            let full = motion(w_nd, g_nd(torque), 0.0, 1.0);
            let mut tau_c = 1.0;
            let stop_hit = full.angle > cap;
            if stop_hit {
                let (mut lo, mut hi) = (0.0, 1.0);
                for _ in 0..60 {
                    let mid = 0.5 * (lo + hi);
                    if motion(w_nd, g_nd(torque), 0.0, mid).angle > cap {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                tau_c = lo.max(1e-9);
            }
            let cmd = StepCommand {
                leg,
                torque,
                frequency: if stop_hit { f_stance / tau_c } else { f_stance },
                alpha0: alpha,
            };
            // 8. The engine.
            let st = walker.step(&cmd)?;
            segments.push(Segment::Stance {
                index: walker.stances.len() - 1,
            });
            let dur = tau_c * t_stance;
            if residual > 0.0 {
                let dv = residual / (m * len) * dur;
                let s = walker.state.velocity.norm();
                let k = if s > 0.0 {
                    ((s - dv) / s).max(0.0)
                } else {
                    0.0
                };
                walker.state.velocity = walker.state.velocity * k;
            }
            let mut slip = 0.0;
            let mut leg_end = alpha - st.swept_angle.min(cap);
            if pad_slipped {
                let turn = if back_emf {
                    self.motor.speed_at_torque(voltage, torque) * dur
                } else {
                    f64::INFINITY
                };
                let s_leg = turn.min(cap).min(std::f64::consts::PI);
                let extra = (s_leg - st.swept_angle).max(0.0);
                slip += len * extra;
                leg_end = alpha - st.swept_angle.max(s_leg);
            }
            if stop_hit {
                leg_end = alpha - cap;
                let rest = (1.0 - tau_c) * t_stance;
                if cfg.pads.enabled {
                    let decel = cfg.pads.mu_kinetic * cfg.pads.normal_force / m
                        + self.bearing_decel(walker.state.velocity);
                    slip += push_coast(&mut walker.state, &mut segments, rest, decel);
                } else {
                    walker.state.velocity = Vec2::ZERO;
                    push_coast(&mut walker.state, &mut segments, rest, 0.0);
                }
            }
            if cfg.body.heading_locked {
                walker.state.heading = 0.0;
                walker.state.heading_rate = 0.0;
            }
            lifted[idx(leg)] = Some((leg_end, walker.state.time));
            records.push(StanceRecord {
                index: i,
                leg,
                touchdown_time: st.start.time,
                alpha_touchdown: alpha,
                post_impact_speed: w0 / cfg.speed_unit(),
                motor_torque,
                torque,
                gamma: torque / cfg.torque_unit(),
                swept_angle: st.swept_angle,
                stop_hit,
                pad_slipped,
                slip,
            });
            // The camera sees nothing past the plate: later transitions cannot be measured.
            if walker.state.position.y - y0 > plate_end {
                break;
            }
        }
        let mut trial = Trial {
            voltage,
            start,
            steps,
            walker,
            stances: records,
            segments,
            frames: Vec::new(),
            measured_transition: None,
            measured_speed: None,
            true_speed: None,
        };
        self.film(&mut trial, y0, &mut rng);
        Ok(trial)
    }

    /// Samples the camera frames and measures the speed after the last visible transition.
    fn film(&self, trial: &mut Trial, y0: f64, rng: &mut ChaCha8Rng) {
        let cam = &self.config.camera;
        let t_end = trial.walker.state.time;
        let t_start = trial
            .walker
            .stances
            .first()
            .map(|s| s.before.time)
            .unwrap_or(0.0);
        let dt = 1.0 / cam.fps;
        let n = ((t_end - t_start) / dt).floor() as usize + 1;
        let mut frames = Vec::with_capacity(n);
        let mut segment = 0;
        for j in 0..n {
            let t = t_start + j as f64 * dt;
            let p = trial.position_from(t, &mut segment);
            let ex: f64 = StandardNormal.sample(rng);
            let ey: f64 = StandardNormal.sample(rng);
            let along = p.y - y0 + cam.start_offset;
            frames.push(Frame {
                time: t,
                x: p.x,
                y: p.y,
                x_tracked: p.x + cam.noise * ex,
                y_tracked: p.y + cam.noise * ey,
                in_view: (0.0..=cam.plate_length).contains(&along),
            });
        }
        trial.frames = frames;
        let unit = self.config.speed_unit();
        let last = trial.steps.min(trial.stances.len().saturating_sub(1));
        for k in (1..=last).rev() {
            let tk = trial.stances[k].touchdown_time;
            let first = trial.frames.partition_point(|f| f.time < tk - 1e-12);
            let window = &trial.frames[first.min(trial.frames.len())..];
            if window.len() < cam.fit_frames {
                continue;
            }
            let window = &window[..cam.fit_frames];
            if !window.iter().all(|f| f.in_view) {
                continue;
            }
            let vx = slope(window.iter().map(|f| (f.time, f.x_tracked)));
            let vy = slope(window.iter().map(|f| (f.time, f.y_tracked)));
            trial.measured_transition = Some(k);
            trial.measured_speed = Some(vx.hypot(vy) / unit);
            trial.true_speed = Some(trial.stances[k].post_impact_speed);
            break;
        }
    }
}

/// Least-squares slope of `(t, y)` points.
fn slope(points: impl Iterator<Item = (f64, f64)> + Clone) -> f64 {
    let n = points.clone().count() as f64;
    let (st, sy) = points
        .clone()
        .fold((0.0, 0.0), |(a, b), (t, y)| (a + t, b + y));
    let (mt, my) = (st / n, sy / n);
    let (num, den) = points.fold((0.0, 0.0), |(a, b), (t, y)| {
        (a + (t - mt) * (y - my), b + (t - mt) * (t - mt))
    });
    if den > 0.0 {
        num / den
    } else {
        0.0
    }
}

/// Coasts the body for `dt` with deceleration `decel` along its motion; records the segment and
/// returns the distance travelled.
fn push_coast(state: &mut BodyState, segments: &mut Vec<Segment>, dt: f64, decel: f64) -> f64 {
    let p0 = state.position;
    let v0 = state.velocity;
    let p1 = coast_position(p0, v0, decel, dt);
    let s0 = v0.norm();
    let s1 = if s0 == 0.0 {
        0.0
    } else {
        (s0 - decel * dt).max(0.0)
    };
    segments.push(Segment::Coast {
        t0: state.time,
        t1: state.time + dt,
        p0,
        v0,
        decel,
    });
    state.position = p1;
    state.velocity = if s0 > 0.0 { v0 * (s1 / s0) } else { v0 };
    state.heading += state.heading_rate * dt;
    state.time += dt;
    (p1 - p0).norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn filming_a_long_trial_is_one_pass_over_its_segments() {
        // 10^4 steps on a plate long enough to see them all: filming looked up each of its
        // 2.3e5 frames from the first segment (2.3e9 lookups: 5 s in a release build, minutes in
        // a debug one; one pass takes 0.06 s). What is checked here is that the one pass films
        // the positions the per-frame lookup gives.
        let mut c = RigConfig::default();
        c.camera.plate_length = 1e6;
        let rig = Rig::new(c).unwrap();
        let t = rig
            .run_trial(rig.voltage_for_gamma(0.2), Start::Rest, 10_000, 3)
            .unwrap();
        assert_eq!(t.stances.len(), 10_001);
        assert!(t.frames.len() > 200_000);
        // The frames are the positions position_at gives.
        for f in t.frames.iter().step_by(997) {
            let p = t.position_at(f.time);
            assert_eq!((f.x, f.y), (p.x, p.y));
        }
    }
}
