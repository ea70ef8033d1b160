//! FoilController's exported C functions called directly with what a careless importer
//! passes: NULL components, arrays and callbacks, a wrong GUID, a ModelExchange request,
//! calls out of order, a step past the stop time: fmi2Error (or NULL from fmi2Instantiate)
//! with a logged reason, never a crash.

use foilhull_controller_fmu::*;
use foilhull_fmi2::*;
use foilhull_model_description::controller_guid;
use libc::{c_char, c_int, c_void};
use std::ffi::{CStr, CString};
use std::sync::Mutex;

/// The logger's record of messages (reached through componentEnvironment).
#[derive(Default)]
struct Messages(Mutex<Vec<String>>);

/// A logger with the five fixed arguments: the FMU passes messages without conversions (every
/// % escaped), and on x86-64 SysV a non-variadic callee is ABI compatible with the variadic
/// pointer type.
unsafe extern "C" fn record(
    env: *mut c_void,
    _instance: *const c_char,
    _status: c_int,
    _category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() || message.is_null() {
        return;
    }
    let log = &*(env as *const Messages);
    let text = CStr::from_ptr(message).to_string_lossy().into_owned();
    log.0.lock().unwrap().push(text);
}

fn callbacks(log: &Messages) -> fmi2CallbackFunctions {
    type Fixed =
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: see `record`.
    let logger = unsafe { std::mem::transmute::<Fixed, Logger>(record as Fixed) };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: log as *const Messages as *mut c_void,
    }
}

fn instantiate(log: &Messages, guid: &str, kind: fmi2Type) -> fmi2Component {
    let name = CString::new("c_api").unwrap();
    let guid = CString::new(guid).unwrap();
    let cb = callbacks(log);
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            kind,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            fmi2False,
            fmi2False,
        )
    }
}

fn last(log: &Messages) -> String {
    log.0.lock().unwrap().last().cloned().unwrap_or_default()
}

#[test]
fn null_pointers_wrong_guid_and_model_exchange_are_refused() {
    let log = Messages::default();
    unsafe {
        assert_eq!(
            fmi2DoStep(std::ptr::null_mut(), 0.0, 0.05, fmi2True),
            fmi2Error
        );
        assert_eq!(fmi2Terminate(std::ptr::null_mut()), fmi2Error);
        fmi2FreeInstance(std::ptr::null_mut());
        let name = CString::new("x").unwrap();
        let guid = CString::new(controller_guid()).unwrap();
        let none = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            fmi2False,
            fmi2False,
        );
        assert!(none.is_null());
    }
    assert!(instantiate(&log, "{not-the-guid}", fmi2CoSimulation).is_null());
    assert!(last(&log).contains("GUID"), "{}", last(&log));
    assert!(instantiate(&log, &controller_guid(), fmi2ModelExchange).is_null());
    assert!(last(&log).contains("Co-Simulation only"), "{}", last(&log));

    let c = instantiate(&log, &controller_guid(), fmi2CoSimulation);
    assert!(!c.is_null());
    unsafe {
        let vr = [1u32];
        assert_eq!(fmi2SetReal(c, vr.as_ptr(), 1, std::ptr::null()), fmi2Error);
        assert_eq!(
            fmi2GetStatus(c, fmi2DoStepStatus, std::ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(
            fmi2SetupExperiment(c, fmi2False, 0.0, f64::NAN, fmi2False, 0.0),
            fmi2Error
        );
        assert!(last(&log).contains("startTime"), "{}", last(&log));
        // Values are read from initialisation mode on, not before.
        assert_eq!(
            fmi2GetReal(c, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2Error
        );
        assert!(last(&log).contains("illegal call"), "{}", last(&log));
        assert_eq!(
            fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 10.0),
            fmi2OK
        );
        assert_eq!(fmi2EnterInitializationMode(c), fmi2OK);
        let mut value = 0.0;
        assert_eq!(fmi2GetReal(c, std::ptr::null(), 1, &mut value), fmi2Error);
        assert!(last(&log).contains("NULL"), "{}", last(&log));
        // A zero-length call with NULL arrays is legal.
        assert_eq!(
            fmi2GetReal(c, std::ptr::null(), 0, std::ptr::null_mut()),
            fmi2OK
        );
        assert_eq!(fmi2ExitInitializationMode(c), fmi2OK);
        assert_eq!(fmi2DoStep(c, 0.0, 20.0, fmi2True), fmi2Error);
        assert!(last(&log).contains("stop time"), "{}", last(&log));
        assert_eq!(fmi2DoStep(c, 0.0, 0.05, fmi2True), fmi2OK);
        let mut time = 0.0;
        assert_eq!(
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut time),
            fmi2OK
        );
        assert_eq!(time, 0.05);
        fmi2FreeInstance(c);
    }
}
