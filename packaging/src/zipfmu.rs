//! Writes the .fmu archive with the zip crate: forward-slash entry names, deflate, the
//! shared library renamed to `<modelIdentifier>.so` with mode 0755.

use foilhull_model_description as md;
use std::io::Write;
use std::path::Path;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

const RESOURCES_README: &str = "\
FoilHull resources
==================

This directory is the FMU's resources/ folder (FMI 2.0). The FMU only reads from it.

default_ship/ship.1, ship.3, ship.hst
    A WAMIT-format hydrodynamic database of the default ship (the core seed's 50 m hull),
    computed with Capytaine by the project's script model/scripts/capytaine_database.py.
    Set the string parameter hull.database = \"default_ship/ship\" to use it instead of the
    built-in strip theory. Paths are relative to this directory, or absolute.
";

/// Database files of the default ship shipped in resources/default_ship/.
const DATABASE_FILES: [&str; 3] = ["ship.1", "ship.3", "ship.hst"];

fn zip_err(e: impl std::fmt::Display) -> String {
    format!("writing the FMU archive: {e}")
}

/// Assembles the FMU at `fmu_path` (written to a temporary name, then renamed).
pub fn write_fmu(fmu_path: &Path, so: &Path, database: &Path) -> Result<(), String> {
    let partial = fmu_path.with_extension("fmu.partial");
    let file =
        std::fs::File::create(&partial).map_err(|e| format!("{}: {e}", partial.display()))?;
    let mut zip = ZipWriter::new(file);
    let text = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let binary = text.unix_permissions(0o755);
    let add = |zip: &mut ZipWriter<std::fs::File>,
               name: &str,
               bytes: &[u8],
               opts|
     -> Result<(), String> {
        zip.start_file(name, opts).map_err(zip_err)?;
        zip.write_all(bytes).map_err(zip_err)
    };
    add(
        &mut zip,
        "modelDescription.xml",
        md::model_description_xml().as_bytes(),
        text,
    )?;
    let library = std::fs::read(so).map_err(|e| format!("{}: {e}", so.display()))?;
    add(
        &mut zip,
        &format!("binaries/linux64/{}.so", md::MODEL_IDENTIFIER),
        &library,
        binary,
    )?;
    add(
        &mut zip,
        "resources/README.txt",
        RESOURCES_README.as_bytes(),
        text,
    )?;
    for name in DATABASE_FILES {
        let path = database.join(name);
        let bytes = std::fs::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        add(
            &mut zip,
            &format!("resources/default_ship/{name}"),
            &bytes,
            text,
        )?;
    }
    add(
        &mut zip,
        "documentation/index.html",
        md::documentation_html().as_bytes(),
        text,
    )?;
    zip.finish().map_err(zip_err)?;
    std::fs::rename(&partial, fmu_path).map_err(|e| format!("{}: {e}", fmu_path.display()))
}

/// Assembles `FoilController.fmu` (modelDescription.xml, binaries/linux64/FoilController.so).
pub fn write_controller_fmu(fmu_path: &Path, so: &Path) -> Result<(), String> {
    let partial = fmu_path.with_extension("fmu.partial");
    let file =
        std::fs::File::create(&partial).map_err(|e| format!("{}: {e}", partial.display()))?;
    let mut zip = ZipWriter::new(file);
    let text = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let binary = text.unix_permissions(0o755);
    let library = std::fs::read(so).map_err(|e| format!("{}: {e}", so.display()))?;
    let description = md::controller_model_description_xml();
    let entries: [(String, &[u8], SimpleFileOptions); 2] = [
        ("modelDescription.xml".into(), description.as_bytes(), text),
        (
            format!("binaries/linux64/{}.so", md::CONTROLLER_IDENTIFIER),
            &library,
            binary,
        ),
    ];
    for (name, bytes, opts) in entries {
        zip.start_file(name, opts).map_err(zip_err)?;
        zip.write_all(bytes).map_err(zip_err)?;
    }
    zip.finish().map_err(zip_err)?;
    std::fs::rename(&partial, fmu_path).map_err(|e| format!("{}: {e}", fmu_path.display()))
}

/// Adds the text file `name` with `bytes` to the finished archive at `fmu_path` (deflate,
/// mode 0644), as `write_fmu` writes its text entries.
pub fn append(fmu_path: &Path, name: &str, bytes: &[u8]) -> Result<(), String> {
    let file = std::fs::OpenOptions::new()
        .read(true)
        .write(true)
        .open(fmu_path)
        .map_err(|e| format!("{}: {e}", fmu_path.display()))?;
    let mut zip = ZipWriter::new_append(file).map_err(zip_err)?;
    let text = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    zip.start_file(name, text).map_err(zip_err)?;
    zip.write_all(bytes).map_err(zip_err)?;
    zip.finish().map_err(zip_err)?;
    Ok(())
}
