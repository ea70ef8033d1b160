//! The packaged FoilController.fmu through its C API (the foilhull-tests importer): current
//! against its table, step responses through the FMU against the analytic ones (the active
//! rule's proportion, the roll controller's filtered step), the sample semantics (a command
//! computed in fmi2DoStep from the inputs held over the step), and its defensive boundary:
//! bad values, wrong call order and unknown references return fmi2Error with the variable
//! named, and the instance stays usable.

use foilhull_tests::{paths, Fmu, Value};

fn load() -> Fmu {
    let path = paths::controller_fmu_under_test();
    Fmu::load(&path).unwrap_or_else(|e| panic!("loading {}: {e}", path.display()))
}

#[test]
fn the_packaged_controller_is_current() {
    let fmu = load();
    assert_eq!(
        fmu.description().guid,
        foilhull_model_description::controller_guid(),
        "the packaged controller is stale: run `cargo run --release -p packaging`"
    );
    assert_eq!(fmu.description().model_identifier, "FoilController");
}

#[test]
fn active_rule_and_filtered_roll_step_through_the_fmu() {
    let fmu = load();
    let mut c = fmu.instantiate("steps", true, false).expect("instantiate");
    let (w, kp, kd, tau, dt) = (0.4, 0.6, 0.3, 0.25, 0.05);
    c.set("w", &Value::Real(w)).unwrap();
    c.set("roll.enabled", &Value::Boolean(true)).unwrap();
    c.set("roll.kp", &Value::Real(kp)).unwrap();
    c.set("roll.kd", &Value::Real(kd)).unwrap();
    c.set("filterTimeConstant", &Value::Real(tau)).unwrap();
    c.set("leadTime", &Value::Real(0.0)).unwrap();
    c.setup_experiment(0.0, None).unwrap();
    c.enter_initialization_mode().unwrap();
    c.exit_initialization_mode().unwrap();
    assert_eq!(c.get_real_by_name("wing[1].pitchCommand").unwrap(), 0.0);
    // Steps in the inflow angle of both wings, the roll and the roll rate, held from t = 0.
    let (phi1, phi2, roll, rate) = (0.1, -0.2, 0.04, -0.02);
    c.set("wing[1].inflowAngle", &Value::Real(phi1)).unwrap();
    c.set("wing[2].inflowAngle", &Value::Real(phi2)).unwrap();
    c.set("ship.roll", &Value::Real(roll)).unwrap();
    c.set("ship.rollRate", &Value::Real(rate)).unwrap();
    // Setting the inputs changes no output before the step (no direct feedthrough).
    assert_eq!(c.get_real_by_name("wing[2].pitchCommand").unwrap(), 0.0);
    let p = kp * roll + kd * rate;
    let mut worst = 0.0f64;
    for n in 0..40 {
        c.do_step(n as f64 * dt, dt).unwrap();
        let decay = 1.0 - (-(n as f64 + 1.0) * dt / tau).exp();
        let port = (w * phi1 - p) * decay;
        let starboard = (w * phi2 + p) * decay;
        worst = worst.max((c.get_real_by_name("wing[1].pitchCommand").unwrap() - port).abs());
        worst = worst.max((c.get_real_by_name("wing[2].pitchCommand").unwrap() - starboard).abs());
        assert!((c.get_real_by_name("rollCommand").unwrap() - p).abs() < 1e-15);
    }
    println!("FMU step response: largest error against the analytic one {worst:.1e} rad");
    assert!(worst < 1e-14, "{worst}");
    c.terminate().unwrap();
}

#[test]
fn intermittent_law_holds_neutral_below_the_limit_and_limits_beyond() {
    let fmu = load();
    let mut c = fmu.instantiate("intermittent", true, false).unwrap();
    let limit = 0.2;
    c.set("law", &Value::Integer(1)).unwrap();
    c.set("angleOfAttackLimit", &Value::Real(limit)).unwrap();
    c.set("leadTime", &Value::Real(0.0)).unwrap();
    c.initialize(0.0, None).unwrap();
    // Free angle -phi - ship pitch: 0.15 (below), then 0.35 (0.15 beyond the limit).
    c.set("wing[1].inflowAngle", &Value::Real(-0.1)).unwrap();
    c.set("ship.pitch", &Value::Real(-0.05)).unwrap();
    c.do_step(0.0, 0.05).unwrap();
    assert_eq!(c.get_real_by_name("wing[1].pitchCommand").unwrap(), 0.0);
    assert_eq!(c.get("wing[1].limiting").unwrap(), Value::Boolean(false));
    c.set("wing[1].inflowAngle", &Value::Real(-0.3)).unwrap();
    c.do_step(0.05, 0.05).unwrap();
    let command = c.get_real_by_name("wing[1].pitchCommand").unwrap();
    assert!((command - (limit - 0.35)).abs() < 1e-15, "{command}");
    assert_eq!(c.get("wing[1].limiting").unwrap(), Value::Boolean(true));
    let free = c
        .get_real_by_name("wing[1].predictedFreeAngleOfAttack")
        .unwrap();
    assert!((free - 0.35).abs() < 1e-15, "{free}");
}

#[test]
fn bad_values_call_order_and_references_are_refused_and_named() {
    let fmu = load();
    let mut c = fmu.instantiate("defensive", true, false).unwrap();
    let refused = |r: Result<(), foilhull_tests::ImportError>,
                   log: &[foilhull_tests::LogRecord],
                   name: &str| {
        assert!(r.is_err(), "{name} must be refused");
        let last = log.last().expect("a log message");
        assert!(last.message.contains(name), "{}", last.message);
    };
    let r = c.set("w", &Value::Real(1.5));
    refused(r, &c.log(), "w");
    let r = c.set("leadTime", &Value::Real(f64::NAN));
    refused(r, &c.log(), "leadTime");
    let r = c.set("law", &Value::Integer(7));
    refused(r, &c.log(), "law");
    let r = c.set("ship.roll", &Value::Real(f64::INFINITY));
    refused(r, &c.log(), "ship.roll");
    let r = c.do_step(0.0, 0.05);
    refused(r, &c.log(), "fmi2DoStep");
    let r = c.set_real(&[9999], &[0.0]);
    refused(r, &c.log(), "9999");
    let r = c.set("wing[1].pitchCommand", &Value::Real(0.1));
    refused(r, &c.log(), "wing[1].pitchCommand");
    // Still usable: initialise and step, then a fixed parameter is refused after init and a
    // step with a wrong time is refused.
    c.initialize(0.0, None).unwrap();
    let r = c.set("w", &Value::Real(0.3));
    refused(r, &c.log(), "w");
    let r = c.do_step(1.0, 0.05);
    refused(r, &c.log(), "currentCommunicationPoint");
    let r = c.do_step(0.0, -0.05);
    refused(r, &c.log(), "communicationStepSize");
    c.do_step(0.0, 0.05).unwrap();
    let r = c.get_state().map(|_| ());
    refused(r, &c.log(), "canGetAndSetFMUstate");
    // fmi2Reset brings back the start values and a usable instance.
    c.reset().unwrap();
    c.initialize(0.0, None).unwrap();
    c.do_step(0.0, 0.05).unwrap();
}
