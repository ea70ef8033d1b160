//! The single table of FoilHull's FMU variables. Everything that names a variable — the
//! modelDescription.xml generator, the value-reference dispatch of the `fmu` crate, the HTML
//! documentation and the OSP model description — reads this table; nothing is written twice.
//!
//! Each variable carries a `Key`, the meaning the FMU dispatches on, so value references are
//! assigned here and only here.

pub mod table;

pub use table::{
    variable, variables, Causality, Initial, Key, Start, VarType, Variability, Variable,
};
