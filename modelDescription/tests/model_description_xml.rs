//! The generated modelDescription.xml, read back with quick-xml's event reader (not with the
//! crate's serializer types), against the FMI 2.0 rules and against the variable table.

mod common;

use std::collections::{HashMap, HashSet};

use common::{
    effective_initial, exponents_from_unit_name, is_structured_name, parse, start_forbidden,
    start_required, Element,
};
use foilhull_model_description as md;

fn root() -> Element {
    let xml = md::model_description_xml();
    let (declaration, root) = parse(&xml);
    assert_eq!(
        declaration,
        Some(("1.0".to_string(), "UTF-8".to_string())),
        "XML declaration"
    );
    assert_eq!(root.name, "fmiModelDescription");
    root
}

fn scalar_variables(root: &Element) -> Vec<Element> {
    root.child("ModelVariables")
        .expect("ModelVariables")
        .children_named("ScalarVariable")
        .cloned()
        .collect()
}

fn typed(sv: &Element) -> &Element {
    assert_eq!(
        sv.children.len(),
        1,
        "{:?}: exactly one type element",
        sv.attr("name")
    );
    &sv.children[0]
}

fn number(text: &str, what: &str) -> f64 {
    let x: f64 = text
        .parse()
        .unwrap_or_else(|_| panic!("{what}: {text} is not a double"));
    assert!(x.is_finite(), "{what} = {text} is not finite");
    x
}

#[test]
fn root_attributes_are_exactly_the_fmi_ones_with_the_agreed_values() {
    let root = root();
    let allowed = [
        "fmiVersion",
        "modelName",
        "guid",
        "description",
        "author",
        "version",
        "copyright",
        "license",
        "generationTool",
        "generationDateAndTime",
        "variableNamingConvention",
        "numberOfEventIndicators",
    ];
    for name in root.attr_names() {
        assert!(allowed.contains(&name), "unknown root attribute {name}");
    }
    // the Rust fmi crate 0.7 rejects `author` (fmi-notes.md)
    assert_eq!(root.attr("author"), None);
    assert_eq!(root.attr("fmiVersion"), Some("2.0"));
    assert_eq!(root.attr("modelName"), Some("FoilHull"));
    assert_eq!(root.attr("variableNamingConvention"), Some("structured"));
    assert_eq!(root.attr("numberOfEventIndicators"), Some("0"));
    assert!(root.attr("description").is_some_and(|d| !d.is_empty()));
    assert!(root.attr("generationTool").is_some_and(|d| !d.is_empty()));
    assert!(root.attr("version").is_some_and(|d| !d.is_empty()));
    assert_eq!(root.attr("guid"), Some(md::guid().as_str()));
}

#[test]
fn child_elements_follow_the_xsd_sequence() {
    let root = root();
    let order = [
        "ModelExchange",
        "CoSimulation",
        "UnitDefinitions",
        "TypeDefinitions",
        "LogCategories",
        "DefaultExperiment",
        "VendorAnnotations",
        "ModelVariables",
        "ModelStructure",
    ];
    let positions: Vec<usize> = root
        .child_names()
        .iter()
        .map(|n| {
            order
                .iter()
                .position(|o| o == n)
                .unwrap_or_else(|| panic!("unexpected element {n}"))
        })
        .collect();
    assert!(
        positions.windows(2).all(|w| w[0] < w[1]),
        "order or duplicates: {:?}",
        root.child_names()
    );
    assert!(root.child("ModelExchange").is_none(), "CS only");
    for required in ["CoSimulation", "ModelVariables", "ModelStructure"] {
        assert!(root.child(required).is_some(), "{required} missing");
    }
}

#[test]
fn co_simulation_capabilities() {
    let root = root();
    let cs = root.child("CoSimulation").expect("CoSimulation");
    let expected = [
        ("modelIdentifier", "FoilHull"),
        ("needsExecutionTool", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
    ];
    for (name, value) in expected {
        assert_eq!(cs.attr(name), Some(value), "CoSimulation@{name}");
    }
    assert_eq!(md::MODEL_IDENTIFIER, "FoilHull");
    // no other attribute claims a capability we did not agree on (defaults false)
    for name in cs.attr_names() {
        assert!(
            expected.iter().any(|(n, _)| *n == name),
            "unexpected CoSimulation@{name}"
        );
    }
}

#[test]
fn log_categories_and_default_experiment() {
    let root = root();
    let names: Vec<&str> = root
        .child("LogCategories")
        .expect("LogCategories")
        .children_named("Category")
        .map(|c| c.attr("name").expect("name"))
        .collect();
    assert_eq!(
        names,
        [
            "logAll",
            "logError",
            "logWarning",
            "logStatusDiscard",
            "logStatusError",
            "logEvents"
        ]
    );
    let de = root.child("DefaultExperiment").expect("DefaultExperiment");
    assert_eq!(number(de.attr("startTime").unwrap(), "startTime"), 0.0);
    assert_eq!(number(de.attr("stopTime").unwrap(), "stopTime"), 3600.0);
    assert_eq!(number(de.attr("stepSize").unwrap(), "stepSize"), 0.05);
}

#[test]
fn unit_definitions_have_correct_base_exponents_and_display_factors() {
    let root = root();
    let units = root.child("UnitDefinitions").expect("UnitDefinitions");
    let mut seen = HashSet::new();
    for unit in units.children_named("Unit") {
        let name = unit.attr("name").expect("Unit@name");
        assert!(seen.insert(name.to_string()), "duplicate unit {name}");
        let base = unit.child("BaseUnit").expect("BaseUnit");
        assert_eq!(unit.child_names()[0], "BaseUnit", "{name}: BaseUnit first");
        let exponent = |a: &str| base.attr(a).map_or(0, |v| v.parse::<i32>().expect("int"));
        for a in ["A", "K", "mol", "cd"] {
            assert_eq!(exponent(a), 0, "{name}@{a}");
        }
        assert_eq!(
            base.attr("factor").map_or(1.0, |f| number(f, "factor")),
            1.0
        );
        assert_eq!(
            base.attr("offset").map_or(0.0, |f| number(f, "offset")),
            0.0
        );
        let from_name = exponents_from_unit_name(name).unwrap_or_else(|| panic!("unit {name}"));
        assert_eq!(
            [
                exponent("kg"),
                exponent("m"),
                exponent("s"),
                exponent("rad")
            ],
            from_name,
            "{name}: base exponents disagree with the unit's name"
        );
        for du in unit.children_named("DisplayUnit") {
            let du_name = du.attr("name").expect("DisplayUnit@name");
            let factor = number(du.attr("factor").unwrap_or("1"), "factor");
            let offset = number(du.attr("offset").unwrap_or("0"), "offset");
            assert_eq!(offset, 0.0, "{du_name}: no offset units here");
            // display = factor * value: one display unit expressed in the SI unit
            let si_per_display = match du_name {
                "deg" | "deg/s" | "deg/s2" => (4.0 * 1f64.atan()) / 180.0,
                "kn" => 0.514_444_444_444_444_4, // 1852 m / 3600 s
                "kN" | "kN.m" | "kW" => 1000.0,
                "MJ" => 1.0e6,
                "t" => 1000.0,
                other => panic!("unexpected display unit {other}"),
            };
            let rel = (factor * si_per_display - 1.0).abs();
            assert!(
                rel < 1e-15,
                "{name} -> {du_name}: factor {factor}, off by {rel:e}"
            );
        }
    }
    for required in [
        "m", "s", "rad", "kg", "N", "N.m", "m/s", "m/s2", "rad/s", "rad/s2", "kg/m3", "m3", "1",
    ] {
        assert!(seen.contains(required), "unit {required} not defined");
    }
}

#[test]
fn variables_follow_the_table_in_order_with_every_attribute() {
    let root = root();
    let svs = scalar_variables(&root);
    let table = md::variables();
    assert_eq!(svs.len(), table.len());
    for (sv, v) in svs.iter().zip(table) {
        let name = sv.attr("name").expect("name");
        assert_eq!(name, v.name);
        assert_eq!(
            sv.attr("valueReference")
                .map(|r| r.parse::<u32>().expect("u32")),
            Some(v.value_reference),
            "{name}: valueReference"
        );
        assert_eq!(sv.attr("description"), Some(v.description), "{name}");
        let causality = match v.causality {
            md::Causality::Parameter => "parameter",
            md::Causality::CalculatedParameter => "calculatedParameter",
            md::Causality::Input => "input",
            md::Causality::Output => "output",
        };
        let variability = match v.variability {
            md::Variability::Fixed => "fixed",
            md::Variability::Tunable => "tunable",
            md::Variability::Discrete => "discrete",
            md::Variability::Continuous => "continuous",
        };
        let initial = v.initial.map(|i| match i {
            md::Initial::Exact => "exact",
            md::Initial::Approx => "approx",
            md::Initial::Calculated => "calculated",
        });
        assert_eq!(sv.attr("causality"), Some(causality), "{name}");
        assert_eq!(sv.attr("variability"), Some(variability), "{name}");
        assert_eq!(sv.attr("initial"), initial, "{name}");
        let t = typed(sv);
        let type_name = match v.var_type {
            md::VarType::Real => "Real",
            md::VarType::Integer => "Integer",
            md::VarType::Boolean => "Boolean",
            md::VarType::String => "String",
        };
        assert_eq!(t.name, type_name, "{name}");
        match v.start {
            None => assert_eq!(t.attr("start"), None, "{name}"),
            Some(md::Start::Real(x)) => {
                assert_eq!(
                    number(t.attr("start").unwrap(), name).to_bits(),
                    x.to_bits(),
                    "{name}"
                )
            }
            Some(md::Start::Integer(i)) => {
                assert_eq!(
                    t.attr("start").map(|s| s.parse::<i32>().unwrap()),
                    Some(i),
                    "{name}"
                )
            }
            Some(md::Start::Boolean(b)) => {
                assert_eq!(
                    t.attr("start"),
                    Some(if b { "true" } else { "false" }),
                    "{name}"
                )
            }
            Some(md::Start::String(s)) => assert_eq!(t.attr("start"), Some(s), "{name}"),
        }
        if v.var_type == md::VarType::Real {
            assert_eq!(t.attr("unit"), v.unit, "{name}");
            assert_eq!(t.attr("displayUnit"), v.display_unit, "{name}");
        }
        for (attr, bound) in [("min", v.min), ("max", v.max)] {
            match (v.var_type, bound) {
                (md::VarType::Real | md::VarType::Integer, Some(b)) => {
                    assert_eq!(number(t.attr(attr).expect(attr), name), b, "{name}@{attr}")
                }
                _ => assert_eq!(t.attr(attr), None, "{name}@{attr}"),
            }
        }
    }
}

#[test]
fn every_variable_obeys_the_fmi_2_rules() {
    let root = root();
    let mut defined_units: HashMap<String, HashSet<String>> = HashMap::new();
    for unit in root
        .child("UnitDefinitions")
        .unwrap()
        .children_named("Unit")
    {
        defined_units.insert(
            unit.attr("name").unwrap().to_string(),
            unit.children_named("DisplayUnit")
                .map(|d| d.attr("name").unwrap().to_string())
                .collect(),
        );
    }
    let mut names = HashSet::new();
    let mut refs = HashSet::new();
    for sv in scalar_variables(&root) {
        let name = sv.attr("name").unwrap();
        assert!(names.insert(name.to_string()), "duplicate name {name}");
        assert!(is_structured_name(name), "{name}: not a structured name");
        let t = typed(&sv);
        let vr = sv.attr("valueReference").unwrap();
        assert!(
            refs.insert((t.name.clone(), vr.to_string())),
            "{name}: vr {vr} reused"
        );
        let causality = sv.attr("causality").unwrap_or("local");
        let variability = sv.attr("variability").unwrap_or("continuous");
        // FMPy: non-Real variables may not take the default (continuous) variability
        if t.name != "Real" {
            assert_ne!(variability, "continuous", "{name}: {} continuous", t.name);
            assert!(
                sv.attr("variability").is_some(),
                "{name}: explicit variability"
            );
        }
        if causality == "parameter" {
            assert!(
                matches!(sv.attr("variability"), Some("fixed" | "tunable")),
                "{name}: parameters need explicit fixed/tunable"
            );
        }
        let initial = effective_initial(causality, variability, sv.attr("initial"))
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let start = t.attr("start");
        if start_required(causality, initial.as_deref()) {
            assert!(start.is_some(), "{name}: start required");
        }
        if start_forbidden(causality, initial.as_deref()) {
            assert!(start.is_none(), "{name}: start forbidden");
        }
        match t.name.as_str() {
            "Real" => {
                let min = t.attr("min").map(|x| number(x, "min"));
                let max = t.attr("max").map(|x| number(x, "max"));
                if let (Some(lo), Some(hi)) = (min, max) {
                    assert!(lo <= hi, "{name}: min > max");
                }
                if let Some(s) = start.map(|x| number(x, "start")) {
                    assert!(min.is_none_or(|lo| lo <= s), "{name}: start < min");
                    assert!(max.is_none_or(|hi| s <= hi), "{name}: start > max");
                }
                if let Some(unit) = t.attr("unit") {
                    let display = defined_units
                        .get(unit)
                        .unwrap_or_else(|| panic!("{name}: unit {unit} undefined"));
                    if let Some(d) = t.attr("displayUnit") {
                        assert!(
                            display.contains(d),
                            "{name}: displayUnit {d} not under {unit}"
                        );
                    }
                } else {
                    assert!(
                        t.attr("displayUnit").is_none(),
                        "{name}: displayUnit without unit"
                    );
                }
                if causality == "input" || causality == "output" {
                    assert!(t.attr("unit").is_some(), "{name}: SI unit missing");
                }
            }
            "Integer" => {
                let parse = |x: &str| x.parse::<i32>().unwrap_or_else(|_| panic!("{name}: {x}"));
                let min = t.attr("min").map(parse);
                let max = t.attr("max").map(parse);
                if let Some(s) = start.map(parse) {
                    assert!(min.is_none_or(|lo| lo <= s), "{name}: start < min");
                    assert!(max.is_none_or(|hi| s <= hi), "{name}: start > max");
                }
                for a in t.attr_names() {
                    assert!(
                        ["min", "max", "start", "quantity", "declaredType"].contains(&a),
                        "{name}@{a}"
                    );
                }
            }
            "Boolean" => {
                assert!(start.is_none_or(|s| s == "true" || s == "false"), "{name}");
                assert!(t
                    .attr_names()
                    .iter()
                    .all(|a| *a == "start" || *a == "declaredType"));
            }
            "String" => {
                assert!(t
                    .attr_names()
                    .iter()
                    .all(|a| *a == "start" || *a == "declaredType"));
            }
            other => panic!("{name}: unexpected type element {other}"),
        }
    }
}

fn indices(root: &Element, list: &str) -> Vec<(usize, Option<String>)> {
    root.child("ModelStructure")
        .expect("ModelStructure")
        .child(list)
        .map(|l| {
            l.children_named("Unknown")
                .map(|u| {
                    assert!(
                        u.attr("dependenciesKind").is_none() || u.attr("dependencies").is_some()
                    );
                    (
                        u.attr("index").unwrap().parse().unwrap(),
                        u.attr("dependencies").map(str::to_string),
                    )
                })
                .collect()
        })
        .unwrap_or_default()
}

#[test]
fn model_structure_lists_exactly_the_outputs_and_initial_unknowns() {
    let root = root();
    let svs = scalar_variables(&root);
    let attr = |i: usize, a: &str| svs[i - 1].attr(a).map(str::to_string);
    let causality = |i: usize| attr(i, "causality").unwrap_or_else(|| "local".into());
    let expected_outputs: Vec<usize> = (1..=svs.len())
        .filter(|&i| causality(i) == "output")
        .collect();
    let expected_initial: Vec<usize> = (1..=svs.len())
        .filter(|&i| {
            let c = causality(i);
            let v = attr(i, "variability").unwrap_or_else(|| "continuous".into());
            let init = effective_initial(&c, &v, attr(i, "initial").as_deref()).unwrap();
            (c == "output" && matches!(init.as_deref(), Some("approx" | "calculated")))
                || c == "calculatedParameter"
        })
        .collect();
    let outputs = indices(&root, "Outputs");
    let initial = indices(&root, "InitialUnknowns");
    assert_eq!(
        outputs.iter().map(|o| o.0).collect::<Vec<_>>(),
        expected_outputs
    );
    assert_eq!(
        initial.iter().map(|o| o.0).collect::<Vec<_>>(),
        expected_initial
    );
    assert!(
        indices(&root, "Derivatives").is_empty(),
        "CS only: no derivatives"
    );
    // 16 ship outputs, ship.calmWaterResistance and meanAddedResistance, the 8 of surge
    // (surgeVelocity, distance, surgeAcceleration, addedResistance, meanSpeed and the works
    // of the propulsion, the resistance and the external force), addedResistanceOfMotions,
    // foils.totalThrust,
    // meanThrustShare, thrustWork, meanEffectivePower and speedGain, the 6 foil loads at G
    // and 4 added masses, and 21 outputs per foil slot; 15 calculated parameters (volume,
    // mass, GM, GML, length, beam, draft, LCB, KB, KGused, three natural periods,
    // solver.stepUsed and surgeAddedMass).
    let outputs_expected = 16 + 2 + 8 + 1 + 5 + 6 + 4 + 4 * 21;
    assert_eq!(expected_outputs.len(), outputs_expected);
    assert_eq!(expected_initial.len(), outputs_expected + 15);
    // Output dependencies may only name inputs (no states in CS), in increasing order.
    for (index, deps) in outputs {
        let deps = deps.expect("explicit dependencies on every output");
        let list: Vec<usize> = deps
            .split_whitespace()
            .map(|d| d.parse().unwrap())
            .collect();
        assert!(list.windows(2).all(|w| w[0] < w[1]), "{index}: order");
        for d in &list {
            assert_eq!(
                causality(*d),
                "input",
                "output {index} depends on non-input {d}"
            );
        }
        let name = attr(index, "name").unwrap();
        // direct feedthrough: the accelerations are M^-1 (F_ext + ...) now; with ship.motion = 2
        // the 12 motion inputs set the displacements, velocities and accelerations at once, and
        // through them every foil quantity but the running means; the wave elevation, the
        // means and the foils' added mass do not see an input before the next step; the surge
        // acceleration and the speed gain see the propulsion thrust at once. Every input feeds
        // through: the 4 external forces and moments, the propulsion thrust and the external
        // surge force, the 12 motion inputs and the 4 pitch commands (a commanded foil's rate).
        let ship_motion = ["", "Velocity", "Acceleration"].iter().any(|s| {
            ["sway", "heave", "roll", "pitch"]
                .iter()
                .any(|d| name == format!("ship.{d}{s}"))
        });
        let foil_force = name == "foils.totalThrust"
            || name.starts_with("foils.forceOnShip")
            || name.starts_with("foils.momentOnShip")
            || (name.starts_with("foil[")
                && [
                    ".thrust",
                    ".pitchAngle",
                    ".verticalMotion",
                    ".lift",
                    ".verticalForce",
                    ".sideForce",
                    ".rollMoment",
                    ".angleOfAttack",
                    ".pivotTorque",
                    ".actuationPower",
                    ".pitchRate",
                    ".shipPower",
                    ".wavePower",
                    ".dissipatedPower",
                    ".inflowAngle",
                    ".normalVelocity",
                ]
                .iter()
                .any(|f| name.ends_with(f)));
        let surge = name == "ship.surgeAcceleration" || name == "foils.speedGain";
        let expected = if ship_motion || foil_force || surge {
            4 + 2 + 12 + 4
        } else {
            0
        };
        assert_eq!(list.len(), expected, "{name}: {deps}");
    }
}
