//! Passivity of the full fitted K(jw) matrix: the check on a dense log grid (smallest
//! eigenvalue of the Hermitian part) and the enforcement by residue perturbation with the
//! poles fixed, minimising the change of the fitted response in the fit metric.

use super::fit::{least_squares, spread};
use super::realization::KernelRealization;
use crate::error::{ModelError, Result};
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use num_complex::Complex64;

/// Passivity check of the full fitted K(jw) on the dense grid.
#[derive(Debug, Clone, PartialEq)]
pub struct PassivityReport {
    /// min over the grid of the smallest eigenvalue of (K + K^H)/2, divided by the largest
    /// eigenvalue magnitude over the grid (after enforcement, if any).
    pub worst_relative_eigenvalue: f64,
    /// Frequency (rad/s) of that worst eigenvalue.
    pub at_omega: f64,
    /// The same figure before any enforcement.
    pub worst_before_enforcement: f64,
    /// Residue-perturbation iterations used (0: none needed or disabled).
    pub enforcement_iterations: usize,
    /// worst_relative_eigenvalue >= -1e-9.
    pub passive: bool,
    /// Check grid: (first, last, count), log-spaced.
    pub grid: (f64, f64, usize),
}
/// Threshold of [`PassivityReport::passive`].
pub(super) const PASSIVITY_TOLERANCE: f64 = 1e-9;

pub(super) fn log_grid(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let (a, b) = (lo.ln(), hi.ln());
    (0..count)
        .map(|k| (a + (b - a) * k as f64 / (count - 1) as f64).exp())
        .collect()
}

/// Hermitian part of K(jw) at each grid frequency: its smallest eigenvalue and eigenvector, and
/// the largest eigenvalue magnitude.
fn hermitian_spectrum(
    kernels: &[Vec<Option<KernelRealization>>],
    omega: f64,
) -> Option<(f64, DVector<Complex64>, f64)> {
    let n = kernels.len();
    let k = DMatrix::from_fn(n, n, |i, j| {
        kernels[i][j]
            .as_ref()
            .map_or(Complex64::new(0.0, 0.0), |k| k.frequency_response(omega))
    });
    let h = (&k + k.adjoint()) * Complex64::new(0.5, 0.0);
    let eig = SymmetricEigen::try_new(h, 1e-15, 10_000)?;
    let (imin, &lmin) = eig
        .eigenvalues
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))?;
    let lmax = eig.eigenvalues.iter().map(|v| v.abs()).fold(0.0, f64::max);
    Some((lmin, eig.eigenvectors.column(imin).into_owned(), lmax))
}

pub(super) struct PassivityScan {
    /// (omega, lambda_min, eigenvector) per grid point.
    points: Vec<(f64, f64, DVector<Complex64>)>,
    norm: f64,
}

pub(super) fn passivity_scan(
    kernels: &[Vec<Option<KernelRealization>>],
    grid: &[f64],
) -> Result<PassivityScan> {
    let mut points = Vec::with_capacity(grid.len());
    let mut norm: f64 = 0.0;
    for &w in grid {
        let (l, v, lmax) = hermitian_spectrum(kernels, w).ok_or_else(|| ModelError::Numerical {
            what: "passivity check".into(),
            reason: format!("eigen-decomposition failed at {w} rad/s"),
        })?;
        norm = norm.max(lmax);
        points.push((w, l, v));
    }
    Ok(PassivityScan { points, norm })
}

impl PassivityScan {
    pub(super) fn worst(&self) -> (f64, f64) {
        let (w, l) = self
            .points
            .iter()
            .map(|(w, l, _)| (*w, *l))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or((0.0, 0.0));
        let rel = if self.norm > 0.0 { l / self.norm } else { 0.0 };
        (rel, w)
    }
}

/// The fit metric of one kernel: its band frequencies and the row weights of the B and A
/// errors (1/spread of the data, physical units), so that the sum of squared weighted errors
/// over M points is M ((1 - R^2(B)) + (1 - R^2(A))); and the peak |K| on the band, the scale
/// of the response changes that the passivity enforcement keeps small outside the band.
#[derive(Clone)]
pub(super) struct FitMetric {
    omega: Vec<f64>,
    weight_b: f64,
    weight_a: f64,
    k_scale: f64,
}

impl FitMetric {
    pub(super) fn new(omega: &[f64], a: &[f64], b: &[f64], a_inf: f64) -> Self {
        let floor = 1e-12 * a.iter().chain(b).map(|v| v.abs()).fold(1e-300, f64::max);
        let k_scale = omega
            .iter()
            .zip(a.iter().zip(b))
            .map(|(w, (a, b))| Complex64::new(*b, w * (a - a_inf)).norm())
            .fold(1e-300, f64::max);
        FitMetric {
            omega: omega.to_vec(),
            weight_b: 1.0 / spread(b).max(floor),
            weight_a: 1.0 / spread(a).max(floor),
            k_scale,
        }
    }
}

/// Unique fitted kernels, their fit metrics, and the (i, j) -> unique index map.
pub(super) struct KernelSet {
    pub(super) unique: Vec<KernelRealization>,
    pub(super) metrics: Vec<FitMetric>,
    pub(super) map: Vec<Vec<Option<usize>>>,
}

impl KernelSet {
    pub(super) fn expand(&self) -> Vec<Vec<Option<KernelRealization>>> {
        self.map
            .iter()
            .map(|row| {
                row.iter()
                    .map(|u| u.map(|u| self.unique[u].clone()))
                    .collect()
            })
            .collect()
    }

    fn offsets(&self) -> Vec<usize> {
        self.unique
            .iter()
            .scan(0, |acc, k| {
                let o = *acc;
                *acc += k.order();
                Some(o)
            })
            .collect()
    }

    /// Weighted response of the residues (block diagonal over kernels): on the band the rows
    /// are the fit-error metric, so |M dc|^2 is the change of the R^2 figures; outside it, on
    /// `outside` (log-spaced), the change of K(jw) relative to the peak |K| on the band.
    fn response_matrix(&self, outside: &[f64]) -> DMatrix<f64> {
        let offsets = self.offsets();
        let nvar: usize = self.unique.iter().map(|k| k.order()).sum();
        let rows: usize = self
            .metrics
            .iter()
            .map(|m| 2 * (m.omega.len() + outside.len()))
            .sum();
        let mut out = DMatrix::zeros(rows, nvar);
        let mut row = 0;
        for (u, (k, metric)) in self.unique.iter().zip(&self.metrics).enumerate() {
            let band_norm = 1.0 / (metric.omega.len() as f64).sqrt();
            let out_norm = 1.0 / ((outside.len().max(1) as f64).sqrt() * metric.k_scale);
            let band = metric.omega.iter().map(|&w| {
                (
                    w,
                    band_norm * metric.weight_b,
                    band_norm * metric.weight_a / w,
                )
            });
            let rest = outside.iter().map(|&w| (w, out_norm, out_norm));
            for (w, wr, wi) in band.chain(rest) {
                let s = Complex64::new(0.0, w);
                let mut col = offsets[u];
                for block in &k.blocks {
                    let phi = block.basis(s);
                    for p in phi.iter().take(block.size()) {
                        out[(row, col)] = wr * p.re;
                        out[(row + 1, col)] = wi * p.im;
                        col += 1;
                    }
                }
                row += 2;
            }
        }
        out
    }
}

/// min |N dc| subject to G dc = d (null-space method): dc = dp + Z z with dp = G^+ d, Z an
/// orthonormal basis of the null space of G (from the SVD of G padded to square), and z the
/// least-squares solution of min |N dp + N Z z|.
fn constrained_min_change(
    n: &DMatrix<f64>,
    g: &DMatrix<f64>,
    d: &DVector<f64>,
) -> Option<DVector<f64>> {
    let nvar = g.ncols();
    if g.nrows() > nvar {
        return None;
    }
    let mut square = DMatrix::zeros(nvar, nvar);
    square.rows_mut(0, g.nrows()).copy_from(g);
    let svd = square.svd(true, true);
    let v_t = svd.v_t.as_ref()?;
    let smax = svd.singular_values.max();
    let tol = 1e-12 * smax;
    let mut dp = DVector::zeros(nvar);
    let u = svd.u.as_ref()?;
    let mut dpad = DVector::zeros(nvar);
    dpad.rows_mut(0, d.len()).copy_from(d);
    let mut null = Vec::new();
    for k in 0..nvar {
        let sv = svd.singular_values[k];
        let row = v_t.row(k).transpose();
        if sv > tol {
            dp += row * (u.column(k).dot(&dpad) / sv);
        } else {
            null.push(row);
        }
    }
    if null.is_empty() {
        return dp.iter().all(|v| v.is_finite()).then_some(dp);
    }
    let z_basis = DMatrix::from_columns(&null);
    let nz = n * &z_basis;
    let z = least_squares(&nz, &(-(n * &dp)))?;
    let dc = dp + z_basis * z;
    dc.iter().all(|v| v.is_finite()).then_some(dc)
}

/// Residue perturbation towards passivity: at each violating local minimum of lambda_min,
/// require Re(v^H dK(jw) v) = -1.5 lambda (linearised), keep K_u(0) = 0, and minimise the
/// change of the fitted response on the bands in the fit metric (so the R^2 figures move as
/// little as possible; a small relative-residue term keeps the problem well posed).
/// Returns the number of iterations used.
pub(super) fn enforce_passivity(
    set: &mut KernelSet,
    grid: &[f64],
    band: (f64, f64),
    max_iter: usize,
) -> Result<usize> {
    let n = set.map.len();
    let offsets = set.offsets();
    let nvar: usize = set.unique.iter().map(|k| k.order()).sum();
    let outside: Vec<f64> = log_grid(grid[0], grid[grid.len() - 1], 200)
        .into_iter()
        .filter(|&w| w < band.0 || w > band.1)
        .collect();
    let response = set.response_matrix(&outside);
    // Column scaling to unit norm, then a 1e-6 Tikhonov row block (full column rank).
    let col_scale: Vec<f64> = (0..nvar)
        .map(|c| {
            let v = response.column(c).norm();
            if v > 0.0 {
                1.0 / v
            } else {
                1.0
            }
        })
        .collect();
    let mut metric = DMatrix::zeros(response.nrows() + nvar, nvar);
    for c in 0..nvar {
        for r in 0..response.nrows() {
            metric[(r, c)] = response[(r, c)] * col_scale[c];
        }
        metric[(response.nrows() + c, c)] = 1e-6;
    }
    for iter in 0..max_iter {
        let scan = passivity_scan(&set.expand(), grid)?;
        let tol = PASSIVITY_TOLERANCE * 0.1 * scan.norm;
        let pts = &scan.points;
        let mut active = Vec::new();
        for g in 0..pts.len() {
            let l = pts[g].1;
            let left = if g > 0 { pts[g - 1].1 } else { f64::INFINITY };
            let right = pts.get(g + 1).map_or(f64::INFINITY, |p| p.1);
            if l < -tol && l <= left && l <= right {
                active.push(g);
            }
        }
        if active.is_empty() {
            return Ok(iter);
        }
        let rows = active.len() + set.unique.len();
        let mut gmat = DMatrix::zeros(rows, nvar);
        let mut d = DVector::zeros(rows);
        for (r, &g) in active.iter().enumerate() {
            let (w, l, v) = (&pts[g].0, pts[g].1, &pts[g].2);
            let s = Complex64::new(0.0, *w);
            for i in 0..n {
                for j in 0..n {
                    let Some(u) = set.map[i][j] else { continue };
                    let weight = v[i].conj() * v[j];
                    let mut col = offsets[u];
                    for block in &set.unique[u].blocks {
                        let phi = block.basis(s);
                        for p in phi.iter().take(block.size()) {
                            gmat[(r, col)] += (weight * p).re;
                            col += 1;
                        }
                    }
                }
            }
            d[r] = -1.5 * l;
        }
        let zero = Complex64::new(0.0, 0.0);
        for (u, k) in set.unique.iter().enumerate() {
            let r = active.len() + u;
            let mut col = offsets[u];
            for block in &k.blocks {
                let phi = block.basis(zero);
                for p in phi.iter().take(block.size()) {
                    gmat[(r, col)] = p.re;
                    col += 1;
                }
            }
        }
        for (c, s) in col_scale.iter().enumerate() {
            gmat.column_mut(c).scale_mut(*s);
        }
        let delta =
            constrained_min_change(&metric, &gmat, &d).ok_or_else(|| ModelError::Numerical {
                what: "passivity enforcement".into(),
                reason: "the constrained residue update is singular".into(),
            })?;
        for (u, k) in set.unique.iter_mut().enumerate() {
            for m in 0..k.order() {
                let idx = offsets[u] + m;
                k.c[m] += col_scale[idx] * delta[idx];
            }
        }
    }
    Ok(max_iter)
}
