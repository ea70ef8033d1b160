//! What every exported fmi2 function of both FMUs does before its own work: find the instance
//! behind the component pointer (NULL and foreign pointers refused), catch a panic (fmi2Fatal,
//! the instance marked Fatal), read the C arrays and strings an importer passes, and check the
//! arguments FMI 2.0 constrains the same way for every model (instantiation, the experiment,
//! a step's time and size). Generic over the instance type through `Component`.

use crate::types::*;
use crate::{c_string_lossy, send_log, string_arg, Category, Phase, Status};
use libc::size_t;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// An FMU instance as the entry points see it.
pub trait Component {
    /// Whether the memory still holds a live instance (a magic number).
    fn is_live(&self) -> bool;
    fn phase(&self) -> Phase;
    /// Enters the Fatal state (after a panic).
    fn set_fatal(&mut self);
    fn log(&self, status: Status, category: Category, message: &str);

    /// Logs an error of `function` and returns Error; the state does not change.
    fn reject(&self, function: &str, message: &str) -> Status {
        self.log(
            Status::Error,
            Category::StatusError,
            &format!("{function}: {message}"),
        );
        Status::Error
    }

    /// Ok if the current state is one of `allowed`, else a logged Error.
    fn require(&self, function: &str, allowed: &[Phase]) -> Result<(), Status> {
        if allowed.contains(&self.phase()) {
            Ok(())
        } else {
            Err(self.reject(
                function,
                &format!(
                    "illegal call in state {:?} (allowed in {:?})",
                    self.phase(),
                    allowed
                ),
            ))
        }
    }
}

/// The live instance behind a component pointer.
///
/// # Safety
/// A non-NULL `c` must be a pointer fmi2Instantiate returned for this `C` (the magic catches
/// freed or foreign pointers in the common cases).
pub unsafe fn component<'a, C: Component>(c: fmi2Component) -> Option<&'a mut C> {
    if c.is_null() {
        return None;
    }
    // SAFETY: see above.
    let inst = unsafe { &mut *(c as *mut C) };
    inst.is_live().then_some(inst)
}

/// Runs `f` on the instance behind `c`: Error for NULL, Fatal after a panic. `c` is what
/// the importer passed to an exported function: NULL, or a pointer fmi2Instantiate returned
/// (the standard's contract, checked as far as `component` can).
#[allow(clippy::not_unsafe_ptr_arg_deref)]
pub fn with_component<C: Component>(
    c: fmi2Component,
    f: impl FnOnce(&mut C) -> Status,
) -> fmi2Status {
    let Some(inst) = (unsafe { component::<C>(c) }) else {
        return fmi2Error;
    };
    if inst.phase() == Phase::Fatal {
        inst.reject(
            "fmi2",
            "the instance is in the Fatal state after an internal error",
        );
        return fmi2Error;
    }
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(status) => status.code(),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            if let Some(inst) = unsafe { component::<C>(c) } {
                inst.set_fatal();
                inst.log(
                    Status::Fatal,
                    Category::Error,
                    &format!("internal error (panic): {what}"),
                );
            }
            fmi2Fatal
        }
    }
}

/// The value references of a get/set call, or a logged Error for NULL arrays with nvr > 0.
///
/// # Safety
/// With nvr > 0 and non-NULL pointers, `vr` must hold nvr elements.
pub unsafe fn value_references<'a, C: Component, T>(
    inst: &C,
    function: &str,
    vr: *const fmi2ValueReference,
    nvr: size_t,
    values: *const T,
) -> Result<&'a [fmi2ValueReference], Status> {
    if nvr == 0 {
        return Ok(&[]);
    }
    if vr.is_null() || values.is_null() {
        return Err(inst.reject(
            function,
            &format!("NULL value reference or value array with nvr = {nvr}"),
        ));
    }
    // SAFETY: the importer passes arrays of nvr elements.
    Ok(unsafe { std::slice::from_raw_parts(vr, nvr) })
}

/// fmi2SetDebugLogging's category names.
///
/// # Safety
/// With n > 0 and a non-NULL pointer, `categories` must hold n strings.
pub unsafe fn category_names(
    n: size_t,
    categories: *const fmi2String,
) -> Result<Vec<String>, String> {
    if n > 0 && categories.is_null() {
        return Err("NULL categories with nCategories > 0".into());
    }
    (0..n)
        // SAFETY: categories has n elements.
        .map(|i| {
            unsafe { string_arg(*categories.add(i)) }.ok_or_else(|| "NULL category name".into())
        })
        .collect()
}

/// What fmi2Instantiate was given, once checked (`instantiate`).
pub struct Instantiation {
    pub name: String,
    pub logger: Logger,
    pub environment: fmi2ComponentEnvironment,
    pub resource_location: Option<String>,
    pub logging_on: bool,
}

/// fmi2Instantiate: checks the callbacks, the name, the type (Co-Simulation only) and the
/// GUID (`expected_guid`), logs why it refuses (as `model` when the name is missing), and
/// boxes the instance `make` builds. NULL for every refusal and after a panic.
///
/// # Safety
/// Non-NULL pointers must be what FMI 2.0 says: NUL-terminated strings and an
/// fmi2CallbackFunctions struct.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate<C>(
    model: &str,
    expected_guid: impl FnOnce() -> String,
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
    make: impl FnOnce(Instantiation) -> C,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL callbacks point to an fmi2CallbackFunctions struct.
        let callbacks = unsafe { *functions };
        let Some(logger) = callbacks.logger else {
            return std::ptr::null_mut();
        };
        let env = callbacks.componentEnvironment;
        let name = unsafe { string_arg(instance_name) }.unwrap_or_default();
        let complain = |message: &str| {
            let shown = if name.is_empty() { model } else { &name };
            send_log(
                logger,
                env,
                &c_string_lossy(shown),
                Status::Error,
                "logStatusError",
                &format!("fmi2Instantiate: {message}"),
            );
            std::ptr::null_mut()
        };
        if name.is_empty() {
            return complain("NULL or empty instance name");
        }
        if fmu_type != fmi2CoSimulation {
            return complain(&format!(
                "fmuType {fmu_type} is not supported: {model} provides Co-Simulation only"
            ));
        }
        let expected = expected_guid();
        match unsafe { string_arg(fmu_guid) } {
            Some(g) if g == expected => {}
            Some(g) => {
                return complain(&format!(
                    "GUID {g} does not match this binary's {expected}: modelDescription.xml and binary differ"
                ))
            }
            None => return complain("NULL GUID"),
        }
        let inst = make(Instantiation {
            name,
            logger,
            environment: env,
            resource_location: unsafe { string_arg(resource_location) },
            logging_on: logging_on != fmi2False,
        });
        Box::into_raw(Box::new(inst)) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi2SetupExperiment's start and stop times, checked: a finite start, a finite stop at or
/// after it when defined.
pub fn experiment_times(
    start_time: f64,
    stop_time_defined: fmi2Boolean,
    stop_time: f64,
) -> Result<(f64, Option<f64>), String> {
    if !start_time.is_finite() {
        return Err(format!("startTime = {start_time} is not finite"));
    }
    if stop_time_defined == fmi2False {
        return Ok((start_time, None));
    }
    if !(stop_time.is_finite() && stop_time >= start_time) {
        return Err(format!(
            "stopTime = {stop_time} must be finite and >= startTime = {start_time}"
        ));
    }
    Ok((start_time, Some(stop_time)))
}

/// fmi2DoStep's arguments, checked against the instance time `now` and the stop time: a
/// positive finite step from the current time, ending no later than the stop time.
pub fn step_arguments(now: f64, t: f64, h: f64, stop_time: Option<f64>) -> Result<(), String> {
    if !(h > 0.0 && h.is_finite()) {
        return Err(format!(
            "communicationStepSize = {h} must be > 0 and finite"
        ));
    }
    let tolerance = 1e-9 * now.abs().max(1.0) + 1e-12;
    if !t.is_finite() || (t - now).abs() > tolerance {
        return Err(format!(
            "currentCommunicationPoint = {t} is not the instance time {now}"
        ));
    }
    if let Some(stop) = stop_time {
        let end = t + h;
        if end > stop + 1e-9 * stop.abs().max(1.0) + 1e-12 {
            return Err(format!("the step ends at {end}, past the stop time {stop}"));
        }
    }
    Ok(())
}
