//! The SPH pressure force between two gas particles.
//!
//! `a_i = -sum_j m_j [ P_i/(Omega_i rho_i^2) grad_i W(r_ij, h_i)
//!                   + P_j/(Omega_j rho_j^2) grad_i W(r_ij, h_j) ]`
//! (Monaghan 1992 eq. 3.3 with the grad-h terms of Price 2012 eq. 120). The
//! force is along r_ij and antisymmetric in i and j, so linear and angular
//! momentum are conserved by construction.

/// Per-particle factor `P / (Omega rho^2)` entering the pressure sum.
#[inline]
pub fn pressure_factor(pressure: f64, rho: f64, omega: f64) -> f64 {
    pressure / (omega * rho * rho)
}

/// Scalar `s` such that particle i's acceleration from j is `s * r_ij_hat`.
///
/// `dwdr_i = dW/dr(r, h_i)`, `dwdr_j = dW/dr(r, h_j)` (both <= 0);
/// `pf_i`, `pf_j` are [`pressure_factor`]s; `m_j` is the neighbour's mass.
#[inline]
pub fn pressure_pair(m_j: f64, pf_i: f64, pf_j: f64, dwdr_i: f64, dwdr_j: f64) -> f64 {
    -m_j * (pf_i * dwdr_i + pf_j * dwdr_j)
}

/// Scalar `s` of the mixed pressure term between a gas and a dust particle
/// (paper eqs. 12 and 15): the acceleration of particle i from j is
/// `s * r_ij_hat` with `s = -m_j theta P / (rho_i rho_j) (dW_i + dW_j)/2`.
///
/// On a gas particle a from dust j: `theta = theta_j`, `P = P_a`; on a dust
/// particle i from gas b: `theta = theta_i`, `P = P_b`. The two are the same
/// number for the same pair with opposite `r_ij_hat`, times the other mass,
/// so the pair's momentum is conserved. The kernel gradient is the mean of
/// the two smoothing lengths' (symmetric in the pair).
#[inline]
pub fn mixed_pressure_pair(
    m_j: f64,
    theta: f64,
    pressure: f64,
    rho_i: f64,
    rho_j: f64,
    dwdr_i: f64,
    dwdr_j: f64,
) -> f64 {
    -m_j * theta * pressure / (rho_i * rho_j) * 0.5 * (dwdr_i + dwdr_j)
}
