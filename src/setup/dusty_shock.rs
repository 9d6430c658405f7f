//! DUSTYSHOCK initial conditions: the shock tube of [`super::shocktube`]
//! with a dust particle beside every gas particle, shifted by half the local
//! lattice cell along x (so that no pair sits at r = 0), carrying
//! `dust_to_gas` times its mass.

use super::dusty_box::Grains;
use super::shocktube::ShockTube;
use super::InitialConditions;
use crate::particles::{Phase, Vec3};

/// Parameters of the dusty shock tube.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DustyShock {
    /// The gas shock tube.
    pub gas: ShockTube,
    /// Dust-to-gas ratio.
    pub dust_to_gas: f64,
}

impl DustyShock {
    /// Build the particles.
    pub fn build(&self) -> InitialConditions {
        let mut ic = self.gas.build();
        let dx = 1.0 / self.gas.resolution as f64;
        let p = &mut ic.particles;
        let n = p.len();
        // the shock tube lays out the left state first (spacing dx), then the right (2 dx)
        let ny = self.gas.cross_section;
        let n_left = self.gas.lattice.per_cell() * self.gas.resolution * ny * ny;
        for i in 0..n {
            let x = p.pos[i];
            let cell = if i < n_left { dx } else { 2.0 * dx };
            let pos = ic.domain.wrap(x + Vec3::new(0.5 * cell, 0.0, 0.0));
            let (m, h) = (p.mass[i] * self.dust_to_gas, p.h[i]);
            p.push(Phase::Dust, pos, Vec3::zeros(), m, h);
            p.set_last_grain(Grains::POINT.size, Grains::POINT.density);
        }
        ic
    }
}
