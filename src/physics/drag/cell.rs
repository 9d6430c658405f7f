//! One gas particle and the dust it carries, species by species, integrated
//! exactly over a step: the back-reaction of the integrated coupling.
//!
//! Each grain's mass is shared among its gas neighbours in proportion to
//! their weights in the gas density at the grain (`m_i w_ib / sum_b w_ib`,
//! a partition of the grain's mass). Gas particle b then carries, of each
//! species k, a dust parcel of mass `M_k` (mass ratio `mu_k = M_k / m_b`),
//! mean velocity `V_k` and mean single-grain rate `r_k = 1 / t_s`. Gas and
//! parcels form a linear system, each parcel coupled to the gas alone:
//!
//! ```text
//! dV_k/dt = -r_k (V_k - u) + f_k
//! du/dt   = sum_k mu_k r_k (V_k - u) + f_g
//! ```
//!
//! with `f` the accelerations kicked outside the drag (the gas's pressure,
//! relative to the field both phases feel). With the masses `M = diag(1,
//! mu_k)` it reads `M x' = -L x + M f`, `L` the graph Laplacian with edge
//! weights `mu_k r_k`, so `S = M^-1/2 L M^-1/2` is symmetric and positive
//! semi-definite: the solution over `dt` is exact in its eigenbasis, for any
//! `r_k dt` and any number of species, with the barycentre's zero mode. In a
//! uniform mixture this is the N-species DUSTYBOX solution itself; for
//! `t_s << dt` gas and dust end at the barycentric velocity plus their
//! terminal slips.
//!
//! The increments returned are the drag's alone (the solution less the free
//! motion `x0 + f t`), at the step's end and as the mean over the step (the
//! velocity a particle drifts with); the caller kicks `f` itself.

use super::slip::phi;
use crate::particles::Vec3;
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// The dust of one species a gas particle carries.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DustParcel {
    /// Its mass over the gas particle's.
    pub mass_ratio: f64,
    /// The single-grain drag rate `1 / t_s` (against still gas), code 1/time.
    pub rate: f64,
    /// Its mean velocity.
    pub vel: Vec3,
    /// Its acceleration kicked outside the drag.
    pub acc: Vec3,
}

/// The drag's velocity increments over a step (the solution less the free
/// motion), for the gas and each parcel in the order given.
#[derive(Debug, Clone, PartialEq)]
pub struct CellStep {
    /// The gas's increment at the step's end.
    pub gas_end: Vec3,
    /// The gas's increment of the step's mean velocity.
    pub gas_mean: Vec3,
    /// Each parcel's increment at the step's end.
    pub dust_end: Vec<Vec3>,
    /// Each parcel's increment of the step's mean velocity.
    pub dust_mean: Vec<Vec3>,
}

/// The exact drag step of the gas (velocity `gas_vel`, acceleration
/// `gas_acc` outside the drag) with its dust `parcels` over `dt`. Parcels
/// without mass or rate take no part (zero increments). The solution is
/// computed relative to the gas velocity, the drag depending on velocity
/// differences only.
pub fn cell_step(gas_vel: Vec3, gas_acc: Vec3, parcels: &[DustParcel], dt: f64) -> CellStep {
    let n = parcels.len();
    let live: Vec<usize> = (0..n)
        .filter(|&k| {
            let d = &parcels[k];
            d.mass_ratio > 0.0 && d.rate > 0.0 && d.mass_ratio.is_finite() && d.rate.is_finite()
        })
        .collect();
    let mut out = CellStep {
        gas_end: Vec3::zeros(),
        gas_mean: Vec3::zeros(),
        dust_end: vec![Vec3::zeros(); n],
        dust_mean: vec![Vec3::zeros(); n],
    };
    if live.is_empty() || dt <= 0.0 {
        return out;
    }
    let m = live.len() + 1;
    // S = M^-1/2 L M^-1/2; index 0 the gas, 1.. the live parcels
    let mut s = DMatrix::<f64>::zeros(m, m);
    let mut sqrt_mass = DVector::<f64>::from_element(m, 1.0);
    for (a, &k) in live.iter().enumerate() {
        let d = &parcels[k];
        let c = d.mass_ratio * d.rate;
        let sq = d.mass_ratio.sqrt();
        sqrt_mass[a + 1] = sq;
        s[(0, 0)] += c;
        s[(0, a + 1)] = -c / sq;
        s[(a + 1, 0)] = -c / sq;
        s[(a + 1, a + 1)] = d.rate;
    }
    let eig = SymmetricEigen::new(s);
    let q = &eig.eigenvectors;
    for dim in 0..3 {
        // y = M^1/2 (x - u0), g = M^1/2 f
        let mut y0 = DVector::<f64>::zeros(m);
        let mut g = DVector::<f64>::zeros(m);
        g[0] = gas_acc[dim];
        for (a, &k) in live.iter().enumerate() {
            let d = &parcels[k];
            y0[a + 1] = sqrt_mass[a + 1] * (d.vel[dim] - gas_vel[dim]);
            g[a + 1] = sqrt_mass[a + 1] * d.acc[dim];
        }
        let z0 = q.transpose() * &y0;
        let gz = q.transpose() * &g;
        // the drag's part alone, in the eigenbasis: the solution less the
        // free motion, -lambda t (phi1 z0 + t phi2 g) at the end and
        // -lambda t (phi2 z0 + t phi3 g) as the mean (phi_k(-lambda t)),
        // with no cancellation against the free motion and exactly 0 for
        // the barycentre's mode
        let mut z_end = DVector::<f64>::zeros(m);
        let mut z_mean = DVector::<f64>::zeros(m);
        for j in 0..m {
            // eigenvalues below zero are round-off of the barycentre's 0
            let lambda = eig.eigenvalues[j].max(0.0);
            let [_, p1, p2, p3] = phi(-lambda * dt);
            z_end[j] = -lambda * dt * (p1 * z0[j] + dt * p2 * gz[j]);
            z_mean[j] = -lambda * dt * (p2 * z0[j] + dt * p3 * gz[j]);
        }
        let y_end = q * z_end;
        let y_mean = q * z_mean;
        out.gas_end[dim] = y_end[0];
        out.gas_mean[dim] = y_mean[0];
        for (a, &k) in live.iter().enumerate() {
            out.dust_end[k][dim] = y_end[a + 1] / sqrt_mass[a + 1];
            out.dust_mean[k][dim] = y_mean[a + 1] / sqrt_mass[a + 1];
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::drag::parcel;

    fn parcel_of(mass_ratio: f64, rate: f64, vel: Vec3) -> DustParcel {
        DustParcel {
            mass_ratio,
            rate,
            vel,
            acc: Vec3::zeros(),
        }
    }

    #[test]
    fn one_species_is_the_two_body_parcel_solution() {
        let (v, u, rate, eps, dt) = (
            Vec3::new(1.0, -0.5, 0.2),
            Vec3::new(0.1, 0.0, 0.3),
            2.0,
            0.7,
            0.9,
        );
        let st = cell_step(u, Vec3::zeros(), &[parcel_of(eps, rate, v)], dt);
        let dv = parcel::grain_kick(v, u, rate, eps, dt);
        assert!(
            (st.dust_end[0] - dv).norm() < 1e-14,
            "{:?} vs {dv:?}",
            st.dust_end[0]
        );
        // the gas takes the opposite impulse
        assert!((st.gas_end + dv * eps).norm() < 1e-14);
    }

    #[test]
    fn the_drag_conserves_momentum_for_any_number_of_species() {
        let ps = [
            parcel_of(0.3, 1e3, Vec3::new(1.0, 0.0, 0.0)),
            parcel_of(0.5, 10.0, Vec3::new(0.0, 2.0, 0.0)),
            parcel_of(1e-4, 0.1, Vec3::new(0.0, 0.0, -1.0)),
        ];
        for dt in [1e-4, 0.3, 1e3] {
            let st = cell_step(Vec3::new(0.5, 0.5, 0.5), Vec3::new(0.0, 0.0, 1.0), &ps, dt);
            let (mut p, mut scale) = (st.gas_end, st.gas_end.norm());
            for (d, dv) in ps.iter().zip(&st.dust_end) {
                p += dv * d.mass_ratio;
                scale += (dv * d.mass_ratio).norm();
            }
            // relative to the impulses exchanged: the eigenbasis' round-off,
            // amplified by the stiffness ratio (1e4 here) and the tracer's
            // 1/sqrt(mu); the engine gives the gas the exact opposite of
            // the grains' impulses, pair by pair, whatever this is
            assert!(
                p.norm() < 1e-9 * scale,
                "dt {dt}: net drag impulse {p:?} of {scale:e}"
            );
        }
    }

    #[test]
    fn stiff_grains_end_at_the_barycentre_plus_their_terminal_slip() {
        // the gas pushed by its pressure a_p, two stiff species: in the
        // terminal state each slips behind the gas by t_k times the
        // barycentre's acceleration a_p / (1 + sum mu)
        let a_p = Vec3::new(0.0, 0.0, 1.0);
        let ps = [
            parcel_of(0.5, 1e4, Vec3::zeros()),
            parcel_of(0.5, 1e3, Vec3::zeros()),
        ];
        let dt = 10.0;
        let st = cell_step(Vec3::zeros(), a_p, &ps, dt);
        let a_bary = 1.0 / 2.0;
        let u_end = a_p[2] * dt + st.gas_end[2];
        for (d, dv) in ps.iter().zip(&st.dust_end) {
            let slip = dv[2] - u_end;
            let terminal = -a_bary / d.rate;
            assert!((slip - terminal).abs() < 1e-9, "{slip} vs {terminal}");
        }
    }

    #[test]
    fn the_mean_is_the_average_of_the_exact_path() {
        let ps = [
            parcel_of(1.0, 3.0, Vec3::new(1.0, 0.0, 0.0)),
            parcel_of(0.2, 0.5, Vec3::zeros()),
        ];
        let (u0, a, dt) = (Vec3::zeros(), Vec3::new(0.2, 0.0, 0.0), 0.8);
        let st = cell_step(u0, a, &ps, dt);
        // midpoint rule over 2000 sub-steps of the end increments
        let n = 2000;
        let mut sum = 0.0;
        for k in 0..n {
            let t = (k as f64 + 0.5) * dt / n as f64;
            let s = cell_step(u0, a, &ps, t);
            sum += (s.dust_end[0][0] + ps[0].vel[0]) / n as f64;
        }
        let mean = st.dust_mean[0][0] + ps[0].vel[0];
        assert!((mean - sum).abs() < 1e-7, "{mean} vs {sum}");
    }

    #[test]
    fn parcels_without_mass_or_rate_take_no_part() {
        let ps = [
            parcel_of(0.0, 1.0, Vec3::new(1.0, 0.0, 0.0)),
            parcel_of(1.0, 0.0, Vec3::zeros()),
        ];
        let st = cell_step(Vec3::zeros(), Vec3::zeros(), &ps, 1.0);
        assert_eq!(st.gas_end, Vec3::zeros());
        assert_eq!(st.dust_end, vec![Vec3::zeros(); 2]);
    }
}
