//! Spectra, spreading and dispersion of `waves` against analytic values and independent
//! quadratures.

use foilhull_model::water::Water;
use foilhull_model::waves::{
    dnv_default_gamma, jonswap_normalisation_approx, spreading_density, wavenumber, Spectrum,
};
use std::f64::consts::PI;

/// int_0^inf w^n S(w) dw by the midpoint rule in ln w over [0.05 wp, 200 wp] plus the analytic
/// w^-5 tail above (gamma^r = 1 and exp(-1.25 (wp/w)^4) = 1 - 8e-10 there).
fn quadrature_moment(spectrum: &Spectrum, n: i32) -> f64 {
    let s = spectrum.density_fn();
    let wp = spectrum.peak_frequency();
    let (a, b) = ((0.05 * wp).ln(), (200.0 * wp).ln());
    let m = 400_000;
    let h = (b - a) / m as f64;
    let mut sum = 0.0;
    for i in 0..m {
        let w = (a + (i as f64 + 0.5) * h).exp();
        sum += s(w) * w.powi(n) * w;
    }
    let w_top = 200.0 * wp;
    // S ~ c w^-5 with c = S(w_top) w_top^5: int_W^inf c w^{n-5} dw = c W^{n-4} / (4 - n).
    let c = s(w_top) * w_top.powi(5);
    sum * h + c * w_top.powi(n - 4) / (4 - n) as f64
}

#[test]
fn bretschneider_moments_are_analytic() {
    let sp = Spectrum::Bretschneider {
        hs_m: 5.0,
        tp_s: 11.0,
    };
    // m0 = Hs^2 / 16 exactly: 4 sqrt(m0) = Hs.
    assert!((sp.moment(0) - 25.0 / 16.0).abs() < 1e-13);
    for n in [-1, 0, 1, 2, 3] {
        let q = quadrature_moment(&sp, n);
        let rel = (sp.moment(n) - q).abs() / q;
        assert!(rel < 1e-6, "m{n}: analytic {} quadrature {q}", sp.moment(n));
    }
    // Known ratio Tm01 = 0.772 Tp for Pierson-Moskowitz (m1/m0 = 1.25^0.25 Gamma(3/4) wp).
    let tm01 = 2.0 * PI * sp.moment(0) / sp.moment(1);
    assert!(
        (tm01 / 11.0 - 0.7718).abs() < 1e-4,
        "Tm01/Tp = {}",
        tm01 / 11.0
    );
    assert!(sp.moment(4).is_infinite());
}

#[test]
fn jonswap_is_normalised_to_hs_exactly() {
    println!("gamma  A_exact   1-0.287ln(g)  approx/exact-1");
    for gamma in [1.0, 1.5, 2.0, 3.3, 5.0, 7.0, 10.0] {
        let sp = Spectrum::Jonswap {
            hs_m: 4.0,
            tp_s: 10.0,
            gamma: Some(gamma),
        };
        let m0 = quadrature_moment(&sp, 0);
        let hs = 4.0 * m0.sqrt();
        assert!(
            (hs - 4.0).abs() < 4e-6,
            "gamma {gamma}: Hs from quadrature {hs}"
        );
        assert!((sp.moment(0) - m0).abs() < 1e-6 * m0);
        for n in [1, 2] {
            let q = quadrature_moment(&sp, n);
            assert!((sp.moment(n) - q).abs() < 1e-6 * q, "gamma {gamma} m{n}");
        }
        let exact = sp.normalisation();
        let approx = jonswap_normalisation_approx(gamma);
        println!(
            "{gamma:5.1}  {exact:.6}  {approx:.6}      {:+.4}",
            approx / exact - 1.0
        );
    }
    // What the closed form 1 - 0.287 ln(gamma) is worth (measured against the exact factor
    // verified above): within 0.35 % for 1 <= gamma <= 5 (Hs within 0.17 %), but 1.75 % low at
    // gamma = 7 and 6.9 % low at gamma = 10; hence the exact numerical normalisation.
    let rel = |gamma: f64| {
        let sp = Spectrum::Jonswap {
            hs_m: 4.0,
            tp_s: 10.0,
            gamma: Some(gamma),
        };
        jonswap_normalisation_approx(gamma) / sp.normalisation() - 1.0
    };
    for gamma in [1.2, 1.5, 2.0, 2.5, 3.3, 4.0, 5.0] {
        assert!(rel(gamma).abs() < 0.0035, "gamma {gamma}: {}", rel(gamma));
    }
    assert!(rel(7.0) < -0.015 && rel(10.0) < -0.06);
}

#[test]
fn jonswap_gamma_one_is_bretschneider() {
    let b = Spectrum::Bretschneider {
        hs_m: 3.0,
        tp_s: 9.0,
    };
    let j = Spectrum::Jonswap {
        hs_m: 3.0,
        tp_s: 9.0,
        gamma: Some(1.0),
    };
    for w in [0.3, 0.6, 0.7, 1.0, 2.0] {
        assert_eq!(b.density(w), j.density(w));
    }
}

#[test]
fn spectra_peak_at_two_pi_over_tp() {
    for sp in [
        Spectrum::Bretschneider {
            hs_m: 5.0,
            tp_s: 11.0,
        },
        Spectrum::Jonswap {
            hs_m: 5.0,
            tp_s: 11.0,
            gamma: Some(3.3),
        },
    ] {
        let s = sp.density_fn();
        let wp = 2.0 * PI / 11.0;
        let (mut best_w, mut best) = (0.0, 0.0);
        for i in 1..20_000 {
            let w = wp * (0.5 + i as f64 * 1e-4);
            if s(w) > best {
                best = s(w);
                best_w = w;
            }
        }
        assert!(
            (best_w / wp - 1.0).abs() < 2e-4,
            "peak at {best_w}, wp {wp}"
        );
        assert!((sp.peak_frequency() - wp).abs() < 1e-15);
    }
}

#[test]
fn dnv_default_gamma_follows_rp_c205() {
    // Tp / sqrt(Hs) = 11 / sqrt(5) = 4.919: exp(5.75 - 1.15 * 4.919) = 1.0975.
    let phi: f64 = 11.0 / 5.0f64.sqrt();
    assert!((dnv_default_gamma(5.0, 11.0) - (5.75 - 1.15 * phi).exp()).abs() < 1e-12);
    assert!((dnv_default_gamma(5.0, 11.0) - 1.0975).abs() < 1e-3);
    assert_eq!(dnv_default_gamma(5.0, 8.0), 5.0); // 3.58 <= 3.6
    assert_eq!(dnv_default_gamma(5.0, 12.0), 1.0); // 5.37 >= 5
    let sp = Spectrum::Jonswap {
        hs_m: 5.0,
        tp_s: 8.0,
        gamma: None,
    };
    assert_eq!(sp.gamma(), 5.0);
}

/// int_{-pi}^{pi} f(u) D(u) du by the midpoint rule.
fn spreading_average(s: f64, f: impl Fn(f64) -> f64) -> f64 {
    let m = 200_000;
    let h = 2.0 * PI / m as f64;
    (0..m)
        .map(|i| {
            let u = -PI + (i as f64 + 0.5) * h;
            spreading_density(s, u) * f(u)
        })
        .sum::<f64>()
        * h
}

#[test]
fn cos2s_spreading_is_normalised_with_known_circular_moments() {
    for s in [0.0, 0.5, 1.0, 2.0, 10.0, 75.0, 500.0] {
        let total = spreading_average(s, |_| 1.0);
        assert!((total - 1.0).abs() < 1e-9, "s {s}: int D = {total}");
        // E[cos u] = s/(s+1), E[cos 2u] = s(s-1)/((s+1)(s+2)) for cos^{2s}(u/2).
        let c1 = spreading_average(s, f64::cos);
        let c2 = spreading_average(s, |u| (2.0 * u).cos());
        assert!((c1 - s / (s + 1.0)).abs() < 1e-9, "s {s}: E cos {c1}");
        assert!((c2 - s * (s - 1.0) / ((s + 1.0) * (s + 2.0))).abs() < 1e-9);
    }
    // s = 0: isotropic.
    assert!((spreading_density(0.0, 1.0) - 1.0 / (2.0 * PI)).abs() < 1e-15);
}

#[test]
fn finite_depth_wavenumber_solves_the_dispersion_relation() {
    let g = 9.81;
    for depth in [0.5, 2.0, 10.0, 30.0, 100.0, 1000.0] {
        let water = Water::new(1025.0, depth).unwrap();
        for omega in [0.01, 0.1, 0.3, 0.5, 1.0, 2.0, 5.0, 20.0] {
            let k = wavenumber(omega, &water).unwrap();
            let residual = g * k * (k * depth).tanh() - omega * omega;
            assert!(
                residual.abs() <= 1e-13 * omega * omega,
                "h {depth} w {omega}: k {k} residual {residual}"
            );
        }
    }
    let deep = Water::default();
    let w = 0.8;
    assert_eq!(wavenumber(w, &deep).unwrap(), w * w / g);
    // Deep limit of the finite-depth solution.
    let k = wavenumber(w, &Water::new(1025.0, 500.0).unwrap()).unwrap();
    assert!((k - w * w / g).abs() < 1e-14);
    // Shallow limit k -> w / sqrt(g h).
    let h = 1.0;
    let k = wavenumber(0.01, &Water::new(1025.0, h).unwrap()).unwrap();
    assert!((k / (0.01 / (g * h).sqrt()) - 1.0).abs() < 1e-5);
}

#[test]
fn wavenumber_rejects_bad_input() {
    let e = wavenumber(-1.0, &Water::default()).unwrap_err();
    assert!(e.to_string().contains("wave.omega"));
    let water = Water {
        depth_m: f64::NAN,
        ..Default::default()
    };
    let e = wavenumber(1.0, &water).unwrap_err();
    assert!(e.to_string().contains("water.depth"));
}
