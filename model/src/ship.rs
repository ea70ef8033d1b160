//! The ship: its linear definition (hull, hydrodynamic database, inertia, speed) shared by
//! the frequency-domain solver, and the time-domain 4-DOF model (sway, heave, roll, pitch).
//!
//! Time domain (Cummins, with Salvesen-Tuck-Faltinsen speed terms; notes section 2): with
//! zero-speed kernel K0(s) = B0 + s (A0 - A0_inf) and L the speed operator (L35 = 1),
//! (M + A_inf) xdd + [B_visc + U (A_inf L - L^T A_inf)] xd + [C - U^2 L^T A_inf L] x
//!   + K0 * xd + U [K0 L - L^T K0] * x - U^2 L^T (K0/s) L * x = F_exc + F_ext,
//! which is term by term the frequency-domain system of `frequency_domain` at w_e. Every
//! kernel K0_ij is realised once (`radiation`) as c^T (sI - A)^{-1} b and driven by the
//! displacement x_j: its state w then yields K0 * x = c^T w, K0 * xd = c^T A w + c^T b x_j and
//! (K0/s) * x = c^T A^{-1} w, so one realisation serves all three terms.

use crate::dof::{HEAVE, PITCH, ROLL, SHIP_DOFS};
use crate::error::{ModelError, Result};
use crate::hull::Hull;
use crate::hydrodynamics::HydroDatabase;
use crate::water::Water;
use nalgebra::Matrix6;

/// Everything the linear ship needs, in one place: both solvers read it.
#[derive(Debug, Clone, PartialEq)]
pub struct ShipDefinition {
    pub hull: Hull,
    pub database: HydroDatabase,
    pub water: Water,
    /// Mean forward speed U (m/s).
    pub speed_m_s: f64,
    /// Rigid-body inertia about G (WAMIT dof order).
    pub mass_matrix: Matrix6<f64>,
    /// Linear viscous damping added to the radiation damping (roll).
    pub viscous_damping: Matrix6<f64>,
    /// Viscous roll damping ratio that produced `viscous_damping`.
    pub roll_damping_ratio: f64,
}

/// Rigid-body mass matrix about G: diag(m, m, m, m Rxx^2, m Ryy^2, m Rzz^2).
pub fn rigid_body_mass_matrix(hull: &Hull) -> Matrix6<f64> {
    let p = &hull.mass;
    let m = p.mass_kg;
    Matrix6::from_diagonal(&nalgebra::Vector6::new(
        m,
        m,
        m,
        m * p.rxx_m * p.rxx_m,
        m * p.ryy_m * p.ryy_m,
        m * p.rzz_m * p.rzz_m,
    ))
}

impl ShipDefinition {
    /// A ship of `hull` with `database` at speed U. The viscous roll damping is the linear
    /// B44 = 2 zeta sqrt(C44 (I44 + A44(w_n))) at the roll natural frequency.
    pub fn new(
        hull: Hull,
        database: HydroDatabase,
        water: Water,
        speed_m_s: f64,
        roll_damping_ratio: f64,
    ) -> Result<Self> {
        crate::error::non_negative("ship.speed", speed_m_s)?;
        crate::error::in_range("hull.rollDampingRatio", roll_damping_ratio, 0.0, 1.0)?;
        database.validate()?;
        let mass_matrix = rigid_body_mass_matrix(&hull);
        if mass_matrix.iter().any(|v| !v.is_finite()) || !(hull.mass.mass_kg > 0.0) {
            return Err(crate::error::invalid(
                "hull.mass",
                hull.mass.mass_kg,
                "mass properties must be finite and positive",
            ));
        }
        let mut def = Self {
            hull,
            database,
            water,
            speed_m_s,
            mass_matrix,
            viscous_damping: Matrix6::zeros(),
            roll_damping_ratio,
        };
        if roll_damping_ratio > 0.0 {
            let roll = 2; // index of roll among the four ship dofs
            let wn = crate::frequency_domain::natural_frequency(&def, roll)?;
            let (a, _) = crate::frequency_domain::radiation_4dof(&def, wn);
            let c44 = def.database.hydrostatics[(ROLL, ROLL)];
            let i44 = def.mass_matrix[(ROLL, ROLL)] + a[(roll, roll)];
            def.viscous_damping[(ROLL, ROLL)] = 2.0 * roll_damping_ratio * (c44 * i44).sqrt();
        }
        Ok(def)
    }
}

/// Heave and pitch positions among the four ship dofs (state order of `SHIP_DOFS`).
pub(crate) const HEAVE4: usize = 1;
pub(crate) const PITCH4: usize = 3;
const _: () = assert!(SHIP_DOFS[HEAVE4] == HEAVE && SHIP_DOFS[PITCH4] == PITCH);
