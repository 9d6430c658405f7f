//! Cubic lattices.

use crate::particles::Vec3;

/// Cell-centred cubic lattice points `lo + (i + 1/2) dx` filling `n` cells
/// per axis.
pub fn cubic(lo: [f64; 3], n: [usize; 3], dx: f64) -> Vec<Vec3> {
    let mut v = Vec::with_capacity(n[0] * n[1] * n[2]);
    for i in 0..n[0] {
        for j in 0..n[1] {
            for k in 0..n[2] {
                v.push(Vec3::new(
                    lo[0] + (i as f64 + 0.5) * dx,
                    lo[1] + (j as f64 + 0.5) * dx,
                    lo[2] + (k as f64 + 0.5) * dx,
                ));
            }
        }
    }
    v
}
