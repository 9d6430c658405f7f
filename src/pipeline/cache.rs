//! The run cache: one directory per run id, with its manifest.
//!
//! `<runs>/<id>/manifest.json` records the id, the resolved config, the
//! commit, the state, the times, the threads and every output with its
//! SHA-256. A run is reused when its manifest says `done` and its final
//! snapshot's checksum matches; an interrupted or killed run resumes from
//! `checkpoint.h5`. Every file is written atomically (temp, fsync, rename),
//! so a crash leaves the previous manifest and a resumable checkpoint, or
//! nothing.

use crate::config::study::{results_version, RunSpec};
use crate::io::atomic;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The state of a run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum State {
    /// Not started.
    Pending,
    /// Started by a process (see `pid`); stale if that process is gone.
    Running,
    /// Stopped by Ctrl-C with a checkpoint; resumes.
    Interrupted,
    /// Finished; outputs listed with their checksums.
    Done,
    /// Stopped by an error (see `error`); rerunning resumes from the
    /// checkpoint if there is one.
    Failed,
}

impl State {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            State::Pending => "pending",
            State::Running => "running",
            State::Interrupted => "interrupted",
            State::Done => "done",
            State::Failed => "failed",
        }
    }
}

/// One output file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OutputRecord {
    /// File name inside the run directory.
    pub file: String,
    /// Simulated time, years.
    pub time_yr: f64,
    /// SHA-256 of the file, hex.
    pub sha256: String,
}

/// Progress of a running run, for `dustsph status`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ProgressRecord {
    /// Simulated time now, years.
    pub t_yr: f64,
    /// Start, years.
    pub t_start_yr: f64,
    /// End, years.
    pub t_end_yr: f64,
    /// Wall seconds of this process so far.
    pub wall_s: f64,
}

/// `manifest.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// The run id.
    pub id: String,
    /// Study, stage and matrix point.
    pub study: String,
    /// Stage.
    pub stage: String,
    /// Matrix point, e.g. `grain_size = 1 mm`.
    pub point: Option<String>,
    /// Upstream run id.
    pub upstream: Option<String>,
    /// Crate version and results version the id was made with.
    pub version: String,
    /// The resolved config, physical units.
    pub config: String,
    /// The resolved config exactly in code units (what the id hashes).
    pub config_code: String,
    /// Commit of the code that ran it (`git describe`), or `unknown`.
    pub commit: String,
    /// State.
    pub state: State,
    /// Start of the first attempt, RFC 3339 UTC.
    pub started: Option<String>,
    /// End, RFC 3339 UTC.
    pub ended: Option<String>,
    /// Wall seconds over every attempt.
    pub wall_s: f64,
    /// Rayon threads of the last attempt.
    pub threads: usize,
    /// Process id of the last attempt.
    pub pid: Option<u32>,
    /// Attempts (1 + resumes).
    pub attempts: u32,
    /// Particle updates of the last attempt.
    pub updates: u64,
    /// Outputs in time order (the final snapshot last), when done.
    pub outputs: Vec<OutputRecord>,
    /// Progress while running.
    pub progress: Option<ProgressRecord>,
    /// The error of a failed run.
    pub error: Option<String>,
    /// SHA-256 of the names and values of `reference/tolerances.yaml` as
    /// compiled into the binary that ran it ([`crate::tolerances::tolerances_sha256`]) (pre-registration: the report flags an audit whose
    /// tolerances changed after the runs it judges). Absent in manifests
    /// written before issue 21.
    #[serde(default)]
    pub tolerances_sha256: Option<String>,
}

/// The cache directory: `--runs DIR`, else `$DUSTSPH_RUNS`, else
/// `$XDG_CACHE_HOME/dustsph`, else `~/.cache/dustsph` (outside any work
/// tree and the temporary directory, so that a run's checkpoints outlive a
/// fresh checkout and a reboot), else `./runs` where no home is known.
pub fn runs_dir(flag: Option<&Path>) -> PathBuf {
    let var = |k: &str| {
        std::env::var_os(k)
            .filter(|v| !v.is_empty())
            .map(PathBuf::from)
    };
    flag.map(Path::to_path_buf)
        .or_else(|| var("DUSTSPH_RUNS"))
        .or_else(|| var("XDG_CACHE_HOME").map(|d| d.join("dustsph")))
        .or_else(|| var("HOME").map(|d| d.join(".cache").join("dustsph")))
        .unwrap_or_else(|| PathBuf::from("runs"))
}

pub use crate::io::checksum::sha256_file;

/// Now, RFC 3339 UTC to the second.
pub fn now_rfc3339() -> String {
    humantime::format_rfc3339_seconds(std::time::SystemTime::now()).to_string()
}

/// The commit of the working tree the binary runs in, `unknown` outside
/// git (`-dirty` when it has uncommitted changes).
pub fn current_commit() -> String {
    std::process::Command::new("git")
        .args(["describe", "--always", "--dirty", "--abbrev=12"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "unknown".into())
}

/// One run's directory in the cache.
#[derive(Debug, Clone)]
pub struct RunDir {
    /// `<runs>/<id>`.
    pub dir: PathBuf,
}

impl RunDir {
    /// The directory of `id` under `runs`.
    pub fn new(runs: &Path, id: &str) -> Self {
        RunDir { dir: runs.join(id) }
    }

    /// `manifest.json`.
    pub fn manifest_path(&self) -> PathBuf {
        self.dir.join("manifest.json")
    }

    /// The manifest, if one was written (an unreadable one is an error).
    pub fn manifest(&self) -> Result<Option<Manifest>, String> {
        let p = self.manifest_path();
        match std::fs::read_to_string(&p) {
            Ok(t) => serde_json::from_str(&t)
                .map(Some)
                .map_err(|e| format!("{}: {e}", p.display())),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
            Err(e) => Err(format!("{}: {e}", p.display())),
        }
    }

    /// Write the manifest atomically.
    pub fn write_manifest(&self, m: &Manifest) -> Result<(), String> {
        std::fs::create_dir_all(&self.dir)
            .map_err(|e| format!("{}: cannot create: {e}", self.dir.display()))?;
        let text = serde_json::to_string_pretty(m).map_err(|e| e.to_string())?;
        atomic::write_bytes(&self.manifest_path(), text.as_bytes())
    }

    /// Whether the run is done and its final snapshot is intact.
    pub fn is_done(&self) -> bool {
        let Ok(Some(m)) = self.manifest() else {
            return false;
        };
        m.state == State::Done
            && m.outputs
                .last()
                .is_some_and(|o| sha256_file(&self.dir.join(&o.file)).is_ok_and(|s| s == o.sha256))
    }

    /// The checkpoint's path.
    pub fn checkpoint(&self) -> PathBuf {
        self.dir.join("checkpoint.h5")
    }
}

/// A fresh manifest for a run.
pub fn new_manifest(study: &str, run: &RunSpec) -> Manifest {
    use crate::config::quantity::{with_style, Style};
    Manifest {
        id: run.id.clone(),
        study: study.into(),
        stage: run.stage.clone(),
        point: run.point.clone(),
        upstream: run.upstream.clone(),
        version: format!(
            "{}+r{}",
            env!("CARGO_PKG_VERSION"),
            results_version(&run.experiment)
        ),
        config: run.experiment.to_yaml(),
        config_code: with_style(Style::Code, || run.experiment.to_yaml()),
        commit: current_commit(),
        state: State::Pending,
        started: None,
        ended: None,
        wall_s: 0.0,
        threads: 0,
        pid: None,
        attempts: 0,
        updates: 0,
        outputs: Vec::new(),
        progress: None,
        error: None,
        tolerances_sha256: Some(crate::tolerances::tolerances_sha256()),
    }
}

/// Whether process `pid` is alive and a dustsph (its command line names
/// it: a pid reused by another program does not hold a run).
pub fn dustsph_alive(pid: u32) -> bool {
    std::fs::read(format!("/proc/{pid}/cmdline"))
        .is_ok_and(|c| c.windows(7).any(|w| w == b"dustsph"))
}
