//! Shared set-up of the model tests: the default ship with strip-theory hydrodynamics, and a
//! Gauss-Legendre rule for the Kramers-Kronig checks of the 2D solvers.
#![allow(dead_code)]

use foilhull_model::dof::SHIP_DOFS;
use foilhull_model::hull::Hull;
use foilhull_model::radiation::{fit_database, RadiationModel};
use foilhull_model::ship::{radiation_fit_options, ShipDefinition};
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::water::Water;

pub const KNOTS: f64 = 1852.0 / 3600.0;
pub const SEED_SPEED_M_S: f64 = 10.6 * KNOTS;
pub const ROLL_DAMPING_RATIO: f64 = 0.04;

pub fn default_ship(speed_m_s: f64) -> ShipDefinition {
    let hull = Hull::default_ship().expect("default hull");
    let options = StripOptions::default_for(&hull, speed_m_s);
    let db = hydro_database(&hull, &options).expect("strip theory");
    ShipDefinition::new(hull, db, Water::default(), speed_m_s, ROLL_DAMPING_RATIO).expect("ship")
}

pub fn fitted(def: &ShipDefinition) -> RadiationModel {
    fit_database(&def.database, &SHIP_DOFS, &radiation_fit_options()).expect("fit")
}

/// The default ship at the seed's 10.6 kn with its fitted radiation, built once per test
/// binary.
pub fn seed_ship() -> &'static (ShipDefinition, RadiationModel) {
    static SHIP: std::sync::OnceLock<(ShipDefinition, RadiationModel)> = std::sync::OnceLock::new();
    SHIP.get_or_init(|| {
        let def = default_ship(SEED_SPEED_M_S);
        let model = fitted(&def);
        (def, model)
    })
}

/// The core seed's sea condition 5 in head seas: Bretschneider Hs 5 m, Tp 11 s, 200
/// components, seed 1 (the default scenario's).
pub fn sea_condition_5() -> foilhull_model::waves::SeaState {
    foilhull_model::waves::SeaState::LongCrested {
        spectrum: sea_condition_5_spectrum(),
        heading_rad: std::f64::consts::PI,
        components: 200,
        seed: 1,
    }
}

/// The spectrum of `sea_condition_5`.
pub fn sea_condition_5_spectrum() -> foilhull_model::waves::Spectrum {
    foilhull_model::waves::Spectrum::Bretschneider {
        hs_m: 5.0,
        tp_s: 11.0,
    }
}

/// The core seed's horizontal wing (NACA 0012, the default foil options) with its pivot at
/// x 15 m, z -3.6 m, pitched as `pitch`.
pub fn seed_wing(pitch: foilhull_model::ship::FoilPitch) -> foilhull_model::ship::ShipFoil {
    use foilhull_model::foil::{Foil, FoilOptions, Planform};
    foilhull_model::ship::ShipFoil::new(
        Foil::naca0012(Planform::seed_horizontal(), FoilOptions::default()).expect("seed wing"),
        [15.0, 0.0, -3.6],
        pitch,
    )
}

/// Deep-water wave frequency of the wave `lambda_over_l` ship lengths long.
pub fn omega_for(lambda_over_l: f64, length_m: f64) -> f64 {
    (2.0 * std::f64::consts::PI / (lambda_over_l * length_m) * 9.81).sqrt()
}

/// Amplitude and phase (e^{+i w t}: x = Re(X e^{i w t})) of the steady harmonic at `omega`
/// in samples (t, x), by least squares on cos, sin and a linear drift (sway has no
/// restoring: the start-up leaves it drifting at constant speed).
pub fn harmonic(samples: &[(f64, f64)], omega: f64) -> num_complex::Complex64 {
    let t0 = samples[0].0;
    let basis = |t: f64| {
        let (s, c) = (omega * t).sin_cos();
        nalgebra::Vector4::new(c, s, 1.0, t - t0)
    };
    let mut normal = nalgebra::Matrix4::<f64>::zeros();
    let mut rhs = nalgebra::Vector4::<f64>::zeros();
    for &(t, x) in samples {
        let b = basis(t);
        normal += b * b.transpose();
        rhs += b * x;
    }
    let coef = normal.lu().solve(&rhs).expect("harmonic fit");
    // x = p cos + q sin = Re((p - i q) e^{i w t}).
    num_complex::Complex64::new(coef[0], -coef[1])
}

/// Gauss-Legendre nodes on [a, b] (16 points) for the Kramers-Kronig quadrature.
pub fn gauss16(a: f64, b: f64) -> Vec<(f64, f64)> {
    const X: [f64; 8] = [
        0.0950125098376374,
        0.2816035507792589,
        0.4580167776572274,
        0.6178762444026438,
        0.755404408355003,
        0.8656312023878318,
        0.9445750230732326,
        0.9894009349916499,
    ];
    const W: [f64; 8] = [
        0.1894506104550685,
        0.1826034150449236,
        0.1691565193950025,
        0.1495959888165767,
        0.1246289712555339,
        0.0951585116824928,
        0.0622535239386479,
        0.0271524594117541,
    ];
    let (c, h) = (0.5 * (a + b), 0.5 * (b - a));
    X.iter()
        .zip(W.iter())
        .flat_map(|(&x, &w)| [(c - h * x, h * w), (c + h * x, h * w)])
        .collect()
}
