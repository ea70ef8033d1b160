//! Where the workspace puts its build products: the cargo target directory (the
//! `CARGO_TARGET_DIR` environment variable, relative to the current directory as cargo reads
//! it, or the workspace's `target/`) and the packaged FMU under `<target>/fmu/`.

use std::path::{Path, PathBuf};

/// The workspace root (the parent of this crate's directory).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from("."))
}

/// The cargo target directory in use.
pub fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) if !dir.is_empty() => {
            let dir = PathBuf::from(dir);
            if dir.is_absolute() {
                dir
            } else {
                std::env::current_dir()
                    .map(|cwd| cwd.join(&dir))
                    .unwrap_or(dir)
            }
        }
        _ => workspace_root().join("target"),
    }
}

/// `<target>/fmu`, where packaging writes its products.
pub fn fmu_dir() -> PathBuf {
    target_dir().join("fmu")
}

/// `<target>/fmu/FoilHull.fmu`.
pub fn packaged_fmu() -> PathBuf {
    fmu_dir().join("FoilHull.fmu")
}

/// The FMU the tests load: `FOILHULL_FMU` (set by tests/run) or `packaged_fmu()`. A missing
/// FMU fails the test that asks for it, it never skips.
pub fn fmu_under_test() -> PathBuf {
    let path = std::env::var_os("FOILHULL_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(packaged_fmu);
    assert!(
        path.is_file(),
        "{} does not exist: run `cargo run --release -p packaging` first",
        path.display()
    );
    path
}

/// The controller FMU the tests load: `FOILCONTROLLER_FMU` or `<target>/fmu/FoilController.fmu`
/// (written by packaging next to FoilHull.fmu). A missing FMU fails, it never skips.
pub fn controller_fmu_under_test() -> PathBuf {
    let path = std::env::var_os("FOILCONTROLLER_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| fmu_dir().join("FoilController.fmu"));
    assert!(
        path.is_file(),
        "{} does not exist: run `cargo run --release -p packaging` first",
        path.display()
    );
    path
}
