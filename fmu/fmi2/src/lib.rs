//! The FMI 2.0 C types (fmi2TypesPlatform.h, fmi2FunctionTypes.h, declared with libc types),
//! the Co-Simulation states and call statuses, and the logger call shared by FoilHull's two
//! C boundaries, `FoilHull.so` (crate `foilhull-fmu`) and `FoilController.so` (crate
//! `foilhull-controller-fmu`). No exported symbol lives here, so both cdylibs can link it.
//! Helpers that read C arguments are here too: each one checks what FMI 2.0 allows the
//! importer to pass (NULL arrays with zero length, NULL strings), and the instance's `Log`.

#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use foilhull_model_description::LOG_CATEGORIES;
use std::ffi::{CStr, CString};

pub mod entry;
pub mod types;
pub use types::*;

/// The FMI 2.0 Co-Simulation states.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl Phase {
    pub fn code(self) -> u8 {
        self as u8
    }

    pub fn from_code(code: u8) -> Option<Self> {
        use Phase::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
            Fatal,
        ]
        .into_iter()
        .find(|p| p.code() == code)
    }
}

/// Status of a call, converted to fmi2Status at the boundary.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

impl Status {
    pub fn code(self) -> fmi2Status {
        self as fmi2Status
    }
}

/// `s` as a C string, every NUL replaced (messages and names are never refused).
pub fn c_string_lossy(s: &str) -> CString {
    CString::new(s.replace('\0', "?")).unwrap_or_default()
}

/// Calls the logger with `message` escaped for printf. `environment` is only passed on.
#[allow(clippy::not_unsafe_ptr_arg_deref)]
pub fn send_log(
    logger: Logger,
    environment: fmi2ComponentEnvironment,
    instance_name: &CString,
    status: Status,
    category: &str,
    message: &str,
) {
    let category = c_string_lossy(category);
    let message = c_string_lossy(&message.replace('%', "%%"));
    // SAFETY: the logger is the importer's callback; every string is NUL-terminated and
    // lives until the call returns.
    unsafe {
        logger(
            environment,
            instance_name.as_ptr(),
            status.code(),
            category.as_ptr(),
            message.as_ptr(),
        );
    }
}

/// A C string argument copied into Rust (None for NULL).
///
/// # Safety
/// A non-NULL `s` must be NUL-terminated (FMI 2.0 strings are).
pub unsafe fn string_arg(s: fmi2String) -> Option<String> {
    if s.is_null() {
        None
    } else {
        // SAFETY: a non-NULL fmi2String is NUL-terminated (FMI 2.0).
        Some(unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned())
    }
}

// The log categories (name, description) come from the model description's single list;
// the `Category` discriminants index into it.
const _: () = assert!(LOG_CATEGORIES.len() == 6);

/// A message's log category (index into `LOG_CATEGORIES`; 0 is logAll).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    Error = 1,
    Warning = 2,
    StatusDiscard = 3,
    StatusError = 4,
    Events = 5,
}

/// The importer's logger and environment. The environment pointer is never dereferenced, only
/// passed back to the logger.
struct Callbacks {
    logger: Logger,
    environment: fmi2ComponentEnvironment,
}

// SAFETY: the FMU never dereferences the environment; the standard lets an importer call an
// instance from any thread (one call at a time), and the callbacks go with the instance.
unsafe impl Send for Callbacks {}

/// An instance's logging: the importer's callback, the instance name and the debug-logging
/// settings of fmi2SetDebugLogging. Errors, discards and warnings are always sent; events
/// only when debug logging is on and their category is enabled.
pub struct Log {
    name_c: CString,
    callbacks: Callbacks,
    logging_on: bool,
    categories: [bool; 6],
}

impl Log {
    pub fn new(
        instance_name: &str,
        logger: Logger,
        environment: fmi2ComponentEnvironment,
        logging_on: bool,
    ) -> Self {
        Self {
            name_c: c_string_lossy(instance_name),
            callbacks: Callbacks {
                logger,
                environment,
            },
            logging_on,
            categories: [true; 6],
        }
    }

    /// Sends `message` (plain text; % is escaped here) to the importer's logger.
    pub fn log(&self, status: Status, category: Category, message: &str) {
        // What the caller must hear about is logged whatever the debug-logging settings: a
        // status above Ok means nothing without its reason.
        let always = status != Status::Ok;
        let enabled = self.logging_on && self.categories[category as usize];
        if !(always || enabled) {
            return;
        }
        send_log(
            self.callbacks.logger,
            self.callbacks.environment,
            &self.name_c,
            status,
            LOG_CATEGORIES[category as usize].0,
            message,
        );
    }

    /// fmi2SetDebugLogging: no categories switches every one; unknown names are refused
    /// (nothing changes).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        if categories.is_empty() {
            self.logging_on = on;
            self.categories = [true; 6];
            return Ok(());
        }
        let mut indices = Vec::new();
        for c in categories {
            match LOG_CATEGORIES.iter().position(|(k, _)| k == c) {
                Some(i) => indices.push(i),
                None => {
                    return Err(format!(
                        "unknown log category \"{c}\" (known: {:?})",
                        LOG_CATEGORIES.iter().map(|(k, _)| *k).collect::<Vec<_>>()
                    ))
                }
            }
        }
        if on {
            if !self.logging_on {
                // Logging switched on for these categories only.
                self.categories = [false; 6];
            }
            self.logging_on = true;
        }
        for i in indices {
            if i == 0 {
                self.categories = [on; 6];
            } else {
                self.categories[i] = on;
            }
        }
        Ok(())
    }
}
