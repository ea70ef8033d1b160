//! Roll damping: the damping-ratio relation, the limits of the simplified Ikeda components,
//! bad input, and the default ship's figures (printed with `--nocapture`).

use foilhull_model::dof::ROLL;
use foilhull_model::hull::Hull;
use foilhull_model::roll_damping::*;
use foilhull_model::water::Water;

fn seed_like() -> IkedaHull {
    IkedaHull {
        length_m: 50.0,
        beam_m: 6.7,
        draft_m: 2.8,
        block_coefficient: 0.533,
        midship_coefficient: 0.97,
        og_m: 1.0,
    }
}

fn condition(speed: f64, phi: f64, omega: f64) -> RollCondition {
    RollCondition {
        speed_m_s: speed,
        roll_amplitude_rad: phi,
        omega_rad_s: omega,
        kinematic_viscosity_m2_s: SEA_WATER_KINEMATIC_VISCOSITY,
    }
}

#[test]
fn damping_ratio_relation_and_its_inverse() {
    let (c44, i44) = (4.52e6, 2.8e6);
    let b = linear_roll_damping_from_ratio(0.05, c44, i44).unwrap();
    assert!((b - 0.1 * (c44 * i44).sqrt()).abs() < 1e-6 * b);
    assert!((roll_damping_ratio(b, c44, i44).unwrap() - 0.05).abs() < 1e-15);
    assert_eq!(linear_roll_damping_from_ratio(0.0, c44, i44).unwrap(), 0.0);
    assert!(linear_roll_damping_from_ratio(-0.1, c44, i44).is_err());
    assert!(linear_roll_damping_from_ratio(f64::NAN, c44, i44).is_err());
    let e = linear_roll_damping_from_ratio(0.1, -1.0, i44).unwrap_err();
    assert!(e.to_string().contains("roll_damping.c44"));
    let e = linear_roll_damping_from_ratio(0.1, c44, 0.0).unwrap_err();
    assert!(e.to_string().contains("roll_damping.i44_total"));
}

#[test]
fn ikeda_components_have_their_speed_limits() {
    let (h, w, phi, water) = (seed_like(), 1.4, 5f64.to_radians(), Water::default());
    let at = |u: f64| ikeda_roll_damping(&h, &condition(u, phi, w), &water).unwrap();
    let still = at(0.0);
    // Zero speed: friction and eddy equal their zero-speed values, no lift.
    assert_eq!(still.friction, still.friction_zero_speed);
    assert_eq!(still.eddy, still.eddy_zero_speed);
    assert_eq!(still.lift, 0.0);
    assert_eq!(still.bilge_keel, 0.0);
    // Friction grows linearly with U: B_F0 (1 + 4.1 U / (w L)).
    let u = 5.45;
    let moving = at(u);
    let expected = still.friction_zero_speed * (1.0 + 4.1 * u / (w * 50.0));
    assert!((moving.friction - expected).abs() < 1e-12 * expected);
    // Lift is proportional to U.
    assert!((at(2.0 * u).lift - 2.0 * moving.lift).abs() < 1e-9 * moving.lift);
    assert!(moving.lift > 0.0);
    // Eddy decreases monotonically with speed and vanishes as U -> infinity; tiny speeds
    // recover B_E0.
    let speeds = [1e-6, 0.5, 2.0, 5.45, 20.0, 1e4];
    let eddies: Vec<f64> = speeds.iter().map(|&u| at(u).eddy).collect();
    assert!((eddies[0] - still.eddy_zero_speed).abs() < 1e-9 * still.eddy_zero_speed);
    assert!(eddies.windows(2).all(|p| p[1] < p[0]));
    assert!(eddies[5] < 1e-6 * still.eddy_zero_speed);
    // At K = w L / U = 25 the factor is exactly 1/2.
    assert!((eddy_speed_factor(1.0, 50.0, 2.0) - 0.5).abs() < 1e-15);
}

#[test]
fn ikeda_scalings_with_amplitude_and_frequency() {
    let (h, water) = (seed_like(), Water::default());
    let at = |phi: f64, w: f64| ikeda_roll_damping(&h, &condition(0.0, phi, w), &water).unwrap();
    let base = at(0.05, 1.0);
    // Friction: C_f ~ (phi^2 w)^(-1/2), so B_F0 ~ sqrt(w), independent of phi_a.
    assert!((at(0.1, 1.0).friction - base.friction).abs() < 1e-12 * base.friction);
    let ratio = at(0.05, 4.0).friction / base.friction;
    assert!((ratio - 2.0).abs() < 1e-12);
    // Eddy (quadratic damping, linearised): B_E0 ~ w phi_a.
    let ratio = at(0.1, 2.0).eddy / base.eddy;
    assert!((ratio - 4.0).abs() < 1e-12);
}

#[test]
fn ikeda_rejects_bad_input() {
    let water = Water::default();
    let good = condition(5.0, 0.1, 1.4);
    let mut h = seed_like();
    h.beam_m = f64::NAN;
    let e = ikeda_roll_damping(&h, &good, &water).unwrap_err();
    assert!(e.to_string().contains("ikeda.beam_m"));
    let mut h = seed_like();
    h.og_m = 3.0; // below the keel
    let e = ikeda_roll_damping(&h, &good, &water).unwrap_err();
    assert!(e.to_string().contains("ikeda.og_m"));
    let mut h = seed_like();
    h.block_coefficient = 1.2;
    assert!(ikeda_roll_damping(&h, &good, &water).is_err());
    let h = seed_like();
    let bad = [
        (condition(-1.0, 0.1, 1.4), "roll_condition.speed_m_s"),
        (
            condition(5.0, 0.0, 1.4),
            "roll_condition.roll_amplitude_rad",
        ),
        (condition(5.0, 0.1, f64::NAN), "roll_condition.omega_rad_s"),
        (condition(5.0, 0.1, 0.0), "roll_condition.omega_rad_s"),
    ];
    for (c, name) in bad {
        let e = ikeda_roll_damping(&h, &c, &water).unwrap_err().to_string();
        assert!(e.contains(name), "{e}");
    }
}

#[test]
fn default_ship_roll_damping_at_service_speed() {
    let water = Water::default();
    let hull = Hull::default_ship().unwrap();
    let c44 = hull.hydrostatics(&water).restoring[(ROLL, ROLL)];
    let i44 = hull.mass_matrix()[(ROLL, ROLL)];
    let i_total = 1.2 * i44; // A44 ~ 0.2 I44
    let omega = (c44 / i_total).sqrt();
    let ikeda_hull = IkedaHull::from_hull(&hull, &water);
    let d = ikeda_roll_damping(
        &ikeda_hull,
        &condition(5.45, 5f64.to_radians(), omega),
        &water,
    )
    .unwrap();
    let zeta = |b: f64| roll_damping_ratio(b, c44, i_total).unwrap();
    println!("default ship: {ikeda_hull:?}, roll natural frequency {omega:.4} rad/s");
    println!("C_R = {:.4}", eddy_coefficient(&ikeda_hull));
    for (name, b) in [
        ("friction B_F0", d.friction_zero_speed),
        ("friction B_F", d.friction),
        ("eddy B_E0", d.eddy_zero_speed),
        ("eddy B_E", d.eddy),
        ("lift B_L", d.lift),
        ("total", d.total),
    ] {
        println!(
            "{name:>14}: {b:>12.1} N m s/rad, zeta {:.5}, B^ {:.5}",
            zeta(b),
            nondimensional_roll_damping(b, &ikeda_hull, &water)
        );
    }
    for w in &d.validity_warnings {
        println!("warning: {w}");
    }
    // The hull is outside the simplified method's range in B/d and OG/d, and says so.
    assert!(d.validity_warnings.iter().any(|w| w.starts_with("B/d")));
    assert!(d.validity_warnings.iter().any(|w| w.starts_with("OG/d")));
    // Natural frequency: the notes' dry roll period 4.53 s, lowered by sqrt(1.2) for A44.
    let expected_omega = 2.0 * std::f64::consts::PI / 4.53 / 1.2f64.sqrt();
    assert!((omega / expected_omega - 1.0).abs() < 0.01, "{omega}");
    // For reference, the same at the dry natural frequency 2 pi / 4.53 s = 1.39 rad/s.
    let dry = ikeda_roll_damping(
        &ikeda_hull,
        &condition(5.45, 5f64.to_radians(), 2.0 * std::f64::consts::PI / 4.53),
        &water,
    )
    .unwrap();
    println!(
        "at w = 1.387 rad/s: B_F {:.1}, B_E {:.1}, B_L {:.1}, total {:.1} N m s/rad, zeta {:.5}",
        dry.friction,
        dry.eddy,
        dry.lift,
        dry.total,
        zeta(dry.total)
    );
    // The viscous part alone stays below the notes' expected total of 0.03-0.06.
    assert!(zeta(d.total) > 0.0 && zeta(d.total) < 0.06);
}
