//! Hull geometry: a hull described by Lewis sections, its hydrostatics and inertia.
//! (Skeleton: the parametric default ship, hydrostatics and exports are issue 2 item 2.)

use crate::error::Result;
use crate::lewis::LewisForm;

/// One transverse section of the hull.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Station (m) from midship, positive forward.
    pub x_m: f64,
    /// Waterline beam (m), full width.
    pub beam_m: f64,
    /// Draft (m) of the section below the calm waterline.
    pub draft_m: f64,
    /// Sectional area coefficient A_s / (b T).
    pub area_coefficient: f64,
}

impl Section {
    /// The Lewis form of this section (clamped into the Lewis family near the ends).
    pub fn lewis(&self) -> Result<LewisForm> {
        LewisForm::new_clamped(self.beam_m, self.draft_m, self.area_coefficient)
    }
}

/// Mass and its distribution; the centre of gravity is in the ship frame (origin midship on
/// the calm waterline, z up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MassProperties {
    pub mass_kg: f64,
    pub xg_m: f64,
    pub zg_m: f64,
    pub rxx_m: f64,
    pub ryy_m: f64,
    pub rzz_m: f64,
}

/// A hull: sections ordered from stern to bow, plus its loading condition.
#[derive(Debug, Clone, PartialEq)]
pub struct Hull {
    pub name: String,
    pub length_m: f64,
    pub sections: Vec<Section>,
    pub mass: MassProperties,
}
