//! Monaghan (1992, ARA&A 30, 543, eq. 4.1) artificial viscosity.
//!
//! `Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij` when
//! `v_ij . r_ij < 0`, zero otherwise, with
//! `mu_ij = h_ij v_ij . r_ij / (r_ij^2 + eps h_ij^2)`, eps = 0.01, and bars
//! denoting the pair means. The paper uses alpha = 0.1 (its "zeta"), beta = 0.

use serde::{Deserialize, Serialize};

/// Parameters of the Monaghan (1992) viscosity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArtificialViscosity {
    /// Linear (bulk) coefficient alpha_SPH.
    pub alpha: f64,
    /// Quadratic (von Neumann-Richtmyer) coefficient beta_SPH.
    pub beta: f64,
}

/// Softening of mu_ij, in units of h^2.
const EPS: f64 = 0.01;

/// Returns `(Pi_ij, mu_ij)`; `vdotr = v_ij . r_ij`, `r2 = |r_ij|^2`,
/// `h_ij`, `c_ij`, `rho_ij` the pair means. Both are zero for a receding
/// pair (`vdotr >= 0`); written without a branch, as it runs in the
/// innermost neighbour loop where approaching and receding are a coin toss.
#[inline]
pub fn monaghan_1992_pi(
    visc: &ArtificialViscosity,
    vdotr: f64,
    r2: f64,
    h_ij: f64,
    c_ij: f64,
    rho_ij: f64,
) -> (f64, f64) {
    let mu = h_ij * vdotr.min(0.0) / (r2 + EPS * h_ij * h_ij);
    ((-visc.alpha * c_ij * mu + visc.beta * mu * mu) / rho_ij, mu)
}

/// Signal speed for the Courant condition, Monaghan (1992) eq. 4.3 form:
/// `c_i + 1.2 (alpha c_i + beta max_j |mu_ij|)`.
#[inline]
pub fn signal_speed(visc: &ArtificialViscosity, c_i: f64, mu_max: f64) -> f64 {
    c_i + 1.2 * (visc.alpha * c_i + visc.beta * mu_max)
}
