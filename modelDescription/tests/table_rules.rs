//! The variable table itself against the FMI 2.0 rules (independent of the XML writer):
//! legal (causality, variability, initial) triples, start required/forbidden, non-Real never
//! continuous, units and display units defined, bounds consistent, dispatch keys unique.

mod common;

use std::collections::HashSet;

use common::{
    effective_initial, exponents_from_unit_name, is_structured_name, start_forbidden,
    start_required,
};
use foilhull_model_description::{
    unit_definition, units, variable, variables, Causality, Initial, Key, Start, VarType,
    Variability,
};

fn texts(
    v: &foilhull_model_description::Variable,
) -> (&'static str, &'static str, Option<&'static str>) {
    let c = match v.causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
    };
    let var = match v.variability {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    };
    let i = v.initial.map(|i| match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    });
    (c, var, i)
}

#[test]
fn triples_are_legal_and_starts_present_exactly_where_required() {
    for v in variables() {
        let (c, var, i) = texts(v);
        let initial = effective_initial(c, var, i).unwrap_or_else(|e| panic!("{}: {e}", v.name));
        if start_required(c, initial.as_deref()) {
            assert!(v.start.is_some(), "{}: start required", v.name);
        }
        if start_forbidden(c, initial.as_deref()) {
            assert!(v.start.is_none(), "{}: start forbidden", v.name);
        }
        if v.var_type != VarType::Real {
            assert_ne!(
                v.variability,
                Variability::Continuous,
                "{}: non-Real continuous",
                v.name
            );
        }
    }
}

#[test]
fn start_values_match_the_declared_type_and_lie_within_bounds() {
    for v in variables() {
        let type_of_start = match v.start {
            None => None,
            Some(Start::Real(x)) => {
                assert!(x.is_finite(), "{}", v.name);
                assert!(
                    v.min.is_none_or(|lo| lo <= x),
                    "{}: start below min",
                    v.name
                );
                assert!(
                    v.max.is_none_or(|hi| x <= hi),
                    "{}: start above max",
                    v.name
                );
                Some(VarType::Real)
            }
            Some(Start::Integer(i)) => {
                let x = f64::from(i);
                assert!(
                    v.min.is_none_or(|lo| lo <= x),
                    "{}: start below min",
                    v.name
                );
                assert!(
                    v.max.is_none_or(|hi| x <= hi),
                    "{}: start above max",
                    v.name
                );
                Some(VarType::Integer)
            }
            Some(Start::Boolean(_)) => Some(VarType::Boolean),
            Some(Start::String(_)) => Some(VarType::String),
        };
        if let Some(t) = type_of_start {
            assert_eq!(t, v.var_type, "{}: start of another type", v.name);
        }
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            assert!(lo <= hi, "{}", v.name);
        }
        if matches!(v.var_type, VarType::Integer) {
            for b in [v.min, v.max].into_iter().flatten() {
                assert_eq!(b, b.round(), "{}: Integer bound {b}", v.name);
                assert!(b.abs() <= f64::from(i32::MAX), "{}", v.name);
            }
        }
        if matches!(v.var_type, VarType::Boolean | VarType::String) {
            assert!(
                v.min.is_none() && v.max.is_none(),
                "{}: bounds on {:?}",
                v.name,
                v.var_type
            );
        }
    }
}

#[test]
fn units_are_defined_and_display_units_belong_to_them() {
    let mut names = HashSet::new();
    for u in units() {
        assert!(names.insert(u.name), "duplicate unit {}", u.name);
        let e = exponents_from_unit_name(u.name).unwrap_or_else(|| panic!("unit {}", u.name));
        assert_eq!([u.base.kg, u.base.m, u.base.s, u.base.rad], e, "{}", u.name);
        assert_eq!(
            [u.base.a, u.base.k, u.base.mol, u.base.cd],
            [0; 4],
            "{}",
            u.name
        );
    }
    for v in variables() {
        match v.var_type {
            VarType::Real => {
                if matches!(
                    v.causality,
                    Causality::Input | Causality::Output | Causality::CalculatedParameter
                ) {
                    assert!(v.unit.is_some(), "{}: no unit", v.name);
                }
                if let Some(unit) = v.unit {
                    let def =
                        unit_definition(unit).unwrap_or_else(|| panic!("{}: unit {unit}", v.name));
                    if let Some(d) = v.display_unit {
                        assert!(
                            def.display_units.iter().any(|du| du.name == d),
                            "{}: {d} not under {unit}",
                            v.name
                        );
                    }
                } else {
                    assert!(v.display_unit.is_none(), "{}", v.name);
                }
            }
            _ => assert!(
                v.unit.is_none() && v.display_unit.is_none(),
                "{}: unit on non-Real",
                v.name
            ),
        }
    }
}

#[test]
fn angles_show_in_degrees_and_speed_in_knots() {
    for v in variables() {
        match v.unit {
            Some("rad") => assert_eq!(v.display_unit, Some("deg"), "{}", v.name),
            Some("rad/s") => assert_eq!(v.display_unit, Some("deg/s"), "{}", v.name),
            _ => {}
        }
    }
    assert_eq!(
        variables()
            .iter()
            .find(|v| v.name == "ship.speed")
            .unwrap()
            .display_unit,
        Some("kn")
    );
    // 10.6 kn in m/s: 10.6 * 0.514444... (1 kn = 1852/3600 m/s)
    let speed = variables().iter().find(|v| v.name == "ship.speed").unwrap();
    assert_eq!(speed.start, Some(Start::Real(10.6 * 1852.0 / 3600.0)));
}

#[test]
fn names_are_structured_and_keys_and_references_unique() {
    let mut keys = HashSet::new();
    for v in variables() {
        assert!(is_structured_name(v.name), "{}", v.name);
        assert!(keys.insert(v.key), "{}: key {:?} reused", v.name, v.key);
        assert_eq!(
            variable(v.value_reference, v.var_type).map(|w| w.name),
            Some(v.name)
        );
        assert!(!v.description.is_empty(), "{}: description", v.name);
    }
    // the dispatch contract of the fmu crate: dof keys cover the four dofs
    for dof in 0..4 {
        for key in [
            Key::ExternalForce(dof),
            Key::Displacement(dof),
            Key::Velocity(dof),
            Key::Acceleration(dof),
        ] {
            assert!(keys.contains(&key), "{key:?} missing");
        }
    }
    assert_eq!(variable(9999, VarType::Real), None);
}

#[test]
fn structured_name_checker_rejects_what_fmi_forbids() {
    // the checker itself, on names whose status the FMI 2.0 EBNF fixes
    for good in [
        "a",
        "a.b",
        "foil[1].x",
        "a[1,2].b_c",
        "der(ship.heave)",
        "_x",
    ] {
        assert!(is_structured_name(good), "{good}");
    }
    for bad in ["", "1a", "a..b", "a.", "a[]", "a[x]", "a b", "a-b", "der(a"] {
        assert!(!is_structured_name(bad), "{bad}");
    }
}
