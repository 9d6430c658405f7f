//! A grain in the Stokes regime slowing down in still gas: the exact slip
//! speed under the paper's drag coefficients (eqs. 5-7), back-reaction off.
//!
//! With the kinematic viscosity `nu = lambda v_mol / 2`, `Re = 2 s dv / nu`
//! and `F = (1/2) C_D pi s^2 rho_g dv^2`, the slip obeys
//! `d(dv)/dt = -(3 C_D rho_g / (8 rho_s s)) dv^2`:
//!
//! - `Re < 1`, `C_D = 24 / Re`: a linear drag at the rate
//!   `R = 9 lambda rho_g v_mol / (4 rho_s s^2)`, so `dv = dv_1 exp(-R t)`;
//! - `1 <= Re < 800`, `C_D = 24 Re^-0.6`: with `u = dv / dv_1` and
//!   `dv_1 = lambda v_mol / (4 s)` (the slip of `Re = 1`), `du/dt = -R u^1.4`,
//!   so `u^-0.4 = u_0^-0.4 + 0.4 R t` until `u = 1`, then the linear decay.
//!
//! The two branches meet at `Re = 1`, where `C_D` is continuous. The
//! quadratic branch (`Re >= 800`) is outside this solution: `new` refuses it.
//! The mean free path is `lambda = mu m_H / (rho_g sigma)` (eq. 18),
//! computed here from its own inputs.

/// The slowing grain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StokesDecay {
    /// The linear-branch rate R, 1/time.
    pub rate_linear: f64,
    /// The slip speed of Re = 1.
    pub dv_re1: f64,
    /// The initial slip speed.
    pub dv0: f64,
    /// The mean free path.
    pub mean_free_path: f64,
}

/// What a Stokes decay is made of (one consistent unit system).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StokesGrain {
    /// Grain radius s.
    pub grain_size: f64,
    /// Intrinsic grain density rho_s.
    pub grain_density: f64,
    /// Gas density.
    pub rho_gas: f64,
    /// The molecular speed of the stopping-time convention (c_s for the paper's).
    pub molecular_speed: f64,
    /// Mass of one molecule, mu m_H.
    pub molecule_mass: f64,
    /// Collision cross-section of a molecule.
    pub cross_section: f64,
}

impl StokesDecay {
    /// The decay of a slip `dv0`; an error where the grain is not in the
    /// Stokes regime (lambda > 4 s / 9) or starts at Re >= 800.
    pub fn new(g: &StokesGrain, dv0: f64) -> Result<Self, String> {
        let lambda = g.molecule_mass / (g.rho_gas * g.cross_section);
        if lambda > 4.0 * g.grain_size / 9.0 {
            return Err(format!(
                "not in the Stokes regime: the mean free path {lambda:.3e} exceeds 4 s / 9 = {:.3e}",
                4.0 * g.grain_size / 9.0
            ));
        }
        let dv_re1 = lambda * g.molecular_speed / (4.0 * g.grain_size);
        if dv0 / dv_re1 >= 800.0 {
            return Err(format!(
                "the initial Reynolds number {:.1} is on the quadratic branch (>= 800)",
                dv0 / dv_re1
            ));
        }
        Ok(StokesDecay {
            rate_linear: 9.0 * lambda * g.rho_gas * g.molecular_speed
                / (4.0 * g.grain_density * g.grain_size * g.grain_size),
            dv_re1,
            dv0,
            mean_free_path: lambda,
        })
    }

    /// The initial Reynolds number.
    pub fn reynolds0(&self) -> f64 {
        self.dv0 / self.dv_re1
    }

    /// The time at which the slip falls to Re = 1 (0 when it starts below).
    pub fn time_to_re1(&self) -> f64 {
        let u0 = self.reynolds0();
        if u0 <= 1.0 {
            0.0
        } else {
            (1.0 - u0.powf(-0.4)) / (0.4 * self.rate_linear)
        }
    }

    /// The slip speed at time t.
    pub fn slip(&self, t: f64) -> f64 {
        let u0 = self.reynolds0();
        let t1 = self.time_to_re1();
        if t < t1 {
            let w = u0.powf(-0.4) + 0.4 * self.rate_linear * t;
            self.dv_re1 * w.powf(-2.5)
        } else {
            self.dv_re1 * u0.min(1.0) * (-self.rate_linear * (t - t1)).exp()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grain() -> StokesGrain {
        StokesGrain {
            grain_size: 1.0e3,
            grain_density: 1.0,
            rho_gas: 1.0e-10,
            molecular_speed: 3.0e4,
            molecule_mass: 3.347e-24,
            cross_section: 2.0e-15,
        }
    }

    /// The closed form solves d(dv)/dt = -(3 C_D rho_g / (8 rho_s s)) dv^2
    /// with the paper's C_D on each side of Re = 1: its centred difference
    /// matches the right-hand side.
    #[test]
    fn the_slip_solves_the_drag_equation_on_both_branches() {
        let g = grain();
        let d = StokesDecay::new(&g, 0.0).unwrap();
        let d = StokesDecay::new(&g, 20.0 * d.dv_re1).unwrap();
        let t1 = d.time_to_re1();
        assert!(t1 > 0.0);
        for t in [0.1 * t1, 0.5 * t1, 0.9 * t1, 1.5 * t1, 3.0 * t1] {
            let eps = 1e-6 * t1;
            let dvdt = (d.slip(t + eps) - d.slip(t - eps)) / (2.0 * eps);
            let v = d.slip(t);
            let re = 4.0 * g.grain_size * v / (d.mean_free_path * g.molecular_speed);
            let cd = if re < 1.0 {
                24.0 / re
            } else {
                24.0 * re.powf(-0.6)
            };
            let rhs = -3.0 * cd * g.rho_gas / (8.0 * g.grain_density * g.grain_size) * v * v;
            assert!(
                (dvdt / rhs - 1.0).abs() < 1e-6,
                "t/t1 {}: {dvdt} vs {rhs}",
                t / t1
            );
        }
        // continuous at Re = 1, and starting at dv0
        assert!((d.slip(t1) / d.dv_re1 - 1.0).abs() < 1e-12);
        assert!((d.slip(0.0) / d.dv0 - 1.0).abs() < 1e-12);
    }

    #[test]
    fn an_epstein_grain_or_a_quadratic_start_is_refused() {
        let mut g = grain();
        g.grain_size = 1.0;
        assert!(StokesDecay::new(&g, 1.0).is_err());
        let g = grain();
        let d = StokesDecay::new(&g, 0.0).unwrap();
        assert!(StokesDecay::new(&g, 900.0 * d.dv_re1).is_err());
    }
}
