//! Run what is missing of a study, in dependency order, sharing the cores
//! between independent runs.
//!
//! Each run executes in its own rayon pool. Results are bitwise the same
//! for any thread count (gather loops, fixed-order reductions), so how the
//! cores are shared never changes a result, only the wall time.

use super::cache::{self, Manifest, OutputRecord, ProgressRecord, RunDir, State};
use crate::config::study::{RunSpec, Study};
use crate::io::snapshot::Provenance;
use crate::runner::{self, Naming, RunOptions};
use crate::simulation::{Observer, Simulation};
use crate::units;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::mpsc;

/// How to execute.
#[derive(Debug, Clone)]
pub struct ExecOptions {
    /// The run cache.
    pub runs: PathBuf,
    /// Cores to use in all (default: rayon's).
    pub threads: usize,
    /// No progress bars or lines.
    pub quiet: bool,
    /// Only the runs these `--only` filters select (and their upstreams).
    pub only: Vec<String>,
    /// Only this run id (and nothing else: its upstream must be done).
    pub only_id: Option<String>,
}

/// What happened to one run.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// Found done in the cache.
    Cached,
    /// Not in the cache; its shipped initial condition (a relaxation
    /// committed in [`crate::io::shipped::DIR`]) stands in for it.
    Shipped(PathBuf),
    /// Computed (resumed: from a checkpoint), with its wall seconds.
    Computed {
        /// Wall seconds of this process's part.
        wall_s: f64,
        /// Whether it resumed from a checkpoint.
        resumed: bool,
    },
    /// Failed with a message.
    Failed(String),
    /// Not run: its upstream failed or was interrupted.
    Skipped,
    /// Stopped by Ctrl-C with a checkpoint.
    Interrupted,
}

/// The runs of a study that `opts` selects, in dependency order: the runs
/// the filters select plus every upstream they need.
pub fn selected<'a>(study: &'a Study, opts: &ExecOptions) -> Result<Vec<&'a RunSpec>, String> {
    if let Some(id) = &opts.only_id {
        return study
            .run(id)
            .map(|r| vec![r])
            .ok_or_else(|| format!("--id {id}: no run of {} has this id", study.file.display()));
    }
    let mut keep: Vec<bool> = Vec::with_capacity(study.runs.len());
    for r in &study.runs {
        let mut k = true;
        for f in &opts.only {
            k &= crate::config::study::only_matches(r, f)?;
        }
        keep.push(k);
    }
    if !opts.only.is_empty() && !keep.iter().any(|&k| k) {
        return Err(format!(
            "--only {}: selects no run of {}",
            opts.only.join(" "),
            study.file.display()
        ));
    }
    // upstreams of the kept runs (runs come after their upstreams)
    for i in (0..study.runs.len()).rev() {
        if keep[i] {
            if let Some(u) = &study.runs[i].upstream {
                let j = study
                    .runs
                    .iter()
                    .position(|r| &r.id == u)
                    .expect("upstream");
                keep[j] = true;
            }
        }
    }
    Ok(study
        .runs
        .iter()
        .zip(keep)
        .filter(|(_, k)| *k)
        .map(|(r, _)| r)
        .collect())
}

/// Writes the manifest's progress every few wall seconds.
struct ManifestProgress {
    dir: RunDir,
    manifest: Manifest,
    t_start: f64,
    t_end: f64,
    started: std::time::Instant,
    last: std::time::Instant,
}

impl Observer for ManifestProgress {
    fn mid_cycle(&mut self, sim: &Simulation) -> Result<(), String> {
        self.observe(sim)
    }

    fn observe(&mut self, sim: &Simulation) -> Result<(), String> {
        if self.last.elapsed().as_secs_f64() < 5.0 {
            return Ok(());
        }
        self.last = std::time::Instant::now();
        self.manifest.progress = Some(ProgressRecord {
            t_yr: units::code_to_years(runner::time_reached(sim)),
            t_start_yr: units::code_to_years(self.t_start),
            t_end_yr: units::code_to_years(self.t_end),
            wall_s: self.started.elapsed().as_secs_f64(),
        });
        self.dir.write_manifest(&self.manifest)
    }
}

fn run_one(
    study: &Study,
    run: &RunSpec,
    opts: &ExecOptions,
    threads: usize,
    bar: Option<indicatif::ProgressBar>,
) -> Outcome {
    let dir = RunDir::new(&opts.runs, &run.id);
    let previous = dir.manifest().ok().flatten();
    // a run another live process is computing is not started twice (two
    // processes would write one directory's checkpoints and outputs)
    if let Some(p) = &previous {
        if let Some(pid) = p.pid.filter(|&pid| {
            p.state == State::Running && pid != std::process::id() && cache::dustsph_alive(pid)
        }) {
            return Outcome::Failed(format!(
                "{} {} is already running in process {pid} (its manifest: {}); not started twice: wait for it to finish, or stop it (kill {pid}: it keeps its checkpoint) and run again to resume",
                &run.id[..8],
                run.label(),
                dir.dir.join("manifest.json").display()
            ));
        }
    }
    let mut m = cache::new_manifest(&study.name, run);
    if let Some(p) = &previous {
        m.started = p.started.clone();
        m.wall_s = p.wall_s;
        m.attempts = p.attempts;
    }
    let resume = crate::io::checkpoint::exists(&dir.checkpoint());
    m.state = State::Running;
    m.started = m.started.or_else(|| Some(cache::now_rfc3339()));
    m.attempts += 1;
    m.threads = threads;
    m.pid = Some(std::process::id());
    if let Err(e) = dir.write_manifest(&m) {
        return Outcome::Failed(e);
    }
    let t_start = match &run.upstream {
        Some(u) => study
            .run(u)
            .map(|r| r.experiment.integrator.t_end)
            .unwrap_or(0.0),
        None => 0.0,
    };
    let mut mp = ManifestProgress {
        dir: dir.clone(),
        manifest: m.clone(),
        t_start,
        t_end: run.experiment.integrator.t_end,
        started: std::time::Instant::now(),
        last: std::time::Instant::now(),
    };
    let ropts = RunOptions {
        quiet: opts.quiet,
        resume,
        naming: Naming::Plain,
        runs: Some(opts.runs.clone()),
        bar,
        label: Some(format!("{} {}", &run.id[..8], run.label())),
    };
    let prov = Provenance::current();
    let result = match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool
            .install(|| runner::run_with(&run.experiment, &dir.dir, &prov, ropts, &mut [&mut mp])),
        Err(e) => Err(format!("cannot start {threads} threads: {e}")),
    };
    let wall = mp.started.elapsed().as_secs_f64();
    m.wall_s += wall;
    m.progress = None;
    m.ended = Some(cache::now_rfc3339());
    let outcome = match result {
        Ok(s) => {
            let mut outs = Vec::new();
            for o in &s.outputs {
                // the digest the snapshot was sealed with when written
                // (computed again only where no sidecar records it)
                let sealed = crate::io::checksum::recorded(&o.path).ok().flatten();
                match sealed.map_or_else(|| cache::sha256_file(&o.path), Ok) {
                    Ok(sha) => outs.push(OutputRecord {
                        file: o
                            .path
                            .file_name()
                            .map(|n| n.to_string_lossy().into_owned())
                            .unwrap_or_default(),
                        time_yr: units::code_to_years(o.time),
                        sha256: sha,
                    }),
                    Err(e) => return Outcome::Failed(e),
                }
            }
            m.outputs = outs;
            m.updates = s.stats.updates;
            m.state = State::Done;
            m.error = None;
            // the finished run needs no checkpoint
            crate::io::checkpoint::remove(&dir.checkpoint());
            Outcome::Computed {
                wall_s: wall,
                resumed: s.resumed,
            }
        }
        Err(e) if e.starts_with(runner::INTERRUPTED) => {
            m.state = State::Interrupted;
            m.error = Some(e);
            Outcome::Interrupted
        }
        Err(e) => {
            m.state = State::Failed;
            m.error = Some(e.clone());
            Outcome::Failed(e)
        }
    };
    if let Err(e) = dir.write_manifest(&m) {
        return Outcome::Failed(e);
    }
    outcome
}

/// The shipped file that stands in for run `r`, when the cache has not
/// started it and every selected run that needs it only starts from it: a
/// relaxation shipped with the repository is taken, verified, instead of
/// recomputed. A run the cache holds part of (a checkpoint) is resumed
/// instead.
fn shipped_stand_in(
    r: &RunSpec,
    selected: &[&RunSpec],
    runs: &Path,
) -> Result<Option<PathBuf>, String> {
    let Some(path) = crate::io::shipped::find(&r.id) else {
        return Ok(None);
    };
    let dir = RunDir::new(runs, &r.id);
    if crate::io::checkpoint::exists(&dir.checkpoint()) {
        return Ok(None);
    }
    // selected alone (`--only stage=relax`), the user asks for the run
    // itself, not for what follows it
    if !selected
        .iter()
        .any(|x| x.upstream.as_deref() == Some(r.id.as_str()))
    {
        return Ok(None);
    }
    crate::io::shipped::verify(&path)?;
    Ok(Some(path))
}

/// Run what is missing; report each selected run's outcome in order.
pub fn execute(study: &Study, opts: &ExecOptions) -> Result<Vec<(String, Outcome)>, String> {
    let runs = selected(study, opts)?;
    std::fs::create_dir_all(&opts.runs)
        .map_err(|e| format!("{}: cannot create: {e}", opts.runs.display()))?;
    let mut outcome: BTreeMap<String, Outcome> = BTreeMap::new();
    for r in &runs {
        if RunDir::new(&opts.runs, &r.id).is_done() {
            outcome.insert(r.id.clone(), Outcome::Cached);
            if !opts.quiet {
                eprintln!("{} {}: cached", &r.id[..8], r.label());
            }
        } else if let Some(path) = shipped_stand_in(r, &runs, &opts.runs)? {
            if !opts.quiet {
                eprintln!(
                    "{} {}: shipped ({}), not recomputed",
                    &r.id[..8],
                    r.label(),
                    path.display()
                );
            }
            outcome.insert(r.id.clone(), Outcome::Shipped(path));
        }
    }
    if let Some(id) = &opts.only_id {
        // a single run (a Slurm array task): its upstream must be done
        let r = runs[0];
        if let Some(u) = &r.upstream {
            if !RunDir::new(&opts.runs, u).is_done() && crate::io::shipped::find(u).is_none() {
                return Err(format!(
                    "run {id} ({}) starts from run {u}, which is not done in {}",
                    r.label(),
                    opts.runs.display()
                ));
            }
        }
    }
    let multi = indicatif::MultiProgress::new();
    let cores = opts.threads.max(1);
    let (tx, rx) = mpsc::channel::<(String, Outcome, usize)>();
    let mut free = cores;
    let mut in_flight: std::collections::BTreeSet<String> = Default::default();
    std::thread::scope(|scope| {
        loop {
            let stop = runner::INTERRUPT.load(std::sync::atomic::Ordering::SeqCst);
            // runs whose upstream is settled: skipped when it did not finish
            let mut ready: Vec<&RunSpec> = Vec::new();
            for r in &runs {
                if outcome.contains_key(&r.id) || in_flight.contains(&r.id) {
                    continue;
                }
                let up = r.upstream.as_ref().map(|u| {
                    if in_flight.contains(u) {
                        None
                    } else if runs.iter().any(|x| &x.id == u) {
                        outcome.get(u).cloned()
                    } else {
                        // outside the selection (a single --id run): checked done
                        Some(Outcome::Cached)
                    }
                });
                match up {
                    None => ready.push(r),
                    Some(Some(
                        Outcome::Cached | Outcome::Computed { .. } | Outcome::Shipped(_),
                    )) => ready.push(r),
                    Some(Some(_)) => {
                        outcome.insert(r.id.clone(), Outcome::Skipped);
                    }
                    Some(None) => {} // upstream running
                }
            }
            if stop {
                for r in &ready {
                    outcome.insert(r.id.clone(), Outcome::Skipped);
                }
                ready.clear();
            }
            // share the free cores among what can start now
            let n_ready = ready.len();
            for (k, r) in ready.into_iter().enumerate() {
                if free == 0 {
                    break;
                }
                let remaining = n_ready - k;
                let threads = (free / remaining.min(free)).max(1);
                free -= threads;
                in_flight.insert(r.id.clone());
                let tx = tx.clone();
                let bar = (!opts.quiet).then(|| multi.add(indicatif::ProgressBar::new(1000)));
                let id = r.id.clone();
                scope.spawn(move || {
                    let o = run_one(study, r, opts, threads, bar);
                    let _ = tx.send((id, o, threads));
                });
            }
            if in_flight.is_empty() {
                break;
            }
            let (id, o, threads) = rx.recv().expect("a worker reports");
            in_flight.remove(&id);
            free += threads;
            if !opts.quiet {
                let r = study.run(&id).expect("run");
                let line = match &o {
                    Outcome::Computed { wall_s, resumed } => format!(
                        "{} {}: done in {:.1} s{}",
                        &id[..8],
                        r.label(),
                        wall_s,
                        if *resumed { " (resumed)" } else { "" }
                    ),
                    Outcome::Failed(e) => format!("{} {}: FAILED: {e}", &id[..8], r.label()),
                    Outcome::Interrupted => {
                        format!(
                            "{} {}: interrupted, checkpoint written",
                            &id[..8],
                            r.label()
                        )
                    }
                    _ => String::new(),
                };
                let _ = multi.println(line);
            }
            outcome.insert(id, o);
        }
    });
    Ok(runs
        .iter()
        .map(|r| {
            (
                r.id.clone(),
                outcome.get(&r.id).cloned().unwrap_or(Outcome::Skipped),
            )
        })
        .collect())
}

/// One line of `dustsph status`.
#[derive(Debug, Clone, PartialEq)]
pub struct StatusLine {
    /// Run id.
    pub id: String,
    /// Stage and matrix point.
    pub label: String,
    /// State (`running (stale)` when its process is gone).
    pub state: String,
    /// Wall seconds so far.
    pub wall_s: f64,
    /// Estimated seconds left (running runs).
    pub eta_s: Option<f64>,
}

/// The state of every run of a study in the cache.
pub fn status(study: &Study, runs: &Path) -> Vec<StatusLine> {
    study
        .runs
        .iter()
        .map(|r| {
            let d = RunDir::new(runs, &r.id);
            let m = d.manifest().ok().flatten();
            let (state, wall_s, eta_s) = match &m {
                None if crate::io::shipped::find(&r.id).is_some() => {
                    ("shipped".to_string(), 0.0, None)
                }
                None => ("pending".to_string(), 0.0, None),
                Some(m) => {
                    let mut s = m.state.name().to_string();
                    if m.state == State::Done && !d.is_done() {
                        s = "corrupt (checksum)".into();
                    }
                    let alive = m.pid.is_some_and(cache::dustsph_alive);
                    if m.state == State::Running && !alive {
                        s = "running (stale: process gone; resumes)".into();
                    }
                    let (wall, eta) = match m.progress {
                        Some(p) if m.state == State::Running => {
                            let f = (p.t_yr - p.t_start_yr) / (p.t_end_yr - p.t_start_yr);
                            let eta = (f > 0.0).then(|| p.wall_s * (1.0 - f) / f);
                            (m.wall_s + p.wall_s, eta)
                        }
                        _ => (m.wall_s, None),
                    };
                    (s, wall, eta)
                }
            };
            StatusLine {
                id: r.id.clone(),
                label: r.label(),
                state,
                wall_s,
                eta_s,
            }
        })
        .collect()
}

/// The status table.
pub fn status_table(study: &Study, runs: &Path) -> String {
    let mut s = format!(
        "{} (profile {}), cache {}\n{:<16}  {:<28}  {:<12}  {:>9}  {:>8}\n",
        study.file.display(),
        study.profile.as_deref().unwrap_or("none"),
        runs.display(),
        "id",
        "run",
        "state",
        "wall [s]",
        "ETA [s]"
    );
    for l in status(study, runs) {
        s.push_str(&format!(
            "{:<16}  {:<28}  {:<12}  {:>9.1}  {:>8}\n",
            l.id,
            l.label,
            l.state,
            l.wall_s,
            l.eta_s.map_or("-".into(), |e| format!("{e:.0}"))
        ));
    }
    s
}

/// Ship a study's finished relaxations (its runs without upstream that the
/// cache holds done) into `to` ([`crate::io::shipped::ship`]). Returns the
/// shipped files.
pub fn ship(study: &Study, runs: &Path, to: &Path) -> Result<Vec<PathBuf>, String> {
    let mut out = Vec::new();
    for r in study.runs.iter().filter(|r| r.upstream.is_none()) {
        let d = RunDir::new(runs, &r.id);
        let m = match d.manifest()? {
            Some(m) if m.state == State::Done && d.is_done() => m,
            _ => {
                return Err(format!(
                    "{} ({}) is not done in {}: run it first (dustsph run {} --only stage={})",
                    r.id,
                    r.label(),
                    runs.display(),
                    study.file.display(),
                    r.stage
                ))
            }
        };
        let rec = crate::io::shipped::ShippedRecord {
            id: r.id.clone(),
            study: study.name.clone(),
            stage: r.stage.clone(),
            version: m.version.clone(),
            commit: m.commit.clone(),
            ended: m.ended.clone(),
            wall_s: m.wall_s,
            final_sha256: String::new(),
            sha256: String::new(),
            fields: Vec::new(),
            command: format!(
                "dustsph ship {}{}",
                study.file.display(),
                study
                    .profile
                    .as_ref()
                    .map_or(String::new(), |p| format!(" --profile {p}"))
            ),
        };
        out.push(crate::io::shipped::ship(
            &d.dir.join(runner::FINAL_SNAPSHOT),
            to,
            rec,
        )?);
    }
    Ok(out)
}
