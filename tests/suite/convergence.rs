//! Convergence with resolution (`dustsph verify <experiment> --resolutions
//! ...`): the error against each test's exact answer at three resolutions,
//! and the order it falls at.
use crate::common::{experiment, tol};
use dustsph::config::DragLawConfig;
use dustsph::simulation::drag_step::DragScheme;
use dustsph::verification::convergence::{self, Convergence};

fn converge(
    rel: &str,
    resolutions: &[usize],
    edit: impl Fn(&mut dustsph::config::Experiment),
) -> Convergence {
    let mut e = experiment(rel);
    edit(&mut e);
    let c = convergence::run(&e, resolutions).unwrap();
    eprint!("{}", c.table());
    c
}

fn falls(c: &Convergence, q: usize) -> bool {
    c.points.windows(2).all(|w| w[1].errors[q] < w[0].errors[q])
}

/// The strong-drag limit (K = 1000, dust-to-gas 1): gas and dust move as
/// one gas of density rho_g + rho_d and sound speed c_s / sqrt 2. With the
/// parcel drag the L1 error of the total density falls at each doubling,
/// at the finest resolution it is under a third of a state that does not
/// move, and it falls at the first order of a captured discontinuity.
#[test]
fn the_strong_drag_dusty_shock_converges_to_the_mixtures_riemann_solution() {
    let c = converge(
        "experiments/verification/dustyshock.yaml",
        &[16, 32, 64],
        |_| {},
    );
    assert!(falls(&c, 0), "L1 of the density does not fall");
    let finest = c.points.last().unwrap();
    let bound = tol("dustyshock_fraction_of_static") * finest.static_errors[0];
    assert!(
        finest.errors[0] < bound,
        "{} against {bound}",
        finest.errors[0]
    );
    let order = c.order(0);
    assert!(order > tol("convergence_order_shock_min"), "order {order}");
}

/// The same tube with the paper's pair drag (Monaghan 1997): each pair's
/// velocity difference along r_ij, h |grad v| in a smooth flow, is driven
/// to zero at 2000 per unit time, a drag viscosity ~ h^2 / t_s that
/// spreads the rarefaction at several times the sound speed. Its error is
/// not even under a third of the static state's.
#[test]
fn the_pair_drag_at_strong_coupling_is_a_viscosity_that_misses_the_shock() {
    let c = converge("experiments/verification/dustyshock.yaml", &[32], |e| {
        e.physics.drag.as_mut().unwrap().scheme = DragScheme::Monaghan1997;
    });
    let p = &c.points[0];
    let bound = tol("dustyshock_fraction_of_static") * p.static_errors[0];
    assert!(p.errors[0] > bound, "{} against {bound}", p.errors[0]);
}

/// The isothermal shock tube without dust: L1 of the density and the
/// velocity fall at each doubling, at least at the order the tolerance
/// gives for a captured shock.
#[test]
fn the_shock_tube_converges_at_the_order_of_a_captured_shock() {
    let c = converge(
        "experiments/verification/shocktube.yaml",
        &[16, 32, 64],
        |_| {},
    );
    for q in 0..2 {
        assert!(falls(&c, q), "{} does not fall", c.quantities[q]);
        assert!(
            c.order(q) > tol("convergence_order_shock_min"),
            "{}: {}",
            c.quantities[q],
            c.order(q)
        );
    }
}

/// The sound wave's speed converges at second order, to a speed 2.1% above
/// c_s: the M4 kernel's lattice sum at eta = 1.2, which no resolution
/// removes (against c_s itself the fitted order is 0.4).
#[test]
fn the_sound_speed_converges_at_second_order_to_the_kernels_lattice_offset() {
    let c = converge(
        "experiments/verification/soundwave.yaml",
        &[16, 32, 64],
        |_| {},
    );
    let p = c.observed_order(0);
    assert!(
        (p - 2.0).abs() < tol("convergence_order_smooth"),
        "observed order {p}"
    );
    let limit = c.limit(0);
    assert!(
        limit > 0.0 && limit < tol("sound_wave_speed"),
        "limit {limit}"
    );
}

/// DUSTYWAVE at K = 1 with the parcel drag: the damping rate's error falls
/// at second order (a smooth flow). The phase speed converges to the gas's
/// lattice offset, as the sound wave's.
#[test]
fn dustywave_damping_converges_at_second_order_with_the_parcel_drag() {
    let c = converge(
        "experiments/verification/dustywave_parcel.yaml",
        &[16, 32, 64],
        |e| {
            let d = e.physics.drag.as_ref().unwrap();
            assert_eq!(d.scheme, DragScheme::Parcel);
            assert!(matches!(d.law, DragLawConfig::ConstantK { k, .. } if k == 1.0));
        },
    );
    assert!(falls(&c, 0), "damping error does not fall");
    let p = c.order(0);
    assert!(
        (p - 2.0).abs() < tol("convergence_order_smooth"),
        "order {p}"
    );
}

/// DUSTYBOX in time: one backward-Euler drag step per half step
/// (Monaghan 1997) errs at first order in dt against the exact decay at
/// the discrete SPH rate; the parcel drag, exact in time, errs the same at
/// 5 and at 40 steps per decay time.
#[test]
fn dustybox_errs_at_first_order_in_dt_and_the_parcel_drag_not_at_all() {
    let e = experiment("experiments/verification/dustybox.yaml");
    let c = convergence::run_in_dt(&e, &[5, 10, 20, 40]).unwrap();
    eprint!("{}", c.table());
    assert!(falls(&c, 0));
    let p = c.order(0);
    assert!(
        (p - 1.0).abs() < tol("convergence_order_dustybox_dt"),
        "order {p}"
    );
    let mut e = e;
    e.physics.drag.as_mut().unwrap().scheme = DragScheme::Parcel;
    let c = convergence::run_in_dt(&e, &[5, 40]).unwrap();
    eprint!("{}", c.table());
    let (a, b) = (c.points[0].errors[1], c.points[1].errors[1]);
    let spread = tol("dustybox_parcel_dt_spread");
    assert!((a - b).abs() < spread * b, "{a} at 5 steps, {b} at 40");
    assert!(b < tol("dustybox_velocity_vs_discrete"), "{b}");
}
