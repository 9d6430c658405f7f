//! The tolerances of every check and test (`reference/tolerances.yaml`,
//! compiled in): each a value with its source and reason. The audit judges
//! by them, the tests assert them, and every audit and run manifest records
//! their hash (pre-registration). A bottom-layer module: it imports nothing
//! of the engine, so the run cache and the audit can both read it.

use serde::Deserialize;
use std::collections::BTreeMap;

/// The tolerances file, compiled in.
pub const TOLERANCES: &str = include_str!("../reference/tolerances.yaml");

#[derive(Debug, Deserialize)]
struct Tol {
    value: f64,
    #[allow(dead_code)]
    source: String,
    #[allow(dead_code)]
    reason: String,
}

/// SHA-256, hex, of the compiled-in tolerances' names and values (one
/// `name=value` line each, sorted): written into every audit and every run
/// manifest (pre-registration). A changed threshold changes it; a source
/// or reason reworded does not.
pub fn tolerances_sha256() -> String {
    use sha2::{Digest, Sha256};
    let t: BTreeMap<String, Tol> = serde_saphyr::from_str(TOLERANCES).expect("tolerances parse");
    let canon: String = t
        .iter()
        .map(|(k, v)| format!("{k}={:e}\n", v.value))
        .collect();
    let d = Sha256::digest(canon.as_bytes());
    d.iter().map(|b| format!("{b:02x}")).collect()
}

/// A tolerance by name (panics if missing: a programming error caught by
/// the test suite).
pub fn tol(name: &str) -> f64 {
    let t: BTreeMap<String, Tol> = serde_saphyr::from_str(TOLERANCES).expect("tolerances parse");
    t.get(name)
        .unwrap_or_else(|| panic!("tolerance `{name}` missing from reference/tolerances.yaml"))
        .value
}
