//! The GUID: FNV-1a-128 against published vectors (recomputed with Python's arbitrary
//! precision integers), its `{8-4-4-4-12}` form, its dependence on the description and on the
//! sources, and the build-time fingerprint against a fresh walk of the source trees.

use std::path::{Path, PathBuf};

use foilhull_model_description as md;

#[test]
fn fnv1a_128_matches_the_reference_vectors() {
    // FNV reference test vectors for FNV-1a 128 bit ("" is the offset basis)
    assert_eq!(md::fnv1a_128_of(b""), 0x6c62272e07bb014262b821756295c58d);
    assert_eq!(md::fnv1a_128_of(b"a"), 0xd228cb696f1a8caf78912b704e4a8964);
    assert_eq!(
        md::fnv1a_128_of(b"foobar"),
        0x343e1662793c64bf6f0d3597ba446f18
    );
    // streaming equals one shot
    let h = md::fnv1a_128(md::fnv1a_128_of(b"foo"), b"bar");
    assert_eq!(h, md::fnv1a_128_of(b"foobar"));
}

fn is_guid_form(g: &str) -> bool {
    let Some(inner) = g.strip_prefix('{').and_then(|s| s.strip_suffix('}')) else {
        return false;
    };
    let groups: Vec<&str> = inner.split('-').collect();
    groups.iter().map(|s| s.len()).eq([8, 4, 4, 4, 12])
        && groups.iter().all(|s| {
            s.chars()
                .all(|c| c.is_ascii_hexdigit() && !c.is_ascii_uppercase())
        })
}

#[test]
fn guid_has_the_uuid_form_with_version_8_and_variant_10() {
    let g = md::guid();
    assert!(is_guid_form(&g), "{g}");
    let hex: String = g.chars().filter(|c| c.is_ascii_hexdigit()).collect();
    assert_eq!(&hex[12..13], "8", "version nibble");
    assert!("89ab".contains(&hex[16..17]), "variant bits");
    assert_eq!(md::uuid_text(0), "{00000000-0000-8000-8000-000000000000}");
    assert_eq!(
        md::uuid_text(u128::MAX),
        "{ffffffff-ffff-8fff-bfff-ffffffffffff}"
    );
    assert_eq!(g, md::guid(), "stable within a process");
}

#[test]
fn guid_is_the_hash_of_the_description_without_guid_and_the_sources() {
    let xml = md::model_description_xml();
    let g = md::guid();
    let attribute = format!(" guid=\"{g}\"");
    assert_eq!(xml.matches(&attribute).count(), 1);
    let without = xml.replacen(&attribute, "", 1);
    assert_eq!(md::guid_of(&without, md::SOURCE_FINGERPRINT), g);
    // any change of the description or of the sources changes it
    let changed_xml = without.replacen("stopTime=\"3600\"", "stopTime=\"3601\"", 1);
    assert_ne!(changed_xml, without);
    assert_ne!(md::guid_of(&changed_xml, md::SOURCE_FINGERPRINT), g);
    let other_sources = format!("{:032x}", md::fnv1a_128_of(b"other"));
    assert_ne!(md::guid_of(&without, &other_sources), g);
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let path = entry.path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn source_fingerprint_covers_the_current_model_fmu_controller_and_description_sources() {
    let workspace = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf();
    let mut files = Vec::new();
    for c in [
        "model",
        "fmu",
        "fmu/fmi2",
        "fmu/controller",
        "modelDescription",
    ] {
        rust_files(&workspace.join(c).join("src"), &mut files);
    }
    files.sort();
    assert!(files.iter().any(|f| f.ends_with("model/src/ship.rs")));
    assert!(files
        .iter()
        .any(|f| f.ends_with("fmu/controller/src/lib.rs")));
    assert!(files
        .iter()
        .any(|f| f.ends_with("modelDescription/src/table.rs")));
    let mut h = md::fnv1a_128_of(b"");
    for f in &files {
        let rel = f.strip_prefix(&workspace).unwrap();
        h = md::fnv1a_128(h, rel.to_string_lossy().as_bytes());
        h = md::fnv1a_128(h, &[0]);
        let bytes = std::fs::read(f).unwrap();
        h = md::fnv1a_128(h, &(bytes.len() as u64).to_le_bytes());
        h = md::fnv1a_128(h, &bytes);
    }
    assert_eq!(
        format!("{h:032x}"),
        md::SOURCE_FINGERPRINT,
        "build.rs fingerprint is stale or hashes other files"
    );
}
