//! The FMI 2.0 `modelDescription.xml`, generated from the variable table with serde +
//! quick-xml (FMI 2.0 standard, section 2.2; FMPy's validation rules in fmi-notes.md).
//!
//! Element order follows `fmi2ModelDescription.xsd`: CoSimulation, UnitDefinitions,
//! LogCategories, DefaultExperiment, ModelVariables, ModelStructure. Attributes that take
//! their FMI default are left out (`initial` where the table has `None`, zero base-unit
//! exponents, display-unit offsets of 0).
//!
//! ModelStructure: `<Outputs>` lists every output (1-based ModelVariables index). In
//! Co-Simulation an output depends directly on an input only if `fmi2GetReal` after
//! `fmi2SetReal` of the input (without a step) sees the change. The wave elevation is a function
//! of time and the running means and the foils' added mass are states or constants, so they get
//! `dependencies=""`; the accelerations come from `M^-1 (F_ext + ...)` evaluated now, and with
//! `ship.motion = 2` the motion inputs set the displacements, velocities and accelerations at
//! once (and so every foil quantity), so those list every input. `<InitialUnknowns>` lists the outputs with initial
//! calculated/approx and every calculated parameter, without `dependencies` (they depend on
//! the parameters in general, which is FMI's default when the attribute is absent).

use serde::Serialize;

use crate::table::{
    units, variables, Causality, DisplayUnit, Initial, Start, UnitDefinition, VarType, Variability,
    Variable,
};

/// The FMU's model identifier (name of the shared library and of the model).
pub const MODEL_IDENTIFIER: &str = "FoilHull";
/// `DefaultExperiment` of the default scenario.
pub const DEFAULT_START_TIME_S: f64 = 0.0;
pub const DEFAULT_STOP_TIME_S: f64 = 3600.0;
pub const DEFAULT_STEP_SIZE_S: f64 = 0.05;

/// Log categories (name, description), in the order the XML lists them.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logAll", "Every message"),
    (
        "logError",
        "Errors: calls that return fmi2Error or fmi2Fatal",
    ),
    ("logWarning", "Warnings: calls that return fmi2Warning"),
    ("logStatusDiscard", "Steps discarded (fmi2Discard)"),
    (
        "logStatusError",
        "Status fmi2Error: illegal calls, bad values",
    ),
    (
        "logEvents",
        "Instantiation, initialisation, resets, parameter changes",
    ),
];

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct FmiModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@guid", skip_serializing_if = "Option::is_none")]
    guid: Option<String>,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<Unit>,
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base_unit: BaseUnit,
    #[serde(rename = "DisplayUnit")]
    display_units: Vec<DisplayUnitXml>,
}

/// Base-unit exponents; zeros are omitted (their FMI default).
#[derive(Serialize)]
pub(crate) struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none")]
    pub kg: Option<i32>,
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none")]
    pub m: Option<i32>,
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none")]
    pub s: Option<i32>,
    #[serde(rename = "@A", skip_serializing_if = "Option::is_none")]
    pub a: Option<i32>,
    #[serde(rename = "@K", skip_serializing_if = "Option::is_none")]
    pub k: Option<i32>,
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none")]
    pub mol: Option<i32>,
    #[serde(rename = "@cd", skip_serializing_if = "Option::is_none")]
    pub cd: Option<i32>,
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none")]
    pub rad: Option<i32>,
}

#[derive(Serialize)]
struct DisplayUnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@factor")]
    factor: String,
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none")]
    offset: Option<String>,
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: String,
    #[serde(rename = "@stopTime")]
    stop_time: String,
    #[serde(rename = "@stepSize")]
    step_size: String,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "$value")]
    typed: Typed,
}

#[derive(Serialize)]
enum Typed {
    Real(RealAttributes),
    Integer(IntegerAttributes),
    Boolean(StartOnly),
    String(StartOnly),
}

#[derive(Serialize)]
struct RealAttributes {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct IntegerAttributes {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct StartOnly {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

/// A Real as xs:double: Rust's shortest round-trip decimal form.
pub(crate) fn real_text(x: f64) -> String {
    format!("{x}")
}

pub(crate) fn causality_text(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
    }
}

pub(crate) fn variability_text(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial_text(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

pub(crate) fn type_text(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// A start value as the XML writes it.
pub(crate) fn start_text(start: &Start) -> String {
    match start {
        Start::Real(x) => real_text(*x),
        Start::Integer(i) => i.to_string(),
        Start::Boolean(b) => b.to_string(),
        Start::String(s) => (*s).to_string(),
    }
}

/// An Integer bound: the table stores bounds as f64; integers round-trip exactly.
fn integer_bound_text(x: f64) -> String {
    format!("{}", x.round() as i64)
}

fn nonzero(e: i32) -> Option<i32> {
    (e != 0).then_some(e)
}

pub(crate) fn base_unit(u: &UnitDefinition) -> BaseUnit {
    let b = u.base;
    BaseUnit {
        kg: nonzero(b.kg),
        m: nonzero(b.m),
        s: nonzero(b.s),
        a: nonzero(b.a),
        k: nonzero(b.k),
        mol: nonzero(b.mol),
        cd: nonzero(b.cd),
        rad: nonzero(b.rad),
    }
}

fn display_unit_xml(d: &DisplayUnit) -> DisplayUnitXml {
    DisplayUnitXml {
        name: d.name,
        factor: real_text(d.factor),
        offset: (d.offset != 0.0).then(|| real_text(d.offset)),
    }
}

fn unit_xml(u: &UnitDefinition) -> Unit {
    Unit {
        name: u.name,
        base_unit: base_unit(u),
        display_units: u.display_units.iter().map(display_unit_xml).collect(),
    }
}

fn typed<K>(v: &Variable<K>) -> Typed {
    let start = v.start.as_ref().map(start_text);
    match v.var_type {
        VarType::Real => Typed::Real(RealAttributes {
            unit: v.unit,
            display_unit: v.display_unit,
            min: v.min.map(real_text),
            max: v.max.map(real_text),
            start,
        }),
        VarType::Integer => Typed::Integer(IntegerAttributes {
            min: v.min.map(integer_bound_text),
            max: v.max.map(integer_bound_text),
            start,
        }),
        VarType::Boolean => Typed::Boolean(StartOnly { start }),
        VarType::String => Typed::String(StartOnly { start }),
    }
}

fn scalar_variable<K>(v: &Variable<K>) -> ScalarVariable {
    ScalarVariable {
        name: v.name,
        value_reference: v.value_reference,
        description: v.description,
        causality: causality_text(v.causality),
        variability: variability_text(v.variability),
        initial: v.initial.map(initial_text),
        typed: typed(v),
    }
}

/// 1-based ModelVariables indices of the variables that pass `keep`.
fn indices<K>(all: &[Variable<K>], keep: impl Fn(&Variable<K>) -> bool) -> Vec<usize> {
    all.iter()
        .enumerate()
        .filter(|(_, v)| keep(v))
        .map(|(i, _)| i + 1)
        .collect()
}

fn is_output<K>(v: &Variable<K>) -> bool {
    v.causality == Causality::Output
}

fn is_input<K>(v: &Variable<K>) -> bool {
    v.causality == Causality::Input
}

/// Whether an output is evaluated from the current inputs (direct feedthrough) rather than
/// from the integrator state or time only.
fn has_direct_feedthrough(v: &Variable) -> bool {
    use crate::table::{FoilOut, Key};
    // The foils' forces, pitch rates and powers include their added mass and the ship's
    // accelerations (and a commanded foil's rate its command); with ship.motion = 2 the
    // motion inputs set the rigid-body states at once, so the displacements, velocities, the
    // foils' pitch (the active rule) and pivot motion follow them too; the running means are
    // states only. A free-running ship's surge acceleration follows its propulsion thrust and
    // external surge force at once, and so does the speed gain (the steady speed without the
    // foils at the current propulsion).
    match v.key {
        Key::Displacement(_)
        | Key::Velocity(_)
        | Key::Acceleration(_)
        | Key::FoilsTotalThrust
        | Key::FoilLoad(_)
        | Key::SurgeAcceleration
        | Key::FoilsSpeedGain => true,
        Key::FoilOutput(_, which) => !matches!(
            which,
            FoilOut::MeanThrust
                | FoilOut::MeanActuationPower
                | FoilOut::MeanShipPower
                | FoilOut::MeanWavePower
                | FoilOut::MeanDissipatedPower
        ),
        _ => false,
    }
}

fn is_initial_unknown<K>(v: &Variable<K>) -> bool {
    let calculated_or_approx = matches!(v.initial, Some(Initial::Calculated | Initial::Approx));
    (is_output(v) && calculated_or_approx) || v.causality == Causality::CalculatedParameter
}

fn index_list(indices: &[usize]) -> String {
    indices
        .iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(" ")
}

/// What tells one of FoilHull's FMUs from the other in its description.
pub(crate) struct FmuSpec<K: 'static> {
    pub identifier: &'static str,
    pub description: &'static str,
    pub variables: &'static [Variable<K>],
    pub units: Vec<&'static UnitDefinition>,
    /// Whether an output feeds through from the inputs (its ModelStructure dependencies).
    pub feedthrough: fn(&Variable<K>) -> bool,
    pub can_get_and_set_fmu_state: bool,
    /// DefaultExperiment: start, stop, step (s).
    pub default_experiment: [f64; 3],
}

/// FoilHull's own description.
pub(crate) fn foilhull_spec() -> FmuSpec<crate::table::Key> {
    FmuSpec {
        identifier: MODEL_IDENTIFIER,
        description: "Ship with flapping hydrofoils in waves: coupled sway-roll and heave-pitch \
                      seakeeping at forward speed (Cummins equations, strip theory or a WAMIT \
                      database), regular and irregular seas",
        variables: variables(),
        units: units().iter().collect(),
        feedthrough: has_direct_feedthrough,
        can_get_and_set_fmu_state: true,
        default_experiment: [
            DEFAULT_START_TIME_S,
            DEFAULT_STOP_TIME_S,
            DEFAULT_STEP_SIZE_S,
        ],
    }
}

fn model_structure<K>(spec: &FmuSpec<K>) -> ModelStructure {
    // An output that feeds through depends on every input (for FoilHull: the external force
    // and moments act on the accelerations at once, and a commanded foil's pitch rate, so its
    // forces and, through the coupling, the ship's accelerations and every foil's added-mass
    // force, follows its command).
    let all = spec.variables;
    let inputs = index_list(&indices(all, is_input));
    let outputs = all
        .iter()
        .enumerate()
        .filter(|(_, v)| is_output(v))
        .map(|(i, v)| Unknown {
            index: i + 1,
            dependencies: Some(if (spec.feedthrough)(v) {
                inputs.clone()
            } else {
                String::new()
            }),
        })
        .collect();
    let initial_unknowns = indices(all, is_initial_unknown)
        .into_iter()
        .map(|index| Unknown {
            index,
            dependencies: None,
        })
        .collect();
    ModelStructure {
        outputs: Unknowns { unknowns: outputs },
        initial_unknowns: Unknowns {
            unknowns: initial_unknowns,
        },
    }
}

fn description<K>(spec: &FmuSpec<K>, guid: Option<String>) -> FmiModelDescription {
    let [start, stop, step] = spec.default_experiment;
    FmiModelDescription {
        fmi_version: "2.0",
        model_name: spec.identifier,
        guid,
        description: spec.description,
        generation_tool: format!("foilhull-model-description {}", env!("CARGO_PKG_VERSION")),
        version: env!("CARGO_PKG_VERSION"),
        variable_naming_convention: "structured",
        number_of_event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: spec.identifier,
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: true,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: spec.can_get_and_set_fmu_state,
            can_serialize_fmu_state: spec.can_get_and_set_fmu_state,
        },
        unit_definitions: UnitDefinitions {
            units: spec.units.iter().map(|u| unit_xml(u)).collect(),
        },
        log_categories: LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|(name, description)| Category { name, description })
                .collect(),
        },
        default_experiment: DefaultExperiment {
            start_time: real_text(start),
            stop_time: real_text(stop),
            step_size: real_text(step),
        },
        model_variables: ModelVariables {
            variables: spec.variables.iter().map(scalar_variable).collect(),
        },
        model_structure: model_structure(spec),
    }
}

/// Serialises a document root with an XML declaration and two-space indentation.
pub(crate) fn to_xml_document<T: Serialize>(root: &T) -> String {
    let mut body = String::new();
    let mut serializer = quick_xml::se::Serializer::new(&mut body);
    serializer.indent(' ', 2);
    // Serialising these plain structs of strings and numbers cannot fail: quick-xml only
    // errors on unsupported shapes (maps with non-string keys, top-level sequences).
    if let Err(e) = root.serialize(serializer) {
        unreachable!("the description structs are always serialisable: {e}");
    }
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

/// A description without its `guid` attribute: the GUID's input.
pub(crate) fn description_xml_without_guid<K>(spec: &FmuSpec<K>) -> String {
    to_xml_document(&description(spec, None))
}

/// A complete `modelDescription.xml` with its GUID.
pub(crate) fn description_xml<K>(spec: &FmuSpec<K>, guid: String) -> String {
    to_xml_document(&description(spec, Some(guid)))
}

/// FoilHull's description without its `guid` attribute.
pub(crate) fn model_description_xml_without_guid() -> String {
    description_xml_without_guid(&foilhull_spec())
}

/// The complete `modelDescription.xml`.
pub fn model_description_xml() -> String {
    description_xml(&foilhull_spec(), crate::guid())
}
