//! 1000 instantiate/free cycles leak nothing: a counting global allocator (this test binary
//! only) sees the live heap bytes return to the same figure after every cycle. It counts the
//! test's own thread only: the test harness's main thread allocates at moments of its own
//! (its first wait for the test's result), which once showed as a 900-byte "leak".
mod common;
use common::*;
use foilhull_fmu::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::ptr::null_mut;
use std::sync::atomic::{AtomicIsize, Ordering};

struct Counting;
static LIVE_BYTES: AtomicIsize = AtomicIsize::new(0);

thread_local! {
    /// Whether this thread's allocations are counted (const-initialised: no allocation).
    static COUNTED: Cell<bool> = const { Cell::new(false) };
}

fn counted_thread() -> bool {
    COUNTED.try_with(Cell::get).unwrap_or(false)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if counted_thread() {
            LIVE_BYTES.fetch_add(layout.size() as isize, Ordering::SeqCst);
        }
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if counted_thread() {
            LIVE_BYTES.fetch_sub(layout.size() as isize, Ordering::SeqCst);
        }
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// One full cycle without the ship: instantiate, set values, read a string, take, serialise
/// and free an FMU state, fail a call (a log), free.
fn cycle(i: usize) {
    let fmu = Fmu::new(&format!("leak{i}"));
    assert_eq!(fmu.set_real("wave.Hs", 2.0 + (i % 7) as f64), fmi2OK);
    assert_eq!(fmu.set_string("hull.database", "some/where"), fmi2OK);
    assert_eq!(fmu.set_real("ship.speed", f64::NAN), fmi2Error);
    fmu.setup(0.0, Some(10.0));
    fmu.enter();
    let r = vr("hull.database");
    let mut s: fmi2String = std::ptr::null();
    assert_eq!(unsafe { fmi2GetString(fmu.c, &r, 1, &mut s) }, fmi2OK);
    let mut st: fmi2FMUstate = null_mut();
    let mut size = 0;
    unsafe {
        assert_eq!(fmi2GetFMUstate(fmu.c, &mut st), fmi2OK);
        assert_eq!(fmi2SerializedFMUstateSize(fmu.c, st, &mut size), fmi2OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(fmu.c, st, bytes.as_mut_ptr() as *mut _, size),
            fmi2OK
        );
        let mut st2: fmi2FMUstate = null_mut();
        assert_eq!(
            fmi2DeSerializeFMUstate(fmu.c, bytes.as_ptr() as *const _, size, &mut st2),
            fmi2OK
        );
        assert_eq!(fmi2SetFMUstate(fmu.c, st2), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut st2), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut st), fmi2OK);
        assert_eq!(fmi2Reset(fmu.c), fmi2OK);
    }
}

#[test]
fn thousand_instantiate_free_cycles_leak_nothing() {
    COUNTED.with(|c| c.set(true));
    cycle(0); // warm-up: lazily allocated runtime structures
    let before = LIVE_BYTES.load(Ordering::SeqCst);
    let mut worst = 0isize;
    for i in 1..=1000 {
        cycle(i);
        let now = LIVE_BYTES.load(Ordering::SeqCst) - before;
        worst = worst.max(now.abs());
    }
    let after = LIVE_BYTES.load(Ordering::SeqCst);
    println!(
        "live heap bytes after 1000 cycles: {:+} (worst {worst})",
        after - before
    );
    assert_eq!(after, before, "bytes leaked over 1000 cycles");
    // With the ship (release only: a build takes ~27 s in debug): instantiate, initialise,
    // step, take and restore a state, free. The first cycle warms up.
    if cfg!(debug_assertions) {
        println!("cycles with the ship skipped in debug (run with --release)");
        return;
    }
    let ship_cycle = || {
        let fmu = Fmu::new("ship");
        fmu.init();
        run(&fmu, 0.0, 0.05, 20);
        let mut st: fmi2FMUstate = null_mut();
        unsafe {
            assert_eq!(fmi2GetFMUstate(fmu.c, &mut st), fmi2OK);
            assert_eq!(fmi2SetFMUstate(fmu.c, st), fmi2OK);
            assert_eq!(fmi2FreeFMUstate(fmu.c, &mut st), fmi2OK);
        }
    };
    ship_cycle();
    let before = LIVE_BYTES.load(Ordering::SeqCst);
    for _ in 0..3 {
        ship_cycle();
    }
    let after = LIVE_BYTES.load(Ordering::SeqCst);
    println!(
        "live heap bytes after 3 cycles with the ship: {:+}",
        after - before
    );
    assert_eq!(after, before, "bytes leaked over cycles with the ship");
}
