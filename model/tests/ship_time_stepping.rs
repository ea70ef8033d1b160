//! Time stepping of the ship: any communication step gives the same trajectory as a fine
//! reference (exact sub-stepping, 4th-order RK4), and the same seed gives a bit-identical
//! simulation.

mod common;

use common::*;
use foilhull_model::radiation::RadiationModel;
use foilhull_model::ship::{Ship, ShipDefinition, TimeDomainOptions};
use foilhull_model::waves::{SeaState, Spectrum, WaveField};

/// The explicit RK4 step of the sub-stepping tests (s).
const SOLVER_STEP_S: f64 = 0.01;

fn run(def: &ShipDefinition, model: &RadiationModel, step: f64, until: f64, seed: u64) -> Vec<f64> {
    run_with(def, model, step, until, seed, SOLVER_STEP_S)
}

fn run_with(
    def: &ShipDefinition,
    model: &RadiationModel,
    step: f64,
    until: f64,
    seed: u64,
    solver_step_s: f64,
) -> Vec<f64> {
    let sea = SeaState::LongCrested {
        spectrum: Spectrum::Bretschneider {
            hs_m: 5.0,
            tp_s: 11.0,
        },
        heading_rad: 150f64.to_radians(),
        components: 200,
        seed,
    };
    let waves = WaveField::new(&sea, &def.water, def.speed_m_s, 10.0).unwrap();
    let options = TimeDomainOptions {
        solver_step_s,
        ..TimeDomainOptions::default()
    };
    let mut ship = Ship::new(def, model, waves, options).unwrap();
    while ship.time_s() < until - 1e-9 {
        ship.advance(step.min(until - ship.time_s())).unwrap();
    }
    assert!((ship.time_s() - until).abs() < 1e-9);
    [ship.displacement(), ship.velocity()].concat()
}

#[test]
fn communication_step_does_not_change_the_trajectory() {
    let def = default_ship(SEED_SPEED_M_S);
    let model = fitted(&def);
    let until = 60.0;
    let reference = run(&def, &model, 0.002, until, 3);
    for step in [0.007, 0.05, 0.3, 1.0, 10.0] {
        let x = run(&def, &model, step, until, 3);
        let worst = x
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs() / b.abs().max(1e-3))
            .fold(0.0f64, f64::max);
        println!(
            "step {step:6} s: worst relative deviation from the 0.002 s reference {worst:.2e}"
        );
        assert!(worst < 1e-5, "step {step}: {worst}");
    }
}

/// The automatic step (`solver.step` 0: one 0.05 s RK4 step per communication step in this
/// sea) keeps the trajectory within 1e-4 of a 0.002 s reference over 60 s of sea condition 5
/// (README "Time integration").
#[test]
fn the_automatic_step_follows_the_fine_reference() {
    let def = default_ship(SEED_SPEED_M_S);
    let model = fitted(&def);
    let until = 60.0;
    let reference = run_with(&def, &model, 0.002, until, 3, 0.002);
    let x = run_with(&def, &model, 0.05, until, 3, 0.0);
    let worst = x
        .iter()
        .zip(&reference)
        .map(|(a, b)| (a - b).abs() / b.abs().max(1e-3))
        .fold(0.0f64, f64::max);
    println!("automatic step: worst relative deviation from the 0.002 s reference {worst:.2e}");
    assert!(worst < 1e-4, "{worst}");
}

#[test]
fn same_seed_gives_a_bit_identical_simulation() {
    let def = default_ship(SEED_SPEED_M_S);
    let model = fitted(&def);
    let a = run(&def, &model, 0.05, 30.0, 11);
    let b = run(&def, &model, 0.05, 30.0, 11);
    let c = run(&def, &model, 0.05, 30.0, 12);
    assert_eq!(
        a.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
        b.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    );
    assert_ne!(a, c);
}

#[test]
fn tuning_the_roll_damping_ratio_equals_building_with_it() {
    let base = default_ship(SEED_SPEED_M_S);
    let model = fitted(&base);
    let mut heavier = base.clone();
    heavier.roll_damping_ratio = 0.08;
    heavier.viscous_damping[(foilhull_model::dof::ROLL, foilhull_model::dof::ROLL)] =
        0.08 * base.roll_critical_damping;
    let sea = SeaState::Regular {
        amplitude_m: 1.0,
        period_s: 8.0,
        heading_rad: 90f64.to_radians(),
    };
    let make = |def: &ShipDefinition| {
        let waves = WaveField::new(&sea, &def.water, def.speed_m_s, 10.0).unwrap();
        Ship::new(def, &model, waves, TimeDomainOptions::default()).unwrap()
    };
    let (mut tuned, mut built, mut light) = (make(&base), make(&heavier), make(&base));
    tuned.set_roll_damping_ratio(0.08).unwrap();
    for _ in 0..1200 {
        for s in [&mut tuned, &mut built, &mut light] {
            s.advance(0.05).unwrap();
        }
    }
    let (r_t, r_b, r_l) = (
        tuned.displacement()[2],
        built.displacement()[2],
        light.displacement()[2],
    );
    println!("roll at 60 s: tuned {r_t:.6e}, built {r_b:.6e}, zeta 0.04 {r_l:.6e}");
    assert!((r_t - r_b).abs() <= 1e-12 * r_b.abs().max(1e-6));
    assert!((r_t - r_l).abs() > 1e-6);
    assert!(tuned.set_roll_damping_ratio(f64::NAN).is_err());
    assert!(tuned.set_roll_damping_ratio(1.5).is_err());
}
