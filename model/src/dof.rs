//! Degrees of freedom and the one place for the sign conventions of DESIGN.md.
//!
//! Ship frame: x forward, y to port, z up, origin midship on the calm waterline; motions are
//! taken at the centre of gravity G = (xG, 0, zG). Rotations are right-handed: roll positive
//! starboard down, pitch positive bow down. Complex amplitudes use e^{+i w t} (core seed,
//! WAMIT); wave heading beta is the direction of travel from +x towards +y (180 deg = head).

/// Index into 6x6 hydrodynamic matrices (WAMIT / Capytaine order).
pub const SURGE: usize = 0;
pub const SWAY: usize = 1;
pub const HEAVE: usize = 2;
pub const ROLL: usize = 3;
pub const PITCH: usize = 4;
pub const YAW: usize = 5;

/// The four degrees of freedom of the time-domain ship, in state order.
pub const SHIP_DOFS: [usize; 4] = [SWAY, HEAVE, ROLL, PITCH];
/// Names of the four ship degrees of freedom, in state order.
pub const SHIP_DOF_NAMES: [&str; 4] = ["sway", "heave", "roll", "pitch"];

/// Vertical displacement (m, up) of a hull point at (x, y) for heave, roll, pitch about G.
pub fn vertical_displacement(heave: f64, roll: f64, pitch: f64, x_rel_g: f64, y: f64) -> f64 {
    heave + y * roll - x_rel_g * pitch
}

/// Transverse displacement (m, to port) of a hull point at height z above G for sway, roll, yaw.
pub fn transverse_displacement(sway: f64, roll: f64, yaw: f64, x_rel_g: f64, z_rel_g: f64) -> f64 {
    sway - z_rel_g * roll + x_rel_g * yaw
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bow_down_pitch_lowers_the_bow_and_starboard_down_roll_lowers_starboard() {
        assert!(vertical_displacement(0.0, 0.0, 0.1, 10.0, 0.0) < 0.0);
        assert!(vertical_displacement(0.0, 0.1, 0.0, 0.0, -3.0) < 0.0);
        // A keel point below G moves to port when the ship rolls starboard down.
        assert!(transverse_displacement(0.0, 0.1, 0.0, 0.0, -2.0) > 0.0);
    }
}
