//! FoilHull physics: a ship with flapping hydrofoils in waves, as a pure-Rust library.
//!
//! Modules follow the domain (DESIGN.md): `hull` and `lewis` (geometry, hydrostatics, the
//! fitted default ship, the Wigley III, catamarans as paired demihulls), `presets` (the other
//! seeds' ships and every preset's particulars against its paper's), `mesh` (panel mesh and
//! GDF export for BEM codes), `offsets` (user geometry: an offsets CSV or a GDF mesh cut into
//! stations, their Lewis sections), `section` (2D Ursell-Tasai hydrodynamics), `close_fit`
//! (2D hydrodynamics of any section shape: Frank's close-fit sources, irregular frequencies
//! removed), `twin_section` (a catamaran's pair of sections, with or without their
//! interaction), `strip` (strip theory at forward speed on Lewis, close-fit or twin
//! sections), `wamit` (BEM
//! databases as Capytaine writes them), `hydrodynamics` (the tabulated linear hydrodynamics
//! both produce, and the STF speed terms), `roll_damping` (viscous roll damping), `radiation`
//! (Cummins memory: retardation, fitted state space, convolution), `waves`, `ship` and
//! `integrator` (time domain), `frequency_domain` (RAOs, spectra, natural frequencies).
//! `foil` (the unsteady time-domain foil: Wagner states, added mass, polar with stall and
//! dynamic stall, free surface, drag), `free_surface` (steady 2D foil lift beneath the
//! linearised free surface vs submergence and Froude number: reference vortex lattice and
//! the fast factor the foil uses), the foils on the ship (`ship::ShipFoil`,
//! `Ship::with_foils`: horizontal and vertical, fixed, active, spring or commanded pitch, at
//! any speed >= 0; `ship::ShipMotion`: the forced-motion rig, harmonic or host-sampled motion
//! with the foils' loads at G; `Ship::free_running`: the surge degree of freedom, free running
//! on a propulsion thrust or on the foils alone) and `foil_linear` (the core seed's linearised wing terms, eqs.
//! 14-35, in the frequency domain), `foil_control` (the pitch laws of an external foil
//! controller, the FoilController FMU: the active rule with an angle-of-attack limit, Naito &
//! Isshiki's intermittent stall-avoiding control, PD roll control by an antisymmetric pair of
//! bow wings), `added_resistance` (mean added resistance in head waves
//! from the ship's own motions: Gerritsma-Beukelman radiated energy plus the Faltinsen
//! short-wave reflection; regular and irregular seas; from the RAOs, or from the time-domain
//! motions as the ship runs, `RunningAddedResistance`) and `resistance` (calm-water resistance
//! R(U) of a hull: ITTC-57 friction with a form factor, Holtrop & Mennen or Michell wave
//! resistance, or a user table). Sign conventions live in `dof`, water properties and the
//! dispersion relation in `water`.
//!
//! A typical use: `Hull::default_ship()` -> `strip::hydro_database` (or
//! `wamit::read_database`) -> `ship::ShipDefinition::new` -> `frequency_domain::rao`, or
//! `radiation::fit_database` + `waves::WaveField::new` -> `ship::Ship::new` (or
//! `Ship::with_foils`) and `advance`, `foil_outputs`.

// `!(x > 0.0)` is the NaN-rejecting comparison this crate uses on purpose.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod added_resistance;
pub mod close_fit;
pub mod dof;
pub mod error;
pub mod foil;
pub mod foil_control;
pub mod foil_linear;
pub mod foil_reference;
pub mod free_surface;
pub mod frequency_domain;
pub mod hull;
pub mod hydrodynamics;
pub mod integrator;
pub mod lewis;
pub mod mesh;
pub mod offsets;
pub mod presets;
pub mod radiation;
pub mod resistance;
pub mod roll_damping;
pub mod section;
pub mod ship;
pub mod strip;
pub mod thin_ship;
pub mod twin_section;
pub mod wamit;
pub mod water;
pub mod waves;

pub use error::{ModelError, Result};
