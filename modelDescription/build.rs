//! Source fingerprint for the GUIDs: a 128-bit FNV-1a hash of every `.rs` file under
//! `model/src`, `fmu/src`, `fmu/fmi2/src`, `fmu/controller/src` and `modelDescription/src`
//! (path relative to the workspace root and contents, in sorted order), so that any change of
//! the physics, a C boundary or a table gives both FMUs new GUIDs (fmi-notes.md pitfall 16: libcosim caches unpacked FMUs by GUID).

use std::fs;
use std::path::{Path, PathBuf};

const FNV128_OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
const FNV128_PRIME: u128 = 0x0000000001000000000000000000013b;

fn fnv1a_128(hash: u128, bytes: &[u8]) -> u128 {
    bytes
        .iter()
        .fold(hash, |h, b| (h ^ u128::from(*b)).wrapping_mul(FNV128_PRIME))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

fn main() {
    let manifest_dir = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let workspace = manifest_dir
        .parent()
        .map(Path::to_path_buf)
        .unwrap_or_else(|| manifest_dir.clone());
    let mut files = Vec::new();
    for crate_dir in [
        "model",
        "fmu",
        "fmu/fmi2",
        "fmu/controller",
        "modelDescription",
    ] {
        let src = workspace.join(crate_dir).join("src");
        println!("cargo:rerun-if-changed={}", src.display());
        rust_files(&src, &mut files);
    }
    files.sort();
    let mut hash = FNV128_OFFSET;
    for file in &files {
        let relative = file.strip_prefix(&workspace).unwrap_or(file);
        hash = fnv1a_128(hash, relative.to_string_lossy().as_bytes());
        hash = fnv1a_128(hash, &[0]);
        let contents = fs::read(file).unwrap_or_default();
        hash = fnv1a_128(hash, &(contents.len() as u64).to_le_bytes());
        hash = fnv1a_128(hash, &contents);
    }
    println!("cargo:rustc-env=FOILHULL_SOURCE_FINGERPRINT={hash:032x}");
    println!("cargo:rustc-env=FOILHULL_SOURCE_FILES={}", files.len());
}
