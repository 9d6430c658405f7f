//! The density pass: each active particle's neighbour list, its smoothing
//! length from the number density (Newton-Raphson with a bisection
//! fallback, or the paper's floor at H) and its density sums.
//!
//! The tree is walked once per leaf; each active particle of the leaf
//! filters the leaf's candidates into its own neighbour list (kept for the
//! force and drag passes), gas before dust, and solves for h over it.
//! Results land by particle index, and each depends only on that
//! particle's own candidates (in tree order), so the outcome is
//! independent of the thread count.

use super::{DustMode, HFrom, RunError, Simulation, K};
use crate::kernel::Kernel;
use crate::neighbours::{lists, KdTree, LeafCandidates, NeighbourLists};
use crate::particles::Phase;
use crate::physics::{density, gravity};
use rayon::prelude::*;

/// Outcome of one particle's h solve: (h, sums, Omega) or its id.
type HSolve = Result<(f64, density::DensitySums, f64), u64>;

/// One leaf's share of the density pass.
struct LeafDensity {
    /// The active particles' solves, by particle index (ascending).
    solves: Vec<(usize, HSolve)>,
    /// The active particles whose h grew by more than the lists' margin.
    grown: Vec<usize>,
    /// Neighbour-list length of each particle of the leaf.
    counts: Vec<u32>,
    /// The lists, concatenated.
    flat: Vec<u32>,
    /// Largest h_new / h_old in the leaf.
    max_growth: f64,
    /// Sum over the leaf's active particles of their candidate counts.
    candidates: u64,
}

impl Simulation {
    /// Newton-Raphson (with a bisection fallback) for particle i's h, given
    /// the candidates `cand` (index, distance) complete within `radius`.
    fn solve_h(
        &self,
        i: usize,
        tree: &KdTree,
        cand: &mut Vec<(u32, f64)>,
        mut radius: f64,
    ) -> HSolve {
        let p = &self.particles;
        let (eta, tol, grad_h) = (self.params.eta, self.params.h_tolerance, self.params.grad_h);
        let all_phases = self.params.h_from == HFrom::AllPhases;
        let sq = K::SUPPORT_Q;
        let xi = p.pos[i];
        let phase_i = p.phase[i];
        let species_i = self.species_of(i);
        let mut h = p.h[i];
        let (mut lo, mut hi) = (0.0f64, f64::INFINITY);
        for _ in 0..200 {
            if sq * h > radius {
                radius = 1.25 * sq * h;
                cand.clear();
                tree.for_each_within(xi, radius, |j, _, r2| cand.push((j as u32, r2.sqrt())));
            }
            let mut s = density::DensitySums::default();
            let hinv = 1.0 / h;
            // no test on the support: beyond it the kernel adds exact zeros
            for &(j, r) in cand.iter() {
                self.add_neighbour(&mut s, phase_i, species_i, j as usize, r, hinv, all_phases);
            }
            // keep a bracket of the root: g < 0 below it, g > 0 above
            if s.number_density < density::target_number_density(eta, h) {
                lo = lo.max(h);
            } else {
                hi = hi.min(h);
            }
            let mut h_new = density::newton_h_step(h, &s, eta);
            if ((h_new - h) / h).abs() >= tol && !(h_new > lo && h_new < hi) {
                // Newton left the bracket: bisect (geometrically)
                h_new = match (lo > 0.0, hi.is_finite()) {
                    (true, true) => (lo * hi).sqrt(),
                    (false, true) => 0.5 * hi,
                    _ => 2.0 * lo,
                };
            }
            if ((h_new - h) / h).abs() < tol {
                let omega = if grad_h {
                    density::grad_h_omega(h, &s)
                } else {
                    1.0
                };
                return Ok((h, s, omega));
            }
            h = h_new;
        }
        Err(p.id[i])
    }

    /// Density sums of particle i at a fixed h (the h floor), Omega = 1,
    /// over `cand` (index, distance) when it is complete within `radius`
    /// and that covers the support, else over a tree walk.
    fn sums_at(
        &self,
        i: usize,
        tree: &KdTree,
        h: f64,
        cand: &[(u32, f64)],
        radius: f64,
    ) -> (f64, density::DensitySums, f64) {
        let p = &self.particles;
        let all_phases = self.params.h_from == HFrom::AllPhases;
        let phase_i = p.phase[i];
        let species_i = self.species_of(i);
        let mut s = density::DensitySums::default();
        let hinv = 1.0 / h;
        if K::SUPPORT_Q * h <= radius {
            for &(j, r) in cand {
                self.add_neighbour(&mut s, phase_i, species_i, j as usize, r, hinv, all_phases);
            }
        } else {
            tree.for_each_within(p.pos[i], K::SUPPORT_Q * h, |j, _, r2| {
                self.add_neighbour(&mut s, phase_i, species_i, j, r2.sqrt(), hinv, all_phases);
            });
        }
        (h, s, 1.0)
    }

    /// The species key of particle i in its density sums: with passive
    /// dust, or `dust_density: per_species`, a grain counts only the grains
    /// of its own size (so that species sharing one gas do not set each
    /// other's h); 0 otherwise (the phase).
    #[inline]
    pub(super) fn species_of(&self, i: usize) -> f64 {
        let p = &self.particles;
        let per_species = self.params.dust_mode == DustMode::Passive
            || self.params.dust_density == super::DustDensity::PerSpecies;
        if per_species && p.phase[i] == Phase::Dust {
            p.grain_size[i]
        } else {
            0.0
        }
    }

    /// Add neighbour j at distance r to the density sums (smoothing length
    /// `1/hinv`) of a particle of phase `phase_i`. Beyond the support every
    /// term is zero and the neighbour is not counted.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the hot loop's state, unpacked
    fn add_neighbour(
        &self,
        s: &mut density::DensitySums,
        phase_i: Phase,
        species_i: f64,
        j: usize,
        r: f64,
        hinv: f64,
        all_phases: bool,
    ) {
        let p = &self.particles;
        let w = K::w_hinv(r, hinv);
        // passive dust: a grain's own phase is its species (grain size)
        let same = p.phase[j] == phase_i && (species_i == 0.0 || p.grain_size[j] == species_i);
        if all_phases || same {
            s.number_density += w;
            s.dn_dh += K::dw_dh_hinv(r, hinv);
            s.neighbours += (r * hinv < K::SUPPORT_Q) as u32;
        }
        if same {
            s.rho += p.mass[j] * w;
        } else {
            s.rho_other += p.mass[j] * w;
            if p.phase[j] == Phase::Dust {
                s.dust_volume += p.mass[j] * w / p.grain_density[j];
            }
        }
    }

    pub(super) fn density_pass(
        &mut self,
        tree: &KdTree,
        active: Option<&[bool]>,
    ) -> Result<(), RunError> {
        let p = &self.particles;
        let domain = self.domain;
        let eta = self.params.eta;
        let sq = K::SUPPORT_Q;
        let leaves = tree.leaves();
        // the paper's h_code = max(H, h): (star position, GM) when enabled
        let floor = match (self.params.h_floor_scale_height, self.star) {
            (true, Some(st)) => Some((st.pos, st.mass)),
            _ => None,
        };
        // One tree walk per leaf; each particle of the leaf filters the
        // shared candidates into its own neighbour list (kept for the force
        // and drag passes) and solves for h over it. Results land by
        // particle index, and each depends only on that particle's own
        // candidates (in tree order), so the outcome is independent of the
        // thread count.
        let list_q = lists::MARGIN * sq;
        let periodic = domain.any_periodic();
        let per_leaf: Vec<LeafDensity> = leaves
            .par_iter()
            .map_init(
                || {
                    (
                        Vec::<u32>::new(),
                        Vec::<(u32, f64)>::new(),
                        LeafCandidates::default(),
                    )
                },
                |(leaf_cand, cand, lc), &(node, start, end)| {
                    let is_active = |i: usize| active.is_none_or(|a| a[i]);
                    let mut out = LeafDensity {
                        solves: Vec::new(),
                        grown: Vec::new(),
                        counts: Vec::with_capacity(end - start),
                        flat: Vec::new(),
                        max_growth: 0.0,
                        candidates: 0,
                    };
                    if !(start..end).any(is_active) {
                        out.counts.resize(end - start, 0);
                        return out;
                    }
                    tree.leaf_candidates_symmetric(node, list_q, leaf_cand);
                    lc.load(leaf_cand, &p.pos, &p.h);
                    out.flat.reserve((end - start) * 96);
                    for i in start..end {
                        if !is_active(i) {
                            out.counts.push(0);
                            continue;
                        }
                        out.candidates += leaf_cand.len() as u64;
                        let xi = p.pos[i];
                        let hi = p.h[i];
                        lc.select(xi, hi, list_q, periodic.then_some(&domain));
                        // gas before dust (stable), so that the phase tests
                        // in the density and force loops predict
                        cand.clear();
                        for gas_pass in [true, false] {
                            for &(k, r2) in &lc.selected {
                                let j = leaf_cand[k as usize];
                                if (p.phase[j as usize] == Phase::Gas) == gas_pass
                                    && (gas_pass || self.pair_acts(i, j as usize))
                                {
                                    cand.push((j, r2.sqrt()));
                                }
                            }
                        }
                        let before = out.flat.len();
                        out.flat.extend(cand.iter().map(|&(j, _)| j));
                        out.counts.push((out.flat.len() - before) as u32);
                        // the paper's floor h >= H = c_s / Omega_K: g(h) = h -
                        // eta n(h)^(-1/3) rises with h, so the solution lies
                        // below H exactly when g(H) >= 0; then h = H without
                        // a Newton solve (most of the disk, once dust is in)
                        let h_min = floor.map(|(xs, gm)| {
                            let d = xi - xs;
                            let big_r = (d[0] * d[0] + d[1] * d[1]).sqrt();
                            self.eos.sound_speed(&xi) / gravity::kepler_omega(big_r, gm)
                        });
                        let floored = h_min.and_then(|h_min| {
                            let r = self.sums_at(i, tree, h_min, cand, list_q * hi);
                            (r.1.number_density >= density::target_number_density(eta, h_min))
                                .then_some(r)
                        });
                        let r = match floored {
                            Some(r) => Ok(r),
                            None => self.solve_h(i, tree, cand, list_q * hi),
                        };
                        if let Ok((h, _, _)) = r {
                            out.max_growth = out.max_growth.max(h / hi);
                            if h > lists::MARGIN * hi {
                                out.grown.push(i);
                            }
                        }
                        out.solves.push((i, r));
                    }
                    out
                },
            )
            .collect();
        let chunks: Vec<(&[u32], &[u32])> = per_leaf
            .iter()
            .map(|l| (l.counts.as_slice(), l.flat.as_slice()))
            .collect();
        let mut lists = NeighbourLists::from_chunks(&chunks);
        lists.max_growth = per_leaf.iter().map(|l| l.max_growth).fold(0.0, f64::max);
        let candidates: u64 = per_leaf.iter().map(|l| l.candidates).sum();
        let entries = lists.entries() as f64;
        self.lists = lists;
        self.grown.clear();
        self.grown
            .extend(per_leaf.iter().flat_map(|l| l.grown.iter().copied()));
        let mut nsum = 0u64;
        let mut n_active = 0u64;
        let passive = self.params.dust_mode == DustMode::Passive;
        for (i, r) in per_leaf.into_iter().flat_map(|l| l.solves) {
            n_active += 1;
            match r {
                Ok((h, s, omega)) => {
                    let pt = &mut self.particles;
                    pt.h[i] = h;
                    pt.rho[i] = s.rho;
                    pt.rho_other[i] = s.rho_other;
                    pt.volume_fraction[i] = match (pt.phase[i], passive) {
                        // test particles: point grains the gas does not see
                        (Phase::Gas, true) => 1.0,
                        (Phase::Dust, true) => 0.0,
                        (Phase::Gas, false) => 1.0 - s.dust_volume,
                        (Phase::Dust, false) => s.rho / pt.grain_density[i],
                    };
                    pt.number_density[i] = s.number_density;
                    pt.omega[i] = omega;
                    nsum += s.neighbours as u64;
                }
                Err(id) => {
                    return Err(RunError::HNotConverged {
                        particle_id: id,
                        step: self.step,
                    })
                }
            }
        }
        self.stats.mean_neighbours = nsum as f64 / n_active.max(1) as f64;
        self.stats.candidates_per_entry = candidates as f64 / entries.max(1.0);
        self.stats.updates += n_active;
        Ok(())
    }
}
