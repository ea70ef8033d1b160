//! The validation dossier in the packaged FMU (issue 12): `documentation/validation.html`
//! exists, is well-formed XML and self-contained (no scripts, no external files, only links
//! within the page), has each of its sections with figures and the commands that reproduce
//! them, labels the figures it does not regenerate, and shows numbers that this test
//! recomputes on its own through the model crate: the Wigley III's RMS errors against
//! Journee's tank at Fn 0 (strip theory) and Fn 0.4 (the Capytaine database with the speed
//! terms), and Theodorsen's C(0.5). The FMU is the one `cargo run --release -p packaging`
//! writes (FOILHULL_FMU, or <target>/fmu/FoilHull.fmu); a missing FMU or page fails.

use foilhull_model::foil::theodorsen_exact;
use foilhull_model::frequency_domain::rao;
use foilhull_model::hull::Hull;
use foilhull_model::ship::ShipDefinition;
use foilhull_model::strip::{hydro_database, StripOptions};
use foilhull_model::wamit::read_database;
use foilhull_tests::paths;
use quick_xml::events::Event;
use quick_xml::Reader;
use std::f64::consts::{PI, TAU};
use std::io::Read;

#[path = "../../model/tests/common/journee_tank.rs"]
mod journee;

/// The page as packaged.
fn page() -> String {
    let fmu = paths::fmu_under_test();
    let file = std::fs::File::open(&fmu).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    let mut zip = zip::ZipArchive::new(file).expect("the FMU is a zip archive");
    let mut entry = zip.by_name("documentation/validation.html").expect(
        "the FMU holds documentation/validation.html: run `cargo run --release -p packaging`",
    );
    let mut html = String::new();
    entry.read_to_string(&mut html).expect("UTF-8 text");
    html
}

/// The page's elements in document order: (name, attributes, text directly inside).
struct Element {
    name: String,
    id: Option<String>,
    href: Option<String>,
}

/// Parses the whole page, failing on anything not well-formed; returns the root's name and
/// every element.
fn parse(html: &str) -> (String, Vec<Element>) {
    let mut reader = Reader::from_str(html);
    reader.config_mut().check_end_names = true;
    let mut depth = 0usize;
    let mut root = None;
    let mut elements = Vec::new();
    let mut push = |s: &quick_xml::events::BytesStart, root: &mut Option<String>, depth: usize| {
        let name = String::from_utf8(s.name().as_ref().to_vec()).expect("utf-8 name");
        if depth == 0 {
            assert!(root.is_none(), "two root elements");
            *root = Some(name.clone());
        }
        let (mut id, mut href) = (None, None);
        for a in s.attributes() {
            let a = a.expect("well-formed attribute");
            let value = a.unescape_value().expect("legal escapes").into_owned();
            match a.key.as_ref() {
                b"id" => id = Some(value),
                b"href" => href = Some(value),
                _ => {}
            }
        }
        elements.push(Element { name, id, href });
    };
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Start(s) => {
                push(&s, &mut root, depth);
                depth += 1;
            }
            Event::Empty(s) => push(&s, &mut root, depth),
            Event::End(_) => depth = depth.checked_sub(1).expect("balanced tags"),
            Event::Text(t) => {
                let text = t.unescape().expect("legal escapes");
                assert!(depth > 0 || text.trim().is_empty(), "text outside the root");
            }
            Event::Eof => break,
            _ => {}
        }
    }
    assert_eq!(depth, 0, "unclosed elements");
    (root.expect("a root element"), elements)
}

/// The markup of the section whose h2 has `id`, up to the next h2.
fn section<'a>(html: &'a str, id: &str) -> &'a str {
    let start = html
        .find(&format!("<h2 id=\"{id}\">"))
        .unwrap_or_else(|| panic!("no section {id}"));
    let rest = &html[start + 4..];
    let end = rest.find("<h2 ").map_or(rest.len(), |e| e);
    &rest[..end]
}

#[test]
fn the_dossier_is_well_formed_self_contained_xml() {
    let html = page();
    assert!(html.starts_with("<!DOCTYPE html>"));
    let (root, elements) = parse(&html);
    assert_eq!(root, "html");
    for forbidden in ["<script", "src=", "<link", "<iframe", "<img", "@import"] {
        assert!(!html.contains(forbidden), "not self-contained: {forbidden}");
    }
    // Every link and every url() stays within the page, and its target exists.
    let ids: Vec<&str> = elements.iter().filter_map(|e| e.id.as_deref()).collect();
    let mut unique = ids.clone();
    unique.sort_unstable();
    unique.dedup();
    assert_eq!(unique.len(), ids.len(), "duplicate ids");
    let targets =
        elements
            .iter()
            .filter_map(|e| e.href.as_deref())
            .chain(html.match_indices("url(").map(|(i, _)| {
                let rest = &html[i + 4..];
                &rest[..rest.find(')').expect("url(...)")]
            }));
    let mut links = 0;
    for target in targets {
        let id = target
            .strip_prefix('#')
            .unwrap_or_else(|| panic!("an external reference: {target}"));
        assert!(ids.contains(&id), "a link to a missing id: {target}");
        links += 1;
    }
    assert!(
        links >= 10,
        "the contents and the summary link to the sections"
    );
    assert!(elements.iter().filter(|e| e.name == "svg").count() >= 4);
}

#[test]
fn the_dossier_has_each_section_with_its_figures_and_commands() {
    let html = page();
    for (id, needs_figure) in [
        ("summary", false),
        ("tank", true),
        ("capytaine", true),
        ("theodorsen", true),
        ("experiments", false),
        ("seeds", false),
        ("headline", false),
        ("further", false),
    ] {
        let s = section(&html, id);
        if id != "summary" {
            assert!(s.contains("<code>cargo "), "{id}: no command");
        }
        if needs_figure {
            assert!(s.contains("<svg"), "{id}: no figure");
            // Every figure names the command that regenerates it and the check behind it.
            for figure in s.split("<figure>").skip(1) {
                let caption = &figure[figure.find("<figcaption>").expect("a caption")..];
                assert!(caption.contains("cargo run --release -p packaging"), "{id}");
                assert!(caption.matches("<code>cargo ").count() >= 2, "{id}");
            }
        }
    }
    // What the page does not regenerate is said so, with the command that does.
    let experiments = section(&html, "experiments");
    assert!(experiments.contains("Not regenerated here"));
    assert!(experiments.contains("flapping_experiments -- &lt;data dir&gt;"));
    assert!(experiments.contains("(recorded)"));
    let headline = section(&html, "headline");
    assert!(headline.matches("recorded").count() >= 9);
    assert!(headline.contains("cargo run --release -p foilhull-model --example headline"));
    // The known disagreements are on the page.
    let intro = &html[..html.find("<h2 ").expect("sections")];
    assert!(intro.contains("What is known to disagree"));
    assert!(section(&html, "summary").contains("disagrees"));
}

/// RMS amplitude errors (heave z/zeta, pitch theta L/(2 pi zeta)) of `def` against the
/// tank's runs at `froude`.
fn tank_rms(def: &ShipDefinition, froude: f64) -> (f64, f64) {
    let g = def.water.gravity_m_s2;
    let runs = journee::runs(froude);
    let (mut eh, mut ep) = (0.0, 0.0);
    for run in &runs {
        let w = (g * TAU / (run.wavelength_ratio * 3.0)).sqrt();
        let r = rao(def, w, PI).expect("RAO");
        eh += (r.motion[1].norm() - run.heave).powi(2);
        ep += (r.motion[3].norm() * 3.0 / TAU - run.pitch).powi(2);
    }
    let n = runs.len() as f64;
    ((eh / n).sqrt(), (ep / n).sqrt())
}

#[test]
fn the_dossiers_tank_errors_and_theodorsen_function_agree_with_a_recomputation() {
    let html = page();
    let tank = section(&html, "tank");
    let water = journee::tank_water();
    let hull = Hull::wigley3(&water).expect("wigley3");
    // Fn 0, strip theory (close-fit sections) exactly at the runs' frequencies.
    let mut omegas: Vec<f64> = journee::runs(0.0)
        .iter()
        .map(|r| (water.gravity_m_s2 * TAU / (r.wavelength_ratio * 3.0)).sqrt())
        .collect();
    omegas.sort_by(f64::total_cmp);
    omegas.dedup();
    let options = StripOptions {
        omega: omegas.clone(),
        excitation_omega: omegas,
        headings: vec![PI],
        water,
        ..StripOptions::default_for(&hull, 0.0)
    };
    let db = hydro_database(&hull, &options).expect("strip theory");
    let strip = ShipDefinition::new(hull.clone(), db, water, 0.0, 0.0).expect("ship");
    let (h, p) = tank_rms(&strip, 0.0);
    println!("Fn 0, strip theory: RMS heave {h:.4}, pitch {p:.4}");
    assert!(h < 0.05 && p < 0.125, "the bounds of capytaine_wigley.rs");
    let cell = format!("<td>{h:.3} / {p:.3}</td>");
    assert!(tank.contains(&cell), "{cell} not in the tank table");
    // Fn 0.4, the Capytaine database with the STF speed terms.
    let prefix = paths::workspace_root().join("model/tests/data/wamit/wigley3/wigley3");
    let capy_db = read_database(&prefix, &water, 1.0).expect("Capytaine database");
    let speed = 0.4 * (water.gravity_m_s2 * 3.0f64).sqrt();
    let capy = ShipDefinition::new(hull, capy_db, water, speed, 0.0).expect("ship");
    let (h, p) = tank_rms(&capy, 0.4);
    println!("Fn 0.4, Capytaine + STF: RMS heave {h:.4}, pitch {p:.4}");
    let cell = format!("<td>{h:.3} / {p:.3}</td>");
    assert!(tank.contains(&cell), "{cell} not in the tank table");
    // Theodorsen's C(0.5) from the Bessel functions, as printed against his tables.
    let c = theodorsen_exact(0.5).expect("C(k)");
    let printed = format!("{:.4} - {:.4}i", c.re, -c.im);
    assert!(
        section(&html, "theodorsen").contains(&printed),
        "{printed} not in the Theodorsen table"
    );
}
