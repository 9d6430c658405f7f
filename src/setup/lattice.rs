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

/// Body-centred cubic lattice: the cubic lattice of cell size `dx` plus a
/// copy shifted by half a cell along each axis (2 particles per cell).
/// Seen here: on a simple cubic lattice a compression wave makes transverse
/// round-off noise grow by ~e every 2 h / c_s; on this lattice it does not.
pub fn bcc(lo: [f64; 3], n: [usize; 3], dx: f64) -> Vec<Vec3> {
    let mut v = cubic(lo, n, dx);
    let shifted = cubic(
        [lo[0] + 0.5 * dx, lo[1] + 0.5 * dx, lo[2] + 0.5 * dx],
        n,
        dx,
    );
    // centres at (i+1/2) dx + dx/2 = (i+1) dx: the last plane sits on the upper face
    v.extend(shifted);
    v
}

/// A lattice type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Lattice {
    /// Simple cubic, one particle per cell.
    Cubic,
    /// Body-centred cubic, two particles per cell.
    Bcc,
}

impl Lattice {
    /// Particles per cell.
    pub fn per_cell(self) -> usize {
        match self {
            Lattice::Cubic => 1,
            Lattice::Bcc => 2,
        }
    }
    /// Points of `n` cells of size `dx` from `lo`.
    pub fn points(self, lo: [f64; 3], n: [usize; 3], dx: f64) -> Vec<Vec3> {
        match self {
            Lattice::Cubic => cubic(lo, n, dx),
            Lattice::Bcc => bcc(lo, n, dx),
        }
    }
}
