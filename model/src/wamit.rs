//! Reader of hydrodynamic databases in WAMIT format (.1, .3, .hst), as WAMIT, Capytaine and
//! NEMOH export them, into a zero-speed `HydroDatabase`.
//!
//! Files (WAMIT v7 manual, ch. 4; notes section 3), one record per line, blank lines skipped:
//! - `.1`: `PER I J Abar Bbar`; PER = 0 is the infinite frequency and PER = -1 the zero
//!   frequency, both with `Abar` only. A = Abar rho L^k, B = Bbar rho w L^k, k = 3 (both
//!   translations), 4 (mixed), 5 (both rotations).
//! - `.3`: `PER BETA I |X| phase Re Im`; X = (Re + i Im) rho g A L^m per unit wave amplitude
//!   A = 1, m = 2 (forces), 3 (moments). BETA is the wave heading in degrees.
//! - `.hst`: `I J Cbar`; C = Cbar rho g L^k, k = 2, 3, 4.
//!
//! L is WAMIT's ULEN (Capytaine writes ULEN = 1). The first column is read as the wave period
//! in seconds (WAMIT's default output, and what Capytaine always writes; files written with a
//! frequency first column are not supported).
//!
//! Conventions: WAMIT's I, J are (force, motion): A[(I-1, J-1)]. Capytaine 3.0 writes the
//! transpose (I = radiating dof), which is immaterial at zero speed where A and B are
//! symmetric. Complex amplitudes are e^{+i w t} with the phase referred to the incident wave
//! elevation at the origin (WAMIT; Capytaine's writer conjugates its e^{-i w t} results), the
//! database's own convention, so X is taken as is. Matrices are about the rotation centre of
//! the BEM run, which must be the centre of gravity (the Capytaine script sets it so).
//!
//! A coefficient pair (I, J) or an excitation mode missing from every period is zero (WAMIT
//! omits coefficients that vanish by symmetry); one missing at some periods only, a duplicate,
//! a wrong column count, a non-numeric or non-finite field, an incomplete period x heading grid
//! or a missing file is a `ModelError::File` naming the file, the line and the problem.
//!
//! Headings all in [0, 180] deg are mirrored to (180, 360) deg by port-starboard symmetry of
//! the hull: X_j(2 pi - beta) = s_j X_j(beta), s = (+, -, +, -, +, -) for surge .. yaw; the
//! database's `source` says so. Without PER = 0 lines, A_inf is taken as A at the highest
//! frequency (said in `source` and in `WamitReport`); the radiation module may re-estimate it.

use crate::error::{positive, ModelError, Result};
use crate::hydrodynamics::HydroDatabase;
use crate::water::Water;
use nalgebra::{Matrix6, Vector6};
use num_complex::Complex64;
use std::f64::consts::{PI, TAU};
use std::path::Path;

/// What the reader had to decide about a database.
#[derive(Debug, Clone, PartialEq)]
pub struct WamitReport {
    /// A_inf came from PER = 0 lines (false: copied from the highest frequency).
    pub added_mass_infinite_from_file: bool,
    /// Zero-frequency added mass (PER = -1 lines), if the file has it.
    pub added_mass_zero: Option<Matrix6<f64>>,
    /// Headings were mirrored from [0, pi] to (pi, 2 pi) by port-starboard symmetry.
    pub headings_mirrored: bool,
}

/// Radiation coefficients of a `.1` file, dimensional, frequencies ascending.
#[derive(Debug, Clone, PartialEq)]
pub struct RadiationTable {
    pub omega: Vec<f64>,
    pub added_mass: Vec<Matrix6<f64>>,
    pub damping: Vec<Matrix6<f64>>,
    pub added_mass_infinite: Option<Matrix6<f64>>,
    pub added_mass_zero: Option<Matrix6<f64>>,
}

/// Excitation of a `.3` file, dimensional, per unit wave amplitude: `[heading][frequency]`,
/// headings (rad) ascending in [0, 2 pi) as given in the file (not mirrored).
#[derive(Debug, Clone, PartialEq)]
pub struct ExcitationTable {
    pub omega: Vec<f64>,
    pub headings: Vec<f64>,
    pub excitation: Vec<Vec<Vector6<Complex64>>>,
}

/// Reads `prefix.1`, `prefix.3` and `prefix.hst` (e.g. `dir/ship` -> `dir/ship.1`) with the
/// reference length `ulen_m` (1 for Capytaine) and the water's density and gravity.
pub fn read_database(prefix: &Path, water: &Water, ulen_m: f64) -> Result<HydroDatabase> {
    read_database_with_report(prefix, water, ulen_m).map(|(db, _)| db)
}

/// As `read_database`, also telling how A_inf and the headings were obtained.
pub fn read_database_with_report(
    prefix: &Path,
    water: &Water,
    ulen_m: f64,
) -> Result<(HydroDatabase, WamitReport)> {
    positive("wamit.ulen", ulen_m)?;
    positive("water.density", water.density_kg_m3)?;
    positive("water.gravity", water.gravity_m_s2)?;
    let path_with = |ext: &str| {
        let mut s = prefix.as_os_str().to_owned();
        s.push(ext);
        std::path::PathBuf::from(s)
    };
    let (p1, p3, phst) = (path_with(".1"), path_with(".3"), path_with(".hst"));
    let radiation = parse_radiation(&read_text(&p1)?, &p1.display().to_string(), water, ulen_m)?;
    let excitation = parse_excitation(&read_text(&p3)?, &p3.display().to_string(), water, ulen_m)?;
    let hydrostatics = parse_hydrostatics(
        &read_text(&phst)?,
        &phst.display().to_string(),
        water,
        ulen_m,
    )?;

    let (headings, table, mirrored) = mirror_headings(&excitation);
    let from_file = radiation.added_mass_infinite.is_some();
    let a_inf = radiation
        .added_mass_infinite
        .unwrap_or_else(|| radiation.added_mass[radiation.added_mass.len() - 1]);
    let mut source = format!("WAMIT database {} (ULEN = {ulen_m} m", prefix.display());
    if mirrored {
        source.push_str("; headings mirrored from [0, 180] deg by port-starboard symmetry");
    }
    if !from_file {
        source.push_str("; no PER = 0 lines: A_inf = A at the highest frequency");
    }
    source.push(')');
    let db = HydroDatabase {
        source,
        omega: radiation.omega,
        added_mass: radiation.added_mass,
        damping: radiation.damping,
        added_mass_infinite: a_inf,
        hydrostatics,
        headings,
        excitation_omega: excitation.omega,
        excitation: table,
        excitation_speed: 0.0,
    };
    db.validate()?;
    let report = WamitReport {
        added_mass_infinite_from_file: from_file,
        added_mass_zero: radiation.added_mass_zero,
        headings_mirrored: mirrored,
    };
    Ok((db, report))
}

fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|e| ModelError::File {
        path: path.display().to_string(),
        line: None,
        problem: format!("cannot read: {e}"),
    })
}

fn file_error(path: &str, line: Option<usize>, problem: String) -> ModelError {
    ModelError::File {
        path: path.to_string(),
        line,
        problem,
    }
}

/// Numeric records of a file: (1-based line number, fields), blank lines skipped.
fn records(text: &str, path: &str) -> Result<Vec<(usize, Vec<f64>)>> {
    let mut out = Vec::new();
    for (k, raw) in text.lines().enumerate() {
        let line = k + 1;
        if raw.trim().is_empty() {
            continue;
        }
        let fields = raw
            .split_whitespace()
            .enumerate()
            .map(|(c, t)| match t.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => Err(file_error(
                    path,
                    Some(line),
                    format!("column {}: '{t}' is not a finite number", c + 1),
                )),
                Err(_) => Err(file_error(
                    path,
                    Some(line),
                    format!("column {}: '{t}' is not a number", c + 1),
                )),
            })
            .collect::<Result<Vec<f64>>>()?;
        out.push((line, fields));
    }
    if out.is_empty() {
        return Err(file_error(path, None, "file has no data".into()));
    }
    Ok(out)
}

fn expect_columns(
    path: &str,
    line: usize,
    fields: &[f64],
    allowed: &[usize],
    what: &str,
) -> Result<()> {
    if allowed.contains(&fields.len()) {
        Ok(())
    } else {
        Err(file_error(
            path,
            Some(line),
            format!("expected {what}, found {} columns", fields.len()),
        ))
    }
}

/// A WAMIT mode index 1..6 as a 0-based dof.
fn mode_index(path: &str, line: usize, value: f64, column: &str) -> Result<usize> {
    if value.fract() == 0.0 && (1.0..=6.0).contains(&value) {
        Ok(value as usize - 1)
    } else {
        Err(file_error(
            path,
            Some(line),
            format!("{column} = {value} is not a rigid-body mode 1..6"),
        ))
    }
}

/// Exponent of ULEN of a 6x6 coefficient: `base` for two translations, +1 per rotation.
fn length_power(i: usize, j: usize, base: i32) -> i32 {
    base + i32::from(i >= 3) + i32::from(j >= 3)
}

/// Coefficients of one period: which (i, j) entries were set, and where.
struct PeriodBlock {
    period: f64,
    first_line: usize,
    a: Matrix6<f64>,
    b: Matrix6<f64>,
    set: [[bool; 6]; 6],
}

fn block_for(blocks: &mut Vec<PeriodBlock>, period: f64, line: usize) -> &mut PeriodBlock {
    let k = match blocks.iter().position(|b| b.period == period) {
        Some(k) => k,
        None => {
            blocks.push(PeriodBlock {
                period,
                first_line: line,
                a: Matrix6::zeros(),
                b: Matrix6::zeros(),
                set: [[false; 6]; 6],
            });
            blocks.len() - 1
        }
    };
    &mut blocks[k]
}

fn describe_period(period: f64) -> String {
    if period == 0.0 {
        "PER = 0 (infinite frequency)".into()
    } else if period == -1.0 {
        "PER = -1 (zero frequency)".into()
    } else {
        format!("period {period} s")
    }
}

/// Parses the text of a `.1` file (`path` names it in errors).
pub fn parse_radiation(
    text: &str,
    path: &str,
    water: &Water,
    ulen_m: f64,
) -> Result<RadiationTable> {
    let rho = water.density_kg_m3;
    let mut blocks: Vec<PeriodBlock> = Vec::new();
    for (line, f) in records(text, path)? {
        expect_columns(path, line, &f, &[4, 5], "PER I J Abar [Bbar]")?;
        let period = f[0];
        let special = period == 0.0 || period == -1.0;
        if !special && !(period > 0.0) {
            return Err(file_error(
                path,
                Some(line),
                format!(
                    "PER = {period}: must be > 0, 0 (infinite frequency) or -1 (zero frequency)"
                ),
            ));
        }
        if !special && f.len() != 5 {
            return Err(file_error(
                path,
                Some(line),
                format!("expected PER I J Abar Bbar at period {period} s, found 4 columns"),
            ));
        }
        let i = mode_index(path, line, f[1], "I")?;
        let j = mode_index(path, line, f[2], "J")?;
        let scale = rho * ulen_m.powi(length_power(i, j, 3));
        let block = block_for(&mut blocks, period, line);
        if block.set[i][j] {
            return Err(file_error(
                path,
                Some(line),
                format!(
                    "duplicate entry ({}, {}) at {}",
                    i + 1,
                    j + 1,
                    describe_period(period)
                ),
            ));
        }
        block.set[i][j] = true;
        block.a[(i, j)] = f[3] * scale;
        if !special {
            // Bbar = B / (rho w L^k), w = 2 pi / PER.
            block.b[(i, j)] = f[4] * scale * TAU / period;
        }
    }
    check_same_entries(&blocks, path)?;
    let take = |p: f64, blocks: &[PeriodBlock]| blocks.iter().find(|b| b.period == p).map(|b| b.a);
    let added_mass_infinite = take(0.0, &blocks);
    let added_mass_zero = take(-1.0, &blocks);
    let mut finite: Vec<&PeriodBlock> = blocks.iter().filter(|b| b.period > 0.0).collect();
    if finite.len() < 2 {
        return Err(file_error(
            path,
            None,
            format!("needs at least two finite periods, found {}", finite.len()),
        ));
    }
    // Ascending frequency = descending period.
    finite.sort_by(|x, y| y.period.total_cmp(&x.period));
    Ok(RadiationTable {
        omega: finite.iter().map(|b| TAU / b.period).collect(),
        added_mass: finite.iter().map(|b| b.a).collect(),
        damping: finite.iter().map(|b| b.b).collect(),
        added_mass_infinite,
        added_mass_zero,
    })
}

/// Every period must list the same (i, j) entries as the first one.
fn check_same_entries(blocks: &[PeriodBlock], path: &str) -> Result<()> {
    let Some(reference) = blocks.first() else {
        return Ok(());
    };
    for block in &blocks[1..] {
        for i in 0..6 {
            for j in 0..6 {
                if block.set[i][j] != reference.set[i][j] {
                    let (missing_at, present_at) = if block.set[i][j] {
                        (reference, block)
                    } else {
                        (block, reference)
                    };
                    return Err(file_error(
                        path,
                        Some(missing_at.first_line),
                        format!(
                            "missing entry ({}, {}) at {} (present at {})",
                            i + 1,
                            j + 1,
                            describe_period(missing_at.period),
                            describe_period(present_at.period)
                        ),
                    ));
                }
            }
        }
    }
    Ok(())
}

/// One (period, heading) record group of a `.3` file.
struct ExcitationBlock {
    period: f64,
    heading_deg: f64,
    first_line: usize,
    x: Vector6<Complex64>,
    set: [bool; 6],
}

/// Parses the text of a `.3` file (`path` names it in errors).
pub fn parse_excitation(
    text: &str,
    path: &str,
    water: &Water,
    ulen_m: f64,
) -> Result<ExcitationTable> {
    let rho_g = water.density_kg_m3 * water.gravity_m_s2;
    let mut blocks: Vec<ExcitationBlock> = Vec::new();
    for (line, f) in records(text, path)? {
        expect_columns(path, line, &f, &[7], "PER BETA I |X| phase Re Im")?;
        let (period, heading_deg) = (f[0], f[1]);
        if !(period > 0.0) {
            return Err(file_error(
                path,
                Some(line),
                format!("PER = {period}: excitation needs a finite period > 0"),
            ));
        }
        let i = mode_index(path, line, f[2], "I")?;
        let scale = rho_g * ulen_m.powi(if i < 3 { 2 } else { 3 });
        let k = match blocks
            .iter()
            .position(|b| b.period == period && b.heading_deg == heading_deg)
        {
            Some(k) => k,
            None => {
                blocks.push(ExcitationBlock {
                    period,
                    heading_deg,
                    first_line: line,
                    x: Vector6::zeros(),
                    set: [false; 6],
                });
                blocks.len() - 1
            }
        };
        let block = &mut blocks[k];
        if block.set[i] {
            return Err(file_error(
                path,
                Some(line),
                format!(
                    "duplicate mode {} at period {period} s, heading {heading_deg} deg",
                    i + 1
                ),
            ));
        }
        check_polar_matches_cartesian(path, line, &f)?;
        block.set[i] = true;
        block.x[i] = Complex64::new(f[5], f[6]) * scale;
    }
    // The modes present must be the same everywhere.
    let reference = &blocks[0];
    if let Some(b) = blocks.iter().find(|b| b.set != reference.set) {
        let mode = (0..6).find(|&m| b.set[m] != reference.set[m]).unwrap_or(0);
        return Err(file_error(
            path,
            Some(b.first_line),
            format!(
                "mode {} is {} at period {} s, heading {} deg but not at period {} s, heading {} deg",
                mode + 1,
                if b.set[mode] { "present" } else { "missing" },
                b.period,
                b.heading_deg,
                reference.period,
                reference.heading_deg
            ),
        ));
    }
    // The grid must be complete: every heading at every period.
    let mut periods: Vec<f64> = blocks.iter().map(|b| b.period).collect();
    periods.sort_by(|x, y| y.total_cmp(x));
    periods.dedup();
    let mut headings_deg: Vec<f64> = blocks.iter().map(|b| b.heading_deg).collect();
    headings_deg.sort_by(f64::total_cmp);
    headings_deg.dedup();
    let normalised = |deg: f64| deg.to_radians().rem_euclid(TAU);
    let mut order: Vec<usize> = (0..headings_deg.len()).collect();
    order.sort_by(|&a, &b| normalised(headings_deg[a]).total_cmp(&normalised(headings_deg[b])));
    for w in order.windows(2) {
        if (normalised(headings_deg[w[1]]) - normalised(headings_deg[w[0]])).abs() < 1e-9 {
            return Err(file_error(
                path,
                None,
                format!(
                    "headings {} and {} deg are the same direction",
                    headings_deg[w[0]], headings_deg[w[1]]
                ),
            ));
        }
    }
    let mut excitation = Vec::with_capacity(order.len());
    for &h in &order {
        let mut row = Vec::with_capacity(periods.len());
        for &p in &periods {
            let block = blocks
                .iter()
                .find(|b| b.period == p && b.heading_deg == headings_deg[h])
                .ok_or_else(|| {
                    file_error(
                        path,
                        None,
                        format!(
                            "inconsistent frequency sets: heading {} deg has no period {p} s",
                            headings_deg[h]
                        ),
                    )
                })?;
            row.push(block.x);
        }
        excitation.push(row);
    }
    Ok(ExcitationTable {
        omega: periods.iter().map(|p| TAU / p).collect(),
        headings: order.iter().map(|&h| normalised(headings_deg[h])).collect(),
        excitation,
    })
}

/// The redundant `|X| phase` and `Re Im` columns of a `.3` record must describe the same
/// number (to the printed precision): a mismatch means a corrupt or shifted record.
fn check_polar_matches_cartesian(path: &str, line: usize, f: &[f64]) -> Result<()> {
    let (modulus, phase_deg) = (f[3], f[4]);
    let cartesian = Complex64::new(f[5], f[6]);
    let polar = Complex64::from_polar(modulus, phase_deg.to_radians());
    if modulus < 0.0 || (polar - cartesian).norm() > 1e-3 * modulus.max(cartesian.norm()) + 1e-30 {
        return Err(file_error(
            path,
            Some(line),
            format!(
                "|X| = {modulus}, phase = {phase_deg} deg disagree with Re = {}, Im = {}",
                f[5], f[6]
            ),
        ));
    }
    Ok(())
}

/// Parses the text of a `.hst` file (`path` names it in errors).
pub fn parse_hydrostatics(
    text: &str,
    path: &str,
    water: &Water,
    ulen_m: f64,
) -> Result<Matrix6<f64>> {
    let rho_g = water.density_kg_m3 * water.gravity_m_s2;
    let mut c = Matrix6::zeros();
    let mut set = [[false; 6]; 6];
    for (line, f) in records(text, path)? {
        expect_columns(path, line, &f, &[3], "I J Cbar")?;
        let i = mode_index(path, line, f[0], "I")?;
        let j = mode_index(path, line, f[1], "J")?;
        if set[i][j] {
            return Err(file_error(
                path,
                Some(line),
                format!("duplicate entry ({}, {})", i + 1, j + 1),
            ));
        }
        set[i][j] = true;
        c[(i, j)] = f[2] * rho_g * ulen_m.powi(length_power(i, j, 2));
    }
    Ok(c)
}

/// Port-starboard mirror sign of each mode: surge, heave, pitch keep their sign, sway, roll
/// and yaw change it when y -> -y.
const MIRROR_SIGN: [f64; 6] = [1.0, -1.0, 1.0, -1.0, 1.0, -1.0];

/// Headings (rad, ascending in [0, 2 pi)) and excitation, mirrored to (pi, 2 pi) when all the
/// given headings lie in [0, pi].
fn mirror_headings(table: &ExcitationTable) -> (Vec<f64>, Vec<Vec<Vector6<Complex64>>>, bool) {
    let tol = 1e-9;
    let all_in_half = table.headings.iter().all(|&h| h <= PI + tol);
    let interior: Vec<usize> = (0..table.headings.len())
        .filter(|&k| table.headings[k] > tol && table.headings[k] < PI - tol)
        .collect();
    if !all_in_half || interior.is_empty() {
        return (table.headings.clone(), table.excitation.clone(), false);
    }
    let mut rows: Vec<(f64, Vec<Vector6<Complex64>>)> = table
        .headings
        .iter()
        .copied()
        .zip(table.excitation.iter().cloned())
        .collect();
    for &k in interior.iter().rev() {
        let mirrored = table.excitation[k]
            .iter()
            .map(|x| Vector6::from_fn(|m, _| x[m] * MIRROR_SIGN[m]))
            .collect();
        rows.push((TAU - table.headings[k], mirrored));
    }
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (headings, excitation) = rows.into_iter().unzip();
    (headings, excitation, true)
}
