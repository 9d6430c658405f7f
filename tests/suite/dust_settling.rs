//! 1 mm grains settle in a relaxed disk column at 50 AU (Omega t_s = 0.21 at
//! the midplane) as the same grains under the vertical equation of motion,
//! and close to the terminal-velocity solution v_z = -Omega^2 t_s z.
use crate::common::{experiment, tol};
use dustsph::config::{DragScheme, SetupConfig};
use dustsph::simulation::drag_step::DragCoupling;
use dustsph::verification::dust;

#[test]
fn dust_layer_settles_as_the_analytic_solution() {
    let e = experiment("experiments/verification/settling.yaml");
    let r = dust::settling(&e, 3.0, 1.5, e.integrator.t_end / 8.0, false).unwrap();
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

/// The small-grain column (experiments/verification/settling_small.yaml,
/// Omega dt = 0.13) with grains of midplane Stokes number `st`, the drag
/// as configured or with `coupling`, and `scheme`.
fn small_grain_column(
    st: f64,
    coupling: Option<DragCoupling>,
    scheme: Option<DragScheme>,
) -> dust::SettlingResult {
    let mut e = experiment("experiments/verification/settling_small.yaml");
    if let SetupConfig::SettlingColumn { grains, .. } = &mut e.setup {
        // the file's grains have Omega t_s = 2e-3 at the midplane
        grains.size *= st / 2e-3;
    }
    let d = e.physics.drag.as_mut().unwrap();
    if coupling.is_some() {
        d.coupling = coupling;
    }
    if let Some(s) = scheme {
        d.scheme = s;
    }
    dust::settling(&e, 3.0, 1.5, e.integrator.t_end / 8.0, true).unwrap()
}

/// Grains with t_s << dt (Omega t_s = 2e-3, 1e-4, 1e-5 against Omega dt =
/// 0.13) settle relative to the gas at the terminal velocity, at every
/// output and with both pair schemes; with the paper's operator-split drag
/// the step, not t_s, sets their settling (issue 19: 3.2x at 2e-3).
#[test]
fn small_grains_settle_at_the_terminal_velocity_when_t_s_is_below_the_step() {
    let check = |st: f64, scheme: DragScheme| {
        let r = small_grain_column(st, None, Some(scheme));
        for k in 1..r.time.len() {
            eprintln!(
                "{scheme:?} St {st:.0e}, Omega dt {:.3}: t {:.3} settled relative to tracers {:.4e}, terminal {:.4e}",
                r.omega_dt, r.time[k], r.settled_relative[k], r.settled_terminal[k]
            );
        }
        assert!(r.omega_dt > 0.1, "{}", r.omega_dt);
        assert!(
            r.max_settling_error < tol("settling_small_grains_vs_terminal"),
            "{scheme:?} St {st}: {}",
            r.max_settling_error
        );
    };
    for st in [2e-3, 1e-4, 1e-5] {
        check(st, DragScheme::Monaghan1997);
    }
    check(1e-5, DragScheme::Exponential);
    // the paper's split: the grain drifts with the slip of the step
    let r = small_grain_column(2e-3, Some(DragCoupling::OperatorSplit), None);
    eprintln!(
        "operator split St 2e-3: settling error {:.3}",
        r.max_settling_error
    );
    assert!(r.max_settling_error > 1.0, "{}", r.max_settling_error);
}
