//! Pitch control laws of an external foil controller (the `FoilController` FMU): what a
//! pitch-commanded foil (`FoilPitch::Command`) is told to do from what the ship measures.
//!
//! Per wing k, from its measured inflow angle phi (the active rule's angle, wave included, or
//! atan(hd/U) from the heave velocity alone), angle of attack alpha and pitch theta relative
//! to the hull, and the ship's roll and roll rate:
//! - **law**: the active rule theta = w phi (core seed eq. 2; second seed eq. 3.5 with the
//!   wave) or, for Naito & Isshiki's (2005, section 1.11) intermittent stall-avoiding
//!   control, no control (theta = neutral) while the angle of attack stays below its limit;
//! - **roll control** (Naito & Isshiki 2005, section 2.2: bow wings pitched with a phase
//!   difference roll the ship): a port and a starboard wing pitched antisymmetrically,
//!   theta_port -= p, theta_starboard += p, with p = kp roll + kd roll rate (a positive roll,
//!   starboard down, is opposed by less lift to port and more to starboard);
//! - **angle-of-attack limit**: the pitch is clamped so that the predicted angle of attack
//!   alpha_free + theta stays within +-limit, alpha_free being the angle the wing would meet
//!   at zero pitch relative to the hull (the pitch adds to the angle of attack one for one).
//!   The intermittent law is this clamp about a neutral pitch: it acts only beyond the limit
//!   and brings the angle back to it. alpha_free is kinematic by default, -phi - ship pitch
//!   (the quasi-steady angle of the relative inflow against the hull-fixed chord; a bow-down
//!   ship pitch turns the chord nose down), or measured, alpha - theta, which feeds the
//!   foil's own lagging circulation back into the command (it can oscillate with a fast
//!   actuator). It is predicted `lead_time_s` ahead from its rate over the last sample, to
//!   make up for the sample delay and the actuator's lag (the active rule's phi too);
//! - the command is clamped to +-`max_pitch_rad` and passed through an optional first-order
//!   filter, discretised exactly for inputs held over the step.
//!
//! The controller is sampled: each `step` takes the inputs held since the previous one.

use crate::error::{finite, in_range, invalid, non_negative, positive, Result};
use crate::ship::inflow_angle;
use crate::ship::MAX_FOIL_PITCH_RAD;

/// Number of wings a controller commands: wing 0 to port (or the only one), wing 1 to
/// starboard.
pub const CONTROLLED_WINGS: usize = 2;

/// The symmetric part of the command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PitchLaw {
    /// theta = w phi, w in [0, 1] (0 fixed, 1 feathering).
    Active { w: f64 },
    /// theta = the neutral pitch; with the angle-of-attack limit, Naito & Isshiki's
    /// intermittent stall-avoiding control.
    Intermittent,
}

/// Where the active rule's phi comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InflowSource {
    /// The measured inflow angle (FoilHull's `foil[i].inflowAngle`, the wave included).
    Measured,
    /// atan(hd / U) from the wing's heave velocity and the ship's speed (core seed eq. 2),
    /// faded out below 0.1 m/s as FoilHull's own rule.
    HeaveVelocity { speed_m_s: f64 },
}

/// Where the angle of attack at zero pitch comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FreeAngleSource {
    /// -phi - ship pitch from the measured inflow angle (a horizontal wing).
    Kinematic,
    /// alpha - theta from the measured angle of attack and pitch.
    Measured,
}

/// PD roll control through an antisymmetric pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RollControl {
    /// Antisymmetric pitch per radian of roll (rad/rad).
    pub kp: f64,
    /// Antisymmetric pitch per radian per second of roll rate (rad s/rad).
    pub kd_s: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControllerSettings {
    pub law: PitchLaw,
    pub inflow: InflowSource,
    /// The pitch of the intermittent law and the centre of the active one (rad).
    pub neutral_pitch_rad: f64,
    /// Largest |angle of attack| the command allows (rad); None: no limit (the active law
    /// only: the intermittent law needs one).
    pub angle_of_attack_limit_rad: Option<f64>,
    pub free_angle: FreeAngleSource,
    /// How far ahead phi and alpha_free are predicted (s), >= 0.
    pub lead_time_s: f64,
    pub roll: Option<RollControl>,
    /// Largest |command| (rad), in (0, `MAX_FOIL_PITCH_RAD`].
    pub max_pitch_rad: f64,
    /// Time constant of the command filter (s); 0: no filter.
    pub filter_time_constant_s: f64,
}

impl Default for ControllerSettings {
    /// The active rule of FoilHull's default wing (w = 0.5, measured inflow), no limit, no
    /// roll control, no filter.
    fn default() -> Self {
        Self {
            law: PitchLaw::Active { w: 0.5 },
            inflow: InflowSource::Measured,
            neutral_pitch_rad: 0.0,
            angle_of_attack_limit_rad: None,
            free_angle: FreeAngleSource::Kinematic,
            lead_time_s: 0.0,
            roll: None,
            max_pitch_rad: MAX_FOIL_PITCH_RAD,
            filter_time_constant_s: 0.0,
        }
    }
}

impl ControllerSettings {
    /// Checks every setting, naming the FMU parameter behind it.
    pub fn validate(&self) -> Result<()> {
        if let PitchLaw::Active { w } = self.law {
            in_range("w", w, 0.0, 1.0)?;
        }
        if let InflowSource::HeaveVelocity { speed_m_s } = self.inflow {
            non_negative("speed", speed_m_s)?;
        }
        in_range(
            "neutralPitch",
            self.neutral_pitch_rad,
            -MAX_FOIL_PITCH_RAD,
            MAX_FOIL_PITCH_RAD,
        )?;
        match (self.law, self.angle_of_attack_limit_rad) {
            (_, Some(limit)) => {
                positive("angleOfAttackLimit", limit)?;
                in_range("angleOfAttackLimit", limit, 0.0, 0.5 * std::f64::consts::PI)?;
            }
            (PitchLaw::Intermittent, None) => {
                return Err(invalid(
                    "limitAngleOfAttack",
                    0.0,
                    "the intermittent law acts only through the angle-of-attack limit",
                ))
            }
            (PitchLaw::Active { .. }, None) => {}
        }
        non_negative("leadTime", self.lead_time_s)?;
        if let Some(r) = self.roll {
            finite("roll.kp", r.kp)?;
            finite("roll.kd", r.kd_s)?;
        }
        positive("maxPitch", self.max_pitch_rad)?;
        in_range("maxPitch", self.max_pitch_rad, 0.0, MAX_FOIL_PITCH_RAD)?;
        non_negative("filterTimeConstant", self.filter_time_constant_s)?;
        Ok(())
    }
}

/// What one wing measures (rad, m/s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WingMeasurement {
    pub inflow_angle_rad: f64,
    pub normal_velocity_m_s: f64,
    pub angle_of_attack_rad: f64,
    pub pitch_rad: f64,
}

/// What the ship measures (rad, rad/s; roll starboard down, pitch bow down).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ShipMeasurement {
    pub roll_rad: f64,
    pub roll_rate_rad_s: f64,
    pub pitch_rad: f64,
}

/// The measurements of one sample.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measurements {
    pub wings: [WingMeasurement; CONTROLLED_WINGS],
    pub ship: ShipMeasurement,
}

impl Measurements {
    /// Every value must be finite: the name of the first that is not.
    pub fn validate(&self) -> Result<()> {
        for (k, w) in self.wings.iter().enumerate() {
            let n = k + 1;
            finite(&format!("wing[{n}].inflowAngle"), w.inflow_angle_rad)?;
            finite(&format!("wing[{n}].normalVelocity"), w.normal_velocity_m_s)?;
            finite(&format!("wing[{n}].angleOfAttack"), w.angle_of_attack_rad)?;
            finite(&format!("wing[{n}].pitchAngle"), w.pitch_rad)?;
        }
        finite("ship.roll", self.ship.roll_rad)?;
        finite("ship.rollRate", self.ship.roll_rate_rad_s)?;
        finite("ship.pitch", self.ship.pitch_rad)?;
        Ok(())
    }
}

/// One wing's command and how it came about.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WingCommand {
    /// The filtered pitch command relative to the hull (rad).
    pub pitch_rad: f64,
    /// The command before the filter (rad).
    pub target_rad: f64,
    /// alpha_free predicted `lead_time_s` ahead (rad).
    pub predicted_free_angle_rad: f64,
    /// Whether the angle-of-attack limit changed the command.
    pub limiting: bool,
}

/// What the law predicts of one wing: the rule's phi and the angle of attack at zero pitch
/// (rad).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct WingKinematics {
    phi: f64,
    free_angle: f64,
}

/// The controller's state: the last sample's kinematics (for their rates) and the commands.
#[derive(Debug, Clone, PartialEq)]
pub struct FoilController {
    settings: ControllerSettings,
    last: Option<[WingKinematics; CONTROLLED_WINGS]>,
    commands: [WingCommand; CONTROLLED_WINGS],
    roll_command_rad: f64,
}

impl FoilController {
    pub fn new(settings: ControllerSettings) -> Result<Self> {
        settings.validate()?;
        Ok(Self {
            settings,
            last: None,
            commands: [WingCommand::default(); CONTROLLED_WINGS],
            roll_command_rad: 0.0,
        })
    }

    /// The commands from the measurements at the start, with the filter at its target (no
    /// transient at t = 0).
    pub fn start(&mut self, m: &Measurements) -> Result<[WingCommand; CONTROLLED_WINGS]> {
        m.validate()?;
        let targets = self.targets(m, None);
        for (c, t) in self.commands.iter_mut().zip(targets) {
            *c = WingCommand {
                pitch_rad: t.target_rad,
                ..t
            };
        }
        self.last = Some(self.kinematics(m));
        Ok(self.commands)
    }

    /// One sample: the measurements held over the last `dt_s` seconds give the commands held
    /// over the next.
    pub fn step(&mut self, dt_s: f64, m: &Measurements) -> Result<[WingCommand; CONTROLLED_WINGS]> {
        positive("communicationStepSize", dt_s)?;
        m.validate()?;
        let targets = self.targets(m, Some(dt_s));
        // Exact for a target held over the step: y += (1 - exp(-dt/T)) (target - y).
        let tau = self.settings.filter_time_constant_s;
        let gain = if tau > 0.0 {
            -(-dt_s / tau).exp_m1()
        } else {
            1.0
        };
        for (c, t) in self.commands.iter_mut().zip(targets) {
            let pitch_rad = c.pitch_rad + gain * (t.target_rad - c.pitch_rad);
            *c = WingCommand { pitch_rad, ..t };
        }
        self.last = Some(self.kinematics(m));
        Ok(self.commands)
    }

    pub fn commands(&self) -> &[WingCommand; CONTROLLED_WINGS] {
        &self.commands
    }

    /// The antisymmetric (roll) part of the last commands before limits (rad, added to the
    /// starboard wing, taken from the port one).
    pub fn roll_command_rad(&self) -> f64 {
        self.roll_command_rad
    }

    /// Each wing's unfiltered command; `dt_s` the time since the last sample (None at the
    /// start: no rate yet).
    fn targets(&mut self, m: &Measurements, dt_s: Option<f64>) -> [WingCommand; CONTROLLED_WINGS] {
        let s = self.settings;
        let roll = s.roll.map_or(0.0, |r| {
            r.kp * m.ship.roll_rad + r.kd_s * m.ship.roll_rate_rad_s
        });
        self.roll_command_rad = roll;
        let now = self.kinematics(m);
        let mut out = [WingCommand::default(); CONTROLLED_WINGS];
        for (k, c) in out.iter_mut().enumerate() {
            // Linear extrapolation lead_time_s ahead from the last sample.
            let ahead = |value: f64, last: fn(&WingKinematics) -> f64| match (dt_s, &self.last) {
                (Some(dt), Some(before)) => value + s.lead_time_s * (value - last(&before[k])) / dt,
                _ => value,
            };
            let predicted = ahead(now[k].free_angle, |w| w.free_angle);
            let symmetric = match s.law {
                PitchLaw::Active { w: gain } => {
                    s.neutral_pitch_rad + gain * ahead(now[k].phi, |w| w.phi)
                }
                PitchLaw::Intermittent => s.neutral_pitch_rad,
            };
            let antisymmetric = if k == 0 { -roll } else { roll };
            let wanted = symmetric + antisymmetric;
            let (limited, limiting) = match s.angle_of_attack_limit_rad {
                Some(limit) => {
                    let v = wanted.clamp(-limit - predicted, limit - predicted);
                    (v, v != wanted)
                }
                None => (wanted, false),
            };
            *c = WingCommand {
                pitch_rad: 0.0,
                target_rad: limited.clamp(-s.max_pitch_rad, s.max_pitch_rad),
                predicted_free_angle_rad: predicted,
                limiting,
            };
        }
        out
    }

    /// The active rule's phi for a wing.
    fn phi(&self, w: &WingMeasurement) -> f64 {
        match self.settings.inflow {
            InflowSource::Measured => w.inflow_angle_rad,
            InflowSource::HeaveVelocity { speed_m_s } => {
                inflow_angle((w.normal_velocity_m_s, speed_m_s))
            }
        }
    }

    /// Each wing's phi and angle of attack at zero pitch now.
    fn kinematics(&self, m: &Measurements) -> [WingKinematics; CONTROLLED_WINGS] {
        let mut out = [WingKinematics::default(); CONTROLLED_WINGS];
        for (o, w) in out.iter_mut().zip(&m.wings) {
            *o = WingKinematics {
                phi: self.phi(w),
                free_angle: match self.settings.free_angle {
                    FreeAngleSource::Kinematic => -w.inflow_angle_rad - m.ship.pitch_rad,
                    FreeAngleSource::Measured => w.angle_of_attack_rad - w.pitch_rad,
                },
            };
        }
        out
    }
}
