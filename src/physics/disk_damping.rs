//! Relaxation damping of a gas disk (issue 12): the velocity components an
//! equilibrium disk lacks, the radial and vertical ones about the star,
//! decay as `exp(-dt / tau)` with `tau = orbits * 2 pi / Omega_K(R)`; the
//! azimuthal one is left free, so pressure support settles by itself and
//! epicycles (which trade v_R with v_phi) are damped through v_R.
//!
//! An external force for the gas-only relaxation (as Phantom's disc setups
//! offer), never for the dust phase: the caller accounts for the momentum
//! it removes.

use crate::particles::Vec3;

/// The velocity `v` (about the star, at `r` from it, with `GM = gm`) after
/// `dt` of damping with the time scale of `orbits` local orbits.
#[inline]
pub fn damp_radial_vertical(r: Vec3, v: Vec3, gm: f64, orbits: f64, dt: f64) -> Vec3 {
    let big_r = (r[0] * r[0] + r[1] * r[1]).sqrt();
    if big_r == 0.0 {
        return v;
    }
    let omega = (gm / (big_r * big_r * big_r)).sqrt();
    let f = (-dt * omega / (orbits * std::f64::consts::TAU)).exp();
    let (c, s) = (r[0] / big_r, r[1] / big_r);
    let vr = v[0] * c + v[1] * s;
    let dvr = vr * (f - 1.0);
    Vec3::new(v[0] + dvr * c, v[1] + dvr * s, v[2] * f)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The azimuthal component is kept exactly, the radial and vertical
    /// ones decay by exp(-dt Omega / (2 pi orbits)).
    #[test]
    fn damps_radial_and_vertical_and_keeps_azimuthal() {
        let r = Vec3::new(0.6, 0.8, 0.1); // R = 1, Omega = 1
        let (vr, vphi, vz) = (0.3, 1.0, -0.2);
        let v = Vec3::new(0.6 * vr - 0.8 * vphi, 0.8 * vr + 0.6 * vphi, vz);
        let out = damp_radial_vertical(r, v, 1.0, 0.5, 0.7);
        let f = (-0.7 / (0.5 * std::f64::consts::TAU)).exp();
        let vr2 = out[0] * 0.6 + out[1] * 0.8;
        let vp2 = -out[0] * 0.8 + out[1] * 0.6;
        assert!((vr2 - vr * f).abs() < 1e-15);
        assert!((vp2 - vphi).abs() < 1e-15);
        assert!((out[2] - vz * f).abs() < 1e-15);
    }
}
