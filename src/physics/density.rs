//! Density by summation and the smoothing length from the number density.
//!
//! `rho_i = sum_j m_j W(r_ij, h_i)` over the particle's own phase;
//! `n_i = sum_j W(r_ij, h_i)` over the phases that set h; the smoothing
//! length solves `h_i = eta n_i^(-1/3)` (Barriere-Fouchet et al. 2005, sect. 3;
//! Price & Monaghan 2007 for the Newton-Raphson solve). The grad-h factor is
//! `Omega_i = 1 + h_i/(3 n_i) sum_j dW/dh` (Price 2012, eq. 107 with the
//! number density in place of the mass density).
//!
//! Parameters: `eta` (dimensionless, default 1.2, ~58 neighbours for the
//! cubic spline), `tolerance` on |dh|/h.

/// Running sums of one particle's density iteration.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct DensitySums {
    /// `sum W` over the phases that set h.
    pub number_density: f64,
    /// `sum dW/dh` over the same phases.
    pub dn_dh: f64,
    /// `sum m W` over the particle's own phase.
    pub rho: f64,
    /// `sum m W` over the other phase (gas density at a dust particle, and
    /// the reverse).
    pub rho_other: f64,
    /// `sum (m / rho_grain) W` over dust neighbours: the dust volume
    /// fraction at a gas particle.
    pub dust_volume: f64,
    /// Number of neighbours inside the support (counting phases).
    pub neighbours: u32,
}

/// Number density implied by h: `(eta / h)^3`.
#[inline]
pub fn target_number_density(eta: f64, h: f64) -> f64 {
    let t = eta / h;
    t * t * t
}

/// One Newton-Raphson step on `g(h) = h - eta n(h)^(-1/3)`.
///
/// `g' = 1 + h_n/(3 n) dn/dh` with `h_n = eta n^(-1/3)` is close to Omega
/// and positive for any reasonable neighbour distribution, which keeps the
/// step in the right direction even far from the root (the form
/// `n - (eta/h)^3` does not). The step is limited to a factor of 2.
#[inline]
pub fn newton_h_step(h: f64, sums: &DensitySums, eta: f64) -> f64 {
    if sums.number_density <= 0.0 {
        return 2.0 * h;
    }
    let h_n = eta * sums.number_density.cbrt().recip();
    let g = h - h_n;
    let dg = 1.0 + h_n / (3.0 * sums.number_density) * sums.dn_dh;
    let h_new = if dg > 0.0 { h - g / dg } else { h_n };
    h_new.clamp(0.5 * h, 2.0 * h)
}

/// The grad-h correction factor `Omega = 1 + h/(3 n) dn/dh`.
#[inline]
pub fn grad_h_omega(h: f64, sums: &DensitySums) -> f64 {
    if sums.number_density > 0.0 {
        1.0 + h / (3.0 * sums.number_density) * sums.dn_dh
    } else {
        1.0
    }
}
