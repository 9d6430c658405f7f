//! Initial conditions. One setup per file; each returns particles and the
//! domain they live in.

pub mod disk;
pub mod dusty_box;
pub mod dusty_shock;
pub mod dusty_wave;
pub mod lattice;
pub mod settling_column;
pub mod shocktube;
pub mod soundwave;

use crate::domain::Domain;
use crate::particles::Particles;

/// Particles plus the domain they were laid out in.
#[derive(Debug, Clone)]
pub struct InitialConditions {
    /// The particles.
    pub particles: Particles,
    /// The domain.
    pub domain: Domain,
}
