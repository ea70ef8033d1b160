//! The time-domain ship against the frequency-domain solution of the same linear model, free
//! decay against the natural periods, state space against direct convolution, determinism.

mod common;

use common::*;
use foilhull_model::dof::SHIP_DOF_NAMES;
use foilhull_model::frequency_domain::{rao, rao_from, Radiation};
use foilhull_model::ship::{Ship, TimeDomainOptions};
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, WaveField};
use std::f64::consts::PI;

/// Steady complex amplitudes of the four dofs in a regular wave, from a time-domain run.
fn steady_response(
    def: &foilhull_model::ship::ShipDefinition,
    model: &foilhull_model::radiation::RadiationModel,
    omega: f64,
    heading: f64,
) -> ([num_complex::Complex64; 4], f64) {
    let sea = SeaState::Regular {
        amplitude_m: 1.0,
        period_s: 2.0 * PI / omega,
        heading_rad: heading,
    };
    let waves = WaveField::new(&sea, &Water::default(), def.speed_m_s, 20.0).unwrap();
    let we = waves.components()[0].omega_encounter_rad_s;
    let mut ship = Ship::new(def, model, waves, TimeDomainOptions::default()).unwrap();
    let dt = 0.05;
    let settle = 240.0;
    let period = 2.0 * PI / we.abs();
    let window = (60.0 / period).ceil() * period;
    let mut samples = vec![Vec::new(); 4];
    while ship.time_s() < settle + window - 1e-9 {
        ship.advance(dt).unwrap();
        if ship.time_s() > settle {
            for (k, x) in ship.displacement().iter().enumerate() {
                samples[k].push((ship.time_s(), *x));
            }
        }
    }
    ([0, 1, 2, 3].map(|k| harmonic(&samples[k], we)), we)
}

#[test]
fn regular_wave_amplitudes_and_phases_match_the_frequency_domain() {
    let def = default_ship(SEED_SPEED_M_S);
    let model = fitted(&def);
    let length = def.hull.length_m;
    let mut worst_fit = (0.0f64, 0.0f64);
    let mut worst_table = (0.0f64, 0.0f64);
    println!("heading  lambda/L  dof    |TD|       |FD fit|   |FD table|  dA_fit%  dphi_fit  dA_tab%  dphi_tab");
    for &heading_deg in &[180.0, 150.0, 90.0f64] {
        let heading = heading_deg.to_radians();
        for n in 0..10 {
            let lambda_over_l = 0.5 + 3.5 * n as f64 / 9.0;
            let k = 2.0 * PI / (lambda_over_l * length);
            let omega = (k * 9.81).sqrt();
            let (td, we) = steady_response(&def, &model, omega, heading);
            let fd_fit = rao_from(&def, omega, heading, Radiation::Fitted(&model)).unwrap();
            let fd_tab = rao(&def, omega, heading).unwrap();
            assert!(we > 0.0);
            // The dofs the heading excites: heave and pitch always, sway and roll off the bow.
            let dofs: &[usize] = if heading_deg == 180.0 {
                &[1, 3]
            } else {
                &[0, 1, 2, 3]
            };
            for &d in dofs {
                let (a, f, t) = (td[d], fd_fit.motion[d], fd_tab.motion[d]);
                // Natural scale of the response: the wave amplitude for sway and heave, the
                // wave slope kA for roll and pitch. A response below 5% of it (pitch in beam
                // seas, ~1e-3 kA) is judged by its error relative to that scale, since a
                // relative error of a near-cancellation means nothing.
                let scale = if d == 0 || d == 1 { 1.0 } else { k };
                let (e_fit, p_fit, e_tab, p_tab) = if t.norm() >= 0.05 * scale {
                    (
                        (a.norm() / f.norm() - 1.0).abs(),
                        (a / f).arg().to_degrees().abs(),
                        (a.norm() / t.norm() - 1.0).abs(),
                        (a / t).arg().to_degrees().abs(),
                    )
                } else {
                    ((a - f).norm() / scale, 0.0, (a - t).norm() / scale, 0.0)
                };
                println!(
                    "{heading_deg:5.0} {lambda_over_l:9.3}  {:6} {:10.4e} {:10.4e} {:10.4e} {:8.3} {:8.3} {:8.3} {:8.3}",
                    SHIP_DOF_NAMES[d], a.norm(), f.norm(), t.norm(), 100.0 * e_fit, p_fit, 100.0 * e_tab, p_tab
                );
                worst_fit = (worst_fit.0.max(e_fit), worst_fit.1.max(p_fit));
                worst_table = (worst_table.0.max(e_tab), worst_table.1.max(p_tab));
            }
        }
    }
    println!(
        "worst vs FD (fitted radiation): {:.3}% {:.3} deg; vs FD (tabulated): {:.3}% {:.3} deg",
        100.0 * worst_fit.0,
        worst_fit.1,
        100.0 * worst_table.0,
        worst_table.1
    );
    // The integrator against the frequency-domain solution of the same (fitted) model, and
    // against the frequency-domain solution with the tabulated strip-theory coefficients.
    assert!(worst_fit.0 < 0.01 && worst_fit.1 < 2.0);
    assert!(worst_table.0 < 0.01 && worst_table.1 < 2.0);
}
