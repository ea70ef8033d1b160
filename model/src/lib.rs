//! FoilHull physics: a ship with flapping hydrofoils in waves, as a pure-Rust library.
//!
//! Modules follow the domain (DESIGN.md): `hull` and `lewis` (geometry, hydrostatics),
//! `section` (2D hydrodynamics), `strip` (strip theory at forward speed), `wamit` (BEM
//! databases), `hydrodynamics` (the tabulated linear hydrodynamics both produce), `radiation`
//! (Cummins memory), `waves`, `ship` and `integrator` (time domain), `frequency_domain`.
//! Sign conventions live in `dof`.

// `!(x > 0.0)` is the NaN-rejecting comparison this crate uses on purpose.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod dof;
pub mod error;
pub mod frequency_domain;
pub mod hull;
pub mod hydrodynamics;
pub mod integrator;
pub mod lewis;
pub mod mesh;
pub mod radiation;
pub mod roll_damping;
pub mod section;
pub mod ship;
pub mod strip;
pub mod wamit;
pub mod water;
pub mod waves;

pub use error::{ModelError, Result};
