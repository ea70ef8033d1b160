//! The default scenario through the FMU's C API: the model description's start values
//! (the embedded default: the core seed's ship at 10.6 kn, head seas, Bretschneider Hs 5 m,
//! Tp 11 s), fixed communication steps, every Real output recorded, and the statistics a
//! naval architect reads off a seakeeping run.

use crate::importer::{Fmu, ImportError, Instance};
use std::time::{Duration, Instant};

/// A recorded run: `time` and one column per output, in model-description order.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub names: Vec<String>,
    pub time: Vec<f64>,
    pub columns: Vec<Vec<f64>>,
    /// fmi2Instantiate + setup + initialisation.
    pub init_wall: Duration,
    /// The stepping loop (with the output reads).
    pub step_wall: Duration,
    /// Every Real calculated parameter after initialisation (name, value).
    pub calculated: Vec<(String, f64)>,
}

impl Trajectory {
    /// The column of an output name.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// CSV text: a header `time,<names>` and one row per communication point.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("time");
        for n in &self.names {
            out.push(',');
            out.push_str(n);
        }
        out.push('\n');
        for (i, t) in self.time.iter().enumerate() {
            out.push_str(&format!("{t}"));
            for c in &self.columns {
                out.push_str(&format!(",{:e}", c[i]));
            }
            out.push('\n');
        }
        out
    }
}

/// Mean, rms about the mean, and largest absolute value of a signal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignalStats {
    pub mean: f64,
    pub rms: f64,
    pub max_abs: f64,
}

impl SignalStats {
    pub fn of(x: &[f64]) -> SignalStats {
        let n = x.len().max(1) as f64;
        let mean = x.iter().sum::<f64>() / n;
        let rms = (x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n).sqrt();
        let max_abs = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        SignalStats { mean, rms, max_abs }
    }

    /// Significant double amplitude 4 sigma (a narrow-band Gaussian response's H1/3).
    pub fn significant(&self) -> f64 {
        4.0 * self.rms
    }
}

/// Instantiates `fmu`, initialises it with its start values and a stop time of `duration_s`,
/// and steps it with `step_s`, reading every Real output after initialisation and after
/// every step. `configure` may set parameters before initialisation.
pub fn run(
    fmu: &Fmu,
    duration_s: f64,
    step_s: f64,
    echo_log: bool,
    configure: impl FnOnce(&mut Instance<'_>) -> Result<(), ImportError>,
) -> Result<Trajectory, ImportError> {
    let outputs: Vec<(String, u32)> = fmu
        .description()
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.kind == crate::VarKind::Real)
        .map(|v| (v.name.clone(), v.value_reference))
        .collect();
    let vrs: Vec<u32> = outputs.iter().map(|(_, vr)| *vr).collect();
    let started = Instant::now();
    let mut instance = fmu.instantiate("default_scenario", false, echo_log)?;
    configure(&mut instance)?;
    instance.initialize(0.0, Some(duration_s))?;
    let init_wall = started.elapsed();
    let mut calculated = Vec::new();
    for v in fmu.description().variables.iter() {
        if v.causality == "calculatedParameter" && v.kind == crate::VarKind::Real {
            calculated.push((v.name.clone(), instance.get_real(&[v.value_reference])?[0]));
        }
    }
    let steps = (duration_s / step_s).round() as usize;
    let mut time = Vec::with_capacity(steps + 1);
    let mut columns = vec![Vec::with_capacity(steps + 1); vrs.len()];
    let mut record = |t: f64, values: Vec<f64>| {
        time.push(t);
        for (c, v) in columns.iter_mut().zip(values) {
            c.push(v);
        }
    };
    record(0.0, instance.get_real(&vrs)?);
    let stepping = Instant::now();
    for i in 0..steps {
        let t = i as f64 * step_s;
        instance.do_step(t, step_s)?;
        record((i + 1) as f64 * step_s, instance.get_real(&vrs)?);
    }
    let step_wall = stepping.elapsed();
    instance.terminate()?;
    Ok(Trajectory {
        names: outputs.into_iter().map(|(n, _)| n).collect(),
        time,
        columns,
        init_wall,
        step_wall,
        calculated,
    })
}
