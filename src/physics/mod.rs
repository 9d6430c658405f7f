//! Pure physics: pair and per-particle functions, no loops, no threads.
//!
//! Each function here takes the numbers of one particle or one pair and
//! returns a contribution; [`crate::simulation`] owns the loops.

pub mod density;
pub mod disk_damping;
pub mod drag;
pub mod gravity;
pub mod hydro;
pub mod viscosity;
