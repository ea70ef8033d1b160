//! The foil coupling never fails silently (issue 8, part 5): a fixed point stopped before it
//! converged is reported with its residual and the foil; a spring foil that leaves the water
//! is resolved exactly in one pass (the wetted added inertia on the left-hand side); a spring
//! foil needs a structural pitch inertia; a foil far from the hull is warned about.

mod common;

use common::*;
use foilhull_model::foil::{Foil, FoilOptions, Planform};
use foilhull_model::ship::{
    FoilPitch, PitchReference, Ship, ShipFoil, SpringPitch, TimeDomainOptions,
};
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, WaveField};

fn wing(pivot: [f64; 3], pitch: FoilPitch) -> ShipFoil {
    ShipFoil::new(
        Foil::naca0012(Planform::seed_horizontal(), FoilOptions::default()).unwrap(),
        pivot,
        pitch,
    )
}

fn spring(inertia_kg_m2: f64) -> FoilPitch {
    FoilPitch::Spring(SpringPitch {
        stiffness_nm_per_rad: 5.0e4,
        damping_nm_s_per_rad: 1.0e3,
        inertia_kg_m2,
        neutral_rad: 0.0,
    })
}

fn head_waves(amplitude_m: f64) -> WaveField {
    let sea = SeaState::Regular {
        amplitude_m,
        period_s: 7.0,
        heading_rad: std::f64::consts::PI,
    };
    WaveField::new(&sea, &Water::default(), SEED_SPEED_M_S, 10.0).unwrap()
}

/// With a single fixed-point pass allowed, the stalling spring wing's coupling cannot
/// converge: the ship reports it (time, relative change, and which part: the spring foil's
/// pitch acceleration or the ship's accelerations); with the default passes it converges and
/// nothing is reported.
#[test]
fn an_unconverged_coupling_is_reported_with_its_residual() {
    let (def, model) = seed_ship();
    let run = |passes: usize| {
        let options = TimeDomainOptions {
            max_coupling_iterations: passes,
            ..TimeDomainOptions::default()
        };
        let foils = vec![wing([15.0, 0.0, -3.6], spring(100.0))];
        let mut s = Ship::with_foils(def, model, head_waves(2.0), options, foils).unwrap();
        s.advance(30.0).unwrap();
        s.take_coupling_residual()
    };
    let report = run(1).expect("one pass cannot converge");
    println!("one pass: {report:?}");
    assert!(report.relative_change > 1e-10 && report.relative_change.is_finite());
    assert!(report.time_s >= 0.0 && report.time_s <= 30.0);
    assert_eq!(run(20), None);
    let bad = TimeDomainOptions {
        max_coupling_iterations: 0,
        ..TimeDomainOptions::default()
    };
    let e = Ship::with_foils(def, model, head_waves(1.0), bad, Vec::new()).unwrap_err();
    assert!(
        e.to_string().contains("solver.maxCouplingIterations"),
        "{e}"
    );
}

/// A spring wing pivoted 0.4 m below the calm surface in 1.5 m head waves leaves the water
/// and re-enters every wave: the run goes on with finite states, every fixed point converges
/// (its added inertia is that of the wetted strips, exactly the pitch-acceleration dependence
/// of the water's moment), and the spring stays bounded.
#[test]
fn an_emerging_spring_foil_is_resolved_and_stays_bounded() {
    let (def, model) = seed_ship();
    let foils = vec![wing([15.0, 0.0, -0.4], spring(10.0))];
    let opts = TimeDomainOptions::default();
    let mut s = Ship::with_foils(def, model, head_waves(1.5), opts, foils).unwrap();
    let (mut emerged, mut largest) = (0usize, 0.0f64);
    for _ in 0..1200 {
        s.advance(0.05).unwrap();
        let o = s.foil_outputs().unwrap()[0];
        if o.lift_n == 0.0 {
            emerged += 1;
        }
        largest = largest.max(o.pitch_relative_rad.abs());
    }
    println!(
        "emerged at {emerged} of 1200 samples; largest spring pitch {:.2} deg",
        largest.to_degrees()
    );
    assert!(emerged > 0, "the foil never left the water");
    assert_eq!(s.take_coupling_residual(), None);
    assert!(largest < 1.0, "{largest} rad");
}

/// A spring foil without structural pitch inertia is refused naming foil[n].pitchInertia; the
/// solver-step check uses that inertia alone (the foil out of the water pitches fastest).
#[test]
fn a_spring_foil_needs_pitch_inertia_and_a_step_for_its_emerged_frequency() {
    let (def, model) = seed_ship();
    let build_at = |pitch, solver_step_s| {
        let opts = TimeDomainOptions {
            solver_step_s,
            ..TimeDomainOptions::default()
        };
        Ship::with_foils(
            def,
            model,
            head_waves(1.0),
            opts,
            vec![wing([15.0, 0.0, -3.6], pitch)],
        )
    };
    // An explicit 0.01 s step.
    let build = |pitch| build_at(pitch, 0.01);
    let e = build(spring(0.0)).unwrap_err().to_string();
    assert!(e.contains("foil[1].pitchInertia"), "{e}");
    // k / I_p = 5e4 / 0.05: omega = 1000 rad/s, omega h = 10 (submerged, with the added
    // inertia of ~150 kg m^2, it would be 18 rad/s and pass).
    let e = build(spring(0.05)).unwrap_err().to_string();
    assert!(e.contains("foil[1].springStiffness"), "{e}");
    assert!(build(spring(100.0)).is_ok());
    // The automatic step resolves the emerged frequency instead: omega h <= 0.3.
    let ship = build_at(spring(0.05), 0.0).unwrap();
    assert!(
        1000.0 * ship.solver_step_s() <= 0.3 + 1e-12,
        "{}",
        ship.solver_step_s()
    );
}

/// A foil 85 m ahead of midship on the 50 m ship is warned about (naming the variables); the
/// seed's wing 15 m ahead, 0.8 m below the keel, is not.
#[test]
fn a_foil_far_from_the_hull_is_warned_about() {
    let (def, _) = seed_ship();
    let active = FoilPitch::Active {
        w: 0.5,
        wave_corrected: true,
        reference: PitchReference::Hull,
    };
    assert_eq!(
        wing([15.0, 0.0, -3.6], active).placement_warning(def, 1),
        None
    );
    let far = wing([100.0, 0.0, -3.6], active)
        .placement_warning(def, 2)
        .expect("warned");
    println!("{far}");
    assert!(far.contains("foil[2].x"), "{far}");
    assert!(wing([0.0, 0.0, -20.0], active)
        .placement_warning(def, 1)
        .is_some());
}
