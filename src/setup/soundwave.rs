//! A travelling isothermal sound wave in a periodic 3D box.
//!
//! Box `[0, 1) x [0, L) x [0, L)` with `L = cross_section * dx`,
//! `dx = 1 / cells_per_wavelength`, one wavelength along x. A lattice
//! (cubic or body-centred cubic) is displaced by `xi = (A/k) cos(kx)` so that
//! `delta rho / rho = A sin(kx)`, and given `v_x = c_s A sin(kx)`: a wave
//! moving in +x at c_s.

use super::lattice::Lattice;
use super::InitialConditions;
use crate::domain::Domain;
use crate::particles::{Particles, Phase, Vec3};
use std::f64::consts::PI;

/// Parameters of the sound-wave box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SoundWave {
    /// Lattice cells per wavelength (cell size 1 / this).
    pub cells_per_wavelength: usize,
    /// Lattice type.
    pub lattice: Lattice,
    /// Lattice cells across y and z.
    pub cross_section: usize,
    /// Relative density amplitude A.
    pub amplitude: f64,
    /// Background density.
    pub density: f64,
    /// Sound speed (for the velocity eigenvector).
    pub sound_speed: f64,
    /// h = eta dx initially.
    pub eta: f64,
}

impl SoundWave {
    /// Wavenumber k = 2 pi (unit wavelength).
    pub const K: f64 = 2.0 * PI;

    /// Build the particles.
    pub fn build(&self) -> InitialConditions {
        let nx = self.cells_per_wavelength;
        let ny = self.cross_section;
        let dx = 1.0 / nx as f64;
        let l = ny as f64 * dx;
        let domain = Domain::periodic_box([0.0; 3], [1.0, l, l]);
        let mass = self.density * dx * dx * dx / self.lattice.per_cell() as f64;
        let k = Self::K;
        let mut p = Particles::default();
        for x in self.lattice.points([0.0; 3], [nx, ny, ny], dx) {
            let x0 = x[0];
            let xs = Vec3::new(x0 + self.amplitude / k * (k * x0).cos(), x[1], x[2]);
            let v = Vec3::new(self.sound_speed * self.amplitude * (k * x0).sin(), 0.0, 0.0);
            let h = self.eta * dx / (self.lattice.per_cell() as f64).cbrt();
            p.push(Phase::Gas, domain.wrap(xs), v, mass, h);
        }
        InitialConditions {
            particles: p,
            domain,
        }
    }
}
