//! The simulation loop: owns the threads, calls the physics, notifies
//! observers.
//!
//! One step (global timestep, kick-drift-kick, operator split):
//! 1. half kick with the hydrodynamic acceleration;
//! 2. `n_sub` sub-cycles of star gravity: half kick, drift, half kick
//!    (`n_sub` from the Keplerian step of the innermost particle);
//! 3. accretion onto the star;
//! 4. density and h (gather), then the hydrodynamic force (symmetric);
//! 5. half kick with the new hydrodynamic acceleration.
//!
//! Every per-particle loop is a gather: particle i sums over its own
//! neighbours and writes only its own slot, so the result is bitwise
//! independent of the number of rayon threads. Reductions over particles
//! (the star's pull) use fixed chunks summed in order.

use crate::domain::Domain;
use crate::eos::Eos;
use crate::integrator::leapfrog;
use crate::kernel::{CubicSpline, Kernel};
use crate::neighbours::{KdTree, NeighbourLists, TreeStructure};
use crate::particles::{Particles, Phase, Vec3};
use crate::physics::{gravity, viscosity};
use crate::simulation::drag_step::{BuildContext, DragPairs, DragParams};
use rayon::prelude::*;
use std::fmt;

mod block;
mod density;
mod drag;
pub mod drag_step;
mod force;
mod pair_kicks;
mod star;
pub use crate::integrator::block_bins::{cycle_length, BlockParams};
pub(crate) use block::BlockState;
pub use block::CycleState;
use force::ForcePrep;

/// The kernel used throughout.
pub type K = CubicSpline;

/// Numerical parameters of the hydrodynamics and the integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// h = eta n^(-1/3).
    pub eta: f64,
    /// Relative tolerance of the h solve.
    pub h_tolerance: f64,
    /// Use the grad-h correction factors Omega.
    pub grad_h: bool,
    /// Artificial viscosity.
    pub viscosity: viscosity::ArtificialViscosity,
    /// Courant factor.
    pub courant: f64,
    /// Force-condition factor.
    pub force_factor: f64,
    /// Star-gravity sub-cycle factor (fraction of 1/Omega_K).
    pub star_dt_factor: f64,
    /// Largest allowed timestep.
    pub dt_max: f64,
    /// Dust-gas drag, if any.
    pub drag: Option<DragParams>,
    /// Which neighbours set h.
    pub h_from: HFrom,
    /// Whether the dust acts on the gas and the star ([`DustMode`]).
    pub dust_mode: DustMode,
    /// Which grains a grain's density counts ([`DustDensity`]).
    pub dust_density: DustDensity,
    /// A uniform acceleration on one phase (test problems; not with a star).
    pub uniform_field: Option<(Phase, Vec3)>,
    /// The paper's h_code = max(H, h) with H = c_s / Omega_K (needs a star).
    pub h_floor_scale_height: bool,
    /// Local vertical gravity `g_z = -Omega^2 z` on every particle (a disk
    /// column; not with a star): Omega.
    pub vertical_gravity_omega: Option<f64>,
    /// Relaxation only: gas velocities decay as exp(-dt / tau) each step.
    pub gas_damping_time: Option<f64>,
    /// Relaxation only: the gas's radial and vertical velocities about the
    /// star decay on this many local orbits
    /// ([`crate::physics::disk_damping`]).
    pub disk_damping_orbits: Option<f64>,
    /// Hierarchical block timesteps (`None`: one global timestep).
    pub block: Option<BlockParams>,
}

/// What the dust does to the rest of the system (without back-reaction).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DustMode {
    /// The paper's reading: the dust is a particle set like the gas (its
    /// number density may enter the gas's h, it limits and wakes the gas's
    /// timestep bins, the live star is pulled by it and accretes it, and
    /// its volume fraction enters the gas's pressure).
    #[default]
    Paper,
    /// Test particles: the gas's h, bins and pressure never see the dust,
    /// the dust's pull on the star and the mass it would bring are recorded
    /// ([`Star::test_accreted`]), not applied; needs `h_from: own_phase`
    /// and no back-reaction. The gas of a passive run is the dust-free gas
    /// (up to the order of its neighbour sums).
    Passive,
}

/// Which grains a grain's density and h count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DustDensity {
    /// Every grain (the paper's runs have one species).
    #[default]
    AllDust,
    /// The grains of its own size only: each species its own fluid.
    PerSpecies,
}

impl DustDensity {
    /// True for the default (kept out of the config's text and run id).
    pub fn is_all_dust(&self) -> bool {
        *self == DustDensity::AllDust
    }
}

/// Which neighbours set h.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HFrom {
    /// Gas plus dust neighbours (the paper).
    AllPhases,
    /// The particle's own phase only.
    OwnPhase,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            eta: 1.2,
            h_tolerance: 1e-4,
            grad_h: true,
            viscosity: viscosity::ArtificialViscosity {
                alpha: 0.1,
                beta: 0.0,
            },
            courant: 0.3,
            force_factor: 0.25,
            star_dt_factor: 0.05,
            dt_max: f64::INFINITY,
            drag: None,
            h_from: HFrom::AllPhases,
            dust_mode: DustMode::Paper,
            dust_density: DustDensity::AllDust,
            uniform_field: None,
            h_floor_scale_height: false,
            vertical_gravity_omega: None,
            gas_damping_time: None,
            disk_damping_orbits: None,
            block: None,
        }
    }
}

/// What the star has swallowed.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AccretionAccount {
    /// Number of particles accreted.
    pub count: u64,
    /// Mass accreted.
    pub mass: f64,
    /// Linear momentum accreted (now part of the star's momentum).
    pub momentum: Vec3,
    /// Angular momentum lost from the orbit of the star + particle pair on
    /// merging: the star's spin, which keeps the total conserved.
    pub spin: Vec3,
}

/// The central star: a point mass with an accretion radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Star {
    /// Position.
    pub pos: Vec3,
    /// Velocity.
    pub vel: Vec3,
    /// Mass (G M, since G = 1).
    pub mass: f64,
    /// Particles closer than this are accreted.
    pub accretion_radius: f64,
    /// A fixed star neither moves nor feels the disk.
    pub fixed: bool,
    /// Accreted mass, momentum and spin.
    pub accreted: AccretionAccount,
    /// What the test particles of passive dust ([`DustMode::Passive`])
    /// that reached the accretion radius carried: recorded, not added to
    /// the star (`spin`: their angular momentum about the origin).
    pub test_accreted: AccretionAccount,
}

/// Why a run stopped early.
#[derive(Debug, Clone, PartialEq)]
pub enum RunError {
    /// A quantity became NaN or infinite.
    NonFinite {
        /// Persistent id of the particle.
        particle_id: u64,
        /// Which quantity.
        quantity: &'static str,
        /// Step number at which it was found.
        step: u64,
        /// Simulation time.
        time: f64,
    },
    /// The smoothing-length iteration did not converge.
    HNotConverged {
        /// Persistent id of the particle.
        particle_id: u64,
        /// Step number.
        step: u64,
    },
    /// The timestep collapsed to zero or below.
    TimestepCollapse {
        /// The timestep.
        dt: f64,
        /// Step number.
        step: u64,
    },
    /// Back-reaction with the operator-split drag on a grain whose stopping
    /// time is below its step: the split leaves such a grain the slip of
    /// half a kick per step (issue 31), and there is as yet no coupling
    /// with back-reaction that is right for t_s << dt.
    StiffBackReaction {
        /// Persistent id of the particle.
        particle_id: u64,
        /// Grain radius (code units).
        grain_size: f64,
        /// Its stopping time over its step.
        ts_over_dt: f64,
        /// Step number.
        step: u64,
    },
    /// An observer (snapshot writer, ...) failed.
    Observer(String),
    /// The initial conditions could not be built (e.g. an unreadable snapshot).
    Setup(String),
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RunError::NonFinite { particle_id, quantity, step, time } => write!(
                f,
                "non-finite {quantity} on particle id {particle_id} at step {step} (t = {time:.6e}); stopping"
            ),
            RunError::HNotConverged { particle_id, step } => write!(
                f,
                "smoothing length of particle id {particle_id} did not converge at step {step}"
            ),
            RunError::TimestepCollapse { dt, step } => {
                write!(f, "timestep collapsed to {dt:e} at step {step}")
            }
            RunError::StiffBackReaction { particle_id, grain_size, ts_over_dt, step } => write!(
                f,
                "back_reaction: true in an external field with grains whose stopping time is below their step: \
                 the {} grain of particle id {particle_id} has t_s/dt = {ts_over_dt:.3e} at step {step}. \
                 The operator-split drag moves such grains \
                 several times faster than their terminal velocity (the settling column: 14x). \
                 Give coupling: integrated (with global timesteps and scheme: exponential, the gas \
                 and its dust are integrated exactly together), back_reaction: false, or a step \
                 below t_s (integrator.dt_max); refusing to run",
                crate::units::grain_label(*grain_size)
            ),
            RunError::Observer(s) => write!(f, "observer failed: {s}"),
            RunError::Setup(s) => write!(f, "cannot set up the run: {s}"),
        }
    }
}

impl std::error::Error for RunError {}

/// Called after every step.
pub trait Observer {
    /// Inspect the state; an error stops the run.
    fn observe(&mut self, sim: &Simulation) -> Result<(), String>;

    /// Called inside a block cycle, after each of its ticks but the last
    /// (then [`Observer::observe`] follows), with a state that passed the
    /// finite check. It is not synchronised (particles sit at different
    /// points of their steps; [`Simulation::in_cycle`] is true): a
    /// checkpoint may be written (a run resumed from it finishes the cycle
    /// bit for bit), a snapshot may not. An error stops the run.
    fn mid_cycle(&mut self, _sim: &Simulation) -> Result<(), String> {
        Ok(())
    }
}

/// Counters of the last force evaluation.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PassStats {
    /// Mean neighbour count inside 2h (density pass).
    pub mean_neighbours: f64,
    /// Sub-cycles of star gravity in the last step.
    pub star_subcycles: u64,
    /// Wall seconds of the last density pass (h solve included).
    pub density_s: f64,
    /// Wall seconds of the last force pass.
    pub force_s: f64,
    /// Drag sub-steps of the last half-step drag operator.
    pub drag_substeps: u32,
    /// Wall seconds in block-timestep drag sweeps so far.
    pub drag_s: f64,
    /// Particle updates (density + force) so far.
    pub updates: u64,
    /// Tree rebuilds so far.
    pub rebuilds: u64,
    /// Block ticks (force evaluations of any subset) so far.
    pub ticks: u64,
    /// Steps cut short by the timestep limiter so far.
    pub woken: u64,
    /// Passes whose lists some h outgrew, patched for the few that grew
    /// ([`NeighbourLists::compact_patched`]), so far.
    pub lists_patched: u64,
    /// Passes whose lists more than [`MAX_PATCHED_FRACTION`] of the active
    /// particles' h outgrew, walked
    /// again from the tree for every active particle, so far.
    pub lists_walked: u64,
    /// Wall seconds in tree builds, refits and re-sorting so far.
    pub tree_s: f64,
    /// Mean length of the force neighbour lists (symmetric, within
    /// 2 max(h_i, h_j)) of the last pass's active particles.
    pub mean_list: f64,
    /// Tree candidates per neighbour-list entry in the last density pass
    /// (grows as a refitted tree degrades).
    pub candidates_per_entry: f64,
    /// Wall seconds per pass, summed over the run so far.
    pub totals: PassTotals,
    /// Momentum the disk damping has moved from the star to the gas so far
    /// (the gas's change; the star received the opposite).
    pub damping_momentum: Vec3,
}

/// Wall seconds per pass, summed (see [`PassStats::totals`]).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PassTotals {
    /// Density passes (candidate walks, h solves).
    pub density_s: f64,
    /// The exact symmetric lists after the h solve (compaction or walks).
    pub lists_s: f64,
    /// Force passes.
    pub force_s: f64,
    /// Drag-pair lists (the drag law per pair).
    pub drag_pairs_s: f64,
    /// Block drifts (every particle, its star sub-cycles).
    pub drift_s: f64,
    /// Cycle openings (their tree and exact lists of every particle, the
    /// opening bins, kicks and pair kicks; their drag is in `drag_s`).
    pub cycle_open_s: f64,
    /// The block steps' pair-kick corrections at the ticks (not the
    /// openings').
    pub pair_kicks_s: f64,
}

/// Per-particle tallies of the updates, by particle id, kept when
/// [`Simulation::tally`] is `Some`: diagnostics of where the updates go
/// (`dustsph bench`), not state (checkpoints do not carry them).
#[derive(Debug, Clone, Default)]
pub struct UpdateTally {
    /// Updates whose wanted step the Courant condition set.
    pub courant: Vec<u32>,
    /// Updates whose wanted step the force condition set.
    pub force: Vec<u32>,
    /// Updates without a hydrodynamic criterion (point grains: the
    /// limiter against their gas neighbours and the cycle set their bin).
    pub none: Vec<u32>,
    /// Steps cut short by the limiter (woken).
    pub woken: Vec<u32>,
}

impl UpdateTally {
    /// Count one in `which` for particle `id`.
    pub fn add(which: &mut Vec<u32>, id: u64) {
        let k = id as usize;
        if which.len() <= k {
            which.resize(k + 1, 0);
        }
        which[k] += 1;
    }
}

/// A running simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    /// The particles.
    pub particles: Particles,
    /// The domain (open or periodic box).
    pub domain: Domain,
    /// Equation of state.
    pub eos: Eos,
    /// Numerical parameters.
    pub params: Params,
    /// The central star, if any.
    pub star: Option<Star>,
    /// Current time.
    pub time: f64,
    /// Steps taken.
    pub step: u64,
    /// Timestep wanted for the next step.
    pub dt_next: f64,
    /// Counters of the last force evaluation.
    pub stats: PassStats,
    /// The velocities the last force evaluation used (predicted to its time).
    pub(crate) vel_pred: Vec<Vec3>,
    pub(crate) drag_pairs: DragPairs,
    /// Neighbour lists of the last density pass.
    lists: NeighbourLists,
    /// Per-particle update tallies, when enabled (`Some`).
    pub tally: Option<UpdateTally>,
    /// The tree of the last pass (refitted between rebuilds).
    tree: Option<KdTree>,
    /// Per-particle block-timestep state (empty with a global timestep).
    block: BlockState,
    /// Per-particle quantities of the last force pass.
    force_prep: ForcePrep,
    /// The particles whose h the last density pass grew beyond the
    /// neighbour lists' margin (ascending).
    grown: Vec<usize>,
}

/// The accelerations that do not come from the particles: the star's pull,
/// a uniform field on one phase, and a local vertical gravity.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ExternalField {
    /// (position, GM) of the star.
    pub star: Option<(Vec3, f64)>,
    /// Phase and acceleration of the uniform field.
    pub uniform: Option<(Phase, Vec3)>,
    /// Omega of `g_z = -Omega^2 z`.
    pub vertical_omega: Option<f64>,
}

impl ExternalField {
    /// The acceleration at `x` of a particle of phase `phase`.
    #[inline]
    pub fn at(&self, x: Vec3, phase: Phase) -> Vec3 {
        let mut a = match self.star {
            Some((xs, m)) => gravity::point_mass_acceleration(x - xs, m),
            None => Vec3::zeros(),
        };
        if let Some((fp, g)) = self.uniform {
            if fp == phase {
                a += g;
            }
        }
        if let Some(om) = self.vertical_omega {
            a[2] -= om * om * x[2];
        }
        a
    }

    /// True if there is any external acceleration.
    pub fn any(&self) -> bool {
        self.star.is_some() || self.uniform.is_some() || self.vertical_omega.is_some()
    }
}

/// How a hydro pass updates the tree.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TreeMode {
    /// Build anew and re-sort the particle arrays into its order.
    Rebuild,
    /// Keep the structure, update positions, boxes and h_max.
    Refit,
}

const CHUNK: usize = 4096;

/// The gas velocities the integrated drag opens a step against.
#[derive(Clone, Copy)]
pub(crate) enum GasVelocities<'a> {
    /// The particles' own (a synchronised state).
    Current,
    /// The predicted velocities, but the particles' own where `active`
    /// (inside a block cycle: the gas whose step closed at this tick).
    PredictedUnless(&'a [bool]),
}

/// Largest fraction of the active particles whose h may outgrow the
/// density pass's lists for the lists to be patched (a tree walk for each
/// of them); beyond, every active particle walks the tree.
const MAX_PATCHED_FRACTION: f64 = 0.25;

/// Sum of `f(i)` for i in 0..n, in fixed chunks so that the result does not
/// depend on the thread count.
fn det_sum_vec3<F: Fn(usize) -> Vec3 + Sync>(n: usize, f: F) -> Vec3 {
    let parts: Vec<Vec3> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let mut s = Vec3::zeros();
            for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
                s += f(i);
            }
            s
        })
        .collect();
    parts.iter().fold(Vec3::zeros(), |a, b| a + b)
}

impl Simulation {
    /// A simulation at t = 0; call [`Simulation::initialise`] before stepping.
    pub fn new(
        particles: Particles,
        domain: Domain,
        eos: Eos,
        params: Params,
        star: Option<Star>,
    ) -> Self {
        let n = particles.len();
        Simulation {
            particles,
            domain,
            eos,
            params,
            star,
            time: 0.0,
            step: 0,
            dt_next: 0.0,
            stats: PassStats::default(),
            vel_pred: vec![Vec3::zeros(); n],
            drag_pairs: DragPairs::default(),
            lists: NeighbourLists::default(),
            tally: None,
            tree: None,
            block: BlockState::default(),
            force_prep: ForcePrep::default(),
            grown: Vec::new(),
        }
    }

    /// Compute densities, forces and the first timestep.
    pub fn initialise(&mut self) -> Result<(), RunError> {
        self.vel_pred = self.particles.vel.clone();
        self.compute_hydro()?;
        self.compute_ext();
        self.check_finite()
    }

    /// Density (with the h solve) and the hydrodynamic force, using the
    /// predicted velocities for viscosity. Sets `dt_next`.
    pub fn compute_hydro(&mut self) -> Result<(), RunError> {
        self.hydro_pass(None, TreeMode::Rebuild)
    }

    /// The density, force and drag-pair passes for the particles active at
    /// block tick `tick` (all particles for `None`). The tree is rebuilt
    /// (particle arrays re-sorted into its order) or refitted to the moved
    /// positions.
    pub(crate) fn hydro_pass(&mut self, tick: Option<u64>, mode: TreeMode) -> Result<(), RunError> {
        let t0 = std::time::Instant::now();
        let mut tree = match (mode, self.tree.take()) {
            (TreeMode::Refit, Some(mut tree)) if tree.len() == self.particles.len() => {
                tree.refit(&self.particles.pos, &self.particles.h);
                tree
            }
            _ => {
                let mut tree = KdTree::build(&self.particles.pos, &self.particles.h, self.domain);
                // Keep the particle arrays in tree order, so that neighbours
                // are close in memory. Deterministic: the tree build is.
                let order = tree.order().to_vec();
                self.particles.permute(&order);
                self.vel_pred = order.iter().map(|&i| self.vel_pred[i as usize]).collect();
                self.block.permute(&order);
                tree.relabel_to_tree_order();
                self.stats.rebuilds += 1;
                tree
            }
        };
        let active: Option<Vec<bool>> =
            tick.map(|t| self.block.end.par_iter().map(|&e| e == t).collect());
        let active = active.as_deref();
        self.stats.tree_s += t0.elapsed().as_secs_f64();
        let t0 = std::time::Instant::now();
        let n_active = active.map_or(self.particles.len(), |a| {
            a.par_iter().filter(|&&x| x).count()
        });
        self.density_pass(&tree, active)?;
        let t1 = t0.elapsed().as_secs_f64();
        tree.update_h(&self.particles.h);
        // exact symmetric lists at the new h for the force and drag loops:
        // compacted from the density pass's; where a few h outgrew them,
        // those few walk the tree again and join the lists that reach them;
        // where many did, every active particle walks
        self.lists = if self.lists.covers() {
            self.lists.compact(
                &self.particles.pos,
                &self.particles.h,
                K::SUPPORT_Q,
                &self.domain,
            )
        } else {
            let grown = std::mem::take(&mut self.grown);
            let lists = if grown.len() as f64 <= MAX_PATCHED_FRACTION * n_active as f64 {
                self.stats.lists_patched += 1;
                self.lists.compact_patched(
                    &tree,
                    &self.particles.pos,
                    &self.particles.h,
                    K::SUPPORT_Q,
                    &self.domain,
                    active,
                    &grown,
                )
            } else {
                self.stats.lists_walked += 1;
                NeighbourLists::symmetric_of(
                    &tree,
                    &self.particles.pos,
                    &self.particles.h,
                    K::SUPPORT_Q,
                    active,
                )
            };
            self.grown = grown;
            lists
        };
        self.passive_lists();
        self.stats.mean_list = self.lists.entries() as f64 / n_active.max(1) as f64;
        let t2 = t0.elapsed().as_secs_f64();
        self.force_pass(active);
        self.stats.density_s = t1;
        self.stats.force_s = t0.elapsed().as_secs_f64() - t2;
        self.stats.totals.density_s += t1;
        self.stats.totals.lists_s += t2 - t1;
        self.stats.totals.force_s += self.stats.force_s;
        let t3 = std::time::Instant::now();
        if let Some(dp) = self.params.drag {
            let ctx = BuildContext {
                domain: self.domain,
                star: self.star.map(|s| (s.pos, s.mass)),
                lists: &self.lists,
                active,
            };
            self.drag_pairs = DragPairs::build(&mut self.particles, &ctx, &dp);
        }
        self.stats.totals.drag_pairs_s += t3.elapsed().as_secs_f64();
        self.tree = Some(tree);
        Ok(())
    }

    /// True when the pair (i, j) acts on i: always, except with passive
    /// dust, where the gas sees no dust and a grain only its gas and its
    /// own species (the number density of its h).
    #[inline]
    pub(crate) fn pair_acts(&self, i: usize, j: usize) -> bool {
        let p = &self.particles;
        self.params.dust_mode != DustMode::Passive
            || p.phase[j] == Phase::Gas
            || (p.phase[i] == Phase::Dust && p.grain_size[j] == p.grain_size[i])
    }

    /// With passive dust, drop from the lists the pairs that do nothing
    /// ([`Self::pair_acts`]): species sharing one gas would otherwise make
    /// every list as long as all the species together.
    pub(crate) fn passive_lists(&mut self) {
        if self.params.dust_mode == DustMode::Passive {
            let lists = self.lists.retain_pairs(|i, j| self.pair_acts(i, j));
            self.lists = lists;
        }
    }

    /// Replace the particles and the drag pairs by a restored state (a
    /// checkpoint), with the predicted velocities of the last force
    /// evaluation where the checkpoint holds them.
    pub(crate) fn restore(
        &mut self,
        particles: Particles,
        drag_pairs: DragPairs,
        vel_pred: Option<Vec<Vec3>>,
    ) {
        self.vel_pred = vel_pred.unwrap_or_else(|| particles.vel.clone());
        self.tree = None;
        self.block = BlockState::default();
        self.particles = particles;
        self.drag_pairs = drag_pairs;
    }

    /// The block state (its `cycle` is `None` between cycles) and the
    /// tree's structure inside a cycle: what a checkpoint taken between two
    /// ticks must hold besides the particles, the star and the drag pairs.
    pub(crate) fn cycle_state(&self) -> Option<(&BlockState, Option<TreeStructure>)> {
        self.block.cycle?;
        Some((&self.block, self.tree.as_ref().map(KdTree::structure)))
    }

    /// After [`Self::restore`]: reopen the cycle a checkpoint was taken in,
    /// with its block state and, if it had one, the tree (its structure
    /// over the restored positions and h: the tree of that moment, bit for
    /// bit, as a refit only keeps the structure).
    pub(crate) fn restore_cycle(
        &mut self,
        block: BlockState,
        tree: Option<TreeStructure>,
    ) -> Result<(), String> {
        let n = self.particles.len();
        let Some(c) = block.cycle else {
            return Err("no open cycle in the block state".into());
        };
        if self.params.block.is_none() {
            return Err(
                "a checkpoint inside a block cycle, but the run has no block timesteps".into(),
            );
        }
        let lens = [
            block.t0.len(),
            block.end.len(),
            block.bin.len(),
            block.drag_open.len(),
            block.acc_fine.len(),
        ];
        if lens.iter().any(|&l| l != n) {
            return Err("inconsistent block-state lengths".into());
        }
        let total = (c.levels < 63).then(|| 1u64 << c.levels);
        let ok = total.is_some_and(|total| {
            c.tick < total
                && c.ticks_done >= 1
                && c.n_open >= n as u64
                && c.t_cycle.is_finite()
                && c.t_cycle > 0.0
                && (0..n).all(|i| {
                    block.t0[i] <= c.tick
                        && block.end[i] > c.tick
                        && block.end[i] <= total
                        && block.bin[i] <= c.levels
                })
        });
        if !ok {
            return Err("inconsistent block cycle state".into());
        }
        self.tree = match tree {
            Some(s) => Some(KdTree::from_structure(
                s,
                &self.particles.pos,
                &self.particles.h,
                self.domain,
            )?),
            None => None,
        };
        self.block = block;
        Ok(())
    }

    /// The dust-gas pairs of the last force evaluation.
    pub fn drag_pairs(&self) -> &DragPairs {
        &self.drag_pairs
    }

    /// Advance one step of length `dt`.
    pub fn advance(&mut self, dt: f64) -> Result<(), RunError> {
        if dt.is_nan() || dt <= 0.0 || dt.is_infinite() {
            return Err(RunError::TimestepCollapse {
                dt,
                step: self.step,
            });
        }
        let half = 0.5 * dt;
        // the drag: split in two halves around the kicks, or integrated over
        // the whole step with the gas motion (the grain drifts with the
        // step's mean velocity; the rest is added at the step's end)
        self.refuse_stiff_back_reaction(|_| dt)?;
        let integrated = self.drag_integrated();
        if integrated {
            let dts = vec![dt; self.particles.len()];
            self.open_drag_integrated(&dts, GasVelocities::Current);
        } else {
            self.apply_drag(half);
        }
        leapfrog::kick(&mut self.particles.vel, &self.particles.acc_hydro, half);
        let (n_sub, ds) = self.star_subcycle_dt(dt);
        self.stats.star_subcycles = n_sub;
        // a particle inside the accretion radius after any of the
        // sub-cycles' drifts is accreted at their end
        let mut hit = vec![false; self.particles.len()];
        for _ in 0..n_sub {
            self.kick_ext(0.5 * ds);
            self.drift(ds);
            self.mark_accreted(&mut hit);
            self.compute_ext();
            self.kick_ext(0.5 * ds);
        }
        self.accrete_marked(&hit);
        self.check_finite()?;
        leapfrog::predict(
            &mut self.vel_pred,
            &self.particles.vel,
            &self.particles.acc_hydro,
            half,
        );
        self.compute_hydro()?;
        leapfrog::kick(&mut self.particles.vel, &self.particles.acc_hydro, half);
        if integrated {
            self.close_drag_integrated(None, GasVelocities::Current);
        } else {
            self.apply_drag(half);
        }
        if let Some(tau) = self.params.gas_damping_time {
            let f = (-dt / tau).exp();
            let p = &mut self.particles;
            for (v, ph) in p.vel.iter_mut().zip(&p.phase) {
                if *ph == Phase::Gas {
                    *v *= f;
                }
            }
        }
        if self.params.disk_damping_orbits.is_some() {
            for i in 0..self.particles.len() {
                self.damp_disk(i, dt);
            }
        }
        self.time += dt;
        self.step += 1;
        self.check_finite()
    }

    /// Run until `t_end`, calling each observer after every step (and,
    /// with block timesteps, [`Observer::mid_cycle`] between the ticks of a
    /// cycle).
    pub fn run_until(
        &mut self,
        t_end: f64,
        observers: &mut [&mut dyn Observer],
    ) -> Result<(), RunError> {
        while self.time < t_end * (1.0 - 1e-14) {
            if self.params.block.is_some() {
                // a run resumed inside a cycle finishes that cycle first
                if !self.in_cycle() {
                    self.open_cycle(self.dt_next.min(t_end - self.time))?;
                }
                while !self.block_tick()? {
                    if observers.is_empty() {
                        continue;
                    }
                    self.check_finite()?;
                    for o in observers.iter_mut() {
                        o.mid_cycle(self).map_err(RunError::Observer)?;
                    }
                }
            } else {
                self.advance(self.dt_next.min(t_end - self.time))?;
            }
            for o in observers.iter_mut() {
                o.observe(self).map_err(RunError::Observer)?;
            }
        }
        Ok(())
    }

    /// First non-finite quantity, by particle index.
    pub fn check_finite(&self) -> Result<(), RunError> {
        let p = &self.particles;
        let bad = |v: &Vec3| !(v[0].is_finite() && v[1].is_finite() && v[2].is_finite());
        let found = (0..p.len()).into_par_iter().find_first(|&i| {
            bad(&p.pos[i])
                || bad(&p.vel[i])
                || bad(&p.acc_hydro[i])
                || !p.rho[i].is_finite()
                || !p.h[i].is_finite()
        });
        if let Some(i) = found {
            let quantity = if bad(&p.pos[i]) {
                "position"
            } else if bad(&p.vel[i]) {
                "velocity"
            } else if bad(&p.acc_hydro[i]) {
                "acceleration"
            } else if !p.rho[i].is_finite() {
                "density"
            } else {
                "smoothing length"
            };
            return Err(RunError::NonFinite {
                particle_id: p.id[i],
                quantity,
                step: self.step,
                time: self.time,
            });
        }
        Ok(())
    }

    /// Total linear momentum of particles and star (the star's momentum
    /// includes everything it accreted).
    pub fn total_momentum(&self) -> Vec3 {
        let p = &self.particles;
        let mut s = Vec3::zeros();
        for i in 0..p.len() {
            s += p.vel[i] * p.mass[i];
        }
        if let Some(st) = self.star {
            s += st.vel * st.mass;
        }
        s
    }

    /// Total angular momentum about the origin: particles, the star's
    /// orbit and the spin it gained by accretion.
    pub fn total_angular_momentum(&self) -> Vec3 {
        let p = &self.particles;
        let mut s = Vec3::zeros();
        for i in 0..p.len() {
            s += p.pos[i].cross(&p.vel[i]) * p.mass[i];
        }
        if let Some(st) = self.star {
            s += st.pos.cross(&st.vel) * st.mass + st.accreted.spin;
        }
        s
    }

    /// Kinetic energy of the particles.
    pub fn kinetic_energy(&self) -> f64 {
        let p = &self.particles;
        (0..p.len())
            .map(|i| 0.5 * p.mass[i] * p.vel[i].norm_squared())
            .sum()
    }
}
