//! Kick and drift operators over particle arrays (parallel, per particle).

use crate::domain::Domain;
use crate::particles::Vec3;
use rayon::prelude::*;

/// `v += dt * a` for every particle.
pub fn kick(vel: &mut [Vec3], acc: &[Vec3], dt: f64) {
    vel.par_iter_mut()
        .zip(acc.par_iter())
        .for_each(|(v, a)| *v += a * dt);
}

/// `x += dt * v`, wrapped into the domain's periodic axes.
pub fn drift(pos: &mut [Vec3], vel: &[Vec3], dt: f64, domain: &Domain) {
    let periodic = domain.any_periodic();
    pos.par_iter_mut().zip(vel.par_iter()).for_each(|(x, v)| {
        *x += v * dt;
        if periodic {
            *x = domain.wrap(*x);
        }
    });
}

/// `out = v + dt * a`: the velocity predicted to the end of the step, for
/// velocity-dependent forces (viscosity, drag).
pub fn predict(out: &mut [Vec3], vel: &[Vec3], acc: &[Vec3], dt: f64) {
    out.par_iter_mut()
        .zip(vel.par_iter().zip(acc.par_iter()))
        .for_each(|(o, (v, a))| *o = v + a * dt);
}
