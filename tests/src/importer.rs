//! A small safe importer of FMI 2.0 Co-Simulation units: unzip the .fmu into a fresh
//! temporary directory, dlopen `binaries/linux64/<modelIdentifier>.so` with libloading,
//! resolve the fmi2* functions, and wrap an instance in methods that check every status.
//!
//! Every call returns `Err(ImportError::Call { .. })` unless the FMU answers exactly fmi2OK
//! (fmi-notes.md item 12: the normal path returns OK), so tests can match on the status.
//! The logger callback records each message (with its category and status) in a per-instance
//! sink passed as componentEnvironment, and echoes it to stderr when asked to. The logger is
//! declared with the five fixed arguments of fmi2CallbackLogger: the message is a printf
//! format, printed with `%%` read as `%` (the FMU passes no variadic arguments we would need).

use crate::description::{ModelDescription, ScalarVariable, VarKind};
use libloading::Library;
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

type Component = *mut c_void;
type FmiStatus = c_int;
type FmiBoolean = c_int;
type ValueReference = c_uint;
type FmuState = *mut c_void;

type LoggerFn =
    unsafe extern "C" fn(*mut c_void, *const c_char, FmiStatus, *const c_char, *const c_char);
type AllocateFn = unsafe extern "C" fn(usize, usize) -> *mut c_void;
type FreeFn = unsafe extern "C" fn(*mut c_void);
type StepFinishedFn = unsafe extern "C" fn(*mut c_void, FmiStatus);

/// fmi2CallbackFunctions.
#[repr(C)]
struct CallbackFunctions {
    logger: Option<LoggerFn>,
    allocate_memory: Option<AllocateFn>,
    free_memory: Option<FreeFn>,
    step_finished: Option<StepFinishedFn>,
    component_environment: *mut c_void,
}

/// fmi2Status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    /// A value outside the fmi2Status enumeration.
    Illegal(i32),
}

impl Status {
    fn from_c(status: FmiStatus) -> Status {
        match status {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            other => Status::Illegal(other),
        }
    }
}

/// What went wrong while importing or calling the FMU.
#[derive(Debug, Clone, PartialEq)]
pub enum ImportError {
    Io(String),
    Zip(String),
    Description(String),
    Library(String),
    /// fmi2Instantiate returned NULL.
    Instantiate,
    /// A call returned a status other than fmi2OK.
    Call {
        function: &'static str,
        status: Status,
    },
    /// A variable name or type the model description does not have.
    Variable(String),
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ImportError::Io(m) => write!(f, "i/o: {m}"),
            ImportError::Zip(m) => write!(f, "zip: {m}"),
            ImportError::Description(m) => write!(f, "modelDescription.xml: {m}"),
            ImportError::Library(m) => write!(f, "shared library: {m}"),
            ImportError::Instantiate => write!(f, "fmi2Instantiate returned NULL"),
            ImportError::Call { function, status } => write!(f, "{function} returned {status:?}"),
            ImportError::Variable(m) => write!(f, "variable: {m}"),
        }
    }
}

impl std::error::Error for ImportError {}

fn io_error(context: &Path, e: std::io::Error) -> ImportError {
    ImportError::Io(format!("{}: {e}", context.display()))
}

/// A value of any FMI 2.0 scalar type.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    /// The start value of a variable, parsed from the model description.
    pub fn start_of(sv: &ScalarVariable) -> Option<Result<Value, ImportError>> {
        let start = sv.start.as_deref()?;
        let bad =
            |e: String| ImportError::Description(format!("{}: start {start:?}: {e}", sv.name));
        Some(match sv.kind {
            VarKind::Real => start
                .trim()
                .parse::<f64>()
                .map(Value::Real)
                .map_err(|e| bad(e.to_string())),
            VarKind::Integer | VarKind::Enumeration => start
                .trim()
                .parse::<i32>()
                .map(Value::Integer)
                .map_err(|e| bad(e.to_string())),
            VarKind::Boolean => match start.trim() {
                "true" | "1" => Ok(Value::Boolean(true)),
                "false" | "0" => Ok(Value::Boolean(false)),
                _ => Err(bad("not a boolean".into())),
            },
            VarKind::String => Ok(Value::String(start.to_string())),
        })
    }
}

/// One logger message.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    pub instance: String,
    pub status: Status,
    pub category: String,
    pub message: String,
}

struct LogSink {
    echo: bool,
    records: Mutex<Vec<LogRecord>>,
}

unsafe fn c_text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn logger(
    env: *mut c_void,
    instance: *const c_char,
    status: FmiStatus,
    category: *const c_char,
    message: *const c_char,
) {
    let record = LogRecord {
        instance: c_text(instance),
        status: Status::from_c(status),
        category: c_text(category),
        message: c_text(message).replace("%%", "%"),
    };
    if env.is_null() {
        eprintln!("[fmu, no environment] {record:?}");
        return;
    }
    let sink = &*(env as *const LogSink);
    if sink.echo {
        eprintln!(
            "[{} {:?} {}] {}",
            record.instance, record.status, record.category, record.message
        );
    }
    if let Ok(mut records) = sink.records.lock() {
        records.push(record);
    }
}

unsafe extern "C" fn allocate_memory(n: usize, size: usize) -> *mut c_void {
    libc::calloc(n, size)
}

unsafe extern "C" fn free_memory(p: *mut c_void) {
    libc::free(p)
}

/// The resolved fmi2* functions (valid while the library stays loaded).
#[allow(clippy::type_complexity)]
struct Api {
    instantiate: unsafe extern "C" fn(
        *const c_char,
        c_int,
        *const c_char,
        *const c_char,
        *const CallbackFunctions,
        FmiBoolean,
        FmiBoolean,
    ) -> Component,
    free_instance: unsafe extern "C" fn(Component),
    setup_experiment:
        unsafe extern "C" fn(Component, FmiBoolean, f64, f64, FmiBoolean, f64) -> FmiStatus,
    enter_initialization_mode: unsafe extern "C" fn(Component) -> FmiStatus,
    exit_initialization_mode: unsafe extern "C" fn(Component) -> FmiStatus,
    terminate: unsafe extern "C" fn(Component) -> FmiStatus,
    reset: unsafe extern "C" fn(Component) -> FmiStatus,
    get_real: unsafe extern "C" fn(Component, *const ValueReference, usize, *mut f64) -> FmiStatus,
    get_integer:
        unsafe extern "C" fn(Component, *const ValueReference, usize, *mut c_int) -> FmiStatus,
    get_boolean:
        unsafe extern "C" fn(Component, *const ValueReference, usize, *mut FmiBoolean) -> FmiStatus,
    get_string: unsafe extern "C" fn(
        Component,
        *const ValueReference,
        usize,
        *mut *const c_char,
    ) -> FmiStatus,
    set_real:
        unsafe extern "C" fn(Component, *const ValueReference, usize, *const f64) -> FmiStatus,
    set_integer:
        unsafe extern "C" fn(Component, *const ValueReference, usize, *const c_int) -> FmiStatus,
    set_boolean: unsafe extern "C" fn(
        Component,
        *const ValueReference,
        usize,
        *const FmiBoolean,
    ) -> FmiStatus,
    set_string: unsafe extern "C" fn(
        Component,
        *const ValueReference,
        usize,
        *const *const c_char,
    ) -> FmiStatus,
    do_step: unsafe extern "C" fn(Component, f64, f64, FmiBoolean) -> FmiStatus,
    get_fmu_state: unsafe extern "C" fn(Component, *mut FmuState) -> FmiStatus,
    set_fmu_state: unsafe extern "C" fn(Component, FmuState) -> FmiStatus,
    free_fmu_state: unsafe extern "C" fn(Component, *mut FmuState) -> FmiStatus,
    serialized_size: unsafe extern "C" fn(Component, FmuState, *mut usize) -> FmiStatus,
    serialize: unsafe extern "C" fn(Component, FmuState, *mut u8, usize) -> FmiStatus,
    deserialize: unsafe extern "C" fn(Component, *const u8, usize, *mut FmuState) -> FmiStatus,
}

macro_rules! resolve {
    ($lib:expr, $name:literal) => {{
        // SAFETY: the symbol is an fmi2 function of the standard's signature; the pointer is
        // only used while `$lib` stays loaded (the Fmu owns both).
        let symbol = unsafe { $lib.get(concat!($name, "\0").as_bytes()) }
            .map_err(|e| ImportError::Library(format!("{}: {e}", $name)))?;
        *symbol
    }};
}

impl Api {
    fn resolve(lib: &Library) -> Result<Api, ImportError> {
        Ok(Api {
            instantiate: resolve!(lib, "fmi2Instantiate"),
            free_instance: resolve!(lib, "fmi2FreeInstance"),
            setup_experiment: resolve!(lib, "fmi2SetupExperiment"),
            enter_initialization_mode: resolve!(lib, "fmi2EnterInitializationMode"),
            exit_initialization_mode: resolve!(lib, "fmi2ExitInitializationMode"),
            terminate: resolve!(lib, "fmi2Terminate"),
            reset: resolve!(lib, "fmi2Reset"),
            get_real: resolve!(lib, "fmi2GetReal"),
            get_integer: resolve!(lib, "fmi2GetInteger"),
            get_boolean: resolve!(lib, "fmi2GetBoolean"),
            get_string: resolve!(lib, "fmi2GetString"),
            set_real: resolve!(lib, "fmi2SetReal"),
            set_integer: resolve!(lib, "fmi2SetInteger"),
            set_boolean: resolve!(lib, "fmi2SetBoolean"),
            set_string: resolve!(lib, "fmi2SetString"),
            do_step: resolve!(lib, "fmi2DoStep"),
            get_fmu_state: resolve!(lib, "fmi2GetFMUstate"),
            set_fmu_state: resolve!(lib, "fmi2SetFMUstate"),
            free_fmu_state: resolve!(lib, "fmi2FreeFMUstate"),
            serialized_size: resolve!(lib, "fmi2SerializedFMUstateSize"),
            serialize: resolve!(lib, "fmi2SerializeFMUstate"),
            deserialize: resolve!(lib, "fmi2DeSerializeFMUstate"),
        })
    }
}

/// An unpacked and loaded FMU. The unpack directory is removed on drop.
pub struct Fmu {
    api: Api,
    library: Option<Library>,
    dir: PathBuf,
    description: ModelDescription,
}

static UNPACK_COUNTER: AtomicUsize = AtomicUsize::new(0);

fn fresh_temp_dir() -> Result<PathBuf, ImportError> {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.subsec_nanos())
        .unwrap_or(0);
    loop {
        let n = UNPACK_COUNTER.fetch_add(1, Ordering::Relaxed);
        let dir =
            std::env::temp_dir().join(format!("foilhull-fmu-{}-{nanos}-{n}", std::process::id()));
        match std::fs::create_dir(&dir) {
            Ok(()) => return Ok(dir),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(io_error(&dir, e)),
        }
    }
}

/// Extracts a zip archive into `dir` (entries with `..` or absolute paths are refused).
pub fn unzip(archive: &Path, dir: &Path) -> Result<(), ImportError> {
    let file = std::fs::File::open(archive).map_err(|e| io_error(archive, e))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| ImportError::Zip(e.to_string()))?;
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(|e| ImportError::Zip(e.to_string()))?;
        let relative = entry
            .enclosed_name()
            .ok_or_else(|| ImportError::Zip(format!("unsafe entry name {:?}", entry.name())))?;
        let out = dir.join(relative);
        if entry.is_dir() {
            std::fs::create_dir_all(&out).map_err(|e| io_error(&out, e))?;
            continue;
        }
        if let Some(parent) = out.parent() {
            std::fs::create_dir_all(parent).map_err(|e| io_error(parent, e))?;
        }
        let mut f = std::fs::File::create(&out).map_err(|e| io_error(&out, e))?;
        std::io::copy(&mut entry, &mut f).map_err(|e| io_error(&out, e))?;
    }
    Ok(())
}

/// `file://` URI of a directory, percent-encoding everything but unreserved characters and `/`.
pub fn file_uri(dir: &Path) -> String {
    let mut uri = String::from("file://");
    for b in dir.to_string_lossy().bytes() {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

impl Fmu {
    /// Unzips `fmu_path` into a fresh temporary directory, parses modelDescription.xml and
    /// loads `binaries/linux64/<modelIdentifier>.so`.
    pub fn load(fmu_path: &Path) -> Result<Fmu, ImportError> {
        let dir = fresh_temp_dir()?;
        match Self::load_into(fmu_path, &dir) {
            Ok(fmu) => Ok(fmu),
            Err(e) => {
                let _ = std::fs::remove_dir_all(&dir);
                Err(e)
            }
        }
    }

    fn load_into(fmu_path: &Path, dir: &Path) -> Result<Fmu, ImportError> {
        unzip(fmu_path, dir)?;
        let xml_path = dir.join("modelDescription.xml");
        let xml = std::fs::read_to_string(&xml_path).map_err(|e| io_error(&xml_path, e))?;
        let description = ModelDescription::parse(&xml).map_err(ImportError::Description)?;
        let so = dir
            .join("binaries")
            .join("linux64")
            .join(format!("{}.so", description.model_identifier));
        // SAFETY: loading runs the library's initialisers; the FMU is ours and has none
        // beyond the Rust runtime's.
        let library = unsafe { Library::new(&so) }
            .map_err(|e| ImportError::Library(format!("{}: {e}", so.display())))?;
        let api = Api::resolve(&library)?;
        Ok(Fmu {
            api,
            library: Some(library),
            dir: dir.to_path_buf(),
            description,
        })
    }

    pub fn description(&self) -> &ModelDescription {
        &self.description
    }

    /// The unpack directory.
    pub fn unpack_dir(&self) -> &Path {
        &self.dir
    }

    /// `file://` URI of the unpacked resources/ directory.
    pub fn resource_uri(&self) -> String {
        file_uri(&self.dir.join("resources"))
    }

    /// fmi2Instantiate for Co-Simulation with the model description's GUID, the unpacked
    /// resources and a recording logger (echoing to stderr if `echo`).
    pub fn instantiate(
        &self,
        name: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance<'_>, ImportError> {
        self.instantiate_with(name, &self.description.guid.clone(), logging_on, echo)
    }

    /// fmi2Instantiate with an explicit GUID (to test that a wrong one is refused).
    pub fn instantiate_with(
        &self,
        name: &str,
        guid: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance<'_>, ImportError> {
        let c_name = CString::new(name).map_err(|e| ImportError::Variable(e.to_string()))?;
        let c_guid = CString::new(guid).map_err(|e| ImportError::Variable(e.to_string()))?;
        let c_resources =
            CString::new(self.resource_uri()).map_err(|e| ImportError::Io(e.to_string()))?;
        let sink = Box::new(LogSink {
            echo,
            records: Mutex::new(Vec::new()),
        });
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(logger),
            allocate_memory: Some(allocate_memory),
            free_memory: Some(free_memory),
            step_finished: None,
            component_environment: &*sink as *const LogSink as *mut c_void,
        });
        // SAFETY: every pointer is valid for the call; `callbacks` and `sink` live in the
        // Instance as long as the component (the FMU may keep the callbacks pointer).
        let component = unsafe {
            (self.api.instantiate)(
                c_name.as_ptr(),
                1,
                c_guid.as_ptr(),
                c_resources.as_ptr(),
                &*callbacks,
                0,
                FmiBoolean::from(logging_on),
            )
        };
        if component.is_null() {
            return Err(ImportError::Instantiate);
        }
        Ok(Instance {
            fmu: self,
            component,
            _callbacks: callbacks,
            sink,
        })
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        drop(self.library.take());
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// A saved FMU state of one instance (freed with the instance if not freed before).
pub struct FmuStateHandle(FmuState);

/// One instance of the FMU, freed on drop.
pub struct Instance<'a> {
    fmu: &'a Fmu,
    component: Component,
    _callbacks: Box<CallbackFunctions>,
    sink: Box<LogSink>,
}

fn check(function: &'static str, status: FmiStatus) -> Result<(), ImportError> {
    match Status::from_c(status) {
        Status::Ok => Ok(()),
        status => Err(ImportError::Call { function, status }),
    }
}

impl<'a> Instance<'a> {
    pub fn description(&self) -> &'a ModelDescription {
        &self.fmu.description
    }

    /// The logger messages received so far.
    pub fn log(&self) -> Vec<LogRecord> {
        self.sink
            .records
            .lock()
            .map(|r| r.clone())
            .unwrap_or_default()
    }

    /// fmi2SetupExperiment without tolerance; `stop_time` None = stopTimeDefined false.
    pub fn setup_experiment(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), ImportError> {
        let (defined, stop) = match stop_time {
            Some(t) => (1, t),
            None => (0, 0.0),
        };
        // SAFETY: valid component.
        check("fmi2SetupExperiment", unsafe {
            (self.fmu.api.setup_experiment)(self.component, 0, 0.0, start_time, defined, stop)
        })
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), ImportError> {
        // SAFETY: valid component.
        check("fmi2EnterInitializationMode", unsafe {
            (self.fmu.api.enter_initialization_mode)(self.component)
        })
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), ImportError> {
        // SAFETY: valid component.
        check("fmi2ExitInitializationMode", unsafe {
            (self.fmu.api.exit_initialization_mode)(self.component)
        })
    }

    /// Setup, enter and exit initialisation in one.
    pub fn initialize(
        &mut self,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), ImportError> {
        self.setup_experiment(start_time, stop_time)?;
        self.enter_initialization_mode()?;
        self.exit_initialization_mode()
    }

    pub fn do_step(&mut self, time: f64, step: f64) -> Result<(), ImportError> {
        // SAFETY: valid component.
        check("fmi2DoStep", unsafe {
            (self.fmu.api.do_step)(self.component, time, step, 1)
        })
    }

    pub fn terminate(&mut self) -> Result<(), ImportError> {
        // SAFETY: valid component.
        check("fmi2Terminate", unsafe {
            (self.fmu.api.terminate)(self.component)
        })
    }

    pub fn reset(&mut self) -> Result<(), ImportError> {
        // SAFETY: valid component.
        check("fmi2Reset", unsafe { (self.fmu.api.reset)(self.component) })
    }

    pub fn get_real(&self, vrs: &[u32]) -> Result<Vec<f64>, ImportError> {
        let mut values = vec![0.0; vrs.len()];
        // SAFETY: arrays of length nvr.
        check("fmi2GetReal", unsafe {
            (self.fmu.api.get_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })?;
        Ok(values)
    }

    pub fn get_integer(&self, vrs: &[u32]) -> Result<Vec<i32>, ImportError> {
        let mut values = vec![0; vrs.len()];
        // SAFETY: arrays of length nvr.
        check("fmi2GetInteger", unsafe {
            (self.fmu.api.get_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })?;
        Ok(values)
    }

    pub fn get_boolean(&self, vrs: &[u32]) -> Result<Vec<bool>, ImportError> {
        let mut values = vec![0; vrs.len()];
        // SAFETY: arrays of length nvr.
        check("fmi2GetBoolean", unsafe {
            (self.fmu.api.get_boolean)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })?;
        Ok(values.into_iter().map(|b| b != 0).collect())
    }

    pub fn get_string(&self, vrs: &[u32]) -> Result<Vec<String>, ImportError> {
        let mut values: Vec<*const c_char> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: arrays of length nvr; the strings are copied before the next call.
        check("fmi2GetString", unsafe {
            (self.fmu.api.get_string)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })?;
        // SAFETY: the FMU returns NUL-terminated strings valid until the next call.
        Ok(values.into_iter().map(|p| unsafe { c_text(p) }).collect())
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), ImportError> {
        assert_eq!(vrs.len(), values.len(), "set_real: one value per reference");
        // SAFETY: arrays of length nvr.
        check("fmi2SetReal", unsafe {
            (self.fmu.api.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), ImportError> {
        assert_eq!(
            vrs.len(),
            values.len(),
            "set_integer: one value per reference"
        );
        // SAFETY: arrays of length nvr.
        check("fmi2SetInteger", unsafe {
            (self.fmu.api.set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), ImportError> {
        assert_eq!(
            vrs.len(),
            values.len(),
            "set_boolean: one value per reference"
        );
        let values: Vec<FmiBoolean> = values.iter().map(|&b| FmiBoolean::from(b)).collect();
        // SAFETY: arrays of length nvr.
        check("fmi2SetBoolean", unsafe {
            (self.fmu.api.set_boolean)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), ImportError> {
        assert_eq!(
            vrs.len(),
            values.len(),
            "set_string: one value per reference"
        );
        let owned: Vec<CString> = values
            .iter()
            .map(|s| CString::new(*s).map_err(|e| ImportError::Variable(e.to_string())))
            .collect::<Result<_, _>>()?;
        let pointers: Vec<*const c_char> = owned.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: arrays of length nvr; the FMU copies the strings (fmi-notes.md item 4).
        check("fmi2SetString", unsafe {
            (self.fmu.api.set_string)(self.component, vrs.as_ptr(), vrs.len(), pointers.as_ptr())
        })
    }

    fn lookup(&self, name: &str) -> Result<&'a ScalarVariable, ImportError> {
        self.fmu
            .description
            .variable(name)
            .ok_or_else(|| ImportError::Variable(format!("no variable named {name}")))
    }

    /// Gets a variable by name with the call of its type.
    pub fn get(&self, name: &str) -> Result<Value, ImportError> {
        let sv = self.lookup(name)?;
        let vr = [sv.value_reference];
        Ok(match sv.kind {
            VarKind::Real => Value::Real(self.get_real(&vr)?[0]),
            VarKind::Integer | VarKind::Enumeration => Value::Integer(self.get_integer(&vr)?[0]),
            VarKind::Boolean => Value::Boolean(self.get_boolean(&vr)?[0]),
            VarKind::String => Value::String(self.get_string(&vr)?.remove(0)),
        })
    }

    /// Gets a Real variable by name.
    pub fn get_real_by_name(&self, name: &str) -> Result<f64, ImportError> {
        match self.get(name)? {
            Value::Real(x) => Ok(x),
            other => Err(ImportError::Variable(format!(
                "{name} is not Real: {other:?}"
            ))),
        }
    }

    /// Sets a variable by name; the value's type must match the variable's.
    pub fn set(&mut self, name: &str, value: &Value) -> Result<(), ImportError> {
        let sv = self.lookup(name)?;
        let vr = [sv.value_reference];
        match (sv.kind, value) {
            (VarKind::Real, Value::Real(x)) => self.set_real(&vr, &[*x]),
            (VarKind::Integer | VarKind::Enumeration, Value::Integer(x)) => {
                self.set_integer(&vr, &[*x])
            }
            (VarKind::Boolean, Value::Boolean(x)) => self.set_boolean(&vr, &[*x]),
            (VarKind::String, Value::String(x)) => self.set_string(&vr, &[x.as_str()]),
            (kind, value) => Err(ImportError::Variable(format!(
                "{name} is {kind:?}, not {value:?}"
            ))),
        }
    }

    /// fmi2GetFMUstate into a new state.
    pub fn get_state(&mut self) -> Result<FmuStateHandle, ImportError> {
        let mut state: FmuState = std::ptr::null_mut();
        // SAFETY: valid component; a NULL state asks the FMU for a new one.
        check("fmi2GetFMUstate", unsafe {
            (self.fmu.api.get_fmu_state)(self.component, &mut state)
        })?;
        Ok(FmuStateHandle(state))
    }

    pub fn set_state(&mut self, state: &FmuStateHandle) -> Result<(), ImportError> {
        // SAFETY: a state of this instance.
        check("fmi2SetFMUstate", unsafe {
            (self.fmu.api.set_fmu_state)(self.component, state.0)
        })
    }

    pub fn free_state(&mut self, mut state: FmuStateHandle) -> Result<(), ImportError> {
        // SAFETY: a state of this instance, freed once.
        check("fmi2FreeFMUstate", unsafe {
            (self.fmu.api.free_fmu_state)(self.component, &mut state.0)
        })
    }

    pub fn serialize_state(&mut self, state: &FmuStateHandle) -> Result<Vec<u8>, ImportError> {
        let mut size = 0usize;
        // SAFETY: a state of this instance.
        check("fmi2SerializedFMUstateSize", unsafe {
            (self.fmu.api.serialized_size)(self.component, state.0, &mut size)
        })?;
        let mut bytes = vec![0u8; size];
        // SAFETY: a buffer of `size` bytes.
        check("fmi2SerializeFMUstate", unsafe {
            (self.fmu.api.serialize)(self.component, state.0, bytes.as_mut_ptr(), size)
        })?;
        Ok(bytes)
    }

    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<FmuStateHandle, ImportError> {
        let mut state: FmuState = std::ptr::null_mut();
        // SAFETY: a buffer of `bytes.len()` bytes.
        check("fmi2DeSerializeFMUstate", unsafe {
            (self.fmu.api.deserialize)(self.component, bytes.as_ptr(), bytes.len(), &mut state)
        })?;
        Ok(FmuStateHandle(state))
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: the component came from fmi2Instantiate and is freed once.
        unsafe { (self.fmu.api.free_instance)(self.component) };
    }
}
