//! An isothermal shock tube in a 3D periodic box.
//!
//! x in [-1, 1): density `rho_left` for x < 0 on a lattice of spacing dx,
//! `rho_left / 8` for x > 0 on a lattice of spacing 2 dx (equal masses).
//! Periodicity makes a second, mirrored interface at x = ±1 whose waves do
//! not reach |x| < 0.5 before t = 0.25 for c_s = 1.

use super::lattice::Lattice;
use super::InitialConditions;
use crate::domain::Domain;
use crate::particles::{Particles, Phase, Vec3};

/// Parameters of the shock tube.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShockTube {
    /// Left-state lattice cells per unit length.
    pub resolution: usize,
    /// Left-state lattice cells across y and z (must be even).
    pub cross_section: usize,
    /// Left density (the right density is 1/8 of it).
    pub rho_left: f64,
    /// h = eta dx initially.
    pub eta: f64,
    /// Lattice type.
    pub lattice: Lattice,
}

impl ShockTube {
    /// Density ratio left / right fixed by the 2:1 lattice spacing.
    pub const RATIO: f64 = 8.0;

    /// Build the particles.
    pub fn build(&self) -> InitialConditions {
        let n = self.resolution;
        let dx = 1.0 / n as f64;
        let ny = self.cross_section;
        assert!(ny.is_multiple_of(2), "cross_section must be even");
        let l = ny as f64 * dx;
        let domain = Domain::periodic_box([-1.0, 0.0, 0.0], [1.0, l, l]);
        let mass = self.rho_left * dx * dx * dx / self.lattice.per_cell() as f64;
        let h = self.eta * dx / (self.lattice.per_cell() as f64).cbrt();
        let mut p = Particles::default();
        for x in self.lattice.points([-1.0, 0.0, 0.0], [n, ny, ny], dx) {
            p.push(Phase::Gas, domain.wrap(x), Vec3::zeros(), mass, h);
        }
        for x in self
            .lattice
            .points([0.0, 0.0, 0.0], [n / 2, ny / 2, ny / 2], 2.0 * dx)
        {
            p.push(Phase::Gas, domain.wrap(x), Vec3::zeros(), mass, 2.0 * h);
        }
        InitialConditions {
            particles: p,
            domain,
        }
    }

    /// Right-state density.
    pub fn rho_right(&self) -> f64 {
        self.rho_left / Self::RATIO
    }
}
