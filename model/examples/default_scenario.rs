//! The default scenario of DESIGN.md without foils (the FMU and the wings follow): the core
//! seed's ship at 10.6 kn in head seas. Prints hydrostatics, natural periods, the bare-hull
//! RAO table and a short irregular-sea run in sea condition 5 (Bretschneider Hs 5 m, Tp 11 s).

use foilhull_model::dof::{SHIP_DOFS, SHIP_DOF_NAMES};
use foilhull_model::frequency_domain::{natural_frequency, rao, response_statistics};
use foilhull_model::hull::Hull;
use foilhull_model::radiation::fit_database;
use foilhull_model::ship::{radiation_fit_options, Ship, ShipDefinition, TimeDomainOptions};
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, Spectrum, WaveField};
use std::f64::consts::PI;
use std::time::Instant;

const KNOTS: f64 = 1852.0 / 3600.0;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let speed = 10.6 * KNOTS;
    let water = Water::default();
    let hull = Hull::default_ship()?;
    let hs = hull.hydrostatics(&water);
    println!("FoilHull default ship (Belibassakis & Politis 2013), bare hull, U = 10.6 kn = {speed:.2} m/s");
    println!(
        "  hydrostatics from {} Lewis sections     computed    seed",
        hull.sections.len()
    );
    for (name, v, seed) in [
        ("volume (m3)", hs.volume_m3, 500.0),
        ("AWL (m2)", hs.awl_m2, 225.0),
        ("LCF (m)", hs.lcf_m, -1.15),
        ("LCB (m)", hs.lcb_m, -0.266),
        ("KB (m)", hs.kb_m, 1.55),
        ("BML (m)", hs.bml_m, 57.6),
        ("IL (m4)", hs.il_m4, 28800.0),
        ("GM (m)", hs.gm_m, 0.9),
    ] {
        println!("    {name:<14} {v:>12.3} {seed:>9.3}");
    }

    let out = std::path::Path::new("target/default_scenario");
    std::fs::create_dir_all(out)?;
    std::fs::write(out.join("hull_offsets.txt"), hull.offset_table(12)?)?;
    std::fs::write(out.join("hull_sections.csv"), hull.section_table_csv())?;
    let mesh = foilhull_model::mesh::hull_half_mesh(&hull, 10, 3)?;
    std::fs::write(
        out.join("hull.gdf"),
        foilhull_model::mesh::write_gdf(&mesh, 1.0, water.gravity_m_s2)?,
    )?;
    println!(
        "  wrote {0}/hull_offsets.txt, hull_sections.csv, hull.gdf ({1} panels, half hull)",
        out.display(),
        mesh.panel_count()
    );

    let t0 = Instant::now();
    let db = hydro_database(&hull, &StripOptions::default_for(&hull, speed))?;
    let t_strip = t0.elapsed();
    let def = ShipDefinition::new(hull, db, water, speed, 0.04)?;
    let t1 = Instant::now();
    let model = fit_database(&def.database, &SHIP_DOFS, &radiation_fit_options())?;
    let t_fit = t1.elapsed();
    println!(
        "  strip theory {:.0} ms, radiation fit {:.0} ms ({} states)",
        t_strip.as_secs_f64() * 1e3,
        t_fit.as_secs_f64() * 1e3,
        model.n_states()
    );

    println!("  natural periods at speed (s), undamped, with added mass:");
    for (d, name) in [(1, "heave"), (2, "roll"), (3, "pitch")] {
        println!(
            "    {name:<6} {:.2}",
            2.0 * PI / natural_frequency(&def, d)?
        );
    }

    let mut csv =
        String::from("lambda_over_L,omega_rad_s,omega_e_rad_s,heave_m_per_m,pitch_over_kA\n");
    println!("  RAOs in head seas (beta = 180 deg):");
    println!("    lambda/L   w (rad/s)  w_e (rad/s)  heave/A   pitch/(kA)");
    for n in 0..8 {
        let lol = 0.5 + 0.5 * n as f64;
        let k = 2.0 * PI / (lol * def.hull.length_m);
        let w = (k * def.water.gravity_m_s2).sqrt();
        let r = rao(&def, w, PI)?;
        println!(
            "    {lol:8.2} {w:10.3} {:12.3} {:9.3} {:11.3}",
            r.omega_encounter,
            r.motion[1].norm(),
            r.motion[3].norm() / k
        );
        let (heave, pitch) = (r.motion[1].norm(), r.motion[3].norm() / k);
        csv.push_str(&format!(
            "{lol},{w},{},{heave},{pitch}\n",
            r.omega_encounter
        ));
    }
    std::fs::write(out.join("rao_head_seas.csv"), csv)?;

    let spectrum = Spectrum::Bretschneider {
        hs_m: 5.0,
        tp_s: 11.0,
    };
    let omegas: Vec<f64> = (0..400).map(|i| 0.2 + 2.8 * i as f64 / 399.0).collect();
    let stats = response_statistics(&def, spectrum.density_fn(), PI, &omegas)?;
    let sea = SeaState::LongCrested {
        spectrum,
        heading_rad: PI,
        components: 200,
        seed: 1,
    };
    let waves = WaveField::new(&sea, &def.water, speed, 20.0)?;
    let mut ship = Ship::new(&def, &model, waves, TimeDomainOptions::default())?;
    let (duration, dt) = (1200.0, 0.05);
    let t2 = Instant::now();
    let mut sum2 = [0.0; 4];
    let mut n = 0usize;
    let mut eta2 = 0.0;
    let mut series = String::from("t_s,wave_elevation_m,sway_m,heave_m,roll_rad,pitch_rad\n");
    while ship.time_s() < duration - 1e-9 {
        ship.advance(dt)?;
        if ship.time_s() > 100.0 {
            let x = ship.displacement();
            for k in 0..4 {
                sum2[k] += x[k] * x[k];
            }
            eta2 += ship.wave_elevation(0.0, 0.0).powi(2);
            series.push_str(&format!(
                "{},{},{},{},{},{}\n",
                ship.time_s(),
                ship.wave_elevation(0.0, 0.0),
                x[0],
                x[1],
                x[2],
                x[3]
            ));
            n += 1;
        }
    }
    let wall = t2.elapsed().as_secs_f64();
    println!("  sea condition 5 (Bretschneider Hs 5 m, Tp 11 s, head seas), {duration:.0} s simulated in {wall:.2} s ({:.0}x real time):", duration / wall);
    println!(
        "    wave Hs at midship from the series: {:.2} m",
        4.0 * (eta2 / n as f64).sqrt()
    );
    println!("    dof      significant amplitude: time domain   frequency domain");
    for k in [1, 3] {
        let td = 2.0 * (sum2[k] / n as f64).sqrt();
        let unit = if k == 3 { 180.0 / PI } else { 1.0 };
        println!(
            "    {:<6} {:>24.3} {:>18.3} {}",
            SHIP_DOF_NAMES[k],
            td * unit,
            stats.significant_amplitude[k] * unit,
            if k == 3 { "deg" } else { "m" }
        );
    }
    std::fs::write(out.join("time_series.csv"), series)?;
    println!(
        "  wrote {}/rao_head_seas.csv and time_series.csv",
        out.display()
    );
    Ok(())
}
