//! Relaxations shipped with the repository: a study's relaxed gas disk, the
//! initial condition of its dust stage, committed so that a user starts a
//! grain size at the paper's resolution in minutes instead of relaxing the
//! gas for hours.
//!
//! Each is three files in [`DIR`], named by the relaxation's run id:
//! `<id>.h5`, the run's `final.h5` reduced to the fields a later stage reads
//! ([`super::snapshot::write_initial_condition`], compressed); its SHA-256
//! sidecar `<id>.h5.sha256`; and `<id>.json`, its provenance
//! ([`ShippedRecord`]: study, stage, commit, the digest of the full
//! `final.h5` it was reduced from). When the run cache lacks a relaxation,
//! the runner takes its shipped file in place of the cache's `final.h5`
//! ([`find`]); the run ids do not change, and a dust run started from the
//! shipped file is bitwise the one started from the cache's.

use super::checksum;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Where shipped relaxations live, relative to the repository root.
pub const DIR: &str = "reference/relaxed";

/// The provenance of one shipped relaxation (`<id>.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShippedRecord {
    /// The relaxation's run id (the file's name).
    pub id: String,
    /// Study name.
    pub study: String,
    /// Stage name.
    pub stage: String,
    /// `crate version + r<results version>` of the run.
    pub version: String,
    /// The commit that made the run (`git describe`).
    pub commit: String,
    /// When the run ended (RFC 3339).
    pub ended: Option<String>,
    /// Its wall seconds.
    pub wall_s: f64,
    /// SHA-256 of the run's full `final.h5`.
    pub final_sha256: String,
    /// SHA-256 of the shipped file.
    pub sha256: String,
    /// The datasets per particle type it holds.
    pub fields: Vec<String>,
    /// The command that ships it again.
    pub command: String,
}

/// The directories searched for a shipped relaxation, in order:
/// `$DUSTSPH_SHIPPED` (one directory) when set, else [`DIR`] under the
/// working directory and under the repository the binary was built from.
pub fn dirs() -> Vec<PathBuf> {
    if let Some(d) = std::env::var_os("DUSTSPH_SHIPPED") {
        return vec![PathBuf::from(d)];
    }
    let mut out = vec![PathBuf::from(DIR)];
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join(DIR);
    if !out.iter().any(|d| same_dir(d, &built)) {
        out.push(built);
    }
    out
}

fn same_dir(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}

/// The shipped file of run `id`, if one of [`dirs`] has it.
pub fn find(id: &str) -> Option<PathBuf> {
    dirs()
        .into_iter()
        .map(|d| d.join(format!("{id}.h5")))
        .find(|p| p.is_file())
}

/// The provenance file beside a shipped file.
pub fn record_path(shipped: &Path) -> PathBuf {
    shipped.with_extension("json")
}

/// Read a shipped file's provenance.
pub fn record(shipped: &Path) -> Result<ShippedRecord, String> {
    let p = record_path(shipped);
    let text = std::fs::read_to_string(&p).map_err(|e| format!("{}: {e}", p.display()))?;
    serde_json::from_str(&text).map_err(|e| format!("{}: {e}", p.display()))
}

/// Verify a shipped file against its sidecar and its provenance's digest:
/// an altered or cut-short file is refused with what to do.
pub fn verify(shipped: &Path) -> Result<(), String> {
    let rec = record(shipped)?;
    let fix = "restore it (git checkout), or remove it to recompute the relaxation";
    match checksum::recorded(shipped)? {
        Some(s) if s == rec.sha256 => {}
        _ => {
            return Err(format!(
                "{}: its sidecar does not record the digest its provenance gives ({}); {fix}",
                shipped.display(),
                rec.sha256
            ))
        }
    }
    checksum::verify(shipped)
        .map(|_| ())
        .map_err(|e| format!("{e}; {fix}"))
}

/// Ship a finished run: reduce its `final.h5` into `out_dir/<id>.h5` with
/// its sidecar, and write `<id>.json`. Returns the shipped file's path.
pub fn ship(final_h5: &Path, out_dir: &Path, record: ShippedRecord) -> Result<PathBuf, String> {
    std::fs::create_dir_all(out_dir)
        .map_err(|e| format!("{}: cannot create: {e}", out_dir.display()))?;
    let to = out_dir.join(format!("{}.h5", record.id));
    let (sha, final_sha) = super::snapshot::write_initial_condition(final_h5, &to)?;
    let rec = ShippedRecord {
        final_sha256: final_sha,
        sha256: sha,
        fields: super::snapshot::READ_FIELDS
            .iter()
            .map(|s| s.to_string())
            .collect(),
        ..record
    };
    let text = serde_json::to_string_pretty(&rec).map_err(|e| e.to_string())? + "\n";
    super::atomic::write_bytes(&record_path(&to), text.as_bytes())?;
    Ok(to)
}
