//! Water properties shared by every physics module.

use crate::error::{positive, Result};

/// Standard gravity used throughout (m/s^2).
pub const GRAVITY: f64 = 9.81;
/// Sea-water density of the core seed (kg/m^3).
pub const SEA_WATER_DENSITY: f64 = 1025.0;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Water {
    pub density_kg_m3: f64,
    pub gravity_m_s2: f64,
    /// Water depth (m); `f64::INFINITY` is deep water.
    pub depth_m: f64,
}

impl Default for Water {
    fn default() -> Self {
        Self {
            density_kg_m3: SEA_WATER_DENSITY,
            gravity_m_s2: GRAVITY,
            depth_m: f64::INFINITY,
        }
    }
}

impl Water {
    pub fn new(density_kg_m3: f64, depth_m: f64) -> Result<Self> {
        positive("water.density", density_kg_m3)?;
        if !(depth_m > 0.0) {
            return Err(crate::error::invalid(
                "water.depth",
                depth_m,
                "must be > 0 (use infinity for deep water)",
            ));
        }
        Ok(Self {
            density_kg_m3,
            gravity_m_s2: GRAVITY,
            depth_m,
        })
    }

    pub fn is_deep(&self) -> bool {
        self.depth_m.is_infinite()
    }
}
