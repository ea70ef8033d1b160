//! Strip theory against Capytaine (3D BEM) for the default ship at zero speed: radiation
//! coefficients, wave excitation and RAOs per frequency, with the relative error of strip
//! theory taken against Capytaine as the reference.
//!
//! Usage: `cargo run --release -p foilhull-model --example compare_capytaine [-- PREFIX]`
//! (default PREFIX: the fixture `model/tests/data/wamit/default_ship/ship`, made by
//! `export_mesh` + `scripts/capytaine_database.py` from the same `Hull::default_ship()`).
//!
//! Both ships go through the same path: `ShipDefinition::new(hull, db, water, 0, 0.04)` and
//! `frequency_domain::rao`, with the same mass matrix. Their hydrostatics differ only by the
//! mesh (Capytaine integrates the panels, strip theory the sections). The viscous roll damping
//! of the strip ship is copied into the Capytaine ship so that the roll comparison shows the
//! potential-flow difference alone.

use foilhull_model::dof::{HEAVE, PITCH, ROLL, SWAY};
use foilhull_model::frequency_domain::{natural_frequency, rao};
use foilhull_model::hull::Hull;
use foilhull_model::hydrodynamics::HydroDatabase;
use foilhull_model::ship::ShipDefinition;
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::wamit::read_database;
use foilhull_model::water::Water;
use std::f64::consts::{FRAC_PI_2, PI, TAU};
use std::path::{Path, PathBuf};

const ROLL_DAMPING_RATIO: f64 = 0.04;

const SUMMARY: &str = "
Where they differ and why (L = 50 m, L/B = 7.5; tested in tests/capytaine_vs_strip.rs):
* Hydrostatics agree (C33 0.02 %, C55 0.2 %, C44 0.6 %): same hull, panels vs sections.
* Heave/pitch RAOs in head seas agree within 5.2 % for lambda/L 1-4 and tend to 1 for long
  waves in both (Capytaine's long-wave pitch RAO is 1.04): the motions there are governed by
  hydrostatics and Froude-Krylov forces, which both compute alike. Below lambda/L = 1 the
  responses are small and pass through cancellations, so relative errors lose meaning.
* A33, A55: strip theory misses the 3D hump of added mass near kL ~ 3-6 (A33 -29 % at
  0.7 rad/s, A55 -43 % at 1 rad/s: pitch is dominated by the ends); at high frequency the 3D
  end effects lower A_inf (A33_inf +7 %, A55_inf +16 % in strip theory).
* B33, B55 at low frequency (w sqrt(L/g) < 2): strip theory's damping is several times too
  large (B33 x5 at 0.3 rad/s): each 2D section radiates as if alone, while the waves of a
  slender body cancel in 3D. This also tilts strip theory's long-wave pitch excitation.
* Head-sea excitation: strip |X3|, |X5| are 15-22 % high as lambda approaches L (no 3D
  diffraction at the ends). Beam seas: |X2|, |X4| within 5 % (2D flow is the right model).
* Roll: same viscous damping (zeta = 0.04) in both; natural frequencies within 0.3 %; the
  peak is 7 % lower in strip theory, whose wave damping B44 is ~9 % higher at resonance.
* BEM resolution: 640 / 1200 / 2240 half panels agree within 0.8 % in A33, B33, A55, B55 up
  to 2 rad/s; at 3 rad/s (lambda = 6.9 m) the 1200-panel fixture still differs from the
  2240-panel mesh by 6-7 % in heave. The interior lid (z = -1.09 m) removes irregular
  frequencies (the first one of the open hull is near 2.3 rad/s).";
const HEAD: f64 = PI;
const BEAM: f64 = FRAC_PI_2;

/// Relative error (%) of the strip-theory value `s` against Capytaine's `c`.
fn rel(s: f64, c: f64) -> f64 {
    100.0 * (s - c) / c
}

/// "strip capytaine error%" columns.
fn triple(s: f64, c: f64) -> String {
    format!("{s:>10.4e} {c:>10.4e} {:>+7.1}", rel(s, c))
}

fn triple_plain(s: f64, c: f64) -> String {
    format!("{s:>8.3} {c:>8.3} {:>+7.1}", rel(s, c))
}

struct Pair {
    strip: ShipDefinition,
    capy: ShipDefinition,
}

fn ships(prefix: &Path) -> Result<Pair, Box<dyn std::error::Error>> {
    let water = Water::default();
    let hull = Hull::default_ship()?;
    let strip_db = hydro_database(&hull, &StripOptions::default_for(&hull, 0.0))?;
    let capy_db = read_database(prefix, &water, 1.0)?;
    let strip = ShipDefinition::new(hull.clone(), strip_db, water, 0.0, ROLL_DAMPING_RATIO)?;
    let mut capy = ShipDefinition::new(hull, capy_db, water, 0.0, ROLL_DAMPING_RATIO)?;
    println!(
        "viscous roll damping B44v (zeta = {ROLL_DAMPING_RATIO}): strip {:.4e}, Capytaine's own \
         {:.4e} N m s (the strip value is used in both)",
        strip.viscous_damping[(ROLL, ROLL)],
        capy.viscous_damping[(ROLL, ROLL)]
    );
    capy.viscous_damping = strip.viscous_damping;
    Ok(Pair { strip, capy })
}

fn print_hydrostatics(p: &Pair) {
    let (cs, cc) = (
        &p.strip.database.hydrostatics,
        &p.capy.database.hydrostatics,
    );
    println!("\nhydrostatics about G (strip: sections, Capytaine: mesh)   strip  capytaine  err%");
    for (name, i, j) in [
        ("C33 (N/m)", HEAVE, HEAVE),
        ("C35 (N)", HEAVE, PITCH),
        ("C44 (N m)", ROLL, ROLL),
        ("C55 (N m)", PITCH, PITCH),
    ] {
        println!("  {name:<12} {}", triple(cs[(i, j)], cc[(i, j)]));
    }
}

fn print_radiation(p: &Pair, omegas: &[f64], length: f64, g: f64) {
    let (s, c) = (&p.strip.database, &p.capy.database);
    println!("\nzero-speed radiation about G: strip | Capytaine | error % (strip vs Capytaine)");
    println!(
        "{:>5} {:>5} | {:^29} | {:^29} | {:^29} | {:^29}",
        "w", "l/L", "A33 (kg)", "B33 (kg/s)", "A55 (kg m2)", "B55 (kg m2/s)"
    );
    for &w in omegas {
        let (a_s, b_s) = s.radiation_at(w);
        let (a_c, b_c) = c.radiation_at(w);
        println!(
            "{w:>5.2} {:>5.2} | {} | {} | {} | {}",
            TAU * g / (w * w) / length,
            triple(a_s[(HEAVE, HEAVE)], a_c[(HEAVE, HEAVE)]),
            triple(b_s[(HEAVE, HEAVE)], b_c[(HEAVE, HEAVE)]),
            triple(a_s[(PITCH, PITCH)], a_c[(PITCH, PITCH)]),
            triple(b_s[(PITCH, PITCH)], b_c[(PITCH, PITCH)]),
        );
    }
    let (ai_s, ai_c) = (&s.added_mass_infinite, &c.added_mass_infinite);
    println!(
        "  inf  |  A33 {}  A55 {}  A22 {}  A44 {}",
        triple(ai_s[(HEAVE, HEAVE)], ai_c[(HEAVE, HEAVE)]),
        triple(ai_s[(PITCH, PITCH)], ai_c[(PITCH, PITCH)]),
        triple(ai_s[(SWAY, SWAY)], ai_c[(SWAY, SWAY)]),
        triple(ai_s[(ROLL, ROLL)], ai_c[(ROLL, ROLL)]),
    );
    println!("\nsway and roll (about G): strip | Capytaine | error %");
    println!(
        "{:>5} | {:^29} | {:^29} | {:^29}",
        "w", "A22 (kg)", "A44 (kg m2)", "B44 (kg m2/s)"
    );
    for &w in omegas.iter().step_by(2) {
        let (a_s, b_s) = s.radiation_at(w);
        let (a_c, b_c) = c.radiation_at(w);
        println!(
            "{w:>5.2} | {} | {} | {}",
            triple(a_s[(SWAY, SWAY)], a_c[(SWAY, SWAY)]),
            triple(a_s[(ROLL, ROLL)], a_c[(ROLL, ROLL)]),
            triple(b_s[(ROLL, ROLL)], b_c[(ROLL, ROLL)]),
        );
    }
}

fn excitation(db: &HydroDatabase, w: f64, heading: f64, dof: usize) -> f64 {
    db.excitation_at(w, heading)[dof].norm()
}

fn print_excitation(p: &Pair, omegas: &[f64]) {
    let (s, c) = (&p.strip.database, &p.capy.database);
    let c33 = c.hydrostatics[(HEAVE, HEAVE)];
    let c55 = c.hydrostatics[(PITCH, PITCH)];
    let c44 = c.hydrostatics[(ROLL, ROLL)];
    println!(
        "\nexcitation per unit wave amplitude, normalised: |X3|/C33, |X5|/(k C55) head seas; \
         |X2|/C33, |X4|/(k C44) beam seas (C of Capytaine)"
    );
    println!(
        "{:>5} | {:^24} | {:^24} | {:^24} | {:^24}",
        "w", "|X3| head", "|X5| head", "|X2| beam", "|X4| beam"
    );
    for &w in omegas {
        let k = w * w / Water::default().gravity_m_s2;
        let x = |db: &HydroDatabase, h: f64, d: usize, scale: f64| excitation(db, w, h, d) / scale;
        println!(
            "{w:>5.2} | {} | {} | {} | {}",
            triple_plain(x(s, HEAD, HEAVE, c33), x(c, HEAD, HEAVE, c33)),
            triple_plain(x(s, HEAD, PITCH, k * c55), x(c, HEAD, PITCH, k * c55)),
            triple_plain(x(s, BEAM, SWAY, c33), x(c, BEAM, SWAY, c33)),
            triple_plain(x(s, BEAM, ROLL, k * c44), x(c, BEAM, ROLL, k * c44)),
        );
    }
}

/// |RAO| of the four ship dofs (sway, heave, roll, pitch), rotations per wave slope k A.
fn rao_amplitudes(
    def: &ShipDefinition,
    w: f64,
    heading: f64,
) -> Result<[f64; 4], Box<dyn std::error::Error>> {
    let r = rao(def, w, heading)?;
    let k = r.wavenumber;
    Ok([
        r.motion[0].norm(),
        r.motion[1].norm(),
        r.motion[2].norm() / k,
        r.motion[3].norm() / k,
    ])
}

fn print_raos(
    p: &Pair,
    omegas: &[f64],
    length: f64,
    g: f64,
) -> Result<(), Box<dyn std::error::Error>> {
    println!(
        "\nRAOs at zero speed (same mass, same viscous roll damping): heave |z|/A and pitch \
         |theta|/(kA) in head seas, roll |phi|/(kA) in beam seas"
    );
    println!(
        "{:>5} {:>5} | {:^24} | {:^24} | {:^24}",
        "w", "l/L", "heave head", "pitch head", "roll beam"
    );
    for &w in omegas {
        let (hs, hc) = (
            rao_amplitudes(&p.strip, w, HEAD)?,
            rao_amplitudes(&p.capy, w, HEAD)?,
        );
        let (bs, bc) = (
            rao_amplitudes(&p.strip, w, BEAM)?,
            rao_amplitudes(&p.capy, w, BEAM)?,
        );
        println!(
            "{w:>5.2} {:>5.2} | {} | {} | {}",
            TAU * g / (w * w) / length,
            triple_plain(hs[1], hc[1]),
            triple_plain(hs[3], hc[3]),
            triple_plain(bs[2], bc[2]),
        );
    }
    println!("\nnatural frequencies (rad/s), undamped, with added mass: strip | Capytaine | err%");
    for (d, name) in [(1, "heave"), (2, "roll"), (3, "pitch")] {
        println!(
            "  {name:<6} {}",
            triple_plain(
                natural_frequency(&p.strip, d)?,
                natural_frequency(&p.capy, d)?
            )
        );
    }
    // Roll resonance peak in beam seas on a fine grid.
    let peak = |def: &ShipDefinition| -> Result<(f64, f64), Box<dyn std::error::Error>> {
        let mut best = (0.0, 0.0);
        for i in 0..=400 {
            let w = 0.5 + 1.5 * i as f64 / 400.0;
            let r = rao_amplitudes(def, w, BEAM)?[2];
            if r > best.1 {
                best = (w, r);
            }
        }
        Ok(best)
    };
    let (ps, pc) = (peak(&p.strip)?, peak(&p.capy)?);
    println!(
        "  roll peak in beam seas: strip |phi|/(kA) = {:.3} at {:.4} rad/s, Capytaine {:.3} at \
         {:.4} rad/s ({:+.1} %)",
        ps.1,
        ps.0,
        pc.1,
        pc.0,
        rel(ps.1, pc.1)
    );
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let prefix = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/wamit/default_ship/ship")
        });
    let pair = ships(&prefix)?;
    let length = pair.strip.hull.length_m;
    let g = pair.strip.water.gravity_m_s2;
    println!(
        "{} at zero speed: strip theory ({} sections) vs Capytaine ({})",
        pair.strip.hull.name,
        pair.strip.hull.sections.len(),
        prefix.display()
    );
    // Capytaine's frequencies that lie in the strip-theory tables (no extrapolation).
    let omegas: Vec<f64> = pair
        .capy
        .database
        .omega
        .iter()
        .copied()
        .filter(|&w| w >= pair.strip.database.omega[0] - 1e-6 && w <= 3.0 + 1e-6)
        .collect();
    print_hydrostatics(&pair);
    print_radiation(&pair, &omegas, length, g);
    let exc: Vec<f64> = pair
        .capy
        .database
        .excitation_omega
        .iter()
        .copied()
        .filter(|&w| w >= pair.strip.database.omega[0] - 1e-6)
        .collect();
    print_excitation(&pair, &exc);
    print_raos(&pair, &exc, length, g)?;
    println!("{SUMMARY}");
    Ok(())
}
