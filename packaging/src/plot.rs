//! The packaging step's figures, drawn with plotters into SVG (its SVG backend writes text as
//! `<text>` elements, so no font library is needed): the default run (`svg`), stacked x-y
//! panels (`chart`, the RAOs) and the validation dossier's panel grids (`grid`).

use foilhull_tests::scenario::Trajectory;
use plotters::coord::Shift;
use plotters::prelude::*;

const WIDTH: u32 = 1000;
const PANEL_HEIGHT: u32 = 190;
const DEG: f64 = 180.0 / std::f64::consts::PI;
/// The curves' colours: the run with the foils, the run without them, a mean.
const WITH: &str = "#1f4e9c";
const WITHOUT: &str = "#c0392b";
const MEAN: &str = "#27ae60";

/// The colours of `chart`'s lines: with the foils, without them.
pub const WITH_COLOUR: &str = WITH;
pub const WITHOUT_COLOUR: &str = WITHOUT;
/// Colours of the `grid` series beyond `WITH_COLOUR` and `WITHOUT_COLOUR`.
pub const BLACK: &str = "#222222";
pub const ORANGE: &str = "#e67e22";

type Area<'a> = DrawingArea<SVGBackend<'a>, Shift>;
type Failure = Box<dyn std::error::Error + 'static>;

/// A `#rrggbb` colour.
fn colour(hex: &str) -> RGBColor {
    let channel =
        |i: usize| u8::from_str_radix(hex.get(i..i + 2).unwrap_or("80"), 16).unwrap_or(128);
    RGBColor(channel(1), channel(3), channel(5))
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

/// A vertical range with tidy limits on each side of zero that holds every finite value (a
/// side without values stays at 0 unless the other is empty).
fn value_range(values: &[f64]) -> (f64, f64) {
    let below: Vec<f64> = values.iter().filter(|v| **v < 0.0).copied().collect();
    let above: Vec<f64> = values.iter().filter(|v| **v > 0.0).copied().collect();
    let lo = if below.is_empty() {
        0.0
    } else {
        -axis_limit(&below)
    };
    let hi = if above.is_empty() && !below.is_empty() {
        0.0
    } else {
        axis_limit(&above)
    };
    (lo, hi)
}

/// Draws into an SVG string of `height` pixels; a drawing error gives a one-line SVG saying so
/// (the figures are a product of packaging, not a reason to fail it).
fn render(height: u32, draw: impl FnOnce(&Area) -> Result<(), Failure>) -> String {
    let mut out = String::new();
    let result = {
        let root = SVGBackend::with_string(&mut out, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE)
            .map_err(Failure::from)
            .and_then(|()| draw(&root))
            .and_then(|()| root.present().map_err(Failure::from))
    };
    match result {
        Ok(()) => out + "\n",
        Err(e) => format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"40\"><text x=\"10\" y=\"20\">figure not drawn: {}</text></svg>\n",
            e.to_string().replace('&', "and").replace('<', "(").replace('>', ")")
        ),
    }
}

/// The finite points of a curve, split where a point is not finite or (with `range`) falls
/// outside the panel: plotters draws what it is given, so a panel's clipping is done here.
fn runs(points: &[(f64, f64)], range: Option<((f64, f64), (f64, f64))>) -> Vec<Vec<(f64, f64)>> {
    let inside = |&(x, y): &(f64, f64)| {
        x.is_finite()
            && y.is_finite()
            && range.is_none_or(|((x0, x1), (y0, y1))| {
                (x0.min(x1)..=x0.max(x1)).contains(&x) && (y0.min(y1)..=y0.max(y1)).contains(&y)
            })
    };
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for p in points {
        if inside(p) {
            if let Some(run) = out.last_mut() {
                run.push(*p);
            }
        } else if out.last().is_some_and(|run| !run.is_empty()) {
            out.push(Vec::new());
        }
    }
    out.retain(|run| !run.is_empty());
    out
}

/// A legend entry: a short line in the series' colour.
fn legend_line(c: RGBColor) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
}

/// One curve of the default run's figure: the output, which run, its colour, its legend.
struct Curve {
    name: &'static str,
    bare: bool,
    colour: &'static str,
    legend: &'static str,
}

/// The default run's panels: y label, scale to the plotted unit, curves.
fn panels() -> [(&'static str, f64, Vec<Curve>); 5] {
    let curve = |name, bare, colour, legend| Curve {
        name,
        bare,
        colour,
        legend,
    };
    [
        (
            "wave elevation at midship [m]",
            1.0,
            vec![curve("wave.elevation", false, WITH, "wave elevation")],
        ),
        (
            "heave of G, up [m]",
            1.0,
            vec![
                curve("ship.heave", true, WITHOUT, "without the wing"),
                curve("ship.heave", false, WITH, "with the wing"),
            ],
        ),
        (
            "pitch, bow down [deg]",
            DEG,
            vec![
                curve("ship.pitch", true, WITHOUT, "without the wing"),
                curve("ship.pitch", false, WITH, "with the wing"),
            ],
        ),
        (
            "wing thrust [kN]",
            1e-3,
            vec![
                curve("foil[1].thrust", false, WITH, "thrust"),
                curve("foil[1].meanThrust", false, MEAN, "running mean"),
            ],
        ),
        (
            "angle of attack [deg]",
            DEG,
            vec![curve(
                "foil[1].angleOfAttack",
                false,
                WITH,
                "angle of attack",
            )],
        ),
    ]
}

/// The SVG document of the run with the foils `t` and the run without them `bare`.
pub fn svg(t: &Trajectory, bare: &Trajectory) -> String {
    let panels = panels();
    let height = 40 + PANEL_HEIGHT * panels.len() as u32;
    let t_end = t.time.last().copied().unwrap_or(1.0).max(1e-9);
    render(height, |root| {
        let root = root.titled(
            "FoilHull default scenario through the packaged FMU: the core seed's ship and wing, sea condition 5",
            ("sans-serif", 18),
        )?;
        for (area, (label, scale, curves)) in
            root.split_evenly((panels.len(), 1)).iter().zip(&panels)
        {
            let series: Vec<(&Curve, Vec<(f64, f64)>)> = curves
                .iter()
                .filter_map(|c| {
                    let run = if c.bare { bare } else { t };
                    let column = run.column(c.name)?;
                    Some((
                        c,
                        run.time
                            .iter()
                            .zip(column)
                            .map(|(ti, v)| (*ti, v * scale))
                            .collect(),
                    ))
                })
                .collect();
            let all: Vec<f64> = series
                .iter()
                .flat_map(|(_, p)| p.iter().map(|q| q.1))
                .collect();
            let (lo, hi) = value_range(&all);
            let mut chart = ChartBuilder::on(area)
                .margin(6)
                .margin_right(24)
                .x_label_area_size(28)
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..t_end, lo..hi)?;
            chart
                .configure_mesh()
                .y_desc(*label)
                .x_desc("time [s]")
                .x_label_formatter(&|x| format!("{x:.0}"))
                .light_line_style(WHITE)
                .draw()?;
            if series.is_empty() {
                chart.draw_series(std::iter::once(Text::new(
                    "not an output of this FMU",
                    (0.05 * t_end, 0.0),
                    ("sans-serif", 14),
                )))?;
                continue;
            }
            for (c, points) in &series {
                draw_line(&mut chart, points, None, (colour(c.colour), 1), c.legend)?;
            }
            draw_legend(&mut chart, None)?;
        }
        Ok(())
    })
}

const BLACK_RGB: RGBColor = RGBColor(0, 0, 0);

/// One curve of an x-y chart: its legend, colour and points.
pub struct Line {
    pub legend: &'static str,
    pub colour: &'static str,
    pub points: Vec<(f64, f64)>,
}

/// An SVG of x-y panels stacked under a `title`, each with its y label and lines (from 0 up:
/// amplitudes), sharing the x axis labelled `x_label` (from the first point's x to the last's).
pub fn chart(title: &str, x_label: &str, panels: &[(&str, Vec<Line>)]) -> String {
    let height = 40 + PANEL_HEIGHT * panels.len() as u32;
    let xs = panels
        .iter()
        .flat_map(|(_, lines)| lines.iter().flat_map(|l| l.points.iter().map(|p| p.0)));
    let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
        (a.min(x), b.max(x))
    });
    let x1 = if x1 > x0 { x1 } else { x0 + 1.0 };
    render(height, |root| {
        let root = root.titled(title, ("sans-serif", 18))?;
        for (area, (label, lines)) in root.split_evenly((panels.len(), 1)).iter().zip(panels) {
            let all: Vec<f64> = lines
                .iter()
                .flat_map(|l| l.points.iter().map(|p| p.1))
                .collect();
            let mut chart = ChartBuilder::on(area)
                .margin(6)
                .margin_right(24)
                .x_label_area_size(30)
                .y_label_area_size(60)
                .build_cartesian_2d(x0..x1, 0.0..axis_limit(&all))?;
            chart
                .configure_mesh()
                .x_desc(x_label)
                .y_desc(*label)
                .draw()?;
            for line in lines {
                draw_line(
                    &mut chart,
                    &line.points,
                    None,
                    (colour(line.colour), 2),
                    line.legend,
                )?;
            }
            draw_legend(&mut chart, None)?;
        }
        Ok(())
    })
}

/// How a series of a `grid` panel is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// A polyline through the points.
    Line,
    /// A dashed polyline.
    Dashed,
    /// An open circle at every point (measurements).
    Markers,
    /// A polyline with a dot at every point.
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

const GRID_PANEL_HEIGHT: u32 = 280;

/// An SVG of panels in `columns` columns under a `title`, each with its own axes, tick labels,
/// legend and series (lines, dashed lines, markers); points outside a panel's ranges are left
/// out. `id` names the figure in a drawing error.
pub fn grid(id: &str, title: &str, columns: usize, panels: &[Panel]) -> String {
    let columns = columns.max(1);
    let rows = panels.len().div_ceil(columns).max(1);
    let height = 40 + GRID_PANEL_HEIGHT * rows as u32;
    render(height, |root| {
        let root = root.titled(title, ("sans-serif", 16))?;
        for (area, p) in root.split_evenly((rows, columns)).iter().zip(panels) {
            grid_panel(area, p).map_err(|e| format!("{id}, panel \"{}\": {e}", p.title))?;
        }
        Ok(())
    })
}

/// The series of one panel, in the panel's coordinates.
fn draw_grid_series<'a, 'b: 'a, CT>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, CT>,
    p: &Panel,
) -> Result<(), Failure>
where
    CT: CoordTranslate<From = (f64, f64)>,
{
    let range = Some((p.x_range, p.y_range));
    for s in &p.series {
        let c = colour(s.colour);
        let points: Vec<(f64, f64)> = s
            .points
            .iter()
            .copied()
            .filter(|q| !p.log_x || q.0 > 0.0)
            .collect();
        for (i, run) in runs(&points, range).into_iter().enumerate() {
            let first = i == 0;
            if s.style == Style::Markers {
                let anno =
                    chart.draw_series(run.iter().map(|q| Circle::new(*q, 3, c.stroke_width(1))))?;
                if first {
                    anno.label(s.legend.clone())
                        .legend(move |(x, y)| Circle::new((x + 9, y), 3, c.stroke_width(1)));
                }
                continue;
            }
            let anno = match s.style {
                Style::Dashed => {
                    chart.draw_series(DashedLineSeries::new(run, 6, 4, c.stroke_width(2)))?
                }
                Style::LineMarkers => {
                    chart.draw_series(run.iter().map(|q| Circle::new(*q, 2, c.filled())))?;
                    chart.draw_series(LineSeries::new(run, c.stroke_width(2)))?
                }
                _ => chart.draw_series(LineSeries::new(run, c.stroke_width(2)))?,
            };
            if first {
                anno.label(s.legend.clone()).legend(legend_line(c));
            }
        }
    }
    Ok(())
}

/// One panel of `grid`.
fn grid_panel(area: &Area, p: &Panel) -> Result<(), Failure> {
    let (x_range, y_range) = (p.x_range.0..p.x_range.1, p.y_range.0..p.y_range.1);
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(8)
        .caption(&p.title, ("sans-serif", 13))
        .x_label_area_size(32)
        .y_label_area_size(52);
    if p.log_x {
        let mut chart = builder.build_cartesian_2d(x_range.log_scale(), y_range)?;
        chart
            .configure_mesh()
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .draw()?;
        draw_grid_series(&mut chart, p)?;
        legend(&mut chart, p)
    } else {
        let mut chart = builder.build_cartesian_2d(x_range, y_range)?;
        chart
            .configure_mesh()
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .draw()?;
        draw_grid_series(&mut chart, p)?;
        legend(&mut chart, p)
    }
}

/// A panel's legend, top right on a light background (`grid` panels with a smaller font).
fn legend<'a, 'b: 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, CT>,
    p: &Panel,
) -> Result<(), Failure> {
    if p.series.is_empty() {
        return Ok(());
    }
    draw_legend(chart, Some(11))
}

/// The series' labels, top right on a light background, in `font_size` (plotters' default
/// when None).
fn draw_legend<'a, 'b: 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, CT>,
    font_size: Option<u32>,
) -> Result<(), Failure> {
    let mut labels = chart.configure_series_labels();
    labels
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK_RGB.mix(0.3));
    if let Some(size) = font_size {
        labels.label_font(("sans-serif", size));
    }
    labels.draw()?;
    Ok(())
}

/// A polyline of `(colour, width)` through each run of `points` (`runs`, clipped to `range`),
/// labelled `legend` once.
fn draw_line<'a, 'b: 'a, CT: CoordTranslate<From = (f64, f64)>>(
    chart: &mut ChartContext<'a, SVGBackend<'b>, CT>,
    points: &[(f64, f64)],
    range: Option<((f64, f64), (f64, f64))>,
    (c, width): (RGBColor, u32),
    legend: &str,
) -> Result<(), Failure> {
    for (i, run) in runs(points, range).into_iter().enumerate() {
        let drawn = chart.draw_series(LineSeries::new(run, c.stroke_width(width)))?;
        if i == 0 {
            drawn.label(legend).legend(legend_line(c));
        }
    }
    Ok(())
}
