//! The hull's linear hydrodynamics in one tabulated form, whatever produced it (strip theory
//! or a BEM database): zero-speed radiation A0(w), B0(w), A_inf; hydrostatics C; wave
//! excitation X(w, beta) per unit wave amplitude. Matrices are 6x6 in WAMIT order (surge ..
//! yaw, see `dof`), about the centre of gravity; excitation phases refer to the wave elevation
//! at the ship-frame origin (midship) with the e^{+i w t} convention.
//!
//! Forward speed enters through `radiation_at_speed` (Salvesen-Tuck-Faltinsen, notes section 2).

use crate::dof::{HEAVE, PITCH, SWAY, YAW};
use crate::error::{ModelError, Result};
use nalgebra::{Matrix6, Vector6};
use num_complex::Complex64;

#[derive(Debug, Clone, PartialEq)]
pub struct HydroDatabase {
    /// Where the data came from ("strip theory", a file path...).
    pub source: String,
    /// Oscillation frequencies (rad/s), strictly ascending, > 0.
    pub omega: Vec<f64>,
    /// Zero-speed added mass A0(w) at each `omega`.
    pub added_mass: Vec<Matrix6<f64>>,
    /// Zero-speed radiation damping B0(w) at each `omega`.
    pub damping: Vec<Matrix6<f64>>,
    /// Infinite-frequency added mass.
    pub added_mass_infinite: Matrix6<f64>,
    /// Hydrostatic restoring matrix about G.
    pub hydrostatics: Matrix6<f64>,
    /// Wave headings (rad) of the excitation table, ascending in [0, 2 pi).
    pub headings: Vec<f64>,
    /// Absolute wave frequencies (rad/s) of the excitation table, ascending.
    pub excitation_omega: Vec<f64>,
    /// Excitation force per unit wave amplitude, `[heading][frequency]`.
    pub excitation: Vec<Vec<Vector6<Complex64>>>,
    /// Ship speed (m/s) at which the excitation table was computed (0 for BEM data).
    pub excitation_speed: f64,
}

/// Index and weight of linear interpolation of `x` in the ascending grid `xs` (clamped).
fn bracket(xs: &[f64], x: f64) -> (usize, f64) {
    let n = xs.len();
    if n == 1 || x <= xs[0] {
        return (0, 0.0);
    }
    if x >= xs[n - 1] {
        return (n - 2, 1.0);
    }
    let i = xs.partition_point(|&v| v <= x) - 1;
    (i, (x - xs[i]) / (xs[i + 1] - xs[i]))
}

impl HydroDatabase {
    /// Structural checks: sizes agree, grids ascend, every number is finite.
    pub fn validate(&self) -> Result<()> {
        let bad = |reason: String| {
            Err(ModelError::InvalidInput {
                name: format!("hydrodynamic database ({})", self.source),
                reason,
            })
        };
        if self.omega.len() < 2 {
            return bad("needs at least two radiation frequencies".into());
        }
        if self.added_mass.len() != self.omega.len() || self.damping.len() != self.omega.len() {
            return bad("added mass / damping tables do not match the frequency list".into());
        }
        if self.omega.windows(2).any(|w| !(w[1] > w[0])) || !(self.omega[0] > 0.0) {
            return bad("radiation frequencies must be > 0 and strictly ascending".into());
        }
        if self.excitation_omega.windows(2).any(|w| !(w[1] > w[0])) {
            return bad("excitation frequencies must be strictly ascending".into());
        }
        if self.headings.is_empty() || self.excitation_omega.is_empty() {
            return bad("excitation table is empty".into());
        }
        if self.excitation.len() != self.headings.len()
            || self
                .excitation
                .iter()
                .any(|row| row.len() != self.excitation_omega.len())
        {
            return bad("excitation table does not match its headings and frequencies".into());
        }
        let finite_m = |m: &Matrix6<f64>| m.iter().all(|v| v.is_finite());
        if !self.added_mass.iter().chain(&self.damping).all(finite_m)
            || !finite_m(&self.added_mass_infinite)
            || !finite_m(&self.hydrostatics)
        {
            return bad("non-finite radiation or hydrostatic coefficient".into());
        }
        if self
            .excitation
            .iter()
            .flatten()
            .any(|v| v.iter().any(|c| !c.re.is_finite() || !c.im.is_finite()))
        {
            return bad("non-finite excitation".into());
        }
        Ok(())
    }

    /// Zero-speed A0(w), B0(w), linearly interpolated; clamped to the table's ends.
    pub fn radiation_at(&self, omega: f64) -> (Matrix6<f64>, Matrix6<f64>) {
        let (i, t) = bracket(&self.omega, omega);
        if self.omega.len() == 1 {
            return (self.added_mass[0], self.damping[0]);
        }
        let a = self.added_mass[i] * (1.0 - t) + self.added_mass[i + 1] * t;
        let b = self.damping[i] * (1.0 - t) + self.damping[i + 1] * t;
        (a, b)
    }

    /// Excitation per unit amplitude of a wave of absolute frequency `omega` and heading
    /// `heading` (rad), bilinear in frequency and (periodic) heading.
    pub fn excitation_at(&self, omega: f64, heading: f64) -> Vector6<Complex64> {
        let two_pi = std::f64::consts::TAU;
        let h = heading.rem_euclid(two_pi);
        let nh = self.headings.len();
        // Periodic bracket in heading.
        let (j0, j1, s) = if nh == 1 {
            (0, 0, 0.0)
        } else {
            let k = self.headings.partition_point(|&v| v <= h);
            let (j0, j1) = if k == 0 || k == nh {
                (nh - 1, 0)
            } else {
                (k - 1, k)
            };
            let h0 = self.headings[j0];
            let mut span = self.headings[j1] - h0;
            let mut d = h - h0;
            if span <= 0.0 {
                span += two_pi;
            }
            if d < 0.0 {
                d += two_pi;
            }
            (j0, j1, d / span)
        };
        let at = |j: usize| -> Vector6<Complex64> {
            let row = &self.excitation[j];
            if row.len() == 1 {
                return row[0];
            }
            let (i, t) = bracket(&self.excitation_omega, omega);
            row[i] * Complex64::new(1.0 - t, 0.0) + row[i + 1] * Complex64::new(t, 0.0)
        };
        at(j0) * Complex64::new(1.0 - s, 0.0) + at(j1) * Complex64::new(s, 0.0)
    }
}

/// The Salvesen-Tuck-Faltinsen speed operator: L35 = 1, L26 = -1 (notes section 2).
pub fn speed_operator() -> Matrix6<f64> {
    let mut l = Matrix6::zeros();
    l[(HEAVE, PITCH)] = 1.0;
    l[(SWAY, YAW)] = -1.0;
    l
}

/// Forward-speed radiation coefficients at encounter frequency `omega_e` from zero-speed
/// A0, B0 evaluated at `omega_e` (STF without transom terms):
/// A(U) = A0 - (U/w^2)(B0 L - L^T B0) + (U^2/w^2) L^T A0 L,
/// B(U) = B0 + U (A0 L - L^T A0) + (U^2/w^2) L^T B0 L.
pub fn radiation_at_speed(
    a0: &Matrix6<f64>,
    b0: &Matrix6<f64>,
    omega_e: f64,
    speed: f64,
) -> (Matrix6<f64>, Matrix6<f64>) {
    let l = speed_operator();
    let lt = l.transpose();
    let w2 = omega_e * omega_e;
    let a = a0 - (b0 * l - lt * b0) * (speed / w2) + lt * a0 * l * (speed * speed / w2);
    let b = b0 + (a0 * l - lt * a0) * speed + lt * b0 * l * (speed * speed / w2);
    (a, b)
}

/// Encounter frequency w_e = w - k U cos(beta) for a wave of absolute frequency `omega` and
/// wavenumber `k` (DESIGN.md: beta = 180 deg is head seas, so w_e > w there).
pub fn encounter_frequency(omega: f64, wavenumber: f64, speed: f64, heading: f64) -> f64 {
    // libm: the same cosine on every platform, so seeded seas stay bit-identical.
    omega - wavenumber * speed * libm::cos(heading)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dof::HEAVE;

    #[test]
    fn speed_terms_follow_stf_for_heave_pitch() {
        let mut a0 = Matrix6::zeros();
        let mut b0 = Matrix6::zeros();
        a0[(HEAVE, HEAVE)] = 3.0;
        b0[(HEAVE, HEAVE)] = 2.0;
        a0[(PITCH, PITCH)] = 5.0;
        let (u, w) = (1.5, 0.8);
        let (a, b) = radiation_at_speed(&a0, &b0, w, u);
        assert!((a[(HEAVE, PITCH)] - (-(u / (w * w)) * 2.0)).abs() < 1e-12);
        assert!((a[(PITCH, HEAVE)] - (u / (w * w)) * 2.0).abs() < 1e-12);
        assert!((b[(HEAVE, PITCH)] - u * 3.0).abs() < 1e-12);
        assert!((b[(PITCH, HEAVE)] + u * 3.0).abs() < 1e-12);
        assert!((a[(PITCH, PITCH)] - (5.0 + u * u / (w * w) * 3.0)).abs() < 1e-12);
        assert!((b[(PITCH, PITCH)] - u * u / (w * w) * 2.0).abs() < 1e-12);
        let (a_0, b_0) = radiation_at_speed(&a0, &b0, w, 0.0);
        assert_eq!((a_0, b_0), (a0, b0));
    }

    #[test]
    fn head_seas_raise_the_encounter_frequency() {
        let (w, k) = (0.8, 0.8 * 0.8 / 9.81);
        assert!(encounter_frequency(w, k, 5.0, std::f64::consts::PI) > w);
        assert!(encounter_frequency(w, k, 5.0, 0.0) < w);
    }
}
