//! Time integration: timestep criteria and the kick/drift operators.
//!
//! The step is kick-drift-kick leapfrog in the operator-split (RESPA) form
//! that Phantom uses for external forces: the hydrodynamic kick brackets a
//! sub-cycled inner loop in which star gravity kicks and positions drift.
//! Drag (a later stage) slots into the inner loop the same way, and block
//! timesteps replace the single outer `dt` by per-particle bins.

pub mod block_bins;
pub mod leapfrog;
pub mod timestep;
