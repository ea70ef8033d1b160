//! One FMU instance: the FMI 2.0 Co-Simulation state machine, the store of parameter and input
//! values (indexed like the variable table), the running simulation, logging through the
//! importer's callback, and the buffers behind returned strings.
//!
//! States (FMI 2.0 section 4.2.4): Instantiated -> (fmi2EnterInitializationMode)
//! InitializationMode -> (fmi2ExitInitializationMode) StepComplete <-> fmi2DoStep;
//! StepFailed after a step that returned Discard; Terminated after fmi2Terminate; Error after
//! a failure that leaves the instance unusable (initialisation that cannot build the ship);
//! Fatal after a panic. An illegal call, or a value that is rejected, logs and returns
//! fmi2Error without changing anything: the instance stays usable. fmi2Reset returns to
//! Instantiated with start values from every state but Fatal.
//!
//! Logging: messages go to the importer's logger as printf formats (every % doubled), with the
//! FMU log categories. Errors, discards and warnings are always reported; events only when
//! debug logging is on and their category is enabled.

use crate::simulation::{self, Built, Simulation};
use foilhull_fmi2::entry::Component;
use foilhull_fmi2::{fmi2ComponentEnvironment, Log, Logger};
use foilhull_model::ship::SurgeForces;
use foilhull_model_description::{
    key_index, variables, Causality, Key, Start, Variability, FOIL_SLOTS,
};
use std::ffi::CString;
use std::path::PathBuf;
use std::sync::Arc;

/// A value of the store.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    fn from_start(start: Start) -> Self {
        match start {
            Start::Real(v) => Value::Real(v),
            Start::Integer(v) => Value::Integer(v),
            Start::Boolean(v) => Value::Boolean(v),
            Start::String(v) => Value::String(v.to_string()),
        }
    }
}

/// Values of the variables that have one of their own (parameters and inputs), indexed like
/// `variables()`; outputs and calculated parameters hold `None` (they come from the ship).
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterStore {
    values: Vec<Option<Value>>,
}

impl ParameterStore {
    /// Every variable at its start value.
    pub fn start_values() -> Self {
        let values = variables()
            .iter()
            .map(|v| match v.causality {
                Causality::Parameter | Causality::Input => v.start.map(Value::from_start),
                Causality::CalculatedParameter | Causality::Output => None,
            })
            .collect();
        Self { values }
    }

    pub fn len(&self) -> usize {
        self.values.len()
    }

    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    pub fn get(&self, index: usize) -> Option<&Value> {
        self.values.get(index).and_then(Option::as_ref)
    }

    pub fn set(&mut self, index: usize, value: Value) {
        if let Some(slot) = self.values.get_mut(index) {
            *slot = Some(value);
        }
    }

    pub fn get_by_key(&self, key: Key) -> Option<&Value> {
        self.get(key_index(key)?)
    }

    /// The Real value of `key` (0 if it has none).
    fn real(&self, key: Key) -> f64 {
        match self.get_by_key(key) {
            Some(Value::Real(v)) => *v,
            _ => 0.0,
        }
    }

    /// The external force and moments of the four input variables.
    pub fn external_force(&self) -> [f64; 4] {
        [0, 1, 2, 3].map(|i| self.real(Key::ExternalForce(i)))
    }

    /// The propulsion thrust and external surge force inputs of a free-running ship.
    pub fn surge_forces(&self) -> SurgeForces {
        SurgeForces {
            propulsion_thrust_n: self.real(Key::PropulsionThrust),
            external_n: self.real(Key::ExternalSurgeForce),
        }
    }

    /// Whether the fixed parameters (not the tunable ones, not the inputs) equal those of
    /// `other`: then the same ship would be built. Compared bit for bit, so that -0.0 and 0.0
    /// count as different builds.
    pub fn same_parameters(&self, other: &ParameterStore) -> bool {
        variables().iter().enumerate().all(|(i, var)| {
            var.causality != Causality::Parameter
                || var.variability != Variability::Fixed
                || same_value(self.get(i), other.get(i))
        })
    }

    /// Position (x, y) in the ship frame of wave probe `i` (0-based).
    pub fn probe_position(&self, i: usize) -> (f64, f64) {
        (self.real(Key::ProbeX(i)), self.real(Key::ProbeY(i)))
    }

    /// The pitch command input of every foil slot (rad, relative to the hull).
    pub fn pitch_commands(&self) -> [f64; FOIL_SLOTS] {
        std::array::from_fn(|slot| self.real(Key::FoilPitchCommand(slot)))
    }

    /// The tunable viscous roll damping ratio.
    pub fn roll_damping_ratio(&self) -> f64 {
        self.real(Key::HullRollDampingRatio)
    }
}

fn same_value(a: Option<&Value>, b: Option<&Value>) -> bool {
    match (a, b) {
        (Some(Value::Real(x)), Some(Value::Real(y))) => x.to_bits() == y.to_bits(),
        (a, b) => a == b,
    }
}

pub use foilhull_fmi2::{Category, Phase, Status};

/// The experiment of fmi2SetupExperiment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Self {
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }
}

/// Everything an FMU state captures: the state machine, the values, the experiment, the
/// running simulation.
#[derive(Debug, Clone)]
pub struct Core {
    pub phase: Phase,
    pub values: ParameterStore,
    pub experiment: Experiment,
    /// Current communication point (s).
    pub time: f64,
    pub simulation: Option<Simulation>,
    pub last_successful_time: f64,
    /// The simulation cannot continue (a step failed).
    pub terminated: bool,
}

impl Core {
    pub fn fresh() -> Self {
        Self {
            phase: Phase::Instantiated,
            values: ParameterStore::start_values(),
            experiment: Experiment::default(),
            time: 0.0,
            simulation: None,
            last_successful_time: 0.0,
            terminated: false,
        }
    }
}

/// Marks a live instance (checked on every call to catch foreign pointers).
pub const INSTANCE_MAGIC: u64 = 0x466f_696c_4875_6c6c; // "FoilHull"

pub struct Instance {
    magic: u64,
    name: String,
    log: Log,
    pub core: Core,
    /// The last build, reused when the parameters have not changed (Reset, FMU states).
    cache: Option<Arc<Built>>,
    /// The hull's hydrodynamics of the last build, reused by a build of another sea, other
    /// foils or another rig on the same hull at the same speed (`simulation::Hydrodynamics`).
    hydrodynamics: Option<Arc<simulation::Hydrodynamics>>,
    resources: Result<Option<PathBuf>, String>,
    /// Strings handed out by fmi2GetString, valid until the next call that returns strings.
    pub strings: Vec<CString>,
}

impl Component for Instance {
    fn is_live(&self) -> bool {
        self.magic == INSTANCE_MAGIC
    }

    fn phase(&self) -> Phase {
        self.core.phase
    }

    fn set_fatal(&mut self) {
        self.core.phase = Phase::Fatal;
    }

    /// Sends `message` to the importer's logger (`Log::log`).
    fn log(&self, status: Status, category: Category, message: &str) {
        self.log.log(status, category, message);
    }
}

impl Instance {
    /// A new instance (name, logger and resource location already checked by the caller).
    pub fn new(
        name: &str,
        logger: Logger,
        environment: fmi2ComponentEnvironment,
        resource_location: Option<&str>,
        logging_on: bool,
    ) -> Self {
        let resources = match resource_location.map(simulation::parse_resource_uri) {
            None | Some(Ok(None)) => Ok(simulation::own_resources_dir()),
            Some(Ok(Some(dir))) => Ok(Some(dir)),
            Some(Err(e)) => match simulation::own_resources_dir() {
                Some(dir) => Ok(Some(dir)),
                None => Err(e),
            },
        };
        Self {
            magic: INSTANCE_MAGIC,
            name: name.to_string(),
            log: Log::new(name, logger, environment, logging_on),
            core: Core::fresh(),
            cache: None,
            hydrodynamics: None,
            resources,
            strings: Vec::new(),
        }
    }

    /// Marks the memory as no longer an instance (just before it is freed).
    pub fn retire(&mut self) {
        self.magic = 0;
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    // --- logging ------------------------------------------------------------------------

    /// Logs an error of `function`, enters the Error state and returns Error.
    pub fn fail(&mut self, function: &str, message: &str) -> Status {
        self.core.phase = Phase::Error;
        self.reject(function, message)
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Status {
        match self.log.set_debug_logging(on, categories) {
            Ok(()) => Status::Ok,
            Err(e) => self.reject("fmi2SetDebugLogging", &e),
        }
    }

    // --- the simulation -----------------------------------------------------------------

    pub fn resources_dir(&self) -> Result<Option<PathBuf>, String> {
        self.resources.clone()
    }

    /// The build for `values`: the cached one if its parameters are the same, else a new one.
    pub fn build_for(&mut self, values: &ParameterStore) -> Result<Arc<Built>, String> {
        if let Some(built) = &self.cache {
            if built.parameters.same_parameters(values) {
                return Ok(Arc::clone(built));
            }
        }
        let resources = self.resources_dir();
        let needs_resources = matches!(
            values.get_by_key(Key::HullDatabase),
            Some(Value::String(s)) if !s.is_empty() && !std::path::Path::new(s).is_absolute()
        );
        let dir = match (resources, needs_resources) {
            (Err(e), true) => return Err(e),
            (Ok(dir), _) => dir,
            (Err(_), false) => None,
        };
        let started = std::time::Instant::now();
        let built = Arc::new(simulation::build(
            values,
            dir.as_deref(),
            &mut self.hydrodynamics,
        )?);
        self.log(
            Status::Ok,
            Category::Events,
            &format!(
                "built the ship in {:.3} s ({} radiation and memory states{})",
                started.elapsed().as_secs_f64(),
                built.initial_ship.state().len() - 8,
                if built.hydrodynamics_reused {
                    "; the hull's hydrodynamics reused"
                } else {
                    ""
                }
            ),
        );
        if let Some(table) = &built.particulars {
            self.log(Status::Ok, Category::Events, table);
        }
        for note in &built.notes {
            self.log(Status::Ok, Category::Events, note);
        }
        self.cache = Some(Arc::clone(&built));
        Ok(built)
    }

    /// Makes sure a simulation of the current parameters exists (initialisation mode and
    /// fmi2ExitInitializationMode): rebuilt when a parameter changed since the last build.
    pub fn ensure_simulation(&mut self) -> Result<(), String> {
        let current = self
            .core
            .simulation
            .as_ref()
            .is_some_and(|s| s.built.parameters.same_parameters(&self.core.values));
        if !current {
            let values = self.core.values.clone();
            let built = self.build_for(&values)?;
            self.core.simulation = Some(Simulation::start(built));
        }
        self.apply_inputs()
    }

    /// Passes the input values and the tunable parameters to the ship.
    pub fn apply_inputs(&mut self) -> Result<(), String> {
        let force = self.core.values.external_force();
        let surge = self.core.values.surge_forces();
        let zeta = self.core.values.roll_damping_ratio();
        let commands = self.core.values.pitch_commands();
        if let Some(sim) = self.core.simulation.as_mut() {
            sim.ship_mut()
                .set_external_force(force)
                .map_err(|e| e.to_string())?;
            sim.ship_mut()
                .set_surge_forces(surge)
                .map_err(|e| e.to_string())?;
            sim.sample_motion(&self.core.values)?;
            sim.ship_mut()
                .set_roll_damping_ratio(zeta)
                .map_err(|e| e.to_string())?;
            sim.set_pitch_commands(&commands)?;
        }
        Ok(())
    }

    /// fmi2Reset: back to Instantiated with start values (the build cache is kept).
    pub fn reset(&mut self) {
        self.core = Core::fresh();
        self.strings.clear();
    }
}
