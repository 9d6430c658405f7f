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

/// The cubic spline integrated along a line of sight, tabulated:
/// `F(q) = (1/pi) * integral of f(sqrt(q^2 + s^2)) ds` over all s, so that
/// a particle of mass m and smoothing length h adds `m / h^2 F(R / h)` to
/// the surface density at projected distance R (the column kernel of
/// Price 2007, SPLASH, sect. 4.3). Zero beyond q = 2.
pub struct ColumnKernel {
    table: Vec<f64>,
}

impl ColumnKernel {
    const N: usize = 2048;

    /// Tabulate F on [0, 2] (Simpson's rule along the line of sight).
    pub fn new() -> Self {
        let steps = 256; // even
        let table = (0..=Self::N)
            .map(|k| {
                let q = CubicSpline::SUPPORT_Q * k as f64 / Self::N as f64;
                let s_max = (CubicSpline::SUPPORT_Q.powi(2) - q * q).max(0.0).sqrt();
                let ds = s_max / steps as f64;
                let g = |i: usize| {
                    let s = i as f64 * ds;
                    CubicSpline::f((q * q + s * s).sqrt())
                };
                let inner: f64 = (1..steps)
                    .map(|i| if i % 2 == 1 { 4.0 } else { 2.0 } * g(i))
                    .sum();
                // both halves of the line of sight
                2.0 * CubicSpline::NORM_3D * ds / 3.0 * (g(0) + inner + g(steps))
            })
            .collect();
        ColumnKernel { table }
    }

    /// F(q), linear between the table's points.
    pub fn f(&self, q: f64) -> f64 {
        let x = q / CubicSpline::SUPPORT_Q * Self::N as f64;
        // beyond the support, and NaN
        if x.is_nan() || x >= Self::N as f64 {
            return 0.0;
        }
        let k = x as usize;
        let t = x - k as f64;
        self.table[k] * (1.0 - t) + self.table[k + 1] * t
    }
}

impl Default for ColumnKernel {
    fn default() -> Self {
        Self::new()
    }
}

/// The surface density of one phase projected along z, g/cm^2, on `n` x
/// `n` pixel centres over a square of side `width_cm` about `centre_cm`
/// (x, y; pixel (i, j) at x = centre + ((i + 1/2) / n - 1/2) width, row
/// j): each particle's column kernel sampled at the pixel centres, the
/// quantity yt's and SPLASH's SPH projections make. Serial: the pixels are
/// summed in particle order, so the map is deterministic.
pub fn surface_density_map(
    p: &PhaseData,
    centre_cm: [f64; 2],
    width_cm: f64,
    n: usize,
) -> Vec<f64> {
    let col = ColumnKernel::new();
    let pix = width_cm / n as f64;
    let x0 = centre_cm[0] - 0.5 * width_cm;
    let y0 = centre_cm[1] - 0.5 * width_cm;
    let mut map = vec![0.0; n * n];
    let range = |c: f64, lo: f64, reach: f64| {
        let a = ((c - reach - lo) / pix - 0.5).ceil().max(0.0) as usize;
        let b = ((c + reach - lo) / pix - 0.5).floor();
        (a, if b < 0.0 { 0 } else { (b as usize + 1).min(n) })
    };
    for j in 0..p.len() {
        let [x, y, _] = p.pos[j];
        let h = p.h[j];
        let reach = CubicSpline::SUPPORT_Q * h;
        let (ia, ib) = range(x, x0, reach);
        let (ja, jb) = range(y, y0, reach);
        let amp = p.mass[j] / (h * h);
        for row in ja..jb {
            let py = y0 + (row as f64 + 0.5) * pix;
            for i in ia..ib {
                let px = x0 + (i as f64 + 0.5) * pix;
                let q = (px - x).hypot(py - y) / h;
                map[row * n + i] += amp * col.f(q);
            }
        }
    }
    map
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_column_kernel_integrates_to_one_over_the_plane() {
        // 2 pi * integral of F(q) q dq over [0, 2] = 1 (the 3D kernel's
        // normalisation, integrated along the line of sight)
        let col = ColumnKernel::new();
        let n = 20000;
        let dq = 2.0 / n as f64;
        let total: f64 = (0..n)
            .map(|k| {
                let q = (k as f64 + 0.5) * dq;
                std::f64::consts::TAU * col.f(q) * q * dq
            })
            .sum();
        assert!((total - 1.0).abs() < 1e-6, "{total}");
        // the centre: (2 / pi) * integral of f over [0, 2] = (2 / pi) 3/4
        let f0 = 1.5 / std::f64::consts::PI;
        assert!(
            (col.f(0.0) / f0 - 1.0).abs() < 1e-9,
            "{} vs {f0}",
            col.f(0.0)
        );
        assert_eq!(col.f(2.0), 0.0);
    }
}
