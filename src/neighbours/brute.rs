//! Brute-force neighbour queries, O(N^2): the reference for tests.

use crate::domain::Domain;
use crate::particles::Vec3;

/// Indices j with `|x_j - x| < radius` (minimum image), ascending.
pub fn gather(pos: &[Vec3], domain: &Domain, x: Vec3, radius: f64) -> Vec<u32> {
    (0..pos.len())
        .filter(|&j| domain.min_image(pos[j] - x).norm_squared() < radius * radius)
        .map(|j| j as u32)
        .collect()
}

/// Indices j with `|x_j - x_i| < support_q * max(h_i, h_j)`, ascending.
pub fn symmetric(pos: &[Vec3], h: &[f64], domain: &Domain, i: usize, support_q: f64) -> Vec<u32> {
    (0..pos.len())
        .filter(|&j| {
            let r = support_q * h[i].max(h[j]);
            domain.min_image(pos[j] - pos[i]).norm_squared() < r * r
        })
        .map(|j| j as u32)
        .collect()
}
