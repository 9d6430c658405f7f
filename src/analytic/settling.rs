//! Vertical settling of a grain in a vertically isothermal disk (Garaud et
//! al. 2004; paper eqs. 21-22): z'' = -Omega^2 z - z' / t_s.
//!
//! - mu = 1 / (Omega t_s) (dimensionless; paper eq. 21);
//! - terminal velocity (mu >> 1): v_z = -z Omega^2 t_s = -z Omega / mu
//!   (paper eq. 22);
//! - the exact solution from rest at z0: an over-damped decay for mu > 2,
//!   a damped oscillation for mu < 2.

/// mu = 1 / (Omega t_s).
pub fn mu(omega: f64, t_s: f64) -> f64 {
    1.0 / (omega * t_s)
}

/// Terminal settling velocity -z Omega^2 t_s.
pub fn terminal_vz(z: f64, omega: f64, t_s: f64) -> f64 {
    -z * omega * omega * t_s
}

/// z(t) from z(0) = z0, z'(0) = 0 for z'' + z'/t_s + Omega^2 z = 0.
pub fn height(t: f64, z0: f64, omega: f64, t_s: f64) -> f64 {
    let g = 0.5 / t_s; // damping rate
    let d = g * g - omega * omega;
    if d > 0.0 {
        // over-damped: roots -g +- sqrt(d)
        let s = d.sqrt();
        let (r1, r2) = (-g + s, -g - s);
        // z = A e^{r1 t} + B e^{r2 t}, A + B = z0, r1 A + r2 B = 0
        let a = -r2 * z0 / (r1 - r2);
        let b = r1 * z0 / (r1 - r2);
        a * (r1 * t).exp() + b * (r2 * t).exp()
    } else if d < 0.0 {
        let w = (-d).sqrt();
        z0 * (-g * t).exp() * ((w * t).cos() + g / w * (w * t).sin())
    } else {
        z0 * (-g * t).exp() * (1.0 + g * t)
    }
}
