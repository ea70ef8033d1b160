//! Independent checks of the hydrostatic integration on hulls whose answers are analytic:
//! identical semicircular sections (sigma = pi/4, an exact Lewis form) and a hull of
//! semicircles whose radius varies along the length.

use foilhull_model::dof::{HEAVE, PITCH, ROLL, YAW};
use foilhull_model::hull::{lewis_centroid_depth_m, Hull, MassProperties, Section};
use foilhull_model::lewis::LewisForm;
use foilhull_model::water::Water;
use std::f64::consts::PI;

fn semicircle_hull(length: f64, n: usize, radius: impl Fn(f64) -> f64, xg: f64, zg: f64) -> Hull {
    let sections = (0..n)
        .map(|i| {
            let x = -0.5 * length + length * i as f64 / (n - 1) as f64;
            let r = radius(x);
            Section {
                x_m: x,
                beam_m: 2.0 * r,
                draft_m: r,
                area_coefficient: PI / 4.0,
            }
        })
        .collect();
    let mass = MassProperties {
        mass_kg: 1.0e5,
        xg_m: xg,
        zg_m: zg,
        rxx_m: 1.0,
        ryy_m: 5.0,
        rzz_m: 5.0,
    };
    Hull::from_sections("semicircles", length, sections, mass).unwrap()
}

fn close(name: &str, measured: f64, exact: f64, tol: f64) {
    println!("{name:>8}: {measured:.9} exact {exact:.9}");
    assert!(
        (measured - exact).abs() <= tol * exact.abs().max(1.0),
        "{name}: {measured} vs {exact}"
    );
}

#[test]
fn semicircular_cylinder_has_analytic_hydrostatics() {
    let (l, r, xg, zg) = (40.0, 2.0, -1.5, -0.5);
    let hull = semicircle_hull(l, 11, |_| r, xg, zg);
    let water = Water::default();
    let h = hull.hydrostatics(&water);
    let rho_g = water.density_kg_m3 * water.gravity_m_s2;
    let v = 0.5 * PI * r * r * l;
    let zb = -4.0 * r / (3.0 * PI);
    close("volume", h.volume_m3, v, 1e-12);
    close("AWL", h.awl_m2, 2.0 * r * l, 1e-12);
    close("LCF", h.lcf_m, 0.0, 1e-12);
    close("LCB", h.lcb_m, 0.0, 1e-12);
    close("zB", h.zb_m, zb, 1e-12);
    close("KB", h.kb_m, r + zb, 1e-12);
    close("IT", h.it_m4, (2.0 * r).powi(3) / 12.0 * l, 1e-12);
    // The trapezoid rule over the 11 stations integrates x^2 with the exact error h^2 L / 6
    // (Euler-Maclaurin, third derivative zero): IL carries it, and it vanishes as h -> 0.
    let step = l / 10.0;
    let il_trapezoid = 2.0 * r * (l.powi(3) / 12.0 + step * step * l / 6.0);
    close("IL", h.il_m4, il_trapezoid, 1e-12);
    let fine = semicircle_hull(l, 2001, |_| r, xg, zg).hydrostatics(&water);
    close("IL fine", fine.il_m4, 2.0 * r * l.powi(3) / 12.0, 1e-5);
    // The metacentre of a circular section is its centre: BM = -zB, GM = -zG.
    close("BM", h.bm_m, -zb, 1e-12);
    close("GM", h.gm_m, -zg, 1e-12);
    close("wetted", h.wetted_area_m2, PI * r * l, 1e-9);
    close("Cm", h.midship_coefficient, PI / 4.0, 1e-12);
    // Restoring about G: heave/pitch coupling from the offset of G from the centre of
    // flotation, pitch stiffness with the parallel-axis term, roll-yaw term from LCB - xG.
    let c = h.restoring;
    let awl = 2.0 * r * l;
    close("C33", c[(HEAVE, HEAVE)], rho_g * awl, 1e-12);
    close("C35", c[(HEAVE, PITCH)], rho_g * awl * xg, 1e-12);
    close("C44", c[(ROLL, ROLL)], rho_g * v * (-zg), 1e-12);
    let il_g = il_trapezoid + awl * xg * xg;
    close(
        "C55",
        c[(PITCH, PITCH)],
        rho_g * (il_g + v * (zb - zg)),
        1e-12,
    );
    close("C46", c[(ROLL, YAW)], rho_g * v * xg, 1e-12);
}

#[test]
fn pitch_and_heave_restoring_equal_the_buoyancy_change_of_a_displaced_waterplane() {
    // Second method: the force and moment of the waterplane strip displaced by heave z and
    // pitch theta, w(x) = z - (x - xG) theta, summed section by section with Simpson's rule on
    // a fine grid of the (analytic) beam of a tapered hull.
    let (l, xg, zg) = (30.0, 2.0, -0.3);
    let radius = |x: f64| 1.5 * (1.0 - 0.6 * (x / 15.0 + 0.2).powi(2));
    let hull = semicircle_hull(l, 1201, radius, xg, zg);
    let water = Water::default();
    let rho_g = water.density_kg_m3 * water.gravity_m_s2;
    let c = hull.hydrostatics(&water).restoring;
    let n = 3000;
    let simpson = |f: &dyn Fn(f64) -> f64| {
        let h = l / n as f64;
        let mut s = f(-0.5 * l) + f(0.5 * l);
        for i in 1..n {
            s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(-0.5 * l + i as f64 * h);
        }
        s * h / 3.0
    };
    let (z, theta) = (0.01, 0.002);
    let w = |x: f64| z - (x - xg) * theta;
    let force = -rho_g * simpson(&|x| 2.0 * radius(x) * w(x));
    // Pitch moment (bow down positive) about G of a vertical force f at x: -(x - xG) f.
    let moment_wp = rho_g * simpson(&|x| (x - xg) * 2.0 * radius(x) * w(x));
    let f3 = -(c[(HEAVE, HEAVE)] * z + c[(HEAVE, PITCH)] * theta);
    let f5_wp = -(c[(PITCH, HEAVE)] * z + (c[(PITCH, PITCH)]) * theta);
    // C55 also holds the buoyancy-gravity couple rho g V (zB - zG) theta, absent from the strip.
    let h = hull.hydrostatics(&water);
    let couple = -rho_g * h.volume_m3 * (h.zb_m - zg) * theta;
    close("F3", f3, force, 1e-5);
    close("F5", f5_wp - couple, moment_wp, 1e-5);
}

#[test]
fn tapered_semicircle_hull_converges_to_the_analytic_integrals() {
    // Radius R(x) = R0 (1 - 0.5 (2x/L)^2): V = (pi/2) int R^2 dx and the others analytic.
    let (l, r0) = (20.0, 1.0);
    let radius = |x: f64| r0 * (1.0 - 0.5 * (2.0 * x / l).powi(2));
    let hull = semicircle_hull(l, 401, radius, 0.0, 0.0);
    let h = hull.hydrostatics(&Water::default());
    // int_{-1}^{1} (1 - u^2/2)^k du * L/2 for k = 1, 2, 3.
    let i1 = 2.0 - 1.0 / 3.0;
    let i2 = 2.0 - 2.0 / 3.0 + 0.1;
    let i3 = 2.0 - 1.0 + 3.0 / 10.0 - 1.0 / 28.0;
    let half = 0.5 * l;
    close("volume", h.volume_m3, 0.5 * PI * r0 * r0 * i2 * half, 1e-5);
    close("AWL", h.awl_m2, 2.0 * r0 * i1 * half, 1e-5);
    close("IT", h.it_m4, (2.0 * r0).powi(3) / 12.0 * i3 * half, 1e-5);
    // Centroid depth of every section is 4R/(3 pi): zB = -(4/(3 pi)) int R^3 / int R^2.
    close("zB", h.zb_m, -4.0 / (3.0 * PI) * r0 * i3 / i2, 1e-5);
}

#[test]
fn closed_form_lewis_centroid_matches_the_polygon_integration() {
    for &(b, t, sigma) in &[
        (6.7, 2.8, 0.95),
        (6.7, 2.8, 0.55),
        (1.0, 2.8, 0.7),
        (9.0, 1.5, 0.8),
    ] {
        let f = LewisForm::new(b, t, sigma).unwrap();
        let closed = lewis_centroid_depth_m(&f);
        let polygon = f.centroid_depth_m();
        assert!((closed - polygon).abs() < 1e-6 * t, "{closed} vs {polygon}");
    }
}
