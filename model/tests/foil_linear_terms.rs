//! Linear wing terms (core seed eqs. 14-35) checked against independent numbers: the seed's
//! closed forms and its |delta a33| = 2898 kg, exact Theodorsen values (foil-notes), the
//! alternative Sears form, zero terms for chi = 0 or no area, feathering (w = 1), positive
//! damping, the long-wave limit, positive mean thrust scaling with amplitude squared.

mod common;

use common::*;
use foilhull_model::foil_linear::*;
use foilhull_model::frequency_domain::rao;
use foilhull_model::ship::ShipDefinition;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::sync::OnceLock;

fn ship() -> &'static ShipDefinition {
    static SHIP: OnceLock<ShipDefinition> = OnceLock::new();
    SHIP.get_or_init(|| default_ship(SEED_SPEED_M_S))
}

fn encounter(def: &ShipDefinition, omega: f64) -> f64 {
    omega + omega * omega / 9.81 * def.speed_m_s
}

#[test]
fn theodorsen_matches_tabulated_values_and_sears_its_bessel_form() {
    for (k, re, im) in [
        (0.1, 0.8319, -0.1723),
        (0.5, 0.5979, -0.1507),
        (1.0, 0.5394, -0.1003),
    ] {
        let c = theodorsen(k).unwrap();
        println!("k = {k}: C = {c:.5}");
        assert!(
            (c.re - re).abs() < 1e-4 && (c.im - im).abs() < 1e-4,
            "C({k}) = {c}"
        );
    }
    for k in [0.01, 0.1, 0.3, 1.0, 3.0] {
        // Sears S(k) = (J0 - i J1) C(k) + i J1 (independent form).
        let (j0, j1) = (series_j0(k), series_j1(k));
        let expected = Complex64::new(j0, -j1) * theodorsen(k).unwrap() + Complex64::new(0.0, j1);
        let s = sears(k).unwrap();
        assert!((s - expected).norm() < 1e-10, "S({k}) = {s} vs {expected}");
    }
    assert_eq!(theodorsen(0.0).unwrap(), Complex64::new(1.0, 0.0));
    assert!(theodorsen(f64::NAN).is_err() && sears(-1.0).is_err());
}

// J0, J1 by their power series (independent of the library's libm path).
fn series_j0(x: f64) -> f64 {
    bessel_series(0, x)
}
fn series_j1(x: f64) -> f64 {
    bessel_series(1, x)
}
fn bessel_series(n: i32, x: f64) -> f64 {
    // (x/2)^n / n! for n = 0, 1.
    let mut term = (0.5 * x).powi(n);
    let mut sum = term;
    for m in 1..60 {
        term *= -(0.25 * x * x) / (m as f64 * (m + n) as f64);
        sum += term;
    }
    sum
}

#[test]
fn seed_wing_added_mass_is_2898_kg_and_g_follows_eq_18() {
    let def = ship();
    let wing = LinearWing::seed_horizontal();
    assert!((wing.area_m2() - 4.5).abs() < 1e-12 && (wing.aspect_ratio() - 8.0).abs() < 1e-12);
    let c = seed_horizontal_coefficients(def, &wing).unwrap();
    let u = def.speed_m_s;
    let g = PI * 1025.0 * u * u * 4.5 * 8.0 / 10.0;
    assert!((c.g - g).abs() < 1e-9 * g);
    // |delta a33| = G cR / (4 U^2) = 2898 kg (seed section 4.1), independent of U.
    println!("delta a33 = {:.1} kg", c.a33);
    assert!((c.a33 - 2898.0).abs() < 1.0, "a33 = {}", c.a33);
}

#[test]
fn strip_assembly_reproduces_the_seed_closed_forms_in_head_seas() {
    let def = ship();
    let wing = LinearWing::seed_horizontal();
    let c = seed_horizontal_coefficients(def, &wing).unwrap();
    let opt = LinearFoilOptions::seed();
    for lol in [0.6, 1.0, 2.0] {
        let w = omega_for(lol, def.hull.length_m);
        let we = encounter(def, w);
        let (dz, xb) = wing_terms(def, &[wing], &opt, w, PI).unwrap();
        let z = |a: f64, b: f64, cc: f64| Complex64::new(-we * we * a + cc, we * b);
        let expect = [
            ((1, 1), z(c.a33, c.b33, 0.0)),
            ((1, 3), z(c.a35, c.b35, c.c35)),
            ((3, 1), z(c.a53, c.b53, 0.0)),
            ((3, 3), z(c.a55, c.b55, c.c55)),
        ];
        for ((i, j), e) in expect {
            let got = dz[(i, j)];
            println!("lambda/L {lol}: dZ[{i}{j}] = {got:.4e}, seed {e:.4e}");
            assert!((got - e).norm() < 1e-9 * e.norm(), "dZ[{i}{j}]");
        }
        // No sway terms; roll couples to heave and pitch only through sum y = 0 (symmetry).
        for (i, j) in [
            (0, 0),
            (0, 1),
            (1, 0),
            (0, 2),
            (1, 2),
            (2, 1),
            (2, 3),
            (3, 2),
        ] {
            assert!(dz[(i, j)].norm() < 1e-9 * dz[(1, 1)].norm(), "dZ[{i}{j}]");
        }
        // Roll damping of the spanwise strips: G/(U S) int c y^2 dy (no control: ref y = 0);
        // c = 1 - |y|/6 on |y| <= 3: int c y^2 dy = 2 (9 - 81/24) = 11.25 m^4.
        let b44 = c.g / (def.speed_m_s * 4.5) * 11.25;
        assert!((dz[(2, 2)].im / we - b44).abs() < 1e-3 * b44);
        // X_B of eq. 22: G (1 - w)(i w0/U) exp(-k d + i k x) (head seas, x from midship).
        let k = w * w / 9.81;
        let x3 = Complex64::new(0.0, c.g * 0.5 * w / def.speed_m_s)
            * Complex64::from_polar((-k * 3.6).exp(), k * wing.x_m);
        assert!((xb[1] - x3).norm() < 1e-9 * x3.norm());
        assert!((xb[3] + x3 * c.x_wing_m).norm() < 1e-9 * x3.norm() * c.x_wing_m);
    }
}

#[test]
fn no_lift_means_the_bare_hull_rao_exactly() {
    let def = ship();
    let mut no_chi = LinearWing::seed_horizontal();
    no_chi.chi = 0.0;
    let mut no_area = LinearWing::seed_vertical();
    no_area.chord_root_m = 0.0;
    no_area.chord_tip_m = 0.0;
    for opt in [
        LinearFoilOptions::default(),
        LinearFoilOptions {
            unsteady: UnsteadyModel::Exact,
            ..Default::default()
        },
    ] {
        for beta in [PI, 150f64.to_radians(), 0.5 * PI, 0.2] {
            for w in [0.4, 0.8, 1.3] {
                let bare = rao(def, w, beta).unwrap();
                let with = rao_with_wings(def, &[no_chi, no_area], &opt, w, beta).unwrap();
                assert_eq!(with.rao, bare);
                assert!(with.wings.iter().all(|r| r.mean_thrust_n_per_m2 == 0.0));
            }
        }
    }
}

#[test]
fn feathering_wing_has_no_circulatory_damping() {
    let def = ship();
    let mut wing = LinearWing::seed_horizontal();
    wing.pitch_control_w = 1.0;
    let w = 0.9;
    let (dz, _) = wing_terms(def, &[wing], &LinearFoilOptions::seed(), w, PI).unwrap();
    let g = wing.lift_gain_g(1025.0, def.speed_m_s);
    // Heave and pitch (the control references the pivot section, so spanwise roll
    // velocities are not feathered).
    for i in [1, 3] {
        for j in [1, 3] {
            assert!(
                dz[(i, j)].im.abs() < 1e-12 * g,
                "Im dZ[{i}{j}] = {}",
                dz[(i, j)].im
            );
        }
    }
    // The incidence (stiffness) term remains: Re dZ35 = delta c35 - w_e^2 delta a35, c35 = G.
    let c = seed_horizontal_coefficients(def, &wing).unwrap();
    let we = encounter(def, w);
    assert!((dz[(1, 3)].re - (g - we * we * c.a35)).abs() < 1e-9 * g);
}

#[test]
fn wing_damping_is_positive_semi_definite_for_w_below_one() {
    let def = ship();
    for wctrl in [0.0, 0.25, 0.5, 0.75, 0.99] {
        let mut h = LinearWing::seed_horizontal();
        h.pitch_control_w = wctrl;
        let mut v = LinearWing::seed_vertical();
        v.pitch_control_w = 0.0;
        for w in [0.5, 1.0] {
            let we = encounter(def, w);
            let (dz, _) = wing_terms(def, &[h, v], &LinearFoilOptions::seed(), w, PI).unwrap();
            // Symmetric part of the damping Im(dZ)/w_e in (heave, pitch) and (sway, roll).
            for (p, q) in [(1, 3), (0, 2)] {
                let b = |i: usize, j: usize| dz[(i, j)].im / we;
                let (bpp, bqq, bpq) = (b(p, p), b(q, q), 0.5 * (b(p, q) + b(q, p)));
                let det = bpp * bqq - bpq * bpq;
                assert!(bpp > 0.0 && bqq > 0.0, "w = {wctrl}: diagonal {bpp} {bqq}");
                assert!(det >= -1e-9 * bpp * bqq, "w = {wctrl}: det {det}");
            }
        }
    }
}

#[test]
fn long_waves_are_unaffected() {
    let def = ship();
    let l = def.hull.length_m;
    let mut fixed = LinearWing::seed_horizontal();
    fixed.pitch_control_w = 0.0;
    let active = LinearWing::seed_horizontal();
    let mut previous = (f64::INFINITY, f64::INFINITY);
    for lol in [10.0, 20.0, 40.0] {
        let w = omega_for(lol, l);
        let k = w * w / 9.81;
        let bare = rao(def, w, PI).unwrap().motion;
        let fx = rao_with_wings(def, &[fixed], &LinearFoilOptions::default(), w, PI).unwrap();
        let ac = rao_with_wings(def, &[active], &LinearFoilOptions::default(), w, PI).unwrap();
        let d_heave = (ac.rao.motion[1] - bare[1]).norm() / bare[1].norm();
        let d_pitch = (fx.rao.motion[3] - bare[3]).norm() / bare[3].norm();
        let d_pitch_active = (ac.rao.motion[3] - bare[3]).norm() / bare[3].norm();
        println!(
            "lambda/L {lol}: heave/A {:.4} (w=0.5 diff {d_heave:.2e}), pitch/kA {:.4} (w=0 diff {d_pitch:.2e}, w=0.5 diff {d_pitch_active:.2e})",
            ac.rao.motion[1].norm(),
            fx.rao.motion[3].norm() / k
        );
        assert!((ac.rao.motion[1].norm() - 1.0).abs() < 0.02);
        assert!(d_heave < 0.01 && d_pitch < 0.01);
        assert!(
            d_heave < previous.0 && d_pitch < previous.1,
            "the wing's effect must vanish"
        );
        previous = (d_heave, d_pitch);
    }
}

#[test]
fn exact_unsteady_model_tends_to_quasi_steady_at_low_frequency() {
    let def = ship();
    let wing = LinearWing::seed_horizontal();
    let exact = LinearFoilOptions {
        unsteady: UnsteadyModel::Exact,
        ..LinearFoilOptions::seed()
    };
    let mut previous = f64::INFINITY;
    for w in [0.2, 0.05, 0.01, 0.002] {
        let (zq, _) = wing_terms(def, &[wing], &LinearFoilOptions::seed(), w, PI).unwrap();
        let (ze, _) = wing_terms(def, &[wing], &exact, w, PI).unwrap();
        let rel = (ze[(1, 3)] - zq[(1, 3)]).norm() / zq[(1, 3)].norm();
        println!("w = {w}: relative difference of dZ35 exact vs C = 1: {rel:.2e}");
        assert!(rel < previous);
        previous = rel;
    }
    assert!(previous < 0.01);
}

#[test]
fn mean_thrust_is_positive_and_scales_with_amplitude_squared() {
    let def = ship();
    let wing = LinearWing::seed_horizontal();
    // Absolute pitch reference (seed eq. 3), inflow-normal lift: T = K (1 - w)|eps|^2 / 2 > 0
    // at every wavelength; the hull reference (eq. 13) at the seed's w = 0.5 up to
    // lambda/L = 2.5 (longer waves: negative, see the module doc).
    let cases = [
        (
            PitchReference::Absolute,
            ThrustDirection::InflowNormal,
            vec![0.25, 0.5, 0.75, 0.95],
            vec![0.3, 0.5, 1.0, 1.5, 2.5, 5.0, 10.0],
        ),
        (
            PitchReference::Hull,
            ThrustDirection::InflowNormal,
            vec![0.25, 0.5],
            vec![0.5, 1.0, 1.5, 2.5],
        ),
        (
            PitchReference::Hull,
            ThrustDirection::ChordNormal,
            vec![0.25, 0.5],
            vec![0.5, 1.0, 1.5, 2.5],
        ),
    ];
    for (pitch_reference, thrust, ws, lols) in cases {
        let opt = LinearFoilOptions {
            thrust,
            pitch_reference,
            ..Default::default()
        };
        for &wctrl in &ws {
            let mut wg = wing;
            wg.pitch_control_w = wctrl;
            for &lol in &lols {
                let w = omega_for(lol, def.hull.length_m);
                let r = rao_with_wings(def, &[wg], &opt, w, PI).unwrap();
                let t = r.wings[0].mean_thrust_n_per_m2;
                assert!(
                    t > 0.0,
                    "{pitch_reference:?} {thrust:?} w={wctrl} lambda/L={lol}: {t}"
                );
            }
        }
    }
    let omegas: Vec<f64> = (0..40).map(|i| 0.3 + 0.04 * i as f64).collect();
    let sea = |hs: f64| {
        let s = foilhull_model::waves::Spectrum::Bretschneider {
            hs_m: hs,
            tp_s: 9.0,
        };
        sea_statistics(
            def,
            &[wing],
            &LinearFoilOptions::default(),
            s.density_fn(),
            PI,
            &omegas,
        )
        .unwrap()
        .wings[0]
            .mean_thrust_n
    };
    let (t1, t2) = (sea(1.5), sea(3.0));
    println!("mean thrust Hs 1.5 m: {t1:.1} N, Hs 3 m: {t2:.1} N");
    assert!(t1 > 0.0 && ((t2 / t1) - 4.0).abs() < 1e-9);
}

#[test]
fn vertical_wing_matches_the_seed_coefficients_of_eq_33() {
    let def = ship();
    let wing = LinearWing::seed_vertical();
    let w = 0.7;
    let beta = 0.5 * PI;
    let we = w; // beam seas
    let (dz, _) = wing_terms(def, &[wing], &LinearFoilOptions::seed(), w, beta).unwrap();
    // Closed-form span integrals with the linear chord c(z), z relative to G.
    let zg = def.hull.mass.zg_m;
    let (z0, s, cr, ct) = (
        wing.z_m - zg,
        wing.span_m,
        wing.chord_root_m,
        wing.chord_tip_m,
    );
    // z = z0 - t, c = cr + (ct - cr) t/s, t in [0, s]: int t^n c dt.
    let m =
        |n: i32| cr * s.powi(n + 1) / (n + 1) as f64 + (ct - cr) * s.powi(n + 1) / (n + 2) as f64;
    let int_c = m(0);
    let int_zc = z0 * m(0) - m(1);
    let int_z2c = z0 * z0 * m(0) - 2.0 * z0 * m(1) + m(2);
    let zmid = z0 - 0.5 * s;
    let wc = wing.pitch_control_w;
    let gamma = PI * 1025.0 * def.speed_m_s * wing.finite_span_factor();
    let gs = -gamma * (1.0 - wc) * int_c;
    let gr = gamma * (int_zc - wc * zmid * int_c);
    let ms = gamma * (1.0 - wc) * int_zc;
    let mr = -gamma * (int_z2c - wc * zmid * int_zc);
    for ((i, j), b) in [((0, 0), -gs), ((0, 2), -gr), ((2, 0), -ms), ((2, 2), -mr)] {
        let got = dz[(i, j)].im / we;
        println!("delta b[{i}{j}] = {got:.5e}, eq. 34: {b:.5e}");
        assert!((got - b).abs() < 1e-3 * b.abs(), "b[{i}{j}]");
    }
}

#[test]
fn bad_wings_and_options_are_rejected() {
    let def = ship();
    let mut wing = LinearWing::seed_horizontal();
    wing.pitch_control_w = f64::NAN;
    assert!(rao_with_wings(def, &[wing], &Default::default(), 0.8, PI).is_err());
    wing = LinearWing::seed_vertical();
    wing.span_m = -1.0;
    let e = rao_with_wings(def, &[wing], &Default::default(), 0.8, PI).unwrap_err();
    assert!(e.to_string().contains("foil.span"));
    let opt = LinearFoilOptions {
        strips: 0,
        ..Default::default()
    };
    assert!(rao_with_wings(def, &[LinearWing::seed_vertical()], &opt, 0.8, PI).is_err());
    let still = default_ship(0.0);
    assert!(rao_with_wings(
        &still,
        &[LinearWing::seed_vertical()],
        &Default::default(),
        0.8,
        PI
    )
    .is_err());
}
