//! The force pass: the hydrodynamic acceleration (pressure with grad-h
//! terms, Monaghan 1992 viscosity, the two-fluid mixed pressure) and the
//! timestep wanted by each active particle, a gather over its exact
//! symmetric neighbour list.
//!
//! It owns the per-pass particle quantities ([`ForcePrep`]) and the pair
//! term ([`PairForce::term`]), which the block-timestep pair kicks
//! ([`super::pair_kicks`]) evaluate again for single pairs: both use the
//! same arithmetic, so `m_i a_ij = -m_j a_ji` to round-off, pair by pair.

use super::{Simulation, UpdateTally, K};
use crate::domain::Domain;
use crate::eos::Eos;
use crate::integrator::block_bins;
use crate::integrator::timestep;
use crate::kernel::Kernel;
use crate::particles::{Particles, Phase, Vec3};
use crate::physics::{hydro, viscosity};
use rayon::prelude::*;

/// Per-particle quantities of one force pass, computed once: the pressure,
/// the gas pressure factor `theta P / (Omega rho^2)` (eq. 11; 0 for dust)
/// and `1/h`.
#[derive(Debug, Clone, Default)]
pub(crate) struct ForcePrep {
    pub pressure: Vec<f64>,
    pub pfactor: Vec<f64>,
    pub hinv: Vec<f64>,
}

impl ForcePrep {
    /// From the particles' current sound speed, density, Omega and volume
    /// fraction (a pure function of them, so recomputing gives the same bits).
    pub fn of(p: &Particles) -> Self {
        let pressure: Vec<f64> = (0..p.len())
            .into_par_iter()
            .with_min_len(1024)
            .map(|i| Eos::pressure(p.sound_speed[i], p.rho[i]))
            .collect();
        let pfactor: Vec<f64> = (0..p.len())
            .into_par_iter()
            .with_min_len(1024)
            .map(|i| {
                if p.phase[i] != Phase::Gas {
                    return 0.0;
                }
                p.volume_fraction[i] * hydro::pressure_factor(pressure[i], p.rho[i], p.omega[i])
            })
            .collect();
        let hinv: Vec<f64> = p.h.par_iter().with_min_len(1024).map(|h| 1.0 / h).collect();
        ForcePrep {
            pressure,
            pfactor,
            hinv,
        }
    }
}

/// Everything a pair term reads.
pub(crate) struct PairForce<'a> {
    pub p: &'a Particles,
    pub vel: &'a [Vec3],
    pub prep: &'a ForcePrep,
    pub visc: viscosity::ArtificialViscosity,
    pub domain: Domain,
    pub periodic: bool,
}

/// Particle i's values, hoisted out of its neighbour loop.
#[derive(Clone, Copy)]
pub(crate) struct PairI {
    i: usize,
    x: Vec3,
    h: f64,
    c: f64,
    rho: f64,
    v: Vec3,
    gas: bool,
    theta: f64,
    pf: f64,
    hinv: f64,
}

impl PairForce<'_> {
    /// Particle i's hoisted values; `None` for a point grain (dust with no
    /// volume), which feels no pressure and exerts none.
    #[inline(always)]
    pub fn particle(&self, i: usize) -> Option<PairI> {
        let p = self.p;
        let gas = p.phase[i] == Phase::Gas;
        let theta = p.volume_fraction[i];
        if !gas && theta == 0.0 {
            return None;
        }
        Some(PairI {
            i,
            x: p.pos[i],
            h: p.h[i],
            c: p.sound_speed[i],
            rho: p.rho[i],
            v: self.vel[i],
            gas,
            theta,
            pf: self.prep.pfactor[i],
            hinv: self.prep.hinv[i],
        })
    }

    /// The pair term of i from j: `(dx, f, |mu|)` with the acceleration
    /// `f dx` (`dx = x_i - x_j`) and the viscosity's `|mu|` inside the
    /// support (for the signal speed); `None` for a dust-dust pair. Without
    /// branches on the support or the approach: beyond 2 max(h_i, h_j) both
    /// kernels vanish and f is an exact zero; r = 0 (i itself) gives f = 0.
    #[inline(always)]
    pub fn term(&self, a: &PairI, j: usize) -> Option<([f64; 3], f64, f64)> {
        let p = self.p;
        let mut d = a.x - p.pos[j];
        if self.periodic {
            d = self.domain.min_image(d);
        }
        let dx = [d[0], d[1], d[2]];
        let r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
        let r = r2.sqrt();
        let rinv = if r2 > 0.0 { 1.0 / r } else { 0.0 };
        let gas_j = p.phase[j] == Phase::Gas;
        let dwi = K::dw_dr_hinv(r, a.hinv);
        let dwj = K::dw_dr_hinv(r, self.prep.hinv[j]);
        let mj = p.mass[j];
        let pr = &self.prep.pressure;
        let (s, mu_in) = match (a.gas, gas_j) {
            (true, true) => {
                let hj = p.h[j];
                let s = hydro::pressure_pair(mj, a.pf, self.prep.pfactor[j], dwi, dwj);
                let dv = a.v - self.vel[j];
                let vdotr = dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2];
                let (pi, mu) = viscosity::monaghan_1992_pi(
                    &self.visc,
                    vdotr,
                    r2,
                    0.5 * (a.h + hj),
                    0.5 * (a.c + p.sound_speed[j]),
                    0.5 * (a.rho + p.rho[j]),
                );
                let rs = K::SUPPORT_Q * a.h.max(hj);
                let mu_in = if r2 < rs * rs { mu.abs() } else { 0.0 };
                (s - mj * pi * 0.5 * (dwi + dwj), mu_in)
            }
            // gas i, dust j: -m_j theta_j P_i / (rho_i rho_j) grad W (eq. 12)
            (true, false) => (
                hydro::mixed_pressure_pair(
                    mj,
                    p.volume_fraction[j],
                    pr[a.i],
                    a.rho,
                    p.rho[j],
                    dwi,
                    dwj,
                ),
                0.0,
            ),
            // dust i, gas j: -theta_i m_b P_b / (rho_i rho_b) grad W (eq. 15)
            (false, true) => (
                hydro::mixed_pressure_pair(mj, a.theta, pr[j], a.rho, p.rho[j], dwi, dwj),
                0.0,
            ),
            (false, false) => return None,
        };
        Some((dx, s * rinv, mu_in))
    }

    /// The acceleration of i from j alone (zero for a point grain or a
    /// dust-dust pair).
    #[inline]
    pub fn acc(&self, i: usize, j: usize) -> Vec3 {
        let Some(a) = self.particle(i) else {
            return Vec3::zeros();
        };
        match self.term(&a, j) {
            Some((dx, f, _)) => Vec3::new(f * dx[0], f * dx[1], f * dx[2]),
            None => Vec3::zeros(),
        }
    }
}

impl Simulation {
    /// The pair-term context of the current state (predicted velocities,
    /// the last pass's [`ForcePrep`]).
    pub(crate) fn pair_force(&self) -> PairForce<'_> {
        PairForce {
            p: &self.particles,
            vel: &self.vel_pred,
            prep: &self.force_prep,
            visc: self.params.viscosity,
            domain: self.domain,
            periodic: self.domain.any_periodic(),
        }
    }

    /// Acceleration and wanted timestep of every active particle (all for
    /// `None`), over the exact symmetric lists of the density pass.
    pub(super) fn force_pass(&mut self, active: Option<&[bool]>) {
        let eos = self.eos;
        let is_active = |i: usize| active.is_none_or(|a| a[i]);
        let p = &mut self.particles;
        // the sound speed at the new position of each active particle;
        // inactive ones keep theirs, consistent with their density
        p.sound_speed
            .par_iter_mut()
            .zip(p.pos.par_iter())
            .enumerate()
            .for_each(|(i, (c, x))| {
                if is_active(i) {
                    *c = eos.sound_speed(x)
                }
            });
        self.force_prep = ForcePrep::of(&self.particles);
        let (courant, ff) = (self.params.courant, self.params.force_factor);
        let visc = self.params.viscosity;
        let pf = self.pair_force();
        let p = &self.particles;
        let lists = &self.lists;
        debug_assert!(lists.exact, "the force pass needs exact lists");
        // the criterion that set the step: 0 Courant, 1 force, 2 none
        let force_on = |i: usize| -> (Vec3, f64, u8) {
            let Some(a) = pf.particle(i) else {
                // point grains: no pressure, no mixed pressure
                return (Vec3::zeros(), f64::INFINITY, 2);
            };
            let mut acc = [0.0f64; 3];
            let mut mu_max: f64 = 0.0;
            for &j in lists.of(i) {
                let Some((dx, f, mu_in)) = pf.term(&a, j as usize) else {
                    continue;
                };
                mu_max = mu_max.max(mu_in);
                acc[0] += f * dx[0];
                acc[1] += f * dx[1];
                acc[2] += f * dx[2];
            }
            let acc = Vec3::new(acc[0], acc[1], acc[2]);
            let dt_force = timestep::force_dt(ff, a.h, acc.norm());
            if a.gas {
                let vsig = viscosity::signal_speed(&visc, a.c, mu_max);
                let dt_courant = timestep::courant_dt(courant, a.h, vsig);
                if dt_courant <= dt_force {
                    (acc, dt_courant, 0)
                } else {
                    (acc, dt_force, 1)
                }
            } else {
                (acc, dt_force, if dt_force.is_finite() { 1 } else { 2 })
            }
        };
        let res: Vec<(usize, Vec3, f64, u8)> = (0..p.len())
            .into_par_iter()
            .with_min_len(256)
            .filter(|&i| is_active(i))
            .map(|i| {
                let (a, dt, crit) = force_on(i);
                (i, a, dt, crit)
            })
            .collect();
        let p = &mut self.particles;
        for &(i, a, dt, _) in &res {
            p.acc_hydro[i] = a;
            p.dt_wanted[i] = dt;
        }
        if let Some(t) = &mut self.tally {
            for &(i, _, _, crit) in &res {
                let which = match crit {
                    0 => &mut t.courant,
                    1 => &mut t.force,
                    _ => &mut t.none,
                };
                UpdateTally::add(which, p.id[i]);
            }
        }
        if active.is_none() {
            self.dt_next = match self.params.block {
                None => p
                    .dt_wanted
                    .iter()
                    .copied()
                    .fold(self.params.dt_max, f64::min),
                Some(bp) => block_bins::cycle_length(&p.dt_wanted, self.params.dt_max, bp),
            };
        }
    }
}
