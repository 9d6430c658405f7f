//! `dustsph bench`: the cost of the paper's disk, measured.
//!
//! On `experiments/paper/bench_disk.yaml` (the paper's disk with one 1 mm
//! dust particle per gas particle, physical drag, h from the number
//! density as the paper reads, block timesteps) at a given total particle
//! count:
//! 1. **evaluations**: full density + force + drag-pair passes over every
//!    particle, timed; gives particle-updates per second and ns of thread
//!    time (wall x threads) per particle update, and the neighbour counts;
//! 2. **stepping**: block-timestep cycles over a stretch of simulated time
//!    from t = 0, timed; gives the updates actually made per unit time, the
//!    steps per orbit at 100 AU, and the wall time per simulated time, from
//!    which each paper run is projected (the same stretch gas-only for the
//!    relaxation phase).
//!
//! The projection scales the measured wall time per simulated time to the
//! paper's 8000 yr + 8000 yr. It is taken at t = 0, when the unresolved
//! inner disk (the finest bins, most of the cost) is still full; it drains
//! within ~10^3 yr in every run so far, so the projection errs long.

use crate::config::{Experiment, SetupConfig};
use crate::drag_step::paper_subcycles;
use crate::runner;
use crate::simulation::{cycle_length, Simulation};
use std::path::Path;
use std::time::Instant;

/// Gas + dust, 8000 yr each, code units (2 pi code time = 1000 yr).
pub const PHASE_CODE_TIME: f64 = 8.0 * std::f64::consts::TAU;

/// The grain sizes (cm) of the paper's matrix: low resolution 10 m .. 1 um,
/// high resolution 10 cm .. 100 um.
pub const LOW_RES_GRAINS_CM: [f64; 8] = [1e3, 1e2, 1e1, 1.0, 1e-1, 1e-2, 1e-3, 1e-4];
/// See [`LOW_RES_GRAINS_CM`].
pub const HIGH_RES_GRAINS_CM: [f64; 4] = [1e1, 1.0, 1e-1, 1e-2];

/// Timed full evaluations.
#[derive(Debug, Clone, Copy)]
pub struct Evaluations {
    /// Particles (gas + dust).
    pub n: usize,
    /// Evaluations timed.
    pub count: usize,
    /// Wall seconds for all of them.
    pub wall_s: f64,
    /// Rayon threads.
    pub threads: usize,
    /// Mean neighbours inside 2h (the density count).
    pub mean_neighbours: f64,
    /// Mean symmetric list length (inside 2 max(h_i, h_j)).
    pub mean_list: f64,
    /// Wall seconds in density, force and tree work.
    pub density_s: f64,
    /// See `density_s`.
    pub force_s: f64,
    /// See `density_s`.
    pub tree_s: f64,
}

impl Evaluations {
    /// Particle updates per second (wall clock).
    pub fn updates_per_s(&self) -> f64 {
        (self.n * self.count) as f64 / self.wall_s
    }
    /// Thread time per particle update, ns.
    pub fn ns_per_update(&self) -> f64 {
        self.wall_s * self.threads as f64 * 1e9 / (self.n * self.count) as f64
    }
}

/// A timed stretch of block-timestep cycles.
#[derive(Debug, Clone, Copy)]
pub struct Stepping {
    /// Simulated time covered, code units.
    pub sim_time: f64,
    /// Wall seconds.
    pub wall_s: f64,
    /// Particle updates made.
    pub updates: u64,
    /// Ticks (force evaluations of a subset).
    pub ticks: u64,
    /// Wall seconds in drag sweeps.
    pub drag_s: f64,
    /// Steps per orbit of the particles between 90 and 110 AU (median, from
    /// their timestep criteria at t = 0 on the block grid).
    pub steps_per_orbit_100au: f64,
    /// Steps per orbit at 100 AU that one global timestep would need.
    pub global_steps_per_orbit: f64,
}

impl Stepping {
    /// Wall seconds per unit of simulated (code) time.
    pub fn wall_per_time(&self) -> f64 {
        self.wall_s / self.sim_time
    }
}

/// The bench experiment with `n_gas` gas particles, dust or not.
pub fn experiment(template: &Path, n_gas: usize, dust: bool) -> Result<Experiment, String> {
    let mut e = Experiment::load(template).map_err(|e| e.to_string())?;
    if let SetupConfig::Disk { n_gas: n, .. } = &mut e.setup {
        *n = n_gas;
    } else {
        return Err(format!("{}: setup must be a disk", template.display()));
    }
    if !dust {
        e.add_dust = None;
        e.physics.drag = None;
    }
    Ok(e)
}

/// Time `count` full evaluations.
pub fn evaluations(exp: &Experiment, count: usize) -> Result<Evaluations, String> {
    let mut sim = runner::build(exp).map_err(|e| e.to_string())?;
    let (mut density_s, mut force_s) = (0.0, 0.0);
    let tree0 = sim.stats.tree_s;
    let t0 = Instant::now();
    for _ in 0..count {
        sim.compute_hydro().map_err(|e| e.to_string())?;
        density_s += sim.stats.density_s;
        force_s += sim.stats.force_s;
    }
    Ok(Evaluations {
        n: sim.particles.len(),
        count,
        wall_s: t0.elapsed().as_secs_f64(),
        threads: rayon::current_num_threads(),
        mean_neighbours: sim.stats.mean_neighbours,
        mean_list: sim.stats.mean_list,
        density_s,
        force_s,
        tree_s: sim.stats.tree_s - tree0,
    })
}

/// Time block cycles over `sim_time` from t = 0.
pub fn stepping(exp: &Experiment, sim_time: f64) -> Result<Stepping, String> {
    let mut sim: Simulation = runner::build(exp).map_err(|e| e.to_string())?;
    let global_dt = sim
        .particles
        .dt_wanted
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let (u0, k0, d0) = (sim.stats.updates, sim.stats.ticks, sim.stats.drag_s);
    // steps per orbit at 90-110 AU: each particle's timestep criterion at
    // t = 0 on the power-of-two grid of an unclipped cycle (the limiter
    // acts near the inner edge, not here)
    let t_cycle = match sim.params.block {
        Some(bp) => cycle_length(&sim.particles.dt_wanted, sim.params.dt_max, bp),
        None => global_dt,
    };
    let mut per_orbit: Vec<f64> = {
        let p = &sim.particles;
        let c = sim.star.map(|s| s.pos).unwrap_or_default();
        (0..p.len())
            .filter(|&i| {
                let r = ((p.pos[i][0] - c[0]).powi(2) + (p.pos[i][1] - c[1]).powi(2)).sqrt();
                (0.9..1.1).contains(&r) && p.dt_wanted[i].is_finite()
            })
            .map(|i| {
                let k = (t_cycle / p.dt_wanted[i]).log2().ceil().max(0.0);
                std::f64::consts::TAU / (t_cycle / 2f64.powf(k))
            })
            .collect()
    };
    let t0 = Instant::now();
    while sim.time < sim_time * (1.0 - 1e-14) {
        let dt = sim.dt_next.min(sim_time - sim.time);
        sim.advance_block(dt).map_err(|e| e.to_string())?;
    }
    let wall_s = t0.elapsed().as_secs_f64();
    per_orbit.sort_by(f64::total_cmp);
    Ok(Stepping {
        sim_time: sim.time,
        wall_s,
        updates: sim.stats.updates - u0,
        ticks: sim.stats.ticks - k0,
        drag_s: sim.stats.drag_s - d0,
        steps_per_orbit_100au: per_orbit
            .get(per_orbit.len() / 2)
            .copied()
            .unwrap_or(f64::NAN),
        global_steps_per_orbit: std::f64::consts::TAU / global_dt,
    })
}

/// Projected wall seconds of one paper run: the relaxation at the gas-only
/// rate, then 8000 yr with dust at the dusty rate, its drag time scaled by
/// the paper's sub-cycle count for the grain (the bench grain, 1 mm, has 1).
pub fn project_run(gas: &Stepping, dusty: &Stepping, grain_cm: f64) -> (f64, f64) {
    let drag_per_time = dusty.drag_s / dusty.sim_time;
    let dust_phase = (dusty.wall_per_time()
        + drag_per_time * (paper_subcycles(grain_cm) as f64 - 1.0))
        * PHASE_CODE_TIME;
    (gas.wall_per_time() * PHASE_CODE_TIME, dust_phase)
}

/// The report of one particle count.
pub fn report(n_gas: usize, ev: &Evaluations, gas: &Stepping, dusty: &Stepping) -> String {
    let mut s = format!(
        "== paper disk, {} gas + {} dust = {} particles, {} threads\n",
        n_gas, n_gas, ev.n, ev.threads
    );
    s += &format!(
        "evaluations (density + h + force + drag pairs, all particles) x{}: {:.3} s wall (density {:.3}, force+pairs {:.3}, tree {:.3}); mean neighbours {:.1} (inside 2h), {:.1} (inside 2 max(h_i, h_j)); {:.0} particle-updates/s; {:.0} ns thread time per particle update\n",
        ev.count, ev.wall_s, ev.density_s, ev.force_s, ev.tree_s, ev.mean_neighbours, ev.mean_list,
        ev.updates_per_s(), ev.ns_per_update()
    );
    for (what, st) in [("gas only", gas), ("gas + dust", dusty)] {
        s += &format!(
            "stepping, {what}: {:.4} code units ({:.1} yr) in {:.2} s wall, {} updates in {} ticks ({:.0} updates/s, {:.0} ns thread time per update, drag sweeps {:.2} s); steps per orbit at 100 AU: {:.1} (one global step: {:.0})\n",
            st.sim_time,
            st.sim_time * 1000.0 / std::f64::consts::TAU,
            st.wall_s,
            st.updates,
            st.ticks,
            st.updates as f64 / st.wall_s,
            st.wall_s * ev.threads as f64 * 1e9 / st.updates.max(1) as f64,
            st.drag_s,
            st.steps_per_orbit_100au,
            st.global_steps_per_orbit
        );
    }
    s
}

/// Projections of the paper's runs and matrix from the two resolutions'
/// measurements (`low`, `high`: gas-only and dusty stepping), in hours.
pub fn report_matrix(
    low: Option<(&Stepping, &Stepping)>,
    high: Option<(&Stepping, &Stepping)>,
) -> String {
    let mut s = String::from("projected wall time (8000 yr gas + 8000 yr with dust per run; rates measured at t = 0, see the module doc):\n");
    let mut total = 0.0;
    for (label, m, grains) in [
        ("low resolution", low, &LOW_RES_GRAINS_CM[..]),
        ("high resolution", high, &HIGH_RES_GRAINS_CM[..]),
    ] {
        let Some((g, d)) = m else { continue };
        let mut relax = 0.0;
        for &a in grains {
            let (r, dust) = project_run(g, d, a);
            relax = r;
            s += &format!(
                "  {label}, {:>8} cm: relaxation {:.2} h + dust phase {:.2} h = one run {:.2} h\n",
                a,
                r / 3600.0,
                dust / 3600.0,
                (r + dust) / 3600.0
            );
            total += dust;
        }
        total += relax;
        s += &format!(
            "  {label}: the relaxation is shared, computed once ({:.2} h)\n",
            relax / 3600.0
        );
    }
    s += &format!(
        "  matrix (one relaxation per resolution + every dust phase): {:.2} h\n",
        total / 3600.0
    );
    s
}
