//! The foils of the FMU (DESIGN.md contract foil[1]..foil[4]; release only, like
//! fmi_physics): validation of every foil parameter and of the pitch command naming the
//! variable; every arrangement and pitch mode through the C API: the default scenario's wing
//! (finite outputs, foils.totalThrust, zeros of disabled slots, positive mean thrust), the
//! seed's vertical wing-keel in oblique and beam seas against the bare ship's roll, the
//! commanded pitch against the analytic rate-limited first-order actuator, the spring foil in
//! waves, the option switches, and FMU states with pitch commands.
mod common;
use common::*;
use foilhull_fmu::*;
use std::ptr::null_mut;

/// Sets a Real and expects a rejection whose log names the variable.
fn rejects(fmu: &Fmu, name: &str, value: f64) {
    fmu.log.clear();
    assert_eq!(fmu.set_real(name, value), fmi2Error, "{name} = {value}");
    let last = fmu.log.last();
    assert!(last.contains(name) && last.contains("rejected"), "{last}");
}

#[test]
fn foil_parameters_reject_nan_and_out_of_range_values_naming_the_variable() {
    let fmu = Fmu::new("v");
    for i in 1..=4 {
        let n = |f: &str| format!("foil[{i}].{f}");
        for f in [
            "x",
            "y",
            "z",
            "span",
            "chordRoot",
            "chordTip",
            "sweep",
            "pivot",
            "w",
            "chi",
            "springStiffness",
            "pitchInertia",
            "pitchDamping",
            "neutralPitch",
            "pitchRateLimit",
            "actuatorTimeConstant",
            "pitchCommand",
        ] {
            rejects(&fmu, &n(f), f64::NAN);
            rejects(&fmu, &n(f), f64::INFINITY);
            rejects(&fmu, &n(f), f64::NEG_INFINITY);
        }
        for f in [
            "span",
            "chordRoot",
            "chordTip",
            "pitchRateLimit",
            "actuatorTimeConstant",
        ] {
            rejects(&fmu, &n(f), -1.0);
            rejects(&fmu, &n(f), 0.0);
        }
        for f in ["springStiffness", "pitchInertia", "pitchDamping"] {
            rejects(&fmu, &n(f), -1.0);
            rejects(&fmu, &n(f), -1e-9);
        }
        rejects(&fmu, &n("pivot"), -0.01);
        rejects(&fmu, &n("pivot"), 1.01);
        rejects(&fmu, &n("w"), -0.01);
        rejects(&fmu, &n("w"), 1.01);
        rejects(&fmu, &n("chi"), 0.0);
        rejects(&fmu, &n("chi"), 2.01);
        rejects(&fmu, &n("sweep"), 61f64.to_radians());
        rejects(&fmu, &n("sweep"), -61f64.to_radians());
        // Fixed and neutral angles and commands: |theta| <= 0.5 rad (the model's limit).
        for f in ["neutralPitch", "pitchCommand"] {
            rejects(&fmu, &n(f), 0.5001);
            rejects(&fmu, &n(f), -0.5001);
            assert_eq!(fmu.set_real(&n(f), 0.5), fmi2OK);
            assert_eq!(fmu.set_real(&n(f), -0.5), fmi2OK);
        }
        for (f, bad) in [
            ("pitchMode", 5),
            ("pitchMode", -1),
            ("arrangement", 2),
            ("pitchReference", 2),
            ("pitchReference", -1),
        ] {
            fmu.log.clear();
            assert_eq!(fmu.set_integer(&n(f), bad), fmi2Error);
            assert!(fmu.log.last().contains(&n(f)), "{}", fmu.log.last());
        }
        rejects(&fmu, &n("forcedPitchAmplitude"), -0.01);
        rejects(&fmu, &n("forcedPitchAmplitude"), 1.6);
        rejects(&fmu, &n("forcedPitchPhase"), f64::NAN);
        // The limits themselves are accepted.
        assert_eq!(fmu.set_real(&n("pivot"), 1.0), fmi2OK);
        assert_eq!(fmu.set_real(&n("w"), 0.0), fmi2OK);
        assert_eq!(fmu.set_real(&n("chi"), 2.0), fmi2OK);
        assert_eq!(fmu.set_real(&n("pitchDamping"), 0.0), fmi2OK);
        assert_eq!(fmu.set_real(&n("pitchInertia"), 0.0), fmi2OK);
    }
}

#[test]
fn a_spring_foil_without_stiffness_fails_initialisation_naming_the_variable() {
    for slot in [1, 3] {
        let fmu = Fmu::new("k");
        let n = |f: &str| format!("foil[{slot}].{f}");
        assert_eq!(fmu.set_boolean(&n("enabled"), true), fmi2OK);
        assert_eq!(fmu.set_integer(&n("pitchMode"), 2), fmi2OK);
        assert_eq!(fmu.set_real(&n("springStiffness"), 0.0), fmi2OK);
        assert_eq!(fmu.setup(0.0, None), fmi2OK);
        assert_eq!(fmu.enter(), fmi2OK);
        assert_eq!(fmu.exit(), fmi2Error);
        assert!(
            fmu.log
                .contains(&format!("{} = 0 must be > 0", n("springStiffness"))),
            "{:?}",
            fmu.log.all()
        );
    }
    // A spring too stiff for the solver step (pitch natural frequency omega with
    // omega * solver.step > 2) is refused by the model; the log names the FMU's slot (foil[3]
    // is the ship's first foil here).
    let fmu = Fmu::new("stiff");
    fmu.no_foils();
    assert_eq!(fmu.set_boolean("foil[3].enabled", true), fmi2OK);
    assert_eq!(fmu.set_integer("foil[3].pitchMode", 2), fmi2OK);
    assert_eq!(fmu.set_real("foil[3].springStiffness", 1e10), fmi2OK);
    assert_eq!(fmu.set_real("foil[3].pitchInertia", 1.0), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    assert_eq!(fmu.exit(), fmi2Error);
    assert!(
        fmu.log.contains("foil[3].springStiffness") && fmu.log.contains("solver.step"),
        "{:?}",
        fmu.log.all()
    );
    assert!(!fmu.log.contains("foil[1]"), "{:?}", fmu.log.all());
    // A zero stiffness is fine for the other modes, and on a disabled spring foil.
    let fmu = Fmu::new("d");
    assert_eq!(fmu.set_real("foil[1].springStiffness", 0.0), fmi2OK);
    assert_eq!(fmu.set_integer("foil[4].pitchMode", 2), fmi2OK);
    assert_eq!(fmu.set_real("foil[4].springStiffness", 0.0), fmi2OK);
    fmu.init();
}

#[test]
fn pitch_command_out_of_range_is_an_error_in_step_complete_and_the_step_goes_on() {
    let fmu = Fmu::new("c");
    assert_eq!(fmu.set_real("wave.Hs", 1.0), fmi2OK);
    assert_eq!(fmu.set_integer("foil[1].pitchMode", 3), fmi2OK);
    fmu.init();
    assert_eq!(fmu.set_real("foil[1].pitchCommand", 0.1), fmi2OK);
    assert_eq!(fmu.step(0.0, 0.05), fmi2OK, "{:?}", fmu.log.all());
    for bad in [f64::NAN, 0.6, -0.6] {
        rejects(&fmu, "foil[1].pitchCommand", bad);
    }
    // The rejected values left the command unchanged: the instance goes on.
    assert_eq!(fmu.step(0.05, 0.05), fmi2OK, "{:?}", fmu.log.all());
    assert!(fmu.get_real("foil[1].pitchAngle") > 0.0);
}

#[test]
fn the_default_wing_runs_with_finite_outputs_and_positive_mean_thrust() {
    // Default parameters: foil[1] (the seed's horizontal wing, active pitch w = 0.5) enabled,
    // the default irregular head sea (Hs 5 m, Tp 11 s) at 10.6 kn.
    let fmu = Fmu::new("w");
    fmu.init();
    let t_end = 120.0;
    let h = 0.05;
    let n = (t_end / h) as usize;
    let refs = output_refs();
    let thrust = vr("foil[1].thrust");
    let total = vr("foils.totalThrust");
    let mut t = 0.0;
    let mut max_aoa = 0.0f64;
    for _ in 0..n {
        assert_eq!(fmu.step(t, h), fmi2OK, "{:?}", fmu.log.all());
        t += h;
        let all = fmu.get_reals(&refs);
        assert!(all.iter().all(|v| v.is_finite()), "t = {t}");
        let both = fmu.get_reals(&[thrust, total]);
        assert_eq!(both[0], both[1], "one foil: the total is its thrust");
        max_aoa = max_aoa.max(fmu.get_real("foil[1].angleOfAttack").abs());
        for slot in 2..=4 {
            for f in [
                "thrust",
                "lift",
                "verticalForce",
                "sideForce",
                "angleOfAttack",
                "actuationPower",
                "pitchRate",
                "shipPower",
                "wavePower",
                "meanShipPower",
                "meanWavePower",
                "dissipatedPower",
                "meanDissipatedPower",
            ] {
                assert_eq!(fmu.get_real(&format!("foil[{slot}].{f}")), 0.0);
            }
        }
    }
    let mean = fmu.get_real("foil[1].meanThrust");
    let power = fmu.get_real("foil[1].meanActuationPower");
    let motion = fmu.get_real("foil[1].verticalMotion");
    println!(
        "after {t_end} s: mean thrust {:.2} kN, mean actuation power {:.2} kW, mean ship power \
         {:.2} kW, mean wave power {:.2} kW, peak |AoA| {:.1} deg, pivot motion now {motion:.3} m",
        mean / 1e3,
        power / 1e3,
        fmu.get_real("foil[1].meanShipPower") / 1e3,
        fmu.get_real("foil[1].meanWavePower") / 1e3,
        max_aoa.to_degrees()
    );
    assert!(mean > 0.0, "mean thrust {mean} N");
    // A horizontal wing has no side force.
    assert_eq!(fmu.get_real("foil[1].sideForce"), 0.0);
}

/// Root mean square of `x`.
fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// Runs `fmu` (initialised) to `t_end` by 0.05 s, checking every Real output is finite, and
/// returns the series of `names` after `from` s.
fn series(fmu: &Fmu, t_end: f64, from: f64, names: &[&str]) -> Vec<Vec<f64>> {
    let h = 0.05;
    let refs = output_refs();
    let wanted: Vec<u32> = names.iter().map(|n| vr(n)).collect();
    let mut out = vec![Vec::new(); names.len()];
    let n = (t_end / h).round() as usize;
    for k in 0..n {
        let t = k as f64 * h;
        assert_eq!(fmu.step(t, h), fmi2OK, "t = {t}: {:?}", fmu.log.all());
        let all = fmu.get_reals(&refs);
        assert!(all.iter().all(|v| v.is_finite()), "t = {}", t + h);
        if t + h > from {
            for (o, v) in out.iter_mut().zip(fmu.get_reals(&wanted)) {
                o.push(v);
            }
        }
    }
    out
}

#[test]
fn the_vertical_wing_keel_gives_thrust_side_force_and_an_anti_roll_moment() {
    // foil[2]'s defaults are the seed's vertical wing-keel (midship, root 2.8 m below the
    // waterline, span 6 m, chords 1 / 0.5 m, sweep 1.6 deg, pivot c/3, active w = 0.5),
    // alone on the ship, in the default sea (Hs 5 m, Tp 11 s) at 10.6 kn, oblique (150 deg)
    // and beam (90 deg) seas; the bare ship sees the same sea (same seed).
    let (t_end, from) = (400.0, 100.0);
    for heading_deg in [150.0f64, 90.0] {
        let bare = Fmu::new("bare");
        assert_eq!(
            bare.set_real("wave.heading", heading_deg.to_radians()),
            fmi2OK
        );
        bare.no_foils();
        bare.init();
        let roll_bare = rms(&series(&bare, t_end, from, &["ship.roll"])[0]);

        let keel = Fmu::new("keel");
        assert_eq!(
            keel.set_real("wave.heading", heading_deg.to_radians()),
            fmi2OK
        );
        keel.no_foils();
        assert_eq!(keel.set_boolean("foil[2].enabled", true), fmi2OK);
        keel.init();
        let s = series(
            &keel,
            t_end,
            from,
            &[
                "ship.roll",
                "foil[2].sideForce",
                "foil[2].rollMoment",
                "foil[2].verticalForce",
                "foil[2].thrust",
                "foils.totalThrust",
            ],
        );
        let roll_keel = rms(&s[0]);
        let mean_thrust = s[4].iter().sum::<f64>() / s[4].len() as f64;
        let running_mean = keel.get_real("foil[2].meanThrust");
        println!(
            "vertical wing-keel at {heading_deg} deg: mean thrust {:.2} kN over {from}..{t_end} \
             s (running mean {:.2} kN), side force rms {:.1} kN, roll moment rms {:.1} kN m, \
             roll rms {:.3} deg with the keel vs {:.3} deg bare ({:+.1} %)",
            mean_thrust / 1e3,
            running_mean / 1e3,
            rms(&s[1]) / 1e3,
            rms(&s[2]) / 1e3,
            roll_keel.to_degrees(),
            roll_bare.to_degrees(),
            100.0 * (roll_keel / roll_bare - 1.0)
        );
        // At 150 deg the keel's small lift thrust (linear theory: 74 kp, seed_comparison) is
        // about its profile drag (~0.7 kN), so the mean is near zero there and only printed;
        // in beam seas the lift thrust dominates.
        if heading_deg == 90.0 {
            assert!(mean_thrust > 1e3 && running_mean > 1e3, "{mean_thrust} N");
        }
        assert!(rms(&s[1]) > 0.0 && rms(&s[2]) > 0.0);
        // A vertical foil has no vertical force; the total is its thrust.
        assert!(s[3].iter().all(|v| *v == 0.0));
        assert_eq!(s[4], s[5]);
        // The keel's lift opposes the roll motion (seed section 6: an anti-roll device).
        assert!(
            roll_keel < roll_bare,
            "roll rms {roll_keel} rad with the keel, {roll_bare} rad bare"
        );
    }
}

#[test]
fn a_commanded_pitch_step_follows_the_rate_limited_first_order_actuator() {
    // Calm water at 10.6 kn, foil[1] in pitchMode 3 (tau 0.2 s, rate limit 0.5 rad/s); at
    // t0 = 2 s the command steps from 0 to 0.3 rad. The actuator, relative to the hull,
    // d(theta)/dt = clamp((theta_c - theta)/tau, -r, r), ramps at r until the error is r tau
    // (theta_c - r tau = 0.2 rad at t0 + 0.4 s), then decays exponentially with tau.
    let (tau, rate, command, t0) = (0.2, 0.5, 0.3, 2.0);
    let fmu = Fmu::new("cmd");
    assert_eq!(fmu.set_integer("wave.kind", 0), fmi2OK);
    // The explicit 0.01 s step of the error estimate below (the automatic one takes 0.05 s).
    assert_eq!(fmu.set_real("solver.step", 0.01), fmi2OK);
    assert_eq!(fmu.set_integer("foil[1].pitchMode", 3), fmi2OK);
    assert_eq!(fmu.set_real("foil[1].actuatorTimeConstant", tau), fmi2OK);
    assert_eq!(fmu.set_real("foil[1].pitchRateLimit", rate), fmi2OK);
    fmu.init();
    let h = 0.05;
    let ramp_end = t0 + (command - rate * tau) / rate;
    let analytic = |t: f64| -> (f64, f64) {
        if t <= t0 {
            (0.0, 0.0)
        } else if t <= ramp_end {
            (rate * (t - t0), rate)
        } else {
            let e = rate * tau * (-(t - ramp_end) / tau).exp();
            (command - e, e / tau)
        }
    };
    let mut worst = (0.0f64, 0.0f64);
    for k in 0..200 {
        let t = k as f64 * h;
        if (t - t0).abs() < 1e-9 {
            assert_eq!(fmu.set_real("foil[1].pitchCommand", command), fmi2OK);
        }
        assert_eq!(fmu.step(t, h), fmi2OK, "{:?}", fmu.log.all());
        let (theta, theta_dot) = analytic(t + h);
        let got = fmu.get_real("foil[1].pitchAngle");
        let got_rate = fmu.get_real("foil[1].pitchRate");
        worst.0 = worst.0.max((got - theta).abs());
        worst.1 = worst.1.max((got_rate - theta_dot).abs());
        // RK4 (0.01 s) integrates the ramp exactly and the exponential to (h/tau)^5/120
        // ~ 3e-9 of the error per step; the switch falls on a sub-step boundary.
        assert!(
            (got - theta).abs() < 1e-6,
            "t = {}: pitch {got} rad, analytic {theta} rad",
            t + h
        );
        assert!(
            (got_rate - theta_dot).abs() < 1e-5,
            "t = {}: pitch rate {got_rate} rad/s, analytic {theta_dot} rad/s",
            t + h
        );
    }
    println!(
        "commanded step 0 -> {command} rad: largest error {:.2e} rad, rate {:.2e} rad/s",
        worst.0, worst.1
    );
}

#[test]
fn a_spring_foil_in_waves_oscillates_and_its_damper_harvests_power() {
    // foil[1] on a torsion spring (k 5e4 N m/rad, I_p 100 kg m^2, damper 2e3 N m s/rad) in
    // regular head waves (1 m, 8 s) at 10.6 kn.
    let damping = 2.0e3;
    let fmu = Fmu::new("spring");
    assert_eq!(fmu.set_integer("wave.kind", 1), fmi2OK);
    assert_eq!(fmu.set_integer("foil[1].pitchMode", 2), fmi2OK);
    assert_eq!(fmu.set_real("foil[1].pitchDamping", damping), fmi2OK);
    fmu.init();
    let s = series(
        &fmu,
        200.0,
        100.0,
        &[
            "foil[1].pitchAngle",
            "foil[1].pitchRate",
            "foil[1].actuationPower",
            "foil[1].thrust",
        ],
    );
    let theta = &s[0];
    let mean = theta.iter().sum::<f64>() / theta.len() as f64;
    let crossings = theta
        .windows(2)
        .filter(|w| (w[0] - mean) * (w[1] - mean) < 0.0)
        .count();
    let amplitude = theta.iter().map(|v| (v - mean).abs()).fold(0.0, f64::max);
    let mean_power = s[2].iter().sum::<f64>() / s[2].len() as f64;
    let damper = damping * s[1].iter().map(|v| v * v).sum::<f64>() / s[1].len() as f64;
    println!(
        "spring foil: pitch amplitude {:.2} deg, {crossings} mean crossings in 100 s, mean \
         thrust {:.2} kN, mean actuation power {:.3} kW, damper c <theta_dot^2> {:.3} kW",
        amplitude.to_degrees(),
        s[3].iter().sum::<f64>() / s[3].len() as f64 / 1e3,
        mean_power / 1e3,
        damper / 1e3
    );
    // The encounter period of 8 s head waves at 10.6 kn is ~5.1 s: ~39 crossings in 100 s.
    assert!(crossings >= 20, "{crossings} crossings");
    assert!(amplitude > 0.1f64.to_radians(), "{amplitude} rad");
    // Over whole cycles the spring's power averages out: the hull's mean power through spring
    // and damper is minus the damper's c <theta_dot^2> (sampled at 0.05 s over ~20 cycles).
    assert!(mean_power < 0.0, "{mean_power} W");
    assert!(
        (mean_power + damper).abs() < 0.05 * damper,
        "mean actuation power {mean_power} W, damper {damper} W"
    );
}

/// The bit patterns of every Real output over `steps` steps after initialisation, with
/// foil[1] fixed at 0 (mode 0: the largest angles of attack) in the default sea and one
/// switch of foil[1] set.
fn run_with(switch: Option<(&str, bool)>, steps: usize) -> Vec<Vec<u64>> {
    let fmu = Fmu::new("opt");
    assert_eq!(fmu.set_integer("foil[1].pitchMode", 0), fmi2OK);
    if let Some((name, value)) = switch {
        assert_eq!(fmu.set_boolean(name, value), fmi2OK);
    }
    fmu.init();
    run(&fmu, 0.0, 0.05, steps)
}

#[test]
fn the_foil_option_switches_change_the_results() {
    let steps = 1200; // 60 s
    let reference = run_with(None, steps);
    let thrust = output_refs()
        .iter()
        .position(|r| *r == vr("foil[1].meanThrust"))
        .unwrap();
    let mean_thrust = |run: &[Vec<u64>]| f64::from_bits(run[steps - 1][thrust]);
    for (name, value) in [
        ("foil[1].unsteady", false),
        ("foil[1].stall", false),
        ("foil[1].dynamicStall", false),
        ("foil[1].freeSurface", false),
    ] {
        let other = run_with(Some((name, value)), steps);
        println!(
            "{name} = {value}: mean thrust {:.3} kN after 60 s (defaults {:.3} kN)",
            mean_thrust(&other) / 1e3,
            mean_thrust(&reference) / 1e3
        );
        assert_ne!(other, reference, "{name} = {value} changed nothing");
    }
    // The same run twice is the same (so the differences above are the switches').
    assert_eq!(run_with(None, steps), reference);
}

#[test]
fn wave_corrected_active_pitch_differs_from_the_plain_rule_and_fixed_pitch_holds_its_angle() {
    let active = |wave_corrected: bool| {
        let fmu = Fmu::new("a");
        assert_eq!(
            fmu.set_boolean("foil[1].waveCorrected", wave_corrected),
            fmi2OK
        );
        fmu.init();
        run(&fmu, 0.0, 0.05, 600)
    };
    assert_ne!(active(true), active(false));
    // Mode 0 holds neutralPitch relative to the hull, with zero pitch rate and no actuation.
    let fmu = Fmu::new("f");
    assert_eq!(fmu.set_integer("foil[1].pitchMode", 0), fmi2OK);
    assert_eq!(fmu.set_real("foil[1].neutralPitch", 0.05), fmi2OK);
    fmu.init();
    for k in 0..400 {
        assert_eq!(fmu.step(k as f64 * 0.05, 0.05), fmi2OK);
        assert_eq!(fmu.get_real("foil[1].pitchAngle"), 0.05);
        assert_eq!(fmu.get_real("foil[1].pitchRate"), 0.0);
        assert_eq!(fmu.get_real("foil[1].actuationPower"), 0.0);
    }
}

fn restore(fmu: &Fmu, bytes: &[u8]) -> fmi2Status {
    let mut st: fmi2FMUstate = null_mut();
    unsafe {
        let s = fmi2DeSerializeFMUstate(fmu.c, bytes.as_ptr() as *const _, bytes.len(), &mut st);
        if s != fmi2OK {
            return s;
        }
        assert_eq!(fmi2SetFMUstate(fmu.c, st), fmi2OK);
        assert_eq!(fmi2FreeFMUstate(fmu.c, &mut st), fmi2OK);
    }
    fmi2OK
}

#[test]
fn fmu_states_carry_the_pitch_commands_and_continue_bit_for_bit() {
    // Two commanded foils (foil[1] and foil[3], a copy of the wing 15 m aft) in the default
    // sea; commands set at 10 s, the state taken at 20 s, foil[1]'s command changed after it
    // (the next step's pitch acceleration follows the jump from the held command, which the
    // state must carry).
    let setup = |name: &str| {
        let fmu = Fmu::new(name);
        for slot in [1, 3] {
            assert_eq!(
                fmu.set_boolean(&format!("foil[{slot}].enabled"), true),
                fmi2OK
            );
            assert_eq!(
                fmu.set_integer(&format!("foil[{slot}].pitchMode"), 3),
                fmi2OK
            );
        }
        assert_eq!(fmu.set_real("foil[3].x", -15.0), fmi2OK);
        fmu.init();
        fmu
    };
    let a = setup("a");
    run(&a, 0.0, 0.05, 200);
    assert_eq!(a.set_real("foil[1].pitchCommand", 0.2), fmi2OK);
    assert_eq!(a.set_real("foil[3].pitchCommand", -0.1), fmi2OK);
    run(&a, 10.0, 0.05, 200);
    let bytes = serialize_now(&a);
    assert_eq!(a.set_real("foil[1].pitchCommand", 0.25), fmi2OK);
    let first = run(&a, 20.0, 0.05, 200);
    // The commands reached the foils.
    assert!((a.get_real("foil[1].pitchAngle") - 0.25).abs() < 1e-6);
    assert!((a.get_real("foil[3].pitchAngle") + 0.1).abs() < 1e-6);
    // A fresh instance (commands 0, none held) restored from the bytes continues bit for bit.
    let b = setup("b");
    assert_eq!(restore(&b, &bytes), fmi2OK, "{:?}", b.log.all());
    assert_eq!(b.get_real("foil[1].pitchCommand"), 0.2);
    assert_eq!(b.set_real("foil[1].pitchCommand", 0.25), fmi2OK);
    assert_eq!(run(&b, 20.0, 0.05, 200), first);
    // The same instance, with other commands set after the state was taken, too.
    assert_eq!(a.set_real("foil[1].pitchCommand", -0.3), fmi2OK);
    assert_eq!(restore(&a, &bytes), fmi2OK, "{:?}", a.log.all());
    assert_eq!(a.set_real("foil[1].pitchCommand", 0.25), fmi2OK);
    assert_eq!(run(&a, 20.0, 0.05, 200), first);
}

/// The foil's power balance through the FMU (issue 4): over 600 s of the default scenario the
/// running means satisfy actuation + ship + wave power = thrust power U T + dissipated power
/// (drag and wake), each side from its own forces and velocities (model test:
/// ship_foil_modes::foil_power_balance_over_a_long_irregular_run).
#[test]
fn the_default_wing_balances_its_power_over_a_long_run() {
    let fmu = Fmu::new("p");
    fmu.init();
    let (t_end, h) = (600.0, 0.05);
    let mut t = 0.0;
    while t < t_end - 1e-9 {
        assert_eq!(fmu.step(t, h), fmi2OK, "{:?}", fmu.log.all());
        t += h;
    }
    let get = |f: &str| fmu.get_real(&format!("foil[1].{f}"));
    let speed = fmu.get_real("ship.speed");
    let input = get("meanActuationPower") + get("meanShipPower") + get("meanWavePower");
    let output = speed * get("meanThrust") + get("meanDissipatedPower");
    let e = (input - output).abs() / input.abs().max(output.abs());
    println!(
        "0..{t_end} s: actuation {:.2} + ship {:.2} + wave {:.2} = {:.2} kW in; thrust power \
         {:.2} + dissipated {:.2} = {:.2} kW out; balance error {e:.4}",
        get("meanActuationPower") / 1e3,
        get("meanShipPower") / 1e3,
        get("meanWavePower") / 1e3,
        input / 1e3,
        speed * get("meanThrust") / 1e3,
        get("meanDissipatedPower") / 1e3,
        output / 1e3,
    );
    assert!(e < 0.02, "{e}");
}

/// Zero speed (issue 8): `ship.speed = 0` with the default active wing initialises and runs in
/// the default sea; a spring-loaded wing at rest in regular head and beam waves (1 m, 7 s)
/// makes a mean force, which the FMU reports as foil[1].meanThrust (positive in head seas).
#[test]
fn foils_run_at_zero_speed_and_a_spring_foil_reports_its_mean_thrust() {
    let fmu = Fmu::new("u0");
    assert_eq!(fmu.set_real("ship.speed", 0.0), fmi2OK);
    fmu.init();
    let s = series(
        &fmu,
        300.0,
        100.0,
        &["foil[1].thrust", "foil[1].angleOfAttack"],
    );
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    println!(
        "U = 0, default sea, active wing: thrust rms {:.2} kN, mean thrust {:.3} kN, angle of \
         attack rms {:.2} deg",
        rms(&s[0]) / 1e3,
        fmu.get_real("foil[1].meanThrust") / 1e3,
        rms(&s[1]).to_degrees()
    );
    assert!(rms(&s[0]) > 0.0);
    for heading in [180.0f64, 90.0] {
        let fmu = Fmu::new("u0 spring");
        assert_eq!(fmu.set_real("ship.speed", 0.0), fmi2OK);
        assert_eq!(fmu.set_integer("wave.kind", 1), fmi2OK);
        assert_eq!(fmu.set_real("wave.amplitude", 1.0), fmi2OK);
        assert_eq!(fmu.set_real("wave.period", 7.0), fmi2OK);
        assert_eq!(fmu.set_real("wave.heading", heading.to_radians()), fmi2OK);
        assert_eq!(fmu.set_integer("foil[1].pitchMode", 2), fmi2OK);
        assert_eq!(fmu.set_real("foil[1].pitchDamping", 1.0e3), fmi2OK);
        fmu.init();
        let s = series(&fmu, 600.0, 600.0, &[]);
        assert!(s.is_empty());
        let mean = fmu.get_real("foil[1].meanThrust");
        println!("U = 0, spring wing, regular 1 m, 7 s, {heading} deg: mean thrust {mean:.2} N");
        assert!(mean.is_finite());
        if heading == 180.0 {
            assert!(mean > 0.0, "{mean}");
        }
    }
}

/// `foil[i].pitchReference` = 1 (earth) holds the absolute angle at the active rule's angle:
/// foil[3] (a copy of the wing at the same place, so it sees the same inflow) with the earth
/// reference is pitched relative to the hull by exactly the ship's pitch more than foil[1]
/// with the hull reference, at every step in the default sea.
#[test]
fn the_earth_pitch_reference_adds_the_ship_pitch_to_the_rule() {
    let fmu = Fmu::new("ref");
    assert_eq!(fmu.set_boolean("foil[3].enabled", true), fmi2OK);
    assert_eq!(fmu.set_integer("foil[3].pitchReference", 1), fmi2OK);
    fmu.init();
    let s = series(
        &fmu,
        60.0,
        20.0,
        &["foil[1].pitchAngle", "foil[3].pitchAngle", "ship.pitch"],
    );
    let worst = (0..s[0].len())
        .map(|k| (s[1][k] - s[0][k] - s[2][k]).abs())
        .fold(0.0, f64::max);
    let largest = s[2].iter().map(|v| v.abs()).fold(0.0, f64::max);
    println!("earth minus hull reference minus ship pitch: worst {worst:.2e} rad (pitch up to {largest:.3} rad)");
    assert!(largest > 0.01);
    assert!(worst < 1e-12, "{worst}");
}

/// A spring foil without structural pitch inertia fails initialisation naming
/// foil[n].pitchInertia; a foil placed far from the hull (foil[1].x = 100 m on the 50 m ship)
/// initialises with fmi2Warning and a log naming the variable (issue 8: nothing silent).
#[test]
fn massless_spring_foils_are_refused_and_far_foils_are_warned_about() {
    let fmu = Fmu::new("massless");
    assert_eq!(fmu.set_integer("foil[1].pitchMode", 2), fmi2OK);
    assert_eq!(fmu.set_real("foil[1].pitchInertia", 0.0), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    assert_eq!(fmu.exit(), fmi2Error);
    assert!(
        fmu.log.contains("foil[1].pitchInertia"),
        "{:?}",
        fmu.log.all()
    );

    let fmu = Fmu::new("far");
    assert_eq!(fmu.set_real("foil[1].x", 100.0), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    assert_eq!(fmu.exit(), fmi2Warning, "{:?}", fmu.log.all());
    assert!(fmu.log.last().contains("foil[1].x"), "{}", fmu.log.last());
    assert_eq!(fmu.step(0.0, 0.05), fmi2OK);

    let near = Fmu::new("near");
    near.init();
}

/// foil[1] as the linear theory's foil: a rectangular, unswept 2D section (finiteSpan,
/// viscousDrag, stall and freeSurface off), unsteady, fixed at zero pitch.
fn linear_rig(fmu: &Fmu) {
    for (f, v) in [("chordRoot", 1.0), ("chordTip", 1.0), ("sweep", 0.0)] {
        assert_eq!(fmu.set_real(&format!("foil[1].{f}"), v), fmi2OK);
    }
    for f in ["finiteSpan", "viscousDrag", "stall", "freeSurface"] {
        assert_eq!(fmu.set_boolean(&format!("foil[1].{f}"), false), fmi2OK);
    }
    assert_eq!(fmu.set_integer("foil[1].pitchMode", 0), fmi2OK);
    assert_eq!(fmu.set_integer("wave.kind", 0), fmi2OK);
}

/// Least-squares amplitude and phase at `omega` of samples (t, x): x = Re(X e^{i w t}).
fn harmonic_of(samples: &[(f64, f64)], omega: f64) -> (f64, f64) {
    let (mut cc, mut cs, mut ss, mut xc, mut xs) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for &(t, x) in samples {
        let (s, c) = (omega * t).sin_cos();
        cc += c * c;
        cs += c * s;
        ss += s * s;
        xc += x * c;
        xs += x * s;
    }
    let det = cc * ss - cs * cs;
    let p = (xc * ss - xs * cs) / det;
    let q = (xs * cc - xc * cs) / det;
    (p, -q)
}

/// The forced-motion rig through the C API (ship.motion = 1): forced heave H cos(w t) of the
/// linear foil at 10.6 kn gives Theodorsen's vertical force [pi rho b^2 w^2 - i w pi rho c U
/// C(k)] H s with the Jones C(k) and Garrick's plunge thrust 4 pi k^2 (H/c)^2 |C|^2 q c s, as
/// the model test does (ship_forced_motion); the loads at G are the foil's own.
#[test]
fn the_forced_rig_gives_theodorsen_lift_and_garrick_thrust() {
    let (rho, u, b, s, amplitude) = (1025.0, 10.6 * 1852.0 / 3600.0, 0.5, 6.0, 0.05);
    for k in [0.1, 0.5] {
        let omega: f64 = k * u / b;
        let fmu = Fmu::new("rig");
        linear_rig(&fmu);
        assert_eq!(fmu.set_integer("ship.motion", 1), fmi2OK);
        assert_eq!(fmu.set_real("ship.forced.frequency", omega), fmi2OK);
        assert_eq!(
            fmu.set_real("ship.forced.heaveAmplitude", amplitude),
            fmi2OK
        );
        fmu.init();
        let period = 2.0 * std::f64::consts::PI / omega;
        let h = period / 64.0;
        let (settle, cycles) = ((60.0 / period).ceil() as usize * 64, 10 * 64);
        let mut samples = Vec::new();
        let (mut thrust, mut n) = (0.0, 0.0);
        for step in 0..settle + cycles {
            let t = step as f64 * h;
            assert_eq!(fmu.step(t, h), fmi2OK, "{:?}", fmu.log.all());
            if step >= settle {
                samples.push((t + h, fmu.get_real("foils.forceOnShip.heave")));
                thrust += fmu.get_real("foils.forceOnShip.surge");
                n += 1.0;
            }
        }
        assert_eq!(
            fmu.get_real("foils.forceOnShip.heave"),
            fmu.get_real("foil[1].verticalForce")
        );
        let exact = amplitude * (omega * fmu_time(&fmu)).cos();
        assert!(
            (fmu.get_real("ship.heave") - exact).abs() < 1e-12,
            "{exact}"
        );
        let (re, im) = harmonic_of(&samples, omega);
        // Jones: C(k) = 1 - sum A_i ik/(ik + b_i).
        let (mut c_re, mut c_im) = (1.0, 0.0);
        for (a, bi) in [(0.165, 0.0455), (0.335, 0.3)] {
            // a ik/(ik + b) = a (k^2 + i k b)/(k^2 + b^2)
            let d = k * k + bi * bi;
            c_re -= a * k * k / d;
            c_im -= a * k * bi / d;
        }
        let q = std::f64::consts::PI * rho * 2.0 * b * u * omega;
        let want = (
            (std::f64::consts::PI * rho * b * b * omega * omega + q * c_im) * amplitude * s,
            -q * c_re * amplitude * s,
        );
        let e = ((re - want.0).powi(2) + (im - want.1).powi(2)).sqrt()
            / (want.0.powi(2) + want.1.powi(2)).sqrt();
        let garrick = 4.0
            * std::f64::consts::PI
            * k
            * k
            * (amplitude / 1.0f64).powi(2)
            * (c_re * c_re + c_im * c_im)
            * 0.5
            * rho
            * u
            * u
            * s;
        let mean = thrust / n;
        let e_t = (mean - garrick).abs() / garrick;
        println!(
            "FMU rig k {k}: heave force ({re:.1}, {im:.1}) N against Theodorsen ({:.1}, {:.1}) N, \
             error {e:.2e}; mean thrust {mean:.3} N against Garrick {garrick:.3} N, error {e_t:.2e}",
            want.0, want.1
        );
        assert!(e < 2e-3, "{e}");
        assert!(e_t < 1e-2, "{e_t}");
    }
}

fn fmu_time(fmu: &Fmu) -> f64 {
    let mut t = f64::NAN;
    let s = unsafe { fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut t) };
    assert_eq!(s, fmi2OK);
    t
}

/// The foil force element (ship.motion = 2): fed, at every step, the motion a ship.motion = 1
/// run outputs (displacement, velocity and acceleration of heave and pitch, read from that
/// run), it gives that run's foil loads; what differs is the foils' lag states integrated on
/// the sampled motion (acceleration held over the step) instead of the harmonic, which shrinks
/// like the step squared. Also the added mass output: the wing's pi rho b^2 s in heave.
#[test]
fn the_force_element_fed_a_forced_runs_motion_gives_its_loads() {
    let omega = 5.0;
    let forced = |fmu: &Fmu| {
        linear_rig(fmu);
        assert_eq!(fmu.set_real("ship.forced.frequency", omega), fmi2OK);
        assert_eq!(fmu.set_real("ship.forced.heaveAmplitude", 0.05), fmi2OK);
        assert_eq!(fmu.set_real("ship.forced.pitchAmplitude", 0.01), fmi2OK);
        assert_eq!(fmu.set_real("ship.forced.pitchPhase", 1.0), fmi2OK);
    };
    let dofs = ["sway", "heave", "roll", "pitch"];
    let loads = [
        "foils.forceOnShip.surge",
        "foils.forceOnShip.heave",
        "foils.momentOnShip.pitch",
        "foils.momentOnShip.yaw",
    ];
    let mut errors = Vec::new();
    for h in [0.02, 0.01] {
        let a = Fmu::new("forced");
        forced(&a);
        assert_eq!(a.set_integer("ship.motion", 1), fmi2OK);
        a.init();
        let b = Fmu::new("element");
        forced(&b);
        assert_eq!(b.set_integer("ship.motion", 2), fmi2OK);
        b.init();
        let (mut worst, mut scale) = (0.0f64, 0.0f64);
        for step in 0..(20.0 / h) as usize {
            for d in dofs {
                for (input, output) in [
                    (format!("ship.input.{d}"), format!("ship.{d}")),
                    (
                        format!("ship.input.{d}Velocity"),
                        format!("ship.{d}Velocity"),
                    ),
                    (
                        format!("ship.input.{d}Acceleration"),
                        format!("ship.{d}Acceleration"),
                    ),
                ] {
                    assert_eq!(b.set_real(&input, a.get_real(&output)), fmi2OK);
                }
            }
            for l in loads {
                let (x, y) = (a.get_real(l), b.get_real(l));
                worst = worst.max((x - y).abs());
                scale = scale.max(x.abs());
            }
            let t = step as f64 * h;
            assert_eq!(a.step(t, h), fmi2OK);
            assert_eq!(b.step(t, h), fmi2OK, "{:?}", b.log.all());
        }
        println!("force element vs forced rig, step {h} s: worst load difference {worst:.3e} of {scale:.3e}");
        errors.push(worst / scale);
        let m = b.get_real("foils.addedMass.heave");
        let want = std::f64::consts::PI * 1025.0 * 0.25 * 6.0;
        assert!((m - want).abs() < 1e-6 * want, "{m} vs {want}");
    }
    assert!(errors[1] < 1e-3, "{errors:?}");
    assert!(errors[1] < errors[0] / 3.0, "{errors:?}");
}

/// The rig's own parameters and inputs are checked like every other: ship.motion outside 0..2,
/// a frequency that is not > 0, NaN amplitudes, phases and motion inputs are refused naming the
/// variable.
#[test]
fn the_rig_parameters_and_motion_inputs_are_validated() {
    let fmu = Fmu::new("rig params");
    for bad in [-1, 3] {
        fmu.log.clear();
        assert_eq!(fmu.set_integer("ship.motion", bad), fmi2Error);
        assert!(fmu.log.last().contains("ship.motion"), "{}", fmu.log.last());
    }
    rejects(&fmu, "ship.forced.frequency", 0.0);
    rejects(&fmu, "ship.forced.frequency", f64::NAN);
    for d in ["sway", "heave", "roll", "pitch"] {
        rejects(&fmu, &format!("ship.forced.{d}Amplitude"), f64::INFINITY);
        rejects(&fmu, &format!("ship.forced.{d}Phase"), f64::NAN);
        for suffix in ["", "Velocity", "Acceleration"] {
            rejects(&fmu, &format!("ship.input.{d}{suffix}"), f64::NAN);
        }
    }
}

#[test]
fn four_foils_pass_the_stability_check() {
    // The benchmark's four-foil ship: the wing, the wing-keel and two more wings at x = -15
    // and 5 m. The stability check's eigenvalues need the balanced Schur iteration here.
    let fmu = Fmu::new("four");
    for (name, on) in [
        ("foil[1].enabled", true),
        ("foil[2].enabled", true),
        ("foil[3].enabled", true),
        ("foil[4].enabled", true),
    ] {
        assert_eq!(fmu.set_boolean(name, on), fmi2OK);
    }
    assert_eq!(fmu.set_real("foil[3].x", -15.0), fmi2OK);
    assert_eq!(fmu.set_real("foil[4].x", 5.0), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    assert_eq!(fmu.exit(), fmi2OK, "{:?}", fmu.log.all());
}
