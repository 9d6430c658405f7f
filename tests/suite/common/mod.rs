//! Shared test helpers: tolerances from reference/tolerances.yaml and the
//! verification experiment files.
#![allow(dead_code)]

use dustsph::config::Experiment;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One tolerance with its provenance.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerance {
    pub value: f64,
    pub source: String,
    pub reason: String,
}

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub fn tolerances() -> BTreeMap<String, Tolerance> {
    let path = root().join("reference/tolerances.yaml");
    let text = std::fs::read_to_string(&path).expect("reference/tolerances.yaml");
    serde_saphyr::from_str(&text).expect("tolerances parse")
}

/// The tolerance called `name`; panics if it is missing.
pub fn tol(name: &str) -> f64 {
    tolerances()
        .get(name)
        .unwrap_or_else(|| panic!("tolerance `{name}` missing from reference/tolerances.yaml"))
        .value
}

pub fn experiment(rel: &str) -> Experiment {
    let p = root().join(rel);
    Experiment::load(Path::new(&p)).unwrap_or_else(|e| panic!("{e}"))
}
