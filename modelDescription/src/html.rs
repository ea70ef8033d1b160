//! `documentation/index.html`: a self-contained page (inline CSS, no scripts, no external
//! files) generated from the variable table: an introduction (what FoilHull is, frames and
//! sign conventions, the default scenario) and one table per variable kind. The markup is
//! also well-formed XML (void elements self-closed, only the XML entities escaped), so that
//! XML tools can read it.

use crate::table::{unit_definition, variables, Causality, Start, Variable};
use crate::xml::{
    causality_text, initial_text, real_text, start_text, type_text, variability_text,
    DEFAULT_STEP_SIZE_S, DEFAULT_STOP_TIME_S, MODEL_IDENTIFIER,
};

/// Escapes text for HTML element content and attribute values (also the validation
/// dossier's).
pub fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// A value in a unit, followed by its display-unit equivalent where the variable has one.
fn with_display(v: &Variable, x: f64) -> String {
    let converted = v.display_unit.and_then(|d| {
        v.unit
            .and_then(unit_definition)
            .and_then(|u| u.display_units.iter().find(|du| du.name == d))
            .map(|du| (d, du.factor * x + du.offset))
    });
    match converted {
        Some((d, y)) => format!("{} ({} {})", real_text(x), format_display(y), d),
        None => real_text(x),
    }
}

/// Display-unit values rounded to 6 significant digits for reading.
fn format_display(y: f64) -> String {
    let rounded = format!("{y:.6}");
    let trimmed = rounded.trim_end_matches('0').trim_end_matches('.');
    trimmed.to_string()
}

fn start_cell(v: &Variable) -> String {
    match &v.start {
        None => String::new(),
        Some(Start::Real(x)) => with_display(v, *x),
        Some(Start::String(s)) => format!("\"{s}\""),
        Some(other) => start_text(other),
    }
}

fn bound_cell(v: &Variable, bound: Option<f64>) -> String {
    match (bound, v.var_type) {
        (None, _) => String::new(),
        (Some(x), crate::table::VarType::Real) => with_display(v, x),
        (Some(x), _) => format!("{}", x.round() as i64),
    }
}

fn row(v: &Variable) -> String {
    let mut kind = format!(
        "{} / {}",
        causality_text(v.causality),
        variability_text(v.variability)
    );
    if let Some(initial) = v.initial {
        kind.push_str(&format!(" / {}", initial_text(initial)));
    }
    let cells = [
        format!("<code>{}</code>", escape(v.name)),
        v.value_reference.to_string(),
        type_text(v.var_type).to_string(),
        v.unit.unwrap_or("").to_string(),
        v.display_unit.unwrap_or("").to_string(),
        start_cell(v),
        bound_cell(v, v.min),
        bound_cell(v, v.max),
        kind,
        v.description.to_string(),
    ];
    let tds: String = cells
        .iter()
        .enumerate()
        .map(|(i, c)| {
            // the name cell holds markup made from an escaped name
            if i == 0 {
                format!("<td>{c}</td>")
            } else {
                format!("<td>{}</td>", escape(c))
            }
        })
        .collect();
    format!("<tr>{tds}</tr>\n")
}

fn section(title: &str, id: &str, causality: Causality) -> String {
    let rows: String = variables()
        .iter()
        .filter(|v| v.causality == causality)
        .map(row)
        .collect();
    format!(
        "<h2 id=\"{id}\">{title}</h2>\n<table>\n<tr><th>name</th><th>vr</th><th>type</th>\
         <th>unit</th><th>display unit</th><th>start</th><th>min</th><th>max</th>\
         <th>causality / variability / initial</th><th>description</th></tr>\n{rows}</table>\n"
    )
}

const STYLE: &str = "body{font-family:sans-serif;max-width:72em;margin:2em auto;padding:0 1em;\
line-height:1.4}table{border-collapse:collapse;width:100%;margin-bottom:2em}\
th,td{border:1px solid #bbb;padding:0.25em 0.5em;text-align:left;vertical-align:top}\
th{background:#eee}code{white-space:nowrap}";

fn intro() -> String {
    format!(
        "<p><b>{MODEL_IDENTIFIER}</b> is an FMI 2.0 Co-Simulation unit of a ship fitted with \
flapping hydrofoils that turn wave-induced ship motion into thrust and damp the motions. It \
solves the coupled sway-roll and heave-pitch motions of the ship at forward speed in the \
time domain (Cummins equations with a fitted state-space radiation model; hydrodynamics \
from built-in strip theory on Lewis sections or from a WAMIT-format database), excited by \
calm, regular or irregular long- and short-crested seas. Every communication step is \
integrated with equal internal RK4 sub-steps of at most <code>solver.step</code>; its default 0 chooses that step from the ship's fastest linear modes and the sea's encounter frequency (reported as <code>solver.stepUsed</code>).</p>
<h2 id=\"conventions\">Frames, signs and units</h2>
<ul>
<li>Ship frame moving with the mean speed U: x forward, y to port, z up; origin midship on \
the calm waterline. Motions are those of the centre of gravity G.</li>
<li>Sway positive to port, heave positive up, roll positive starboard down, pitch positive \
bow down. The vertical displacement at station x is heave − x·pitch.</li>
<li>Wave heading: the direction the waves travel, from +x towards +y: 0° following \
seas, 180° head seas, 90° waves travelling to port (coming from starboard).</li>
<li>SI units throughout (m, s, kg, N, rad); angles have display unit deg, speed kn.</li>
</ul>
<h2 id=\"scenario\">Default scenario</h2>
<p>The core seed ship (Belibassakis &amp; Politis 2013): L = 50 m, B = 6.70 m, T = 2.80 m, \
C<sub>B</sub> = 0.533, displacement 512 t, GM = 0.9 m, at 10.6 kn in head seas, \
Bretschneider spectrum with H<sub>s</sub> = 5 m, T<sub>p</sub> = 11 s (sea condition 5). \
Default experiment: 0 to {} s with communication step {} s.</p>
<h2 id=\"validation\">Validation</h2>
<p>The validation dossier <a href=\"validation.html\">validation.html</a>, next to this page, holds \
the hull against Journee's towing tank and Capytaine, the foil against Theodorsen, Garrick and \
flapping-foil experiments, the seeds' results beside FoilHull's and the headline walk, each \
figure with the command that reproduces it.</p>\n",
        real_text(DEFAULT_STOP_TIME_S),
        real_text(DEFAULT_STEP_SIZE_S)
    )
}

/// The complete `documentation/index.html`.
pub fn documentation_html() -> String {
    let mut page = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n\
         <title>{MODEL_IDENTIFIER} FMU</title>\n<style>{STYLE}</style>\n</head>\n<body>\n\
         <h1>{MODEL_IDENTIFIER} — FMI 2.0 Co-Simulation FMU</h1>\n"
    );
    page.push_str(&intro());
    page.push_str(&section("Parameters", "parameters", Causality::Parameter));
    page.push_str(&section("Inputs", "inputs", Causality::Input));
    page.push_str(&section("Outputs", "outputs", Causality::Output));
    page.push_str(&section(
        "Calculated parameters",
        "calculated-parameters",
        Causality::CalculatedParameter,
    ));
    page.push_str("</body>\n</html>\n");
    page
}
