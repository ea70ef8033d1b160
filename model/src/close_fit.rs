//! Two-dimensional added mass, damping and wave amplitude ratios of ANY section shape in
//! sway, heave and roll, deep water: Frank's close-fit source method with the irregular
//! frequencies removed.
//!
//! Method (Frank 1967, "Oscillation of cylinders in or below the free surface of deep
//! fluids", NSRDC report 2375; Journee & Adegeest, TU Delft report 1370, ch. 3): the half
//! contour is a polygon of straight panels from the keel (y = 0) to the waterline (z = 0),
//! mirrored to y < 0; each panel carries a pulsating source of constant strength sigma_j
//! (equal on the mirror panel for heave, opposite for sway and roll). The potential per unit
//! velocity of mode j (e^{+i w t}, K = w^2/g) is
//!   Phi(P) = sum_j sigma_j int_{panel j and its mirror} G(P, Q) ds_Q,
//! with the deep-water free-surface Green function (Wehausen & Laitone 1960, Handbuch der
//! Physik IX, eq. 13.17; the form Frank uses)
//!   G = ln|Z - C| - ln|Z - C*| + 2 Re[e^{-q} Ei(q)] + 2 pi i Re e^{-q},  q = i K (Z - C*),
//! Z = y + i z, C = xi + i eta (the spatial i of Z, q differs from the temporal i of the last
//! term), which is -2 PV int_0^inf e^{k(z + eta)} cos k(y - xi) / (k - K) dk plus the
//! standing wave that makes it outgoing. e^{-q} Ei(q) is `section::exp_ei`. All panel
//! integrals are exact: ln r over a segment in closed form, and since d/dq [ln q - e^{-q}
//! Ei(q)] = e^{-q} Ei(q), int G ds = (i tau / K) [ln q - e^{-q} Ei(q)]_a^b (tau the panel's unit
//! tangent) and d/dZ of it = -2 tau [e^{-q} Ei(q)]_a^b. The body condition d Phi/dn = n_j is
//! collocated at the panel midpoints: pi sigma_i + sum_j sigma_j dG_ij/dn = n_j (n out of the
//! body, n_2 = n_y, n_3 = n_z, n_4 = y n_z - z n_y: ROLL ABOUT (y = 0, z = 0), as section.rs;
//! signs of DESIGN.md). The flat panel misses the normal velocity that the arc it replaces
//! induces on itself, kappa L sigma / 2, a first-order error on curved contours (0.5 % on a
//! semicircle of 64 panels); it is added from the turning angles of the polygon (vertices
//! that turn by more than 40 deg count as corners, `CloseFitOptions::curvature_correction`).
//! Coefficients: a_ij - (i/w) b_ij = -rho int Phi_j n_i ds over the whole contour (a24 the mean
//! of the two reciprocal integrals). Far field: Phi -> A e^{K z} e^{-i K y} (y -> +inf),
//! A = 2 pi i sum_j sigma_j int e^{i K (xi - i eta)} ds; the wave amplitude per unit motion is
//! H = K A and the energy flux gives b_jk = rho g^2 Re(H_j conj H_k) / w^3
//! (`CloseFitSolution::far_field_damping`, a self-check of the pressure integral).
//!
//! Irregular frequencies: the source distribution on the body fails where the interior
//! Dirichlet problem (phi = 0 on the body, phi_z = K phi on the interior free surface) has an
//! eigenvalue, for a B x T rectangle K_m = (m pi / B) coth(m pi T / B)
//! (`rectangle_irregular_wavenumber`). They are removed with an extended boundary condition:
//! sources also on the interior free surface (the lid, z = 0, |y| < B/2), where the vertical
//! velocity is set to zero from below. The interior flow then solves a problem with a rigid
//! lid, which has no eigenvalues, while the exterior flow is unchanged (Green's theorem over
//! the interior region turns the lid's free-surface terms into a source layer of strength
//! ~ K phi). Setting phi = 0 on the lid instead is not compatible with the body's waterline
//! potential (tried: 2-30 % errors). The lid needs small body panels at the waterline corner:
//! the solver grades the panels there (`grade_towards_waterline`), which leaves the polygon
//! unchanged.
//!
//! Twin sections (catamarans, `CloseFitSolver::twin`; the interaction option and the
//! physics in `twin_section`): the same machinery with the whole contour of the port demihull
//! (centreline at y = s/2) as the body panels and the starboard demihull as their mirror
//! image, so the pair's heave (symmetric about y = 0) and sway/roll (antisymmetric) problems
//! separate as above; a lid inside each demihull, none on the water between the hulls.
//!
//! Infinite frequency (phi = 0 on the free surface): G = ln|Z - C| - ln|Z - C*| only, no lid
//! (`CloseFitSolver::infinite`). Finite depth is NOT modelled: a `Water` of finite depth is
//! treated as deep, as in section.rs.
//!
//! Measured accuracy (64 panels on the half contour, `DEFAULT_PANELS`; tests/close_fit.rs,
//! `cargo test --release -p foilhull-model --test close_fit -- --nocapture`):
//! - semicircle vs the Ursell-Tasai multipoles (section.rs), K b/2 = 0.05-3: a33, b33, a22,
//!   b22 within 0.27 %; vs Ursell's curves as digitised from Vugts (1968) within 1.9 % (the
//!   reading error of the digitised points);
//! - Lewis forms (B/T 0.5-5, sigma 0.6-0.95) vs the multipoles: 1.4 % worst (a22 of the
//!   near-rectangular sigma = 0.95 form, which converges like 1/N), roll and coupling 0.9 %;
//! - rectangles B/T 0.4-10: heave a33(inf) and sway a22(K -> 0) vs the double-body values of
//!   DNV-RP-C205 Table A-1 (Wendel) within 0.8 %; the right-angle V vs Newman's square
//!   within 0.01 %;
//! - energy flux vs pressure damping: 0.9 % (heave, sway), roll terms a few % of
//!   sqrt(b22 b44) where roll radiates little (wide rectangles, the bulbous test section);
//!   a24 = a42 within 0.9 %; Kramers-Kronig within 0.1 %; |H3| -> K B in long waves within
//!   0.9 %;
//! - convergence: 1/N on curved contours after the curvature term (semicircle: 1.3e-3 at
//!   64, 6e-4 at 128 panels), about 1/N^1.5 on the rectangle;
//! - through the rectangle's irregular frequencies no trace is left (< 1e-4 of the cubic
//!   through the neighbours), without the lid the heave coefficients jump by a factor 20.
//!
//! Run time (release, one core): 15 ms per frequency for 64 panels (74 after the waterline
//! grading, plus 33 lid panels), 4.5 ms for 32, 50 ms for 128; set-up (Rankine influences,
//! infinite frequency) 1-13 ms.

use crate::error::{positive, ModelError, Result};
use crate::lewis::LewisForm;
use crate::section::{exp_ei, SectionCoefficients, EULER_GAMMA};
use crate::water::Water;
use nalgebra::DMatrix;
use num_complex::Complex64;
use std::f64::consts::PI;

/// Panels on the half contour that the shape constructors use by default.
pub const DEFAULT_PANELS: usize = 64;

fn bad_contour(reason: String) -> ModelError {
    ModelError::InvalidInput {
        name: "section contour".into(),
        reason,
    }
}

/// Spacing of the points that subdivide one segment of a contour.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    /// Equal sub-panels.
    Uniform,
    /// Cosine spacing, fine at both ends of the segment (corners).
    Cosine,
}

/// Half-section contour (port side, y >= 0, z <= 0, z up) from the keel on the centreline
/// (y = 0) to the waterline (z = 0), in metres. Consecutive points are joined by straight
/// panels: these ARE the panels of the close-fit solver (see [`SectionContour::refined`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SectionContour {
    points: Vec<(f64, f64)>,
}

/// Orientation of the triangle (a, b, c): > 0 counter-clockwise.
fn orient(a: (f64, f64), b: (f64, f64), c: (f64, f64)) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// Closed segments [p1, p2] and [q1, q2] share a point (tolerance `tol` on the orientations,
/// which have the dimension of an area).
fn segments_touch(
    p1: (f64, f64),
    p2: (f64, f64),
    q1: (f64, f64),
    q2: (f64, f64),
    tol: f64,
) -> bool {
    let d1 = orient(q1, q2, p1);
    let d2 = orient(q1, q2, p2);
    let d3 = orient(p1, p2, q1);
    let d4 = orient(p1, p2, q2);
    let strictly = |a: f64, b: f64| (a > tol && b < -tol) || (a < -tol && b > tol);
    if strictly(d1, d2) && strictly(d3, d4) {
        return true;
    }
    // Touching or collinear: a point of one segment on the other.
    let on = |a: (f64, f64), b: (f64, f64), p: (f64, f64), d: f64| {
        d.abs() <= tol
            && p.0 >= a.0.min(b.0) - tol.sqrt()
            && p.0 <= a.0.max(b.0) + tol.sqrt()
            && p.1 >= a.1.min(b.1) - tol.sqrt()
            && p.1 <= a.1.max(b.1) + tol.sqrt()
    };
    on(q1, q2, p1, d1) || on(q1, q2, p2, d2) || on(p1, p2, q1, d3) || on(p1, p2, q2, d4)
}

impl SectionContour {
    /// Validated contour. Errors (`ModelError::InvalidInput`, naming the problem): fewer
    /// than 3 points, a non-finite coordinate, y < 0, z > 0, a first point off the centreline
    /// or not below the waterline, a last point off the waterline or on the centreline, an
    /// intermediate point on the centreline or the waterline, a zero-length segment, a
    /// contour that doubles back or crosses itself.
    pub fn new(points: Vec<(f64, f64)>) -> Result<Self> {
        let n = points.len();
        if n < 3 {
            return Err(bad_contour(format!(
                "needs at least 3 points from the keel (y = 0) to the waterline (z = 0), got {n}"
            )));
        }
        for (i, &(y, z)) in points.iter().enumerate() {
            if !(y.is_finite() && z.is_finite()) {
                return Err(bad_contour(format!("point {i} ({y}, {z}) is not finite")));
            }
            if y < 0.0 {
                return Err(bad_contour(format!(
                    "point {i} has a negative half-breadth y = {y} (give the port half, y >= 0)"
                )));
            }
            if z > 0.0 {
                return Err(bad_contour(format!(
                    "point {i} lies above the waterline (z = {z} > 0)"
                )));
            }
        }
        let scale = points
            .iter()
            .fold(0.0f64, |m, &(y, z)| m.max(y.abs()).max(z.abs()));
        let tol = 1e-9 * scale;
        let mut points = points;
        let (y0, z0) = points[0];
        if y0 > tol {
            return Err(bad_contour(format!(
                "the first point must be the keel on the centreline (y = 0), got y = {y0}"
            )));
        }
        if !(z0 < -tol) {
            return Err(bad_contour(format!(
                "the first (keel) point must lie below the waterline, got z = {z0}"
            )));
        }
        let (yn, zn) = points[n - 1];
        if zn < -tol {
            return Err(bad_contour(format!(
                "the last point must lie on the waterline (z = 0), got z = {zn}"
            )));
        }
        if !(yn > tol) {
            return Err(bad_contour(format!(
                "the last (waterline) point must have a half-breadth > 0, got y = {yn}"
            )));
        }
        for (i, &(y, z)) in points.iter().enumerate().take(n - 1).skip(1) {
            if y <= tol {
                return Err(bad_contour(format!(
                    "point {i} ({y}, {z}) touches the centreline: only the first point may lie on y = 0"
                )));
            }
            if z >= -tol {
                return Err(bad_contour(format!(
                    "point {i} ({y}, {z}) touches the waterline: only the last point may lie on z = 0"
                )));
            }
        }
        points[0].0 = 0.0;
        points[n - 1].1 = 0.0;
        for i in 0..n - 1 {
            let (a, b) = (points[i], points[i + 1]);
            if ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt() <= tol {
                return Err(bad_contour(format!(
                    "points {i} and {} coincide (zero-length segment)",
                    i + 1
                )));
            }
        }
        let area_tol = 1e-12 * scale * scale;
        for i in 1..n - 1 {
            let (a, b, c) = (points[i - 1], points[i], points[i + 1]);
            let cross = orient(a, b, c);
            let dot = (b.0 - a.0) * (c.0 - b.0) + (b.1 - a.1) * (c.1 - b.1);
            if cross.abs() <= area_tol && dot < 0.0 {
                return Err(bad_contour(format!(
                    "the contour doubles back on itself at point {i}"
                )));
            }
        }
        for i in 0..n - 1 {
            for j in i + 2..n - 1 {
                if segments_touch(points[i], points[i + 1], points[j], points[j + 1], area_tol) {
                    return Err(bad_contour(format!(
                        "segments {i}-{} and {j}-{} cross: the points must follow the contour \
                         from the keel to the waterline without crossing it",
                        i + 1,
                        j + 1
                    )));
                }
            }
        }
        let contour = Self { points };
        if !(contour.area_m2() > 0.0) {
            return Err(bad_contour(
                "the contour encloses no area with the centreline and the waterline".into(),
            ));
        }
        Ok(contour)
    }

    /// Semicircle of radius `radius_m` with `panels` equal panels (equal angles).
    pub fn semicircle(radius_m: f64, panels: usize) -> Result<Self> {
        positive("section.radius", radius_m)?;
        let n = panels.max(2);
        Self::new(
            (0..=n)
                .map(|i| {
                    let th = 0.5 * PI * i as f64 / n as f64;
                    (radius_m * th.sin(), -radius_m * th.cos())
                })
                .collect(),
        )
    }

    /// Rectangle of beam `beam_m` and draft `draft_m`, about `panels` panels with cosine
    /// spacing on the bottom and the side (fine at the bilge corner and the waterline).
    pub fn rectangle(beam_m: f64, draft_m: f64, panels: usize) -> Result<Self> {
        positive("section.beam", beam_m)?;
        positive("section.draft", draft_m)?;
        let corners = [
            (0.0, -draft_m),
            (0.5 * beam_m, -draft_m),
            (0.5 * beam_m, 0.0),
        ];
        Self::new(subdivide(&corners, panels.max(2), Spacing::Cosine))
    }

    /// Triangle (V section) of beam `beam_m` and draft `draft_m`, apex at the keel, `panels`
    /// panels with cosine spacing (fine at the keel and the waterline).
    pub fn triangle(beam_m: f64, draft_m: f64, panels: usize) -> Result<Self> {
        positive("section.beam", beam_m)?;
        positive("section.draft", draft_m)?;
        let corners = [(0.0, -draft_m), (0.5 * beam_m, 0.0)];
        Self::new(subdivide(&corners, panels.max(2), Spacing::Cosine))
    }

    /// The contour of a Lewis form sampled at `panels` + 1 equal steps of its map angle.
    pub fn from_lewis(form: &LewisForm, panels: usize) -> Result<Self> {
        positive("section.beam", form.beam_m)?;
        positive("section.draft", form.draft_m)?;
        let n = panels.max(2);
        Self::new(
            (0..=n)
                .map(|i| form.contour_point(0.5 * PI * i as f64 / n as f64))
                .collect(),
        )
    }

    /// The same polygon with each segment split into sub-panels, about `panels` in all
    /// (proportional to the segment lengths, at least one per segment); a contour that
    /// already has `panels` segments or more is returned unchanged.
    pub fn refined(&self, panels: usize, spacing: Spacing) -> Self {
        if self.points.len() > panels {
            return self.clone();
        }
        Self {
            points: subdivide(&self.points, panels, spacing),
        }
    }

    /// The points (y, z), keel first.
    pub fn points(&self) -> &[(f64, f64)] {
        &self.points
    }

    /// Number of panels (segments).
    pub fn panel_count(&self) -> usize {
        self.points.len() - 1
    }

    /// Waterline beam (m).
    pub fn beam_m(&self) -> f64 {
        2.0 * self.points[self.points.len() - 1].0
    }

    /// Draft: depth of the deepest point below the waterline (m).
    pub fn draft_m(&self) -> f64 {
        self.points.iter().fold(0.0f64, |m, p| m.max(-p.1))
    }

    /// Sectional area of the whole section, both sides (m^2).
    pub fn area_m2(&self) -> f64 {
        // Shoelace over keel -> ... -> waterline -> origin (the closing segments on the
        // waterline and the centreline add nothing).
        let half: f64 = self
            .points
            .windows(2)
            .map(|w| w[0].0 * w[1].1 - w[1].0 * w[0].1)
            .sum::<f64>()
            * 0.5;
        2.0 * half
    }
}

/// Splits the polygon `corners` into about `panels` sub-panels (proportional to length).
fn subdivide(corners: &[(f64, f64)], panels: usize, spacing: Spacing) -> Vec<(f64, f64)> {
    let lengths: Vec<f64> = corners
        .windows(2)
        .map(|w| ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt())
        .collect();
    let total: f64 = lengths.iter().sum();
    let mut out = vec![corners[0]];
    for (w, &l) in corners.windows(2).zip(&lengths) {
        let m = if total > 0.0 {
            ((panels as f64 * l / total).round() as usize).max(1)
        } else {
            1
        };
        for k in 1..=m {
            let s = k as f64 / m as f64;
            let t = match spacing {
                Spacing::Uniform => s,
                Spacing::Cosine => 0.5 * (1.0 - (PI * s).cos()),
            };
            let t = if k == m { 1.0 } else { t };
            out.push((
                w[0].0 + t * (w[1].0 - w[0].0),
                w[0].1 + t * (w[1].1 - w[0].1),
            ));
        }
    }
    out
}

/// One straight panel of the port half (body or interior free-surface lid).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Panel {
    pub start: (f64, f64),
    pub end: (f64, f64),
    /// Midpoint (collocation point).
    pub y_m: f64,
    pub z_m: f64,
    pub length_m: f64,
    /// Unit normal out of the body (into the fluid): n = (dz, -dy)/ds.
    pub n_y: f64,
    pub n_z: f64,
}

impl Panel {
    fn new(start: (f64, f64), end: (f64, f64)) -> Self {
        let (dy, dz) = (end.0 - start.0, end.1 - start.1);
        let length_m = (dy * dy + dz * dz).sqrt();
        Self {
            start,
            end,
            y_m: 0.5 * (start.0 + end.0),
            z_m: 0.5 * (start.1 + end.1),
            length_m,
            n_y: dz / length_m,
            n_z: -dy / length_m,
        }
    }

    /// Generalised normals (n_2, n_3, n_4) at the midpoint: sway n_y, heave n_z, roll about
    /// (0, 0) y n_z - z n_y.
    pub fn normals(&self) -> [f64; 3] {
        [
            self.n_y,
            self.n_z,
            self.y_m * self.n_z - self.z_m * self.n_y,
        ]
    }
}

/// int_a^b ln|X - P| ds over the straight segment a -> b and its gradient with respect to
/// X (exact). `own`: X is the segment's midpoint, and the normal derivative is the limit
/// from the side the left-hand normal (t_z, -t_y) points to, pi (decided here, not by the
/// sign of a round-off distance).
fn log_panel(x: (f64, f64), a: (f64, f64), b: (f64, f64), own: bool) -> (f64, [f64; 2]) {
    let (ty, tz) = (b.0 - a.0, b.1 - a.1);
    let l = (ty * ty + tz * tz).sqrt();
    let t = (ty / l, tz / l);
    let nrm = (t.1, -t.0);
    let (dy, dz) = (x.0 - a.0, x.1 - a.1);
    let xi = dy * t.0 + dz * t.1;
    let h = if own { 0.0 } else { dy * nrm.0 + dz * nrm.1 };
    let (sa, sb) = (-xi, l - xi);
    let ra2 = sa * sa + h * h;
    let rb2 = sb * sb + h * h;
    let tlog = |s: f64, r2: f64| if r2 > 0.0 { 0.5 * s * r2.ln() } else { 0.0 };
    let theta = if own {
        PI
    } else {
        (h * (sb - sa)).atan2(sa * sb + h * h)
    };
    let value = tlog(sb, rb2) - tlog(sa, ra2) - l + h * theta;
    let d_xi = 0.5 * (ra2.ln() - rb2.ln());
    let grad = [d_xi * t.0 + theta * nrm.0, d_xi * t.1 + theta * nrm.1];
    (value, grad)
}

/// Rankine part ln r - ln r' of the Green function integrated over the segment a -> b: value
/// and gradient at x.
fn rankine_panel(x: (f64, f64), a: (f64, f64), b: (f64, f64), own: bool) -> (f64, [f64; 2]) {
    let (v1, g1) = log_panel(x, a, b, own);
    let (v2, g2) = log_panel(x, (a.0, -a.1), (b.0, -b.1), false);
    (v1 - v2, [g1[0] - g2[0], g1[1] - g2[1]])
}

/// F(q) = ln q - G(q), G(q) = e^{-q} Ei(q) and e^{-q}: F' = G, G' = -G + 1/q. F is regular at
/// q = 0 (F(0) = -gamma); G is returned as NaN there (never needed).
fn wave_terms(q: Complex64) -> (Complex64, Complex64, Complex64) {
    let e = (-q).exp();
    let r = q.norm();
    if r == 0.0 {
        return (
            Complex64::new(-EULER_GAMMA, 0.0),
            Complex64::new(f64::NAN, 0.0),
            e,
        );
    }
    if r < 0.5 {
        // Ei(q) = gamma + ln q + S, S = sum q^n / (n n!); F = ln q (1 - e^{-q}) - e^{-q}(gamma + S).
        let mut t = Complex64::new(1.0, 0.0);
        let mut s = Complex64::new(0.0, 0.0);
        for n in 1..40 {
            let nf = n as f64;
            t *= q / nf;
            let add = t / nf;
            s += add;
            if add.norm_sqr() < 1e-36 * s.norm_sqr().max(1e-300) {
                break;
            }
        }
        let lnq = q.ln();
        let g = e * (EULER_GAMMA + lnq + s);
        let f = lnq * (1.0 - e) - e * (EULER_GAMMA + s);
        return (f, g, e);
    }
    let g = exp_ei(q);
    (q.ln() - g, g, e)
}

/// Deep-water free-surface Green function (Wehausen & Laitone 1960 eq. 13.17; Frank 1967) of
/// a unit source at `source` (xi, eta <= 0), at `field` (y, z <= 0), e^{+i w t}, K = w^2/g:
///   G = ln|Z - C| - ln|Z - C*| + 2 Re[e^{-q} Ei(q)] + 2 pi i Re e^{-q},  q = i K (Z - C*),
/// Z = y + i z, C = xi + i eta, where the spatial complex i of Z and q is distinct from the
/// temporal i of the last term. It satisfies G_z = K G on z = 0 and radiates
/// 2 pi i e^{K(z + eta)} e^{-i K |y - xi|} as |y| -> infinity.
pub fn green_function(field: (f64, f64), source: (f64, f64), k: f64) -> Complex64 {
    let z = Complex64::new(field.0, field.1);
    let c = Complex64::new(source.0, source.1);
    let rankine = (z - c).norm().ln() - (z - c.conj()).norm().ln();
    let q = Complex64::i() * k * (z - c.conj());
    let (_, g, e) = wave_terms(q);
    Complex64::new(rankine + 2.0 * g.re, 2.0 * PI * e.re)
}

/// The Green function integrated over the straight source panel a -> b (exact), at `field`:
/// (value, [d/dy, d/dz]). The panel may lie on z = 0 (lid); the field point must not lie on
/// the panel unless it is on z = 0 (value only then).
pub fn panel_influence(
    field: (f64, f64),
    a: (f64, f64),
    b: (f64, f64),
    k: f64,
) -> (Complex64, [Complex64; 2]) {
    let (rv, rg) = if a.1 == 0.0 && b.1 == 0.0 {
        (0.0, [0.0, 0.0])
    } else {
        rankine_panel(field, a, b, false)
    };
    let z = Complex64::new(field.0, field.1);
    let ca = Complex64::new(a.0, a.1);
    let cb = Complex64::new(b.0, b.1);
    let tau = (cb - ca) / (cb - ca).norm();
    let qa = Complex64::i() * k * (z - ca.conj());
    let qb = Complex64::i() * k * (z - cb.conj());
    let (fa, ga, ea) = wave_terms(qa);
    let (fb, gb, eb) = wave_terms(qb);
    let w = WaveEnds {
        fa,
        fb,
        ga,
        gb,
        ea,
        eb,
    };
    let (wv, wg) = w.integrate(tau, k, field.1 < 0.0);
    (
        Complex64::new(rv, 0.0) + wv,
        [
            Complex64::new(rg[0], 0.0) + wg[0],
            Complex64::new(rg[1], 0.0) + wg[1],
        ],
    )
}

/// Wave-term functions at the two ends of a source panel (for one field point).
struct WaveEnds {
    fa: Complex64,
    fb: Complex64,
    ga: Complex64,
    gb: Complex64,
    ea: Complex64,
    eb: Complex64,
}

impl WaveEnds {
    /// The terms (f, g, e) of `wave_terms` at a panel's start `a` and end `b`.
    fn between(a: (Complex64, Complex64, Complex64), b: (Complex64, Complex64, Complex64)) -> Self {
        WaveEnds {
            fa: a.0,
            fb: b.0,
            ga: a.1,
            gb: b.1,
            ea: a.2,
            eb: b.2,
        }
    }

    /// Panel integral of the wave part 2 Re G(q) + 2 pi i Re e^{-q}: with q(s) = i K (Z -
    /// conj C(s)), C(s) = C_a + s tau, int g(q) ds = (i tau / K) [Gint(q)]_a^b and
    /// d/dZ int g(q) ds = -tau [g(q)]_a^b. Returns (value, [d/dy, d/dz]) (gradient only if
    /// `gradient`, else zeros).
    fn integrate(&self, tau: Complex64, k: f64, gradient: bool) -> (Complex64, [Complex64; 2]) {
        let c = Complex64::i() * tau / k;
        let v_re = 2.0 * (c * (self.fb - self.fa)).re;
        let v_im = 2.0 * PI * (-c * (self.eb - self.ea)).re;
        let value = Complex64::new(v_re, v_im);
        if !gradient {
            return (value, [Complex64::new(0.0, 0.0); 2]);
        }
        // grad Re F = (Re F', -Im F').
        let dg = -2.0 * tau * (self.gb - self.ga);
        let de = -2.0 * PI * tau * (self.eb - self.ea);
        (
            value,
            [Complex64::new(dg.re, de.re), Complex64::new(-dg.im, -de.im)],
        )
    }
}

/// Options of the close-fit solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CloseFitOptions {
    /// Remove the irregular frequencies with sources on the interior free surface (a lid on
    /// z = 0 inside the section) on which the vertical velocity is set to zero (the interior
    /// flow then satisfies a rigid-lid condition, which has no eigenfrequencies). Default
    /// true.
    pub lid: bool,
    /// Lid panels on the half waterline; 0 chooses about half the body panel density
    /// (at least 8), spaced finer towards the waterline corner. A twin section has this many
    /// on each half of each demihull's waterline.
    pub lid_panels: usize,
    /// Correct the self-influence of each panel for the curvature of the contour it
    /// approximates (the flat panel misses the arc's own normal velocity kappa L sigma / 2,
    /// an error of first order in the panel size); vertices that turn by more than 40 deg
    /// are taken as real corners (no correction, tapered from 20 deg). Default true.
    pub curvature_correction: bool,
}

impl Default for CloseFitOptions {
    fn default() -> Self {
        Self {
            lid: true,
            lid_panels: 0,
            curvature_correction: true,
        }
    }
}

/// Damping from the radiated energy flux, b_jk = rho g^2 Re(H_j conj H_k) / w^3 (both sides).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FarFieldDamping {
    pub b22: f64,
    pub b24: f64,
    pub b44: f64,
    pub b33: f64,
}

impl FarFieldDamping {
    /// The damping of far-field wave amplitudes `h` (sway, heave, roll; y > 0 side) at
    /// `omega`; zero at infinite frequency.
    fn of_waves(h: &[Complex64; 3], omega: f64, water: &Water) -> Self {
        if !omega.is_finite() {
            return Self::default();
        }
        let e = water.density_kg_m3 * water.gravity_m_s2.powi(2) / omega.powi(3);
        Self {
            b22: e * h[0].norm_sqr(),
            b24: e * (h[0] * h[2].conj()).re,
            b44: e * h[2].norm_sqr(),
            b33: e * h[1].norm_sqr(),
        }
    }
}

/// Coefficients per unit length from the radiation integrals f_ij = a_ij - i b_ij / w
/// (a24, b24 the mean of the reciprocal pair) and the far-field amplitudes `h`; no damping
/// at infinite frequency.
fn section_coefficients(
    radiation: &[[Complex64; 3]; 3],
    h: &[Complex64; 3],
    omega: f64,
) -> SectionCoefficients {
    let b = |c: Complex64| {
        if omega.is_finite() {
            -omega * c.im
        } else {
            0.0
        }
    };
    SectionCoefficients {
        a22: radiation[0][0].re,
        b22: b(radiation[0][0]),
        a24: 0.5 * (radiation[0][2].re + radiation[2][0].re),
        b24: 0.5 * (b(radiation[0][2]) + b(radiation[2][0])),
        a44: radiation[2][2].re,
        b44: b(radiation[2][2]),
        a33: radiation[1][1].re,
        b33: b(radiation[1][1]),
        wave_ratio_sway: h[0].norm(),
        wave_ratio_heave: h[1].norm(),
        wave_ratio_roll: h[2].norm(),
    }
}

/// Potentials and coefficients of one frequency.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CloseFitSolution {
    /// Coefficients per unit length, roll about (y = 0, z = 0); a24 and b24 are the mean of
    /// the two reciprocal integrals (see `radiation`).
    pub coefficients: SectionCoefficients,
    /// f_ij = a_ij - i b_ij / w = -rho int Phi_j n_i ds over the whole contour, i, j in (sway,
    /// heave, roll): f_24 (`[0][2]`) and f_42 (`[2][0]`) are computed independently
    /// (reciprocity check).
    pub radiation: [[Complex64; 3]; 3],
    /// Complex far-field wave amplitude on the y > 0 side (times e^{-i K y}) per unit
    /// amplitude of sway, heave (m/m) and roll (m/rad); the y < 0 side has -H (sway, roll)
    /// and H (heave).
    pub wave_amplitudes: [Complex64; 3],
    /// Damping from the far-field energy flux (self-check of the pressure-integral damping).
    pub far_field_damping: FarFieldDamping,
    /// Potentials per unit velocity at the body panel midpoints ([`CloseFitSolver::panels`]).
    pub sway: Vec<Complex64>,
    pub heave: Vec<Complex64>,
    /// Roll about the waterline centre point.
    pub roll: Vec<Complex64>,
}

impl CloseFitSolution {
    /// The solution of the radiation forces f_ij, the far-field wave amplitudes and the
    /// potentials (sway, heave, roll) at `omega`: its coefficients and far-field damping
    /// follow from them (one section or a twin pair alike).
    pub(crate) fn from_parts(
        radiation: [[Complex64; 3]; 3],
        wave_amplitudes: [Complex64; 3],
        [sway, heave, roll]: [Vec<Complex64>; 3],
        omega: f64,
        water: &Water,
    ) -> Self {
        CloseFitSolution {
            coefficients: section_coefficients(&radiation, &wave_amplitudes, omega),
            far_field_damping: FarFieldDamping::of_waves(&wave_amplitudes, omega, water),
            radiation,
            wave_amplitudes,
            sway,
            heave,
            roll,
        }
    }
}

/// Frequency-independent Rankine influences of the body panels (right half and mirror) at
/// the body collocation points: potential and normal derivative.
#[derive(Debug, Clone, PartialEq)]
struct Rankine {
    pot_r: DMatrix<f64>,
    pot_m: DMatrix<f64>,
    nd_r: DMatrix<f64>,
    nd_m: DMatrix<f64>,
    /// d/dz of the body panels' Rankine part at the lid collocation points (lid x body).
    lid_dz_r: DMatrix<f64>,
    lid_dz_m: DMatrix<f64>,
}

/// A section ready to be solved at many frequencies.
#[derive(Debug, Clone, PartialEq)]
pub struct CloseFitSolver {
    water: Water,
    options: CloseFitOptions,
    body: Vec<Panel>,
    lid: Vec<Panel>,
    rankine: Rankine,
    infinite: CloseFitSolution,
    /// Spacing of the demihull centrelines of a twin section (None: monohull).
    twin_spacing_m: Option<f64>,
}

fn numerical(reason: &str) -> ModelError {
    ModelError::Numerical {
        what: "close-fit section solver".into(),
        reason: reason.into(),
    }
}

/// With the lid, the panels near the waterline are graded towards it: a target length that
/// grows linearly with the distance s from the waterline point, L(s) = min(l0 + s/4, mean)
/// with l0 = mean/16 (mean: the mean panel length of the contour as given), and every
/// segment longer than its target split accordingly; the polygon is unchanged. Without it the
/// body-lid corner costs an error of first order in the length of the panels there
/// (measured: 2 % on the sway added mass of a semicircle of 64 equal panels at K b/2 = 2).
fn grade_towards_waterline(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let n = points.len();
    let len = |a: (f64, f64), b: (f64, f64)| (b.0 - a.0).hypot(b.1 - a.1);
    let mean = points.windows(2).map(|w| len(w[0], w[1])).sum::<f64>() / (n - 1) as f64;
    let (l0, c) = (mean / 16.0, 0.25);
    let s_cap = (mean - l0) / c;
    // phi(s) = int_0^s ds / L: the panel count up to s; its inverse places the points.
    let phi = |s: f64| {
        if s <= s_cap {
            (1.0 + c * s / l0).ln() / c
        } else {
            (1.0 + c * s_cap / l0).ln() / c + (s - s_cap) / mean
        }
    };
    let phi_cap = phi(s_cap);
    let inv = |p: f64| {
        if p <= phi_cap {
            l0 * ((c * p).exp() - 1.0) / c
        } else {
            s_cap + (p - phi_cap) * mean
        }
    };
    // Walk from the waterline (last point) towards the keel.
    let mut out = vec![points[n - 1]];
    let mut s_near = 0.0;
    for k in (0..n - 1).rev() {
        let (far, near) = (points[k], points[k + 1]);
        let l = len(far, near);
        let (p0, p1) = (phi(s_near), phi(s_near + l));
        let m = ((p1 - p0 - 1e-9).ceil() as usize).max(1);
        if s_near >= s_cap || m == 1 {
            out.push(far);
        } else {
            for j in 1..=m {
                if j == m {
                    out.push(far);
                } else {
                    let t = (inv(p0 + (p1 - p0) * j as f64 / m as f64) - s_near) / l;
                    out.push((near.0 + t * (far.0 - near.0), near.1 + t * (far.1 - near.1)));
                }
            }
        }
        s_near += l;
    }
    out.reverse();
    out
}

/// Lid stations from the centre (0) to the waterline corner (`half_beam`): panels grow
/// geometrically (ratio 1.25) from `corner` (the length of the body panel that meets the
/// lid) at the corner up to `longest`, then scaled to fit.
fn lid_stations(half_beam: f64, corner: f64, longest: f64) -> Vec<f64> {
    let longest = longest.max(corner);
    let mut lengths = Vec::new();
    let mut total = 0.0;
    let mut l = corner.min(half_beam);
    while total < half_beam * (1.0 - 1e-9) {
        lengths.push(l);
        total += l;
        l = (1.25 * l).min(longest);
    }
    let scale = half_beam / total;
    let mut ys = vec![half_beam];
    let mut y = half_beam;
    for l in &lengths {
        y -= l * scale;
        ys.push(y.max(0.0));
    }
    let last = ys.len() - 1;
    ys[last] = 0.0;
    ys.reverse();
    ys
}

/// Weight of a vertex's turning angle in the curvature correction: 1 up to 20 deg (a sampled
/// smooth curve), 0 from 40 deg (a corner).
fn smooth_vertex_weight(turn: f64) -> f64 {
    let (lo, hi) = (20f64.to_radians(), 40f64.to_radians());
    ((hi - turn.abs()) / (hi - lo)).clamp(0.0, 1.0)
}

/// Curvature self-terms c_i = kappa_i L_i / 2 of the body panels: the normal velocity that
/// the arc of curvature kappa through a panel's ends induces at its own midpoint per unit
/// source strength, which the flat panel lacks. kappa at a vertex = turning angle / mean
/// length of its two panels (the keel vertex turns between panel 0 and its mirror image);
/// a panel takes the mean over its ends (the waterline end has none).
fn curvature_self_terms(body: &[Panel]) -> Vec<f64> {
    let n = body.len();
    let t: Vec<(f64, f64)> = body
        .iter()
        .map(|p| {
            (
                (p.end.0 - p.start.0) / p.length_m,
                (p.end.1 - p.start.1) / p.length_m,
            )
        })
        .collect();
    let turn = |a: (f64, f64), b: (f64, f64)| (a.0 * b.1 - a.1 * b.0).atan2(a.0 * b.0 + a.1 * b.1);
    // kappa at vertex k (start of panel k), k = 0..n-1.
    let kappa: Vec<f64> = (0..n)
        .map(|k| {
            let (prev_t, prev_l) = if k == 0 {
                ((t[0].0, -t[0].1), body[0].length_m)
            } else {
                (t[k - 1], body[k - 1].length_m)
            };
            let d = turn(prev_t, t[k]);
            d * smooth_vertex_weight(d) / (0.5 * (prev_l + body[k].length_m))
        })
        .collect();
    (0..n)
        .map(|i| {
            let k = if i + 1 < n {
                0.5 * (kappa[i] + kappa[i + 1])
            } else {
                kappa[i]
            };
            0.5 * k * body[i].length_m
        })
        .collect()
}

/// Mirror image y -> -y of a point.
fn mirror(p: (f64, f64)) -> (f64, f64) {
    (-p.0, p.1)
}

fn check_water(water: &Water) -> Result<()> {
    positive("water.density", water.density_kg_m3)?;
    positive("water.gravity", water.gravity_m_s2)?;
    Ok(())
}

/// The spacing of a twin section's demihull centrelines must be finite and exceed the
/// demihull's waterline beam (else the hulls touch or overlap).
pub(crate) fn check_twin_spacing(contour: &SectionContour, spacing_m: f64) -> Result<()> {
    let beam = contour.beam_m();
    if !spacing_m.is_finite() {
        return Err(crate::error::invalid(
            "hull.demihullSpacing",
            spacing_m,
            "must be a finite number",
        ));
    }
    if !(spacing_m > beam) {
        return Err(crate::error::invalid(
            "hull.demihullSpacing",
            spacing_m,
            &format!(
                "must exceed the demihull waterline beam {beam} m (the spacing is between the \
                 demihull centrelines; at or below the beam the hulls touch or overlap)"
            ),
        ));
    }
    Ok(())
}

/// Panels of the half contour, keel first, graded towards the waterline when lidded.
fn half_body_panels(contour: &SectionContour, options: CloseFitOptions) -> Vec<Panel> {
    let points = if options.lid {
        grade_towards_waterline(contour.points())
    } else {
        contour.points().to_vec()
    };
    points.windows(2).map(|w| Panel::new(w[0], w[1])).collect()
}

/// Lid stations 0..B/2 of a half contour whose body panels are `body`.
fn half_lid_stations(
    contour: &SectionContour,
    body: &[Panel],
    options: CloseFitOptions,
) -> Vec<f64> {
    let half_beam = 0.5 * contour.beam_m();
    let perimeter: f64 = body.iter().map(|p| p.length_m).sum();
    let n = if options.lid_panels > 0 {
        options.lid_panels
    } else {
        ((0.5 * body.len() as f64 * half_beam / perimeter).ceil() as usize).max(8)
    };
    let corner = body[body.len() - 1].length_m;
    lid_stations(half_beam, corner, half_beam / n as f64)
}

/// The whole contour of the port demihull of a twin section from its half panels `half`
/// (keel first, own centreline y = 0) and the centreline spacing: the inner side (mirror
/// image about y = s/2) from the inner waterline down to the keel, then the outer side from
/// the keel to the outer waterline. Panel n - 1 - k and panel n + k are the images of half
/// panel k (n half panels); the normals stay out of the body.
pub(crate) fn twin_body_panels(half: &[Panel], spacing_m: f64) -> Vec<Panel> {
    let c = 0.5 * spacing_m;
    let inner = half
        .iter()
        .rev()
        .map(|p| Panel::new((c - p.end.0, p.end.1), (c - p.start.0, p.start.1)));
    let outer = half
        .iter()
        .map(|p| Panel::new((c + p.start.0, p.start.1), (c + p.end.0, p.end.1)));
    inner.chain(outer).collect()
}

impl CloseFitSolver {
    /// Panels from `contour` (its segments, as given), the lid when `options.lid`, and the
    /// frequency-independent Rankine influences and the infinite-frequency solution.
    pub fn new(contour: &SectionContour, water: &Water, options: CloseFitOptions) -> Result<Self> {
        check_water(water)?;
        let body = half_body_panels(contour, options);
        let lid = if options.lid {
            half_lid_stations(contour, &body, options)
                .windows(2)
                .map(|w| Panel::new((w[0], 0.0), (w[1], 0.0)))
                .collect()
        } else {
            Vec::new()
        };
        let curvature = if options.curvature_correction {
            curvature_self_terms(&body)
        } else {
            Vec::new()
        };
        Self::from_panels(water, options, body, lid, &curvature, None)
    }

    /// A TWIN section (catamaran): two copies of the demihull whose half contour is `contour`
    /// (keel on the demihull's own centreline to its waterline), their centrelines at
    /// y = +-`spacing_m` / 2. The body panels are the whole contour of the port demihull
    /// (see [`CloseFitSolver::panels`]), the starboard one is their mirror image; each
    /// demihull gets its own lid (the water between the hulls stays free surface). Everything
    /// else is as for the monohull: the solution holds the coefficients of the PAIR per unit
    /// length, roll about the catamaran centreline on the waterline (y = 0, z = 0), and the
    /// far-field amplitudes of the pair. Error (`InvalidParameter` "hull.demihullSpacing") if
    /// the spacing is not finite or not larger than the demihull's waterline beam.
    pub fn twin(
        contour: &SectionContour,
        spacing_m: f64,
        water: &Water,
        options: CloseFitOptions,
    ) -> Result<Self> {
        check_water(water)?;
        check_twin_spacing(contour, spacing_m)?;
        let half = half_body_panels(contour, options);
        let body = twin_body_panels(&half, spacing_m);
        let lid = if options.lid {
            let ys = half_lid_stations(contour, &half, options);
            let c = 0.5 * spacing_m;
            // Inner half (towards the centreline) then outer half, y increasing throughout.
            let stations: Vec<f64> = ys
                .iter()
                .rev()
                .map(|y| c - y)
                .chain(ys.iter().skip(1).map(|y| c + y))
                .collect();
            stations
                .windows(2)
                .map(|w| Panel::new((w[0], 0.0), (w[1], 0.0)))
                .collect()
        } else {
            Vec::new()
        };
        // The curvature of a panel and of its mirror image are the same.
        let curvature = if options.curvature_correction {
            let c = curvature_self_terms(&half);
            c.iter().rev().chain(c.iter()).copied().collect()
        } else {
            Vec::new()
        };
        Self::from_panels(water, options, body, lid, &curvature, Some(spacing_m))
    }

    /// Rankine influences, curvature self-terms (empty: none) and the infinite-frequency
    /// solution of the given body and lid panels (port side; mirrored to y < 0).
    fn from_panels(
        water: &Water,
        options: CloseFitOptions,
        body: Vec<Panel>,
        lid: Vec<Panel>,
        curvature: &[f64],
        twin_spacing_m: Option<f64>,
    ) -> Result<Self> {
        let nb = body.len();
        let nl = lid.len();
        let mut rankine = Rankine {
            pot_r: DMatrix::zeros(nb, nb),
            pot_m: DMatrix::zeros(nb, nb),
            nd_r: DMatrix::zeros(nb, nb),
            nd_m: DMatrix::zeros(nb, nb),
            lid_dz_r: DMatrix::zeros(nl, nb),
            lid_dz_m: DMatrix::zeros(nl, nb),
        };
        for (i, pi) in lid.iter().enumerate() {
            let x = (pi.y_m, 0.0);
            for (j, pj) in body.iter().enumerate() {
                rankine.lid_dz_r[(i, j)] = rankine_panel(x, pj.start, pj.end, false).1[1];
                rankine.lid_dz_m[(i, j)] =
                    rankine_panel(x, mirror(pj.start), mirror(pj.end), false).1[1];
            }
        }
        for (i, pi) in body.iter().enumerate() {
            let x = (pi.y_m, pi.z_m);
            for (j, pj) in body.iter().enumerate() {
                // On its own panel (i == j) log_panel takes the fluid-side limit, pi.
                let (v, g) = rankine_panel(x, pj.start, pj.end, i == j);
                rankine.pot_r[(i, j)] = v;
                rankine.nd_r[(i, j)] = g[0] * pi.n_y + g[1] * pi.n_z;
                let (vm, gm) = rankine_panel(x, mirror(pj.start), mirror(pj.end), false);
                rankine.pot_m[(i, j)] = vm;
                rankine.nd_m[(i, j)] = gm[0] * pi.n_y + gm[1] * pi.n_z;
            }
        }
        for (i, c) in curvature.iter().enumerate() {
            rankine.nd_r[(i, i)] += c;
        }
        let mut solver = Self {
            water: *water,
            options,
            body,
            lid,
            rankine,
            infinite: CloseFitSolution::default(),
            twin_spacing_m,
        };
        solver.infinite = solver.solve_infinite()?;
        Ok(solver)
    }

    /// Body panels (port half, keel first); the potentials refer to their midpoints. For a
    /// twin section ([`CloseFitSolver::twin`]): the whole port demihull, from its inner
    /// waterline (y = (s - B)/2) down to its keel (y = s/2) and up to its outer waterline
    /// (y = (s + B)/2); the starboard demihull is the mirror image y -> -y, where the heave
    /// potential is the same and the sway and roll potentials change sign.
    pub fn panels(&self) -> &[Panel] {
        &self.body
    }

    /// Spacing of the demihull centrelines (m) of a twin section, None for a monohull.
    pub fn twin_spacing_m(&self) -> Option<f64> {
        self.twin_spacing_m
    }

    /// Lid panels on the interior free surface (empty without the irregular-frequency fix).
    pub fn lid_panels(&self) -> &[Panel] {
        &self.lid
    }

    /// The options in use.
    pub fn options(&self) -> CloseFitOptions {
        self.options
    }

    /// Infinite-frequency solution (phi = 0 on the free surface; damping and waves zero).
    pub fn infinite(&self) -> &CloseFitSolution {
        &self.infinite
    }

    /// Body-condition right-hand sides (sway, heave, roll) on the body rows, zero on the lid.
    fn rhs(&self, rows: usize) -> [Vec<Complex64>; 3] {
        let mut out = [
            vec![Complex64::new(0.0, 0.0); rows],
            vec![Complex64::new(0.0, 0.0); rows],
            vec![Complex64::new(0.0, 0.0); rows],
        ];
        for (i, p) in self.body.iter().enumerate() {
            let n = p.normals();
            for (j, o) in out.iter_mut().enumerate() {
                o[i] = Complex64::new(n[j], 0.0);
            }
        }
        out
    }

    /// Solves M sigma = rhs for the given right-hand sides (complex LU).
    fn solve_system(m: DMatrix<Complex64>, rhs: &[&Vec<Complex64>]) -> Result<Vec<Vec<Complex64>>> {
        let n = m.nrows();
        let lu = m.lu();
        let mut out = Vec::with_capacity(rhs.len());
        for r in rhs {
            let b = DMatrix::from_column_slice(n, 1, r);
            let x = lu
                .solve(&b)
                .ok_or_else(|| numerical("singular influence matrix"))?;
            if x.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
                return Err(numerical("non-finite source strengths"));
            }
            out.push(x.iter().copied().collect());
        }
        Ok(out)
    }

    /// -rho int_C Phi n_i ds over the whole (symmetric) contour.
    fn pressure_integral(&self, phi: &[Complex64], i: usize) -> Complex64 {
        -2.0 * self.water.density_kg_m3
            * self
                .body
                .iter()
                .zip(phi)
                .map(|(p, f)| f * (p.normals()[i] * p.length_m))
                .sum::<Complex64>()
    }

    fn solve_infinite(&self) -> Result<CloseFitSolution> {
        let nb = self.body.len();
        let rk = &self.rankine;
        let rhs = self.rhs(nb);
        let build = |s: f64| {
            DMatrix::from_fn(nb, nb, |i, j| {
                Complex64::new(rk.nd_r[(i, j)] + s * rk.nd_m[(i, j)], 0.0)
            })
        };
        let potentials = |sigma: &[Complex64], s: f64| -> Vec<Complex64> {
            (0..nb)
                .map(|i| {
                    (0..nb)
                        .map(|j| sigma[j] * (rk.pot_r[(i, j)] + s * rk.pot_m[(i, j)]))
                        .sum()
                })
                .collect()
        };
        let sym = Self::solve_system(build(1.0), &[&rhs[1]])?;
        let anti = Self::solve_system(build(-1.0), &[&rhs[0], &rhs[2]])?;
        let heave = potentials(&sym[0], 1.0);
        let sway = potentials(&anti[0], -1.0);
        let roll = potentials(&anti[1], -1.0);
        let zero = [Complex64::new(0.0, 0.0); 3];
        Ok(self.assemble(sway, heave, roll, zero, f64::INFINITY))
    }

    /// Coefficients from the potentials and the far-field amplitudes (per unit velocity
    /// potential amplitude A: wave amplitude per unit displacement H = K A).
    fn assemble(
        &self,
        sway: Vec<Complex64>,
        heave: Vec<Complex64>,
        roll: Vec<Complex64>,
        wave_amplitudes: [Complex64; 3],
        omega: f64,
    ) -> CloseFitSolution {
        let f = |phi: &[Complex64], i: usize| self.pressure_integral(phi, i);
        let zero = Complex64::new(0.0, 0.0);
        let radiation = [
            [f(&sway, 0), zero, f(&roll, 0)],
            [zero, f(&heave, 1), zero],
            [f(&sway, 2), zero, f(&roll, 2)],
        ];
        CloseFitSolution::from_parts(
            radiation,
            wave_amplitudes,
            [sway, heave, roll],
            omega,
            &self.water,
        )
    }

    /// Potentials and coefficients at `omega` (rad/s), K = w^2/g (deep water).
    pub fn solve(&self, omega: f64) -> Result<CloseFitSolution> {
        positive("omega", omega)?;
        let k = omega * omega / self.water.gravity_m_s2;
        if !(k.is_finite() && k > 0.0) {
            return Err(crate::error::invalid(
                "omega",
                omega,
                "gives no finite wavenumber",
            ));
        }
        let nb = self.body.len();
        let nl = self.lid.len();
        let ns = nb + nl;
        // Sources: body panels then lid panels; vertices as complex numbers.
        let sources: Vec<&Panel> = self.body.iter().chain(self.lid.iter()).collect();
        let field: Vec<(f64, f64)> = sources.iter().map(|p| (p.y_m, p.z_m)).collect();
        // Influence of the right panels (r) and their mirrors (m): potentials at every
        // collocation point, normal derivatives at the body ones.
        let mut pot_r = DMatrix::<Complex64>::zeros(ns, ns);
        let mut pot_m = DMatrix::<Complex64>::zeros(ns, ns);
        // Body rows: normal derivative; lid rows: d/dz from below (the lid condition).
        let mut nd_r = DMatrix::<Complex64>::zeros(ns, ns);
        let mut nd_m = DMatrix::<Complex64>::zeros(ns, ns);
        let iv = Complex64::i();
        for (i, &x) in field.iter().enumerate() {
            let zc = Complex64::new(x.0, x.1);
            let on_body = i < nb;
            // Wave terms at the vertices of every source panel (start and end), right and
            // mirror: q = i K (Z - conj C); the mirror of C is -conj C, so q_m = i K (Z + C).
            let ends = |c: Complex64| -> (
                (Complex64, Complex64, Complex64),
                (Complex64, Complex64, Complex64),
            ) {
                (
                    wave_terms(iv * k * (zc - c.conj())),
                    wave_terms(iv * k * (zc + c)),
                )
            };
            let mut prev: Option<((f64, f64), _)> = None;
            for (j, p) in sources.iter().enumerate() {
                let ca = Complex64::new(p.start.0, p.start.1);
                let cb = Complex64::new(p.end.0, p.end.1);
                let ea = match prev {
                    Some((pt, v)) if pt == p.start => v,
                    _ => ends(ca),
                };
                let eb = ends(cb);
                prev = Some((p.end, eb));
                let tau = (cb - ca) / p.length_m;
                let tau_m = -tau.conj();
                let right = WaveEnds::between(ea.0, eb.0);
                let mirr = WaveEnds::between(ea.1, eb.1);
                let (vr, gr) = right.integrate(tau, k, true);
                let (vm, gm) = mirr.integrate(tau_m, k, true);
                let (mut vr, mut vm) = (vr, vm);
                if !on_body {
                    // Lid point (z = 0, limit from below): the Rankine part of the body
                    // panels has no value there but a vertical derivative; the lid panels
                    // have no Rankine part, and their own jump -2 pi sigma comes out of the
                    // principal branch of G at q = i K (y - xi).
                    let l = i - nb;
                    let (mut dr, mut dm) = (gr[1], gm[1]);
                    if j < nb {
                        dr += self.rankine.lid_dz_r[(l, j)];
                        dm += self.rankine.lid_dz_m[(l, j)];
                    }
                    nd_r[(i, j)] = dr;
                    nd_m[(i, j)] = dm;
                } else {
                    let pi = self.body[i];
                    let mut dr = gr[0] * pi.n_y + gr[1] * pi.n_z;
                    let mut dm = gm[0] * pi.n_y + gm[1] * pi.n_z;
                    if j < nb {
                        vr += self.rankine.pot_r[(i, j)];
                        vm += self.rankine.pot_m[(i, j)];
                        dr += self.rankine.nd_r[(i, j)];
                        dm += self.rankine.nd_m[(i, j)];
                    }
                    nd_r[(i, j)] = dr;
                    nd_m[(i, j)] = dm;
                }
                // Lid field points (z = 0): the Rankine part vanishes identically.
                pot_r[(i, j)] = vr;
                pot_m[(i, j)] = vm;
            }
        }
        let build = |s: f64| DMatrix::from_fn(ns, ns, |i, j| nd_r[(i, j)] + s * nd_m[(i, j)]);
        let rhs = self.rhs(ns);
        let sym = Self::solve_system(build(1.0), &[&rhs[1]])?;
        let anti = Self::solve_system(build(-1.0), &[&rhs[0], &rhs[2]])?;
        let potentials = |sigma: &[Complex64], s: f64| -> Vec<Complex64> {
            (0..nb)
                .map(|i| {
                    (0..ns)
                        .map(|j| sigma[j] * (pot_r[(i, j)] + s * pot_m[(i, j)]))
                        .sum()
                })
                .collect()
        };
        // Far field: A = 2 pi i sum sigma_j (I_j + s conj I_j), I_j = int e^{i K conj C} ds
        // = -(i tau / K) [e^{i K conj C}]_a^b; wave amplitude per unit displacement H = K A.
        let integrals: Vec<Complex64> = sources
            .iter()
            .map(|p| {
                let ca = Complex64::new(p.start.0, p.start.1);
                let cb = Complex64::new(p.end.0, p.end.1);
                let tau = (cb - ca) / p.length_m;
                -(iv * tau / k) * ((iv * k * cb.conj()).exp() - (iv * k * ca.conj()).exp())
            })
            .collect();
        let amplitude = |sigma: &[Complex64], s: f64| -> Complex64 {
            let sum: Complex64 = sigma
                .iter()
                .zip(&integrals)
                .map(|(sg, ij)| sg * (ij + s * ij.conj()))
                .sum();
            k * 2.0 * PI * iv * sum
        };
        let heave = potentials(&sym[0], 1.0);
        let sway = potentials(&anti[0], -1.0);
        let roll = potentials(&anti[1], -1.0);
        let h = [
            amplitude(&anti[0], -1.0),
            amplitude(&sym[0], 1.0),
            amplitude(&anti[1], -1.0),
        ];
        Ok(self.assemble(sway, heave, roll, h, omega))
    }
}

/// 2D coefficients per unit length of `contour` (its segments as panels, the irregular
/// frequencies removed) at `omega` (rad/s); roll about (y = 0, z = 0).
pub fn close_fit_coefficients(
    contour: &SectionContour,
    omega: f64,
    water: &Water,
) -> Result<SectionCoefficients> {
    positive("omega", omega)?;
    Ok(
        CloseFitSolver::new(contour, water, CloseFitOptions::default())?
            .solve(omega)?
            .coefficients,
    )
}

/// Infinite-frequency added masses per unit length (damping and wave ratios zero).
pub fn close_fit_coefficients_infinite(
    contour: &SectionContour,
    water: &Water,
) -> Result<SectionCoefficients> {
    let options = CloseFitOptions {
        lid: false,
        ..CloseFitOptions::default()
    };
    Ok(CloseFitSolver::new(contour, water, options)?
        .infinite()
        .coefficients)
}

/// Wavenumber K = w^2/g of the m-th irregular frequency of a B x T rectangle (m >= 1), from
/// the interior Dirichlet problem phi = sin(m pi (y + B/2)/B) sinh(m pi (z + T)/B):
/// K = (m pi / B) coth(m pi T / B). Odd m spoil heave, even m sway and roll.
pub fn rectangle_irregular_wavenumber(beam_m: f64, draft_m: f64, m: usize) -> f64 {
    let a = m as f64 * PI / beam_m;
    a / (a * draft_m).tanh()
}
