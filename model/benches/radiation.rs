//! Radiation memory benchmark (plain binary, `cargo bench --bench radiation`): time of a fit of
//! the 4-dof ship-like synthetic database, and per-step cost and accuracy of the fitted state
//! space (exact FOH update) against direct convolution (60 s memory), both against the analytic
//! steady state of the same fitted kernels.

use foilhull_model::radiation::{fit_radiation, ConvolutionRadiation, RadiationFitOptions};
use nalgebra::DMatrix;
use num_complex::Complex64;
use std::time::Instant;

/// Passive 4x4 kernel (sway, heave, roll, pitch): sum_m k s/(s^2 + 2 zeta w0 s + w0^2) v v^T.
fn terms() -> Vec<(f64, f64, f64, [f64; 4])> {
    vec![
        (3.0e5, 0.7, 0.6, [0.0, 1.0, 0.0, -4.0]),
        (5.0e5, 0.5, 1.2, [0.0, 1.0, 0.0, 6.0]),
        (2.0e5, 0.6, 2.0, [0.0, 1.0, 0.0, -9.0]),
        (1.0e5, 0.8, 3.5, [0.0, 1.0, 0.0, 12.0]),
        (2.0e5, 0.6, 0.9, [1.0, 0.0, -1.5, 0.0]),
        (1.0e5, 0.5, 2.2, [1.0, 0.0, 0.8, 0.0]),
    ]
}

fn true_k(w: f64) -> DMatrix<Complex64> {
    let s = Complex64::new(0.0, w);
    let mut k = DMatrix::from_element(4, 4, Complex64::new(0.0, 0.0));
    for (kk, z, w0, v) in terms() {
        let r = kk * s / (s * s + 2.0 * z * w0 * s + w0 * w0);
        for i in 0..4 {
            for j in 0..4 {
                k[(i, j)] += r * v[i] * v[j];
            }
        }
    }
    k
}

fn velocity(t: f64) -> Vec<f64> {
    let amp = [0.3, 0.8, 0.05, 0.04];
    (0..4)
        .map(|j| {
            amp[j]
                * ((0.55 * t + j as f64).cos()
                    + 0.6 * (1.15 * t + 0.3 * j as f64).cos()
                    + 0.3 * (2.4 * t - j as f64).cos())
        })
        .collect()
}

fn steady(m: &dyn Fn(f64) -> DMatrix<Complex64>, t: f64) -> Vec<f64> {
    let amp = [0.3, 0.8, 0.05, 0.04];
    let mut mu = vec![0.0; 4];
    for (w, a, ph) in [(0.55, 1.0, 1.0), (1.15, 0.6, 0.3), (2.4, 0.3, -1.0)] {
        let k = m(w);
        for (i, out) in mu.iter_mut().enumerate() {
            for j in 0..4 {
                *out += (k[(i, j)] * Complex64::from_polar(a * amp[j], w * t + ph * j as f64)).re;
            }
        }
    }
    mu
}

fn main() {
    for target in [0.99, 0.999] {
        run(target);
    }
}

fn run(target: f64) {
    let omega: Vec<f64> = (0..120).map(|k| 0.05 + 5.95 * k as f64 / 119.0).collect();
    let a_inf = DMatrix::from_fn(4, 4, |i, j| {
        if i == j {
            [2.0e5, 4.0e5, 1.0e6, 6.0e7][i]
        } else {
            0.0
        }
    });
    let a: Vec<DMatrix<f64>> = omega
        .iter()
        .map(|&w| &a_inf + true_k(w).map(|z| z.im / w))
        .collect();
    let b: Vec<DMatrix<f64>> = omega.iter().map(|&w| true_k(w).map(|z| z.re)).collect();
    let opts = RadiationFitOptions {
        r2_target: target,
        ..Default::default()
    };
    let runs = 5;
    let start = Instant::now();
    let mut model = None;
    for _ in 0..runs {
        model = Some(fit_radiation(&omega, &a, &b, &a_inf, &opts).expect("fit"));
    }
    let fit_time = start.elapsed().as_secs_f64() / runs as f64;
    let model = model.expect("fit");
    println!(
        "\nfit of 4 dofs, 120 frequencies, r2_target {target}: {:.1} ms",
        fit_time * 1e3
    );
    print!("{}", model.report());

    let dt = 0.05;
    let steps = 4000;
    let mut ss = model.state_space();
    let mut conv = ConvolutionRadiation::from_model(&model, dt, 60.0, 0.0).expect("conv");
    let fitted = |w: f64| model.frequency_response(w);
    let (mut t_ss, mut t_cv) = (0.0, 0.0);
    let (mut e_ss, mut e_cv, mut e_true, mut peak) =
        ([0.0f64; 4], [0.0f64; 4], [0.0f64; 4], [0.0f64; 4]);
    conv.push_velocity(&velocity(0.0)).expect("push");
    for n in 0..steps {
        let (t0, t1) = (n as f64 * dt, (n + 1) as f64 * dt);
        let (v0, v1) = (velocity(t0), velocity(t1));
        let s = Instant::now();
        let f_ss = ss.advance(&v0, &v1, dt).expect("step");
        t_ss += s.elapsed().as_secs_f64();
        let s = Instant::now();
        conv.push_velocity(&v1).expect("push");
        let f_cv = conv.force();
        t_cv += s.elapsed().as_secs_f64();
        if t1 >= 100.0 {
            let f_an = steady(&fitted, t1);
            let f_tr = steady(&true_k, t1);
            for i in 0..4 {
                peak[i] = peak[i].max(f_an[i].abs());
                e_ss[i] = e_ss[i].max((f_ss[i] - f_an[i]).abs());
                e_cv[i] = e_cv[i].max((f_cv[i] - f_an[i]).abs());
                e_true[i] = e_true[i].max((f_an[i] - f_tr[i]).abs());
            }
        }
    }
    let rel = |e: [f64; 4]| (0..4).map(|i| e[i] / peak[i]).fold(0.0, f64::max);
    println!(
        "dt = {dt} s, {} states; per step: state space FOH {:.2} us, convolution (60 s) {:.2} us, ratio {:.1}",
        ss.n_states(),
        t_ss / steps as f64 * 1e6,
        t_cv / steps as f64 * 1e6,
        t_cv / t_ss
    );
    println!(
        "max error / peak force vs fitted steady state: state space {:.2e}, convolution {:.2e}; fit vs true kernel {:.2e}",
        rel(e_ss),
        rel(e_cv),
        rel(e_true)
    );
}
