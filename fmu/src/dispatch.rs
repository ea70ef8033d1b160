//! Value references to values, through the variable table only (`variable(vr, type)` and its
//! `Key`): what may be set in which state, validation of every value, and where each output
//! comes from.
//!
//! Setting: outputs and calculated parameters never; fixed parameters in Instantiated and
//! InitializationMode only; tunable parameters and inputs also in StepComplete (they take
//! effect at the next step; inputs reach the ship at once, so the accelerations follow).
//! Every Real must be finite and every Real or Integer within the table's min/max; a rejected
//! value leaves the store unchanged and the error names the variable and the reason.

use crate::instance::{Instance, Phase, Value};
use crate::simulation::Simulation;
use foilhull_fmi2::entry::Component;
use foilhull_model::ship::ShipFoilOutput;
use foilhull_model_description::{
    variable_index, variables, Causality, FoilOut, Key, VarType, Variability, Variable,
};

/// The table index and entry of a value reference of a type.
pub fn lookup(vr: u32, var_type: VarType) -> Result<(usize, &'static Variable), String> {
    let index = variable_index(vr, var_type)
        .ok_or_else(|| format!("unknown value reference {vr} of type {var_type:?}"))?;
    Ok((index, &variables()[index]))
}

/// Whether `var` may be set in `phase`.
pub fn check_settable(var: &Variable, phase: Phase) -> Result<(), String> {
    let before_init = matches!(phase, Phase::Instantiated | Phase::InitializationMode);
    match (var.causality, var.variability) {
        (Causality::Output, _) => Err(format!("{} is an output and cannot be set", var.name)),
        (Causality::CalculatedParameter, _) => Err(format!(
            "{} is a calculated parameter and cannot be set",
            var.name
        )),
        (Causality::Parameter, Variability::Fixed) if !before_init => Err(format!(
            "{} is a fixed parameter: set it before fmi2ExitInitializationMode (state {phase:?})",
            var.name
        )),
        _ if before_init || phase == Phase::StepComplete => Ok(()),
        _ => Err(format!("{} cannot be set in state {phase:?}", var.name)),
    }
}

/// A Real value for `var`: finite and within min/max.
pub fn validate_real(var: &Variable, value: f64) -> Result<(), String> {
    if !value.is_finite() {
        return Err(format!("{} = {value} rejected: not finite", var.name));
    }
    if let Some(min) = var.min {
        if value < min {
            return Err(format!(
                "{} = {value} rejected: below the minimum {min}",
                var.name
            ));
        }
    }
    if let Some(max) = var.max {
        if value > max {
            return Err(format!(
                "{} = {value} rejected: above the maximum {max}",
                var.name
            ));
        }
    }
    Ok(())
}

/// An Integer value for `var`: within min/max.
pub fn validate_integer(var: &Variable, value: i32) -> Result<(), String> {
    let v = f64::from(value);
    if var.min.is_some_and(|min| v < min) || var.max.is_some_and(|max| v > max) {
        return Err(format!(
            "{} = {value} rejected: outside [{}, {}]",
            var.name,
            var.min.map_or("-inf".into(), |m| m.to_string()),
            var.max.map_or("inf".into(), |m| m.to_string())
        ));
    }
    Ok(())
}

/// Validates any stored value against its variable (used on deserialised states too).
pub fn validate_value(var: &Variable, value: &Value) -> Result<(), String> {
    match (var.var_type, value) {
        (VarType::Real, Value::Real(v)) => validate_real(var, *v),
        (VarType::Integer, Value::Integer(v)) => validate_integer(var, *v),
        (VarType::Boolean, Value::Boolean(_)) | (VarType::String, Value::String(_)) => Ok(()),
        _ => Err(format!("{} has a value of the wrong type", var.name)),
    }
}

/// Stores a validated value, then passes inputs on to the ship.
pub fn set_value(
    inst: &mut Instance,
    vr: u32,
    var_type: VarType,
    value: Value,
) -> Result<(), String> {
    let (index, var) = lookup(vr, var_type)?;
    check_settable(var, inst.phase())?;
    validate_value(var, &value)?;
    inst.core.values.set(index, value);
    if var.causality == Causality::Input || var.variability == Variability::Tunable {
        inst.apply_inputs()?;
    }
    Ok(())
}

/// An output of foil slot `slot` (0 when the slot is disabled).
fn foil_output(
    foils: &[ShipFoilOutput],
    index: Option<usize>,
    which: FoilOut,
) -> Result<f64, String> {
    let Some(i) = index else {
        return Ok(0.0);
    };
    let f = foils
        .get(i)
        .ok_or_else(|| format!("foil output {i} missing ({} foils)", foils.len()))?;
    Ok(match which {
        FoilOut::Thrust => f.thrust_n,
        FoilOut::Lift => f.lift_n,
        FoilOut::VerticalForce => f.vertical_force_n,
        FoilOut::SideForce => f.side_force_n,
        FoilOut::RollMoment => f.generalized_force[2],
        FoilOut::AngleOfAttack => f.angle_of_attack_rad,
        FoilOut::PitchAngle => f.pitch_relative_rad,
        FoilOut::VerticalMotion => f.pivot_normal_motion_m,
        FoilOut::PivotTorque => f.pivot_moment_nm,
        FoilOut::ActuationPower => f.actuation_power_w,
        FoilOut::MeanThrust => f.mean_thrust_n,
        FoilOut::MeanActuationPower => f.mean_actuation_power_w,
        FoilOut::PitchRate => f.pitch_relative_rate_rad_s,
        FoilOut::ShipPower => f.ship_power_w,
        FoilOut::WavePower => f.wave_power_w,
        FoilOut::MeanShipPower => f.mean_ship_power_w,
        FoilOut::MeanWavePower => f.mean_wave_power_w,
        FoilOut::DissipatedPower => f.dissipated_power_w,
        FoilOut::MeanDissipatedPower => f.mean_dissipated_power_w,
        FoilOut::InflowAngle => f.inflow_angle_rad,
        FoilOut::NormalVelocity => f.reference_normal_velocity_m_s,
    })
}

/// The foils' mean effective power since the start (W): their mean thrust times the speed at
/// a prescribed speed, their thrust's work over the time in free running.
fn mean_effective_power(sim: &mut Simulation) -> Result<f64, String> {
    let span = sim.ship().time_s();
    if let Some(s) = sim.outputs()?.surge {
        return Ok(if span > 0.0 {
            s.foil_thrust_work_j / span
        } else {
            0.0
        });
    }
    let speed = sim.ship().forward_speed_m_s();
    let thrust: f64 = sim.outputs()?.foils.iter().map(|f| f.mean_thrust_n).sum();
    Ok(thrust * speed)
}

/// The value of a variable now. Outputs and calculated parameters need the ship: in
/// initialisation mode it is built (or rebuilt) from the current parameters.
pub fn get_value(inst: &mut Instance, vr: u32, var_type: VarType) -> Result<Value, String> {
    let (index, var) = lookup(vr, var_type)?;
    match var.causality {
        Causality::Parameter | Causality::Input => inst
            .core
            .values
            .get(index)
            .cloned()
            .ok_or_else(|| format!("{} has no value", var.name)),
        Causality::Output | Causality::CalculatedParameter => {
            if inst.phase() == Phase::InitializationMode {
                inst.ensure_simulation()?;
            }
            let phase = inst.phase();
            let sim = inst.core.simulation.as_mut().ok_or_else(|| {
                format!(
                    "{} is not available: the ship has not been built (state {phase:?})",
                    var.name
                )
            })?;
            let slots = sim.built.foil_slots;
            let c = sim.built.calculated;
            let v = match var.key {
                Key::Displacement(i) if i < 4 => sim.ship().displacement()[i],
                Key::Velocity(i) if i < 4 => sim.ship().velocity()[i],
                Key::Acceleration(i) if i < 4 => sim.outputs()?.acceleration[i],
                Key::FoilOutput(slot, which) => {
                    let index = *slots
                        .get(slot)
                        .ok_or_else(|| format!("{}: foil slot {slot} does not exist", var.name))?;
                    foil_output(&sim.outputs()?.foils, index, which)?
                }
                Key::FoilsTotalThrust => sim.outputs()?.foils.iter().map(|f| f.thrust_n).sum(),
                Key::FoilLoad(i) if i < 6 => {
                    foilhull_model::ship::Ship::foil_loads_at_g(&sim.outputs()?.foils)[i]
                }
                Key::FoilAddedMass(i) if i < 4 => sim.ship().foil_added_mass()[(i, i)],
                Key::WaveElevation => sim.wave_elevation(0, (0.0, 0.0)),
                Key::ProbeElevation(i) => {
                    let at = inst.core.values.probe_position(i);
                    sim.wave_elevation(i + 1, at)
                }
                Key::HullVolume => c.volume_m3,
                Key::HullMass => c.mass_kg,
                Key::HullGM => c.gm_m,
                Key::HullGML => c.gml_m,
                Key::HullLength => c.length_m,
                Key::HullBeam => c.beam_m,
                Key::HullDraft => c.draft_m,
                Key::HullLCB => c.lcb_m,
                Key::HullKB => c.kb_m,
                Key::HullKGOut => c.kg_m,
                Key::NaturalPeriod(i) if i < 4 => c.natural_period_s[i],
                Key::SolverStepUsed => sim.ship().solver_step_s(),
                Key::CalmWaterResistance => match sim.outputs()?.surge {
                    Some(s) => s.calm_water_resistance_n,
                    None => c.calm_water_resistance_n,
                },
                Key::MeanAddedResistance => c.mean_added_resistance_n,
                Key::SurgeAddedMass => c.surge_added_mass_kg,
                Key::SurgeVelocity => sim.ship().forward_speed_m_s(),
                Key::Distance => sim.ship().distance_m(),
                Key::MeanSpeed => sim.ship().mean_forward_speed_m_s(),
                Key::AddedResistance => match sim.outputs()?.surge {
                    Some(s) => s.added_resistance_n,
                    None => {
                        let ramp = sim.ship().waves().ramp(sim.ship().time_s());
                        c.mean_added_resistance_n * ramp * ramp
                    }
                },
                Key::SurgeAcceleration
                | Key::PropulsionWork
                | Key::FoilThrustWork
                | Key::ResistanceWork
                | Key::ExternalWork => sim.outputs()?.surge.map_or(0.0, |s| match var.key {
                    Key::SurgeAcceleration => s.acceleration_m_s2,
                    Key::PropulsionWork => s.propulsion_work_j,
                    Key::FoilThrustWork => s.foil_thrust_work_j,
                    Key::ResistanceWork => s.resistance_work_j + s.added_resistance_work_j,
                    _ => s.external_work_j,
                }),
                Key::FoilsMeanEffectivePower => mean_effective_power(sim)?,
                Key::AddedResistanceOfMotions => {
                    sim.ship().added_resistance_of_motions_n().unwrap_or(0.0)
                }
                Key::FoilsSpeedGain => sim.speed_gain()?,
                Key::FoilsMeanThrustShare if sim.ship().is_free_running() => {
                    let s = sim.outputs()?.surge.unwrap_or_default();
                    let resisted = s.resistance_work_j + s.added_resistance_work_j;
                    if resisted > 0.0 {
                        s.foil_thrust_work_j / resisted
                    } else {
                        0.0
                    }
                }
                Key::FoilsMeanThrustShare => {
                    let thrust: f64 = sim.outputs()?.foils.iter().map(|f| f.mean_thrust_n).sum();
                    let resistance = c.calm_water_resistance_n + c.mean_added_resistance_n;
                    // 0 when no resistance is estimated (every output stays finite).
                    if resistance > 0.0 {
                        thrust / resistance
                    } else {
                        0.0
                    }
                }
                other => return Err(format!("{}: no value for key {other:?}", var.name)),
            };
            Ok(Value::Real(v))
        }
    }
}
