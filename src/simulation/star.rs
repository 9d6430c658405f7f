//! The star and the fields that do not come from the particles: the
//! external accelerations, the star's reaction, the global step's star
//! sub-cycles and drift, accretion onto the star, and the relaxation's
//! disk damping (a friction between the gas and the star's frame).

use super::{det_sum_vec3, DustMode, ExternalField, Simulation};
use crate::integrator::{leapfrog, timestep};
use crate::particles::{Phase, Vec3};
use rayon::prelude::*;

impl Simulation {
    /// Star gravity (and the uniform field) on every particle at the
    /// current positions.
    pub(super) fn compute_ext(&mut self) {
        let star = self.star;
        let field = self.params.uniform_field;
        let vertical = self.params.vertical_gravity_omega;
        if star.is_none() && field.is_none() && vertical.is_none() {
            return;
        }
        let ext = self.external_field();
        let p = &mut self.particles;
        p.acc_ext
            .par_iter_mut()
            .zip(p.pos.par_iter())
            .zip(p.phase.par_iter())
            .for_each(|((a, x), ph)| *a = ext.at(*x, *ph));
    }

    pub(super) fn external_field(&self) -> ExternalField {
        ExternalField {
            star: self.star.map(|s| (s.pos, s.mass)),
            uniform: self.params.uniform_field,
            vertical_omega: self.params.vertical_gravity_omega,
        }
    }

    /// Acceleration of the star from the particles: `-sum m_j a_j / M`,
    /// exactly the reaction of the star's pull on them.
    pub(super) fn star_acceleration(&self) -> Vec3 {
        let Some(star) = self.star else {
            return Vec3::zeros();
        };
        let p = &self.particles;
        // passive dust: test particles, whose pull the star does not feel
        let passive = self.params.dust_mode == DustMode::Passive;
        -det_sum_vec3(p.len(), |i| {
            if passive && p.phase[i] == Phase::Dust {
                Vec3::zeros()
            } else {
                p.acc_ext[i] * p.mass[i]
            }
        }) / star.mass
    }

    pub(super) fn star_subcycle_dt(&self, dt: f64) -> (u64, f64) {
        let Some(star) = self.star else {
            return (1, dt);
        };
        let f = self.params.star_dt_factor;
        let dt_ext = self
            .particles
            .pos
            .par_iter()
            .map(|x| timestep::kepler_dt(f, (x - star.pos).norm(), star.mass))
            .reduce(|| f64::INFINITY, f64::min);
        let n = (dt / dt_ext).ceil().max(1.0);
        (n as u64, dt / n)
    }

    pub(super) fn kick_ext(&mut self, dt: f64) {
        if self.star.is_none()
            && self.params.uniform_field.is_none()
            && self.params.vertical_gravity_omega.is_none()
        {
            return;
        }
        let a_star = self.star_acceleration();
        leapfrog::kick(&mut self.particles.vel, &self.particles.acc_ext, dt);
        if let Some(s) = self.star.as_mut() {
            if !s.fixed {
                s.vel += a_star * dt;
            }
        }
    }

    pub(super) fn drift(&mut self, dt: f64) {
        leapfrog::drift(
            &mut self.particles.pos,
            &self.particles.vel,
            dt,
            &self.domain,
        );
        if let Some(s) = self.star.as_mut() {
            if !s.fixed {
                s.pos += s.vel * dt;
            }
        }
    }

    /// Remove particles inside the accretion radius, adding their mass and
    /// momentum to the star (in index order, so deterministically).
    pub(super) fn accrete(&mut self) {
        let mut inside = vec![false; self.particles.len()];
        self.mark_accreted(&mut inside);
        self.accrete_marked(&inside);
    }

    /// Mark the particles inside the star's accretion radius now in `hit`
    /// (on global steps after each drift of the star's sub-cycles, so that
    /// a grain that plunges through the radius within one step is accreted
    /// at the step's end instead of being slung out by the unresolved
    /// pericentre).
    pub(super) fn mark_accreted(&self, hit: &mut [bool]) {
        let Some(star) = self.star else { return };
        let r2acc = star.accretion_radius * star.accretion_radius;
        for (h, x) in hit.iter_mut().zip(&self.particles.pos) {
            *h |= (x - star.pos).norm_squared() < r2acc;
        }
    }

    /// Accrete the particles marked in `hit` ([`Self::mark_accreted`]).
    pub(super) fn accrete_marked(&mut self, hit: &[bool]) {
        let Some(mut star) = self.star else { return };
        let p = &self.particles;
        let keep: Vec<bool> = hit.iter().map(|&h| !h).collect();
        if keep.iter().all(|&k| k) {
            return;
        }
        let passive = self.params.dust_mode == DustMode::Passive;
        for i in (0..p.len()).filter(|&i| !keep[i]) {
            let (m, x, v) = (p.mass[i], p.pos[i], p.vel[i]);
            if passive && p.phase[i] == Phase::Dust {
                // a test particle: what it carried is recorded only
                let t = &mut star.test_accreted;
                t.count += 1;
                t.mass += m;
                t.momentum += v * m;
                t.spin += x.cross(&v) * m;
                continue;
            }
            let l_before = star.pos.cross(&star.vel) * star.mass + x.cross(&v) * m;
            let mt = star.mass + m;
            let new_pos = (star.pos * star.mass + x * m) / mt;
            let new_vel = (star.vel * star.mass + v * m) / mt;
            if !star.fixed {
                star.pos = new_pos;
                star.vel = new_vel;
                star.accreted.spin += l_before - star.pos.cross(&star.vel) * mt;
            } else {
                star.accreted.spin += x.cross(&v) * m;
            }
            star.mass = mt;
            star.accreted.count += 1;
            star.accreted.mass += m;
            star.accreted.momentum += v * m;
        }
        self.star = Some(star);
        self.particles.retain_mask(&keep);
        let mut k = keep.iter();
        self.vel_pred.retain(|_| *k.next().expect("mask"));
        self.block.retain(&keep);
        // the tree keeps its structure without them (refitted before its
        // next use), so an accretion costs no rebuild
        if let Some(t) = &mut self.tree {
            if t.len() == keep.len() {
                t.remove(&keep);
            } else {
                self.tree = None;
            }
        }
    }

    /// The disk damping of particle i over `dt` (gas only, with a star and
    /// `disk_damping_orbits`); the momentum it moves from the gas to the
    /// star is added to `stats.damping_momentum`.
    pub(crate) fn damp_disk(&mut self, i: usize, dt: f64) {
        let (Some(orbits), Some(star)) = (self.params.disk_damping_orbits, self.star) else {
            return;
        };
        let p = &mut self.particles;
        if p.phase[i] != Phase::Gas {
            return;
        }
        let v_rel = p.vel[i] - star.vel;
        let damped = crate::physics::disk_damping::damp_radial_vertical(
            p.pos[i] - star.pos,
            v_rel,
            star.mass,
            orbits,
            dt,
        );
        let dp = (damped - v_rel) * p.mass[i];
        self.stats.damping_momentum += dp;
        p.vel[i] = damped + star.vel;
        // the reaction on the star: a friction between the gas and the
        // star's frame, so the barycentre stays at rest
        if let Some(s) = self.star.as_mut().filter(|s| !s.fixed) {
            s.vel -= dp / s.mass;
        }
    }
}
