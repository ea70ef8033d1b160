//! Lewis forms: two-parameter conformal maps of the unit circle onto ship-like sections.
//!
//! z = Ms (zeta + a1/zeta + a3/zeta^3); contour for theta in [0, pi/2] (keel to waterline):
//! y = Ms[(1 + a1) sin th - a3 sin 3th], z = -Ms[(1 - a1) cos th + a3 cos 3th]
//! (seakeeping-notes.md section 3; Journee & Adegeest, TU Delft report 1370, ch. 3).

use crate::error::{invalid, positive, Result};
use std::f64::consts::PI;

/// A Lewis section of waterline beam `beam_m`, draft `draft_m` and area coefficient `sigma`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LewisForm {
    pub beam_m: f64,
    pub draft_m: f64,
    pub sigma: f64,
    pub a1: f64,
    pub a3: f64,
    /// Scale factor Ms of the map (m).
    pub scale_m: f64,
}

/// Admissible range of sigma for a beam/draft ratio H0 = b/(2T): no loops, no re-entrant
/// contour (conventional limits; the ratio is mirrored for H0 < 1).
pub fn sigma_limits(h0: f64) -> (f64, f64) {
    let h = if h0 >= 1.0 { h0 } else { 1.0 / h0 };
    let lo = 3.0 * PI / 32.0 * (2.0 - 1.0 / h);
    let hi = PI / 32.0 * (10.0 + h + 1.0 / h);
    (lo, hi.min(1.0))
}

impl LewisForm {
    /// Exact Lewis form; an impossible (b, T, sigma) triple is an error naming the parameter.
    pub fn new(beam_m: f64, draft_m: f64, sigma: f64) -> Result<Self> {
        positive("section.beam", beam_m)?;
        positive("section.draft", draft_m)?;
        positive("section.sigma", sigma)?;
        let h0 = beam_m / (2.0 * draft_m);
        let (lo, hi) = sigma_limits(h0);
        if sigma <= lo || sigma >= hi {
            return Err(invalid(
                "section.sigma",
                sigma,
                &format!(
                    "no Lewis form for beam/draft {:.3}: area coefficient must lie in ({lo:.4}, {hi:.4})",
                    beam_m / draft_m
                ),
            ));
        }
        Ok(Self::solve(beam_m, draft_m, sigma))
    }

    /// As `new`, but an area coefficient outside the admissible range is clamped just inside
    /// it (used near the ends of a hull, where parametric forms leave the Lewis family).
    pub fn new_clamped(beam_m: f64, draft_m: f64, sigma: f64) -> Result<Self> {
        positive("section.beam", beam_m)?;
        positive("section.draft", draft_m)?;
        crate::error::finite("section.sigma", sigma)?;
        let (lo, hi) = sigma_limits(beam_m / (2.0 * draft_m));
        let margin = 1e-3 * (hi - lo);
        Ok(Self::solve(
            beam_m,
            draft_m,
            sigma.clamp(lo + margin, hi - margin),
        ))
    }

    fn solve(beam_m: f64, draft_m: f64, sigma: f64) -> Self {
        let h0 = beam_m / (2.0 * draft_m);
        let r = (h0 - 1.0) / (h0 + 1.0);
        let c1 = (3.0 + 4.0 * sigma / PI) + (1.0 - 4.0 * sigma / PI) * r * r;
        let a3 = (-c1 + 3.0 + (9.0 - 2.0 * c1).sqrt()) / c1;
        let a1 = (1.0 + a3) * r;
        let scale_m = 0.5 * beam_m / (1.0 + a1 + a3);
        Self {
            beam_m,
            draft_m,
            sigma,
            a1,
            a3,
            scale_m,
        }
    }

    /// Point (y, z) of the starboard-mirrored half contour at map angle theta
    /// (0 = keel, pi/2 = waterline); y >= 0 is the half-breadth, z <= 0 below the waterline.
    pub fn contour_point(&self, theta: f64) -> (f64, f64) {
        let m = self.scale_m;
        let y = m * ((1.0 + self.a1) * theta.sin() - self.a3 * (3.0 * theta).sin());
        let z = -m * ((1.0 - self.a1) * theta.cos() + self.a3 * (3.0 * theta).cos());
        (y, z)
    }

    /// Sectional area (m^2) of the whole (both sides) section: (pi/2) Ms^2 (1 - a1^2 - 3 a3^2).
    pub fn area_m2(&self) -> f64 {
        0.5 * PI * self.scale_m.powi(2) * (1.0 - self.a1.powi(2) - 3.0 * self.a3.powi(2))
    }

    /// Depth of the centroid of the section below the waterline (m, positive down), from the
    /// exact first moment of the mapped half disc: int z dA over the section.
    pub fn centroid_depth_m(&self) -> f64 {
        // Green's theorem on the half section: int z dA = -1/2 int z^2 dy along the contour
        // from keel to waterline (waterline and centreline add nothing); exact per segment.
        let n = 2000;
        let mut moment = 0.0;
        let mut prev = self.contour_point(0.0);
        for i in 1..=n {
            let th = 0.5 * PI * i as f64 / n as f64;
            let p = self.contour_point(th);
            let zq = (p.1 * p.1 + p.1 * prev.1 + prev.1 * prev.1) / 3.0;
            moment += zq * (p.0 - prev.0);
            prev = p;
        }
        let half_area = 0.5 * self.area_m2();
        (0.5 * moment) / half_area
    }

    /// Exact infinite-frequency heave added mass per unit length (kg/m):
    /// rho (pi/8) b^2 [(1 + a1)^2 + 3 a3^2] / (1 + a1 + a3)^2.
    pub fn heave_added_mass_infinite(&self, rho: f64) -> f64 {
        let (a1, a3) = (self.a1, self.a3);
        rho * PI / 8.0 * self.beam_m.powi(2) * ((1.0 + a1).powi(2) + 3.0 * a3 * a3)
            / (1.0 + a1 + a3).powi(2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn semicircle_is_exact() {
        let s = LewisForm::new(2.0, 1.0, PI / 4.0).unwrap();
        assert!(s.a1.abs() < 1e-12 && s.a3.abs() < 1e-12);
        assert!((s.scale_m - 1.0).abs() < 1e-12);
        assert!((s.area_m2() - PI / 2.0).abs() < 1e-12);
        // Centroid of a half disc of radius 1: 4/(3 pi).
        assert!((s.centroid_depth_m() - 4.0 / (3.0 * PI)).abs() < 1e-6);
        let rho = 1025.0;
        assert!((s.heave_added_mass_infinite(rho) - rho * PI / 2.0).abs() < 1e-9);
    }

    #[test]
    fn sigma_pi_over_4_has_no_a3_and_reproduces_beam_draft_area() {
        for &(b, t) in &[(6.7, 2.8), (3.0, 2.5), (10.0, 2.0)] {
            let s = LewisForm::new(b, t, PI / 4.0).unwrap();
            assert!(s.a3.abs() < 1e-12, "a3 = {}", s.a3);
            let (y_wl, z_wl) = s.contour_point(0.5 * PI);
            let (y_k, z_k) = s.contour_point(0.0);
            assert!((y_wl - b / 2.0).abs() < 1e-12 && z_wl.abs() < 1e-12);
            assert!(y_k.abs() < 1e-12 && (z_k + t).abs() < 1e-12);
            assert!((s.area_m2() - PI / 4.0 * b * t).abs() < 1e-9);
        }
    }

    #[test]
    fn any_admissible_sigma_reproduces_the_area() {
        for &sigma in &[0.55, 0.7, 0.85, 0.95] {
            let s = LewisForm::new(6.7, 2.8, sigma).unwrap();
            assert!((s.area_m2() / (6.7 * 2.8) - sigma).abs() < 1e-9);
        }
    }

    #[test]
    fn rectangle_like_section_has_deeper_centroid_than_v_section() {
        let u = LewisForm::new(6.7, 2.8, 0.95).unwrap();
        let v = LewisForm::new(6.7, 2.8, 0.55).unwrap();
        assert!(u.centroid_depth_m() > v.centroid_depth_m());
        // A near-rectangle has its centroid close to T/2.
        assert!((u.centroid_depth_m() - 1.4).abs() < 0.1);
    }

    #[test]
    fn impossible_sections_are_errors() {
        assert!(LewisForm::new(6.7, 2.8, 0.2).is_err());
        assert!(LewisForm::new(6.7, 2.8, 1.2).is_err());
        assert!(LewisForm::new(-1.0, 2.8, 0.7).is_err());
        assert!(LewisForm::new(6.7, f64::NAN, 0.7).is_err());
        assert!(LewisForm::new_clamped(6.7, 2.8, 0.2).is_ok());
    }
}
