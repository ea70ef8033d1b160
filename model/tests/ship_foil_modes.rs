//! Foil modes on the time-domain ship (issue 4): the quasi-steady (C = 1) linear limit against
//! the frequency-domain ship with the seed's wings, the vertical wing-keel (sway/roll), the
//! spring foil's pitch degree of freedom, the command mode's rate-limited actuator and its
//! pitch acceleration, and the foil's power balance. Each compares with an independent number:
//! the frequency-domain solution, an analytic natural frequency or actuator response, the
//! forced mode's analytic pitch, or conservation of energy.

mod common;

use common::*;
use foilhull_model::foil::{Arrangement, Circulation, Foil, FoilOptions, Planform};
use foilhull_model::foil_linear::{rao_with_wings, LinearFoilOptions, LinearWing, UnsteadyModel};
use foilhull_model::ship::{
    FoilPitch, ForcedPitch, PitchActuator, PitchReference, Ship, ShipDefinition, ShipFoil,
    SpringPitch, TimeDomainOptions,
};
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, WaveField};
use num_complex::Complex64;
use std::f64::consts::PI;

/// Linear-theory foil: quasi-steady circulation, 3D factor, no stall, drag or free surface.
fn quasi_steady_linear() -> FoilOptions {
    FoilOptions {
        circulation: Circulation::QuasiSteady,
        stall: false,
        viscous_drag: false,
        free_surface: false,
        ..FoilOptions::default()
    }
}

/// The seed's vertical wing-keel planform (FMU foil[2] defaults: sweep 1.6 deg, pivot c/3).
fn seed_vertical_planform() -> Planform {
    let w = LinearWing::seed_vertical();
    Planform {
        arrangement: Arrangement::Vertical,
        span_m: w.span_m,
        chord_root_m: w.chord_root_m,
        chord_tip_m: w.chord_tip_m,
        sweep_rad: 1.6f64.to_radians(),
        pivot_fraction: w.pivot_chord_fraction,
        ..Planform::seed_horizontal()
    }
}

/// A seed wing (horizontal or vertical) on the time-domain ship with the active rule, without
/// the rotation terms the linear theory neglects.
fn linear_ship_foil(wing: &LinearWing, planform: Planform, options: FoilOptions) -> ShipFoil {
    ShipFoil {
        foil: Foil::naca0012(planform, options).unwrap(),
        pivot_m: [wing.x_m, wing.y_m, wing.z_m],
        pitch: FoilPitch::Active {
            w: wing.pitch_control_w,
            wave_corrected: true,
            reference: PitchReference::Hull,
        },
        rotation_terms: false,
    }
}

fn regular_waves(def: &ShipDefinition, amplitude: f64, omega: f64, heading: f64) -> WaveField {
    let sea = SeaState::Regular {
        amplitude_m: amplitude,
        period_s: 2.0 * PI / omega,
        heading_rad: heading,
    };
    WaveField::new(&sea, &Water::default(), def.speed_m_s, 20.0).unwrap()
}

/// Steady complex amplitudes of the four dofs per unit wave amplitude.
fn steady_amplitudes(
    foils: Vec<ShipFoil>,
    omega: f64,
    heading: f64,
    amplitude: f64,
) -> [Complex64; 4] {
    let (def, model) = seed_ship();
    let waves = regular_waves(def, amplitude, omega, heading);
    let we = waves.components()[0].omega_encounter_rad_s;
    let opts = TimeDomainOptions {
        solver_step_s: 0.02,
        ..TimeDomainOptions::default()
    };
    let mut s = Ship::with_foils(def, model, waves, opts, foils).unwrap();
    let period = 2.0 * PI / we.abs();
    let settle = (240.0 / period).ceil() * period;
    let window = (40.0 / period).ceil() * period;
    let dt = period / 64.0;
    let mut samples = vec![Vec::new(); 4];
    while s.time_s() < settle + window - 1e-9 {
        s.advance(dt).unwrap();
        if s.time_s() > settle + 1e-9 {
            for (k, x) in s.displacement().iter().enumerate() {
                samples[k].push((s.time_s(), *x));
            }
        }
    }
    [0, 1, 2, 3].map(|k| harmonic(&samples[k], we) / amplitude)
}

/// Error of `td` against `fd`, relative to |fd|, or to the dof's natural scale (A for
/// translations, kA for rotations) when |fd| is below 5% of it (as in ship_time_vs_frequency).
fn judged_error(td: Complex64, fd: Complex64, dof: usize, wavenumber: f64) -> f64 {
    let scale = if dof == 0 || dof == 1 {
        1.0
    } else {
        wavenumber
    };
    if fd.norm() >= 0.05 * scale {
        (td - fd).norm() / fd.norm()
    } else {
        (td - fd).norm() / scale
    }
}

const DOF_NAMES: [&str; 4] = ["sway", "heave", "roll", "pitch"];

/// Linear limit with C(k) = S(k) = 1 (issue 4): heave and pitch with the horizontal wing in
/// head seas; sway and roll with the vertical wing-keel (and the horizontal wing) at 150 and
/// 90 deg. Small waves (5 cm), no stall, the frequency domain with the same quasi-steady
/// wing terms and local chords in the added mass.
#[test]
fn quasi_steady_linear_limit_matches_the_frequency_domain_with_the_wings() {
    let (def, _) = seed_ship();
    let length = def.hull.length_m;
    let ratios: &[f64] = if cfg!(debug_assertions) {
        &[1.4]
    } else {
        &[0.8, 1.2, 2.0, 4.0]
    };
    let horizontal = LinearWing::seed_horizontal();
    let vertical = LinearWing::seed_vertical();
    let h_planform = Planform::seed_horizontal();
    let v_planform = seed_vertical_planform();
    let fd_options = LinearFoilOptions {
        unsteady: UnsteadyModel::QuasiSteadyLocalChord,
        strips: h_planform.strips,
        ..LinearFoilOptions::default()
    };
    let cases: [(f64, bool, &[usize]); 3] = [
        (180.0, false, &[1, 3]),
        (150.0, true, &[0, 2]),
        (90.0, true, &[0, 2]),
    ];
    let mut worst = 0.0f64;
    println!("heading lambda/L dof    |TD|/A       |FD|/A      error (judged)");
    for (heading_deg, with_keel, judged) in cases {
        let heading = heading_deg.to_radians();
        for &r in ratios {
            let omega = omega_for(r, length);
            let mut foils = vec![linear_ship_foil(
                &horizontal,
                h_planform,
                quasi_steady_linear(),
            )];
            let mut wings = vec![horizontal];
            if with_keel {
                foils.push(linear_ship_foil(
                    &vertical,
                    v_planform,
                    quasi_steady_linear(),
                ));
                wings.push(vertical);
            }
            let td = steady_amplitudes(foils, omega, heading, 0.05);
            let fd = rao_with_wings(def, &wings, &fd_options, omega, heading)
                .unwrap()
                .rao
                .motion;
            let wavenumber = 2.0 * PI / (r * length);
            for d in 0..4 {
                let e = judged_error(td[d], fd[d], d, wavenumber);
                let mark = if judged.contains(&d) { "*" } else { " " };
                println!(
                    "{heading_deg:5.0}  {r:6.2}   {:5}  {:.4e}  {:.4e}  {e:.4}{mark}",
                    DOF_NAMES[d],
                    td[d].norm(),
                    fd[d].norm()
                );
                if judged.contains(&d) {
                    worst = worst.max(e);
                }
            }
        }
    }
    println!("worst judged error (* rows): {worst:.4}");
    assert!(worst < 0.02, "worst {worst}");
}

/// Calm water at speed `u` for the foil tests that need no waves.
fn calm(def: &ShipDefinition) -> WaveField {
    WaveField::new(&SeaState::Calm, &Water::default(), def.speed_m_s, 0.0).unwrap()
}

/// A rectangular, unswept horizontal wing pivoted at mid-chord (Theodorsen a = 0): its added
/// pitch inertia is pi rho b^4 / 8 per unit span, and it has no heave-pitch added-mass coupling.
fn rectangular_midchord() -> Planform {
    Planform {
        chord_root_m: 1.0,
        chord_tip_m: 1.0,
        sweep_rad: 0.0,
        pivot_fraction: 0.5,
        ..Planform::seed_horizontal()
    }
}

/// Damped angular frequency of the relative pitch of foil 0 from its first `periods` + 1 upward
/// zero crossings.
fn pitch_oscillation_frequency(ship: &mut Ship, dt: f64, periods: usize) -> f64 {
    let neutral = 0.0;
    let mut crossings = Vec::new();
    let mut previous = ship.foil_outputs().unwrap()[0].pitch_relative_rad - neutral;
    let mut t_prev = ship.time_s();
    while crossings.len() <= periods {
        ship.advance(dt).unwrap();
        let v = ship.foil_outputs().unwrap()[0].pitch_relative_rad - neutral;
        let t = ship.time_s();
        if previous < 0.0 && v >= 0.0 {
            crossings.push(t_prev + (t - t_prev) * previous / (previous - v));
        }
        previous = v;
        t_prev = t;
    }
    2.0 * PI * periods as f64 / (crossings[periods] - crossings[0])
}

fn spring_foil(planform: Planform, options: FoilOptions, spring: SpringPitch) -> ShipFoil {
    ShipFoil::new(
        Foil::naca0012(planform, options).unwrap(),
        [15.0, 0.0, -3.6],
        FoilPitch::Spring(spring),
    )
}

/// Spring foil released from 0.02 rad in still water at zero speed: its pitch oscillates at
/// sqrt(k / (I_p + I_a)), I_a = pi rho b^4 / 8 span (notes section 3; a rectangular wing
/// pivoted at mid-chord, so that no added-mass coupling with heave enters). At 10.6 kn,
/// quasi-steady, the lift at c/4 ahead of the pivot adds the negative stiffness
/// -pi rho U^2 b^2 chi AR/(AR+2) span and the damping pi rho b^3 U (1 - chi AR/(AR+2)) span / 2:
/// that single-dof value is printed beside the coupled result (the ship's heave and pitch
/// response to the foil's force then shifts the frequency; not asserted).
#[test]
fn spring_foil_pitch_frequency_in_still_water_matches_the_analytic_value() {
    let rho = Water::default().density_kg_m3;
    let planform = rectangular_midchord();
    let b = 0.5 * planform.chord_root_m;
    let span = planform.span_m;
    let i_a = PI * rho * b.powi(4) / 8.0 * span;
    let inertia = 100.0;
    let options = quasi_steady_linear();
    let ar = span / planform.chord_root_m;
    let k3d = ar / (ar + 2.0);
    let mut at_rest = f64::NAN;
    for (speed, stiffness) in [(0.0, 5.0e4), (SEED_SPEED_M_S, 3.0e5)] {
        let (def, model) = if speed == 0.0 {
            let def = default_ship(0.0);
            let model = fitted(&def);
            (def, model)
        } else {
            seed_ship().clone()
        };
        let spring = SpringPitch {
            stiffness_nm_per_rad: stiffness,
            damping_nm_s_per_rad: 0.0,
            inertia_kg_m2: inertia,
            neutral_rad: 0.0,
        };
        let opts = TimeDomainOptions {
            solver_step_s: 0.001,
            ..TimeDomainOptions::default()
        };
        let foil = spring_foil(planform, options, spring);
        let mut s = Ship::with_foils(&def, &model, calm(&def), opts, vec![foil]).unwrap();
        let mut state = s.state().to_vec();
        let n = state.len();
        // No lag states when quasi-steady: [.., theta_rel, its rate, 5 running integrals].
        state[n - 7] = 0.02;
        s.set_state(0.0, &state).unwrap();
        let total = inertia + i_a;
        let k_h = PI * rho * speed * speed * b * b * k3d * span;
        let c_h = PI * rho * b.powi(3) * speed * (1.0 - k3d) * span / 2.0;
        let omega_n = ((stiffness - k_h) / total).sqrt();
        let zeta = c_h / (2.0 * total * omega_n);
        let analytic = omega_n * (1.0 - zeta * zeta).sqrt();
        let measured =
            pitch_oscillation_frequency(&mut s, 0.005, if speed == 0.0 { 10 } else { 3 });
        let e = (measured - analytic) / analytic;
        println!(
            "U {speed:5.2} m/s  k {stiffness:.0} N m/rad  I_a {i_a:.2} kg m^2  hydrodynamic stiffness {k_h:.0} N m/rad  \
             zeta {zeta:.4}  omega single-dof analytic {analytic:.4} rad/s  on the ship {measured:.4}  ({e:+.2e})"
        );
        if speed == 0.0 {
            at_rest = e.abs();
        }
    }
    assert!(at_rest < 1e-4, "{at_rest}");
}

/// The command mode's actuator: a 0.2 rad step from rest follows the rate limit r until the
/// first-order law takes over at |error| = r tau, then theta = cmd - r tau e^{-(t - t1)/tau}.
#[test]
fn command_pitch_follows_the_rate_limited_first_order_actuator() {
    let (def, model) = seed_ship();
    let actuator = PitchActuator {
        time_constant_s: 0.2,
        rate_limit_rad_s: 0.5,
    };
    let foil = seed_wing(FoilPitch::Command(actuator));
    let opts = TimeDomainOptions {
        solver_step_s: 0.001,
        ..TimeDomainOptions::default()
    };
    let mut s = Ship::with_foils(def, model, calm(def), opts, vec![foil]).unwrap();
    let command = 0.2;
    s.set_pitch_command(0, command).unwrap();
    let (r, tau) = (actuator.rate_limit_rad_s, actuator.time_constant_s);
    let t1 = (command - r * tau) / r;
    let analytic = |t: f64| {
        if t <= t1 {
            r * t
        } else {
            command - r * tau * (-(t - t1) / tau).exp()
        }
    };
    let mut worst = 0.0f64;
    while s.time_s() < 2.0 - 1e-9 {
        s.advance(0.01).unwrap();
        let out = s.foil_outputs().unwrap()[0];
        worst = worst.max((out.pitch_relative_rad - analytic(s.time_s())).abs());
        assert!(out.pitch_relative_rate_rad_s <= r + 1e-12);
    }
    println!("largest pitch error vs the analytic actuator response over 2 s: {worst:.2e} rad");
    assert!(worst < 1e-5, "{worst}");
    // A command beyond the limit and a non-finite one are refused, naming the variable.
    for bad in [0.6, f64::NAN] {
        let e = s
            .set_pitch_command(0, bad)
            .expect_err("must fail")
            .to_string();
        assert!(e.contains("foil[1].pitchCommand"), "{e}");
    }
    assert!(s.set_pitch_command(1, 0.0).is_err());
}

/// The command mode's pitch acceleration, which carries the foil's added-mass loads, against
/// a second method: the forced mode's analytic theta = A sin(w t). Sampled every `dt_s` and
/// held, the command c = theta + tau d(theta)/dt makes the first-order actuator follow that
/// pitch, so that the commanded foil's pivot moment and thrust converge on the forced
/// foil's as the sample shrinks, if the held command's jumps are counted in the acceleration
/// (the mean of -rate/tau alone is no acceleration at all). Calm water at 10.6 kn, ship free.
#[test]
fn commanded_pitch_converges_on_the_forced_pitch_with_its_acceleration() {
    let (def, model) = seed_ship();
    let (amplitude, omega, tau) = (0.15, 2.0, 0.05);
    let forced = FoilPitch::Forced(ForcedPitch {
        neutral_rad: 0.0,
        amplitude_rad: amplitude,
        phase_rad: -0.5 * PI,
        omega_rad_s: omega,
    });
    let commanded = FoilPitch::Command(PitchActuator {
        time_constant_s: tau,
        rate_limit_rad_s: 10.0,
    });
    let (settle, end) = (3.0 * 2.0 * PI / omega, 8.0 * 2.0 * PI / omega);
    // (rms of the pivot moment, its rms difference from the forced foil's, mean thrust).
    let run = |dt_s: f64| {
        let opts = TimeDomainOptions {
            solver_step_s: 0.001,
            ..TimeDomainOptions::default()
        };
        let ship = |pitch| Ship::with_foils(def, model, calm(def), opts, vec![seed_wing(pitch)]);
        let (mut f, mut c) = (ship(forced).unwrap(), ship(commanded).unwrap());
        let (mut m2, mut d2, mut thrust, mut n) = (0.0, 0.0, [0.0; 2], 0.0);
        while f.time_s() < end - 1e-9 {
            let t = f.time_s();
            let command = amplitude * ((omega * t).sin() + tau * omega * (omega * t).cos());
            c.set_pitch_command(0, command).unwrap();
            f.advance(dt_s).unwrap();
            c.advance(dt_s).unwrap();
            if f.time_s() > settle {
                let (a, b) = (f.foil_outputs().unwrap()[0], c.foil_outputs().unwrap()[0]);
                m2 += a.pivot_moment_nm.powi(2);
                d2 += (b.pivot_moment_nm - a.pivot_moment_nm).powi(2);
                thrust[0] += a.thrust_n;
                thrust[1] += b.thrust_n;
                n += 1.0;
            }
        }
        ((m2 / n).sqrt(), (d2 / n).sqrt(), thrust.map(|t| t / n))
    };
    let mut errors = Vec::new();
    for dt_s in [0.004, 0.001] {
        let (moment, difference, [t_forced, t_commanded]) = run(dt_s);
        let (moment_error, thrust_error) = (difference / moment, t_commanded / t_forced - 1.0);
        println!(
            "held every {dt_s} s: pivot moment rms {moment:.1} N m, commanded - forced rms \
             {:.2} %; mean thrust {t_forced:.1} N forced, {t_commanded:.1} N commanded \
             ({:+.3} %)",
            100.0 * moment_error,
            100.0 * thrust_error
        );
        errors.push((moment_error, thrust_error.abs()));
    }
    // First order in the sample: a quarter of the error at a quarter of the sample.
    let (coarse, fine) = (errors[0], errors[1]);
    assert!(fine.0 < 0.02 && fine.1 < 0.005, "{fine:?}");
    assert!(fine.0 < 0.4 * coarse.0, "{coarse:?} -> {fine:?}");
}

/// Long-crested Bretschneider sea, 200 components (the default scenario: SC 5, Hs 5 m, Tp 11 s).
fn bretschneider(def: &ShipDefinition, hs_m: f64, tp_s: f64, heading_deg: f64) -> WaveField {
    let sea = SeaState::LongCrested {
        spectrum: foilhull_model::waves::Spectrum::Bretschneider { hs_m, tp_s },
        heading_rad: heading_deg.to_radians(),
        components: 200,
        seed: 7,
    };
    WaveField::new(&sea, &Water::default(), def.speed_m_s, 20.0).unwrap()
}

/// Mean foil outputs over `window_s` after `settle_s`.
fn long_run_means(
    foils: Vec<ShipFoil>,
    waves: WaveField,
    settle_s: f64,
    window_s: f64,
) -> Vec<foilhull_model::ship::ShipFoilOutput> {
    long_run_means_with_step(foils, waves, settle_s, window_s, 0.01)
}

fn long_run_means_with_step(
    foils: Vec<ShipFoil>,
    waves: WaveField,
    settle_s: f64,
    window_s: f64,
    solver_step_s: f64,
) -> Vec<foilhull_model::ship::ShipFoilOutput> {
    let (def, model) = seed_ship();
    let opts = TimeDomainOptions {
        solver_step_s,
        ..TimeDomainOptions::default()
    };
    let mut s = Ship::with_foils(def, model, waves, opts, foils).unwrap();
    s.advance(settle_s).unwrap();
    s.reset_foil_averages();
    let steps = (window_s / 1.0).round() as usize;
    for _ in 0..steps {
        s.advance(1.0).unwrap();
    }
    s.foil_outputs().unwrap()
}

/// Power balance of each foil over a long irregular run (issue 4): the power it takes from the
/// pitch mechanism, from the ship's motion and from the wave's orbital flow equals the thrust
/// power T U plus the power dissipated by drag and shed into the wake, each side integrated
/// from its own forces and velocities. Nonlinear foils: stall, free surface, drag, Wagner lag,
/// in the default scenario's sea (SC 5). What is left is the neglected angular acceleration
/// of the active rule (it needs the ship's jerk) and the emergence of strips near the surface.
#[test]
fn foil_power_balance_over_a_long_irregular_run() {
    let (def, _) = seed_ship();
    let u = def.speed_m_s;
    let (settle, window) = if cfg!(debug_assertions) {
        (20.0, 40.0)
    } else {
        (100.0, 600.0)
    };
    let horizontal = LinearWing::seed_horizontal();
    let wing = |pitch| {
        ShipFoil::new(
            Foil::naca0012(Planform::seed_horizontal(), FoilOptions::default()).unwrap(),
            [horizontal.x_m, horizontal.y_m, horizontal.z_m],
            pitch,
        )
    };
    let keel = LinearWing::seed_vertical();
    let active = FoilPitch::Active {
        w: 0.5,
        wave_corrected: true,
        reference: PitchReference::Hull,
    };
    let spring = FoilPitch::Spring(SpringPitch {
        stiffness_nm_per_rad: 5.0e4,
        damping_nm_s_per_rad: 2.0e3,
        inertia_kg_m2: 100.0,
        neutral_rad: 0.0,
    });
    let cases: Vec<(&str, Vec<ShipFoil>, f64)> = vec![
        (
            "horizontal wing, active w = 0.5, 180 deg",
            vec![wing(active)],
            180.0,
        ),
        (
            "horizontal wing, fixed, 180 deg",
            vec![wing(FoilPitch::Fixed { angle_rad: 0.0 })],
            180.0,
        ),
        (
            "horizontal wing, spring + damper, 180 deg",
            vec![wing(spring)],
            180.0,
        ),
        (
            "vertical wing-keel, active w = 0.5, 150 deg",
            vec![ShipFoil::new(
                Foil::naca0012(seed_vertical_planform(), FoilOptions::default()).unwrap(),
                [keel.x_m, keel.y_m, keel.z_m],
                active,
            )],
            150.0,
        ),
        (
            "vertical wing-keel, active, quasi-steady, 150 deg",
            vec![ShipFoil::new(
                Foil::naca0012(
                    seed_vertical_planform(),
                    FoilOptions {
                        circulation: Circulation::QuasiSteady,
                        ..FoilOptions::default()
                    },
                )
                .unwrap(),
                [keel.x_m, keel.y_m, keel.z_m],
                active,
            )],
            150.0,
        ),
    ];
    let mut worst = 0.0f64;
    println!("case                                         actuation    ship      wave   | thrust power  dissipated | balance error");
    for (name, foils, heading) in cases {
        let out = long_run_means(
            foils,
            bretschneider(def, 5.0, 11.0, heading),
            settle,
            window,
        )[0];
        let input = out.mean_actuation_power_w + out.mean_ship_power_w + out.mean_wave_power_w;
        let thrust_power = out.mean_thrust_n * u;
        let output = thrust_power + out.mean_dissipated_power_w;
        let e = (input - output).abs() / input.abs().max(output.abs());
        println!(
            "{name:44} {:9.1} {:9.1} {:9.1} | {thrust_power:9.1} {:11.1} | {e:.4} (W)",
            out.mean_actuation_power_w,
            out.mean_ship_power_w,
            out.mean_wave_power_w,
            out.mean_dissipated_power_w
        );
        worst = worst.max(e);
    }
    println!("worst balance error {worst:.4}");
    assert!(worst < 0.02, "{worst}");
}

/// Spring foil (the seed's wing, pivot c/4 of the root) in regular head waves at 10.6 kn: it
/// produces thrust where it pitches freely (k <= 1e5 N m/rad: the semi-passive regime), and as
/// the spring stiffens it tends to the fixed foil (second method: `FoilPitch::Fixed`), whose
/// mean thrust in this wave is about zero (the lift's forward tilt against the drag, with the
/// free surface's loss of lift near the crest). The trend with the stiffness is printed.
#[test]
fn spring_foil_thrust_in_regular_waves_and_its_trend_with_stiffness() {
    let (def, _) = seed_ship();
    let omega = omega_for(1.2, def.hull.length_m);
    let waves = || regular_waves(def, 1.0, omega, PI);
    let wing = LinearWing::seed_horizontal();
    let foil = |pitch| {
        ShipFoil::new(
            Foil::naca0012(Planform::seed_horizontal(), FoilOptions::default()).unwrap(),
            [wing.x_m, wing.y_m, wing.z_m],
            pitch,
        )
    };
    let (settle, window) = if cfg!(debug_assertions) {
        (30.0, 30.0)
    } else {
        (60.0, 120.0)
    };
    let fixed = long_run_means(
        vec![foil(FoilPitch::Fixed { angle_rad: 0.0 })],
        waves(),
        settle,
        window,
    )[0];
    println!("fixed foil: mean thrust {:.0} N", fixed.mean_thrust_n);
    println!("k (N m/rad)   mean thrust (N)   |theta_rel| at the end (deg)   harvested (W)");
    let stiffnesses: &[f64] = if cfg!(debug_assertions) {
        &[2.0e4, 1.0e7]
    } else {
        &[5.0e3, 1.0e4, 2.0e4, 5.0e4, 1.0e5, 1.0e6, 1.0e7, 1.0e8]
    };
    let mut stiffest = f64::NAN;
    let mut largest = 0.0f64;
    for &k in stiffnesses {
        let spring = FoilPitch::Spring(SpringPitch {
            stiffness_nm_per_rad: k,
            damping_nm_s_per_rad: 1.0e3,
            inertia_kg_m2: 100.0,
            neutral_rad: 0.0,
        });
        // RK4 needs omega h well inside its stability limit: h <= 1/omega of the spring.
        let omega = (k / (100.0 + 143.0)).sqrt();
        let h = (1.0 / omega).min(0.01);
        let out = long_run_means_with_step(vec![foil(spring)], waves(), settle, window, h)[0];
        println!(
            "{k:11.0}   {:15.0}   {:29.2}   {:13.1}",
            out.mean_thrust_n,
            out.pitch_relative_rad.abs().to_degrees(),
            -out.mean_actuation_power_w
        );
        if k <= 1.0e5 {
            assert!(out.mean_thrust_n > 0.0, "k = {k}: {}", out.mean_thrust_n);
        }
        stiffest = out.mean_thrust_n;
        largest = largest.max(out.mean_thrust_n.abs());
    }
    // Measured against the thrust this wing makes here (the fixed foil's own mean thrust is
    // near zero, so it cannot be the scale).
    let e = (stiffest - fixed.mean_thrust_n).abs() / largest;
    println!(
        "stiffest spring vs fixed foil: {:.1} N, {e:.2e} of the largest mean thrust",
        stiffest - fixed.mean_thrust_n
    );
    assert!(e < 0.01, "{e}");
}

#[test]
fn bad_spring_and_command_foils_are_rejected_with_their_names() {
    let (def, model) = seed_ship();
    let err_at = |pitch, solver_step_s| {
        let foil = seed_wing(pitch);
        let options = TimeDomainOptions {
            solver_step_s,
            ..TimeDomainOptions::default()
        };
        Ship::with_foils(def, model, calm(def), options, vec![foil])
            .expect_err("must fail")
            .to_string()
    };
    // An explicit 0.01 s step, which a stiff spring cannot use.
    let err = |pitch| err_at(pitch, 0.01);
    let spring = SpringPitch {
        stiffness_nm_per_rad: 5.0e4,
        damping_nm_s_per_rad: 0.0,
        inertia_kg_m2: 100.0,
        neutral_rad: 0.0,
    };
    for (bad, name) in [
        (
            SpringPitch {
                stiffness_nm_per_rad: 0.0,
                ..spring
            },
            "springStiffness",
        ),
        (
            SpringPitch {
                stiffness_nm_per_rad: f64::NAN,
                ..spring
            },
            "springStiffness",
        ),
        // Too stiff for the 0.01 s solver step (omega h > 2).
        (
            SpringPitch {
                stiffness_nm_per_rad: 1.0e8,
                ..spring
            },
            "springStiffness",
        ),
        (
            SpringPitch {
                damping_nm_s_per_rad: -1.0,
                ..spring
            },
            "pitchDamping",
        ),
        (
            SpringPitch {
                inertia_kg_m2: f64::INFINITY,
                ..spring
            },
            "pitchInertia",
        ),
        (
            SpringPitch {
                neutral_rad: 0.7,
                ..spring
            },
            "neutralPitch",
        ),
    ] {
        let e = err(FoilPitch::Spring(bad));
        assert!(e.contains(&format!("foil[1].{name}")), "{e}");
    }
    // The automatic step follows a stiff spring down to the smallest step, 1e-4 s: a pitch
    // frequency above 2e4 rad/s (here 1e5) is refused there too.
    let too_stiff = SpringPitch {
        stiffness_nm_per_rad: 1.0e12,
        ..spring
    };
    let e = err_at(FoilPitch::Spring(too_stiff), 0.0);
    assert!(
        e.contains("foil[1].springStiffness") && e.contains("solver.step"),
        "{e}"
    );
    let actuator = PitchActuator {
        time_constant_s: 0.2,
        rate_limit_rad_s: 0.5,
    };
    for (bad, name) in [
        (
            PitchActuator {
                time_constant_s: 0.0,
                ..actuator
            },
            "actuatorTimeConstant",
        ),
        (
            PitchActuator {
                rate_limit_rad_s: -1.0,
                ..actuator
            },
            "pitchRateLimit",
        ),
        (
            PitchActuator {
                rate_limit_rad_s: f64::NAN,
                ..actuator
            },
            "pitchRateLimit",
        ),
    ] {
        let e = err(FoilPitch::Command(bad));
        assert!(e.contains(&format!("foil[1].{name}")), "{e}");
    }
}

#[test]
fn inflow_angle_output_is_the_active_rules_angle_over_w_and_follows_the_reference_velocity() {
    // The active rule (Hull reference, wave corrected) sets theta_rel = w phi: the inflow-angle
    // output must be that phi, so theta_rel / w. A fixed foil in the same sea reports the same
    // kind of angle from the same point, and its normal velocity is the pivot's heave velocity
    // hd = zd - (x - xG) thetad (no roll in head seas).
    let (def, model) = seed_ship();
    let w = 0.5;
    let active = FoilPitch::Active {
        w,
        wave_corrected: true,
        reference: PitchReference::Hull,
    };
    let sea = bretschneider(def, 5.0, 11.0, 180.0);
    let opts = TimeDomainOptions::default();
    let mut s = Ship::with_foils(def, model, sea.clone(), opts, vec![seed_wing(active)]).unwrap();
    let mut fixed = Ship::with_foils(
        def,
        model,
        sea,
        opts,
        vec![seed_wing(FoilPitch::Fixed { angle_rad: 0.0 })],
    )
    .unwrap();
    let x_rel_g = 15.0 - def.hull.mass.xg_m;
    let (mut largest_phi, mut worst_rule, mut worst_velocity) = (0.0f64, 0.0f64, 0.0f64);
    while s.time_s() < 120.0 - 1e-9 {
        s.advance(0.5).unwrap();
        fixed.advance(0.5).unwrap();
        let out = s.foil_outputs().unwrap()[0];
        largest_phi = largest_phi.max(out.inflow_angle_rad.abs());
        worst_rule = worst_rule.max((w * out.inflow_angle_rad - out.pitch_relative_rad).abs());
        let f = fixed.foil_outputs().unwrap()[0];
        let xd = &fixed.state()[4..8];
        let hd = xd[1] - x_rel_g * xd[3];
        worst_velocity = worst_velocity.max((f.reference_normal_velocity_m_s - hd).abs());
    }
    println!(
        "largest |phi| {largest_phi:.3} rad; |w phi - theta_rel| <= {worst_rule:.1e} rad; \
         |hd output - zd + (x - xG) thetad| <= {worst_velocity:.1e} m/s"
    );
    assert!(
        largest_phi > 0.05,
        "the sea must move the foil: {largest_phi}"
    );
    assert!(worst_rule < 1e-12, "{worst_rule}");
    assert!(worst_velocity < 1e-12, "{worst_velocity}");
}
