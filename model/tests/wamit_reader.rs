//! WAMIT reader on a hand-made snippet (tests/data/wamit/snippet/box.*): dimensional values,
//! ordering, heading mirroring, A_inf, and one error test per kind of corrupt file.

use foilhull_model::wamit::{read_database, read_database_with_report};
use foilhull_model::water::Water;
use foilhull_model::ModelError;
use num_complex::Complex64;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

fn snippet_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/wamit/snippet")
}

fn snippet(ext: &str) -> String {
    std::fs::read_to_string(snippet_dir().join(format!("box{ext}"))).unwrap()
}

/// Writes a copy of the snippet with the texts of some files replaced, returns its prefix.
fn variant(name: &str, replace: &[(&str, String)]) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("wamit_{name}"));
    std::fs::create_dir_all(&dir).unwrap();
    for ext in [".1", ".3", ".hst"] {
        let text = replace
            .iter()
            .find(|(e, _)| *e == ext)
            .map(|(_, t)| t.clone())
            .unwrap_or_else(|| snippet(ext));
        std::fs::write(dir.join(format!("box{ext}")), text).unwrap();
    }
    dir.join("box")
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

const RHO: f64 = 1025.0;
const ULEN: f64 = 2.0;

#[test]
fn snippet_is_dimensionalised_with_rho_g_and_ulen() {
    let water = Water::default();
    let g = water.gravity_m_s2;
    let (db, report) = read_database_with_report(&snippet_dir().join("box"), &water, ULEN).unwrap();
    // Periods 2 pi and pi s -> omega 1 and 2 rad/s, ascending.
    assert_eq!(db.omega.len(), 2);
    assert!(rel(db.omega[0], 1.0) < 1e-6 && rel(db.omega[1], 2.0) < 1e-6);
    // Period pi: A33 = 1.25 rho L^3, B33 = 0.75 rho w L^3, A35 = 0.12 rho L^4, A55 = 4.5 rho L^5.
    let (a, b) = (&db.added_mass[1], &db.damping[1]);
    assert!(rel(a[(2, 2)], 1.25 * RHO * 8.0) < 1e-9);
    assert!(rel(b[(2, 2)], 0.75 * RHO * db.omega[1] * 8.0) < 1e-9);
    assert!(rel(a[(2, 4)], 0.12 * RHO * 16.0) < 1e-9);
    assert!(rel(b[(4, 2)], 0.02 * RHO * db.omega[1] * 16.0) < 1e-9);
    assert!(rel(a[(4, 4)], 4.5 * RHO * 32.0) < 1e-9);
    // Absent pairs are zero.
    assert_eq!(a[(0, 0)], 0.0);
    // A_inf from PER = 0, A(0) from PER = -1.
    assert!(report.added_mass_infinite_from_file);
    assert!(rel(db.added_mass_infinite[(2, 2)], 1.0 * RHO * 8.0) < 1e-9);
    assert!(rel(report.added_mass_zero.unwrap()[(4, 4)], 9.0 * RHO * 32.0) < 1e-9);
    // Hydrostatics: C33 = 2 rho g L^2, C35 = -0.5 rho g L^3, C55 = 40 rho g L^4.
    let c = &db.hydrostatics;
    assert!(rel(c[(2, 2)], 2.0 * RHO * g * 4.0) < 1e-12);
    assert!(rel(c[(2, 4)], -0.5 * RHO * g * 8.0) < 1e-12);
    assert!(rel(c[(4, 4)], 40.0 * RHO * g * 16.0) < 1e-12);
    // Excitation: X = (Re + i Im) rho g L^m, m = 2 forces, 3 moments (period 2 pi, beta 180).
    let k180 = db
        .headings
        .iter()
        .position(|&h| (h - PI).abs() < 1e-12)
        .unwrap();
    let x = &db.excitation[k180][0];
    assert!((x[2] - Complex64::new(3.0 + 1.8, -1.5 + 1.8) * RHO * g * 4.0).norm() < 1e-6);
    assert!((x[4] - Complex64::new(5.0 + 1.8, -2.5 + 1.8) * RHO * g * 8.0).norm() < 1e-6);
    assert_eq!(db.excitation_speed, 0.0);
}

#[test]
fn headings_in_zero_to_pi_are_mirrored_by_port_starboard_symmetry() {
    let (db, report) =
        read_database_with_report(&snippet_dir().join("box"), &Water::default(), ULEN).unwrap();
    assert!(report.headings_mirrored);
    assert!(db.source.contains("mirrored"), "{}", db.source);
    let deg: Vec<f64> = db.headings.iter().map(|h| h.to_degrees()).collect();
    assert_eq!(deg.len(), 4);
    for (d, e) in deg.iter().zip([0.0, 90.0, 180.0, 270.0]) {
        assert!((d - e).abs() < 1e-9, "{deg:?}");
    }
    // Waves to starboard (270) = mirror of waves to port (90): sway, roll, yaw change sign.
    for f in 0..db.excitation_omega.len() {
        let (p, s) = (&db.excitation[1][f], &db.excitation[3][f]);
        for (m, sign) in [1.0, -1.0, 1.0, -1.0, 1.0, -1.0].into_iter().enumerate() {
            assert!((s[m] - p[m] * sign).norm() < 1e-9);
        }
    }
    // Interpolation half-way between 90 and 270 through 180 is continuous.
    let x = db.excitation_at(db.excitation_omega[0], PI);
    assert!((x - db.excitation[2][0]).norm() < 1e-9);
}

#[test]
fn without_infinite_frequency_lines_a_inf_is_the_highest_frequency_value() {
    let text: String = snippet(".1")
        .lines()
        .filter(|l| !l.trim_start().starts_with("0.000000e+00"))
        .map(|l| format!("{l}\n"))
        .collect();
    let prefix = variant("no_ainf", &[(".1", text)]);
    let (db, report) = read_database_with_report(&prefix, &Water::default(), ULEN).unwrap();
    assert!(!report.added_mass_infinite_from_file);
    assert!(db.source.contains("A_inf = A at the highest frequency"));
    assert_eq!(db.added_mass_infinite, db.added_mass[1]);
}

/// Runs the reader on a corrupted copy and returns (path, line, problem) of the file error.
fn file_error(name: &str, ext: &str, text: String) -> (String, Option<usize>, String) {
    let prefix = variant(name, &[(ext, text)]);
    match read_database(&prefix, &Water::default(), ULEN) {
        Err(ModelError::File {
            path,
            line,
            problem,
        }) => {
            assert!(path.ends_with(&format!("box{ext}")), "path {path}");
            (path, line, problem)
        }
        other => panic!("{name}: expected a file error, got {other:?}"),
    }
}

fn replace_line(text: &str, line: usize, new: &str) -> String {
    text.lines()
        .enumerate()
        .map(|(k, l)| {
            if k + 1 == line {
                new.to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn wrong_column_count_names_the_line() {
    let text = replace_line(&snippet(".1"), 10, "6.283185e+00 3 5 1.000000e-01");
    let (_, line, problem) = file_error("columns", ".1", text);
    assert_eq!(line, Some(10));
    assert!(problem.contains("4 columns"), "{problem}");
    let text = replace_line(&snippet(".3"), 3, "6.283185e+00 0.0 3 1.0 0.0 1.0");
    let (_, line, problem) = file_error("columns3", ".3", text);
    assert_eq!(line, Some(3));
    assert!(problem.contains("6 columns"), "{problem}");
}

#[test]
fn non_numeric_and_nan_fields_are_errors() {
    let text = replace_line(&snippet(".1"), 12, "6.283185e+00 5 5 5.0O0000e+00 2.5e-01");
    let (_, line, problem) = file_error("nonnumeric", ".1", text);
    assert_eq!(line, Some(12));
    assert!(
        problem.contains("column 4") && problem.contains("not a number"),
        "{problem}"
    );
    let text = replace_line(&snippet(".hst"), 2, "3 5 NaN");
    let (_, line, problem) = file_error("nan", ".hst", text);
    assert_eq!(line, Some(2));
    assert!(problem.contains("not a finite number"), "{problem}");
    let text = replace_line(&snippet(".3"), 5, "6.283185e+00 0.0 5 1.0 0.0 inf 0.0");
    let (_, line, _) = file_error("inf", ".3", text);
    assert_eq!(line, Some(5));
    // |X| and phase that contradict Re and Im (here the sign of Im was lost).
    let text = replace_line(
        &snippet(".3"),
        4,
        "6.283185e+00 0.000000 4 4.472136e+00 -26.565 4.000000e+00 2.000000e+00",
    );
    let (_, line, problem) = file_error("polar", ".3", text);
    assert_eq!(line, Some(4));
    assert!(problem.contains("disagree"), "{problem}");
}

#[test]
fn missing_entries_and_incomplete_grids_are_errors() {
    // (5, 5) at period pi removed.
    let text = replace_line(&snippet(".1"), 16, "");
    let (_, line, problem) = file_error("missing_pair", ".1", text);
    assert!(problem.contains("missing entry (5, 5)"), "{problem}");
    assert_eq!(line, Some(13), "first line of the period-pi block");
    // Heading 90 at period pi removed from the .3 file.
    let text: String = snippet(".3")
        .lines()
        .filter(|l| !(l.starts_with("3.141593e+00 90.000000")))
        .map(|l| format!("{l}\n"))
        .collect();
    let (_, _, problem) = file_error("missing_heading", ".3", text);
    assert!(problem.contains("inconsistent frequency sets"), "{problem}");
    // One mode missing in one (period, heading) group.
    let text = replace_line(&snippet(".3"), 30, "");
    let (_, _, problem) = file_error("missing_mode", ".3", text);
    assert!(problem.contains("mode 6"), "{problem}");
    // Duplicate entry.
    let text = format!("{}3 3 1.0\n", snippet(".hst"));
    let (_, line, problem) = file_error("duplicate", ".hst", text);
    assert_eq!(line, Some(6));
    assert!(problem.contains("duplicate"), "{problem}");
    // Mode outside 1..6 and a negative period.
    let text = replace_line(&snippet(".1"), 9, "6.283185e+00 7 3 1.5 0.5");
    let (_, line, problem) = file_error("mode7", ".1", text);
    assert_eq!(line, Some(9));
    assert!(problem.contains("I = 7"), "{problem}");
    let text = replace_line(&snippet(".1"), 9, "-2.0 3 3 1.5 0.5");
    let (_, _, problem) = file_error("negative_period", ".1", text);
    assert!(problem.contains("PER = -2"), "{problem}");
}

#[test]
fn truncated_and_missing_files_are_errors() {
    // Only one finite period left.
    let text: String = snippet(".1")
        .lines()
        .take(12)
        .map(|l| format!("{l}\n"))
        .collect();
    let (_, line, problem) = file_error("one_period", ".1", text);
    assert_eq!(line, None);
    assert!(problem.contains("at least two finite periods"), "{problem}");
    let (_, _, problem) = file_error("empty", ".hst", String::new());
    assert!(problem.contains("no data"), "{problem}");
    // A missing .hst file.
    let prefix = variant("missing_file", &[]);
    std::fs::remove_file(prefix.with_extension("hst")).unwrap();
    match read_database(&prefix, &Water::default(), ULEN) {
        Err(ModelError::File { path, line, .. }) => {
            assert!(path.ends_with("box.hst"), "{path}");
            assert_eq!(line, None);
        }
        other => panic!("expected a file error, got {other:?}"),
    }
    assert!(read_database(&snippet_dir().join("box"), &Water::default(), 0.0).is_err());
}
