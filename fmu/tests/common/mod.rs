//! Test harness: instances driven through the exported extern "C" functions, with a logger
//! that records every message in a buffer reached through componentEnvironment.
#![allow(dead_code)]

use foilhull_fmu::*;
use foilhull_model_description::{variables, VarType};
use libc::{c_char, c_int, c_void};
use std::ffi::{CStr, CString};
use std::sync::Mutex;

#[derive(Debug, Clone)]
pub struct Message {
    pub instance: String,
    pub status: c_int,
    pub category: String,
    pub text: String,
    /// The message as received (a printf format).
    pub raw: String,
}

#[derive(Default)]
pub struct Log {
    pub messages: Mutex<Vec<Message>>,
}

impl Log {
    pub fn all(&self) -> Vec<Message> {
        self.messages.lock().unwrap().clone()
    }
    pub fn clear(&self) {
        self.messages.lock().unwrap().clear();
    }
    pub fn contains(&self, needle: &str) -> bool {
        self.all().iter().any(|m| m.text.contains(needle))
    }
    pub fn last(&self) -> String {
        self.all()
            .last()
            .map(|m| m.text.clone())
            .unwrap_or_default()
    }
}

unsafe fn text(s: *const c_char) -> String {
    if s.is_null() {
        "<NULL>".into()
    } else {
        CStr::from_ptr(s).to_string_lossy().into_owned()
    }
}

/// A logger with the five fixed arguments. Stable Rust cannot define a variadic function;
/// the FMU always passes a message without conversions (every % escaped), so no variadic
/// argument is read, and on x86-64 SysV calling a non-variadic function through a variadic
/// pointer is ABI compatible (the caller only sets %al in addition).
unsafe extern "C" fn record(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let log = &*(env as *const Log);
    // printf would turn %% back into %.
    let raw = text(message);
    let text_ = raw.replace("%%", "%");
    log.messages.lock().unwrap().push(Message {
        instance: text(instance),
        status,
        category: text(category),
        text: text_,
        raw,
    });
}

pub fn logger() -> Logger {
    type Fixed =
        unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char);
    // SAFETY: see `record`.
    unsafe { std::mem::transmute::<Fixed, Logger>(record as Fixed) }
}

pub fn callbacks(env: *mut c_void) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(logger()),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: env,
    }
}

pub fn vr(name: &str) -> u32 {
    variables()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

pub fn cstr(s: &str) -> CString {
    CString::new(s).unwrap()
}

/// One instance and its log.
pub struct Fmu {
    pub c: fmi2Component,
    pub log: Box<Log>,
}

// SAFETY (tests): an Fmu is used by one thread at a time.
unsafe impl Send for Fmu {}

impl Fmu {
    pub fn new(name: &str) -> Self {
        Self::with_location(name, None)
    }

    pub fn with_location(name: &str, location: Option<&str>) -> Self {
        let log = Box::<Log>::default();
        let cb = callbacks(&*log as *const Log as *mut c_void);
        let n = cstr(name);
        let g = cstr(&guid());
        let loc = location.map(cstr);
        let c = unsafe {
            fmi2Instantiate(
                n.as_ptr(),
                fmi2CoSimulation,
                g.as_ptr(),
                loc.as_ref().map_or(std::ptr::null(), |l| l.as_ptr()),
                &cb,
                fmi2False,
                fmi2False,
            )
        };
        assert!(!c.is_null(), "instantiate failed: {:?}", log.all());
        Self { c, log }
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> c_int {
        unsafe {
            fmi2SetupExperiment(
                self.c,
                fmi2False,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter(&self) -> c_int {
        unsafe { fmi2EnterInitializationMode(self.c) }
    }

    pub fn exit(&self) -> c_int {
        unsafe { fmi2ExitInitializationMode(self.c) }
    }

    /// Setup (start 0, no stop), enter and exit initialisation; asserts OK.
    pub fn init(&self) {
        assert_eq!(self.setup(0.0, None), fmi2OK);
        assert_eq!(self.enter(), fmi2OK);
        assert_eq!(self.exit(), fmi2OK, "{:?}", self.log.all());
    }

    pub fn set_real(&self, name: &str, v: f64) -> c_int {
        let r = vr(name);
        unsafe { fmi2SetReal(self.c, &r, 1, &v) }
    }

    pub fn set_integer(&self, name: &str, v: i32) -> c_int {
        let r = vr(name);
        unsafe { fmi2SetInteger(self.c, &r, 1, &v) }
    }

    pub fn set_boolean(&self, name: &str, v: bool) -> c_int {
        let r = vr(name);
        let b = v as fmi2Boolean;
        unsafe { fmi2SetBoolean(self.c, &r, 1, &b) }
    }

    /// The bare ship: detaches the default foil[1] (the only foil enabled by default).
    pub fn no_foils(&self) {
        assert_eq!(self.set_boolean("foil[1].enabled", false), fmi2OK);
    }

    pub fn set_string(&self, name: &str, v: &str) -> c_int {
        let r = vr(name);
        let s = cstr(v);
        let p = s.as_ptr();
        unsafe { fmi2SetString(self.c, &r, 1, &p) }
    }

    pub fn get_real(&self, name: &str) -> f64 {
        let r = vr(name);
        let mut v = f64::NAN;
        let s = unsafe { fmi2GetReal(self.c, &r, 1, &mut v) };
        assert_eq!(s, fmi2OK, "get {name}: {:?}", self.log.all());
        v
    }

    pub fn get_reals(&self, refs: &[u32]) -> Vec<f64> {
        let mut v = vec![f64::NAN; refs.len()];
        let s = unsafe { fmi2GetReal(self.c, refs.as_ptr(), refs.len(), v.as_mut_ptr()) };
        assert_eq!(s, fmi2OK, "{:?}", self.log.all());
        v
    }

    pub fn step(&self, t: f64, h: f64) -> c_int {
        unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
    }
}

/// Value references of every Real output.
pub fn output_refs() -> Vec<u32> {
    variables()
        .iter()
        .filter(|v| {
            v.var_type == VarType::Real
                && v.causality == foilhull_model_description::Causality::Output
        })
        .map(|v| v.value_reference)
        .collect()
}

/// Runs `n` steps of `h` from `t0`, returning the outputs after each step (bit patterns).
pub fn run(fmu: &Fmu, t0: f64, h: f64, n: usize) -> Vec<Vec<u64>> {
    let refs = output_refs();
    let mut t = t0;
    let mut out = Vec::new();
    for _ in 0..n {
        assert_eq!(fmu.step(t, h), fmi2OK, "{:?}", fmu.log.all());
        t += h;
        out.push(fmu.get_reals(&refs).iter().map(|v| v.to_bits()).collect());
    }
    out
}

/// The serialised bytes of the FMU state `st` of `fmu`.
pub fn serialize(fmu: &Fmu, st: fmi2FMUstate) -> Vec<u8> {
    let mut n = 0;
    unsafe {
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, st, &mut n), fmi2OK);
        let mut b = vec![0u8; n];
        assert_eq!(
            fmi2SerializeFMUstate(fmu.c, st, b.as_mut_ptr() as *mut _, n),
            fmi2OK
        );
        b
    }
}

/// The serialised bytes of `fmu`'s current state (taken, serialised, freed).
pub fn serialize_now(fmu: &Fmu) -> Vec<u8> {
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(fmu.c, &mut st), fmi2OK);
        let bytes = serialize(fmu, st);
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut st), fmi2OK);
        bytes
    }
}
