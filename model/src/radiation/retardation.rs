//! Retardation functions K(t) from tabulated B(w) (exact Filon integrals of the piecewise-linear
//! data, the high-frequency tail, [`KernelGrid`]) and Ogilvie's relation: A(w) from sampled
//! K(t), A_inf estimated from A(w) and B(w).

use super::{bad_input, check_omega, check_tables, check_values, HighFrequencyTail};
use crate::error::{finite, positive, Result};
use nalgebra::DMatrix;
use std::f64::consts::PI;

// ---------------------------------------------------------------------------------------------
// Exact trigonometric integrals of piecewise-linear data (Filon)
// ---------------------------------------------------------------------------------------------

#[derive(Clone, Copy)]
enum Trig {
    Cos,
    Sin,
}

/// sin(y)/y.
fn sinc(y: f64) -> f64 {
    if y.abs() < 1e-4 {
        1.0 - y * y / 6.0
    } else {
        y.sin() / y
    }
}

/// (sin y - y cos y)/y^2, series below 0.05.
fn sin_minus_ycos_over_y2(y: f64) -> f64 {
    if y.abs() < 0.05 {
        let y2 = y * y;
        y * (1.0 / 3.0 - y2 / 30.0 + y2 * y2 / 840.0)
    } else {
        (y.sin() - y * y.cos()) / (y * y)
    }
}

/// int f(x) cos(t x) dx (or sin) of the piecewise-linear interpolant of (x, f), exact per
/// segment: with midpoint c, half width d, mid value fc and slope m,
/// int cos = 2d [fc cos(tc) sinc(td) - m d sin(tc) g(td)],
/// int sin = 2d [fc sin(tc) sinc(td) + m d cos(tc) g(td)], g(y) = (sin y - y cos y)/y^2.
fn filon_linear(x: &[f64], f: &[f64], t: f64, kind: Trig) -> f64 {
    let mut sum = 0.0;
    for k in 0..x.len().saturating_sub(1) {
        let d = 0.5 * (x[k + 1] - x[k]);
        let c = 0.5 * (x[k + 1] + x[k]);
        let fc = 0.5 * (f[k + 1] + f[k]);
        let m = (f[k + 1] - f[k]) / (2.0 * d);
        let y = t * d;
        let (s, g) = (sinc(y), sin_minus_ycos_over_y2(y));
        let (sc, cc) = (t * c).sin_cos();
        sum += 2.0
            * d
            * match kind {
                Trig::Cos => fc * cc * s - m * d * sc * g,
                Trig::Sin => fc * sc * s + m * d * cc * g,
            };
    }
    sum
}

// ---------------------------------------------------------------------------------------------
// Retardation functions and Ogilvie's relation
// ---------------------------------------------------------------------------------------------

/// Tabulated B extended to w = 0 (B = 0) and with the high-frequency tail.
fn extended_damping(omega: &[f64], b: &[f64], tail: HighFrequencyTail) -> (Vec<f64>, Vec<f64>) {
    let mut x = Vec::with_capacity(omega.len() + 800);
    let mut f = Vec::with_capacity(omega.len() + 800);
    x.push(0.0);
    f.push(0.0);
    x.extend_from_slice(omega);
    f.extend_from_slice(b);
    if let HighFrequencyTail::PowerLaw { exponent } = tail {
        let wn = omega[omega.len() - 1];
        let bn = b[b.len() - 1];
        // Geometric nodes, ratio 1.01, up to 1000 w_N: linear interpolation of the power law
        // is then within ~3e-4 of it; the part beyond 1000 w_N is below 1e-9 of B_N w_N (p = 4).
        let ratio: f64 = 1.01;
        let count = (1000.0f64.ln() / ratio.ln()).ceil() as usize;
        for k in 1..=count {
            let w = wn * ratio.powi(k as i32);
            x.push(w);
            f.push(bn * (wn / w).powf(exponent));
        }
    }
    (x, f)
}

fn check_tail(tail: HighFrequencyTail) -> Result<()> {
    if let HighFrequencyTail::PowerLaw { exponent } = tail {
        finite("HighFrequencyTail.exponent", exponent)?;
        if !(exponent > 1.0) {
            return Err(crate::error::invalid(
                "HighFrequencyTail.exponent",
                exponent,
                "must be > 1 for an integrable tail",
            ));
        }
    }
    Ok(())
}

/// K(t) = (2/pi) int_0^inf B(w) cos(w t) dw from tabulated `b_ij` on `omega`, with the default
/// tail B ~ w^-4 beyond the grid (see the module documentation).
pub fn retardation_function(omega: &[f64], b_ij: &[f64], t: f64) -> Result<f64> {
    Ok(retardation_functions(omega, b_ij, &[t], HighFrequencyTail::default())?[0])
}

/// K(t_k) for every time in `times` (s, >= 0) with a chosen high-frequency tail.
pub fn retardation_functions(
    omega: &[f64],
    b_ij: &[f64],
    times: &[f64],
    tail: HighFrequencyTail,
) -> Result<Vec<f64>> {
    check_omega(omega)?;
    check_values("b_ij", b_ij, omega.len())?;
    check_tail(tail)?;
    for (k, &t) in times.iter().enumerate() {
        crate::error::non_negative(&format!("t[{k}]"), t)?;
    }
    let (x, f) = extended_damping(omega, b_ij, tail);
    Ok(times
        .iter()
        .map(|&t| 2.0 / PI * filon_linear(&x, &f, t, Trig::Cos))
        .collect())
}

/// Time grid for sampled kernels: K(k dt), k = 0..=n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KernelGrid {
    /// Sampling step (s).
    pub dt: f64,
    /// Memory length (s).
    pub t_max: f64,
}

impl KernelGrid {
    /// dt = pi/(20 w_max) (20 samples per period of the highest tabulated frequency) and
    /// t_max = 4000 dt.
    pub fn for_grid(omega_max: f64) -> Result<Self> {
        positive("omega_max", omega_max)?;
        let dt = PI / (20.0 * omega_max);
        Ok(KernelGrid {
            dt,
            t_max: 4000.0 * dt,
        })
    }

    fn validate(&self) -> Result<usize> {
        positive("KernelGrid.dt", self.dt)?;
        positive("KernelGrid.t_max", self.t_max)?;
        let n = (self.t_max / self.dt).round();
        if !(1.0..=1e7).contains(&n) {
            return Err(crate::error::invalid(
                "KernelGrid.t_max",
                self.t_max,
                "must hold between 1 and 1e7 steps of dt",
            ));
        }
        Ok(n as usize)
    }

    pub(super) fn times(&self) -> Result<Vec<f64>> {
        let n = self.validate()?;
        Ok((0..=n).map(|k| k as f64 * self.dt).collect())
    }
}

/// Ogilvie: A(w) = A_inf - (1/w) int_0^T K(t) sin(w t) dt for K sampled every `dt` from t = 0
/// (linear between samples, exact sine integral per interval; truncated at the last sample).
pub fn added_mass_from_kernel(dt: f64, kernel: &[f64], a_inf: f64, omega: f64) -> Result<f64> {
    positive("dt", dt)?;
    positive("omega", omega)?;
    finite("a_inf", a_inf)?;
    if kernel.len() < 2 {
        return Err(bad_input("kernel", "needs at least two samples"));
    }
    check_values("kernel", kernel, kernel.len())?;
    let t: Vec<f64> = (0..kernel.len()).map(|k| k as f64 * dt).collect();
    Ok(a_inf - filon_linear(&t, kernel, omega, Trig::Sin) / omega)
}

/// A_inf of one pair by Ogilvie's relation, A_inf = A(w) + (1/w) int K(t) sin(w t) dt, with K
/// from the tabulated B (and `tail`), averaged over the upper third of the grid.
pub fn estimate_added_mass_infinite_pair(
    omega: &[f64],
    a_ij: &[f64],
    b_ij: &[f64],
    tail: HighFrequencyTail,
) -> Result<f64> {
    check_omega(omega)?;
    check_values("a_ij", a_ij, omega.len())?;
    let grid = KernelGrid::for_grid(omega[omega.len() - 1])?;
    let kernel = retardation_functions(omega, b_ij, &grid.times()?, tail)?;
    let t: Vec<f64> = (0..kernel.len()).map(|k| k as f64 * grid.dt).collect();
    let first = (2 * omega.len()) / 3;
    let upper = &omega[first.min(omega.len() - 1)..];
    let sum: f64 = upper
        .iter()
        .zip(&a_ij[first.min(omega.len() - 1)..])
        .map(|(&w, &a)| a + filon_linear(&t, &kernel, w, Trig::Sin) / w)
        .sum();
    Ok(sum / upper.len() as f64)
}

/// A_inf matrix by Ogilvie's relation for every pair (see [`estimate_added_mass_infinite_pair`]).
pub fn estimate_added_mass_infinite(
    omega: &[f64],
    added_mass: &[DMatrix<f64>],
    damping: &[DMatrix<f64>],
    tail: HighFrequencyTail,
) -> Result<DMatrix<f64>> {
    let n = check_tables(omega, added_mass, damping)?;
    let mut out = DMatrix::zeros(n, n);
    for i in 0..n {
        for j in 0..n {
            let a: Vec<f64> = added_mass.iter().map(|m| m[(i, j)]).collect();
            let b: Vec<f64> = damping.iter().map(|m| m[(i, j)]).collect();
            if a.iter().chain(&b).all(|v| *v == 0.0) {
                continue;
            }
            out[(i, j)] = estimate_added_mass_infinite_pair(omega, &a, &b, tail)?;
        }
    }
    Ok(out)
}
