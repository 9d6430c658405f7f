//! A uniform lattice gives the uniform density.
use crate::common::tol;
use dustsph::domain::Domain;
use dustsph::eos::Eos;
use dustsph::particles::{Particles, Phase, Vec3};
use dustsph::setup::lattice;
use dustsph::simulation::{Params, Simulation};

#[test]
fn uniform_lattice_density_matches_exact_and_h_gives_eta() {
    let n = 16;
    let dx = 1.0 / n as f64;
    let rho0 = 2.5;
    let mut p = Particles::default();
    for x in lattice::cubic([0.0; 3], [n, n, n], dx) {
        // a poor initial h: the solve must find h = eta dx
        p.push(Phase::Gas, x, Vec3::zeros(), rho0 * dx * dx * dx, 2.0 * dx);
    }
    let mut sim = Simulation::new(
        p,
        Domain::periodic_box([0.0; 3], [1.0; 3]),
        Eos::Isothermal { sound_speed: 1.0 },
        Params::default(),
        None,
    );
    sim.initialise().unwrap();
    let worst = sim
        .particles
        .rho
        .iter()
        .map(|r| (r - rho0).abs() / rho0)
        .fold(0.0, f64::max);
    assert!(
        worst < tol("uniform_lattice_density"),
        "worst density error {worst}"
    );
    let hworst = sim
        .particles
        .h
        .iter()
        .map(|h| (h / (1.2 * dx) - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(
        hworst < tol("uniform_lattice_density"),
        "worst h error {hworst}"
    );
    // pressure forces vanish by symmetry on a perfect lattice
    let amax = sim
        .particles
        .acc_hydro
        .iter()
        .map(|a| a.norm())
        .fold(0.0, f64::max);
    assert!(amax < 1e-9, "lattice must be in equilibrium, |a| = {amax}");
    eprintln!("uniform lattice: worst density error {worst:.3e}, h error {hworst:.3e}");
}
