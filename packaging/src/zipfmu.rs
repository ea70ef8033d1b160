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

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// One file of an archive: its name, bytes, and whether it is a shared library (mode 0755,
/// else 0644).
struct Entry {
    name: String,
    bytes: Vec<u8>,
    library: bool,
}

impl Entry {
    fn text(name: &str, bytes: impl Into<Vec<u8>>) -> Self {
        Self {
            name: name.to_string(),
            bytes: bytes.into(),
            library: false,
        }
    }

    fn library(identifier: &str, so: &Path) -> Result<Self, String> {
        Ok(Self {
            name: format!("binaries/linux64/{identifier}.so"),
            bytes: read(so)?,
            library: true,
        })
    }
}

/// Writes `entries` deflated to the archive at `path` (to a temporary name, then renamed).
fn write_archive(path: &Path, entries: &[Entry]) -> Result<(), String> {
    let partial = path.with_extension("fmu.partial");
    let file =
        std::fs::File::create(&partial).map_err(|e| format!("{}: {e}", partial.display()))?;
    let mut zip = ZipWriter::new(file);
    let text = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    let library = text.unix_permissions(0o755);
    for e in entries {
        zip.start_file(e.name.as_str(), if e.library { library } else { text })
            .map_err(zip_err)?;
        zip.write_all(&e.bytes).map_err(zip_err)?;
    }
    zip.finish().map_err(zip_err)?;
    std::fs::rename(&partial, path).map_err(|e| format!("{}: {e}", path.display()))
}

/// Assembles FoilHull.fmu at `fmu_path`: modelDescription.xml, the library `so`, resources/
/// with the default ship's `database`, documentation/index.html and the validation dossier
/// `validation_html` (`dossier::ENTRY`).
pub fn write_fmu(
    fmu_path: &Path,
    so: &Path,
    database: &Path,
    validation_html: &str,
) -> Result<(), String> {
    let mut entries = vec![
        Entry::text("modelDescription.xml", md::model_description_xml()),
        Entry::library(md::MODEL_IDENTIFIER, so)?,
        Entry::text("resources/README.txt", RESOURCES_README),
    ];
    for name in DATABASE_FILES {
        entries.push(Entry::text(
            &format!("resources/default_ship/{name}"),
            read(&database.join(name))?,
        ));
    }
    entries.push(Entry::text(
        "documentation/index.html",
        md::documentation_html(),
    ));
    entries.push(Entry::text(crate::dossier::ENTRY, validation_html));
    write_archive(fmu_path, &entries)
}

/// Assembles `FoilController.fmu` (modelDescription.xml, binaries/linux64/FoilController.so).
pub fn write_controller_fmu(fmu_path: &Path, so: &Path) -> Result<(), String> {
    write_archive(
        fmu_path,
        &[
            Entry::text(
                "modelDescription.xml",
                md::controller_model_description_xml(),
            ),
            Entry::library(md::CONTROLLER_IDENTIFIER, so)?,
        ],
    )
}
