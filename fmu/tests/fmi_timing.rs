//! Instantiation plus initialisation time of the default scenario (printed, not asserted).
mod common;
use common::*;

#[test]
#[cfg_attr(
    debug_assertions,
    ignore = "the ship build takes ~27 s in debug: cargo test --release -p foilhull-fmu"
)]
fn default_scenario_initialisation_time() {
    let t0 = std::time::Instant::now();
    let fmu = Fmu::new("timing");
    fmu.init();
    let init = t0.elapsed().as_secs_f64();
    let t1 = std::time::Instant::now();
    let n = 2000;
    let mut t = 0.0;
    for _ in 0..n {
        assert_eq!(fmu.step(t, 0.05), foilhull_fmu::fmi2OK);
        t += 0.05;
    }
    let per_step = t1.elapsed().as_secs_f64() / n as f64;
    let t2 = std::time::Instant::now();
    run(&fmu, t, 0.05, n);
    let per_step_read = t2.elapsed().as_secs_f64() / n as f64;
    println!(
        "default scenario: instantiate + initialise {init:.3} s, fmi2DoStep(0.05 s) {:.1} us, with all outputs read {:.1} us ({} build)",
        per_step * 1e6,
        per_step_read * 1e6,
        if cfg!(debug_assertions) { "debug" } else { "release" }
    );
    assert!(fmu.get_real("ship.heave").is_finite());
}
