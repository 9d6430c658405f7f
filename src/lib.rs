//! # dustsph
//!
//! Two-fluid (gas + dust) smoothed particle hydrodynamics for dust in
//! protoplanetary disks, built to reproduce Barriere-Fouchet et al. 2005
//! (A&A 443, 185). See `ARCHITECTURE.md` for the module map and the
//! direction of dependencies.
//!
//! ```
//! use dustsph::kernel::{CubicSpline, Kernel};
//! // The cubic spline vanishes at its support radius, 2h.
//! assert_eq!(CubicSpline::w(2.0, 1.0), 0.0);
//! ```
#![warn(missing_docs)]

pub mod analysis;
pub mod analytic;
pub mod audit;
pub mod bench;
pub mod config;
pub mod diagnostics;
pub mod domain;
pub mod eos;
pub mod integrator;
pub mod io;
pub mod kernel;
pub mod neighbours;
pub mod particles;
pub mod physics;
pub mod pipeline;
pub mod report;
pub mod runner;
pub mod setup;
pub mod simulation;
pub mod slices;
pub mod tolerances;
pub mod units;
pub mod verification;
