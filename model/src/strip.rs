//! Strip theory at forward speed (Salvesen, Tuck & Faltinsen 1970, "STF"): the hull's
//! `HydroDatabase` from its Lewis sections and their 2D solutions (`section`).
//!
//! Radiation: zero-speed strip integrals about G (xi = x - xG): A0_33 = int a33,
//! A0_35 = -int xi a33, A0_55 = int xi^2 a33, A0_22 = int a22, A0_24 = int a24(G),
//! A0_44 = int a44(G), A0_26 = int xi a22, A0_46 = int xi a42(G), A0_66 = int xi^2 a22 (same
//! for B); roll moves from the section's waterline point to G with n4(G) = n4 + zG n2. The
//! speed terms are applied later to these by `hydrodynamics::radiation_at_speed`.
//!
//! Excitation per unit wave amplitude (e^{+i w_e t}, phase at the ship-frame origin):
//! incident potential phi_I = (i g / w) e^{kz} e^{-ik(x cos b + y sin b)} (deep water).
//! Froude-Krylov: the exact incident pressure rho g e^{kz} e^{-ik(..)} integrated around each
//! contour, F_j = -int p n_j ds (n out of the body). Diffraction by the 2D Haskind relation
//! with the section's radiation potentials Phi_j per unit velocity at w_e:
//! f_j^D = -rho i w_e int_C Phi_j dphi_I/dn ds, with dphi_I/dn = i w e^{..} (n_z - i sin b n_y);
//! pitch and yaw: F5 = -int xi f3 dx - (U / (i w_e)) F3^D, F6 = int xi f2 dx + (U / (i w_e)) F2^D
//! (STF eq. for the diffraction moments). Finite depth is not modelled in the 2D problems.

use crate::dof::{HEAVE, PITCH, ROLL, SWAY, YAW};
use crate::error::{ModelError, Result};
use crate::hull::Hull;
use crate::hydrodynamics::{encounter_frequency, HydroDatabase};
use crate::section::{
    contour_nodes, section_solution, section_solution_infinite, ContourNode, SectionSolution,
};
use crate::water::Water;
use nalgebra::{Matrix6, Vector6};
use num_complex::Complex64;

/// Frequencies, headings and speed of a strip-theory database.
#[derive(Debug, Clone, PartialEq)]
pub struct StripOptions {
    /// Radiation (oscillation) frequencies, rad/s, ascending.
    pub omega: Vec<f64>,
    /// Absolute wave frequencies of the excitation table, rad/s, ascending.
    pub excitation_omega: Vec<f64>,
    /// Headings of the excitation table, rad, ascending in [0, 2 pi).
    pub headings: Vec<f64>,
    pub speed_m_s: f64,
    pub water: Water,
}

fn geometric(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64))
        .collect()
}

impl StripOptions {
    /// Radiation 0.1..10 rad/s (covers encounter frequencies of head seas at speed),
    /// excitation 0.15..3 rad/s, headings every 15 deg.
    pub fn default_for(_hull: &Hull, speed_m_s: f64) -> Self {
        Self {
            omega: geometric(0.1, 10.0, 70),
            excitation_omega: (0..100).map(|i| 0.15 + 2.85 * i as f64 / 99.0).collect(),
            headings: (0..24).map(|i| (15.0 * i as f64).to_radians()).collect(),
            speed_m_s,
            water: Water::default(),
        }
    }

    fn validate(&self) -> Result<()> {
        crate::error::non_negative("ship.speed", self.speed_m_s)?;
        let ascending = |v: &[f64]| v.len() >= 2 && v[0] > 0.0 && v.windows(2).all(|w| w[1] > w[0]);
        if !ascending(&self.omega) || !ascending(&self.excitation_omega) || self.headings.is_empty()
        {
            return Err(ModelError::InvalidInput {
                name: "strip options".into(),
                reason: "frequency lists must hold at least two ascending positive values, headings at least one".into(),
            });
        }
        Ok(())
    }
}

/// A hull section with its 2D solutions on the radiation grid.
struct Strip {
    x_m: f64,
    nodes: Vec<ContourNode>,
    /// 2D solutions at each radiation frequency.
    solutions: Vec<SectionSolution>,
    infinite: SectionSolution,
}

/// Trapezoid weights of the stations.
fn trapezoid_weights(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|i| {
            let left = if i > 0 { x[i] - x[i - 1] } else { 0.0 };
            let right = if i + 1 < n { x[i + 1] - x[i] } else { 0.0 };
            0.5 * (left + right)
        })
        .collect()
}

/// Zero-speed 6x6 radiation matrix about G from per-section 2D coefficients `c(strip)`
/// returning (c22, c24 about the waterline, c44 about the waterline, c33).
fn strip_integral(
    xs: &[f64],
    weights: &[f64],
    coeffs: &[(f64, f64, f64, f64)],
    xg: f64,
    zg: f64,
) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    for ((&x, &w), &(c22, c24, c44, c33)) in xs.iter().zip(weights).zip(coeffs) {
        let xi = x - xg;
        // Roll about G: n4(G) = n4 + zG n2.
        let c24g = c24 + zg * c22;
        let c44g = c44 + 2.0 * zg * c24 + zg * zg * c22;
        m[(SWAY, SWAY)] += w * c22;
        m[(SWAY, ROLL)] += w * c24g;
        m[(ROLL, ROLL)] += w * c44g;
        m[(HEAVE, HEAVE)] += w * c33;
        m[(HEAVE, PITCH)] -= w * xi * c33;
        m[(PITCH, PITCH)] += w * xi * xi * c33;
        m[(SWAY, YAW)] += w * xi * c22;
        m[(ROLL, YAW)] += w * xi * c24g;
        m[(YAW, YAW)] += w * xi * xi * c22;
    }
    for (i, j) in [(SWAY, ROLL), (HEAVE, PITCH), (SWAY, YAW), (ROLL, YAW)] {
        m[(j, i)] = m[(i, j)];
    }
    m
}

fn coefficient_tuple(s: &SectionSolution, damping: bool) -> (f64, f64, f64, f64) {
    let c = &s.coefficients;
    if damping {
        (c.b22, c.b24, c.b44, c.b33)
    } else {
        (c.a22, c.a24, c.a44, c.a33)
    }
}

/// Potentials (sway, heave, roll about the waterline) interpolated linearly in frequency.
fn potentials_at(strip: &Strip, grid: &[f64], omega: f64) -> [Vec<Complex64>; 3] {
    let n = grid.len();
    let (i, t) = if omega <= grid[0] {
        (0, 0.0)
    } else if omega >= grid[n - 1] {
        (n - 2, 1.0)
    } else {
        let i = grid.partition_point(|&v| v <= omega) - 1;
        (i, (omega - grid[i]) / (grid[i + 1] - grid[i]))
    };
    let (a, b) = (&strip.solutions[i], &strip.solutions[i + 1]);
    let mix = |p: &[Complex64], q: &[Complex64]| -> Vec<Complex64> {
        p.iter()
            .zip(q)
            .map(|(x, y)| x * (1.0 - t) + y * t)
            .collect()
    };
    [
        mix(&a.sway, &b.sway),
        mix(&a.heave, &b.heave),
        mix(&a.roll, &b.roll),
    ]
}

/// Sectional excitation (sway, heave, roll about G) per unit length and unit amplitude,
/// split into Froude-Krylov + diffraction, and the diffraction part alone (for the STF
/// speed terms of the moments).
#[allow(clippy::too_many_arguments)]
fn sectional_excitation(
    strip: &Strip,
    potentials: &[Vec<Complex64>; 3],
    k: f64,
    omega: f64,
    omega_e: f64,
    heading: f64,
    zg: f64,
    water: &Water,
) -> ([Complex64; 3], [Complex64; 3]) {
    let rho = water.density_kg_m3;
    let g = water.gravity_m_s2;
    let sb = heading.sin();
    let i = Complex64::i();
    let mut total = [Complex64::new(0.0, 0.0); 3];
    let mut diffraction = [Complex64::new(0.0, 0.0); 3];
    for (side, sign) in [(0, 1.0), (1, -1.0)] {
        let _ = side;
        for (n, node) in strip.nodes.iter().enumerate() {
            let y = sign * node.y_m;
            let z = node.z_m;
            // Normal components times ds on this side (mirror flips n_y).
            let ny = sign * node.dz_m;
            let nz = -node.dy_m;
            let n4g = y * nz - (z - zg) * ny;
            let e = Complex64::from_polar((k * z).exp(), -k * y * sb);
            // Froude-Krylov: F_j = -int p n_j, p = rho g e.
            let p = e * (rho * g);
            total[0] -= p * ny;
            total[1] -= p * nz;
            total[2] -= p * n4g;
            // Diffraction: f_j = -rho i w_e int Phi_j dphi_I/dn, dphi_I/dn = i w e (n_z - i sb n_y).
            let dphidn = i * omega * e * (nz - i * sb * ny);
            let phi2 = potentials[0][n] * sign;
            let phi3 = potentials[1][n];
            let phi4g = potentials[2][n] * sign + phi2 * zg;
            let factor = -i * (rho * omega_e) * dphidn;
            let d = [factor * phi2, factor * phi3, factor * phi4g];
            for j in 0..3 {
                total[j] += d[j];
                diffraction[j] += d[j];
            }
        }
    }
    (total, diffraction)
}

/// The strip-theory hydrodynamic database of `hull`.
pub fn hydro_database(hull: &Hull, options: &StripOptions) -> Result<HydroDatabase> {
    hull.validate()?;
    options.validate()?;
    let water = &options.water;
    let (xg, zg) = (hull.mass.xg_m, hull.mass.zg_m);
    let mut strips = Vec::new();
    for s in hull.sections.iter().filter(|s| !s.is_degenerate()) {
        let form = s.lewis()?;
        let solutions = options
            .omega
            .iter()
            .map(|&w| section_solution(&form, w, water))
            .collect::<Result<Vec<_>>>()?;
        strips.push(Strip {
            x_m: s.x_m,
            nodes: contour_nodes(&form),
            solutions,
            infinite: section_solution_infinite(&form, water),
        });
    }
    // Trapezoid over all stations (degenerate end sections contribute zero).
    let all_x = hull.stations_m();
    let all_w = trapezoid_weights(&all_x);
    let (xs, ws): (Vec<f64>, Vec<f64>) = hull
        .sections
        .iter()
        .zip(all_w)
        .filter(|(s, _)| !s.is_degenerate())
        .map(|(s, w)| (s.x_m, w))
        .unzip();
    let integral = |f: &dyn Fn(&Strip) -> (f64, f64, f64, f64)| -> Matrix6<f64> {
        let c: Vec<_> = strips.iter().map(f).collect();
        strip_integral(&xs, &ws, &c, xg, zg)
    };
    let added_mass = (0..options.omega.len())
        .map(|n| integral(&|s: &Strip| coefficient_tuple(&s.solutions[n], false)))
        .collect();
    let damping = (0..options.omega.len())
        .map(|n| integral(&|s: &Strip| coefficient_tuple(&s.solutions[n], true)))
        .collect();
    let added_mass_infinite = integral(&|s: &Strip| coefficient_tuple(&s.infinite, false));

    let u = options.speed_m_s;
    let mut excitation = Vec::with_capacity(options.headings.len());
    for &beta in &options.headings {
        let mut row = Vec::with_capacity(options.excitation_omega.len());
        for &w in &options.excitation_omega {
            let k = water.wavenumber(w);
            let we = encounter_frequency(w, k, u, beta);
            let we_abs = we.abs().max(1e-6);
            let mut f = Vector6::<Complex64>::zeros();
            let mut fd = [Complex64::new(0.0, 0.0); 3];
            for (strip, &weight) in strips.iter().zip(&ws) {
                let pot = potentials_at(strip, &options.omega, we_abs);
                // For w_e < 0 the 2D problem runs at |w_e| with conjugate time dependence.
                let pot = if we < 0.0 {
                    pot.map(|v| v.iter().map(|c| c.conj()).collect())
                } else {
                    pot
                };
                let (t, d) = sectional_excitation(strip, &pot, k, w, we, beta, zg, water);
                let phase = Complex64::from_polar(weight, -k * strip.x_m * beta.cos());
                let xi = strip.x_m - xg;
                f[SWAY] += t[0] * phase;
                f[HEAVE] += t[1] * phase;
                f[ROLL] += t[2] * phase;
                f[PITCH] -= t[1] * phase * xi;
                f[YAW] += t[0] * phase * xi;
                for j in 0..3 {
                    fd[j] += d[j] * phase;
                }
            }
            // STF speed terms of the diffraction moments.
            let iwe = Complex64::new(0.0, we_abs.copysign(we));
            f[PITCH] -= fd[1] * u / iwe;
            f[YAW] += fd[0] * u / iwe;
            row.push(f);
        }
        excitation.push(row);
    }
    let db = HydroDatabase {
        source: format!("strip theory ({})", hull.name),
        omega: options.omega.clone(),
        added_mass,
        damping,
        added_mass_infinite,
        hydrostatics: hull.hydrostatics(water).restoring,
        headings: options.headings.clone(),
        excitation_omega: options.excitation_omega.clone(),
        excitation,
        excitation_speed: u,
    };
    db.validate()?;
    Ok(db)
}
