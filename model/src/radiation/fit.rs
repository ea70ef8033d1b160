//! Per-pair (SISO) frequency-domain identification: K_ij(s) = s P(s)/Q(s) by
//! Sanathanan-Koerner least squares, stable poles, residues with K(0) = 0, R^2 of the
//! reconstructed A(w) and B(w), and the order search of one pair ([`PairSearch`]).

use super::realization::{KernelRealization, ModalBlock};
use super::RadiationFitOptions;
use crate::error::Result;
use nalgebra::{DMatrix, DVector, Schur};
use num_complex::Complex64;

// ---------------------------------------------------------------------------------------------
// Least squares helpers
// ---------------------------------------------------------------------------------------------

/// Least squares min |M x - r| with unit-norm column scaling, Householder QR, and an SVD
/// fallback when R is numerically rank deficient.
pub(super) fn least_squares(m: &DMatrix<f64>, r: &DVector<f64>) -> Option<DVector<f64>> {
    let ncols = m.ncols();
    if m.nrows() < ncols || ncols == 0 {
        return None;
    }
    let mut scaled = m.clone();
    let mut scale = vec![1.0; ncols];
    for (j, s) in scale.iter_mut().enumerate() {
        let norm = scaled.column(j).norm();
        if norm > 0.0 {
            *s = 1.0 / norm;
            scaled.column_mut(j).scale_mut(*s);
        }
    }
    let qr = scaled.clone().qr();
    let rmat = qr.r();
    let diag: Vec<f64> = (0..ncols).map(|k| rmat[(k, k)].abs()).collect();
    let dmax = diag.iter().cloned().fold(0.0, f64::max);
    let dmin = diag.iter().cloned().fold(f64::INFINITY, f64::min);
    let y = if dmax > 0.0 && dmin > 1e-12 * dmax {
        let qty = qr.q().transpose() * r;
        rmat.solve_upper_triangular(&qty)?
    } else {
        let svd = scaled.svd(true, true);
        let smax = svd.singular_values.max();
        svd.solve(r, 1e-12 * smax).ok()?
    };
    let x = DVector::from_iterator(ncols, y.iter().zip(&scale).map(|(v, s)| v * s));
    if x.iter().all(|v| v.is_finite()) {
        Some(x)
    } else {
        None
    }
}

// ---------------------------------------------------------------------------------------------
// Per-pair frequency-domain identification
// ---------------------------------------------------------------------------------------------

/// Normalised data of one pair on the fitted band.
struct PairData {
    /// w / w_ref.
    wn: Vec<f64>,
    /// K(jw) / k_scale.
    kn: Vec<Complex64>,
    /// Row weights: real part (B error) and imaginary part over wn (A error).
    weight_re: f64,
    weight_im: f64,
    w_ref: f64,
    k_scale: f64,
}

pub(super) fn spread(v: &[f64]) -> f64 {
    let mean = v.iter().sum::<f64>() / v.len() as f64;
    (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / v.len() as f64).sqrt()
}

impl PairData {
    fn new(omega: &[f64], a: &[f64], b: &[f64], a_inf: f64, w_ref: f64) -> Option<Self> {
        let k: Vec<Complex64> = omega
            .iter()
            .zip(a.iter().zip(b))
            .map(|(&w, (&a, &b))| Complex64::new(b, w * (a - a_inf)))
            .collect();
        let k_scale = k.iter().map(|z| z.norm()).fold(0.0, f64::max);
        if !(k_scale > 0.0) {
            return None;
        }
        let wn: Vec<f64> = omega.iter().map(|w| w / w_ref).collect();
        let kn: Vec<Complex64> = k.iter().map(|z| z / k_scale).collect();
        let bn: Vec<f64> = kn.iter().map(|z| z.re).collect();
        let an: Vec<f64> = kn.iter().zip(&wn).map(|(z, w)| z.im / w).collect();
        let floor = 1e-6 * bn.iter().chain(&an).map(|v| v.abs()).fold(1e-300, f64::max);
        Some(PairData {
            weight_re: 1.0 / spread(&bn).max(floor),
            weight_im: 1.0 / spread(&an).max(floor),
            wn,
            kn,
            w_ref,
            k_scale,
        })
    }
}

/// Monic polynomial value s^n + sum q_k s^k.
fn monic_value(q: &[f64], s: Complex64) -> Complex64 {
    let mut v = Complex64::new(1.0, 0.0);
    for &qk in q.iter().rev() {
        v = v * s + qk;
    }
    v
}

/// Sanathanan-Koerner iterations for K(s) = s P(s)/Q(s) of order n (normalised variables);
/// returns the coefficients q_0..q_{n-1} of the monic Q.
fn sk_denominator(data: &PairData, n: usize, iterations: usize) -> Option<Vec<f64>> {
    let np = n - 1; // coefficients of P (degree n - 2)
    let ncols = np + n;
    let m = data.wn.len();
    // Start from Q = (s + 1)^n: a smooth weight over the normalised band.
    let mut q: Vec<f64> = (0..n)
        .map(|k| {
            (1..=n).fold(1.0, |acc, i| acc * i as f64)
                / ((1..=k).fold(1.0, |acc, i| acc * i as f64)
                    * (1..=(n - k)).fold(1.0, |acc, i| acc * i as f64))
        })
        .collect();
    for _ in 0..iterations {
        let mut mat = DMatrix::zeros(2 * m, ncols);
        let mut rhs = DVector::zeros(2 * m);
        for (row, (&w, &k)) in data.wn.iter().zip(&data.kn).enumerate() {
            let s = Complex64::new(0.0, w);
            let weight = 1.0 / monic_value(&q, s).norm();
            let (wr, wi) = (weight * data.weight_re, weight * data.weight_im / w);
            let mut sp = s; // s^(k+1) for P
            for col in 0..np {
                mat[(2 * row, col)] = wr * sp.re;
                mat[(2 * row + 1, col)] = wi * sp.im;
                sp *= s;
            }
            let mut sq = Complex64::new(1.0, 0.0); // s^k for Q
            for col in 0..n {
                let v = -k * sq;
                mat[(2 * row, np + col)] = wr * v.re;
                mat[(2 * row + 1, np + col)] = wi * v.im;
                sq *= s;
            }
            let r = k * sq; // K s^n
            rhs[2 * row] = wr * r.re;
            rhs[2 * row + 1] = wi * r.im;
        }
        let x = least_squares(&mat, &rhs)?;
        let new_q: Vec<f64> = x.iter().skip(np).cloned().collect();
        let change = new_q
            .iter()
            .zip(&q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let size = new_q.iter().map(|v| v.abs()).fold(1.0, f64::max);
        q = new_q;
        if change < 1e-12 * size {
            break;
        }
    }
    Some(q)
}

/// Roots of the monic polynomial, made strictly stable: unstable poles reflected, poles on the
/// axis given a little damping, grouped into real modal blocks.
fn stable_blocks(q: &[f64]) -> Option<Vec<ModalBlock>> {
    let n = q.len();
    let mut comp = DMatrix::zeros(n, n);
    for k in 0..n - 1 {
        comp[(k, k + 1)] = 1.0;
    }
    for k in 0..n {
        comp[(n - 1, k)] = -q[k];
    }
    let roots = Schur::try_new(comp, 1e-14, 10_000)?.complex_eigenvalues();
    let mut blocks = Vec::new();
    for p in roots.iter() {
        if !(p.re.is_finite() && p.im.is_finite()) {
            return None;
        }
        let mag = p.norm().max(1e-6);
        let mut re = -p.re.abs();
        re = re.min(-1e-4 * mag);
        if p.im.abs() <= 1e-9 * mag {
            blocks.push(ModalBlock::Real { pole: re });
        } else if p.im > 0.0 {
            blocks.push(ModalBlock::Pair {
                sigma: re,
                omega_d: p.im,
            });
        }
    }
    blocks.sort_by(|a, b| {
        let key = |x: &ModalBlock| x.complex_rate().norm();
        key(a).total_cmp(&key(b))
    });
    Some(blocks)
}

/// Residues with the poles fixed: weighted least squares on the modal basis with K(0) = 0
/// imposed exactly (one coefficient eliminated).
fn fit_residues(data: &PairData, blocks: &[ModalBlock]) -> Option<Vec<f64>> {
    let nstates: usize = blocks.iter().map(|b| b.size()).sum();
    let m = data.wn.len();
    let mut basis = DMatrix::<f64>::zeros(2 * m, nstates);
    let mut rhs = DVector::zeros(2 * m);
    for (row, (&w, &k)) in data.wn.iter().zip(&data.kn).enumerate() {
        let s = Complex64::new(0.0, w);
        let (wr, wi) = (data.weight_re, data.weight_im / w);
        let mut col = 0;
        for block in blocks {
            let phi = block.basis(s);
            for p in phi.iter().take(block.size()) {
                basis[(2 * row, col)] = wr * p.re;
                basis[(2 * row + 1, col)] = wi * p.im;
                col += 1;
            }
        }
        rhs[2 * row] = wr * k.re;
        rhs[2 * row + 1] = wi * k.im;
    }
    // K(0) = sum_m c_m phi_m(0) = 0: eliminate the coefficient with the largest |phi_m(0)|.
    let zero = Complex64::new(0.0, 0.0);
    let phi0: Vec<f64> = blocks
        .iter()
        .flat_map(|b| b.basis(zero).into_iter().take(b.size()))
        .map(|z| z.re)
        .collect();
    let pivot = (0..nstates).max_by(|&a, &b| phi0[a].abs().total_cmp(&phi0[b].abs()))?;
    if nstates == 1 {
        return Some(vec![0.0]);
    }
    let keep: Vec<usize> = (0..nstates).filter(|&k| k != pivot).collect();
    let mut reduced = DMatrix::zeros(2 * m, keep.len());
    for (col, &k) in keep.iter().enumerate() {
        let factor = phi0[k] / phi0[pivot];
        let v = basis.column(k) - basis.column(pivot) * factor;
        reduced.set_column(col, &v);
    }
    let x = least_squares(&reduced, &rhs)?;
    let mut c = vec![0.0; nstates];
    let mut acc = 0.0;
    for (col, &k) in keep.iter().enumerate() {
        c[k] = x[col];
        acc += phi0[k] * x[col];
    }
    c[pivot] = -acc / phi0[pivot];
    Some(c)
}

/// Coefficient of determination of `fit` against `data` (1 when both are constant and equal).
fn r_squared(data: &[f64], fit: &[f64]) -> f64 {
    let mean = data.iter().sum::<f64>() / data.len() as f64;
    let ss_tot: f64 = data.iter().map(|d| (d - mean).powi(2)).sum();
    let ss_res: f64 = data.iter().zip(fit).map(|(d, f)| (d - f).powi(2)).sum();
    let scale = data.iter().map(|d| d * d).sum::<f64>().max(1e-300);
    if ss_tot <= 1e-24 * scale {
        return if ss_res <= 1e-12 * scale { 1.0 } else { 0.0 };
    }
    1.0 - ss_res / ss_tot
}

/// R^2 of the reconstructed A(w) = A_inf + Im K/w and B(w) = Re K against the band data.
pub(super) fn pair_r2(
    k: &KernelRealization,
    omega: &[f64],
    a: &[f64],
    b: &[f64],
    a_inf: f64,
) -> (f64, f64) {
    let resp: Vec<Complex64> = omega.iter().map(|&w| k.frequency_response(w)).collect();
    let a_fit: Vec<f64> = resp
        .iter()
        .zip(omega)
        .map(|(z, w)| a_inf + z.im / w)
        .collect();
    let b_fit: Vec<f64> = resp.iter().map(|z| z.re).collect();
    (r_squared(a, &a_fit), r_squared(b, &b_fit))
}

/// Physical realisation of normalised blocks and residues: p = p~ w_ref, c = c~ k_scale w_ref.
fn physical_realization(
    data: &PairData,
    blocks: &[ModalBlock],
    c: &[f64],
) -> Result<KernelRealization> {
    let phys: Vec<ModalBlock> = blocks
        .iter()
        .map(|b| match *b {
            ModalBlock::Real { pole } => ModalBlock::Real {
                pole: pole * data.w_ref,
            },
            ModalBlock::Pair { sigma, omega_d } => ModalBlock::Pair {
                sigma: sigma * data.w_ref,
                omega_d: omega_d * data.w_ref,
            },
        })
        .collect();
    let scale = data.k_scale * data.w_ref;
    KernelRealization::from_blocks(phys, c.iter().map(|v| v * scale).collect())
}

#[derive(Clone)]
pub(super) struct PairFit {
    pub(super) kernel: KernelRealization,
    pub(super) r2_a: f64,
    pub(super) r2_b: f64,
}

impl PairFit {
    fn worst_r2(&self) -> f64 {
        self.r2_a.min(self.r2_b)
    }
}

/// The order search of one pair: fits by order, computed on demand and kept.
pub(super) struct PairSearch {
    data: PairData,
    pub(super) omega: Vec<f64>,
    pub(super) a: Vec<f64>,
    pub(super) b: Vec<f64>,
    pub(super) a_inf: f64,
    min_order: usize,
    max_order: usize,
    sk_iterations: usize,
    /// fits[n - min_order]: None = not tried yet, Some(None) = no usable fit at that order.
    fits: Vec<Option<Option<PairFit>>>,
}

impl PairSearch {
    pub(super) fn new(
        omega: &[f64],
        a: &[f64],
        b: &[f64],
        a_inf: f64,
        w_ref: f64,
        options: &RadiationFitOptions,
    ) -> Option<Self> {
        let data = PairData::new(omega, a, b, a_inf, w_ref)?;
        // 2M real equations for 2n - 1 unknowns.
        let max_order = options
            .max_order
            .min(omega.len().saturating_sub(1))
            .max(options.min_order);
        Some(PairSearch {
            data,
            omega: omega.to_vec(),
            a: a.to_vec(),
            b: b.to_vec(),
            a_inf,
            min_order: options.min_order,
            max_order,
            sk_iterations: options.sk_iterations,
            fits: vec![None; max_order + 1 - options.min_order],
        })
    }

    /// The fit of order n (None if SK, the poles or the residues fail, or R^2 is not finite).
    fn fit_order(&mut self, n: usize) -> Result<Option<&PairFit>> {
        let slot = n - self.min_order;
        if self.fits[slot].is_none() {
            let fit = self.compute(n)?;
            self.fits[slot] = Some(fit);
        }
        Ok(self.fits[slot].as_ref().and_then(|f| f.as_ref()))
    }

    fn compute(&self, n: usize) -> Result<Option<PairFit>> {
        let Some(q) = sk_denominator(&self.data, n, self.sk_iterations) else {
            return Ok(None);
        };
        let Some(blocks) = stable_blocks(&q) else {
            return Ok(None);
        };
        let Some(c) = fit_residues(&self.data, &blocks) else {
            return Ok(None);
        };
        let kernel = physical_realization(&self.data, &blocks, &c)?;
        let (r2_a, r2_b) = pair_r2(&kernel, &self.omega, &self.a, &self.b, self.a_inf);
        if !(r2_a.is_finite() && r2_b.is_finite()) {
            return Ok(None);
        }
        Ok(Some(PairFit { kernel, r2_a, r2_b }))
    }

    /// The lowest order >= `from` whose fit reaches `target` in both R^2: (order, true). If
    /// none does, the best fit over all orders (highest worse-of-two R^2): (order, false).
    pub(super) fn select(&mut self, from: usize, target: f64) -> Result<Option<(usize, bool)>> {
        for n in from.max(self.min_order)..=self.max_order {
            if let Some(f) = self.fit_order(n)? {
                if f.r2_a >= target && f.r2_b >= target {
                    return Ok(Some((n, true)));
                }
            }
        }
        let mut best: Option<(usize, f64)> = None;
        for n in self.min_order..=self.max_order {
            if let Some(f) = self.fit_order(n)? {
                let r = f.worst_r2();
                if best.is_none_or(|(_, b)| r > b) {
                    best = Some((n, r));
                }
            }
        }
        Ok(best.map(|(n, _)| (n, false)))
    }

    pub(super) fn fit(&self, n: usize) -> Option<&PairFit> {
        self.fits
            .get(n.checked_sub(self.min_order)?)?
            .as_ref()?
            .as_ref()
    }
}
