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

/// Grains with t_s << dt store, at every snapshot, the gas velocity at
/// their position plus their terminal slip `t_s (g - DV/dt)`, whatever
/// their step, in a disk with block steps and the star's sub-cycles
/// (experiments/verification/stored_slip.yaml: a damped 2000-gas disk,
/// Omega t_s 2e-3, 1e-4, 1e-5 at Omega dt ~ 0.08 in 50-300 AU; the
/// reference from the gas velocity at each grain in two states 0.5 yr
/// apart, src/verification/stored_slip.rs), and the same disk undamped,
/// whose particles carry random motions as the paper's do. Before issue 31
/// (RESULTS_VERSION 5) the damped disk read 8.3, 110 and 1066: the grains
/// ended each step behind the gas they sat in by the difference between
/// their neighbours' mean acceleration and the change of the gas velocity
/// at their position; with that corrected (6), the undamped disk still
/// read 0.81, 0.49, 0.15 (45-210 AU), the cycle's last closing made before
/// the pair kicks that complete the gas's velocity.
#[test]
fn small_grains_store_the_gas_velocity_plus_their_terminal_slip() {
    use dustsph::config::study::Study;
    use dustsph::verification::stored_slip;
    let s = Study::load(
        &crate::common::root().join("experiments/verification/stored_slip.yaml"),
        None,
    )
    .unwrap();
    let stage = |name: &str| {
        s.runs
            .iter()
            .find(|r| r.stage == name)
            .unwrap()
            .experiment
            .clone()
    };
    let sizes: Vec<f64> = [2e-4, 1e-5, 1e-6]
        .iter()
        .map(|&cm| dustsph::units::cm_to_code(cm))
        .collect();
    // the file's damped disk, and the same disk undamped, whose particles
    // carry random motions (sigma_z 0.4-0.8 c_s) as the paper's do
    let (mut relax, mut dust) = (stage("relax"), stage("dust"));
    let mut r = stored_slip::stored_slip(&relax, &dust, &sizes, 30.0, 0.5, (50.0, 300.0)).unwrap();
    relax.physics.disk_damping_orbits = None;
    dust.physics.disk_damping_orbits = None;
    r.extend(stored_slip::stored_slip(&relax, &dust, &sizes, 30.0, 0.5, (50.0, 300.0)).unwrap());
    for (k, x) in r.iter().enumerate() {
        eprintln!(
            "{} disk, {}: {} grains, Omega t_s {:.1e}, Omega dt {:.3}: stored slip / terminal {:.3}, / Garaud {:.3} (interval {:.2e})",
            if k < 3 { "damped" } else { "undamped" },
            dustsph::units::grain_label(x.size), x.grains, x.omega_ts, x.omega_dt, x.median_ratio, x.median_ratio_garaud, x.interval
        );
    }
    for x in r[..2].iter().chain(&r[3..5]) {
        assert!(x.grains > 500, "{}", x.grains);
        assert!(
            x.omega_dt > 10.0 * x.omega_ts,
            "t_s not below the step: {x:?}"
        );
        assert!(
            (x.median_ratio - 1.0).abs() < tol("stored_slip_vs_terminal"),
            "Omega t_s {:.1e}: stored slip / terminal {}",
            x.omega_ts,
            x.median_ratio
        );
    }
}

/// Back-reaction has only the operator-split coupling, which moves grains
/// with t_s below their step at several times their terminal velocity in a
/// field (the small-grain column settled 14x too fast, silently, before
/// issue 31): such a run is refused at its first step, and the message
/// names the grain, t_s/dt and what to use instead. The same grains
/// without back-reaction run.
#[test]
fn back_reaction_with_grains_below_their_step_is_refused() {
    let mut e = experiment("experiments/verification/settling_small.yaml");
    e.physics.drag.as_mut().unwrap().back_reaction = true;
    e.integrator.t_end = 0.1;
    let mut sim = dustsph::runner::build(&e).unwrap();
    let err = sim.run_until(e.integrator.t_end, &mut []).unwrap_err();
    let msg = err.to_string();
    eprintln!("{msg}");
    assert!(
        matches!(err, dustsph::simulation::RunError::StiffBackReaction { ts_over_dt, .. } if ts_over_dt < 0.05),
        "{msg}"
    );
    for needle in [
        "9.537434 um",
        "t_s/dt = 1.5",
        "back_reaction: false",
        "dt_max",
    ] {
        assert!(msg.contains(needle), "`{needle}` not in: {msg}");
    }
    let mut e = experiment("experiments/verification/settling_small.yaml");
    e.integrator.t_end = 0.1;
    let mut sim = dustsph::runner::build(&e).unwrap();
    sim.run_until(e.integrator.t_end, &mut []).unwrap();
}
