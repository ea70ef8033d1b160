//! Strip theory (strip.rs) on test hulls: analytic hydrostatics of a prism of semicircles,
//! 2D limits, long-wave motion limits, symmetry, Haskind/energy relation.

use foilhull_model::dof::{HEAVE, PITCH, ROLL, SURGE, SWAY, YAW};
use foilhull_model::hull::{Hull, MassProperties, Section};
use foilhull_model::hydrodynamics::HydroDatabase;
use foilhull_model::lewis::LewisForm;
use foilhull_model::section::section_coefficients;
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::water::Water;
use nalgebra::{Matrix6, Vector6};
use num_complex::Complex64;
use std::f64::consts::PI;

const RHO: f64 = 1025.0;
const G: f64 = 9.81;

/// A prism of identical semicircles of radius r, length l, n stations.
fn semicircle_prism(r: f64, l: f64, n: usize, zg: f64) -> Hull {
    let sections = (0..n)
        .map(|i| Section {
            x_m: -0.5 * l + l * i as f64 / (n - 1) as f64,
            beam_m: 2.0 * r,
            draft_m: r,
            area_coefficient: PI / 4.0,
        })
        .collect();
    let mass = RHO * 0.5 * PI * r * r * l;
    Hull {
        name: "semicircle prism".into(),
        length_m: l,
        sections,
        mass: MassProperties {
            mass_kg: mass,
            xg_m: 0.0,
            zg_m: zg,
            rxx_m: 0.4 * r,
            ryy_m: 0.29 * l,
            rzz_m: 0.29 * l,
        },
    }
}

/// Ship-like hull close to the seed ship: L 50, B 6.7, T 2.8, parabolic waterline
/// b = B (1 - (2x/L)^2), constant draft, sigma = 0.8 (Cb = 0.533, V = 500 m3).
fn seed_like_ship(n: usize) -> Hull {
    let (l, b, t) = (50.0, 6.7, 2.8);
    let sections = (0..n)
        .map(|i| {
            let x = -0.5 * l + l * i as f64 / (n - 1) as f64;
            let beam = (b * (1.0 - (2.0 * x / l).powi(2))).max(0.0);
            Section {
                x_m: x,
                beam_m: if i == 0 || i == n - 1 { 0.0 } else { beam },
                draft_m: t,
                area_coefficient: 0.8,
            }
        })
        .collect();
    Hull {
        name: "seed-like ship".into(),
        length_m: l,
        sections,
        mass: MassProperties {
            mass_kg: 512.5e3,
            xg_m: -0.266,
            zg_m: -1.0,
            rxx_m: 0.32 * b,
            ryy_m: 0.23 * l,
            rzz_m: 0.25 * l,
        },
    }
}

fn mass_matrix(h: &Hull) -> Matrix6<f64> {
    let m = h.mass.mass_kg;
    Matrix6::from_diagonal(&Vector6::new(
        m,
        m,
        m,
        m * h.mass.rxx_m.powi(2),
        m * h.mass.ryy_m.powi(2),
        m * h.mass.rzz_m.powi(2),
    ))
}

/// Motion RAOs of the zero-speed database at frequency index iw (radiation grid must equal
/// the excitation grid), heading index ib.
fn rao(db: &HydroDatabase, h: &Hull, omega: f64, heading: f64) -> Vector6<Complex64> {
    let (a, b) = db.radiation_at(omega);
    let m = mass_matrix(h);
    let c = db.hydrostatics;
    let z = (m + a).map(|v| Complex64::new(-omega * omega * v, 0.0))
        + b.map(|v| Complex64::new(0.0, omega * v))
        + c.map(|v| Complex64::new(v, 0.0));
    let x = db.excitation_at(omega, heading);
    z.lu().solve(&x).expect("regular system")
}

fn options(omega: Vec<f64>, headings_deg: &[f64], speed: f64) -> StripOptions {
    StripOptions {
        excitation_omega: omega.clone(),
        omega,
        headings: headings_deg.iter().map(|d| d.to_radians()).collect(),
        speed_m_s: speed,
        water: Water::default(),
    }
}

#[test]
fn prism_hydrostatics_are_analytic() {
    let (r, l, zg) = (1.0, 50.0, -0.2);
    let hull = semicircle_prism(r, l, 101, zg);
    let db = hydro_database(&hull, &options(vec![0.5, 1.0], &[0.0], 0.0)).unwrap();
    let c = db.hydrostatics;
    let rg = RHO * G;
    let vol = 0.5 * PI * r * r * l;
    let zb = -4.0 * r / (3.0 * PI);
    assert!((c[(HEAVE, HEAVE)] / (rg * 2.0 * r * l) - 1.0).abs() < 1e-12);
    assert!(c[(HEAVE, PITCH)].abs() < 1e-6 * c[(HEAVE, HEAVE)]);
    let c44 = rg * ((2.0 * r).powi(3) / 12.0 * l + vol * (zb - zg));
    assert!(
        (c[(ROLL, ROLL)] / c44 - 1.0).abs() < 1e-5,
        "{} vs {c44}",
        c[(ROLL, ROLL)]
    );
    // int x^2 dx by the trapezoidal rule is exactly l^3/12 + l h^2/6 (error term f''/12).
    let h = l / 100.0;
    let c55 = rg * (2.0 * r * (l.powi(3) / 12.0 + l * h * h / 6.0) + vol * (zb - zg));
    let c55_exact = rg * (2.0 * r * l.powi(3) / 12.0 + vol * (zb - zg));
    assert!(
        (c[(PITCH, PITCH)] / c55 - 1.0).abs() < 1e-6,
        "{} vs {c55}",
        c[(PITCH, PITCH)]
    );
    assert!((c[(PITCH, PITCH)] / c55_exact - 1.0).abs() < 3e-4);
}

#[test]
fn prism_radiation_is_length_times_the_2d_coefficients() {
    let (r, l, zg) = (1.0, 50.0, -0.3);
    let hull = semicircle_prism(r, l, 51, zg);
    let w = 2.2;
    let db = hydro_database(&hull, &options(vec![1.0, w], &[90.0], 0.0)).unwrap();
    let f = LewisForm::new(2.0 * r, r, PI / 4.0).unwrap();
    let c = section_coefficients(&f, w, &Water::default()).unwrap();
    let (a, b) = (db.added_mass[1], db.damping[1]);
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y.abs().max(1.0);
    assert!(close(a[(HEAVE, HEAVE)], l * c.a33));
    assert!(close(b[(HEAVE, HEAVE)], l * c.b33));
    assert!(close(a[(SWAY, SWAY)], l * c.a22));
    // Roll about G = roll about O plus zG times sway: a44G = a44 + 2 zG a24 + zG^2 a22.
    assert!(close(
        a[(ROLL, ROLL)],
        l * (c.a44 + 2.0 * zg * c.a24 + zg * zg * c.a22)
    ));
    assert!(close(a[(SWAY, ROLL)], l * (c.a24 + zg * c.a22)));
    // Zero speed: symmetric matrices; fore-aft symmetric prism: no heave-pitch coupling.
    for m in [a, b] {
        assert!((m - m.transpose()).abs().max() <= 1e-9 * m.abs().max());
    }
    assert!(a[(HEAVE, PITCH)].abs() < 1e-9 * a[(HEAVE, HEAVE)] * l);
}

#[test]
fn beam_sea_section_force_obeys_the_2d_haskind_relation() {
    // A long prism at U = 0 in beam seas: X3 / L is the exact 2D exciting force, which by
    // the 2D Haskind relation has modulus rho g Abar3 / K (Abar3 = heave wave ratio).
    let (r, l) = (1.0, 40.0);
    let hull = semicircle_prism(r, l, 41, 0.0);
    let ws = vec![0.8, 1.5, 2.5, 3.5];
    let db = hydro_database(&hull, &options(ws.clone(), &[90.0], 0.0)).unwrap();
    let f = LewisForm::new(2.0 * r, r, PI / 4.0).unwrap();
    for (i, &w) in ws.iter().enumerate() {
        let k = w * w / G;
        let c = section_coefficients(&f, w, &Water::default()).unwrap();
        let x3 = db.excitation[0][i][HEAVE].norm() / l;
        let x2 = db.excitation[0][i][SWAY].norm() / l;
        let e3 = RHO * G * c.wave_ratio_heave / k;
        let e2 = RHO * G * c.wave_ratio_sway / k;
        println!("w {w}: |X3|/L {x3:.1} vs {e3:.1}, |X2|/L {x2:.1} vs {e2:.1}");
        assert!((x3 / e3 - 1.0).abs() < 2e-3, "heave w = {w}: {x3} vs {e3}");
        assert!((x2 / e2 - 1.0).abs() < 2e-3, "sway w = {w}: {x2} vs {e2}");
    }
}
