//! A vertical column of a protoplanetary disk for dust settling (after the
//! DUSTSETTLE test of Price & Laibe 2015): the local vertical gravity
//! `g_z = -Omega^2 z` at radius R, isothermal gas with `c_s = H Omega` in
//! hydrostatic equilibrium `rho = rho_0 exp(-z^2 / 2H^2)`, periodic in x and
//! y, open in z. Each of `nxy^2` columns holds `nz` gas particles at the
//! Gaussian quantiles (alternate columns shifted by half a quantile), the
//! column spacing equal to the midplane spacing in z; one dust particle per
//! gas particle with `dust_to_gas` of its mass, on it or shifted by half a
//! column spacing in x and y.

use super::dusty_box::Grains;
use super::InitialConditions;
use crate::domain::Domain;
use crate::particles::{Particles, Phase, Vec3};
use statrs::distribution::{ContinuousCDF, Normal};
use std::f64::consts::PI;

/// Parameters of the column, code units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettlingColumn {
    /// Vertical frequency Omega (Keplerian at the column's radius).
    pub omega: f64,
    /// Gas scale height H.
    pub scale_height: f64,
    /// Gas surface density (before truncation).
    pub surface_density: f64,
    /// Columns across x and y.
    pub nxy: usize,
    /// Gas particles per column.
    pub nz: usize,
    /// Truncation |z| < z_max_h H.
    pub z_max_h: f64,
    /// Dust grains.
    pub grains: Grains,
    /// Dust-to-gas mass ratio.
    pub dust_to_gas: f64,
    /// Initial h guess factor.
    pub eta: f64,
    /// Shift the dust by half a column spacing in x and y (else it sits on
    /// the gas, as the paper lays it: the r = 0 pair then carries no drag).
    pub dust_offset: bool,
}

impl SettlingColumn {
    /// Midplane gas density of the (untruncated) column.
    pub fn rho0(&self) -> f64 {
        self.surface_density / ((2.0 * PI).sqrt() * self.scale_height)
    }

    /// Sound speed H Omega.
    pub fn sound_speed(&self) -> f64 {
        self.scale_height * self.omega
    }

    /// Build the particles.
    pub fn build(&self) -> InitialConditions {
        let n = Normal::new(0.0, 1.0).expect("unit normal");
        let (u0, u1) = (n.cdf(-self.z_max_h), n.cdf(self.z_max_h));
        let frac = u1 - u0;
        // midplane spacing of the quantiles: dz = (frac / nz) / pdf(0) H
        let dx = frac / self.nz as f64 * (2.0 * PI).sqrt() * self.scale_height;
        let l = self.nxy as f64 * dx;
        let domain = Domain {
            lo: [0.0, 0.0, f64::NEG_INFINITY],
            hi: [l, l, f64::INFINITY],
            periodic: [true, true, false],
        };
        let m = self.surface_density * frac * dx * dx;
        let m_gas = m / self.nz as f64;
        let h = self.eta * dx;
        let mut gas = Vec::new();
        for i in 0..self.nxy {
            for j in 0..self.nxy {
                let shift = if (i + j) % 2 == 0 { 0.25 } else { 0.75 };
                for k in 0..self.nz {
                    let u = u0 + frac * (k as f64 + shift) / self.nz as f64;
                    let z = self.scale_height * n.inverse_cdf(u);
                    gas.push(Vec3::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx, z));
                }
            }
        }
        let mut p = Particles::default();
        for &x in &gas {
            p.push(Phase::Gas, x, Vec3::zeros(), m_gas, h);
        }
        let off = if self.dust_offset { 0.5 * dx } else { 0.0 };
        for &x in &gas {
            let x = domain.wrap(x + Vec3::new(off, off, 0.0));
            p.push(Phase::Dust, x, Vec3::zeros(), m_gas * self.dust_to_gas, h);
            p.set_last_grain(self.grains.size, self.grains.density);
        }
        InitialConditions {
            particles: p,
            domain,
        }
    }
}
