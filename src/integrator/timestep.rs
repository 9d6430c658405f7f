//! Timestep criteria, all returning a time in code units.
//!
//! - Courant: `C_cour h / v_sig` (Monaghan 1992 eq. 4.3; the paper's eq. 17).
//! - Force: `C_force sqrt(h / |a|)`.
//! - Star gravity sub-cycle: `C_star / Omega_K = C_star sqrt(r^3 / G M)`.

/// Courant condition.
#[inline]
pub fn courant_dt(courant: f64, h: f64, signal_speed: f64) -> f64 {
    if signal_speed > 0.0 {
        courant * h / signal_speed
    } else {
        f64::INFINITY
    }
}

/// Force condition.
#[inline]
pub fn force_dt(force_factor: f64, h: f64, acc_norm: f64) -> f64 {
    if acc_norm > 0.0 {
        force_factor * (h / acc_norm).sqrt()
    } else {
        f64::INFINITY
    }
}

/// Keplerian sub-cycle step at separation `r` from a point mass `gm`.
#[inline]
pub fn kepler_dt(factor: f64, r: f64, gm: f64) -> f64 {
    factor * (r * r * r / gm).sqrt()
}
