//! A leaf's candidate neighbours in contiguous arrays: the tree is walked
//! once per leaf ([`crate::neighbours::KdTree::leaf_candidates_symmetric`])
//! and each particle of the leaf selects its own neighbours from the shared
//! candidates with a branch-free loop.

use crate::domain::Domain;
use crate::particles::Vec3;

/// A leaf's candidate neighbours, copied into contiguous arrays once so that
/// each particle of the leaf filters them with a branch-free loop.
#[derive(Default)]
pub struct LeafCandidates {
    x: Vec<f64>,
    y: Vec<f64>,
    z: Vec<f64>,
    h: Vec<f64>,
    /// (slot, r^2) of the candidates selected by the last [`Self::select`].
    pub selected: Vec<(u32, f64)>,
}

impl LeafCandidates {
    /// Copy the positions and h of the candidates `cand`.
    pub fn load(&mut self, cand: &[u32], pos: &[Vec3], h: &[f64]) {
        self.x.clear();
        self.y.clear();
        self.z.clear();
        self.h.clear();
        for &j in cand {
            let x = pos[j as usize];
            self.x.push(x[0]);
            self.y.push(x[1]);
            self.z.push(x[2]);
            self.h.push(h[j as usize]);
        }
    }

    /// Select the slots k with `|x - x_k| < q max(h, h_k)` (minimum image
    /// when a periodic domain is given), in slot order.
    pub fn select(&mut self, x: Vec3, h: f64, q: f64, periodic: Option<&Domain>) {
        let n = self.x.len();
        self.selected.clear();
        // Blocks of 64: the tests first, into a bit mask (no dependency from
        // one candidate to the next, so they pipeline), then the set bits.
        let mut r2s = [0.0f64; 64];
        for k0 in (0..n).step_by(64) {
            let len = (n - k0).min(64);
            let mut bits = 0u64;
            let (xs, ys, zs, hs) = (
                &self.x[k0..k0 + len],
                &self.y[k0..k0 + len],
                &self.z[k0..k0 + len],
                &self.h[k0..k0 + len],
            );
            match periodic {
                None => {
                    for t in 0..len {
                        let (dx, dy, dz) = (x[0] - xs[t], x[1] - ys[t], x[2] - zs[t]);
                        let r2 = dx * dx + dy * dy + dz * dz;
                        let rl = q * h.max(hs[t]);
                        r2s[t] = r2;
                        bits |= ((r2 < rl * rl) as u64) << t;
                    }
                }
                Some(dom) => {
                    for t in 0..len {
                        let d = dom.min_image(Vec3::new(x[0] - xs[t], x[1] - ys[t], x[2] - zs[t]));
                        let r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
                        let rl = q * h.max(hs[t]);
                        r2s[t] = r2;
                        bits |= ((r2 < rl * rl) as u64) << t;
                    }
                }
            }
            while bits != 0 {
                let t = bits.trailing_zeros() as usize;
                self.selected.push(((k0 + t) as u32, r2s[t]));
                bits &= bits - 1;
            }
        }
    }
}
