//! Time domain: the fitted model as states ([`RadiationStateSpace`]: right-hand side for an
//! outer RK4, force, exact first-order-hold step) and the direct trapezoidal convolution with
//! a fixed ring buffer ([`ConvolutionRadiation`], the reference).

use super::model::RadiationModel;
use super::realization::ModalBlock;
use super::retardation::{retardation_functions, KernelGrid};
use super::{bad_input, check_matrix, check_omega, check_values, HighFrequencyTail};
use crate::error::{finite, positive, Result};
use nalgebra::DMatrix;
use num_complex::Complex64;
use std::f64::consts::PI;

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
