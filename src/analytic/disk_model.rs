//! The paper's disk in closed form, cgs throughout: a power-law surface
//! density between r_in and r_out, a locally isothermal sound speed, the
//! vertically isothermal (Gaussian) density, and the drag of one grain in
//! it (Epstein and Stokes stopping times, the mean free path, the size with
//! a Stokes number of one). Written from the formulas of
//! `reference/paper_reading.md` (sect. 1.7 and 5), independently of
//! `physics::drag`.
//!
//! - Sigma(r) = Sigma_0 (r / r_0)^-p, normalised to the disk mass;
//! - c_s(r) = c_0 (r / r_0)^-q, Omega = sqrt(G M / r^3), H = c_s / Omega;
//! - rho(r, z) = Sigma / (sqrt(2 pi) H) exp(-z^2 / (2 H^2));
//! - lambda = mu m_H / (rho sigma_mol) (paper eq. 18);
//! - Epstein (paper eq. 19-20): t_s = rho_s s / (rho c_s);
//! - Stokes, Re < 1: t_s = 2 rho_s s^2 / (9 nu rho), nu = lambda c_s / 2, so
//!   that the two agree at s = 9 lambda / 4.

/// Gravitational constant, cgs (CODATA 2018).
pub const G: f64 = 6.674_30e-8;
/// Hydrogen atom mass, g.
pub const M_H: f64 = 1.673_532_6e-24;

/// A power-law disk around a point mass, cgs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerLawDisk {
    /// Star mass, g.
    pub star_mass: f64,
    /// Gas mass between r_in and r_out, g.
    pub disk_mass: f64,
    /// Inner and outer radius, cm.
    pub r_in: f64,
    /// Outer radius, cm.
    pub r_out: f64,
    /// Sigma ∝ r^-p.
    pub p: f64,
    /// Sound speed at r0, cm/s.
    pub c0: f64,
    /// c_s ∝ r^-q.
    pub q: f64,
    /// Reference radius, cm.
    pub r0: f64,
}

impl PowerLawDisk {
    /// Sigma_0 at r0 from the mass: M = 2 pi Sigma_0 r0^p int r^(1-p) dr.
    pub fn sigma0(&self) -> f64 {
        let e = 2.0 - self.p;
        let integral = if e.abs() < 1e-12 {
            (self.r_out / self.r_in).ln()
        } else {
            (self.r_out.powf(e) - self.r_in.powf(e)) / e
        };
        self.disk_mass / (2.0 * std::f64::consts::PI * self.r0.powf(self.p) * integral)
    }
    /// Surface density, g/cm^2.
    pub fn sigma(&self, r: f64) -> f64 {
        self.sigma0() * (r / self.r0).powf(-self.p)
    }
    /// Keplerian angular velocity, 1/s.
    pub fn omega(&self, r: f64) -> f64 {
        (G * self.star_mass / (r * r * r)).sqrt()
    }
    /// Keplerian speed, cm/s.
    pub fn v_kepler(&self, r: f64) -> f64 {
        self.omega(r) * r
    }
    /// Sound speed, cm/s.
    pub fn sound_speed(&self, r: f64) -> f64 {
        self.c0 * (r / self.r0).powf(-self.q)
    }
    /// Scale height c_s / Omega, cm.
    pub fn scale_height(&self, r: f64) -> f64 {
        self.sound_speed(r) / self.omega(r)
    }
    /// Gas density, g/cm^3.
    pub fn rho(&self, r: f64, z: f64) -> f64 {
        let h = self.scale_height(r);
        self.sigma(r) / ((2.0 * std::f64::consts::PI).sqrt() * h) * (-0.5 * z * z / (h * h)).exp()
    }
    /// d ln P / d ln r in the midplane: P = rho c_s^2 with rho ∝ Sigma / H.
    pub fn dlnp_dlnr(&self) -> f64 {
        -self.p - (1.5 - self.q) - 2.0 * self.q
    }
    /// The pressure support eta = -(1/2) (c_s / v_K)^2 d ln P / d ln r
    /// (v_phi,gas = v_K sqrt(1 - 2 eta)).
    pub fn eta(&self, r: f64) -> f64 {
        let x = self.sound_speed(r) / self.v_kepler(r);
        -0.5 * x * x * self.dlnp_dlnr()
    }
}

/// Mean free path, cm (paper eq. 18): mu m_H / (rho sigma_mol).
pub fn mean_free_path(rho: f64, mu: f64, sigma_mol: f64) -> f64 {
    mu * M_H / (rho * sigma_mol)
}

/// Epstein stopping time, s (paper eq. 19-20, c_s as the molecular speed).
pub fn t_epstein(s: f64, rho_s: f64, rho: f64, c_s: f64) -> f64 {
    rho_s * s / (rho * c_s)
}

/// Stokes (Re < 1) stopping time, s, with nu = lambda c_s / 2.
pub fn t_stokes(s: f64, rho_s: f64, rho: f64, c_s: f64, lambda: f64) -> f64 {
    let nu = 0.5 * lambda * c_s;
    2.0 * rho_s * s * s / (9.0 * nu * rho)
}

/// The stopping time of the regime the mean free path selects (Epstein
/// for s < 9 lambda / 4), s, and whether it is Epstein.
pub fn t_stop(s: f64, rho_s: f64, rho: f64, c_s: f64, lambda: f64) -> (f64, bool) {
    if s < 2.25 * lambda {
        (t_epstein(s, rho_s, rho, c_s), true)
    } else {
        (t_stokes(s, rho_s, rho, c_s, lambda), false)
    }
}

/// The stopping time of a grain moving at `dv` through the gas, s, with
/// the Stokes drag coefficient of the Reynolds number `Re = 2 s dv / nu`,
/// `nu = lambda c_s / 2` (Weidenschilling 1977; paper eq. 20):
/// `C_D = 24 / Re` (Re < 1), `24 Re^-0.6` (Re < 800), `0.44` above, and
/// `t_s = 8 rho_s s / (3 rho C_D dv)`; Epstein for `s < 9 lambda / 4`.
/// Returns t_s and Re.
pub fn t_stop_moving(s: f64, rho_s: f64, rho: f64, c_s: f64, lambda: f64, dv: f64) -> (f64, f64) {
    let re = 4.0 * s * dv / (lambda * c_s);
    if s < 2.25 * lambda || re < 1.0 {
        return (t_stop(s, rho_s, rho, c_s, lambda).0, re);
    }
    let cd = if re < 800.0 {
        24.0 * re.powf(-0.6)
    } else {
        0.44
    };
    (8.0 * rho_s * s / (3.0 * rho * cd * dv), re)
}

/// Mean molecular weight of the paper's gas (H2) and the config's default.
pub const MU_H2: f64 = 2.0;
/// H2 collision cross-section, cm^2 (`reference/paper_reading.md` sect. 2.10;
/// the config's default).
pub const SIGMA_H2_CM2: f64 = 2.0e-15;

/// [`t_stop`] in H2 gas ([`MU_H2`], [`SIGMA_H2_CM2`]): the mean free path
/// from the gas density.
pub fn t_stop_h2(s: f64, rho_s: f64, rho: f64, c_s: f64) -> (f64, bool) {
    t_stop(s, rho_s, rho, c_s, mean_free_path(rho, MU_H2, SIGMA_H2_CM2))
}

/// The Epstein grain radius with Omega t_s = 1, cm: s = rho c_s / (rho_s Omega).
pub fn size_stokes_one(rho: f64, c_s: f64, rho_s: f64, omega: f64) -> f64 {
    rho * c_s / (rho_s * omega)
}
