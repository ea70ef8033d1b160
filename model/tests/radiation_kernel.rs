//! Retardation functions, Ogilvie's relation and the modal realisation against analytic
//! kernels and independent matrix computations.

use foilhull_model::radiation::{
    added_mass_from_kernel, estimate_added_mass_infinite_pair, retardation_function,
    retardation_functions, HighFrequencyTail, KernelRealization, ModalBlock,
};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// K(s) = k s / (s^2 + 2 zeta w0 s + w0^2): B, A - A_inf and K(t) in closed form.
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
    fn kernel(&self, t: f64) -> f64 {
        let (sig, wd) = (
            -self.zeta * self.w0,
            self.w0 * (1.0 - self.zeta * self.zeta).sqrt(),
        );
        self.k * (sig * t).exp() * ((wd * t).cos() + sig / wd * (wd * t).sin())
    }
}

const SECTIONS: [Section; 2] = [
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

fn b_of(w: f64) -> f64 {
    SECTIONS.iter().map(|s| s.response(w).re).sum()
}
fn a_minus_ainf(w: f64) -> f64 {
    SECTIONS.iter().map(|s| s.response(w).im / w).sum()
}
fn k_of(t: f64) -> f64 {
    SECTIONS.iter().map(|s| s.kernel(t)).sum()
}

fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
        .collect()
}

#[test]
fn retardation_function_matches_the_analytic_kernel() {
    let omega = grid(0.01, 20.0, 2000);
    let b: Vec<f64> = omega.iter().map(|&w| b_of(w)).collect();
    let k0 = k_of(0.0);
    let times = [0.0, 0.3, 1.0, 2.5, 5.0, 10.0, 20.0, 40.0];
    // The true tail is B ~ w^-2 (rational kernel of relative degree one).
    let k = retardation_functions(
        &omega,
        &b,
        &times,
        HighFrequencyTail::PowerLaw { exponent: 2.0 },
    )
    .unwrap();
    let mut worst: f64 = 0.0;
    for (t, kt) in times.iter().zip(&k) {
        worst = worst.max((kt - k_of(*t)).abs() / k0);
    }
    println!("K(t) from B, w^-2 tail: worst error / K(0) = {worst:.2e}");
    assert!(worst < 2e-4);
    // Truncation (B = 0 beyond 20 rad/s) loses (2/pi) int_20^inf B dw ~ (2/pi) 2 sum(zeta w0 k)/20
    // at t = 0 (about 4 % of K(0) here).
    let kz = retardation_functions(&omega, &b, &[0.0], HighFrequencyTail::Zero).unwrap()[0];
    let lost: f64 = 2.0 / std::f64::consts::PI
        * SECTIONS
            .iter()
            .map(|s| 2.0 * s.zeta * s.w0 * s.k)
            .sum::<f64>()
        / 20.0;
    println!(
        "K(0) truncated tail: error {:.3e} (predicted {:.3e}), K(0) = {k0:.3e}",
        k0 - kz,
        lost
    );
    assert!(((k0 - kz) - lost).abs() < 0.02 * lost);
    // The default tail (w^-4) sits between.
    let kd = retardation_function(&omega, &b, 0.0).unwrap();
    assert!(kd > kz && kd < k0);
}

#[test]
fn ogilvie_recovers_a_inf_and_the_reverse_check_recovers_a() {
    let omega = grid(0.02, 8.0, 400);
    let a_inf = 3.0e5;
    let a: Vec<f64> = omega.iter().map(|&w| a_inf + a_minus_ainf(w)).collect();
    let b: Vec<f64> = omega.iter().map(|&w| b_of(w)).collect();
    let est = estimate_added_mass_infinite_pair(
        &omega,
        &a,
        &b,
        HighFrequencyTail::PowerLaw { exponent: 2.0 },
    )
    .unwrap();
    let spread =
        a.iter().cloned().fold(f64::MIN, f64::max) - a.iter().cloned().fold(f64::MAX, f64::min);
    println!(
        "Ogilvie A_inf: {est:.1} vs {a_inf:.1}: error {:.2e} of the A(w) range {spread:.3e}",
        (est - a_inf).abs() / spread
    );
    assert!((est - a_inf).abs() < 3e-5 * spread);
    let est4 =
        estimate_added_mass_infinite_pair(&omega, &a, &b, HighFrequencyTail::default()).unwrap();
    println!(
        "with the default w^-4 tail: error {:.2e} of the range",
        (est4 - a_inf).abs() / spread
    );
    assert!((est4 - a_inf).abs() < 1e-3 * spread);
    // Reverse check with the analytic K(t) sampled every 0.02 s over 60 s.
    let dt = 0.02;
    let ks: Vec<f64> = (0..=3000).map(|k| k_of(k as f64 * dt)).collect();
    let mut worst: f64 = 0.0;
    for &w in &[0.1, 0.5, 0.8, 1.5, 3.0, 6.0] {
        let ar = added_mass_from_kernel(dt, &ks, a_inf, w).unwrap();
        worst = worst.max((ar - (a_inf + a_minus_ainf(w))).abs() / spread);
    }
    println!("A(w) from K(t): worst error {worst:.2e} of the range");
    assert!(worst < 1e-4);
}

fn sample_realization() -> KernelRealization {
    KernelRealization::from_blocks(
        vec![
            ModalBlock::Real { pole: -0.7 },
            ModalBlock::Pair {
                sigma: -0.3,
                omega_d: 1.1,
            },
            ModalBlock::Pair {
                sigma: -1.2,
                omega_d: 2.5,
            },
        ],
        vec![2.0, -1.0, 0.5, 3.0, 0.25],
    )
    .unwrap()
}

#[test]
fn realization_matches_matrix_formulas() {
    let k = sample_realization();
    let n = k.order();
    for &w in &[0.0, 0.3, 1.1, 4.0, 30.0] {
        let m = DMatrix::<Complex64>::from_fn(n, n, |i, j| {
            Complex64::new(-k.a[(i, j)], if i == j { w } else { 0.0 })
        });
        let x = m.lu().solve(&k.b.map(|v| Complex64::new(v, 0.0))).unwrap();
        let direct: Complex64 = k.c.iter().zip(x.iter()).map(|(c, x)| x * *c).sum();
        assert!((direct - k.frequency_response(w)).norm() < 1e-12 * direct.norm().max(1.0));
    }
    for &t in &[0.0, 0.4, 2.0, 9.0] {
        let e = (&k.a * t).exp();
        let direct = k.c.dot(&(e * &k.b));
        assert!((direct - k.impulse_response(t)).abs() < 1e-10, "t = {t}");
    }
    let inv = k.a.clone().try_inverse().unwrap();
    let ca = inv.transpose() * &k.c;
    assert!((ca - k.c_times_a_inverse()).norm() < 1e-12 * k.c.norm());
    assert_eq!(k.poles().len(), 5);
    assert!(k.poles().iter().all(|p| p.re < 0.0));
}

#[test]
fn bad_kernel_inputs_are_errors() {
    let omega = grid(0.1, 2.0, 10);
    let b: Vec<f64> = omega.iter().map(|&w| b_of(w)).collect();
    assert!(retardation_function(&omega, &b[1..], 1.0).is_err());
    assert!(retardation_function(&omega, &b, -1.0).is_err());
    assert!(retardation_function(&omega, &b, f64::NAN).is_err());
    let mut bn = b.clone();
    bn[2] = f64::INFINITY;
    assert!(retardation_function(&omega, &bn, 1.0).is_err());
    let mut wd = omega.clone();
    wd[4] = wd[3];
    assert!(retardation_function(&wd, &b, 1.0).is_err());
    assert!(retardation_functions(
        &omega,
        &b,
        &[1.0],
        HighFrequencyTail::PowerLaw { exponent: 0.5 }
    )
    .is_err());
    assert!(added_mass_from_kernel(0.0, &[1.0, 2.0], 0.0, 1.0).is_err());
    assert!(added_mass_from_kernel(0.1, &[1.0], 0.0, 1.0).is_err());
    assert!(added_mass_from_kernel(0.1, &[1.0, f64::NAN], 0.0, 1.0).is_err());
    assert!(
        KernelRealization::from_blocks(vec![ModalBlock::Real { pole: 0.1 }], vec![1.0]).is_err()
    );
    assert!(KernelRealization::from_blocks(
        vec![ModalBlock::Pair {
            sigma: -0.1,
            omega_d: 1.0
        }],
        vec![1.0]
    )
    .is_err());
    assert!(KernelRealization::from_blocks(
        vec![ModalBlock::Pair {
            sigma: 0.0,
            omega_d: 1.0
        }],
        vec![1.0, 0.0]
    )
    .is_err());
}
