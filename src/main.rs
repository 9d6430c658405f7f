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
    /// The orbits of a disk snapshot's gas about its star: per radial bin the
    /// coherent eccentricity |<e>| and the rotation lag against v_circ(R, z);
    /// the star against the barycentre, and the total momentum.
    Disk {
        /// HDF5 snapshot with a star.
        snapshot: PathBuf,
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
    /// Benchmark the paper's disk with dust: cost per particle update,
    /// neighbour counts, steps per orbit, projected wall time of the paper's
    /// runs (see the `bench` module).
    Bench {
        /// Gas particle counts (one dust particle is added per gas particle).
        #[arg(long, value_delimiter = ',', default_value = "25000,160000")]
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
        Command::Disk { snapshot } => {
            dustsph::diagnostics::disk_report_of(&snapshot).map(|r| print!("{}", r.table()))
        }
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
                );
                if let Some(d) = &s.disk {
                    print!("{}", d.table());
                }
            }),
        Command::Check { experiment } => Experiment::load(&experiment)
            .map(|e| print!("{}", e.to_yaml()))
            .map_err(|e| e.to_string()),
        Command::Verify { experiment } => Experiment::load(&experiment)
            .map_err(|e| e.to_string())
            .and_then(|exp| dustsph::verification::report(&exp).map(|s| println!("{s}"))),
        Command::Inspect { snapshot } => snapshot::inspect(&snapshot).map(|s| print!("{s}")),
        Command::Bench {
            sizes,
            evaluations,
            sim_time,
            experiment,
        } => (|| -> Result<(), String> {
            use dustsph::bench;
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
            print!(
                "{}",
                bench::report_matrix(low.as_ref().map(|(a, b)| (a, b)), high.as_ref().map(|(a, b)| (a, b)))
            );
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
