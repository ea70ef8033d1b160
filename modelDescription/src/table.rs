//! The variable table (DESIGN.md "Interface contract"). SI units; display units deg and kn.

use std::collections::HashMap;
use std::f64::consts::PI;
use std::sync::LazyLock;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// What a variable means to the FMU (its dispatch key).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Key {
    // Parameters
    ShipSpeed,
    HullPreset,
    HullOffsets,
    HullMesh,
    HullKG,
    HullKxx,
    HullKyy,
    HullDatabase,
    HullSections,
    HullDatabaseLength,
    HullDemihullSpacing,
    HullDemihullInteraction,
    HullResistanceTable,
    HullRollDampingRatio,
    WaveKind,
    WaveAmplitude,
    WavePeriod,
    WaveHeading,
    WaveHs,
    WaveTp,
    WaveSpectrum,
    WaveGamma,
    WaveComponents,
    WaveSeed,
    WaveSpreading,
    WaveRampTime,
    WaterDepth,
    WaterDensity,
    SolverStep,
    /// Position (m, ship frame) of wave probe i (0-based) where `ProbeElevation(i)` is read.
    ProbeX(usize),
    ProbeY(usize),
    /// The forced-motion rig: ship.motion, ship.forced.frequency, the amplitude and phase of
    /// dof i (0 sway, 1 heave, 2 roll, 3 pitch).
    ShipMotionMode,
    ShipRestraint,
    /// Surge (issue 11): ship.speedMode, the propulsion thrust and external surge force
    /// inputs, and the free-running ship's outputs.
    ShipSpeedMode,
    EstimateAddedResistanceOfMotions,
    PropulsionThrust,
    ExternalSurgeForce,
    SurgeVelocity,
    Distance,
    SurgeAcceleration,
    AddedResistance,
    MeanSpeed,
    PropulsionWork,
    FoilThrustWork,
    ResistanceWork,
    ExternalWork,
    AddedResistanceOfMotions,
    SurgeAddedMass,
    FoilsMeanEffectivePower,
    FoilsSpeedGain,
    ForcedFrequency,
    ForcedAmplitude(usize),
    ForcedPhase(usize),
    // Inputs: external force and moments on sway, heave, roll, pitch
    ExternalForce(usize),
    /// Motion input of ship.motion = 2: (0 displacement, 1 velocity, 2 acceleration, dof).
    MotionInput(usize, usize),
    // Outputs of the four ship dofs (0 sway, 1 heave, 2 roll, 3 pitch)
    Displacement(usize),
    Velocity(usize),
    Acceleration(usize),
    WaveElevation,
    ProbeElevation(usize),
    // Calculated parameters
    HullVolume,
    HullMass,
    HullGM,
    HullGML,
    HullLength,
    HullBeam,
    HullDraft,
    HullLCB,
    HullKB,
    HullKGOut,
    SolverStepUsed,
    CalmWaterResistance,
    MeanAddedResistance,
    NaturalPeriod(usize),
    // Foils 0..FOIL_SLOTS-1 (the FMU's foil[1]..foil[4])
    FoilParameter(usize, FoilParam),
    FoilPitchCommand(usize),
    FoilOutput(usize, FoilOut),
    FoilsTotalThrust,
    FoilsMeanThrustShare,
    /// The foils' load on the ship at G: 0 surge, 1 sway, 2 heave (N), 3 roll, 4 pitch, 5 yaw
    /// (N m); and the diagonal of their added-mass matrix (0 sway .. 3 pitch).
    FoilLoad(usize),
    FoilAddedMass(usize),
}

/// Number of foil slots of the FMU (`foil[1]`..`foil[4]`).
pub const FOIL_SLOTS: usize = 4;

/// A parameter of one foil; its value reference is `1000 + 100 i + k` (i = 1..4, k the
/// discriminant).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FoilParam {
    Enabled = 0,
    Arrangement = 1,
    X = 2,
    Y = 3,
    Z = 4,
    Span = 5,
    ChordRoot = 6,
    ChordTip = 7,
    Sweep = 8,
    Pivot = 9,
    PitchMode = 10,
    W = 11,
    SpringStiffness = 12,
    Chi = 13,
    PitchInertia = 14,
    PitchDamping = 15,
    NeutralPitch = 16,
    PitchRateLimit = 17,
    ActuatorTimeConstant = 18,
    WaveCorrected = 19,
    // k = 20 is the pitchCommand input.
    Unsteady = 21,
    Stall = 22,
    DynamicStall = 23,
    FreeSurface = 24,
    PitchReference = 25,
    ForcedPitchAmplitude = 26,
    ForcedPitchPhase = 27,
    ViscousDrag = 28,
    FiniteSpan = 29,
}

/// An output of one foil; value reference `1000 + 100 i + 50 + k`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FoilOut {
    Thrust = 0,
    Lift = 1,
    VerticalForce = 2,
    SideForce = 3,
    RollMoment = 4,
    AngleOfAttack = 5,
    PitchAngle = 6,
    VerticalMotion = 7,
    PivotTorque = 8,
    ActuationPower = 9,
    MeanThrust = 10,
    MeanActuationPower = 11,
    PitchRate = 12,
    ShipPower = 13,
    WavePower = 14,
    MeanShipPower = 15,
    MeanWavePower = 16,
    DissipatedPower = 17,
    MeanDissipatedPower = 18,
    InflowAngle = 19,
    NormalVelocity = 20,
}

/// Value-reference offset `k` of a foil slot's pitch command input.
pub const FOIL_PITCH_COMMAND_K: u32 = 20;

/// Largest |angle| (rad) of a foil's fixed or neutral pitch and of its pitch command: the
/// model's `ship::MAX_FOIL_PITCH_RAD`, here as the table's bounds.
pub const MAX_FOIL_PITCH_RAD: f64 = 0.5;

/// Start value of `foil[i].springStiffness` (N m/rad).
pub const DEFAULT_SPRING_STIFFNESS: f64 = 50_000.0;

/// One FMU variable; `K` is what the FMU dispatches on (FoilHull's `Key`, or the
/// controller's `ControllerKey`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable<K = Key> {
    pub name: &'static str,
    pub value_reference: u32,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` where FMI 2.0 forbids the attribute (inputs, fixed/tunable exact parameters
    /// take the default).
    pub initial: Option<Initial>,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub start: Option<Start>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    pub key: K,
}

/// A fixed parameter (the type from its start value), for either FMU's table.
#[allow(clippy::too_many_arguments)]
pub(crate) const fn param<K>(
    name: &'static str,
    vr: u32,
    key: K,
    start: Start,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    min: Option<f64>,
    max: Option<f64>,
    description: &'static str,
) -> Variable<K> {
    let var_type = match start {
        Start::Real(_) => VarType::Real,
        Start::Integer(_) => VarType::Integer,
        Start::Boolean(_) => VarType::Boolean,
        Start::String(_) => VarType::String,
    };
    Variable {
        name,
        value_reference: vr,
        var_type,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        unit,
        display_unit,
        start: Some(start),
        min,
        max,
        description,
        key,
    }
}

/// A parameter that may change during the simulation (it does not change the hydrodynamics).
const fn shown_in(mut v: Variable, display_unit: &'static str) -> Variable {
    v.display_unit = Some(display_unit);
    v
}

const fn tunable(mut v: Variable) -> Variable {
    v.variability = Variability::Tunable;
    v
}

const fn real_out(
    name: &'static str,
    vr: u32,
    key: Key,
    unit: &'static str,
    display_unit: Option<&'static str>,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        value_reference: vr,
        var_type: VarType::Real,
        causality: Causality::Output,
        variability: Variability::Continuous,
        initial: Some(Initial::Calculated),
        unit: Some(unit),
        display_unit,
        start: None,
        min: None,
        max: None,
        description,
        key,
    }
}

const fn input(
    name: &'static str,
    vr: u32,
    dof: usize,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    keyed_input(name, vr, Key::ExternalForce(dof), unit, description)
}

const fn keyed_input(
    name: &'static str,
    vr: u32,
    key: Key,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        value_reference: vr,
        var_type: VarType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        unit: Some(unit),
        display_unit: None,
        start: Some(Start::Real(0.0)),
        min: None,
        max: None,
        description,
        key,
    }
}

const fn calculated(
    name: &'static str,
    vr: u32,
    key: Key,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        value_reference: vr,
        var_type: VarType::Real,
        causality: Causality::CalculatedParameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Calculated),
        unit: Some(unit),
        display_unit: None,
        start: None,
        min: None,
        max: None,
        description,
        key,
    }
}

/// 10.6 kn, the core seed's speed.
pub const DEFAULT_SPEED_M_S: f64 = 10.6 * 1852.0 / 3600.0;

const KN: Option<&str> = Some("kn");
const DEG: Option<&str> = Some("deg");

static VARIABLES: &[Variable] = &[
    // --- parameters (value references 1..99)
    param("ship.speed", 1, Key::ShipSpeed, Start::Real(DEFAULT_SPEED_M_S), Some("m/s"), KN, Some(0.0), Some(20.0), "Mean forward speed U of the ship"),
    param("hull.preset", 2, Key::HullPreset, Start::String("seed2013"), None, None, None, None, "Hull: seed2013 = the core seed's 50 m ship (Belibassakis & Politis 2013), fitted Lewis sections; wigley3 = the Wigley III towing-tank model of Journee 1992 (L 3 m, KG 0.17 m, k_yy 0.75 m; the tank: water.density 1000, ship.restraint 1); dtmb5415 = Mei et al. 2023's 5.72 m model, fitted to its particulars; catamaran = the tandem-foil seed's 2.1 m unmanned catamaran (a fitted demihull, hull.demihullSpacing 0.825 m)"),
    param("hull.database", 3, Key::HullDatabase, Start::String(""), None, None, None, None, "WAMIT database prefix (.1/.3/.hst, e.g. from Capytaine), relative to resources/ or absolute; empty = built-in strip theory"),
    param("hull.offsets", 5, Key::HullOffsets, Start::String(""), None, None, None, None, "User hull: offsets CSV (header x,z,y: x forward from midship, z up from the design waterline, y half-breadth; # comments), absolute or relative to resources/; the ship floats level at its design waterline (mass rho V, LCG = LCB), hull.KG required; empty = hull.preset"),
    param("hull.mesh", 6, Key::HullMesh, Start::String(""), None, None, None, None, "User hull: WAMIT .gdf panel mesh (port half or whole, below the waterline), absolute or relative to resources/, sliced into 41 stations; loading as for hull.offsets; empty = hull.preset"),
    param("hull.KG", 7, Key::HullKG, Start::Real(0.0), Some("m"), None, Some(0.0), Some(100.0), "Height of G above the keel; 0 = the preset's (required with hull.offsets or hull.mesh)"),
    param("hull.kxx", 8, Key::HullKxx, Start::Real(0.0), Some("m"), None, Some(0.0), Some(200.0), "Roll radius of gyration about G; 0 = the preset's (user hull: 0.35 B)"),
    param("hull.kyy", 9, Key::HullKyy, Start::Real(0.0), Some("m"), None, Some(0.0), Some(1000.0), "Pitch (and yaw) radius of gyration about G; 0 = the preset's (user hull: 0.25 L)"),
    param("hull.databaseLength", 33, Key::HullDatabaseLength, Start::Real(1.0), Some("m"), None, Some(1e-6), Some(1e4), "Length scale ULEN of the hull.database files (WAMIT nondimensionalisation; Capytaine writes 1 m); the database's hydrostatics must be the hull's within 2 %"),
    param("hull.demihullSpacing", 34, Key::HullDemihullSpacing, Start::Real(0.0), Some("m"), None, Some(0.0), Some(1000.0), "Catamaran: distance between the centrelines of its two identical demihulls, whose port one the hull geometry (preset, hull.offsets, hull.mesh) describes; the mass and restoring are the pair's (hull.KG of the pair, hull.kxx the pair's roll radius); 0 = a monohull, or the catamaran preset's 0.825 m"),
    param("hull.demihullInteraction", 35, Key::HullDemihullInteraction, Start::Boolean(true), None, None, None, None, "Catamaran: the 2D problem of each strip has both demihull sections together (their waves interact; true) or each alone, moved apart (false)"),
    param("hull.resistanceTable", 36, Key::HullResistanceTable, Start::String(""), None, None, None, None, "Calm-water resistance table: CSV with the header speed,resistance (m/s, N), a row a line, # comments; absolute or relative to resources/; monotone cubic between its rows, R0 (U/U0)^2 below the first; empty = Holtrop & Mennen (1982, 1984) for the hull (ITTC-57 friction on its wetted surface, form factor, wave resistance, correlation allowance)"),
    param("hull.sections", 32, Key::HullSections, Start::Integer(-1), None, None, Some(-1.0), Some(1.0), "2D method of the strip-theory sections: 0 close-fit (Frank's sources on each station's own contour), 1 Lewis forms (Ursell-Tasai multipoles), -1 the hull's own: close-fit for a hull with lines (hull.offsets, hull.mesh, wigley3), Lewis for seed2013 (made of Lewis forms)"),
    tunable(param("hull.rollDampingRatio", 4, Key::HullRollDampingRatio, Start::Real(0.04), Some("1"), None, Some(0.0), Some(1.0), "Viscous roll damping ratio added to the radiation damping (tunable: takes effect at the next step)")),
    param("wave.kind", 10, Key::WaveKind, Start::Integer(2), None, None, Some(0.0), Some(3.0), "Sea: 0 calm, 1 regular, 2 irregular long-crested, 3 irregular short-crested"),
    param("wave.amplitude", 11, Key::WaveAmplitude, Start::Real(1.0), Some("m"), None, Some(0.0), Some(20.0), "Regular wave amplitude"),
    param("wave.period", 12, Key::WavePeriod, Start::Real(8.0), Some("s"), None, Some(0.1), Some(40.0), "Regular wave period (absolute; from 0.1 s for tank models)"),
    param("wave.heading", 13, Key::WaveHeading, Start::Real(PI), Some("rad"), DEG, Some(-2.0 * PI), Some(2.0 * PI), "Direction the waves travel, from +x towards +y: 180 deg = head seas, 90 deg = waves travelling to port"),
    param("wave.Hs", 14, Key::WaveHs, Start::Real(5.0), Some("m"), None, Some(0.0), Some(20.0), "Significant wave height of the irregular sea"),
    param("wave.Tp", 15, Key::WaveTp, Start::Real(11.0), Some("s"), None, Some(1.0), Some(40.0), "Peak period of the irregular sea"),
    param("wave.spectrum", 16, Key::WaveSpectrum, Start::Integer(0), None, None, Some(0.0), Some(1.0), "Spectrum: 0 Bretschneider (Pierson-Moskowitz), 1 JONSWAP"),
    param("wave.gamma", 17, Key::WaveGamma, Start::Real(0.0), Some("1"), None, Some(0.0), Some(20.0), "JONSWAP peak enhancement; 0 = DNV-RP-C205 default from Hs and Tp"),
    param("wave.components", 18, Key::WaveComponents, Start::Integer(200), None, None, Some(1.0), Some(100000.0), "Number of wave components of the irregular sea"),
    param("wave.seed", 19, Key::WaveSeed, Start::Integer(1), None, None, Some(0.0), None, "Seed of the random phases: same seed, same sea"),
    param("wave.spreading", 20, Key::WaveSpreading, Start::Real(2.0), Some("1"), None, Some(0.0), Some(1000.0), "Exponent s of the cos-2s directional spreading (short-crested sea)"),
    param("wave.rampTime", 21, Key::WaveRampTime, Start::Real(20.0), Some("s"), None, Some(0.0), None, "Start-up ramp of the wave excitation"),
    tunable(param("wave.probe[1].x", 22, Key::ProbeX(0), Start::Real(25.0), Some("m"), None, Some(-1000.0), Some(1000.0), "Wave probe 1, x in the ship frame (default: the bow)")),
    tunable(param("wave.probe[1].y", 23, Key::ProbeY(0), Start::Real(0.0), Some("m"), None, Some(-1000.0), Some(1000.0), "Wave probe 1, y in the ship frame (to port)")),
    tunable(param("wave.probe[2].x", 24, Key::ProbeX(1), Start::Real(15.0), Some("m"), None, Some(-1000.0), Some(1000.0), "Wave probe 2, x in the ship frame (default: the seed's wing station)")),
    tunable(param("wave.probe[2].y", 25, Key::ProbeY(1), Start::Real(0.0), Some("m"), None, Some(-1000.0), Some(1000.0), "Wave probe 2, y in the ship frame (to port)")),
    tunable(param("wave.probe[3].x", 26, Key::ProbeX(2), Start::Real(-25.0), Some("m"), None, Some(-1000.0), Some(1000.0), "Wave probe 3, x in the ship frame (default: the stern)")),
    tunable(param("wave.probe[3].y", 27, Key::ProbeY(2), Start::Real(0.0), Some("m"), None, Some(-1000.0), Some(1000.0), "Wave probe 3, y in the ship frame (to port)")),
    param("water.depth", 30, Key::WaterDepth, Start::Real(0.0), Some("m"), None, Some(0.0), None, "Water depth; 0 = deep water"),
    param("water.density", 31, Key::WaterDensity, Start::Real(1025.0), Some("kg/m3"), None, Some(900.0), Some(1100.0), "Water density"),
    param("ship.motion", 50, Key::ShipMotionMode, Start::Integer(0), None, None, Some(0.0), Some(2.0), "How the ship moves: 0 free (its equations of motion), 1 forced harmonic (ship.forced.*: each dof A cos(w t + phase) from the start of the simulation, exactly), 2 from the inputs ship.input.* (sampled at each step's start, the acceleration held over the step); in 1 and 2 the foils act on that motion and foils.forceOnShip / momentOnShip are their loads (the hull's forces are not computed)"),
    param("ship.speedMode", 61, Key::ShipSpeedMode, Start::Integer(0), None, None, Some(0.0), Some(1.0), "Forward speed: 0 prescribed at ship.speed (the seakeeping at constant speed), 1 free-running from ship.speed (0: from rest): (m + a11) du/dt = ship.propulsionThrust + the foils' thrust + ship.externalForce.surge - the calm-water resistance at u - ship.addedResistance; the resistance, the foils' inflow and the phase of the sea (the encounter frequency) follow u, the hull's radiation and excitation amplitudes stay those at ship.speed; needs ship.motion = 0 and a calm-water resistance"),
    param("ship.addedResistanceOfMotions.enabled", 62, Key::EstimateAddedResistanceOfMotions, Start::Boolean(true), None, None, None, None, "Estimate ship.addedResistanceOfMotions as the ship runs (where ship.meanAddedResistance is estimated): 1 + 4 states per wave component in the RK4, about 10 % of a step of the default scenario; false: 0"),
    param("ship.restraint", 60, Key::ShipRestraint, Start::Integer(0), None, None, Some(0.0), Some(1.0), "Rig restraint of the free ship (ship.motion = 0): 0 none, 1 heave and pitch only (sway and roll held at zero, as a towing-tank model; a hull with GM <= 0 needs it)"),
    param("ship.forced.frequency", 51, Key::ForcedFrequency, Start::Real(1.0), Some("rad/s"), Some("deg/s"), Some(1e-3), Some(100.0), "Angular frequency of the forced harmonic motion (ship.motion = 1) and of the forced foil pitch (foil[i].pitchMode = 4)"),
    param("ship.forced.swayAmplitude", 52, Key::ForcedAmplitude(0), Start::Real(0.0), Some("m"), None, Some(-100.0), Some(100.0), "Forced sway amplitude A (ship.motion = 1)"),
    param("ship.forced.heaveAmplitude", 53, Key::ForcedAmplitude(1), Start::Real(0.0), Some("m"), None, Some(-100.0), Some(100.0), "Forced heave amplitude A (ship.motion = 1)"),
    param("ship.forced.rollAmplitude", 54, Key::ForcedAmplitude(2), Start::Real(0.0), Some("rad"), DEG, Some(-1.0), Some(1.0), "Forced roll amplitude A (ship.motion = 1)"),
    param("ship.forced.pitchAmplitude", 55, Key::ForcedAmplitude(3), Start::Real(0.0), Some("rad"), DEG, Some(-1.0), Some(1.0), "Forced pitch amplitude A (ship.motion = 1)"),
    param("ship.forced.swayPhase", 56, Key::ForcedPhase(0), Start::Real(0.0), Some("rad"), DEG, Some(-100.0), Some(100.0), "Phase of the forced sway, A cos(w t + phase)"),
    param("ship.forced.heavePhase", 57, Key::ForcedPhase(1), Start::Real(0.0), Some("rad"), DEG, Some(-100.0), Some(100.0), "Phase of the forced heave, A cos(w t + phase)"),
    param("ship.forced.rollPhase", 58, Key::ForcedPhase(2), Start::Real(0.0), Some("rad"), DEG, Some(-100.0), Some(100.0), "Phase of the forced roll, A cos(w t + phase)"),
    param("ship.forced.pitchPhase", 59, Key::ForcedPhase(3), Start::Real(0.0), Some("rad"), DEG, Some(-100.0), Some(100.0), "Phase of the forced pitch, A cos(w t + phase)"),
    param("solver.step", 40, Key::SolverStep, Start::Real(0.0), Some("s"), None, Some(0.0), Some(0.1), "Largest internal RK4 step; each communication step is split into equal sub-steps. 0: chosen from the ship's fastest linear modes and the sea's highest encounter frequency (solver.stepUsed)"),
    // --- inputs (100..199)
    input("ship.externalForce.sway", 100, 0, "N", "External force on the ship, sway (to port), at G"),
    input("ship.externalForce.heave", 101, 1, "N", "External force on the ship, heave (up), at G"),
    input("ship.externalMoment.roll", 102, 2, "N.m", "External moment about G, roll (starboard down)"),
    input("ship.externalMoment.pitch", 103, 3, "N.m", "External moment about G, pitch (bow down)"),
    keyed_input("ship.propulsionThrust", 104, Key::PropulsionThrust, "N", "Propulsion thrust along +x of a free-running ship (ship.speedMode = 1; ignored at a prescribed speed)"),
    keyed_input("ship.externalForce.surge", 105, Key::ExternalSurgeForce, "N", "External force along +x on a free-running ship (ship.speedMode = 1; ignored at a prescribed speed), e.g. a tow rope or wind"),
    keyed_input("ship.input.sway", 110, Key::MotionInput(0, 0), "m", "Sway of G (to port) for ship.motion = 2"),
    keyed_input("ship.input.heave", 111, Key::MotionInput(0, 1), "m", "Heave of G (up) for ship.motion = 2"),
    shown_in(keyed_input("ship.input.roll", 112, Key::MotionInput(0, 2), "rad", "Roll (starboard down) for ship.motion = 2"), "deg"),
    shown_in(keyed_input("ship.input.pitch", 113, Key::MotionInput(0, 3), "rad", "Pitch (bow down) for ship.motion = 2"), "deg"),
    keyed_input("ship.input.swayVelocity", 114, Key::MotionInput(1, 0), "m/s", "Sway velocity for ship.motion = 2"),
    keyed_input("ship.input.heaveVelocity", 115, Key::MotionInput(1, 1), "m/s", "Heave velocity for ship.motion = 2"),
    shown_in(keyed_input("ship.input.rollVelocity", 116, Key::MotionInput(1, 2), "rad/s", "Roll velocity for ship.motion = 2"), "deg/s"),
    shown_in(keyed_input("ship.input.pitchVelocity", 117, Key::MotionInput(1, 3), "rad/s", "Pitch velocity for ship.motion = 2"), "deg/s"),
    keyed_input("ship.input.swayAcceleration", 118, Key::MotionInput(2, 0), "m/s2", "Sway acceleration for ship.motion = 2"),
    keyed_input("ship.input.heaveAcceleration", 119, Key::MotionInput(2, 1), "m/s2", "Heave acceleration for ship.motion = 2"),
    keyed_input("ship.input.rollAcceleration", 120, Key::MotionInput(2, 2), "rad/s2", "Roll acceleration for ship.motion = 2"),
    keyed_input("ship.input.pitchAcceleration", 121, Key::MotionInput(2, 3), "rad/s2", "Pitch acceleration for ship.motion = 2"),
    // --- outputs (200..299)
    real_out("ship.sway", 200, Key::Displacement(0), "m", None, "Sway of G (to port)"),
    real_out("ship.heave", 201, Key::Displacement(1), "m", None, "Heave of G (up)"),
    real_out("ship.roll", 202, Key::Displacement(2), "rad", DEG, "Roll (starboard down)"),
    real_out("ship.pitch", 203, Key::Displacement(3), "rad", DEG, "Pitch (bow down)"),
    real_out("ship.swayVelocity", 210, Key::Velocity(0), "m/s", None, "Sway velocity"),
    real_out("ship.heaveVelocity", 211, Key::Velocity(1), "m/s", None, "Heave velocity"),
    real_out("ship.rollVelocity", 212, Key::Velocity(2), "rad/s", Some("deg/s"), "Roll velocity"),
    real_out("ship.pitchVelocity", 213, Key::Velocity(3), "rad/s", Some("deg/s"), "Pitch velocity"),
    real_out("ship.swayAcceleration", 220, Key::Acceleration(0), "m/s2", None, "Sway acceleration"),
    real_out("ship.heaveAcceleration", 221, Key::Acceleration(1), "m/s2", None, "Heave acceleration"),
    real_out("ship.rollAcceleration", 222, Key::Acceleration(2), "rad/s2", None, "Roll acceleration"),
    real_out("ship.pitchAcceleration", 223, Key::Acceleration(3), "rad/s2", None, "Pitch acceleration"),
    real_out("wave.elevation", 230, Key::WaveElevation, "m", None, "Wave elevation at midship (ship-frame origin)"),
    real_out("wave.probe[1].elevation", 231, Key::ProbeElevation(0), "m", None, "Wave elevation at probe 1 (undisturbed incident sea, moving with the ship)"),
    real_out("wave.probe[2].elevation", 232, Key::ProbeElevation(1), "m", None, "Wave elevation at probe 2 (undisturbed incident sea, moving with the ship)"),
    real_out("wave.probe[3].elevation", 233, Key::ProbeElevation(2), "m", None, "Wave elevation at probe 3 (undisturbed incident sea, moving with the ship)"),
    real_out("foils.forceOnShip.surge", 240, Key::FoilLoad(0), "N", Some("kN"), "The foils' force on the ship along +x (their total thrust), every ship.motion"),
    real_out("foils.forceOnShip.sway", 241, Key::FoilLoad(1), "N", Some("kN"), "The foils' force on the ship to port, at G"),
    real_out("foils.forceOnShip.heave", 242, Key::FoilLoad(2), "N", Some("kN"), "The foils' force on the ship upwards, at G"),
    real_out("foils.momentOnShip.roll", 243, Key::FoilLoad(3), "N.m", Some("kN.m"), "The foils' moment on the ship about G, roll (starboard down)"),
    real_out("foils.momentOnShip.pitch", 244, Key::FoilLoad(4), "N.m", Some("kN.m"), "The foils' moment on the ship about G, pitch (bow down), the pitch mechanisms' moments included"),
    real_out("foils.momentOnShip.yaw", 245, Key::FoilLoad(5), "N.m", Some("kN.m"), "The foils' moment on the ship about G, yaw (bow to port), from the thrust and a vertical foil's side force"),
    real_out("foils.addedMass.sway", 246, Key::FoilAddedMass(0), "kg", None, "Sway added mass of the foils at rest: the part of foils.forceOnShip.sway proportional to -sway acceleration (a host coupling explicitly can move it to its left-hand side)"),
    real_out("foils.addedMass.heave", 247, Key::FoilAddedMass(1), "kg", None, "Heave added mass of the foils at rest (the part of foils.forceOnShip.heave proportional to -heave acceleration)"),
    real_out("foils.addedMass.roll", 248, Key::FoilAddedMass(2), "kg.m2", None, "Roll added inertia of the foils at rest"),
    real_out("foils.addedMass.pitch", 249, Key::FoilAddedMass(3), "kg.m2", None, "Pitch added inertia of the foils at rest"),
    real_out("ship.calmWaterResistance", 250, Key::CalmWaterResistance, "N", Some("kN"), "Calm-water resistance at the ship's speed: hull.resistanceTable, or Holtrop & Mennen for the hull (0, not estimated, with a warning at initialisation where the method does not apply)"),
    real_out("ship.meanAddedResistance", 251, Key::MeanAddedResistance, "N", Some("kN"), "Mean added resistance in the sea (frequency domain: Gerritsma & Beukelman's radiated energy from the bare hull's strips and RAOs plus Faltinsen's short-wave reflection; the regular wave's, or 2 int S R / zeta^2 dw of the long-crested sea; the foils' effect on the motions not included); 0 in calm water, and 0 (not estimated, with a note at initialisation) in other headings than head seas, in short-crested seas and for a catamaran"),
    real_out("ship.surgeVelocity", 252, Key::SurgeVelocity, "m/s", Some("kn"), "Forward speed u: ship.speed at a prescribed speed, the surge equation's in free running (ship.speedMode = 1)"),
    real_out("ship.distance", 253, Key::Distance, "m", None, "Distance run since the start (ship.speed times the time at a prescribed speed)"),
    real_out("ship.surgeAcceleration", 254, Key::SurgeAcceleration, "m/s2", None, "du/dt of a free-running ship (0 at a prescribed speed)"),
    real_out("ship.addedResistance", 255, Key::AddedResistance, "N", Some("kN"), "The added resistance now: the mean added resistance at the forward speed (ship.meanAddedResistance at a prescribed speed; in free running the radiated-energy method's at 0, 0.5, 1 and 1.5 times ship.speed, linear between them, its value at rest for a ship moving astern) times the square of the wave ramp (the method gives the mean only: the slowly varying part of the second-order force is not modelled); the force on a free-running ship's surge, always astern"),
    real_out("ship.meanSpeed", 256, Key::MeanSpeed, "m/s", Some("kn"), "Mean forward speed since the start, ship.distance over the time (ship.surgeVelocity at the start)"),
    real_out("ship.propulsionWork", 257, Key::PropulsionWork, "J", Some("MJ"), "Work of ship.propulsionThrust on a free-running ship since the start (0 at a prescribed speed)"),
    real_out("foils.thrustWork", 258, Key::FoilThrustWork, "J", Some("MJ"), "Work of the foils' thrust on a free-running ship since the start (0 at a prescribed speed); with ship.propulsionWork, ship.resistanceWork, ship.externalWork and 1/2 (hull.mass + hull.surgeAddedMass) u^2 the surge's energy balance"),
    real_out("ship.resistanceWork", 259, Key::ResistanceWork, "J", Some("MJ"), "Work done against the calm-water and the added resistance by a free-running ship since the start (0 at a prescribed speed)"),
    real_out("ship.externalWork", 260, Key::ExternalWork, "J", Some("MJ"), "Work of ship.externalForce.surge on a free-running ship since the start (0 at a prescribed speed)"),
    real_out("ship.addedResistanceOfMotions", 261, Key::AddedResistanceOfMotions, "N", Some("kN"), "Running mean added resistance since the start from the ship's own time-domain heave and pitch, the foils' effect on them included: each wave component's heave and pitch per unit amplitude by demodulation against its phasor at midship, then the radiated energy (Gerritsma & Beukelman) plus the short-wave reflection per component (the frequency-domain method of ship.meanAddedResistance on the motions as they are); converges over runs long against the sea's beat periods (sea condition 5: within 1.2 % of the bare hull's frequency-domain mean in 3 h); 0 where ship.meanAddedResistance is not estimated"),
    // --- calculated parameters (300..399)
    calculated("hull.volume", 300, Key::HullVolume, "m3", "Displaced volume from the hull geometry"),
    calculated("hull.mass", 301, Key::HullMass, "kg", "Ship mass"),
    calculated("hull.GM", 302, Key::HullGM, "m", "Transverse metacentric height"),
    calculated("hull.GML", 303, Key::HullGML, "m", "Longitudinal metacentric height about G"),
    calculated("hull.length", 304, Key::HullLength, "m", "Length between the end stations of the hull in use"),
    calculated("hull.beam", 305, Key::HullBeam, "m", "Largest waterline beam"),
    calculated("hull.draft", 306, Key::HullDraft, "m", "Largest draft"),
    calculated("hull.LCB", 307, Key::HullLCB, "m", "Longitudinal centre of buoyancy, forward of midship"),
    calculated("hull.KB", 308, Key::HullKB, "m", "Centre of buoyancy above the keel"),
    calculated("hull.KGused", 309, Key::HullKGOut, "m", "Centre of gravity above the keel, as used"),
    calculated("hull.naturalPeriod.heave", 310, Key::NaturalPeriod(1), "s", "Undamped heave natural period at speed, with added mass"),
    calculated("hull.naturalPeriod.roll", 311, Key::NaturalPeriod(2), "s", "Undamped roll natural period at speed, with added mass; 0 when ship.restraint holds roll"),
    calculated("hull.naturalPeriod.pitch", 312, Key::NaturalPeriod(3), "s", "Undamped pitch natural period at speed, with added mass"),
    calculated("hull.surgeAddedMass", 314, Key::SurgeAddedMass, "kg", "Surge added mass a11 of the free-running ship: a BEM database's at its lowest frequency, else Lamb's prolate spheroid of the hull's length and volume with its mirror image (k1 rho V)"),
    calculated("solver.stepUsed", 313, Key::SolverStepUsed, "s", "Largest internal RK4 step in use: solver.step, or the automatic one"),
];

/// Every variable, in value-reference order within each group (the ship's, then the foils').
pub fn variables() -> &'static [Variable] {
    static ALL: LazyLock<Vec<Variable>> = LazyLock::new(|| {
        let mut all = VARIABLES.to_vec();
        all.extend(foil_variables());
        // Grouped like the static part: parameters, inputs, outputs, calculated parameters
        // (a stable sort keeps the ship's variables first within each group).
        all.sort_by_key(|v| match v.causality {
            Causality::Parameter => 0,
            Causality::Input => 1,
            Causality::Output => 2,
            Causality::CalculatedParameter => 3,
        });
        all
    });
    &ALL
}

/// The variable of a value reference and type, if any.
pub fn variable(value_reference: u32, var_type: VarType) -> Option<&'static Variable> {
    variable_index(value_reference, var_type).map(|i| &variables()[i])
}

/// The index in `variables()` of the variable with this value reference and type: a direct
/// look-up in a table per type indexed by the value reference, as every fmi2Get/Set of every
/// variable goes through it (a hash of the pair cost about 250 instructions a variable).
pub fn variable_index(value_reference: u32, var_type: VarType) -> Option<usize> {
    static INDEX: LazyLock<[Vec<u32>; 4]> = LazyLock::new(|| {
        let mut by_type: [Vec<u32>; 4] = Default::default();
        for (i, v) in variables().iter().enumerate() {
            let column = &mut by_type[v.var_type as usize];
            let vr = v.value_reference as usize;
            if column.len() <= vr {
                column.resize(vr + 1, NO_VARIABLE);
            }
            column[vr] = i as u32;
        }
        by_type
    });
    let column = &INDEX[var_type as usize];
    match column.get(value_reference as usize) {
        Some(&i) if i != NO_VARIABLE => Some(i as usize),
        _ => None,
    }
}

/// A value reference of a type that no variable has.
const NO_VARIABLE: u32 = u32::MAX;

/// The index in `variables()` of the variable of `key`.
pub fn key_index(key: Key) -> Option<usize> {
    static INDEX: LazyLock<HashMap<Key, usize>> = LazyLock::new(|| {
        let all = variables();
        (0..all.len()).map(|i| (all[i].key, i)).collect()
    });
    INDEX.get(&key).copied()
}

// ---------------------------------------------------------------------------------------------
// Foils (DESIGN.md "Interface contract": foil[1]..foil[4])
// ---------------------------------------------------------------------------------------------

/// Value reference of `foils.totalThrust`.
pub const FOILS_TOTAL_THRUST_VR: u32 = 1000;

/// Value reference of foil slot `slot` (0-based), entry `k` of its block.
pub const fn foil_value_reference(slot: usize, k: u32) -> u32 {
    1000 + 100 * (slot as u32 + 1) + k
}

/// Start values of one foil slot.
#[derive(Debug, Clone, Copy, PartialEq)]
struct FoilDefaults {
    enabled: bool,
    vertical: bool,
    x: f64,
    z: f64,
    sweep_deg: f64,
    pivot: f64,
}

/// foil[1] (and the disabled copies foil[3], foil[4]): the core seed's horizontal wing, 15 m
/// forward of midship, root pivot 3.6 m below the calm waterline; foil[2]: the seed's vertical
/// wing-keel (DESIGN.md), disabled.
fn foil_defaults(slot: usize) -> FoilDefaults {
    let wing = FoilDefaults {
        enabled: slot == 0,
        vertical: false,
        x: 15.0,
        z: -3.6,
        sweep_deg: 9.4,
        pivot: 0.25,
    };
    if slot == 1 {
        FoilDefaults {
            enabled: false,
            vertical: true,
            x: 0.0,
            z: -2.8,
            sweep_deg: 1.6,
            pivot: 1.0 / 3.0,
        }
    } else {
        wing
    }
}

fn leak(s: String) -> &'static str {
    // Built once (the table is a lazily initialised constant): the names live as long as the
    // program, like the static ones.
    Box::leak(s.into_boxed_str())
}

/// The foil block: foils.totalThrust, then per slot its parameters, input and outputs.
fn foil_variables() -> Vec<Variable> {
    let mut out = vec![real_out(
        "foils.totalThrust",
        FOILS_TOTAL_THRUST_VR,
        Key::FoilsTotalThrust,
        "N",
        Some("kN"),
        "Sum of the thrust of the enabled foils (positive forward)",
    )];
    out.push(real_out(
        "foils.meanThrustShare",
        FOILS_TOTAL_THRUST_VR + 1,
        Key::FoilsMeanThrustShare,
        "1",
        None,
        "The foils' mean thrust since the start of the run (the sum of foil[i].meanThrust) over the mean total resistance, ship.calmWaterResistance + ship.meanAddedResistance (0 when neither is estimated); in free running (ship.speedMode = 1) the foils' share of the work against the resistance, foils.thrustWork / ship.resistanceWork",
    ));
    out.push(real_out(
        "foils.meanEffectivePower",
        FOILS_TOTAL_THRUST_VR + 2,
        Key::FoilsMeanEffectivePower,
        "W",
        Some("kW"),
        "The effective power the foils save since the start of the run: their mean thrust times ship.speed at a prescribed speed, foils.thrustWork over the time in free running (the propulsion's effective power they replace)",
    ));
    out.push(real_out(
        "foils.speedGain",
        FOILS_TOTAL_THRUST_VR + 3,
        Key::FoilsSpeedGain,
        "m/s",
        Some("kn"),
        "Free running (ship.speedMode = 1): ship.meanSpeed minus the steady speed the ship would have without the foils' thrust at the same propulsion and external force (where the calm-water resistance plus ship.meanAddedResistance equals them); 0 at a prescribed speed",
    ));
    for slot in 0..FOIL_SLOTS {
        out.extend(foil_slot_variables(slot));
    }
    out
}

fn foil_slot_variables(slot: usize) -> Vec<Variable> {
    let d = foil_defaults(slot);
    let n = slot + 1;
    let name = |field: &str| leak(format!("foil[{n}].{field}"));
    let p = |field: &str, which: FoilParam, start: Start, unit, display, min, max, text: &str| {
        param(
            name(field),
            foil_value_reference(slot, which as u32),
            Key::FoilParameter(slot, which),
            start,
            unit,
            display,
            min,
            max,
            leak(format!("Foil {n}: {text}")),
        )
    };
    let m = Some("m");
    let mut v = vec![
        p("enabled", FoilParam::Enabled, Start::Boolean(d.enabled), None, None, None, None, "attached to the ship"),
        p("arrangement", FoilParam::Arrangement, Start::Integer(d.vertical as i32), None, None, Some(0.0), Some(1.0), "0 horizontal (span across, root chord on the plane of symmetry; driven by heave and pitch), 1 vertical wing-keel (root chord at the upper end, span downwards; driven by sway and roll)"),
        p("x", FoilParam::X, Start::Real(d.x), m, None, Some(-1000.0), Some(1000.0), "pivot of the root chord, x in the ship frame (forward of midship)"),
        p("y", FoilParam::Y, Start::Real(0.0), m, None, Some(-1000.0), Some(1000.0), "pivot of the root chord, y in the ship frame (to port)"),
        p("z", FoilParam::Z, Start::Real(d.z), m, None, Some(-1000.0), Some(0.0), "pivot of the root chord, z in the ship frame (up from the calm waterline: negative, submerged; the upper end of a vertical foil)"),
        p("span", FoilParam::Span, Start::Real(6.0), m, None, Some(1e-3), Some(100.0), "full span (tip to tip for a horizontal foil, root to tip for a vertical one)"),
        p("chordRoot", FoilParam::ChordRoot, Start::Real(1.0), m, None, Some(1e-3), Some(50.0), "root chord"),
        p("chordTip", FoilParam::ChordTip, Start::Real(0.5), m, None, Some(1e-3), Some(50.0), "tip chord"),
        p("sweep", FoilParam::Sweep, Start::Real(d.sweep_deg.to_radians()), Some("rad"), DEG, Some(-PI / 3.0), Some(PI / 3.0), "leading-edge sweep, positive swept back"),
        p("pivot", FoilParam::Pivot, Start::Real(d.pivot), Some("1"), None, Some(0.0), Some(1.0), "chord fraction of the pitch axis from the leading edge"),
        p("pitchMode", FoilParam::PitchMode, Start::Integer(1), None, None, Some(0.0), Some(4.0), "pitch relative to the hull: 0 fixed at neutralPitch, 1 active: w times the angle of the relative inflow at the foil, atan((hd - v_wave)/(U - u_wave)) (core seed eq. 2; the wave terms only with waveCorrected; defined at every speed, U = 0 included), its reference set by pitchReference, 2 torsion spring about neutralPitch (its own degree of freedom: springStiffness, pitchDamping, pitchInertia), 3 follows the pitchCommand input through a first-order actuator (actuatorTimeConstant, pitchRateLimit), 4 forced harmonic pitch about neutralPitch (forcedPitchAmplitude, forcedPitchPhase, ship.forced.frequency)"),
        p("w", FoilParam::W, Start::Real(0.5), Some("1"), None, Some(0.0), Some(1.0), "feathering parameter of the active pitch rule, pitchMode 1 (0 fixed, 1 feathering)"),
        p("springStiffness", FoilParam::SpringStiffness, Start::Real(DEFAULT_SPRING_STIFFNESS), Some("N.m/rad"), None, Some(0.0), None, "torsion spring stiffness between foil and hull, pitchMode 2 (must be > 0 there)"),
        p("chi", FoilParam::Chi, Start::Real(1.0), Some("1"), None, Some(1e-6), Some(2.0), "correction factor of the 3D factor AR/(AR + 2) chi (core seed eq. 14), in (0, 2]"),
        p("pitchInertia", FoilParam::PitchInertia, Start::Real(100.0), Some("kg.m2"), None, Some(0.0), None, "structural pitch inertia of the foil about its pitch axis, pitchMode 2 (the added inertia of the water is added by the model)"),
        p("pitchDamping", FoilParam::PitchDamping, Start::Real(0.0), Some("N.m.s/rad"), None, Some(0.0), None, "damper between foil and hull, pitchMode 2 (the power it absorbs is harvested)"),
        p("neutralPitch", FoilParam::NeutralPitch, Start::Real(0.0), Some("rad"), DEG, Some(-MAX_FOIL_PITCH_RAD), Some(MAX_FOIL_PITCH_RAD), "pitch relative to the hull, nose up: the fixed angle of pitchMode 0 and the spring's neutral angle of pitchMode 2"),
        p("pitchRateLimit", FoilParam::PitchRateLimit, Start::Real(0.5), Some("rad/s"), Some("deg/s"), Some(1e-6), Some(100.0), "largest pitch rate of the actuator, pitchMode 3"),
        p("actuatorTimeConstant", FoilParam::ActuatorTimeConstant, Start::Real(0.2), Some("s"), None, Some(1e-3), Some(100.0), "time constant of the first-order pitch actuator, pitchMode 3 (the pitch acceleration, which carries the foil's added-mass loads, counts each change of pitchCommand spread over the communication step it starts: accurate for a time constant well above the step)"),
        p("waveCorrected", FoilParam::WaveCorrected, Start::Boolean(true), None, None, None, None, "the active pitch rule of pitchMode 1 includes the wave's orbital velocity at the reference point in the inflow angle (second seed eq. 3.5); false: the inflow from the foil's own motion, atan(hd/U) (core seed eq. 2)"),
        p("unsteady", FoilParam::Unsteady, Start::Boolean(true), None, None, None, None, "unsteady circulation (Wagner and Kuessner lag states: Theodorsen C(k) for harmonic motion); false: quasi-steady, C(k) = S(k) = 1 (the core seed's linear theory)"),
        p("stall", FoilParam::Stall, Start::Boolean(true), None, None, None, None, "NACA 0012 static polar with stall and post-stall; false: the attached lift line at every angle"),
        p("dynamicStall", FoilParam::DynamicStall, Start::Boolean(true), None, None, None, None, "Hansen-Gaunaa-Madsen dynamic stall (pressure lag T_p = 1.7, separation lag T_f = 3 in reduced time; the default, as it matches flapping-foil experiments better); false: static polar (only with stall)"),
        p("freeSurface", FoilParam::FreeSurface, Start::Boolean(true), None, None, None, None, "free-surface factor on the lift of a horizontal foil: the linear steady theory at each strip's submergence and depth Froude number (the loss of lift of an emerged strip is always applied, to vertical foils too)"),
        p("forcedPitchAmplitude", FoilParam::ForcedPitchAmplitude, Start::Real(0.0), Some("rad"), DEG, Some(0.0), Some(PI / 2.0), "amplitude of the forced harmonic pitch of pitchMode 4: neutralPitch + amplitude cos(w t + phase) relative to the hull, w = ship.forced.frequency"),
        p("forcedPitchPhase", FoilParam::ForcedPitchPhase, Start::Real(0.0), Some("rad"), DEG, Some(-100.0), Some(100.0), "phase of the forced harmonic pitch of pitchMode 4"),
        p("viscousDrag", FoilParam::ViscousDrag, Start::Boolean(true), None, None, None, None, "profile drag from the smooth-plate friction line (laminar below Re 5e5, ITTC-57 behind a laminar run above); false: no profile drag (the separated flow's pressure drag belongs to stall)"),
        p("finiteSpan", FoilParam::FiniteSpan, Start::Boolean(true), None, None, None, None, "finite-span factor AR/(AR + 2) chi on the circulatory lift (core seed eq. 14) and induced drag; false: the 2D section"),
        p("pitchReference", FoilParam::PitchReference, Start::Integer(0), None, None, Some(0.0), Some(1.0), "reference of the active rule of pitchMode 1: 0 hull (the rule sets the pitch relative to the hull, core seed eq. 13; the ship's pitch still tilts the foil), 1 earth (the foil's absolute angle is held at the rule's angle against the horizon, seed eq. 3 read literally; a vertical foil is the same in both)"),
    ];
    v.push(Variable {
        name: name("pitchCommand"),
        value_reference: foil_value_reference(slot, FOIL_PITCH_COMMAND_K),
        var_type: VarType::Real,
        causality: Causality::Input,
        variability: Variability::Continuous,
        initial: None,
        unit: Some("rad"),
        display_unit: DEG,
        start: Some(Start::Real(0.0)),
        min: Some(-MAX_FOIL_PITCH_RAD),
        max: Some(MAX_FOIL_PITCH_RAD),
        description: leak(format!(
            "Foil {n}: commanded pitch relative to the hull, nose up, for pitchMode 3 (other modes ignore it); takes effect at the next step"
        )),
        key: Key::FoilPitchCommand(slot),
    });
    let o = |field: &str, which: FoilOut, unit: &'static str, display, text: &str| {
        real_out(
            name(field),
            foil_value_reference(slot, 50 + which as u32),
            Key::FoilOutput(slot, which),
            unit,
            display,
            leak(format!("Foil {n}: {text} (0 when disabled)")),
        )
    };
    v.extend([
        o("thrust", FoilOut::Thrust, "N", Some("kN"), "force along +x, positive forward"),
        o("lift", FoilOut::Lift, "N", Some("kN"), "circulatory lift normal to the effective inflow"),
        o("verticalForce", FoilOut::VerticalForce, "N", Some("kN"), "vertical force of the water on the foil (up), added mass included; 0 for a vertical foil"),
        o("sideForce", FoilOut::SideForce, "N", Some("kN"), "side force of the water on the foil (to port), added mass included; 0 for a horizontal foil"),
        o("rollMoment", FoilOut::RollMoment, "N.m", Some("kN.m"), "roll moment of the foil's force about G (starboard down)"),
        o("angleOfAttack", FoilOut::AngleOfAttack, "rad", DEG, "span-weighted mean effective angle of attack"),
        o("pitchAngle", FoilOut::PitchAngle, "rad", DEG, "pitch relative to the hull (nose up for a horizontal foil, nose to port for a vertical one)"),
        o("pitchRate", FoilOut::PitchRate, "rad/s", Some("deg/s"), "rate of the pitch relative to the hull"),
        o("verticalMotion", FoilOut::VerticalMotion, "m", None, "displacement of the root pivot normal to the foil (up for a horizontal foil, to port for a vertical one)"),
        o("pivotTorque", FoilOut::PivotTorque, "N.m", Some("kN.m"), "water's moment on the foil about its pitch axis, nose up (the actuator holds its opposite)"),
        o("actuationPower", FoilOut::ActuationPower, "W", Some("kW"), "power the actuator delivers to the foil (pitchMode 2: the power the hull delivers through spring and damper)"),
        o("shipPower", FoilOut::ShipPower, "W", Some("kW"), "power the ship's motion delivers to the foil"),
        o("wavePower", FoilOut::WavePower, "W", Some("kW"), "power the wave orbital flow delivers to the foil"),
        o("meanThrust", FoilOut::MeanThrust, "N", Some("kN"), "running mean of the thrust since the start"),
        o("meanActuationPower", FoilOut::MeanActuationPower, "W", Some("kW"), "running mean of the actuation power since the start (pitchMode 2: minus the damper's harvested power)"),
        o("meanShipPower", FoilOut::MeanShipPower, "W", Some("kW"), "running mean of shipPower since the start"),
        o("meanWavePower", FoilOut::MeanWavePower, "W", Some("kW"), "running mean of wavePower since the start"),
        o("dissipatedPower", FoilOut::DissipatedPower, "W", Some("kW"), "power the water dissipates in the foil's drag and wake (actuationPower + shipPower + wavePower = thrust U + dissipatedPower in the mean)"),
        o("meanDissipatedPower", FoilOut::MeanDissipatedPower, "W", Some("kW"), "running mean of dissipatedPower since the start"),
        o("inflowAngle", FoilOut::InflowAngle, "rad", DEG, "angle of the line of the relative inflow at the active rule's reference point (the pivot of a horizontal foil, midspan of a vertical one), the wave's orbital velocity included: atan((hd - v_w)/(U + u_s - u_w)), faded below 0.1 m/s of axial inflow; the angle pitchMode 1 with waveCorrected multiplies by w, in every pitch mode (an external controller's input)"),
        o("normalVelocity", FoilOut::NormalVelocity, "m/s", None, "velocity of the active rule's reference point along the foil normal (up for a horizontal foil, to port for a vertical one), the ship's motion only"),
    ]);
    v
}

/// SI base-unit exponents of a unit (FMI 2.0 `BaseUnit`; factor 1, offset 0 throughout).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BaseUnitExponents {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
}

/// A display unit: `display = factor * value + offset` (FMI 2.0 section 2.2.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

/// A unit of the table with its base-unit exponents and display units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDefinition {
    pub name: &'static str,
    pub base: BaseUnitExponents,
    pub display_units: &'static [DisplayUnit],
}

const fn exponents(kg: i32, m: i32, s: i32, rad: i32) -> BaseUnitExponents {
    BaseUnitExponents {
        kg,
        m,
        s,
        a: 0,
        k: 0,
        mol: 0,
        cd: 0,
        rad,
    }
}

const fn unit(
    name: &'static str,
    base: BaseUnitExponents,
    display_units: &'static [DisplayUnit],
) -> UnitDefinition {
    UnitDefinition {
        name,
        base,
        display_units,
    }
}

const fn display(name: &'static str, factor: f64) -> DisplayUnit {
    DisplayUnit {
        name,
        factor,
        offset: 0.0,
    }
}

/// deg per rad.
pub const DEG_PER_RAD: f64 = 180.0 / PI;
/// kn per m/s: 1 kn = 1852 m / 3600 s exactly.
pub const KN_PER_M_S: f64 = 3600.0 / 1852.0;

static UNITS: &[UnitDefinition] = &[
    unit("1", exponents(0, 0, 0, 0), &[]),
    unit("m", exponents(0, 1, 0, 0), &[]),
    unit("s", exponents(0, 0, 1, 0), &[]),
    unit("rad", exponents(0, 0, 0, 1), &[display("deg", DEG_PER_RAD)]),
    unit("kg", exponents(1, 0, 0, 0), &[display("t", 1e-3)]),
    unit("N", exponents(1, 1, -2, 0), &[display("kN", 1e-3)]),
    unit("N.m", exponents(1, 2, -2, 0), &[display("kN.m", 1e-3)]),
    unit("m/s", exponents(0, 1, -1, 0), &[display("kn", KN_PER_M_S)]),
    unit("m/s2", exponents(0, 1, -2, 0), &[]),
    unit(
        "rad/s",
        exponents(0, 0, -1, 1),
        &[display("deg/s", DEG_PER_RAD)],
    ),
    unit(
        "rad/s2",
        exponents(0, 0, -2, 1),
        &[display("deg/s2", DEG_PER_RAD)],
    ),
    unit("kg/m3", exponents(1, -3, 0, 0), &[]),
    unit("W", exponents(1, 2, -3, 0), &[display("kW", 1e-3)]),
    unit("J", exponents(1, 2, -2, 0), &[display("MJ", 1e-6)]),
    unit("N.m/rad", exponents(1, 2, -2, -1), &[]),
    unit("N.m.s/rad", exponents(1, 2, -1, -1), &[]),
    unit("kg.m2", exponents(1, 2, 0, 0), &[]),
    unit("m3", exponents(0, 3, 0, 0), &[]),
];

/// Every unit a variable of the table may name, with its display units.
pub fn units() -> &'static [UnitDefinition] {
    UNITS
}

/// The unit definition of a unit name, if the table defines it.
pub fn unit_definition(name: &str) -> Option<&'static UnitDefinition> {
    UNITS.iter().find(|u| u.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_and_value_references_are_unique_per_type() {
        let mut names = HashSet::new();
        let mut refs = HashSet::new();
        for v in variables() {
            assert!(names.insert(v.name), "duplicate name {}", v.name);
            assert!(
                refs.insert((v.value_reference, v.var_type as u8)),
                "duplicate vr {}",
                v.value_reference
            );
        }
    }

    #[test]
    fn the_value_reference_lookup_finds_each_variable_and_nothing_else() {
        let all = variables();
        let types = [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
        ];
        let largest = all.iter().map(|v| v.value_reference).max().unwrap();
        for vr in 0..=largest + 1 {
            for t in types {
                let linear = all
                    .iter()
                    .position(|v| v.value_reference == vr && v.var_type == t);
                assert_eq!(variable_index(vr, t), linear, "vr {vr} {t:?}");
            }
        }
        assert_eq!(variable_index(u32::MAX, VarType::Real), None);
    }

    #[test]
    fn foil_value_references_follow_1000_plus_100_i_plus_k() {
        let vr_of = |name: &str| {
            variables()
                .iter()
                .find(|v| v.name == name)
                .unwrap_or_else(|| panic!("{name} missing"))
                .value_reference
        };
        assert_eq!(vr_of("foils.totalThrust"), 1000);
        assert_eq!(vr_of("foil[1].enabled"), 1100);
        assert_eq!(vr_of("foil[2].pitchInertia"), 1214);
        assert_eq!(vr_of("foil[3].waveCorrected"), 1319);
        assert_eq!(vr_of("foil[4].pitchCommand"), 1420);
        assert_eq!(vr_of("foil[4].freeSurface"), 1424);
        assert_eq!(vr_of("foil[3].pitchReference"), 1325);
        assert_eq!(vr_of("foil[2].forcedPitchPhase"), 1227);
        assert_eq!(vr_of("foil[1].thrust"), 1150);
        assert_eq!(vr_of("foil[1].pitchRate"), 1162);
        assert_eq!(vr_of("foil[4].meanWavePower"), 1466);
        assert_eq!(vr_of("foil[2].meanDissipatedPower"), 1268);
        assert_eq!(vr_of("foil[1].inflowAngle"), 1169);
        assert_eq!(vr_of("foil[3].normalVelocity"), 1370);
        // Every slot has the same 29 parameters, one input and 21 outputs, within its block.
        for slot in 0..FOIL_SLOTS {
            let block = variables()
                .iter()
                .filter(|v| matches!(v.key, Key::FoilParameter(s, _) | Key::FoilPitchCommand(s) | Key::FoilOutput(s, _) if s == slot))
                .collect::<Vec<_>>();
            assert_eq!(block.len(), 29 + 1 + 21);
            let base = foil_value_reference(slot, 0);
            assert!(block
                .iter()
                .all(|v| (base..base + 100).contains(&v.value_reference)));
        }
    }

    #[test]
    fn the_design_contract_names_exist() {
        for name in [
            "ship.speed",
            "hull.preset",
            "hull.database",
            "hull.rollDampingRatio",
            "wave.kind",
            "wave.amplitude",
            "wave.period",
            "wave.heading",
            "wave.Hs",
            "wave.Tp",
            "wave.spectrum",
            "wave.gamma",
            "wave.components",
            "wave.seed",
            "wave.rampTime",
            "water.depth",
            "water.density",
            "solver.step",
            "ship.externalForce.sway",
            "ship.externalForce.heave",
            "ship.externalMoment.roll",
            "ship.externalMoment.pitch",
            "ship.sway",
            "ship.heave",
            "ship.roll",
            "ship.pitch",
            "ship.swayVelocity",
            "ship.heaveVelocity",
            "ship.rollVelocity",
            "ship.pitchVelocity",
            "wave.elevation",
        ] {
            assert!(variables().iter().any(|v| v.name == name), "missing {name}");
        }
    }

    #[test]
    fn the_issue_8_contract_names_exist() {
        let mut names: Vec<String> = [
            "ship.motion",
            "ship.forced.frequency",
            "foils.forceOnShip.surge",
            "foils.forceOnShip.sway",
            "foils.forceOnShip.heave",
            "foils.momentOnShip.roll",
            "foils.momentOnShip.pitch",
            "foils.momentOnShip.yaw",
            "foils.addedMass.heave",
        ]
        .map(String::from)
        .to_vec();
        for dof in ["sway", "heave", "roll", "pitch"] {
            names.push(format!("ship.forced.{dof}Amplitude"));
            names.push(format!("ship.forced.{dof}Phase"));
            for suffix in ["", "Velocity", "Acceleration"] {
                names.push(format!("ship.input.{dof}{suffix}"));
            }
        }
        for i in 1..=FOIL_SLOTS {
            for f in ["forcedPitchAmplitude", "forcedPitchPhase", "pitchReference"] {
                names.push(format!("foil[{i}].{f}"));
            }
        }
        for name in names {
            assert!(variables().iter().any(|v| v.name == name), "missing {name}");
        }
    }
}
