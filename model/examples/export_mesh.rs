//! Export the panel mesh of the default hull (`Hull::default_ship()`) as a WAMIT GDF file for Capytaine (or WAMIT), with
//! a sidecar text file of the mass properties that `model/scripts/capytaine_database.py` needs.
//!
//! Usage: `cargo run -p foilhull-model --example export_mesh -- OUT.gdf [POINTS_PER_SIDE]
//! [STATIONS_REFINE] [--full]`
//!
//! Writes `OUT.gdf` (port half with ISY = 1 unless `--full`) and `OUT.mass.txt`
//! (`key = value` lines: mass, centre of gravity, radii of gyration, and the mesh's own volume,
//! waterplane area and centre of buoyancy for checking).

use foilhull_model::hull::Hull;
use foilhull_model::mesh::{hull_half_mesh, hull_mesh, write_gdf};
use foilhull_model::water::{Water, GRAVITY};
use std::path::PathBuf;
use std::process::ExitCode;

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

    let hull = Hull::default_ship().map_err(|e| e.to_string())?;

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
    // The sections' own hydrostatics (what strip theory uses), to judge the mesh resolution.
    let h = hull.hydrostatics(&Water::default());
    let sidecar = format!(
        "# mass properties for capytaine_database.py (SI, ship frame: x fwd, y port, z up)\n\
         hull = {}\nmass_kg = {}\nxg_m = {}\nyg_m = 0.0\nzg_m = {}\nrxx_m = {}\nryy_m = {}\n\
         rzz_m = {}\n# mesh checks\npanels = {}\nsymmetric_y = {}\nvolume_m3 = {:.4}\n\
         waterplane_area_m2 = {:.4}\nxb_m = {:.4}\nzb_m = {:.4}\n\
         # the same from the sections\nsections_volume_m3 = {:.4}\n\
         sections_waterplane_area_m2 = {:.4}\nsections_xb_m = {:.4}\nsections_zb_m = {:.4}\n",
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
        cb[2],
        h.volume_m3,
        h.awl_m2,
        h.lcb_m,
        h.zb_m
    );
    let side = out.with_extension("mass.txt");
    std::fs::write(&side, &sidecar).map_err(|e| format!("{}: {e}", side.display()))?;
    println!(
        "sections: volume {:.2} m3, AWL {:.2} m2, CB ({:.3}, {:.3}) m",
        h.volume_m3, h.awl_m2, h.lcb_m, h.zb_m
    );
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
