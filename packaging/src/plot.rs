//! A hand-written SVG of the default run: wave elevation at midship, heave and pitch
//! against time, one panel each with its own vertical scale (no plotting dependency).

use foilhull_tests::scenario::Trajectory;
use std::fmt::Write;

const WIDTH: f64 = 1000.0;
const PANEL_HEIGHT: f64 = 180.0;
const LEFT: f64 = 80.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 30.0;
const GAP: f64 = 40.0;

/// The panels: output name, scale to the plotted unit, label.
const PANELS: [(&str, f64, &str); 3] = [
    ("wave.elevation", 1.0, "wave elevation at midship [m]"),
    ("ship.heave", 1.0, "heave of G, up [m]"),
    (
        "ship.pitch",
        180.0 / std::f64::consts::PI,
        "pitch, bow down [deg]",
    ),
];

/// Largest absolute value, rounded up to a tidy axis limit.
fn axis_limit(values: &[f64]) -> f64 {
    let m = values.iter().fold(
        0.0_f64,
        |m, v| if v.is_finite() { m.max(v.abs()) } else { m },
    );
    if m <= 0.0 {
        return 1.0;
    }
    let decade = 10f64.powf(m.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|k| k * decade)
        .find(|&l| l >= m)
        .unwrap_or(10.0 * decade)
}

/// The SVG document.
pub fn svg(t: &Trajectory) -> String {
    let height = TOP + PANELS.len() as f64 * (PANEL_HEIGHT + GAP) + 20.0;
    let t_end = t.time.last().copied().unwrap_or(1.0).max(1e-9);
    let plot_w = WIDTH - LEFT - RIGHT;
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{height}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{LEFT}" y="18" font-size="14">FoilHull default scenario through the packaged FMU (time [s])</text>"#
    );
    for (k, (name, scale, label)) in PANELS.iter().enumerate() {
        let y0 = TOP + k as f64 * (PANEL_HEIGHT + GAP);
        let mid = y0 + PANEL_HEIGHT / 2.0;
        let _ = writeln!(
            s,
            r##"<rect x="{LEFT}" y="{y0}" width="{plot_w}" height="{PANEL_HEIGHT}" fill="none" stroke="#888"/>"##
        );
        let _ = writeln!(s, r#"<text x="{LEFT}" y="{}">{label}</text>"#, y0 - 4.0);
        let Some(column) = t.column(name) else {
            let _ = writeln!(
                s,
                r#"<text x="{}" y="{mid}">{name}: not an output</text>"#,
                LEFT + 10.0
            );
            continue;
        };
        let values: Vec<f64> = column.iter().map(|v| v * scale).collect();
        let limit = axis_limit(&values);
        let y_of = |v: f64| mid - v / limit * PANEL_HEIGHT / 2.0;
        for (v, anchor) in [(limit, limit), (0.0, 0.0), (-limit, -limit)] {
            let _ = writeln!(
                s,
                r#"<text x="{}" y="{}" text-anchor="end">{anchor}</text>"#,
                LEFT - 6.0,
                y_of(v) + 4.0
            );
        }
        let _ = writeln!(
            s,
            r##"<line x1="{LEFT}" y1="{mid}" x2="{}" y2="{mid}" stroke="#ccc"/>"##,
            LEFT + plot_w
        );
        let mut points = String::new();
        for (ti, v) in t.time.iter().zip(&values) {
            if v.is_finite() {
                let _ = write!(points, "{:.1},{:.1} ", LEFT + ti / t_end * plot_w, y_of(*v));
            }
        }
        let _ = writeln!(
            s,
            r##"<polyline fill="none" stroke="#1f4e9c" stroke-width="0.8" points="{points}"/>"##
        );
        for i in 0..=6 {
            let tt = t_end * i as f64 / 6.0;
            let _ = writeln!(
                s,
                r#"<text x="{}" y="{}" text-anchor="middle">{tt:.0}</text>"#,
                LEFT + tt / t_end * plot_w,
                y0 + PANEL_HEIGHT + 14.0
            );
        }
    }
    s.push_str("</svg>\n");
    s
}
