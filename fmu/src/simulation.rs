//! The physics behind the FMU: built from the parameter store at fmi2ExitInitializationMode
//! (or earlier, when an importer reads outputs in initialisation mode), stepped by fmi2DoStep.
//!
//! Build: the hull of `hull.preset` ("seed2013" -> `Hull::default_ship()`, "wigley3" ->
//! `Hull::wigley3`) or of a user geometry (`hull.offsets`, `hull.mesh`: `Hull::floating` with
//! `hull.KG`, `hull.kxx`, `hull.kyy`); hydrodynamics from built-in strip theory
//! (`hull.database` empty) or a WAMIT database (`hull.database`: a prefix of .1/.3/.hst files,
//! absolute or relative to the FMU's resources directory); `radiation::fit_database` with the
//! ship's fit options; the sea from `wave.kind`; `Ship::with_foils` with `solver.step` (0: the
//! automatic step) and the
//! dofs `ship.restraint` holds; a free ship whose linearised model has a growing mode at
//! `ship.speed` is refused, steep seas and finite depth are warned about. `water.depth` 0 is
//! deep water. Ship time 0 is the experiment's start time. `ship.speedMode` 1 frees the surge
//! (`Ship::free_running`) with the calm-water resistance of the build and the added
//! resistance tabulated against the speed (`added_resistance_curve`); where the added
//! resistance is estimated, the ship also estimates it from its own motions
//! (`ship.addedResistanceOfMotions`).
//!
//! The resource location is parsed per fmi-notes.md item 1 (NULL, "", `file:///a%20b/res`,
//! `file:/a b/res`, `file:////a/res`, `file://localhost/a/res`, trailing slash or not); when it
//! is absent, the directory `<fmu>/binaries/linux64/../../resources` next to this shared
//! library (found with dladdr) is used. It is only needed when a database is relative.

use crate::instance::{ParameterStore, Value};
use foilhull_model::added_resistance::{AddedResistance, RunningAddedResistance};
use foilhull_model::dof::{HEAVE, PITCH, ROLL, SHIP_DOFS};
use foilhull_model::foil::{Arrangement, Circulation, DynamicStall, Foil, FoilOptions, Planform};
use foilhull_model::frequency_domain::natural_frequency;
use foilhull_model::hull::{Hull, Loading};
use foilhull_model::hydrodynamics::HydroDatabase;
use foilhull_model::offsets::{read_mesh_stations, read_offsets, StationGeometry};
use foilhull_model::presets::{self, CatamaranPreset};
use foilhull_model::radiation::{fit_database, RadiationModel};
use foilhull_model::resistance::{CalmWaterResistance, ResistanceOptions, ResistanceTable};
use foilhull_model::ship::MAX_FOIL_PITCH_RAD;
use foilhull_model::ship::{
    radiation_fit_options, surge_added_mass_kg, AddedResistanceCurve, Ship, ShipDefinition,
    ShipOutputs, Surge, TimeDomainOptions,
};
use foilhull_model::ship::{
    FoilPitch, ForcedPitch, HeldCommand, PitchActuator, PitchReference, ShipFoil, ShipMotion,
    SpringPitch,
};
use foilhull_model::strip::{hydro_database, SectionMethod, StripOptions};
use foilhull_model::twin_section::TwinInteraction;
use foilhull_model::water::Water;
use foilhull_model::waves::{SeaState, Spectrum, WaveField, WaveProbe};
use foilhull_model_description::{FoilParam, Key, FOIL_SLOTS};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Calculated parameters of a built ship.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Calculated {
    pub volume_m3: f64,
    pub mass_kg: f64,
    pub gm_m: f64,
    pub gml_m: f64,
    pub length_m: f64,
    pub beam_m: f64,
    pub draft_m: f64,
    pub lcb_m: f64,
    pub kb_m: f64,
    pub kg_m: f64,
    /// Undamped natural periods (s) of sway (NaN: no restoring), heave, roll, pitch.
    pub natural_period_s: [f64; 4],
    /// Calm-water resistance at the ship's speed (N; 0, not estimated, where Holtrop & Mennen
    /// does not apply and no table was given).
    pub calm_water_resistance_n: f64,
    /// Mean added resistance of the bare hull in the sea, frequency domain (N; 0, not
    /// estimated, where the method does not apply: `mean_added_resistance`).
    pub mean_added_resistance_n: f64,
    /// Surge added mass a11 (kg, `ship::surge_added_mass_kg`).
    pub surge_added_mass_kg: f64,
}

/// What a build produced from one set of parameter values: immutable, shared by every
/// simulation (and FMU state) started from it.
#[derive(Debug)]
pub struct Built {
    /// The parameter values it was built from.
    pub parameters: ParameterStore,
    pub calculated: Calculated,
    /// The ship at rest at ship time 0.
    pub initial_ship: Ship,
    /// For each foil slot (`foil[1]`..), its index among the ship's foils if enabled.
    pub foil_slots: [Option<usize>; FOIL_SLOTS],
    /// What the build accepted but a user should hear about (fmi2Warning at the end of
    /// initialisation): foils placed far from the hull.
    pub warnings: Vec<String>,
    /// The preset hull's particulars against its paper's (a table; logged as an event at
    /// initialisation); None for a user hull.
    pub particulars: Option<String>,
    /// Notes logged as events at initialisation: an estimate used outside its range.
    pub notes: Vec<String>,
    /// The hull's hydrodynamics came from the instance's cache (`Hydrodynamics`).
    pub hydrodynamics_reused: bool,
    /// The motion comes from the inputs (`ship.motion = 2`, a fixed parameter).
    pub motion_from_inputs: bool,
}

/// The time, state and held pitch commands an `advance` started from.
#[derive(Debug, Clone, Default)]
struct StepStart {
    time_s: f64,
    state: Vec<f64>,
    held_pitch_commands: Vec<HeldCommand>,
}

/// A running simulation: the shared build and the ship that moves.
#[derive(Debug, Clone)]
pub struct Simulation {
    pub built: Arc<Built>,
    ship: Ship,
    /// The outputs of the ship as it is now: computed on the first read after it changed
    /// (one coupled evaluation), copied by every read after that.
    outputs: Option<ShipOutputs>,
    /// What the last `advance` started from (storage kept between steps).
    start: StepStart,
    /// The wave probes of `wave.elevation` (midship) and `wave.probe[i]`, with the positions
    /// they were made for (the probes' positions are tunable).
    probes: Vec<Option<((f64, f64), WaveProbe)>>,
}

impl Simulation {
    pub fn start(built: Arc<Built>) -> Self {
        let ship = built.initial_ship.clone();
        Self {
            built,
            ship,
            outputs: None,
            start: StepStart::default(),
            probes: Vec::new(),
        }
    }

    /// Free running: the mean speed minus the steady speed without the foils' thrust at the
    /// same propulsion and external force (`Ship::steady_speed_without_foils_m_s`); 0 at a
    /// prescribed speed. An error beyond the resistance's range.
    pub fn speed_gain(&self) -> Result<f64, String> {
        if !self.ship.is_free_running() {
            return Ok(0.0);
        }
        let without = self.ship.steady_speed_without_foils_m_s().ok_or_else(|| {
            "foils.speedGain: the propulsion's steady speed is beyond the calm-water \
             resistance's range"
                .to_string()
        })?;
        Ok(self.ship.mean_forward_speed_m_s() - without)
    }

    /// The incident wave elevation (m) at ship-frame (x, y) now, for wave probe `slot` (0
    /// midship, i + 1 for `wave.probe[i + 1]`): its spatial factors are kept until it moves.
    pub fn wave_elevation(&mut self, slot: usize, (x, y): (f64, f64)) -> f64 {
        if self.probes.len() <= slot {
            self.probes.resize_with(slot + 1, || None);
        }
        let entry = &mut self.probes[slot];
        let moved =
            |(px, py): (f64, f64)| px.to_bits() != x.to_bits() || py.to_bits() != y.to_bits();
        if matches!(entry, Some((at, _)) if moved(*at)) {
            *entry = None;
        }
        let waves = self.ship.waves();
        let (_, probe) = entry.get_or_insert_with(|| ((x, y), waves.probe(x, y, 0.0)));
        self.ship.probe_elevation(probe)
    }

    /// Advances the ship by `h` (s), keeping the state it started from for
    /// `restore_start`; allocates nothing once a step has run.
    pub fn advance(&mut self, h: f64) -> Result<(), String> {
        let start = &mut self.start;
        start.time_s = self.ship.time_s();
        start.state.clear();
        start.state.extend_from_slice(self.ship.state());
        start.held_pitch_commands.clear();
        start
            .held_pitch_commands
            .extend_from_slice(self.ship.held_pitch_commands());
        self.ship_mut().advance(h).map_err(|e| e.to_string())
    }

    /// Back to the state the last `advance` started from.
    pub fn restore_start(&mut self) -> Result<(), String> {
        let start = std::mem::take(&mut self.start);
        let ship = self.ship_mut();
        let restored = ship
            .set_state(start.time_s, &start.state)
            .and_then(|()| ship.set_held_pitch_commands(&start.held_pitch_commands));
        self.start = start;
        restored.map_err(|e| e.to_string())
    }

    pub fn ship(&self) -> &Ship {
        &self.ship
    }

    /// The ship, to change: its outputs are computed again on the next read.
    pub fn ship_mut(&mut self) -> &mut Ship {
        self.outputs = None;
        &mut self.ship
    }

    /// The ship's accelerations and foil outputs now (`Ship::outputs`), computed once per
    /// change of the ship.
    pub fn outputs(&mut self) -> Result<&ShipOutputs, String> {
        let outputs = match self.outputs.take() {
            Some(o) => o,
            None => self.ship.outputs().map_err(|e| e.to_string())?,
        };
        Ok(self.outputs.insert(outputs))
    }

    /// Why the ship's motions have left the bounds of a ship afloat (|roll| 90 deg, |pitch|
    /// 45 deg, |heave| a quarter length), or None: past them the linear hull model is
    /// meaningless, so a run ends there rather than return such numbers.
    pub fn out_of_bounds(&self) -> Option<String> {
        let x = &self.ship.state()[..4];
        let quarter_length = 0.25 * self.built.calculated.length_m;
        let checks = [
            ("ship.heave", x[1], quarter_length, "m", 1.0),
            (
                "ship.roll",
                x[2],
                0.5 * std::f64::consts::PI,
                "deg",
                180.0 / std::f64::consts::PI,
            ),
            (
                "ship.pitch",
                x[3],
                0.25 * std::f64::consts::PI,
                "deg",
                180.0 / std::f64::consts::PI,
            ),
        ];
        let within = |c: &&(&str, f64, f64, &str, f64)| c.1.abs() <= c.2;
        checks.iter().find(|c| !within(c)).map(|c| {
            format!(
                "{} = {:.4e} {} is beyond the physical bound {:.4} {} of a ship afloat",
                c.0,
                c.1 * c.4,
                c.3,
                c.2 * c.4,
                c.3
            )
        })
    }

    /// The FMU's slot name (`foil[n]`) of the ship's foil `index` (0-based among the enabled).
    pub fn foil_slot_name(&self, index: usize) -> String {
        match self.built.foil_slots.iter().position(|s| *s == Some(index)) {
            Some(slot) => format!("foil[{}]", slot + 1),
            None => format!("ship foil {index}"),
        }
    }

    /// With `ship.motion = 2`, the motion inputs of `values` become the ship's motion sampled
    /// now (at the start of the coming step); nothing otherwise.
    pub fn sample_motion(&mut self, values: &ParameterStore) -> Result<(), String> {
        if !self.built.motion_from_inputs {
            return Ok(());
        }
        self.ship_mut()
            .set_motion(sampled_motion(values))
            .map_err(|e| e.to_string())
    }

    /// Passes the pitch command of every enabled foil slot (`foil[n].pitchCommand`, rad) to
    /// its ship foil (used by pitchMode 3 from the next step). A NaN or |command| above
    /// `MAX_FOIL_PITCH_RAD` is an error naming the variable (the table's bounds already
    /// refuse such a value when it is set).
    pub fn set_pitch_commands(&mut self, commands: &[f64; FOIL_SLOTS]) -> Result<(), String> {
        let slots = self.built.foil_slots;
        for (slot, (index, command)) in slots.iter().zip(commands).enumerate() {
            let Some(index) = *index else { continue };
            let n = slot + 1;
            if command.is_nan() || command.abs() > MAX_FOIL_PITCH_RAD {
                return Err(format!(
                    "foil[{n}].pitchCommand = {command} rad rejected: outside \
                     [-{MAX_FOIL_PITCH_RAD}, {MAX_FOIL_PITCH_RAD}]"
                ));
            }
            self.ship_mut()
                .set_pitch_command(index, *command)
                .map_err(|e| format!("foil[{n}].pitchCommand = {command} rejected: {e}"))?;
        }
        Ok(())
    }
}

fn real(p: &ParameterStore, key: Key) -> f64 {
    match p.get_by_key(key) {
        Some(Value::Real(v)) => *v,
        _ => f64::NAN,
    }
}

fn integer(p: &ParameterStore, key: Key) -> i32 {
    match p.get_by_key(key) {
        Some(Value::Integer(v)) => *v,
        _ => -1,
    }
}

fn string(p: &ParameterStore, key: Key) -> String {
    match p.get_by_key(key) {
        Some(Value::String(v)) => v.clone(),
        _ => String::new(),
    }
}

fn boolean(p: &ParameterStore, key: Key) -> bool {
    matches!(p.get_by_key(key), Some(Value::Boolean(true)))
}

/// The pitch mode of slot `slot` from `foil[n].pitchMode` and the parameters it uses.
fn foil_pitch(p: &ParameterStore, slot: usize) -> Result<FoilPitch, String> {
    let n = slot + 1;
    let r = |which| real(p, Key::FoilParameter(slot, which));
    let neutral = r(FoilParam::NeutralPitch);
    match integer(p, Key::FoilParameter(slot, FoilParam::PitchMode)) {
        0 => Ok(FoilPitch::Fixed { angle_rad: neutral }),
        1 => Ok(FoilPitch::Active {
            w: r(FoilParam::W),
            wave_corrected: boolean(p, Key::FoilParameter(slot, FoilParam::WaveCorrected)),
            reference: match integer(p, Key::FoilParameter(slot, FoilParam::PitchReference)) {
                0 => PitchReference::Hull,
                1 => PitchReference::Absolute,
                other => {
                    return Err(format!(
                        "foil[{n}].pitchReference = {other}: must be 0 (hull) or 1 (earth)"
                    ))
                }
            },
        }),
        2 => {
            let stiffness = r(FoilParam::SpringStiffness);
            // The table admits 0 (unused by the other modes); the spring needs k > 0.
            if !(stiffness > 0.0 && stiffness.is_finite()) {
                return Err(format!(
                    "foil[{n}].springStiffness = {stiffness} must be > 0 with \
                     foil[{n}].pitchMode = 2 (torsion spring)"
                ));
            }
            Ok(FoilPitch::Spring(SpringPitch {
                stiffness_nm_per_rad: stiffness,
                damping_nm_s_per_rad: r(FoilParam::PitchDamping),
                inertia_kg_m2: r(FoilParam::PitchInertia),
                neutral_rad: neutral,
            }))
        }
        3 => Ok(FoilPitch::Command(PitchActuator {
            time_constant_s: r(FoilParam::ActuatorTimeConstant),
            rate_limit_rad_s: r(FoilParam::PitchRateLimit),
        })),
        4 => Ok(FoilPitch::Forced(ForcedPitch {
            neutral_rad: neutral,
            amplitude_rad: r(FoilParam::ForcedPitchAmplitude),
            phase_rad: r(FoilParam::ForcedPitchPhase),
            omega_rad_s: real(p, Key::ForcedFrequency),
        })),
        m => Err(format!("foil[{n}].pitchMode = {m} is unknown (0..4)")),
    }
}

/// The ship's prescribed motion from `ship.motion` (None: free): the harmonic of
/// `ship.forced.*`, or the inputs `ship.input.*` as sampled now.
fn ship_motion(p: &ParameterStore) -> Result<Option<ShipMotion>, String> {
    match integer(p, Key::ShipMotionMode) {
        0 => Ok(None),
        1 => Ok(Some(ShipMotion::Harmonic {
            omega_rad_s: real(p, Key::ForcedFrequency),
            amplitude: std::array::from_fn(|k| real(p, Key::ForcedAmplitude(k))),
            phase_rad: std::array::from_fn(|k| real(p, Key::ForcedPhase(k))),
        })),
        2 => Ok(Some(sampled_motion(p))),
        m => Err(format!(
            "ship.motion = {m} is unknown (0 free, 1 forced, 2 inputs)"
        )),
    }
}

fn sampled_motion(p: &ParameterStore) -> ShipMotion {
    let input = |kind: usize| std::array::from_fn(|k| real(p, Key::MotionInput(kind, k)));
    ShipMotion::Sampled {
        displacement: input(0),
        velocity: input(1),
        acceleration: input(2),
    }
}

/// The foil options of slot `slot` from its Booleans and chi, in water of `density_kg_m3`.
fn foil_options(p: &ParameterStore, slot: usize, density_kg_m3: f64) -> FoilOptions {
    let b = |which| boolean(p, Key::FoilParameter(slot, which));
    FoilOptions {
        chi: real(p, Key::FoilParameter(slot, FoilParam::Chi)),
        circulation: if b(FoilParam::Unsteady) {
            Circulation::Unsteady
        } else {
            Circulation::QuasiSteady
        },
        stall: b(FoilParam::Stall),
        dynamic_stall: if b(FoilParam::DynamicStall) {
            DynamicStall::HGM_DEFAULT
        } else {
            DynamicStall::Off
        },
        free_surface: b(FoilParam::FreeSurface),
        viscous_drag: b(FoilParam::ViscousDrag),
        three_d: b(FoilParam::FiniteSpan),
        density_kg_m3,
        ..FoilOptions::default()
    }
}

/// The ship foil of slot `slot` (0-based; `foil[slot + 1]` in the FMU) from its parameters,
/// in water of `density_kg_m3`. Errors name the variable (`foil[n].<name>`).
pub fn ship_foil(p: &ParameterStore, slot: usize, density_kg_m3: f64) -> Result<ShipFoil, String> {
    let n = slot + 1;
    let r = |which| real(p, Key::FoilParameter(slot, which));
    let arrangement = match integer(p, Key::FoilParameter(slot, FoilParam::Arrangement)) {
        0 => Arrangement::Horizontal,
        1 => Arrangement::Vertical,
        a => return Err(format!("foil[{n}].arrangement = {a} is unknown (0 or 1)")),
    };
    let pitch = foil_pitch(p, slot)?;
    let planform = Planform {
        arrangement,
        span_m: r(FoilParam::Span),
        chord_root_m: r(FoilParam::ChordRoot),
        chord_tip_m: r(FoilParam::ChordTip),
        sweep_rad: r(FoilParam::Sweep),
        pivot_fraction: r(FoilParam::Pivot),
        ..Planform::seed_horizontal()
    };
    let options = foil_options(p, slot, density_kg_m3);
    let foil = Foil::naca0012(planform, options).map_err(|e| format!("foil[{n}]: {e}"))?;
    let pivot_m = [r(FoilParam::X), r(FoilParam::Y), r(FoilParam::Z)];
    Ok(ShipFoil::new(foil, pivot_m, pitch))
}

/// The enabled foils and, per slot, the index of its foil among them.
pub fn ship_foils(
    p: &ParameterStore,
    density_kg_m3: f64,
) -> Result<(Vec<ShipFoil>, [Option<usize>; FOIL_SLOTS]), String> {
    let mut foils = Vec::new();
    let mut slots = [None; FOIL_SLOTS];
    for (slot, index) in slots.iter_mut().enumerate() {
        if boolean(p, Key::FoilParameter(slot, FoilParam::Enabled)) {
            *index = Some(foils.len());
            foils.push(ship_foil(p, slot, density_kg_m3)?);
        }
    }
    Ok((foils, slots))
}

/// The hull of a preset name, loaded to float level in `water` where the preset says so.
pub fn hull_preset(name: &str, water: &Water) -> Result<Hull, String> {
    match name {
        "seed2013" => Hull::default_ship().map_err(|e| e.to_string()),
        "wigley3" => Hull::wigley3(water).map_err(|e| e.to_string()),
        "dtmb5415" => Hull::dtmb5415(water).map_err(|e| e.to_string()),
        "catamaran" => CatamaranPreset::new(water)
            .map(|c| c.pair)
            .map_err(|e| e.to_string()),
        other => Err(format!(
            "hull.preset = \"{other}\" is unknown (known presets: seed2013, wigley3, dtmb5415, \
             catamaran)"
        )),
    }
}

/// The particulars of the hull that runs (`hull`, of the preset `name`) against the paper's.
fn preset_particulars(name: &str, hull: &Hull, water: &Water) -> Option<String> {
    let paper = match name {
        "seed2013" => presets::seed2013_paper(),
        "wigley3" => presets::wigley3_paper(),
        "dtmb5415" => presets::dtmb5415_paper(),
        "catamaran" => presets::catamaran_paper(),
        _ => return None,
    };
    Some(presets::comparison_table(
        name,
        &presets::PresetParticulars::of_hull(hull, water),
        &paper,
    ))
}

/// The hull of the parameters: a user geometry (`hull.offsets` or `hull.mesh`, floating
/// level with `hull.KG` and the radii) or `hull.preset` with any of `hull.KG`, `hull.kxx`,
/// `hull.kyy` that are not 0 in place of the preset's.
pub fn hull_of(
    p: &ParameterStore,
    water: &Water,
    resources: Option<&Path>,
) -> Result<Hull, String> {
    let (offsets, mesh) = (string(p, Key::HullOffsets), string(p, Key::HullMesh));
    let given = |key| Some(real(p, key)).filter(|v| *v != 0.0);
    let (kg, kxx, kyy) = (given(Key::HullKG), given(Key::HullKxx), given(Key::HullKyy));
    let spacing = given(Key::HullDemihullSpacing);
    let pair = |hull: Hull, s: Option<f64>| match s {
        Some(s) => hull.paired(s).map_err(|e| e.to_string()),
        None => Ok(hull),
    };
    let user = |name: &str, stations: Vec<StationGeometry>| {
        let kg_m = kg.ok_or_else(|| {
            format!("hull.KG is required with a user hull ({name}): the height of G above the keel")
        })?;
        let loading = Loading {
            kg_m,
            kxx_m: None,
            kyy_m: kyy,
        };
        let demihull = Hull::floating_stations(name, stations, water, loading)
            .map_err(|e| format!("{name}: {e}"))?;
        pair(demihull, spacing)
    };
    let mut hull = match (offsets.is_empty(), mesh.is_empty()) {
        (false, false) => return Err("hull.offsets and hull.mesh are both set: give one".into()),
        (false, true) => {
            let path = resource_path("hull.offsets", &offsets, resources)?;
            let table = read_offsets(&path).map_err(|e| format!("hull.offsets: {e}"))?;
            // The file-named error of a table without volume.
            table
                .to_sections()
                .map_err(|e| format!("hull.offsets: {e}"))?;
            user("hull.offsets", table.geometry())?
        }
        (true, false) => {
            let path = resource_path("hull.mesh", &mesh, resources)?;
            let stations = read_mesh_stations(&path, Hull::DEFAULT_SECTIONS)
                .map_err(|e| format!("hull.mesh: {e}"))?;
            user("hull.mesh", stations)?
        }
        (true, true) => {
            let name = string(p, Key::HullPreset);
            let mut hull = if name == "catamaran" {
                let preset = CatamaranPreset::new(water).map_err(|e| e.to_string())?;
                pair(preset.demihull, Some(spacing.unwrap_or(preset.spacing_m)))?
            } else {
                pair(hull_preset(&name, water)?, spacing)?
            };
            let draft = hull.hydrostatics(water).max_draft_m;
            if let Some(kg) = kg {
                hull.mass.zg_m = kg - draft;
            }
            if let Some(r) = kyy {
                hull.mass.ryy_m = r;
                hull.mass.rzz_m = r;
            }
            hull
        }
    };
    // The roll radius of gyration is the whole ship's (the pair's for a catamaran).
    if let Some(r) = kxx {
        hull.mass.rxx_m = r;
    }
    hull.validate().map_err(|e| e.to_string())?;
    Ok(hull)
}

/// Growth rate (1/s) above which a mode of the hull model counts as unstable (e-folding
/// in 12 days: far beyond any simulation, far above the round-off of the eigenvalues).
const UNSTABLE_GROWTH_RATE: f64 = 1e-6;

/// Calm-water time (s) in which a ship with foils settles to its trim before the stability
/// check linearises it there.
const TRIM_SETTLING_S: f64 = 60.0;

/// Refuses a speed at which the free ship (hull and foils, linearised at its calm-water rest
/// or trim) has a growing mode: strip theory's speed terms are then not passive and every
/// run would diverge. If the modes cannot be computed, the run goes on with a warning (the
/// physical bounds still end a diverging run).
fn refuse_unstable_speed(ship: &Ship, def: &ShipDefinition) -> Result<Option<String>, String> {
    let modes = match ship.linear_modes() {
        Ok(m) => m,
        Err(e) => {
            return Ok(Some(format!(
                "ship.speed = {} m/s: the stability of the linearised ship could not be checked \
                 ({e})",
                def.speed_m_s
            )))
        }
    };
    let Some(worst) = modes
        .iter()
        .copied()
        .reduce(|a, b| if b.re > a.re { b } else { a })
    else {
        return Ok(None);
    };
    if worst.re > UNSTABLE_GROWTH_RATE {
        let froude = def.speed_m_s / (def.water.gravity_m_s2 * def.hull.length_m).sqrt();
        let kind = if worst.im.abs() > 1e-9 {
            format!(
                "oscillating with period {:.2} s",
                2.0 * std::f64::consts::PI / worst.im.abs()
            )
        } else {
            "a static divergence".to_string()
        };
        return Err(format!(
            "ship.speed = {} m/s (Fn {froude:.3}) is beyond the validity of the model: the \
             linearised ship (hull and foils) has a mode growing as e^({:.3e} t) in calm water \
             ({kind}), as the strip-theory speed terms are not passive at this Froude number; \
             choose a lower ship.speed",
            def.speed_m_s, worst.re
        ));
    }
    Ok(None)
}

/// fmi2Warnings of the sea: a regular wave steeper than the breaking limit H/lambda = 1/7, an
/// irregular sea with Hs/lambda_p > 1/10, and finite water depth, which the hull's deep-water
/// coefficients do not see.
fn sea_warnings(p: &ParameterStore, water: &Water) -> Vec<String> {
    let mut warnings = Vec::new();
    let wavelength = |period: f64| {
        let omega = 2.0 * std::f64::consts::PI / period;
        2.0 * std::f64::consts::PI / water.wavenumber(omega)
    };
    match integer(p, Key::WaveKind) {
        1 => {
            let (a, t) = (real(p, Key::WaveAmplitude), real(p, Key::WavePeriod));
            let steepness = 2.0 * a / wavelength(t);
            if steepness > 1.0 / 7.0 {
                warnings.push(format!(
                    "wave.amplitude = {a} m at wave.period = {t} s is a wave of steepness H/lambda = \
                     {steepness:.3}, beyond the breaking limit 1/7: the linear waves are not valid"
                ));
            }
        }
        2 | 3 => {
            let (hs, tp) = (real(p, Key::WaveHs), real(p, Key::WaveTp));
            let steepness = hs / wavelength(tp);
            if steepness > 0.1 {
                warnings.push(format!(
                    "wave.Hs = {hs} m with wave.Tp = {tp} s is a sea of steepness Hs/lambda_p = \
                     {steepness:.3}, beyond 1/10: such a sea breaks, the linear waves are not valid"
                ));
            }
        }
        _ => {}
    }
    if water.depth_m.is_finite() && string(p, Key::HullDatabase).is_empty() {
        warnings.push(format!(
            "water.depth = {} m: the waves see the depth but the strip-theory hull coefficients \
             are deep-water ones",
            water.depth_m
        ));
    }
    warnings
}

/// Largest relative difference between a BEM database's hydrostatic restoring and the
/// hull's own (`check_database_hydrostatics`).
pub const DATABASE_HYDROSTATICS_TOLERANCE: f64 = 0.02;

/// A database belongs to its hull: its hydrostatic restoring C33, C35, C55 and, with roll
/// free, C44 (about the hull's G) must be the hull's within
/// `DATABASE_HYDROSTATICS_TOLERANCE` (C35 relative to sqrt(C33 C55), C44 to rho g V BM); a
/// database of another ship, another scale (`hull.databaseLength`), another G or another
/// water is refused with the numbers.
fn check_database_hydrostatics(
    db: &HydroDatabase,
    hull: &Hull,
    water: &Water,
    held: &[bool; 4],
) -> Result<(), String> {
    let h = hull.hydrostatics(water);
    let own = &h.restoring;
    let c = &db.hydrostatics;
    let rho_g_v = water.density_kg_m3 * water.gravity_m_s2 * h.volume_m3;
    let mut checks = vec![
        ("C33", (HEAVE, HEAVE), own[(HEAVE, HEAVE)].abs()),
        ("C55", (PITCH, PITCH), own[(PITCH, PITCH)].abs()),
        (
            "C35",
            (HEAVE, PITCH),
            (own[(HEAVE, HEAVE)] * own[(PITCH, PITCH)]).abs().sqrt(),
        ),
    ];
    if !held[2] {
        checks.push(("C44", (ROLL, ROLL), rho_g_v * h.bm_m));
    }
    for (name, (i, j), scale) in checks {
        let difference = (c[(i, j)] - own[(i, j)]).abs() / scale;
        if difference.is_nan() || difference > DATABASE_HYDROSTATICS_TOLERANCE {
            return Err(format!(
                "hull.database: its hydrostatic {name} = {:.6e} differs from the hull's {:.6e} \
                 ({} as loaded) by {:.1} % of {:.6e} (more than {} %): the database is not of \
                 this hull, its length scale (hull.databaseLength = ULEN), its centre of gravity \
                 or its water",
                c[(i, j)],
                own[(i, j)],
                hull.name,
                100.0 * difference,
                scale,
                100.0 * DATABASE_HYDROSTATICS_TOLERANCE
            ));
        }
    }
    Ok(())
}

/// The 2D method of the strip-theory sections (`hull.sections`).
fn section_method(p: &ParameterStore, hull: &Hull) -> Result<SectionMethod, String> {
    match integer(p, Key::HullSections) {
        -1 => Ok(SectionMethod::default_for(hull)),
        0 => Ok(SectionMethod::CloseFit),
        1 => Ok(SectionMethod::Lewis),
        m => Err(format!(
            "hull.sections = {m} is unknown (0 close-fit, 1 Lewis, -1 the hull's own)"
        )),
    }
}

/// The dofs (sway, heave, roll, pitch) that `ship.restraint` holds.
pub fn held_dofs(p: &ParameterStore) -> Result<[bool; 4], String> {
    match integer(p, Key::ShipRestraint) {
        0 => Ok([false; 4]),
        1 => Ok([true, false, true, false]),
        r => Err(format!("ship.restraint = {r} is unknown (0 or 1)")),
    }
}

/// The sea of the wave parameters.
pub fn sea_state(p: &ParameterStore) -> Result<SeaState, String> {
    let heading_rad = real(p, Key::WaveHeading);
    let (hs_m, tp_s) = (real(p, Key::WaveHs), real(p, Key::WaveTp));
    let spectrum = match integer(p, Key::WaveSpectrum) {
        0 => Spectrum::Bretschneider { hs_m, tp_s },
        1 => {
            let gamma = real(p, Key::WaveGamma);
            Spectrum::Jonswap {
                hs_m,
                tp_s,
                gamma: if gamma == 0.0 { None } else { Some(gamma) },
            }
        }
        s => return Err(format!("wave.spectrum = {s} is unknown (0 or 1)")),
    };
    let components = integer(p, Key::WaveComponents);
    let seed = integer(p, Key::WaveSeed);
    if components < 1 || seed < 0 {
        return Err(format!(
            "wave.components = {components} must be >= 1 and wave.seed = {seed} >= 0"
        ));
    }
    let (components, seed) = (components as usize, seed as u64);
    match integer(p, Key::WaveKind) {
        0 => Ok(SeaState::Calm),
        1 => Ok(SeaState::Regular {
            amplitude_m: real(p, Key::WaveAmplitude),
            period_s: real(p, Key::WavePeriod),
            heading_rad,
        }),
        2 => Ok(SeaState::LongCrested {
            spectrum,
            heading_rad,
            components,
            seed,
        }),
        3 => Ok(SeaState::ShortCrested {
            spectrum,
            heading_rad,
            spreading_s: real(p, Key::WaveSpreading),
            components,
            seed,
        }),
        k => Err(format!("wave.kind = {k} is unknown (0..3)")),
    }
}

/// Water of the parameters: depth 0 is deep water.
pub fn water(p: &ParameterStore) -> Result<Water, String> {
    let depth = real(p, Key::WaterDepth);
    let depth = if depth == 0.0 { f64::INFINITY } else { depth };
    Water::new(real(p, Key::WaterDensity), depth).map_err(|e| e.to_string())
}

/// The database path of `hull.database`: absolute, or relative to the resources directory.
pub fn database_path(database: &str, resources: Option<&Path>) -> Result<PathBuf, String> {
    resource_path("hull.database", database, resources)
}

/// The path of file parameter `name` = `value`: absolute, or relative to the resources
/// directory.
pub fn resource_path(name: &str, value: &str, resources: Option<&Path>) -> Result<PathBuf, String> {
    let path = Path::new(value);
    if path.is_absolute() {
        return Ok(path.to_path_buf());
    }
    match resources {
        Some(dir) => Ok(dir.join(path)),
        None => Err(format!(
            "{name} = \"{value}\" is relative but no resource location is known \
             (none was given and the FMU's own resources directory was not found)"
        )),
    }
}

/// Builds the ship of `parameters` (this is the expensive part of initialisation).
/// The expensive, wave- and foil-independent part of a build: the hull's hydrodynamic
/// database and its radiation fit. An instance keeps the last one, so that a rebuild for
/// another sea, other foils or another rig (a wave-period sweep through fmi2Reset, say)
/// reuses it when the hull, its water, the speed and the strip options are the same; a
/// WAMIT database is read again and compared with the cached one (only its fit is saved).
#[derive(Debug, Clone)]
pub struct Hydrodynamics {
    source: HydroSource,
    database: HydroDatabase,
    radiation: RadiationModel,
}

#[derive(Debug, Clone, PartialEq)]
enum HydroSource {
    Strip(Box<Hull>, StripOptions),
    Wamit,
}

/// The hydrodynamics of `source`, from `cache` when it holds the same, else computed (the
/// database by `database`, then fitted) and put into `cache`.
fn hydrodynamics(
    source: HydroSource,
    database: impl FnOnce() -> Result<HydroDatabase, String>,
    cache: &mut Option<Arc<Hydrodynamics>>,
) -> Result<Arc<Hydrodynamics>, String> {
    if let (Some(hit), HydroSource::Strip(..)) = (cache.as_ref(), &source) {
        if hit.source == source {
            return Ok(Arc::clone(hit));
        }
    }
    let db = database()?;
    if let Some(hit) = cache.as_ref() {
        if hit.source == HydroSource::Wamit && source == HydroSource::Wamit && hit.database == db {
            return Ok(Arc::clone(hit));
        }
    }
    let radiation = fit_database(&db, &SHIP_DOFS, &radiation_fit_options())
        .map_err(|e| format!("radiation fit: {e}"))?;
    let entry = Arc::new(Hydrodynamics {
        source,
        database: db,
        radiation,
    });
    *cache = Some(Arc::clone(&entry));
    Ok(entry)
}

/// Builds the ship of `parameters`; `cache` holds the hydrodynamics of an earlier build of
/// the instance (`Hydrodynamics`), reused when they are the same and replaced when not.
pub fn build(
    parameters: &ParameterStore,
    resources: Option<&Path>,
    cache: &mut Option<Arc<Hydrodynamics>>,
) -> Result<Built, String> {
    let speed = real(parameters, Key::ShipSpeed);
    let water = water(parameters)?;
    let hull = hull_of(parameters, &water, resources)?;
    let user_hull = !(string(parameters, Key::HullOffsets).is_empty()
        && string(parameters, Key::HullMesh).is_empty());
    let particulars = if user_hull {
        None
    } else {
        preset_particulars(&string(parameters, Key::HullPreset), &hull, &water)
    };
    let held = held_dofs(parameters)?;
    let roll_held = held[2];
    let database = string(parameters, Key::HullDatabase);
    let before = cache.clone();
    // The strip theory's options: the hydrodynamics' unless a database gives them, and the
    // added resistance's sections.
    let strip_options = StripOptions {
        water,
        sections: section_method(parameters, &hull)?,
        twin_interaction: if boolean(parameters, Key::HullDemihullInteraction) {
            TwinInteraction::Full
        } else {
            TwinInteraction::Independent
        },
        ..StripOptions::default_for(&hull, speed)
    };
    let hydro = if database.is_empty() {
        let options = strip_options.clone();
        let strip = || hydro_database(&hull, &options).map_err(|e| format!("strip theory: {e}"));
        hydrodynamics(
            HydroSource::Strip(Box::new(hull.clone()), options.clone()),
            strip,
            cache,
        )?
    } else {
        let path = database_path(&database, resources)?;
        let ulen_m = real(parameters, Key::HullDatabaseLength);
        let read = || {
            let db = foilhull_model::wamit::read_database(&path, &water, ulen_m)
                .map_err(|e| format!("hull.database: {e}"))?;
            check_database_hydrostatics(&db, &hull, &water, &held)?;
            Ok(db)
        };
        hydrodynamics(HydroSource::Wamit, read, cache)?
    };
    let hydrodynamics_reused = before.is_some_and(|b| Arc::ptr_eq(&b, &hydro));
    let db = hydro.database.clone();
    let mut hydrostatics = hull.hydrostatics(&water);
    if !database.is_empty() {
        // The restoring the ship runs with is the database's: report its metacentric heights.
        let rho_g_v = water.density_kg_m3 * water.gravity_m_s2 * hydrostatics.volume_m3;
        hydrostatics.gm_m = db.hydrostatics[(ROLL, ROLL)] / rho_g_v;
        hydrostatics.gml_m = db.hydrostatics[(PITCH, PITCH)] / rho_g_v;
    }
    let upright = hydrostatics.gm_m > 0.0;
    if !upright && !roll_held {
        return Err(format!(
            "hull.GM = {:.4} m: {} is unstable in roll as loaded; hold roll and sway \
             (ship.restraint = 1, heave and pitch only, as in a towing tank)",
            hydrostatics.gm_m, hull.name
        ));
    }
    let mass_kg = hull.mass.mass_kg;
    let (mut warnings, mut notes) = (Vec::new(), Vec::new());
    let (calm_water_resistance_n, resistance) = calm_water_resistance(
        parameters,
        (&hull, &water, speed),
        resources,
        (&mut warnings, &mut notes),
    )?;
    // A held roll has no damping ratio to add (and may have no restoring).
    let roll_damping_ratio = if roll_held {
        0.0
    } else {
        real(parameters, Key::HullRollDampingRatio)
    };
    let def = ShipDefinition::new(hull, db, water, speed, roll_damping_ratio)
        .map_err(|e| e.to_string())?;
    // Natural periods of the free dofs; 0 for a held one.
    let mut natural_period_s = [f64::NAN; 4];
    for (dof, period) in natural_period_s.iter_mut().enumerate().skip(1) {
        *period = if held[dof] {
            0.0
        } else {
            let w = natural_frequency(&def, dof).map_err(|e| e.to_string())?;
            2.0 * std::f64::consts::PI / w
        };
    }
    let radiation = &hydro.radiation;
    let sea = sea_state(parameters)?;
    let mean_added_resistance_n = mean_added_resistance(&def, &strip_options, &sea, &mut notes);
    let waves = WaveField::new(&sea, &def.water, speed, real(parameters, Key::WaveRampTime))
        .map_err(|e| e.to_string())?;
    let options = TimeDomainOptions {
        solver_step_s: real(parameters, Key::SolverStep),
        held_dofs: held,
        ..TimeDomainOptions::default()
    };
    let (foils, foil_slots) = ship_foils(parameters, def.water.density_kg_m3)?;
    // Checked by slot first, so that errors name the FMU's foil[n] (the ship numbers only
    // the enabled foils).
    for (slot, index) in foil_slots.iter().enumerate() {
        if let Some(f) = index.and_then(|i| foils.get(i)) {
            f.validate(&def, slot + 1, options.solver_step_s)
                .map_err(|e| e.to_string())?;
            warnings.extend(f.placement_warning(&def, slot + 1));
        }
    }
    warnings.extend(sea_warnings(parameters, &def.water));
    let motion = ship_motion(parameters)?;
    if motion.is_none() {
        let calm =
            WaveField::new(&SeaState::Calm, &def.water, speed, 0.0).map_err(|e| e.to_string())?;
        let mut at_rest = Ship::with_foils(&def, radiation, calm, options, foils.clone())
            .map_err(|e| e.to_string())?;
        if at_rest.foil_count() > 0 {
            // The foils' steady drag trims the ship: linearise about that trim.
            at_rest
                .advance(TRIM_SETTLING_S)
                .map_err(|e| format!("settling in calm water: {e}"))?;
        }
        warnings.extend(refuse_unstable_speed(&at_rest, &def)?);
    }
    let estimator = if mean_added_resistance_n > 0.0
        && boolean(parameters, Key::EstimateAddedResistanceOfMotions)
    {
        Some(added_resistance_of_motions(
            &def,
            &strip_options,
            &sea,
            &waves,
        )?)
    } else {
        None
    };
    let mut initial_ship =
        Ship::with_foils(&def, radiation, waves, options, foils).map_err(|e| e.to_string())?;
    if let Some(e) = estimator {
        initial_ship = initial_ship.with_added_resistance_of_motions(e);
    }
    if let Some(motion) = motion {
        initial_ship.set_motion(motion).map_err(|e| e.to_string())?;
    }
    if integer(parameters, Key::ShipSpeedMode) == 1 {
        let from_strips = database.is_empty();
        let curve = added_resistance_curve(
            &def,
            (&strip_options, from_strips),
            &sea,
            mean_added_resistance_n,
        )?;
        initial_ship = free_running(initial_ship, &def, resistance, curve)?;
    }
    Ok(Built {
        parameters: parameters.clone(),
        calculated: Calculated {
            volume_m3: hydrostatics.volume_m3,
            mass_kg,
            gm_m: hydrostatics.gm_m,
            gml_m: hydrostatics.gml_m,
            length_m: def.hull.length_m,
            beam_m: hydrostatics.max_beam_m,
            draft_m: hydrostatics.max_draft_m,
            lcb_m: hydrostatics.lcb_m,
            kb_m: hydrostatics.kb_m,
            kg_m: def.hull.mass.zg_m + hydrostatics.max_draft_m,
            natural_period_s,
            calm_water_resistance_n,
            mean_added_resistance_n,
            surge_added_mass_kg: surge_added_mass_kg(&def),
        },
        initial_ship,
        foil_slots,
        warnings,
        particulars,
        notes,
        hydrodynamics_reused,
        motion_from_inputs: integer(parameters, Key::ShipMotionMode) == 2,
    })
}

/// `ship` free-running (`ship.speedMode` = 1) from `ship.speed`, with the calm-water
/// `resistance` and the mean added resistance of the build: an error naming the parameter
/// where either is missing or the ship's motion is prescribed.
fn free_running(
    ship: Ship,
    def: &ShipDefinition,
    resistance: Option<CalmWaterResistance>,
    added_resistance: AddedResistanceCurve,
) -> Result<Ship, String> {
    let resistance = resistance.ok_or_else(|| {
        "ship.speedMode = 1 needs a calm-water resistance: Holtrop & Mennen does not apply to \
         this hull; give hull.resistanceTable"
            .to_string()
    })?;
    let surge = Surge {
        resistance,
        added_resistance,
        initial_speed_m_s: def.speed_m_s,
    };
    ship.free_running(def, surge).map_err(|e| e.to_string())
}

/// Speeds of a free-running ship's added-resistance curve: `ADDED_RESISTANCE_SPEEDS` from 0
/// to the larger of 1.5 U and Froude number 0.15 (a craft propelled from rest), and U (each
/// speed costs a strip-theory database, about 0.8 s for the default hull).
const ADDED_RESISTANCE_SPEEDS: usize = 4;

/// The mean added resistance of `def`'s hull in `sea` against the speed (`ship::surge`):
/// the radiated-energy method at each speed with the hull's strip theory at that speed (or a
/// zero-speed BEM database with its speed corrections), through `at_nominal_n` at U. Zero
/// where the method does not apply (`mean_added_resistance`'s note says so).
fn added_resistance_curve(
    def: &ShipDefinition,
    (strip_options, from_strips): (&StripOptions, bool),
    sea: &SeaState,
    at_nominal_n: f64,
) -> Result<AddedResistanceCurve, String> {
    let nominal = def.speed_m_s;
    if at_nominal_n == 0.0 || (!from_strips && def.database.excitation_speed != 0.0) {
        // Not estimated at U (calm water, another heading, a catamaran), or a database whose
        // excitation holds at U only: the value at U at every speed.
        return AddedResistanceCurve::constant(at_nominal_n).map_err(|e| e.to_string());
    }
    let g = def.water.gravity_m_s2;
    let top = (1.5 * nominal).max(0.15 * (g * def.hull.length_m).sqrt());
    // The grid's speeds, U itself in place of a grid speed within rounding of it.
    let mut speeds: Vec<f64> = (0..ADDED_RESISTANCE_SPEEDS)
        .map(|i| top * i as f64 / (ADDED_RESISTANCE_SPEEDS - 1) as f64)
        .filter(|u| (u - nominal).abs() > 1e-9 * top)
        .collect();
    speeds.push(nominal);
    speeds.sort_by(f64::total_cmp);
    let mut resistances = Vec::with_capacity(speeds.len());
    for &u in &speeds {
        if u == nominal {
            resistances.push(at_nominal_n);
            continue;
        }
        // Head seas only: the method's one heading.
        let options = StripOptions {
            speed_m_s: u,
            headings: vec![std::f64::consts::PI],
            ..strip_options.clone()
        };
        let database = if from_strips {
            hydro_database(&def.hull, &options)
                .map_err(|e| format!("strip theory at {u} m/s: {e}"))?
        } else {
            def.database.clone()
        };
        let at_speed = ShipDefinition::new(
            def.hull.clone(),
            database,
            def.water,
            u,
            def.roll_damping_ratio,
        )
        .map_err(|e| e.to_string())?;
        let mut notes = Vec::new();
        resistances.push(mean_added_resistance(&at_speed, &options, sea, &mut notes));
        if let Some(note) = notes.first() {
            return Err(format!("ship.addedResistance at {u} m/s: {note}"));
        }
    }
    AddedResistanceCurve::new(speeds, resistances).map_err(|e| e.to_string())
}

/// The calm-water resistance of `hull` in `water` at `speed_m_s` and the method it came from:
/// `hull.resistanceTable` (a bad or short table is an error naming it), or Holtrop & Mennen
/// for the hull, whose range warnings join the `notes` (and where it does not apply, 0 and
/// no method, with one of the `warnings`).
fn calm_water_resistance(
    parameters: &ParameterStore,
    (hull, water, speed_m_s): (&Hull, &Water, f64),
    resources: Option<&Path>,
    (warnings, notes): (&mut Vec<String>, &mut Vec<String>),
) -> Result<(f64, Option<CalmWaterResistance>), String> {
    let table = string(parameters, Key::HullResistanceTable);
    if !table.is_empty() {
        let path = resource_path("hull.resistanceTable", &table, resources)?;
        let text = std::fs::read_to_string(&path)
            .map_err(|e| format!("hull.resistanceTable: cannot read {}: {e}", path.display()))?;
        let table = ResistanceTable::from_csv(&text)
            .map_err(|e| format!("hull.resistanceTable ({}): {e}", path.display()))?;
        let resistance = table
            .resistance_n(speed_m_s)
            .map_err(|e| format!("hull.resistanceTable ({}): {e}", path.display()))?;
        return Ok((resistance, Some(CalmWaterResistance::from_table(table))));
    }
    let holtrop = CalmWaterResistance::for_hull(hull, water, &ResistanceOptions::default())
        .and_then(|r| Ok((r.resistance_n(speed_m_s)?, r)));
    match holtrop {
        Ok((resistance, r)) => {
            notes.extend(
                r.range_warnings()
                    .iter()
                    .map(|w| format!("ship.calmWaterResistance (Holtrop & Mennen): {w}")),
            );
            Ok((resistance, Some(r)))
        }
        Err(e) => {
            warnings.push(format!(
                "ship.calmWaterResistance is 0, not estimated: Holtrop & Mennen does not apply \
                 to {} ({e}); give hull.resistanceTable",
                hull.name
            ));
            Ok((0.0, None))
        }
    }
}

/// Frequencies of the spectral mean of the added resistance, as multiples of the peak's: the
/// trapezoid rule over 0.25-4 w_p holds all but a negligible tail of S(w) R(w).
const ADDED_RESISTANCE_GRID: (f64, f64, usize) = (0.25, 4.0, 30);

/// The frequencies (rad/s) of `sea`'s added resistance: the regular wave's, or
/// `ADDED_RESISTANCE_GRID` about a spectrum's peak (None: another sea).
fn added_resistance_frequencies(sea: &SeaState) -> Option<Vec<f64>> {
    match sea {
        SeaState::Regular { period_s, .. } => Some(vec![2.0 * std::f64::consts::PI / period_s]),
        SeaState::LongCrested { spectrum, .. } => {
            let (from, to, n) = ADDED_RESISTANCE_GRID;
            let wp = spectrum.peak_frequency();
            Some(
                (0..n)
                    .map(|i| wp * (from + (to - from) * i as f64 / (n - 1) as f64))
                    .collect(),
            )
        }
        _ => None,
    }
}

/// The estimator of the added resistance of the ship's own motions in `waves`
/// (`ship.addedResistanceOfMotions`), for a sea whose mean added resistance was estimated.
fn added_resistance_of_motions(
    def: &ShipDefinition,
    strip_options: &StripOptions,
    sea: &SeaState,
    waves: &WaveField,
) -> Result<RunningAddedResistance, String> {
    let omegas = added_resistance_frequencies(sea)
        .ok_or_else(|| "ship.addedResistanceOfMotions: not a long-crested sea".to_string())?;
    let method = AddedResistance::new(def, strip_options).map_err(|e| e.to_string())?;
    RunningAddedResistance::new(&method, waves.components(), &omegas)
        .map_err(|e| format!("ship.addedResistanceOfMotions: {e}"))
}

/// The bare hull's mean added resistance (N) in `sea` (`added_resistance`): the regular wave's,
/// the long-crested sea's spectral mean, 0 in calm water; 0 (not estimated: every output
/// stays finite) with one of the `notes` where the method does not apply (other headings
/// than head seas, a short-crested sea, a catamaran).
fn mean_added_resistance(
    def: &ShipDefinition,
    strip_options: &StripOptions,
    sea: &SeaState,
    notes: &mut Vec<String>,
) -> f64 {
    if matches!(sea, SeaState::Calm) {
        return 0.0;
    }
    let mean = || -> Result<f64, String> {
        let method = AddedResistance::new(def, strip_options).map_err(|e| e.to_string())?;
        match sea {
            SeaState::Regular {
                amplitude_m,
                period_s,
                heading_rad,
            } => method
                .regular_wave(
                    2.0 * std::f64::consts::PI / period_s,
                    *heading_rad,
                    *amplitude_m,
                )
                .map(|r| r.total_n)
                .map_err(|e| e.to_string()),
            SeaState::LongCrested {
                spectrum,
                heading_rad,
                ..
            } => {
                let omegas = added_resistance_frequencies(sea).unwrap_or_default();
                method
                    .mean_in_sea(spectrum, *heading_rad, &omegas)
                    .map_err(|e| e.to_string())
            }
            _ => Err("a short-crested sea (long-crested head seas only)".into()),
        }
    };
    mean().unwrap_or_else(|reason| {
        notes.push(format!(
            "ship.meanAddedResistance is 0, not estimated: {reason}"
        ));
        0.0
    })
}

// ---------------------------------------------------------------------------------------------
// Resource location
// ---------------------------------------------------------------------------------------------

fn hex_digit(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}

/// Decodes %XX escapes; a malformed escape is kept literally.
fn percent_decode(s: &str) -> Vec<u8> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            if let (Some(h), Some(l)) = (hex_digit(b[i + 1]), hex_digit(b[i + 2])) {
                out.push(h * 16 + l);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    out
}

/// The local directory of a resource-location URI, or `Ok(None)` for "" (no location).
/// Accepts `file:` URIs with an empty or `localhost` authority, `file:/path`, any number of
/// leading slashes, and a plain absolute path.
pub fn parse_resource_uri(uri: &str) -> Result<Option<PathBuf>, String> {
    use std::os::unix::ffi::OsStringExt;
    let uri = uri.trim();
    if uri.is_empty() {
        return Ok(None);
    }
    let rest = if uri.len() >= 5 && uri[..5].eq_ignore_ascii_case("file:") {
        &uri[5..]
    } else if uri.starts_with('/') {
        uri
    } else {
        return Err(format!(
            "resource location \"{uri}\" is not a file: URI or an absolute path"
        ));
    };
    let path = if let Some(after) = rest.strip_prefix("//") {
        if after.starts_with('/') {
            after // file:///a or file:////a
        } else if after.len() >= 9 && after[..9].eq_ignore_ascii_case("localhost") {
            &after[9..]
        } else {
            return Err(format!(
                "resource location \"{uri}\" names a remote host; only local files are supported"
            ));
        }
    } else {
        rest
    };
    let path = path.trim_start_matches('/');
    let mut bytes = b"/".to_vec();
    bytes.extend(percent_decode(path));
    let path = PathBuf::from(std::ffi::OsString::from_vec(bytes));
    Ok(Some(path))
}

/// `<fmu>/resources` from the location of this shared library:
/// `<fmu>/binaries/linux64/FoilHull.so` -> `<fmu>/resources`, if that directory exists.
pub fn own_resources_dir() -> Option<PathBuf> {
    let library = own_library_path()?;
    let dir = library.parent()?.parent()?.parent()?.join("resources");
    dir.is_dir().then_some(dir)
}

fn own_library_path() -> Option<PathBuf> {
    use std::os::unix::ffi::OsStrExt;
    let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
    let address = own_resources_dir as *const libc::c_void;
    // SAFETY: dladdr only reads the address and fills `info`.
    let found = unsafe { libc::dladdr(address, &mut info) };
    if found == 0 || info.dli_fname.is_null() {
        return None;
    }
    // SAFETY: dli_fname is a NUL-terminated string owned by the dynamic loader.
    let name = unsafe { std::ffi::CStr::from_ptr(info.dli_fname) };
    let path = Path::new(std::ffi::OsStr::from_bytes(name.to_bytes()));
    std::fs::canonicalize(path).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resource_uris_of_fmi_notes_item_1() {
        let p = |s: &str| {
            parse_resource_uri(s)
                .unwrap()
                .map(|p| p.display().to_string())
        };
        assert_eq!(p(""), None);
        assert_eq!(p("file:///a%20b/res").as_deref(), Some("/a b/res"));
        assert_eq!(p("file:///a%20b/res/").as_deref(), Some("/a b/res/"));
        assert_eq!(p("file:/a b/res").as_deref(), Some("/a b/res"));
        assert_eq!(p("file:////a/res").as_deref(), Some("/a/res"));
        assert_eq!(p("file://localhost/a/res").as_deref(), Some("/a/res"));
        assert_eq!(p("FILE://LOCALHOST/a/res/").as_deref(), Some("/a/res/"));
        assert_eq!(p("/plain/path").as_deref(), Some("/plain/path"));
        assert_eq!(p("file:///x%2").as_deref(), Some("/x%2"));
        assert!(parse_resource_uri("file://server/share").is_err());
        assert!(parse_resource_uri("http://x/y").is_err());
        // Trailing slash or not: the same directory.
        assert_eq!(
            parse_resource_uri("file:///a/res/")
                .unwrap()
                .unwrap()
                .join("f"),
            parse_resource_uri("file:///a/res")
                .unwrap()
                .unwrap()
                .join("f")
        );
    }

    #[test]
    fn relative_database_needs_a_location() {
        assert!(database_path("ship", None).is_err());
        assert_eq!(
            database_path("db/ship", Some(Path::new("/r"))).unwrap(),
            PathBuf::from("/r/db/ship")
        );
        assert_eq!(
            database_path("/abs/ship", None).unwrap(),
            PathBuf::from("/abs/ship")
        );
    }

    #[test]
    fn the_tables_pitch_bounds_are_the_models() {
        assert_eq!(
            foilhull_model_description::MAX_FOIL_PITCH_RAD,
            MAX_FOIL_PITCH_RAD
        );
    }

    #[test]
    fn unknown_hull_preset_is_an_error() {
        let e = hull_preset("titanic", &Water::default()).unwrap_err();
        assert!(e.contains("hull.preset") && e.contains("titanic"), "{e}");
    }
}
