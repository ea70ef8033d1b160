//! Wall time per fmi2DoStep of the packaged FoilHull.fmu through its C API: the default
//! scenario (10.6 kn, Bretschneider Hs 5 m Tp 11 s, 200 components) against the same FMU with
//! the physics of the sea switched off (calm water; there are no foils yet), so that the FMI
//! overhead and the physics cost are separate figures. Build the FMU first
//! (`cargo run --release -p packaging`), then `cargo bench -p foilhull-tests --bench fmu_step`.
//! The libcosim figures come from `tests/python/bench_libcosim.py` (same configurations).

use foilhull_tests::importer::{Fmu, Value};
use foilhull_tests::paths::packaged_fmu;
use std::time::Instant;

const STEP_S: f64 = 0.05;

/// (instantiate + initialise seconds, seconds per fmi2DoStep, seconds per step with every
/// Real output read after it).
fn measure(fmu: &Fmu, calm: bool, steps: usize) -> (f64, f64, f64) {
    let t0 = Instant::now();
    let mut inst = fmu.instantiate("bench", false, false).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    if calm {
        inst.set("wave.kind", &Value::Integer(0)).unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    let init = t0.elapsed().as_secs_f64();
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
    let bare = t1.elapsed().as_secs_f64() / steps as f64;
    let t2 = Instant::now();
    for _ in 0..steps {
        inst.do_step(t, STEP_S).unwrap();
        t += STEP_S;
        std::hint::black_box(inst.get_real(&outputs).unwrap());
    }
    let read = t2.elapsed().as_secs_f64() / steps as f64;
    (init, bare, read)
}

fn main() {
    let path = packaged_fmu();
    let fmu = Fmu::load(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e} (run `cargo run --release -p packaging` first)",
            path.display()
        )
    });
    let steps = 10_000;
    println!("FoilHull.fmu through the C API, {steps} steps of {STEP_S} s (5 RK4 sub-steps each):");
    println!("configuration            init (s)   us/DoStep   us/DoStep+reads   x real time");
    let mut rows = Vec::new();
    for (name, calm) in [
        ("default scenario", false),
        ("calm water (no physics)", true),
    ] {
        let (init, bare, read) = measure(&fmu, calm, steps);
        println!(
            "{name:<24} {init:8.3} {:11.2} {:17.2} {:13.0}",
            1e6 * bare,
            1e6 * read,
            STEP_S / read
        );
        rows.push(read);
    }
    println!(
        "sea + radiation physics: {:.2} us/step; FMI boundary with the ship's rigid-body and memory states: {:.2} us/step (ratio {:.1})",
        1e6 * (rows[0] - rows[1]),
        1e6 * rows[1],
        rows[0] / rows[1]
    );
}
