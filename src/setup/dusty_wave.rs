//! DUSTYWAVE initial conditions: the least-damped travelling eigenmode of
//! gas + dust coupled by a constant K ([`crate::analytic::dustywave`]) in a
//! periodic box `[0, 1) x [0, L)^2`, one wavelength along x.
//!
//! Each phase sits on a cubic lattice (the dust shifted by half a cell),
//! displaced by `xi = Re(i delta / k exp(i k x))` so that its density is
//! `rho (1 + Re(delta exp(i k x)))`, with velocity `Re(v exp(i k x))`.

use super::dusty_box::Grains;
use super::lattice;
use super::InitialConditions;
use crate::analytic::dustywave::{DustyWave as Dispersion, Eigenmode};
use crate::domain::Domain;
use crate::particles::{Particles, Phase, Vec3};
use nalgebra::Complex;
use std::f64::consts::PI;

/// Parameters of the dusty wave box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DustyWave {
    /// Lattice cells per wavelength, per phase.
    pub cells_per_wavelength: usize,
    /// Lattice cells across y and z.
    pub cross_section: usize,
    /// Relative gas density amplitude.
    pub amplitude: f64,
    /// Gas density.
    pub rho_gas: f64,
    /// Dust-to-gas ratio.
    pub dust_to_gas: f64,
    /// Drag coefficient K.
    pub k_drag: f64,
    /// Sound speed.
    pub sound_speed: f64,
    /// Initial h guess factor.
    pub eta: f64,
}

impl DustyWave {
    /// Wavenumber (unit wavelength).
    pub const K: f64 = 2.0 * PI;

    /// The dispersion problem.
    pub fn dispersion(&self) -> Dispersion {
        Dispersion {
            rho_gas: self.rho_gas,
            rho_dust: self.rho_gas * self.dust_to_gas,
            k_drag: self.k_drag,
            sound_speed: self.sound_speed,
            wavenumber: Self::K,
        }
    }

    /// The mode set up (None if the parameters give no travelling wave).
    pub fn mode(&self) -> Option<Eigenmode> {
        self.dispersion().travelling_mode(self.amplitude)
    }

    /// Build the particles.
    pub fn build(&self) -> InitialConditions {
        let mode = self
            .mode()
            .expect("dusty wave parameters give no travelling mode");
        build_mode(
            (self.cells_per_wavelength, self.cross_section, self.eta),
            (self.rho_gas, mode.gas_density, mode.gas_velocity),
            &[(
                self.dust_to_gas,
                mode.dust_density,
                mode.dust_velocity,
                Grains::POINT,
            )],
        )
    }
}

/// One travelling mode in the periodic box `[0, 1) x [0, L)^2` (unit
/// wavelength, `L` = `cross_section` cells): the gas on a cubic lattice of
/// `cells_per_wavelength` cells per wavelength with density `rho_gas`, each
/// dust species on the same lattice shifted by half a cell with its
/// dust-to-gas ratio and grains; each phase displaced by `xi = Re(i delta /
/// k exp(i k x))` (density `rho (1 + Re(delta exp(i k x)))`) with velocity
/// `Re(v exp(i k x))`. `lattice` is (cells per wavelength, cross-section
/// cells, eta of the h guess); `gas` is (rho_gas, delta, v); `dust` is
/// (dust-to-gas, delta, v, grains) per species.
pub fn build_mode(
    lattice: (usize, usize, f64),
    gas: (f64, Complex<f64>, Complex<f64>),
    dust: &[(f64, Complex<f64>, Complex<f64>, Grains)],
) -> InitialConditions {
    let (nx, ny, eta) = lattice;
    let (rho_gas, gas_delta, gas_vel) = gas;
    let dx = 1.0 / nx as f64;
    let l = ny as f64 * dx;
    let domain = Domain::periodic_box([0.0; 3], [1.0, l, l]);
    let k = DustyWave::K;
    let i = Complex::new(0.0, 1.0);
    let h = eta * dx / 2f64.cbrt();
    let mut p = Particles::default();
    let m_gas = rho_gas * dx * dx * dx;
    let mut phases = vec![(Phase::Gas, 0.0, m_gas, gas_delta, gas_vel, Grains::POINT)];
    for &(eps, delta, vel, grains) in dust {
        phases.push((Phase::Dust, 0.5 * dx, m_gas * eps, delta, vel, grains));
    }
    for (phase, off, m, delta, vel, grains) in phases {
        for x in self::lattice::cubic([off; 3], [nx, ny, ny], dx) {
            let e = Complex::new(0.0, k * x[0]).exp();
            let xi = (i * delta / k * e).re;
            let v = (vel * e).re;
            let pos = Vec3::new(x[0] + xi, x[1], x[2]);
            p.push(phase, domain.wrap(pos), Vec3::new(v, 0.0, 0.0), m, h);
            if phase == Phase::Dust {
                p.set_last_grain(grains.size, grains.density);
            }
        }
    }
    InitialConditions {
        particles: p,
        domain,
    }
}
