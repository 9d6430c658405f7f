//! A gas disk around a point-mass star (Barriere-Fouchet et al. 2005, sect. 4).
//!
//! Surface density `Sigma ∝ R^-p` between `r_in` and `r_out` holding
//! `disk_mass`; vertically Gaussian with `H = c_s / Omega_K` and
//! `c_s = c0 (R/r0)^-q`; Keplerian azimuthal velocity (optionally corrected
//! for the radial pressure gradient). Sampling is seeded (ChaCha8) and so
//! reproducible on every platform: random (the paper), or quasi-random, a
//! Halton sequence (bases 2, 3, 5) in the three cumulative mass coordinates
//! (R, phi, z), shifted by a seeded random rotation, whose low discrepancy
//! removes most of the Poisson noise of the random sampling.

use super::InitialConditions;
use crate::domain::Domain;
use crate::particles::{Particles, Phase, Vec3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use std::f64::consts::PI;

/// How the disk's particles sample its mass distribution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Sampling {
    /// Independent uniform deviates in the cumulative mass coordinates.
    #[default]
    Random,
    /// A Halton sequence in the cumulative mass coordinates.
    QuasiRandom,
}

/// Element `k` of the van der Corput sequence in base `b` (the radical
/// inverse of k).
fn radical_inverse(mut k: u64, b: u64) -> f64 {
    let (mut x, mut f) = (0.0, 1.0 / b as f64);
    while k > 0 {
        x += (k % b) as f64 * f;
        k /= b;
        f /= b as f64;
    }
    x
}

/// Parameters of the disk, code units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disk {
    /// Number of gas particles.
    pub n_gas: usize,
    /// Inner radius.
    pub r_in: f64,
    /// Outer radius.
    pub r_out: f64,
    /// Sigma ∝ R^-sigma_index.
    pub sigma_index: f64,
    /// Total gas mass.
    pub disk_mass: f64,
    /// Star mass (G M).
    pub star_mass: f64,
    /// Sound speed at r0.
    pub c0: f64,
    /// c_s ∝ R^-q.
    pub q: f64,
    /// Reference radius of c0.
    pub r0: f64,
    /// Add the pressure-gradient correction to v_phi (paper: no).
    pub pressure_corrected: bool,
    /// Random or quasi-random sampling.
    pub sampling: Sampling,
    /// RNG seed.
    pub seed: u64,
    /// h = eta n^(-1/3), for the initial guess.
    pub eta: f64,
}

impl Disk {
    /// Sound speed at cylindrical radius R.
    pub fn sound_speed(&self, r: f64) -> f64 {
        self.c0 * (r / self.r0).powf(-self.q)
    }
    /// Scale height H = c_s / Omega_K.
    pub fn scale_height(&self, r: f64) -> f64 {
        self.sound_speed(r) / (self.star_mass / (r * r * r)).sqrt()
    }
    /// Surface density Sigma(R) inside [r_in, r_out].
    pub fn sigma(&self, r: f64) -> f64 {
        let e = 2.0 - self.sigma_index;
        let norm = self.disk_mass * e / (2.0 * PI * (self.r_out.powf(e) - self.r_in.powf(e)));
        norm * r.powf(-self.sigma_index)
    }

    /// Sample the disk.
    pub fn build(&self) -> InitialConditions {
        assert!(
            (self.sigma_index - 2.0).abs() > 1e-12,
            "sigma_index = 2 is not supported"
        );
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        let e = 2.0 - self.sigma_index;
        let (a, b) = (self.r_in.powf(e), self.r_out.powf(e));
        let m = self.disk_mass / self.n_gas as f64;
        let mut p = Particles::default();
        // (drawn for the quasi-random sampling only: the random one keeps
        // the sequence of deviates it always had)
        let shift: [f64; 3] = match self.sampling {
            Sampling::Random => [0.0; 3],
            Sampling::QuasiRandom => [rng.random(), rng.random(), rng.random()],
        };
        let normal = statrs::distribution::Normal::standard();
        for k in 0..self.n_gas {
            let (u, uphi, g) = match self.sampling {
                Sampling::Random => (
                    rng.random::<f64>(),
                    rng.random::<f64>(),
                    rng.sample::<f64, _>(StandardNormal),
                ),
                Sampling::QuasiRandom => {
                    let q = |base: u64, s: f64| (radical_inverse(k as u64 + 1, base) + s).fract();
                    // the z deviate kept off 0 and 1, where the inverse CDF diverges
                    let uz = q(5, shift[2]).clamp(1e-12, 1.0 - 1e-12);
                    (
                        q(2, shift[0]),
                        q(3, shift[1]),
                        statrs::distribution::ContinuousCDF::inverse_cdf(&normal, uz),
                    )
                }
            };
            let r = (a + u * (b - a)).powf(1.0 / e);
            let phi = 2.0 * PI * uphi;
            let hz = self.scale_height(r);
            let z = g * hz;
            let omega2 = self.star_mass / (r * r * r);
            let mut vphi2 = omega2 * r * r;
            if self.pressure_corrected {
                // dlnP/dlnR at the midplane for P = c_s^2 Sigma / (sqrt(2 pi) H)
                let dlnp = -self.sigma_index - 2.0 * self.q - (1.5 - self.q);
                vphi2 += self.sound_speed(r).powi(2) * dlnp;
            }
            let vphi = vphi2.max(0.0).sqrt();
            let pos = Vec3::new(r * phi.cos(), r * phi.sin(), z);
            let vel = Vec3::new(-vphi * phi.sin(), vphi * phi.cos(), 0.0);
            let rho = self.sigma(r) / ((2.0 * PI).sqrt() * hz) * (-0.5 * g * g).exp();
            let h = self.eta * (m / rho).cbrt();
            p.push(Phase::Gas, pos, vel, m, h);
        }
        InitialConditions {
            particles: p,
            domain: Domain::open(),
        }
    }
}
