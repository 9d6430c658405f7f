//! A grain under a constant acceleration in still gas (back-reaction off)
//! drifts at the terminal speed a t_s.
use crate::common::{experiment, tol};
use dustsph::config::{DragLawConfig, UniformFieldConfig};
use dustsph::particles::Phase;
use dustsph::verification::dust;

#[test]
fn dust_reaches_the_terminal_velocity_a_t_s() {
    let mut e = experiment("experiments/verification/dustybox.yaml");
    // t_s = rho_d / K = 0.1, dt = 0.01, run 30 t_s
    let d = e.physics.drag.as_mut().unwrap();
    d.back_reaction = false;
    // sub-steps of t_s/200: the steady state of drag(dt/2) kick(dt) drag(dt/2)
    // is then a t_s x / sinh(x), x = dt / (2 t_s) = 0.05: 4.2e-4 below a t_s
    d.subcycles = dustsph::config::Subcycles::Auto {
        max_dt_over_ts: 0.005,
    };
    if let DragLawConfig::ConstantK { k, .. } = &mut d.law {
        *k = 10.0;
    }
    e.physics.uniform_field = Some(UniformFieldConfig {
        phase: Phase::Dust,
        acceleration: [0.0, 0.0, -1.0e-2],
    });
    e.integrator.dt_max = Some(0.01);
    e.integrator.t_end = 3.0;
    let r = dust::terminal_velocity(&e).unwrap();
    // the discrete drag rate is the lattice-sum factor times K / rho_d
    let mut e0 = e.clone();
    e0.integrator.t_end = 0.0;
    let f = dust::dusty_box(&e0).unwrap().rate_factor;
    let discrete = r.exact / f;
    let err_discrete = (r.measured - discrete).abs() / discrete;
    eprintln!(
        "terminal velocity {:.6e}, a t_s {:.6e}: error {:.3e}; vs a/(discrete rate) {:.3e}",
        r.measured, r.exact, r.relative_error, err_discrete
    );
    assert!(
        r.relative_error < tol("terminal_velocity"),
        "{}",
        r.relative_error
    );
    assert!(
        err_discrete < tol("terminal_velocity_vs_discrete"),
        "{err_discrete}"
    );
}
