//! The FMU's GUID: a 128-bit FNV-1a hash (Fowler-Noll-Vo, 128-bit parameters from the FNV
//! reference) of the modelDescription.xml without its `guid` attribute followed by the
//! source fingerprint that `build.rs` computes over `model/src`, `fmu/src` (the two C
//! boundaries and their shared `fmu/fmi2`) and `modelDescription/src`. Any change of the
//! description or of the code behind it gives a new GUID (FoilController's from its own
//! description, `controller_guid`) (libcosim caches unpacked FMUs by GUID, fmi-notes.md pitfall 16). FNV-1a is not
//! cryptographic; it only has to tell versions apart, and it needs no extra crate.
//!
//! Formatted as an RFC 4122 UUID of version 8 (custom) and variant 10: `{8-4-4-4-12}` hex.

use std::sync::OnceLock;

const FNV128_OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
const FNV128_PRIME: u128 = 0x0000000001000000000000000000013b;

/// The source fingerprint computed by build.rs (32 hex digits).
pub const SOURCE_FINGERPRINT: &str = env!("FOILHULL_SOURCE_FINGERPRINT");

/// FNV-1a over `bytes`, continuing from `hash`.
pub fn fnv1a_128(hash: u128, bytes: &[u8]) -> u128 {
    bytes
        .iter()
        .fold(hash, |h, b| (h ^ u128::from(*b)).wrapping_mul(FNV128_PRIME))
}

/// FNV-1a of `bytes` from the standard offset basis.
pub fn fnv1a_128_of(bytes: &[u8]) -> u128 {
    fnv1a_128(FNV128_OFFSET, bytes)
}

/// `{xxxxxxxx-xxxx-8xxx-yxxx-xxxxxxxxxxxx}` of a 128-bit value, with the UUID version (8)
/// and variant (binary 10) bits set.
pub fn uuid_text(value: u128) -> String {
    let version_mask: u128 = 0xf << 76;
    let variant_mask: u128 = 0x3 << 62;
    let v = (value & !version_mask & !variant_mask) | (0x8 << 76) | (0x2 << 62);
    let hex = format!("{v:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

/// The GUID of a description text and a source fingerprint.
pub fn guid_of(description_without_guid: &str, source_fingerprint: &str) -> String {
    let h = fnv1a_128_of(description_without_guid.as_bytes());
    let h = fnv1a_128(h, &[0]);
    uuid_text(fnv1a_128(h, source_fingerprint.as_bytes()))
}

/// The FMU's GUID (computed once per process; the inputs are compile-time constants).
pub fn guid() -> String {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        guid_of(
            &crate::xml::model_description_xml_without_guid(),
            SOURCE_FINGERPRINT,
        )
    })
    .clone()
}
