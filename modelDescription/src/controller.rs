//! The variable table of `FoilController.fmu`, the foil pitch controller that runs next to
//! FoilHull in a co-simulation (`foilhull_model::foil_control`): its parameters (law, gains,
//! limits), inputs (FoilHull's outputs of two wings and the ship's roll) and outputs (the
//! pitch commands FoilHull's `foil[i].pitchCommand` takes in `pitchMode = 3`). Its
//! `modelDescription.xml` and GUID come from the same generator as FoilHull's.
//!
//! Value references: parameters 1-19, inputs 100 + 10 k + j for wing k (1, 2) and 130-132
//! for the ship, outputs 200 + 10 k + j and 230.

use std::sync::LazyLock;

use crate::table::{
    param, unit_definition, Causality, Initial, Start, UnitDefinition, VarType, Variability,
    Variable, MAX_FOIL_PITCH_RAD,
};
use crate::xml::{description_xml, description_xml_without_guid, FmuSpec};

/// The controller FMU's model identifier.
pub const CONTROLLER_IDENTIFIER: &str = "FoilController";
/// Its DefaultExperiment step (s): FoilHull's.
pub const CONTROLLER_STEP_SIZE_S: f64 = crate::xml::DEFAULT_STEP_SIZE_S;
/// Number of wings the controller commands (wing[1] port, wing[2] starboard).
pub const CONTROLLER_WINGS: usize = 2;

/// A wing's input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WingIn {
    InflowAngle = 1,
    NormalVelocity = 2,
    AngleOfAttack = 3,
    PitchAngle = 4,
}

/// A wing's output.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WingOut {
    PitchCommand = 1,
    TargetPitch = 2,
    PredictedFreeAngle = 3,
    Limiting = 4,
}

/// What a controller variable means (its dispatch key).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ControllerKey {
    Law,
    W,
    InflowSource,
    Speed,
    NeutralPitch,
    LimitAngleOfAttack,
    AngleOfAttackLimit,
    FreeAngleSource,
    LeadTime,
    RollEnabled,
    RollKp,
    RollKd,
    MaxPitch,
    FilterTimeConstant,
    WingInput(usize, WingIn),
    ShipRoll,
    ShipRollRate,
    ShipPitch,
    WingOutput(usize, WingOut),
    RollCommand,
}

const DEG: Option<&str> = Some("deg");

/// A controller parameter: `table::param` with its range as one optional pair.
#[allow(clippy::too_many_arguments)]
fn parameter(
    name: &'static str,
    vr: u32,
    key: ControllerKey,
    start: Start,
    unit: Option<&'static str>,
    display_unit: Option<&'static str>,
    range: Option<(f64, f64)>,
    description: &'static str,
) -> Variable<ControllerKey> {
    let (min, max) = (range.map(|r| r.0), range.map(|r| r.1));
    param(
        name,
        vr,
        key,
        start,
        unit,
        display_unit,
        min,
        max,
        description,
    )
}

fn leak(s: String) -> &'static str {
    // Built once, like FoilHull's foil slots: the names live as long as the program.
    Box::leak(s.into_boxed_str())
}

fn parameters() -> Vec<Variable<ControllerKey>> {
    use ControllerKey as K;
    let (rad, s) = (Some("rad"), Some("s"));
    let half_pi = 0.5 * std::f64::consts::PI;
    vec![
        parameter("law", 1, K::Law, Start::Integer(0), None, None, Some((0.0, 1.0)), "symmetric pitch law: 0 the active rule w phi (core seed eq. 2), 1 Naito & Isshiki's intermittent stall-avoiding control (neutralPitch while |angle of attack| <= angleOfAttackLimit, pitched back to the limit beyond it)"),
        parameter("w", 2, K::W, Start::Real(0.5), Some("1"), None, Some((0.0, 1.0)), "feathering parameter of the active rule, law 0 (0 fixed, 1 feathering)"),
        parameter("inflowSource", 3, K::InflowSource, Start::Integer(0), None, None, Some((0.0, 1.0)), "phi of the active rule: 0 the wing[k].inflowAngle input (FoilHull's foil[i].inflowAngle, the wave included: FoilHull's pitchMode 1 with waveCorrected), 1 atan(wing[k].normalVelocity / speed) from the heave velocity alone (waveCorrected false)"),
        parameter("speed", 4, K::Speed, Start::Real(5.45), Some("m/s"), Some("kn"), Some((0.0, 100.0)), "ship speed U of inflowSource 1"),
        parameter("neutralPitch", 5, K::NeutralPitch, Start::Real(0.0), rad, DEG, Some((-MAX_FOIL_PITCH_RAD, MAX_FOIL_PITCH_RAD)), "pitch of the intermittent law, and the active rule's centre"),
        parameter("limitAngleOfAttack", 6, K::LimitAngleOfAttack, Start::Boolean(false), None, None, None, "the command keeps the predicted angle of attack within +-angleOfAttackLimit (always on for law 1)"),
        parameter("angleOfAttackLimit", 7, K::AngleOfAttackLimit, Start::Real(12f64.to_radians()), rad, DEG, Some((1e-6, half_pi)), "largest |angle of attack| the command allows (Naito & Isshiki 2005: the wings stall beyond about 15 deg)"),
        parameter("freeAngleSource", 14, K::FreeAngleSource, Start::Integer(0), None, None, Some((0.0, 1.0)), "the angle of attack at zero pitch that the limit predicts: 0 kinematic, -wing[k].inflowAngle - ship.pitch (the quasi-steady angle of the relative inflow against the chord of a horizontal wing), 1 measured, wing[k].angleOfAttack - wing[k].pitchAngle (it feeds the wing's lagging circulation back into the command and can oscillate with a fast actuator)"),
        parameter("leadTime", 8, K::LeadTime, Start::Real(0.075), s, None, Some((0.0, 10.0)), "the active rule's phi and the angle of attack at zero pitch (freeAngleSource) are predicted this far ahead from their rates over the last step, against the loop's delay: a command acts one to two steps after the outputs it comes from, 1.5 steps of 0.05 s on average (a lead beyond it, for the actuator's lag, overshoots the amplitude at the higher encounter frequencies)"),
        parameter("roll.enabled", 9, K::RollEnabled, Start::Boolean(false), None, None, None, "roll control: wing[1] (port) pitched by -p, wing[2] (starboard) by +p, p = roll.kp ship.roll + roll.kd ship.rollRate"),
        parameter("roll.kp", 10, K::RollKp, Start::Real(1.0), Some("1"), None, Some((-100.0, 100.0)), "antisymmetric pitch per radian of roll"),
        parameter("roll.kd", 11, K::RollKd, Start::Real(1.0), s, None, Some((-100.0, 100.0)), "antisymmetric pitch per rad/s of roll rate"),
        parameter("maxPitch", 12, K::MaxPitch, Start::Real(MAX_FOIL_PITCH_RAD), rad, DEG, Some((1e-6, MAX_FOIL_PITCH_RAD)), "largest |pitch command| (FoilHull accepts up to 0.5 rad)"),
        parameter("filterTimeConstant", 13, K::FilterTimeConstant, Start::Real(0.0), s, None, Some((0.0, 100.0)), "first-order filter on the commands (exact for inputs held over a step); 0: none"),
    ]
}

fn inputs() -> Vec<Variable<ControllerKey>> {
    let mut v = Vec::new();
    for k in 0..CONTROLLER_WINGS {
        let n = k + 1;
        let side = if k == 0 {
            "port, or the only wing"
        } else {
            "starboard"
        };
        let input =
            |field: &str, which: WingIn, unit: &'static str, display, text: &str| Variable {
                name: leak(format!("wing[{n}].{field}")),
                value_reference: 100 + 10 * n as u32 + which as u32,
                var_type: VarType::Real,
                causality: Causality::Input,
                variability: Variability::Continuous,
                initial: None,
                unit: Some(unit),
                display_unit: display,
                start: Some(Start::Real(0.0)),
                min: None,
                max: None,
                description: leak(format!("Wing {n} ({side}): {text}")),
                key: ControllerKey::WingInput(k, which),
            };
        v.extend([
            input(
                "inflowAngle",
                WingIn::InflowAngle,
                "rad",
                DEG,
                "inflow angle phi at the reference point (from FoilHull's foil[i].inflowAngle)",
            ),
            input(
                "normalVelocity",
                WingIn::NormalVelocity,
                "m/s",
                None,
                "heave velocity of the reference point (foil[i].normalVelocity)",
            ),
            input(
                "angleOfAttack",
                WingIn::AngleOfAttack,
                "rad",
                DEG,
                "angle of attack (foil[i].angleOfAttack)",
            ),
            input(
                "pitchAngle",
                WingIn::PitchAngle,
                "rad",
                DEG,
                "pitch relative to the hull (foil[i].pitchAngle)",
            ),
        ]);
    }
    let ship =
        |name: &'static str, vr: u32, key, unit: &'static str, display, description| Variable {
            name,
            value_reference: vr,
            var_type: VarType::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            unit: Some(unit),
            display_unit: display,
            start: Some(Start::Real(0.0)),
            min: None,
            max: None,
            description,
            key,
        };
    v.push(ship(
        "ship.roll",
        130,
        ControllerKey::ShipRoll,
        "rad",
        DEG,
        "roll angle, starboard down (FoilHull's ship.roll)",
    ));
    v.push(ship(
        "ship.rollRate",
        131,
        ControllerKey::ShipRollRate,
        "rad/s",
        Some("deg/s"),
        "roll rate (FoilHull's ship.rollVelocity)",
    ));
    v.push(ship(
        "ship.pitch",
        132,
        ControllerKey::ShipPitch,
        "rad",
        DEG,
        "pitch angle, bow down (FoilHull's ship.pitch)",
    ));
    v
}

fn output(
    name: &'static str,
    vr: u32,
    key: ControllerKey,
    var_type: VarType,
    unit: Option<&'static str>,
    description: &'static str,
) -> Variable<ControllerKey> {
    Variable {
        name,
        value_reference: vr,
        var_type,
        causality: Causality::Output,
        variability: if var_type == VarType::Real {
            Variability::Continuous
        } else {
            Variability::Discrete
        },
        initial: Some(Initial::Calculated),
        unit,
        display_unit: unit.and(DEG),
        start: None,
        min: None,
        max: None,
        description,
        key,
    }
}

fn outputs() -> Vec<Variable<ControllerKey>> {
    let mut v = Vec::new();
    for k in 0..CONTROLLER_WINGS {
        let n = k + 1;
        let vr = |which: WingOut| 200 + 10 * n as u32 + which as u32;
        let key = |which| ControllerKey::WingOutput(k, which);
        let name = |field: &str| leak(format!("wing[{n}].{field}"));
        let text = |t: &str| leak(format!("Wing {n}: {t}"));
        v.extend([
            output(name("pitchCommand"), vr(WingOut::PitchCommand), key(WingOut::PitchCommand), VarType::Real, Some("rad"), text("pitch command relative to the hull, nose up, held until the next step (to FoilHull's foil[i].pitchCommand, pitchMode 3)")),
            output(name("targetPitch"), vr(WingOut::TargetPitch), key(WingOut::TargetPitch), VarType::Real, Some("rad"), text("the command before the filter")),
            output(name("predictedFreeAngleOfAttack"), vr(WingOut::PredictedFreeAngle), key(WingOut::PredictedFreeAngle), VarType::Real, Some("rad"), text("angle of attack at zero pitch, predicted leadTime ahead")),
            output(name("limiting"), vr(WingOut::Limiting), key(WingOut::Limiting), VarType::Boolean, None, text("the angle-of-attack limit changed the command")),
        ]);
    }
    v.push(output("rollCommand", 230, ControllerKey::RollCommand, VarType::Real, Some("rad"), "antisymmetric part p of the commands (taken from wing[1], added to wing[2]) before the limits"));
    v
}

/// Every controller variable: parameters, inputs, outputs.
pub fn controller_variables() -> &'static [Variable<ControllerKey>] {
    static ALL: LazyLock<Vec<Variable<ControllerKey>>> = LazyLock::new(|| {
        let mut all = parameters();
        all.extend(inputs());
        all.extend(outputs());
        all
    });
    &ALL
}

/// The controller variable with this value reference and type.
pub fn controller_variable(
    value_reference: u32,
    var_type: VarType,
) -> Option<&'static Variable<ControllerKey>> {
    controller_variables()
        .iter()
        .find(|v| v.value_reference == value_reference && v.var_type == var_type)
}

/// The index in `controller_variables()` of a key.
pub fn controller_key_index(key: ControllerKey) -> Option<usize> {
    controller_variables().iter().position(|v| v.key == key)
}

fn controller_spec() -> FmuSpec<ControllerKey> {
    let all = controller_variables();
    let mut units: Vec<&'static UnitDefinition> = Vec::new();
    for name in all.iter().filter_map(|v| v.unit) {
        if let Some(u) = unit_definition(name) {
            if !units.iter().any(|known| known.name == u.name) {
                units.push(u);
            }
        }
    }
    FmuSpec {
        identifier: CONTROLLER_IDENTIFIER,
        description: "Pitch controller of FoilHull's commanded foils: the active rule with an \
                      angle-of-attack limit, Naito & Isshiki's intermittent stall-avoiding \
                      control, and PD roll control by an antisymmetric pair of bow wings",
        variables: all,
        units,
        // The commands are computed in fmi2DoStep from the inputs held over the step: no
        // output sees an input before the next step.
        feedthrough: |_| false,
        can_get_and_set_fmu_state: false,
        default_experiment: [0.0, crate::xml::DEFAULT_STOP_TIME_S, CONTROLLER_STEP_SIZE_S],
    }
}

/// The controller's GUID: its description (without the GUID) and the source fingerprint.
pub fn controller_guid() -> String {
    static GUID: LazyLock<String> = LazyLock::new(|| {
        crate::guid_of(
            &description_xml_without_guid(&controller_spec()),
            crate::SOURCE_FINGERPRINT,
        )
    });
    GUID.clone()
}

/// The controller's complete `modelDescription.xml`.
pub fn controller_model_description_xml() -> String {
    description_xml(&controller_spec(), controller_guid())
}
