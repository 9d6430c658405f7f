//! DUSTYWAVE: linear waves in an isothermal gas coupled to pressureless
//! dust by a linear drag K (Laibe & Price 2011, MNRAS 418, 1491, sect. 3.2).
//!
//! For perturbations `exp(i k x + s t)` the growth rate solves
//! `s^3 + K (1/rho_g + 1/rho_d) s^2 + k^2 c^2 s + k^2 c^2 K / rho_d = 0`.
//! For K -> 0 the roots tend to the sound wave `s = +- i k c`; for
//! K -> infinity the wave travels at `c sqrt(rho_g / (rho_g + rho_d))`.

use nalgebra::{Complex, Matrix3};

/// One dusty wave problem.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DustyWave {
    /// Background gas density.
    pub rho_gas: f64,
    /// Background dust density.
    pub rho_dust: f64,
    /// Drag coefficient K.
    pub k_drag: f64,
    /// Isothermal sound speed.
    pub sound_speed: f64,
    /// Wavenumber.
    pub wavenumber: f64,
}

/// Complex amplitudes of one eigenmode, for fields `Re(f exp(i k x + s t))`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eigenmode {
    /// The rate s (Re: growth, negative for damping; Im: -k times the phase speed).
    pub s: Complex<f64>,
    /// delta rho_g / rho_g.
    pub gas_density: Complex<f64>,
    /// Gas velocity.
    pub gas_velocity: Complex<f64>,
    /// delta rho_d / rho_d.
    pub dust_density: Complex<f64>,
    /// Dust velocity.
    pub dust_velocity: Complex<f64>,
}

/// The least-damped root travelling in +x (Im s < 0, beyond round-off of
/// the scale `kc`), None when every root is real (overdamped: no wave).
pub fn least_damped_travelling(
    roots: impl IntoIterator<Item = Complex<f64>>,
    kc: f64,
) -> Option<Complex<f64>> {
    roots
        .into_iter()
        .filter(|s| s.im < -1e-12 * kc)
        .max_by(|a, b| a.re.total_cmp(&b.re))
}

impl DustyWave {
    /// Coefficients (a2, a1, a0) of the monic cubic.
    fn coefficients(&self) -> (f64, f64, f64) {
        let kc2 = (self.wavenumber * self.sound_speed).powi(2);
        (
            self.k_drag * (1.0 / self.rho_gas + 1.0 / self.rho_dust),
            kc2,
            kc2 * self.k_drag / self.rho_dust,
        )
    }

    /// The cubic at s.
    pub fn residual(&self, s: Complex<f64>) -> Complex<f64> {
        let (a2, a1, a0) = self.coefficients();
        ((s + a2) * s + a1) * s + a0
    }

    /// The three roots, from the companion matrix, each polished by Newton.
    pub fn roots(&self) -> [Complex<f64>; 3] {
        let (a2, a1, a0) = self.coefficients();
        let m = Matrix3::new(-a2, -a1, -a0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        let ev = m.complex_eigenvalues();
        let mut out = [ev[0], ev[1], ev[2]];
        for s in out.iter_mut() {
            for _ in 0..20 {
                let f = self.residual(*s);
                let df = (*s * 3.0 + 2.0 * a2) * *s + a1;
                if df.norm() == 0.0 {
                    break;
                }
                *s -= f / df;
            }
        }
        out
    }

    /// The least-damped oscillatory mode travelling in +x (Im s < 0),
    /// scaled to a relative gas density amplitude `amplitude` (real).
    /// None when every root is real (overdamped: no wave).
    pub fn travelling_mode(&self, amplitude: f64) -> Option<Eigenmode> {
        let s = least_damped_travelling(self.roots(), self.wavenumber * self.sound_speed)?;
        let i = Complex::new(0.0, 1.0);
        let k = self.wavenumber;
        let gas_density = Complex::new(amplitude, 0.0);
        // continuity: s d + i k v = 0
        let gas_velocity = i * s * gas_density / k;
        let kd = self.k_drag / self.rho_dust;
        let dust_velocity = gas_velocity * kd / (s + kd);
        let dust_density = -i * k * dust_velocity / s;
        Some(Eigenmode {
            s,
            gas_density,
            gas_velocity,
            dust_density,
            dust_velocity,
        })
    }
}
