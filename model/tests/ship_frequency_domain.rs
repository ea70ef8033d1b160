//! Frequency-domain RAOs of the bare default ship: long-wave limits at 0 and 10.6 kn in head
//! seas (heave -> 1, pitch/(kA) -> 1) and beam seas (roll/(kA) -> 1), the RAO table over
//! lambda/L 0.5-4; and the typed errors of the ship's constructors and stepping.

mod common;

use common::*;
use foilhull_model::frequency_domain::rao;
use foilhull_model::ship::{RadiationMethod, Ship, ShipDefinition, TimeDomainOptions};
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, WaveField};
use std::f64::consts::PI;

fn omega_for(lambda_over_l: f64, length: f64) -> (f64, f64) {
    let k = 2.0 * PI / (lambda_over_l * length);
    ((k * 9.81).sqrt(), k)
}

#[test]
fn long_wave_limits_hold_at_zero_and_seed_speed() {
    for speed in [0.0, SEED_SPEED_M_S] {
        let def = default_ship(speed);
        let l = def.hull.length_m;
        println!("U = {speed:.2} m/s, head seas: lambda/L  heave/A  pitch/(kA)");
        for lol in [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 10.0, 20.0] {
            let (w, k) = omega_for(lol, l);
            let r = rao(&def, w, PI).unwrap();
            println!(
                "{lol:26.1} {:8.4} {:10.4}",
                r.motion[1].norm(),
                r.motion[3].norm() / k
            );
        }
        let (w, k) = omega_for(20.0, l);
        let head = rao(&def, w, PI).unwrap();
        assert!(
            (head.motion[1].norm() - 1.0).abs() < 0.03,
            "heave {}",
            head.motion[1].norm()
        );
        assert!(
            (head.motion[3].norm() / k - 1.0).abs() < 0.03,
            "pitch {}",
            head.motion[3].norm() / k
        );
        if speed == 0.0 {
            let beam = rao(&def, w, 0.5 * PI).unwrap();
            let roll = beam.motion[2].norm() / k;
            println!("beam seas lambda/L 20: roll/(kA) {roll:.4}");
            assert!((roll - 1.0).abs() < 0.03);
        }
    }
}

#[test]
fn bad_input_is_a_typed_error_naming_the_parameter() {
    let def = default_ship(0.0);
    let (hull, db) = (def.hull.clone(), def.database.clone());
    let water = Water::default();
    let speed_err =
        ShipDefinition::new(hull.clone(), db.clone(), water, f64::NAN, 0.04).unwrap_err();
    assert!(speed_err.to_string().contains("ship.speed"));
    assert!(ShipDefinition::new(hull.clone(), db.clone(), water, -1.0, 0.04).is_err());
    let ratio_err = ShipDefinition::new(hull.clone(), db.clone(), water, 0.0, 1.5).unwrap_err();
    assert!(ratio_err.to_string().contains("hull.rollDampingRatio"));
    // A strip-theory excitation table computed at 0 m/s is fine at any speed only if it is
    // zero-speed BEM data; strip data at another speed is refused.
    let moving = default_ship(SEED_SPEED_M_S);
    assert!(ShipDefinition::new(hull, moving.database.clone(), water, 2.0, 0.04).is_err());
    assert!(rao(&def, f64::NAN, PI).is_err());
    assert!(rao(&def, -1.0, PI).is_err());

    let model = fitted(&def);
    let calm = || WaveField::new(&SeaState::Calm, &water, 0.0, 0.0).unwrap();
    // 0 is the automatic step (below); negative and non-finite steps are refused.
    for step in [-0.01, f64::NAN, f64::INFINITY] {
        let options = TimeDomainOptions {
            solver_step_s: step,
            ..Default::default()
        };
        let err = Ship::new(&def, &model, calm(), options).unwrap_err();
        assert!(err.to_string().contains("solver.step"), "{err}");
    }
    let mut ship = Ship::new(&def, &model, calm(), TimeDomainOptions::default()).unwrap();
    let automatic = ship.solver_step_s();
    assert!((1e-4..=0.1).contains(&automatic), "{automatic}");
    for h in [0.0, -1.0, f64::NAN] {
        assert!(ship.advance(h).is_err());
    }
    let err = ship
        .set_external_force([0.0, f64::NAN, 0.0, 0.0])
        .unwrap_err();
    assert!(err.to_string().contains("ship.externalForce.heave"));
    assert!(ship
        .set_displacement([0.0, 0.0, f64::INFINITY, 0.0])
        .is_err());
    // The convolution reference needs whole solver steps.
    let options = TimeDomainOptions {
        solver_step_s: 0.01,
        radiation: RadiationMethod::Convolution { memory_s: 10.0 },
        ..Default::default()
    };
    let mut conv = Ship::new(&def, &model, calm(), options).unwrap();
    assert!(conv.advance(0.015).is_err());
    assert!(conv.advance(0.02).is_ok());
}

#[test]
fn external_heave_force_gives_the_static_sinkage() {
    // A constant external heave force F sinks the ship by F / C33 (and trims it by the
    // C35 coupling): the static limit of the frequency-domain system.
    let def = default_ship(0.0);
    let model = fitted(&def);
    let water = Water::default();
    let waves = WaveField::new(&SeaState::Calm, &water, 0.0, 0.0).unwrap();
    let mut ship = Ship::new(&def, &model, waves, TimeDomainOptions::default()).unwrap();
    let force = -1.0e5;
    ship.set_external_force([0.0, force, 0.0, 0.0]).unwrap();
    for _ in 0..4000 {
        ship.advance(0.05).unwrap();
    }
    let c = &def.database.hydrostatics;
    let (c33, c35, c53, c55) = (c[(2, 2)], c[(2, 4)], c[(4, 2)], c[(4, 4)]);
    let det = c33 * c55 - c35 * c53;
    let heave = c55 * force / det;
    let pitch = -c53 * force / det;
    let x = ship.displacement();
    println!(
        "static heave {:.6} m (expected {heave:.6}), pitch {:.6e} rad ({pitch:.6e})",
        x[1], x[3]
    );
    assert!((x[1] / heave - 1.0).abs() < 1e-3);
    assert!((x[3] / pitch - 1.0).abs() < 1e-2);
}
