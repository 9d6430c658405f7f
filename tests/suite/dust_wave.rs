//! DUSTYWAVE: the least-damped mode's damping rate and phase speed against
//! the cubic dispersion relation, at weak (K = 0.1), intermediate (K = 1)
//! and strong (K = 10) coupling.
use crate::common::{experiment, tol};
use dustsph::config::DragLawConfig;
use dustsph::verification::dust;

#[test]
fn dusty_wave_matches_the_dispersion_relation() {
    for (k_drag, label, damping_tol) in [
        (0.1, "weak", tol("dustywave_damping_weak")),
        (1.0, "intermediate", tol("dustywave_damping_intermediate")),
        (10.0, "strong", tol("dustywave_damping_strong")),
    ] {
        let mut e = experiment("experiments/verification/dustywave.yaml");
        if let DragLawConfig::ConstantK { k, .. } = &mut e.physics.drag.as_mut().unwrap().law {
            *k = k_drag;
        }
        let r = dust::dusty_wave(&e).unwrap();
        eprintln!(
            "dustywave {label} (K = {k_drag}): s = {:.5}{:+.5}i, exact {:.5}{:+.5}i, discrete-c {:.5}{:+.5}i; damping error {:.3e} ({:.3e} discrete), speed error {:.3e} ({:.3e} discrete)",
            r.measured.re, r.measured.im, r.exact.re, r.exact.im, r.exact_discrete.re, r.exact_discrete.im,
            r.damping_error, r.damping_error_discrete, r.speed_error, r.speed_error_discrete
        );
        assert!(
            r.speed_error < tol("dustywave_speed"),
            "{label}: {}",
            r.speed_error
        );
        assert!(
            r.speed_error_discrete < tol("dustywave_speed_vs_discrete"),
            "{label}: {}",
            r.speed_error_discrete
        );
        assert!(
            r.damping_error < damping_tol,
            "{label}: {}",
            r.damping_error
        );
    }
}
