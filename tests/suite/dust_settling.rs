//! 1 mm grains settle in a relaxed disk column at 50 AU (Omega t_s = 0.21 at
//! the midplane) as the same grains under the vertical equation of motion,
//! and close to the terminal-velocity solution v_z = -Omega^2 t_s z.
use crate::common::{experiment, tol};
use dustsph::verification::dust;

#[test]
fn dust_layer_settles_as_the_analytic_solution() {
    let e = experiment("experiments/verification/settling.yaml");
    let r = dust::settling(&e, 3.0, 1.5, e.integrator.t_end / 8.0).unwrap();
    for k in 0..r.time.len() {
        eprintln!(
            "settling t = {:.3}: rms z/H {:.4}, terminal {:.4}, full equation {:.4}",
            r.time[k], r.measured[k], r.predicted[k], r.predicted_full[k]
        );
    }
    eprintln!(
        "settling: max error vs terminal {:.3e}, vs full equation {:.3e} ({} grains, St_mid {:.3})",
        r.max_relative_error, r.max_relative_error_full, r.tracked, r.stokes_midplane
    );
    // the layer has really settled: rms height down by > 5x
    assert!(r.measured.last().unwrap() < &(0.2 * r.measured[0]));
    assert!(
        r.max_relative_error_full < tol("settling_vs_full_equation"),
        "{}",
        r.max_relative_error_full
    );
    assert!(
        r.max_relative_error < tol("settling_vs_terminal_velocity"),
        "{}",
        r.max_relative_error
    );
}
