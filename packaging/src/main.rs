//! `cargo run --release -p packaging`: builds the FMU's cdylib, assembles
//! `target/fmu/FoilHull.fmu` (modelDescription.xml, binaries/linux64/FoilHull.so,
//! resources/, documentation/index.html) and `target/fmu/FoilHull_OspModelDescription.xml`,
//! and the controller `target/fmu/FoilController.fmu` with `OspSystemStructure.xml` (the OSP
//! system of the two), then runs the default scenario through the packaged binary (unzipped
//! into a temporary directory and loaded with the foilhull-tests importer, as the Rust tests),
//! prints a summary and writes `target/fmu/default_scenario.csv` and `default_scenario.svg`.

mod dossier;
mod plot;
mod zipfmu;

use foilhull_model_description as md;
use foilhull_tests::scenario::{self, SignalStats, Trajectory};
use foilhull_tests::{paths, Fmu, ModelDescription, Value};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// Simulated time of the default run: 10 minutes of sea keeps the command well under 20 s.
const DURATION_S: f64 = 600.0;
/// Communication step of the DefaultExperiment.
const STEP_S: f64 = 0.05;
/// Statistics start after the start-up ramp and its transient.
const STATS_FROM_S: f64 = 100.0;

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("packaging: {e}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), String> {
    let target = paths::target_dir();
    let so = build_cdylib(&target, "foilhull-fmu", "libfoilhull_fmu.so")?;
    let out_dir = paths::fmu_dir();
    std::fs::create_dir_all(&out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let fmu_path = paths::packaged_fmu();
    let database = paths::workspace_root().join("model/tests/data/wamit/default_ship");
    let validation = dossier::write(&out_dir)?;
    zipfmu::write_fmu(&fmu_path, &so, &database, &validation)?;
    let osp = out_dir.join(format!("{}_OspModelDescription.xml", md::MODEL_IDENTIFIER));
    std::fs::write(&osp, md::osp_model_description_xml())
        .map_err(|e| format!("{}: {e}", osp.display()))?;
    println!("wrote {}", fmu_path.display());
    println!("wrote {}", osp.display());
    package_controller(&target, &out_dir)?;

    let fmu = Fmu::load(&fmu_path).map_err(|e| format!("loading the packaged FMU: {e}"))?;
    let trajectory = scenario::run(&fmu, DURATION_S, STEP_S, true, |_| Ok(()))
        .map_err(|e| format!("default scenario through the packaged FMU: {e}"))?;
    // The same sea without the foils, for the wing's effect on the motions.
    let bare = scenario::run(&fmu, DURATION_S, STEP_S, false, |inst| {
        (1..=4).try_for_each(|i| inst.set(&format!("foil[{i}].enabled"), &Value::Boolean(false)))
    })
    .map_err(|e| format!("default scenario without foils through the packaged FMU: {e}"))?;
    // Free running with the propulsion thrust that holds the bare ship at ship.speed in this
    // sea (its calm-water plus mean added resistance): what the wing's thrust adds to the speed.
    let last = |name: &str| trajectory.column(name).and_then(|c| c.last().copied());
    let holding_thrust = last("ship.calmWaterResistance").unwrap_or(0.0)
        + last("ship.meanAddedResistance").unwrap_or(0.0);
    let free = scenario::run(&fmu, DURATION_S, STEP_S, false, |inst| {
        inst.set("ship.speedMode", &Value::Integer(1))?;
        inst.set("ship.propulsionThrust", &Value::Real(holding_thrust))
    })
    .map_err(|e| format!("default scenario free-running through the packaged FMU: {e}"))?;
    print_summary(fmu.description(), &trajectory, &bare);
    print_free_running(&trajectory, &free, holding_thrust);
    let csv = out_dir.join("default_scenario.csv");
    std::fs::write(&csv, trajectory.to_csv()).map_err(|e| format!("{}: {e}", csv.display()))?;
    let svg = out_dir.join("default_scenario.svg");
    std::fs::write(&svg, plot::svg(&trajectory, &bare))
        .map_err(|e| format!("{}: {e}", svg.display()))?;
    println!("wrote {}", csv.display());
    println!("wrote {}", svg.display());
    let raos = out_dir.join("rao_head_seas.svg");
    std::fs::write(&raos, rao_chart()?).map_err(|e| format!("{}: {e}", raos.display()))?;
    println!("wrote {}", raos.display());
    Ok(())
}

/// Heave and pitch RAOs of the default ship at 10.6 kn in head seas with and without the
/// seed's horizontal wing (frequency domain, the seed's linear wing theory: `foil_linear`).
fn rao_chart() -> Result<String, String> {
    use foilhull_model::foil_linear::{rao_with_wings, LinearFoilOptions, LinearWing};
    use foilhull_model::frequency_domain::rao;
    use foilhull_model::hull::Hull;
    use foilhull_model::ship::ShipDefinition;
    use foilhull_model::strip::{hydro_database, StripOptions};
    use foilhull_model::water::Water;
    use std::f64::consts::PI;
    let speed = 10.6 * 1852.0 / 3600.0;
    let def = (|| {
        let hull = Hull::default_ship()?;
        let db = hydro_database(&hull, &StripOptions::default_for(&hull, speed))?;
        ShipDefinition::new(hull, db, Water::default(), speed, 0.04)
    })()
    .map_err(|e| format!("the RAO chart's ship: {e}"))?;
    let (wing, options) = (LinearWing::seed_horizontal(), LinearFoilOptions::default());
    let mut curves = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    for i in 0..=100 {
        let lambda_over_l = 0.4 + 2.6 * i as f64 / 100.0;
        let k = 2.0 * PI / (lambda_over_l * def.hull.length_m);
        let w = (k * def.water.gravity_m_s2).sqrt();
        let bare = rao(&def, w, PI).map_err(|e| e.to_string())?.motion;
        let with = rao_with_wings(&def, &[wing], &options, w, PI)
            .map_err(|e| e.to_string())?
            .rao
            .motion;
        curves[0].push((lambda_over_l, with[1].norm()));
        curves[1].push((lambda_over_l, bare[1].norm()));
        curves[2].push((lambda_over_l, with[3].norm() / k));
        curves[3].push((lambda_over_l, bare[3].norm() / k));
    }
    let [hw, hb, pw, pb] = curves;
    let line = |legend, colour, points| plot::Line {
        legend,
        colour,
        points,
    };
    Ok(plot::chart(
        "Default ship at 10.6 kn, head seas: RAOs with the seed's wing and without (linear theory)",
        "wave length / ship length",
        &[
            (
                "heave / wave amplitude",
                vec![
                    line("without", plot::WITHOUT_COLOUR, hb),
                    line("with the wing", plot::WITH_COLOUR, hw),
                ],
            ),
            (
                "pitch / (k A)",
                vec![
                    line("without", plot::WITHOUT_COLOUR, pb),
                    line("with the wing", plot::WITH_COLOUR, pw),
                ],
            ),
        ],
    ))
}

/// Builds a cdylib crate of the workspace in release mode into the same target directory: the
/// path of its shared library.
fn build_cdylib(target: &Path, package: &str, library: &str) -> Result<PathBuf, String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(&cargo)
        .args(["build", "--release", "-p", package])
        .current_dir(paths::workspace_root())
        .env("CARGO_TARGET_DIR", target)
        .status()
        .map_err(|e| format!("running {cargo:?} build: {e}"))?;
    if !status.success() {
        return Err(format!(
            "cargo build --release -p {package} failed: {status}"
        ));
    }
    let so = target.join("release").join(library);
    if !so.is_file() {
        return Err(format!(
            "{} not found: {package} must build a cdylib",
            so.display()
        ));
    }
    Ok(so)
}

/// `FoilController.fmu` and the OSP system that connects it to FoilHull, next to FoilHull.fmu.
fn package_controller(target: &Path, out_dir: &Path) -> Result<(), String> {
    let so = build_cdylib(
        target,
        "foilhull-controller-fmu",
        "libfoilhull_controller_fmu.so",
    )?;
    let fmu_path = out_dir.join(format!("{}.fmu", md::CONTROLLER_IDENTIFIER));
    zipfmu::write_controller_fmu(&fmu_path, &so)?;
    let system = out_dir.join("OspSystemStructure.xml");
    std::fs::write(&system, md::osp_system_structure_xml())
        .map_err(|e| format!("{}: {e}", system.display()))?;
    println!("wrote {}", fmu_path.display());
    println!("wrote {}", system.display());
    Ok(())
}

fn start_real(md: &ModelDescription, name: &str) -> Option<f64> {
    md.variable(name)
        .and_then(Value::start_of)
        .and_then(Result::ok)
        .and_then(|v| match v {
            Value::Real(x) => Some(x),
            _ => None,
        })
}

fn start_integer(md: &ModelDescription, name: &str) -> Option<i32> {
    md.variable(name)
        .and_then(Value::start_of)
        .and_then(Result::ok)
        .and_then(|v| match v {
            Value::Integer(x) => Some(x),
            _ => None,
        })
}

fn show(x: Option<f64>, scale: f64, digits: usize) -> String {
    x.map(|x| format!("{:.*}", digits, x * scale))
        .unwrap_or_else(|| "?".into())
}

/// Calm-water resistance of the seed ship at 10.6 kn (DESIGN.md, seed Table 1): 1504 kp.
const SEED_RESISTANCE_N: f64 = 1504.0 * 9.80665;

fn mean(x: &[f64]) -> f64 {
    if x.is_empty() {
        f64::NAN
    } else {
        x.iter().sum::<f64>() / x.len() as f64
    }
}

/// The foils' results over the statistics window: mean thrust (kN and as a share of the
/// seed's calm-water resistance and of FoilHull's own estimate, `ship.calmWaterResistance`),
/// rms and peak angle of attack, mean actuation power and the pivot's motion normal to the
/// foil, for every foil slot that produced thrust.
fn print_foil_summary(t: &Trajectory, from: usize) {
    let deg = 180.0 / std::f64::consts::PI;
    let window = |name: &str| t.column(name).map(|c| &c[from.min(c.len())..]);
    let estimate = t
        .column("ship.calmWaterResistance")
        .and_then(|c| c.last().copied());
    let share_of_estimate = |thrust: f64| {
        estimate.map_or(String::new(), |r| {
            format!(", {:.1} % of FoilHull's", 100.0 * thrust / r)
        })
    };
    let mut any = false;
    for i in 1..=4 {
        let col = |f: &str| window(&format!("foil[{i}].{f}"));
        let Some(thrust) = col("thrust") else {
            continue;
        };
        if thrust.iter().all(|&x| x == 0.0) {
            continue; // disabled
        }
        if !any {
            println!(
                "  foils over the same window (calm-water resistance: the seed's {:.2} kN = 1504 kp at 10.6 kn; FoilHull's Holtrop & Mennen estimate {} kN):",
                SEED_RESISTANCE_N / 1e3,
                show(estimate, 1e-3, 2)
            );
            any = true;
        }
        let mean_thrust = mean(thrust);
        let aoa = col("angleOfAttack").map(SignalStats::of);
        let power = col("actuationPower").map(mean);
        let motion = col("verticalMotion").map(SignalStats::of);
        println!(
            "    foil[{i}]: mean thrust {:.2} kN ({:.1} % of the seed's resistance{}), angle of attack rms {} deg, peak {} deg, mean actuation power {} kW, pivot motion normal to the foil rms {} m",
            mean_thrust / 1e3,
            100.0 * mean_thrust / SEED_RESISTANCE_N,
            share_of_estimate(mean_thrust),
            show(aoa.map(|s| s.rms), deg, 2),
            show(aoa.map(|s| s.max_abs), deg, 2),
            show(power, 1e-3, 2),
            show(motion.map(|s| s.rms), 1.0, 3),
        );
    }
    match window("foils.totalThrust") {
        Some(total) if any => {
            let m = mean(total);
            println!(
                "    all foils: mean thrust {:.2} kN ({:.1} % of the seed's calm-water resistance{})",
                m / 1e3,
                100.0 * m / SEED_RESISTANCE_N,
                share_of_estimate(m)
            );
            let last = |name: &str| t.column(name).and_then(|c| c.last().copied());
            println!(
                "    the sea's mean added resistance (frequency domain, the bare hull's motions) {} kN: the foils' mean thrust since the start is {} % of the mean total resistance (foils.meanThrustShare)",
                show(last("ship.meanAddedResistance"), 1e-3, 2),
                show(last("foils.meanThrustShare"), 100.0, 1)
            );
        }
        _ => println!("  foils: none enabled"),
    }
}

/// What the foils save: at the prescribed speed their mean effective power, in free running
/// (`free`, with the propulsion thrust `holding_thrust_n` that holds the bare ship at
/// ship.speed) the speed they add.
fn print_free_running(prescribed: &Trajectory, free: &Trajectory, holding_thrust_n: f64) {
    let kn = 3600.0 / 1852.0;
    let last = |t: &Trajectory, name: &str| t.column(name).and_then(|c| c.last().copied());
    println!(
        "  what the foils save: at the prescribed speed {} kW of effective power (foils.meanEffectivePower);",
        show(last(prescribed, "foils.meanEffectivePower"), 1e-3, 1)
    );
    println!(
        "    free running (ship.speedMode = 1) at the propulsion thrust that holds the bare ship at ship.speed here ({:.2} kN): after {:.0} s {} kn (ship.surgeVelocity), mean {} kn, {} kn more than the bare ship's (foils.speedGain); the foils do {} % of the work against the resistance (foils.meanThrustShare)",
        holding_thrust_n / 1e3,
        free.time.last().copied().unwrap_or(0.0),
        show(last(free, "ship.surgeVelocity"), kn, 2),
        show(last(free, "ship.meanSpeed"), kn, 2),
        show(last(free, "foils.speedGain"), kn, 2),
        show(last(free, "foils.meanThrustShare"), 100.0, 1),
    );
}

/// Heave and pitch rms over the statistics window with the foils (`with`) and without
/// (`bare`, the same sea).
fn print_motion_change(with: &Trajectory, bare: &Trajectory) {
    let deg = 180.0 / std::f64::consts::PI;
    let rms = |t: &Trajectory, name: &str| {
        let from = t.time.iter().position(|&x| x >= STATS_FROM_S).unwrap_or(0);
        t.column(name)
            .map(|c| SignalStats::of(&c[from.min(c.len())..]).rms)
    };
    println!("  motions with the default foils and without them (same sea), rms:");
    for (name, scale, unit) in [("ship.heave", 1.0, "m"), ("ship.pitch", deg, "deg")] {
        if let (Some(a), Some(b)) = (rms(with, name), rms(bare, name)) {
            println!(
                "    {name:<26} {:>10.4} with, {:>10.4} without {unit:<4} ({:+.1} %)",
                a * scale,
                b * scale,
                100.0 * (a / b - 1.0)
            );
        }
    }
}

fn print_summary(md: &ModelDescription, t: &Trajectory, bare: &Trajectory) {
    let deg = 180.0 / std::f64::consts::PI;
    let kn = 3600.0 / 1852.0;
    let sea = match start_integer(md, "wave.kind") {
        Some(0) => "calm water",
        Some(1) => "regular waves",
        Some(2) => "irregular long-crested sea",
        Some(3) => "irregular short-crested sea",
        _ => "sea of unknown kind",
    };
    let spectrum = match start_integer(md, "wave.spectrum") {
        Some(0) => "Bretschneider",
        Some(1) => "JONSWAP",
        _ => "?",
    };
    println!();
    println!(
        "FoilHull default scenario through the packaged FMU ({} {})",
        md.model_name, md.guid
    );
    println!(
        "  ship   {} at {} m/s ({} kn)",
        md.variable("hull.preset")
            .and_then(|v| v.start.clone())
            .unwrap_or_default(),
        show(start_real(md, "ship.speed"), 1.0, 3),
        show(start_real(md, "ship.speed"), kn, 1),
    );
    println!(
        "  sea    {sea}, {spectrum}, Hs {} m, Tp {} s, heading {} deg (180 = head seas), {} components, seed {}",
        show(start_real(md, "wave.Hs"), 1.0, 2),
        show(start_real(md, "wave.Tp"), 1.0, 2),
        show(start_real(md, "wave.heading"), deg, 0),
        start_integer(md, "wave.components").map_or("?".into(), |n| n.to_string()),
        start_integer(md, "wave.seed").map_or("?".into(), |n| n.to_string()),
    );
    println!("  calculated parameters after initialisation:");
    for (name, value) in &t.calculated {
        let unit = md
            .variable(name)
            .and_then(|v| v.unit.clone())
            .unwrap_or_default();
        println!("    {name:<28} {value:>14.4} {unit}");
    }
    let from = t.time.iter().position(|&x| x >= STATS_FROM_S).unwrap_or(0);
    println!(
        "  motions over {:.0}..{:.0} s (after the start-up ramp), significant = 4 sigma double amplitude:",
        t.time.get(from).copied().unwrap_or(0.0),
        t.time.last().copied().unwrap_or(0.0)
    );
    println!(
        "    {:<26} {:>10} {:>12} {:>10} {:>6}",
        "signal", "rms", "significant", "max |x|", "unit"
    );
    let rows: [(&str, f64, &str); 7] = [
        ("wave.elevation", 1.0, "m"),
        ("ship.heave", 1.0, "m"),
        ("ship.pitch", deg, "deg"),
        ("ship.roll", deg, "deg"),
        ("ship.heaveVelocity", 1.0, "m/s"),
        ("ship.heaveAcceleration", 1.0, "m/s2"),
        ("ship.pitchAcceleration", deg, "deg/s2"),
    ];
    for (name, scale, unit) in rows {
        match t.column(name) {
            Some(column) => {
                let scaled: Vec<f64> = column[from..].iter().map(|x| x * scale).collect();
                let s = SignalStats::of(&scaled);
                println!(
                    "    {name:<26} {:>10.4} {:>12.4} {:>10.4} {unit:>6}",
                    s.rms,
                    s.significant(),
                    s.max_abs
                );
            }
            None => println!("    {name:<26} (not an output of this FMU)"),
        }
    }
    if let (Some(column), Some(hs)) = (t.column("wave.elevation"), start_real(md, "wave.Hs")) {
        let measured = SignalStats::of(&column[from..]).significant();
        println!(
            "    wave elevation 4 sigma {measured:.2} m against Hs {hs:.2} m (one finite record)"
        );
    }
    print_foil_summary(t, from);
    print_motion_change(t, bare);
    let last = |t: &Trajectory, name: &str| t.column(name).and_then(|c| c.last().copied());
    let (with, without) = (
        last(t, "ship.addedResistanceOfMotions"),
        last(bare, "ship.addedResistanceOfMotions"),
    );
    println!(
        "  added resistance of the time-domain motions over the run (ship.addedResistanceOfMotions): {} kN with the foils, {} kN without ({} %; a {:.0} s run is short against the sea's beat periods: 3 h converge within 2 % of the frequency domain)",
        show(with, 1e-3, 2),
        show(without, 1e-3, 2),
        match (with, without) {
            (Some(a), Some(b)) if b > 0.0 => format!("{:+.1}", 100.0 * (a / b - 1.0)),
            _ => "-".into(),
        },
        t.time.last().copied().unwrap_or(0.0)
    );
    let simulated = t.time.last().copied().unwrap_or(0.0);
    let wall = t.step_wall.as_secs_f64();
    println!(
        "  wall time: instantiate + initialise {:.3} s; {} steps of {} s in {:.3} s ({:.1} us per step), real-time factor {:.0}",
        t.init_wall.as_secs_f64(),
        t.time.len().saturating_sub(1),
        STEP_S,
        wall,
        1e6 * wall / (t.time.len().saturating_sub(1).max(1) as f64),
        if wall > 0.0 { simulated / wall } else { f64::INFINITY },
    );
}
