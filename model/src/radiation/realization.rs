//! Real modal realisation of one fitted kernel: [`ModalBlock`]s along the diagonal of a
//! Hurwitz state matrix, K_ij(s) = c^T (sI - A)^{-1} b (D = 0).

use super::bad_input;
use crate::error::{finite, positive, Result};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

/// One modal block of a [`KernelRealization`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ModalBlock {
    /// 1x1 block a = pole (< 0), b = 1.
    Real { pole: f64 },
    /// 2x2 block [[sigma, omega_d], [-omega_d, sigma]], b = (1, 0), sigma < 0 < omega_d.
    Pair { sigma: f64, omega_d: f64 },
}

impl ModalBlock {
    pub(super) fn size(&self) -> usize {
        match self {
            ModalBlock::Real { .. } => 1,
            ModalBlock::Pair { .. } => 2,
        }
    }

    /// Basis responses phi_m(s) so that K(s) = sum_m c_m phi_m(s).
    pub(super) fn basis(&self, s: Complex64) -> [Complex64; 2] {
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
    pub(super) fn complex_rate(&self) -> Complex64 {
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
