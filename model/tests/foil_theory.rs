//! Foil alone against independent numbers: tabulated Bessel values, the Theodorsen function,
//! Wagner and Kuessner step responses, harmonic lift, Garrick's plunge thrust, polar, geometry.

use foilhull_model::foil::*;
use foilhull_model::foil_reference::{self, harmonic_response, rigid_input, unit_section};
use num_complex::Complex64;
use std::f64::consts::PI;

const RHO: f64 = 1025.0;

/// One 2D strip, chord 1 m, pivot at `pivot` chord fraction.
fn section(pivot: f64, options: FoilOptions) -> Foil {
    unit_section(pivot, options).unwrap()
}

#[test]
fn bessel_functions_match_tables() {
    // Abramowitz & Stegun table 9.1 (x = 30 and 0.1: mpmath 1.3 besselj/bessely).
    let table = [
        (
            1.0,
            0.765_197_686_6,
            0.440_050_585_7,
            0.088_256_964_2,
            -0.781_212_821_3,
        ),
        (
            5.0,
            -0.177_596_771_3,
            -0.327_579_137_6,
            -0.308_517_625_2,
            0.147_863_143_4,
        ),
        (
            10.0,
            -0.245_935_764_5,
            0.043_472_746_2,
            0.055_671_167_3,
            0.249_015_424_2,
        ),
        (
            0.1,
            0.997_501_562_1,
            0.049_937_526_0,
            -1.534_238_651_4,
            -6.458_951_094_7,
        ),
        (
            30.0,
            -0.086_367_983_6,
            -0.118_751_062_6,
            -0.117_295_731_7,
            0.084_425_570_7,
        ),
    ];
    for (x, j0, j1, y0, y1) in table {
        let (a, b, c, d) = bessel_j0_j1_y0_y1(x).unwrap();
        for (got, want) in [(a, j0), (b, j1), (c, y0), (d, y1)] {
            assert!((got - want).abs() < 2e-9, "x = {x}: {got} vs {want}");
        }
    }
    assert!(bessel_j0_j1_y0_y1(0.0).is_err());
    assert!(bessel_j0_j1_y0_y1(f64::NAN).is_err());
}

#[test]
fn theodorsen_function_check_values() {
    // reference/foil-notes.md section 1.
    let checks = [
        (0.1, (0.8319, -0.1723), (0.8298, -0.1627)),
        (0.5, (0.5979, -0.1507), (0.5900, -0.1627)),
        (1.0, (0.5394, -0.1003), (0.5280, -0.0997)),
    ];
    for (k, exact, jones) in checks {
        let c = theodorsen_exact(k).unwrap();
        let j = theodorsen_jones(k);
        assert!(
            (c.re - exact.0).abs() < 1e-4 && (c.im - exact.1).abs() < 1e-4,
            "k={k}: {c}"
        );
        assert!(
            (j.re - jones.0).abs() < 1e-4 && (j.im - jones.1).abs() < 1e-4,
            "k={k}: {j}"
        );
    }
    // Sears S(k) = [J0 - i J1] C + i J1, equal to the core seed's 2i/(pi k (H1 + i H0)):
    // values from mpmath 1.3 (hankel2, besselj), an independent implementation.
    for (k, re, im) in [
        (0.1, 0.821_241_247, -0.163_478_448),
        (0.5, 0.524_632_784, -0.044_028_909),
        (1.0, 0.368_649_166, 0.125_943_361),
    ] {
        let s = sears_exact(k).unwrap();
        assert!(
            (s.re - re).abs() < 1e-8 && (s.im - im).abs() < 1e-8,
            "S({k}) = {s}"
        );
    }
}

/// Circulatory lift of a 2D strip after a step in the 3/4-chord downwash, normalised by
/// pi rho U c w0, at reduced times s.
fn step_response(gust: GustPath, s_values: &[f64]) -> Vec<f64> {
    foil_reference::step_response(RHO, gust, s_values).unwrap()
}

#[test]
fn wagner_step_response_matches_table() {
    let s = [0.0, 1.0, 5.0, 10.0, 20.0];
    let phi = step_response(GustPath::Wagner, &s);
    let table = [0.5, 0.594, 0.794, 0.879, 0.933];
    for (i, (got, want)) in phi.iter().zip(table).enumerate() {
        println!("Wagner phi({}) = {got:.4} (table {want})", s[i]);
        assert!(
            (got - want).abs() < 1.5e-3,
            "phi({}) = {got} vs {want}",
            s[i]
        );
        assert!((got - wagner_jones(s[i])).abs() < 1e-6);
    }
}

#[test]
fn kuessner_step_response_matches_table() {
    let s = [0.0, 1.0, 5.0, 10.0, 20.0];
    let psi = step_response(GustPath::Kuessner, &s);
    let table = [0.0, 0.377, 0.736, 0.864, 0.963];
    for (i, (got, want)) in psi.iter().zip(table).enumerate() {
        println!("Kuessner psi({}) = {got:.4} (table {want})", s[i]);
        assert!(
            (got - want).abs() < 1.5e-3,
            "psi({}) = {got} vs {want}",
            s[i]
        );
        assert!((got - kuessner(s[i])).abs() < 1e-6);
    }
}

/// The harmonic run's lift phasor, mean thrust, input power and wake power (U = 1, c = 1).
fn harmonic_run(k: f64, pivot: f64, h0: Complex64, th0: Complex64) -> (Complex64, f64, f64, f64) {
    let r = harmonic_response(RHO, k, pivot, h0, th0).unwrap();
    (r.lift_n, r.thrust_n, r.power_w, r.wake_power_w)
}

/// Theodorsen's lift per span (h up, theta nose up), with a given C(k).
fn theodorsen_lift(k: f64, pivot: f64, h0: Complex64, th0: Complex64, c: Complex64) -> Complex64 {
    foil_reference::theodorsen_lift(RHO, k, pivot, h0, th0, c)
}

#[test]
fn harmonic_plunge_and_pitch_reproduce_theodorsen() {
    let pivot = 1.0 / 3.0;
    let cases = [
        (
            "plunge",
            Complex64::new(1e-3, 0.0),
            Complex64::new(0.0, 0.0),
        ),
        ("pitch", Complex64::new(0.0, 0.0), Complex64::new(1e-3, 0.0)),
        (
            "both",
            Complex64::new(1e-3, 0.0),
            Complex64::from_polar(1e-3, 1.2),
        ),
    ];
    for k in [0.05, 0.1, 0.2, 0.5, 1.0, 2.0] {
        for (name, h0, th0) in cases {
            let (l, _, _, _) = harmonic_run(k, pivot, h0, th0);
            let lj = theodorsen_lift(k, pivot, h0, th0, theodorsen_jones(k));
            let le = theodorsen_lift(k, pivot, h0, th0, theodorsen_exact(k).unwrap());
            let err_jones = (l - lj).norm() / lj.norm();
            let err_exact = (l - le).norm() / le.norm();
            let fit_error = (lj - le).norm() / le.norm();
            println!(
                "k={k:4} {name:6}: |L|/|L_jones| = {:.5}, phase diff {:+.5} rad, \
                 err vs Jones {err_jones:.2e}, vs exact {err_exact:.4} (Jones fit error {fit_error:.4})",
                l.norm() / lj.norm(),
                (l / lj).arg()
            );
            assert!(err_jones < 0.005, "k={k} {name}: {err_jones}");
            assert!(
                err_exact <= fit_error + 0.001,
                "k={k} {name}: {err_exact} vs {fit_error}"
            );
        }
    }
}

#[test]
fn garrick_plunge_thrust_and_efficiency() {
    let h0c = 0.01;
    for k in [0.1, 0.5, 1.0, 2.0] {
        let (_, t, p, _) =
            harmonic_run(k, 0.25, Complex64::new(h0c, 0.0), Complex64::new(0.0, 0.0));
        let q = 0.5 * RHO * 1.0 * 1.0; // 1/2 rho U^2 c, U = 1, c = 1
        let ct = t / q;
        let cp = p / q; // U = 1
        let eta = t / p;
        let garrick = |c: Complex64| {
            let base = 4.0 * PI * k * k * h0c * h0c;
            (base * c.norm_sqr(), base * c.re, c.norm_sqr() / c.re)
        };
        let (ct_j, cp_j, eta_j) = garrick(theodorsen_jones(k));
        let (ct_e, cp_e, eta_e) = garrick(theodorsen_exact(k).unwrap());
        println!(
            "k={k}: C_T {ct:.6} (Garrick Jones {ct_j:.6}, exact {ct_e:.6}), C_P {cp:.6} \
             ({cp_j:.6}, {cp_e:.6}), eta {eta:.4} ({eta_j:.4}, {eta_e:.4})"
        );
        assert!((ct / ct_j - 1.0).abs() < 0.005, "C_T k={k}");
        assert!((cp / cp_j - 1.0).abs() < 0.005, "C_P k={k}");
        assert!((eta / eta_j - 1.0).abs() < 0.005, "eta k={k}");
        let jones_err = (ct_j / ct_e - 1.0).abs();
        assert!(
            (ct / ct_e - 1.0).abs() <= jones_err + 0.002,
            "C_T vs exact k={k}"
        );
    }
}

/// Energy of heaving and pitching (linear 2D foil, pivot c/3, pitch leading heave by 90 deg, the
/// flapping-foil experiments' kinematics): the mean power the motion puts in equals the thrust
/// power plus the energy shed into the wake, P = T U + E (Garrick 1936), which holds only with
/// the pitch-rate part of the leading-edge suction, 2 pi rho b (w_eff - b thd/2)^2 (without it
/// the balance missed by 10-50 % at these reduced frequencies).
#[test]
fn heave_and_pitch_conserve_energy_with_the_pitch_rate_suction() {
    let mut worst = 0.0f64;
    for k in [0.2, 0.5, 1.0] {
        let (h0, th0) = (Complex64::new(0.01, 0.0), Complex64::new(0.0, 0.004));
        // U = 1: the thrust power is the mean thrust.
        let (_, thrust, power, wake) = harmonic_run(k, 1.0 / 3.0, h0, th0);
        let e = (power - thrust - wake) / power;
        println!(
            "k {k}: power {power:.4e} = thrust power {thrust:.4e} + wake {wake:.4e} W; \
             residual {e:.2e}"
        );
        worst = worst.max(e.abs());
    }
    assert!(worst < 5e-3, "{worst}");
}

#[test]
fn static_polar_slope_and_stall() {
    let p = StaticPolar::naca0012();
    let slope = (p.lift(0.01) - p.lift(-0.01)) / 0.02;
    assert!((slope / (2.0 * PI) - 1.0).abs() < 1e-3, "slope {slope}");
    let (mut best, mut a_best) = (0.0, 0.0);
    for i in 0..3000 {
        let a = (i as f64 * 0.01).to_radians();
        if p.lift(a) > best {
            best = p.lift(a);
            a_best = a.to_degrees();
        }
    }
    println!("C_Lmax = {best:.3} at {a_best:.2} deg");
    assert!((12.0..=16.0).contains(&a_best));
    assert!((1.1..=1.5).contains(&best));
    // Post-stall: flat-plate normal force C_N ~ 2 sin alpha.
    for deg in [45.0f64, 70.0, 90.0] {
        let a = deg.to_radians();
        let f = p.attached_fraction(a);
        let cn = p.lift(a) * a.cos() + p.drag_with_fraction(a, f, 1e7) * a.sin();
        assert!(
            (cn / (2.0 * a.sin()) - 1.0).abs() < 0.02,
            "C_N({deg}) = {cn}"
        );
    }
    assert!((p.lift(-0.2) + p.lift(0.2)).abs() < 1e-12);
}

#[test]
fn friction_line_is_laminar_then_follows_prandtl_schlichting() {
    // Laminar (Blasius) below transition: at Re 4e4 (the MIT flapping-foil tank) 1.328/200.
    assert!((friction_coefficient(4.0e4) - 0.00664).abs() < 1e-12);
    // Continuous at the transition Reynolds number, with its laminar-run constant.
    let rt = TRANSITION_REYNOLDS;
    let a = rt * (ittc57_friction_coefficient(rt) - laminar_friction_coefficient(rt));
    assert!(
        (LAMINAR_RUN / a - 1.0).abs() < 1e-14,
        "{LAMINAR_RUN} vs {a}"
    );
    let jump = friction_coefficient(rt * (1.0 + 1e-12)) - friction_coefficient(rt);
    assert!(jump.abs() < 1e-10 * friction_coefficient(rt), "jump {jump}");
    // Beyond it, within 5 % of Prandtl-Schlichting's transitional line for Re_t = 5e5,
    // 0.455/(log10 Re)^2.58 - 1700/Re (Schlichting, Boundary-Layer Theory), and within 7 %
    // of the fully turbulent ITTC-57 line from Re 1e7 on.
    for i in 0..=30 {
        let re = 10f64.powf(6.0 + 0.1 * i as f64);
        let cf = friction_coefficient(re);
        let ps = 0.455 / re.log10().powf(2.58) - 1700.0 / re;
        assert!((cf / ps - 1.0).abs() < 0.05, "Re {re:e}: {cf} vs {ps}");
        if re >= 1e7 {
            let ittc = ittc57_friction_coefficient(re);
            assert!((cf / ittc - 1.0).abs() < 0.07, "Re {re:e}: {cf} vs {ittc}");
        }
    }
}

#[test]
fn a_fully_separated_section_pushes_normal_to_its_chord() {
    // Quasi-steady, 2D, stall on and profile drag off: at 40-80 deg the attached fraction is
    // below 1e-7 and the separated lift and pressure drag add up to a force normal to the chord
    // (C_N = 2 sin alpha), so a section at zero pitch feels no chordwise force.
    let options = FoilOptions {
        circulation: Circulation::QuasiSteady,
        stall: true,
        ..FoilOptions::linear_2d(RHO)
    };
    let foil = section(0.25, options);
    let x = foil.initial_state();
    for deg in [40.0f64, 60.0, 80.0] {
        let alpha = deg.to_radians();
        let f = foil
            .evaluate(
                &x,
                &rigid_input(1.0, (0.0, -alpha.tan(), 0.0), (0.0, 0.0, 0.0), 0.0),
            )
            .unwrap();
        let q = 0.5 * RHO / alpha.cos().powi(2);
        assert!(
            f.thrust_n.abs() < 1e-6 * q,
            "{deg} deg: thrust {}",
            f.thrust_n
        );
        assert!((f.normal_force_n / (q * 2.0 * alpha.sin()) - 1.0).abs() < 1e-6);
    }
}

#[test]
fn leading_edge_separation_caps_the_suction() {
    // A plunging flat plate (no pitch) gets all its thrust from the leading-edge suction
    // (the pressure force is normal to it): with a critical LESP of 0 the suction is all lost
    // and the thrust is zero at every instant; with a huge one the cap never acts.
    let capped = |critical: Option<f64>| {
        section(
            0.25,
            FoilOptions {
                critical_lesp: critical,
                ..FoilOptions::linear_2d(RHO)
            },
        )
    };
    let (free, none, huge) = (capped(None), capped(Some(0.0)), capped(Some(1e9)));
    let w = 2.0;
    let mut x = free.initial_state();
    let motion = |t: f64| {
        let (s, c) = (w * t).sin_cos();
        rigid_input(
            1.0,
            (0.3 * s, 0.3 * w * c, -0.3 * w * w * s),
            (0.0, 0.0, 0.0),
            0.0,
        )
    };
    let mut suction = 0.0;
    for n in 0..400 {
        let (a, b) = (motion(n as f64 * 0.01), motion((n + 1) as f64 * 0.01));
        free.advance_states(&mut x, &a, &b, 0.01).unwrap();
        let reference = free.evaluate(&x, &b).unwrap();
        assert_eq!(huge.evaluate(&x, &b).unwrap(), reference);
        let lost = none.evaluate(&x, &b).unwrap();
        assert!(
            lost.thrust_n.abs() < 1e-12 * reference.lift_n.abs().max(1.0),
            "{}",
            lost.thrust_n
        );
        assert_eq!(lost.lift_n, reference.lift_n);
        suction += reference.thrust_n;
    }
    assert!(suction > 0.0);
}

#[test]
fn free_surface_factor_and_emergence() {
    let mut options = FoilOptions::linear_2d(RHO);
    options.free_surface = true;
    let foil = section(0.25, options);
    let mut inp = rigid_input(5.0, (0.0, 0.0, 0.0), (0.05, 0.0, 0.0), 0.0);
    inp.strips[0].submergence_m = -0.1;
    let x = foil.initial_state();
    let f = foil.evaluate(&x, &inp).unwrap();
    assert_eq!(f.normal_force_n, 0.0);
    inp.strips[0].submergence_m = 1.0;
    let deep = foil
        .evaluate(
            &x,
            &rigid_input(5.0, (0.0, 0.0, 0.0), (0.05, 0.0, 0.0), 0.0),
        )
        .unwrap();
    let near = foil.evaluate(&x, &inp).unwrap();
    // The strip's factor is the linear theory's at h/c = 1 and Fn_h = 5/sqrt(g) (the table of
    // `free_surface`, itself checked against the lattice and its image limits there).
    let speed = inp.speed_m_s;
    let want = foil.free_surface_factor(1.0, 1.0, speed);
    let table = foilhull_model::free_surface::FreeSurfaceLift::new().unwrap();
    assert_eq!(want, table.lift_factor(1.0, 1.0, speed, 9.81));
    println!(
        "h/c = 1, Fn_h = {:.2}: factor {want:.4}",
        speed / 9.81f64.sqrt()
    );
    assert!((near.lift_n / deep.lift_n - want).abs() < 1e-12);
    // Far below the surface, no effect; at rest the rigid-wall limit raises the lift.
    assert_eq!(foil.free_surface_factor(f64::INFINITY, 1.0, speed), 1.0);
    let wall = foilhull_model::free_surface::lumped_vortex_lift_ratio_rigid_wall(4.0);
    println!(
        "h/c = 4 at rest: {:.4} (lumped-vortex wall {wall:.4})",
        foil.free_surface_factor(4.0, 1.0, 0.0)
    );
    assert!(foil.free_surface_factor(4.0, 1.0, 0.0) > 1.0);
}

#[test]
fn rk4_on_state_derivatives_matches_exact_update() {
    rk4_matches_exact_update(DynamicStall::Oye { tau: 3.0 });
    rk4_matches_exact_update(DynamicStall::HGM_DEFAULT);
}

fn rk4_matches_exact_update(dynamic_stall: DynamicStall) {
    let options = FoilOptions {
        dynamic_stall,
        ..FoilOptions::default()
    };
    let foil = Foil::naca0012(Planform::seed_horizontal(), options).unwrap();
    let n = foil.geometry.strips.len();
    let mk = |t: f64| FoilInput {
        speed_m_s: 5.0,
        pitch_rad: 0.1 * (1.3 * t).sin(),
        pitch_rate_rad_s: 0.13 * (1.3 * t).cos(),
        pitch_acceleration_rad_s2: -0.169 * (1.3 * t).sin(),
        strips: vec![
            StripInput {
                normal_velocity_m_s: 0.8 * (1.3 * t).cos(),
                submergence_m: 3.0,
                ..StripInput::default()
            };
            n
        ],
    };
    let dt = 1e-3;
    let mut exact = foil.initial_state();
    let mut rk = foil.initial_state();
    let mut t = 0.0;
    for _ in 0..2000 {
        foil.advance_states(&mut exact, &mk(t), &mk(t + dt), dt)
            .unwrap();
        let d = |x: &[f64], tt: f64| foil.evaluate(x, &mk(tt)).unwrap().state_derivative;
        let k1 = d(&rk, t);
        let y2: Vec<f64> = rk.iter().zip(&k1).map(|(y, k)| y + 0.5 * dt * k).collect();
        let k2 = d(&y2, t + 0.5 * dt);
        let y3: Vec<f64> = rk.iter().zip(&k2).map(|(y, k)| y + 0.5 * dt * k).collect();
        let k3 = d(&y3, t + 0.5 * dt);
        let y4: Vec<f64> = rk.iter().zip(&k3).map(|(y, k)| y + dt * k).collect();
        let k4 = d(&y4, t + dt);
        for i in 0..rk.len() {
            rk[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        t += dt;
    }
    for (a, b) in exact.iter().zip(&rk) {
        assert!((a - b).abs() < 1e-4 * (1.0 + b.abs()), "{a} vs {b}");
    }
}

#[test]
fn oye_dynamic_stall_relaxes_to_the_static_polar() {
    let tau = 3.0;
    let options = FoilOptions {
        stall: true,
        dynamic_stall: DynamicStall::Oye { tau },
        ..FoilOptions::linear_2d(RHO)
    };
    let foil = section(0.25, options);
    let u = 2.0;
    let alpha = 25f64.to_radians();
    let inp = rigid_input(u, (0.0, 0.0, 0.0), (alpha, 0.0, 0.0), 0.0);
    // Steady circulation (lambda_i = A_i w34) with attached flow (f = 1) at t = 0.
    let w34 = u * alpha.sin();
    let mut x = vec![WAGNER_A[0] * w34, WAGNER_A[1] * w34, 1.0];
    let p = foil.polar;
    let q = 0.5 * RHO * u * u * 1.0;
    let cl_with = |f: f64| p.lift_with_fraction(alpha, f);
    let l0 = foil.evaluate(&x, &inp).unwrap().lift_n;
    assert!(
        (l0 / q - cl_with(1.0)).abs() < 1e-9,
        "attached overshoot at t = 0"
    );
    // Reduced time s = 2 V t/c: f(s) = f_st + (1 - f_st) e^{-s/tau}.
    let f_st = p.attached_fraction(alpha);
    let s = 3.0;
    foil.advance_states(&mut x, &inp, &inp, s * 0.5 / u)
        .unwrap();
    let f_expected = f_st + (1.0 - f_st) * (-s / tau).exp();
    let l = foil.evaluate(&x, &inp).unwrap().lift_n;
    assert!((l / q - cl_with(f_expected)).abs() < 1e-9);
    foil.advance_states(&mut x, &inp, &inp, 100.0).unwrap();
    let l_inf = foil.evaluate(&x, &inp).unwrap().lift_n;
    assert!((l_inf / q - p.lift(alpha)).abs() < 1e-9);
    assert!(l0 > 2.0 * l_inf, "dynamic overshoot {l0} vs static {l_inf}");
}

/// Lift history of a 2D section pitching about c/4 through stall, alpha = 12 + 10 sin(w t)
/// deg at k = w b / U = 0.1, with the exact state update (one period after one to settle).
fn pitching_through_stall(dynamic_stall: DynamicStall) -> Vec<(f64, f64)> {
    let options = FoilOptions {
        stall: true,
        dynamic_stall,
        ..FoilOptions::linear_2d(RHO)
    };
    let foil = section(0.25, options);
    let (u, b, k) = (2.0, 0.5, 0.1);
    let w = k * u / b;
    let mk = |t: f64| {
        let (s, c) = (w * t).sin_cos();
        let a = 10f64.to_radians();
        rigid_input(
            u,
            (0.0, 0.0, 0.0),
            (12f64.to_radians() + a * s, a * w * c, -a * w * w * s),
            0.0,
        )
    };
    let period = 2.0 * PI / w;
    let dt = period / 2000.0;
    let mut x = foil.initial_state();
    let mut out = Vec::new();
    for i in 0..4000 {
        let t = i as f64 * dt;
        foil.advance_states(&mut x, &mk(t), &mk(t + dt), dt)
            .unwrap();
        if i >= 2000 {
            let cl = foil.evaluate(&x, &mk(t + dt)).unwrap().lift_n / (0.5 * RHO * u * u);
            out.push((mk(t + dt).pitch_rad, cl));
        }
    }
    out
}

/// HGM dynamic stall: with a vanishing pressure lag t_p it is Oye with tau = t_f (second
/// method); with t_p = 1.7 it delays the stall further, so its lift overshoot above the static
/// C_Lmax is larger than Oye's; both show the dynamic-stall hysteresis (lift on the upstroke
/// above the downstroke at the mean angle).
#[test]
fn hgm_dynamic_stall_reduces_to_oye_and_delays_stall() {
    let static_max = (0..400)
        .map(|i| StaticPolar::naca0012().lift(0.5 * i as f64 / 400.0))
        .fold(0.0, f64::max);
    let oye = pitching_through_stall(DynamicStall::Oye { tau: 3.0 });
    let hgm0 = pitching_through_stall(DynamicStall::Hgm {
        t_p: 1e-6,
        t_f: 3.0,
    });
    let hgm = pitching_through_stall(DynamicStall::HGM_DEFAULT);
    let worst = oye
        .iter()
        .zip(&hgm0)
        .map(|(a, b)| (a.1 - b.1).abs())
        .fold(0.0, f64::max);
    let max = |h: &[(f64, f64)]| h.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    // Upstroke and downstroke C_L at the mean angle (12 deg): quarter and three quarters.
    let hysteresis = |h: &[(f64, f64)]| h[0].1 - h[h.len() / 2].1;
    println!(
        "static C_Lmax {static_max:.3}; C_Lmax Oye {:.3}, HGM {:.3}; |Oye - HGM(t_p -> 0)| {worst:.2e}; \
         upstroke - downstroke at 12 deg: Oye {:.3}, HGM {:.3}",
        max(&oye),
        max(&hgm),
        hysteresis(&oye),
        hysteresis(&hgm)
    );
    assert!(worst < 1e-4, "{worst}");
    assert!(max(&oye) > static_max && max(&hgm) > max(&oye));
    assert!(hysteresis(&oye) > 0.0 && hysteresis(&hgm) > hysteresis(&oye));
}

#[test]
fn hgm_dynamic_stall_relaxes_to_the_static_polar() {
    let options = FoilOptions {
        stall: true,
        dynamic_stall: DynamicStall::HGM_DEFAULT,
        ..FoilOptions::linear_2d(RHO)
    };
    let foil = section(0.25, options);
    let (u, alpha) = (2.0, 25f64.to_radians());
    let inp = rigid_input(u, (0.0, 0.0, 0.0), (alpha, 0.0, 0.0), 0.0);
    let mut x = foil.initial_state();
    for _ in 0..2000 {
        foil.advance_states(&mut x, &inp, &inp, 0.1).unwrap();
    }
    let lift = foil.evaluate(&x, &inp).unwrap().lift_n / (0.5 * RHO * u * u);
    let static_lift = foil.polar.lift(alpha);
    assert!((lift - static_lift).abs() < 1e-9, "{lift} vs {static_lift}");
    // Bad time constants are refused by name.
    for (t_p, t_f, name) in [
        (0.0, 3.0, "foil.dynamicStallTp"),
        (1.7, f64::NAN, "foil.dynamicStallTf"),
    ] {
        let e = Foil::naca0012(
            Planform::seed_horizontal(),
            FoilOptions {
                dynamic_stall: DynamicStall::Hgm { t_p, t_f },
                ..FoilOptions::default()
            },
        )
        .expect_err("must fail")
        .to_string();
        assert!(e.contains(name), "{e}");
    }
}
