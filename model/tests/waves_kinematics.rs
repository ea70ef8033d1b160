//! Kinematics of `waves`: regular Airy waves against the closed form, linear free-surface and
//! continuity relations by finite differences, ramp, probes and phasors, and bad inputs.

use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, Spectrum, WaveField, WaveKinematics};
use num_complex::Complex64;
use std::f64::consts::PI;

const G: f64 = 9.81;
const SPEED: f64 = 5.45;

fn water(depth: f64) -> Water {
    Water::new(1025.0, depth).unwrap()
}

/// k from w^2 = g k tanh(k h) by plain bisection (independent of the library's Newton).
fn bisect_wavenumber(omega: f64, h: f64) -> f64 {
    let (mut lo, mut hi) = (1e-9, 10.0 * omega * omega / G + 10.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if G * mid * (mid * h).tanh() > omega * omega {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    0.5 * (lo + hi)
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

#[test]
fn regular_wave_matches_airy_theory_in_finite_depth() {
    let (a, period, beta, h) = (1.5, 7.0, 150f64.to_radians(), 25.0);
    let sea = SeaState::Regular {
        amplitude_m: a,
        period_s: period,
        heading_rad: beta,
    };
    let f = WaveField::new(&sea, &water(h), SPEED, 0.0).unwrap();
    let w = 2.0 * PI / period;
    let k = bisect_wavenumber(w, h);
    let c = f.components()[0];
    assert!(
        close(c.wavenumber_rad_m, k, 1e-12),
        "k {} vs {k}",
        c.wavenumber_rad_m
    );
    // The dispersion relation itself.
    assert!(close(G * k * (k * h).tanh(), w * w, 1e-12));
    let we = w - k * SPEED * beta.cos();
    assert!(close(c.omega_encounter_rad_s, we, 1e-14));
    for &(x, y, z, t) in &[
        (0.0, 0.0, 0.0, 0.0),
        (12.0, -3.0, -2.0, 4.3),
        (-20.0, 3.0, -10.0, 17.0),
        (15.0, 0.0, -24.0, 100.0),
    ] {
        // Earth-fixed position of the ship-frame point, and the phase there.
        let xe = x + SPEED * t;
        let psi = w * t - k * (xe * beta.cos() + y * beta.sin());
        let ch = (k * (z + h)).cosh() / (k * h).sinh();
        let sh = (k * (z + h)).sinh() / (k * h).sinh();
        let uh = a * w * ch * psi.cos();
        let ah = -a * w * w * ch * psi.sin();
        let expected = WaveKinematics {
            elevation_m: a * psi.cos(),
            velocity_m_s: [uh * beta.cos(), uh * beta.sin(), -a * w * sh * psi.sin()],
            acceleration_m_s2: [
                ah * beta.cos(),
                ah * beta.sin(),
                -a * w * w * sh * psi.cos(),
            ],
        };
        let got = f.kinematics(x, y, z, t);
        assert!(close(got.elevation_m, expected.elevation_m, 1e-11));
        assert!(close(f.elevation(x, y, t), expected.elevation_m, 1e-11));
        for i in 0..3 {
            assert!(
                close(got.velocity_m_s[i], expected.velocity_m_s[i], 1e-11),
                "u{i} at {x},{y},{z},{t}: {} vs {}",
                got.velocity_m_s[i],
                expected.velocity_m_s[i]
            );
            assert!(close(
                got.acceleration_m_s2[i],
                expected.acceleration_m_s2[i],
                1e-11
            ));
        }
    }
}

#[test]
fn regular_wave_matches_airy_theory_in_deep_water() {
    let (a, period, beta) = (2.0, 10.0, PI);
    let sea = SeaState::Regular {
        amplitude_m: a,
        period_s: period,
        heading_rad: beta,
    };
    let f = WaveField::new(&sea, &Water::default(), SPEED, 0.0).unwrap();
    let w = 2.0 * PI / period;
    let k = w * w / G;
    let (x, z, t) = (7.0, -3.6, 33.0);
    // Head seas: the ship meets the crests at w_e = w + k U.
    let psi = (w + k * SPEED) * t + k * x;
    let got = f.kinematics(x, 0.0, z, t);
    let decay = (k * z).exp();
    assert!(close(got.elevation_m, a * psi.cos(), 1e-12));
    assert!(close(
        got.velocity_m_s[0],
        -a * w * decay * psi.cos(),
        1e-12
    ));
    assert!(got.velocity_m_s[1].abs() < 1e-12);
    assert!(close(
        got.velocity_m_s[2],
        -a * w * decay * psi.sin(),
        1e-12
    ));
    assert!(close(
        got.acceleration_m_s2[0],
        a * w * w * decay * psi.sin(),
        1e-12
    ));
    assert!(close(
        got.acceleration_m_s2[2],
        -a * w * w * decay * psi.cos(),
        1e-12
    ));
    // Orbits are circles in deep water: |u| = a w e^{kz}.
    let speed = got.velocity_m_s[0].hypot(got.velocity_m_s[2]);
    assert!(close(speed, a * w * decay, 1e-12));
}

fn irregular(depth: f64, ramp: f64) -> WaveField {
    let sea = SeaState::ShortCrested {
        spectrum: Spectrum::Jonswap {
            hs_m: 4.0,
            tp_s: 9.0,
            gamma: None,
        },
        heading_rad: 160f64.to_radians(),
        spreading_s: 4.0,
        components: 100,
        seed: 17,
    };
    let w = if depth.is_finite() {
        water(depth)
    } else {
        Water::default()
    };
    WaveField::new(&sea, &w, SPEED, ramp).unwrap()
}

#[test]
fn finite_depth_formula_tends_to_deep_water() {
    // One wave with kh = 12.6 (Newton path, not the kh > 40 shortcut): finite-depth factors
    // differ from e^{kz} by O(e^{-2kh}) = 1e-11.
    let sea = SeaState::Regular {
        amplitude_m: 1.0,
        period_s: 8.0,
        heading_rad: 2.0,
    };
    let deep = WaveField::new(&sea, &Water::default(), SPEED, 0.0).unwrap();
    let finite = WaveField::new(&sea, &water(200.0), SPEED, 0.0).unwrap();
    let kh = finite.components()[0].wavenumber_rad_m * 200.0;
    assert!(kh > 12.0 && kh < 40.0);
    for &(x, y, z, t) in &[(0.0, 0.0, -1.0, 5.0), (20.0, 3.0, -8.0, 60.0)] {
        let (a, b) = (deep.kinematics(x, y, z, t), finite.kinematics(x, y, z, t));
        assert!((a.elevation_m - b.elevation_m).abs() < 1e-9);
        for i in 0..3 {
            assert!((a.velocity_m_s[i] - b.velocity_m_s[i]).abs() < 1e-9);
            assert!((a.acceleration_m_s2[i] - b.acceleration_m_s2[i]).abs() < 1e-9);
        }
    }
}

#[test]
fn very_deep_finite_depth_is_deep_water() {
    let deep = irregular(f64::INFINITY, 0.0);
    let finite = irregular(3000.0, 0.0);
    for &(x, y, z, t) in &[(0.0, 0.0, -1.0, 5.0), (20.0, 3.0, -8.0, 60.0)] {
        let (a, b) = (deep.kinematics(x, y, z, t), finite.kinematics(x, y, z, t));
        assert!((a.elevation_m - b.elevation_m).abs() < 1e-12);
        for i in 0..3 {
            assert!((a.velocity_m_s[i] - b.velocity_m_s[i]).abs() < 1e-12);
            assert!((a.acceleration_m_s2[i] - b.acceleration_m_s2[i]).abs() < 1e-12);
        }
    }
}

fn velocity(f: &WaveField, p: [f64; 3], t: f64) -> [f64; 3] {
    f.kinematics(p[0], p[1], p[2], t).velocity_m_s
}

#[test]
fn velocity_is_divergence_and_curl_free() {
    for depth in [f64::INFINITY, 20.0] {
        let f = irregular(depth, 0.0);
        let d = 1e-3;
        for &(p, t) in &[([5.0, 2.0, -3.0], 40.0), ([-12.0, -1.0, -9.0], 123.0)] {
            let mut grad = [[0.0; 3]; 3]; // grad[i][j] = d u_i / d x_j
            for j in 0..3 {
                let (mut pp, mut pm) = (p, p);
                pp[j] += d;
                pm[j] -= d;
                let (up, um) = (velocity(&f, pp, t), velocity(&f, pm, t));
                for i in 0..3 {
                    grad[i][j] = (up[i] - um[i]) / (2.0 * d);
                }
            }
            let scale = grad.iter().flatten().fold(0.0f64, |m, g| m.max(g.abs()));
            let div = grad[0][0] + grad[1][1] + grad[2][2];
            let curl = [
                grad[2][1] - grad[1][2],
                grad[0][2] - grad[2][0],
                grad[1][0] - grad[0][1],
            ];
            assert!(
                div.abs() < 1e-6 * scale,
                "h {depth}: div {div}, scale {scale}"
            );
            for c in curl {
                assert!(c.abs() < 1e-6 * scale, "h {depth}: curl {c}");
            }
        }
    }
}

#[test]
fn no_flow_through_the_sea_bed() {
    let f = irregular(15.0, 0.0);
    let k = f.kinematics(3.0, 1.0, -15.0, 50.0);
    assert!(k.velocity_m_s[2].abs() < 1e-14);
    assert!(k.velocity_m_s[0].abs() > 1e-3);
}

/// Earth-fixed point X at time t, in the ship frame.
fn ship_x(x_earth: f64, t: f64) -> f64 {
    x_earth - SPEED * t
}

#[test]
fn surface_velocity_and_acceleration_are_earth_frame_time_derivatives() {
    // Kinematic condition w(z = 0) = d eta/dt at a fixed earth point, and the acceleration is
    // the time derivative of the velocity there (during the ramp too: R' terms).
    for depth in [f64::INFINITY, 20.0] {
        let f = irregular(depth, 30.0);
        let (x_e, y, dt) = (40.0, 2.0, 1e-4);
        for t in [12.0, 29.0, 75.0] {
            let eta = |t: f64| f.elevation(ship_x(x_e, t), y, t);
            let detadt = (eta(t + dt) - eta(t - dt)) / (2.0 * dt);
            let k = f.kinematics(ship_x(x_e, t), y, 0.0, t);
            let ramp_term = f.ramp_rate(t) * eta(t) / f.ramp(t);
            // With the ramp, d(R eta)/dt = R w + R' eta.
            let w = k.velocity_m_s[2] + ramp_term;
            assert!(
                (detadt - w).abs() < 1e-6 * (1.0 + w.abs()),
                "h {depth} t {t}: deta/dt {detadt} vs w {w}"
            );
            for z in [0.0, -4.0] {
                let u = |t: f64| velocity(&f, [ship_x(x_e, t), y, z], t);
                let (up, um) = (u(t + dt), u(t - dt));
                let acc = f.kinematics(ship_x(x_e, t), y, z, t).acceleration_m_s2;
                for i in 0..3 {
                    let fd = (up[i] - um[i]) / (2.0 * dt);
                    assert!(
                        (fd - acc[i]).abs() < 1e-6 * (1.0 + acc[i].abs()),
                        "h {depth} t {t} z {z} a{i}: fd {fd} vs {}",
                        acc[i]
                    );
                }
            }
        }
    }
}

#[test]
fn linear_dynamic_condition_holds_at_the_surface() {
    // Time derivative of the kinematic condition: d(u_z)/dt at z = 0 equals d^2 eta/dt^2 at a
    // fixed earth point (second difference of the elevation alone).
    let f = irregular(f64::INFINITY, 0.0);
    let (x_e, dt) = (10.0, 1e-3);
    let t = 200.0;
    let eta = |t: f64| f.elevation(ship_x(x_e, t), 0.0, t);
    let d2eta = (eta(t + dt) - 2.0 * eta(t) + eta(t - dt)) / (dt * dt);
    let az = f.kinematics(ship_x(x_e, t), 0.0, 0.0, t).acceleration_m_s2[2];
    assert!(
        (d2eta - az).abs() < 1e-5 * (1.0 + az.abs()),
        "{d2eta} vs {az}"
    );
}

#[test]
fn kinematics_above_the_surface_are_those_at_z0() {
    let f = irregular(f64::INFINITY, 0.0);
    assert_eq!(
        f.kinematics(3.0, 1.0, 1.5, 9.0),
        f.kinematics(3.0, 1.0, 0.0, 9.0)
    );
    let f = irregular(12.0, 0.0);
    assert_eq!(
        f.kinematics(3.0, 1.0, -20.0, 9.0),
        f.kinematics(3.0, 1.0, -12.0, 9.0)
    );
}

#[test]
fn cosine_ramp_starts_the_sea_smoothly() {
    let t_ramp = 20.0;
    let f = irregular(f64::INFINITY, t_ramp);
    let steady = irregular(f64::INFINITY, 0.0);
    assert_eq!(f.ramp(-1.0), 0.0);
    assert_eq!(f.ramp(0.0), 0.0);
    assert!((f.ramp(10.0) - 0.5).abs() < 1e-15);
    assert!((f.ramp(5.0) - 0.5 * (1.0 - (PI / 4.0).cos())).abs() < 1e-15);
    assert_eq!(f.ramp(20.0), 1.0);
    assert_eq!(f.ramp(1e4), 1.0);
    assert_eq!(steady.ramp(0.0), 1.0);
    // Monotone and C1: rate matches a finite difference and vanishes at both ends.
    let mut last = 0.0;
    for i in 1..200 {
        let t = i as f64 * 0.1;
        let r = f.ramp(t);
        assert!(r >= last);
        last = r;
        let fd = (f.ramp(t + 1e-5) - f.ramp(t - 1e-5)) / 2e-5;
        assert!((fd - f.ramp_rate(t)).abs() < 1e-8);
    }
    assert!(f.ramp_rate(1e-9) < 1e-9 && f.ramp_rate(t_ramp - 1e-9) < 1e-9);
    assert_eq!(f.elevation(0.0, 0.0, 0.0), 0.0);
    let t = 7.0;
    let scaled = f.ramp(t) * steady.elevation(2.0, 1.0, t);
    assert!((f.elevation(2.0, 1.0, t) - scaled).abs() < 1e-12);
    assert_eq!(
        f.elevation(2.0, 1.0, 25.0),
        steady.elevation(2.0, 1.0, 25.0)
    );
}

#[test]
fn probes_and_phasors_agree_with_direct_evaluation() {
    let f = irregular(30.0, 15.0);
    let probes = [
        f.probe(15.0, 0.0, -3.6),
        f.probe(0.0, -3.0, -5.8),
        f.probe(-4.0, 2.0, 0.5),
    ];
    let mut wt = f.wave_time(0.0);
    let mut phasors = vec![Complex64::new(0.0, 0.0); f.components().len()];
    for t in [0.0, 3.0, 14.9, 15.0, 600.0, 10_800.0] {
        f.update_wave_time(t, &mut wt);
        for p in &probes {
            let [x, y, z] = p.position();
            let (a, b) = (f.kinematics(x, y, z, t), f.probe_kinematics(p, &wt));
            let tol = 1e-9;
            assert!((a.elevation_m - b.elevation_m).abs() < tol);
            for i in 0..3 {
                assert!((a.velocity_m_s[i] - b.velocity_m_s[i]).abs() < tol);
                assert!((a.acceleration_m_s2[i] - b.acceleration_m_s2[i]).abs() < tol);
            }
        }
        // eta(0, 0, t) = sum_j Re(R a_j e^{i(w_e,j t + phi_j)}).
        f.elevation_phasors(t, &mut phasors);
        let from_phasors: f64 = phasors.iter().map(|p| p.re).sum();
        assert!((from_phasors - f.elevation(0.0, 0.0, t)).abs() < 1e-9);
        let from_time: f64 = wt.phasors().iter().map(|p| wt.ramp() * p.re).sum();
        assert!((from_time - f.elevation(0.0, 0.0, t)).abs() < 1e-9);
        for (p, c) in phasors.iter().zip(f.components()) {
            let expected = Complex64::from_polar(
                f.ramp(t) * c.amplitude_m,
                c.omega_encounter_rad_s * t + c.phase_rad,
            );
            assert!((p - expected).norm() < 1e-9);
        }
    }
}

#[test]
fn calm_sea_is_calm() {
    let f = WaveField::new(&SeaState::Calm, &Water::default(), SPEED, 0.0).unwrap();
    assert!(f.components().is_empty());
    assert_eq!(f.kinematics(1.0, 2.0, -3.0, 4.0), WaveKinematics::default());
    assert_eq!(f.elevation(1.0, 2.0, 4.0), 0.0);
}

fn error_names(sea: SeaState, water: Water, speed: f64, ramp: f64) -> String {
    match WaveField::new(&sea, &water, speed, ramp) {
        Ok(_) => panic!("accepted {sea:?} {water:?} {speed} {ramp}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_inputs_are_rejected_by_name() {
    let deep = Water::default();
    let regular = |amplitude_m, period_s, heading_rad| SeaState::Regular {
        amplitude_m,
        period_s,
        heading_rad,
    };
    let long = |spectrum, components| SeaState::LongCrested {
        spectrum,
        heading_rad: PI,
        components,
        seed: 1,
    };
    let bs = |hs_m, tp_s| Spectrum::Bretschneider { hs_m, tp_s };
    let js = |gamma| Spectrum::Jonswap {
        hs_m: 3.0,
        tp_s: 9.0,
        gamma: Some(gamma),
    };
    let cases: Vec<(SeaState, Water, f64, f64, &str)> = vec![
        (regular(-1.0, 8.0, 0.0), deep, 0.0, 0.0, "wave.amplitude"),
        (
            regular(f64::NAN, 8.0, 0.0),
            deep,
            0.0,
            0.0,
            "wave.amplitude",
        ),
        (regular(1.0, 0.0, 0.0), deep, 0.0, 0.0, "wave.period"),
        (regular(1.0, -3.0, 0.0), deep, 0.0, 0.0, "wave.period"),
        (
            regular(1.0, f64::INFINITY, 0.0),
            deep,
            0.0,
            0.0,
            "wave.period",
        ),
        (regular(1.0, 8.0, f64::NAN), deep, 0.0, 0.0, "wave.heading"),
        (long(bs(-1.0, 9.0), 200), deep, 0.0, 0.0, "wave.Hs"),
        (long(bs(f64::NAN, 9.0), 200), deep, 0.0, 0.0, "wave.Hs"),
        (long(bs(f64::INFINITY, 9.0), 200), deep, 0.0, 0.0, "wave.Hs"),
        (long(bs(3.0, 0.0), 200), deep, 0.0, 0.0, "wave.Tp"),
        (long(bs(3.0, f64::NAN), 200), deep, 0.0, 0.0, "wave.Tp"),
        (long(js(0.5), 200), deep, 0.0, 0.0, "wave.gamma"),
        (long(js(f64::NAN), 200), deep, 0.0, 0.0, "wave.gamma"),
        (long(js(1e6), 200), deep, 0.0, 0.0, "wave.gamma"),
        (long(bs(3.0, 9.0), 0), deep, 0.0, 0.0, "wave.components"),
        (
            long(bs(3.0, 9.0), 100_001),
            deep,
            0.0,
            0.0,
            "wave.components",
        ),
        (
            SeaState::ShortCrested {
                spectrum: bs(3.0, 9.0),
                heading_rad: PI,
                spreading_s: -1.0,
                components: 200,
                seed: 1,
            },
            deep,
            0.0,
            0.0,
            "wave.spreading",
        ),
        (
            SeaState::ShortCrested {
                spectrum: bs(3.0, 9.0),
                heading_rad: PI,
                spreading_s: f64::NAN,
                components: 200,
                seed: 1,
            },
            deep,
            0.0,
            0.0,
            "wave.spreading",
        ),
        (regular(1.0, 8.0, 0.0), deep, 0.0, -1.0, "wave.rampTime"),
        (regular(1.0, 8.0, 0.0), deep, 0.0, f64::NAN, "wave.rampTime"),
        (regular(1.0, 8.0, 0.0), deep, f64::NAN, 0.0, "ship.speed"),
    ];
    for (sea, water, speed, ramp, name) in cases {
        let msg = error_names(sea, water, speed, ramp);
        assert!(msg.contains(name), "expected {name} in '{msg}'");
    }
    for depth in [0.0, -5.0, f64::NAN] {
        let w = Water {
            depth_m: depth,
            ..Default::default()
        };
        let msg = error_names(regular(1.0, 8.0, 0.0), w, 0.0, 0.0);
        assert!(msg.contains("water.depth"), "{msg}");
    }
    // Hs = 0 and amplitude 0 are valid, flat seas.
    let f = WaveField::new(&long(bs(0.0, 9.0), 50), &deep, 0.0, 0.0).unwrap();
    assert_eq!(f.elevation(0.0, 0.0, 3.0), 0.0);
}
