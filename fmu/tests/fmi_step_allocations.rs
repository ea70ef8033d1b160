//! fmi2DoStep allocates nothing once a run is under way (issue 10): a counting global
//! allocator (this test binary only, the test's own thread only, as in `fmi_leak`) sees zero
//! heap allocations in 200 steps after 40 of warm-up, in the default scenario, with all four
//! foil slots (active wing, wing-keel, a spring wing and a commanded wing) and in a
//! short-crested sea.
mod common;
use common::*;
use foilhull_fmu::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Whether this thread's allocations are counted (const-initialised: no allocation).
    static COUNTED: Cell<bool> = const { Cell::new(false) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTED.try_with(Cell::get).unwrap_or(false) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        System.alloc(layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTED.try_with(Cell::get).unwrap_or(false) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
        System.realloc(ptr, layout, new_size)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Heap allocations of `steps` steps of 0.05 s from `t`, counted on this thread.
fn allocations_in_steps(fmu: &Fmu, t: f64, steps: usize) -> usize {
    COUNTED.with(|c| c.set(true));
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    for k in 0..steps {
        assert_eq!(fmu.step(t + k as f64 * 0.05, 0.05), fmi2OK);
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    COUNTED.with(|c| c.set(false));
    after - before
}

fn assert_no_allocation_in_steps(fmu: &Fmu, what: &str) {
    fmu.init();
    for k in 0..40 {
        assert_eq!(fmu.step(k as f64 * 0.05, 0.05), fmi2OK);
    }
    let n = allocations_in_steps(fmu, 2.0, 200);
    println!("{what}: {n} heap allocations in 200 fmi2DoStep");
    assert_eq!(n, 0, "{what}");
}

#[test]
fn the_default_scenario_steps_without_allocating() {
    assert_no_allocation_in_steps(&Fmu::new("default"), "default scenario");
}

#[test]
fn four_foils_of_every_mode_step_without_allocating() {
    let fmu = Fmu::new("four");
    for slot in [2, 3, 4] {
        assert_eq!(
            fmu.set_boolean(&format!("foil[{slot}].enabled"), true),
            fmi2OK
        );
    }
    assert_eq!(fmu.set_integer("foil[3].pitchMode", 2), fmi2OK);
    assert_eq!(fmu.set_real("foil[3].x", -15.0), fmi2OK);
    assert_eq!(fmu.set_integer("foil[4].pitchMode", 3), fmi2OK);
    assert_eq!(fmu.set_real("foil[4].x", 5.0), fmi2OK);
    assert_eq!(fmu.set_real("foil[4].pitchCommand", 0.1), fmi2OK);
    assert_no_allocation_in_steps(&fmu, "four foils");
}

#[test]
fn a_short_crested_sea_steps_without_allocating() {
    let fmu = Fmu::new("short");
    assert_eq!(fmu.set_integer("wave.kind", 3), fmi2OK);
    assert_no_allocation_in_steps(&fmu, "short-crested sea");
}
