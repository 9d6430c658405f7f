//! The SPH drag between one dust particle i and one gas particle b
//! (paper eq. 16, the form of Monaghan & Kocharyan 1995):
//!
//! `D_ib = -sigma m_b K_ib/(rho_i rho_b) (v_ib . r_ib)/(r_ib^2 + eta^2 h^2) r_ib W_ib`
//!
//! Written with the pair factor `s_ib = sigma K_ib/(rho_i rho_b) W_ib /
//! (r^2 + eta^2 h^2)`: the dust feels `-m_b s (v_ib . r_ib) r_ib`, the gas
//! (back-reaction) `+m_i s (v_ib . r_ib) r_ib`, so the pair's momentum is
//! conserved and, the impulse being along r_ib, its angular momentum too.
//!
//! sigma: the angular average of `(dv . rhat) rhat` is dv / D, so sigma = D
//! (3 in 3D) gives the continuum drag `-K/rho_d dv`; the OCR reads 1/D.

use crate::particles::Vec3;

/// The pair factor `s = sigma k W / (r^2 + eta_r^2 h^2)`, where
/// `k = K_ib / (rho_i rho_b)` and `w` is the pair's (symmetrised) kernel.
#[inline]
pub fn pair_factor(sigma: f64, k: f64, w: f64, r2: f64, eta_r: f64, h: f64) -> f64 {
    sigma * k * w / (r2 + eta_r * eta_r * h * h)
}

/// Explicit drag acceleration of the dust particle from one gas particle:
/// `-m_gas s (v_ib . r_ib) r_ib`, with `dv = v_dust - v_gas`, `r = r_dust - r_gas`.
#[inline]
pub fn dust_acceleration(m_gas: f64, s: f64, dv: Vec3, r: Vec3) -> Vec3 {
    -r * (m_gas * s * dv.dot(&r))
}
