//! Cost of wave evaluations vs number of components and vs simulated time.
//! Run: `cargo bench -p foilhull-model --bench waves`. Plain timing with `Instant` (best of 5).

use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, Spectrum, WaveField};
use std::hint::black_box;
use std::time::Instant;

/// Best-of-5 nanoseconds per call of `f` over `iters` calls (the call gets the index).
fn time_ns(iters: usize, mut f: impl FnMut(usize) -> f64) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..5 {
        let start = Instant::now();
        let mut acc = 0.0;
        for i in 0..iters {
            acc += f(i);
        }
        black_box(acc);
        best = best.min(start.elapsed().as_nanos() as f64 / iters as f64);
    }
    best
}

fn sea(components: usize) -> SeaState {
    SeaState::ShortCrested {
        spectrum: Spectrum::Bretschneider {
            hs_m: 5.0,
            tp_s: 11.0,
        },
        heading_rad: std::f64::consts::PI,
        spreading_s: 4.0,
        components,
        seed: 1,
    }
}

/// Ship-fixed points of one time step: midship elevation and three foil points.
const POINTS: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [15.0, 0.0, -3.6],
    [15.0, 3.0, -3.6],
    [0.0, 0.0, -5.8],
];

struct Row {
    n: usize,
    elevation: f64,
    kinematics: f64,
    kinematics_finite: f64,
    step_direct: f64,
    step_probes: f64,
}

fn measure(n: usize, t0: f64) -> Row {
    let deep = WaveField::new(&sea(n), &Water::default(), 5.45, 0.0).expect("valid sea");
    let finite = WaveField::new(
        &sea(n),
        &Water::new(1025.0, 30.0).expect("valid water"),
        5.45,
        0.0,
    )
    .expect("valid sea");
    let iters = (2_000_000 / n).max(200);
    let dt = 0.01;
    let elevation = time_ns(iters, |i| deep.elevation(1.0, 0.5, t0 + i as f64 * dt));
    let kinematics = time_ns(iters, |i| {
        deep.kinematics(15.0, 0.0, -3.6, t0 + i as f64 * dt)
            .velocity_m_s[2]
    });
    let kinematics_finite = time_ns(iters, |i| {
        finite
            .kinematics(15.0, 0.0, -3.6, t0 + i as f64 * dt)
            .velocity_m_s[2]
    });
    // A full time step, direct: elevation at midship + kinematics at the foil points.
    let step_direct = time_ns(iters / 4, |i| {
        let t = t0 + i as f64 * dt;
        let mut acc = deep.elevation(0.0, 0.0, t);
        for p in &POINTS[1..] {
            acc += deep.kinematics(p[0], p[1], p[2], t).acceleration_m_s2[2];
        }
        acc
    });
    // The same with probes and one shared time factor.
    let probes: Vec<_> = POINTS
        .iter()
        .map(|p| deep.probe(p[0], p[1], p[2]))
        .collect();
    let mut wt = deep.wave_time(t0);
    let step_probes = time_ns(iters / 4, |i| {
        deep.update_wave_time(t0 + i as f64 * dt, &mut wt);
        probes
            .iter()
            .map(|p| deep.probe_kinematics(p, &wt).acceleration_m_s2[2])
            .sum()
    });
    Row {
        n,
        elevation,
        kinematics,
        kinematics_finite,
        step_direct,
        step_probes,
    }
}

fn main() {
    println!("waves benchmark (short-crested Bretschneider Hs 5 Tp 11, U = 5.45 m/s), ns per call");
    println!(
        "{:>5} {:>10} {:>10} {:>12} {:>12} {:>12} | ns/component: {:>6} {:>6} {:>7}",
        "N",
        "elevation",
        "kinematics",
        "kin. h=30m",
        "step direct",
        "step probes",
        "elev",
        "kin",
        "probes"
    );
    let rows: Vec<Row> = [50, 100, 200, 400, 800]
        .iter()
        .map(|&n| measure(n, 10.0))
        .collect();
    for r in &rows {
        let n = r.n as f64;
        println!(
            "{:>5} {:>10.0} {:>10.0} {:>12.0} {:>12.0} {:>12.0} |               {:>6.2} {:>6.2} {:>7.2}",
            r.n,
            r.elevation,
            r.kinematics,
            r.kinematics_finite,
            r.step_direct,
            r.step_probes,
            r.elevation / n,
            r.kinematics / n,
            r.step_probes / n
        );
    }
    let base = &rows[2];
    println!("ratios to N = 200 (linear cost: N/200):");
    for r in &rows {
        println!(
            "  N {:>4} (N/200 = {:.2}): elevation {:.2}, kinematics {:.2}, step direct {:.2}, step probes {:.2}",
            r.n,
            r.n as f64 / 200.0,
            r.elevation / base.elevation,
            r.kinematics / base.kinematics,
            r.step_direct / base.step_direct,
            r.step_probes / base.step_probes
        );
    }
    println!(
        "probes vs direct per step at N = 200: {:.2}x faster",
        base.step_direct / base.step_probes
    );
    // Early and late measured alternately (the machine is shared): best of 4 rounds each.
    let (mut early, mut late) = (measure(200, 10.0), measure(200, 10_800.0));
    for _ in 0..3 {
        let (e, l) = (measure(200, 10.0), measure(200, 10_800.0));
        early.elevation = early.elevation.min(e.elevation);
        early.kinematics = early.kinematics.min(e.kinematics);
        early.step_probes = early.step_probes.min(e.step_probes);
        late.elevation = late.elevation.min(l.elevation);
        late.kinematics = late.kinematics.min(l.kinematics);
        late.step_probes = late.step_probes.min(l.step_probes);
    }
    println!("simulated time, N = 200: t = 10 s vs t = 10800 s (ratio late/early, must be ~1):");
    println!(
        "  elevation {:.0} / {:.0} ns = {:.3}; kinematics {:.0} / {:.0} ns = {:.3}; step probes {:.0} / {:.0} ns = {:.3}",
        late.elevation,
        early.elevation,
        late.elevation / early.elevation,
        late.kinematics,
        early.kinematics,
        late.kinematics / early.kinematics,
        late.step_probes,
        early.step_probes,
        late.step_probes / early.step_probes
    );
    // The price of platform-independent transcendental functions.
    let m = 1_000_000;
    let std_ns = time_ns(m, |i| {
        let (s, c) = (i as f64 * 0.37).sin_cos();
        s + c
    });
    let libm_ns = time_ns(m, |i| {
        let (s, c) = libm::sincos(i as f64 * 0.37);
        s + c
    });
    println!(
        "sin+cos: std {std_ns:.1} ns, libm {libm_ns:.1} ns (libm/std {:.2})",
        libm_ns / std_ns
    );
}
