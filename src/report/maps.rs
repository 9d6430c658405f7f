//! SPH interpolation of a disk snapshot onto the grids and profiles the
//! figures draw: slices, azimuthal averages in (R, z), surface densities.
//! Scatter form: sum_j m_j W(|x - x_j|, h_j) over one phase's particles.

use crate::audit::snapshot_data::PhaseData;
use crate::kernel::{CubicSpline, Kernel};
use crate::neighbours::KdTree;
use crate::particles::Vec3;
use rayon::prelude::*;

/// A density field of one phase.
pub struct Field<'a> {
    p: &'a PhaseData,
    tree: KdTree,
}

impl<'a> Field<'a> {
    /// Over the particles of one phase (cgs).
    pub fn new(p: &'a PhaseData) -> Self {
        let pos: Vec<Vec3> = p.pos.iter().map(|x| Vec3::new(x[0], x[1], x[2])).collect();
        Field {
            tree: KdTree::build(&pos, &p.h, crate::domain::Domain::open()),
            p,
        }
    }

    /// Density at `x`, g/cm^3.
    pub fn rho(&self, x: [f64; 3]) -> f64 {
        if self.p.is_empty() {
            return 0.0;
        }
        let mut rho = 0.0;
        self.tree.for_each_symmetric(
            Vec3::new(x[0], x[1], x[2]),
            0.0,
            CubicSpline::SUPPORT_Q,
            |j, _, r2| rho += self.p.mass[j] * CubicSpline::w(r2.sqrt(), self.p.h[j]),
        );
        rho
    }

    /// Density on a grid of points (row-major, parallel).
    pub fn on(&self, points: &[[f64; 3]]) -> Vec<f64> {
        points.par_iter().map(|&x| self.rho(x)).collect()
    }

    /// Azimuthal average at cylindrical (R, z), over `n_phi` angles.
    pub fn azimuthal(&self, r: f64, z: f64, n_phi: usize) -> f64 {
        let s: f64 = (0..n_phi)
            .map(|k| {
                let phi = (k as f64 + 0.5) * std::f64::consts::TAU / n_phi as f64;
                self.rho([r * phi.cos(), r * phi.sin(), z])
            })
            .sum();
        s / n_phi as f64
    }
}

/// Surface density in logarithmic annuli: (centres, Sigma), cgs.
pub fn sigma_profile(p: &PhaseData, r_lo: f64, r_hi: f64, n: usize) -> (Vec<f64>, Vec<f64>) {
    let (l0, l1) = (r_lo.ln(), r_hi.ln());
    let mut m = vec![0.0; n];
    for i in 0..p.len() {
        let r = p.r(i);
        if r >= r_lo && r < r_hi {
            let k = (((r.ln() - l0) / (l1 - l0)) * n as f64) as usize;
            m[k.min(n - 1)] += p.mass[i];
        }
    }
    let edge = |k: usize| (l0 + (l1 - l0) * k as f64 / n as f64).exp();
    let centres = (0..n).map(|k| (edge(k) * edge(k + 1)).sqrt()).collect();
    let sig = (0..n)
        .map(|k| m[k] / (std::f64::consts::PI * (edge(k + 1).powi(2) - edge(k).powi(2))))
        .collect();
    (centres, sig)
}
