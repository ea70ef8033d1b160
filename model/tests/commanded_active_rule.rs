//! The active rule through the command mode against the built-in rule (issue 12): the
//! controller's law (`foil_control`, as `FoilController.fmu` runs it) sampled every dt and
//! held, the wing following it through its first-order actuator (`FoilPitch::Command`),
//! against `FoilPitch::Active`, which sets the pitch continuously. A second method for the
//! command path: as the loop approaches continuous control the two must meet, while the
//! sampled loop of the OSP system (tests/python/test_osp_controller.py) stays a few per cent
//! away. Sea condition 5 at 10.6 kn, the default wing (w = 0.5, hull reference, wave
//! corrected), the same sea for every run.

mod common;

use common::*;
use foilhull_model::foil_control::{
    ControllerSettings, FoilController, Measurements, PitchLaw, WingMeasurement,
};
use foilhull_model::ship::{FoilPitch, PitchActuator, PitchReference, Ship, TimeDomainOptions};
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, WaveField};
use std::collections::VecDeque;

const W: f64 = 0.5;
const SETTLE_S: f64 = 100.0;
const END_S: f64 = 300.0;

/// The commanded loop: sample interval, actuator time constant, the controller's lead and
/// how many whole samples the command waits before it reaches the actuator.
#[derive(Clone, Copy)]
struct Loop {
    sample_s: f64,
    time_constant_s: f64,
    lead_s: f64,
    delay_samples: usize,
}

/// Mean thrust (N) and rms heave (m) and pitch (rad) over the window after `SETTLE_S`.
struct Run {
    thrust_n: f64,
    heave_m: f64,
    pitch_rad: f64,
}

/// `common::sea_condition_5`'s spectrum and heading with the sea of seed 7.
fn sea_condition_5_seed_7() -> WaveField {
    let (def, _) = seed_ship();
    let sea = SeaState::LongCrested {
        spectrum: sea_condition_5_spectrum(),
        heading_rad: std::f64::consts::PI,
        components: 200,
        seed: 7,
    };
    WaveField::new(&sea, &Water::default(), def.speed_m_s, 20.0).unwrap()
}

fn run(pitch: FoilPitch, control: Option<Loop>, sample_s: f64) -> Run {
    let (def, model) = seed_ship();
    let wing = seed_wing(pitch);
    let options = TimeDomainOptions::default();
    let mut ship =
        Ship::with_foils(def, model, sea_condition_5_seed_7(), options, vec![wing]).unwrap();
    let mut controller = control.map(|c| {
        let settings = ControllerSettings {
            law: PitchLaw::Active { w: W },
            lead_time_s: c.lead_s,
            ..ControllerSettings::default()
        };
        (FoilController::new(settings).unwrap(), c.delay_samples)
    });
    let mut queue = VecDeque::new();
    let (mut thrust, mut heave2, mut pitch2, mut n) = (0.0, 0.0, 0.0, 0.0);
    while ship.time_s() < END_S - 1e-9 {
        if let Some((c, delay)) = controller.as_mut() {
            let o = ship.foil_outputs().unwrap()[0];
            let wing = WingMeasurement {
                inflow_angle_rad: o.inflow_angle_rad,
                normal_velocity_m_s: o.reference_normal_velocity_m_s,
                angle_of_attack_rad: o.angle_of_attack_rad,
                pitch_rad: o.pitch_relative_rad,
            };
            let m = Measurements {
                wings: [wing, WingMeasurement::default()],
                ..Measurements::default()
            };
            let command = if ship.time_s() == 0.0 {
                c.start(&m)
            } else {
                c.step(sample_s, &m)
            };
            queue.push_back(command.unwrap()[0].pitch_rad);
            let held = if queue.len() > *delay {
                queue.pop_front().unwrap()
            } else {
                queue[0]
            };
            ship.set_pitch_command(0, held).unwrap();
        }
        ship.advance(sample_s).unwrap();
        if ship.time_s() > SETTLE_S {
            thrust += ship.foil_outputs().unwrap()[0].thrust_n;
            let x = ship.state();
            heave2 += x[1] * x[1];
            pitch2 += x[3] * x[3];
            n += 1.0;
        }
    }
    Run {
        thrust_n: thrust / n,
        heave_m: (heave2 / n).sqrt(),
        pitch_rad: (pitch2 / n).sqrt(),
    }
}

fn commanded(l: Loop) -> Run {
    let actuator = PitchActuator {
        time_constant_s: l.time_constant_s,
        rate_limit_rad_s: 3.0,
    };
    run(FoilPitch::Command(actuator), Some(l), l.sample_s)
}

#[test]
fn the_commanded_rule_meets_the_built_in_one_as_the_loop_approaches_continuous_control() {
    let active = FoilPitch::Active {
        w: W,
        wave_corrected: true,
        reference: PitchReference::Hull,
    };
    let built_in = run(active, None, 0.05);
    // The OSP system's loop: a 0.05 s sample, one more sample of delay through the master
    // algorithm, a 0.1 s actuator, a lead of 1.5 samples.
    let osp = commanded(Loop {
        sample_s: 0.05,
        time_constant_s: 0.1,
        lead_s: 0.075,
        delay_samples: 1,
    });
    // Nearly continuous: a 1 ms sample and a 20 ms actuator (a held command's jumps are then
    // small against the actuator's smoothing), the lead its lag plus half a sample.
    let fine = commanded(Loop {
        sample_s: 0.001,
        time_constant_s: 0.02,
        lead_s: 0.0205,
        delay_samples: 0,
    });
    let gap = |r: &Run| {
        [
            r.thrust_n / built_in.thrust_n - 1.0,
            r.heave_m / built_in.heave_m - 1.0,
            r.pitch_rad / built_in.pitch_rad - 1.0,
        ]
    };
    let (g_osp, g_fine) = (gap(&osp), gap(&fine));
    println!(
        "built-in rule: mean thrust {:.1} N, rms heave {:.4} m, pitch {:.5} rad",
        built_in.thrust_n, built_in.heave_m, built_in.pitch_rad
    );
    for (name, g) in [
        ("OSP loop (0.05 s, tau 0.1 s)", g_osp),
        ("1 ms loop (tau 0.02 s)", g_fine),
    ] {
        println!(
            "{name}: thrust {:+.2} %, heave {:+.2} %, pitch {:+.2} %",
            100.0 * g[0],
            100.0 * g[1],
            100.0 * g[2]
        );
    }
    assert!(g_fine[0].abs() < 0.01, "thrust {g_fine:?}");
    assert!(
        g_fine[1].abs() < 0.002 && g_fine[2].abs() < 0.002,
        "{g_fine:?}"
    );
    assert!(
        g_fine[0].abs() < g_osp[0].abs() / 3.0,
        "{g_osp:?} -> {g_fine:?}"
    );
}
