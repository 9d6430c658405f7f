//! Multigrain dust with back-reaction, the integrated coupling: three
//! species with stopping times over 100x in one box follow the exact
//! solution of the linear (N+1)-velocity system at any step, stiff or not,
//! with momentum conserved to round-off.
use crate::common::{experiment, tol};
use dustsph::config::Experiment;
use dustsph::verification::multigrain::multigrain_box;

/// The box at dt = `ratio` t_s,min, run to 3 t_s,max (at least 4 steps).
fn at_ratio(ratio: f64) -> Experiment {
    let mut e = experiment("experiments/verification/dustybox_multigrain.yaml");
    let probe = multigrain_box(&{
        let mut p = e.clone();
        p.integrator.t_end = 0.0;
        p
    })
    .expect("probe");
    let ts = &probe.stopping_times;
    let dt = ratio * ts[0];
    e.integrator.dt_max = Some(dt);
    e.integrator.t_end = (3.0 * ts[ts.len() - 1]).max(4.0 * dt);
    e
}

#[test]
fn three_species_follow_the_exact_multigrain_box_at_any_step() {
    let bound = tol("multigrain_dustybox_velocity");
    let dp_bound = tol("multigrain_dustybox_momentum");
    for ratio in [0.1, 10.0, 1000.0] {
        let r = multigrain_box(&at_ratio(ratio)).expect("run");
        eprintln!(
            "dt/t_s,min {:.3e}: t_s {:?} (spread {:.1e}), {} steps, max |v - exact|/|dv0| {:.3e}, |dP|/sum m|v| {:.3e}",
            r.dt_over_ts_min, r.stopping_times, r.stopping_time_spread, r.steps, r.max_velocity_error, r.momentum_drift
        );
        let (lo, hi) = (r.stopping_times[0], r.stopping_times[2]);
        assert!(hi / lo > 99.0, "the species' t_s span only {:.1}x", hi / lo);
        assert!(
            (r.dt_over_ts_min / ratio - 1.0).abs() < 1e-6,
            "dt/t_s,min {}",
            r.dt_over_ts_min
        );
        assert!(
            r.max_velocity_error < bound,
            "dt/t_s,min {ratio}: max |v - v_exact|/|dv0| = {:.3e} > {bound:.1e}",
            r.max_velocity_error
        );
        assert!(
            r.momentum_drift < dp_bound,
            "dt/t_s,min {ratio}: |dP|/sum m|v| = {:.3e} > {dp_bound:.1e}",
            r.momentum_drift
        );
    }
}
