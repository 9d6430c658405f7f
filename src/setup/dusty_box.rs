//! DUSTYBOX initial conditions: uniform gas and dust in the periodic unit
//! cube, each phase on a cubic lattice of `cells`^3 points, the dust lattice
//! shifted by half a cell (so that no pair sits at r = 0) unless asked
//! otherwise, each phase with its own uniform velocity.

use super::lattice;
use super::InitialConditions;
use crate::domain::Domain;
use crate::particles::{Particles, Phase, Vec3};

/// Grain radius and intrinsic density of dust particles, code units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grains {
    /// Radius, code length.
    pub size: f64,
    /// Intrinsic density, code density (infinite: point grains).
    pub density: f64,
}

impl Grains {
    /// Point grains: no size, no volume (for drag laws with a given K).
    pub const POINT: Grains = Grains {
        size: 0.0,
        density: f64::INFINITY,
    };
}

/// Parameters of the box.
#[derive(Debug, Clone, PartialEq)]
pub struct DustyBox {
    /// Lattice cells per side, per phase.
    pub cells: usize,
    /// Gas density.
    pub rho_gas: f64,
    /// Dust-to-gas mass ratio.
    pub dust_to_gas: f64,
    /// Gas velocity.
    pub v_gas: Vec3,
    /// Dust velocity.
    pub v_dust: Vec3,
    /// Shift the dust lattice by half a cell.
    pub dust_offset: bool,
    /// h = eta n^(-1/3) (initial guess).
    pub eta: f64,
    /// The dust grains.
    pub grains: Grains,
    /// Further species at the same sites: grains, dust-to-gas, velocity.
    pub more_species: Vec<(Grains, f64, Vec3)>,
}

impl DustyBox {
    /// Build the particles.
    pub fn build(&self) -> InitialConditions {
        let n = self.cells;
        let dx = 1.0 / n as f64;
        let domain = Domain::periodic_box([0.0; 3], [1.0; 3]);
        let m_gas = self.rho_gas * dx * dx * dx;
        let h = self.eta * dx / 2f64.cbrt();
        let mut p = Particles::default();
        for x in lattice::cubic([0.0; 3], [n; 3], dx) {
            p.push(Phase::Gas, x, self.v_gas, m_gas, h);
        }
        let off = if self.dust_offset { 0.5 * dx } else { 0.0 };
        let first = (self.grains, self.dust_to_gas, self.v_dust);
        for (grains, dust_to_gas, v) in
            std::iter::once(first).chain(self.more_species.iter().copied())
        {
            for x in lattice::cubic([off; 3], [n; 3], dx) {
                p.push(Phase::Dust, domain.wrap(x), v, m_gas * dust_to_gas, h);
                p.set_last_grain(grains.size, grains.density);
            }
        }
        InitialConditions {
            particles: p,
            domain,
        }
    }
}
