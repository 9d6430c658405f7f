//! DUSTYBOX: the relative velocity of uniform gas and dust decays as the
//! exact solution, with back-reaction off and on, dust-to-gas 0.01 and 1,
//! t_s/dt from 0.1 to 1000, both pair schemes; the barycentre velocity is
//! constant to round-off; sigma = D is the reading that matches; the
//! implicit drag is stable at dt/t_s = 1e4.
use crate::common::{experiment, tol};
use dustsph::config::{
    DragLawConfig, DragScheme, Experiment, SetupConfig, SigmaReading, Subcycles,
};
use dustsph::physics::drag::law::Convention;
use dustsph::physics::drag::OneWayDenominator;
use dustsph::simulation::drag_step::DragCoupling;
use dustsph::verification::dust::{self, DustyBoxResult};

const DT: f64 = 0.01;

/// The box with the decay time `ts_over_dt * DT`, run to 5 t_s (at least 3 steps).
fn case(
    scheme: DragScheme,
    back_reaction: bool,
    eps: f64,
    ts_over_dt: f64,
    sub: Subcycles,
) -> Experiment {
    let mut e = experiment("experiments/verification/dustybox.yaml");
    let ts = ts_over_dt * DT;
    let k = if back_reaction {
        1.0 / (ts * (1.0 + 1.0 / eps))
    } else {
        eps / ts
    };
    if let SetupConfig::DustyBox { dust_to_gas, .. } = &mut e.setup {
        *dust_to_gas = eps;
    }
    let d = e.physics.drag.as_mut().unwrap();
    d.law = DragLawConfig::ConstantK {
        k,
        convention: Convention::Paper,
    };
    d.back_reaction = back_reaction;
    d.scheme = scheme;
    d.subcycles = sub;
    e.integrator.dt_max = Some(DT);
    e.integrator.t_end = (5.0 * ts).max(3.0 * DT);
    e
}

/// The cubic-spline lattice sums behind the discrete drag rate, written out
/// here independently of the engine: gas density sum S0 (cubic lattice,
/// self included) and dust-gas sum S1 (lattice offset by half a cell), at
/// h/dx = 1.2 / 2^(1/3) (h from the number density of both phases). The
/// pair sums relax at S1 / S0^2 of the exact rate; the integrated coupling
/// without back-reaction relaxes at the law's rate K / rho_d with the SPH
/// dust density, 1 / S0 of it.
fn lattice_rate_factor(back_reaction: bool) -> f64 {
    let w = |q: f64| {
        let s = 1.0 / std::f64::consts::PI;
        if q < 1.0 {
            s * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        } else if q < 2.0 {
            s * 0.25 * (2.0 - q).powi(3)
        } else {
            0.0
        }
    };
    let hx = 1.2 / 2f64.cbrt();
    let (mut s0, mut s1) = (0.0, 0.0);
    for i in -4..=4 {
        for j in -4..=4 {
            for k in -4..=4 {
                let (x, y, z) = (i as f64, j as f64, k as f64);
                s0 += w((x * x + y * y + z * z).sqrt() / hx) / hx.powi(3);
                let (a, b, c) = (x + 0.5, y + 0.5, z + 0.5);
                s1 += w((a * a + b * b + c * c).sqrt() / hx) / hx.powi(3);
            }
        }
    }
    if back_reaction {
        // rate = K/(rho_d S0 rho_g S0) * rho_g S1 / (K/rho_d)
        s1 / (s0 * s0)
    } else {
        1.0 / s0
    }
}

fn check(label: &str, r: &DustyBoxResult, back_reaction: bool) {
    eprintln!(
        "dustybox {label}: dt/t_s {:.1e}, {} steps x {} sub-steps: vs exact {:.3e}, vs discrete rate {:.3e}, dP {:.1e}",
        r.dt_over_ts, r.steps, r.substeps, r.max_velocity_error, r.max_velocity_error_discrete, r.momentum_drift
    );
    assert!(
        r.max_velocity_error_discrete < tol("dustybox_velocity_vs_discrete"),
        "{label}: {}",
        r.max_velocity_error_discrete
    );
    assert!(
        r.max_velocity_error < tol("dustybox_velocity_vs_exact"),
        "{label}: {}",
        r.max_velocity_error
    );
    if back_reaction {
        assert!(
            r.momentum_drift < tol("drag_momentum_roundoff"),
            "{label}: barycentre drift {}",
            r.momentum_drift
        );
    }
}

#[test]
fn dustybox_matches_the_exact_decay_over_the_matrix() {
    for scheme in [DragScheme::Monaghan1997, DragScheme::Exponential] {
        // sub-steps of t_s/250: one implicit step of the whole system (the
        // integrated coupling) errs (ds / 2 t_s) (t / t_s) e^(-t/t_s), at
        // most 0.18 ds / t_s = 7.4e-4 here
        let sub = Subcycles::Auto {
            max_dt_over_ts: 0.004,
        };
        for back_reaction in [false, true] {
            let lattice = lattice_rate_factor(back_reaction);
            for eps in [0.01, 1.0] {
                for ts_over_dt in [0.1, 1.0, 10.0, 100.0] {
                    let r = dust::dusty_box(&case(scheme, back_reaction, eps, ts_over_dt, sub))
                        .unwrap();
                    assert!(
                        (r.rate_factor / lattice - 1.0).abs() < tol("dustybox_rate_factor_lattice"),
                        "rate factor {} vs lattice sum {lattice}",
                        r.rate_factor
                    );
                    check(
                        &format!("{scheme:?} back-reaction {back_reaction} eps {eps} t_s/dt {ts_over_dt}"),
                        &r,
                        back_reaction,
                    );
                }
            }
        }
    }
}

#[test]
fn dustybox_at_ts_over_dt_1000() {
    // 5000 steps: one case per scheme (both with back-reaction, eps = 1)
    for scheme in [DragScheme::Monaghan1997, DragScheme::Exponential] {
        let r = dust::dusty_box(&case(
            scheme,
            true,
            1.0,
            1000.0,
            Subcycles::Fixed { count: 1 },
        ))
        .unwrap();
        check(&format!("{scheme:?} t_s/dt 1000"), &r, true);
    }
}

#[test]
fn sigma_equal_to_the_dimension_is_the_reading_that_decays_at_the_exact_rate() {
    let mut e = case(
        DragScheme::Monaghan1997,
        false,
        1.0,
        100.0,
        Subcycles::Fixed { count: 1 },
    );
    // sigma is eq. 16's: it sets the pair sums of the paper's operator
    // (the integrated coupling relaxes at the law's own rate)
    e.physics.drag.as_mut().unwrap().coupling = Some(DragCoupling::OperatorSplit);
    let right = dust::dusty_box(&e).unwrap();
    e.physics.drag.as_mut().unwrap().sigma = SigmaReading::InverseDimension;
    let wrong = dust::dusty_box(&e).unwrap();
    eprintln!(
        "sigma = 3: rate factor {:.5}, error {:.3e}; sigma = 1/3: rate factor {:.5}, error {:.3e}",
        right.rate_factor, right.max_velocity_error, wrong.rate_factor, wrong.max_velocity_error
    );
    assert!((right.rate_factor / wrong.rate_factor / 9.0 - 1.0).abs() < 1e-12);
    assert!(right.max_velocity_error < tol("dustybox_velocity_vs_exact"));
    assert!(wrong.max_velocity_error > 0.1);
}

#[test]
fn consistent_one_way_denominator_beats_the_printed_one() {
    // no back-reaction, eps = 1, one implicit step per half step at dt = t_s
    let mut e = case(
        DragScheme::Monaghan1997,
        false,
        1.0,
        1.0,
        Subcycles::Fixed { count: 1 },
    );
    e.physics.drag.as_mut().unwrap().one_way_denominator = OneWayDenominator::Paper;
    let paper = dust::dusty_box(&e).unwrap();
    e.physics.drag.as_mut().unwrap().one_way_denominator = OneWayDenominator::Consistent;
    let consistent = dust::dusty_box(&e).unwrap();
    eprintln!(
        "one-way denominator at dt = t_s: (m_a + m_j) as printed {:.3e}, m_gas {:.3e}",
        paper.max_velocity_error, consistent.max_velocity_error
    );
    assert!(consistent.max_velocity_error < 0.5 * paper.max_velocity_error);
}

#[test]
fn implicit_drag_is_stable_at_dt_over_ts_1e4_and_locks_dust_to_gas() {
    for scheme in [DragScheme::Monaghan1997, DragScheme::Exponential] {
        let e = case(scheme, true, 1.0, 1e-4, Subcycles::Fixed { count: 1 });
        let mut sim = dustsph::runner::build(&e).unwrap();
        let dt = sim.dt_next;
        assert!(dt / 1e-6 > 0.99e4, "dt/t_s = {}", dt / 1e-6);
        // the exact answer: everything at the barycentre velocity 0.5e-3
        let residual = |sim: &dustsph::simulation::Simulation| {
            let p = &sim.particles;
            (0..p.len())
                .map(|i| (p.vel[i] - nalgebra::Vector3::new(0.5e-3, 0.0, 0.0)).norm() / 1e-3)
                .fold(0.0f64, f64::max)
        };
        let mut r = vec![residual(&sim)];
        for _ in 0..10 {
            sim.advance(dt).unwrap();
            r.push(residual(&sim));
        }
        eprintln!(
            "{scheme:?} dt/t_s 1e4: max |v - v_bary|/|dv0| per step {:?}",
            r.iter().map(|x| format!("{x:.1e}")).collect::<Vec<_>>()
        );
        // one sweep per half step is a Gauss-Seidel pass over the pairs: after
        // the first step (where one sweep can push a particle ~1% past the
        // barycentre: exponential 0.500 -> 0.505) the residual falls every
        // step and is gone within 10 steps
        assert!(r[1] < 1.05 * r[0], "{scheme:?}: first step {r:?}");
        for w in r[1..].windows(2) {
            assert!(w[1] <= w[0], "{scheme:?}: residual grew {r:?}");
        }
        assert!(r[10] < tol("drag_stiff_locked"), "{scheme:?}: {r:?}");
    }
}

/// A 10 m grain in gas dense enough for the Stokes regime (mean free path
/// 28 cm < 4 s / 9) slows from Re ~ 20 through Re = 1 as the paper's drag
/// coefficients say (eqs. 5-7): its slip follows the closed-form solution
/// on both branches (src/analytic/stokes_decay.rs).
#[test]
fn a_stokes_grain_slows_down_as_the_paper_s_drag_coefficients_say() {
    let e = experiment("experiments/verification/stokes_box.yaml");
    let r = dust::stokes_box(&e).unwrap();
    println!("{r:?}");
    // both branches are crossed within the run
    assert!(
        r.reynolds0 > 10.0 && r.reynolds0 < 800.0,
        "Re0 {}",
        r.reynolds0
    );
    assert!(r.re1_at > 0.2 && r.re1_at < 0.8, "Re = 1 at {}", r.re1_at);
    assert!(
        r.max_slip_error < tol("stokes_box_slip"),
        "max |dv - dv_exact|/|dv0| {}",
        r.max_slip_error
    );
}

/// The paper's operator-split drag with its sub-cycles (sect. 3.4) on
/// grains with t_s = dt: 100 um grains take 5 implicit sub-steps per half
/// step, and the velocities err by no more than those sub-steps' analytic
/// error, 0.5 max_k |(1 + dt / (10 t_s))^(-10 k) - exp(-k dt / t_s)| of dv0.
#[test]
fn operator_split_drag_at_ts_equal_dt_errs_no_more_than_the_paper_s_five_implicit_substeps() {
    let e = experiment("experiments/verification/subcycled_box.yaml");
    let r = dust::dusty_box(&e).unwrap();
    println!("{r:?}");
    assert!(
        (r.dt_over_ts - 1.0).abs() < 1e-12,
        "dt/t_s {}",
        r.dt_over_ts
    );
    assert_eq!(r.substeps, 5, "the paper's count for 100 um");
    let x = r.dt_over_ts;
    let bound = (1..=r.steps)
        .map(|k| {
            let k = k as f64;
            0.5 * ((1.0 + x / 10.0).powf(-10.0 * k) - (-k * x).exp()).abs()
        })
        .fold(0.0f64, f64::max);
    // the tolerance is this bound, written out in reference/tolerances.yaml
    assert!(
        (bound / tol("subcycled_box_velocity") - 1.0).abs() < 1e-3,
        "{bound}"
    );
    assert!(
        r.max_velocity_error <= bound,
        "max |v - v_exact|/|dv0| {} above the implicit-Euler bound {bound}",
        r.max_velocity_error
    );
    assert!(r.momentum_drift < tol("drag_momentum_roundoff"));
}
