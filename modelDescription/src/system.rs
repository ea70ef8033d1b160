//! `OspSystemStructure.xml`: the Open Simulation Platform system (libcosim's configuration
//! format, OSP-IS "OspSystemStructure" 0.1) that closes the loop between FoilHull and
//! FoilController, shipped next to both FMUs by the packaging step.
//!
//! The system: the default scenario (the core seed's ship and bow wing in sea condition 5)
//! with foil[1] in pitchMode 3, commanded through a first-order actuator of 0.1 s and 3 rad/s
//! (FoilHull's default 0.2 s and 0.5 rad/s cannot follow the law in this sea), and the
//! controller's intermittent stall-avoiding law (Naito & Isshiki 2005): the wing is held at
//! zero pitch while its angle of attack stays below 12 deg and pitched back to 12 deg beyond
//! it. Every output the controller reads comes
//! from FoilHull over one communication step (0.05 s), and each command goes back the same
//! way; wing[2] is wired to foil[2] (disabled by default: a roll-control pair enables it as
//! the starboard wing). Each connection names an output first and the input it feeds second.

use serde::Serialize;

use crate::table::{variables, Causality};
use crate::xml::{real_text, to_xml_document, DEFAULT_STEP_SIZE_S};
use crate::{controller_variables, CONTROLLER_IDENTIFIER, CONTROLLER_WINGS, MODEL_IDENTIFIER};

/// The OSP system-structure namespace libcosim reads.
pub const OSP_SYSTEM_NAMESPACE: &str = "http://opensimulationplatform.com/MSMI/OSPSystemStructure";
/// The instance names of the two simulators.
pub const SHIP_INSTANCE: &str = "ship";
pub const CONTROLLER_INSTANCE: &str = "controller";

#[derive(Serialize)]
#[serde(rename = "OspSystemStructure")]
struct SystemStructure {
    #[serde(rename = "@xmlns")]
    xmlns: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "StartTime")]
    start_time: String,
    #[serde(rename = "BaseStepSize")]
    base_step_size: String,
    #[serde(rename = "Algorithm")]
    algorithm: &'static str,
    #[serde(rename = "Simulators")]
    simulators: Simulators,
    #[serde(rename = "Connections")]
    connections: Connections,
}

#[derive(Serialize)]
struct Simulators {
    #[serde(rename = "Simulator")]
    simulators: Vec<Simulator>,
}

#[derive(Serialize)]
struct Simulator {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "@stepSize")]
    step_size: String,
    #[serde(rename = "InitialValues")]
    initial_values: InitialValues,
}

#[derive(Serialize)]
struct InitialValues {
    #[serde(rename = "InitialValue")]
    values: Vec<InitialValue>,
}

#[derive(Serialize)]
struct InitialValue {
    #[serde(rename = "@variable")]
    variable: &'static str,
    #[serde(rename = "$value")]
    value: Typed,
}

#[derive(Serialize)]
enum Typed {
    Real {
        #[serde(rename = "@value")]
        value: String,
    },
    Integer {
        #[serde(rename = "@value")]
        value: i32,
    },
}

#[derive(Serialize)]
struct Connections {
    #[serde(rename = "VariableConnection")]
    connections: Vec<VariableConnection>,
}

#[derive(Serialize)]
struct VariableConnection {
    #[serde(rename = "Variable")]
    ends: [End; 2],
}

#[derive(Serialize)]
struct End {
    #[serde(rename = "@simulator")]
    simulator: &'static str,
    #[serde(rename = "@name")]
    name: String,
}

/// The system's connections as (from simulator, output, to simulator, input).
pub fn system_connections() -> Vec<(&'static str, String, &'static str, String)> {
    let mut out = Vec::new();
    for k in 1..=CONTROLLER_WINGS {
        for field in [
            "inflowAngle",
            "normalVelocity",
            "angleOfAttack",
            "pitchAngle",
        ] {
            out.push((
                SHIP_INSTANCE,
                format!("foil[{k}].{field}"),
                CONTROLLER_INSTANCE,
                format!("wing[{k}].{field}"),
            ));
        }
        out.push((
            CONTROLLER_INSTANCE,
            format!("wing[{k}].pitchCommand"),
            SHIP_INSTANCE,
            format!("foil[{k}].pitchCommand"),
        ));
    }
    out.push((
        SHIP_INSTANCE,
        "ship.roll".into(),
        CONTROLLER_INSTANCE,
        "ship.roll".into(),
    ));
    out.push((
        SHIP_INSTANCE,
        "ship.pitch".into(),
        CONTROLLER_INSTANCE,
        "ship.pitch".into(),
    ));
    out.push((
        SHIP_INSTANCE,
        "ship.rollVelocity".into(),
        CONTROLLER_INSTANCE,
        "ship.rollRate".into(),
    ));
    out
}

/// Whether `name` is an output (`output`) or an input of the simulator.
fn has_variable(simulator: &str, name: &str, output: bool) -> bool {
    let wanted = if output {
        Causality::Output
    } else {
        Causality::Input
    };
    if simulator == SHIP_INSTANCE {
        variables()
            .iter()
            .any(|v| v.name == name && v.causality == wanted)
    } else {
        controller_variables()
            .iter()
            .any(|v| v.name == name && v.causality == wanted)
    }
}

/// The complete `OspSystemStructure.xml`. Panics if a connection names a variable that is
/// not an output or input of its FMU (a table change the system must follow; tested).
pub fn osp_system_structure_xml() -> String {
    let step = real_text(DEFAULT_STEP_SIZE_S);
    let connections = system_connections()
        .into_iter()
        .map(|(from, output, to, input)| {
            assert!(has_variable(from, &output, true), "{from}.{output}");
            assert!(has_variable(to, &input, false), "{to}.{input}");
            VariableConnection {
                ends: [
                    End {
                        simulator: from,
                        name: output,
                    },
                    End {
                        simulator: to,
                        name: input,
                    },
                ],
            }
        })
        .collect();
    let real = |variable, x: f64| InitialValue {
        variable,
        value: Typed::Real {
            value: real_text(x),
        },
    };
    let ship = Simulator {
        name: SHIP_INSTANCE,
        source: format!("{MODEL_IDENTIFIER}.fmu"),
        step_size: step.clone(),
        initial_values: InitialValues {
            values: vec![
                InitialValue {
                    variable: "foil[1].pitchMode",
                    value: Typed::Integer { value: 3 },
                },
                real("foil[1].actuatorTimeConstant", 0.1),
                real("foil[1].pitchRateLimit", 3.0),
            ],
        },
    };
    let controller = Simulator {
        name: CONTROLLER_INSTANCE,
        source: format!("{CONTROLLER_IDENTIFIER}.fmu"),
        step_size: step.clone(),
        initial_values: InitialValues {
            values: vec![
                InitialValue {
                    variable: "law",
                    value: Typed::Integer { value: 1 },
                },
                real("angleOfAttackLimit", 12f64.to_radians()),
            ],
        },
    };
    to_xml_document(&SystemStructure {
        xmlns: OSP_SYSTEM_NAMESPACE,
        version: "0.1",
        start_time: real_text(0.0),
        base_step_size: step,
        algorithm: "fixedStep",
        simulators: Simulators {
            simulators: vec![ship, controller],
        },
        connections: Connections { connections },
    })
}
