//! The `dustsph` command line: thin wrappers over the library.

use clap::{Parser, Subcommand};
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
    /// Run an experiment file and write its final snapshot into --out.
    Run {
        /// Experiment YAML file.
        experiment: PathBuf,
        /// Output directory.
        #[arg(long, default_value = "runs")]
        out: PathBuf,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
        /// Resume from `<out>/<name>_checkpoint.h5` when it exists.
        #[arg(long)]
        resume: bool,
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
    /// Check an experiment file and print it with every default filled in.
    Check {
        /// Experiment YAML file.
        experiment: PathBuf,
    },
    /// Run a verification experiment and print its error against the exact answer.
    Verify {
        /// Experiment YAML file (sound_wave, shock_tube or an orbiting disk).
        experiment: PathBuf,
    },
    /// Summarise a snapshot.
    Inspect {
        /// HDF5 snapshot.
        snapshot: PathBuf,
    },
    /// Benchmark density + force evaluations on the paper's disk.
    Bench {
        /// Particle counts.
        #[arg(long, value_delimiter = ',', default_value = "25000,160000")]
        sizes: Vec<usize>,
        /// Evaluations per size.
        #[arg(long, default_value_t = 5)]
        evaluations: usize,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result: Result<(), String> = match cli.command {
        Command::Sigma {
            earlier,
            later,
            r_min_au,
            r_max_au,
            bins,
        } => dustsph::diagnostics::compare_sigma(&earlier, &later, r_min_au, r_max_au, bins)
            .map(|c| print!("{}", c.table())),
        Command::Run {
            experiment,
            out,
            quiet,
            resume,
        } => Experiment::load(&experiment)
            .map_err(|e| e.to_string())
            .and_then(|exp| {
                dustsph::runner::run(
                    &exp,
                    &out,
                    &Provenance::current(),
                    dustsph::runner::RunOptions { quiet, resume },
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
                )
            }),
        Command::Check { experiment } => Experiment::load(&experiment)
            .map(|e| print!("{}", e.to_yaml()))
            .map_err(|e| e.to_string()),
        Command::Verify { experiment } => Experiment::load(&experiment)
            .map_err(|e| e.to_string())
            .and_then(|exp| dustsph::verification::report(&exp).map(|s| println!("{s}"))),
        Command::Inspect { snapshot } => snapshot::inspect(&snapshot).map(|s| print!("{s}")),
        Command::Bench { sizes, evaluations } => {
            for n in sizes {
                let r = dustsph::bench::run_disk(n, evaluations);
                println!("{}", dustsph::bench::report(&r));
            }
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
