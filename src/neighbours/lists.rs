//! Per-particle neighbour lists, built once per force evaluation.
//!
//! The density pass walks the tree once per leaf and filters the leaf's
//! candidates per particle; each particle keeps every j with
//! `|r_ij| < LIST_Q max(h_i, h_j)` at the smoothing lengths the pass started
//! from, `LIST_Q = MARGIN * support`. The force and drag passes then loop over
//! these lists instead of walking the tree again. The lists stay exact for the
//! symmetric force condition `|r_ij| < support max(h_i, h_j)` at the new
//! smoothing lengths as long as no h grew by more than `MARGIN`
//! ([`NeighbourLists::covers`]); otherwise the caller walks the tree.

use crate::domain::Domain;
use crate::neighbours::{KdTree, LeafCandidates};
use crate::particles::Vec3;
use crate::slices::split_by_lengths;
use rayon::prelude::*;

/// Relative growth of h a list tolerates (10%).
pub const MARGIN: f64 = 1.1;

/// Flattened lists: particle i's neighbours are `list[start[i]..start[i + 1]]`.
#[derive(Debug, Clone, Default)]
pub struct NeighbourLists {
    start: Vec<usize>,
    list: Vec<u32>,
    /// Largest h_new / h_old of the pass that built the lists.
    pub max_growth: f64,
    /// True if each list is exactly the symmetric neighbour set (other
    /// than the particle itself) at the current positions and h.
    pub exact: bool,
}

impl NeighbourLists {
    /// Lists from per-particle chunks given in particle order: `counts[k]`
    /// entries of `flat` belong to the chunk's k-th particle. The offsets
    /// are summed in chunk order, then the chunks are copied into place in
    /// parallel (each into its own slice, so the result does not depend
    /// on the threads).
    pub fn from_chunks(chunks: &[(&[u32], &[u32])]) -> Self {
        let n: usize = chunks.iter().map(|(c, _)| c.len()).sum();
        let total: usize = chunks.iter().map(|(_, f)| f.len()).sum();
        let mut start = vec![0usize; n + 1];
        let mut list = vec![0u32; total];
        // each chunk's slice of `start[1..]` and of `list`
        let s_parts = split_by_lengths(&mut start[1..], chunks.iter().map(|(c, _)| c.len()));
        let l_parts = split_by_lengths(&mut list, chunks.iter().map(|(_, f)| f.len()));
        let offsets = chunks.iter().scan(0usize, |at, (_, f)| {
            let here = *at;
            *at += f.len();
            Some(here)
        });
        let work: Vec<_> = chunks
            .iter()
            .zip(s_parts)
            .zip(l_parts)
            .zip(offsets)
            .map(|(((&(counts, flat), s_here), l_here), offset)| {
                (counts, flat, s_here, l_here, offset)
            })
            .collect();
        work.into_par_iter()
            .with_min_len(16)
            .for_each(|(counts, flat, s_here, l_here, offset)| {
                l_here.copy_from_slice(flat);
                let mut at = offset;
                for (s, &c) in s_here.iter_mut().zip(counts) {
                    at += c as usize;
                    *s = at;
                }
            });
        NeighbourLists {
            start,
            list,
            max_growth: 0.0,
            exact: false,
        }
    }

    /// Lists built per particle in fixed chunks, in parallel: `fill(i, out)`
    /// appends particle i's list to `out`; `capacity(a, b)` sizes the
    /// chunk of particles a..b. A gather: independent of the threads.
    fn gather(
        n: usize,
        capacity: impl Fn(usize, usize) -> usize + Sync,
        fill: impl Fn(usize, &mut Vec<u32>) + Sync,
    ) -> Self {
        const CHUNK: usize = 1024;
        let parts: Vec<(Vec<u32>, Vec<u32>)> = (0..n.div_ceil(CHUNK))
            .into_par_iter()
            .map(|c| {
                let (a, b) = (c * CHUNK, ((c + 1) * CHUNK).min(n));
                let mut counts = Vec::with_capacity(b - a);
                let mut flat = Vec::with_capacity(capacity(a, b));
                for i in a..b {
                    let before = flat.len();
                    fill(i, &mut flat);
                    counts.push((flat.len() - before) as u32);
                }
                (counts, flat)
            })
            .collect();
        let chunks: Vec<(&[u32], &[u32])> = parts
            .iter()
            .map(|(c, f)| (c.as_slice(), f.as_slice()))
            .collect();
        Self::from_chunks(&chunks)
    }

    /// Number of particles with a list.
    pub fn len(&self) -> usize {
        self.start.len().saturating_sub(1)
    }

    /// True if no particle has a list.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Particle i's list.
    #[inline]
    pub fn of(&self, i: usize) -> &[u32] {
        &self.list[self.start[i]..self.start[i + 1]]
    }

    /// Total entries (sum of list lengths).
    pub fn entries(&self) -> usize {
        self.list.len()
    }

    /// True if the lists hold every symmetric neighbour at the new h.
    pub fn covers(&self) -> bool {
        self.max_growth <= MARGIN
    }

    /// The exact symmetric lists at the current smoothing lengths: each
    /// particle keeps the j (other than itself) with
    /// `|r_ij| < support max(h_i, h_j)`, in the same order. Only valid when
    /// [`Self::covers`]; a gather per particle, so independent of the threads.
    pub fn compact(&self, pos: &[Vec3], h: &[f64], support: f64, domain: &Domain) -> Self {
        let periodic = domain.any_periodic().then_some(domain);
        let mut out = Self::gather(
            self.len(),
            |a, b| self.start[b] - self.start[a],
            |i, flat| {
                flat.extend(
                    self.of(i)
                        .iter()
                        .filter(|&&j| within(pos, h, support, periodic, i, j as usize)),
                )
            },
        );
        out.max_growth = 1.0;
        out.exact = true;
        out
    }

    /// The exact symmetric lists at the current smoothing lengths when the
    /// particles in `grown` (ascending, each with h grown by more than
    /// [`MARGIN`] since the lists were built) outgrew them. A grown
    /// particle's list is walked from `tree` (which holds the new h). Every
    /// other particle with a list (marked in `active`, all for `None`)
    /// keeps its compacted list without the grown particles, followed by
    /// the grown particles whose walk reached it, in ascending order: the
    /// pair condition is symmetric, so those are exactly the grown j with
    /// `|r_ij| < support max(h_i, h_j)`, and each pair appears in both
    /// lists or in neither. A pair of two particles that did not grow
    /// satisfies the condition [`Self::compact`] relies on. Costs one tree
    /// walk per grown particle, where [`Self::symmetric_of`] walks for
    /// every active one; independent of the threads.
    #[allow(clippy::too_many_arguments)] // the state of one pass, read only
    pub fn compact_patched(
        &self,
        tree: &KdTree,
        pos: &[Vec3],
        h: &[f64],
        support: f64,
        domain: &Domain,
        active: Option<&[bool]>,
        grown: &[usize],
    ) -> Self {
        let n = self.len();
        let periodic = domain.any_periodic().then_some(domain);
        let listed = |i: usize| active.is_none_or(|o| o[i]);
        let mut is_grown = vec![false; n];
        for &g in grown {
            is_grown[g] = true;
        }
        let walks: Vec<Vec<u32>> = grown
            .par_iter()
            .map(|&g| {
                let mut v = Vec::new();
                tree.for_each_symmetric(pos[g], h[g], support, |j, _, _| {
                    if j != g {
                        v.push(j as u32)
                    }
                });
                v
            })
            .collect();
        // the grown particles each other particle joins, ascending (CSR)
        let mut extra_start = vec![0usize; n + 1];
        for w in &walks {
            for &j in w {
                let ju = j as usize;
                if !is_grown[ju] && listed(ju) {
                    extra_start[ju + 1] += 1;
                }
            }
        }
        for i in 0..n {
            extra_start[i + 1] += extra_start[i];
        }
        let mut extra = vec![0u32; extra_start[n]];
        let mut fill = extra_start.clone();
        for (&g, w) in grown.iter().zip(&walks) {
            for &j in w {
                let ju = j as usize;
                if !is_grown[ju] && listed(ju) {
                    extra[fill[ju]] = g as u32;
                    fill[ju] += 1;
                }
            }
        }
        let walk_of: Vec<usize> = {
            let mut w = vec![usize::MAX; n];
            for (k, &g) in grown.iter().enumerate() {
                w[g] = k;
            }
            w
        };
        let mut out = Self::gather(
            n,
            |a, b| self.start[b] - self.start[a],
            |i, flat| {
                if !listed(i) {
                    return;
                }
                if is_grown[i] {
                    flat.extend_from_slice(&walks[walk_of[i]]);
                    return;
                }
                flat.extend(self.of(i).iter().filter(|&&j| {
                    !is_grown[j as usize] && within(pos, h, support, periodic, i, j as usize)
                }));
                flat.extend_from_slice(&extra[extra_start[i]..extra_start[i + 1]]);
            },
        );
        out.max_growth = 1.0;
        out.exact = true;
        out
    }

    /// The lists with only the entries j of particle i for which
    /// `keep(i, j)`, in the same order (passive dust: the pairs that do
    /// nothing are dropped). A gather per particle.
    pub fn retain_pairs(&self, keep: impl Fn(usize, usize) -> bool + Sync) -> Self {
        let mut out = Self::gather(
            self.len(),
            |a, b| self.start[b] - self.start[a],
            |i, flat| flat.extend(self.of(i).iter().filter(|&&j| keep(i, j as usize))),
        );
        out.max_growth = self.max_growth;
        out.exact = self.exact;
        out
    }

    /// The exact symmetric neighbour sets of every particle from a tree
    /// over the current positions and h (each list in the tree's visit
    /// order).
    pub fn symmetric(tree: &KdTree, pos: &[Vec3], h: &[f64], support: f64) -> Self {
        Self::symmetric_of(tree, pos, h, support, None)
    }

    /// As [`Self::symmetric`], for the particles marked in `only` (all for
    /// `None`); the others get empty lists.
    pub fn symmetric_of(
        tree: &KdTree,
        pos: &[Vec3],
        h: &[f64],
        support: f64,
        only: Option<&[bool]>,
    ) -> Self {
        // one walk per leaf for its candidates; each particle of the leaf
        // keeps those within support max(h_i, h_j), in candidate order
        let domain = tree.domain();
        let periodic = domain.any_periodic().then_some(&domain);
        let order = tree.order();
        let leaves = tree.leaves();
        // per leaf: (particle, offset, length) of each member's list in
        // the leaf's flat array
        type LeafLists = (Vec<(u32, u32, u32)>, Vec<u32>);
        let per_leaf: Vec<LeafLists> = leaves
            .par_iter()
            .map_init(
                || (Vec::<u32>::new(), LeafCandidates::default()),
                |(cand, lc), &(node, start, end)| {
                    let members = order[start..end].iter().map(|&i| i as usize);
                    let (mut index, mut flat) = (Vec::new(), Vec::new());
                    if !members.clone().any(|i| only.is_none_or(|o| o[i])) {
                        return (index, flat);
                    }
                    tree.leaf_candidates_symmetric(node, support, cand);
                    lc.load(cand, pos, h);
                    for i in members.filter(|&i| only.is_none_or(|o| o[i])) {
                        lc.select(pos[i], h[i], support, periodic);
                        let at = flat.len();
                        flat.extend(
                            lc.selected
                                .iter()
                                .map(|&(k, _)| cand[k as usize])
                                .filter(|&j| j as usize != i),
                        );
                        index.push((i as u32, at as u32, (flat.len() - at) as u32));
                    }
                    (index, flat)
                },
            )
            .collect();
        // where each particle's list lies, then the offsets in particle order
        let n = pos.len();
        let mut at = vec![(u32::MAX, 0u32, 0u32); n];
        for (leaf, (index, _)) in per_leaf.iter().enumerate() {
            for &(i, off, len) in index {
                at[i as usize] = (leaf as u32, off, len);
            }
        }
        let mut start = vec![0usize; n + 1];
        for i in 0..n {
            start[i + 1] = start[i] + at[i].2 as usize;
        }
        let mut list = vec![0u32; start[n]];
        // each particle's slice of the list, filled in parallel
        split_by_lengths(&mut list, at.iter().map(|a| a.2 as usize))
            .into_par_iter()
            .zip(at.par_iter())
            .with_min_len(256)
            .for_each(|(dst, &(leaf, off, len))| {
                if len > 0 {
                    let flat = &per_leaf[leaf as usize].1;
                    dst.copy_from_slice(&flat[off as usize..(off + len) as usize]);
                }
            });
        NeighbourLists {
            start,
            list,
            max_growth: 1.0,
            exact: true,
        }
    }
}

/// The symmetric pair condition `|r_ij| < support max(h_i, h_j)`, j != i
/// (minimum image in `domain`, given only when periodic).
#[inline]
fn within(
    pos: &[Vec3],
    h: &[f64],
    support: f64,
    domain: Option<&Domain>,
    i: usize,
    j: usize,
) -> bool {
    let mut d = pos[i] - pos[j];
    if let Some(dom) = domain {
        d = dom.min_image(d);
    }
    let r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    let rs = support * h[i].max(h[j]);
    r2 < rs * rs && j != i
}
