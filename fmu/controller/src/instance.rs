//! One FoilController instance: the FMI 2.0 Co-Simulation state machine, the parameter and
//! input values (indexed like `controller_variables()`), the controller and its outputs.
//!
//! States as FoilHull's (`foilhull_fmi2::Phase`): Instantiated -> InitializationMode ->
//! StepComplete <-> fmi2DoStep -> Terminated; Error after settings that cannot make a
//! controller; Fatal after a panic. A rejected call or value logs, returns fmi2Error and
//! changes nothing.

use foilhull_fmi2::entry::Component;
use foilhull_fmi2::{fmi2ComponentEnvironment, Category, Log, Logger, Phase, Status};
use foilhull_model::foil_control::{
    ControllerSettings, FoilController, FreeAngleSource, InflowSource, Measurements, PitchLaw,
    RollControl, WingCommand, CONTROLLED_WINGS,
};
use foilhull_model_description::{
    controller_key_index, controller_variable, controller_variables, Causality, ControllerKey,
    Start, VarType, Variability, Variable, WingIn, WingOut,
};

/// A variable's value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// Marks a live instance (checked on every call to catch foreign pointers).
const INSTANCE_MAGIC: u64 = 0x466f_696c_4374_726c; // "FoilCtrl"

pub struct Instance {
    magic: u64,
    log: Log,
    pub phase: Phase,
    pub time: f64,
    /// fmi2SetupExperiment's start and stop times.
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// Parameter and input values, indexed like `controller_variables()` (outputs unused).
    values: Vec<Value>,
    controller: Option<FoilController>,
}

fn start_values() -> Vec<Value> {
    controller_variables()
        .iter()
        .map(|v| match v.start {
            Some(Start::Real(x)) => Value::Real(x),
            Some(Start::Integer(i)) => Value::Integer(i),
            Some(Start::Boolean(b)) => Value::Boolean(b),
            _ => match v.var_type {
                VarType::Boolean => Value::Boolean(false),
                VarType::Integer => Value::Integer(0),
                _ => Value::Real(0.0),
            },
        })
        .collect()
}

impl Component for Instance {
    fn is_live(&self) -> bool {
        self.magic == INSTANCE_MAGIC
    }

    fn phase(&self) -> Phase {
        self.phase
    }

    fn set_fatal(&mut self) {
        self.phase = Phase::Fatal;
    }

    fn log(&self, status: Status, category: Category, message: &str) {
        self.log.log(status, category, message);
    }
}

impl Instance {
    pub fn new(
        name: &str,
        logger: Logger,
        environment: fmi2ComponentEnvironment,
        logging_on: bool,
    ) -> Self {
        Self {
            magic: INSTANCE_MAGIC,
            log: Log::new(name, logger, environment, logging_on),
            phase: Phase::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            values: start_values(),
            controller: None,
        }
    }

    /// Marks the memory as no longer an instance (just before it is freed).
    pub fn retire(&mut self) {
        self.magic = 0;
    }

    pub fn log_mut(&mut self) -> &mut Log {
        &mut self.log
    }

    /// fmi2Reset: back to Instantiated with start values.
    pub fn reset(&mut self) {
        self.phase = Phase::Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.values = start_values();
        self.controller = None;
    }

    // --- values ---------------------------------------------------------------------------

    fn value(&self, key: ControllerKey) -> Value {
        controller_key_index(key)
            .and_then(|i| self.values.get(i).copied())
            .unwrap_or(Value::Real(f64::NAN))
    }

    fn real(&self, key: ControllerKey) -> f64 {
        match self.value(key) {
            Value::Real(x) => x,
            _ => f64::NAN,
        }
    }

    fn integer(&self, key: ControllerKey) -> i32 {
        match self.value(key) {
            Value::Integer(i) => i,
            _ => -1,
        }
    }

    fn boolean(&self, key: ControllerKey) -> bool {
        matches!(self.value(key), Value::Boolean(true))
    }

    /// The settings the parameters describe (checked by `FoilController::new`).
    pub fn settings(&self) -> ControllerSettings {
        use ControllerKey as K;
        let law = match self.integer(K::Law) {
            1 => PitchLaw::Intermittent,
            _ => PitchLaw::Active { w: self.real(K::W) },
        };
        let inflow = match self.integer(K::InflowSource) {
            1 => InflowSource::HeaveVelocity {
                speed_m_s: self.real(K::Speed),
            },
            _ => InflowSource::Measured,
        };
        let limit_on = self.boolean(K::LimitAngleOfAttack) || law == PitchLaw::Intermittent;
        ControllerSettings {
            law,
            inflow,
            neutral_pitch_rad: self.real(K::NeutralPitch),
            angle_of_attack_limit_rad: limit_on.then(|| self.real(K::AngleOfAttackLimit)),
            free_angle: match self.integer(K::FreeAngleSource) {
                1 => FreeAngleSource::Measured,
                _ => FreeAngleSource::Kinematic,
            },
            lead_time_s: self.real(K::LeadTime),
            roll: self.boolean(K::RollEnabled).then(|| RollControl {
                kp: self.real(K::RollKp),
                kd_s: self.real(K::RollKd),
            }),
            max_pitch_rad: self.real(K::MaxPitch),
            filter_time_constant_s: self.real(K::FilterTimeConstant),
        }
    }

    /// The current inputs.
    pub fn measurements(&self) -> Measurements {
        let mut m = Measurements::default();
        for (k, w) in m.wings.iter_mut().enumerate() {
            let input = |which| self.real(ControllerKey::WingInput(k, which));
            w.inflow_angle_rad = input(WingIn::InflowAngle);
            w.normal_velocity_m_s = input(WingIn::NormalVelocity);
            w.angle_of_attack_rad = input(WingIn::AngleOfAttack);
            w.pitch_rad = input(WingIn::PitchAngle);
        }
        m.ship.roll_rad = self.real(ControllerKey::ShipRoll);
        m.ship.roll_rate_rad_s = self.real(ControllerKey::ShipRollRate);
        m.ship.pitch_rad = self.real(ControllerKey::ShipPitch);
        m
    }

    /// fmi2ExitInitializationMode: the controller from the parameters, its first commands
    /// from the inputs.
    pub fn start(&mut self) -> Result<(), String> {
        let mut controller = FoilController::new(self.settings()).map_err(|e| e.to_string())?;
        controller
            .start(&self.measurements())
            .map_err(|e| e.to_string())?;
        self.controller = Some(controller);
        Ok(())
    }

    /// One sample over `h` seconds.
    pub fn step(&mut self, h: f64) -> Result<(), String> {
        let m = self.measurements();
        let controller = self
            .controller
            .as_mut()
            .ok_or_else(|| "no controller in StepComplete".to_string())?;
        controller.step(h, &m).map_err(|e| e.to_string())?;
        Ok(())
    }

    /// The commands now: the controller's, or in initialization mode those a controller
    /// would start with from the current values.
    fn commands(&self) -> Result<([WingCommand; CONTROLLED_WINGS], f64), String> {
        match &self.controller {
            Some(c) => Ok((*c.commands(), c.roll_command_rad())),
            None => {
                let mut c = FoilController::new(self.settings()).map_err(|e| e.to_string())?;
                let commands = c.start(&self.measurements()).map_err(|e| e.to_string())?;
                Ok((commands, c.roll_command_rad()))
            }
        }
    }

    /// fmi2Get* of one value reference.
    pub fn get(&self, vr: u32, var_type: VarType) -> Result<Value, String> {
        let (index, var) = lookup(vr, var_type)?;
        if var.causality != Causality::Output {
            return Ok(self.values[index]);
        }
        let (commands, roll) = self.commands()?;
        Ok(match var.key {
            ControllerKey::WingOutput(k, which) => {
                let c = commands[k];
                match which {
                    WingOut::PitchCommand => Value::Real(c.pitch_rad),
                    WingOut::TargetPitch => Value::Real(c.target_rad),
                    WingOut::PredictedFreeAngle => Value::Real(c.predicted_free_angle_rad),
                    WingOut::Limiting => Value::Boolean(c.limiting),
                }
            }
            ControllerKey::RollCommand => Value::Real(roll),
            other => return Err(format!("{other:?} is not an output")),
        })
    }

    /// fmi2Set* of one value reference: checked against its causality, variability, the
    /// state and its range.
    pub fn set(&mut self, vr: u32, var_type: VarType, value: Value) -> Result<(), String> {
        let (index, var) = lookup(vr, var_type)?;
        let name = var.name;
        match (var.causality, var.variability) {
            (Causality::Input, _) => {}
            (Causality::Parameter, Variability::Fixed)
                if matches!(self.phase, Phase::Instantiated | Phase::InitializationMode) => {}
            (Causality::Parameter, _) => {
                return Err(format!(
                    "{name} is a fixed parameter: settable before fmi2ExitInitializationMode only"
                ))
            }
            _ => return Err(format!("{name} is an output and cannot be set")),
        }
        check_range(var, &value)?;
        self.values[index] = value;
        Ok(())
    }
}

/// The variable of a value reference and type, with its index.
fn lookup(vr: u32, var_type: VarType) -> Result<(usize, &'static Variable<ControllerKey>), String> {
    let var = controller_variable(vr, var_type)
        .ok_or_else(|| format!("no {var_type:?} variable has value reference {vr}"))?;
    let index =
        controller_key_index(var.key).ok_or_else(|| format!("{} has no index", var.name))?;
    Ok((index, var))
}

/// A value must be finite and within the variable's min and max.
fn check_range(var: &Variable<ControllerKey>, value: &Value) -> Result<(), String> {
    let name = var.name;
    let x = match *value {
        Value::Real(x) => x,
        Value::Integer(i) => f64::from(i),
        Value::Boolean(_) => return Ok(()),
    };
    if !x.is_finite() {
        return Err(format!("{name} = {x} is not finite"));
    }
    if let Some(min) = var.min {
        if x < min {
            return Err(format!("{name} = {x} is below its minimum {min}"));
        }
    }
    if let Some(max) = var.max {
        if x > max {
            return Err(format!("{name} = {x} is above its maximum {max}"));
        }
    }
    Ok(())
}
