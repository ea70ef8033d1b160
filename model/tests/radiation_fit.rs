//! Frequency-domain identification of radiation kernels against known rational kernels
//! (independent numbers: the analytic A(w), B(w), poles and K(t) of the synthetic kernels).

use foilhull_model::dof::{HEAVE, PITCH, ROLL, SHIP_DOFS, SWAY, YAW};
use foilhull_model::hydrodynamics::HydroDatabase;
use foilhull_model::radiation::{
    fit_database, fit_radiation, KernelRealization, RadiationFitOptions,
};
use nalgebra::{DMatrix, Matrix6};
use num_complex::Complex64;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A passive second-order section k s / (s^2 + 2 zeta w0 s + w0^2), k > 0.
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

/// Matrix kernel sum_m K_m(s) v_m v_m^T (passive: every term is PSD-weighted positive real).
struct MatrixKernel {
    terms: Vec<(Section, Vec<f64>)>,
}

impl MatrixKernel {
    fn n(&self) -> usize {
        self.terms[0].1.len()
    }
    fn response(&self, w: f64) -> DMatrix<Complex64> {
        let n = self.n();
        let mut k = DMatrix::from_element(n, n, Complex64::new(0.0, 0.0));
        for (s, v) in &self.terms {
            let r = s.response(w);
            for i in 0..n {
                for j in 0..n {
                    k[(i, j)] += r * v[i] * v[j];
                }
            }
        }
        k
    }
    fn tables(
        &self,
        a_inf: &DMatrix<f64>,
        omega: &[f64],
    ) -> (Vec<DMatrix<f64>>, Vec<DMatrix<f64>>) {
        let a = omega
            .iter()
            .map(|&w| a_inf + self.response(w).map(|z| z.im / w))
            .collect();
        let b = omega
            .iter()
            .map(|&w| self.response(w).map(|z| z.re))
            .collect();
        (a, b)
    }
}

fn grid(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| lo + (hi - lo) * k as f64 / (n - 1) as f64)
        .collect()
}

fn siso(sections: &[Section]) -> MatrixKernel {
    MatrixKernel {
        terms: sections.iter().map(|s| (*s, vec![1.0])).collect(),
    }
}

/// Ship-like heave/pitch kernels of order 8 (four physically shaped bumps; lever arms in m).
fn heave_pitch_kernel() -> MatrixKernel {
    MatrixKernel {
        terms: vec![
            (
                Section {
                    k: 3.0e5,
                    zeta: 0.7,
                    w0: 0.6,
                },
                vec![1.0, -4.0],
            ),
            (
                Section {
                    k: 5.0e5,
                    zeta: 0.5,
                    w0: 1.2,
                },
                vec![1.0, 6.0],
            ),
            (
                Section {
                    k: 2.0e5,
                    zeta: 0.6,
                    w0: 2.0,
                },
                vec![1.0, -9.0],
            ),
            (
                Section {
                    k: 1.0e5,
                    zeta: 0.8,
                    w0: 3.5,
                },
                vec![1.0, 12.0],
            ),
        ],
    }
}

#[test]
fn fourth_order_kernel_is_recovered_with_its_poles() {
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
    let truth = siso(&sections);
    let omega = grid(0.1, 5.0, 100);
    let a_inf = DMatrix::from_element(1, 1, 3.0e5);
    let (a, b) = truth.tables(&a_inf, &omega);
    let opts = RadiationFitOptions {
        r2_target: 0.99999,
        ..Default::default()
    };
    let model = fit_radiation(&omega, &a, &b, &a_inf, &opts).unwrap();
    println!("{}", model.report());
    let q = &model.quality.pairs[0];
    assert_eq!(q.order, 4);
    assert!(
        q.r2_added_mass > 0.999999 && q.r2_damping > 0.999999,
        "{q:?}"
    );
    // Poles: -zeta w0 +- j w0 sqrt(1 - zeta^2).
    let k = model.kernels[0][0].as_ref().unwrap();
    let mut poles = k.poles();
    poles.retain(|p| p.im > 0.0);
    poles.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    for (p, s) in poles.iter().zip(&sections) {
        let exact = Complex64::new(-s.zeta * s.w0, s.w0 * (1.0 - s.zeta * s.zeta).sqrt());
        assert!((p - exact).norm() < 1e-6 * exact.norm(), "{p} vs {exact}");
    }
    // The realisation reproduces the exact kernel outside the band too (to 1e-6 of the peak).
    let peak = omega
        .iter()
        .map(|&w| truth.response(w)[(0, 0)].norm())
        .fold(0.0, f64::max);
    for &w in &[0.01, 0.05, 7.0, 20.0, 100.0] {
        let err = (k.frequency_response(w) - truth.response(w)[(0, 0)]).norm();
        assert!(err < 1e-6 * peak, "w = {w}: error {err}");
    }
    // Impulse response equals the analytic K(t) = sum k e^{-zeta w0 t}(cos wd t - zeta w0/wd sin wd t).
    for &t in &[0.0, 0.5, 2.0, 7.0, 20.0] {
        let exact: f64 = sections
            .iter()
            .map(|s| {
                let (sig, wd) = (-s.zeta * s.w0, s.w0 * (1.0 - s.zeta * s.zeta).sqrt());
                s.k * (sig * t).exp() * ((wd * t).cos() + sig / wd * (wd * t).sin())
            })
            .sum();
        assert!(
            (k.impulse_response(t) - exact).abs() < 1e-6 * 2.0e5,
            "t = {t}"
        );
    }
    assert!(model.quality.passivity.passive);
    // K(0) = 0 exactly (strictly proper s P/Q).
    assert!(k.transfer(Complex64::new(0.0, 0.0)).norm() < 1e-9 * peak);
}

#[test]
fn default_target_stops_at_the_first_order_reaching_r2_099() {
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
    let a_inf = DMatrix::from_element(1, 1, 3.0e5);
    let (a, b) = siso(&sections).tables(&a_inf, &omega);
    let model = fit_radiation(&omega, &a, &b, &a_inf, &RadiationFitOptions::default()).unwrap();
    let q = &model.quality.pairs[0];
    assert!(q.order <= 4);
    assert!(q.r2_added_mass >= 0.99 && q.r2_damping >= 0.99);
}

#[test]
fn ship_like_heave_pitch_of_order_eight_is_recovered_and_passive() {
    let truth = heave_pitch_kernel();
    let omega = grid(0.05, 6.0, 120);
    let a_inf = DMatrix::from_row_slice(2, 2, &[4.0e5, -1.5e6, -1.5e6, 6.0e7]);
    let (a, b) = truth.tables(&a_inf, &omega);
    let opts = RadiationFitOptions {
        r2_target: 0.999,
        ..Default::default()
    };
    let start = std::time::Instant::now();
    let model = fit_radiation(&omega, &a, &b, &a_inf, &opts).unwrap();
    println!("fit time {:?}\n{}", start.elapsed(), model.report());
    for q in &model.quality.pairs {
        assert!(q.order >= 2 && q.order <= 10, "{q:?}");
        assert!(q.r2_added_mass > 0.999 && q.r2_damping > 0.999, "{q:?}");
    }
    // Symmetric data share one fit.
    assert!(model.quality.pairs[2].shared_with_transpose);
    assert_eq!(model.kernels[0][1], model.kernels[1][0]);
    let p = &model.quality.passivity;
    assert!(p.passive, "{p:?}");
    // The true model is passive; so must be the fitted one to within 1e-9 of its norm.
    assert!(p.worst_relative_eigenvalue > -1e-9);
}

#[test]
fn non_passive_data_are_detected_and_enforcement_is_reported() {
    // R = [[1, 1.5], [1.5, 1]] has eigenvalues 2.5 and -0.5: min eig / max eig = -0.2 at every w.
    let terms = vec![
        (
            Section {
                k: 1.0e5,
                zeta: 0.5,
                w0: 1.0,
            },
            vec![1.0, 0.0],
        ),
        (
            Section {
                k: 1.0e5,
                zeta: 0.5,
                w0: 1.0,
            },
            vec![0.0, 1.0],
        ),
    ];
    let omega = grid(0.05, 5.0, 100);
    let a_inf = DMatrix::from_row_slice(2, 2, &[1.0e5, 2.0e4, 2.0e4, 1.0e5]);
    let base = MatrixKernel { terms };
    let (a, mut b) = base.tables(&a_inf, &omega);
    let (mut a, mut b2) = (a, b.clone());
    // Off-diagonal 1.5 x the diagonal section (same shape): K12 = 1.5 K11.
    for (k, &w) in omega.iter().enumerate() {
        let r = base.terms[0].0.response(w);
        a[k][(0, 1)] = a_inf[(0, 1)] + 1.5 * r.im / w;
        a[k][(1, 0)] = a[k][(0, 1)];
        b2[k][(0, 1)] = 1.5 * r.re;
        b2[k][(1, 0)] = 1.5 * r.re;
    }
    b = b2;
    let no_enforce = RadiationFitOptions {
        enforce_passivity: false,
        ..Default::default()
    };
    let model = fit_radiation(&omega, &a, &b, &a_inf, &no_enforce).unwrap();
    println!("{}", model.report());
    let p = &model.quality.passivity;
    assert!(!p.passive);
    assert!((p.worst_relative_eigenvalue + 0.2).abs() < 0.01, "{p:?}");

    let model = fit_radiation(&omega, &a, &b, &a_inf, &RadiationFitOptions::default()).unwrap();
    println!("{}", model.report());
    let p = &model.quality.passivity;
    assert!((p.worst_before_enforcement + 0.2).abs() < 0.01);
    // Enforcement on data this far from passive makes the model passive but cannot keep the
    // fit: the degraded R^2 of the coupling is reported, not hidden.
    assert!(p.passive && p.enforcement_iterations > 0);
    assert!(model.quality.pairs[1].r2_damping < 0.99);
    // The perturbation keeps K(0) = 0.
    for k in model.kernels.iter().flatten().flatten() {
        assert!(k.transfer(Complex64::new(0.0, 0.0)).norm() < 1e-9 * 1.0e5);
    }
}

#[test]
fn negligible_couplings_get_no_states() {
    let omega = grid(0.1, 5.0, 80);
    let terms = vec![
        (
            Section {
                k: 1.0e5,
                zeta: 0.5,
                w0: 1.0,
            },
            vec![1.0, 1e-4],
        ),
        (
            Section {
                k: 1.0e5,
                zeta: 0.5,
                w0: 1.5,
            },
            vec![0.0, 1.0],
        ),
    ];
    let truth = MatrixKernel { terms };
    let a_inf = DMatrix::from_row_slice(2, 2, &[1.0e5, 0.0, 0.0, 1.0e5]);
    let (a, b) = truth.tables(&a_inf, &omega);
    let model = fit_radiation(&omega, &a, &b, &a_inf, &RadiationFitOptions::default()).unwrap();
    assert!(model.kernels[0][1].is_none() && model.kernels[1][0].is_none());
    assert!(model.kernels[0][0].is_some() && model.kernels[1][1].is_some());
    assert_eq!(model.quality.pairs[1].order, 0);
    assert!(model.report().contains("negligible"));
}

#[test]
fn log_rise_at_low_frequency_and_noise_fit_above_omega_min() {
    // Strip-theory-like heave: A33 grows like -log(w) below 0.4 rad/s (not a Cummins kernel),
    // irregular grid, 0.5 % noise on A and B. Fit only above omega_min = 0.4.
    let truth = siso(&[
        Section {
            k: 3.0e5,
            zeta: 0.7,
            w0: 0.6,
        },
        Section {
            k: 5.0e5,
            zeta: 0.5,
            w0: 1.2,
        },
        Section {
            k: 2.0e5,
            zeta: 0.6,
            w0: 2.0,
        },
    ]);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut omega: Vec<f64> = (0..90)
        .map(|k| 0.05 + 0.065 * k as f64 + rng.gen_range(0.0..0.03))
        .collect();
    omega.sort_by(f64::total_cmp);
    let a_inf = DMatrix::from_element(1, 1, 4.0e5);
    let (mut a, mut b) = truth.tables(&a_inf, &omega);
    let a_scale = 2.0e5;
    let b_scale = 4.0e5;
    for (k, &w) in omega.iter().enumerate() {
        if w < 0.4 {
            a[k][(0, 0)] += 1.0e5 * (0.4 / w).ln();
        }
        a[k][(0, 0)] += 0.005 * a_scale * rng.gen_range(-1.0..1.0);
        b[k][(0, 0)] += 0.005 * b_scale * rng.gen_range(-1.0..1.0);
    }
    let opts = RadiationFitOptions {
        omega_min: Some(0.4),
        r2_target: 0.999,
        ..Default::default()
    };
    let model = fit_radiation(&omega, &a, &b, &a_inf, &opts).unwrap();
    println!("{}", model.report());
    let q = &model.quality.pairs[0];
    assert!(model.quality.band.0 >= 0.4);
    assert!(q.r2_added_mass >= 0.999 && q.r2_damping >= 0.999, "{q:?}");
    // Against the noise-free truth on the band: within 2 % of the peak.
    for &w in omega.iter().filter(|&&w| w >= 0.4) {
        let err = (model.kernels[0][0].as_ref().unwrap().frequency_response(w)
            - truth.response(w)[(0, 0)])
            .norm();
        assert!(err < 0.02 * b_scale, "w = {w}: {err}");
    }
    assert!(
        model.quality.passivity.passive,
        "{:?}",
        model.quality.passivity
    );
}

/// A 6x6 database holding the heave/pitch kernel and a sway/roll kernel, with yaw couplings.
fn ship_database(with_a_inf: bool) -> (HydroDatabase, MatrixKernel, MatrixKernel) {
    let hp = heave_pitch_kernel();
    let sr = MatrixKernel {
        terms: vec![
            (
                Section {
                    k: 2.0e5,
                    zeta: 0.6,
                    w0: 0.9,
                },
                vec![1.0, -1.5],
            ),
            (
                Section {
                    k: 1.0e5,
                    zeta: 0.5,
                    w0: 2.2,
                },
                vec![1.0, 0.8],
            ),
        ],
    };
    let omega = grid(0.05, 6.0, 120);
    let mut a_inf = Matrix6::zeros();
    a_inf[(HEAVE, HEAVE)] = 4.0e5;
    a_inf[(PITCH, PITCH)] = 6.0e7;
    a_inf[(HEAVE, PITCH)] = -1.5e6;
    a_inf[(PITCH, HEAVE)] = -1.5e6;
    a_inf[(SWAY, SWAY)] = 2.0e5;
    a_inf[(ROLL, ROLL)] = 1.0e6;
    a_inf[(SWAY, ROLL)] = 3.0e5;
    a_inf[(ROLL, SWAY)] = 3.0e5;
    a_inf[(SWAY, YAW)] = 5.0e5;
    a_inf[(YAW, SWAY)] = 5.0e5;
    let mut am = Vec::new();
    let mut bm = Vec::new();
    for &w in &omega {
        let (khp, ksr) = (hp.response(w), sr.response(w));
        let mut a = a_inf;
        let mut b = Matrix6::zeros();
        for (i, di) in [HEAVE, PITCH].iter().enumerate() {
            for (j, dj) in [HEAVE, PITCH].iter().enumerate() {
                a[(*di, *dj)] += khp[(i, j)].im / w;
                b[(*di, *dj)] = khp[(i, j)].re;
            }
        }
        for (i, di) in [SWAY, ROLL].iter().enumerate() {
            for (j, dj) in [SWAY, ROLL].iter().enumerate() {
                a[(*di, *dj)] += ksr[(i, j)].im / w;
                b[(*di, *dj)] = ksr[(i, j)].re;
            }
        }
        b[(SWAY, YAW)] = 1.0e4;
        b[(YAW, SWAY)] = 1.0e4;
        am.push(a);
        bm.push(b);
    }
    let db = HydroDatabase {
        source: "synthetic".into(),
        omega,
        added_mass: am,
        damping: bm,
        added_mass_infinite: if with_a_inf { a_inf } else { Matrix6::zeros() },
        hydrostatics: Matrix6::zeros(),
        headings: vec![0.0],
        excitation_omega: vec![1.0],
        excitation: vec![vec![nalgebra::Vector6::zeros()]],
        excitation_speed: 0.0,
    };
    (db, hp, sr)
}

#[test]
fn ship_database_fit_on_sway_heave_roll_pitch() {
    let (db, hp, sr) = ship_database(true);
    let opts = RadiationFitOptions {
        r2_target: 0.999,
        ..Default::default()
    };
    let model = fit_database(&db, &SHIP_DOFS, &opts).unwrap();
    println!("{}", model.report());
    assert_eq!(model.dofs, SHIP_DOFS.to_vec());
    // Sway-heave and the like are exactly zero: no states.
    assert!(model.kernels[0][1].is_none() && model.kernels[2][3].is_none());
    for q in model.quality.pairs.iter().filter(|q| q.order > 0) {
        assert!(q.r2_added_mass > 0.999 && q.r2_damping > 0.999, "{q:?}");
    }
    assert!(model.quality.passivity.passive);
    let k = model.frequency_response(1.1);
    let (khp, ksr) = (hp.response(1.1), sr.response(1.1));
    // Order in the model: sway 0, heave 1, roll 2, pitch 3.
    let peak_hp = khp.iter().map(|z| z.norm()).fold(0.0, f64::max);
    assert!((k[(1, 3)] - khp[(0, 1)]).norm() < 1e-3 * peak_hp);
    assert!((k[(0, 2)] - ksr[(0, 1)]).norm() < 1e-3 * ksr[(0, 0)].norm());
}

#[test]
fn database_without_a_inf_gets_ogilvie_estimate() {
    let (db, _, _) = ship_database(false);
    let model = fit_database(&db, &[HEAVE, PITCH], &RadiationFitOptions::default()).unwrap();
    let a = &model.added_mass_infinite;
    println!("Ogilvie A_inf = {a}");
    // True values 4.0e5, -1.5e6, 6.0e7.
    assert!((a[(0, 0)] - 4.0e5).abs() < 0.01 * 4.0e5, "{}", a[(0, 0)]);
    assert!((a[(1, 1)] - 6.0e7).abs() < 0.01 * 6.0e7, "{}", a[(1, 1)]);
    assert!((a[(0, 1)] + 1.5e6).abs() < 0.05 * 1.5e6, "{}", a[(0, 1)]);
}

#[test]
fn bad_inputs_are_errors() {
    let omega = grid(0.1, 5.0, 20);
    let a: Vec<DMatrix<f64>> = omega
        .iter()
        .map(|_| DMatrix::from_element(1, 1, 1.0))
        .collect();
    let b: Vec<DMatrix<f64>> = omega
        .iter()
        .map(|&w| DMatrix::from_element(1, 1, w / (1.0 + w * w)))
        .collect();
    let ainf = DMatrix::from_element(1, 1, 1.0);
    let o = RadiationFitOptions::default();
    assert!(fit_radiation(&omega, &a, &b, &ainf, &o).is_ok());
    let mut bad = b.clone();
    bad[3][(0, 0)] = f64::NAN;
    assert!(fit_radiation(&omega, &a, &bad, &ainf, &o).is_err());
    assert!(fit_radiation(&omega, &a[1..], &b, &ainf, &o).is_err());
    let mut w2 = omega.clone();
    w2.swap(2, 3);
    assert!(fit_radiation(&w2, &a, &b, &ainf, &o).is_err());
    let mut w3 = omega.clone();
    w3[0] = -0.1;
    assert!(fit_radiation(&w3, &a, &b, &ainf, &o).is_err());
    assert!(fit_radiation(&omega, &a, &b, &DMatrix::zeros(2, 2), &o).is_err());
    let mut a2 = a.clone();
    a2[5] = DMatrix::zeros(2, 2);
    assert!(fit_radiation(&omega, &a2, &b, &ainf, &o).is_err());
    let narrow = RadiationFitOptions {
        omega_min: Some(4.8),
        ..Default::default()
    };
    assert!(fit_radiation(&omega, &a, &b, &ainf, &narrow).is_err());
    let inverted = RadiationFitOptions {
        omega_min: Some(3.0),
        omega_max: Some(2.0),
        ..Default::default()
    };
    assert!(fit_radiation(&omega, &a, &b, &ainf, &inverted).is_err());
    let order = RadiationFitOptions {
        max_order: 40,
        ..Default::default()
    };
    assert!(fit_radiation(&omega, &a, &b, &ainf, &order).is_err());
    let nan_opt = RadiationFitOptions {
        r2_target: f64::NAN,
        ..Default::default()
    };
    assert!(fit_radiation(&omega, &a, &b, &ainf, &nan_opt).is_err());
    let (db, _, _) = ship_database(true);
    assert!(fit_database(&db, &[2, 2], &o).is_err());
    assert!(fit_database(&db, &[7], &o).is_err());
    assert!(fit_database(&db, &[], &o).is_err());
}

#[test]
fn non_rational_gaussian_damping_is_fitted_passively() {
    // B(w): two Gaussian bumps (not a rational function); A(w) from Ogilvie through K(t).
    use foilhull_model::radiation::{
        added_mass_from_kernel, retardation_functions, HighFrequencyTail,
    };
    let omega = grid(0.05, 6.0, 120);
    let bump = |w: f64, c: f64, s: f64, h: f64| h * (-(w - c).powi(2) / (2.0 * s * s)).exp();
    let b: Vec<f64> = omega
        .iter()
        .map(|&w| (w * w / (w * w + 0.04)) * (bump(w, 1.0, 0.35, 4.0e5) + bump(w, 2.2, 0.6, 1.5e5)))
        .collect();
    let dt = std::f64::consts::PI / (20.0 * 6.0);
    let times: Vec<f64> = (0..=6000).map(|k| k as f64 * dt).collect();
    let k = retardation_functions(&omega, &b, &times, HighFrequencyTail::Zero).unwrap();
    let a_inf = 5.0e5;
    let a: Vec<DMatrix<f64>> = omega
        .iter()
        .map(|&w| DMatrix::from_element(1, 1, added_mass_from_kernel(dt, &k, a_inf, w).unwrap()))
        .collect();
    let bm: Vec<DMatrix<f64>> = b.iter().map(|&v| DMatrix::from_element(1, 1, v)).collect();
    let a_inf_m = DMatrix::from_element(1, 1, a_inf);
    let model = fit_radiation(&omega, &a, &bm, &a_inf_m, &RadiationFitOptions::default()).unwrap();
    println!("{}", model.report());
    let q = &model.quality.pairs[0];
    assert!(q.r2_added_mass >= 0.99 && q.r2_damping >= 0.99, "{q:?}");
    assert!(model.quality.passivity.passive);
    // A stricter target needs a higher order; the fit there dips slightly below passivity and
    // the residue perturbation restores it while keeping R^2 above 0.9999.
    let strict = RadiationFitOptions {
        r2_target: 0.99999,
        max_order: 12,
        ..Default::default()
    };
    let model = fit_radiation(&omega, &a, &bm, &a_inf_m, &strict).unwrap();
    println!("{}", model.report());
    let q = &model.quality.pairs[0];
    assert!(q.r2_added_mass >= 0.9999 && q.r2_damping >= 0.9999, "{q:?}");
    assert!(model.quality.passivity.passive);
}

#[test]
fn integrated_kernel_uses_the_same_states_with_c_times_a_inverse() {
    // G(s) = K(s)/s = (c^T A^-1)(sI - A)^-1 b holds because the fit imposes K(0) = 0.
    let truth = heave_pitch_kernel();
    let omega = grid(0.05, 6.0, 120);
    let a_inf = DMatrix::from_row_slice(2, 2, &[4.0e5, -1.5e6, -1.5e6, 6.0e7]);
    let (a, b) = truth.tables(&a_inf, &omega);
    let model = fit_radiation(&omega, &a, &b, &a_inf, &RadiationFitOptions::default()).unwrap();
    for k in model.kernels.iter().flatten().flatten() {
        let g = k.c_times_a_inverse();
        let as_output =
            KernelRealization::from_blocks(k.blocks.clone(), g.iter().cloned().collect()).unwrap();
        for &w in &[0.02, 0.3, 1.0, 4.0, 40.0] {
            let expected = k.frequency_response(w) / Complex64::new(0.0, w);
            let got = as_output.frequency_response(w);
            assert!(
                (got - expected).norm() < 1e-9 * expected.norm().max(1e-3),
                "w = {w}: {got} vs {expected}"
            );
        }
    }
}

#[test]
fn lightly_damped_resonance_is_fitted() {
    // A sharp peak (zeta = 0.08) on a broad background, as roll damping can look.
    let truth = siso(&[
        Section {
            k: 5.0e4,
            zeta: 0.08,
            w0: 1.3,
        },
        Section {
            k: 2.0e5,
            zeta: 0.7,
            w0: 0.9,
        },
    ]);
    let omega = grid(0.05, 5.0, 200);
    let a_inf = DMatrix::from_element(1, 1, 1.0e6);
    let (a, b) = truth.tables(&a_inf, &omega);
    let model = fit_radiation(&omega, &a, &b, &a_inf, &RadiationFitOptions::default()).unwrap();
    println!("{}", model.report());
    let q = &model.quality.pairs[0];
    assert!(q.r2_added_mass >= 0.99 && q.r2_damping >= 0.99, "{q:?}");
    assert!(model.quality.passivity.passive);
    let k = model.kernels[0][0].as_ref().unwrap();
    let peak = truth.response(1.3)[(0, 0)].norm();
    assert!((k.frequency_response(1.3) - truth.response(1.3)[(0, 0)]).norm() < 0.05 * peak);
}
