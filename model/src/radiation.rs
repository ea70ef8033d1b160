//! Radiation memory in the time domain (Cummins): retardation functions, a fitted state-space
//! model and a direct-convolution reference (seakeeping notes, section 1).
//!
//! Cummins: (M + A_inf) xdd + mu(t) + C x = F, with the memory force
//! mu_i(t) = sum_j int_0^t K_ij(t - tau) xd_j(tau) dtau and
//! K_ij(t) = (2/pi) int_0^inf B_ij(w) cos(w t) dw,
//! A_ij(w) = A_inf,ij - (1/w) int_0^inf K_ij(t) sin(w t) dt (Ogilvie 1964).
//! In the frequency domain (e^{+i w t}) the memory is K_ij(jw) = B_ij(w) + jw (A_ij(w) - A_inf,ij).
//!
//! What this module builds:
//! - [`retardation_function`]: K(t) from tabulated B(w). B is taken piecewise linear in w,
//!   linear from B(0) = 0 to the first tabulated point, and beyond the last point w_N follows a
//!   documented [`HighFrequencyTail`]: zero (truncation: K(t) loses the (2/pi) int_{w_N}^inf B
//!   part, mostly at small t, and rings at w_N), or B_N (w_N/w)^p up to 1000 w_N (a rational
//!   K(s) of relative degree one has p = 2; BEM data usually decay faster). The cosine integral
//!   of the piecewise-linear curve is done exactly per segment (Filon), so there is no aliasing
//!   at large t.
//! - [`estimate_added_mass_infinite`]: A_inf by Ogilvie's relation averaged over the upper third
//!   of the frequency grid, for databases that carry no A_inf; [`added_mass_from_kernel`] is the
//!   reverse check A(w) from sampled K(t).
//! - [`fit_radiation`] / [`fit_database`]: a per-pair (SISO) frequency-domain identification
//!   after Perez & Fossen (MSS FDI "method 2"): K_ij(s) = s P(s)/Q(s), deg P = n - 2,
//!   deg Q = n, fitted to K(jw) on the band by linear least squares with Sanathanan-Koerner
//!   re-weighting 1/|Q_prev(jw)|^2 (Householder QR, column-scaled; K scaled by max|K|, w by the
//!   geometric mean of the band). Rows are weighted so that the real part measures the B error
//!   and the imaginary part divided by w measures the A error, each normalised by the spread of
//!   its data: the least-squares objective is then the sum of the two (1 - R^2) figures that the
//!   order selection tests. Poles: roots of Q (companion matrix), unstable ones reflected, then
//!   the residues are refitted with the poles fixed and K(0) = 0 imposed exactly. The order rises
//!   from `min_order` to `max_order` until R^2(A) and R^2(B) >= `r2_target` on the band; if no
//!   order reaches it, the best order (highest worse-of-two R^2) is kept and the pair is
//!   flagged ([`PairQuality::target_met`], [`FitQuality::targets_met`], the report).
//!   The R^2 that counts is the one AFTER the passivity enforcement: a pair whose target the
//!   enforcement breaks moves to its next order that reaches it and the enforcement is redone
//!   (the best round is kept). Both R^2, before and after, are reported per pair.
//!   Pairs below `coupling_threshold` sqrt(peak|K_ii| peak|K_jj|) get no states. Pairs whose data
//!   are symmetric (K_ji = K_ij to 1e-9) share one fit.
//! - Realisation in real modal form: a real pole p is a 1x1 block (a = p, b = 1, c = r); a
//!   complex pair sigma +- j w_d is the 2x2 block [[sigma, w_d], [-w_d, sigma]], b = (1, 0),
//!   c = (c1, c2), K(s) = (c1 (s - sigma) - c2 w_d) / ((s - sigma)^2 + w_d^2),
//!   K(t) = e^{sigma t} (c1 cos w_d t - c2 sin w_d t). D = 0; every pole has Re < 0, so A_ss is
//!   invertible.
//! - Passivity: the Hermitian part of the full fitted K(jw) matrix must be positive
//!   semi-definite on a dense grid (`passivity_points`, 0.01 w_min .. 100 w_max). If not, and
//!   `enforce_passivity`, the residues are perturbed with the poles fixed: linearised
//!   eigenvalue constraints at the violating local minima and K(0) = 0, minimising the change
//!   of the fitted response in the fit metric itself (the weighted A and B errors on the band,
//!   so R^2 moves as little as possible) plus the change of K(jw)/peak|K| on a log grid
//!   outside the band (null-space least squares). Minimising the relative residue change
//!   instead, as before, could wreck a fit whose residues nearly cancel: the strip-theory
//!   roll kernel went from R^2(B) 0.997 to 0.09. The outcome is reported either way.
//! - Time domain: [`RadiationStateSpace`] (ODE right-hand side for an outer RK4, force, and an
//!   exact first-order-hold update over any step) and [`ConvolutionRadiation`] (direct
//!   trapezoidal convolution with a fixed ring buffer, the reference).

use crate::error::{finite, positive, ModelError, Result};
use crate::hydrodynamics::HydroDatabase;
use nalgebra::{DMatrix, DVector, Schur, SymmetricEigen};
use num_complex::Complex64;
use std::f64::consts::PI;
use std::fmt::Write as _;

// ---------------------------------------------------------------------------------------------
// Options
// ---------------------------------------------------------------------------------------------

/// How B(w) is continued beyond the last tabulated frequency w_N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HighFrequencyTail {
    /// B = 0 beyond w_N (plain truncation).
    Zero,
    /// B = B(w_N) (w_N / w)^exponent for w_N < w < 1000 w_N; `exponent` > 1.
    PowerLaw { exponent: f64 },
}

impl Default for HighFrequencyTail {
    fn default() -> Self {
        HighFrequencyTail::PowerLaw { exponent: 4.0 }
    }
}

/// Options of [`fit_radiation`].
#[derive(Debug, Clone, PartialEq)]
pub struct RadiationFitOptions {
    /// Highest order n of Q(s) tried per pair (2..=16).
    pub max_order: usize,
    /// Lowest order tried (>= 2).
    pub min_order: usize,
    /// Required R^2 of both the reconstructed A(w) and B(w) on the fitted band.
    pub r2_target: f64,
    /// Lower end of the fitted band (rad/s); None = first grid frequency.
    pub omega_min: Option<f64>,
    /// Upper end of the fitted band (rad/s); None = last grid frequency.
    pub omega_max: Option<f64>,
    /// Sanathanan-Koerner iterations per order.
    pub sk_iterations: usize,
    /// Pairs with peak |K_ij| below this fraction of sqrt(peak|K_ii| peak|K_jj|) get no states.
    pub coupling_threshold: f64,
    /// Perturb residues if the fitted matrix is not passive on the check grid.
    pub enforce_passivity: bool,
    /// Number of log-spaced frequencies of the passivity check (0.01 w_min .. 100 w_max).
    pub passivity_points: usize,
}

impl Default for RadiationFitOptions {
    fn default() -> Self {
        RadiationFitOptions {
            max_order: 12,
            min_order: 2,
            r2_target: 0.999,
            omega_min: None,
            omega_max: None,
            sk_iterations: 15,
            coupling_threshold: 1e-3,
            enforce_passivity: true,
            passivity_points: 2000,
        }
    }
}

impl RadiationFitOptions {
    fn validate(&self) -> Result<()> {
        if !(2..=16).contains(&self.max_order) {
            return Err(crate::error::invalid(
                "RadiationFitOptions.max_order",
                self.max_order as f64,
                "must be in [2, 16]",
            ));
        }
        if self.min_order < 2 || self.min_order > self.max_order {
            return Err(crate::error::invalid(
                "RadiationFitOptions.min_order",
                self.min_order as f64,
                "must be in [2, max_order]",
            ));
        }
        crate::error::in_range("RadiationFitOptions.r2_target", self.r2_target, 0.0, 1.0)?;
        if let Some(w) = self.omega_min {
            positive("RadiationFitOptions.omega_min", w)?;
        }
        if let Some(w) = self.omega_max {
            positive("RadiationFitOptions.omega_max", w)?;
        }
        if self.sk_iterations == 0 || self.sk_iterations > 200 {
            return Err(crate::error::invalid(
                "RadiationFitOptions.sk_iterations",
                self.sk_iterations as f64,
                "must be in [1, 200]",
            ));
        }
        crate::error::in_range(
            "RadiationFitOptions.coupling_threshold",
            self.coupling_threshold,
            0.0,
            1.0,
        )?;
        if self.passivity_points < 10 {
            return Err(crate::error::invalid(
                "RadiationFitOptions.passivity_points",
                self.passivity_points as f64,
                "must be >= 10",
            ));
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Input checks
// ---------------------------------------------------------------------------------------------

fn bad_input(name: &str, reason: impl Into<String>) -> ModelError {
    ModelError::InvalidInput {
        name: name.to_string(),
        reason: reason.into(),
    }
}

/// The frequency grid must have >= 2 finite, positive, strictly ascending values.
fn check_omega(omega: &[f64]) -> Result<()> {
    if omega.len() < 2 {
        return Err(bad_input("omega", "needs at least two frequencies"));
    }
    for (k, &w) in omega.iter().enumerate() {
        positive(&format!("omega[{k}]"), w)?;
    }
    if omega.windows(2).any(|w| !(w[1] > w[0])) {
        return Err(bad_input("omega", "frequencies must be strictly ascending"));
    }
    Ok(())
}

fn check_values(name: &str, values: &[f64], len: usize) -> Result<()> {
    if values.len() != len {
        return Err(bad_input(
            name,
            format!("has {} values, the frequency grid {}", values.len(), len),
        ));
    }
    for (k, &v) in values.iter().enumerate() {
        finite(&format!("{name}[{k}]"), v)?;
    }
    Ok(())
}

fn check_matrix(name: &str, m: &DMatrix<f64>, n: usize) -> Result<()> {
    if m.nrows() != n || m.ncols() != n {
        return Err(bad_input(
            name,
            format!("is {}x{}, expected {n}x{n}", m.nrows(), m.ncols()),
        ));
    }
    if let Some(v) = m.iter().find(|v| !v.is_finite()) {
        return Err(crate::error::invalid(name, *v, "must be finite"));
    }
    Ok(())
}

fn check_tables(
    omega: &[f64],
    added_mass: &[DMatrix<f64>],
    damping: &[DMatrix<f64>],
) -> Result<usize> {
    check_omega(omega)?;
    if added_mass.len() != omega.len() || damping.len() != omega.len() {
        return Err(bad_input(
            "added_mass / damping",
            format!(
                "{} / {} matrices for {} frequencies",
                added_mass.len(),
                damping.len(),
                omega.len()
            ),
        ));
    }
    let n = added_mass[0].nrows();
    if n == 0 {
        return Err(bad_input("added_mass", "matrices are empty"));
    }
    for (k, (a, b)) in added_mass.iter().zip(damping).enumerate() {
        check_matrix(&format!("added_mass[{k}]"), a, n)?;
        check_matrix(&format!("damping[{k}]"), b, n)?;
    }
    Ok(n)
}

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

    fn times(&self) -> Result<Vec<f64>> {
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

// ---------------------------------------------------------------------------------------------
// Real modal realisation
// ---------------------------------------------------------------------------------------------

/// One modal block of a [`KernelRealization`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModalBlock {
    /// 1x1 block a = pole (< 0), b = 1.
    Real { pole: f64 },
    /// 2x2 block [[sigma, omega_d], [-omega_d, sigma]], b = (1, 0), sigma < 0 < omega_d.
    Pair { sigma: f64, omega_d: f64 },
}

impl ModalBlock {
    fn size(&self) -> usize {
        match self {
            ModalBlock::Real { .. } => 1,
            ModalBlock::Pair { .. } => 2,
        }
    }

    /// Basis responses phi_m(s) so that K(s) = sum_m c_m phi_m(s).
    fn basis(&self, s: Complex64) -> [Complex64; 2] {
        match *self {
            ModalBlock::Real { pole } => [1.0 / (s - pole), Complex64::new(0.0, 0.0)],
            ModalBlock::Pair { sigma, omega_d } => {
                let sm = s - sigma;
                let d = sm * sm + omega_d * omega_d;
                [sm / d, Complex64::new(-omega_d, 0.0) / d]
            }
        }
    }

    /// Continuous-time eigenvalue as a complex number acting on z = x + j y (pairs: sigma - j w_d).
    fn complex_rate(&self) -> Complex64 {
        match *self {
            ModalBlock::Real { pole } => Complex64::new(pole, 0.0),
            ModalBlock::Pair { sigma, omega_d } => Complex64::new(sigma, -omega_d),
        }
    }
}

/// One fitted kernel K_ij(s) = c^T (sI - A)^{-1} b in real block-diagonal modal form (D = 0).
#[derive(Debug, Clone, PartialEq)]
pub struct KernelRealization {
    /// State matrix (block diagonal, Hurwitz).
    pub a: DMatrix<f64>,
    /// Input vector (1 on the first state of each block).
    pub b: DVector<f64>,
    /// Output vector (residues).
    pub c: DVector<f64>,
    /// The blocks along the diagonal of `a`, in order.
    pub blocks: Vec<ModalBlock>,
}

impl KernelRealization {
    /// Assemble from blocks and output coefficients (two per pair, one per real pole).
    pub fn from_blocks(blocks: Vec<ModalBlock>, c: Vec<f64>) -> Result<Self> {
        let n: usize = blocks.iter().map(|b| b.size()).sum();
        if c.len() != n {
            return Err(bad_input(
                "c",
                format!("has {} entries for {} states", c.len(), n),
            ));
        }
        for (k, v) in c.iter().enumerate() {
            finite(&format!("c[{k}]"), *v)?;
        }
        let mut a = DMatrix::zeros(n, n);
        let mut b = DVector::zeros(n);
        let mut k = 0;
        for block in &blocks {
            match *block {
                ModalBlock::Real { pole } => {
                    finite("pole", pole)?;
                    if !(pole < 0.0) {
                        return Err(crate::error::invalid("pole", pole, "must be < 0"));
                    }
                    a[(k, k)] = pole;
                }
                ModalBlock::Pair { sigma, omega_d } => {
                    finite("sigma", sigma)?;
                    if !(sigma < 0.0) {
                        return Err(crate::error::invalid("sigma", sigma, "must be < 0"));
                    }
                    positive("omega_d", omega_d)?;
                    a[(k, k)] = sigma;
                    a[(k + 1, k + 1)] = sigma;
                    a[(k, k + 1)] = omega_d;
                    a[(k + 1, k)] = -omega_d;
                }
            }
            b[k] = 1.0;
            k += block.size();
        }
        Ok(KernelRealization {
            a,
            b,
            c: DVector::from_vec(c),
            blocks,
        })
    }

    /// Number of states.
    pub fn order(&self) -> usize {
        self.c.len()
    }

    /// K(j omega) = c^T (j omega I - A)^{-1} b.
    pub fn frequency_response(&self, omega: f64) -> Complex64 {
        self.transfer(Complex64::new(0.0, omega))
    }

    /// K(s) at any complex s (not a pole).
    pub fn transfer(&self, s: Complex64) -> Complex64 {
        let mut sum = Complex64::new(0.0, 0.0);
        let mut k = 0;
        for block in &self.blocks {
            let phi = block.basis(s);
            sum += phi[0] * self.c[k];
            if block.size() == 2 {
                sum += phi[1] * self.c[k + 1];
            }
            k += block.size();
        }
        sum
    }

    /// K(t) = c^T e^{A t} b for t >= 0 (0 for t < 0).
    pub fn impulse_response(&self, t: f64) -> f64 {
        if t < 0.0 {
            return 0.0;
        }
        let mut sum = 0.0;
        let mut k = 0;
        for block in &self.blocks {
            match *block {
                ModalBlock::Real { pole } => sum += self.c[k] * (pole * t).exp(),
                ModalBlock::Pair { sigma, omega_d } => {
                    let (s, c) = (omega_d * t).sin_cos();
                    sum += (sigma * t).exp() * (self.c[k] * c - self.c[k + 1] * s);
                }
            }
            k += block.size();
        }
        sum
    }

    /// c^T A^{-1} (row vector as a column), exact per block. Displacement-driven uses of the
    /// same states: since (sI - A)^{-1}/s = A^{-1}[(sI - A)^{-1} - I/s] and K(0) = -c^T A^{-1} b
    /// = 0 for a fitted kernel, G(s) = K(s)/s = (c^T A^{-1}) (sI - A)^{-1} b: the states driven
    /// by x instead of xd, read out with this vector, give G * x.
    pub fn c_times_a_inverse(&self) -> DVector<f64> {
        let mut out = DVector::zeros(self.order());
        let mut k = 0;
        for block in &self.blocks {
            match *block {
                ModalBlock::Real { pole } => out[k] = self.c[k] / pole,
                ModalBlock::Pair { sigma, omega_d } => {
                    // A^{-1} = [[sigma, -w], [w, sigma]] / (sigma^2 + w^2); row c^T A^{-1}.
                    let d = sigma * sigma + omega_d * omega_d;
                    let (c1, c2) = (self.c[k], self.c[k + 1]);
                    out[k] = (c1 * sigma + c2 * omega_d) / d;
                    out[k + 1] = (-c1 * omega_d + c2 * sigma) / d;
                }
            }
            k += block.size();
        }
        out
    }

    /// Poles (one per real block, both of each pair).
    pub fn poles(&self) -> Vec<Complex64> {
        let mut p = Vec::new();
        for block in &self.blocks {
            match *block {
                ModalBlock::Real { pole } => p.push(Complex64::new(pole, 0.0)),
                ModalBlock::Pair { sigma, omega_d } => {
                    p.push(Complex64::new(sigma, omega_d));
                    p.push(Complex64::new(sigma, -omega_d));
                }
            }
        }
        p
    }
}

// ---------------------------------------------------------------------------------------------
// Least squares helpers
// ---------------------------------------------------------------------------------------------

/// Least squares min |M x - r| with unit-norm column scaling, Householder QR, and an SVD
/// fallback when R is numerically rank deficient.
fn least_squares(m: &DMatrix<f64>, r: &DVector<f64>) -> Option<DVector<f64>> {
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

fn spread(v: &[f64]) -> f64 {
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
fn pair_r2(k: &KernelRealization, omega: &[f64], a: &[f64], b: &[f64], a_inf: f64) -> (f64, f64) {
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
struct PairFit {
    kernel: KernelRealization,
    r2_a: f64,
    r2_b: f64,
}

impl PairFit {
    fn worst_r2(&self) -> f64 {
        self.r2_a.min(self.r2_b)
    }
}

/// The order search of one pair: fits by order, computed on demand and kept.
struct PairSearch {
    data: PairData,
    omega: Vec<f64>,
    a: Vec<f64>,
    b: Vec<f64>,
    a_inf: f64,
    min_order: usize,
    max_order: usize,
    sk_iterations: usize,
    /// fits[n - min_order]: None = not tried yet, Some(None) = no usable fit at that order.
    fits: Vec<Option<Option<PairFit>>>,
}

impl PairSearch {
    fn new(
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
    fn select(&mut self, from: usize, target: f64) -> Result<Option<(usize, bool)>> {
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

    fn fit(&self, n: usize) -> Option<&PairFit> {
        self.fits
            .get(n.checked_sub(self.min_order)?)?
            .as_ref()?
            .as_ref()
    }
}

// ---------------------------------------------------------------------------------------------
// The fitted model
// ---------------------------------------------------------------------------------------------

/// Fit figures of one (i, j) pair (indices into the model's `dofs`).
#[derive(Debug, Clone, PartialEq)]
pub struct PairQuality {
    pub i: usize,
    pub j: usize,
    /// Number of states (0: negligible pair, no kernel).
    pub order: usize,
    /// R^2 of the reconstructed A_ij(w) on the band (1 for negligible pairs).
    pub r2_added_mass: f64,
    /// R^2 of the reconstructed B_ij(w) on the band.
    pub r2_damping: f64,
    /// R^2 of A_ij(w) of the selected order before the passivity enforcement.
    pub r2_added_mass_before_enforcement: f64,
    /// R^2 of B_ij(w) of the selected order before the passivity enforcement.
    pub r2_damping_before_enforcement: f64,
    /// Both final R^2 (after enforcement) reach the target. When no order up to `max_order`
    /// does, the pair keeps its best order and this is false.
    pub target_met: bool,
    /// Peak |K_ij(jw)| on the band relative to sqrt(peak|K_ii| peak|K_jj|).
    pub relative_magnitude: f64,
    /// The fit is shared with (j, i) (symmetric data).
    pub shared_with_transpose: bool,
}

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

/// Everything about the quality of a [`RadiationModel`].
#[derive(Debug, Clone, PartialEq)]
pub struct FitQuality {
    pub pairs: Vec<PairQuality>,
    /// The R^2 target of the fit.
    pub r2_target: f64,
    /// Every fitted pair met the target (see [`PairQuality::target_met`]).
    pub targets_met: bool,
    pub passivity: PassivityReport,
    /// Fitted band (rad/s).
    pub band: (f64, f64),
}

/// The fitted radiation model of the `dofs` (indices of the source 6x6 matrices, or 0..n).
#[derive(Debug, Clone, PartialEq)]
pub struct RadiationModel {
    pub dofs: Vec<usize>,
    pub added_mass_infinite: DMatrix<f64>,
    /// kernels[i][j] fits K_ij; None for negligible pairs.
    pub kernels: Vec<Vec<Option<KernelRealization>>>,
    pub quality: FitQuality,
}

/// Threshold of [`PassivityReport::passive`].
const PASSIVITY_TOLERANCE: f64 = 1e-9;

fn log_grid(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let (a, b) = (lo.ln(), hi.ln());
    (0..count)
        .map(|k| (a + (b - a) * k as f64 / (count - 1) as f64).exp())
        .collect()
}

impl RadiationModel {
    /// Number of degrees of freedom.
    pub fn size(&self) -> usize {
        self.dofs.len()
    }

    /// Full fitted K(j omega), n x n.
    pub fn frequency_response(&self, omega: f64) -> DMatrix<Complex64> {
        let n = self.size();
        DMatrix::from_fn(n, n, |i, j| {
            self.kernels[i][j]
                .as_ref()
                .map_or(Complex64::new(0.0, 0.0), |k| k.frequency_response(omega))
        })
    }

    /// Reconstructed A(w) = A_inf + Im K(jw)/w.
    pub fn added_mass(&self, omega: f64) -> DMatrix<f64> {
        &self.added_mass_infinite + self.frequency_response(omega).map(|z| z.im / omega)
    }

    /// Reconstructed B(w) = Re K(jw).
    pub fn damping(&self, omega: f64) -> DMatrix<f64> {
        self.frequency_response(omega).map(|z| z.re)
    }

    /// K_ij(t) of the fitted model, n x n.
    pub fn impulse_response(&self, t: f64) -> DMatrix<f64> {
        let n = self.size();
        DMatrix::from_fn(n, n, |i, j| {
            self.kernels[i][j]
                .as_ref()
                .map_or(0.0, |k| k.impulse_response(t))
        })
    }

    /// Total number of states.
    pub fn n_states(&self) -> usize {
        self.kernels
            .iter()
            .flatten()
            .flatten()
            .map(|k| k.order())
            .sum()
    }

    /// The state-space evaluator of this model.
    pub fn state_space(&self) -> RadiationStateSpace {
        RadiationStateSpace::new(self)
    }

    /// Human-readable fit summary.
    pub fn report(&self) -> String {
        let q = &self.quality;
        let mut s = String::new();
        let _ = writeln!(
            s,
            "Radiation fit on {:.4}..{:.4} rad/s, dofs {:?}, {} states",
            q.band.0,
            q.band.1,
            self.dofs,
            self.n_states()
        );
        let _ = writeln!(
            s,
            " pair    order   R2(A)     R2(B)     before enforcement    |K|rel"
        );
        for p in &q.pairs {
            let _ = writeln!(
                s,
                " ({},{})   {:>3}   {:.6}  {:.6}  ({:.6}  {:.6})  {:.2e}{}{}",
                self.dofs[p.i],
                self.dofs[p.j],
                p.order,
                p.r2_added_mass,
                p.r2_damping,
                p.r2_added_mass_before_enforcement,
                p.r2_damping_before_enforcement,
                p.relative_magnitude,
                if p.order == 0 {
                    "  negligible"
                } else if p.shared_with_transpose {
                    "  (= transpose)"
                } else {
                    ""
                },
                if p.target_met { "" } else { "  TARGET NOT MET" }
            );
        }
        let _ = writeln!(
            s,
            "R^2 target {}: {}",
            q.r2_target,
            if q.targets_met {
                "met by every pair".to_string()
            } else {
                format!(
                    "NOT met by {} pair(s), best order kept",
                    q.pairs.iter().filter(|p| !p.target_met).count()
                )
            }
        );
        let pr = &q.passivity;
        let _ = writeln!(
            s,
            "Passivity on {} points {:.2e}..{:.2e} rad/s: worst eig/norm = {:.3e} at {:.4} rad/s \
             (before enforcement {:.3e}, {} iterations): {}",
            pr.grid.2,
            pr.grid.0,
            pr.grid.1,
            pr.worst_relative_eigenvalue,
            pr.at_omega,
            pr.worst_before_enforcement,
            pr.enforcement_iterations,
            if pr.passive { "passive" } else { "NOT passive" }
        );
        s
    }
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

struct PassivityScan {
    /// (omega, lambda_min, eigenvector) per grid point.
    points: Vec<(f64, f64, DVector<Complex64>)>,
    norm: f64,
}

fn passivity_scan(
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
    fn worst(&self) -> (f64, f64) {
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
struct FitMetric {
    omega: Vec<f64>,
    weight_b: f64,
    weight_a: f64,
    k_scale: f64,
}

impl FitMetric {
    fn new(omega: &[f64], a: &[f64], b: &[f64], a_inf: f64) -> Self {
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
struct KernelSet {
    unique: Vec<KernelRealization>,
    metrics: Vec<FitMetric>,
    map: Vec<Vec<Option<usize>>>,
}

impl KernelSet {
    fn expand(&self) -> Vec<Vec<Option<KernelRealization>>> {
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
fn enforce_passivity(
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

/// Fitted band from the options, clipped to the grid; indices of the grid points inside.
fn fitted_band(omega: &[f64], options: &RadiationFitOptions) -> Result<(f64, f64, Vec<usize>)> {
    let lo = options.omega_min.unwrap_or(omega[0]);
    let hi = options.omega_max.unwrap_or(omega[omega.len() - 1]);
    if !(hi > lo) {
        return Err(crate::error::invalid(
            "RadiationFitOptions.omega_max",
            hi,
            "must exceed omega_min",
        ));
    }
    let idx: Vec<usize> = (0..omega.len())
        .filter(|&k| omega[k] >= lo && omega[k] <= hi)
        .collect();
    if idx.len() < 4 {
        return Err(bad_input(
            "RadiationFitOptions.omega_min/omega_max",
            format!(
                "band {lo}..{hi} rad/s holds {} grid points, needs >= 4",
                idx.len()
            ),
        ));
    }
    Ok((omega[idx[0]], omega[idx[idx.len() - 1]], idx))
}

/// One round of the order search: the selected orders, the kernels after the passivity
/// enforcement, the worst relative eigenvalue before and after it, and the final R^2.
struct EnforcedRound {
    set: KernelSet,
    chosen: Vec<usize>,
    before: (f64, f64),
    after: (f64, f64),
    iterations: usize,
    after_r2: Vec<(f64, f64)>,
}

impl EnforcedRound {
    /// Ranking of rounds: passive first, then the number of pairs meeting the target, then
    /// the worst R^2.
    fn score(&self, target: f64) -> (bool, usize, f64) {
        let met = self
            .after_r2
            .iter()
            .filter(|(a, b)| *a >= target && *b >= target)
            .count();
        let worst = self
            .after_r2
            .iter()
            .map(|(a, b)| a.min(*b))
            .fold(f64::INFINITY, f64::min);
        (self.after.0 >= -PASSIVITY_TOLERANCE, met, worst)
    }
}

/// Fit the radiation model of n dofs from tabulated A(w), B(w) (n x n each) and A_inf.
/// `dofs` of the result are 0..n.
pub fn fit_radiation(
    omega: &[f64],
    added_mass: &[DMatrix<f64>],
    damping: &[DMatrix<f64>],
    added_mass_infinite: &DMatrix<f64>,
    options: &RadiationFitOptions,
) -> Result<RadiationModel> {
    let n = check_tables(omega, added_mass, damping)?;
    check_matrix("added_mass_infinite", added_mass_infinite, n)?;
    options.validate()?;
    let (lo, hi, idx) = fitted_band(omega, options)?;
    let w_band: Vec<f64> = idx.iter().map(|&k| omega[k]).collect();
    let w_ref = (lo * hi).sqrt();
    let column = |tab: &[DMatrix<f64>], i: usize, j: usize| -> Vec<f64> {
        idx.iter().map(|&k| tab[k][(i, j)]).collect()
    };
    let peak = |i: usize, j: usize| -> f64 {
        let (a, b) = (column(added_mass, i, j), column(damping, i, j));
        w_band
            .iter()
            .zip(a.iter().zip(&b))
            .map(|(w, (a, b))| Complex64::new(*b, w * (a - added_mass_infinite[(i, j)])).norm())
            .fold(0.0, f64::max)
    };
    let diag_peaks: Vec<f64> = (0..n).map(|i| peak(i, i)).collect();
    let max_diag = diag_peaks.iter().cloned().fold(0.0, f64::max);

    // Classify the pairs: negligible, shared with the transpose, or fitted (unique index u).
    let mut map: Vec<Vec<Option<usize>>> = vec![vec![None; n]; n];
    let mut searches: Vec<PairSearch> = Vec::new();
    let mut metrics: Vec<FitMetric> = Vec::new();
    let mut pairs = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let reference = if i == j {
                max_diag
            } else {
                let r = (diag_peaks[i] * diag_peaks[j]).sqrt();
                if r > 0.0 {
                    r
                } else {
                    max_diag
                }
            };
            // Diagonal terms are never negligible unless empty (their own reference is 1).
            let rel = if i == j {
                if diag_peaks[i] > 0.0 {
                    1.0
                } else {
                    0.0
                }
            } else if reference > 0.0 {
                peak(i, j) / reference
            } else {
                0.0
            };
            let mut quality = PairQuality {
                i,
                j,
                order: 0,
                r2_added_mass: 1.0,
                r2_damping: 1.0,
                r2_added_mass_before_enforcement: 1.0,
                r2_damping_before_enforcement: 1.0,
                target_met: true,
                relative_magnitude: rel,
                shared_with_transpose: false,
            };
            let negligible = !(rel > 0.0) || (i != j && rel < options.coupling_threshold);
            if !negligible {
                if j < i
                    && map[j][i].is_some()
                    && symmetric_pair(added_mass, damping, added_mass_infinite, i, j)
                {
                    map[i][j] = map[j][i];
                    quality.shared_with_transpose = true;
                } else {
                    let (a, b) = (column(added_mass, i, j), column(damping, i, j));
                    let a_inf = added_mass_infinite[(i, j)];
                    if let Some(search) = PairSearch::new(&w_band, &a, &b, a_inf, w_ref, options) {
                        map[i][j] = Some(searches.len());
                        searches.push(search);
                        metrics.push(FitMetric::new(&w_band, &a, &b, a_inf));
                    }
                }
            }
            pairs.push(quality);
        }
    }

    // Order search per pair, then passivity of the whole matrix. A pair whose R^2 the
    // enforcement pushes below the target moves to its next order that reaches the target,
    // and the enforcement is redone from the unperturbed fits.
    let mut chosen = Vec::with_capacity(searches.len());
    for search in searches.iter_mut() {
        let (order, _) = search
            .select(options.min_order, options.r2_target)?
            .ok_or_else(|| ModelError::Numerical {
                what: "radiation fit".into(),
                reason: "no order gave a finite fit".into(),
            })?;
        chosen.push(order);
    }
    let grid = log_grid(0.01 * lo, 100.0 * hi, options.passivity_points);
    let target = options.r2_target;
    let mut best: Option<EnforcedRound> = None;
    for _round in 0..=options.max_order {
        let unique: Vec<KernelRealization> = searches
            .iter()
            .zip(&chosen)
            .map(|(s, &o)| s.fit(o).map(|f| f.kernel.clone()))
            .collect::<Option<_>>()
            .ok_or_else(|| ModelError::Numerical {
                what: "radiation fit".into(),
                reason: "a selected order has no fit".into(),
            })?;
        let mut set = KernelSet {
            unique,
            metrics: metrics.clone(),
            map: map.clone(),
        };
        let before = passivity_scan(&set.expand(), &grid)?.worst();
        let mut iterations = 0;
        if before.0 < -PASSIVITY_TOLERANCE && options.enforce_passivity {
            iterations = enforce_passivity(&mut set, &grid, (lo, hi), 30)?;
        }
        let after_r2: Vec<(f64, f64)> = searches
            .iter()
            .zip(&set.unique)
            .map(|(s, k)| pair_r2(k, &s.omega, &s.a, &s.b, s.a_inf))
            .collect();
        let after = passivity_scan(&set.expand(), &grid)?.worst();
        let this = EnforcedRound {
            set,
            chosen: chosen.clone(),
            before,
            after,
            iterations,
            after_r2,
        };
        // Pairs whose target the enforcement broke move to their next order reaching it.
        let mut changed = false;
        if iterations > 0 {
            for (u, search) in searches.iter_mut().enumerate() {
                let pre_met = search
                    .fit(chosen[u])
                    .is_some_and(|f| f.r2_a >= target && f.r2_b >= target);
                let (ra, rb) = this.after_r2[u];
                if pre_met && !(ra >= target && rb >= target) {
                    if let Some((order, true)) = search.select(chosen[u] + 1, target)? {
                        chosen[u] = order;
                        changed = true;
                    }
                }
            }
        }
        if best
            .as_ref()
            .is_none_or(|b| this.score(target) > b.score(target))
        {
            best = Some(this);
        }
        if !changed {
            break;
        }
    }
    let EnforcedRound {
        set,
        chosen,
        before,
        after,
        iterations,
        after_r2,
    } = best.ok_or_else(|| ModelError::Numerical {
        what: "radiation fit".into(),
        reason: "no order search round".into(),
    })?;

    // Quality figures per pair (shared pairs copy their transpose).
    for p in pairs.iter_mut() {
        let Some(u) = map[p.i][p.j] else { continue };
        let fit = searches[u].fit(chosen[u]);
        p.order = set.unique[u].order();
        p.r2_added_mass_before_enforcement = fit.map_or(f64::NAN, |f| f.r2_a);
        p.r2_damping_before_enforcement = fit.map_or(f64::NAN, |f| f.r2_b);
        p.r2_added_mass = after_r2[u].0;
        p.r2_damping = after_r2[u].1;
        p.target_met = p.r2_added_mass >= target && p.r2_damping >= target;
    }
    let kernels = set.expand();
    let passive = after.0 >= -PASSIVITY_TOLERANCE;
    Ok(RadiationModel {
        dofs: (0..n).collect(),
        added_mass_infinite: added_mass_infinite.clone(),
        kernels,
        quality: FitQuality {
            targets_met: pairs.iter().all(|p| p.target_met),
            r2_target: target,
            pairs,
            passivity: PassivityReport {
                worst_relative_eigenvalue: after.0,
                at_omega: after.1,
                worst_before_enforcement: before.0,
                enforcement_iterations: iterations,
                passive,
                grid: (grid[0], grid[grid.len() - 1], grid.len()),
            },
            band: (lo, hi),
        },
    })
}

/// K_ji data equal to K_ij data within 1e-9 of their size.
fn symmetric_pair(
    added_mass: &[DMatrix<f64>],
    damping: &[DMatrix<f64>],
    a_inf: &DMatrix<f64>,
    i: usize,
    j: usize,
) -> bool {
    let close = |x: f64, y: f64, s: f64| (x - y).abs() <= 1e-9 * s;
    let sa = added_mass
        .iter()
        .map(|m| m[(i, j)].abs().max(m[(j, i)].abs()))
        .fold(0.0, f64::max)
        .max(a_inf[(i, j)].abs())
        .max(1e-300);
    let sb = damping
        .iter()
        .map(|m| m[(i, j)].abs().max(m[(j, i)].abs()))
        .fold(0.0, f64::max)
        .max(1e-300);
    close(a_inf[(i, j)], a_inf[(j, i)], sa)
        && added_mass.iter().all(|m| close(m[(i, j)], m[(j, i)], sa))
        && damping.iter().all(|m| close(m[(i, j)], m[(j, i)], sb))
}

/// Fit the `dofs` (indices 0..6 of the 6x6 database, e.g. `SHIP_DOFS`) of a database. If the
/// database's A_inf block of those dofs is all zero, A_inf is estimated by Ogilvie's relation
/// ([`estimate_added_mass_infinite`], default tail).
pub fn fit_database(
    db: &HydroDatabase,
    dofs: &[usize],
    options: &RadiationFitOptions,
) -> Result<RadiationModel> {
    if dofs.is_empty() {
        return Err(bad_input("dofs", "is empty"));
    }
    for (k, &d) in dofs.iter().enumerate() {
        if d >= 6 {
            return Err(crate::error::invalid(
                &format!("dofs[{k}]"),
                d as f64,
                "must be a dof index < 6",
            ));
        }
        if dofs[..k].contains(&d) {
            return Err(bad_input("dofs", format!("dof {d} is repeated")));
        }
    }
    let n = dofs.len();
    let sub = |m: &nalgebra::Matrix6<f64>| DMatrix::from_fn(n, n, |i, j| m[(dofs[i], dofs[j])]);
    let a: Vec<DMatrix<f64>> = db.added_mass.iter().map(sub).collect();
    let b: Vec<DMatrix<f64>> = db.damping.iter().map(sub).collect();
    let mut a_inf = sub(&db.added_mass_infinite);
    if a_inf.iter().all(|v| *v == 0.0) {
        a_inf = estimate_added_mass_infinite(&db.omega, &a, &b, HighFrequencyTail::default())?;
    }
    let mut model = fit_radiation(&db.omega, &a, &b, &a_inf, options)?;
    model.dofs = dofs.to_vec();
    Ok(model)
}

// ---------------------------------------------------------------------------------------------
// Time domain: state space
// ---------------------------------------------------------------------------------------------

#[derive(Debug, Clone, PartialEq)]
struct StateBlock {
    /// Force row i, velocity column j.
    i: usize,
    j: usize,
    offset: usize,
    block: ModalBlock,
    c: [f64; 2],
}

/// All radiation states of a [`RadiationModel`]: mu_i = sum_j c_ij^T z_ij,
/// z_ij' = A_ij z_ij + b_ij xd_j.
#[derive(Debug, Clone, PartialEq)]
pub struct RadiationStateSpace {
    n_dofs: usize,
    n_states: usize,
    blocks: Vec<StateBlock>,
    /// Current states for stand-alone use ([`Self::advance`]); the ship may keep its own.
    pub states: Vec<f64>,
}

/// phi1(x) = (e^x - 1)/x and phi2(x) = (e^x - 1 - x)/x^2, series for small |x|.
fn phi_functions(x: Complex64) -> (Complex64, Complex64) {
    if x.norm() < 0.5 {
        // phi1 = sum x^k/(k+1)!, phi2 = sum x^k/(k+2)!; 25 terms reach 1e-17 for |x| < 0.5.
        let (mut p1, mut p2) = (Complex64::new(0.0, 0.0), Complex64::new(0.0, 0.0));
        let mut xk = Complex64::new(1.0, 0.0);
        let (mut f1, mut f2) = (1.0, 2.0);
        for k in 0..25 {
            p1 += xk / f1;
            p2 += xk / f2;
            xk *= x;
            f1 *= (k + 2) as f64;
            f2 *= (k + 3) as f64;
        }
        (p1, p2)
    } else {
        let e = x.exp();
        ((e - 1.0) / x, (e - 1.0 - x) / (x * x))
    }
}

impl RadiationStateSpace {
    pub fn new(model: &RadiationModel) -> Self {
        let n = model.size();
        let mut blocks = Vec::new();
        let mut offset = 0;
        for i in 0..n {
            for j in 0..n {
                let Some(k) = &model.kernels[i][j] else {
                    continue;
                };
                let mut local = 0;
                for block in &k.blocks {
                    let size = block.size();
                    let c = if size == 2 {
                        [k.c[local], k.c[local + 1]]
                    } else {
                        [k.c[local], 0.0]
                    };
                    blocks.push(StateBlock {
                        i,
                        j,
                        offset,
                        block: *block,
                        c,
                    });
                    offset += size;
                    local += size;
                }
            }
        }
        RadiationStateSpace {
            n_dofs: n,
            n_states: offset,
            blocks,
            states: vec![0.0; offset],
        }
    }

    pub fn n_states(&self) -> usize {
        self.n_states
    }

    pub fn n_dofs(&self) -> usize {
        self.n_dofs
    }

    fn check(&self, states: &[f64], input: &[f64], input_name: &str) -> Result<()> {
        if states.len() != self.n_states {
            return Err(bad_input(
                "radiation states",
                format!("has {} entries, expected {}", states.len(), self.n_states),
            ));
        }
        if input.len() != self.n_dofs {
            return Err(bad_input(
                input_name,
                format!("has {} entries, expected {}", input.len(), self.n_dofs),
            ));
        }
        Ok(())
    }

    /// d(states)/dt for the velocity `input_velocity` (one per dof).
    pub fn derivative(&self, states: &[f64], input_velocity: &[f64]) -> Result<Vec<f64>> {
        let mut out = vec![0.0; self.n_states];
        self.derivative_into(states, input_velocity, &mut out)?;
        Ok(out)
    }

    /// [`Self::derivative`] into a caller-owned buffer (no allocation inside an RK4 stage).
    pub fn derivative_into(
        &self,
        states: &[f64],
        input_velocity: &[f64],
        out: &mut [f64],
    ) -> Result<()> {
        self.check(states, input_velocity, "input_velocity")?;
        if out.len() != self.n_states {
            return Err(bad_input(
                "derivative buffer",
                format!("has {} entries, expected {}", out.len(), self.n_states),
            ));
        }
        for sb in &self.blocks {
            let u = input_velocity[sb.j];
            let o = sb.offset;
            match sb.block {
                ModalBlock::Real { pole } => out[o] = pole * states[o] + u,
                ModalBlock::Pair { sigma, omega_d } => {
                    out[o] = sigma * states[o] + omega_d * states[o + 1] + u;
                    out[o + 1] = -omega_d * states[o] + sigma * states[o + 1];
                }
            }
        }
        Ok(())
    }

    /// Memory force mu (one per dof) of the given states.
    pub fn force(&self, states: &[f64]) -> Result<Vec<f64>> {
        if states.len() != self.n_states {
            return Err(bad_input(
                "radiation states",
                format!("has {} entries, expected {}", states.len(), self.n_states),
            ));
        }
        let mut mu = vec![0.0; self.n_dofs];
        for sb in &self.blocks {
            let o = sb.offset;
            mu[sb.i] += sb.c[0] * states[o];
            if sb.block.size() == 2 {
                mu[sb.i] += sb.c[1] * states[o + 1];
            }
        }
        Ok(mu)
    }

    /// Exact update over a step `h` (s, > 0) for an input linear in time from `v0` to `v1`
    /// (first-order hold): z(h) = e^{A h} z + h phi1(A h) b v0 + h phi2(A h) b (v1 - v0).
    /// Each block is a complex scalar z = x + j y with rate p (pairs: sigma - j w_d).
    pub fn step_foh(&self, states: &mut [f64], v0: &[f64], v1: &[f64], h: f64) -> Result<()> {
        self.check(states, v0, "v0")?;
        self.check(states, v1, "v1")?;
        positive("h", h)?;
        for sb in &self.blocks {
            let p = sb.block.complex_rate();
            let x = p * h;
            let (p1, p2) = phi_functions(x);
            let e = x.exp();
            let (u0, du) = (v0[sb.j], v1[sb.j] - v0[sb.j]);
            let o = sb.offset;
            let z = match sb.block.size() {
                1 => Complex64::new(states[o], 0.0),
                _ => Complex64::new(states[o], states[o + 1]),
            };
            let z1 = e * z + p1 * (h * u0) + p2 * (h * du);
            states[o] = z1.re;
            if sb.block.size() == 2 {
                states[o + 1] = z1.im;
            }
        }
        Ok(())
    }

    /// Advance the internal `states` by FOH from `v0` to `v1` over `h`; returns the new force.
    pub fn advance(&mut self, v0: &[f64], v1: &[f64], h: f64) -> Result<Vec<f64>> {
        let mut s = std::mem::take(&mut self.states);
        let r = self.step_foh(&mut s, v0, v1, h);
        self.states = s;
        r?;
        self.force(&self.states)
    }
}

// ---------------------------------------------------------------------------------------------
// Time domain: direct convolution (reference)
// ---------------------------------------------------------------------------------------------

/// Direct convolution mu_i(t_n) = sum_j dt [K_ij(0) v_j(t_n)/2 + sum_{k=1}^{N-1} K_ij(k dt)
/// v_j(t_n - k dt) + K_ij(N dt) v_j(t_n - N dt)/2] over a fixed memory window (trapezoid,
/// current velocity included; velocities before the first sample are zero and the first sample
/// gets half weight while the window is not yet full). Cost per step: N per nonzero pair.
///
/// Taper: kernels may be multiplied by a cosine roll-off over the last `taper_fraction` of the
/// window (1 before it), which removes the truncation step at T_mem without biasing K at short
/// times (FRyDoM's exp(-3t/Tc) would scale K(5 s) by 0.78 for Tc = 60 s).
#[derive(Debug, Clone, PartialEq)]
pub struct ConvolutionRadiation {
    n_dofs: usize,
    dt: f64,
    /// (i, j, samples K_ij(k dt), k = 0..=N).
    kernels: Vec<(usize, usize, Vec<f64>)>,
    /// Velocity history per dof, ring of N + 1 samples.
    history: Vec<Vec<f64>>,
    /// Index of the newest sample.
    head: usize,
    /// Samples pushed so far.
    count: usize,
    len: usize,
}

/// Default memory window of [`ConvolutionRadiation`] (s), as WEC-Sim.
pub const DEFAULT_MEMORY_S: f64 = 60.0;

/// Default convolution step pi/(10 w_max) (FRyDoM) for kernels resolved up to `omega_max`.
pub fn default_convolution_step(omega_max: f64) -> Result<f64> {
    Ok(PI / (10.0 * positive("omega_max", omega_max)?))
}

fn taper_weight(t: f64, t_mem: f64, fraction: f64) -> f64 {
    if fraction <= 0.0 {
        return 1.0;
    }
    let start = t_mem * (1.0 - fraction);
    if t <= start {
        1.0
    } else {
        0.5 * (1.0 + (PI * (t - start) / (t_mem - start)).cos())
    }
}

impl ConvolutionRadiation {
    /// From kernel samples `samples[i][j]` (None = zero), each K(k dt) for k = 0..=N.
    pub fn from_samples(dt: f64, samples: Vec<Vec<Option<Vec<f64>>>>) -> Result<Self> {
        positive("dt", dt)?;
        let n = samples.len();
        if n == 0 || samples.iter().any(|r| r.len() != n) {
            return Err(bad_input("samples", "must be a square n x n table"));
        }
        let mut len = None;
        let mut kernels = Vec::new();
        for (i, row) in samples.into_iter().enumerate() {
            for (j, s) in row.into_iter().enumerate() {
                let Some(s) = s else { continue };
                if s.len() < 2 || len.is_some_and(|l| l != s.len()) {
                    return Err(bad_input(
                        "samples",
                        "kernels need equal lengths of at least two samples",
                    ));
                }
                check_values(&format!("samples[{i}][{j}]"), &s, s.len())?;
                len = Some(s.len());
                kernels.push((i, j, s));
            }
        }
        let len = len.unwrap_or(2);
        Ok(ConvolutionRadiation {
            n_dofs: n,
            dt,
            kernels,
            history: vec![vec![0.0; len]; n],
            head: len - 1,
            count: 0,
            len,
        })
    }

    /// Sample the fitted kernels of `model` every `dt` over `memory` seconds, with a cosine
    /// taper over the last `taper_fraction` (0 = none) of the window.
    pub fn from_model(
        model: &RadiationModel,
        dt: f64,
        memory: f64,
        taper_fraction: f64,
    ) -> Result<Self> {
        let grid = KernelGrid { dt, t_max: memory };
        let times = grid.times()?;
        crate::error::in_range("taper_fraction", taper_fraction, 0.0, 1.0)?;
        let samples = model
            .kernels
            .iter()
            .map(|row| {
                row.iter()
                    .map(|k| {
                        k.as_ref().map(|k| {
                            times
                                .iter()
                                .map(|&t| {
                                    k.impulse_response(t) * taper_weight(t, memory, taper_fraction)
                                })
                                .collect()
                        })
                    })
                    .collect()
            })
            .collect();
        Self::from_samples(dt, samples)
    }

    /// Kernels from tabulated B(w) by [`retardation_functions`] (all pairs that are not all zero).
    pub fn from_damping(
        omega: &[f64],
        damping: &[DMatrix<f64>],
        dt: f64,
        memory: f64,
        taper_fraction: f64,
        tail: HighFrequencyTail,
    ) -> Result<Self> {
        check_omega(omega)?;
        if damping.len() != omega.len() {
            return Err(bad_input("damping", "does not match the frequency grid"));
        }
        let n = damping[0].nrows();
        for (k, b) in damping.iter().enumerate() {
            check_matrix(&format!("damping[{k}]"), b, n)?;
        }
        crate::error::in_range("taper_fraction", taper_fraction, 0.0, 1.0)?;
        let times = KernelGrid { dt, t_max: memory }.times()?;
        let mut samples = vec![vec![None; n]; n];
        for (i, row) in samples.iter_mut().enumerate() {
            for (j, slot) in row.iter_mut().enumerate() {
                let b: Vec<f64> = damping.iter().map(|m| m[(i, j)]).collect();
                if b.iter().all(|v| *v == 0.0) {
                    continue;
                }
                let k = retardation_functions(omega, &b, &times, tail)?;
                *slot = Some(
                    k.iter()
                        .zip(&times)
                        .map(|(k, &t)| k * taper_weight(t, memory, taper_fraction))
                        .collect(),
                );
            }
        }
        Self::from_samples(dt, samples)
    }

    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Append the velocity at the next sample time (one per dof).
    pub fn push_velocity(&mut self, velocity: &[f64]) -> Result<()> {
        if velocity.len() != self.n_dofs {
            return Err(bad_input(
                "velocity",
                format!("has {} entries, expected {}", velocity.len(), self.n_dofs),
            ));
        }
        for (k, v) in velocity.iter().enumerate() {
            finite(&format!("velocity[{k}]"), *v)?;
        }
        self.head = (self.head + 1) % self.len;
        for (h, v) in self.history.iter_mut().zip(velocity) {
            h[self.head] = *v;
        }
        self.count += 1;
        Ok(())
    }

    /// Memory force at the newest sample time.
    pub fn force(&self) -> Vec<f64> {
        let mut mu = vec![0.0; self.n_dofs];
        if self.count < 2 {
            return mu;
        }
        let last = (self.count - 1).min(self.len - 1);
        if last == 0 {
            return mu;
        }
        for (i, j, k) in &self.kernels {
            let h = &self.history[*j];
            let mut sum = 0.0;
            for (lag, kv) in k.iter().enumerate().take(last + 1) {
                let idx = (self.head + self.len - lag) % self.len;
                let w = if lag == 0 || lag == last { 0.5 } else { 1.0 };
                sum += w * kv * h[idx];
            }
            mu[*i] += self.dt * sum;
        }
        mu
    }
}
