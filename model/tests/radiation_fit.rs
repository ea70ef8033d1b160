//! Frequency-domain identification of radiation kernels against known rational kernels.

use foilhull_model::radiation::{fit_radiation, RadiationFitOptions};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// A second-order passive section k s / (s^2 + 2 zeta w0 s + w0^2).
#[derive(Clone, Copy)]
struct Section {
    k: f64,
    zeta: f64,
    w0: f64,
}

impl Section {
    fn response(&self, w: f64) -> Complex64 {
        let s = Complex64::new(0.0, w);
        self.k * s / (s * s + 2.0 * self.zeta * self.w0 * s + self.w0 * self.w0)
    }
}

fn kernel(sections: &[Section], w: f64) -> Complex64 {
    sections.iter().map(|s| s.response(w)).sum()
}

fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
        .collect()
}

fn tables(
    sections: &[Section],
    a_inf: f64,
    omega: &[f64],
) -> (Vec<DMatrix<f64>>, Vec<DMatrix<f64>>) {
    let a = omega
        .iter()
        .map(|&w| DMatrix::from_element(1, 1, a_inf + kernel(sections, w).im / w))
        .collect();
    let b = omega
        .iter()
        .map(|&w| DMatrix::from_element(1, 1, kernel(sections, w).re))
        .collect();
    (a, b)
}

#[test]
fn fourth_order_kernel_is_recovered() {
    let sections = [
        Section {
            k: 2.0e5,
            zeta: 0.4,
            w0: 0.8,
        },
        Section {
            k: 1.0e5,
            zeta: 0.6,
            w0: 2.0,
        },
    ];
    let omega = grid(0.1, 5.0, 100);
    let a_inf = 3.0e5;
    let (a, b) = tables(&sections, a_inf, &omega);
    let model = fit_radiation(
        &omega,
        &a,
        &b,
        &DMatrix::from_element(1, 1, a_inf),
        &RadiationFitOptions {
            r2_target: 0.99999,
            ..Default::default()
        },
    )
    .unwrap();
    println!("{}", model.report());
    let q = &model.quality.pairs[0];
    assert!(q.r2_added_mass > 0.999 && q.r2_damping > 0.999);
}
