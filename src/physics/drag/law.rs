//! The drag on one grain of radius s moving at |dv| through gas.
//!
//! - Mean free path `lambda = mu m_H / (rho_g sigma_H2)` (paper eq. 18).
//! - Epstein when `lambda > 4 s / 9`: `F = (4 pi / 3) rho_g s^2 v_mol dv`.
//! - Otherwise Stokes, `F = (1/2) C_D pi s^2 rho_g dv^2` with
//!   `Re = 4 s dv / (lambda v_mol)` and `C_D = 24/Re` (Re < 1),
//!   `24 Re^-0.6` (1 <= Re < 800), `0.44` (Re >= 800) (paper eqs. 5-7).
//!
//! `v_mol` is the molecular speed of the convention: `c_s` (the paper,
//! t_s = rho_grain s / (rho_g c_s), eq. 20) or `sqrt(8/pi) c_s` (the mean
//! thermal speed, as Phantom uses). The Stokes kinematic viscosity is
//! `lambda v_mol / 2` in both, so the Stokes (Re < 1) and Epstein forces are
//! equal at s = 9 lambda / 4 and t_s is continuous there.
//!
//! Every quantity is in one consistent unit system (the caller passes code
//! units or cgs throughout).

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which molecular speed and which density define t_s.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Convention {
    /// t_s = rho_grain s / (rho_g c_s): the paper (eq. 20), the default.
    Paper,
    /// v_mol = sqrt(8/pi) c_s and t_s = rho_grain s / ((rho_g + rho_d) v_mol),
    /// as in Phantom (Laibe & Price 2012).
    Thermal,
}

impl Convention {
    /// The molecular speed for a sound speed `c_s`.
    #[inline]
    pub fn molecular_speed(self, c_s: f64) -> f64 {
        match self {
            Convention::Paper => c_s,
            Convention::Thermal => (8.0 / PI).sqrt() * c_s,
        }
    }
}

/// The drag regime of one grain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Regime {
    /// Free molecular flow, lambda > 4 s / 9.
    Epstein,
    /// Stokes, Re < 1: C_D = 24 / Re.
    StokesLinear,
    /// Stokes, 1 <= Re < 800: C_D = 24 Re^-0.6.
    StokesIntermediate,
    /// Stokes, Re >= 800: C_D = 0.44.
    StokesQuadratic,
}

impl Regime {
    /// Integer code written to snapshots (0 Epstein, 1-3 Stokes branches).
    pub fn code(self) -> u8 {
        match self {
            Regime::Epstein => 0,
            Regime::StokesLinear => 1,
            Regime::StokesIntermediate => 2,
            Regime::StokesQuadratic => 3,
        }
    }
}

/// Mean free path `mu m_H / (rho_g sigma)` (paper eq. 18).
#[inline]
pub fn mean_free_path(rho_gas: f64, molecule_mass: f64, cross_section: f64) -> f64 {
    molecule_mass / (rho_gas * cross_section)
}

/// Reynolds number `4 s dv / (lambda v_mol)` (kinematic viscosity lambda v_mol / 2).
#[inline]
pub fn reynolds(grain_size: f64, dv: f64, lambda: f64, v_mol: f64) -> f64 {
    4.0 * grain_size * dv / (lambda * v_mol)
}

/// The regime: Epstein when lambda > 4 s / 9, else the Stokes branch of Re.
#[inline]
pub fn regime(grain_size: f64, lambda: f64, re: f64) -> Regime {
    if lambda > 4.0 * grain_size / 9.0 {
        Regime::Epstein
    } else if re < 1.0 {
        Regime::StokesLinear
    } else if re < 800.0 {
        Regime::StokesIntermediate
    } else {
        Regime::StokesQuadratic
    }
}

/// Stokes drag coefficient C_D of a Stokes branch.
#[inline]
pub fn stokes_cd(regime: Regime, re: f64) -> f64 {
    match regime {
        Regime::StokesLinear => 24.0 / re,
        Regime::StokesIntermediate => 24.0 * re.powf(-0.6),
        Regime::StokesQuadratic => 0.44,
        Regime::Epstein => f64::NAN,
    }
}

/// What the drag law gives for one grain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GrainDrag {
    /// The regime.
    pub regime: Regime,
    /// Reynolds number (of the relative speed given).
    pub reynolds: f64,
    /// Mean free path.
    pub mean_free_path: f64,
    /// `F / (dv m_grain)`: the single-grain drag rate, 1/time. Its inverse
    /// is the paper's stopping time (eq. 20 in the Epstein regime).
    pub rate: f64,
}

/// Inputs of the drag law for one grain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GrainState {
    /// Grain radius s.
    pub grain_size: f64,
    /// Intrinsic grain density.
    pub grain_density: f64,
    /// Gas density at the grain.
    pub rho_gas: f64,
    /// Sound speed at the grain.
    pub sound_speed: f64,
    /// |v_dust - v_gas| at the grain.
    pub dv: f64,
    /// Mass of one gas molecule (mu m_H).
    pub molecule_mass: f64,
    /// Collision cross-section of a molecule (sigma_H2).
    pub cross_section: f64,
}

/// The drag law: regime, Re and the single-grain rate F / (dv m_grain).
///
/// Epstein: `rate = rho_g v_mol / (rho_grain s)`. Stokes:
/// `rate = 3 C_D rho_g dv / (8 rho_grain s)`; for Re < 1 this is
/// `9 lambda rho_g v_mol / (4 rho_grain s^2)`, independent of dv (and finite
/// at dv = 0), and equal to the Epstein rate at s = 9 lambda / 4.
pub fn grain_drag(g: &GrainState, convention: Convention) -> GrainDrag {
    let v_mol = convention.molecular_speed(g.sound_speed);
    let lambda = mean_free_path(g.rho_gas, g.molecule_mass, g.cross_section);
    let re = reynolds(g.grain_size, g.dv, lambda, v_mol);
    let reg = regime(g.grain_size, lambda, re);
    let rate = match reg {
        Regime::Epstein => g.rho_gas * v_mol / (g.grain_density * g.grain_size),
        // C_D dv = 24 dv / Re = 6 lambda v_mol / s: no division by dv
        Regime::StokesLinear => {
            3.0 * 6.0 * lambda * v_mol * g.rho_gas
                / (8.0 * g.grain_density * g.grain_size * g.grain_size)
        }
        _ => 3.0 * stokes_cd(reg, re) * g.rho_gas * g.dv / (8.0 * g.grain_density * g.grain_size),
    };
    GrainDrag {
        regime: reg,
        reynolds: re,
        mean_free_path: lambda,
        rate,
    }
}

/// The stopping time a convention reports, from the single-grain rate:
/// `1 / rate` (paper) or `rho_g / ((rho_g + rho_d) rate)` (thermal, the
/// decay time of the relative velocity with back-reaction).
#[inline]
pub fn stopping_time(rate: f64, rho_gas: f64, rho_dust: f64, convention: Convention) -> f64 {
    match convention {
        Convention::Paper => 1.0 / rate,
        Convention::Thermal => rho_gas / ((rho_gas + rho_dust) * rate),
    }
}

/// The single-grain rate `F / (dv m_grain)` from the stopping time a
/// convention reports (the inverse of [`stopping_time`]).
#[inline]
pub fn rate_of_stopping_time(t_s: f64, rho_gas: f64, rho_dust: f64, convention: Convention) -> f64 {
    match convention {
        Convention::Paper => 1.0 / t_s,
        Convention::Thermal => rho_gas / ((rho_gas + rho_dust) * t_s),
    }
}

/// Garaud's mu = 1 / (Omega t_s): the orbital time over the stopping time.
#[inline]
pub fn garaud_mu(omega: f64, stopping_time: f64) -> f64 {
    1.0 / (omega * stopping_time)
}
