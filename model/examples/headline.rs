//! The headline explained (issue 8, part 7): why FoilHull's default time-domain wing gives a
//! fraction of the core seed's mean thrust (Belibassakis & Politis 2013, sea condition 5,
//! Bretschneider Hs 5 m, Tp 11 s).
//!
//! Prints two walks, one modelling step per row, from the seed's linear model with the seed's
//! own assumptions to FoilHull's default time-domain model:
//! - the horizontal wing in head seas: mean thrust (kp) at 10.6 and 12.9 kn, rms heave, pitch
//!   and span-mean angle of attack at 10.6 kn;
//! - the vertical wing-keel at 10.6 kn in beta = 150 and 90 deg: mean thrust (kp), rms roll and
//!   rms angle of attack.
//!
//! Every row names the row it changes (`vs`: the previous one, or for a side branch its
//! parent), prints the difference to it and one sentence on the physics of that difference;
//! `[check]` lines print the computed numbers behind some of the sentences (induced drag,
//! Garrick's wake loss, shares near the surface and near stall, reduced frequency, calm-water
//! profile drag); the seed's numbers are at the bottom. Row 6 runs the time domain's linear
//! limit in the same sea scaled to Hs 5 cm (results scaled back) against its frequency-domain
//! twin, row 7 the same at full amplitude; row 14 reads the Capytaine database of the default
//! ship (model/tests/data/wamit/default_ship, as the FMU's `hull.database`). Nothing is tuned:
//! the wings are `LinearWing::seed_horizontal()` / `seed_vertical()` with the planforms of
//! `seed_comparison`, the active rule w = 0.5 with the wave term and the hull pitch reference,
//! 12 spanwise strips in both domains. Frequency-domain rows integrate the linear RAOs of
//! `foil_linear` over the spectrum; time-domain rows run `Ship::with_foils` (state-space
//! radiation, RK4 step 0.01 s) in one Bretschneider realisation (200 components, seed 1) for
//! 600 s after a 100 s start-up, on two threads.
//!
//! Run: cargo run --release -p foilhull-model --example headline

use foilhull_model::dof::{vertical_displacement, SHIP_DOFS};
use foilhull_model::foil::{
    Arrangement, Circulation, DynamicStall, Foil, FoilOptions, Planform, StaticPolar,
    SEA_WATER_KINEMATIC_VISCOSITY,
};
use foilhull_model::foil_linear::{
    rao_with_wings, sea_statistics, sears, theodorsen, HeadlineSteps, LinearFoilOptions,
    LinearWing, PitchReference, UnsteadyModel, WingArrangement,
};
use foilhull_model::hull::Hull;
use foilhull_model::hydrodynamics::encounter_frequency;
use foilhull_model::radiation::{fit_database, RadiationModel};
use foilhull_model::ship::{
    radiation_fit_options, FoilPitch, Ship, ShipDefinition, ShipFoil, TimeDomainOptions,
};
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::wamit::read_database;
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, Spectrum, WaveField};
use foilhull_model::{ModelError, Result};
use num_complex::Complex64;
use std::f64::consts::PI;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

const KNOTS: f64 = 1852.0 / 3600.0;
const KP: f64 = 9.80665;
/// Sea condition 5 of the seed (Table 2).
const SEA: Spectrum = Spectrum::Bretschneider {
    hs_m: 5.0,
    tp_s: 11.0,
};
const SPEEDS_KN: [f64; 2] = [10.6, 12.9];
/// Viscous roll damping ratio of the default ship (the FMU's `hull.rollDampingRatio`).
const ROLL_DAMPING_RATIO: f64 = 0.04;
/// Frequencies of the spectral integrals, spread over the band the time-domain sea draws from.
const SPECTRAL_POINTS: usize = 600;
/// Time-domain sea and run: components, random seed and start-up ramp of the one Bretschneider
/// realisation; start-up, statistics window and sampling interval (s).
const COMPONENTS: usize = 200;
const SEA_SEED: u64 = 1;
const RAMP_S: f64 = 20.0;
const START_UP_S: f64 = 100.0;
const WINDOW_S: f64 = 600.0;
const SAMPLE_S: f64 = 0.05;
/// Sea scale of the small-amplitude time-domain row: Hs 5 cm, where the time domain is linear.
const SMALL_SEA: f64 = 0.01;
/// Worker threads for the time-domain runs.
const THREADS: usize = 2;
/// Seed section 6: mean thrust (kp) of the horizontal wing at 10.6 and 12.9 kn, head seas,
/// and of the wing-keel at 10.6 kn, beta = 150 and 90 deg.
const SEED_HORIZONTAL_KP: [f64; 2] = [2900.0, 2000.0];
const SEED_KEEL_KP: [f64; 2] = [150.0, 750.0];
/// Indices of the four ship dofs (sway, heave, roll, pitch) in `Stats::rms`.
const HEAVE: usize = 1;
const ROLL: usize = 2;
const PITCH: usize = 3;

// ---------------------------------------------------------------------------------------------
// Ships and cases
// ---------------------------------------------------------------------------------------------

/// Where the hull's hydrodynamics come from.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Hydro {
    /// Built-in strip theory at the ship's speed (the FMU's default, `hull.database` empty).
    Strip,
    /// The project's Capytaine database (`hull.database = "default_ship/ship"`), zero speed,
    /// with the STF speed terms the ship applies at U.
    Bem,
}

/// A ship at one speed, ready for both domains.
struct Hydrodynamic {
    def: ShipDefinition,
    radiation: RadiationModel,
}

/// The default ship at both speeds, strip theory and BEM.
struct Ships {
    strip: [Hydrodynamic; 2],
    bem: [Hydrodynamic; 2],
}

impl Ships {
    fn get(&self, hydro: Hydro, speed: usize) -> &Hydrodynamic {
        match hydro {
            Hydro::Strip => &self.strip[speed],
            Hydro::Bem => &self.bem[speed],
        }
    }
}

fn fitted(def: ShipDefinition) -> Result<Hydrodynamic> {
    let radiation = fit_database(&def.database, &SHIP_DOFS, &radiation_fit_options())?;
    Ok(Hydrodynamic { def, radiation })
}

fn strip_ship(speed_m_s: f64) -> Result<ShipDefinition> {
    let hull = Hull::default_ship()?;
    let db = hydro_database(&hull, &StripOptions::default_for(&hull, speed_m_s))?;
    ShipDefinition::new(hull, db, Water::default(), speed_m_s, ROLL_DAMPING_RATIO)
}

/// The BEM database read as the FMU reads `hull.database` (`wamit::read_database`, ulen 1),
/// used at speed as in tests/capytaine_at_speed.rs: `ShipDefinition` applies the STF terms at
/// U to the zero-speed A0, B0 and evaluates X(w, beta) at w oscillating at w_e; the viscous
/// roll damping is the strip ship's B44 (the same ship, only the potential flow changes).
fn bem_ship(strip: &ShipDefinition) -> Result<ShipDefinition> {
    let prefix = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/wamit/default_ship/ship");
    let water = strip.water;
    let db = read_database(&prefix, &water, 1.0)?;
    let mut def = ShipDefinition::new(
        strip.hull.clone(),
        db,
        water,
        strip.speed_m_s,
        ROLL_DAMPING_RATIO,
    )?;
    def.viscous_damping = strip.viscous_damping;
    Ok(def)
}

fn ships() -> Result<Ships> {
    let [s0, s1] = SPEEDS_KN.map(|kn| strip_ship(kn * KNOTS));
    let (s0, s1) = (s0?, s1?);
    let (b0, b1) = (bem_ship(&s0)?, bem_ship(&s1)?);
    Ok(Ships {
        strip: [fitted(s0)?, fitted(s1)?],
        bem: [fitted(b0)?, fitted(b1)?],
    })
}

/// One wing at one speed and heading.
#[derive(Debug, Clone, Copy)]
struct Case {
    wing: LinearWing,
    /// Index into `SPEEDS_KN`.
    speed: usize,
    beta_deg: f64,
}

/// Horizontal wing at 10.6 and 12.9 kn in head seas; wing-keel at 10.6 kn, 150 and 90 deg.
fn cases() -> [Case; 4] {
    let (h, v) = (LinearWing::seed_horizontal(), LinearWing::seed_vertical());
    [
        Case {
            wing: h,
            speed: 0,
            beta_deg: 180.0,
        },
        Case {
            wing: h,
            speed: 1,
            beta_deg: 180.0,
        },
        Case {
            wing: v,
            speed: 0,
            beta_deg: 150.0,
        },
        Case {
            wing: v,
            speed: 0,
            beta_deg: 90.0,
        },
    ]
}

/// The seed wing's time-domain planform: the seed's horizontal wing (sweep 9.4 deg, pivot c/4),
/// or the wing-keel as the FMU's foil[2] (sweep 1.6 deg, pivot c/3).
fn planform(wing: &LinearWing) -> Planform {
    let base = Planform {
        span_m: wing.span_m,
        chord_root_m: wing.chord_root_m,
        chord_tip_m: wing.chord_tip_m,
        ..Planform::seed_horizontal()
    };
    match wing.arrangement {
        WingArrangement::Horizontal => base,
        WingArrangement::Vertical => Planform {
            arrangement: Arrangement::Vertical,
            sweep_rad: 1.6f64.to_radians(),
            pivot_fraction: wing.pivot_chord_fraction,
            ..base
        },
    }
}

/// Spanwise strips of both domains (the time-domain planform's).
fn strips() -> usize {
    Planform::seed_horizontal().strips
}

/// The active rule of the default: theta_rel = w phi with the wave term, hull reference.
fn active_rule(wing: &LinearWing) -> FoilPitch {
    FoilPitch::Active {
        w: wing.pitch_control_w,
        wave_corrected: true,
        reference: PitchReference::Hull,
    }
}

// ---------------------------------------------------------------------------------------------
// Rows of the walk
// ---------------------------------------------------------------------------------------------

/// The model of one row.
#[derive(Debug, Clone, Copy)]
enum Model {
    /// Linear frequency domain (`foil_linear`) on the strip-theory ship.
    Frequency(LinearFoilOptions),
    /// Time domain (`Ship::with_foils`).
    Time(TimeModel),
}

/// A time-domain row: foil options, the rotation terms of the held pitch, the hull's
/// hydrodynamics, and the scale of the sea (amplitudes times it, the same frequencies and
/// phases; thrust is divided by its square, rms values by it).
#[derive(Debug, Clone, Copy)]
struct TimeModel {
    foil: FoilOptions,
    rotation_terms: bool,
    hydro: Hydro,
    sea_scale: f64,
}

/// A computed check printed under a row's explanation.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Check {
    None,
    /// Against the frequency-domain base row: the induced drag the time domain adds, and
    /// the rms motion and angle of attack.
    LinearLimit,
    /// Share of the time the wing's root is within a quarter chord of the surface, and with
    /// |alpha| beyond 12 deg.
    Amplitude,
    /// Reduced frequency w_e c/(2U) at the spectral peak, mean chord.
    ReducedFrequency,
    /// Share of the time with |alpha| beyond 12 deg.
    Stall,
    /// The wing's calm-water profile drag q S C_D0(Re).
    ProfileDrag,
    /// The Wagner step: the same step in the frequency domain (thrust of `exact` minus that of
    /// `quasi_steady`), and Garrick's wake loss of `quasi_steady`'s angles.
    Wagner {
        exact: usize,
        quasi_steady: usize,
    },
}

struct Row {
    label: &'static str,
    model: Model,
    /// The row this one changes (0-based); None for the first.
    base: Option<usize>,
    /// The physics of the difference to `base`: horizontal wing, wing-keel.
    why_horizontal: &'static str,
    why_keel: &'static str,
    check: Check,
}

/// The time domain's linear limit: quasi-steady circulation, no stall, drag or free surface
/// (the 3D factor and with it the induced drag stay).
fn linear_limit() -> FoilOptions {
    FoilOptions {
        circulation: Circulation::QuasiSteady,
        stall: false,
        free_surface: false,
        viscous_drag: false,
        dynamic_stall: DynamicStall::Off,
        ..FoilOptions::default()
    }
}

impl Row {
    fn with_check(self, check: Check) -> Self {
        Self { check, ..self }
    }
}

/// A row of the walk, without a check.
fn row(label: &'static str, model: Model, base: Option<usize>, why: [&'static str; 2]) -> Row {
    Row {
        label,
        model,
        base,
        why_horizontal: why[0],
        why_keel: why[1],
        check: Check::None,
    }
}

/// A time-domain row on the strip-theory ship in the full sea.
fn time(foil: FoilOptions, rotation_terms: bool) -> Model {
    Model::Time(TimeModel::strip(foil, rotation_terms))
}

impl TimeModel {
    /// On the strip-theory ship in the full sea.
    fn strip(foil: FoilOptions, rotation_terms: bool) -> Self {
        Self {
            foil,
            rotation_terms,
            hydro: Hydro::Strip,
            sea_scale: 1.0,
        }
    }
}

/// The foil options along the time-domain part of the walk, each one step further; the last
/// is checked to be `FoilOptions::default()`.
struct TimeSteps {
    unsteady: FoilOptions,
    stall: FoilOptions,
    free_surface: FoilOptions,
    drag: FoilOptions,
    default: FoilOptions,
}

fn time_steps() -> Result<TimeSteps> {
    let unsteady = FoilOptions {
        circulation: Circulation::Unsteady,
        ..linear_limit()
    };
    let stall = FoilOptions {
        stall: true,
        ..unsteady
    };
    let free_surface = FoilOptions {
        free_surface: true,
        ..stall
    };
    let drag = FoilOptions {
        viscous_drag: true,
        ..free_surface
    };
    let default = FoilOptions {
        dynamic_stall: DynamicStall::HGM_DEFAULT,
        ..drag
    };
    if default != FoilOptions::default() {
        return Err(ModelError::InvalidInput {
            name: "headline walk".into(),
            reason: format!(
                "its last step {default:?} is not FoilOptions::default() {:?}",
                FoilOptions::default()
            ),
        });
    }
    Ok(TimeSteps {
        unsteady,
        stall,
        free_surface,
        drag,
        default,
    })
}

/// The walk, one modelling step per row: the frequency-domain rows 1-5, then the time-domain
/// rows 6-14 (`base` indices count over both).
fn rows() -> Result<Vec<Row>> {
    let mut rows = frequency_rows();
    rows.extend(time_rows(&time_steps()?));
    Ok(rows)
}

/// Rows 1-5: the linear frequency domain on the strip-theory ship.
fn frequency_rows() -> Vec<Row> {
    let HeadlineSteps {
        seed,
        absolute,
        wave_added_mass: wave_am,
        local_chord,
        exact,
    } = LinearFoilOptions::headline_steps(strips());
    vec![
        row(
            "FD seed: C=S=1, root-chord a33, hull ref",
            Model::Frequency(seed),
            None,
            [
                "The seed's linear model (eqs. 13-23) on FoilHull's strip-theory ship: lift \
                 K alpha with alpha = -xi5 + (1 - w) eps, C = S = 1, the root-chord added mass, \
                 and thrust T = L eps averaged over the spectrum.",
                "The seed's linear model of the wing-keel (eqs. 24-35): lift from alpha = \
                 (1 - w) eps, eps = (v - d/dt(sway - (z - zG) roll))/U, C = S = 1, and thrust \
                 T = L eps averaged over the spectrum.",
            ],
        ),
        row(
            "  FD, absolute pitch ref (eq. 3 literal)",
            Model::Frequency(absolute),
            Some(0),
            [
                "Holding the wing's angle against the horizon (eq. 3 read literally) takes the \
                 ship's pitch out of alpha = (1 - w) eps: with the hull reference the bow-down \
                 pitch, which in waves longer than the ship follows the wave slope, cancels part \
                 of the inflow angle and turns the thrust of those waves negative \
                 (-K w (kA)^2/2), so this reading gains about a third.",
                "A vertical foil is turned only by yaw, which neither model has, so the \
                 reference of its rule changes nothing.",
            ],
        ),
        row(
            "FD + wave added mass m_a dv/dt",
            Model::Frequency(wave_am),
            Some(0),
            [
                "Adds the non-circulatory force m_a dv/dt of the orbital acceleration on the \
                 wing's added mass (foil-notes section 2, as the time domain has it); it is in \
                 quadrature with the wave's own inflow angle, so it makes thrust only with the \
                 motion part of eps: a small gain.",
                "The same added-mass force of the transverse orbital acceleration slightly \
                 reduces the roll (rms roll) and with it the keel's inflow angle and thrust.",
            ],
        ),
        row(
            "FD + local chord in the added mass",
            Model::Frequency(local_chord),
            Some(2),
            [
                "Each strip's own chord in the added mass pi rho (c/2)^2 AR/(AR+2) instead of \
                 the root chord of eq. 18a makes the tapered wing's added mass smaller, but it is \
                 far below the ship's heave inertia, so motions and thrust hardly move.",
                "Local chords in the keel's added mass: smaller on the tapered keel, negligible \
                 against the ship's sway and roll inertia.",
            ],
        ),
        row(
            "  FD + Theodorsen C(k), Sears S(k)",
            Model::Frequency(exact),
            Some(3),
            [
                "Theodorsen's C(k) on the motion and Sears' S(k) on the wave inflow (eq. 17) at \
                 small k = w_e c/(2U) (check) make the circulatory lift smaller and later than the \
                 angle of attack, so less of it is in phase with the inflow angle that tilts it \
                 forward; the loss is smaller at 12.9 kn, where k is lower.",
                "The same smaller and later circulatory lift of C(k) and S(k) for the keel.",
            ],
        )
        .with_check(Check::ReducedFrequency),
    ]
}

/// Rows 6-14: the time domain, from its linear limit to FoilHull's default, and a variant.
fn time_rows(t: &TimeSteps) -> Vec<Row> {
    let small_sea = TimeModel {
        sea_scale: SMALL_SEA,
        ..TimeModel::strip(linear_limit(), false)
    };
    let bem = TimeModel {
        hydro: Hydro::Bem,
        ..TimeModel::strip(t.default, true)
    };
    vec![
        row(
            "TD linear limit, sea x 0.01 (Hs 5 cm)",
            Model::Time(small_sea),
            Some(3),
            [
                "The time domain with the linear theory's options in the same sea scaled to 1 % \
                 (linear; thrust x 1e4, rms x 100) matches row 4 once its induced drag is added \
                 back (check): the time-domain foil tilts the lift of its 3D factor AR/(AR+2) \
                 back by the trailing vortices' downwash, a drag C_L^2/(pi AR) of the same \
                 second order as the thrust that eq. 23 leaves out; the rms differences are the \
                 one 600 s realisation against the spectral integral.",
                "The keel in the 1 % sea: again row 4 less the induced drag C_L^2/(pi AR) of the \
                 finite span (check), which the linear theory leaves out.",
            ],
        )
        .with_check(Check::LinearLimit),
        row(
            "TD linear limit in the full sea",
            time(linear_limit(), false),
            Some(5),
            [
                "At the full Hs 5 m the nonlinear kinematics (atan of the inflow, the orbital \
                 surge in the inflow speed, the rule's atan) lower rms alpha a little, but with \
                 the lift scaled by the true inflow speed squared and the wing at 3.6 m rarely \
                 near the surface (check), the amplitude alone changes the thrust little.",
                "At full amplitude the keel stays far below stall and its root 2.8 m down \
                 (check): the nonlinear kinematics change nothing that matters.",
            ],
        )
        .with_check(Check::Amplitude),
        row(
            "TD + Wagner lag",
            time(t.unsteady, false),
            Some(6),
            [
                "Wagner lag states (the Jones fit of C(k)) build the circulation up over chords \
                 of travel, so the lift is smaller and later, and as it acts normal to the lagged \
                 effective inflow (foil-notes section 7) it is also tilted back by alpha - C \
                 alpha: Garrick's energy shed into the wake, (1/2) K |alpha|^2 (F - |C|^2), which \
                 T = L eps with C(k) (row 5) does not have: row 5's loss plus Garrick's term \
                 (check) is about this step.",
                "The same lag for the keel: smaller, later lift, tilted back with the lagged \
                 inflow, a similar fractional loss at both headings.",
            ],
        )
        .with_check(Check::Wagner {
            exact: 4,
            quasi_steady: 3,
        }),
        row(
            "TD + rotation terms (pitch rate)",
            time(t.unsteady, true),
            Some(7),
            [
                "The wing's own rotation (the rule's pitch rate and the ship's), which the linear \
                 theory neglects, enters the 3/4-chord downwash as (c/2) dtheta/dt (pivot at c/4) \
                 and the added-mass force as U dtheta/dt; at the rule's phase the rate term \
                 partly opposes the angle of attack (smaller rms alpha), so the lift that makes \
                 thrust drops.",
                "The keel has no yaw, so only the rule's own pitch rate (w times the inflow \
                 angle's rate) rotates it, at a small reduced frequency: a small change.",
            ],
        ),
        row(
            "TD + static stall",
            time(t.stall, true),
            Some(8),
            [
                "The smooth polar (attached fraction a logistic step at 15 deg, width 1.5 deg, \
                 separating some flow well below it, check; C_L max ~1.2) takes lift off the \
                 large angles, the instants of largest thrust (T ~ L eps); after the lag and \
                 the rotation terms those angles are rare (check), and rarer at 12.9 kn, so the \
                 loss is small.",
                "The keel's span-mean alpha stays below 12 deg (check), but the smooth polar \
                 already separates a few percent of the flow at 8-10 deg (check), so beam seas, with the \
                 larger angles, lose some lift; the keel then damps roll less (rms roll up).",
            ],
        )
        .with_check(Check::Stall),
        row(
            "TD + free-surface factor",
            time(t.free_surface, true),
            Some(9),
            [
                "The linear steady theory of a foil under the free surface (free_surface: the \
                 lift ratio at the strip's submergence and depth Froude number U/sqrt(g h)) is \
                 0.92-0.96 at the wing's 3.6 m and 10.6 kn (h/c 3.6-7, Fn_h 0.9: the steady \
                 waves it makes reduce its lift) and lower still when heave brings it nearer \
                 the surface, where Fn_h approaches the theory's minimum near 1.5: the lift, and \
                 with it the thrust, fall by several percent.",
                "The factor is the theory of a horizontal foil beneath the surface; the keel's \
                 lift is horizontal, so it is not applied to it (only emergence, and the keel's \
                 root is 2.8 m down): no change.",
            ],
        ),
        row(
            "TD + profile drag",
            time(t.drag, true),
            Some(10),
            [
                "The section's profile drag C_D0 = 2 C_f(Re)(1 + 2 t/c + 60 (t/c)^4) (smooth \
                 plate friction line: ITTC-57 behind a laminar run, with form factor) pulls \
                 straight back at every instant, in calm water too (check), the waves' extra \
                 inflow speed adding to it.",
                "The keel's profile drag is about its calm-water value (check), which at 150 deg \
                 cancels the keel's whole thrust.",
            ],
        )
        .with_check(Check::ProfileDrag),
        row(
            "TD + dynamic stall (HGM) = default",
            time(t.default, true),
            Some(11),
            [
                "Hansen-Gaunaa-Madsen dynamic stall delays the pressure (t_p 1.7) and the \
                 separation (t_f 3) by a few reduced times, ~0.1-0.2 s against an encounter \
                 period of ~8 s, so the short alpha peaks beyond stall keep more attached lift: \
                 it recovers part of the small stall loss. It is in the default because it \
                 matches the flapping-foil experiments better (flapping_experiments); this row \
                 is FoilOptions::default().",
                "The same delayed separation on the keel's larger angles in beam seas; this row \
                 is FoilHull's default.",
            ],
        ),
        row(
            "  default, hull from the BEM database",
            Model::Time(bem),
            Some(12),
            [
                "The project's Capytaine database (3D panels at zero speed, STF speed terms at U) \
                 gives less pitch and heave in head seas than strip theory - its zero-speed \
                 excitation lacks the forward-speed terms of the diffraction moments \
                 (tests/capytaine_at_speed.rs) - so the wing 15 m forward moves less through \
                 the water and the thrust, quadratic in that motion, falls.",
                "BEM roll is smaller at 150 deg (less inflow at the keel, less thrust) and the \
                 same in beam seas (no change).",
            ],
        ),
    ]
}

// ---------------------------------------------------------------------------------------------
// Statistics
// ---------------------------------------------------------------------------------------------

/// Statistics of one wing in the sea.
#[derive(Debug, Clone, Copy, Default)]
struct Stats {
    thrust_kp: f64,
    /// rms of sway (m), heave (m), roll (rad), pitch (rad).
    rms: [f64; 4],
    /// rms of the span-mean angle of attack (rad).
    alpha_rms_rad: f64,
    /// Time domain: mean induced drag C_L^2/(pi AR) estimated from the lift, L^2/(q S pi AR)
    /// (kp); 0 in the frequency domain, which has none.
    induced_drag_kp: f64,
    /// Frequency domain: Garrick's wake loss of the row's angles of attack under a Wagner-lagged
    /// circulation (kp), see `garrick_wake_loss`.
    garrick_wake_kp: f64,
    /// Time domain: share of the time the root pivot is less than a quarter root chord below
    /// the instantaneous surface (the root strip then loses lift, `foil::wetted_fraction`),
    /// and share with the span-mean |alpha| beyond `NEAR_STALL_DEG`.
    surface_share: f64,
    near_stall_share: f64,
    /// Time domain: the worst unconverged foil coupling (relative change), if any.
    coupling_residual: Option<f64>,
}

/// Angle of attack near the polar's stall (15 deg, width 1.5 deg: 12 % separated at 12 deg).
const NEAR_STALL_DEG: f64 = 12.0;

/// The frequencies of the spectral integrals: the band of the time-domain discretisation.
fn spectral_grid() -> Vec<f64> {
    let (lo, hi) = SEA.band();
    let n = SPECTRAL_POINTS;
    (0..n)
        .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
        .collect()
}

/// Trapezoid rule of samples f(w) over `omegas`.
fn trapezoid(omegas: &[f64], f: &[f64]) -> f64 {
    omegas
        .windows(2)
        .zip(f.windows(2))
        .map(|(w, v)| 0.5 * (w[1] - w[0]) * (v[0] + v[1]))
        .sum()
}

/// Normal displacement per unit ship dof (sway, heave, roll, pitch) at a wing point, as
/// `foil_linear`: horizontal (0, 1, y, -(x - xG)), vertical (1, 0, -(z - zG), 0).
fn mode_shape(def: &ShipDefinition, wing: &LinearWing, [x, y, z]: [f64; 3]) -> [f64; 4] {
    let (xg, zg) = (def.hull.mass.xg_m, def.hull.mass.zg_m);
    match wing.arrangement {
        WingArrangement::Horizontal => [0.0, 1.0, y, -(x - xg)],
        WingArrangement::Vertical => [1.0, 0.0, -(z - zg), 0.0],
    }
}

/// Deep-water orbital velocity normal to the wing per unit wave amplitude at a point (phasor at
/// e^{i w t}, elevation at the origin): vertical i w e^{kz} e^{-ik(x cos b + y sin b)} for a
/// horizontal wing, sin(b) w e^{kz} e^{-ik(...)} to port for a vertical one (seed eqs. 10, 25).
fn orbital_velocity(wing: &LinearWing, omega: f64, k: f64, beta: f64, p: [f64; 3]) -> Complex64 {
    let [x, y, z] = p;
    let phase = Complex64::from_polar(
        (k * z.min(0.0)).exp(),
        -k * (x * beta.cos() + y * beta.sin()),
    );
    match wing.arrangement {
        WingArrangement::Horizontal => Complex64::new(0.0, omega) * phase,
        WingArrangement::Vertical => phase * (omega * beta.sin()),
    }
}

/// Strip centres (point, chord) of the linear wing, and its reference point (the pivot of a
/// horizontal wing, the midspan of a vertical one), as `foil_linear` cuts it.
fn strip_points(wing: &LinearWing, n: usize) -> (Vec<([f64; 3], f64)>, [f64; 3]) {
    let ds = wing.span_m / n as f64;
    let chord = |eta: f64| wing.chord_root_m + (wing.chord_tip_m - wing.chord_root_m) * eta;
    let points = (0..n)
        .map(|i| {
            let s = (i as f64 + 0.5) * ds;
            match wing.arrangement {
                WingArrangement::Horizontal => {
                    let y = wing.y_m - 0.5 * wing.span_m + s;
                    let eta = 2.0 * (y - wing.y_m).abs() / wing.span_m;
                    ([wing.x_m, y, wing.z_m], chord(eta))
                }
                WingArrangement::Vertical => {
                    ([wing.x_m, wing.y_m, wing.z_m - s], chord(s / wing.span_m))
                }
            }
        })
        .collect();
    let reference = match wing.arrangement {
        WingArrangement::Horizontal => [wing.x_m, wing.y_m, wing.z_m],
        WingArrangement::Vertical => [wing.x_m, wing.y_m, wing.z_m - 0.5 * wing.span_m],
    };
    (points, reference)
}

/// Angle of attack of one strip per unit wave amplitude at one frequency: its chord, the
/// motion and wave parts (`foil_linear` module doc).
#[derive(Debug, Clone, Copy)]
struct StripAngle {
    chord_m: f64,
    width_m: f64,
    motion: Complex64,
    wave: Complex64,
}

/// The strips' angles of attack at one frequency and its encounter frequency |w_e|.
struct StripAngles {
    omega_e: f64,
    strips: Vec<StripAngle>,
}

/// alpha(s) = g . xi + eps(s) - w eps(ref) on each strip from the RAO with the wing
/// (`foil_linear` module doc), eps = (v - i w_e phi . xi)/U, g . xi = -xi5 for the
/// hull-referenced horizontal wing, 0 otherwise; motion and wave parts apart.
fn strip_angles(
    def: &ShipDefinition,
    wing: &LinearWing,
    options: &LinearFoilOptions,
    omega: f64,
    beta: f64,
) -> Result<StripAngles> {
    let r = rao_with_wings(def, &[*wing], options, omega, beta)?.rao;
    let (u, we) = (def.speed_m_s, r.omega_encounter.abs());
    let conjugate = r.omega_encounter < 0.0;
    let xi = r.motion;
    let wave = |p: [f64; 3]| {
        let v = orbital_velocity(wing, omega, r.wavenumber, beta, p) / u;
        if conjugate {
            v.conj()
        } else {
            v
        }
    };
    let motion = |p: [f64; 3]| {
        let phi = mode_shape(def, wing, p);
        let h: Complex64 = (0..4).map(|i| xi[i] * phi[i]).sum();
        -Complex64::new(0.0, we) * h / u
    };
    let incidence = match (wing.arrangement, options.pitch_reference) {
        (WingArrangement::Horizontal, PitchReference::Hull) => -xi[PITCH],
        _ => Complex64::new(0.0, 0.0),
    };
    let w = wing.pitch_control_w;
    let (points, reference) = strip_points(wing, options.strips);
    let width_m = wing.span_m / points.len() as f64;
    let strips = points
        .iter()
        .map(|&(p, chord_m)| StripAngle {
            chord_m,
            width_m,
            motion: incidence + motion(p) - w * motion(reference),
            wave: wave(p) - w * wave(reference),
        })
        .collect();
    Ok(StripAngles {
        omega_e: we,
        strips,
    })
}

/// Theodorsen's C(k) and Sears' S(k) of a strip at k = w_e c/(2U) (seed eq. 17).
fn lift_functions(angles: &StripAngles, strip: &StripAngle, u: f64) -> Result<[Complex64; 2]> {
    let k = angles.omega_e * strip.chord_m / (2.0 * u);
    Ok([theodorsen(k)?, sears(k)?])
}

/// Span-mean angle of attack; with Theodorsen/Sears the effective angle
/// C(k) alpha_motion + S(k) alpha_wave.
fn span_mean_angle(angles: &StripAngles, options: &LinearFoilOptions, u: f64) -> Result<Complex64> {
    let mut sum = Complex64::new(0.0, 0.0);
    for s in &angles.strips {
        sum += match options.unsteady {
            UnsteadyModel::Exact => {
                let [c, sk] = lift_functions(angles, s, u)?;
                c * s.motion + sk * s.wave
            }
            _ => s.motion + s.wave,
        };
    }
    Ok(sum / angles.strips.len().max(1) as f64)
}

/// Garrick's wake loss of these angles under a lagged circulation (the time domain's Wagner
/// path lags motion and wave alike): the lift normal to the effective inflow C alpha costs
/// (1/2) K |alpha|^2 (F - |C|^2) per unit amplitude squared, C = F + iG, summed over the
/// strips, K = pi rho U^2 c ds chi AR/(AR + 2) (N per rad^2, i.e. N/m^2 here).
fn garrick_wake_loss(angles: &StripAngles, wing: &LinearWing, def: &ShipDefinition) -> Result<f64> {
    let (rho, u) = (def.water.density_kg_m3, def.speed_m_s);
    let mut loss = 0.0;
    for s in &angles.strips {
        let [c, _] = lift_functions(angles, s, u)?;
        let slope = PI * rho * u * u * s.chord_m * s.width_m * wing.finite_span_factor();
        loss += 0.5 * slope * (s.motion + s.wave).norm_sqr() * (c.re - c.norm_sqr());
    }
    Ok(loss)
}

/// Frequency-domain statistics: linear mean thrust int 2 T1 S dw and motion variances
/// (`sea_statistics`), the variance of the span-mean angle of attack, and Garrick's wake loss
/// int 2 W1 S dw of these angles.
fn frequency_domain(
    def: &ShipDefinition,
    case: &Case,
    options: &LinearFoilOptions,
) -> Result<Stats> {
    if !def.water.depth_m.is_infinite() {
        return Err(ModelError::InvalidInput {
            name: "water.depth".into(),
            reason: "the angle-of-attack statistics here are for deep water".into(),
        });
    }
    let omegas = spectral_grid();
    let beta = case.beta_deg.to_radians();
    let density = SEA.density_fn();
    let st = sea_statistics(def, &[case.wing], options, &density, beta, &omegas)?;
    let (mut alpha, mut wake) = (Vec::new(), Vec::new());
    for &w in &omegas {
        let angles = strip_angles(def, &case.wing, options, w, beta)?;
        let s = density(w);
        alpha.push(span_mean_angle(&angles, options, def.speed_m_s)?.norm_sqr() * s);
        wake.push(2.0 * garrick_wake_loss(&angles, &case.wing, def)? * s);
    }
    Ok(Stats {
        thrust_kp: st.wings[0].mean_thrust_n / KP,
        rms: st.variance.map(f64::sqrt),
        alpha_rms_rad: trapezoid(&omegas, &alpha).sqrt(),
        garrick_wake_kp: trapezoid(&omegas, &wake) / KP,
        ..Stats::default()
    })
}

/// Running mean and variance of a signal.
#[derive(Debug, Clone, Copy, Default)]
struct Moments {
    n: f64,
    sum: f64,
    sum_sq: f64,
}

impl Moments {
    fn push(&mut self, v: f64) {
        self.n += 1.0;
        self.sum += v;
        self.sum_sq += v * v;
    }

    fn mean(&self) -> f64 {
        self.sum / self.n.max(1.0)
    }

    fn rms_about_mean(&self) -> f64 {
        (self.sum_sq / self.n.max(1.0) - self.mean().powi(2))
            .max(0.0)
            .sqrt()
    }
}

/// The same Bretschneider realisation for every time-domain row, its amplitudes times `scale`.
fn sea(def: &ShipDefinition, beta_deg: f64, scale: f64) -> Result<WaveField> {
    let Spectrum::Bretschneider { hs_m, tp_s } = SEA else {
        return Err(ModelError::InvalidInput {
            name: "headline sea".into(),
            reason: "a Bretschneider spectrum is expected".into(),
        });
    };
    let sea = SeaState::LongCrested {
        spectrum: Spectrum::Bretschneider {
            hs_m: hs_m * scale,
            tp_s,
        },
        heading_rad: beta_deg.to_radians(),
        components: COMPONENTS,
        seed: SEA_SEED,
    };
    WaveField::new(&sea, &def.water, def.speed_m_s, RAMP_S)
}

/// Running sums of the time-domain samples.
#[derive(Debug, Clone, Copy, Default)]
struct Samples {
    motion: [Moments; 4],
    alpha: Moments,
    induced_drag: Moments,
    near_surface: Moments,
    near_stall: Moments,
}

/// Time-domain statistics of the seed wing over `WINDOW_S` after `START_UP_S`: the running
/// mean thrust, rms motions and angle of attack about their means, the induced-drag estimate
/// L^2/(q S pi AR) (q = rho U^2/2) and the shares near the surface and near stall.
fn time_domain(ship: &Hydrodynamic, case: &Case, model: &TimeModel) -> Result<Stats> {
    let (def, wing) = (&ship.def, &case.wing);
    let ship_foil = ShipFoil {
        foil: Foil::naca0012(planform(wing), model.foil)?,
        pivot_m: [wing.x_m, wing.y_m, wing.z_m],
        pitch: active_rule(wing),
        rotation_terms: model.rotation_terms,
    };
    let geometry = ship_foil.foil.geometry.clone();
    let waves = sea(def, case.beta_deg, model.sea_scale)?;
    let options = TimeDomainOptions::default();
    let mut s = Ship::with_foils(def, &ship.radiation, waves, options, vec![ship_foil])?;
    s.advance(START_UP_S)?;
    s.reset_foil_averages();
    let q_s = 0.5 * def.water.density_kg_m3 * def.speed_m_s.powi(2) * geometry.area_m2;
    let x_rel_g = wing.x_m - def.hull.mass.xg_m;
    let quarter_chord = 0.25 * wing.chord_root_m;
    let mut sums = Samples::default();
    let samples = (WINDOW_S / SAMPLE_S).round() as usize;
    for _ in 0..samples {
        s.advance(SAMPLE_S)?;
        let x = s.displacement();
        for (m, v) in sums.motion.iter_mut().zip(x) {
            m.push(v);
        }
        let out = first_foil(&s)?;
        sums.alpha.push(out.angle_of_attack_rad);
        let lift = out.lift_n;
        sums.induced_drag
            .push(lift * lift / (q_s * PI * geometry.aspect_ratio));
        // Root pivot depth below the surface at its mean position (as the foil sees it).
        let z_root =
            wing.z_m + vertical_displacement(x[HEAVE], x[ROLL], x[PITCH], x_rel_g, wing.y_m);
        let depth = s.wave_elevation(wing.x_m, wing.y_m) - z_root;
        sums.near_surface
            .push(f64::from(u8::from(depth < quarter_chord)));
        let near_stall = out.angle_of_attack_rad.abs() > NEAR_STALL_DEG.to_radians();
        sums.near_stall.push(f64::from(u8::from(near_stall)));
    }
    let k = model.sea_scale;
    Ok(Stats {
        thrust_kp: first_foil(&s)?.mean_thrust_n / KP / (k * k),
        rms: sums.motion.map(|m| m.rms_about_mean() / k),
        alpha_rms_rad: sums.alpha.rms_about_mean() / k,
        induced_drag_kp: sums.induced_drag.mean() / KP / (k * k),
        surface_share: sums.near_surface.mean(),
        near_stall_share: sums.near_stall.mean(),
        coupling_residual: s.take_coupling_residual().map(|r| r.relative_change),
        garrick_wake_kp: 0.0,
    })
}

fn first_foil(s: &Ship) -> Result<foilhull_model::ship::ShipFoilOutput> {
    s.foil_outputs()?
        .first()
        .copied()
        .ok_or_else(|| ModelError::Numerical {
            what: "headline".into(),
            reason: "the ship has no foil".into(),
        })
}

/// Every row for every case: the frequency-domain rows here, the time-domain runs shared by
/// `THREADS` workers. results[row][case].
fn evaluate(rows: &[Row], ships: &Ships) -> Result<Vec<[Stats; 4]>> {
    let cases = cases();
    let mut results = vec![[Stats::default(); 4]; rows.len()];
    let mut jobs = Vec::new();
    for (r, row) in rows.iter().enumerate() {
        for (c, case) in cases.iter().enumerate() {
            match row.model {
                Model::Frequency(options) => {
                    let def = &ships.strip[case.speed].def;
                    results[r][c] = frequency_domain(def, case, &options)?;
                }
                Model::Time(_) => jobs.push((r, c)),
            }
        }
    }
    let next = AtomicUsize::new(0);
    let run = || -> Vec<((usize, usize), Result<Stats>)> {
        let mut done = Vec::new();
        while let Some(&(r, c)) = jobs.get(next.fetch_add(1, Ordering::Relaxed)) {
            if let Model::Time(model) = &rows[r].model {
                let case = &cases[c];
                let ship = ships.get(model.hydro, case.speed);
                done.push(((r, c), time_domain(ship, case, model)));
            }
        }
        done
    };
    let finished: Vec<_> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..THREADS).map(|_| scope.spawn(run)).collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap_or_default())
            .collect()
    });
    if finished.len() != jobs.len() {
        return Err(ModelError::Numerical {
            what: "headline".into(),
            reason: format!(
                "{} of {} time-domain runs finished",
                finished.len(),
                jobs.len()
            ),
        });
    }
    for ((r, c), stats) in finished {
        results[r][c] = stats?;
    }
    Ok(results)
}

// ---------------------------------------------------------------------------------------------
// Printing
// ---------------------------------------------------------------------------------------------

/// `text` wrapped at `width` columns, each line indented by `indent` spaces.
fn wrapped(text: &str, indent: usize, width: usize) -> String {
    let mut lines = vec![String::new()];
    for word in text.split_whitespace() {
        let line = lines.last_mut().map_or(0, |l| l.len());
        if line > 0 && indent + line + 1 + word.len() > width {
            lines.push(String::new());
        }
        if let Some(l) = lines.last_mut() {
            if !l.is_empty() {
                l.push(' ');
            }
            l.push_str(word);
        }
    }
    lines
        .iter()
        .map(|l| format!("{:indent$}{l}", ""))
        .collect::<Vec<_>>()
        .join("\n")
}

fn difference(value: f64, base: Option<f64>) -> String {
    base.map_or_else(
        || "     base".to_string(),
        |b| format!("{:+9.0}", value - b),
    )
}

fn base_label(row: &Row) -> String {
    row.base
        .map_or_else(|| "    ".to_string(), |b| format!("vs{:>2}", b + 1))
}

fn coupling_notes(results: &[[Stats; 4]], rows: &[Row]) {
    for (row, stats) in rows.iter().zip(results) {
        for (case, s) in cases().iter().zip(stats) {
            if let Some(r) = s.coupling_residual {
                println!(
                    "  note: row '{}' ({} deg, {} kn) had an unconverged foil coupling \
                     (relative change {r:.1e})",
                    row.label.trim(),
                    case.beta_deg,
                    SPEEDS_KN[case.speed]
                );
            }
        }
    }
}

/// Which columns of a walk: the horizontal wing's two speeds or the keel's two headings.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Walk {
    Horizontal,
    Keel,
}

impl Walk {
    fn cases(self) -> [usize; 2] {
        match self {
            Walk::Horizontal => [0, 1],
            Walk::Keel => [2, 3],
        }
    }

    fn why(self, row: &Row) -> &'static str {
        match self {
            Walk::Horizontal => row.why_horizontal,
            Walk::Keel => row.why_keel,
        }
    }

    /// The dof whose rms the check lines compare.
    fn dof(self) -> (usize, &'static str) {
        match self {
            Walk::Horizontal => (HEAVE, "heave"),
            Walk::Keel => (ROLL, "roll"),
        }
    }
}

/// Name of case `c` in the check lines.
fn case_name(c: usize) -> String {
    let case = cases()[c];
    format!("{} kn {} deg", SPEEDS_KN[case.speed], case.beta_deg)
}

/// The computed check of `row` (index `i`) for the `walk`'s two cases, if it has one.
fn check_line(rows: &[Row], results: &[[Stats; 4]], i: usize, walk: Walk) -> Option<String> {
    let row = &rows[i];
    let (td, base) = (&results[i], results[row.base?]);
    let (dof, name) = walk.dof();
    let part = |c: usize| -> Option<String> {
        let (t, b) = (td[c], base[c]);
        match row.check {
            Check::None => None,
            Check::LinearLimit => Some(format!(
                "{}: induced drag {:.0} kp, thrust + it {:.0} kp vs {:.0} kp; rms {name} {:+.1} %, \
                 alpha {:+.1} %",
                case_name(c),
                t.induced_drag_kp,
                t.thrust_kp + t.induced_drag_kp,
                b.thrust_kp,
                100.0 * (t.rms[dof] / b.rms[dof] - 1.0),
                100.0 * (t.alpha_rms_rad / b.alpha_rms_rad - 1.0),
            )),
            Check::Amplitude => Some(format!(
                "{}: root within c/4 of the surface {:.1} % of the time, |alpha| > {NEAR_STALL_DEG} \
                 deg {:.1} %",
                case_name(c),
                100.0 * t.surface_share,
                100.0 * t.near_stall_share,
            )),
            Check::ReducedFrequency => Some(format!(
                "{}: k = w_e c/(2U) at the spectral peak, mean chord: {:.3}",
                case_name(c),
                peak_reduced_frequency(&cases()[c])
            )),
            Check::Stall => Some(format!(
                "{}: |alpha| > {NEAR_STALL_DEG} deg {:.1} % of the time",
                case_name(c),
                100.0 * t.near_stall_share,
            )),
            Check::Wagner {
                exact,
                quasi_steady,
            } => Some(format!(
                "{}: frequency domain row {} - row {} = {:+.0} kp, and Garrick's wake loss \
                 (F - |C|^2) of row {}'s angles {:.0} kp",
                case_name(c),
                exact + 1,
                quasi_steady + 1,
                results[exact][c].thrust_kp - results[quasi_steady][c].thrust_kp,
                quasi_steady + 1,
                results[quasi_steady][c].garrick_wake_kp
            )),
            Check::ProfileDrag => {
                let wing = cases()[c].wing;
                let u = SPEEDS_KN[cases()[c].speed] * KNOTS;
                let re = u * mean_chord(&wing) / SEA_WATER_KINEMATIC_VISCOSITY;
                Some(format!(
                    "{}: C_D0 = {:.4} at Re = {re:.1e} (mean chord), calm-water profile drag \
                     q S C_D0(Re) = {:.0} kp",
                    case_name(c),
                    StaticPolar::naca0012().profile_drag(re),
                    calm_water_profile_drag_n(&wing, u).ok()? / KP
                ))
            }
        }
    };
    let mut parts: Vec<String> = walk.cases().iter().filter_map(|&c| part(c)).collect();
    if row.check == Check::Stall {
        parts.push(separated_fractions());
    }
    (!parts.is_empty()).then(|| format!("[check] {}", parts.join("; ")))
}

/// Mean chord S / span of a wing (m).
fn mean_chord(wing: &LinearWing) -> f64 {
    wing.area_m2() / wing.span_m
}

/// Reduced frequency k = w_e c/(2U) at the spectral peak frequency, with the mean chord.
fn peak_reduced_frequency(case: &Case) -> f64 {
    let water = Water::default();
    let u = SPEEDS_KN[case.speed] * KNOTS;
    let w = SEA.peak_frequency();
    let we = encounter_frequency(w, water.wavenumber(w), u, case.beta_deg.to_radians());
    we.abs() * mean_chord(&case.wing) / (2.0 * u)
}

/// The static polar's separated fraction 1 - f_st(alpha) at a few angles below stall.
fn separated_fractions() -> String {
    let polar = StaticPolar::naca0012();
    let at = [8.0, 10.0, 12.0f64]
        .iter()
        .map(|&a| {
            let f = polar.attached_fraction(a.to_radians());
            format!("{:.1} % at {a} deg", 100.0 * (1.0 - f))
        })
        .collect::<Vec<_>>();
    format!("polar separated fraction {}", at.join(", "))
}

/// Profile drag of the wing at rest in calm water at speed `u`: sum over the strips of
/// (1/2) rho U^2 c ds C_D0(U c / nu) (`StaticPolar::profile_drag`: the smooth-plate friction line with form factor).
fn calm_water_profile_drag_n(wing: &LinearWing, u: f64) -> Result<f64> {
    let foil = Foil::naca0012(planform(wing), FoilOptions::default())?;
    let (rho, nu) = (
        foil.options.density_kg_m3,
        foil.options.kinematic_viscosity_m2_s,
    );
    Ok(foil
        .geometry
        .strips
        .iter()
        .map(|s| {
            0.5 * rho * u * u * s.chord_m * s.width_m * foil.polar.profile_drag(u * s.chord_m / nu)
        })
        .sum())
}

/// One line of the horizontal walk: thrust at both speeds, rms heave, pitch, alpha at 10.6 kn.
fn horizontal_line(i: usize, row: &Row, results: &[[Stats; 4]]) -> String {
    let [h0, h1, _, _] = results[i];
    let base = row.base.map(|b| results[b]);
    format!(
        " {:2}  {:<40} {} {:9.0} {} {:9.0} {} {:9.3} {:10.3} {:10.2}",
        i + 1,
        row.label,
        base_label(row),
        h0.thrust_kp,
        difference(h0.thrust_kp, base.map(|b| b[0].thrust_kp)),
        h1.thrust_kp,
        difference(h1.thrust_kp, base.map(|b| b[1].thrust_kp)),
        h0.rms[HEAVE],
        h0.rms[PITCH].to_degrees(),
        h0.alpha_rms_rad.to_degrees(),
    )
}

/// One line of the keel walk: thrust, rms roll and alpha at 150 and 90 deg.
fn keel_line(i: usize, row: &Row, results: &[[Stats; 4]]) -> String {
    let [_, _, k150, k90] = results[i];
    let base = row.base.map(|b| results[b]);
    format!(
        " {:2}  {:<40} {} {:9.0} {} {:9.2} {:10.2} {:8.0} {} {:9.2} {:10.2}",
        i + 1,
        row.label,
        base_label(row),
        k150.thrust_kp,
        difference(k150.thrust_kp, base.map(|b| b[2].thrust_kp)),
        k150.rms[ROLL].to_degrees(),
        k150.alpha_rms_rad.to_degrees(),
        k90.thrust_kp,
        difference(k90.thrust_kp, base.map(|b| b[3].thrust_kp)),
        k90.rms[ROLL].to_degrees(),
        k90.alpha_rms_rad.to_degrees(),
    )
}

const WIDTH: usize = 112;

fn print_walk(walk: Walk, rows: &[Row], results: &[[Stats; 4]]) {
    match walk {
        Walk::Horizontal => {
            println!(
                "\nHorizontal wing (seed wing, w = 0.5, hull-referenced active rule), head seas:"
            );
            println!(
                "  #  step                                      vs   T10.6kn   change   T12.9kn   \
                 change  rms heave  rms pitch  rms alpha"
            );
            println!(
                "{:56}kp       kp        kp       kp          m        deg        deg",
                ""
            );
        }
        Walk::Keel => {
            println!("\nVertical wing-keel (seed wing-keel, w = 0.5, active rule), 10.6 kn:");
            println!(
                "  #  step                                      vs   T150deg   change  rms roll  \
                 rms alpha  T90deg   change  rms roll  rms alpha"
            );
            println!(
                "{:56}kp       kp       deg        deg      kp       kp       deg        deg",
                ""
            );
        }
    }
    for (i, row) in rows.iter().enumerate() {
        let line = match walk {
            Walk::Horizontal => horizontal_line(i, row, results),
            Walk::Keel => keel_line(i, row, results),
        };
        println!("{line}");
        println!("{}", wrapped(walk.why(row), 6, WIDTH));
        if let Some(check) = check_line(rows, results, i, walk) {
            println!("{}", wrapped(&check, 6, WIDTH));
        }
    }
    print_seed(walk, rows, results);
}

/// FoilHull's default among the rows: the time domain with `FoilOptions::default()`, the
/// rotation terms, strip theory and the full sea.
fn default_row(rows: &[Row]) -> Option<usize> {
    rows.iter().position(|r| match r.model {
        Model::Time(m) => {
            m.foil == FoilOptions::default()
                && m.rotation_terms
                && m.hydro == Hydro::Strip
                && m.sea_scale == 1.0
        }
        Model::Frequency(_) => false,
    })
}

/// The seed's numbers under a walk, as shares of row 1 and of the default row.
fn print_seed(walk: Walk, rows: &[Row], results: &[[Stats; 4]]) {
    let (seed, what, source) = match walk {
        Walk::Horizontal => (SEED_HORIZONTAL_KP, ["10.6 kn", "12.9 kn"], "Fig. 10"),
        Walk::Keel => (SEED_KEEL_KP, ["150 deg", "90 deg"], "Fig. 13"),
    };
    let share = |row: usize| {
        walk.cases()
            .iter()
            .zip(seed)
            .map(|(&c, s)| format!("{:.0} %", 100.0 * results[row][c].thrust_kp / s))
            .collect::<Vec<_>>()
            .join(" / ")
    };
    println!(
        "  seed (section 6, {source}): {:.0} kp at {}, {:.0} kp at {}; row 1 gives {} of it{}",
        seed[0],
        what[0],
        seed[1],
        what[1],
        share(0),
        default_row(rows).map_or_else(String::new, |d| format!(
            ", FoilHull's default (row {}) {}",
            d + 1,
            share(d)
        )),
    );
    if walk == Walk::Horizontal {
        let rising = results
            .iter()
            .filter(|r| r[1].thrust_kp > r[0].thrust_kp)
            .count();
        println!(
            "{}",
            wrapped(
                &format!(
                    "Row 1 is the seed's wing model on FoilHull's ship, not the seed's own \
                     computation: the walk explains row 1 -> default, not the seed -> row 1. \
                     The seed's thrust falls from 10.6 to 12.9 kn; here it rises in {rising} of \
                     {} rows.",
                    results.len()
                ),
                2,
                WIDTH
            )
        );
    }
}

fn main() -> std::result::Result<(), Box<dyn std::error::Error>> {
    let start = Instant::now();
    let rows = rows()?;
    let ships = ships()?;
    let results = evaluate(&rows, &ships)?;
    println!(
        "FoilHull headline explained: sea condition 5 (Bretschneider Hs 5 m, Tp 11 s); FD = \
         frequency domain (foil_linear), TD = time domain ({COMPONENTS} components, seed \
         {SEA_SEED}, {WINDOW_S:.0} s after {START_UP_S:.0} s); 1 kp = {KP} N"
    );
    print_walk(Walk::Horizontal, &rows, &results);
    print_walk(Walk::Keel, &rows, &results);
    coupling_notes(&results, &rows);
    println!("\nrun time {:.0} s", start.elapsed().as_secs_f64());
    Ok(())
}
