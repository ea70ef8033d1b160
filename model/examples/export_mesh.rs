//! Export the panel mesh of the default hull as a WAMIT GDF file for Capytaine (or WAMIT), with
//! a sidecar text file of the mass properties that `model/scripts/capytaine_database.py` needs.
//!
//! Usage: `cargo run -p foilhull-model --example export_mesh -- OUT.gdf [POINTS_PER_SIDE]
//! [STATIONS_REFINE] [--full]`
//!
//! Writes `OUT.gdf` (port half with ISY = 1 unless `--full`) and `OUT.mass.txt`
//! (`key = value` lines: mass, centre of gravity, radii of gyration, and the mesh's own volume,
//! waterplane area and centre of buoyancy for checking).

use foilhull_model::hull::{Hull, MassProperties, Section};
use foilhull_model::mesh::{hull_half_mesh, hull_mesh, write_gdf};
use foilhull_model::water::GRAVITY;
use std::path::PathBuf;
use std::process::ExitCode;

/// Temporary ship-like hull with the core seed's particulars (L 50 m, B 6.7 m, T 2.8 m,
/// Cb = 0.533, mass 512.5 t): parabolic waterline b = B (1 - xi^2), constant draft, area
/// coefficient 0.8 (1 - 0.0532 xi) which puts the LCB near -0.266 m (xi = 2x/L).
fn ship_like_hull() -> Hull {
    let (l, b, t) = (50.0, 6.7, 2.8);
    let stations = 21;
    let sections = (0..stations)
        .map(|i| {
            let xi = -1.0 + 2.0 * i as f64 / (stations - 1) as f64;
            Section {
                x_m: 0.5 * l * xi,
                beam_m: b * (1.0 - xi * xi),
                draft_m: t,
                area_coefficient: 0.8 * (1.0 - 0.0532 * xi),
            }
        })
        .collect();
    Hull {
        name: "ship-like parabolic hull (temporary)".into(),
        length_m: l,
        sections,
        mass: MassProperties {
            mass_kg: 512.5e3,
            xg_m: -0.266,
            zg_m: -1.0,
            rxx_m: 0.32 * b,
            ryy_m: 0.23 * l,
            rzz_m: 0.23 * l,
        },
    }
}

fn run(args: &[String]) -> Result<(), String> {
    let out = PathBuf::from(
        args.first()
            .ok_or("usage: export_mesh OUT.gdf [N] [REFINE] [--full]")?,
    );
    let numbers: Vec<&String> = args[1..].iter().filter(|a| !a.starts_with("--")).collect();
    let parse = |k: usize, default: usize| -> Result<usize, String> {
        numbers
            .get(k)
            .map(|s| {
                s.parse::<usize>()
                    .map_err(|e| format!("argument '{s}': {e}"))
            })
            .unwrap_or(Ok(default))
    };
    let points_per_side = parse(0, 10)?;
    let refine = parse(1, 3)?;
    let full = args.iter().any(|a| a == "--full");

    // TODO(integration): use Hull::default_ship()
    let hull = ship_like_hull();

    let mesh = if full {
        hull_mesh(&hull, points_per_side, refine)
    } else {
        hull_half_mesh(&hull, points_per_side, refine)
    }
    .map_err(|e| e.to_string())?;
    let gdf = write_gdf(&mesh, 1.0, GRAVITY).map_err(|e| e.to_string())?;
    std::fs::write(&out, gdf).map_err(|e| format!("{}: {e}", out.display()))?;

    let m = &hull.mass;
    let cb = mesh.centre_of_buoyancy();
    let sidecar = format!(
        "# mass properties for capytaine_database.py (SI, ship frame: x fwd, y port, z up)\n\
         hull = {}\nmass_kg = {}\nxg_m = {}\nyg_m = 0.0\nzg_m = {}\nrxx_m = {}\nryy_m = {}\n\
         rzz_m = {}\n# mesh checks\npanels = {}\nsymmetric_y = {}\nvolume_m3 = {:.4}\n\
         waterplane_area_m2 = {:.4}\nxb_m = {:.4}\nzb_m = {:.4}\n",
        hull.name,
        m.mass_kg,
        m.xg_m,
        m.zg_m,
        m.rxx_m,
        m.ryy_m,
        m.rzz_m,
        mesh.panel_count(),
        !full,
        mesh.volume(),
        mesh.waterplane_area(),
        cb[0],
        cb[2]
    );
    let side = out.with_extension("mass.txt");
    std::fs::write(&side, &sidecar).map_err(|e| format!("{}: {e}", side.display()))?;
    println!(
        "{}: {} panels ({}), volume {:.2} m3, AWL {:.2} m2, CB ({:.3}, {:.3}) m; mass {} kg, \
         CG ({}, 0, {}) m -> {}",
        out.display(),
        mesh.panel_count(),
        if full {
            "full hull"
        } else {
            "port half, ISY = 1"
        },
        mesh.volume(),
        mesh.waterplane_area(),
        cb[0],
        cb[2],
        m.mass_kg,
        m.xg_m,
        m.zg_m,
        side.display()
    );
    Ok(())
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("export_mesh: {e}");
            ExitCode::FAILURE
        }
    }
}
