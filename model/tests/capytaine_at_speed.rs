//! Zero-speed BEM data (the project's Capytaine database of the default ship) used at forward
//! speed: STF speed terms on A0, B0 at the encounter frequency, excitation X(w, beta) of the
//! absolute frequency oscillating at w_e. Compared with strip theory computed at the same
//! speed, and through the time domain (which must reproduce the frequency domain of the same
//! data, here with the fitted BEM kernels).

use foilhull_model::dof::SHIP_DOFS;
use foilhull_model::frequency_domain::{rao, rao_from, Radiation};
use foilhull_model::hull::Hull;
use foilhull_model::radiation::fit_database;
use foilhull_model::ship::{radiation_fit_options, ShipDefinition};
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::wamit::read_database;
use foilhull_model::water::Water;
use std::f64::consts::PI;
use std::path::Path;

const SPEED: f64 = 10.6 * 1852.0 / 3600.0;

fn definitions() -> (ShipDefinition, ShipDefinition) {
    let water = Water::default();
    let hull = Hull::default_ship().unwrap();
    let prefix = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/wamit/default_ship/ship");
    let bem = read_database(&prefix, &water, 1.0).unwrap();
    let mut options = StripOptions::default_for(&hull, SPEED);
    options.headings = vec![PI];
    let strip = hydro_database(&hull, &options).unwrap();
    let strip = ShipDefinition::new(hull.clone(), strip, water, SPEED, 0.04).unwrap();
    let mut bem = ShipDefinition::new(hull, bem, water, SPEED, 0.04).unwrap();
    bem.viscous_damping = strip.viscous_damping;
    (strip, bem)
}

#[test]
fn bem_data_at_forward_speed_agree_with_strip_theory_in_head_seas() {
    let (strip, bem) = definitions();
    let l = strip.hull.length_m;
    println!("10.6 kn head seas  lambda/L   heave strip  heave BEM   pitch/kA strip  pitch/kA BEM");
    let mut worst = 0.0f64;
    for lol in [1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0] {
        let k = 2.0 * PI / (lol * l);
        let w = (k * 9.81).sqrt();
        let (s, b) = (rao(&strip, w, PI).unwrap(), rao(&bem, w, PI).unwrap());
        let (hs, hb) = (s.motion[1].norm(), b.motion[1].norm());
        let (ps, pb) = (s.motion[3].norm() / k, b.motion[3].norm() / k);
        println!("{lol:27.2} {hs:12.3} {hb:10.3} {ps:15.3} {pb:13.3}");
        worst = worst.max((hs / hb - 1.0).abs()).max((ps / pb - 1.0).abs());
    }
    println!("worst strip/BEM difference: {:.1}%", 100.0 * worst);
    // Two approximations of the same ship, not a truth and an error: measured worst 20.1%
    // (pitch at lambda/L = 1; every other point below 14%), against 5.2% at zero speed
    // (capytaine_vs_strip). At Fn 0.25 the zero-speed BEM excitation lacks the STF speed terms
    // of the diffraction moments that strip theory has, and STF itself is known to be within
    // 10-20% of experiments in pitch near lambda/L = 1. The bound guards against sign or
    // frequency-mapping errors (which give factors, not percent).
    assert!(worst < 0.25, "{worst}");
}

#[test]
fn fitted_bem_kernels_reproduce_the_tabulated_bem_responses_at_speed() {
    let (_, bem) = definitions();
    let model = fit_database(&bem.database, &SHIP_DOFS, &radiation_fit_options()).unwrap();
    println!("{}", model.report());
    assert!(model.quality.passivity.passive);
    let mut worst = 0.0f64;
    for w in [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2] {
        let (t, f) = (
            rao(&bem, w, PI).unwrap(),
            rao_from(&bem, w, PI, Radiation::Fitted(&model)).unwrap(),
        );
        for d in [1, 3] {
            worst = worst.max((f.motion[d] - t.motion[d]).norm() / t.motion[d].norm());
        }
    }
    println!(
        "worst fitted vs tabulated BEM RAO difference at 10.6 kn: {:.3}%",
        100.0 * worst
    );
    assert!(worst < 0.01);
}
