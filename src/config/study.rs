//! A study: stages chained by `from`, a matrix that expands a stage into
//! runs, and profiles that override what they name. Resolution turns a
//! study and a profile into runs, each a complete [`Experiment`] with its
//! content hash (the run id).
//!
//! ```yaml
//! name: lowres
//! stages:
//!   relax: { setup: { kind: disk, ... }, physics: ..., integrator: { duration: 8000 yr } }
//!   dust:  { from: relax, add_dust: { grains: { density: 1 g/cm3 }, dust_to_gas: 0.01 }, ... }
//! matrix: { grain_size: [10 m, 1 mm, 1 um] }
//! profiles: { smoke: { n_gas: 1500, stages: { relax: { duration: 100 yr } } } }
//! ```
//!
//! A file without `stages:` is a single experiment: one stage named after
//! it, run through the same cache.

use super::quantity::{self, Dimension};
use super::{
    AddDustConfig, ConfigError, Experiment, GrainConfig, IntegratorConfig, OutputsConfig,
    PhysicsConfig, SetupConfig,
};
use serde::{Deserialize, Serialize};
use serde_saphyr::Spanned;
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Bumped by every change that alters results: with the crate version it
/// enters each run id, so a cache outlives the commits that change no
/// result and no more.
///
/// - 1: the first cache (issue 13);
/// - 2: block steps stop a particle at the accretion sphere inside its
///   star sub-cycles, whose length follows the current radius (small
///   grains plunging from the inner disk were ejected);
/// - 3: the integrated drag coupling, the default without back-reaction
///   (issue 19);
/// - 4: neighbour lists patched where a few h outgrew them, and the
///   symmetric lists walked per leaf (issue 20): the same neighbours in
///   another order, so sums differ at round-off;
/// - 5: snapshots carry the realised drag (`DragAcceleration`,
///   `DragStep`), which the audit's coupling check reads (issue 21);
/// - 6: the integrated drag couples each grain to the SPH gas velocity at
///   its position as it changes along the grain's path (the neighbours'
///   accelerations, the star's included, and their motion through the
///   grain's kernel), not to its neighbours' velocities extrapolated with
///   their hydrodynamic accelerations (issue 31). Gas-only runs are
///   bitwise those of 5;
/// - 7: at a block cycle's last tick the grains close after the pair
///   kicks, which complete the gas's synchronised velocity (before, the
///   snapshots' grains were closed against the gas without them: tracers
///   stored 6e-3 Omega z of slip in the 25 000-gas disk, issue 31);
/// - 8: an integrated drag step opens with the acceleration of the gas at
///   the grain its last step's closing realised (`drag.gas_acceleration:
///   last_step`), not its neighbours' mean acceleration, which misses the
///   support the SPH gas's velocity noise gives it: the grains' drift
///   (their positions) follows the flow they sit in as their velocities
///   already did (issue 31). Gas-only runs do not reach the changed code
///   (they have no drag): their bits are those of 5.
pub const RESULTS_VERSION: u32 = 8;

/// The results version of runs without drag (the gas relaxations): what
/// their run ids hash in place of [`RESULTS_VERSION`]. A change of the drag
/// alone then leaves every relaxation in the cache (a 160 000-gas one costs
/// hours). Their bits have not moved since 5; this stays at 8, the value
/// their ids were pinned with, and is raised by any change that moves a
/// gas-only run's bits (raise [`RESULTS_VERSION`] with it: it is never
/// below this).
pub const GAS_RESULTS_VERSION: u32 = 8;

const _: () = assert!(GAS_RESULTS_VERSION <= RESULTS_VERSION);

/// The results version a run's id and manifest carry:
/// [`GAS_RESULTS_VERSION`] for a run without drag, else [`RESULTS_VERSION`].
pub fn results_version(e: &Experiment) -> u32 {
    if e.physics.drag.is_none() {
        GAS_RESULTS_VERSION
    } else {
        RESULTS_VERSION
    }
}

fn d_seed() -> u64 {
    1
}
fn d_one() -> usize {
    1
}

/// A study file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    /// Short name.
    pub name: String,
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Seed of every random number drawn by the setups.
    #[serde(default = "d_seed")]
    pub seed: u64,
    /// The stages, by name.
    pub stages: BTreeMap<String, Stage>,
    /// Parameter lists that expand the stages which use them into runs.
    #[serde(default)]
    pub matrix: Option<Matrix>,
    /// Named overrides.
    #[serde(default)]
    pub profiles: BTreeMap<String, Profile>,
}

/// One stage: an experiment that starts from a setup or from the final
/// snapshot of another stage.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stage {
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// The stage whose final snapshot this one starts from.
    #[serde(default)]
    pub from: Option<Spanned<String>>,
    /// Initial conditions (a stage without `from`).
    #[serde(default)]
    pub setup: Option<SetupConfig>,
    /// Dust laid on the gas at the start; `grains.size` may come from the
    /// matrix's `grain_size`.
    #[serde(default)]
    pub add_dust: Option<StageDust>,
    /// Physics.
    pub physics: PhysicsConfig,
    /// Integration; give `duration` (from the stage's start).
    pub integrator: IntegratorConfig,
    /// Snapshots besides the initial and final ones.
    #[serde(default)]
    pub outputs: Option<OutputsConfig>,
}

/// `add_dust` of a stage: as [`AddDustConfig`], the size optional.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StageDust {
    /// Grain size (or the matrix's `grain_size`) and density.
    pub grains: StageGrains,
    /// Dust mass over gas mass.
    pub dust_to_gas: f64,
    /// Dust particles per gas particle (default 1).
    #[serde(default = "d_one")]
    pub per_gas: usize,
    /// Further species, each with its grains and dust-to-gas ratio, laid
    /// the same way (default none).
    #[serde(default)]
    pub more_species: Vec<crate::config::DustSpeciesConfig>,
}

/// Grains of a stage.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StageGrains {
    /// Radius, e.g. `1 mm`; leave it out to take the matrix's `grain_size`.
    #[serde(default, with = "quantity::length_cm::option")]
    pub size: Option<f64>,
    /// Intrinsic density, e.g. `1 g/cm3`.
    #[serde(with = "quantity::density_g_cm3")]
    pub density: f64,
}

/// The parameter lists a matrix may expand.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct Matrix {
    /// Grain sizes: one run of every dust-adding stage per size.
    #[serde(with = "quantity::length_list")]
    pub grain_size: Vec<f64>,
}

/// A profile: what it names replaces the file's value.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Profile {
    /// Free text.
    #[serde(default)]
    pub description: String,
    /// Gas particles of every disk setup.
    #[serde(default)]
    pub n_gas: Option<usize>,
    /// Per-stage overrides.
    #[serde(default)]
    pub stages: BTreeMap<String, StageOverride>,
    /// A different matrix (e.g. fewer sizes).
    #[serde(default)]
    pub matrix: Option<Matrix>,
    /// Resources of each Slurm array task.
    #[serde(default)]
    pub slurm: SlurmResources,
}

/// What a profile may override in a stage.
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StageOverride {
    /// Length of the stage.
    #[serde(default, with = "quantity::time_yr::option")]
    pub duration: Option<f64>,
    /// Largest timestep.
    #[serde(default, with = "quantity::time_yr::option")]
    pub dt_max: Option<f64>,
    /// Output schedule.
    #[serde(default)]
    pub outputs: Option<OutputsConfig>,
    /// Checkpoint interval, wall seconds.
    #[serde(default)]
    pub checkpoint_every_wall_s: Option<f64>,
}

fn d_cpus() -> usize {
    2
}
fn d_time() -> String {
    "04:00:00".into()
}
fn d_mem() -> String {
    "8G".into()
}

/// Slurm resources of one array task.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SlurmResources {
    /// CPUs per task (the run's rayon threads).
    #[serde(default = "d_cpus")]
    pub cpus_per_task: usize,
    /// Wall-time limit, `HH:MM:SS`.
    #[serde(default = "d_time")]
    pub time: String,
    /// Memory per task, e.g. `8G`.
    #[serde(default = "d_mem")]
    pub mem: String,
    /// Partition (default: the cluster's default).
    #[serde(default)]
    pub partition: Option<String>,
}

impl Default for SlurmResources {
    fn default() -> Self {
        SlurmResources {
            cpus_per_task: d_cpus(),
            time: d_time(),
            mem: d_mem(),
            partition: None,
        }
    }
}

/// One run of a resolved study.
#[derive(Debug, Clone)]
pub struct RunSpec {
    /// Content hash of the resolved config, the upstream id and the results
    /// version (16 hex digits).
    pub id: String,
    /// The stage it is a run of.
    pub stage: String,
    /// Its matrix point, e.g. `grain_size = 1 mm`.
    pub point: Option<String>,
    /// The run whose final snapshot it starts from.
    pub upstream: Option<String>,
    /// The complete experiment; a run with an upstream has
    /// `setup: { kind: snapshot, path: "run:<upstream id>" }`.
    pub experiment: Experiment,
}

impl RunSpec {
    /// `dust[grain_size = 1 mm]`.
    pub fn label(&self) -> String {
        match &self.point {
            Some(p) => format!("{}[{p}]", self.stage),
            None => self.stage.clone(),
        }
    }
}

/// A study resolved under one profile: its runs in dependency order.
#[derive(Debug, Clone)]
pub struct Study {
    /// The file.
    pub file: PathBuf,
    /// Its name.
    pub name: String,
    /// The profile (None: the file as written).
    pub profile: Option<String>,
    /// Runs, every one after its upstream.
    pub runs: Vec<RunSpec>,
    /// Stage names in dependency order.
    pub stage_order: Vec<String>,
    /// Slurm resources of the profile.
    pub slurm: SlurmResources,
}

fn loc(file: &Path, s: &Spanned<String>) -> String {
    format!(
        "{}:{}:{}",
        file.display(),
        s.referenced.line(),
        s.referenced.column()
    )
}

fn invalid(file: &Path, key: &str, value: String, allowed: String) -> ConfigError {
    ConfigError::Invalid {
        file: file.to_path_buf(),
        key: key.into(),
        value,
        allowed,
    }
}

impl Study {
    /// Read a study (or a single experiment) and resolve it under `profile`.
    pub fn load(path: &Path, profile: Option<&str>) -> Result<Study, ConfigError> {
        let text = std::fs::read_to_string(path).map_err(|e| ConfigError::Io {
            file: path.to_path_buf(),
            message: e.to_string(),
        })?;
        Self::from_yaml(&text, path, profile)
    }

    /// Parse and resolve YAML text; `path` names it in errors.
    pub fn from_yaml(text: &str, path: &Path, profile: Option<&str>) -> Result<Study, ConfigError> {
        if !is_study(text) {
            let e = Experiment::from_yaml(text, path)?;
            if let Some(p) = profile {
                return Err(invalid(
                    path,
                    "--profile",
                    format!("`{p}`"),
                    "no profile: this file is a single experiment (no `stages:`, no `profiles:`)"
                        .into(),
                ));
            }
            let spec = RunSpec {
                id: run_id(&e, None),
                stage: e.name.clone(),
                point: None,
                upstream: None,
                experiment: e,
            };
            return Ok(Study {
                file: path.to_path_buf(),
                name: spec.stage.clone(),
                profile: None,
                stage_order: vec![spec.stage.clone()],
                runs: vec![spec],
                slurm: SlurmResources::default(),
            });
        }
        let f: StudyFile =
            serde_saphyr::from_str(text).map_err(|e| super::parse_error(&e, text, path))?;
        f.resolve(path, profile).map_err(|e| e.located(text))
    }

    /// The run with this id.
    pub fn run(&self, id: &str) -> Option<&RunSpec> {
        self.runs.iter().find(|r| r.id == id)
    }
}

/// A file is a study when it has a top-level `stages:` key.
pub fn is_study(text: &str) -> bool {
    text.lines().any(|l| l.starts_with("stages:"))
}

/// The run id: SHA-256 of the crate version, the run's [`results_version`], the
/// upstream id and the resolved config written exactly in code units
/// (without its name, description and checkpoint intervals).
pub fn run_id(e: &Experiment, upstream: Option<&str>) -> String {
    // the name and description label the run and change no result: two
    // studies with one identical relaxation share it
    let mut e = e.clone();
    e.name.clear();
    e.description.clear();
    // how often checkpoints are written changes no result either (resume
    // is bitwise)
    e.integrator.checkpoint_every_wall_s = 0.0;
    e.integrator.checkpoint_every_steps = None;
    let yaml = quantity::with_style(quantity::Style::Code, || e.to_yaml());
    let mut h = Sha256::new();
    h.update(env!("CARGO_PKG_VERSION").as_bytes());
    h.update(b"\0");
    h.update(results_version(&e).to_le_bytes());
    h.update(upstream.unwrap_or("").as_bytes());
    h.update(b"\0");
    h.update(yaml.as_bytes());
    let d = h.finalize();
    d.iter().take(8).map(|b| format!("{b:02x}")).collect()
}

impl StudyFile {
    fn stage_order(&self, file: &Path) -> Result<Vec<String>, ConfigError> {
        for (name, s) in &self.stages {
            match (&s.from, &s.setup) {
                (Some(from), _) if !self.stages.contains_key(&from.value) => {
                    return Err(invalid(
                        file,
                        &format!("stages.{name}.from"),
                        format!("`{}` (at {})", from.value, loc(file, from)),
                        format!(
                            "the name of another stage: {}",
                            self.stages.keys().cloned().collect::<Vec<_>>().join(", ")
                        ),
                    ))
                }
                (Some(from), Some(_)) => {
                    return Err(invalid(
                        file,
                        &format!("stages.{name}.setup"),
                        format!(
                            "a setup beside `from: {}` (at {})",
                            from.value,
                            loc(file, from)
                        ),
                        "one of `from` (start from another stage's final snapshot) or `setup`"
                            .into(),
                    ))
                }
                (None, None) => {
                    return Err(invalid(
                        file,
                        &format!("stages.{name}"),
                        "neither `from` nor `setup`".into(),
                        "one of `from: <stage>` or `setup: {kind: ...}`".into(),
                    ))
                }
                _ => {}
            }
        }
        // depth-first, reporting the first cycle met
        let mut order: Vec<String> = Vec::new();
        for start in self.stages.keys() {
            let mut path: Vec<String> = Vec::new();
            let mut cur = start.clone();
            while !order.contains(&cur) {
                if path.contains(&cur) {
                    path.push(cur.clone());
                    let at = self.stages[start]
                        .from
                        .as_ref()
                        .map(|f| loc(file, f))
                        .unwrap_or_default();
                    return Err(invalid(
                        file,
                        &format!("stages.{start}.from"),
                        format!("a cycle {} (at {at})", path.join(" -> ")),
                        "stages whose `from` chain ends at a stage with a `setup`".into(),
                    ));
                }
                path.push(cur.clone());
                match &self.stages[&cur].from {
                    Some(f) => cur = f.value.clone(),
                    None => break,
                }
            }
            for s in path.into_iter().rev() {
                if !order.contains(&s) {
                    order.push(s);
                }
            }
        }
        Ok(order)
    }

    fn resolve(self, file: &Path, profile: Option<&str>) -> Result<Study, ConfigError> {
        let order = self.stage_order(file)?;
        let prof = match profile {
            None => Profile::default(),
            Some(p) => self.profiles.get(p).cloned().ok_or_else(|| {
                invalid(
                    file,
                    "--profile",
                    format!("`{p}`"),
                    if self.profiles.is_empty() {
                        "none: this file defines no `profiles:`".into()
                    } else {
                        format!(
                            "a profile of the file: {}",
                            self.profiles.keys().cloned().collect::<Vec<_>>().join(", ")
                        )
                    },
                )
            })?,
        };
        let pname = profile.unwrap_or("");
        for k in prof.stages.keys() {
            if !self.stages.contains_key(k) {
                return Err(invalid(
                    file,
                    &format!("profiles.{pname}.stages.{k}"),
                    format!("`{k}`"),
                    format!(
                        "the name of a stage: {}",
                        self.stages.keys().cloned().collect::<Vec<_>>().join(", ")
                    ),
                ));
            }
        }
        let matrix = prof.matrix.clone().or(self.matrix.clone());
        if let Some(m) = &matrix {
            if m.grain_size.is_empty() {
                return Err(invalid(
                    file,
                    "matrix.grain_size",
                    "[]".into(),
                    "at least one grain size".into(),
                ));
            }
            for (k, &size) in m.grain_size.iter().enumerate() {
                let cm = size * crate::units::LENGTH_CM;
                if !(super::GRAIN_SIZE_MIN_CM..=super::GRAIN_SIZE_MAX_CM).contains(&cm) {
                    return Err(invalid(
                        file,
                        &format!("matrix.grain_size[{k}]"),
                        quantity::format(size, Dimension::Length, "cm"),
                        super::GRAIN_SIZE_RANGE.into(),
                    ));
                }
            }
        }
        // (stage, point) -> (id, t_end)
        let mut done: BTreeMap<(String, Option<usize>), (String, f64)> = BTreeMap::new();
        let mut runs = Vec::new();
        for name in &order {
            let st = &self.stages[name];
            let ov = prof.stages.get(name).cloned().unwrap_or_default();
            let uses_matrix = st
                .add_dust
                .as_ref()
                .is_some_and(|d| d.grains.size.is_none());
            if uses_matrix && matrix.is_none() {
                return Err(invalid(
                    file,
                    &format!("stages.{name}.add_dust.grains.size"),
                    "missing".into(),
                    "a grain size (e.g. `size: 1 mm`), or a `matrix: { grain_size: [...] }`".into(),
                ));
            }
            // points: the matrix's for a stage that uses it or whose upstream does
            let up = st.from.as_ref().map(|f| f.value.clone());
            let up_points: Vec<Option<usize>> = match &up {
                Some(u) => done
                    .keys()
                    .filter(|(s, _)| s == u)
                    .map(|(_, p)| *p)
                    .collect(),
                None => vec![None],
            };
            let points: Vec<(Option<usize>, Option<usize>)> = if uses_matrix {
                let n = matrix.as_ref().map_or(0, |m| m.grain_size.len());
                let mut v = Vec::new();
                for k in 0..n {
                    // an upstream expanded by the matrix pairs point by point
                    let u = if up_points.contains(&Some(k)) {
                        Some(k)
                    } else {
                        up_points[0]
                    };
                    v.push((Some(k), u));
                }
                v
            } else {
                up_points.iter().map(|p| (*p, *p)).collect()
            };
            for (point, up_point) in points {
                let upstream = up.as_ref().map(|u| done[&(u.clone(), up_point)].clone());
                let mut integrator = st.integrator;
                let duration = ov.duration.or(integrator.duration);
                let t_start = upstream.as_ref().map_or(0.0, |u| u.1);
                let key = format!("stages.{name}.integrator.duration");
                match (duration, integrator.t_end.is_nan()) {
                    (Some(d), true) => {
                        if !(d.is_finite() && d > 0.0) {
                            return Err(invalid(
                                file,
                                &key,
                                quantity::format(d, Dimension::Time, "yr"),
                                "a time > 0".into(),
                            ));
                        }
                        integrator.t_end = t_start + d;
                    }
                    _ => {
                        return Err(invalid(
                            file,
                            &format!("stages.{name}.integrator"),
                            "t_end".into(),
                            "`duration` (e.g. `duration: 8000 yr`, counted from the stage's start) and no `t_end`".into(),
                        ))
                    }
                }
                integrator.duration = None;
                if let Some(d) = ov.dt_max {
                    integrator.dt_max = Some(d);
                }
                if let Some(c) = ov.checkpoint_every_wall_s {
                    integrator.checkpoint_every_wall_s = c;
                }
                let mut setup = match &upstream {
                    Some((id, _)) => SetupConfig::Snapshot {
                        path: format!("run:{id}"),
                    },
                    None => st.setup.clone().expect("checked: setup or from"),
                };
                if let (Some(n), SetupConfig::Disk { n_gas, .. }) = (prof.n_gas, &mut setup) {
                    *n_gas = n;
                }
                let add_dust = st.add_dust.as_ref().map(|d| AddDustConfig {
                    grains: GrainConfig {
                        size: d.grains.size.unwrap_or_else(|| {
                            matrix.as_ref().expect("checked").grain_size
                                [point.expect("matrix point")]
                        }),
                        density: d.grains.density,
                    },
                    dust_to_gas: d.dust_to_gas,
                    per_gas: d.per_gas,
                    more_species: d.more_species.clone(),
                });
                let point_text = point.filter(|_| uses_matrix).map(|k| {
                    let s = matrix.as_ref().expect("checked").grain_size[k];
                    format!("grain_size = {}", grain_label(s))
                });
                let e = Experiment {
                    name: match &point_text {
                        Some(_) => format!(
                            "{}_{}_{}",
                            self.name,
                            name,
                            grain_label(
                                add_dust
                                    .as_ref()
                                    .expect("matrix stage adds dust")
                                    .grains
                                    .size
                            )
                            .replace(' ', "")
                        ),
                        None => format!("{}_{}", self.name, name),
                    },
                    description: st.description.clone(),
                    seed: self.seed,
                    setup,
                    physics: st.physics,
                    integrator,
                    add_dust,
                    outputs: ov.outputs.clone().or(st.outputs.clone()),
                };
                let outputs_key = match ov.outputs {
                    Some(_) => format!("profiles.{pname}.stages.{name}.outputs"),
                    None => format!("stages.{name}.outputs"),
                };
                if let Some((k, t)) = e
                    .outputs
                    .as_ref()
                    .and_then(|o| o.beyond(integrator.t_end - t_start))
                {
                    return Err(invalid(
                        file,
                        &format!("{outputs_key}.{k}"),
                        quantity::format(t, Dimension::Time, "yr"),
                        format!(
                            "a time within the stage: at most its duration, {} \
                             (outputs are counted from the stage's start, t = {})",
                            quantity::format(integrator.t_end - t_start, Dimension::Time, "yr"),
                            quantity::format(t_start, Dimension::Time, "yr")
                        ),
                    ));
                }
                let at = |m: ConfigError| {
                    m.map_invalid(|f, k, v, a| (f, format!("stages.{name}.{k}"), v, a))
                };
                e.validate(file).map_err(at)?;
                let up_id = upstream.as_ref().map(|u| u.0.clone());
                let id = run_id(&e, up_id.as_deref());
                done.insert((name.clone(), point), (id.clone(), integrator.t_end));
                runs.push(RunSpec {
                    id,
                    stage: name.clone(),
                    point: point_text,
                    upstream: up_id,
                    experiment: e,
                });
            }
        }
        Ok(Study {
            file: file.to_path_buf(),
            name: self.name,
            profile: profile.map(str::to_string),
            runs,
            stage_order: order,
            slurm: prof.slurm,
        })
    }
}

pub use crate::units::grain_label;

/// Whether a `--only key=value` filter selects a run: `grain_size=1mm`
/// compares the sizes in code units; `stage=dust` the stage name.
pub fn only_matches(run: &RunSpec, filter: &str) -> Result<bool, String> {
    let Some((k, v)) = filter.split_once('=') else {
        return Err(format!(
            "--only `{filter}`: expected key=value, e.g. grain_size=1mm or stage=dust"
        ));
    };
    match k.trim() {
        "stage" => Ok(run.stage == v.trim()),
        "grain_size" => {
            let want = quantity::parse(v, Dimension::Length).map_err(|e| format!("--only: {e}"))?;
            Ok(run.point.is_some()
                && run
                    .experiment
                    .add_dust
                    .as_ref()
                    .is_some_and(|a| (a.grains.size / want - 1.0).abs() < 1e-9))
        }
        other => Err(format!("--only `{other}`: allowed keys: grain_size, stage")),
    }
}
