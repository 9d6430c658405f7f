//! Exact and analytic solutions. Imports nothing of the engine, so that an
//! engine bug cannot leak into its own reference.

pub mod disk_model;
pub mod drift;
pub mod dustybox;
pub mod dustybox_multi;
pub mod dustywave;
pub mod dustywave_multi;
pub mod isothermal_riemann;
pub mod settling;
pub mod stokes_decay;
