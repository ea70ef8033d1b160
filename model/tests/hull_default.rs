//! The default (seed) ship fitted to its particulars: hydrostatics against the seed values
//! (Belibassakis & Politis 2013, section 2.4) and the notes' restoring and inertia numbers.
//! Run with `--nocapture` to see the measured values.

use foilhull_model::dof::{HEAVE, PITCH, ROLL, SURGE, SWAY, YAW};
use foilhull_model::hull::{Hull, MainParticulars};
use foilhull_model::lewis::{sigma_limits, LewisForm};
use foilhull_model::water::Water;
use std::f64::consts::PI;

fn check_rel(name: &str, measured: f64, target: f64, tol: f64) {
    let err = (measured - target) / target;
    println!("{name:>10}: {measured:>14.6} target {target:>14.6} rel error {err:+.3e}");
    assert!(err.abs() <= tol, "{name}: {measured} vs {target}");
}

fn check_abs(name: &str, measured: f64, target: f64, tol: f64) {
    let err = measured - target;
    println!("{name:>10}: {measured:>14.6} target {target:>14.6} abs error {err:+.3e}");
    assert!(err.abs() <= tol, "{name}: {measured} vs {target}");
}

#[test]
fn default_ship_hydrostatics_hit_the_seed_values() {
    let hull = Hull::default_ship().unwrap();
    let h = hull.hydrostatics(&Water::default());
    assert!((21..=41).contains(&hull.sections.len()));
    check_rel("volume", h.volume_m3, 500.0, 0.02);
    check_rel("AWL", h.awl_m2, 225.0, 0.02);
    check_abs("LCF", h.lcf_m, -1.15, 0.05);
    check_abs("LCB", h.lcb_m, -0.266, 0.05);
    check_rel("KB", h.kb_m, 1.55, 0.02);
    check_rel("BML", h.bml_m, 57.6, 0.02);
    check_rel("IL", h.il_m4, 28_800.0, 0.02);
    check_rel("BM", h.bm_m, 1.15, 0.02);
    check_abs("GM", h.gm_m, 0.90, 0.02);
    check_rel("Cb", h.block_coefficient, 0.533, 0.02);
    println!(
        "  Cm {:.4}, wetted area {:.1} m2 (seed 380), GML about G {:.3} m",
        h.midship_coefficient, h.wetted_area_m2, h.gml_m
    );
    // Loading: mass = rho V, xG = LCB, KG = 1.80 m.
    check_rel("mass", hull.mass.mass_kg, 512_500.0, 0.02);
    assert!((hull.mass.xg_m - h.lcb_m).abs() < 1e-12);
    assert!((hull.mass.zg_m - (1.80 - 2.80)).abs() < 1e-12);
}

#[test]
fn default_ship_restoring_and_inertia_match_the_notes() {
    let hull = Hull::default_ship().unwrap();
    let h = hull.hydrostatics(&Water::default());
    let c = h.restoring;
    let m = hull.mass_matrix();
    check_rel("C33", c[(HEAVE, HEAVE)], 2.262e6, 0.02);
    check_rel("C44", c[(ROLL, ROLL)], 4.520e6, 0.02);
    check_rel("C55", c[(PITCH, PITCH)], 2.893e8, 0.02);
    check_rel("I44", m[(ROLL, ROLL)], 2.354e6, 0.02);
    check_rel("I55", m[(PITCH, PITCH)], 6.771e7, 0.02);
    // Notes section 6: hydrostatic periods without added mass.
    let period = |i: usize| 2.0 * PI * (m[(i, i)] / c[(i, i)]).sqrt();
    check_abs("T heave", period(HEAVE), 2.99, 0.02);
    check_abs("T pitch", period(PITCH), 3.04, 0.02);
    check_abs("T roll", period(ROLL), 4.53, 0.02);
    // No restoring in surge, sway, yaw; heave-pitch coupling symmetric.
    for i in [SURGE, SWAY, YAW] {
        for j in 0..6 {
            assert_eq!(c[(i, j)], 0.0, "C{}{}", i + 1, j + 1);
        }
    }
    assert_eq!(c[(HEAVE, PITCH)], c[(PITCH, HEAVE)]);
    // LCF aft of G: bow-down pitch raises the waterplane centroid, the buoyancy drops: C35 > 0.
    assert!(h.lcf_m < hull.mass.xg_m && c[(HEAVE, PITCH)] > 0.0);
    assert!(m[(SURGE, SURGE)] == hull.mass.mass_kg && m[(YAW, YAW)] == m[(PITCH, PITCH)]);
}

#[test]
fn default_ship_sections_are_valid_lewis_forms_from_a_smooth_fit() {
    let hull = Hull::default_ship().unwrap();
    let n = hull.sections.len();
    // Pointed ends carry no force; every other section is an exact Lewis form.
    assert!(hull.sections[0].beam_m == 0.0 && hull.sections[n - 1].beam_m == 0.0);
    for s in &hull.sections[1..n - 1] {
        let (lo, hi) = sigma_limits(s.beam_m / (2.0 * s.draft_m));
        assert!(s.area_coefficient > lo && s.area_coefficient < hi, "{s:?}");
        let exact = LewisForm::new(s.beam_m, s.draft_m, s.area_coefficient).unwrap();
        assert_eq!(exact, s.lewis().unwrap(), "clamping changed a section");
    }
    // The beam curve has one maximum equal to B: rises then falls.
    let beams: Vec<f64> = hull.sections.iter().map(|s| s.beam_m).collect();
    let imax = (0..n)
        .max_by(|&a, &b| beams[a].total_cmp(&beams[b]))
        .unwrap();
    assert!(beams[..=imax].windows(2).all(|w| w[1] >= w[0]));
    assert!(beams[imax..].windows(2).all(|w| w[1] <= w[0]));
    assert!(beams[imax] <= 6.70 + 1e-9 && beams[imax] > 6.60);
    // The sections follow from the fitted parameters: refitting on other station counts hits
    // the same targets.
    for stations in [21, 31] {
        let fit = Hull::fit_particulars(&MainParticulars::seed_ship(), stations).unwrap();
        println!(
            "{stations} stations: {} iterations, residual {:.2e}",
            fit.iterations, fit.residual_norm
        );
        assert!(fit.residual_norm < 1e-6);
        assert!((fit.hydrostatics.volume_m3 - 500.0).abs() < 0.01);
    }
}

#[test]
fn particulars_fit_rejects_impossible_targets() {
    let mut p = MainParticulars::seed_ship();
    p.volume_m3 = 700.0; // more than AWL * T = 630 m3
    let e = Hull::fit_particulars(&p, 41).unwrap_err().to_string();
    assert!(e.contains("particulars.volume_m3"), "{e}");
    let mut p = MainParticulars::seed_ship();
    p.beam_m = f64::NAN;
    let e = Hull::fit_particulars(&p, 41).unwrap_err().to_string();
    assert!(e.contains("particulars.beam_m"), "{e}");
    let e = Hull::fit_particulars(&MainParticulars::seed_ship(), 3)
        .unwrap_err()
        .to_string();
    assert!(e.contains("n_sections"), "{e}");
    // A waterplane inertia no pointed waterline of this area can reach: the fit misses it and
    // from_particulars says which target.
    let mut p = MainParticulars::seed_ship();
    p.il_m4 = 60_000.0;
    let mass = Hull::default_ship().unwrap().mass;
    let e = Hull::from_particulars(&p, mass, 41)
        .unwrap_err()
        .to_string();
    println!("{e}");
    assert!(e.contains("particulars."), "{e}");
}
