//! Drag between dust and gas (Barriere-Fouchet et al. 2005, sect. 2-3,
//! Appendix A). Pure functions only.
//!
//! - [`law`]: the drag on one grain: mean free path, Reynolds number, the
//!   Epstein / Stokes regime and the drag coefficient per unit density.
//! - [`pair`]: the SPH pair factor of eq. 16 and the explicit pair
//!   acceleration.
//! - [`implicit_monaghan_1997`], [`exponential_pair`]: two ways of
//!   integrating one dust-gas pair over a step; one scheme per file.
//! - [`slip`]: one grain against all its gas neighbours at once, the drag
//!   integrated with the gas motion it couples to (no back-reaction).
//! - [`cell`]: one gas particle and the dust of every species it carries,
//!   integrated exactly together (the integrated coupling's back-reaction).

pub mod cell;
pub mod exponential_pair;
pub mod implicit_monaghan_1997;
pub mod law;
pub mod pair;
pub mod parcel;
pub mod slip;

use crate::particles::Vec3;

/// Velocity changes of one dust-gas pair over a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairKick {
    /// Change of the dust particle's velocity.
    pub dv_dust: Vec3,
    /// Change of the gas particle's velocity (zero without back-reaction).
    pub dv_gas: Vec3,
}

/// The inputs of one pair update, shared by every scheme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairState {
    /// Dust particle's velocity.
    pub v_dust: Vec3,
    /// Gas particle's velocity.
    pub v_gas: Vec3,
    /// Dust particle's mass.
    pub m_dust: f64,
    /// Gas particle's mass.
    pub m_gas: f64,
    /// Separation r_dust - r_gas.
    pub r: Vec3,
    /// Pair factor s (see [`pair::pair_factor`]).
    pub s: f64,
}

/// How the pair update treats the gas when back-reaction is off.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OneWayDenominator {
    /// The paper's eq. A.16: the implicit denominator keeps (m_a + m_j)
    /// although the gas is not kicked.
    Paper,
    /// The implicit solution of the one-way equation: only m_gas, so that
    /// the relative velocity after the update is the one used in it.
    Consistent,
}

/// One pair-update scheme: integrates one pair's drag over `dt` exactly or
/// implicitly, conserving the pair's momentum when the gas is kicked.
pub trait PairScheme {
    /// The velocity changes of the pair over `dt`.
    fn update(st: &PairState, dt: f64, back_reaction: bool, one_way: OneWayDenominator)
        -> PairKick;
}
