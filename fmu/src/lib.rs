//! FMI 2.0 Co-Simulation C boundary of FoilHull: the exported `fmi2*` functions of
//! `FoilHull.so` (the packaging step renames `libfoilhull_fmu.so`).
//!
//! Every export is a thin wrapper: it checks NULL pointers, catches panics (a panic becomes
//! fmi2Fatal and the instance is marked Fatal, never an abort of the host), checks the
//! instance state, and calls into `instance` (state machine, logging), `dispatch` (value
//! references), `simulation` (the ship) and `state` (FMU states and serialisation). The fmi2
//! types are declared here with libc types, as in fmi2TypesPlatform.h / fmi2FunctionTypes.h.
//! No global mutable state: every instance owns its data, so instances may live on different
//! threads. Only Co-Simulation is provided; ModelExchange instantiation returns NULL.

#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]
#![allow(clippy::missing_safety_doc)]

pub mod dispatch;
pub mod instance;
pub mod simulation;
pub mod state;

use instance::{Instance, Value};
use libc::{c_char, size_t};
use state::Snapshot;
use std::ffi::{CStr, CString};
use std::panic::catch_unwind;

use foilhull_model_description::VarType;

use foilhull_fmi2::entry::{
    category_names, component, experiment_times, instantiate, step_arguments, value_references,
    with_component, Component,
};
pub use foilhull_fmi2::types::*;
use foilhull_fmi2::{string_arg, Category, Phase, Status};

/// The GUID this binary accepts in fmi2Instantiate (that of its modelDescription.xml).
pub fn guid() -> String {
    foilhull_model_description::guid()
}

const TYPES_PLATFORM: &CStr = c"default";
const VERSION: &CStr = c"2.0";

/// States in which values may be read (FMI 2.0 CS state table).
const GET_STATES: &[Phase] = &[
    Phase::InitializationMode,
    Phase::StepComplete,
    Phase::StepFailed,
    Phase::StepCanceled,
    Phase::Terminated,
    Phase::Error,
];
/// States in which values may be set.
const SET_STATES: &[Phase] = &[
    Phase::Instantiated,
    Phase::InitializationMode,
    Phase::StepComplete,
];
/// States in which FMU states may be got, set, freed and (de)serialised.
const FMU_STATE_STATES: &[Phase] = &[
    Phase::Instantiated,
    Phase::InitializationMode,
    Phase::StepComplete,
    Phase::StepFailed,
    Phase::StepCanceled,
    Phase::Terminated,
    Phase::Error,
];
/// States in which the status inquiries answer.
const STATUS_STATES: &[Phase] = &[
    Phase::StepComplete,
    Phase::StepFailed,
    Phase::StepCanceled,
    Phase::Terminated,
];

// ---------------------------------------------------------------------------------------------
// Wrappers
// ---------------------------------------------------------------------------------------------

/// The live FoilHull instance behind a component pointer (`entry::component`).
unsafe fn instance<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    unsafe { component::<Instance>(c) }
}

/// Runs `f` on the instance behind `c` (`entry::with_component`).
fn with_instance(c: fmi2Component, f: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    with_component(c, f)
}

fn get_values<T>(
    c: fmi2Component,
    function: &'static str,
    var_type: VarType,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut T,
    mut convert: impl FnMut(&mut Instance, Value) -> T,
) -> fmi2Status {
    with_instance(c, |inst| {
        if let Err(s) = inst.require(function, GET_STATES) {
            return s;
        }
        let refs = match unsafe { value_references(inst, function, vr, nvr, value as *const T) } {
            Ok(r) => r,
            Err(s) => return s,
        };
        let mut out = Vec::with_capacity(refs.len());
        for r in refs {
            match dispatch::get_value(inst, *r, var_type) {
                Ok(v) => out.push(convert(inst, v)),
                Err(e) => return inst.reject(function, &e),
            }
        }
        for (i, v) in out.into_iter().enumerate() {
            // SAFETY: value has nvr elements.
            unsafe { value.add(i).write(v) };
        }
        Status::Ok
    })
}

fn set_values<T: Copy>(
    c: fmi2Component,
    function: &'static str,
    var_type: VarType,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const T,
    convert: impl Fn(T) -> Value,
) -> fmi2Status {
    with_instance(c, |inst| {
        if let Err(s) = inst.require(function, SET_STATES) {
            return s;
        }
        let refs = match unsafe { value_references(inst, function, vr, nvr, value) } {
            Ok(r) => r,
            Err(s) => return s,
        };
        for (i, r) in refs.iter().enumerate() {
            // SAFETY: value has nvr elements.
            let v = convert(unsafe { *value.add(i) });
            if let Err(e) = dispatch::set_value(inst, *r, var_type, v) {
                return inst.reject(function, &e);
            }
        }
        Status::Ok
    })
}

// ---------------------------------------------------------------------------------------------
// Common functions
// ---------------------------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    VERSION.as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: size_t,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance(c, |inst| {
        let names = match unsafe { category_names(nCategories, categories) } {
            Ok(n) => n,
            Err(e) => return inst.reject("fmi2SetDebugLogging", &e),
        };
        inst.set_debug_logging(loggingOn != fmi2False, &names)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    unsafe {
        instantiate(
            "FoilHull",
            guid,
            instanceName,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            functions,
            loggingOn,
            |i| {
                Instance::new(
                    &i.name,
                    i.logger,
                    i.environment,
                    i.resource_location.as_deref(),
                    i.logging_on,
                )
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(|| {
        if let Some(inst) = unsafe { instance(c) } {
            inst.retire();
            // SAFETY: c came from Box::into_raw in fmi2Instantiate and is freed once (retired).
            drop(unsafe { Box::from_raw(c as *mut Instance) });
        }
    });
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2SetupExperiment";
        if let Err(s) = inst.require(F, &[Phase::Instantiated]) {
            return s;
        }
        let stop = match experiment_times(startTime, stopTimeDefined, stopTime) {
            Ok((_, stop)) => stop,
            Err(e) => return inst.reject(F, &e),
        };
        let tolerance = (toleranceDefined != fmi2False).then_some(tolerance);
        inst.core.experiment = instance::Experiment {
            start_time: startTime,
            stop_time: stop,
            tolerance,
        };
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| {
        if let Err(s) = inst.require("fmi2EnterInitializationMode", &[Phase::Instantiated]) {
            return s;
        }
        inst.core.phase = Phase::InitializationMode;
        inst.core.time = inst.core.experiment.start_time;
        inst.core.last_successful_time = inst.core.time;
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2ExitInitializationMode";
        if let Err(s) = inst.require(F, &[Phase::InitializationMode]) {
            return s;
        }
        if let Err(e) = inst.ensure_simulation() {
            return inst.fail(F, &format!("cannot build the ship: {e}"));
        }
        inst.core.phase = Phase::StepComplete;
        let warnings = inst
            .core
            .simulation
            .as_ref()
            .map(|s| s.built.warnings.clone())
            .unwrap_or_default();
        for w in &warnings {
            inst.log(Status::Warning, Category::Warning, &format!("{F}: {w}"));
        }
        if warnings.is_empty() {
            Status::Ok
        } else {
            Status::Warning
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| {
        if let Err(s) = inst.require("fmi2Terminate", &[Phase::StepComplete, Phase::StepFailed]) {
            return s;
        }
        inst.core.phase = Phase::Terminated;
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| {
        inst.reset();
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values(
        c,
        "fmi2GetReal",
        VarType::Real,
        vr,
        nvr,
        value,
        |_, v| match v {
            Value::Real(x) => x,
            _ => f64::NAN,
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_values(
        c,
        "fmi2GetInteger",
        VarType::Integer,
        vr,
        nvr,
        value,
        |_, v| match v {
            Value::Integer(x) => x,
            _ => 0,
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(
        c,
        "fmi2GetBoolean",
        VarType::Boolean,
        vr,
        nvr,
        value,
        |_, v| match v {
            Value::Boolean(true) => fmi2True,
            _ => fmi2False,
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *mut fmi2String,
) -> fmi2Status {
    if let Some(inst) = unsafe { instance(c) } {
        // The strings of the previous call stay valid until this one.
        inst.strings.clear();
    }
    get_values(
        c,
        "fmi2GetString",
        VarType::String,
        vr,
        nvr,
        value,
        |inst, v| {
            let s = match v {
                Value::String(s) => s,
                _ => String::new(),
            };
            let owned = CString::new(s.replace('\0', "?")).unwrap_or_default();
            let ptr = owned.as_ptr();
            // The CString's heap buffer does not move when the vector grows.
            inst.strings.push(owned);
            ptr
        },
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, "fmi2SetReal", VarType::Real, vr, nvr, value, Value::Real)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_values(
        c,
        "fmi2SetInteger",
        VarType::Integer,
        vr,
        nvr,
        value,
        Value::Integer,
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(c, "fmi2SetBoolean", VarType::Boolean, vr, nvr, value, |b| {
        Value::Boolean(b != fmi2False)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    // Every string is copied; a NULL string is rejected.
    if nvr > 0 && !value.is_null() {
        for i in 0..nvr {
            // SAFETY: value has nvr elements.
            if unsafe { *value.add(i) }.is_null() {
                return with_instance(c, |inst| {
                    inst.reject("fmi2SetString", &format!("NULL string at index {i}"))
                });
            }
        }
    }
    set_values(c, "fmi2SetString", VarType::String, vr, nvr, value, |s| {
        Value::String(unsafe { string_arg(s) }.unwrap_or_default())
    })
}

// ---------------------------------------------------------------------------------------------
// FMU states
// ---------------------------------------------------------------------------------------------

/// The live snapshot behind an FMU state pointer.
unsafe fn snapshot<'a>(s: fmi2FMUstate) -> Option<&'a mut Snapshot> {
    if s.is_null() {
        return None;
    }
    // SAFETY: non-NULL states are boxes this FMU returned; the magic catches foreign ones.
    let snap = unsafe { &mut *(s as *mut Snapshot) };
    snap.is_live().then_some(snap)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2GetFMUstate";
        if let Err(s) = inst.require(F, FMU_STATE_STATES) {
            return s;
        }
        if state.is_null() {
            return inst.reject(F, "NULL FMU state pointer");
        }
        let core = inst.core.clone();
        // SAFETY: state points to an fmi2FMUstate variable.
        let existing = unsafe { *state };
        if existing.is_null() {
            let boxed = Box::new(Snapshot::new(core));
            unsafe { *state = Box::into_raw(boxed) as fmi2FMUstate };
        } else {
            match unsafe { snapshot(existing) } {
                Some(snap) => snap.core = core,
                None => return inst.reject(F, "*FMUstate is not a FoilHull FMU state"),
            }
        }
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2SetFMUstate";
        if let Err(s) = inst.require(F, FMU_STATE_STATES) {
            return s;
        }
        match unsafe { snapshot(state) } {
            Some(snap) => {
                inst.core = snap.core.clone();
                Status::Ok
            }
            None => inst.reject(F, "NULL or foreign FMU state"),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2FreeFMUstate";
        if state.is_null() {
            return Status::Ok;
        }
        // SAFETY: state points to an fmi2FMUstate variable.
        let s = unsafe { *state };
        if s.is_null() {
            return Status::Ok;
        }
        match unsafe { snapshot(s) } {
            Some(snap) => {
                snap.retire();
                // SAFETY: s came from Box::into_raw and is freed once (retired, then NULLed).
                drop(unsafe { Box::from_raw(s as *mut Snapshot) });
                unsafe { *state = std::ptr::null_mut() };
                Status::Ok
            }
            None => inst.reject(F, "not a FoilHull FMU state"),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut size_t,
) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2SerializedFMUstateSize";
        if let Err(s) = inst.require(F, FMU_STATE_STATES) {
            return s;
        }
        if size.is_null() {
            return inst.reject(F, "NULL size pointer");
        }
        match unsafe { snapshot(state) } {
            Some(snap) => {
                let n = state::serialize(&snap.core, &guid()).len();
                unsafe { *size = n };
                Status::Ok
            }
            None => inst.reject(F, "NULL or foreign FMU state"),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: size_t,
) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2SerializeFMUstate";
        if let Err(s) = inst.require(F, FMU_STATE_STATES) {
            return s;
        }
        let Some(snap) = (unsafe { snapshot(state) }) else {
            return inst.reject(F, "NULL or foreign FMU state");
        };
        let bytes = state::serialize(&snap.core, &guid());
        if serializedState.is_null() || size < bytes.len() {
            return inst.reject(
                F,
                &format!(
                    "buffer of {size} bytes is too small (or NULL): {} needed",
                    bytes.len()
                ),
            );
        }
        // SAFETY: serializedState has room for size >= bytes.len() bytes.
        unsafe {
            std::ptr::copy_nonoverlapping(bytes.as_ptr(), serializedState as *mut u8, bytes.len())
        };
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: size_t,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2DeSerializeFMUstate";
        if let Err(s) = inst.require(F, FMU_STATE_STATES) {
            return s;
        }
        if state.is_null() || (serializedState.is_null() && size > 0) {
            return inst.reject(F, "NULL pointer argument");
        }
        let bytes: &[u8] = if size == 0 {
            &[]
        } else {
            // SAFETY: serializedState has size bytes.
            unsafe { std::slice::from_raw_parts(serializedState as *const u8, size) }
        };
        match state::deserialize(inst, bytes, &guid()) {
            Ok(core) => {
                let existing = unsafe { *state };
                if let Some(snap) = unsafe { snapshot(existing) } {
                    snap.core = core;
                } else {
                    let boxed = Box::new(Snapshot::new(core));
                    unsafe { *state = Box::into_raw(boxed) as fmi2FMUstate };
                }
                Status::Ok
            }
            Err(e) => inst.reject(F, &format!("rejected: {e}")),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: size_t,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: size_t,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, |inst| {
        inst.reject(
            "fmi2GetDirectionalDerivative",
            "not supported (providesDirectionalDerivative=\"false\")",
        )
    })
}

// ---------------------------------------------------------------------------------------------
// Co-Simulation functions
// ---------------------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: size_t,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    with_instance(c, |inst| {
        inst.reject(
            "fmi2SetRealInputDerivatives",
            "not supported (canInterpolateInputs=\"false\")",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: size_t,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, |inst| {
        inst.reject(
            "fmi2GetRealOutputDerivatives",
            "not supported (maxOutputDerivativeOrder=\"0\")",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, |inst| {
        simulation_step(inst, currentCommunicationPoint, communicationStepSize)
    })
}

/// fmi2DoStep after the NULL and panic checks.
fn simulation_step(inst: &mut Instance, t: f64, h: f64) -> Status {
    const F: &str = "fmi2DoStep";
    if let Err(s) = inst.require(F, &[Phase::StepComplete]) {
        return s;
    }
    if let Err(e) = step_arguments(inst.core.time, t, h, inst.core.experiment.stop_time) {
        return inst.reject(F, &e);
    }
    // The pitch commands of the enabled foils (pitchMode 3) for this step.
    let commands = inst.core.values.pitch_commands();
    let Some(sim) = inst.core.simulation.as_mut() else {
        return inst.fail(F, "no simulation in StepComplete");
    };
    if let Err(e) = sim.set_pitch_commands(&commands) {
        return inst.reject(F, &e);
    }
    // ship.motion = 2: the motion inputs, sampled at the start of this step.
    if let Err(e) = sim.sample_motion(&inst.core.values) {
        return inst.reject(F, &e);
    }
    let advanced = sim.advance(h);
    if advanced.is_ok() {
        if let Some(why) = sim.out_of_bounds() {
            // The numbers are no longer those of a ship: end the run with the cause.
            let _ = sim.restore_start();
            inst.core.terminated = true;
            return inst.fail(
                F,
                &format!("the step from {t} s by {h} s ended out of bounds: {why}"),
            );
        }
    }
    match advanced {
        Ok(()) => {
            inst.core.time = t + h;
            inst.core.last_successful_time = inst.core.time;
            match sim.ship_mut().take_coupling_residual() {
                None => Status::Ok,
                Some(r) => {
                    let what = match r.foil {
                        Some(i) => format!("the pitch acceleration of {}", sim.foil_slot_name(i)),
                        None => "the ship's accelerations with the foils".to_string(),
                    };
                    inst.log(
                        Status::Warning,
                        Category::Warning,
                        &format!(
                            "{F}: the foil coupling did not converge at t = {} s: {what} still \
                             changed by {:.2e} (relative) in the last iteration; the step \
                             used the last iterate",
                            r.time_s, r.relative_change
                        ),
                    );
                    Status::Warning
                }
            }
        }
        Err(e) => {
            // Back to the last good state; the step is discarded and the run cannot go on.
            let restored = sim.restore_start();
            inst.core.phase = Phase::StepFailed;
            inst.core.terminated = true;
            let note = match restored {
                Ok(()) => String::new(),
                Err(r) => format!(" (restoring the previous state failed: {r})"),
            };
            inst.log(
                Status::Discard,
                Category::StatusDiscard,
                &format!("{F}: step from {t} s by {h} s failed: {e}{note}"),
            );
            Status::Discard
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| {
        inst.reject(
            "fmi2CancelStep",
            "not supported: fmi2DoStep never returns fmi2Pending",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    with_instance(c, |inst| {
        inst.reject(
            "fmi2GetStatus",
            &format!("status kind {s}: no asynchronous step is ever pending"),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2GetRealStatus";
        if let Err(st) = inst.require(F, STATUS_STATES) {
            return st;
        }
        if value.is_null() {
            return inst.reject(F, "NULL value pointer");
        }
        if s != fmi2LastSuccessfulTime {
            return inst.reject(F, &format!("status kind {s} has no Real value"));
        }
        unsafe { *value = inst.core.last_successful_time };
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    with_instance(c, |inst| {
        inst.reject(
            "fmi2GetIntegerStatus",
            &format!("status kind {s} has no Integer value"),
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2GetBooleanStatus";
        if let Err(st) = inst.require(F, STATUS_STATES) {
            return st;
        }
        if value.is_null() {
            return inst.reject(F, "NULL value pointer");
        }
        if s != fmi2Terminated {
            return inst.reject(F, &format!("status kind {s} has no Boolean value"));
        }
        unsafe {
            *value = if inst.core.terminated {
                fmi2True
            } else {
                fmi2False
            }
        };
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    with_instance(c, |inst| {
        inst.reject(
            "fmi2GetStringStatus",
            &format!("status kind {s}: no asynchronous step is ever pending"),
        )
    })
}

/// An instance may move between threads (one call at a time, as FMI 2.0 requires).
const _: () = {
    const fn assert_send<T: Send>() {}
    assert_send::<Instance>();
    assert_send::<Snapshot>();
};
