//! Free decay of the time-domain ship against the frequency-domain prediction: the damped
//! natural frequency of the coupled system (complex root of det Z(w) = 0 with tabulated
//! coefficients) vs the mean period of the first oscillations of the simulated decay.

mod common;

use common::*;
use foilhull_model::dof::{SHIP_DOFS, SHIP_DOF_NAMES};
use foilhull_model::frequency_domain::{
    damped_natural_frequency, natural_frequency, radiation_4dof,
};
use foilhull_model::ship::{Ship, TimeDomainOptions};
use foilhull_model::waves::{SeaState, WaveField};
use num_complex::Complex64;
use std::f64::consts::PI;

#[test]
fn decay_periods_of_heave_pitch_and_roll_match_the_frequency_domain() {
    println!("U (m/s)  dof    T_undamped  T_FD(damped)  zeta_FD   T_TD     error");
    for speed in [0.0, SEED_SPEED_M_S] {
        let def = default_ship(speed);
        let model = fitted(&def);
        for (dof, x0) in [(1usize, 0.2), (2, 0.1), (3, 0.02)] {
            let wn = natural_frequency(&def, dof).unwrap();
            // Start from the uncoupled damped root w_n (sqrt(1 - zeta^2) + i zeta).
            let (a, b) = radiation_4dof(&def, wn);
            let d6 = SHIP_DOFS[dof];
            let mass = def.mass_matrix[(d6, d6)] + a[(dof, dof)];
            let damping = b[(dof, dof)] + def.viscous_damping[(d6, d6)];
            let zeta = damping / (2.0 * (def.database.hydrostatics[(d6, d6)] * mass).sqrt());
            let guess = Complex64::new(wn * (1.0 - zeta * zeta).sqrt(), wn * zeta);
            let fd = damped_natural_frequency(&def, guess).unwrap();
            let waves = WaveField::new(&SeaState::Calm, &def.water, speed, 0.0).unwrap();
            let mut ship = Ship::new(&def, &model, waves, TimeDomainOptions::default()).unwrap();
            let mut start = [0.0; 4];
            start[dof] = x0;
            ship.set_displacement(start).unwrap();
            // Decay-test analysis: mean period of the first two oscillations from the
            // interpolated zero crossings.
            let dt = 0.01;
            let mut crossings = Vec::new();
            let mut prev = x0;
            while crossings.len() < 5 && ship.time_s() < 60.0 {
                ship.advance(dt).unwrap();
                let x = ship.displacement()[dof];
                if prev * x < 0.0 {
                    crossings.push(ship.time_s() - dt * x / (x - prev));
                }
                prev = x;
            }
            if crossings.len() < 5 {
                assert!(
                    speed > 0.0,
                    "{} decays without oscillating",
                    SHIP_DOF_NAMES[dof]
                );
                println!(
                    "{speed:7.2}  {:6} decays without two full oscillations",
                    SHIP_DOF_NAMES[dof]
                );
                continue;
            }
            let t_td = (crossings[4] - crossings[0]) / 2.0;
            let t_fd = 2.0 * PI / fd.re;
            let error = t_td / t_fd - 1.0;
            println!(
                "{speed:7.2}  {:6} {:10.3} {:12.3} {:9.3} {:8.3} {:+7.2}%",
                SHIP_DOF_NAMES[dof],
                2.0 * PI / wn,
                t_fd,
                fd.im / fd.norm(),
                t_td,
                100.0 * error
            );
            // The decay test proper is at zero speed. At speed, STF coupling (B35 = U A33 ...)
            // mixes heave and pitch so strongly that a decay is no longer one mode and zero
            // crossings do not measure a natural period: printed for information only.
            if speed == 0.0 {
                assert!(error.abs() < 0.02, "{} at {speed} m/s", SHIP_DOF_NAMES[dof]);
            }
        }
    }
}
