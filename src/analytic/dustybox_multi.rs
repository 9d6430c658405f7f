//! DUSTYBOX with N dust species (Laibe & Price 2011's box, extended): uniform
//! gas and dust of N species, each species with its own stopping time
//! `t_k` (the single grain's, against still gas) and dust-to-gas ratio
//! `eps_k`, coupled to the gas alone:
//!
//! ```text
//! dv_k/dt = -(v_k - u) / t_k
//! du/dt   = sum_k eps_k (v_k - u) / t_k
//! ```
//!
//! The exact solution is `x(t) = exp(A t) x0` with `x = (u, v_1, ..., v_N)`,
//! computed here by nalgebra's matrix exponential (scaling and squaring
//! with a Pade approximant), independently of the engine's eigenbasis
//! solution.

use nalgebra::{DMatrix, DVector};

/// The box: each species' ratio and stopping time, and the initial
/// velocities (one Cartesian component).
#[derive(Debug, Clone, PartialEq)]
pub struct MultiBox {
    /// Dust-to-gas ratio of each species.
    pub eps: Vec<f64>,
    /// Stopping time of each species' grains against still gas.
    pub t_s: Vec<f64>,
    /// Initial gas velocity.
    pub u0: f64,
    /// Initial velocity of each species.
    pub v0: Vec<f64>,
}

impl MultiBox {
    /// The rate matrix `A` of `x' = A x`.
    pub fn matrix(&self) -> DMatrix<f64> {
        let n = self.eps.len();
        let mut a = DMatrix::zeros(n + 1, n + 1);
        for k in 0..n {
            let r = 1.0 / self.t_s[k];
            a[(k + 1, k + 1)] = -r;
            a[(k + 1, 0)] = r;
            a[(0, k + 1)] += self.eps[k] * r;
            a[(0, 0)] -= self.eps[k] * r;
        }
        a
    }

    /// The gas velocity and each species' at time `t`.
    pub fn at(&self, t: f64) -> (f64, Vec<f64>) {
        let x0 = DVector::from_iterator(
            self.eps.len() + 1,
            std::iter::once(self.u0).chain(self.v0.iter().copied()),
        );
        let x = (self.matrix() * t).exp() * x0;
        (x[0], x.iter().skip(1).copied().collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_species_decays_at_the_mixtures_rate() {
        let b = MultiBox {
            eps: vec![0.5],
            t_s: vec![2.0],
            u0: 0.0,
            v0: vec![1.0],
        };
        let (u, v) = b.at(1.3);
        let rel = (-(1.0 + 0.5) * 1.3 / 2.0f64).exp();
        assert!((v[0] - u - rel).abs() < 1e-14);
        // the barycentre stays
        assert!((u + 0.5 * v[0] - 0.5).abs() < 1e-14);
    }

    #[test]
    fn the_momentum_of_many_species_is_constant() {
        let b = MultiBox {
            eps: vec![0.3, 0.5, 0.2],
            t_s: vec![0.01, 0.1, 1.0],
            u0: 0.2,
            v0: vec![1.0, -1.0, 0.5],
        };
        let p0 = b.u0 + b.eps.iter().zip(&b.v0).map(|(e, v)| e * v).sum::<f64>();
        for t in [0.0, 0.05, 1.0, 30.0] {
            let (u, v) = b.at(t);
            let p = u + b.eps.iter().zip(&v).map(|(e, v)| e * v).sum::<f64>();
            assert!((p - p0).abs() < 1e-13, "t {t}: {p} vs {p0}");
        }
        // all at the barycentre in the end
        let (u, v) = b.at(1e3);
        assert!(v.iter().all(|x| (x - u).abs() < 1e-12) && (u - p0 / 2.0).abs() < 1e-12);
    }
}
