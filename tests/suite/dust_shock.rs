//! DUSTYSHOCK at K = 1000: the strongly coupled shock tube with
//! back-reaction (the parcel drag) conserves momentum to round-off. Its
//! agreement with the strong-drag limit, and its convergence, are
//! tests/suite/convergence.rs's.
use crate::common::{experiment, tol};
use dustsph::runner;

#[test]
fn dusty_shock_conserves_momentum_with_back_reaction() {
    let mut e = experiment("experiments/verification/dustyshock.yaml");
    e.integrator.t_end = 0.05;
    let mut sim = runner::build(&e).unwrap();
    let p0 = sim.total_momentum();
    let scale: f64 = (0..sim.particles.len())
        .map(|i| sim.particles.mass[i] * sim.particles.vel[i].norm())
        .sum::<f64>()
        .max(sim.particles.total_mass() * 1.0);
    sim.run_until(e.integrator.t_end, &mut []).unwrap();
    let moving: f64 = (0..sim.particles.len())
        .map(|i| sim.particles.mass[i] * sim.particles.vel[i].norm())
        .sum();
    let dp = (sim.total_momentum() - p0).norm() / moving.max(scale * 1e-3);
    eprintln!("dustyshock: {} steps, |dP| / sum m|v| = {dp:.2e}", sim.step);
    assert!(moving > 1e-3 * scale, "the shock tube did not move");
    assert!(dp < tol("drag_momentum_roundoff"), "{dp}");
}
