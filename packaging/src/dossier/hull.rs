//! The hull's sections of the dossier: the Wigley III against Journee's towing tank (strip
//! theory and the project's Capytaine database with the code's speed terms), the same hull's
//! strip theory against Capytaine at zero speed, and the default ship's strip theory against
//! its Capytaine database.

use super::html::{code, fmt, table, Figure, Section, Summary, Verdict};
use crate::plot::{self, Panel, Series, Style};
use foilhull_model::dof::{HEAVE, PITCH};
use foilhull_model::frequency_domain::rao;
use foilhull_model::hull::Hull;
use foilhull_model::hydrodynamics::HydroDatabase;
use foilhull_model::ship::ShipDefinition;
use foilhull_model::strip::{hydro_database, SectionMethod, StripOptions};
use foilhull_model::wamit::read_database;
use foilhull_model::water::Water;
use foilhull_tests::paths;
use std::f64::consts::{PI, TAU};
use std::fmt::Write;

#[path = "../../../model/tests/common/journee_tank.rs"]
mod journee;

type Res<T> = Result<T, String>;

fn err(what: &str) -> impl Fn(foilhull_model::ModelError) -> String + '_ {
    move |e| format!("{what}: {e}")
}

/// The Froude numbers of Journee's runs.
pub const FROUDES: [f64; 4] = [0.0, 0.2, 0.3, 0.4];
/// Issue 9's goal for the RMS amplitude errors against the tank.
const TANK_GOAL: f64 = 0.10;
/// The bounds `model/tests/capytaine_wigley.rs` asserts on the RMS errors (heave, pitch) per
/// Froude number: strip theory (`tank_errors_at_zero_speed`, `..._at_speed_...`), and the
/// Capytaine database with the STF speed terms.
const STRIP_BOUNDS: [(f64, f64); 4] = [(0.05, 0.125), (0.085, 0.19), (0.20, 0.35), (0.27, 0.47)];
const CAPYTAINE_BOUNDS: [(f64, f64); 4] = [(0.05, 0.12), (0.08, 0.27), (0.16, 0.37), (0.24, 0.43)];

/// Wave frequency (rad/s) of a wave `lambda_over_l` hull lengths long.
fn omega_of(lambda_over_l: f64, length_m: f64, g: f64) -> f64 {
    (g * TAU / (lambda_over_l * length_m)).sqrt()
}

fn lambda_over_l(omega: f64, length_m: f64, g: f64) -> f64 {
    TAU * g / (omega * omega) / length_m
}

/// Heave z/zeta and pitch theta L/(2 pi zeta) in head seas.
fn heave_pitch(def: &ShipDefinition, omega: f64) -> Res<(f64, f64)> {
    let r = rao(def, omega, PI).map_err(err("RAO"))?;
    Ok((
        r.motion[1].norm(),
        r.motion[3].norm() * def.hull.length_m / TAU,
    ))
}

/// Strip theory of the Wigley III at `speed`, evaluated exactly at `omegas` (head seas): the
/// radiation at their encounter frequencies and the excitation at the waves' own, so that no
/// table is interpolated.
fn wigley_strip_at(hull: &Hull, water: Water, speed: f64, omegas: &[f64]) -> Res<ShipDefinition> {
    let g = water.gravity_m_s2;
    let mut waves = omegas.to_vec();
    waves.sort_by(f64::total_cmp);
    waves.dedup();
    let mut encounter: Vec<f64> = waves.iter().map(|&w| w + w * w / g * speed).collect();
    if encounter.len() == 1 {
        encounter.push(encounter[0] * 1.001);
    }
    let options = StripOptions {
        omega: encounter,
        excitation_omega: waves,
        headings: vec![PI],
        water,
        ..StripOptions::default_for(hull, speed)
    };
    let db = hydro_database(hull, &options).map_err(err("Wigley III strip theory"))?;
    // GM < 0: the tank held roll; head seas do not excite it.
    ShipDefinition::new(hull.clone(), db, water, speed, 0.0).map_err(err("Wigley III ship"))
}

/// One Froude number of the tank comparison.
pub struct TankRow {
    pub froude: f64,
    pub runs: usize,
    /// RMS amplitude errors (heave, pitch): strip theory, Capytaine with STF speed terms.
    pub strip: (f64, f64),
    pub capytaine: (f64, f64),
    /// The pitch peaks over the tank's wave lengths: (lambda/L, pitch) of the computed peak
    /// and of the tank's (the mean of its runs at a wave length), and the computed pitch over
    /// the tank's at the computed peak's wave length.
    pub computed_peak: (f64, f64),
    pub tank_peak: (f64, f64),
    pub over_prediction_at_peak: f64,
    /// The run of the largest pitch error: (lambda/L, tank, strip theory), and the RMS pitch
    /// error without it.
    pub worst_pitch_run: (f64, f64, f64),
    pub pitch_rms_without_worst: f64,
    /// (lambda/L, heave, pitch): tank runs, strip theory at them, Capytaine on a fine grid.
    tank_points: Vec<(f64, f64, f64)>,
    strip_points: Vec<(f64, f64, f64)>,
    capytaine_curve: Vec<(f64, f64, f64)>,
}

/// The Wigley III at zero speed: strip theory against Capytaine over Capytaine's frequencies
/// of lambda/L 0.3-4.
pub struct ZeroSpeed {
    /// Mean |strip/Capytaine - 1| of |heave|, |pitch| RAOs over lambda/L 0.3-4 and over
    /// lambda/L > 0.8, and of A33, B33, A55, B55 over 0.3-4.
    pub heave: (f64, f64),
    pub pitch: (f64, f64),
    pub coefficients: [(&'static str, f64, f64); 4],
    pub frequencies: usize,
    curves: Vec<Vec<(f64, f64)>>,
}

/// The default ship (the FMU's hull) at zero speed: strip theory against its Capytaine
/// database, head seas.
pub struct DefaultShip {
    /// Largest |strip/Capytaine - 1| of heave and pitch over lambda/L 1-4 and where (lambda/L).
    pub heave: (f64, f64),
    pub pitch: (f64, f64),
    curves: [Vec<(f64, f64)>; 4],
}

pub struct Hulls {
    pub volume: f64,
    pub block: f64,
    pub mass: f64,
    pub tank: Vec<TankRow>,
    pub zero_speed: ZeroSpeed,
    pub default_ship: DefaultShip,
}

fn wamit(prefix: &str) -> std::path::PathBuf {
    paths::workspace_root()
        .join("model/tests/data/wamit")
        .join(prefix)
}

fn rms(errors: &[(f64, f64)]) -> (f64, f64) {
    let n = errors.len().max(1) as f64;
    (
        (errors.iter().map(|e| e.0 * e.0).sum::<f64>() / n).sqrt(),
        (errors.iter().map(|e| e.1 * e.1).sum::<f64>() / n).sqrt(),
    )
}

pub fn compute() -> Res<Hulls> {
    let water = journee::tank_water();
    let g = water.gravity_m_s2;
    let hull = Hull::wigley3(&water).map_err(err("Hull::wigley3"))?;
    let l = hull.length_m;
    let h = hull.hydrostatics(&water);
    let capy_db = read_database(&wamit("wigley3/wigley3"), &water, 1.0)
        .map_err(err("the Wigley III Capytaine database"))?;
    let mut tank = Vec::new();
    for froude in FROUDES {
        let speed = froude * (g * l).sqrt();
        let runs = journee::runs(froude);
        let omegas: Vec<f64> = runs
            .iter()
            .map(|r| omega_of(r.wavelength_ratio, l, g))
            .collect();
        let strip = wigley_strip_at(&hull, water, speed, &omegas)?;
        let capy = ShipDefinition::new(hull.clone(), capy_db.clone(), water, speed, 0.0)
            .map_err(err("Wigley III ship on the Capytaine database"))?;
        let (mut e_strip, mut e_capy) = (Vec::new(), Vec::new());
        let (mut tank_points, mut strip_points) = (Vec::new(), Vec::new());
        for (run, &w) in runs.iter().zip(&omegas) {
            let (sh, sp) = heave_pitch(&strip, w)?;
            let (ch, cp) = heave_pitch(&capy, w)?;
            e_strip.push((sh - run.heave, sp - run.pitch));
            e_capy.push((ch - run.heave, cp - run.pitch));
            tank_points.push((run.wavelength_ratio, run.heave, run.pitch));
            if !strip_points
                .iter()
                .any(|p: &(f64, f64, f64)| p.0 == run.wavelength_ratio)
            {
                strip_points.push((run.wavelength_ratio, sh, sp));
            }
        }
        strip_points.sort_by(|a, b| a.0.total_cmp(&b.0));
        let capytaine_curve = (0..=60)
            .map(|i| {
                let lol = 0.4 + 2.2 * i as f64 / 60.0;
                heave_pitch(&capy, omega_of(lol, l, g)).map(|(a, b)| (lol, a, b))
            })
            .collect::<Res<Vec<_>>>()?;
        // The tank's mean pitch per wave length, in the order of strip_points.
        let tank_mean: Vec<(f64, f64)> = strip_points
            .iter()
            .map(|p| {
                let at: Vec<f64> = tank_points
                    .iter()
                    .filter(|t| t.0 == p.0)
                    .map(|t| t.2)
                    .collect();
                (p.0, at.iter().sum::<f64>() / at.len().max(1) as f64)
            })
            .collect();
        let peak = |v: &mut dyn Iterator<Item = (f64, f64)>| {
            v.fold(
                (f64::NAN, f64::NEG_INFINITY),
                |a, b| if b.1 > a.1 { b } else { a },
            )
        };
        let computed_peak = peak(&mut strip_points.iter().map(|p| (p.0, p.2)));
        let tank_peak = peak(&mut tank_mean.iter().copied());
        let at_computed_peak = tank_mean
            .iter()
            .find(|t| t.0 == computed_peak.0)
            .map_or(f64::NAN, |t| t.1);
        let worst = (0..runs.len())
            .max_by(|&a, &b| e_strip[a].1.abs().total_cmp(&e_strip[b].1.abs()))
            .unwrap_or(0);
        let others: Vec<(f64, f64)> = e_strip
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != worst)
            .map(|(_, e)| *e)
            .collect();
        tank.push(TankRow {
            worst_pitch_run: (
                runs[worst].wavelength_ratio,
                runs[worst].pitch,
                runs[worst].pitch + e_strip[worst].1,
            ),
            pitch_rms_without_worst: rms(&others).1,
            froude,
            runs: runs.len(),
            strip: rms(&e_strip),
            capytaine: rms(&e_capy),
            computed_peak,
            tank_peak,
            over_prediction_at_peak: computed_peak.1 / at_computed_peak,
            tank_points,
            strip_points,
            capytaine_curve,
        });
    }
    let zero_speed = zero_speed(&hull, water, &capy_db)?;
    Ok(Hulls {
        volume: h.volume_m3,
        block: h.block_coefficient,
        mass: hull.mass.mass_kg,
        tank,
        zero_speed,
        default_ship: default_ship()?,
    })
}

/// Mean |s/c - 1| of `f` over `omegas`.
fn mean_rel(omegas: &[f64], f: impl Fn(f64) -> Res<(f64, f64)>) -> Res<f64> {
    let mut sum = 0.0;
    for &w in omegas {
        let (s, c) = f(w)?;
        sum += (s / c - 1.0).abs();
    }
    Ok(sum / omegas.len().max(1) as f64)
}

fn zero_speed(hull: &Hull, water: Water, capy_db: &HydroDatabase) -> Res<ZeroSpeed> {
    let g = water.gravity_m_s2;
    let l = hull.length_m;
    // Capytaine's frequencies of lambda/L 0.3-4, as model/tests/capytaine_wigley.rs takes them.
    let band: Vec<f64> = capy_db
        .omega
        .iter()
        .copied()
        .filter(|&w| (0.299..=4.01).contains(&lambda_over_l(w, l, g)))
        .collect();
    let long: Vec<f64> = band
        .iter()
        .copied()
        .filter(|&w| lambda_over_l(w, l, g) > 0.8)
        .collect();
    let strip = wigley_strip_at(hull, water, 0.0, &band)?;
    let capy = ShipDefinition::new(hull.clone(), capy_db.clone(), water, 0.0, 0.0)
        .map_err(err("Wigley III ship on the Capytaine database"))?;
    let motion = |heave: bool| {
        let (strip, capy) = (&strip, &capy);
        move |w: f64| -> Res<(f64, f64)> {
            let (s, c) = (heave_pitch(strip, w)?, heave_pitch(capy, w)?);
            Ok(if heave { (s.0, c.0) } else { (s.1, c.1) })
        }
    };
    let coefficient = |damping: bool, i: usize| {
        let (strip, capy) = (&strip.database, capy_db);
        move |w: f64| -> Res<(f64, f64)> {
            let (a, b) = (strip.radiation_at(w), capy.radiation_at(w));
            Ok(if damping {
                (a.1[(i, i)], b.1[(i, i)])
            } else {
                (a.0[(i, i)], b.0[(i, i)])
            })
        }
    };
    let heave = (
        mean_rel(&band, motion(true))?,
        mean_rel(&long, motion(true))?,
    );
    let pitch = (
        mean_rel(&band, motion(false))?,
        mean_rel(&long, motion(false))?,
    );
    let coefficients = [
        ("A33", mean_rel(&band, coefficient(false, HEAVE))?, 0.25),
        ("B33", mean_rel(&band, coefficient(true, HEAVE))?, 0.11),
        ("A55", mean_rel(&band, coefficient(false, PITCH))?, 0.40),
        ("B55", mean_rel(&band, coefficient(true, PITCH))?, 1.60),
    ];
    // Curves over lambda/L for the figure: strip, Capytaine (heave, pitch), and the added
    // masses over w sqrt(L/g), non-dimensional by rho V and rho V L^2.
    let rho_v = water.density_kg_m3 * hull.hydrostatics(&water).volume_m3;
    let mut curves = vec![Vec::new(); 8];
    let mut sorted = band.clone();
    sorted.sort_by(f64::total_cmp);
    for &w in &sorted {
        let lol = lambda_over_l(w, l, g);
        let (s, c) = (heave_pitch(&strip, w)?, heave_pitch(&capy, w)?);
        curves[0].push((lol, s.0));
        curves[1].push((lol, c.0));
        curves[2].push((lol, s.1));
        curves[3].push((lol, c.1));
        let nd = w * (l / g).sqrt();
        let (a_s, a_c) = (strip.database.radiation_at(w).0, capy_db.radiation_at(w).0);
        curves[4].push((nd, a_s[(HEAVE, HEAVE)] / rho_v));
        curves[5].push((nd, a_c[(HEAVE, HEAVE)] / rho_v));
        curves[6].push((nd, a_s[(PITCH, PITCH)] / (rho_v * l * l)));
        curves[7].push((nd, a_c[(PITCH, PITCH)] / (rho_v * l * l)));
    }
    Ok(ZeroSpeed {
        heave,
        pitch,
        coefficients,
        frequencies: band.len(),
        curves,
    })
}

fn default_ship() -> Res<DefaultShip> {
    let water = Water::default();
    let hull = Hull::default_ship().map_err(err("Hull::default_ship"))?;
    let (l, g) = (hull.length_m, water.gravity_m_s2);
    let capy_db = read_database(&wamit("default_ship/ship"), &water, 1.0)
        .map_err(err("the default ship's Capytaine database"))?;
    // As model/tests/capytaine_vs_strip.rs: strip theory exactly at Capytaine's frequencies
    // (from 0.2 rad/s), Lewis sections; head seas only (the heave and pitch here do not
    // depend on the other headings).
    let options = StripOptions {
        omega: capy_db
            .omega
            .iter()
            .copied()
            .filter(|&w| w >= 0.2 - 1e-6)
            .collect(),
        excitation_omega: capy_db.excitation_omega.clone(),
        headings: vec![PI],
        speed_m_s: 0.0,
        water,
        sections: SectionMethod::Lewis,
        ..StripOptions::default_for(&hull, 0.0)
    };
    let strip_db = hydro_database(&hull, &options).map_err(err("default ship strip theory"))?;
    let strip = ShipDefinition::new(hull.clone(), strip_db, water, 0.0, 0.04)
        .map_err(err("default ship"))?;
    let capy = ShipDefinition::new(hull, capy_db, water, 0.0, 0.04).map_err(err("default ship"))?;
    let per_slope = |def: &ShipDefinition, w: f64| -> Res<(f64, f64)> {
        let r = rao(def, w, PI).map_err(err("RAO"))?;
        Ok((r.motion[1].norm(), r.motion[3].norm() / r.wavenumber))
    };
    let (mut heave, mut pitch) = ((0.0f64, 0.0), (0.0f64, 0.0));
    let mut curves: [Vec<(f64, f64)>; 4] = Default::default();
    let mut omegas: Vec<f64> = capy
        .database
        .omega
        .iter()
        .copied()
        .filter(|&w| w >= 0.2 - 1e-6)
        .collect();
    omegas.sort_by(f64::total_cmp);
    for &w in &omegas {
        let lol = lambda_over_l(w, l, g);
        let (s, c) = (per_slope(&strip, w)?, per_slope(&capy, w)?);
        if (0.3..=4.5).contains(&lol) {
            curves[0].push((lol, s.0));
            curves[1].push((lol, c.0));
            curves[2].push((lol, s.1));
            curves[3].push((lol, c.1));
        }
        // The test's band: Capytaine's frequencies of 0.55-1.1 rad/s (lambda/L 1-4).
        if (0.55 - 1e-6..=1.1 + 1e-6).contains(&w) {
            let (eh, ep) = ((s.0 / c.0 - 1.0).abs(), (s.1 / c.1 - 1.0).abs());
            if eh > heave.0 {
                heave = (eh, lol);
            }
            if ep > pitch.0 {
                pitch = (ep, lol);
            }
        }
    }
    Ok(DefaultShip {
        heave,
        pitch,
        curves,
    })
}

fn series(legend: &str, colour: &'static str, style: Style, points: Vec<(f64, f64)>) -> Series {
    Series {
        legend: legend.into(),
        colour,
        style,
        points,
    }
}

fn panel(title: String, x_label: &str, y_label: &str, x: (f64, f64), y: (f64, f64)) -> Panel {
    Panel {
        title,
        x_label: x_label.into(),
        y_label: y_label.into(),
        x_range: x,
        y_range: y,
        log_x: false,
        series: Vec::new(),
    }
}

/// A tidy top of the axis of column `k` (1 heave, 2 pitch) over both point sets, at least 2.
fn axis_top(a: &[(f64, f64, f64)], b: &[(f64, f64, f64)], k: usize) -> f64 {
    let m = a
        .iter()
        .chain(b)
        .map(|p| if k == 1 { p.1 } else { p.2 })
        .fold(0.0, f64::max);
    (m * 1.35 * 2.0).ceil().max(4.0) / 2.0
}

fn tank_figure(h: &Hulls) -> String {
    let mut panels = Vec::new();
    for row in &h.tank {
        for (k, name) in [(1, "heave z/zeta"), (2, "pitch theta L/(2 pi zeta)")] {
            let pick = |v: &[(f64, f64, f64)]| -> Vec<(f64, f64)> {
                v.iter()
                    .map(|p| (p.0, if k == 1 { p.1 } else { p.2 }))
                    .collect()
            };
            let mut p = panel(
                format!("Fn {}: {name}", row.froude),
                "wave length / L",
                name.split(' ').next().unwrap_or(""),
                (0.4, 2.6),
                (0.0, axis_top(&row.tank_points, &row.strip_points, k)),
            );
            p.series = vec![
                series(
                    "Journee's tank",
                    plot::BLACK,
                    Style::Markers,
                    pick(&row.tank_points),
                ),
                series(
                    "FoilHull strip theory (close-fit, STF)",
                    plot::WITH_COLOUR,
                    Style::LineMarkers,
                    pick(&row.strip_points),
                ),
                series(
                    "Capytaine (zero speed) + STF speed terms",
                    plot::ORANGE,
                    Style::Dashed,
                    pick(&row.capytaine_curve),
                ),
            ];
            panels.push(p);
        }
    }
    plot::grid(
        "fig-tank",
        "Wigley III in regular head waves: FoilHull against Journee's towing tank (1992)",
        2,
        &panels,
    )
}

fn zero_speed_figure(z: &ZeroSpeed, tank_fn0: &TankRow) -> String {
    let c = &z.curves;
    let tank = |k: usize| -> Vec<(f64, f64)> {
        tank_fn0
            .tank_points
            .iter()
            .map(|p| (p.0, if k == 1 { p.1 } else { p.2 }))
            .collect()
    };
    let mut a = panel(
        "heave z/zeta, Fn 0".into(),
        "wave length / L",
        "heave",
        (0.0, 4.0),
        (0.0, 1.5),
    );
    a.series = vec![
        series("Journee's tank", plot::BLACK, Style::Markers, tank(1)),
        series(
            "strip theory (close-fit)",
            plot::WITH_COLOUR,
            Style::LineMarkers,
            c[0].clone(),
        ),
        series("Capytaine", plot::ORANGE, Style::Dashed, c[1].clone()),
    ];
    let mut b = panel(
        "pitch theta L/(2 pi zeta), Fn 0".into(),
        "wave length / L",
        "pitch",
        (0.0, 4.0),
        (0.0, 1.5),
    );
    b.series = vec![
        series("Journee's tank", plot::BLACK, Style::Markers, tank(2)),
        series(
            "strip theory (close-fit)",
            plot::WITH_COLOUR,
            Style::LineMarkers,
            c[2].clone(),
        ),
        series("Capytaine", plot::ORANGE, Style::Dashed, c[3].clone()),
    ];
    let top = |v: &[(f64, f64)], w: &[(f64, f64)]| {
        let m = v.iter().chain(w).map(|p| p.1).fold(0.0, f64::max);
        (m * 1.15 * 20.0).ceil() / 20.0
    };
    let mut a33 = panel(
        "heave added mass A33 / (rho V)".into(),
        "w sqrt(L/g)",
        "A33 / (rho V)",
        (1.0, 5.0),
        (0.0, top(&c[4], &c[5])),
    );
    a33.series = vec![
        series(
            "strip theory",
            plot::WITH_COLOUR,
            Style::LineMarkers,
            c[4].clone(),
        ),
        series("Capytaine", plot::ORANGE, Style::Dashed, c[5].clone()),
    ];
    let mut a55 = panel(
        "pitch added mass A55 / (rho V L^2)".into(),
        "w sqrt(L/g)",
        "A55 / (rho V L^2)",
        (1.0, 5.0),
        (0.0, top(&c[6], &c[7])),
    );
    a55.series = vec![
        series(
            "strip theory",
            plot::WITH_COLOUR,
            Style::LineMarkers,
            c[6].clone(),
        ),
        series("Capytaine", plot::ORANGE, Style::Dashed, c[7].clone()),
    ];
    plot::grid(
        "fig-capy-wigley",
        "Wigley III at zero speed: strip theory against the project's Capytaine database",
        2,
        &[a, b, a33, a55],
    )
}

fn default_ship_figure(d: &DefaultShip) -> String {
    let c = &d.curves;
    let mut a = panel(
        "heave / wave amplitude".into(),
        "wave length / L",
        "heave",
        (0.0, 4.5),
        (0.0, 1.5),
    );
    a.series = vec![
        series(
            "strip theory (Lewis)",
            plot::WITH_COLOUR,
            Style::LineMarkers,
            c[0].clone(),
        ),
        series("Capytaine", plot::ORANGE, Style::Dashed, c[1].clone()),
    ];
    let mut b = panel(
        "pitch / wave slope kA".into(),
        "wave length / L",
        "pitch",
        (0.0, 4.5),
        (0.0, 1.5),
    );
    b.series = vec![
        series(
            "strip theory (Lewis)",
            plot::WITH_COLOUR,
            Style::LineMarkers,
            c[2].clone(),
        ),
        series("Capytaine", plot::ORANGE, Style::Dashed, c[3].clone()),
    ];
    plot::grid(
        "fig-capy-default",
        "The default ship (L 50 m) at zero speed in head seas: strip theory against Capytaine",
        2,
        &[a, b],
    )
}

fn within(x: f64, bound: f64) -> &'static str {
    if x < bound {
        "yes"
    } else {
        "NO"
    }
}

/// The sections: the tank, Capytaine (Wigley and the default ship).
pub fn sections(h: &Hulls) -> (Vec<Section>, Vec<Summary>) {
    let mut summary = Vec::new();
    // --- The towing tank.
    let mut body = String::new();
    let _ = writeln!(
        body,
        "<p>What is compared: the heave and pitch amplitudes of the Wigley III model (L 3 m, B 0.3 m, \
         T 0.1875 m, free in heave and pitch) in regular head waves at Froude numbers 0, 0.2, 0.3 \
         and 0.4, computed by FoilHull's strip theory (close-fit sections, the FMU's default for a \
         hull with lines; Salvesen-Tuck-Faltinsen forward-speed terms; {preset}) and by the \
         project's Capytaine 3.0.0 database of the same exact lines (zero speed, with the code's STF \
         speed terms applied at U, as the FMU uses any <code>hull.database</code>), against every \
         measured run.</p>\n\
         <p>Source: J.M.J. Journee, <i>Experiments and Calculations on Four Wigley Hullforms in Head \
         Waves</i>, Delft University of Technology, Ship Hydromechanics Laboratory, Report 0909, \
         1992, Tables 8-III and 10-III, transcribed in {csv}.</p>\n\
         <p>The preset's particulars against the report: volume {vol} m<sup>3</sup> (report 0.0780), \
         block coefficient {cb} (report 0.4622), mass {mass} kg (report 78.0); \
         <code>model/tests/hull_wigley.rs</code> asserts each within 0.2 %.</p>",
        preset = code("hull.preset = \"wigley3\""),
        csv = code("model/tests/data/wigley3_journee1992.csv"),
        vol = fmt(h.volume, 5),
        cb = fmt(h.block, 4),
        mass = fmt(h.mass, 2),
    );
    body.push_str(
        &Figure::new(
            tank_figure(h),
            "Heave and pitch amplitudes against the wave length. Circles: the tank (several wave \
         amplitudes per wave length where the report has them); blue: strip theory evaluated at \
         the tank's wave lengths; orange dashed: the Capytaine database with the speed terms.",
            "cargo run --release -p foilhull-model --example wigley_tank",
        )
        .html(),
    );
    let mut rows = Vec::new();
    for (i, r) in h.tank.iter().enumerate() {
        let (sb, cb) = (STRIP_BOUNDS[i], CAPYTAINE_BOUNDS[i]);
        rows.push(vec![
            format!("{}", r.froude),
            r.runs.to_string(),
            format!("{} / {}", fmt(r.strip.0, 3), fmt(r.strip.1, 3)),
            format!("{} / {}", fmt(sb.0, 3), fmt(sb.1, 3)),
            format!("{} / {}", within(r.strip.0, sb.0), within(r.strip.1, sb.1)),
            format!("{} / {}", fmt(r.capytaine.0, 3), fmt(r.capytaine.1, 3)),
            format!("{} / {}", fmt(cb.0, 3), fmt(cb.1, 3)),
            format!(
                "{} at {} / {} at {}; {}",
                fmt(r.computed_peak.1, 2),
                fmt(r.computed_peak.0, 2),
                fmt(r.tank_peak.1, 2),
                fmt(r.tank_peak.0, 2),
                fmt(r.over_prediction_at_peak, 2)
            ),
            format!(
                "{} / {}",
                within(r.strip.0, TANK_GOAL),
                within(r.strip.1, TANK_GOAL)
            ),
        ]);
    }
    body.push_str(&table(
        &[
            "Fn",
            "runs",
            "strip RMS heave / pitch",
            "bound asserted",
            "within",
            "Capytaine + STF RMS",
            "bound asserted",
            "pitch peak: strip at lambda/L / tank at lambda/L; strip / tank at the strip's peak",
            "within the goal 0.10",
        ],
        &rows,
    ));
    let fn3 = &h.tank[2];
    let fn4 = &h.tank[3];
    let _ = writeln!(
        body,
        "<p>Errors: the RMS over every run of the Froude number of the amplitude differences, \
         heave z/zeta and pitch theta L/(2 pi zeta) (the report's units); strip theory here is \
         evaluated exactly at the runs' frequencies (no interpolation in its tables), the FMU's \
         default frequency grids interpolate linearly between theirs. Tolerances: the bounds \
         {test} asserts (the measured values rounded up modestly, so that a change in the \
         physics fails them), and issue 9's goal of 0.10.</p>\n\
         <p>Known disagreement: at Fn 0.3 and 0.4 the computed pitch peaks at shorter waves than \
         the tank's (lambda/L {c3} and {c4} against {t3} and {t4}), where the computed pitch is \
         {r3} and {r4} times the measured; the heave peak moves with it. Neither strip theory nor the zero-speed 3D database with the speed terms reaches 0.10 \
         there. The error left at speed is the forward-speed model's (the zero-speed errors are \
         small; 16 forward-speed formulations were measured, README.md \"The hull against a \
         towing tank\"), which the project leaves to a 3D forward-speed (Rankine panel) method. \
         At Fn 0 most of the pitch error is one run (lambda/L {wl}: the tank's {wt} against \
         {ws}; without it the RMS pitch error is {wr}).</p>\n\
         <p>Reproduce: {ex} (the per-run table; <code>lewis</code> and <code>osm</code> variants, \
         <code>candidates</code> for the forward-speed formulations tried); {t1}; through the FMU \
         (time domain, <code>hull.preset = \"wigley3\"</code>, <code>ship.restraint = 1</code>) \
         {t2}.</p>",
        test = code("model/tests/capytaine_wigley.rs"),
        wl = fmt(h.tank[0].worst_pitch_run.0, 2),
        wt = fmt(h.tank[0].worst_pitch_run.1, 2),
        ws = fmt(h.tank[0].worst_pitch_run.2, 2),
        wr = fmt(h.tank[0].pitch_rms_without_worst, 3),
        r3 = fmt(fn3.over_prediction_at_peak, 1),
        r4 = fmt(fn4.over_prediction_at_peak, 1),
        c3 = fmt(fn3.computed_peak.0, 2),
        c4 = fmt(fn4.computed_peak.0, 2),
        t3 = fmt(fn3.tank_peak.0, 2),
        t4 = fmt(fn4.tank_peak.0, 2),
        ex = code("cargo run --release -p foilhull-model --example wigley_tank"),
        t1 = code("cargo test --release -p foilhull-model --test capytaine_wigley -- --nocapture"),
        t2 = code("bash tests/run (tests/python/test_fmpy.py, test_the_wigley_tank_comparison_through_the_fmu_...)"),
    );
    let worst_speed = h.tank[1..].iter().map(|r| r.strip.1).fold(0.0, f64::max);
    summary.push(Summary {
        check: "Wigley III heave and pitch against Journee's tank, Fn 0 and 0.2".into(),
        reference: "Journee 1992 (TU Delft report 0909)".into(),
        result: format!(
            "RMS heave {} / {}, pitch {} / {}",
            fmt(h.tank[0].strip.0, 3),
            fmt(h.tank[1].strip.0, 3),
            fmt(h.tank[0].strip.1, 3),
            fmt(h.tank[1].strip.1, 3)
        ),
        tolerance: "test bounds (heave 0.05 / 0.085, pitch 0.125 / 0.19); goal 0.10".into(),
        verdict: if h.tank[0].strip.0 < TANK_GOAL && h.tank[1].strip.0 < TANK_GOAL {
            Verdict::Partly("heave within the goal, pitch not")
        } else {
            Verdict::Disagrees
        },
        anchor: "tank",
    });
    summary.push(Summary {
        check: "Wigley III heave and pitch against Journee's tank, Fn 0.3 and 0.4".into(),
        reference: "Journee 1992".into(),
        result: format!(
            "RMS heave {} / {}, pitch {} / {}; the pitch peaks at too short waves, there {} / {} times the tank's",
            fmt(fn3.strip.0, 3),
            fmt(fn4.strip.0, 3),
            fmt(fn3.strip.1, 3),
            fmt(fn4.strip.1, 3),
            fmt(fn3.over_prediction_at_peak, 1),
            fmt(fn4.over_prediction_at_peak, 1)
        ),
        tolerance: "goal 0.10".into(),
        verdict: Verdict::agrees_if(worst_speed < TANK_GOAL),
        anchor: "tank",
    });
    let tank_section = Section {
        id: "tank",
        title: "The hull against a towing tank: the Wigley III of Journee (1992)".into(),
        body,
    };

    // --- Capytaine.
    let z = &h.zero_speed;
    let d = &h.default_ship;
    let mut body = String::new();
    let _ = writeln!(
        body,
        "<p>What is compared: FoilHull's strip theory against the project's 3D panel-method (BEM) \
         databases, computed with Capytaine 3.0.0 by {script} (WAMIT format, the files the FMU \
         reads through <code>hull.database</code>), at zero speed: first the Wigley III (1440 \
         half-hull panels of its exact lines; doubling the mesh changes A and B by 1.1 % up to \
         12 rad/s, {readme}), then the FMU's default ship (the core seed's 50 m hull, the \
         database shipped in the FMU's <code>resources/default_ship/</code>). Strip theory is \
         evaluated exactly at Capytaine's frequencies.</p>",
        script = code("model/scripts/capytaine_database.py"),
        readme = code("model/tests/data/wamit/wigley3/README.txt"),
    );
    body.push_str(
        &Figure::new(
            zero_speed_figure(z, &h.tank[0]),
            "Wigley III at zero speed: heave and pitch RAOs in head seas (with the tank's Fn 0 \
             runs) and the heave and pitch added masses, strip theory (blue) against Capytaine \
             (orange dashed).",
            "cargo run --release -p foilhull-model --example wigley_capytaine",
        )
        .html(),
    );
    let mut rows = vec![
        vec![
            "|heave RAO|".into(),
            format!("{} %", fmt(100.0 * z.heave.0, 1)),
            "12 %".into(),
            format!("{} %", fmt(100.0 * z.heave.1, 1)),
            "4 %".into(),
        ],
        vec![
            "|pitch RAO|".into(),
            format!("{} %", fmt(100.0 * z.pitch.0, 1)),
            "12 %".into(),
            format!("{} %", fmt(100.0 * z.pitch.1, 1)),
            "3 %".into(),
        ],
    ];
    for (name, mean, bound) in z.coefficients {
        rows.push(vec![
            name.into(),
            format!("{} %", fmt(100.0 * mean, 1)),
            format!("{} %", fmt(100.0 * bound, 0)),
            String::new(),
            String::new(),
        ]);
    }
    let _ = writeln!(
        body,
        "<p>Mean |strip / Capytaine - 1| over Capytaine's {n} frequencies of lambda/L 0.3-4 and \
         over those longer than 0.8 L, with the bounds {test} asserts:</p>",
        n = z.frequencies,
        test = code("model/tests/capytaine_wigley.rs"),
    );
    body.push_str(&table(
        &[
            "quantity",
            "mean, lambda/L 0.3-4",
            "bound",
            "mean, lambda/L > 0.8",
            "bound",
        ],
        &rows,
    ));
    body.push_str(
        "<p>The motions agree in waves longer than the ship; the radiation coefficients do \
         not, as expected of strip theory: it misses the 3D added-mass hump of the whole hull \
         (A33 and A55 below Capytaine's at every frequency) and its sections radiate as if alone \
         in long waves (B33 and B55 too high: B55 about 18 times at lambda/L 4). Below \
         lambda/L 0.8 the forces pass through cancellations and relative errors lose meaning.</p>\n",
    );
    body.push_str(
        &Figure::new(
            default_ship_figure(d),
            "The FMU's default ship at zero speed in head seas: heave per wave amplitude and pitch \
             per wave slope, strip theory with Lewis sections (the FMU's default for this hull, \
             blue) against the Capytaine database shipped in the FMU (orange dashed).",
            "cargo run --release -p foilhull-model --example compare_capytaine",
        )
        .html(),
    );
    let _ = writeln!(
        body,
        "<p>Default ship, lambda/L 1-4 (Capytaine's frequencies of 0.55-1.1 rad/s): largest \
         |strip / Capytaine - 1| of the heave RAO {he} % (at lambda/L {hl}), of the pitch RAO {pe} % \
         (at lambda/L {pl}); {test} asserts both below 8 % (strip theory's documented accuracy \
         for a slender hull at zero speed is about 10 %).</p>\n\
         <p>Reproduce: {c1}; {c2}; {c3}.</p>",
        he = fmt(100.0 * d.heave.0, 1),
        hl = fmt(d.heave.1, 2),
        pe = fmt(100.0 * d.pitch.0, 1),
        pl = fmt(d.pitch.1, 2),
        test = code("model/tests/capytaine_vs_strip.rs"),
        c1 = code("cargo test --release -p foilhull-model --test capytaine_wigley -- --nocapture"),
        c2 = code("cargo test --release -p foilhull-model --test capytaine_vs_strip -- --nocapture"),
        c3 = code("cargo run --release -p foilhull-model --example compare_capytaine"),
    );
    summary.push(Summary {
        check: "Wigley III strip theory against Capytaine, zero speed".into(),
        reference: "the project's Capytaine 3.0.0 database".into(),
        result: format!(
            "heave / pitch RAO mean {} / {} % for lambda/L > 0.8; A33 {} %, A55 {} % lower",
            fmt(100.0 * z.heave.1, 1),
            fmt(100.0 * z.pitch.1, 1),
            fmt(100.0 * z.coefficients[0].1, 0),
            fmt(100.0 * z.coefficients[2].1, 0)
        ),
        tolerance: "4 % / 3 %; A33 25 %, A55 40 %".into(),
        verdict: Verdict::agrees_if(z.heave.1 < 0.04 && z.pitch.1 < 0.03),
        anchor: "capytaine",
    });
    summary.push(Summary {
        check: "Default ship strip theory against Capytaine, zero speed".into(),
        reference: "the project's Capytaine database (in the FMU's resources)".into(),
        result: format!(
            "heave / pitch RAO worst {} / {} % for lambda/L 1-4",
            fmt(100.0 * d.heave.0, 1),
            fmt(100.0 * d.pitch.0, 1)
        ),
        tolerance: "8 %".into(),
        verdict: Verdict::agrees_if(d.heave.0 < 0.08 && d.pitch.0 < 0.08),
        anchor: "capytaine",
    });
    let capy_section = Section {
        id: "capytaine",
        title: "The hull against Capytaine (3D panel method)".into(),
        body,
    };
    (vec![tank_section, capy_section], summary)
}
