//! Wall time per fmi2DoStep of the packaged FoilHull.fmu through its C API (issue 10's table):
//! the default scenario (10.6 kn, Bretschneider Hs 5 m Tp 11 s, 200 components, head seas,
//! the seed's wing with the active rule) against the bare ship in calm water (the FMI boundary
//! with the ship's rigid-body and memory states, without the sea or a foil); 0 to 4 foils
//! (foil[1] the wing, foil[2] the vertical wing-keel, foil[3] and foil[4] copies of the wing at
//! x = -15 m and x = 5 m); 50 to 800 wave components; a short-crested sea. "Physics" is a
//! row's cost with every output read after each step minus the calm bare ship's; the marginal
//! cost per foil is the slope of a least-squares line through the 0..4-foil rows. Build the
//! FMU first (`cargo run --release -p packaging`), then
//! `cargo bench -p foilhull-tests --bench fmu_step` (`FOILHULL_BENCH_STEPS` overrides the 3000
//! steps per row; the machine's cores are shared, so repeat a run before trusting a figure).
//! `FOILHULL_BENCH_LONG=1` adds the default scenario over 24 h simulated (cost after 1 h and
//! 2 h, resident memory after 1 h and 24 h). The libcosim figures come from
//! `tests/python/bench_libcosim.py`; README.md "Benchmarks" has the measured table.

use foilhull_tests::importer::{Fmu, ImportError, Status, Value};
use foilhull_tests::paths::packaged_fmu;
use std::time::Instant;

const STEP_S: f64 = 0.05;

/// A configuration: the values set in initialisation mode.
struct Configuration {
    name: &'static str,
    values: Vec<(&'static str, Value)>,
}

/// The default scenario with `count` foils (0..=4) enabled.
fn with_foils(count: usize) -> Configuration {
    let name = [
        "bare ship (0 foils)",
        "1 foil (wing, default)",
        "2 foils (+ wing-keel)",
        "3 foils (+ wing aft)",
        "4 foils (+ wing fwd)",
    ][count];
    let mut values = vec![("foil[1].enabled", Value::Boolean(count >= 1))];
    values.push(("foil[2].enabled", Value::Boolean(count >= 2)));
    values.push(("foil[3].enabled", Value::Boolean(count >= 3)));
    values.push(("foil[3].x", Value::Real(-15.0)));
    values.push(("foil[4].enabled", Value::Boolean(count >= 4)));
    values.push(("foil[4].x", Value::Real(5.0)));
    Configuration { name, values }
}

/// The default scenario (the wing) with `components` wave components.
fn with_components(name: &'static str, components: i32) -> Configuration {
    Configuration {
        name,
        values: vec![("wave.components", Value::Integer(components))],
    }
}

/// What one configuration measured.
struct Measured {
    /// Instantiate + initialise (s).
    init_s: f64,
    /// Seconds per fmi2DoStep, and per step with every Real output read after it.
    step_s: f64,
    step_read_s: f64,
    /// The RK4 step in use (`solver.stepUsed`, s).
    solver_step_s: f64,
}

fn measure(fmu: &Fmu, config: &Configuration, steps: usize) -> Measured {
    let t0 = Instant::now();
    let mut inst = fmu.instantiate("bench", false, false).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (name, value) in &config.values {
        inst.set(name, value).unwrap();
    }
    // fmi2Warning is a success (e.g. a stability check that could not be made).
    match inst.exit_initialization_mode() {
        Ok(()) => {}
        Err(ImportError::Call {
            status: Status::Warning,
            ..
        }) => {}
        Err(e) => panic!("{}: fmi2ExitInitializationMode: {e:?}", config.name),
    }
    let init_s = t0.elapsed().as_secs_f64();
    let solver_step_s = inst.get_real_by_name("solver.stepUsed").unwrap();
    let outputs: Vec<u32> = fmu
        .description()
        .variables
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| v.value_reference)
        .collect();
    let mut t = 0.0;
    let t1 = Instant::now();
    for _ in 0..steps {
        inst.do_step(t, STEP_S).unwrap();
        t += STEP_S;
    }
    let step_s = t1.elapsed().as_secs_f64() / steps as f64;
    let t2 = Instant::now();
    for _ in 0..steps {
        inst.do_step(t, STEP_S).unwrap();
        t += STEP_S;
        std::hint::black_box(inst.get_real(&outputs).unwrap());
    }
    let step_read_s = t2.elapsed().as_secs_f64() / steps as f64;
    Measured {
        init_s,
        step_s,
        step_read_s,
        solver_step_s,
    }
}

/// Resident set size of this process (bytes), from /proc/self/statm.
fn resident_bytes() -> f64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: f64 = statm
        .split_whitespace()
        .nth(1)
        .and_then(|p| p.parse().ok())
        .unwrap_or(f64::NAN);
    pages * 4096.0
}

/// The default scenario over 24 h simulated: the cost of `steps` steps after 1 h and after
/// 2 h, and the resident memory after 1 h and after 24 h (`FOILHULL_BENCH_LONG=1`; about
/// 1.7 million steps, a few minutes).
fn long_run(fmu: &Fmu, steps: usize) {
    let mut inst = fmu.instantiate("long", false, false).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    match inst.exit_initialization_mode() {
        Ok(())
        | Err(ImportError::Call {
            status: Status::Warning,
            ..
        }) => {}
        Err(e) => panic!("fmi2ExitInitializationMode: {e:?}"),
    }
    let mut t = 0.0;
    let mut advance_to = |until: f64, t: &mut f64| {
        while *t < until - 1e-9 {
            inst.do_step(*t, STEP_S).unwrap();
            *t += STEP_S;
        }
    };
    let hour = 3600.0;
    advance_to(hour, &mut t);
    let memory_1h = resident_bytes();
    let start = Instant::now();
    advance_to(t + steps as f64 * STEP_S, &mut t);
    let cost_1h = start.elapsed().as_secs_f64() / steps as f64;
    advance_to(2.0 * hour, &mut t);
    let start = Instant::now();
    advance_to(t + steps as f64 * STEP_S, &mut t);
    let cost_2h = start.elapsed().as_secs_f64() / steps as f64;
    advance_to(24.0 * hour, &mut t);
    let memory_24h = resident_bytes();
    println!(
        "default scenario over 24 h: {:.1} us/DoStep after 1 h, {:.1} after 2 h (ratio {:.3}); \
         resident memory {:.1} MB after 1 h, {:.1} MB after 24 h",
        1e6 * cost_1h,
        1e6 * cost_2h,
        cost_2h / cost_1h,
        memory_1h / 1e6,
        memory_24h / 1e6
    );
}

/// Slope of the least-squares line through (i, y_i).
fn slope(y: &[f64]) -> f64 {
    let n = y.len() as f64;
    let mean_x = (n - 1.0) / 2.0;
    let mean_y = y.iter().sum::<f64>() / n;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, v) in y.iter().enumerate() {
        let dx = i as f64 - mean_x;
        sxy += dx * (v - mean_y);
        sxx += dx * dx;
    }
    sxy / sxx
}

fn main() {
    let path = packaged_fmu();
    let fmu = Fmu::load(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (run `cargo run --release -p packaging` first)",
            path.display()
        )
    });
    let steps = std::env::var("FOILHULL_BENCH_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(3000);
    println!("FoilHull.fmu through the C API, {steps} steps of {STEP_S} s per row:");
    println!(
        "configuration              init (s)  RK4 step (s)  us/DoStep  us/DoStep+reads  \
         physics (us)  x real time"
    );
    let calm = Configuration {
        name: "bare ship, calm water",
        values: vec![
            ("wave.kind", Value::Integer(0)),
            ("foil[1].enabled", Value::Boolean(false)),
        ],
    };
    let calm_row = measure(&fmu, &calm, steps);
    let row = |name: &str, m: &Measured| {
        println!(
            "{name:<26} {:8.3} {:13.4} {:10.1} {:16.1} {:13.1} {:12.0}",
            m.init_s,
            m.solver_step_s,
            1e6 * m.step_s,
            1e6 * m.step_read_s,
            1e6 * (m.step_read_s - calm_row.step_read_s),
            STEP_S / m.step_read_s
        );
    };
    row(calm.name, &calm_row);
    let mut per_count = Vec::new();
    for count in 0..=4 {
        let config = with_foils(count);
        let m = measure(&fmu, &config, steps);
        row(config.name, &m);
        per_count.push(m);
    }
    let bare: Vec<f64> = per_count.iter().map(|m| m.step_s).collect();
    let read: Vec<f64> = per_count.iter().map(|m| m.step_read_s).collect();
    println!(
        "marginal cost per foil (least-squares slope over 0..4 foils): {:.1} us/DoStep, {:.1} \
         us/DoStep with the reads",
        1e6 * slope(&bare),
        1e6 * slope(&read),
    );
    println!("the default wing in seas of 50 to 800 components, and short-crested:");
    let mut per_component = Vec::new();
    for (name, n) in [
        ("  50 components", 50),
        (" 100 components", 100),
        (" 400 components", 400),
        (" 800 components", 800),
    ] {
        let m = measure(&fmu, &with_components(name, n), steps);
        row(name, &m);
        per_component.push((n, m.step_read_s - calm_row.step_read_s));
    }
    let short = Configuration {
        name: "short-crested, 200",
        values: vec![("wave.kind", Value::Integer(3))],
    };
    row(short.name, &measure(&fmu, &short, steps));
    if std::env::var("FOILHULL_BENCH_LONG").is_ok() {
        long_run(&fmu, steps);
    }
    let (n0, c0) = per_component[0];
    let (n1, c1) = per_component[per_component.len() - 1];
    println!(
        "physics cost per wave component (50 -> 800 components): {:.3} us",
        1e6 * (c1 - c0) / (n1 - n0) as f64
    );
}
