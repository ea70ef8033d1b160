//! FMI 2.0 Co-Simulation C boundary of FoilController, the pitch controller of FoilHull's
//! commanded foils: the exported `fmi2*` functions of `FoilController.so` (the packaging step
//! renames `libfoilhull_controller_fmu.so`). The laws are `foilhull_model::foil_control`; the
//! variables `foilhull_model_description::controller_variables`.
//!
//! As FoilHull's boundary: every export checks NULL pointers, catches panics (fmi2Fatal, the
//! instance marked Fatal), checks the state and logs the reason of every Error. No global
//! mutable state. Co-Simulation only; FMU states are not provided
//! (canGetAndSetFMUstate="false": the get/set/serialise functions return fmi2Error).

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

pub mod instance;

use foilhull_fmi2::entry::{
    category_names, component, experiment_times, instantiate, step_arguments, value_references,
    with_component, Component,
};
use foilhull_fmi2::*;
use foilhull_model_description::{controller_guid, VarType};
use instance::{Instance, Value};
use libc::{c_char, size_t};
use std::ffi::CStr;
use std::panic::catch_unwind;

const TYPES_PLATFORM: &CStr = c"default";
const VERSION: &CStr = c"2.0";

const GET_STATES: &[Phase] = &[
    Phase::InitializationMode,
    Phase::StepComplete,
    Phase::StepFailed,
    Phase::Terminated,
    Phase::Error,
];
const SET_STATES: &[Phase] = &[
    Phase::Instantiated,
    Phase::InitializationMode,
    Phase::StepComplete,
];

/// Runs `f` on the controller instance behind `c` (`entry::with_component`).
fn with_instance(c: fmi2Component, f: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    with_component(c, f)
}

fn get_values<T>(
    c: fmi2Component,
    function: &'static str,
    var_type: VarType,
    (vr, nvr, value): (*const fmi2ValueReference, size_t, *mut T),
    convert: impl Fn(Value) -> T,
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
            match inst.get(*r, var_type) {
                Ok(v) => out.push(convert(v)),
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
    (vr, nvr, value): (*const fmi2ValueReference, size_t, *const T),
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
            if let Err(e) = inst.set(*r, var_type, v) {
                return inst.reject(function, &e);
            }
        }
        Status::Ok
    })
}

/// A call this FMU does not provide: a logged Error.
fn unsupported(c: fmi2Component, function: &'static str, why: &str) -> fmi2Status {
    with_instance(c, |inst| inst.reject(function, why))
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
        const F: &str = "fmi2SetDebugLogging";
        let names = match unsafe { category_names(nCategories, categories) } {
            Ok(n) => n,
            Err(e) => return inst.reject(F, &e),
        };
        match inst
            .log_mut()
            .set_debug_logging(loggingOn != fmi2False, &names)
        {
            Ok(()) => Status::Ok,
            Err(e) => inst.reject(F, &e),
        }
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
            "FoilController",
            controller_guid,
            instanceName,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            functions,
            loggingOn,
            |i| Instance::new(&i.name, i.logger, i.environment, i.logging_on),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    let _ = catch_unwind(|| {
        if let Some(inst) = unsafe { component::<Instance>(c) } {
            inst.retire();
            // SAFETY: c came from Box::into_raw in fmi2Instantiate and is freed once (retired).
            drop(unsafe { Box::from_raw(c as *mut Instance) });
        }
    });
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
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
        inst.start_time = startTime;
        inst.stop_time = stop;
        Status::Ok
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| {
        if let Err(s) = inst.require("fmi2EnterInitializationMode", &[Phase::Instantiated]) {
            return s;
        }
        inst.phase = Phase::InitializationMode;
        inst.time = inst.start_time;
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
        match inst.start() {
            Ok(()) => {
                inst.phase = Phase::StepComplete;
                Status::Ok
            }
            Err(e) => {
                inst.phase = Phase::Error;
                inst.reject(F, &format!("cannot make the controller: {e}"))
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, |inst| {
        if let Err(s) = inst.require("fmi2Terminate", &[Phase::StepComplete, Phase::StepFailed]) {
            return s;
        }
        inst.phase = Phase::Terminated;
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
        (vr, nvr, value),
        |v| match v {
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
        (vr, nvr, value),
        |v| match v {
            Value::Integer(i) => i,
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
        (vr, nvr, value),
        |v| match v {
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
    // No String variable: any value reference is refused.
    get_values(
        c,
        "fmi2GetString",
        VarType::String,
        (vr, nvr, value),
        |_| std::ptr::null(),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(
        c,
        "fmi2SetReal",
        VarType::Real,
        (vr, nvr, value),
        Value::Real,
    )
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
        (vr, nvr, value),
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
    set_values(
        c,
        "fmi2SetBoolean",
        VarType::Boolean,
        (vr, nvr, value),
        |b| Value::Boolean(b != fmi2False),
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    value: *const fmi2String,
) -> fmi2Status {
    // No String variable: any value reference is refused (the strings are never read).
    set_values(
        c,
        "fmi2SetString",
        VarType::String,
        (vr, nvr, value),
        |_| Value::Boolean(false),
    )
}

// ---------------------------------------------------------------------------------------------
// FMU states and derivatives: not provided
// ---------------------------------------------------------------------------------------------

const NO_FMU_STATE: &str = "not supported: FoilController has canGetAndSetFMUstate=\"false\"";

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, _s: *mut fmi2FMUstate) -> fmi2Status {
    unsupported(c, "fmi2GetFMUstate", NO_FMU_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, _s: fmi2FMUstate) -> fmi2Status {
    unsupported(c, "fmi2SetFMUstate", NO_FMU_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, _s: *mut fmi2FMUstate) -> fmi2Status {
    unsupported(c, "fmi2FreeFMUstate", NO_FMU_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    _s: fmi2FMUstate,
    _size: *mut size_t,
) -> fmi2Status {
    unsupported(c, "fmi2SerializedFMUstateSize", NO_FMU_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    _s: fmi2FMUstate,
    _bytes: *mut fmi2Byte,
    _size: size_t,
) -> fmi2Status {
    unsupported(c, "fmi2SerializeFMUstate", NO_FMU_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    _bytes: *const fmi2Byte,
    _size: size_t,
    _s: *mut fmi2FMUstate,
) -> fmi2Status {
    unsupported(c, "fmi2DeSerializeFMUstate", NO_FMU_STATE)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _unknowns: *const fmi2ValueReference,
    _n_unknowns: size_t,
    _knowns: *const fmi2ValueReference,
    _n_knowns: size_t,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2GetDirectionalDerivative",
        "not supported: providesDirectionalDerivative is false",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: size_t,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2SetRealInputDerivatives",
        "not supported: canInterpolateInputs is false (inputs are held over a step)",
    )
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: size_t,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2GetRealOutputDerivatives",
        "not supported: maxOutputDerivativeOrder is 0",
    )
}

// ---------------------------------------------------------------------------------------------
// Stepping
// ---------------------------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, |inst| {
        const F: &str = "fmi2DoStep";
        let (t, h) = (currentCommunicationPoint, communicationStepSize);
        if let Err(s) = inst.require(F, &[Phase::StepComplete]) {
            return s;
        }
        if let Err(e) = step_arguments(inst.time, t, h, inst.stop_time) {
            return inst.reject(F, &e);
        }
        match inst.step(h) {
            Ok(()) => {
                inst.time = t + h;
                Status::Ok
            }
            // Non-finite inputs: the step is refused and may be retried with other inputs.
            Err(e) => inst.reject(F, &e),
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsupported(
        c,
        "fmi2CancelStep",
        "not supported: fmi2DoStep never returns fmi2Pending",
    )
}

/// The status inquiries: the last successful time and whether the run ended.
fn status_inquiry<T>(
    c: fmi2Component,
    function: &'static str,
    kind: fmi2StatusKind,
    out: *mut T,
    answer: impl FnOnce(&Instance, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    with_instance(c, |inst| {
        if out.is_null() {
            return inst.reject(function, "NULL value pointer");
        }
        match answer(inst, kind) {
            Some(v) => {
                // SAFETY: out points to one value.
                unsafe { out.write(v) };
                Status::Ok
            }
            None => {
                inst.log(
                    Status::Discard,
                    Category::StatusDiscard,
                    &format!("{function}: status kind {kind} is not available"),
                );
                Status::Discard
            }
        }
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    status_inquiry(c, "fmi2GetStatus", s, value, |_, k| {
        (k == fmi2DoStepStatus).then_some(fmi2OK)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    status_inquiry(c, "fmi2GetRealStatus", s, value, |inst, k| {
        (k == fmi2LastSuccessfulTime).then_some(inst.time)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status_inquiry(c, "fmi2GetIntegerStatus", s, value, |_, _| None)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    status_inquiry(c, "fmi2GetBooleanStatus", s, value, |inst, k| {
        (k == fmi2Terminated).then_some(if inst.phase == Phase::Terminated {
            fmi2True
        } else {
            fmi2False
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status_inquiry(c, "fmi2GetStringStatus", s, value, |_, _| None)
}
