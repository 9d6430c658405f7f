//! Point-mass gravity of the central star, G = 1 in code units.

use crate::particles::Vec3;

/// Acceleration of a test particle at separation `dx = x - x_star` from a
/// point mass `gm` (G M, code units): `-G M dx / |dx|^3`.
#[inline]
pub fn point_mass_acceleration(dx: Vec3, gm: f64) -> Vec3 {
    let r2 = dx.norm_squared();
    let r = r2.sqrt();
    -dx * (gm / (r2 * r))
}

/// Keplerian angular frequency `sqrt(G M / r^3)`.
#[inline]
pub fn kepler_omega(r: f64, gm: f64) -> f64 {
    (gm / (r * r * r)).sqrt()
}
