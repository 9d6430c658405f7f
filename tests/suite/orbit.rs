//! Gas orbiting a live star conserves angular and linear momentum.
use crate::common::{experiment, tol};
use dustsph::verification;

#[test]
fn gas_orbiting_star_conserves_angular_and_linear_momentum_over_ten_orbits() {
    let e = experiment("experiments/verification/orbit.yaml");
    let r = verification::orbit(&e).unwrap();
    eprintln!(
        "orbit: {} steps, {} accreted, |dL|/|L| = {:.3e}, |dP|/sum m|v| = {:.3e}",
        r.steps, r.accreted, r.angular_momentum_drift, r.momentum_drift
    );
    assert!(r.angular_momentum_drift < tol("orbit_angular_momentum"));
    assert!(r.momentum_drift < tol("orbit_linear_momentum"));
}

#[test]
fn a_particle_plunging_through_the_accretion_radius_within_one_global_step_is_accreted() {
    // a gas particle of the annulus stopped dead at ~0.8 code falls through
    // the star in t_ff ~ 0.8 code; one global step of 1 code spans the
    // plunge within the star's sub-cycles, whose length was set at the
    // step's start: unmarked, it left at the unresolved pericentre with
    // the energy error (how grains were flung out of the quick disk,
    // reports/issue35/global_step_flinging.txt)
    let e = crate::common::experiment("experiments/verification/orbit.yaml");
    let mut sim = dustsph::runner::build(&e).unwrap();
    let star = sim.star.unwrap().pos;
    let i = (0..sim.particles.len())
        .min_by(|&a, &b| {
            let ra = (sim.particles.pos[a] - star).norm();
            let rb = (sim.particles.pos[b] - star).norm();
            ra.total_cmp(&rb)
        })
        .unwrap();
    let id = sim.particles.id[i];
    sim.particles.vel[i] = dustsph::particles::Vec3::zeros();
    let before = sim.star.unwrap().accreted.count;
    sim.advance(1.0).unwrap();
    let p = &sim.particles;
    let left = (0..p.len())
        .find(|&k| p.id[k] == id)
        .map(|k| (p.pos[k] - sim.star.unwrap().pos).norm());
    assert!(
        left.is_none(),
        "the plunging particle was not accreted: it is at r = {left:?} code"
    );
    assert!(sim.star.unwrap().accreted.count > before);
}
