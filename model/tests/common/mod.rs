//! Shared set-up of the ship tests: the default ship with strip-theory hydrodynamics.
#![allow(dead_code)]

use foilhull_model::dof::SHIP_DOFS;
use foilhull_model::hull::Hull;
use foilhull_model::radiation::{fit_database, RadiationFitOptions, RadiationModel};
use foilhull_model::ship::ShipDefinition;
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::water::Water;

pub const KNOTS: f64 = 1852.0 / 3600.0;
pub const SEED_SPEED_M_S: f64 = 10.6 * KNOTS;
pub const ROLL_DAMPING_RATIO: f64 = 0.04;

pub fn default_ship(speed_m_s: f64) -> ShipDefinition {
    let hull = Hull::default_ship().expect("default hull");
    let options = StripOptions::default_for(&hull, speed_m_s);
    let db = hydro_database(&hull, &options).expect("strip theory");
    ShipDefinition::new(hull, db, Water::default(), speed_m_s, ROLL_DAMPING_RATIO).expect("ship")
}

pub fn fitted(def: &ShipDefinition) -> RadiationModel {
    fit_database(&def.database, &SHIP_DOFS, &RadiationFitOptions::default()).expect("fit")
}

/// Amplitude and phase (e^{+i w t}: x = Re(X e^{i w t})) of the steady harmonic at `omega`
/// in samples (t, x), by least squares on cos/sin.
pub fn harmonic(samples: &[(f64, f64)], omega: f64) -> num_complex::Complex64 {
    let (mut cc, mut ss, mut cs, mut xc, mut xs) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for &(t, x) in samples {
        let (s, c) = (omega * t).sin_cos();
        cc += c * c;
        ss += s * s;
        cs += c * s;
        xc += x * c;
        xs += x * s;
    }
    // x = p cos + q sin; X = p - i q.
    let det = cc * ss - cs * cs;
    let p = (xc * ss - xs * cs) / det;
    let q = (xs * cc - xc * cs) / det;
    num_complex::Complex64::new(p, -q)
}
