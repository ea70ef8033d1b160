//! Bad hull data is an error naming the section and the parameter; exports are well formed.

use foilhull_model::hull::{Hull, MassProperties, Section};
use std::f64::consts::PI;

fn mass() -> MassProperties {
    MassProperties {
        mass_kg: 1.0e5,
        xg_m: 0.0,
        zg_m: -0.5,
        rxx_m: 1.0,
        ryy_m: 5.0,
        rzz_m: 5.0,
    }
}

fn sections() -> Vec<Section> {
    (0..9)
        .map(|i| Section {
            x_m: -8.0 + 2.0 * i as f64,
            beam_m: if i == 0 || i == 8 { 0.0 } else { 4.0 },
            draft_m: 2.0,
            area_coefficient: PI / 4.0,
        })
        .collect()
}

fn error_of(edit: impl Fn(&mut Vec<Section>, &mut MassProperties)) -> String {
    let (mut s, mut m) = (sections(), mass());
    edit(&mut s, &mut m);
    Hull::from_sections("test", 16.0, s, m)
        .unwrap_err()
        .to_string()
}

#[test]
fn a_valid_hull_with_pointed_ends_is_accepted() {
    let hull = Hull::from_sections("test", 16.0, sections(), mass()).unwrap();
    assert!(hull.sections[0].is_degenerate() && hull.sections[0].area_m2() == 0.0);
    assert!(
        hull.sections[0].lewis().is_err(),
        "no Lewis form at a zero-beam end"
    );
    // Zero draft at an end is allowed too.
    let mut s = sections();
    s[8].beam_m = 4.0;
    s[8].draft_m = 0.0;
    assert!(Hull::from_sections("test", 16.0, s, mass()).is_ok());
}

#[test]
fn bad_sections_name_index_and_parameter() {
    let cases: Vec<(String, &str)> = vec![
        (error_of(|s, _| s[3].beam_m = f64::NAN), "section[3].beam_m"),
        (error_of(|s, _| s[4].draft_m = -1.0), "section[4].draft_m"),
        (error_of(|s, _| s[2].x_m = f64::INFINITY), "section[2].x_m"),
        (error_of(|s, _| s[5].x_m = s[4].x_m), "section[5].x_m"),
        (
            error_of(|s, _| s[7].area_coefficient = 0.2),
            "section[7].area_coefficient",
        ),
        (
            error_of(|s, _| s[6].area_coefficient = 1.05),
            "section[6].area_coefficient",
        ),
        (
            error_of(|s, _| s[1].area_coefficient = f64::NAN),
            "section[1].area_coefficient",
        ),
        (error_of(|_, m| m.mass_kg = -1.0), "mass.mass_kg"),
        (error_of(|_, m| m.rxx_m = 0.0), "mass.rxx_m"),
        (error_of(|_, m| m.zg_m = f64::NAN), "mass.zg_m"),
        (error_of(|s, _| s.truncate(1)), "hull.sections"),
        (
            error_of(|s, _| s.iter_mut().for_each(|x| x.beam_m = 0.0)),
            "hull.sections",
        ),
    ];
    for (message, name) in cases {
        println!("{message}");
        assert!(message.contains(name), "{message} should name {name}");
    }
    let e = Hull::from_sections("test", -16.0, sections(), mass()).unwrap_err();
    assert!(e.to_string().contains("hull.length_m"));
}

#[test]
fn validate_catches_an_edited_hull() {
    let mut hull = Hull::default_ship().unwrap();
    assert!(hull.validate().is_ok());
    hull.sections[7].area_coefficient = 0.1;
    let e = hull.validate().unwrap_err().to_string();
    assert!(e.contains("section[7].area_coefficient"), "{e}");
}

#[test]
fn exports_list_every_station() {
    let hull = Hull::default_ship().unwrap();
    let n = hull.sections.len();
    let csv = hull.section_table_csv();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "x_m,beam_m,draft_m,sigma,area_m2,a1,a3");
    assert_eq!(lines.len(), n + 1);
    for (line, s) in lines[1..].iter().zip(&hull.sections) {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), 7);
        let x: f64 = fields[0].parse().unwrap();
        let area: f64 = fields[4].parse().unwrap();
        assert!((x - s.x_m).abs() < 1e-6);
        // Area of the Lewis form = sigma b T.
        assert!((area - s.area_coefficient * s.beam_m * s.draft_m).abs() < 1e-6);
    }
    let points = 9;
    let table = hull.offset_table(points).unwrap();
    assert!(table.contains(&hull.name) && table.contains("length 50.0000 m"));
    let stations = table.lines().filter(|l| l.starts_with("station ")).count();
    assert_eq!(stations, n);
    // Midship-ish station: first point on the keel at -T, last on the waterline at b/2.
    let body: Vec<&str> = table.lines().filter(|l| !l.starts_with('#')).collect();
    let k = n / 2;
    let block = &body[k * (points + 1)..(k + 1) * (points + 1)];
    assert!(block[0].starts_with(&format!("station {k} ")));
    let parse = |l: &str| -> (f64, f64) {
        let v: Vec<f64> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
        (v[0], v[1])
    };
    let keel = parse(block[1]);
    let wl = parse(block[points]);
    let s = hull.sections[k];
    assert!(keel.0.abs() < 1e-6 && (keel.1 + s.draft_m).abs() < 1e-6);
    assert!((wl.0 - 0.5 * s.beam_m).abs() < 1e-6 && wl.1.abs() < 1e-6);
    assert!(hull.offset_table(1).is_err());
}
