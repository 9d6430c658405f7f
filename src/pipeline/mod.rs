//! The study pipeline above the runner: the run cache (`cache`), running
//! what is missing in dependency order (`execute`), and Slurm job arrays
//! (`slurm`).

pub mod cache;
pub mod execute;
pub mod slurm;
