//! The foil's sections of the dossier: the time-domain foil (Wagner lag states) in harmonic
//! plunge and pitch against Theodorsen's lift and Garrick's thrust, and the flapping-foil
//! experiments (recorded figures: their data are third-party and not in the repository).

use super::html::{code, fmt, table, Figure, Section, Summary, Verdict};
use crate::plot::{self, Panel, Series, Style};
use foilhull_model::foil::{theodorsen_exact, theodorsen_jones, GustPath};
use foilhull_model::foil_reference;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::fmt::Write;

type Res<T> = Result<T, String>;

const RHO: f64 = 1025.0;
/// Reduced frequencies k = w b / U of the figure.
const KS: [f64; 14] = [
    0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 3.0,
];
/// The reduced frequencies of model/tests/foil_theory.rs's lift check.
const TEST_KS: [f64; 6] = [0.05, 0.1, 0.2, 0.5, 1.0, 2.0];

fn err(e: foilhull_model::ModelError) -> String {
    format!("foil check: {e}")
}

/// Steady harmonic plunge and pitch of the linear 2D foil (`foil_reference`, as
/// model/tests/foil_theory.rs): the lift's complex amplitude, the mean thrust, input power and
/// wake power.
fn harmonic_run(
    k: f64,
    pivot: f64,
    h0: Complex64,
    th0: Complex64,
) -> Res<(Complex64, f64, f64, f64)> {
    let r = foil_reference::harmonic_response(RHO, k, pivot, h0, th0).map_err(err)?;
    Ok((r.lift_n, r.thrust_n, r.power_w, r.wake_power_w))
}

/// Theodorsen's lift per span (h up, theta nose up) with a given C(k), U = 1, c = 1.
fn theodorsen_lift(k: f64, pivot: f64, h0: Complex64, th0: Complex64, c: Complex64) -> Complex64 {
    foil_reference::theodorsen_lift(RHO, k, pivot, h0, th0, c)
}

/// Wagner's or Kuessner's circulatory step response at reduced times `s`.
fn step_response(gust: GustPath, s_values: &[f64]) -> Res<Vec<f64>> {
    foil_reference::step_response(RHO, gust, s_values).map_err(err)
}

pub struct Foils {
    /// Theodorsen's C(k) at 0.1, 0.5, 1 (exact, Bessel functions) against the tabulated values.
    pub check_values: Vec<(f64, Complex64, (f64, f64))>,
    /// Worst relative lift error of the time-domain foil over the test's k, plunge / pitch /
    /// both: against Theodorsen with the Jones C(k), and against the exact C(k) less the
    /// Jones fit's own error.
    pub lift_vs_jones: f64,
    pub lift_vs_exact_excess: f64,
    pub jones_fit_worst: f64,
    /// Per k of `KS`: the time-domain foil's effective C(k) (plunge), Garrick C_T/(k h0/c)^2
    /// and eta (time domain, exact C(k)).
    pub per_k: Vec<PerK>,
    /// Worst |C_T / C_T,Garrick(Jones) - 1| and |eta / eta_Garrick(Jones) - 1| over `KS`.
    pub garrick_ct: f64,
    pub garrick_eta: f64,
    /// Worst |P - T U - E| / P of heave and pitch at k 0.2, 0.5, 1.
    pub energy: f64,
    /// Worst |phi - table| of Wagner's and Kuessner's step responses.
    pub wagner: f64,
    pub kuessner: f64,
}

pub struct PerK {
    pub k: f64,
    pub c_eff: Complex64,
    pub ct_norm: f64,
    pub eta: f64,
}

pub fn compute() -> Res<Foils> {
    let mut check_values = Vec::new();
    for (k, table) in [
        (0.1, (0.8319, -0.1723)),
        (0.5, (0.5979, -0.1507)),
        (1.0, (0.5394, -0.1003)),
    ] {
        check_values.push((k, theodorsen_exact(k).map_err(err)?, table));
    }
    // The lift check of the test.
    let pivot = 1.0 / 3.0;
    let cases = [
        (Complex64::new(1e-3, 0.0), Complex64::new(0.0, 0.0)),
        (Complex64::new(0.0, 0.0), Complex64::new(1e-3, 0.0)),
        (Complex64::new(1e-3, 0.0), Complex64::from_polar(1e-3, 1.2)),
    ];
    let (mut lift_vs_jones, mut lift_vs_exact_excess, mut jones_fit_worst) =
        (0.0f64, f64::NEG_INFINITY, 0.0f64);
    for k in TEST_KS {
        for (h0, th0) in cases {
            let (l, _, _, _) = harmonic_run(k, pivot, h0, th0)?;
            let lj = theodorsen_lift(k, pivot, h0, th0, theodorsen_jones(k));
            let le = theodorsen_lift(k, pivot, h0, th0, theodorsen_exact(k).map_err(err)?);
            let fit = (lj - le).norm() / le.norm();
            lift_vs_jones = lift_vs_jones.max((l - lj).norm() / lj.norm());
            lift_vs_exact_excess = lift_vs_exact_excess.max((l - le).norm() / le.norm() - fit);
            jones_fit_worst = jones_fit_worst.max(fit);
        }
    }
    // Plunge at pivot c/4 with h0/c = 0.01: the effective C(k) of the lift and Garrick.
    let h0c = 0.01;
    let (mut garrick_ct, mut garrick_eta) = (0.0f64, 0.0f64);
    let mut per_k = Vec::new();
    for k in KS {
        let h0 = Complex64::new(h0c, 0.0);
        let zero = Complex64::new(0.0, 0.0);
        let (l, t, p, _) = harmonic_run(k, 0.25, h0, zero)?;
        let (u, b) = (1.0, 0.5);
        let iw = Complex64::new(0.0, k * u / b);
        let nc = PI * RHO * b * b * (-iw * iw * h0);
        let c_eff = (l - nc) / (2.0 * PI * RHO * u * b * (-iw * h0));
        let q = 0.5 * RHO;
        let (ct, cp) = (t / q, p / q);
        let jones = theodorsen_jones(k);
        let base = 4.0 * PI * k * k * h0c * h0c;
        garrick_ct = garrick_ct.max((ct / (base * jones.norm_sqr()) - 1.0).abs());
        garrick_eta = garrick_eta.max((ct / cp / (jones.norm_sqr() / jones.re) - 1.0).abs());
        per_k.push(PerK {
            k,
            c_eff,
            ct_norm: ct / (k * k * h0c * h0c),
            eta: ct / cp,
        });
    }
    let mut energy = 0.0f64;
    for k in [0.2, 0.5, 1.0] {
        let (h0, th0) = (Complex64::new(0.01, 0.0), Complex64::new(0.0, 0.004));
        let (_, thrust, power, wake) = harmonic_run(k, 1.0 / 3.0, h0, th0)?;
        energy = energy.max(((power - thrust - wake) / power).abs());
    }
    let s = [0.0, 1.0, 5.0, 10.0, 20.0];
    let worst = |got: Vec<f64>, table: [f64; 5]| {
        got.iter()
            .zip(table)
            .map(|(g, t)| (g - t).abs())
            .fold(0.0, f64::max)
    };
    let wagner = worst(
        step_response(GustPath::Wagner, &s)?,
        [0.5, 0.594, 0.794, 0.879, 0.933],
    );
    let kuessner = worst(
        step_response(GustPath::Kuessner, &s)?,
        [0.0, 0.377, 0.736, 0.864, 0.963],
    );
    Ok(Foils {
        check_values,
        lift_vs_jones,
        lift_vs_exact_excess,
        jones_fit_worst,
        per_k,
        garrick_ct,
        garrick_eta,
        energy,
        wagner,
        kuessner,
    })
}

fn series(legend: &str, colour: &'static str, style: Style, points: Vec<(f64, f64)>) -> Series {
    Series {
        legend: legend.into(),
        colour,
        style,
        points,
    }
}

fn k_panel(title: &str, y_label: &str, y: (f64, f64), series: Vec<Series>) -> Panel {
    Panel {
        title: title.into(),
        x_label: "reduced frequency k = w c / (2 U)".into(),
        y_label: y_label.into(),
        x_range: (0.02, 3.0),
        y_range: y,
        log_x: true,
        series,
    }
}

fn figure(f: &Foils) -> String {
    // The analytic curves on a fine grid, the time-domain foil at KS.
    let fine: Vec<f64> = (0..=80)
        .map(|i| 0.02 * (150f64).powf(i as f64 / 80.0))
        .collect();
    let exact: Vec<(f64, Complex64)> = fine
        .iter()
        .filter_map(|&k| theodorsen_exact(k).ok().map(|c| (k, c)))
        .collect();
    let jones: Vec<(f64, Complex64)> = fine.iter().map(|&k| (k, theodorsen_jones(k))).collect();
    let td = |g: &dyn Fn(&PerK) -> f64| f.per_k.iter().map(|p| (p.k, g(p))).collect::<Vec<_>>();
    let map = |v: &[(f64, Complex64)], g: &dyn Fn(Complex64) -> f64| {
        v.iter().map(|(k, c)| (*k, g(*c))).collect::<Vec<_>>()
    };
    let panels = [
        k_panel(
            "Re C(k): in-phase part of the circulatory lift",
            "F = Re C",
            (0.4, 1.0),
            vec![
                series(
                    "Theodorsen, exact",
                    plot::BLACK,
                    Style::Line,
                    map(&exact, &|c| c.re),
                ),
                series(
                    "Jones fit (the lag states' target)",
                    plot::ORANGE,
                    Style::Dashed,
                    map(&jones, &|c| c.re),
                ),
                series(
                    "FoilHull time-domain foil",
                    plot::WITH_COLOUR,
                    Style::Markers,
                    td(&|p| p.c_eff.re),
                ),
            ],
        ),
        k_panel(
            "-Im C(k): the lag of the circulatory lift",
            "-G = -Im C",
            (0.0, 0.25),
            vec![
                series(
                    "Theodorsen, exact",
                    plot::BLACK,
                    Style::Line,
                    map(&exact, &|c| -c.im),
                ),
                series(
                    "Jones fit",
                    plot::ORANGE,
                    Style::Dashed,
                    map(&jones, &|c| -c.im),
                ),
                series(
                    "FoilHull time-domain foil",
                    plot::WITH_COLOUR,
                    Style::Markers,
                    td(&|p| -p.c_eff.im),
                ),
            ],
        ),
        k_panel(
            "Garrick's plunge thrust C_T / (k h0/c)^2 = 4 pi (F^2 + G^2)",
            "C_T / (k h0/c)^2",
            (0.0, 14.0),
            vec![
                series(
                    "Garrick, exact C(k)",
                    plot::BLACK,
                    Style::Line,
                    map(&exact, &|c| 4.0 * PI * c.norm_sqr()),
                ),
                series(
                    "Garrick, Jones C(k)",
                    plot::ORANGE,
                    Style::Dashed,
                    map(&jones, &|c| 4.0 * PI * c.norm_sqr()),
                ),
                series(
                    "FoilHull time-domain foil",
                    plot::WITH_COLOUR,
                    Style::Markers,
                    td(&|p| p.ct_norm),
                ),
            ],
        ),
        k_panel(
            "Garrick's propulsive efficiency eta = (F^2 + G^2) / F",
            "eta",
            (0.4, 1.0),
            vec![
                series(
                    "Garrick, exact C(k)",
                    plot::BLACK,
                    Style::Line,
                    map(&exact, &|c| c.norm_sqr() / c.re),
                ),
                series(
                    "Garrick, Jones C(k)",
                    plot::ORANGE,
                    Style::Dashed,
                    map(&jones, &|c| c.norm_sqr() / c.re),
                ),
                series(
                    "FoilHull time-domain foil",
                    plot::WITH_COLOUR,
                    Style::Markers,
                    td(&|p| p.eta),
                ),
            ],
        ),
    ];
    plot::grid(
        "fig-theodorsen",
        "The 2D foil in harmonic plunge (U = 1 m/s, c = 1 m, h0/c = 0.01): FoilHull against Theodorsen (1935) and Garrick (1936)",
        2,
        &panels,
    )
}

/// The sections: Theodorsen and Garrick; the flapping-foil experiments (recorded).
pub fn sections(f: &Foils) -> (Vec<Section>, Vec<Summary>) {
    let mut summary = Vec::new();
    let mut body = String::new();
    body.push_str(
        "<p>What is compared: FoilHull's time-domain foil (<code>model/src/foil.rs</code>: the \
         circulatory lift through two Wagner lag states with R.T. Jones' constants, the \
         non-circulatory added-mass terms, the leading-edge suction), run as one 2D strip in \
         steady harmonic plunge and pitch for 160 chord lengths, against the closed-form \
         theories it must reproduce in its linear limit (<code>FoilOptions::linear_2d</code>: \
         no 3D factor, stall or drag): Theodorsen's lift with his function C(k) = \
         H1(k) / (H1(k) + i H0(k)) (Hankel functions of the second kind, computed with the \
         project's Bessel functions), and Garrick's thrust and efficiency in pure plunge, \
         C_T = 4 pi k^2 (h0/c)^2 (F^2 + G^2), eta = (F^2 + G^2) / F. The effective C(k) of the \
         figure is the time-domain lift less its non-circulatory part, over the quasi-steady \
         circulatory lift.</p>\n\
         <p>Sources: T. Theodorsen, <i>General theory of aerodynamic instability and the \
         mechanism of flutter</i>, NACA Report 496, 1935; I.E. Garrick, <i>Propulsion of a \
         flapping and oscillating airfoil</i>, NACA Report 567, 1936; R.T. Jones, NACA Report \
         681, 1940 (the exponential fit of Wagner's function); the formulas and check values \
         as in the project's <code>reference/foil-notes.md</code>.</p>\n",
    );
    body.push_str(
        &Figure::new(
            figure(f),
            "The time-domain foil's circulatory lift and plunge thrust against the exact \
             theory (black) and the Jones fit that its two lag states realise (orange dashed). \
             The gap between the exact C(k) and the fit near k = 0.1-0.5 is the fit's own error.",
            "cargo test --release -p foilhull-model --test foil_theory -- --nocapture",
        )
        .html(),
    );
    let mut rows: Vec<Vec<String>> = f
        .check_values
        .iter()
        .map(|(k, c, t)| {
            vec![
                format!("Theodorsen C({k}), exact"),
                format!(
                    "{} {} {}i",
                    fmt(c.re, 4),
                    if c.im < 0.0 { "-" } else { "+" },
                    fmt(c.im.abs(), 4)
                ),
                format!(
                    "{} - {}i (Theodorsen's tables)",
                    fmt(t.0, 4),
                    fmt(t.1.abs(), 4)
                ),
                "1e-4".into(),
            ]
        })
        .collect();
    rows.extend([
        vec![
            "harmonic lift, plunge / pitch / both, pivot c/3, k 0.05-2: worst relative error against Theodorsen with the Jones C(k)".into(),
            format!("{:.1e}", f.lift_vs_jones),
            "0 (the lag states are exact for Jones' C(k))".into(),
            "0.005".into(),
        ],
        vec![
            "the same against the exact C(k), beyond the Jones fit's own error (worst fit error over these cases)".into(),
            format!("{:.1e} (fit error {})", f.lift_vs_exact_excess, fmt(f.jones_fit_worst, 4)),
            "0".into(),
            "0.001".into(),
        ],
        vec![
            "Garrick plunge thrust C_T, k 0.02-3: worst |C_T / C_T,Garrick - 1| (Jones C(k))".into(),
            format!("{:.1e}", f.garrick_ct),
            "0".into(),
            "0.005".into(),
        ],
        vec![
            "Garrick efficiency eta, k 0.02-3: worst |eta / eta_Garrick - 1|".into(),
            format!("{:.1e}", f.garrick_eta),
            "0".into(),
            "0.005".into(),
        ],
        vec![
            "energy of heave + pitch at k 0.2, 0.5, 1: worst |P - T U - E| / P (Garrick's balance)".into(),
            format!("{:.1e}", f.energy),
            "0".into(),
            "0.005".into(),
        ],
        vec![
            "Wagner step response phi(0, 1, 5, 10, 20): worst |phi - table|".into(),
            format!("{:.1e}", f.wagner),
            "0.5, 0.594, 0.794, 0.879, 0.933".into(),
            "0.0015".into(),
        ],
        vec![
            "Kuessner gust response psi(0, 1, 5, 10, 20): worst |psi - table|".into(),
            format!("{:.1e}", f.kuessner),
            "0, 0.377, 0.736, 0.864, 0.963".into(),
            "0.0015".into(),
        ],
    ]);
    body.push_str(&table(
        &["check", "FoilHull", "reference", "tolerance asserted"],
        &rows,
    ));
    let _ = writeln!(
        body,
        "<p>Tolerances: those of {test}. On the ship, the forced-motion rig \
         (<code>ship.motion</code>, <code>model/tests/ship_forced_motion.rs</code>) gives \
         Theodorsen's lift within 7.4e-4 and Garrick's thrust within 1.1e-3 at k 0.1-1 through \
         the ship's foil interface.</p>\n<p>Reproduce: {c1}; {c2}.</p>",
        test = code("model/tests/foil_theory.rs"),
        c1 = code("cargo test --release -p foilhull-model --test foil_theory -- --nocapture"),
        c2 =
            code("cargo test --release -p foilhull-model --test ship_forced_motion -- --nocapture"),
    );
    let ok = f.lift_vs_jones < 0.005
        && f.lift_vs_exact_excess <= 0.001
        && f.garrick_ct < 0.005
        && f.garrick_eta < 0.005;
    summary.push(Summary {
        check: "Foil lift and thrust in harmonic plunge and pitch".into(),
        reference: "Theodorsen 1935, Garrick 1936 (analytic)".into(),
        result: format!(
            "lift within {:.1e} of Theodorsen (Jones C(k)); Garrick's C_T within {:.1e}",
            f.lift_vs_jones, f.garrick_ct
        ),
        tolerance: "0.005".into(),
        verdict: Verdict::agrees_if(ok),
        anchor: "theodorsen",
    });
    let theory = Section {
        id: "theodorsen",
        title: "The foil against Theodorsen and Garrick".into(),
        body,
    };

    let mut body = String::new();
    let _ = writeln!(
        body,
        "<p>What is compared: FoilHull's foil alone (calm deep water, NACA 0012, chord 0.1 m, \
         aspect ratio 6, pivot c/3, Re 4e4, FoilHull's default options: 3D factor, static polar \
         with stall, profile drag, HGM dynamic stall) through the heave + pitch kinematics of \
         the MIT experiments, against their measured thrust coefficient C_T and efficiency \
         over the Strouhal number.</p>\n\
         <p>Sources: J.M. Anderson, K. Streitlien, D.S. Barrett and M.S. Triantafyllou, \
         <i>Oscillating foils of high propulsive efficiency</i>, J. Fluid Mech. 360, 1998 (sets \
         A1-A4); D.A. Read, F.S. Hover and M.S. Triantafyllou, J. Fluids Struct. 17, 2003, and \
         L. Schouveiler, F.S. Hover and M.S. Triantafyllou, J. Fluids Struct. 20, 2005 (set B).</p>\n\
         <p class=\"note\">Not regenerated here: the measured curves are third-party \
         digitisations that the project does not redistribute, so they are not in the \
         repository and this page cannot recompute the comparison. With the data directory \
         (the digitised <code>*form_data_h0_...csv</code> files of Anderson et al. and \
         Puffer's <code>pan_comparisons</code> files; the example's documentation says which) \
         the comparison is reproduced by {cmd}. The table below is the last measured result as \
         recorded in README.md, section \"The foil against flapping-foil experiments\", at \
         commit cecdd8d (2026-12-17); later commits changed the foil's code for speed \
         (results stated bit-identical or within an ulp) and were not re-measured against the \
         data.</p>",
        cmd = code("cargo run --release -p foilhull-model --example flapping_experiments -- <data dir>"),
    );
    let recorded = [
        [
            "A1",
            "h0/c 0.75, alpha_max 15 deg, psi 90 deg",
            "-30 %",
            "0.17",
            "+10 %",
        ],
        [
            "A2",
            "h0/c 0.75, alpha_max 15 deg, psi 75 deg",
            "-45 %",
            "0.23",
            "-9 %",
        ],
        [
            "B",
            "h0/c 0.75, alpha_max 15 deg (Read, Schouveiler)",
            "-14 %",
            "0.03",
            "+33 %",
        ],
        [
            "A3",
            "h0/c 0.25, alpha_max 15 deg",
            "+134 %",
            "0.11",
            "+217 %",
        ],
        [
            "A4",
            "h0/c 0.25, alpha_max 5 deg",
            "about +2000 %",
            "0.15",
            "about +2600 %",
        ],
    ];
    body.push_str(&table(
        &[
            "set",
            "kinematics",
            "mean signed C_T error, St 0.1-0.5: FoilHull default (recorded)",
            "eta: mean absolute error (recorded)",
            "2D inviscid variant (recorded)",
        ],
        &recorded
            .iter()
            .map(|r| r.iter().map(|c| super::html::esc(c)).collect())
            .collect::<Vec<_>>(),
    ));
    body.push_str(
        "<p>Known disagreement: issue 8's goal (C_T within 20 % at alpha_max 15-30 deg) is not \
         met. At h0/c 0.75 (the regime of the ship's foils, k about 0.05) the default \
         under-predicts C_T by 14-45 %, most of it the 3D factor AR/(AR+2) (with end plates, \
         2D, the default gives +4 / -14 / +27 % on A1 / A2 / B: the rig's end conditions \
         matter). At h0/c 0.25 and St above 0.2 the model's thrust is mostly the \
         non-circulatory thrust of the pitching plate at quasi-steady angles of 30-68 deg, \
         about ten times the measured: massively separated flow at reduced frequencies above \
         1, outside a strip model.</p>\n",
    );
    summary.push(Summary {
        check: "Foil thrust against the MIT flapping-foil experiments".into(),
        reference: "Anderson et al. 1998; Read et al. 2003; Schouveiler et al. 2005".into(),
        result: "C_T -14 to -45 % at h0/c 0.75; +134 % and more at h0/c 0.25".into(),
        tolerance: "issue 8's goal: 20 %".into(),
        verdict: Verdict::Recorded,
        anchor: "experiments",
    });
    let experiments = Section {
        id: "experiments",
        title: "The foil against flapping-foil experiments (recorded figures)".into(),
        body,
    };
    (vec![theory, experiments], summary)
}
