//! The radiation fit on the real default-ship strip-theory database: the R^2 target with the
//! default options, passivity, the band errors of A(w) and B(w) against the tables, and the
//! ship RAOs of the fitted model against the RAOs of the tables (the second method: the same
//! frequency-domain solve with the tabulated coefficients).
//!
//! The radiation tables are zero-speed data, so one fit serves 0 and 5.45 m/s; the RAOs are
//! compared at 5.45 m/s, where the STF speed terms (U/w^2) amplify the fit error most. One
//! database is built for the whole file (~15 s of strip theory in debug) with the default
//! radiation grid and an excitation table reduced to the headings and frequencies compared.

mod common;

use common::{ROLL_DAMPING_RATIO, SEED_SPEED_M_S};
use foilhull_model::dof::{SHIP_DOFS, SHIP_DOF_NAMES};
use foilhull_model::frequency_domain::{natural_frequency, rao, rao_from, Radiation};
use foilhull_model::hull::Hull;
use foilhull_model::hydrodynamics::HydroDatabase;
use foilhull_model::radiation::{fit_database, RadiationFitOptions, RadiationModel};
use foilhull_model::ship::ShipDefinition;
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::water::Water;
use std::sync::OnceLock;
use std::time::Duration;

const OMEGA_MIN: f64 = 0.3;
/// Headings (deg) of the RAO comparison.
const HEADINGS_DEG: [f64; 4] = [45.0, 90.0, 135.0, 180.0];
/// Wave frequencies (rad/s) of the RAO comparison: 0.3..1.5, around every natural frequency.
fn sweep() -> Vec<f64> {
    (0..=48).map(|k| 0.3 + 0.025 * k as f64).collect()
}

/// The library defaults with the ship's band (strip-theory heave added mass diverges like
/// log w below ~0.3 rad/s).
fn options() -> RadiationFitOptions {
    RadiationFitOptions {
        omega_min: Some(OMEGA_MIN),
        ..Default::default()
    }
}

/// The tighter target recommended for the ship (orders 5..7 on the default hull).
fn tight_options() -> RadiationFitOptions {
    RadiationFitOptions {
        r2_target: 0.99999,
        ..options()
    }
}

struct Fixture {
    ship: ShipDefinition,
    default_fit: RadiationModel,
    default_time: Duration,
    tight_fit: RadiationModel,
    tight_time: Duration,
}

fn fixture() -> &'static Fixture {
    static FIXTURE: OnceLock<Fixture> = OnceLock::new();
    FIXTURE.get_or_init(|| {
        let hull = Hull::default_ship().expect("default hull");
        let mut strip = StripOptions::default_for(&hull, SEED_SPEED_M_S);
        strip.headings = HEADINGS_DEG.iter().map(|h| h.to_radians()).collect();
        // Common to both RAOs compared: a coarse table does not bias the comparison.
        strip.excitation_omega = (0..=6).map(|k| 0.25 + 0.22 * k as f64).collect();
        let start = std::time::Instant::now();
        let db = hydro_database(&hull, &strip).expect("strip theory");
        println!("database {:?}", start.elapsed());
        let ship = ShipDefinition::new(
            hull,
            db,
            Water::default(),
            SEED_SPEED_M_S,
            ROLL_DAMPING_RATIO,
        )
        .expect("ship");
        let timed_fit = |options: RadiationFitOptions| {
            let start = std::time::Instant::now();
            let fit = fit_database(&ship.database, &SHIP_DOFS, &options).expect("fit");
            (fit, start.elapsed())
        };
        let ((default_fit, default_time), (tight_fit, tight_time)) = std::thread::scope(|s| {
            let tight = s.spawn(|| timed_fit(tight_options()));
            let default = timed_fit(options());
            (default, tight.join().expect("tight fit thread"))
        });
        Fixture {
            ship,
            default_fit,
            default_time,
            tight_fit,
            tight_time,
        }
    })
}

/// Max over the band grid of |A_fit - A_tab| / max|A_tab| and |B_fit - B_tab| / max|B_tab|.
fn band_errors(model: &RadiationModel, db: &HydroDatabase, i: usize, j: usize) -> (f64, f64) {
    let (lo, hi) = model.quality.band;
    let (di, dj) = (model.dofs[i], model.dofs[j]);
    let idx: Vec<usize> = (0..db.omega.len())
        .filter(|&k| db.omega[k] >= lo && db.omega[k] <= hi)
        .collect();
    let a_max = idx
        .iter()
        .map(|&k| db.added_mass[k][(di, dj)].abs())
        .fold(0.0, f64::max);
    let b_max = idx
        .iter()
        .map(|&k| db.damping[k][(di, dj)].abs())
        .fold(0.0, f64::max);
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

/// The fit meets its R^2 target on every fitted pair, is passive, and its diagonal A and B
/// stay within `diagonal_error` of the tables (relative to their peak) on the band.
fn check_fit(model: &RadiationModel, db: &HydroDatabase, time: Duration, diagonal_error: f64) {
    println!("fit time {time:?} (this build profile)");
    println!("{}", model.report());
    let q = &model.quality;
    assert!(q.passivity.passive, "{:?}", q.passivity);
    assert!(q.targets_met);
    println!(" pair              max|A_fit - A_tab|/max|A|  max|B_fit - B_tab|/max|B|");
    for p in q.pairs.iter().filter(|p| p.order > 0) {
        assert!(p.target_met);
        assert!(
            p.r2_added_mass >= q.r2_target && p.r2_damping >= q.r2_target,
            "{p:?}"
        );
        // The report's R^2 is the one after the enforcement. With the poles fixed and
        // K(0) = 0 the residues before it minimise the sum of the two weighted errors, i.e.
        // (1 - R^2(A)) + (1 - R^2(B)): the enforcement cannot lower that sum.
        let after = (1.0 - p.r2_added_mass) + (1.0 - p.r2_damping);
        let before =
            (1.0 - p.r2_added_mass_before_enforcement) + (1.0 - p.r2_damping_before_enforcement);
        assert!(after >= before - 1e-9, "{p:?}");
        let (ea, eb) = band_errors(model, db, p.i, p.j);
        println!(
            " ({:5}, {:5})    {ea:.3e}                  {eb:.3e}",
            SHIP_DOF_NAMES[p.i], SHIP_DOF_NAMES[p.j]
        );
        if p.i == p.j {
            assert!(
                ea < diagonal_error && eb < diagonal_error,
                "{p:?}: {ea} {eb}"
            );
        }
    }
}

#[test]
fn default_options_fit_the_default_ship_to_target_and_passive() {
    let f = fixture();
    // Default target 0.999: diagonal band errors measured <= 0.46% (target 1%).
    check_fit(&f.default_fit, &f.ship.database, f.default_time, 0.01);
    assert_eq!(f.default_fit.quality.r2_target, 0.999);
}

#[test]
fn tight_target_fits_the_default_ship_at_moderate_order() {
    let f = fixture();
    // R^2 0.99999 is reached at orders <= 7 (max_order 12): diagonal errors measured <= 0.24%.
    check_fit(&f.tight_fit, &f.ship.database, f.tight_time, 0.005);
    for p in &f.tight_fit.quality.pairs {
        assert!(p.order <= 8, "{p:?}");
    }
}

/// Worst |RAO_fit - RAO_tab| / peak|RAO_tab| per dof over the headings and the sweep
/// (encounter frequencies inside the fitted band only), with where it occurs:
/// (error, heading deg, omega, omega_e).
fn rao_errors(def: &ShipDefinition, model: &RadiationModel) -> [(f64, f64, f64, f64); 4] {
    let band = model.quality.band;
    let mut worst = [(0.0f64, 0.0, 0.0, 0.0); 4];
    for heading_deg in HEADINGS_DEG {
        let heading = heading_deg.to_radians();
        let mut rows = Vec::new();
        for w in sweep() {
            let t = rao(def, w, heading).expect("rao");
            let we = t.omega_encounter.abs();
            if we < band.0 || we > band.1 {
                continue;
            }
            let f = rao_from(def, w, heading, Radiation::Fitted(model)).expect("rao");
            rows.push((w, we, t.motion, f.motion));
        }
        for (d, worst) in worst.iter_mut().enumerate() {
            let peak = rows.iter().map(|r| r.2[d].norm()).fold(0.0, f64::max);
            if peak <= 0.0 || peak.is_nan() {
                continue;
            }
            for (w, we, t, f) in &rows {
                let e = (t[d] - f[d]).norm() / peak;
                if e > worst.0 {
                    *worst = (e, heading_deg, *w, *we);
                }
            }
        }
    }
    worst
}

#[test]
fn fitted_raos_match_the_tabulated_raos_at_speed() {
    let f = fixture();
    let def = &f.ship;
    let wn: Vec<f64> = (1..4)
        .map(|d| natural_frequency(def, d).unwrap_or(f64::NAN))
        .collect();
    println!(
        "speed {:.2} m/s, natural frequencies heave/roll/pitch {wn:.3?} rad/s",
        def.speed_m_s
    );
    for (name, model, tolerance) in [
        ("default", &f.default_fit, 0.02),
        ("tight", &f.tight_fit, 0.01),
    ] {
        let target = model.quality.r2_target;
        for (d, (e, h, w, we)) in rao_errors(def, model).iter().enumerate() {
            println!(
                "  R2 {target} ({name}, {} states): {:6} worst |RAO_fit - RAO_tab| / peak = \
                 {e:.3e} (heading {h} deg, w {w:.3}, w_e {we:.3} rad/s)",
                model.n_states(),
                SHIP_DOF_NAMES[d]
            );
            assert!(*e < tolerance, "{name}: {} {e}", SHIP_DOF_NAMES[d]);
        }
    }
}
