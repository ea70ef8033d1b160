//! Cost of one 0.05 s step (the automatic RK4 step: one sub-step here) of the default ship in
//! the default sea (Bretschneider Hs 5 m, Tp 11 s, 200 components, head seas, 10.6 kn) with 0
//! to 4 foils:
//! the seed's horizontal wing, the vertical wing-keel, and two more horizontal wings (aft and
//! amidships), all with the default options (Wagner lag, stall, free surface, drag) and the
//! active rule. Prints us per step, the real-time factor and the marginal cost per foil; run
//! with `cargo bench -p foilhull-model --bench foil_step`.

use foilhull_model::dof::SHIP_DOFS;
use foilhull_model::foil::{Arrangement, Foil, FoilOptions, Planform};
use foilhull_model::hull::Hull;
use foilhull_model::radiation::fit_database;
use foilhull_model::ship::{
    radiation_fit_options, FoilPitch, PitchReference, Ship, ShipDefinition, ShipFoil,
    TimeDomainOptions,
};
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, Spectrum, WaveField};
use std::f64::consts::PI;
use std::time::Instant;

const STEP_S: f64 = 0.05;

fn foils(n: usize) -> Vec<ShipFoil> {
    let active = FoilPitch::Active {
        w: 0.5,
        wave_corrected: true,
        reference: PitchReference::Hull,
    };
    let wing = |x: f64| {
        ShipFoil::new(
            Foil::naca0012(Planform::seed_horizontal(), FoilOptions::default()).unwrap(),
            [x, 0.0, -3.6],
            active,
        )
    };
    let keel = ShipFoil::new(
        Foil::naca0012(
            Planform {
                arrangement: Arrangement::Vertical,
                sweep_rad: 1.6f64.to_radians(),
                pivot_fraction: 1.0 / 3.0,
                ..Planform::seed_horizontal()
            },
            FoilOptions::default(),
        )
        .unwrap(),
        [0.0, 0.0, -2.8],
        active,
    );
    vec![wing(15.0), keel, wing(-15.0), wing(5.0)]
        .into_iter()
        .take(n)
        .collect()
}

fn main() {
    let speed = 10.6 * 1852.0 / 3600.0;
    let hull = Hull::default_ship().unwrap();
    let db = hydro_database(&hull, &StripOptions::default_for(&hull, speed)).unwrap();
    let def = ShipDefinition::new(hull, db, Water::default(), speed, 0.04).unwrap();
    let model = fit_database(&def.database, &SHIP_DOFS, &radiation_fit_options()).unwrap();
    let sea = SeaState::LongCrested {
        spectrum: Spectrum::Bretschneider {
            hs_m: 5.0,
            tp_s: 11.0,
        },
        heading_rad: PI,
        components: 200,
        seed: 1,
    };
    let steps = 2000;
    println!("foils   us/step   x real time   marginal us per foil");
    let mut previous = f64::NAN;
    for n in 0..=4 {
        let waves = WaveField::new(&sea, &def.water, def.speed_m_s, 20.0).unwrap();
        let options = TimeDomainOptions::default();
        let mut s = Ship::with_foils(&def, &model, waves, options, foils(n)).unwrap();
        for _ in 0..200 {
            s.advance(STEP_S).unwrap();
        }
        let t = Instant::now();
        for _ in 0..steps {
            s.advance(STEP_S).unwrap();
        }
        let c = t.elapsed().as_secs_f64() / steps as f64;
        println!(
            "{n:5} {:9.1} {:13.0} {:22.1}",
            1e6 * c,
            STEP_S / c,
            1e6 * (c - previous)
        );
        previous = c;
    }
}
