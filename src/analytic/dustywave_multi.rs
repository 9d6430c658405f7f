//! DUSTYWAVE with N dust species: linear waves in an isothermal gas
//! coupled to N pressureless dust species, species k with stopping time
//! `t_k` (its grains' against still gas) and dust-to-gas ratio `eps_k`
//! (Laibe & Price 2011's wave, extended as in Laibe & Price 2014c).
//!
//! For perturbations `exp(i k x + s t)`: `v_k = u / (1 + s t_k)`, and the
//! gas's momentum equation gives the dispersion relation
//!
//! ```text
//! s^2 (1 + sum_k eps_k / (1 + s t_k)) + k^2 c^2 = 0,
//! ```
//!
//! a polynomial of degree N + 2 once multiplied by `prod_k (1 + s t_k)`.
//! For one species it is [`super::dustywave`]'s cubic.

use nalgebra::{Complex, DMatrix};

/// The wave problem.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiWave {
    /// Dust-to-gas ratio of each species.
    pub eps: Vec<f64>,
    /// Stopping time of each species.
    pub t_s: Vec<f64>,
    /// Isothermal sound speed.
    pub sound_speed: f64,
    /// Wavenumber.
    pub wavenumber: f64,
}

/// One eigenmode: fields `Re(f exp(i k x + s t))`.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiMode {
    /// The rate s.
    pub s: Complex<f64>,
    /// delta rho_g / rho_g.
    pub gas_density: Complex<f64>,
    /// Gas velocity.
    pub gas_velocity: Complex<f64>,
    /// delta rho_k / rho_k of each species.
    pub dust_density: Vec<Complex<f64>>,
    /// Velocity of each species.
    pub dust_velocity: Vec<Complex<f64>>,
}

type Poly = Vec<f64>; // coefficients, lowest power first

fn mul(a: &Poly, b: &Poly) -> Poly {
    let mut out = vec![0.0; a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

fn add(a: &Poly, b: &Poly) -> Poly {
    let mut out = vec![0.0; a.len().max(b.len())];
    for (i, x) in a.iter().enumerate() {
        out[i] += x;
    }
    for (i, x) in b.iter().enumerate() {
        out[i] += x;
    }
    out
}

impl MultiWave {
    /// The polynomial's coefficients, lowest power first.
    pub fn polynomial(&self) -> Poly {
        let n = self.eps.len();
        let factor = |k: usize| vec![1.0, self.t_s[k]];
        let all = (0..n).fold(vec![1.0], |acc, k| mul(&acc, &factor(k)));
        // prod + sum_k eps_k prod_{j != k}
        let mut bracket = all.clone();
        for k in 0..n {
            let others = (0..n)
                .filter(|&j| j != k)
                .fold(vec![1.0], |acc, j| mul(&acc, &factor(j)));
            bracket = add(&bracket, &others.iter().map(|c| c * self.eps[k]).collect());
        }
        let kc2 = (self.wavenumber * self.sound_speed).powi(2);
        add(
            &mul(&vec![0.0, 0.0, 1.0], &bracket),
            &all.iter().map(|c| c * kc2).collect(),
        )
    }

    /// The relation's residual at s (in its rational form).
    pub fn residual(&self, s: Complex<f64>) -> Complex<f64> {
        let mut b = Complex::new(1.0, 0.0);
        for (e, t) in self.eps.iter().zip(&self.t_s) {
            b += *e / (s * *t + 1.0);
        }
        s * s * b + (self.wavenumber * self.sound_speed).powi(2)
    }

    /// Every root, from the companion matrix, each polished by Newton on
    /// the polynomial.
    pub fn roots(&self) -> Vec<Complex<f64>> {
        let c = self.polynomial();
        let deg = c.len() - 1;
        let lead = c[deg];
        let mut m = DMatrix::<f64>::zeros(deg, deg);
        for j in 0..deg {
            m[(0, j)] = -c[deg - 1 - j] / lead;
        }
        for i in 1..deg {
            m[(i, i - 1)] = 1.0;
        }
        let ev = m.complex_eigenvalues();
        ev.iter()
            .map(|&s0| {
                let mut s = s0;
                for _ in 0..30 {
                    let (mut f, mut df) = (Complex::new(0.0, 0.0), Complex::new(0.0, 0.0));
                    for &a in c.iter().rev() {
                        df = df * s + f;
                        f = f * s + a;
                    }
                    if df.norm() == 0.0 {
                        break;
                    }
                    s -= f / df;
                }
                s
            })
            .collect()
    }

    /// The least-damped mode travelling in +x (Im s < 0), scaled to a real
    /// relative gas density amplitude `amplitude`.
    pub fn travelling_mode(&self, amplitude: f64) -> Option<MultiMode> {
        let s = super::dustywave::least_damped_travelling(
            self.roots(),
            self.wavenumber * self.sound_speed,
        )?;
        let i = Complex::new(0.0, 1.0);
        let k = self.wavenumber;
        let gas_density = Complex::new(amplitude, 0.0);
        let gas_velocity = i * s * gas_density / k;
        let dust_velocity: Vec<Complex<f64>> = self
            .t_s
            .iter()
            .map(|&t| gas_velocity / (s * t + 1.0))
            .collect();
        let dust_density = dust_velocity.iter().map(|v| -i * k * v / s).collect();
        Some(MultiMode {
            s,
            gas_density,
            gas_velocity,
            dust_density,
            dust_velocity,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analytic::dustywave::DustyWave;

    #[test]
    fn one_species_is_the_cubic() {
        // K = rho_d / t_s
        let (eps, t, c, k) = (0.7, 0.3, 1.0, 2.0 * std::f64::consts::PI);
        let multi = MultiWave {
            eps: vec![eps],
            t_s: vec![t],
            sound_speed: c,
            wavenumber: k,
        };
        let one = DustyWave {
            rho_gas: 1.0,
            rho_dust: eps,
            k_drag: eps / t,
            sound_speed: c,
            wavenumber: k,
        };
        let a = multi.travelling_mode(1.0).unwrap().s;
        let b = one.travelling_mode(1.0).unwrap().s;
        assert!((a - b).norm() < 1e-12 * b.norm(), "{a} vs {b}");
    }

    #[test]
    fn the_roots_solve_the_rational_relation() {
        let w = MultiWave {
            eps: vec![0.5, 0.5],
            t_s: vec![1.0, 0.1],
            sound_speed: 1.0,
            wavenumber: 6.0,
        };
        let roots = w.roots();
        assert_eq!(roots.len(), 4);
        for s in roots {
            assert!(
                w.residual(s).norm() < 1e-9 * (36.0),
                "residual at {s}: {}",
                w.residual(s)
            );
        }
    }

    #[test]
    fn tightly_coupled_species_carry_the_wave_at_the_mixtures_sound_speed() {
        let w = MultiWave {
            eps: vec![0.5, 1.0],
            t_s: vec![1e-7, 1e-8],
            sound_speed: 1.0,
            wavenumber: 1.0,
        };
        let s = w.travelling_mode(1.0).unwrap().s;
        assert!((-s.im - (1.0f64 / 2.5).sqrt()).abs() < 1e-6, "{s}");
    }
}
