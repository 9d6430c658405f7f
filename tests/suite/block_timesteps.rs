//! Block timesteps against the global step.
//!
//! Claims: with every particle in one bin a block cycle is the global step,
//! bit for bit; on the orbiting annulus the block integrator conserves
//! angular momentum; on the paper's gas disk it gives the global run's
//! Sigma(r) and angular momentum; it is bitwise independent of the thread
//! count.
use crate::common::{experiment, on_threads, state_bits, tol};
use dustsph::config::{Experiment, TimestepsConfig};
use dustsph::diagnostics;
use dustsph::runner;
use dustsph::simulation::Simulation;

fn block(e: &mut Experiment, limiter_bins: u8) {
    e.integrator.timesteps = TimestepsConfig::Block {
        limiter_bins,
        max_levels: 30,
        dust_limiter_bins: 0,
    };
}

fn run(e: &Experiment, t_end: f64) -> Simulation {
    let mut sim = runner::build(e).unwrap();
    sim.run_until(t_end, &mut []).unwrap();
    sim
}

/// With dt_max below every particle's own criterion, every particle sits
/// in the one bin of a cycle of length dt_max: the block integrator must
/// then perform the global step's operations exactly.
#[test]
fn one_bin_block_cycles_are_the_global_step_bit_for_bit() {
    for (rel, t_end, drag) in [
        ("experiments/verification/soundwave.yaml", 0.2, false),
        ("experiments/verification/dustywave.yaml", 0.1, true),
    ] {
        let mut g = experiment(rel);
        if drag {
            // one sweep per half step and no back-reaction: the global
            // sweep order and the per-dust order are then the same
            let d = g.physics.drag.as_mut().unwrap();
            d.back_reaction = false;
        }
        let dt0 = runner::build(&g).unwrap().dt_next;
        g.integrator.dt_max = Some(0.5 * dt0);
        let mut b = g.clone();
        block(&mut b, 2);
        let (sg, sb) = (run(&g, t_end), run(&b, t_end));
        println!(
            "{rel}: global {} steps, block {} cycles, {} ticks",
            sg.step, sb.step, sb.stats.ticks
        );
        assert!(sg.step > 10, "{rel}: {} steps", sg.step);
        assert_eq!(sg.step, sb.step, "{rel}: step counts");
        assert!(
            state_bits(&sg) == state_bits(&sb),
            "{rel}: block and global differ"
        );
    }
}

fn angular_momentum_z(sim: &Simulation) -> f64 {
    sim.total_angular_momentum()[2]
}

#[test]
fn block_orbit_conserves_angular_momentum() {
    let mut e = experiment("experiments/verification/orbit.yaml");
    block(&mut e, 2);
    let mut sim = runner::build(&e).unwrap();
    let l0 = angular_momentum_z(&sim);
    let p0 = sim.total_momentum().norm();
    let m_v = momentum_scale(&sim);
    sim.run_until(std::f64::consts::TAU, &mut []).unwrap();
    let dl = ((angular_momentum_z(&sim) - l0) / l0).abs();
    let dp = (sim.total_momentum().norm() - p0).abs() / m_v;
    println!(
        "block orbit, 1 orbit: |dLz/Lz| = {dl:.3e}, |dP|/sum m|v| = {dp:.3e}, {} updates, {} ticks",
        sim.stats.updates, sim.stats.ticks
    );
    assert!(dl < tol("block_orbit_angular_momentum"), "dL/L = {dl:e}");
    assert!(dp < tol("block_orbit_linear_momentum"), "dP = {dp:e}");
}

/// Sigma in log annuli (code units) and the gas angular momentum.
fn disk_state(sim: &Simulation, r_lo: f64, r_hi: f64, bins: usize) -> (Vec<f64>, f64) {
    let c = sim.star.map(|s| s.pos).unwrap_or_default();
    let prof = diagnostics::gas_profile(&sim.particles, c, r_lo, r_hi, bins);
    assert_eq!(prof.sigma.len(), bins, "an empty annulus");
    (prof.sigma, angular_momentum_z(sim))
}

/// sum m |v| of the particles (the scale of momentum round-off).
fn momentum_scale(sim: &Simulation) -> f64 {
    let p = &sim.particles;
    (0..p.len()).map(|i| p.mass[i] * p.vel[i].norm()).sum()
}

/// The paper's gas disk at 2500 particles for 318 yr (2 code units), with
/// the limiter of Saitoh & Makino (limiter_bins 2), a live star and
/// accretion:
/// - total linear momentum (gas + star + accreted) is conserved to
///   round-off by the block run, as by the global one: the star receives
///   exactly the opposite of the impulse it gives during each particle's own
///   sub-cycles of its pull;
/// - the block run's total angular momentum equals the global run's;
/// - its Sigma(r) between 20 and 250 AU (8 log annuli of ~190 particles)
///   agrees with the global run's, for at least 3x fewer particle updates.
///
/// Printed beside it: a global run with one particle displaced by 1e-10 of
/// its radius, which shows how far the chaos of the inner disk has spread
/// by then, and each run's own Lz change.
#[test]
fn block_disk_conserves_momentum_and_matches_the_global_disk() {
    let mut g = experiment("experiments/paper/disk_relax_n2500.yaml");
    g.integrator.t_end = 2.0;
    let mut b = g.clone();
    block(&mut b, 2);
    let s0 = runner::build(&g).unwrap();
    let (p0, l0, mv) = (
        s0.total_momentum(),
        angular_momentum_z(&s0),
        momentum_scale(&s0),
    );
    let sg2 = {
        let mut sim = runner::build(&g).unwrap();
        sim.particles.pos[0] *= 1.0 + 1e-10;
        sim.initialise().unwrap();
        sim.run_until(2.0, &mut []).unwrap();
        sim
    };
    let (sg, sb) = (run(&g, 2.0), run(&b, 2.0));
    let (sig_g, lg) = disk_state(&sg, 0.2, 2.5, 8);
    let (sig_b, lb) = disk_state(&sb, 0.2, 2.5, 8);
    let (sig_g2, _) = disk_state(&sg2, 0.2, 2.5, 8);
    let maxdev = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x / y - 1.0).abs())
            .fold(0.0, f64::max)
    };
    let dev = maxdev(&sig_b, &sig_g);
    let dev_ref = maxdev(&sig_g2, &sig_g);
    let dl = ((lb - lg) / lg).abs();
    let dp = |s: &Simulation| (s.total_momentum() - p0).norm() / mv;
    let (dp_g, dp_b) = (dp(&sg), dp(&sb));
    let accreted = |s: &Simulation| s.star.map_or(0, |st| st.accreted.count);
    println!(
        "paper disk 2500, t = 2 (318 yr): Sigma 20-250 AU block/global max |ratio - 1| = {dev:.3e} (global, one particle moved by 1e-10: {dev_ref:.3e}); |dLz/Lz| block vs global = {dl:.3e}; updates global {} block {} ({} ticks, {} rebuilds, {} woken)",
        sg.stats.updates, sb.stats.updates, sb.stats.ticks, sb.stats.rebuilds, sb.stats.woken
    );
    println!(
        "  |P - P0| / sum m|v|: global {dp_g:.3e}, block {dp_b:.3e}; Lz/Lz0 - 1: global {:.3e}, block {:.3e}; accreted: global {}, block {}",
        lg / l0 - 1.0,
        lb / l0 - 1.0,
        accreted(&sg),
        accreted(&sb)
    );
    assert!(accreted(&sb) > 0, "the test must exercise accretion");
    assert!(
        dp_b < tol("block_disk_linear_momentum"),
        "block: |dP| / sum m|v| = {dp_b:e}"
    );
    assert!(
        dp_g < tol("block_disk_linear_momentum"),
        "global: |dP| / sum m|v| = {dp_g:e}"
    );
    assert!(dev < tol("block_disk_sigma"), "Sigma deviation {dev:e}");
    assert!(dl < tol("block_disk_angular_momentum"), "dL/L {dl:e}");
    assert!(
        3 * sb.stats.updates < sg.stats.updates,
        "block steps should save work"
    );
}

/// experiments/verification/block_momentum.yaml, the experiment
/// `dustsph verify` runs (and scripts/mutations.py with each mutant): the
/// same disk under block steps conserves total linear momentum to
/// round-off across its bins.
#[test]
fn the_block_momentum_experiment_conserves_momentum_to_round_off() {
    let e = experiment("experiments/verification/block_momentum.yaml");
    assert!(matches!(
        e.integrator.timesteps,
        TimestepsConfig::Block { .. }
    ));
    let r = dustsph::verification::orbit(&e).unwrap();
    println!("{r:?}");
    assert!(r.accreted > 0);
    assert!(
        r.momentum_drift < tol("block_disk_linear_momentum"),
        "|dP| / sum m|v| = {:e}",
        r.momentum_drift
    );
}

#[test]
fn block_run_is_bitwise_identical_on_one_and_two_threads() {
    let go = |threads: usize| {
        on_threads(threads, || {
            let mut e = experiment("experiments/verification/orbit.yaml");
            block(&mut e, 2);
            run(&e, 1.0)
        })
    };
    let (a, b) = (go(1), go(2));
    assert!(a.stats.ticks > 10);
    assert!(
        state_bits(&a) == state_bits(&b),
        "1- and 2-thread block runs differ"
    );
}

/// The disk damping (relaxation only) acts between the gas and the star's
/// frame: the star receives the reaction of every damping kick, so total
/// momentum is still conserved to round-off while `stats.damping_momentum`
/// records what moved, and the gas's radial and vertical motions calm.
#[test]
fn disk_damping_conserves_momentum_and_accounts_its_transfer() {
    let mut e = experiment("experiments/paper/disk_relax_n2500.yaml");
    e.integrator.t_end = 0.5;
    block(&mut e, 2);
    let undamped = run(&e, 0.5);
    e.physics.disk_damping_orbits = Some(0.1);
    let mut sim = runner::build(&e).unwrap();
    let (p0, mv) = (sim.total_momentum(), momentum_scale(&sim));
    sim.run_until(0.5, &mut []).unwrap();
    let dp = (sim.total_momentum() - p0).norm() / mv;
    let moved = sim.stats.damping_momentum.norm() / mv;
    let sigma_vz = |s: &Simulation| {
        let q = diagnostics::disk_quality(&s.particles, &s.star.unwrap());
        q.iter().map(|b| b.sigma_over_cs.2).fold(0.0, f64::max)
    };
    let (calm, noisy) = (sigma_vz(&sim), sigma_vz(&undamped));
    println!(
        "damped disk, 80 yr: |dP| / sum m|v| = {dp:.3e}; moved to the gas {moved:.3e}; max sigma_vz/c_s 40-250 AU: damped {calm:.3}, undamped {noisy:.3}"
    );
    assert!(moved > 0.0);
    assert!(dp < tol("block_disk_linear_momentum"), "{dp:e}");
    assert!(calm < noisy, "damping did not calm the disk");
}

/// The per-particle update tallies (`dustsph bench`'s updates by radius)
/// account for every update the engine counts, and tallying changes no bit.
#[test]
fn update_tallies_sum_to_the_updates_and_change_nothing() {
    let mut e = experiment("experiments/verification/orbit.yaml");
    block(&mut e, 2);
    let plain = run(&e, 1.0);
    let mut sim = runner::build(&e).unwrap();
    sim.tally = Some(dustsph::simulation::UpdateTally::default());
    let u0 = sim.stats.updates;
    sim.run_until(1.0, &mut []).unwrap();
    let t = sim.tally.as_ref().unwrap();
    let sum = |v: &Vec<u32>| v.iter().map(|&x| x as u64).sum::<u64>();
    let tallied = sum(&t.courant) + sum(&t.force) + sum(&t.none);
    assert_eq!(tallied, sim.stats.updates - u0, "tallied updates");
    assert!(sim.stats.updates - u0 > 100);
    assert!(
        state_bits(&sim) == state_bits(&plain),
        "tallying changed the run"
    );
}
