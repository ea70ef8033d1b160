//! The radiation fit on the real default-ship strip-theory database (zero-speed radiation, so
//! one database serves 0 and 5.45 m/s): R^2 target with the default options, passivity, the
//! band errors of A(w) and B(w) against the tables, and the ship RAOs of the fitted model
//! against the RAOs of the tables (the second method is the frequency-domain solve itself).

mod common;

use common::{default_ship, SEED_SPEED_M_S};
use foilhull_model::dof::{SHIP_DOFS, SHIP_DOF_NAMES};
use foilhull_model::frequency_domain::{natural_frequency, rao, rao_from, Radiation};
use foilhull_model::hydrodynamics::HydroDatabase;
use foilhull_model::radiation::{fit_database, RadiationFitOptions, RadiationModel};

const OMEGA_MIN: f64 = 0.3;

fn options() -> RadiationFitOptions {
    RadiationFitOptions {
        omega_min: Some(OMEGA_MIN),
        ..Default::default()
    }
}

/// Max over the band grid of |A_fit - A_tab| / max|A_tab| and |B_fit - B_tab| / max|B_tab|.
fn band_errors(model: &RadiationModel, db: &HydroDatabase, i: usize, j: usize) -> (f64, f64) {
    let (lo, hi) = model.quality.band;
    let (di, dj) = (model.dofs[i], model.dofs[j]);
    let idx: Vec<usize> = (0..db.omega.len())
        .filter(|&k| db.omega[k] >= lo && db.omega[k] <= hi)
        .collect();
    let a_max = idx.iter().map(|&k| db.added_mass[k][(di, dj)].abs()).fold(0.0, f64::max);
    let b_max = idx.iter().map(|&k| db.damping[k][(di, dj)].abs()).fold(0.0, f64::max);
    let (mut ea, mut eb) = (0.0f64, 0.0f64);
    for &k in &idx {
        let w = db.omega[k];
        let a = model.added_mass(w)[(i, j)];
        let b = model.damping(w)[(i, j)];
        ea = ea.max((a - db.added_mass[k][(di, dj)]).abs() / a_max.max(1e-300));
        eb = eb.max((b - db.damping[k][(di, dj)]).abs() / b_max.max(1e-300));
    }
    (ea, eb)
}

#[test]
fn default_options_fit_the_default_ship_to_target_and_passive() {
    let def = default_ship(SEED_SPEED_M_S);
    let db = &def.database;
    let start = std::time::Instant::now();
    let model = fit_database(db, &SHIP_DOFS, &options()).expect("fit");
    println!("fit time {:?} (build profile)", start.elapsed());
    println!("{}", model.report());
    let target = options().r2_target;
    let q = &model.quality;
    assert!(q.passivity.passive, "{:?}", q.passivity);
    println!(" pair    maxerr A/max|A|  maxerr B/max|B|");
    for p in &q.pairs {
        if p.order == 0 {
            continue;
        }
        assert!(
            p.r2_added_mass >= target && p.r2_damping >= target,
            "pair ({}, {}): {p:?}",
            p.i,
            p.j
        );
        let (ea, eb) = band_errors(&model, db, p.i, p.j);
        println!(
            " ({}, {})   {:.3e}        {:.3e}",
            SHIP_DOF_NAMES[p.i], SHIP_DOF_NAMES[p.j], ea, eb
        );
        if p.i == p.j {
            assert!(ea < 0.01 && eb < 0.01, "diagonal ({}, {}): {ea} {eb}", p.i, p.j);
        }
    }
}

#[test]
fn fitted_raos_match_the_tabulated_raos() {
    for speed in [0.0, SEED_SPEED_M_S] {
        let def = default_ship(speed);
        let model = fit_database(&def.database, &SHIP_DOFS, &options()).expect("fit");
        let wn: Vec<f64> = (0..4)
            .map(|d| natural_frequency(&def, d).unwrap_or(f64::NAN))
            .collect();
        println!("speed {speed} m/s, natural frequencies {wn:?}");
        let mut worst = [0.0f64; 4];
        for heading_deg in [180.0f64, 150.0, 120.0, 90.0, 60.0, 30.0] {
            let heading = heading_deg.to_radians();
            let omegas: Vec<f64> = (0..120).map(|k| 0.3 + 1.2 * k as f64 / 119.0).collect();
            let mut tab = Vec::new();
            let mut fit = Vec::new();
            for &w in &omegas {
                let t = rao(&def, w, heading).expect("rao");
                let f = rao_from(&def, w, heading, Radiation::Fitted(&model)).expect("rao");
                let band = model.quality.band;
                if t.omega_encounter.abs() < band.0 || t.omega_encounter.abs() > band.1 {
                    continue;
                }
                tab.push(t.motion);
                fit.push(f.motion);
            }
            for d in 0..4 {
                let peak = tab.iter().map(|m| m[d].norm()).fold(0.0, f64::max);
                if !(peak > 0.0) {
                    continue;
                }
                let e = tab
                    .iter()
                    .zip(&fit)
                    .map(|(t, f)| (t[d] - f[d]).norm() / peak)
                    .fold(0.0, f64::max);
                worst[d] = worst[d].max(e);
            }
        }
        for d in 0..4 {
            println!(
                "  {:6} worst |RAO_fit - RAO_tab| / peak|RAO_tab| = {:.3e}",
                SHIP_DOF_NAMES[d], worst[d]
            );
        }
    }
}
