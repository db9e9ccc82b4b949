//! The leg drive: a brushed DC gearmotor (paper Methods: "two 6V DC motors (pololu 50:1 micro metal
//! gear motor medium power)" driven by a MAX14870 whose supply voltage sets the torque).
//!
//! The standard model of a permanent-magnet DC motor behind a gearbox of ratio `N` and efficiency
//! `eta`, with armature resistance `R`, back-EMF constant `Ke` (= torque constant `Kt` in SI units)
//! and a Coulomb friction torque `Tf` inside the motor (inductance is irrelevant at the rig's
//! ~1 Hz switching: the electrical time constant is well below a millisecond):
//!
//! `I = (V - Ke N omega) / R`,  `T_out = eta N (Kt I - Tf)`,
//!
//! `omega` the output-shaft (leg) speed. Hence the straight torque-speed line
//! `T_out(V, omega) = T_stall(V) (1 - omega / omega_0(V))` with
//! `T_stall(V) = eta N Kt (V / R - I_0)` and `omega_0(V) = (V - R I_0) / (Ke N)`, `I_0 = Tf / Kt` the
//! no-load current. The four constants come from the four datasheet numbers at the rated voltage
//! (stall current `I_s`, no-load current `I_0`, no-load speed, stall torque):
//! `R = V_r / I_s`, `Ke = (V_r - R I_0) / (N omega_0)`, `eta = T_s / (N Kt (I_s - I_0))`, so the model
//! reproduces the datasheet's stall torque and no-load speed exactly at `V_r`.

use crate::RobotError;
use serde::{Deserialize, Serialize};

/// One kilogram-force centimetre in newton metres.
pub const KGF_CM: f64 = 0.0980665;

/// Datasheet numbers of a gearmotor at its rated voltage (output-shaft quantities).
///
/// Defaults: the Pololu 50:1 Micro Metal Gearmotor MP 6V named in the paper's Methods. The gear
/// ratio is Pololu's exact 51.45:1 for its "50:1" gearbox. The docs search available to this
/// project returned the neighbouring rows of Pololu's micro metal gearmotor table (LP 6V 50:1:
/// 270 RPM, 0.44 kg cm, 0.36 A stall; HP 6V 50:1: 625 RPM, about 15 oz in = 1.08 kg cm, 1.6 A) but
/// not the MP row, so the MP values below are ASSUMED, placed between LP and HP as the MP winding
/// is: 420 RPM no-load, 0.04 A no-load, 0.67 A stall, 0.60 kg cm stall torque (a gearbox
/// efficiency of about 0.74 follows, like the HP row's 0.8). Override them in the TOML config.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MotorSpec {
    /// Rated (datasheet) voltage `V_r` (V).
    pub rated_voltage: f64,
    /// Gear ratio `N` (motor turns per output turn).
    pub gear_ratio: f64,
    /// No-load output speed at the rated voltage (RPM).
    pub no_load_rpm: f64,
    /// No-load current at the rated voltage (A).
    pub no_load_current: f64,
    /// Stall current at the rated voltage (A).
    pub stall_current: f64,
    /// Stall torque at the output shaft at the rated voltage (kg cm, as datasheets give it).
    pub stall_torque_kgcm: f64,
    /// Whether the back-EMF acts. `false` (default) makes the torque `T_stall(V)` whatever the leg
    /// speed: an ideal torque source, the paper's reading that the voltage sets the torque.
    /// `true` is the voltage-driven motor line; with these datasheet numbers `gamma ~ 0.1` needs
    /// about 0.4-0.6 V, where the motor's no-load speed is close to the leg's and the torque falls
    /// by about 0.46 `gamma` per radian-per-stance of leg speed, which makes the leg a speed source
    /// (docs/robot.md).
    pub back_emf: bool,
}

impl Default for MotorSpec {
    fn default() -> Self {
        MotorSpec {
            rated_voltage: 6.0,
            gear_ratio: 51.45,
            no_load_rpm: 420.0,
            no_load_current: 0.04,
            stall_current: 0.67,
            stall_torque_kgcm: 0.60,
            back_emf: false,
        }
    }
}

/// The motor's electrical and mechanical constants derived from a [`MotorSpec`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DcGearmotor {
    /// The datasheet numbers.
    pub spec: MotorSpec,
    /// Armature resistance `R` (ohm).
    pub resistance: f64,
    /// Back-EMF constant `Ke` = torque constant `Kt` at the motor shaft (V s/rad = N m/A).
    pub k_motor: f64,
    /// Gearbox efficiency `eta`.
    pub efficiency: f64,
}

impl DcGearmotor {
    /// Derives the constants; errors if the datasheet numbers are inconsistent.
    ///
    /// ```
    /// use benthic_robot::motor::{DcGearmotor, MotorSpec};
    /// let m = DcGearmotor::new(MotorSpec::default()).unwrap();
    /// // The datasheet's stall torque and no-load speed come back at the rated voltage.
    /// assert!((m.stall_torque(6.0) - 0.60 * benthic_robot::motor::KGF_CM).abs() < 1e-12);
    /// assert!((m.no_load_speed(6.0) - 420.0 * std::f64::consts::PI / 30.0).abs() < 1e-9);
    /// ```
    pub fn new(spec: MotorSpec) -> Result<Self, RobotError> {
        let pos = |name: &'static str, v: f64| crate::config::positive(name, v).map(|()| v);
        pos("motor.rated_voltage", spec.rated_voltage)?;
        pos("motor.gear_ratio", spec.gear_ratio)?;
        pos("motor.no_load_rpm", spec.no_load_rpm)?;
        pos("motor.stall_current", spec.stall_current)?;
        pos("motor.stall_torque_kgcm", spec.stall_torque_kgcm)?;
        if !(spec.no_load_current.is_finite()
            && spec.no_load_current >= 0.0
            && spec.no_load_current < spec.stall_current)
        {
            return Err(RobotError::invalid(
                "motor.no_load_current",
                spec.no_load_current,
                "a current in [0, stall_current) A",
            ));
        }
        let resistance = spec.rated_voltage / spec.stall_current;
        let omega0 = spec.no_load_rpm * std::f64::consts::PI / 30.0;
        let k_motor =
            (spec.rated_voltage - resistance * spec.no_load_current) / (spec.gear_ratio * omega0);
        let efficiency = spec.stall_torque_kgcm * KGF_CM
            / (spec.gear_ratio * k_motor * (spec.stall_current - spec.no_load_current));
        if !(efficiency > 0.0 && efficiency <= 1.0) {
            return Err(RobotError::invalid(
                "motor.stall_torque_kgcm",
                spec.stall_torque_kgcm,
                &format!(
                    "a stall torque that gives a gearbox efficiency in (0, 1] (got {efficiency:.3})"
                ),
            ));
        }
        Ok(DcGearmotor {
            spec,
            resistance,
            k_motor,
            efficiency,
        })
    }

    /// Stall torque at the output at supply voltage `v` (N m): `eta N Kt (V/R - I_0)`, 0 below the
    /// voltage that only overcomes the motor's friction.
    pub fn stall_torque(&self, v: f64) -> f64 {
        let n = self.spec.gear_ratio;
        (self.efficiency * n * self.k_motor * (v / self.resistance - self.spec.no_load_current))
            .max(0.0)
    }

    /// No-load output speed at supply voltage `v` (rad/s): `(V - R I_0) / (Ke N)`.
    pub fn no_load_speed(&self, v: f64) -> f64 {
        ((v - self.resistance * self.spec.no_load_current) / (self.k_motor * self.spec.gear_ratio))
            .max(0.0)
    }

    /// Slope `-dT/domega` of the torque-speed line (N m s/rad), the same at every voltage:
    /// `eta N^2 Kt Ke / R`; zero without back-EMF.
    pub fn torque_speed_slope(&self) -> f64 {
        if !self.spec.back_emf {
            return 0.0;
        }
        let n = self.spec.gear_ratio;
        self.efficiency * n * n * self.k_motor * self.k_motor / self.resistance
    }

    /// Output torque (N m) at supply voltage `v` and leg speed `omega >= 0` (rad/s) in the drive
    /// direction: `T_stall(V) - slope * omega`, not below 0 (the driver does not brake: a leg
    /// running faster than the motor's no-load speed gets no torque).
    pub fn torque(&self, v: f64, omega: f64) -> f64 {
        (self.stall_torque(v) - self.torque_speed_slope() * omega.max(0.0)).max(0.0)
    }

    /// The leg speed at which the motor delivers `torque` at voltage `v` (rad/s): the inverse of
    /// [`DcGearmotor::torque`]; infinite without back-EMF (an ideal torque source runs away when
    /// unloaded).
    pub fn speed_at_torque(&self, v: f64, torque: f64) -> f64 {
        let slope = self.torque_speed_slope();
        if slope == 0.0 {
            return f64::INFINITY;
        }
        ((self.stall_torque(v) - torque) / slope).max(0.0)
    }

    /// The supply voltage at which the motor delivers `torque` (N m) at leg speed `omega` (rad/s):
    /// the closed-form inverse `V = R (T / (eta N Kt) + I_0) + Ke N omega`.
    pub fn voltage_for(&self, torque: f64, omega: f64) -> f64 {
        let n = self.spec.gear_ratio;
        let emf = if self.spec.back_emf {
            self.k_motor * n * omega.max(0.0)
        } else {
            0.0
        };
        self.resistance
            * (torque / (self.efficiency * n * self.k_motor) + self.spec.no_load_current)
            + emf
    }

    /// Armature current (A) at voltage `v` and leg speed `omega`.
    pub fn current(&self, v: f64, omega: f64) -> f64 {
        let emf = if self.spec.back_emf {
            self.k_motor * self.spec.gear_ratio * omega.max(0.0)
        } else {
            0.0
        };
        (v - emf) / self.resistance
    }
}
