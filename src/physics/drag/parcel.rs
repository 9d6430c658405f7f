//! One grain against the gas parcel it sits in: the grain relaxes to the
//! SPH gas velocity at its position, exactly, and the parcel takes the
//! opposite impulse.
//!
//! The pair schemes ([`super::implicit_monaghan_1997`],
//! [`super::exponential_pair`]) drive each dust-gas pair's velocity
//! difference along r_ij to zero. In a smooth flow that difference is
//! `r . grad v ~ h |grad v|`, not zero, so a drag much faster than the step
//! acts as a viscosity of order `h^2 / t_s` (Laibe & Price 2012a, whose
//! resolution criterion `h < c_s t_s` it sets): at K = 1000 the dusty shock
//! tube's rarefaction ran out at several times the sound speed.
//!
//! Here the grain's velocity is compared with the gas velocity interpolated
//! at the grain, `u = sum_b w_b v_b / sum_b w_b` (w_b = m_b W(r, h_b)), which
//! a flow moving with its gas matches to O(h^2). The grain and the gas mass
//! `m_d / eps` it displaces (eps = rho_d / rho_g at the grain) are a two-body
//! system whose relative velocity decays at `rate (1 + eps)` with momentum
//! conserved: over `dt` the grain's velocity changes by
//! `-(v - u)(1 - exp(-rate (1 + eps) dt)) / (1 + eps)`, exact for any
//! `rate dt`, and the gas particles share the opposite impulse in
//! proportion to their weights `w_b`. In a uniform mixture each gas particle
//! then receives `eps / (1 + eps)` of the difference, and both phases reach
//! the barycentric velocity in one step when `rate dt >> 1`.

use crate::particles::Vec3;

/// The grain's velocity change over `dt` relaxing towards the gas velocity
/// `u_gas` at its position: `-(v - u) (1 - exp(-rate (1 + eps) dt)) / (1 + eps)`.
///
/// `rate` is the single grain's rate `1 / t_s` (the drag law's, against a
/// gas that does not move); `eps` the dust-to-gas density ratio at the grain,
/// 0 without back-reaction (the gas then does not move and the grain
/// relaxes at `rate`).
#[inline]
pub fn grain_kick(v_dust: Vec3, u_gas: Vec3, rate: f64, eps: f64, dt: f64) -> Vec3 {
    let x = rate * (1.0 + eps) * dt;
    // 1 - e^-x without cancellation for small x
    let f = -(-x).exp_m1();
    -(v_dust - u_gas) * (f / (1.0 + eps))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stiff_grain_and_its_parcel_meet_at_their_barycentre() {
        let (v, u, eps) = (Vec3::new(1.0, -2.0, 0.5), Vec3::new(0.2, 0.0, 0.0), 0.5);
        let dv = grain_kick(v, u, 10.0, eps, 1e3);
        // the parcel of mass m/eps takes -m dv: its change is -eps dv
        let (v1, u1) = (v + dv, u - dv * eps);
        let bary = (v * eps + u) / (1.0 + eps);
        assert!((v1 - bary).norm() < 1e-14 && (u1 - bary).norm() < 1e-14);
    }

    #[test]
    fn the_relative_velocity_decays_at_the_mixtures_rate() {
        let (v, u, rate, eps, dt) = (Vec3::new(1.0, 0.0, 0.0), Vec3::zeros(), 2.0, 1.0, 0.3);
        let dv = grain_kick(v, u, rate, eps, dt);
        let rel = (v + dv) - (u - dv * eps);
        let exact = (-rate * (1.0 + eps) * dt).exp();
        assert!((rel[0] - exact).abs() < 1e-15, "{} vs {exact}", rel[0]);
    }

    #[test]
    fn without_back_reaction_the_grain_decays_at_its_own_rate() {
        let dv = grain_kick(Vec3::new(1.0, 0.0, 0.0), Vec3::zeros(), 3.0, 0.0, 0.1);
        assert!((1.0 + dv[0] - (-0.3f64).exp()).abs() < 1e-15);
    }
}
