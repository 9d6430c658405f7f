//! Balanced k-d tree with per-node bounding boxes and maximum h.
//!
//! Built by median splits along the widest axis down to leaves of at most
//! [`LEAF_SIZE`] particles. The build is sequential and deterministic; the
//! queries are read-only and may run from many threads at once.

use crate::domain::Domain;
use crate::particles::Vec3;
use rayon::prelude::*;

/// Maximum number of particles in a leaf.
pub const LEAF_SIZE: usize = 12;
/// Depth above which the build splits its two halves across threads (at
/// most 2^PAR_DEPTH parallel subtrees); fixed, so the tree does not depend
/// on the thread count.
const PAR_DEPTH: u32 = 4;
/// Smallest node the build splits across threads.
const PAR_MIN: usize = 4096;

#[derive(Debug, Clone, Copy)]
struct Node {
    lo: [f64; 3],
    hi: [f64; 3],
    hmax: f64,
    start: u32,
    end: u32,
    /// Index of the left child; 0 for a leaf (the root is never a child).
    left: u32,
    right: u32,
}

/// A k-d tree over a snapshot of positions and smoothing lengths.
#[derive(Debug, Clone)]
pub struct KdTree {
    nodes: Vec<Node>,
    /// Particle indices in tree order.
    order: Vec<u32>,
    /// Positions in tree order.
    pts: Vec<[f64; 3]>,
    /// Smoothing lengths in tree order.
    hs: Vec<f64>,
    domain: Domain,
}

/// A tree's structure without its positions and smoothing lengths: per
/// node `[start, end, left, right]`, and the particle order. With the
/// positions and h it rebuilds the tree bit for bit
/// ([`KdTree::from_structure`]): a refit keeps exactly this and recomputes
/// the rest.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TreeStructure {
    /// `[start, end, left, right]` of each node (left = right = 0: a leaf).
    pub nodes: Vec<[u32; 4]>,
    /// Particle indices in tree order.
    pub order: Vec<u32>,
}

/// The sum over the axes of the squared largest distance from a point of
/// box `b` to box `a` along that axis (without periodic images, which can
/// only bring a point closer): an upper bound of every point's squared
/// distance to `a`.
#[inline]
fn far_gap2(a: &Node, b: &Node) -> f64 {
    let mut s = 0.0;
    for d in 0..3 {
        let g = (a.lo[d] - b.lo[d]).max(b.hi[d] - a.hi[d]).max(0.0);
        s += g * g;
    }
    s
}

#[inline]
fn axis_gap(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo {
        lo - x
    } else if x > hi {
        x - hi
    } else {
        0.0
    }
}

impl KdTree {
    /// Build a tree over `pos` with smoothing lengths `h`.
    pub fn build(pos: &[Vec3], h: &[f64], domain: Domain) -> Self {
        let n = pos.len();
        assert!(n < u32::MAX as usize, "too many particles for u32 indices");
        let mut order: Vec<u32> = (0..n as u32).collect();
        let nodes = if n > 0 {
            Self::build_split(pos, &mut order, 0, 0)
        } else {
            Vec::new()
        };
        let pts = order.iter().map(|&i| pos[i as usize].into()).collect();
        let hs = order.iter().map(|&i| h[i as usize]).collect();
        let mut t = KdTree {
            nodes,
            order,
            pts,
            hs,
            domain,
        };
        t.refresh_bounds();
        t
    }

    /// The subtree over `order` (particles `offset..` in tree order) as its
    /// own node vector, root first, numbered depth first (the numbering of
    /// [`Self::build_rec`]). Above [`PAR_DEPTH`] the two halves are built
    /// in parallel and spliced (left after the root, right after the left),
    /// so the tree is the same whatever the thread count.
    fn build_split(pos: &[Vec3], order: &mut [u32], offset: usize, depth: u32) -> Vec<Node> {
        if depth >= PAR_DEPTH || order.len() <= PAR_MIN {
            let mut nodes = Vec::with_capacity(2 * order.len() / LEAF_SIZE + 2);
            Self::build_rec(pos, order, offset, &mut nodes);
            return nodes;
        }
        let mid = Self::split(pos, order);
        let (l, r) = order.split_at_mut(mid);
        let (left, right) = rayon::join(
            || Self::build_split(pos, l, offset, depth + 1),
            || Self::build_split(pos, r, offset + mid, depth + 1),
        );
        let mut nodes = Vec::with_capacity(1 + left.len() + right.len());
        nodes.push(Node {
            lo: [0.0; 3],
            hi: [0.0; 3],
            hmax: 0.0,
            start: offset as u32,
            end: (offset + order.len()) as u32,
            left: 1,
            right: 1 + left.len() as u32,
        });
        for (base, part) in [(1u32, left), (nodes[0].right, right)] {
            nodes.extend(part.into_iter().map(|mut nd| {
                if nd.left != 0 {
                    nd.left += base;
                    nd.right += base;
                }
                nd
            }));
        }
        nodes
    }

    /// Split `order` at its median along the box's longest axis (ties by
    /// index), in place; returns the median's position.
    fn split(pos: &[Vec3], order: &mut [u32]) -> usize {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for &i in order.iter() {
            let p = pos[i as usize];
            for d in 0..3 {
                lo[d] = lo[d].min(p[d]);
                hi[d] = hi[d].max(p[d]);
            }
        }
        let axis = (0..3)
            .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
            .unwrap_or(0);
        let mid = order.len() / 2;
        order.select_nth_unstable_by(mid, |&a, &b| {
            pos[a as usize][axis]
                .total_cmp(&pos[b as usize][axis])
                .then(a.cmp(&b))
        });
        mid
    }

    fn build_rec(pos: &[Vec3], order: &mut [u32], offset: usize, nodes: &mut Vec<Node>) -> u32 {
        let me = nodes.len();
        nodes.push(Node {
            lo: [0.0; 3],
            hi: [0.0; 3],
            hmax: 0.0,
            start: offset as u32,
            end: (offset + order.len()) as u32,
            left: 0,
            right: 0,
        });
        if order.len() > LEAF_SIZE {
            let mid = Self::split(pos, order);
            let (l, r) = order.split_at_mut(mid);
            let left = Self::build_rec(pos, l, offset, nodes);
            let right = Self::build_rec(pos, r, offset + mid, nodes);
            nodes[me].left = left;
            nodes[me].right = right;
        }
        me as u32
    }

    /// Recompute node boxes and h_max bottom-up (children follow parents).
    fn refresh_bounds(&mut self) {
        // the leaves from their particles, in parallel (each node its own
        // slots; min and max are exact, so the bits do not depend on the
        // threads), then the internal nodes from their children, children
        // before parents (a child's index exceeds its parent's)
        let (pts, hs) = (&self.pts, &self.hs);
        self.nodes
            .par_iter_mut()
            .with_min_len(64)
            .filter(|nd| nd.left == 0)
            .for_each(|nd| {
                let mut lo = [f64::INFINITY; 3];
                let mut hi = [f64::NEG_INFINITY; 3];
                let mut hmax: f64 = 0.0;
                for s in nd.start as usize..nd.end as usize {
                    for d in 0..3 {
                        lo[d] = lo[d].min(pts[s][d]);
                        hi[d] = hi[d].max(pts[s][d]);
                    }
                    hmax = hmax.max(hs[s]);
                }
                nd.lo = lo;
                nd.hi = hi;
                nd.hmax = hmax;
            });
        for k in (0..self.nodes.len()).rev() {
            let nd = self.nodes[k];
            if nd.left == 0 {
                continue;
            }
            let a = self.nodes[nd.left as usize];
            let b = self.nodes[nd.right as usize];
            let nd = &mut self.nodes[k];
            for d in 0..3 {
                nd.lo[d] = a.lo[d].min(b.lo[d]);
                nd.hi[d] = a.hi[d].max(b.hi[d]);
            }
            nd.hmax = a.hmax.max(b.hmax);
        }
    }

    /// The structure (see [`TreeStructure`]).
    pub fn structure(&self) -> TreeStructure {
        TreeStructure {
            nodes: self
                .nodes
                .iter()
                .map(|nd| [nd.start, nd.end, nd.left, nd.right])
                .collect(),
            order: self.order.clone(),
        }
    }

    /// The tree of `structure` over `pos` and `h`: the same as the tree it
    /// was taken from after a [`KdTree::refit`] to them. Refuses a
    /// structure that is not a tree over these particles.
    pub fn from_structure(
        structure: TreeStructure,
        pos: &[Vec3],
        h: &[f64],
        domain: Domain,
    ) -> Result<Self, String> {
        let n = pos.len();
        let TreeStructure { nodes, order } = structure;
        let bad = |what: &str| Err(format!("tree structure: {what}"));
        if order.len() != n || h.len() != n {
            return bad("not over these particles");
        }
        let mut seen = vec![false; n];
        for &i in &order {
            if i as usize >= n || std::mem::replace(&mut seen[i as usize], true) {
                return bad("the order is not a permutation");
            }
        }
        if n > 0 && (nodes.is_empty() || nodes[0][0] != 0 || nodes[0][1] as usize != n) {
            return bad("the root does not hold every particle");
        }
        // every node but the root is the child of exactly one earlier node
        // (refresh_bounds visits children before parents), and the
        // children split their parent's range
        let mut parents = vec![0u32; nodes.len()];
        for (k, &[start, end, left, right]) in nodes.iter().enumerate() {
            // a leaf emptied by accretion inside a cycle is kept
            if start > end || end as usize > n {
                return bad("an out-of-range node");
            }
            if left == 0 && right == 0 {
                continue;
            }
            let (l, r) = (left as usize, right as usize);
            if l <= k || r <= k || l >= nodes.len() || r >= nodes.len() || l == r {
                return bad("a child index out of order");
            }
            parents[l] += 1;
            parents[r] += 1;
            let (a, b) = (nodes[l], nodes[r]);
            if a[0] != start || a[1] != b[0] || b[1] != end {
                return bad("children that do not split their parent");
            }
        }
        if parents.iter().skip(1).any(|&c| c != 1) {
            return bad("a node that is not a child of exactly one node");
        }
        let nodes = nodes
            .iter()
            .map(|&[start, end, left, right]| Node {
                lo: [0.0; 3],
                hi: [0.0; 3],
                hmax: 0.0,
                start,
                end,
                left,
                right,
            })
            .collect();
        let pts = order.iter().map(|&i| pos[i as usize].into()).collect();
        let hs = order.iter().map(|&i| h[i as usize]).collect();
        let mut t = KdTree {
            nodes,
            order,
            pts,
            hs,
            domain,
        };
        t.refresh_bounds();
        Ok(t)
    }

    /// Number of particles in the tree.
    pub fn len(&self) -> usize {
        self.order.len()
    }

    /// True if the tree holds no particle.
    pub fn is_empty(&self) -> bool {
        self.order.is_empty()
    }

    /// The same particles have moved: take their new positions and
    /// smoothing lengths and recompute the node boxes and h_max, keeping the
    /// structure. Queries stay exact; they slow down as particles that were
    /// neighbours at the build drift apart.
    pub fn refit(&mut self, pos: &[Vec3], h: &[f64]) {
        let order = &self.order;
        self.pts
            .par_iter_mut()
            .zip(self.hs.par_iter_mut())
            .zip(order.par_iter())
            .with_min_len(1024)
            .for_each(|((x, hs), &i)| {
                *x = pos[i as usize].into();
                *hs = h[i as usize];
            });
        self.refresh_bounds();
    }

    /// Drop the particles with `keep[i] == false` (indices before the
    /// removal) and renumber the rest as the caller's arrays are after
    /// `retain`: the structure stays, nodes keep the slots that remain (a
    /// leaf may become empty, its box then reaches nothing). The particles
    /// accreted in a block tick leave without a rebuild; call
    /// [`KdTree::refit`] before the next query.
    pub fn remove(&mut self, keep: &[bool]) {
        let mut new_index = vec![u32::MAX; keep.len()];
        let mut k = 0u32;
        for (i, &kp) in keep.iter().enumerate() {
            if kp {
                new_index[i] = k;
                k += 1;
            }
        }
        // kept slots before each slot boundary
        let mut before = Vec::with_capacity(self.order.len() + 1);
        before.push(0u32);
        for &i in &self.order {
            let b = *before.last().expect("non-empty");
            before.push(b + keep[i as usize] as u32);
        }
        for nd in &mut self.nodes {
            nd.start = before[nd.start as usize];
            nd.end = before[nd.end as usize];
        }
        let slot_kept: Vec<bool> = self.order.iter().map(|&i| keep[i as usize]).collect();
        let mut it = slot_kept.iter();
        self.pts.retain(|_| *it.next().expect("slots"));
        let mut it = slot_kept.iter();
        self.hs.retain(|_| *it.next().expect("slots"));
        self.order = self
            .order
            .iter()
            .filter(|&&i| keep[i as usize])
            .map(|&i| new_index[i as usize])
            .collect();
    }

    /// Replace the smoothing lengths (same particles, same positions) and
    /// update the per-node h_max.
    pub fn update_h(&mut self, h: &[f64]) {
        let order = &self.order;
        self.hs
            .par_iter_mut()
            .zip(order.par_iter())
            .with_min_len(1024)
            .for_each(|(hs, &i)| *hs = h[i as usize]);
        self.refresh_bounds();
    }

    /// Declare that the caller has permuted its particle arrays into tree
    /// order (see [`KdTree::order`]): indices reported from now on are the
    /// new ones, `order[s] = s`.
    pub fn relabel_to_tree_order(&mut self) {
        for (s, o) in self.order.iter_mut().enumerate() {
            *o = s as u32;
        }
    }

    /// The domain the tree was built in.
    pub fn domain(&self) -> Domain {
        self.domain
    }

    /// Particle indices in tree order (spatially coherent).
    pub fn order(&self) -> &[u32] {
        &self.order
    }

    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // d indexes four arrays at once
    fn box_dist2(&self, x: &[f64; 3], nd: &Node) -> f64 {
        if !self.domain.periodic[0] && !self.domain.periodic[1] && !self.domain.periodic[2] {
            // the open box: the same gaps, without the image tests
            let mut s = 0.0;
            for d in 0..3 {
                let g = axis_gap(x[d], nd.lo[d], nd.hi[d]);
                s += g * g;
            }
            return s;
        }
        let mut s = 0.0;
        for d in 0..3 {
            let mut g = axis_gap(x[d], nd.lo[d], nd.hi[d]);
            if self.domain.periodic[d] && g > 0.0 {
                let l = self.domain.length(d);
                g = g.min(axis_gap(x[d] + l, nd.lo[d], nd.hi[d])).min(axis_gap(
                    x[d] - l,
                    nd.lo[d],
                    nd.hi[d],
                ));
            }
            s += g * g;
        }
        s
    }

    #[inline]
    fn sep(&self, x: &[f64; 3], s: usize) -> [f64; 3] {
        let p = &self.pts[s];
        let mut dx = [x[0] - p[0], x[1] - p[1], x[2] - p[2]];
        for (d, v) in dx.iter_mut().enumerate() {
            if self.domain.periodic[d] {
                let l = self.domain.length(d);
                if *v > 0.5 * l {
                    *v -= l;
                } else if *v < -0.5 * l {
                    *v += l;
                }
            }
        }
        dx
    }

    /// Depth-first walk: descend into nodes for which `keep_node` is true
    /// and call `visit` on every particle slot of the leaves reached.
    #[inline]
    fn walk(&self, mut keep_node: impl FnMut(&Node) -> bool, mut visit: impl FnMut(usize)) {
        if self.nodes.is_empty() {
            return;
        }
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let nd = &self.nodes[stack[top] as usize];
            if !keep_node(nd) {
                continue;
            }
            if nd.left == 0 {
                for s in nd.start as usize..nd.end as usize {
                    visit(s);
                }
            } else {
                stack[top] = nd.right;
                stack[top + 1] = nd.left;
                top += 2;
            }
        }
    }

    /// Call `f(j, x - x_j, r^2)` for every particle j with `|x - x_j| < radius`.
    /// The separation is the minimum image. Visit order is deterministic.
    #[inline]
    pub fn for_each_within<F: FnMut(usize, [f64; 3], f64)>(&self, x: Vec3, radius: f64, mut f: F) {
        let x: [f64; 3] = x.into();
        let r2 = radius * radius;
        self.walk(
            |nd| self.box_dist2(&x, nd) < r2,
            |s| {
                let dx = self.sep(&x, s);
                let d2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
                if d2 < r2 {
                    f(self.order[s] as usize, dx, d2);
                }
            },
        );
    }

    /// Call `f(j, x - x_j, r^2)` for every particle j with
    /// `|x - x_j| < support_q * max(h, h_j)`. Visit order is deterministic.
    #[inline]
    pub fn for_each_symmetric<F: FnMut(usize, [f64; 3], f64)>(
        &self,
        x: Vec3,
        h: f64,
        support_q: f64,
        mut f: F,
    ) {
        let x: [f64; 3] = x.into();
        self.walk(
            |nd| {
                let rn = support_q * h.max(nd.hmax);
                self.box_dist2(&x, nd) < rn * rn
            },
            |s| {
                let dx = self.sep(&x, s);
                let d2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
                let r = support_q * h.max(self.hs[s]);
                if d2 < r * r {
                    f(self.order[s] as usize, dx, d2);
                }
            },
        );
    }

    /// The leaves as `(node, start, end)`: particles `order[start..end]`.
    pub fn leaves(&self) -> Vec<(u32, usize, usize)> {
        self.nodes
            .iter()
            .enumerate()
            .filter(|(_, n)| n.left == 0)
            .map(|(k, n)| (k as u32, n.start as usize, n.end as usize))
            .collect()
    }

    /// Largest h inside node `node`.
    pub fn node_hmax(&self, node: u32) -> f64 {
        self.nodes[node as usize].hmax
    }

    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // d indexes four arrays at once
    fn box_box_dist2(&self, a: &Node, b: &Node) -> f64 {
        if !self.domain.periodic[0] && !self.domain.periodic[1] && !self.domain.periodic[2] {
            // the open box: the same gaps, without the image tests
            let mut s = 0.0;
            for d in 0..3 {
                let g = (b.lo[d] - a.hi[d]).max(a.lo[d] - b.hi[d]).max(0.0);
                s += g * g;
            }
            return s;
        }
        let mut s = 0.0;
        for d in 0..3 {
            let gap = |shift: f64| {
                (b.lo[d] + shift - a.hi[d])
                    .max(a.lo[d] - (b.hi[d] + shift))
                    .max(0.0)
            };
            let mut g = gap(0.0);
            if self.domain.periodic[d] && g > 0.0 {
                let l = self.domain.length(d);
                g = g.min(gap(l)).min(gap(-l));
            }
            s += g * g;
        }
        s
    }

    /// Particles within `radius` of the bounding box of leaf `leaf`: every
    /// particle within `radius` of any particle of the leaf is among them.
    /// Pushed into `out` (cleared first) in a deterministic order.
    pub fn leaf_candidates_within(&self, leaf: u32, radius: f64, out: &mut Vec<u32>) {
        out.clear();
        let me = self.nodes[leaf as usize];
        let r2 = radius * radius;
        self.walk(
            |nd| self.box_box_dist2(&me, nd) < r2,
            |s| {
                if self.box_dist2(&self.pts[s], &me) < r2 {
                    out.push(self.order[s]);
                }
            },
        );
    }

    /// Particles j that may satisfy `|r_ij| < support_q max(h_i, h_j)` for
    /// some particle i of leaf `leaf`: a superset, filtered by the caller.
    pub fn leaf_candidates_symmetric(&self, leaf: u32, support_q: f64, out: &mut Vec<u32>) {
        out.clear();
        if self.nodes.is_empty() {
            return;
        }
        let me = self.nodes[leaf as usize];
        // a node whose every point lies within support_q * h_max(leaf) of
        // the leaf's box passes whole: each of its particles would pass the
        // per-particle test (its distance to the box is at most the node's
        // farthest per-axis gap, in floating point too, as rounding is
        // monotone, and its own radius at least support_q * h_max(leaf)),
        // and its slots come in the order the walk would visit them
        let r_all = support_q * me.hmax;
        let r_all2 = r_all * r_all;
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let nd = &self.nodes[stack[top] as usize];
            let rn = support_q * me.hmax.max(nd.hmax);
            if self.box_box_dist2(&me, nd) >= rn * rn {
                continue;
            }
            if far_gap2(&me, nd) < r_all2 {
                out.extend_from_slice(&self.order[nd.start as usize..nd.end as usize]);
                continue;
            }
            if nd.left == 0 {
                for s in nd.start as usize..nd.end as usize {
                    let r = support_q * me.hmax.max(self.hs[s]);
                    if self.box_dist2(&self.pts[s], &me) < r * r {
                        out.push(self.order[s]);
                    }
                }
            } else {
                stack[top] = nd.right;
                stack[top + 1] = nd.left;
                top += 2;
            }
        }
    }

    /// Indices within `radius` of `x`, ascending (convenience for tests).
    pub fn gather(&self, x: Vec3, radius: f64) -> Vec<u32> {
        let mut v = Vec::new();
        self.for_each_within(x, radius, |j, _, _| v.push(j as u32));
        v.sort_unstable();
        v
    }

    /// Indices j with `|x - x_j| < support_q max(h, h_j)`, ascending.
    pub fn symmetric(&self, x: Vec3, h: f64, support_q: f64) -> Vec<u32> {
        let mut v = Vec::new();
        self.for_each_symmetric(x, h, support_q, |j, _, _| v.push(j as u32));
        v.sort_unstable();
        v
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// The walk before whole nodes were taken: every particle of every
    /// leaf reached tested on its own.
    fn per_particle(t: &KdTree, leaf: u32, q: f64) -> Vec<u32> {
        let me = t.nodes[leaf as usize];
        let mut out = Vec::new();
        t.walk(
            |nd| {
                let rn = q * me.hmax.max(nd.hmax);
                t.box_box_dist2(&me, nd) < rn * rn
            },
            |s| {
                let r = q * me.hmax.max(t.hs[s]);
                if t.box_dist2(&t.pts[s], &me) < r * r {
                    out.push(t.order[s]);
                }
            },
        );
        out
    }

    /// A clustered cloud with h over two decades (a disk's spread).
    fn cloud(n: usize, seed: u64, side: f64) -> (Vec<Vec3>, Vec<f64>) {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let pos: Vec<Vec3> = (0..n)
            .map(|_| {
                let r: f64 = rng.random::<f64>().powi(3) * 0.5 * side;
                let (a, b): (f64, f64) = (rng.random(), rng.random());
                Vec3::new(
                    0.5 * side + r * (6.3 * a).cos(),
                    0.5 * side + r * (6.3 * a).sin(),
                    0.5 * side + 0.1 * r * (2.0 * b - 1.0),
                )
            })
            .collect();
        let h = pos
            .iter()
            .map(|x| 0.002 * side + 0.02 * (x - Vec3::repeat(0.5 * side)).norm())
            .collect();
        (pos, h)
    }

    #[test]
    fn taking_whole_nodes_gives_the_per_particle_walks_candidates_in_its_order() {
        for (k, domain) in [Domain::open(), Domain::periodic_box([0.0; 3], [1.0; 3])]
            .into_iter()
            .enumerate()
        {
            let (pos, h) = cloud(3000, 7 + k as u64, 1.0);
            let t = KdTree::build(&pos, &h, domain);
            let mut out = Vec::new();
            let mut whole = 0usize;
            for (leaf, _, _) in t.leaves() {
                for q in [2.0, 2.2] {
                    t.leaf_candidates_symmetric(leaf, q, &mut out);
                    assert_eq!(out, per_particle(&t, leaf, q), "leaf {leaf}, q {q}");
                    whole += out.len();
                }
            }
            assert!(whole > 0);
        }
    }
}
