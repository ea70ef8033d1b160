//! A hand-written SVG of the default run (no plotting dependency: the plotting crates need a
//! font library to lay out their text): the wave elevation at midship, heave and pitch with
//! the wing and without it (the second run in the same sea), and the wing's thrust with its
//! running mean and its angle of attack against time, one panel each with its own vertical
//! scale.

use foilhull_tests::scenario::Trajectory;
use std::fmt::Write;

const WIDTH: f64 = 1000.0;
const PANEL_HEIGHT: f64 = 150.0;
const LEFT: f64 = 80.0;
const RIGHT: f64 = 20.0;
const TOP: f64 = 50.0;
const GAP: f64 = 40.0;
const DEG: f64 = 180.0 / std::f64::consts::PI;
/// The curves' colours: the run with the foils, the run without them, a mean.
const WITH: &str = "#1f4e9c";
const WITHOUT: &str = "#c0392b";
const MEAN: &str = "#27ae60";

/// One curve of a panel: the output, which run, its colour.
struct Curve {
    name: &'static str,
    bare: bool,
    colour: &'static str,
}

/// The panels: label, scale to the plotted unit, curves.
fn panels() -> [(&'static str, f64, Vec<Curve>); 5] {
    let with = |name| Curve {
        name,
        bare: false,
        colour: WITH,
    };
    let without = |name| Curve {
        name,
        bare: true,
        colour: WITHOUT,
    };
    [
        (
            "wave elevation at midship [m]",
            1.0,
            vec![with("wave.elevation")],
        ),
        (
            "heave of G, up [m]: with the wing (blue), without (red)",
            1.0,
            vec![without("ship.heave"), with("ship.heave")],
        ),
        (
            "pitch, bow down [deg]: with the wing (blue), without (red)",
            DEG,
            vec![without("ship.pitch"), with("ship.pitch")],
        ),
        (
            "the wing's thrust [kN] and its running mean (green)",
            1e-3,
            vec![
                with("foil[1].thrust"),
                Curve {
                    name: "foil[1].meanThrust",
                    bare: false,
                    colour: MEAN,
                },
            ],
        ),
        (
            "the wing's angle of attack [deg]",
            DEG,
            vec![with("foil[1].angleOfAttack")],
        ),
    ]
}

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

/// The SVG document of the run with the foils `t` and the run without them `bare`.
pub fn svg(t: &Trajectory, bare: &Trajectory) -> String {
    let panels = panels();
    let height = TOP + panels.len() as f64 * (PANEL_HEIGHT + GAP) + 20.0;
    let t_end = t.time.last().copied().unwrap_or(1.0).max(1e-9);
    let plot_w = WIDTH - LEFT - RIGHT;
    let mut s = document_start(
        height,
        "FoilHull default scenario through the packaged FMU: the core seed's ship and wing, sea condition 5 (time [s])",
    );
    for (k, (label, scale, curves)) in panels.iter().enumerate() {
        let y0 = TOP + k as f64 * (PANEL_HEIGHT + GAP);
        let mid = y0 + PANEL_HEIGHT / 2.0;
        panel_frame(&mut s, y0, label);
        let series: Vec<(&Curve, &Trajectory, Vec<f64>)> = curves
            .iter()
            .filter_map(|c| {
                let run = if c.bare { bare } else { t };
                run.column(c.name)
                    .map(|column| (c, run, column.iter().map(|v| v * scale).collect()))
            })
            .collect();
        if series.is_empty() {
            let _ = writeln!(
                s,
                r#"<text x="{}" y="{mid}">not an output of this FMU</text>"#,
                LEFT + 10.0
            );
            continue;
        }
        let all: Vec<f64> = series
            .iter()
            .flat_map(|(_, _, v)| v.iter().copied())
            .collect();
        let limit = axis_limit(&all);
        let y_of = |v: f64| mid - v / limit * PANEL_HEIGHT / 2.0;
        y_ticks(&mut s, [limit, 0.0, -limit], y_of);
        let _ = writeln!(
            s,
            r##"<line x1="{LEFT}" y1="{mid}" x2="{}" y2="{mid}" stroke="#ccc"/>"##,
            LEFT + plot_w
        );
        for (curve, run, values) in &series {
            let points = run
                .time
                .iter()
                .zip(values)
                .map(|(ti, v)| (LEFT + ti / t_end * plot_w, y_of(*v)));
            polyline(&mut s, points, curve.colour, 0.8);
        }
        x_ticks(&mut s, y0, (0.0, t_end), (6, 0));
    }
    s.push_str("</svg>\n");
    s
}

/// One curve of an x-y chart: its legend, colour and points.
pub struct Line {
    pub legend: &'static str,
    pub colour: &'static str,
    pub points: Vec<(f64, f64)>,
}

/// An SVG of x-y panels stacked under a `title`, each with its y label and lines, sharing
/// the x axis labelled `x_label` (from the first point's x to the last's).
pub fn chart(title: &str, x_label: &str, panels: &[(&str, Vec<Line>)]) -> String {
    let height = TOP + panels.len() as f64 * (PANEL_HEIGHT + GAP) + 20.0;
    let plot_w = WIDTH - LEFT - RIGHT;
    let xs = panels
        .iter()
        .flat_map(|(_, lines)| lines.iter().flat_map(|l| l.points.iter().map(|p| p.0)));
    let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    let span = (x1 - x0).max(1e-9);
    let x_of = |x: f64| LEFT + (x - x0) / span * plot_w;
    let mut s = document_start(height, &format!("{title} ({x_label})"));
    for (k, (label, lines)) in panels.iter().enumerate() {
        let y0 = TOP + k as f64 * (PANEL_HEIGHT + GAP);
        let legend: Vec<String> = lines
            .iter()
            .map(|l| format!("{} ({})", l.legend, l.colour_name()))
            .collect();
        panel_frame(&mut s, y0, &format!("{label}: {}", legend.join(", ")));
        let all: Vec<f64> = lines
            .iter()
            .flat_map(|l| l.points.iter().map(|p| p.1))
            .collect();
        // From 0 up: these are amplitudes.
        let top = axis_limit(&all);
        let y_of = |v: f64| y0 + PANEL_HEIGHT - v / top * PANEL_HEIGHT;
        y_ticks(&mut s, [top, 0.5 * top, 0.0], y_of);
        for line in lines {
            let points = line.points.iter().map(|&(x, y)| (x_of(x), y_of(y)));
            polyline(&mut s, points, line.colour, 1.2);
        }
        x_ticks(&mut s, y0, (x0, span), (5, 2));
    }
    s.push_str("</svg>\n");
    s
}

/// The document's start: the SVG element, a white background and the `title`.
fn document_start(height: f64, title: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{height}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{LEFT}" y="18" font-size="14">{title}</text>"#
    );
    s
}

/// A panel's frame from `y0` and its label above it.
fn panel_frame(s: &mut String, y0: f64, label: &str) {
    let plot_w = WIDTH - LEFT - RIGHT;
    let _ = writeln!(
        s,
        r##"<rect x="{LEFT}" y="{y0}" width="{plot_w}" height="{PANEL_HEIGHT}" fill="none" stroke="#888"/>"##
    );
    let _ = writeln!(s, r#"<text x="{LEFT}" y="{}">{label}</text>"#, y0 - 4.0);
}

/// The vertical axis' labels at `values`, placed by `y_of`.
fn y_ticks(s: &mut String, values: [f64; 3], y_of: impl Fn(f64) -> f64) {
    for v in values {
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="end">{v}</text>"#,
            LEFT - 6.0,
            y_of(v) + 4.0
        );
    }
}

/// `n` + 1 labels of the horizontal axis from `x0` over `span`, with `decimals`, under the
/// panel at `y0`.
fn x_ticks(s: &mut String, y0: f64, (x0, span): (f64, f64), (n, decimals): (usize, usize)) {
    let plot_w = WIDTH - LEFT - RIGHT;
    for i in 0..=n {
        let x = x0 + span * i as f64 / n as f64;
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{}" text-anchor="middle">{x:.decimals$}</text>"#,
            LEFT + (x - x0) / span * plot_w,
            y0 + PANEL_HEIGHT + 14.0
        );
    }
}

/// A polyline through the finite points of `points` (SVG coordinates).
fn polyline(s: &mut String, points: impl Iterator<Item = (f64, f64)>, colour: &str, width: f64) {
    let mut list = String::new();
    for (x, y) in points.filter(|(_, y)| y.is_finite()) {
        let _ = write!(list, "{x:.1},{y:.1} ");
    }
    let _ = writeln!(
        s,
        r##"<polyline fill="none" stroke="{colour}" stroke-width="{width}" points="{list}"/>"##
    );
}

impl Line {
    fn colour_name(&self) -> &'static str {
        match self.colour {
            WITH => "blue",
            WITHOUT => "red",
            MEAN => "green",
            _ => "grey",
        }
    }
}

/// The colours of `chart`'s lines: with the foils, without them.
pub const WITH_COLOUR: &str = WITH;
pub const WITHOUT_COLOUR: &str = WITHOUT;

/// How a series of a `grid` panel is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// A polyline through the points.
    Line,
    /// A dashed polyline.
    Dashed,
    /// An open circle at every point (measurements).
    Markers,
    /// A polyline with a small filled square at every point.
    LineMarkers,
}

/// One series of a `grid` panel.
pub struct Series {
    pub legend: String,
    pub colour: &'static str,
    pub style: Style,
    pub points: Vec<(f64, f64)>,
}

/// One panel of a `grid`: its title, axis labels and ranges (the x axis logarithmic when
/// `log_x`), its series.
pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_range: (f64, f64),
    pub y_range: (f64, f64),
    pub log_x: bool,
    pub series: Vec<Series>,
}

/// Colours of the `grid` series beyond `WITH_COLOUR` and `WITHOUT_COLOUR`.
pub const BLACK: &str = "#222222";
pub const ORANGE: &str = "#e67e22";

const GRID_PANEL_HEIGHT: f64 = 200.0;
const GRID_TOP: f64 = 40.0;
const GRID_LEFT: f64 = 60.0;
const GRID_GAP_X: f64 = 70.0;
const GRID_GAP_Y: f64 = 80.0;

/// Escapes text for SVG element content.
fn escape_text(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// About five tidy tick values over [lo, hi].
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).abs().max(1e-12);
    let raw = span / 5.0;
    let decade = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|k| k * decade)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * decade);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last).map(|i| i as f64 * step).collect()
}

/// A tick label without trailing zeros.
fn tick_label(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let s = format!("{v:.4}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// An SVG of panels in `columns` columns under a `title`, each with its own axes, tick
/// labels, legend and series (lines, dashed lines, markers); points outside a panel's ranges
/// are clipped to it. `id` prefixes the figure's element ids (unique within a page).
pub fn grid(id: &str, title: &str, columns: usize, panels: &[Panel]) -> String {
    let columns = columns.max(1);
    let rows = panels.len().div_ceil(columns);
    let panel_w = (WIDTH - GRID_LEFT - RIGHT - (columns - 1) as f64 * GRID_GAP_X) / columns as f64;
    let height = GRID_TOP + rows as f64 * (GRID_PANEL_HEIGHT + GRID_GAP_Y);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{height}" viewBox="0 0 {WIDTH} {height}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        s,
        r#"<text x="{GRID_LEFT}" y="18" font-size="13">{}</text>"#,
        escape_text(title)
    );
    for (n, p) in panels.iter().enumerate() {
        let x0 = GRID_LEFT + (n % columns) as f64 * (panel_w + GRID_GAP_X);
        let y0 = GRID_TOP + (n / columns) as f64 * (GRID_PANEL_HEIGHT + GRID_GAP_Y);
        grid_panel(&mut s, p, (x0, y0), panel_w, &format!("{id}-clip{n}"));
    }
    s.push_str("</svg>\n");
    s
}

/// One panel of `grid` at its top-left corner `(x0, y0)`, `w` wide.
fn grid_panel(s: &mut String, p: &Panel, (x0, y0): (f64, f64), w: f64, clip: &str) {
    let h = GRID_PANEL_HEIGHT;
    let fx = |x: f64| if p.log_x { x.max(1e-300).log10() } else { x };
    let (xa, xb) = (fx(p.x_range.0), fx(p.x_range.1));
    let (ya, yb) = p.y_range;
    let x_of = |x: f64| x0 + (fx(x) - xa) / (xb - xa) * w;
    let y_of = |y: f64| y0 + h - (y - ya) / (yb - ya) * h;
    let _ = writeln!(
        s,
        r#"<clipPath id="{clip}"><rect x="{x0}" y="{y0}" width="{w}" height="{h}"/></clipPath>"#
    );
    let _ = writeln!(
        s,
        r##"<rect x="{x0}" y="{y0}" width="{w}" height="{h}" fill="none" stroke="#888"/>"##
    );
    let _ = writeln!(
        s,
        r#"<text x="{x0}" y="{}" font-size="12">{}</text>"#,
        y0 - 6.0,
        escape_text(&p.title)
    );
    let x_ticks: Vec<f64> = if p.log_x {
        let (a, b) = (xa.floor() as i32, xb.ceil() as i32);
        (a..=b)
            .flat_map(|e| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(e)))
            .filter(|&v| fx(v) >= xa - 1e-9 && fx(v) <= xb + 1e-9)
            .collect()
    } else {
        ticks(p.x_range.0, p.x_range.1)
    };
    for v in x_ticks {
        let x = x_of(v);
        let _ = writeln!(
            s,
            r##"<line x1="{x:.1}" y1="{y0}" x2="{x:.1}" y2="{}" stroke="#eee"/>"##,
            y0 + h
        );
        let _ = writeln!(
            s,
            r#"<text x="{x:.1}" y="{}" text-anchor="middle">{}</text>"#,
            y0 + h + 13.0,
            tick_label(v)
        );
    }
    for v in ticks(ya, yb) {
        let y = y_of(v);
        let _ = writeln!(
            s,
            r##"<line x1="{x0}" y1="{y:.1}" x2="{}" y2="{y:.1}" stroke="#eee"/>"##,
            x0 + w
        );
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{:.1}" text-anchor="end">{}</text>"#,
            x0 - 4.0,
            y + 4.0,
            tick_label(v)
        );
    }
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        x0 + w / 2.0,
        y0 + h + 27.0,
        escape_text(&p.x_label)
    );
    let _ = writeln!(
        s,
        r#"<text x="{}" y="{}" text-anchor="middle" transform="rotate(-90 {} {})">{}</text>"#,
        x0 - 42.0,
        y0 + h / 2.0,
        x0 - 42.0,
        y0 + h / 2.0,
        escape_text(&p.y_label)
    );
    let _ = writeln!(s, r#"<g clip-path="url(#{clip})">"#);
    for series in &p.series {
        let pts: Vec<(f64, f64)> = series
            .points
            .iter()
            .filter(|(x, y)| x.is_finite() && y.is_finite() && (!p.log_x || *x > 0.0))
            .map(|&(x, y)| (x_of(x), y_of(y)))
            .collect();
        let line = |s: &mut String, dash: &str| {
            let mut list = String::new();
            for (x, y) in &pts {
                let _ = write!(list, "{x:.1},{y:.1} ");
            }
            let _ = writeln!(
                s,
                r#"<polyline fill="none" stroke="{}" stroke-width="1.4"{dash} points="{list}"/>"#,
                series.colour
            );
        };
        match series.style {
            Style::Line => line(s, ""),
            Style::Dashed => line(s, r#" stroke-dasharray="5,3""#),
            Style::Markers => {
                for (x, y) in &pts {
                    let _ = writeln!(
                        s,
                        r#"<circle cx="{x:.1}" cy="{y:.1}" r="3" fill="none" stroke="{}" stroke-width="1.2"/>"#,
                        series.colour
                    );
                }
            }
            Style::LineMarkers => {
                line(s, "");
                for (x, y) in &pts {
                    let _ = writeln!(
                        s,
                        r#"<rect x="{:.1}" y="{:.1}" width="4" height="4" fill="{}"/>"#,
                        x - 2.0,
                        y - 2.0,
                        series.colour
                    );
                }
            }
        }
    }
    s.push_str("</g>\n");
    // Legend, top right inside the panel, on a light background.
    let longest = p.series.iter().map(|s| s.legend.chars().count()).max();
    if let Some(chars) = longest {
        let lw = 6.2 * chars as f64 + 34.0;
        let _ = writeln!(
            s,
            r#"<rect x="{:.1}" y="{}" width="{lw:.1}" height="{}" fill="white" fill-opacity="0.85"/>"#,
            x0 + w - 4.0 - lw,
            y0 + 3.0,
            13.0 * p.series.len() as f64 + 4.0
        );
    }
    for (i, series) in p.series.iter().enumerate() {
        let y = y0 + 14.0 + 13.0 * i as f64;
        let x = x0 + w - 8.0;
        let _ = writeln!(
            s,
            r#"<text x="{}" y="{y}" text-anchor="end" fill="{}">{}</text>"#,
            x - 22.0,
            series.colour,
            escape_text(&series.legend)
        );
        match series.style {
            Style::Markers => {
                let _ = writeln!(
                    s,
                    r#"<circle cx="{}" cy="{}" r="3" fill="none" stroke="{}" stroke-width="1.2"/>"#,
                    x - 9.0,
                    y - 4.0,
                    series.colour
                );
            }
            style => {
                let dash = if style == Style::Dashed {
                    r#" stroke-dasharray="5,3""#
                } else {
                    ""
                };
                let _ = writeln!(
                    s,
                    r#"<line x1="{}" y1="{}" x2="{x}" y2="{}" stroke="{}" stroke-width="1.4"{dash}/>"#,
                    x - 18.0,
                    y - 4.0,
                    y - 4.0,
                    series.colour
                );
            }
        }
    }
}
