//! The verification suite: every claim the engine makes, against an exact
//! or analytic answer, with tolerances from reference/tolerances.yaml.
//! One test binary (one link) for speed of the build.

mod common;

mod analytic_disk;
mod block_timesteps;
mod config_errors;
mod convergence;
mod determinism;
mod disk_diagnostics;
mod disk_ics;
mod disk_smoke;
mod dust_box;
mod dust_conservation;
mod dust_drift;
mod dust_law;
mod dust_settling;
mod dust_shear;
mod dust_shock;
mod dust_terminal;
mod dust_wave;
mod export_phantom;
mod figure_data;
mod force_direct;
mod kernel;
mod multigrain;
mod neighbours;
mod orbit;
mod passive_dust;
mod pipeline;
mod readers;
mod restart;
mod robustness;
mod shipped;
mod shock_tube;
mod snapshot_io;
mod sound_wave;
mod tolerances_audit;
mod uniform_density;
mod units;
