//! FMU states (fmi2GetFMUstate / fmi2SetFMUstate) and their serialisation.
//!
//! A state is a clone of the instance's `Core`: state machine, values, experiment, time and the
//! running ship (its build is shared through an `Arc`, so a state costs one ship state vector
//! plus the ship's small tables).
//!
//! Serialised form (little-endian, no pointers, so it can be stored and loaded anywhere):
//! magic "FOILHULL" (8 bytes), format version u32, GUID (u32 length + UTF-8), payload length
//! u64, payload, FNV-1a 64 checksum of everything before it. Payload: phase u8, time,
//! start time f64, stop time and tolerance (u8 flag + f64), last successful time f64,
//! terminated u8, then every table variable in order (vr u32, type u8, flag u8, value: f64 /
//! i32 / u8 / u32 length + UTF-8), then the ship (flag u8; ship time f64, state length u32,
//! state f64s, external force 4 f64, held pitch commands: count u32, angle and rate f64
//! each). Loading checks magic, version, GUID, sizes, checksum, the variable order and every
//! value against the table; the ship is rebuilt from the parameters (bit-identical, the build
//! is deterministic), its state restored, its foils' pitch commands taken from the restored
//! `foil[i].pitchCommand` inputs and the commands its last step held restored (the next
//! step's command rate is the jump from them), so a trajectory continues bit for bit.
//! Version 2 had the foil variables of issue 4, version 3 adds the held commands; earlier
//! states are refused.

use crate::dispatch::validate_value;
use crate::instance::{Core, Experiment, Instance, Phase, Value};
use crate::simulation::Simulation;
use foilhull_model::ship::HeldCommand;
use foilhull_model_description::{variables, VarType};

pub const STATE_MAGIC: &[u8; 8] = b"FOILHULL";
pub const FORMAT_VERSION: u32 = 3;
/// Marks a live FMU state allocated by this FMU.
pub const SNAPSHOT_MAGIC: u64 = 0x466f_696c_5374_6174; // "FoilStat"

/// What an fmi2FMUstate points to.
pub struct Snapshot {
    magic: u64,
    pub core: Core,
}

impl Snapshot {
    pub fn new(core: Core) -> Self {
        Self {
            magic: SNAPSHOT_MAGIC,
            core,
        }
    }

    pub fn is_live(&self) -> bool {
        self.magic == SNAPSHOT_MAGIC
    }

    pub fn retire(&mut self) {
        self.magic = 0;
    }
}

/// FNV-1a, 64 bit.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

fn type_code(t: VarType) -> u8 {
    match t {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

struct Writer(Vec<u8>);

impl Writer {
    fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    fn opt_f64(&mut self, v: Option<f64>) {
        self.u8(v.is_some() as u8);
        self.f64(v.unwrap_or(0.0));
    }
    fn bytes(&mut self, b: &[u8]) {
        self.u32(b.len() as u32);
        self.0.extend_from_slice(b);
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|e| *e <= self.bytes.len())
            .ok_or_else(|| format!("truncated at byte {} (wanted {n} more)", self.at))?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32, String> {
        let b = self.take(4)?;
        Ok(u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
    }
    fn u64(&mut self) -> Result<u64, String> {
        let mut a = [0u8; 8];
        a.copy_from_slice(self.take(8)?);
        Ok(u64::from_le_bytes(a))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_bits(self.u64()?))
    }
    fn flag(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            v => Err(format!(
                "byte {} is {v}, expected a flag 0 or 1",
                self.at - 1
            )),
        }
    }
    fn opt_f64(&mut self) -> Result<Option<f64>, String> {
        let some = self.flag()?;
        let v = self.f64()?;
        Ok(some.then_some(v))
    }
    fn string(&mut self) -> Result<String, String> {
        let n = self.u32()? as usize;
        let b = self.take(n)?;
        String::from_utf8(b.to_vec()).map_err(|_| "a string is not UTF-8".to_string())
    }
    fn finished(&self) -> bool {
        self.at == self.bytes.len()
    }
}

/// The serialised bytes of `core` for an FMU of `guid`.
pub fn serialize(core: &Core, guid: &str) -> Vec<u8> {
    let mut p = Writer(Vec::new());
    p.u8(core.phase.code());
    p.f64(core.time);
    p.f64(core.experiment.start_time);
    p.opt_f64(core.experiment.stop_time);
    p.opt_f64(core.experiment.tolerance);
    p.f64(core.last_successful_time);
    p.u8(core.terminated as u8);
    p.u32(variables().len() as u32);
    for (i, var) in variables().iter().enumerate() {
        p.u32(var.value_reference);
        p.u8(type_code(var.var_type));
        match core.values.get(i) {
            None => p.u8(0),
            Some(v) => {
                p.u8(1);
                match v {
                    Value::Real(x) => p.f64(*x),
                    Value::Integer(x) => p.u32(*x as u32),
                    Value::Boolean(x) => p.u8(*x as u8),
                    Value::String(s) => p.bytes(s.as_bytes()),
                }
            }
        }
    }
    match &core.simulation {
        None => p.u8(0),
        Some(sim) => {
            p.u8(1);
            p.f64(sim.ship().time_s());
            let state = sim.ship().state();
            p.u32(state.len() as u32);
            for v in state {
                p.f64(*v);
            }
            for f in sim.ship().external_force() {
                p.f64(f);
            }
            let held = sim.ship().held_pitch_commands();
            p.u32(held.len() as u32);
            for c in held {
                p.f64(c.angle_rad);
                p.f64(c.rate_rad_s);
            }
        }
    }
    let payload = p.0;
    let mut w = Writer(Vec::with_capacity(payload.len() + 64));
    w.0.extend_from_slice(STATE_MAGIC);
    w.u32(FORMAT_VERSION);
    w.bytes(guid.as_bytes());
    w.u64(payload.len() as u64);
    w.0.extend_from_slice(&payload);
    let checksum = fnv1a64(&w.0);
    w.u64(checksum);
    w.0
}

/// The ship part of a serialised state.
struct ShipState {
    time_s: f64,
    state: Vec<f64>,
    external_force: [f64; 4],
    held_pitch_commands: Vec<HeldCommand>,
}

/// Reads serialised bytes into a new core, rebuilding the ship through `inst` (its build
/// cache is used when the parameters match).
pub fn deserialize(inst: &mut Instance, bytes: &[u8], guid: &str) -> Result<Core, String> {
    let min_len = STATE_MAGIC.len() + 4 + 4 + 8 + 8;
    if bytes.len() < min_len {
        return Err(format!(
            "{} bytes is too short for a FoilHull state",
            bytes.len()
        ));
    }
    let (body, tail) = bytes.split_at(bytes.len() - 8);
    let mut stored = [0u8; 8];
    stored.copy_from_slice(tail);
    let mut r = Reader { bytes: body, at: 0 };
    if r.take(8)? != STATE_MAGIC {
        return Err("not a FoilHull FMU state (bad magic)".into());
    }
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "state format version {version}, this FMU reads version {FORMAT_VERSION}"
        ));
    }
    if u64::from_le_bytes(stored) != fnv1a64(body) {
        return Err("checksum mismatch: the state bytes are corrupt".into());
    }
    let state_guid = r.string()?;
    if state_guid != guid {
        return Err(format!(
            "the state is of the FMU {state_guid}, this FMU is {guid}"
        ));
    }
    let payload_len = r.u64()?;
    if payload_len != (body.len() - r.at) as u64 {
        return Err(format!(
            "payload length {payload_len} does not match the {} bytes present",
            body.len() - r.at
        ));
    }
    let phase_code = r.u8()?;
    let phase = Phase::from_code(phase_code)
        .filter(|p| *p != Phase::Fatal)
        .ok_or_else(|| format!("invalid state machine code {phase_code}"))?;
    let time = r.f64()?;
    let experiment = Experiment {
        start_time: r.f64()?,
        stop_time: r.opt_f64()?,
        tolerance: r.opt_f64()?,
    };
    let last_successful_time = r.f64()?;
    let terminated = r.flag()?;
    for t in [time, experiment.start_time, last_successful_time] {
        if !t.is_finite() {
            return Err(format!("non-finite time {t}"));
        }
    }
    let n = r.u32()? as usize;
    if n != variables().len() {
        return Err(format!("{n} variables, this FMU has {}", variables().len()));
    }
    let mut core = Core::fresh();
    for (i, var) in variables().iter().enumerate() {
        let (vr, t) = (r.u32()?, r.u8()?);
        if vr != var.value_reference || t != type_code(var.var_type) {
            return Err(format!(
                "variable {i} is vr {vr} type {t}, expected {} ({})",
                var.value_reference, var.name
            ));
        }
        if !r.flag()? {
            continue;
        }
        let value = match var.var_type {
            VarType::Real => Value::Real(r.f64()?),
            VarType::Integer => Value::Integer(r.u32()? as i32),
            VarType::Boolean => Value::Boolean(r.flag()?),
            VarType::String => Value::String(r.string()?),
        };
        validate_value(var, &value)?;
        core.values.set(i, value);
    }
    let ship = if r.flag()? {
        let time_s = r.f64()?;
        let len = r.u32()? as usize;
        if len > body.len() / 8 {
            return Err(format!("ship state length {len} exceeds the data"));
        }
        let state = (0..len).map(|_| r.f64()).collect::<Result<Vec<_>, _>>()?;
        let mut external_force = [0.0; 4];
        for f in external_force.iter_mut() {
            *f = r.f64()?;
        }
        let held = r.u32()? as usize;
        if held > body.len() / 16 {
            return Err(format!("{held} held pitch commands exceed the data"));
        }
        let held_pitch_commands = (0..held)
            .map(|_| {
                Ok(HeldCommand {
                    angle_rad: r.f64()?,
                    rate_rad_s: r.f64()?,
                })
            })
            .collect::<Result<Vec<_>, String>>()?;
        Some(ShipState {
            time_s,
            state,
            external_force,
            held_pitch_commands,
        })
    } else {
        None
    };
    if !r.finished() {
        return Err(format!("{} unread bytes at the end", body.len() - r.at));
    }
    core.phase = phase;
    core.time = time;
    core.experiment = experiment;
    core.last_successful_time = last_successful_time;
    core.terminated = terminated;
    if let Some(s) = ship {
        let built = inst.build_for(&core.values)?;
        let mut sim = Simulation::start(built);
        sim.ship_mut()
            .set_state(s.time_s, &s.state)
            .map_err(|e| format!("ship state: {e}"))?;
        sim.ship_mut()
            .set_external_force(s.external_force)
            .map_err(|e| format!("ship state: {e}"))?;
        sim.ship_mut()
            .set_surge_forces(core.values.surge_forces())
            .map_err(|e| format!("ship state: {e}"))?;
        sim.ship_mut()
            .set_roll_damping_ratio(core.values.roll_damping_ratio())
            .map_err(|e| format!("ship state: {e}"))?;
        // The ship's commands are the inputs' (every set and every step passes them on).
        sim.set_pitch_commands(&core.values.pitch_commands())
            .map_err(|e| format!("ship state: {e}"))?;
        sim.ship_mut()
            .set_held_pitch_commands(&s.held_pitch_commands)
            .map_err(|e| format!("ship state: {e}"))?;
        core.simulation = Some(sim);
    }
    Ok(core)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a64_reference_values() {
        // Published FNV-1a 64 test vectors.
        assert_eq!(fnv1a64(b""), 0xcbf29ce484222325);
        assert_eq!(fnv1a64(b"a"), 0xaf63dc4c8601ec8c);
        assert_eq!(fnv1a64(b"foobar"), 0x85944171f73967e8);
    }
}
