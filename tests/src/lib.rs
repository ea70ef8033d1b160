//! Cross-tool tests of the packaged FMU: a small safe importer of FMI 2.0 Co-Simulation
//! units (dlopen with libloading, the C API behind safe methods, the modelDescription.xml
//! parsed with quick-xml), the default-scenario runner and its statistics. The `packaging`
//! binary and the Rust tests in `tests/tests/` both use it, so the summary printed by
//! `cargo run --release -p packaging` and the tests exercise the same code path.

pub mod description;
pub mod importer;
pub mod paths;
pub mod scenario;

pub use description::{ModelDescription, ScalarVariable, VarKind};
pub use importer::{Fmu, ImportError, Instance, LogRecord, Status, Value};
