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
