//! The seeds' sections of the dossier: the core seed's published results beside FoilHull's
//! (linear wing theory, computed here; time domain, recorded), its added-resistance statement,
//! and the headline walk from the seed's model to FoilHull's default (frequency-domain rows
//! computed here, time-domain rows recorded).

use super::html::{code, esc, fmt, table, Section, Summary, Verdict};
use foilhull_model::added_resistance::{AddedResistance, HeavePitch};
use foilhull_model::foil::Planform;
use foilhull_model::foil_linear::{rao_with_wings, sea_statistics, LinearFoilOptions, LinearWing};
use foilhull_model::hull::Hull;
use foilhull_model::resistance::{CalmWaterResistance, ResistanceOptions};
use foilhull_model::ship::ShipDefinition;
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::water::Water;
use foilhull_model::waves::Spectrum;
use std::f64::consts::PI;
use std::fmt::Write;

type Res<T> = Result<T, String>;

fn err(what: &str) -> impl Fn(foilhull_model::ModelError) -> String + '_ {
    move |e| format!("{what}: {e}")
}

const KNOTS: f64 = 1852.0 / 3600.0;
const KP: f64 = 9.80665;
/// Seed Table 2: (Hs, Tp) of sea conditions 1-5.
const SEA_CONDITIONS: [(f64, f64); 5] =
    [(1.0, 7.0), (2.0, 8.0), (3.0, 9.0), (4.0, 10.0), (5.0, 11.0)];
/// Seed Table 1: calm-water resistance (kp) at 10.6 kn.
const SEED_RESISTANCE_KP: f64 = 1504.0;
/// Seed section 6: mean thrust (kp) in sea condition 5 of the horizontal wing at 10.6 and
/// 12.9 kn in head seas and of the wing-keel at 10.6 kn in beta = 150 and 90 deg.
const SEED_HORIZONTAL_KP: [f64; 2] = [2900.0, 2000.0];
const SEED_KEEL_KP: [f64; 2] = [150.0, 750.0];
/// The seed's added-resistance statement (section 4.2): RA = 1300 kp.
const SEED_RA_KP: f64 = 1300.0;

/// The default ship at 10.6 and 12.9 kn, strip theory on the FMU's default grids (as the
/// examples seed_comparison and headline).
pub struct Ships {
    pub ships: [ShipDefinition; 2],
}

pub fn ships() -> Res<Ships> {
    let ship = |kn: f64| -> Res<ShipDefinition> {
        let speed = kn * KNOTS;
        let hull = Hull::default_ship().map_err(err("Hull::default_ship"))?;
        let db = hydro_database(&hull, &StripOptions::default_for(&hull, speed))
            .map_err(err("default ship strip theory"))?;
        ShipDefinition::new(hull, db, Water::default(), speed, 0.04).map_err(err("default ship"))
    };
    Ok(Ships {
        ships: [ship(10.6)?, ship(12.9)?],
    })
}

/// Mean thrust (kp) of one wing in a Bretschneider sea over `omegas`.
fn thrust_kp(
    def: &ShipDefinition,
    wing: LinearWing,
    options: &LinearFoilOptions,
    (hs, tp): (f64, f64),
    beta_deg: f64,
    omegas: &[f64],
) -> Res<f64> {
    let s = Spectrum::Bretschneider { hs_m: hs, tp_s: tp };
    let st = sea_statistics(
        def,
        &[wing],
        options,
        s.density_fn(),
        beta_deg.to_radians(),
        omegas,
    )
    .map_err(err("linear wing theory"))?;
    Ok(st.wings[0].mean_thrust_n / KP)
}

/// The frequencies of seed_comparison's spectral sums: 0.2-2.5 rad/s every 0.005.
fn comparison_omegas() -> Vec<f64> {
    (0..=460).map(|i| 0.2 + 0.005 * i as f64).collect()
}

/// The headline example's spectral grid: sea condition 5's band, 600 points.
fn headline_omegas() -> Vec<f64> {
    let (lo, hi) = Spectrum::Bretschneider {
        hs_m: 5.0,
        tp_s: 11.0,
    }
    .band();
    (0..600)
        .map(|i| lo + (hi - lo) * i as f64 / 599.0)
        .collect()
}

pub struct Seeds {
    /// Per sea condition: the linear thrust (kp) of the horizontal wing at 10.6 kn, FoilHull's
    /// calm-water resistance (kp), the bare hull's mean added resistance (kp).
    pub shares: Vec<(f64, f64, f64)>,
    pub holtrop_kp: f64,
    /// Seed section 4.2: per sea, bare and with-wing mean added resistance (kN).
    pub added: Vec<(f64, f64, f64, f64)>,
    /// The headline's frequency-domain rows: label, horizontal wing at 10.6 / 12.9 kn (kp).
    pub headline: Vec<(&'static str, &'static str, [f64; 2])>,
    /// The wing-keel at 10.6 kn, 150 and 90 deg, headline row 1 (kp).
    pub keel: [f64; 2],
}

pub fn compute(ships: &Ships) -> Res<Seeds> {
    let def = &ships.ships[0];
    let h = LinearWing::seed_horizontal();
    let v = LinearWing::seed_vertical();
    let opt = LinearFoilOptions::default();
    let omegas = comparison_omegas();
    let holtrop =
        CalmWaterResistance::for_hull(&def.hull, &def.water, &ResistanceOptions::default())
            .and_then(|r| r.resistance_n(def.speed_m_s))
            .map_err(err("Holtrop & Mennen"))?;
    let options = StripOptions::default_for(&def.hull, def.speed_m_s);
    let method = AddedResistance::new(def, &options).map_err(err("added resistance"))?;
    let mut shares = Vec::new();
    for &(hs, tp) in &SEA_CONDITIONS {
        let thrust = thrust_kp(def, h, &opt, (hs, tp), 180.0, &omegas)?;
        let spectrum = Spectrum::Bretschneider { hs_m: hs, tp_s: tp };
        let wp = spectrum.peak_frequency();
        let grid: Vec<f64> = (0..60)
            .map(|j| wp * (0.25 + 3.75 * j as f64 / 59.0))
            .collect();
        let added = method
            .mean_in_sea(&spectrum, PI, &grid)
            .map_err(err("added resistance in a sea"))?;
        shares.push((thrust, holtrop / KP, added / KP));
    }
    // Seed section 4.2 (as the example seed_added_resistance: 120 frequencies, the seed's
    // linear wing).
    let seed_linear = LinearFoilOptions::seed();
    let wings = [h];
    let with_wing = |w: f64| {
        let r = rao_with_wings(def, &wings, &seed_linear, w, PI)?;
        Ok(HeavePitch {
            heave: r.rao.motion[1],
            pitch: r.rao.motion[3],
        })
    };
    let mut added = Vec::new();
    for (hs, tp) in [(3.0, 9.0), (5.0, 11.0)] {
        let spectrum = Spectrum::Bretschneider { hs_m: hs, tp_s: tp };
        let wp = spectrum.peak_frequency();
        let grid: Vec<f64> = (0..120)
            .map(|i| wp * (0.25 + 3.75 * i as f64 / 119.0))
            .collect();
        let bare = method
            .mean_in_sea(&spectrum, PI, &grid)
            .map_err(err("added resistance"))?;
        let winged = method
            .mean_in_sea_with_motions(&spectrum, PI, &grid, with_wing)
            .map_err(err("added resistance with the wing"))?;
        added.push((hs, tp, bare / 1e3, winged / 1e3));
    }
    // The headline's rows 1-5 (examples/headline.rs, frequency_rows).
    let steps = LinearFoilOptions::headline_steps(Planform::seed_horizontal().strips);
    let seed = steps.seed;
    let sc5 = SEA_CONDITIONS[4];
    let grid = headline_omegas();
    let mut headline = Vec::new();
    for (label, why, o) in [
        (
            "1",
            "frequency domain, the seed's eqs. 13-23: C = S = 1, root-chord added mass, hull pitch reference",
            seed,
        ),
        ("2", "(1) with the earth pitch reference (eq. 3 read literally)", steps.absolute),
        ("3", "(1) + the wave's added-mass force m_a dv/dt", steps.wave_added_mass),
        ("4", "(3) + the local chord in the added mass", steps.local_chord),
        ("5", "(4) with Theodorsen C(k) and Sears S(k)", steps.exact),
    ] {
        let t0 = thrust_kp(&ships.ships[0], h, &o, sc5, 180.0, &grid)?;
        let t1 = thrust_kp(&ships.ships[1], h, &o, sc5, 180.0, &grid)?;
        headline.push((label, why, [t0, t1]));
    }
    let keel = [
        thrust_kp(def, v, &seed, sc5, 150.0, &grid)?,
        thrust_kp(def, v, &seed, sc5, 90.0, &grid)?,
    ];
    Ok(Seeds {
        shares,
        holtrop_kp: holtrop / KP,
        added,
        headline,
        keel,
    })
}

/// The time-domain rows of the headline walk as recorded in README.md ("The headline
/// explained", rows 6-14; commits 940280c and cecdd8d, 2026-12-17): not regenerated here, the
/// example runs for minutes. Row, step, 10.6 kn, 12.9 kn (kp).
const RECORDED_TIME_ROWS: [(&str, &str, f64, f64); 9] = [
    (
        "6",
        "time domain, linear limit (Hs 5 cm, scaled)",
        1084.0,
        1354.0,
    ),
    ("7", "the same in the full sea", 1096.0, 1348.0),
    ("8", "+ Wagner lag", 951.0, 1220.0),
    (
        "9",
        "+ the rotation terms (pitch rate, with its leading-edge suction)",
        890.0,
        1158.0,
    ),
    ("10", "+ static stall", 853.0, 1133.0),
    ("11", "+ free surface (linear steady theory)", 775.0, 1010.0),
    ("12", "+ profile drag", 716.0, 926.0),
    (
        "13",
        "+ dynamic stall (HGM): FoilHull's default",
        724.0,
        929.0,
    ),
    (
        "14",
        "(13) with the hull from the Capytaine database",
        652.0,
        794.0,
    ),
];

pub fn sections(s: &Seeds) -> (Vec<Section>, Vec<Summary>) {
    let mut summary = Vec::new();
    // --- The seeds' results.
    let mut body = String::new();
    body.push_str(
        "<p>What is compared: the core seed's published results (K.A. Belibassakis and G.K. \
         Politis, <i>Hydrodynamic performance of flapping wings for augmenting ship propulsion in \
         waves</i>, Ocean Engineering 72, 2013: the 50 m ship, its horizontal wing below the bow \
         and its vertical wing-keel, in the random head seas of its Table 2) beside FoilHull's. \
         The seed's numbers are written in as published, with their place in the paper; \
         FoilHull's are computed here with its linear wing theory \
         (<code>model/src/foil_linear.rs</code>: the seed's own model, quasi-steady C = S = 1, \
         chi = 1, w = 0.5, on FoilHull's strip-theory ship; nothing tuned) unless marked \
         recorded.</p>\n",
    );
    let mut rows = Vec::new();
    for (i, &(thrust, holtrop, added)) in s.shares.iter().enumerate() {
        let (hs, tp) = SEA_CONDITIONS[i];
        rows.push(vec![
            format!("{} (Hs {hs} m, Tp {tp} s)", i + 1),
            fmt(thrust, 0),
            format!("{} %", fmt(100.0 * thrust / SEED_RESISTANCE_KP, 1)),
            format!("{} %", fmt(100.0 * thrust / holtrop, 1)),
            fmt(added, 0),
            format!("{} %", fmt(100.0 * thrust / (holtrop + added), 1)),
            if i == 4 {
                "190 % (text); other sea conditions only plotted (Fig. 14)".into()
            } else {
                "plotted only (Fig. 14)".into()
            },
        ]);
    }
    let _ = writeln!(
        body,
        "<p>The horizontal wing's mean thrust at 10.6 kn in head seas as a share of resistance, \
         per sea condition: against the seed's calm-water resistance (its Table 1: 1504 kp), \
         against FoilHull's own Holtrop &amp; Mennen estimate ({} kp) and against that plus the \
         bare hull's mean added resistance in the sea (<code>model/src/added_resistance.rs</code>, \
         radiated energy and reflection):</p>",
        fmt(s.holtrop_kp, 0)
    );
    body.push_str(&table(
        &[
            "sea condition",
            "thrust (kp)",
            "/ the seed's R_calm",
            "/ FoilHull's R_calm",
            "R_aw (kp)",
            "/ (R_calm + R_aw)",
            "the seed (thrust / R_calm)",
        ],
        &rows,
    ));
    let rows: Vec<Vec<String>> = s
        .added
        .iter()
        .map(|&(hs, tp, bare, winged)| {
            vec![
                format!("Hs {hs} m, Tp {tp} s"),
                format!("{} kN", fmt(bare, 1)),
                fmt(bare / (SEED_RA_KP * KP / 1e3), 2),
                format!("{} kN", fmt(winged, 1)),
                format!("{} %", fmt(100.0 * (1.0 - winged / bare), 0)),
                if hs < 4.0 {
                    "of the order of RA; about 25 % less with the wing".into()
                } else {
                    "almost 2 RA; about 25 % less with the wing".into()
                },
            ]
        })
        .collect();
    let _ = writeln!(
        body,
        "<p>The seed's statement on added resistance (section 4.2: at 10.6 kn \"of the order \
         of\" the calm-water RA = 1300 kp in Hs 3 m, Tp 9 s, \"almost doubles\" in Hs 5 m, Tp 11 s, \
         \"reduced by approximately 25 %\" by the wing) beside FoilHull's mean added resistance, \
         bare and with the seed's wing in the linear theory ({} asserts these to two digits):</p>",
        code("model/tests/added_resistance.rs")
    );
    body.push_str(&table(
        &[
            "sea",
            "bare hull",
            "/ RA",
            "with the wing",
            "reduction",
            "the seed",
        ],
        &rows,
    ));
    let thrust5 = s.shares[4].0;
    let _ = writeln!(
        body,
        "<p>Known disagreement: FoilHull's wing makes less thrust than the seed's. In sea \
         condition 5 the seed's own linear model on FoilHull's ship gives {} % of the seed's \
         calm-water resistance where the seed reports 190 % (the seed's hull coefficients are \
         not published, so its ship cannot be rebuilt exactly), and FoilHull's nonlinear default \
         less again (the headline walk below). The added resistance has the seed's order, about \
         a third higher, and two thirds of its wing effect.</p>",
        fmt(100.0 * thrust5 / SEED_RESISTANCE_KP, 0)
    );
    // Mei et al. and Naito & Isshiki, recorded.
    body.push_str(
        "<p>The other seeds (recorded in README.md at commit 79aab11, 2026-12-22; not \
         regenerated here, their checks run the time domain for half a minute to minutes):</p>\n",
    );
    let recorded = [
        [
            "Mei et al. 2023 (Ocean Eng.): DTMB 5415 model, spring-loaded bow foil, regular head waves; thrust-enhancement ratio r_TE",
            "r_TE up to 125 % at 0.5 m/s (optimum spring k = 10 N m/rad), about 20 % at 2.1 m/s (CFD, its Figs. 15-16)",
            "18.0 % at 0.5 m/s, k = 10; 2.8 % at 2.1 m/s, k = 60: the trends agree (asserted), the magnitudes are about 7 times lower",
            "cargo test --release -p foilhull-model --test mei_bow_foil -- --nocapture",
        ],
        [
            "Naito & Isshiki 2005: speed loss with and without bow wings against wave height",
            "with wings larger in low waves, smaller in high waves (their Fig. 39)",
            "the same crossing: fixed wing 0.24 / 8.91 kn against 0.17 / 9.42 kn without at Hs 1 / 5 m (asserted)",
            "cargo test --release -p foilhull-fmu --test fmi_surge -- --nocapture",
        ],
    ];
    body.push_str(&table(
        &[
            "seed and quantity",
            "published",
            "FoilHull (recorded)",
            "command",
        ],
        &recorded
            .iter()
            .map(|r| vec![esc(r[0]), esc(r[1]), esc(r[2]), code(r[3])])
            .collect::<Vec<_>>(),
    ));
    let _ = writeln!(
        body,
        "<p>Reproduce: {}; {}; {}.</p>",
        code("cargo run --release -p foilhull-model --example seed_comparison"),
        code("cargo run --release -p foilhull-model --example seed_added_resistance"),
        code("cargo test --release -p foilhull-model --test added_resistance -- --nocapture"),
    );
    summary.push(Summary {
        check: "Seed wing thrust in sea condition 5, linear theory (the seed's model)".into(),
        reference: "Belibassakis & Politis 2013: 190 % of R_calm".into(),
        result: format!(
            "{} % of the seed's R_calm",
            fmt(100.0 * thrust5 / SEED_RESISTANCE_KP, 0)
        ),
        tolerance: "none asserted (a comparison)".into(),
        verdict: Verdict::Disagrees,
        anchor: "seeds",
    });
    let (_, _, bare5, winged5) = s.added[1];
    summary.push(Summary {
        check: "Seed ship's added resistance, Hs 5 m, and the wing's effect".into(),
        reference: "Belibassakis & Politis 2013: about 2 RA, 25 % less with the wing".into(),
        result: format!(
            "{} RA, {} % less with the wing",
            fmt(bare5 / (SEED_RA_KP * KP / 1e3), 2),
            fmt(100.0 * (1.0 - winged5 / bare5), 0)
        ),
        tolerance: "asserted to two digits (regression)".into(),
        verdict: Verdict::Partly("the order, not the wing's full effect"),
        anchor: "seeds",
    });
    summary.push(Summary {
        check: "Bow-foil thrust on the DTMB 5415 model".into(),
        reference: "Mei et al. 2023 (CFD)".into(),
        result: "trends agree; r_TE about 7 times lower".into(),
        tolerance: "trends asserted".into(),
        verdict: Verdict::Recorded,
        anchor: "seeds",
    });
    let seeds = Section {
        id: "seeds",
        title: "The seeds' results beside FoilHull's".into(),
        body,
    };

    // --- The headline.
    let mut body = String::new();
    let _ = writeln!(
        body,
        "<p>The headline: FoilHull's default wing makes about a quarter of the core seed's mean \
         thrust in sea condition 5 (the seed, section 6: {} kp at 10.6 kn, {} kp at 12.9 kn; \
         Bretschneider Hs 5 m, Tp 11 s, head seas). The walk below goes from the seed's linear \
         model to FoilHull's default, one modelling step per row; nothing is tuned. Rows 1-5 \
         (frequency domain, the linear wing theory on FoilHull's strip-theory ship, the \
         spectrum's band in 600 frequencies) are computed here; rows 6-14 (the time domain, one \
         Bretschneider realisation of 200 components, 600 s after 100 s) take minutes and are \
         recorded from README.md (\"The headline explained\", commits 940280c and cecdd8d, \
         2026-12-17), not regenerated.</p>",
        fmt(SEED_HORIZONTAL_KP[0], 0),
        fmt(SEED_HORIZONTAL_KP[1], 0)
    );
    let mut rows: Vec<Vec<String>> = s
        .headline
        .iter()
        .map(|(row, why, t)| {
            vec![
                row.to_string(),
                esc(why),
                fmt(t[0], 0),
                fmt(t[1], 0),
                "computed".into(),
            ]
        })
        .collect();
    for (row, why, a, b) in RECORDED_TIME_ROWS {
        rows.push(vec![
            row.into(),
            esc(why),
            fmt(a, 0),
            fmt(b, 0),
            r#"<span class="rec">recorded</span>"#.into(),
        ]);
    }
    rows.push(vec![
        "seed".into(),
        "Belibassakis &amp; Politis 2013, section 6 (published)".into(),
        fmt(SEED_HORIZONTAL_KP[0], 0),
        fmt(SEED_HORIZONTAL_KP[1], 0),
        "published".into(),
    ]);
    body.push_str(&table(
        &[
            "#",
            "step",
            "10.6 kn (kp)",
            "12.9 kn (kp)",
            "source of the number",
        ],
        &rows,
    ));
    let _ = writeln!(
        body,
        "<p>The vertical wing-keel at 10.6 kn (the seed: {} kp at beta = 150 deg, {} kp at 90 deg): \
         {} / {} kp in row 1, computed here; FoilHull's default in the time domain 6 / 220 kp \
         (recorded). What is left between row 1 and the seed is the hull (the seed's own hull \
         coefficients are not published) and, for the wing at 12.9 kn, the seed's thrust falls \
         with speed where every row here rises.</p>\n\
         <p>Reproduce: {} (about 2 minutes; prints every row with a sentence on its physics and \
         the numbers behind it). The default scenario through the packaged FMU (600 s, \
         printed by {}) is a different window of the same sea and is not row 13.</p>",
        fmt(SEED_KEEL_KP[0], 0),
        fmt(SEED_KEEL_KP[1], 0),
        fmt(s.keel[0], 0),
        fmt(s.keel[1], 0),
        code("cargo run --release -p foilhull-model --example headline"),
        code("cargo run --release -p packaging"),
    );
    summary.push(Summary {
        check: "Headline: mean wing thrust in sea condition 5, 10.6 kn".into(),
        reference: "Belibassakis & Politis 2013: 2900 kp".into(),
        result: format!(
            "the seed's model on FoilHull's ship {} kp (computed); FoilHull's default 724 kp (recorded)",
            fmt(s.headline[0].2[0], 0)
        ),
        tolerance: "none (explained step by step)".into(),
        verdict: Verdict::Disagrees,
        anchor: "headline",
    });
    let headline = Section {
        id: "headline",
        title: "The headline explained: from the seed's model to FoilHull's default".into(),
        body,
    };
    (vec![seeds, headline], summary)
}
