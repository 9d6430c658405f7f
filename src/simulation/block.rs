//! Hierarchical block timesteps: one step per particle, in power-of-two bins
//! (as GADGET-2 and Phantom).
//!
//! [`Simulation::advance_block`] integrates one *cycle* of length T from a
//! synchronised state to the next. Inside it time is counted in integer
//! ticks, `2^levels` per cycle; particle i steps with `T / 2^bin_i`, from
//! tick `t0_i` to tick `end_i`. The cycle opens with every particle's drag
//! half and hydro half kick (made pairwise, below); then, at each tick where
//! some step ends:
//! 1. every particle (and the star) moves to the tick under the external
//!    field: kick-drift-kick sub-cycles of the star's pull per particle, each
//!    at most `star_dt_factor / Omega_K` (the operator-split star gravity of
//!    the global step, at the finest cadence for everyone); the star receives
//!    exactly the opposite of the impulses the particles received;
//! 2. the tree is refitted to the new positions, or rebuilt with the arrays
//!    re-sorted at the cycle's first tick, and when it has degraded, a
//!    particle is to be accreted, or half the particles are active;
//! 3. every particle's velocity is predicted to the tick with the hydro
//!    acceleration of its step less that of its pairs with finer neighbours,
//!    `v + (a - a_fine) ((t - t0) - len/2)` (the kick of its opening half is
//!    already in v, and the finer pairs' kicks up to their own last tick);
//! 4. density, h and force for the particles whose step ends; the others
//!    enter the sums at their predicted position and velocity with their
//!    last density, h and pressure;
//! 5. for those particles: the closing half kick; a new bin from their
//!    timestep criteria, at most `limiter_bins` coarser than any
//!    neighbour's (Saitoh & Makino 2009; a dust particle no coarser than any
//!    neighbour, so that its drag steps with the gas), and aligned so the
//!    step ends on the cycle's grid; the closing and opening drag halves as
//!    one implicit operator on the active dust particles' pairs; the opening
//!    half kick;
//! 6. neighbours whose steps are now too long are woken (Saitoh & Makino
//!    2009): their step is cut to end at the next tick of the bin they need;
//! 7. the pair kicks ([`super::pair_kicks`]): every pair with an active
//!    particle receives, at both ends, the pair force over the pair's own
//!    weight (the finer step), and the pairs of woken steps the difference
//!    their shortened step makes. Linear momentum is then conserved to
//!    round-off and the pair torques cancel.
//!
//! A cycle ends with every particle active, so observers and snapshots only
//! ever see synchronised states. Between two ticks the cycle's carried state
//! is in the simulation ([`BlockState`] with its [`CycleState`] clock, and
//! the tree, whose structure refits keep), not in locals: the cycle runs as
//! [`Simulation::open_cycle`] then [`Simulation::block_tick`] until it
//! closes, and a checkpoint written between two ticks
//! ([`super::Observer::mid_cycle`]) resumes the cycle bit for bit (the
//! neighbour lists, [`super::force::ForcePrep`] and the predicted
//! velocities are rebuilt by each tick before they are read). Every loop
//! is a gather over particles or a sequential pass in index order, so the
//! result is independent of the thread count.
//!
//! Known approximation: the drag applied at a woken dust particle's opening
//! cannot be taken back, so its closing drag is cut instead; the step
//! receives `max(len, drag_open)` of drag rather than `len`. With the
//! integrated drag a woken grain has drifted with the mean velocity of its
//! longer step and closes with that step's end increment; the difference
//! is a velocity error of order the gas's acceleration times the cut, which
//! the next step's integration relaxes within t_s.

use super::pair_kicks::PairClock;
use super::{ExternalField, GasVelocities, RunError, Simulation, TreeMode};
use crate::integrator::block_bins::{bin_for, BlockParams};
use crate::integrator::timestep;
use crate::kernel::Kernel;
use crate::neighbours::{KdTree, NeighbourLists};
use crate::particles::{Phase, Vec3};
use rayon::prelude::*;

/// Particles per work unit of the drift (the inner disk's sub-cycles make
/// some particles 10^4 times dearer than others: small units balance them).
/// The star's reaction is summed per unit in index order, so this fixes the
/// result's bits whatever the thread count.
const DRIFT_CHUNK: usize = 256;

/// Where an open block cycle stands between two ticks: with
/// [`BlockState`]'s arrays and the tree's structure, everything the
/// cycle's remaining ticks read that is not in the particles, the star or
/// the drag pairs (a checkpoint stores it; see
/// [`Simulation::in_cycle`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CycleState {
    /// The cycle's length (code time).
    pub t_cycle: f64,
    /// `2^levels` ticks per cycle.
    pub levels: u8,
    /// The tick reached (0 at the opening, `2^levels` never: the cycle
    /// closes there).
    pub tick: u64,
    /// Ticks evaluated in this cycle (the first always rebuilds the tree).
    pub ticks_done: u64,
    /// Tree candidates per list entry after the cycle's last rebuild (the
    /// degradation test's reference).
    pub baseline: f64,
    /// Particles at the cycle's opening (the "half active" rebuild test
    /// counts against it, accretion notwithstanding).
    pub n_open: u64,
}

impl CycleState {
    /// Ticks per cycle.
    pub fn total(&self) -> u64 {
        1u64 << self.levels
    }

    /// Code time per tick.
    pub fn tick_dt(&self) -> f64 {
        self.t_cycle / self.total() as f64
    }
}

/// Per-particle state inside a cycle (empty between cycles and with a
/// global timestep).
#[derive(Debug, Clone, Default)]
pub(crate) struct BlockState {
    /// The open cycle's clock (`None` between cycles).
    pub cycle: Option<CycleState>,
    /// Tick at which the particle's step began.
    pub t0: Vec<u64>,
    /// Tick at which it ends.
    pub end: Vec<u64>,
    /// Its bin (the step it was given; a woken step is shorter).
    pub bin: Vec<u8>,
    /// Drag time applied at the step's opening.
    pub drag_open: Vec<f64>,
    /// The part of the step's hydro acceleration from pairs with finer
    /// neighbours (kicked at their cadence by the pair kicks, so left out of
    /// the velocity prediction).
    pub acc_fine: Vec<Vec3>,
}

impl BlockState {
    pub fn permute(&mut self, order: &[u32]) {
        if self.t0.is_empty() {
            return;
        }
        fn perm<T: Copy>(v: &mut Vec<T>, order: &[u32]) {
            *v = order.iter().map(|&i| v[i as usize]).collect();
        }
        perm(&mut self.t0, order);
        perm(&mut self.end, order);
        perm(&mut self.bin, order);
        perm(&mut self.drag_open, order);
        perm(&mut self.acc_fine, order);
    }

    pub fn retain(&mut self, keep: &[bool]) {
        if self.t0.is_empty() {
            return;
        }
        fn ret<T>(v: &mut Vec<T>, keep: &[bool]) {
            let mut k = keep.iter();
            v.retain(|_| *k.next().expect("mask"));
        }
        ret(&mut self.t0, keep);
        ret(&mut self.end, keep);
        ret(&mut self.bin, keep);
        ret(&mut self.drag_open, keep);
        ret(&mut self.acc_fine, keep);
    }
}

impl Simulation {
    /// Integrate one block-timestep cycle of length `t_cycle` (see the
    /// module documentation), or, inside an open cycle (a checkpoint taken
    /// between two ticks), the rest of that cycle, whose length was fixed
    /// at its opening. Needs `params.block`; between cycles the state must
    /// be synchronised (forces, timesteps and drag pairs of every particle
    /// current), as [`Simulation::initialise`] and every cycle leave it.
    pub fn advance_block(&mut self, t_cycle: f64) -> Result<(), RunError> {
        if !self.in_cycle() {
            self.open_cycle(t_cycle)?;
        }
        while !self.block_tick()? {}
        Ok(())
    }

    /// True between two ticks of a block cycle: the state is not
    /// synchronised (no snapshot of it), but a checkpoint holds it and a
    /// run resumed from there finishes the cycle bit for bit.
    pub fn in_cycle(&self) -> bool {
        self.block.cycle.is_some()
    }

    /// The open cycle's clock (`None` between cycles).
    pub fn cycle(&self) -> Option<CycleState> {
        self.block.cycle
    }

    /// Open a cycle of length `t_cycle`: the levels, the opening bins, the
    /// opening drag halves and half kicks, and their pair kicks.
    pub(crate) fn open_cycle(&mut self, t_cycle: f64) -> Result<(), RunError> {
        if t_cycle.is_nan() || t_cycle <= 0.0 || t_cycle.is_infinite() {
            return Err(RunError::TimestepCollapse {
                dt: t_cycle,
                step: self.step,
            });
        }
        let t_open = std::time::Instant::now();
        let drag_before = self.stats.drag_s;
        let bp = self.params.block.unwrap_or_default();
        let n = self.particles.len();
        let dt_min = self
            .particles
            .dt_wanted
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let levels = if dt_min < t_cycle {
            ((t_cycle / dt_min).log2().ceil() as u32).min(bp.max_levels as u32) as u8
        } else {
            0
        };
        let total: u64 = 1 << levels;
        let tick_dt = t_cycle / total as f64;
        // opening bins: the criteria, then one limiter pass against the
        // neighbours' (the rule of every later step start: one hop, since
        // the symmetric lists of large-h particles reach across the disk and
        // a fixed point would put every particle in the finest bin)
        // the exact symmetric sets from a tree of this state, every cycle:
        // the limiter and the opening pair kicks then see the same
        // neighbours, in the same order, as a run resumed here would
        {
            let tree = KdTree::build(&self.particles.pos, &self.particles.h, self.domain);
            self.lists = NeighbourLists::symmetric(
                &tree,
                &self.particles.pos,
                &self.particles.h,
                crate::kernel::CubicSpline::SUPPORT_Q,
            );
            self.passive_lists();
        }
        // the pair terms of the last force evaluation (same inputs, same bits)
        self.force_prep = super::force::ForcePrep::of(&self.particles);
        let wanted: Vec<u8> = self
            .particles
            .dt_wanted
            .iter()
            .map(|&dt| bin_for(dt, t_cycle, levels))
            .collect();
        let bins = self.limit_bins(&wanted, None, bp);
        self.block.t0 = vec![0; n];
        self.block.end = bins.iter().map(|&b| 1u64 << (levels - b)).collect();
        self.block.bin = bins;
        let half: Vec<f64> = (0..n)
            .map(|i| 0.5 * self.block.end[i] as f64 * tick_dt)
            .collect();
        self.block.acc_fine = vec![Vec3::zeros(); n];
        self.block.drag_open = (0..n)
            .map(|i| {
                if self.particles.phase[i] == Phase::Dust {
                    half[i]
                } else {
                    0.0
                }
            })
            .collect();
        self.refuse_stiff_back_reaction(|i| 2.0 * half[i])?;
        // opening: the drag halves (or the integrated drag over the whole
        // step), then the hydro half kicks
        if self.drag_integrated() {
            let t_drag = std::time::Instant::now();
            let len: Vec<f64> = half.iter().map(|h| 2.0 * h).collect();
            self.open_drag_integrated(&len, GasVelocities::Current);
            self.stats.drag_s += t_drag.elapsed().as_secs_f64();
        } else if let Some(dp) = self.params.drag {
            let t_drag = std::time::Instant::now();
            let p = &mut self.particles;
            let before = p.vel.clone();
            self.stats.drag_substeps =
                self.drag_pairs
                    .apply_per_dust(&mut p.vel, &p.mass, &self.block.drag_open, &dp);
            p.record_drag(&before, &self.block.drag_open);
            self.stats.drag_s += t_drag.elapsed().as_secs_f64();
        }
        {
            let p = &mut self.particles;
            p.vel
                .par_iter_mut()
                .zip(p.acc_hydro.par_iter())
                .zip(half.par_iter())
                .for_each(|((v, a), &h)| *v += a * h);
        }
        if levels > 0 {
            let (t0_prev, active) = (vec![0u64; n], vec![true; n]);
            self.pair_kick_corrections(&PairClock {
                t: 0,
                tick_dt,
                t0_prev: &t0_prev,
                active: &active,
                last: false,
            });
        }
        // the degradation baseline: from the last pass of the previous
        // cycle (a checkpoint keeps it); the first tick rebuilds anyway
        self.block.cycle = Some(CycleState {
            t_cycle,
            levels,
            tick: 0,
            ticks_done: 0,
            baseline: self.stats.candidates_per_entry,
            n_open: n as u64,
        });
        self.stats.totals.cycle_open_s +=
            t_open.elapsed().as_secs_f64() - (self.stats.drag_s - drag_before);
        Ok(())
    }

    /// One tick of the open cycle: drift to the next step end, the passes
    /// of the particles whose steps end there, their closing and opening.
    /// Returns true when that was the cycle's last tick: the cycle is then
    /// closed (time and step advanced, the state synchronised).
    pub(crate) fn block_tick(&mut self) -> Result<bool, RunError> {
        let bp = self.params.block.unwrap_or_default();
        let c = self.block.cycle.expect("block_tick needs an open cycle");
        let (levels, total, tick_dt) = (c.levels, c.total(), c.tick_dt());
        let n = c.n_open as usize;
        let mut baseline = c.baseline;
        let t_next = self.block.end.iter().copied().min().unwrap_or(total);
        let t_drift = std::time::Instant::now();
        let inside = self.drift_block((t_next - c.tick) as f64 * tick_dt);
        self.stats.totals.drift_s += t_drift.elapsed().as_secs_f64();
        let t = t_next;
        self.stats.ticks += 1;
        let ticks_done = c.ticks_done + 1;
        let n_active = self.block.end.iter().filter(|&&e| e == t).count();
        let degraded =
            baseline > 0.0 && self.stats.candidates_per_entry > bp.rebuild_degradation * baseline;
        // the first tick of a cycle always rebuilds: the tree then never
        // carries over a cycle boundary (a checkpoint between cycles holds
        // none; one inside a cycle holds its structure)
        let first = ticks_done == 1;
        // a particle inside the accretion radius leaves the tree without a
        // rebuild (KdTree::remove)
        let rebuild = first || t == total || 2 * n_active >= n || degraded;
        if rebuild || inside {
            self.accrete();
            self.check_finite()?;
        }
        self.predict_block(t, tick_dt);
        let mode = if rebuild {
            TreeMode::Rebuild
        } else {
            TreeMode::Refit
        };
        self.hydro_pass(Some(t), mode)?;
        if rebuild {
            baseline = self.stats.candidates_per_entry;
        }
        self.close_and_open(t, total, levels, tick_dt, bp);
        if t < total {
            self.block.cycle = Some(CycleState {
                tick: t,
                ticks_done,
                baseline,
                ..c
            });
            return Ok(false);
        }
        self.block = BlockState::default();
        self.time += c.t_cycle;
        self.step += 1;
        self.check_finite()?;
        Ok(true)
    }

    /// Bins after one limiter pass: each particle (or, with `only`, each
    /// particle marked there) at least `bin_j - slack` for every neighbour
    /// j (slack: `limiter_bins` for gas, `dust_limiter_bins` for dust). A gather over the
    /// neighbour lists.
    fn limit_bins(&self, bins: &[u8], only: Option<&[bool]>, bp: BlockParams) -> Vec<u8> {
        let p = &self.particles;
        let lists = &self.lists;
        // passive dust: the gas's bins do not see it
        let passive = self.params.dust_mode == super::DustMode::Passive;
        (0..bins.len())
            .into_par_iter()
            .with_min_len(1024)
            .map(|i| {
                if only.is_some_and(|o| !o[i]) || i >= lists.len() {
                    return bins[i];
                }
                let slack = if p.phase[i] == Phase::Dust {
                    bp.dust_limiter_bins
                } else {
                    bp.limiter_bins
                };
                // passive: the gas does not see the dust, and a grain's bin
                // follows its gas neighbours only
                let blind = passive;
                let need = lists
                    .of(i)
                    .iter()
                    .filter(|&&j| !(blind && p.phase[j as usize] == Phase::Dust))
                    .map(|&j| bins[j as usize].saturating_sub(slack))
                    .max()
                    .unwrap_or(0);
                bins[i].max(need)
            })
            .collect()
    }

    /// Move every particle and the star by `ds` under the external field,
    /// each particle in its own kick-drift-kick sub-cycles of the star's
    /// pull. Returns true if a particle is now inside the accretion radius.
    ///
    /// The star's reaction is exact: each particle sums the impulse per
    /// unit mass the star gave it (`j`) and its time integral over the tick
    /// (`k`), and the star receives `-sum m j / M` in velocity and
    /// `v0 ds - sum m k / M` in position. Total linear momentum and the
    /// centre-of-mass motion are then conserved to round-off whatever the
    /// particles' sub-cycles (which sample the star on the predicted path
    /// `x0 + v0 t + a0 t^2 / 2`). The sums run over fixed chunks in index
    /// order, so they do not depend on the thread count.
    fn drift_block(&mut self, ds: f64) -> bool {
        let ext = self.external_field();
        if !ext.any() {
            let p = &mut self.particles;
            crate::integrator::leapfrog::drift(&mut p.pos, &p.vel, ds, &self.domain);
            return false;
        }
        // the star's path during the tick, as the particles see it
        let (xs0, vs0, as0, gm) = match self.star {
            Some(s) if !s.fixed => (s.pos, s.vel, self.star_acceleration(), s.mass),
            Some(s) => (s.pos, Vec3::zeros(), Vec3::zeros(), s.mass),
            None => (Vec3::zeros(), Vec3::zeros(), Vec3::zeros(), 0.0),
        };
        // a particle that enters the accretion sphere during its sub-cycles
        // stops there (and is accreted at the tick's end): integrated on
        // through pericentre with the sub-step of its starting radius, a
        // grain plunging from a few AU (small grains lose their angular
        // momentum to the gas of a kernel that spans the star) came out
        // with thousands of km/s
        let r_acc2 = self
            .star
            .map_or(0.0, |s| s.accretion_radius * s.accretion_radius);
        let with_star = ext.star.is_some();
        // the fields that do not come from the star
        let rest = ExternalField { star: None, ..ext };
        let rest_any = rest.any();
        let factor = self.params.star_dt_factor;
        let domain = self.domain;
        let periodic = domain.any_periodic();
        // passive dust: test particles, whose impulses the star does not take
        let passive = self.params.dust_mode == super::DustMode::Passive;
        let p = &mut self.particles;
        let parts: Vec<(Vec3, Vec3)> = p
            .pos
            .par_chunks_mut(DRIFT_CHUNK)
            .zip(p.vel.par_chunks_mut(DRIFT_CHUNK))
            .zip(p.acc_ext.par_chunks_mut(DRIFT_CHUNK))
            .zip(p.phase.par_chunks(DRIFT_CHUNK))
            .zip(p.mass.par_chunks(DRIFT_CHUNK))
            .map(|((((xs, vs), acs), phs), ms)| {
                // sum of m j and of m k over the chunk, in index order
                let (mut mj, mut mk) = (Vec3::zeros(), Vec3::zeros());
                for ((((x, v), a), &ph), &m) in xs.iter_mut().zip(vs).zip(acs).zip(phs).zip(ms) {
                    // sub-steps of at most star_dt_factor / Omega_K at the
                    // current radius: the remainder of the tick split evenly,
                    // re-split as the radius changes (a circular orbit keeps
                    // ceil(ds / dt_k) equal sub-steps; a plunging one shortens
                    // them towards pericentre)
                    let mut t = 0.0;
                    let mut left = ds;
                    // the star's part of the stored acceleration
                    let mut a_s = if rest_any { *a - rest.at(*x, ph) } else { *a };
                    let (mut j, mut k) = (Vec3::zeros(), Vec3::zeros());
                    let mut steps = 0u32;
                    while left > 0.0 {
                        let n_left = if with_star {
                            let xs = xs0 + vs0 * t + as0 * (0.5 * t * t);
                            let dt_k = timestep::kepler_dt(factor, (*x - xs).norm(), gm);
                            (left / dt_k).ceil().clamp(1.0, 1e6)
                        } else {
                            1.0
                        };
                        let sub = if n_left <= 1.0 { left } else { left / n_left };
                        steps += 1;
                        *v += *a * (0.5 * sub);
                        j += a_s * (0.5 * sub);
                        k += j * sub;
                        *x += *v * sub;
                        if periodic {
                            *x = domain.wrap(*x);
                        }
                        t = if n_left <= 1.0 { ds } else { t + sub };
                        left = if n_left <= 1.0 { 0.0 } else { ds - t };
                        let xs = xs0 + vs0 * t + as0 * (0.5 * t * t);
                        if with_star && r_acc2 > 0.0 && (*x - xs).norm_squared() < r_acc2 {
                            // v and j carry the same kicks: the star's
                            // reaction and the accreted momentum agree
                            break;
                        }
                        let a_r = if rest_any {
                            rest.at(*x, ph)
                        } else {
                            Vec3::zeros()
                        };
                        a_s = if with_star {
                            crate::physics::gravity::point_mass_acceleration(*x - xs, gm)
                        } else {
                            Vec3::zeros()
                        };
                        *a = a_s + a_r;
                        *v += *a * (0.5 * sub);
                        j += a_s * (0.5 * sub);
                        if steps >= 10_000_000 {
                            break;
                        }
                    }
                    if !(passive && ph == Phase::Dust) {
                        mj += j * m;
                        mk += k * m;
                    }
                }
                (mj, mk)
            })
            .collect();
        let Some(s) = self.star.as_mut() else {
            return false;
        };
        if !s.fixed {
            let (mj, mk) = parts
                .iter()
                .fold((Vec3::zeros(), Vec3::zeros()), |(a, b), (c, d)| {
                    (a + c, b + d)
                });
            s.pos += vs0 * ds - mk / s.mass;
            s.vel -= mj / s.mass;
        }
        let (xs, r2) = (s.pos, s.accretion_radius * s.accretion_radius);
        self.particles
            .pos
            .par_iter()
            .any(|x| (x - xs).norm_squared() < r2)
    }

    /// Every particle's velocity predicted to tick `t` with the hydro
    /// acceleration of its current step, less the pairs with finer
    /// neighbours (their kicks are already in v, at their own cadence).
    fn predict_block(&mut self, t: u64, tick_dt: f64) {
        let p = &self.particles;
        let b = &self.block;
        self.vel_pred
            .par_iter_mut()
            .enumerate()
            .with_min_len(1024)
            .for_each(|(i, vp)| {
                let since = (t - b.t0[i]) as f64 - 0.5 * (b.end[i] - b.t0[i]) as f64;
                *vp = p.vel[i] + (p.acc_hydro[i] - b.acc_fine[i]) * (since * tick_dt);
            });
    }

    /// Close the steps that end at tick `t` and open the next ones; wake
    /// neighbours whose steps are now too long; then the pair kicks.
    fn close_and_open(&mut self, t: u64, total: u64, levels: u8, tick_dt: f64, bp: BlockParams) {
        let n = self.particles.len();
        let last = t == total;
        let active: Vec<bool> = self.block.end.iter().map(|&e| e == t).collect();
        let idx: Vec<usize> = (0..n).filter(|&i| active[i]).collect();
        let t0_prev = self.block.t0.clone();
        // closing half kick with the new acceleration, relaxation damping
        for &i in &idx {
            let len = (self.block.end[i] - self.block.t0[i]) as f64 * tick_dt;
            let p = &mut self.particles;
            p.vel[i] += p.acc_hydro[i] * (0.5 * len);
            if let (Some(tau), Phase::Gas) = (self.params.gas_damping_time, p.phase[i]) {
                p.vel[i] *= (-len / tau).exp();
            }
            self.damp_disk(i, len);
        }
        // the next bins: criteria, limiter against the neighbours' bins,
        // alignment to the tick
        let mut new_bin = self.block.bin.clone();
        if !last {
            for &i in &idx {
                new_bin[i] = bin_for(self.particles.dt_wanted[i], total as f64 * tick_dt, levels);
            }
            new_bin = self.limit_bins(&new_bin, Some(&active), bp);
            for &i in &idx {
                let mut k = new_bin[i];
                while k < levels && !t.is_multiple_of(1u64 << (levels - k)) {
                    k += 1;
                }
                new_bin[i] = k;
            }
        }
        let new_len = |k: u8| (1u64 << (levels - k)) as f64 * tick_dt;
        // drag: the closing half and the next opening half in one operator,
        // or, integrated, the closing increment and the next step's opening
        // against the gas at this tick (the inactive gas at its predicted
        // velocity)
        if self.drag_integrated() {
            let t_drag = std::time::Instant::now();
            // at the cycle's last tick the grains close after the pair
            // kicks (below), which complete the gas's synchronised velocity
            if !last {
                self.close_drag_integrated(Some(&idx), GasVelocities::PredictedUnless(&active));
                let p = &self.particles;
                let mut dt = vec![0.0; n];
                for &i in &idx {
                    if p.phase[i] == Phase::Dust {
                        dt[i] = new_len(new_bin[i]);
                    }
                }
                self.open_drag_integrated(&dt, GasVelocities::PredictedUnless(&active));
            }
            self.stats.drag_s += t_drag.elapsed().as_secs_f64();
        } else if let Some(dp) = self.params.drag {
            let mut dt = vec![0.0; n];
            for &i in &idx {
                if self.particles.phase[i] != Phase::Dust {
                    continue;
                }
                let len = (self.block.end[i] - self.block.t0[i]) as f64 * tick_dt;
                let closing = (len - self.block.drag_open[i]).max(0.0);
                let opening = if last { 0.0 } else { 0.5 * new_len(new_bin[i]) };
                dt[i] = closing + opening;
            }
            let p = &mut self.particles;
            let before = p.vel.clone();
            self.stats.drag_substeps = self
                .drag_pairs
                .apply_per_dust(&mut p.vel, &p.mass, &dt, &dp);
            p.record_drag(&before, &dt);
        }
        if !last {
            self.open_and_wake(t, levels, tick_dt, bp, &idx, &active, &new_bin);
        }
        let t_kicks = std::time::Instant::now();
        self.pair_kick_corrections(&PairClock {
            t,
            tick_dt,
            t0_prev: &t0_prev,
            active: &active,
            last,
        });
        self.stats.totals.pair_kicks_s += t_kicks.elapsed().as_secs_f64();
        if last && self.drag_integrated() {
            let t_drag = std::time::Instant::now();
            self.close_drag_integrated(Some(&idx), GasVelocities::PredictedUnless(&active));
            self.stats.drag_s += t_drag.elapsed().as_secs_f64();
        }
    }

    /// Open the next steps of the particles active at `t` (bins `new_bin`)
    /// and wake the inactive neighbours whose steps are now too long.
    #[allow(clippy::too_many_arguments)]
    fn open_and_wake(
        &mut self,
        t: u64,
        levels: u8,
        tick_dt: f64,
        bp: BlockParams,
        idx: &[usize],
        active: &[bool],
        new_bin: &[u8],
    ) {
        let n = self.particles.len();
        let new_len = |k: u8| (1u64 << (levels - k)) as f64 * tick_dt;
        for &i in idx {
            let len = new_len(new_bin[i]);
            let b = &mut self.block;
            b.t0[i] = t;
            b.end[i] = t + (1u64 << (levels - new_bin[i]));
            b.bin[i] = new_bin[i];
            b.drag_open[i] = if self.particles.phase[i] == Phase::Dust {
                0.5 * len
            } else {
                0.0
            };
            let p = &mut self.particles;
            p.vel[i] += p.acc_hydro[i] * (0.5 * len);
        }
        // wake inactive neighbours whose step is too long for the new bins:
        // the bin each needs, the largest over its active neighbours (a
        // maximum, so partial maxima over chunks of the active particles,
        // combined in any order, give the same bins)
        let passive = self.params.dust_mode == super::DustMode::Passive;
        let (p, lists) = (&self.particles, &self.lists);
        let need = idx
            .par_chunks(64)
            .with_min_len(16)
            .fold(
                || vec![0u8; n],
                |mut need, chunk| {
                    for &i in chunk {
                        // passive dust wakes nothing (a grain's bin follows its gas)
                        if passive && p.phase[i] == Phase::Dust {
                            continue;
                        }
                        for &j in lists.of(i) {
                            let j = j as usize;
                            if active[j] {
                                continue;
                            }
                            let slack = if p.phase[j] == Phase::Dust {
                                bp.dust_limiter_bins
                            } else {
                                bp.limiter_bins
                            };
                            need[j] = need[j].max(new_bin[i].saturating_sub(slack));
                        }
                    }
                    need
                },
            )
            .reduce(
                || vec![0u8; n],
                |mut a, b| {
                    a.iter_mut().zip(&b).for_each(|(x, &y)| *x = (*x).max(y));
                    a
                },
            );
        let end_before = self.block.end.clone();
        let b = &self.block;
        // the woken, ascending, with their new ends
        let woken_ends: Vec<(usize, u64)> = (0..n)
            .into_par_iter()
            .with_min_len(4096)
            .filter_map(|j| {
                if active[j] || need[j] <= b.bin[j] {
                    return None;
                }
                let step = 1u64 << (levels - need[j]);
                let e = (t / step + 1) * step;
                (e < b.end[j]).then_some((j, e))
            })
            .collect();
        let mut woken = Vec::with_capacity(woken_ends.len());
        for (j, e) in woken_ends {
            woken.push(j);
            let b = &mut self.block;
            b.end[j] = e;
            b.bin[j] = need[j];
        }
        self.stats.woken += woken.len() as u64;
        if let Some(t) = &mut self.tally {
            for &j in &woken {
                super::UpdateTally::add(&mut t.woken, self.particles.id[j]);
            }
        }
        // the pairs the woken particles had opened with inactive neighbours
        self.wake_pairs(&woken, &end_before, active, tick_dt);
    }
}
