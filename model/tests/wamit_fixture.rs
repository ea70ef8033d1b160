//! The Capytaine database of the default ship (`Hull::default_ship()`,
//! tests/data/wamit/default_ship, made by `examples/export_mesh.rs` (10 panels per half
//! contour, 3 per station interval: 1200 half / 2400 full panels) +
//! `scripts/capytaine_database.py` with its defaults): physical checks of what the reader
//! produces, including the e^{+i w t} phase convention.

use foilhull_model::dof::{HEAVE, PITCH, ROLL, SWAY};
use foilhull_model::hull::{trapezoid, Hull};
use foilhull_model::hydrodynamics::HydroDatabase;
use foilhull_model::lewis::LewisForm;
use foilhull_model::mesh::parse_gdf;
use foilhull_model::wamit::read_database_with_report;
use foilhull_model::water::Water;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

fn fixture_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/wamit/default_ship")
}

fn database() -> HydroDatabase {
    let (db, report) =
        read_database_with_report(&fixture_dir().join("ship"), &Water::default(), 1.0).unwrap();
    assert!(report.added_mass_infinite_from_file);
    assert!(report.headings_mirrored);
    db
}

fn heading_index(db: &HydroDatabase, deg: f64) -> usize {
    db.headings
        .iter()
        .position(|h| (h.to_degrees() - deg).abs() < 1e-6)
        .unwrap()
}

#[test]
fn fixture_parses_with_the_script_defaults() {
    let db = database();
    assert_eq!(db.omega.len(), 26);
    assert!((db.omega[0] - 0.1).abs() < 1e-6 && (db.omega[25] - 3.0).abs() < 1e-5);
    assert_eq!(db.excitation_omega.len(), 26);
    // 0, 15, ..., 180 given; 195 .. 345 mirrored.
    assert_eq!(db.headings.len(), 24);
    for (k, h) in db.headings.iter().enumerate() {
        assert!((h.to_degrees() - 15.0 * k as f64).abs() < 1e-9);
    }
}

#[test]
fn damping_diagonal_is_positive_and_added_mass_symmetric() {
    let db = database();
    for (w, (a, b)) in db.omega.iter().zip(db.added_mass.iter().zip(&db.damping)) {
        for j in [SWAY, HEAVE, ROLL, PITCH] {
            assert!(b[(j, j)] >= 0.0, "B{j}{j}({w}) = {}", b[(j, j)]);
        }
        assert!(b[(HEAVE, HEAVE)] > 0.0 && b[(PITCH, PITCH)] > 0.0);
        // BEM discretisation breaks the symmetry slightly: measured worst 0.89 % of
        // sqrt(A_ii A_jj) (sway-roll at 3 rad/s) without surge; the surge couplings (surge
        // added mass is small and least resolved at the pointed ends) reach 3.0 % (surge-heave
        // at 3 rad/s).
        for i in 0..6 {
            for j in 0..i {
                let scale = (a[(i, i)].abs() * a[(j, j)].abs()).sqrt();
                let tolerance = if j == 0 { 0.04 } else { 0.01 };
                assert!(
                    (a[(i, j)] - a[(j, i)]).abs() <= tolerance * scale,
                    "A{i}{j} = {} vs A{j}{i} = {} at w = {w}",
                    a[(i, j)],
                    a[(j, i)]
                );
            }
        }
    }
}

#[test]
fn infinite_frequency_heave_added_mass_is_below_the_strip_theory_sum() {
    // Strip theory with the exact Lewis a33(inf) of each section (lewis.rs) ignores the end
    // effects, which only lower the 3D value; for L/B = 7.5 the 3D reduction is ~10 %.
    let db = database();
    let rho = Water::default().density_kg_m3;
    let hull = Hull::default_ship().unwrap();
    let x: Vec<f64> = hull.sections.iter().map(|s| s.x_m).collect();
    let a33: Vec<f64> = hull
        .sections
        .iter()
        .map(|s| {
            LewisForm::new_clamped(s.beam_m, s.draft_m, s.area_coefficient)
                .map(|f| f.heave_added_mass_infinite(rho))
                .unwrap_or(0.0)
        })
        .collect();
    let strip = trapezoid(&x, &a33);
    let a_inf = db.added_mass_infinite[(HEAVE, HEAVE)];
    println!(
        "A33_inf = {a_inf:.4e}, strip theory {strip:.4e}, ratio {:.3}",
        a_inf / strip
    );
    assert!(a_inf < strip && a_inf > 0.85 * strip);
}

#[test]
fn hydrostatic_heave_stiffness_is_rho_g_awl_of_the_mesh() {
    let db = database();
    let path = fixture_dir().join("default_ship.gdf");
    let mesh = parse_gdf(&std::fs::read_to_string(&path).unwrap(), "default_ship.gdf").unwrap();
    let water = Water::default();
    let c33 = water.density_kg_m3 * water.gravity_m_s2 * mesh.waterplane_area();
    let got = db.hydrostatics[(HEAVE, HEAVE)];
    println!("C33 = {got:.5e}, rho g AWL(mesh) = {c33:.5e}");
    assert!((got - c33).abs() < 1e-3 * c33);
}

#[test]
fn long_waves_give_the_hydrostatic_force_with_zero_phase() {
    let db = database();
    let c33 = db.hydrostatics[(HEAVE, HEAVE)];
    let w = db.excitation_omega[0];
    let (a0, b0) = db.radiation_at(w);
    for deg in [0.0, 90.0, 180.0] {
        let x3 = db.excitation[heading_index(&db, deg)][0][HEAVE];
        println!(
            "w = {w}: beta {deg}: X3/C33 = {:.5} {:+.5}i",
            x3.re / c33,
            x3.im / c33
        );
        assert!((x3.norm() - c33).abs() < 0.03 * c33, "|X3| = {}", x3.norm());
        assert!(x3.arg().abs() < 3f64.to_radians(), "phase {}", x3.arg());
        // The body follows the wave: X3 ~ C33 - w^2 (m + A33) + i w B33 (e^{+i w t}).
        let mass = Hull::default_ship().unwrap().mass.mass_kg;
        let expected = c33 - w * w * (mass + a0[(HEAVE, HEAVE)]);
        assert!((x3.re - expected).abs() < 0.01 * c33);
        println!(
            "  Im X3 = {:.4e}, w B33 = {:.4e}",
            x3.im,
            w * b0[(HEAVE, HEAVE)]
        );
    }
    // The damping term i w B33 is exact in beam seas and on average over head and following
    // seas (the odd-in-cos(beta) part cancels); with e^{-i w t} it would be -i w B33.
    let iwb = w * b0[(HEAVE, HEAVE)];
    let im = |deg: f64| db.excitation[heading_index(&db, deg)][0][HEAVE].im;
    assert!(im(90.0) > 0.0, "e^{{+i w t}}: Im X3 must be +w B33 > 0");
    assert!((im(90.0) / iwb - 1.0).abs() < 0.01, "{} vs {iwb}", im(90.0));
    assert!((0.5 * (im(0.0) + im(180.0)) / iwb - 1.0).abs() < 0.01);
    // The odd part is the Froude-Krylov lever of the waterplane: rho g int b e^{-i k x cos b}
    // dx ~ C33 (1 - i k cos(beta) LCF), so (Im X3(0) - Im X3(180)) / 2 = -k C33 LCF (> 0 with
    // the default ship's LCF = -1.15 m; e^{-i w t} would flip it). LCF of the mesh from
    // C35 = -C33 (LCF - xG). Measured ratio 1.035: the rest is the 3D diffraction force of
    // order w^2 k int x a33 dx, which this estimate leaves out.
    let k = w * w / Water::default().gravity_m_s2;
    let lcf = -db.hydrostatics[(HEAVE, PITCH)] / c33 + Hull::default_ship().unwrap().mass.xg_m;
    let odd = 0.5 * (im(0.0) - im(180.0));
    println!("odd Im X3 = {odd:.4e}, -k C33 LCF = {:.4e}", -k * c33 * lcf);
    assert!((odd / (-k * c33 * lcf) - 1.0).abs() < 0.05);
}

#[test]
fn long_head_waves_pitch_the_bow_up_on_the_rising_slope() {
    // eta = Re(e^{i(w t + k x)}) in head seas: the slope at midship is -k sin(w t), the pitch
    // (bow down positive) follows -slope = k sin(w t) -> X5 / C55 -> -i k.
    let db = database();
    let g = Water::default().gravity_m_s2;
    let c55 = db.hydrostatics[(PITCH, PITCH)];
    let c53 = db.hydrostatics[(PITCH, HEAVE)];
    let w = db.excitation_omega[0];
    let k = w * w / g;
    let x5 = db.excitation[heading_index(&db, 180.0)][0][PITCH];
    println!(
        "X5 = {:.4e} {:+.4e}i, C53 = {c53:.4e}, -k C55 = {:.4e}",
        x5.re,
        x5.im,
        -k * c55
    );
    assert!((x5.re - c53).abs() < 0.05 * c53.abs());
    assert!((x5.im / (-k * c55) - 1.0).abs() < 0.05);
    // Following seas flip the sign of the slope term.
    let x5f = db.excitation[heading_index(&db, 0.0)][0][PITCH];
    assert!((x5f.im / (k * c55) - 1.0).abs() < 0.05);
}

#[test]
fn haskind_relation_links_damping_and_excitation() {
    // Deep water: B_jj = w^3 / (4 pi rho g^3) int_0^{2 pi} |X_j|^2 d beta (notes section 3),
    // periodic trapezoid over the 24 (mirrored) headings. Measured: within 2.9 % up to
    // 2.2 rad/s (worst: pitch at 2.2 rad/s); at 2.4 rad/s (kL = 29) the 15 deg heading step
    // gives 13 % on heave, so the check stops at 2.2 rad/s.
    let db = database();
    let water = Water::default();
    let (rho, g) = (water.density_kg_m3, water.gravity_m_s2);
    let dbeta = 2.0 * PI / db.headings.len() as f64;
    for (f, &w) in db.excitation_omega.iter().enumerate() {
        if !(0.3..=2.2).contains(&w) {
            continue;
        }
        let (_, b) = db.radiation_at(w);
        for j in [HEAVE, PITCH] {
            let integral: f64 = db
                .excitation
                .iter()
                .map(|row| row[f][j].norm_sqr())
                .sum::<f64>()
                * dbeta;
            let haskind = w.powi(3) / (4.0 * PI * rho * g.powi(3)) * integral;
            println!(
                "w = {w:.2}: B{j}{j} = {:.4e}, Haskind {haskind:.4e}",
                b[(j, j)]
            );
            assert!((haskind / b[(j, j)] - 1.0).abs() < 0.05);
        }
    }
}
