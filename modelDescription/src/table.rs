//! The variable table (DESIGN.md "Interface contract"). SI units; display units deg and kn.

use std::f64::consts::PI;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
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
    HullDatabase,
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
    // Inputs: external force and moments on sway, heave, roll, pitch
    ExternalForce(usize),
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
    NaturalPeriod(usize),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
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
    pub key: Key,
}

#[allow(clippy::too_many_arguments)]
const fn param(
    name: &'static str,
    vr: u32,
    key: Key,
    start: Start,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    min: Option<f64>,
    max: Option<f64>,
    description: &'static str,
) -> Variable {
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
        key: Key::ExternalForce(dof),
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
    param("hull.preset", 2, Key::HullPreset, Start::String("seed2013"), None, None, None, None, "Hull: seed2013 = the core seed's 50 m ship (Belibassakis & Politis 2013), fitted Lewis sections"),
    param("hull.database", 3, Key::HullDatabase, Start::String(""), None, None, None, None, "WAMIT database prefix (.1/.3/.hst, e.g. from Capytaine), relative to resources/ or absolute; empty = built-in strip theory"),
    tunable(param("hull.rollDampingRatio", 4, Key::HullRollDampingRatio, Start::Real(0.04), Some("1"), None, Some(0.0), Some(1.0), "Viscous roll damping ratio added to the radiation damping (tunable: takes effect at the next step)")),
    param("wave.kind", 10, Key::WaveKind, Start::Integer(2), None, None, Some(0.0), Some(3.0), "Sea: 0 calm, 1 regular, 2 irregular long-crested, 3 irregular short-crested"),
    param("wave.amplitude", 11, Key::WaveAmplitude, Start::Real(1.0), Some("m"), None, Some(0.0), Some(20.0), "Regular wave amplitude"),
    param("wave.period", 12, Key::WavePeriod, Start::Real(8.0), Some("s"), None, Some(1.0), Some(40.0), "Regular wave period (absolute)"),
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
    param("solver.step", 40, Key::SolverStep, Start::Real(0.01), Some("s"), None, Some(1e-4), Some(0.1), "Largest internal RK4 step; each communication step is split into equal sub-steps"),
    // --- inputs (100..199)
    input("ship.externalForce.sway", 100, 0, "N", "External force on the ship, sway (to port), at G"),
    input("ship.externalForce.heave", 101, 1, "N", "External force on the ship, heave (up), at G"),
    input("ship.externalMoment.roll", 102, 2, "N.m", "External moment about G, roll (starboard down)"),
    input("ship.externalMoment.pitch", 103, 3, "N.m", "External moment about G, pitch (bow down)"),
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
    // --- calculated parameters (300..399)
    calculated("hull.volume", 300, Key::HullVolume, "m3", "Displaced volume from the hull geometry"),
    calculated("hull.mass", 301, Key::HullMass, "kg", "Ship mass"),
    calculated("hull.GM", 302, Key::HullGM, "m", "Transverse metacentric height"),
    calculated("hull.GML", 303, Key::HullGML, "m", "Longitudinal metacentric height about G"),
    calculated("hull.naturalPeriod.heave", 310, Key::NaturalPeriod(1), "s", "Undamped heave natural period at speed, with added mass"),
    calculated("hull.naturalPeriod.roll", 311, Key::NaturalPeriod(2), "s", "Undamped roll natural period at speed, with added mass"),
    calculated("hull.naturalPeriod.pitch", 312, Key::NaturalPeriod(3), "s", "Undamped pitch natural period at speed, with added mass"),
];

/// Every variable, in value-reference order within each group.
pub fn variables() -> &'static [Variable] {
    VARIABLES
}

/// The variable of a value reference and type, if any.
pub fn variable(value_reference: u32, var_type: VarType) -> Option<&'static Variable> {
    VARIABLES
        .iter()
        .find(|v| v.value_reference == value_reference && v.var_type == var_type)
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
}
