//! Artificial viscosity. One published form per file.

mod monaghan_1992;

pub use monaghan_1992::{monaghan_1992_pi, signal_speed, ArtificialViscosity};
