//! The same run on 1 and 2 threads ends bitwise identical.
use crate::common::{experiment, on_threads, state_bits};
use dustsph::runner;
use dustsph::simulation::Simulation;

fn run_on(threads: usize, rel: &str, t_end: f64) -> Simulation {
    on_threads(threads, || {
        let e = experiment(rel);
        let mut sim = runner::build(&e).unwrap();
        sim.run_until(t_end, &mut []).unwrap();
        sim
    })
}

#[test]
fn disk_run_is_bitwise_identical_on_one_and_two_threads() {
    let a = run_on(1, "experiments/verification/orbit.yaml", 3.0);
    let b = run_on(2, "experiments/verification/orbit.yaml", 3.0);
    assert!(a.step > 10);
    assert_eq!(a.step, b.step);
    assert!(
        state_bits(&a) == state_bits(&b),
        "1- and 2-thread runs differ"
    );
}

#[test]
fn periodic_shock_tube_is_bitwise_identical_on_one_and_two_threads() {
    let a = run_on(1, "experiments/verification/shocktube.yaml", 0.02);
    let b = run_on(2, "experiments/verification/shocktube.yaml", 0.02);
    assert_eq!(a.step, b.step);
    assert!(
        state_bits(&a) == state_bits(&b),
        "1- and 2-thread runs differ"
    );
}

#[test]
fn dusty_runs_are_bitwise_identical_on_one_and_two_threads() {
    // the dusty wave: drag with back-reaction (serial pair sweep) plus the
    // hydro passes; the dusty shock with back-reaction off would sweep in
    // parallel, so run the wave both ways
    // and the parcel drag (grains in parallel, then each gas particle's
    // share gathered in dust order) both ways
    use dustsph::simulation::drag_step::DragScheme;
    for (back_reaction, scheme) in [
        (true, DragScheme::Monaghan1997),
        (false, DragScheme::Monaghan1997),
        (true, DragScheme::Parcel),
        (false, DragScheme::Parcel),
    ] {
        let run = |threads: usize| {
            on_threads(threads, || {
                let mut e = experiment("experiments/verification/dustywave.yaml");
                let d = e.physics.drag.as_mut().unwrap();
                d.back_reaction = back_reaction;
                d.scheme = scheme;
                let mut sim = runner::build(&e).unwrap();
                sim.run_until(0.1, &mut []).unwrap();
                sim
            })
        };
        let (a, b) = (run(1), run(2));
        assert!(a.step > 5);
        assert_eq!(a.step, b.step);
        assert!(
            state_bits(&a) == state_bits(&b),
            "back-reaction {back_reaction}, {scheme:?}: 1- and 2-thread runs differ"
        );
    }
}

#[test]
fn integrated_back_reaction_is_bitwise_identical_on_one_and_two_threads() {
    // each gas particle's cell solved in parallel, each pair's share
    // gathered by grain and by gas particle in a fixed order
    use dustsph::simulation::drag_step::{DragCoupling, DragScheme};
    let run = |threads: usize| {
        on_threads(threads, || {
            let mut e = experiment("experiments/verification/dustywave.yaml");
            let d = e.physics.drag.as_mut().unwrap();
            d.back_reaction = true;
            d.coupling = Some(DragCoupling::Integrated);
            d.scheme = DragScheme::Exponential;
            let mut sim = runner::build(&e).unwrap();
            sim.run_until(0.1, &mut []).unwrap();
            sim
        })
    };
    let (a, b) = (run(1), run(2));
    assert!(a.step > 5);
    assert_eq!(a.step, b.step);
    assert!(
        state_bits(&a) == state_bits(&b),
        "1- and 2-thread runs differ"
    );
}

/// The paper's dust stage (block steps, the integrated drag, a live star)
/// on a short relaxation of the smoke disk: bitwise the same on one and two
/// threads.
#[test]
fn block_dust_disk_with_integrated_drag_is_bitwise_identical_on_one_and_two_threads() {
    use dustsph::config::study::Study;
    let s = Study::load(
        &crate::common::root().join("experiments/paper/lowres.yaml"),
        Some("smoke"),
    )
    .unwrap();
    let mut relax = s
        .runs
        .iter()
        .find(|r| r.stage == "relax")
        .unwrap()
        .experiment
        .clone();
    relax.integrator.t_end = dustsph::units::years_to_code(100.0);
    let dust = s
        .runs
        .iter()
        .find(|r| r.stage == "dust" && r.experiment.add_dust.is_some())
        .unwrap()
        .experiment
        .clone();
    let run = |threads: usize| {
        on_threads(threads, || {
            let mut gas = runner::build(&relax).unwrap();
            gas.run_until(relax.integrator.t_end, &mut []).unwrap();
            let mut p = gas.particles.clone();
            runner::add_dust(&mut p, dust.add_dust.as_ref().unwrap());
            let mut sim = Simulation::new(
                p,
                gas.domain,
                runner::eos_of(&dust.physics.eos),
                runner::params_of(&dust),
                gas.star,
            );
            sim.time = gas.time;
            sim.initialise().unwrap();
            sim.run_until(sim.time + dustsph::units::years_to_code(100.0), &mut [])
                .unwrap();
            sim
        })
    };
    let (a, b) = (run(1), run(2));
    eprintln!("{} cycles, {} ticks", a.step, a.stats.ticks);
    assert!(a.stats.ticks > 10, "{} ticks", a.stats.ticks);
    assert!(
        a.particles.drag_close.iter().all(|d| d.norm() == 0.0),
        "synchronised: no drag increment due"
    );
    assert!(
        state_bits(&a) == state_bits(&b),
        "1- and 2-thread runs differ"
    );
}
