//! FoilHull_OspModelDescription.xml and documentation/index.html, read back with quick-xml.

mod common;

use std::collections::HashSet;

use common::{exponents_from_unit_name, parse, Element};
use foilhull_model_description as md;

fn table_variable(name: &str) -> &'static md::Variable {
    md::variables()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("group references unknown variable {name}"))
}

fn group_names(e: &Element, out: &mut Vec<String>) {
    if let Some(n) = e.attr("name") {
        if e.name != "Unit" {
            out.push(n.to_string());
        }
    }
    for c in &e.children {
        group_names(c, out);
    }
}

#[test]
fn osp_description_is_well_formed_with_the_osp_is_namespace() {
    let (decl, root) = parse(&md::osp_model_description_xml());
    assert_eq!(decl.map(|d| d.0), Some("1.0".to_string()));
    assert_eq!(root.name, "OspModelDescription");
    assert_eq!(
        root.attr("xmlns"),
        Some("https://opensimulationplatform.com/xsd/OspModelDescription-1.0.0")
    );
    assert_eq!(root.attr("version"), Some("1.0"));
    assert_eq!(root.child_names(), ["UnitDefinitions", "VariableGroups"]);
    let mut names = Vec::new();
    group_names(&root, &mut names);
    let unique: HashSet<&String> = names.iter().collect();
    assert_eq!(
        unique.len(),
        names.len(),
        "group names must be unique: {names:?}"
    );
}

/// (port element, port name, effort group, flow group, effort dimension, flow dimension,
/// the effort's causality) dimensions as [kg, m, s, rad]; the flow has the other causality.
type PortSpec = (
    &'static str,
    &'static str,
    &'static str,
    &'static str,
    [i32; 4],
    [i32; 4],
    md::Causality,
);

const LINEAR: [i32; 4] = [0, 1, -1, 0];
const ANGULAR: [i32; 4] = [0, 0, -1, 1];
const FORCE: [i32; 4] = [1, 1, -2, 0];
const TORQUE: [i32; 4] = [1, 2, -2, 0];

/// The ship's ports (force in, velocity out) and the foil force element's (velocity in, force
/// out).
const PORTS: [PortSpec; 4] = [
    (
        "LinearMechanicalPort",
        "ship.linear",
        "Force",
        "LinearVelocity",
        FORCE,
        LINEAR,
        md::Causality::Input,
    ),
    (
        "AngularMechanicalPort",
        "ship.angular",
        "Torque",
        "AngularVelocity",
        TORQUE,
        ANGULAR,
        md::Causality::Input,
    ),
    (
        "LinearMechanicalPort",
        "foils.linear",
        "Force",
        "LinearVelocity",
        FORCE,
        LINEAR,
        md::Causality::Output,
    ),
    (
        "AngularMechanicalPort",
        "foils.angular",
        "Torque",
        "AngularVelocity",
        TORQUE,
        ANGULAR,
        md::Causality::Output,
    ),
];

#[test]
fn ports_pair_force_inputs_with_velocity_outputs_of_the_same_dofs() {
    let (_, root) = parse(&md::osp_model_description_xml());
    let units: Vec<&Element> = root
        .child("UnitDefinitions")
        .unwrap()
        .children_named("Unit")
        .collect();
    let groups = root.child("VariableGroups").unwrap();
    assert_eq!(
        groups.child_names(),
        [
            "LinearMechanicalPort",
            "AngularMechanicalPort",
            "LinearMechanicalPort",
            "AngularMechanicalPort"
        ]
    );
    let mut referenced = Vec::new();
    for (port_element, port_name, effort, flow, effort_dim, flow_dim, effort_causality) in PORTS {
        let port = groups
            .children_named(port_element)
            .find(|p| p.attr("name") == Some(port_name))
            .expect(port_name);
        let flow_causality = match effort_causality {
            md::Causality::Input => md::Causality::Output,
            _ => md::Causality::Input,
        };
        assert_eq!(
            port.child_names(),
            [effort, flow],
            "{port_name}: effort then flow"
        );
        let mut dofs = Vec::new();
        for (group, causality, dim) in [
            (effort, effort_causality, effort_dim),
            (flow, flow_causality, flow_dim),
        ] {
            let g = port.child(group).unwrap();
            let refs: Vec<&Element> = g.children_named("Variable").collect();
            assert_eq!(
                refs.len(),
                g.children.len(),
                "{group}: only Variable children"
            );
            assert_eq!(refs.len(), 2, "{group}: two dofs");
            let mut group_dofs = Vec::new();
            for r in refs {
                let name = r.attr("ref").expect("Variable@ref");
                referenced.push(name.to_string());
                let v = table_variable(name);
                assert_eq!(v.causality, causality, "{name} in {group}");
                assert_eq!(v.var_type, md::VarType::Real, "{name}");
                let unit = r.attr("unit").expect("Variable@unit");
                assert_eq!(Some(unit), v.unit, "{name}: unit differs from the FMU's");
                let def = units
                    .iter()
                    .find(|u| u.attr("name") == Some(unit))
                    .unwrap_or_else(|| panic!("{unit} not in UnitDefinitions"));
                let base = def.child("BaseUnit").unwrap();
                let e = |a: &str| base.attr(a).map_or(0, |x| x.parse::<i32>().unwrap());
                assert_eq!(
                    [e("kg"), e("m"), e("s"), e("rad")],
                    dim,
                    "{name}: {unit} is not a {group}"
                );
                assert_eq!(exponents_from_unit_name(unit), Some(dim));
                group_dofs.push(match v.key {
                    md::Key::ExternalForce(d) | md::Key::Velocity(d) => d,
                    md::Key::MotionInput(1, d) => d,
                    // Loads at G: 0 surge, then sway, heave, roll, pitch as dofs 0..3.
                    md::Key::FoilLoad(i @ 1..=4) => i - 1,
                    other => panic!("{name}: key {other:?} in a mechanical port"),
                });
            }
            dofs.push(group_dofs);
        }
        assert_eq!(
            dofs[0], dofs[1],
            "{port_name}: force i and velocity i must be the same dof"
        );
    }
    referenced.sort();
    assert_eq!(
        referenced,
        [
            "foils.forceOnShip.heave",
            "foils.forceOnShip.sway",
            "foils.momentOnShip.pitch",
            "foils.momentOnShip.roll",
            "ship.externalForce.heave",
            "ship.externalForce.sway",
            "ship.externalMoment.pitch",
            "ship.externalMoment.roll",
            "ship.heaveVelocity",
            "ship.input.heaveVelocity",
            "ship.input.pitchVelocity",
            "ship.input.rollVelocity",
            "ship.input.swayVelocity",
            "ship.pitchVelocity",
            "ship.rollVelocity",
            "ship.swayVelocity",
        ]
    );
}

#[test]
fn documentation_is_well_formed_self_contained_and_lists_every_variable_once() {
    let html = md::documentation_html();
    assert!(html.starts_with("<!DOCTYPE html>"));
    let (_, root) = parse(&html);
    assert_eq!(root.name, "html");
    let body = root.child("body").expect("body");
    let head = root.child("head").expect("head");
    assert!(head
        .child("title")
        .is_some_and(|t| t.text.contains("FoilHull")));
    // One link only: to the validation dossier packaging writes beside it in documentation/.
    let dossier_link = "href=\"validation.html\"";
    assert_eq!(html.matches(dossier_link).count(), 1);
    let others = html.replace(dossier_link, "");
    for forbidden in ["<script", "src=", "href=", "http://", "https://", "<link"] {
        assert!(
            !others.contains(forbidden),
            "not self-contained: {forbidden}"
        );
    }
    let headings: Vec<&str> = body.children_named("h2").map(|h| h.text.as_str()).collect();
    for section in ["Parameters", "Inputs", "Outputs", "Calculated parameters"] {
        assert!(
            headings.contains(&section),
            "section {section} missing: {headings:?}"
        );
    }
    let tables: Vec<&Element> = body.children_named("table").collect();
    assert_eq!(tables.len(), 4);
    let mut listed = Vec::new();
    for (table, causality) in tables.iter().zip([
        md::Causality::Parameter,
        md::Causality::Input,
        md::Causality::Output,
        md::Causality::CalculatedParameter,
    ]) {
        let rows: Vec<&Element> = table.children_named("tr").collect();
        let header: Vec<&str> = rows[0].children.iter().map(|c| c.text.as_str()).collect();
        assert_eq!(
            header,
            [
                "name",
                "vr",
                "type",
                "unit",
                "display unit",
                "start",
                "min",
                "max",
                "causality / variability / initial",
                "description"
            ]
        );
        for row in &rows[1..] {
            assert_eq!(row.children.len(), 10);
            let name = &row.children[0].child("code").expect("code").text;
            let v = table_variable(name);
            assert_eq!(v.causality, causality, "{name} in the wrong section");
            assert_eq!(row.children[1].text, v.value_reference.to_string());
            assert_eq!(row.children[3].text, v.unit.unwrap_or(""));
            assert_eq!(row.children[9].text, v.description, "{name}: description");
            listed.push(name.clone());
        }
    }
    let all: Vec<String> = md::variables().iter().map(|v| v.name.to_string()).collect();
    assert_eq!(listed, all, "every variable once, in table order");
    // the heading start is pi rad, shown with its display value
    assert!(html.contains("3.141592653589793 (180 deg)"));
    assert!(html.contains("5.453111111111111 (10.6 kn)"));
    assert!(html.contains("Belibassakis &amp; Politis"));
}
