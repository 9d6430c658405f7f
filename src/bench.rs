//! `dustsph bench`: the cost of the paper's disk, measured.
//!
//! **Where the runs spend their time** (first, and the default): the
//! low-resolution study's own relaxation and 1 mm dust stage
//! (`experiments/paper/lowres.yaml`, profile `paper`), started from its
//! relaxed gas disk in the run cache (the relaxation's final snapshot, at
//! 8000 yr) and stepped with block timesteps over a short span, on 1 and on
//! all threads ([`relaxed_phase`]). It prints one line per phase,
//! `relaxation:` and `dust phase:`, with the thread time per update and the
//! speed-up, then the wall time per pass and where the updates go by radius
//! ([`UpdateTally`]: the criterion that set each step, the steps the limiter
//! cut short).
//!
//! **From t = 0** (`--sizes`): on `experiments/paper/bench_disk.yaml` (the paper's disk with one 1 mm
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

use crate::config::study::Study;
use crate::config::{Experiment, SetupConfig};
use crate::particles::Phase;
use crate::pipeline::cache::RunDir;
use crate::runner;
use crate::simulation::drag_step::paper_subcycles;
use crate::simulation::{cycle_length, PassTotals, Simulation, UpdateTally};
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

/// The study under the paper profile and its relaxation, which must be
/// done in the run cache `runs` (the bench steps from its final snapshot).
fn relaxed_study(study: &Path, runs: &Path) -> Result<(Study, usize), String> {
    let st = Study::load(study, Some("paper")).map_err(|e| e.to_string())?;
    let k = st
        .runs
        .iter()
        .position(|r| r.upstream.is_none())
        .ok_or_else(|| format!("{}: no stage without upstream", study.display()))?;
    let relax = &st.runs[k];
    if !RunDir::new(runs, &relax.id).is_done() {
        return Err(format!(
            "the relaxed disk is not in the run cache {}: run `dustsph run {} --profile paper --only stage={} --runs {}` first (the bench steps from its final snapshot)",
            runs.display(),
            study.display(),
            relax.stage,
            runs.display()
        ));
    }
    Ok((st, k))
}

/// The two phases of the paper's runs as the study resolves them, started
/// from the relaxed gas of the run cache and stepped over `span` (code
/// units): the relaxation (gas alone, the relax stage's settings) and the
/// dust phase of the matrix point `point` (e.g. `grain_size = 1 mm`).
pub fn relaxed_phases(
    study: &Path,
    runs: &Path,
    point: &str,
    span: f64,
) -> Result<(Experiment, Experiment), String> {
    let (st, k) = relaxed_study(study, runs)?;
    let relax = &st.runs[k];
    let dust = st
        .runs
        .iter()
        .find(|r| {
            r.upstream.as_deref() == Some(relax.id.as_str()) && r.point.as_deref() == Some(point)
        })
        .ok_or_else(|| {
            format!(
                "{}: no run at `{point}` after {}",
                study.display(),
                relax.stage
            )
        })?;
    let t0 = relax.experiment.integrator.t_end;
    let mut gas = relax.experiment.clone();
    gas.setup = SetupConfig::Snapshot {
        path: format!("run:{}", relax.id),
    };
    gas.integrator.t_end = t0 + span;
    let mut dusty = dust.experiment.clone();
    dusty.integrator.t_end = t0 + span;
    Ok((gas, dusty))
}

/// The dust phase of every matrix point after the study's relaxation,
/// fused: one simulation with one passive species per point (grain sizes
/// of `study`'s runs from the relaxed disk), stepped over `span`. The
/// engine's fusion (`tests/suite/passive_dust.rs`: each species moves as
/// alone on the gas); the runner does not fuse a matrix yet.
pub fn fused_phase(
    study: &Path,
    runs: &Path,
    span: f64,
) -> Result<(Experiment, Vec<crate::config::AddDustConfig>), String> {
    let (st, k) = relaxed_study(study, runs)?;
    let relax = &st.runs[k];
    let points: Vec<&crate::config::study::RunSpec> = st
        .runs
        .iter()
        .filter(|r| {
            r.upstream.as_deref() == Some(relax.id.as_str()) && r.experiment.add_dust.is_some()
        })
        .collect();
    let first = points
        .first()
        .ok_or_else(|| format!("{}: no dust stage after {}", study.display(), relax.stage))?;
    let mut e = first.experiment.clone();
    e.integrator.t_end = relax.experiment.integrator.t_end + span;
    e.physics.dust_mode = crate::simulation::DustMode::Passive;
    e.physics.h_from = crate::simulation::HFrom::OwnPhase;
    let species = points
        .iter()
        .map(|r| r.experiment.add_dust.clone().expect("filtered"))
        .collect();
    e.add_dust = None;
    Ok((e, species))
}

/// [`relaxed_phase`] of a fused dust phase: `exp` (no dust of its own)
/// with every species of `species` laid on its gas.
pub fn relaxed_fused_phase(
    exp: &Experiment,
    species: &[crate::config::AddDustConfig],
    runs: &Path,
    threads: usize,
    tally: bool,
) -> Result<(PhaseBench, Option<Simulation>), String> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| e.to_string())?;
    let gas = pool
        .install(|| runner::build_in(exp, Some(runs)))
        .map_err(|e| e.to_string())?;
    let mut p = gas.particles.clone();
    for a in species {
        runner::add_dust(&mut p, a);
    }
    let mut sim = Simulation::new(
        p,
        gas.domain,
        runner::eos_of(&exp.physics.eos),
        runner::params_of(exp),
        gas.star,
    );
    sim.time = gas.time;
    step_timed(sim, exp.integrator.t_end, &pool, threads, tally)
}

/// A timed stretch of block steps from a relaxed state.
#[derive(Debug, Clone)]
pub struct PhaseBench {
    /// Gas and dust particles.
    pub n_gas: usize,
    /// See `n_gas`.
    pub n_dust: usize,
    /// Rayon threads.
    pub threads: usize,
    /// Simulated time stepped, code units.
    pub span: f64,
    /// Wall seconds of the stepping (set-up excluded).
    pub wall_s: f64,
    /// Particle updates (density + force).
    pub updates: u64,
    /// Block ticks.
    pub ticks: u64,
    /// Tree rebuilds.
    pub rebuilds: u64,
    /// Wall seconds per pass.
    pub totals: PassTotals,
    /// Wall seconds in drag sweeps.
    pub drag_s: f64,
    /// Wall seconds in tree builds, refits and re-sorting.
    pub tree_s: f64,
}

impl PhaseBench {
    /// Thread time per particle update, ns.
    pub fn ns_per_update(&self) -> f64 {
        self.wall_s * self.threads as f64 * 1e9 / self.updates.max(1) as f64
    }
}

/// Step `exp` (whose setup reads the run cache `runs`) to its `t_end` on
/// `threads` threads, timed; with `tally`, the simulation is returned with
/// its update tallies.
pub fn relaxed_phase(
    exp: &Experiment,
    runs: &Path,
    threads: usize,
    tally: bool,
) -> Result<(PhaseBench, Option<Simulation>), String> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| e.to_string())?;
    let sim = pool
        .install(|| runner::build_in(exp, Some(runs)))
        .map_err(|e| e.to_string())?;
    step_timed(sim, exp.integrator.t_end, &pool, threads, tally)
}

/// Initialise `sim` (untimed), then step it to `t_end` on `pool`, timed.
fn step_timed(
    mut sim: Simulation,
    t_end: f64,
    pool: &rayon::ThreadPool,
    threads: usize,
    tally: bool,
) -> Result<(PhaseBench, Option<Simulation>), String> {
    pool.install(|| {
        if sim.dt_next == 0.0 {
            sim.initialise().map_err(|e| e.to_string())?;
        }
        if tally {
            sim.tally = Some(UpdateTally::default());
        }
        let s0 = sim.stats;
        let t_start = sim.time;
        let t0 = Instant::now();
        while sim.time < t_end * (1.0 - 1e-14) {
            let dt = sim.dt_next.min(t_end - sim.time);
            sim.advance_block(dt).map_err(|e| e.to_string())?;
        }
        let wall_s = t0.elapsed().as_secs_f64();
        let (a, b) = (&s0.totals, &sim.stats.totals);
        let p = &sim.particles;
        let bench = PhaseBench {
            n_gas: p.phase.iter().filter(|&&ph| ph == Phase::Gas).count(),
            n_dust: p.phase.iter().filter(|&&ph| ph == Phase::Dust).count(),
            threads,
            span: sim.time - t_start,
            wall_s,
            updates: sim.stats.updates - s0.updates,
            ticks: sim.stats.ticks - s0.ticks,
            rebuilds: sim.stats.rebuilds - s0.rebuilds,
            totals: PassTotals {
                density_s: b.density_s - a.density_s,
                lists_s: b.lists_s - a.lists_s,
                force_s: b.force_s - a.force_s,
                drag_pairs_s: b.drag_pairs_s - a.drag_pairs_s,
                drift_s: b.drift_s - a.drift_s,
                cycle_open_s: b.cycle_open_s - a.cycle_open_s,
                pair_kicks_s: b.pair_kicks_s - a.pair_kicks_s,
            },
            drag_s: sim.stats.drag_s - s0.drag_s,
            tree_s: sim.stats.tree_s - s0.tree_s,
        };
        Ok((bench, tally.then_some(sim)))
    })
}

/// The line of one phase: the median wall time of each thread count's
/// repeats, the thread time per update and the speed-up of the most
/// threads against one; then the wall time per pass of the median run at
/// the most threads.
pub fn report_phase(label: &str, by_threads: &[Vec<PhaseBench>]) -> String {
    let median = |v: &[PhaseBench]| -> PhaseBench {
        let mut v = v.to_vec();
        v.sort_by(|a, b| a.wall_s.total_cmp(&b.wall_s));
        v[v.len() / 2].clone()
    };
    let meds: Vec<PhaseBench> = by_threads.iter().map(|v| median(v)).collect();
    let Some(first) = meds.first() else {
        return format!("{label}: not measured\n");
    };
    let yr = |t: f64| t * 1000.0 / std::f64::consts::TAU;
    let mut s = format!(
        "{label}: {} gas + {} dust, {:.0} yr of block steps, {} updates in {} ticks ({} rebuilds)",
        first.n_gas,
        first.n_dust,
        yr(first.span),
        first.updates,
        first.ticks,
        first.rebuilds
    );
    for (m, runs) in meds.iter().zip(by_threads) {
        s += &format!(
            "; {} thread{}: {:.2} s wall (median of {}), {:.0} ns thread time per update, {:.0} updates/s",
            m.threads,
            if m.threads == 1 { "" } else { "s" },
            m.wall_s,
            runs.len(),
            m.ns_per_update(),
            m.updates as f64 / m.wall_s
        );
    }
    let last = meds.last().expect("non-empty");
    if meds.len() > 1 {
        s += &format!(
            "; speed-up {:.2} ({} against {} threads)",
            first.wall_s / last.wall_s,
            last.threads,
            first.threads
        );
    }
    s.push('\n');
    let t = &last.totals;
    let parts = [
        ("density + h", t.density_s),
        ("exact lists", t.lists_s),
        ("force", t.force_s),
        ("drag pairs", t.drag_pairs_s),
        ("drag", last.drag_s),
        ("drift", t.drift_s),
        ("tree", last.tree_s),
        ("cycle openings", t.cycle_open_s),
        ("pair kicks", t.pair_kicks_s),
    ];
    let known: f64 = parts.iter().map(|p| p.1).sum();
    s += &format!("  per pass at {} threads (wall):", last.threads);
    for (name, v) in parts {
        s += &format!(" {name} {:.2} s ({:.0}%),", v, 100.0 * v / last.wall_s);
    }
    let other = last.wall_s - known;
    s += &format!(
        " other {:.2} s ({:.0}%: kicks, limiter, accretion, prediction, bookkeeping)\n",
        other,
        100.0 * other / last.wall_s
    );
    s
}

/// Radial bins of [`report_updates`], AU.
const UPDATE_BINS_AU: [f64; 8] = [0.0, 5.0, 10.0, 20.0, 40.0, 100.0, 200.0, f64::INFINITY];

/// Where the updates of a tallied run went: per phase and radial bin (about
/// the star, at the end of the span), the particles, their updates (share
/// of all), updates per particle, the criterion that set the steps
/// (Courant, force, none: point grains, whose bin the limiter and the
/// cycle set) and the share of steps the limiter cut short.
pub fn report_updates(sim: &Simulation) -> String {
    let Some(t) = &sim.tally else {
        return String::new();
    };
    let get = |v: &Vec<u32>, id: u64| v.get(id as usize).copied().unwrap_or(0) as u64;
    let p = &sim.particles;
    let c = sim.star.map(|s| s.pos).unwrap_or_default();
    let au = 100.0; // code length unit = 100 AU
    let total: u64 = [&t.courant, &t.force, &t.none]
        .iter()
        .map(|v| v.iter().map(|&x| x as u64).sum::<u64>())
        .sum();
    let mut counted = 0u64;
    let mut s = String::from(
        "  where the updates go (R about the star at the end of the span):\n    phase  R [AU]     particles  updates (share)   per particle  Courant  force   none    cut by limiter\n",
    );
    for phase in [Phase::Gas, Phase::Dust] {
        for w in UPDATE_BINS_AU.windows(2) {
            let (mut n, mut cour, mut force, mut none, mut woken) = (0u64, 0u64, 0u64, 0u64, 0u64);
            for i in 0..p.len() {
                if p.phase[i] != phase {
                    continue;
                }
                let r = au * ((p.pos[i][0] - c[0]).powi(2) + (p.pos[i][1] - c[1]).powi(2)).sqrt();
                if !(w[0]..w[1]).contains(&r) {
                    continue;
                }
                let id = p.id[i];
                n += 1;
                cour += get(&t.courant, id);
                force += get(&t.force, id);
                none += get(&t.none, id);
                woken += get(&t.woken, id);
            }
            if n == 0 {
                continue;
            }
            let u = cour + force + none;
            counted += u;
            let pct = |x: u64| 100.0 * x as f64 / u.max(1) as f64;
            s += &format!(
                "    {:<5}  {:>5.0}-{:<5.0} {:>9}  {:>9} ({:>4.1}%)  {:>10.0}  {:>6.1}%  {:>5.1}%  {:>5.1}%  {:>6.1}%\n",
                if phase == Phase::Gas { "gas" } else { "dust" },
                w[0],
                w[1],
                n,
                u,
                100.0 * u as f64 / total.max(1) as f64,
                u as f64 / n as f64,
                pct(cour),
                pct(force),
                pct(none),
                pct(woken)
            );
        }
    }
    s += &format!(
        "    accreted during the span: {} updates ({:.1}%)\n",
        total - counted,
        100.0 * (total - counted) as f64 / total.max(1) as f64
    );
    s
}
