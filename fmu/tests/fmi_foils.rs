//! The foils of the FMU (DESIGN.md contract foil[1]..foil[4]; release only, like
//! fmi_physics): validation of the foil parameters naming the variable, the pitch modes and
//! arrangements not yet supported, and the default scenario's wing (finite outputs, the sum
//! foils.totalThrust, zeros of disabled slots, positive mean thrust in the default sea).
mod common;
use common::*;
use foilhull_fmu::*;

/// Sets a Real and expects a rejection whose log names the variable.
fn rejects(fmu: &Fmu, name: &str, value: f64) {
    fmu.log.clear();
    assert_eq!(fmu.set_real(name, value), fmi2Error, "{name} = {value}");
    let last = fmu.log.last();
    assert!(last.contains(name) && last.contains("rejected"), "{last}");
}

#[test]
fn foil_parameters_reject_nan_and_out_of_range_values_naming_the_variable() {
    let fmu = Fmu::new("v");
    for i in 1..=4 {
        let n = |f: &str| format!("foil[{i}].{f}");
        for f in [
            "x",
            "y",
            "z",
            "span",
            "chordRoot",
            "chordTip",
            "sweep",
            "pivot",
            "w",
            "chi",
        ] {
            rejects(&fmu, &n(f), f64::NAN);
            rejects(&fmu, &n(f), f64::INFINITY);
        }
        for f in ["span", "chordRoot", "chordTip"] {
            rejects(&fmu, &n(f), -1.0);
            rejects(&fmu, &n(f), 0.0);
        }
        rejects(&fmu, &n("pivot"), -0.01);
        rejects(&fmu, &n("pivot"), 1.01);
        rejects(&fmu, &n("w"), -0.01);
        rejects(&fmu, &n("w"), 1.01);
        rejects(&fmu, &n("chi"), 0.0);
        rejects(&fmu, &n("chi"), 2.01);
        rejects(&fmu, &n("sweep"), 61f64.to_radians());
        rejects(&fmu, &n("sweep"), -61f64.to_radians());
        rejects(&fmu, &n("springStiffness"), -1.0);
        rejects(&fmu, &n("pitchCommand"), f64::NAN);
        for (f, bad) in [("pitchMode", 4), ("pitchMode", -1), ("arrangement", 2)] {
            fmu.log.clear();
            assert_eq!(fmu.set_integer(&n(f), bad), fmi2Error);
            assert!(fmu.log.last().contains(&n(f)), "{}", fmu.log.last());
        }
        // The limits themselves are accepted.
        assert_eq!(fmu.set_real(&n("pivot"), 1.0), fmi2OK);
        assert_eq!(fmu.set_real(&n("w"), 0.0), fmi2OK);
        assert_eq!(fmu.set_real(&n("chi"), 2.0), fmi2OK);
    }
}

#[test]
fn unsupported_pitch_modes_and_vertical_foils_fail_initialisation_naming_the_variable() {
    for (slot, name, value, needle) in [
        (1, "foil[1].pitchMode", 2, "foil[1].pitchMode = 2"),
        (1, "foil[1].pitchMode", 3, "foil[1].pitchMode = 3"),
        (3, "foil[3].pitchMode", 2, "foil[3].pitchMode = 2"),
        (2, "foil[2].arrangement", 1, "foil[2].arrangement = 1"),
    ] {
        let fmu = Fmu::new("m");
        assert_eq!(
            fmu.set_boolean(&format!("foil[{slot}].enabled"), true),
            fmi2OK
        );
        assert_eq!(fmu.set_integer(name, value), fmi2OK);
        assert_eq!(fmu.setup(0.0, None), fmi2OK);
        assert_eq!(fmu.enter(), fmi2OK);
        assert_eq!(fmu.exit(), fmi2Error, "{name} = {value}");
        assert!(
            fmu.log.contains(needle) && fmu.log.contains("not yet supported"),
            "{:?}",
            fmu.log.all()
        );
    }
    // On a disabled foil the modes are accepted (and unused), and so is foil[2]'s default
    // vertical arrangement.
    let fmu = Fmu::new("d");
    assert_eq!(fmu.set_integer("foil[4].pitchMode", 3), fmi2OK);
    assert_eq!(fmu.set_real("foil[4].springStiffness", 1e4), fmi2OK);
    fmu.init();
}

#[test]
fn the_default_wing_runs_with_finite_outputs_and_positive_mean_thrust() {
    // Default parameters: foil[1] (the seed's horizontal wing, active pitch w = 0.5) enabled,
    // the default irregular head sea (Hs 5 m, Tp 11 s) at 10.6 kn.
    let fmu = Fmu::new("w");
    fmu.init();
    let t_end = 120.0;
    let h = 0.05;
    let n = (t_end / h) as usize;
    let refs = output_refs();
    let thrust = vr("foil[1].thrust");
    let total = vr("foils.totalThrust");
    let mut t = 0.0;
    let mut max_aoa = 0.0f64;
    for _ in 0..n {
        assert_eq!(fmu.step(t, h), fmi2OK, "{:?}", fmu.log.all());
        t += h;
        let all = fmu.get_reals(&refs);
        assert!(all.iter().all(|v| v.is_finite()), "t = {t}");
        let both = fmu.get_reals(&[thrust, total]);
        assert_eq!(both[0], both[1], "one foil: the total is its thrust");
        max_aoa = max_aoa.max(fmu.get_real("foil[1].angleOfAttack").abs());
        for slot in 2..=4 {
            for f in [
                "thrust",
                "lift",
                "verticalForce",
                "angleOfAttack",
                "actuationPower",
            ] {
                assert_eq!(fmu.get_real(&format!("foil[{slot}].{f}")), 0.0);
            }
        }
    }
    let mean = fmu.get_real("foil[1].meanThrust");
    let power = fmu.get_real("foil[1].meanActuationPower");
    let motion = fmu.get_real("foil[1].verticalMotion");
    println!(
        "after {t_end} s: mean thrust {:.2} kN, mean actuation power {:.2} kW, peak |AoA| \
         {:.1} deg, pivot motion now {motion:.3} m",
        mean / 1e3,
        power / 1e3,
        max_aoa.to_degrees()
    );
    assert!(mean > 0.0, "mean thrust {mean} N");
    // A horizontal wing has no side force.
    assert_eq!(fmu.get_real("foil[1].sideForce"), 0.0);
}
