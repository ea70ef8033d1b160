//! The foil controller's laws (`foil_control`, the FoilController FMU's physics) against their
//! analytic responses: the active rule's proportion, the roll controller's antisymmetric
//! step, the command filter's exponential step response (exact for held inputs), the
//! angle-of-attack limit's clamp with a ramp predicted exactly by the lead, Naito & Isshiki's
//! intermittent law (no command below the limit), and bad settings and inputs named.

use foilhull_model::foil_control::{
    ControllerSettings, FoilController, FreeAngleSource, InflowSource, Measurements, PitchLaw,
    RollControl,
};
use foilhull_model::ship::inflow_angle;

const DT: f64 = 0.05;

fn measurements(phi: [f64; 2], roll: f64, roll_rate: f64) -> Measurements {
    let mut m = Measurements::default();
    for (w, p) in m.wings.iter_mut().zip(phi) {
        w.inflow_angle_rad = p;
    }
    m.ship.roll_rad = roll;
    m.ship.roll_rate_rad_s = roll_rate;
    m
}

#[test]
fn active_rule_is_w_times_the_inflow_angle_or_its_heave_velocity_form() {
    let mut c = FoilController::new(ControllerSettings {
        law: PitchLaw::Active { w: 0.3 },
        ..ControllerSettings::default()
    })
    .unwrap();
    c.start(&measurements([0.0, 0.0], 0.0, 0.0)).unwrap();
    let out = c.step(DT, &measurements([0.2, -0.1], 0.0, 0.0)).unwrap();
    assert!(
        (out[0].pitch_rad - 0.06).abs() < 1e-15,
        "{}",
        out[0].pitch_rad
    );
    assert!(
        (out[1].pitch_rad + 0.03).abs() < 1e-15,
        "{}",
        out[1].pitch_rad
    );
    // From the heave velocity: w atan(hd / U) (faded at low speed as FoilHull's own rule).
    let speed = 5.45;
    let mut c = FoilController::new(ControllerSettings {
        law: PitchLaw::Active { w: 0.5 },
        inflow: InflowSource::HeaveVelocity { speed_m_s: speed },
        ..ControllerSettings::default()
    })
    .unwrap();
    let mut m = Measurements::default();
    m.wings[0].normal_velocity_m_s = 1.5;
    let out = c.start(&m).unwrap();
    let expected = 0.5 * (1.5f64 / speed).atan() * speed * speed / (speed * speed + 0.01);
    assert!((out[0].pitch_rad - expected).abs() < 1e-15);
    assert!((inflow_angle((1.5, speed)) * 0.5 - expected).abs() < 1e-15);
}

#[test]
fn roll_step_gives_the_antisymmetric_pd_command_and_the_filter_its_exponential() {
    let (kp, kd, tau) = (0.8, 0.4, 0.3);
    let settings = ControllerSettings {
        law: PitchLaw::Active { w: 0.0 },
        roll: Some(RollControl { kp, kd_s: kd }),
        filter_time_constant_s: tau,
        ..ControllerSettings::default()
    };
    let mut c = FoilController::new(settings).unwrap();
    c.start(&measurements([0.0, 0.0], 0.0, 0.0)).unwrap();
    // A step of roll 0.05 rad and roll rate 0.1 rad/s held from t = 0.
    let target = kp * 0.05 + kd * 0.1;
    let mut worst = 0.0f64;
    for n in 1..=40 {
        let out = c.step(DT, &measurements([0.0, 0.0], 0.05, 0.1)).unwrap();
        let analytic = target * (1.0 - (-(n as f64) * DT / tau).exp());
        // Port (wing 0) down, starboard (wing 1) up against a starboard-down roll.
        worst = worst.max((out[1].pitch_rad - analytic).abs());
        worst = worst.max((out[0].pitch_rad + analytic).abs());
        assert_eq!(out[1].target_rad, target);
        assert!((c.roll_command_rad() - target).abs() < 1e-15);
    }
    println!("filtered roll step: largest error against p (1 - exp(-t/T)) {worst:.1e} rad");
    assert!(worst < 1e-15, "{worst}");
}

#[test]
fn angle_of_attack_limit_clamps_a_ramp_predicted_exactly_by_the_lead() {
    // A ramp of the inflow angle phi = -r t (so a kinematic free angle +r t, no ship pitch):
    // a fixed wing would meet alpha = r t. The limit pitches the wing to limit - r (t + lead)
    // once r (t + lead) exceeds the limit, and not before (the intermittent law); up to 1.2 s,
    // where the command reaches -0.45 rad, inside the largest pitch (0.5 rad).
    let (limit, lead, r) = (0.2, 0.15, 0.5);
    let settings = ControllerSettings {
        law: PitchLaw::Intermittent,
        angle_of_attack_limit_rad: Some(limit),
        free_angle: FreeAngleSource::Kinematic,
        lead_time_s: lead,
        ..ControllerSettings::default()
    };
    let mut c = FoilController::new(settings).unwrap();
    c.start(&measurements([0.0, 0.0], 0.0, 0.0)).unwrap();
    let mut worst = 0.0f64;
    let (mut free_steps, mut limited_steps) = (0, 0);
    for n in 1..=24 {
        let t = n as f64 * DT;
        let out = c
            .step(DT, &measurements([-r * t, -r * t], 0.0, 0.0))
            .unwrap();
        let predicted = r * (t + lead);
        worst = worst.max((out[0].predicted_free_angle_rad - predicted).abs());
        let expected = if predicted > limit {
            limited_steps += 1;
            limit - predicted
        } else {
            free_steps += 1;
            0.0
        };
        worst = worst.max((out[0].pitch_rad - expected).abs());
        assert_eq!(out[0].limiting, predicted > limit, "t = {t}");
    }
    println!(
        "ramp: {free_steps} steps uncontrolled, {limited_steps} limited; largest error {worst:.1e} rad"
    );
    assert!(free_steps > 0 && limited_steps > 0);
    assert!(worst < 1e-14, "{worst}");
}

#[test]
fn the_limit_caps_the_active_rule_and_the_pitch_limit_caps_everything() {
    // Active rule w = 1 with phi = -0.4: theta = -0.4; the free angle 0.4 - 0 (no pitch)
    // allows theta in [-0.15 - 0.4, 0.15 - 0.4] = [-0.55, -0.25]: -0.4 stays. With a
    // maximum pitch of 0.3, the command is -0.3.
    let base = ControllerSettings {
        law: PitchLaw::Active { w: 1.0 },
        angle_of_attack_limit_rad: Some(0.15),
        ..ControllerSettings::default()
    };
    let m = measurements([-0.4, 0.0], 0.0, 0.0);
    let out = FoilController::new(base).unwrap().start(&m).unwrap();
    assert!((out[0].pitch_rad + 0.4).abs() < 1e-15);
    assert!(!out[0].limiting);
    let capped = ControllerSettings {
        max_pitch_rad: 0.3,
        ..base
    };
    let out = FoilController::new(capped).unwrap().start(&m).unwrap();
    assert!((out[0].pitch_rad + 0.3).abs() < 1e-15);
    // w = 0.25: theta = -0.1 would leave alpha = 0.3 > 0.15: the limit pitches to -0.25.
    let quarter = ControllerSettings {
        law: PitchLaw::Active { w: 0.25 },
        ..base
    };
    let out = FoilController::new(quarter).unwrap().start(&m).unwrap();
    assert!(
        (out[0].pitch_rad + 0.25).abs() < 1e-15,
        "{}",
        out[0].pitch_rad
    );
    assert!(out[0].limiting);
}

#[test]
fn bad_settings_and_inputs_are_refused_with_their_names() {
    let bad = [
        (
            ControllerSettings {
                law: PitchLaw::Active { w: 1.5 },
                ..ControllerSettings::default()
            },
            "w",
        ),
        (
            ControllerSettings {
                law: PitchLaw::Intermittent,
                angle_of_attack_limit_rad: None,
                ..ControllerSettings::default()
            },
            "limitAngleOfAttack",
        ),
        (
            ControllerSettings {
                angle_of_attack_limit_rad: Some(f64::NAN),
                ..ControllerSettings::default()
            },
            "angleOfAttackLimit",
        ),
        (
            ControllerSettings {
                lead_time_s: -1.0,
                ..ControllerSettings::default()
            },
            "leadTime",
        ),
        (
            ControllerSettings {
                max_pitch_rad: 0.8,
                ..ControllerSettings::default()
            },
            "maxPitch",
        ),
        (
            ControllerSettings {
                roll: Some(RollControl {
                    kp: f64::INFINITY,
                    kd_s: 0.0,
                }),
                ..ControllerSettings::default()
            },
            "roll.kp",
        ),
    ];
    for (settings, name) in bad {
        let e = FoilController::new(settings).expect_err(name).to_string();
        assert!(e.contains(name), "{e}");
    }
    let mut c = FoilController::new(ControllerSettings::default()).unwrap();
    let mut m = Measurements::default();
    m.wings[1].angle_of_attack_rad = f64::NAN;
    let e = c.start(&m).expect_err("NaN").to_string();
    assert!(e.contains("wing[2].angleOfAttack"), "{e}");
    let e = c
        .step(0.0, &Measurements::default())
        .expect_err("dt")
        .to_string();
    assert!(e.contains("communicationStepSize"), "{e}");
}
