//! Equations of state: isothermal and locally isothermal.
//!
//! Both give `P = c_s^2 rho`. Locally isothermal: `c_s = c0 (r / r0)^(-q)`
//! with r measured from the origin, spherically or cylindrically. The paper
//! (T ∝ r^-3/4) uses q = 3/8, c0 = 0.1 code units at r0 = 1 (100 AU).

use crate::particles::Vec3;
use serde::{Deserialize, Serialize};

/// Which radius the locally isothermal profile is a function of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RadiusKind {
    /// r = sqrt(x^2 + y^2 + z^2) (Phantom's ieos = 3).
    Spherical,
    /// R = sqrt(x^2 + y^2): T constant on cylinders, consistent with a
    /// vertically Gaussian disk.
    Cylindrical,
}

/// An isothermal-family equation of state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Eos {
    /// Constant sound speed everywhere.
    Isothermal {
        /// Sound speed (code units).
        sound_speed: f64,
    },
    /// `c_s = c0 (r/r0)^(-q)` about the origin.
    LocallyIsothermal {
        /// Sound speed at `r0`.
        c0: f64,
        /// Power-law index q (c_s ∝ r^-q).
        q: f64,
        /// Reference radius.
        r0: f64,
        /// Spherical or cylindrical radius.
        radius: RadiusKind,
    },
}

impl Eos {
    /// Sound speed at position `x`.
    #[inline]
    pub fn sound_speed(&self, x: &Vec3) -> f64 {
        match *self {
            Eos::Isothermal { sound_speed } => sound_speed,
            Eos::LocallyIsothermal { c0, q, r0, radius } => {
                let r2 = match radius {
                    RadiusKind::Spherical => x.norm_squared(),
                    RadiusKind::Cylindrical => x[0] * x[0] + x[1] * x[1],
                };
                c0 * (r2 / (r0 * r0)).powf(-0.5 * q)
            }
        }
    }

    /// Pressure `c_s^2 rho`.
    #[inline]
    pub fn pressure(sound_speed: f64, rho: f64) -> f64 {
        sound_speed * sound_speed * rho
    }
}
