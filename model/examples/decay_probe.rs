use foilhull_model::dof::SHIP_DOFS;
use foilhull_model::frequency_domain::{natural_frequency, radiation_4dof};
use foilhull_model::hull::Hull;
use foilhull_model::radiation::fit_database;
use foilhull_model::ship::*;
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, WaveField};
fn main() {
    for speed in [0.0, 5.45] {
        let hull = Hull::default_ship().unwrap();
        let db = hydro_database(&hull, &StripOptions::default_for(&hull, speed)).unwrap();
        let def = ShipDefinition::new(hull, db, Water::default(), speed, 0.04).unwrap();
        let model = fit_database(&def.database, &SHIP_DOFS, &radiation_fit_options()).unwrap();
        for (d, x0) in [(1usize, 0.2), (2, 0.1), (3, 0.02)] {
            let waves = WaveField::new(&SeaState::Calm, &def.water, speed, 0.0).unwrap();
            let mut ship = Ship::new(&def, &model, waves, TimeDomainOptions::default()).unwrap();
            let mut init = [0.0; 4];
            init[d] = x0;
            ship.set_displacement(init).unwrap();
            let mut prev = x0;
            let mut crossings = vec![];
            let mut peaks = vec![];
            let mut pp = x0;
            let mut ppp = x0;
            while ship.time_s() < 60.0 {
                ship.advance(0.005).unwrap();
                let x = ship.displacement()[d];
                if prev > 0.0 && x <= 0.0 || prev < 0.0 && x >= 0.0 {
                    let t = ship.time_s() - 0.005 * x / (x - prev);
                    crossings.push(t);
                }
                if (pp - ppp) * (x - pp) < 0.0 {
                    peaks.push(pp.abs());
                }
                ppp = pp;
                pp = x;
                prev = x;
            }
            let wn = natural_frequency(&def, d).unwrap();
            let (a, b) = radiation_4dof(&def, wn);
            let m = def.mass_matrix[(SHIP_DOFS[d], SHIP_DOFS[d])] + a[(d, d)];
            let c = def.database.hydrostatics[(SHIP_DOFS[d], SHIP_DOFS[d])];
            let zeta = (b[(d, d)] + def.viscous_damping[(SHIP_DOFS[d], SHIP_DOFS[d])])
                / (2.0 * (c * m).sqrt());
            let periods: Vec<f64> = crossings.windows(3).map(|w| w[2] - w[0]).take(4).collect();
            println!(
                "U {speed} dof {d}: Tn {:.3} Td_fd {:.3} zeta {:.3} TD periods {:?} peaks {:?}",
                2.0 * std::f64::consts::PI / wn,
                2.0 * std::f64::consts::PI / (wn * (1.0 - zeta * zeta).sqrt()),
                zeta,
                periods,
                &peaks[..peaks.len().min(4)]
            );
        }
    }
}
