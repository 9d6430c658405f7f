//! Pair kicks: the block timesteps' hydrodynamic kicks made pairwise
//! symmetric, so that linear and angular momentum are conserved to
//! round-off whatever the bins.
//!
//! With one step per particle, particle i kicks itself with its whole
//! acceleration over its own step, and a neighbour j in another bin kicks
//! itself with the reaction over a different step: the pair's impulses do
//! not cancel. Here every pair (i, j) is integrated with the *pair's* step,
//! the finer of the two: it is due at every tick where i or j is active,
//! and at each due tick both receive the pair force over the same weight
//!
//! `w_ij = (P_ij + Q_ij) / 2`, `P_ij = t - max(t0_i, t0_j)` (since the pair
//! was last due), `Q_ij = min(end_i, end_j) - t` (until it is due next),
//!
//! the kick-drift-kick of the pair. An active particle's own kick
//! `a_i (P_i + Q_i) / 2` (its step's closing and opening halves, as the
//! global step performs them) is kept, and the correction
//! `sum_j a_ij (w_ij - (P_i + Q_i)/2)` added; it vanishes for neighbours in
//! the same bin, so with one bin the block cycle is still the global step
//! bit for bit. An inactive particle receives `sum_j a_ij w_ij` from its
//! active neighbours j. Every sum is a gather over the particle's own pairs
//! (the active particles' exact symmetric lists, and their transpose for
//! the inactive ones), so the result does not depend on the thread count.
//!
//! When a step is cut short (a particle woken by the limiter), the pairs it
//! had opened with inactive neighbours are due earlier than their opening
//! kick assumed: both particles of each such pair receive the difference at
//! once, with the pair force at the waking tick ([`Simulation::wake_pairs`]).

use super::Simulation;
use crate::kernel::Kernel;
use crate::particles::Vec3;
use rayon::prelude::*;

/// The ticks of one block tick's pair weights.
pub(crate) struct PairClock<'a> {
    /// The tick.
    pub t: u64,
    /// Code time per tick.
    pub tick_dt: f64,
    /// Each particle's step start before this tick reopened it.
    pub t0_prev: &'a [u64],
    /// Active at this tick.
    pub active: &'a [bool],
    /// The cycle's last tick: nothing opens.
    pub last: bool,
}

impl PairClock<'_> {
    /// Twice the pair weight, in ticks; `end`: each particle's step end
    /// after this tick's reopening and waking.
    #[inline]
    fn pair2(&self, end: &[u64], i: usize, j: usize) -> u64 {
        let p = self.t - self.t0_prev[i].max(self.t0_prev[j]);
        let q = if self.last {
            0
        } else {
            end[i].min(end[j]) - self.t
        };
        p + q
    }

    /// Twice an active particle's own weight, in ticks.
    #[inline]
    fn own2(&self, end: &[u64], i: usize) -> u64 {
        let p = self.t - self.t0_prev[i];
        let q = if self.last { 0 } else { end[i] - self.t };
        p + q
    }
}

impl Simulation {
    /// Add the pair-kick corrections of tick `clock.t` to the velocities
    /// (see the module documentation). Needs the exact symmetric lists of
    /// every active particle and the force pass's state (positions,
    /// predicted velocities, [`super::force::ForcePrep`]) of this tick.
    pub(super) fn pair_kick_corrections(&mut self, clock: &PairClock) {
        let n = self.particles.len();
        let active = clock.active;
        // the transpose of the active lists: each inactive particle's active
        // partners, in the order of a serial sweep (deterministic)
        let mut count = vec![0u32; n + 1];
        for l in (0..n).filter(|&l| active[l]) {
            for &k in self.lists.of(l) {
                if !active[k as usize] {
                    count[k as usize + 1] += 1;
                }
            }
        }
        let mut start = vec![0usize; n + 1];
        for k in 0..n {
            start[k + 1] = start[k] + count[k + 1] as usize;
        }
        let mut fill = start.clone();
        let mut partners = vec![0u32; start[n]];
        for l in (0..n).filter(|&l| active[l]) {
            for &k in self.lists.of(l) {
                let k = k as usize;
                if !active[k] {
                    partners[fill[k]] = l as u32;
                    fill[k] += 1;
                }
            }
        }
        let pf = self.pair_force();
        let lists = &self.lists;
        let end = &self.block.end;
        let half_dt = 0.5 * clock.tick_dt;
        // the particles with a correction: the active ones and the inactive
        // ones with an active partner, ascending
        let touched: Vec<usize> = (0..n)
            .into_par_iter()
            .with_min_len(4096)
            .filter(|&k| active[k] || start[k + 1] > start[k])
            .collect();
        // per particle: the velocity correction and, for an active one that
        // opens a step, the acceleration from the pairs due before its end
        // (the pair term of k with k's values hoisted: `PairForce::acc`)
        let acc = |a: &Option<super::force::PairI>, l: usize| -> Vec3 {
            match a.as_ref().and_then(|a| pf.term(a, l)) {
                Some((dx, f, _)) => Vec3::new(f * dx[0], f * dx[1], f * dx[2]),
                None => Vec3::zeros(),
            }
        };
        let dv: Vec<(Vec3, Vec3)> = touched
            .par_iter()
            .with_min_len(64)
            .map(|&k| {
                let (mut s, mut fine) = (Vec3::zeros(), Vec3::zeros());
                let a = pf.particle(k);
                if active[k] {
                    let own = clock.own2(end, k) as i64;
                    for &l in lists.of(k) {
                        let l = l as usize;
                        let c = clock.pair2(end, k, l) as i64 - own;
                        let finer = !clock.last && end[l] < end[k];
                        if c != 0 || finer {
                            let a = acc(&a, l);
                            s += a * (c as f64 * half_dt);
                            if finer {
                                fine += a;
                            }
                        }
                    }
                } else {
                    for &l in &partners[start[k]..start[k + 1]] {
                        let c = clock.pair2(end, k, l as usize);
                        s += acc(&a, l as usize) * (c as f64 * half_dt);
                    }
                }
                (s, fine)
            })
            .collect();
        let v = &mut self.particles.vel;
        let with_fine = !self.block.acc_fine.is_empty();
        for (&k, (d, f)) in touched.iter().zip(&dv) {
            if *d != Vec3::zeros() {
                v[k] += d
            }
            if with_fine && active[k] {
                self.block.acc_fine[k] = *f;
            }
        }
    }

    /// The particles `woken` (inactive, in index order) have had their step
    /// ends moved earlier at this tick (`end_before`: every end before).
    /// Each pair (j, l) of inactive particles with j or l woken is due at
    /// `min(end_j, end_l)` instead of the `min` of the old ends; both
    /// receive the pair force at this tick over half the difference (once
    /// per pair). Pairs with active particles are left to
    /// [`Self::pair_kick_corrections`], which sees the new ends. The pairs
    /// are found and their kicks computed in parallel, one woken particle
    /// per work unit; the kicks are then applied in index order.
    pub(super) fn wake_pairs(
        &mut self,
        woken: &[usize],
        end_before: &[u64],
        active: &[bool],
        tick_dt: f64,
    ) {
        if woken.is_empty() {
            return;
        }
        let Some(tree) = self.tree.as_ref() else {
            return;
        };
        let pf = self.pair_force();
        let end = &self.block.end;
        let p = &self.particles;
        let is_woken = |l: usize| end[l] != end_before[l];
        let kicks: Vec<Vec<(usize, usize, Vec3, Vec3)>> = woken
            .par_iter()
            .with_min_len(8)
            .map(|&j| {
                let mut out = Vec::new();
                tree.for_each_symmetric(p.pos[j], p.h[j], super::K::SUPPORT_Q, |l, _, _| {
                    // a pair of two woken particles once, from its lower index
                    if l == j || active[l] || (is_woken(l) && l < j) {
                        return;
                    }
                    let d = end[j].min(end[l]) as i64 - end_before[j].min(end_before[l]) as i64;
                    if d == 0 {
                        return;
                    }
                    let w = 0.5 * d as f64 * tick_dt;
                    out.push((j, l, pf.acc(j, l) * w, pf.acc(l, j) * w));
                });
                out
            })
            .collect();
        let v = &mut self.particles.vel;
        for (j, l, dj, dl) in kicks.into_iter().flatten() {
            v[j] += dj;
            v[l] += dl;
        }
    }
}
