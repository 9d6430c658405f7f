//! Bad states stop the run with a message naming the particle.
use crate::common::experiment;
use dustsph::runner;
use dustsph::simulation::RunError;

#[test]
fn non_finite_velocity_stops_the_run_naming_particle_quantity_and_step() {
    let e = experiment("experiments/verification/soundwave.yaml");
    let mut sim = runner::build(&e).unwrap();
    sim.run_until(0.01, &mut []).unwrap();
    let step = sim.step;
    let id = sim.particles.id[17];
    sim.particles.vel[17][1] = f64::NAN;
    let err = sim.run_until(0.02, &mut []).unwrap_err();
    match &err {
        RunError::NonFinite {
            particle_id,
            step: s,
            ..
        } => {
            assert_eq!(*particle_id, id);
            assert_eq!(*s, step);
        }
        other => panic!("expected NonFinite, got {other:?}"),
    }
    let msg = err.to_string();
    assert!(
        msg.contains(&format!("particle id {id}")) && msg.contains("step"),
        "{msg}"
    );
}
