//! The `dustsph` command line: thin wrappers over the library.

use clap::{Parser, Subcommand};
use dustsph::config::study::Study;
use dustsph::config::Experiment;
use dustsph::io::snapshot::{self, Provenance};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "dustsph",
    version,
    about = "Two-fluid gas + dust SPH for protoplanetary disks (Barriere-Fouchet et al. 2005)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run what is missing of a study (or a single experiment) through the
    /// run cache, in dependency order; finished runs are reused ("cached"),
    /// interrupted ones resume from their checkpoints.
    Run {
        /// Study or experiment YAML file.
        experiment: PathBuf,
        /// Profile of the study (e.g. smoke, quick, paper).
        #[arg(long)]
        profile: Option<String>,
        /// Only the runs with key=value (grain_size=1mm, stage=dust) and
        /// their upstreams; repeatable.
        #[arg(long)]
        only: Vec<String>,
        /// Only the run with this id (its upstream must be done): a Slurm
        /// array task.
        #[arg(long)]
        id: Option<String>,
        /// Run cache (default $DUSTSPH_RUNS, else ~/.cache/dustsph).
        #[arg(long)]
        runs: Option<PathBuf>,
        /// Cores in all (default: all); independent runs share them.
        #[arg(long)]
        threads: Option<usize>,
        /// No progress bars.
        #[arg(long)]
        quiet: bool,
        /// Outside the cache: write a single experiment's snapshots into
        /// this directory (`<name>_final.h5`).
        #[arg(long, conflicts_with_all = ["profile", "only", "id", "runs"])]
        out: Option<PathBuf>,
        /// With --out: resume from `<out>/<name>_checkpoint.h5` when it exists.
        #[arg(long, requires = "out")]
        resume: bool,
    },
    /// Ship a study's finished relaxation with the repository: its final
    /// snapshot, reduced to what the dust stage reads and compressed, into
    /// reference/relaxed/<id>.h5 with its SHA-256 and provenance. A cache
    /// without the relaxation then starts the dust runs from it.
    Ship {
        /// Study YAML file.
        experiment: PathBuf,
        /// Profile.
        #[arg(long)]
        profile: Option<String>,
        /// Run cache (default $DUSTSPH_RUNS, else ~/.cache/dustsph).
        #[arg(long)]
        runs: Option<PathBuf>,
        /// Where to write (default reference/relaxed).
        #[arg(long, default_value = dustsph::io::shipped::DIR)]
        to: PathBuf,
    },
    /// Each run of a study in the cache: state, wall time, ETA.
    Status {
        /// Study or experiment YAML file.
        experiment: PathBuf,
        /// Profile.
        #[arg(long)]
        profile: Option<String>,
        /// Run cache (default $DUSTSPH_RUNS, else ~/.cache/dustsph).
        #[arg(long)]
        runs: Option<PathBuf>,
    },
    /// Print a commented example file with units.
    Config {
        /// The example: disk (the paper's study), or experiment.
        #[arg(long, value_name = "KIND")]
        example: String,
    },
    /// Run what is missing of a study, then compare it with the analytic
    /// references and the paper's claims: a table, and
    /// `<reports>/<profile>/audit.json` (or `<file stem>.json` beside it for
    /// a second study of one profile). Exits non-zero when a check fails,
    /// unless --report-only.
    Audit {
        /// Study YAML file.
        experiment: PathBuf,
        /// Profile.
        #[arg(long)]
        profile: Option<String>,
        /// Run cache (default $DUSTSPH_RUNS, else ~/.cache/dustsph).
        #[arg(long)]
        runs: Option<PathBuf>,
        /// Report directory.
        #[arg(long, default_value = "reports")]
        reports: PathBuf,
        /// A failed check is reported, not an error.
        #[arg(long)]
        report_only: bool,
        /// Run nothing: judge the runs done in the cache and, for the
        /// others, their reductions in `<reports>/<profile>/reduced`.
        #[arg(long)]
        no_run: bool,
        /// Cores in all (default: all).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Draw the paper's figures from the cached runs of the two studies,
    /// audit them (a failed check is reported, not an error) and write
    /// `<reports>/<profile>/report.md` and `index.html`.
    Report {
        /// The low-resolution study.
        #[arg(long, default_value = "experiments/paper/lowres.yaml")]
        low: PathBuf,
        /// The high-resolution study.
        #[arg(long, default_value = "experiments/paper/highres.yaml")]
        high: PathBuf,
        /// Profile.
        #[arg(long)]
        profile: Option<String>,
        /// Run cache (default $DUSTSPH_RUNS, else ~/.cache/dustsph).
        #[arg(long)]
        runs: Option<PathBuf>,
        /// Report directory.
        #[arg(long, default_value = "reports")]
        reports: PathBuf,
    },
    /// Run the verification suite's tests (the convergence studies at three
    /// resolutions, DUSTYBOX, the settling column), draw each against its
    /// exact answer and its errors against resolution, and write
    /// `<reports>/verification/` (PNG, SVG, report.md, index.html).
    Verification {
        /// Directory holding experiments/verification/.
        #[arg(long, default_value = ".")]
        root: PathBuf,
        /// Report directory.
        #[arg(long, default_value = "reports")]
        reports: PathBuf,
    },
    /// Set a multigrain disk run (back-reaction on) beside its twin (the same
    /// sizes without back-reaction, or as test particles): each size's rms
    /// height, radial drift and surface density by radius, the midplane's
    /// dust-to-gas ratio; a table (`<stem>.md`) and a figure (`<stem>.png/.svg`)
    Multigrain {
        /// The coupled run's directory (its initial.h5 and final.h5).
        #[arg(long)]
        coupled: PathBuf,
        /// The twin run's directory.
        #[arg(long)]
        twin: PathBuf,
        /// What the twin is, for the title (e.g. "back-reaction off").
        #[arg(long, default_value = "its twin")]
        twin_label: String,
        /// Output directory.
        #[arg(long, default_value = "reports/multigrain")]
        out: PathBuf,
        /// File stem of the table and figure.
        #[arg(long, default_value = "multigrain")]
        stem: String,
    },
    /// Export a study for a batch system, or a snapshot for Phantom's tools.
    Export {
        #[command(subcommand)]
        target: ExportTarget,
    },
    /// Compare the gas surface density of two disk snapshots (e.g. the
    /// initial and the relaxed disk) and print what the star accreted.
    Sigma {
        /// The earlier snapshot.
        earlier: PathBuf,
        /// The later snapshot.
        later: PathBuf,
        /// Inner radius of the comparison, AU.
        #[arg(long, default_value_t = 20.0)]
        r_min_au: f64,
        /// Outer radius, AU.
        #[arg(long, default_value_t = 250.0)]
        r_max_au: f64,
        /// Logarithmic annuli.
        #[arg(long, default_value_t = 8)]
        bins: usize,
    },
    /// The orbits of a disk snapshot's gas about its star: per radial bin the
    /// coherent eccentricity |<e>| and the rotation lag against v_circ(R, z);
    /// the star against the barycentre, and the total momentum.
    Disk {
        /// HDF5 snapshot with a star.
        snapshot: PathBuf,
    },
    /// Check a study or experiment file and print each run's resolved
    /// config (every default filled in) in physical and in code units.
    Check {
        /// Study or experiment YAML file.
        experiment: PathBuf,
        /// Profile.
        #[arg(long)]
        profile: Option<String>,
    },
    /// Run a verification experiment and print its error against the exact answer.
    Verify {
        /// Experiment YAML file (sound_wave, shock_tube or an orbiting disk).
        experiment: PathBuf,
        /// Run it at each of these resolutions (lattice cells per unit
        /// length or per wavelength, e.g. 16,32,64; for a dusty box, steps
        /// per decay time) and print the errors and their fitted orders,
        /// instead of the one run.
        #[arg(long, value_delimiter = ',')]
        resolutions: Vec<usize>,
    },
    /// Summarise a snapshot.
    Inspect {
        /// HDF5 snapshot.
        snapshot: PathBuf,
    },
    /// Benchmark the paper's runs where they spend their time: the
    /// low-resolution relaxation and 1 mm dust phase stepped from the relaxed
    /// disk of the run cache, on 1 and 2 threads (thread time per update,
    /// speed-up, wall time per pass, updates by radius and criterion); with
    /// --sizes, also the disk at t = 0 and projections (see the `bench`
    /// module).
    Bench {
        /// The study whose relaxed disk (profile paper) is stepped.
        #[arg(long, default_value = "experiments/paper/lowres.yaml")]
        study: PathBuf,
        /// Run cache holding the study's relaxation (default $DUSTSPH_RUNS,
        /// else ./runs).
        #[arg(long)]
        runs: Option<PathBuf>,
        /// The matrix point of the dust phase.
        #[arg(long, default_value = "grain_size = 1 mm")]
        point: String,
        /// Step the dust phase with passive dust (dust_mode: passive, h_from:
        /// own_phase) instead of the study's reading.
        #[arg(long)]
        passive: bool,
        /// Also time the fused dust phase: every matrix point as one passive
        /// species on the one relaxed gas.
        #[arg(long)]
        fused: bool,
        /// Simulated years stepped per phase from the relaxed disk.
        #[arg(long, default_value_t = 100.0)]
        span_yr: f64,
        /// Timed repeats per phase and thread count (the median is shown).
        #[arg(long, default_value_t = 3)]
        repeats: usize,
        /// Thread counts to time (the speed-up is the last against the first).
        #[arg(long, value_delimiter = ',', default_value = "1,2")]
        threads: Vec<usize>,
        /// Gas particle counts of the t = 0 benchmark (one dust particle
        /// per gas particle); none by default.
        #[arg(long, value_delimiter = ',')]
        sizes: Vec<usize>,
        /// Full evaluations timed per size.
        #[arg(long, default_value_t = 3)]
        evaluations: usize,
        /// Simulated time of the timed block-timestep stretch, code units.
        #[arg(long, default_value_t = 0.02)]
        sim_time: f64,
        /// The bench experiment.
        #[arg(long, default_value = "experiments/paper/bench_disk.yaml")]
        experiment: PathBuf,
    },
}

#[derive(Subcommand)]
enum ExportTarget {
    /// A submit script: one Slurm job array per stage, one task per run,
    /// stages chained by --dependency=afterok.
    Slurm {
        /// Study YAML file.
        experiment: PathBuf,
        /// Profile (its `slurm:` block sets the resources).
        #[arg(long)]
        profile: Option<String>,
        /// Run cache the tasks share (default $DUSTSPH_RUNS, else ~/.cache/dustsph).
        #[arg(long)]
        runs: Option<PathBuf>,
        /// Write the script here (default: standard output).
        #[arg(long, short)]
        output: Option<PathBuf>,
    },
    /// A snapshot as a Phantom binary full dump (splash, sarracen, plonk):
    /// gas itype 1, one dust itype per grain size (7, 8, ...), the star as a
    /// sink particle, code units 100 AU, 1 Msun, G = 1 (udist, umass,
    /// utime). Phantom rebuilds density as m (hfact/h)^3, so the h written
    /// is hfact (m / rho_own)^(1/3) with hfact = eta: the particle's own-phase
    /// SPH density, not dustsph's h (which counts gas and dust neighbours).
    /// Each type must have one particle mass.
    Phantom {
        /// HDF5 snapshot (open domain).
        snapshot: PathBuf,
        /// The dump to write.
        #[arg(long, short)]
        output: PathBuf,
    },
}

fn absolute(p: &std::path::Path) -> PathBuf {
    std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf())
}

fn run_study(
    file: &std::path::Path,
    profile: Option<&str>,
    opts: dustsph::pipeline::execute::ExecOptions,
) -> Result<ExitCode, String> {
    use dustsph::pipeline::execute::{self, Outcome};
    let study = Study::load(file, profile).map_err(|e| e.to_string())?;
    dustsph::runner::install_interrupt_handler();
    let started = std::time::Instant::now();
    let res = execute::execute(&study, &opts)?;
    let (mut cached, mut computed, mut failed, mut interrupted) = (0, 0, 0, 0);
    for (id, o) in &res {
        let r = study.run(id).expect("run");
        let what = match o {
            Outcome::Cached => {
                cached += 1;
                "cached".to_string()
            }
            Outcome::Shipped(path) => {
                cached += 1;
                format!("shipped ({}), not recomputed", path.display())
            }
            Outcome::Computed { wall_s, resumed } => {
                computed += 1;
                format!(
                    "computed in {wall_s:.1} s{}",
                    if *resumed {
                        " (resumed from checkpoint)"
                    } else {
                        ""
                    }
                )
            }
            Outcome::Failed(e) => {
                failed += 1;
                format!("FAILED: {e}")
            }
            Outcome::Skipped => {
                failed += 1;
                "skipped (upstream not done)".into()
            }
            Outcome::Interrupted => {
                interrupted += 1;
                "interrupted (checkpoint written; rerun to resume)".into()
            }
        };
        println!("{id}  {:<28}  {what}", r.label());
    }
    println!(
        "{} runs: {cached} cached, {computed} computed, {failed} failed or skipped, {interrupted} interrupted; {:.1} s wall; cache {}",
        res.len(),
        started.elapsed().as_secs_f64(),
        opts.runs.display()
    );
    Ok(if interrupted > 0 {
        ExitCode::from(130)
    } else if failed > 0 {
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

fn audit_study(
    file: &std::path::Path,
    profile: Option<&str>,
    runs: PathBuf,
    reports: &std::path::Path,
    report_only: bool,
    no_run: bool,
    threads: usize,
) -> Result<ExitCode, String> {
    use dustsph::pipeline::execute::{self, ExecOptions, Outcome};
    let study = Study::load(file, profile).map_err(|e| e.to_string())?;
    dustsph::runner::install_interrupt_handler();
    if !no_run {
        let opts = ExecOptions {
            runs: runs.clone(),
            threads,
            quiet: true,
            only: vec![],
            only_id: None,
        };
        let res = execute::execute(&study, &opts)?;
        if let Some((id, o)) = res.iter().find(|(_, o)| {
            !matches!(
                o,
                Outcome::Cached | Outcome::Computed { .. } | Outcome::Shipped(_)
            )
        }) {
            return Err(format!("run {id} did not finish: {o:?}"));
        }
    }
    let out = reports.join(profile.unwrap_or("none"));
    let (a, _) = audit_reduced(&study, &runs, &out)?;
    print!("{}", a.table());
    let path = a.write_json(&study, &out)?;
    println!("audit written to {}", path.display());
    Ok(if a.failed() > 0 && !report_only {
        eprintln!("{} check(s) failed", a.failed());
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    })
}

/// Reduce a study (the runs done in `runs` measured and their reductions
/// written to `<out>/reduced`, the others read from there), say which were
/// read back, and judge it.
fn audit_reduced(
    study: &Study,
    runs: &std::path::Path,
    out: &std::path::Path,
) -> Result<(dustsph::audit::Audit, dustsph::audit::StudyReduction), String> {
    let dir = out.join("reduced");
    let red = dustsph::audit::reduce(study, runs, Some(&dir))?;
    if !red.read_back.is_empty() {
        eprintln!(
            "{}: not in the run cache {}, so judged from their reductions in {}: {}",
            study.file.display(),
            runs.display(),
            dir.display(),
            red.read_back.join(", ")
        );
    }
    if !red.earlier_engine.is_empty() {
        eprintln!(
            "{}: of those, read from the reduction of the same run by an earlier engine (renamed by a RESULTS_VERSION since, not yet run again): {}",
            study.file.display(),
            red.earlier_engine.join(", ")
        );
    }
    if !red.missing.is_empty() {
        eprintln!(
            "{}: neither run nor reduced (left out of the figures; their checks are missing): {}",
            study.file.display(),
            red.missing.join(", ")
        );
    }
    Ok((dustsph::audit::judge(study, &red)?, red))
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    if let Command::Audit {
        experiment,
        profile,
        runs,
        reports,
        report_only,
        no_run,
        threads,
    } = &cli.command
    {
        let dir = absolute(&dustsph::pipeline::cache::runs_dir(runs.as_deref()));
        let t = threads.unwrap_or_else(rayon::current_num_threads);
        return match audit_study(
            experiment,
            profile.as_deref(),
            dir,
            reports,
            *report_only,
            *no_run,
            t,
        ) {
            Ok(c) => c,
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::FAILURE
            }
        };
    }
    if let Command::Run {
        experiment,
        profile,
        only,
        id,
        runs,
        threads,
        quiet,
        out: None,
        ..
    } = &cli.command
    {
        let opts = dustsph::pipeline::execute::ExecOptions {
            runs: absolute(&dustsph::pipeline::cache::runs_dir(runs.as_deref())),
            threads: threads.unwrap_or_else(rayon::current_num_threads),
            quiet: *quiet,
            only: only.clone(),
            only_id: id.clone(),
        };
        return match run_study(experiment, profile.as_deref(), opts) {
            Ok(c) => c,
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::FAILURE
            }
        };
    }
    let result: Result<(), String> = match cli.command {
        Command::Sigma {
            earlier,
            later,
            r_min_au,
            r_max_au,
            bins,
        } => dustsph::diagnostics::compare_sigma(&earlier, &later, r_min_au, r_max_au, bins)
            .map(|c| print!("{}", c.table())),
        Command::Disk { snapshot } => {
            dustsph::diagnostics::disk_report_of(&snapshot).map(|r| print!("{}", r.table()))
        }
        Command::Ship {
            experiment,
            profile,
            runs,
            to,
        } => Study::load(&experiment, profile.as_deref())
            .map_err(|e| e.to_string())
            .and_then(|s| {
                let dir = dustsph::pipeline::cache::runs_dir(runs.as_deref());
                for p in dustsph::pipeline::execute::ship(&s, &dir, &to)? {
                    let rec = dustsph::io::shipped::record(&p)?;
                    let bytes = std::fs::metadata(&p).map(|m| m.len()).unwrap_or(0);
                    println!(
                        "{}  {:.1} MB  sha256 {}  (from final.h5 {})",
                        p.display(),
                        bytes as f64 / 1e6,
                        rec.sha256,
                        &rec.final_sha256[..16]
                    );
                }
                Ok(())
            }),
        Command::Status {
            experiment,
            profile,
            runs,
        } => Study::load(&experiment, profile.as_deref())
            .map_err(|e| e.to_string())
            .map(|s| {
                let dir = dustsph::pipeline::cache::runs_dir(runs.as_deref());
                print!("{}", dustsph::pipeline::execute::status_table(&s, &dir))
            }),
        Command::Config { example } => match example.as_str() {
            "disk" => {
                print!("{}", dustsph::config::EXAMPLE_DISK);
                Ok(())
            }
            "experiment" => {
                print!("{}", dustsph::config::EXAMPLE_EXPERIMENT);
                Ok(())
            }
            other => Err(format!(
                "--example `{other}`: allowed: disk (the paper's study), experiment"
            )),
        },
        Command::Export {
            target:
                ExportTarget::Slurm {
                    experiment,
                    profile,
                    runs,
                    output,
                },
        } => Study::load(&experiment, profile.as_deref())
            .map_err(|e| e.to_string())
            .and_then(|mut s| {
                s.file = absolute(&s.file);
                let exe = std::env::current_exe().map_err(|e| e.to_string())?;
                let dir = absolute(&dustsph::pipeline::cache::runs_dir(runs.as_deref()));
                let cwd = std::env::current_dir().map_err(|e| e.to_string())?;
                let text = dustsph::pipeline::slurm::script(&s, &exe, &dir, &cwd);
                match output {
                    Some(p) => dustsph::io::atomic::write_bytes(&p, text.as_bytes()),
                    None => {
                        print!("{text}");
                        Ok(())
                    }
                }
            }),
        Command::Export {
            target: ExportTarget::Phantom { snapshot, output },
        } => dustsph::io::phantom::export(&snapshot, &output).map(|e| {
            print!("{}", e.summary());
            println!("written {}", output.display());
        }),
        Command::Audit { .. } => unreachable!("handled above"),
        Command::Report {
            low,
            high,
            profile,
            runs,
            reports,
        } => (|| -> Result<(), String> {
            let runs = absolute(&dustsph::pipeline::cache::runs_dir(runs.as_deref()));
            let l = Study::load(&low, profile.as_deref()).map_err(|e| e.to_string())?;
            let h = Study::load(&high, profile.as_deref()).map_err(|e| e.to_string())?;
            let out = reports.join(profile.as_deref().unwrap_or("none"));
            let dir = out.join("reduced");
            let mut done = Vec::new();
            for s in [&l, &h] {
                // report mode: a failed check goes into the report
                let (a, red) = audit_reduced(s, &runs, &out)?;
                print!("{}", a.table());
                println!("audit written to {}", a.write_json(s, &out)?.display());
                let figs = dustsph::report::figure_reductions(s, &runs, &dir)?;
                done.push((a, red, figs));
            }
            let res: Vec<dustsph::report::StudyResults> = [&l, &h]
                .iter()
                .zip(&done)
                .map(|(s, (a, red, figs))| dustsph::report::StudyResults {
                    study: s,
                    audit: a,
                    reduction: red,
                    figures: figs,
                })
                .collect();
            let files = dustsph::report::write(&res[0], &res[1], &runs, &out)?;
            for f in &files {
                println!("{}", f.display());
            }
            println!("report: {}", out.join("index.html").display());
            Ok(())
        })(),
        Command::Run {
            experiment,
            out,
            quiet,
            resume,
            ..
        } => Experiment::load(&experiment)
            .map_err(|e| e.to_string())
            .and_then(|exp| {
                dustsph::runner::install_interrupt_handler();
                dustsph::runner::run(
                    &exp,
                    &out.expect("--out: the cache path returned above"),
                    &Provenance::current(),
                    dustsph::runner::RunOptions {
                        quiet,
                        resume,
                        ..Default::default()
                    },
                )
            })
            .map(|s| {
                println!(
                    "finished: {} steps, t = {:.6e}, snapshot {}\n  {:.1} s wall; {} particle updates in {} force evaluations ({} tree rebuilds, {} steps cut by the limiter): {:.0} updates/s",
                    s.steps,
                    s.time,
                    s.snapshot.display(),
                    s.wall_s,
                    s.stats.updates,
                    s.stats.ticks.max(s.steps),
                    s.stats.rebuilds,
                    s.stats.woken,
                    s.stats.updates as f64 / s.wall_s.max(1e-9)
                );
                if let Some(d) = &s.disk {
                    print!("{}", d.table());
                }
            }),
        Command::Check {
            experiment,
            profile,
        } => Study::load(&experiment, profile.as_deref())
            .map(|s| print!("{}", dustsph::config::check_report(&s)))
            .map_err(|e| e.to_string()),
        Command::Verify {
            experiment,
            resolutions,
        } => Experiment::load(&experiment)
            .map_err(|e| e.to_string())
            .and_then(|exp| {
                if resolutions.is_empty() {
                    dustsph::verification::report(&exp).map(|s| println!("{s}"))
                } else if matches!(exp.setup, dustsph::config::SetupConfig::DustyBox { .. }) {
                    dustsph::verification::convergence::run_in_dt(&exp, &resolutions)
                        .map(|c| print!("{}", c.table()))
                } else {
                    dustsph::verification::convergence::run(&exp, &resolutions)
                        .map(|c| print!("{}", c.table()))
                }
            }),
        Command::Verification { root, reports } => {
            dustsph::report::verification::write(&reports, &root).map(|files| {
                println!(
                    "verification: {} files in {}",
                    files.len(),
                    reports.join("verification").display()
                )
            })
        }
        Command::Multigrain {
            coupled,
            twin,
            twin_label,
            out,
            stem,
        } => dustsph::report::multigrain::write(&coupled, &twin, &twin_label, &out, &stem).map(
            |(md, files)| {
                print!("{md}");
                for f in files {
                    println!("wrote {}", f.display());
                }
            },
        ),
        Command::Inspect { snapshot } => snapshot::inspect(&snapshot).map(|s| print!("{s}")),
        Command::Bench {
            study,
            runs,
            point,
            passive,
            fused,
            span_yr,
            repeats,
            threads,
            sizes,
            evaluations,
            sim_time,
            experiment,
        } => (|| -> Result<(), String> {
            use dustsph::bench;
            let runs = dustsph::pipeline::cache::runs_dir(runs.as_deref());
            let span = span_yr * std::f64::consts::TAU / 1000.0;
            let (gas, mut dusty) = bench::relaxed_phases(&study, &runs, &point, span)?;
            if passive {
                dusty.physics.dust_mode = dustsph::simulation::DustMode::Passive;
                dusty.physics.h_from = dustsph::simulation::HFrom::OwnPhase;
            }
            println!(
                "paper runs from the relaxed disk of {} (run cache {}), {} repeats per thread count; machine: {} logical CPUs",
                study.display(),
                runs.display(),
                repeats,
                std::thread::available_parallelism().map_or(0, |n| n.get())
            );
            // each phase on every thread count, `repeats` times; the first
            // run at the most threads keeps its update tallies
            let measure = |label: &str,
                           one: &dyn Fn(usize, bool) -> Result<
                (bench::PhaseBench, Option<dustsph::simulation::Simulation>),
                String,
            >|
             -> Result<(), String> {
                let mut by_threads = Vec::new();
                let mut tallied = None;
                for &k in &threads {
                    let mut v = Vec::new();
                    for r in 0..repeats.max(1) {
                        let last = k == *threads.last().unwrap_or(&k) && r == 0;
                        let (b, sim) = one(k, last)?;
                        v.push(b);
                        if sim.is_some() {
                            tallied = sim;
                        }
                    }
                    by_threads.push(v);
                }
                print!("{}", bench::report_phase(label, &by_threads));
                if let Some(sim) = &tallied {
                    print!("{}", bench::report_updates(sim));
                }
                Ok(())
            };
            for (label, exp) in [("relaxation", &gas), ("dust phase", &dusty)] {
                measure(label, &|k, tally| bench::relaxed_phase(exp, &runs, k, tally))?;
            }
            if fused {
                let (exp, species) = bench::fused_phase(&study, &runs, span)?;
                let label = format!("fused dust phase ({} passive species)", species.len());
                measure(&label, &|k, tally| {
                    bench::relaxed_fused_phase(&exp, &species, &runs, k, tally)
                })?;
            }
            let mut low = None;
            let mut high = None;
            for n in sizes {
                let dusty = bench::experiment(&experiment, n, true)?;
                let gas = bench::experiment(&experiment, n, false)?;
                let ev = bench::evaluations(&dusty, evaluations)?;
                let mut floored = dusty.clone();
                floored.physics.h_floor_scale_height = true;
                let ev_floor = bench::evaluations(&floored, evaluations)?;
                let sg = bench::stepping(&gas, sim_time)?;
                let sd = bench::stepping(&dusty, sim_time)?;
                print!("{}", bench::report(n, &ev, &sg, &sd));
                println!(
                    "evaluations with the h floor option h >= H (not the paper reading): mean neighbours {:.1} (inside 2h), {:.1} (inside 2 max(h_i, h_j)); {:.0} particle-updates/s; {:.0} ns thread time per particle update",
                    ev_floor.mean_neighbours,
                    ev_floor.mean_list,
                    ev_floor.updates_per_s(),
                    ev_floor.ns_per_update()
                );
                if n <= 50_000 {
                    low = Some((sg, sd));
                } else {
                    high = Some((sg, sd));
                }
            }
            if low.is_some() || high.is_some() {
                print!(
                    "{}",
                    bench::report_matrix(
                        low.as_ref().map(|(a, b)| (a, b)),
                        high.as_ref().map(|(a, b)| (a, b))
                    )
                );
            }
            Ok(())
        })(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
