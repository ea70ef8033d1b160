//! A fixed workload for instruction-count profiles of the time step (issue 10): the default
//! ship (Lewis sections, 10.6 kn) in sea condition 5 (200 components, head seas) with
//! `FOILS` copies of the seed's wing at x = 15 m (default 1), advanced `STEPS` steps of 0.05 s
//! (default 100) at the automatic RK4 step. Wall time on a shared machine varies; instruction
//! counts repeat exactly:
//!
//!     cargo build --release -p foilhull-model --example step_profile
//!     valgrind --tool=callgrind --toggle-collect='*Ship*advance*' \
//!         target/release/examples/step_profile 100 1
//!     callgrind_annotate callgrind.out.<pid>
//!
//! "Collected" divided by the steps is the cost per step (0.239 M instructions with one foil
//! at 3950a86; 2.01 M at c749d6b, where this driver runs without its `solver_step_s` print).

use foilhull_model::dof::SHIP_DOFS;
use foilhull_model::foil::{Foil, FoilOptions, Planform};
use foilhull_model::hull::Hull;
use foilhull_model::radiation::fit_database;
use foilhull_model::ship::{
    radiation_fit_options, FoilPitch, PitchReference, Ship, ShipDefinition, ShipFoil,
    TimeDomainOptions,
};
use foilhull_model::strip::{hydro_database, SectionMethod, StripOptions};
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, Spectrum, WaveField};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let steps: usize = args.next().map_or(Ok(100), |a| a.parse())?;
    let foils: usize = args.next().map_or(Ok(1), |a| a.parse())?;
    let speed = 10.6 * 1852.0 / 3600.0;
    let hull = Hull::default_ship()?;
    let options = StripOptions {
        sections: SectionMethod::Lewis,
        ..StripOptions::default_for(&hull, speed)
    };
    let db = hydro_database(&hull, &options)?;
    let def = ShipDefinition::new(hull, db, Water::default(), speed, 0.04)?;
    let model = fit_database(&def.database, &SHIP_DOFS, &radiation_fit_options())?;
    let active = FoilPitch::Active {
        w: 0.5,
        wave_corrected: true,
        reference: PitchReference::Hull,
    };
    let wing = Foil::naca0012(Planform::seed_horizontal(), FoilOptions::default())?;
    let foils = vec![ShipFoil::new(wing, [15.0, 0.0, -3.6], active); foils];
    let sea = SeaState::LongCrested {
        spectrum: Spectrum::Bretschneider {
            hs_m: 5.0,
            tp_s: 11.0,
        },
        heading_rad: std::f64::consts::PI,
        components: 200,
        seed: 1,
    };
    let waves = WaveField::new(&sea, &def.water, def.speed_m_s, 20.0)?;
    let mut ship = Ship::with_foils(&def, &model, waves, TimeDomainOptions::default(), foils)?;
    for _ in 0..steps {
        ship.advance(0.05)?;
    }
    println!(
        "{steps} steps, RK4 step {:.4} s; displacement {:?}",
        ship.solver_step_s(),
        ship.displacement()
    );
    Ok(())
}
