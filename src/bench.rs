//! Benchmark of full hydrodynamic evaluations (h solve + density + force)
//! on the paper's gas disk.
//!
//! Prints particle-updates per second, ns of thread time per particle update
//! (wall time x threads), the mean neighbour count and the thread count.

use crate::particles::Vec3;
use crate::setup::disk::Disk;
use crate::simulation::{AccretionAccount, Params, Simulation, Star};
use std::time::Instant;

/// The paper's disk (Sigma ∝ R^-1.5, 0.5-300 AU, c_s = 0.1 R^-3/8, 0.01 Msun)
/// with `n` gas particles.
pub fn paper_disk(n: usize, seed: u64) -> Disk {
    Disk {
        n_gas: n,
        r_in: 0.005,
        r_out: 3.0,
        sigma_index: 1.5,
        disk_mass: 0.01,
        star_mass: 1.0,
        c0: 0.1,
        q: 0.375,
        r0: 1.0,
        pressure_corrected: false,
        seed,
        eta: 1.2,
    }
}

/// One benchmark result.
#[derive(Debug, Clone, Copy)]
pub struct BenchResult {
    /// Particles.
    pub n: usize,
    /// Timed evaluations.
    pub evaluations: usize,
    /// Wall seconds for all evaluations.
    pub wall_s: f64,
    /// Rayon threads.
    pub threads: usize,
    /// Mean neighbours inside 2h.
    pub mean_neighbours: f64,
    /// Wall seconds in density passes.
    pub density_s: f64,
    /// Wall seconds in force passes.
    pub force_s: f64,
}

impl BenchResult {
    /// Particle updates per second (wall clock).
    pub fn updates_per_s(&self) -> f64 {
        (self.n * self.evaluations) as f64 / self.wall_s
    }
    /// Thread-time per particle update in ns.
    pub fn ns_per_update(&self) -> f64 {
        self.wall_s * self.threads as f64 * 1e9 / (self.n * self.evaluations) as f64
    }
}

/// Time `evaluations` full hydro evaluations on a settled disk of `n` gas
/// particles.
pub fn run_disk(n: usize, evaluations: usize) -> BenchResult {
    let disk = paper_disk(n, 7);
    let ic = disk.build();
    let eos = crate::eos::Eos::LocallyIsothermal {
        c0: disk.c0,
        q: disk.q,
        r0: 1.0,
        radius: crate::eos::RadiusKind::Cylindrical,
    };
    let star = Star {
        pos: Vec3::zeros(),
        vel: Vec3::zeros(),
        mass: 1.0,
        accretion_radius: 0.004,
        fixed: false,
        accreted: AccretionAccount::default(),
    };
    let params = Params {
        h_floor_scale_height: true,
        ..Params::default()
    };
    let mut sim = Simulation::new(ic.particles, ic.domain, eos, params, Some(star));
    sim.initialise().expect("disk initialises");
    let t0 = Instant::now();
    let (mut density_s, mut force_s) = (0.0, 0.0);
    for _ in 0..evaluations {
        sim.compute_hydro().expect("hydro evaluation");
        density_s += sim.stats.density_s;
        force_s += sim.stats.force_s;
    }
    let wall_s = t0.elapsed().as_secs_f64();
    BenchResult {
        n,
        evaluations,
        wall_s,
        threads: rayon::current_num_threads(),
        mean_neighbours: sim.stats.mean_neighbours,
        density_s,
        force_s,
    }
}

/// Human-readable line for a result.
pub fn report(r: &BenchResult) -> String {
    format!(
        "disk N={:>7}  evaluations={:>3}  wall={:>7.3} s (density {:.3} s, force {:.3} s, tree+reorder {:.3} s)  threads={}  mean neighbours={:>5.1}  {:>10.0} particle-updates/s  {:>7.0} ns thread-time per particle update",
        r.n,
        r.evaluations,
        r.wall_s,
        r.density_s,
        r.force_s,
        r.wall_s - r.density_s - r.force_s,
        r.threads,
        r.mean_neighbours,
        r.updates_per_s(),
        r.ns_per_update()
    )
}
